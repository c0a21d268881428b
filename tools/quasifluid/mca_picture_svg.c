/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The domain's picture as SVG: one <circle> per automaton in a group clipped to the periodic
 * cell, and that group used again one cell length to either side (and above and below for
 * the periodic boundary), so that a disc cut by a seam shows on both sides without being
 * written twice.
 */
#include <stdio.h>

#include "mca_picture.h"
#include "mca_picture_layout.h"
#include "mca_snapshot_file.h"

static void colour(mca_out *out, const double rgb[3])
{
    mca_out_printf(out, "#%02x%02x%02x", (unsigned)(rgb[0] * 255 + 0.5),
                   (unsigned)(rgb[1] * 255 + 0.5), (unsigned)(rgb[2] * 255 + 0.5));
}

static void discs(mca_out *out, const mca_layout *l)
{
    mca_out_printf(out, "<g id=\"automata\">\n");
    for (size_t i = 0; i < l->n && !out->failed; i++) {
        const mca_disc *d = &l->disc[i];
        mca_out_printf(out, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.3g\" fill=\"", d->x, d->y,
                       l->radius);
        colour(out, d->rgb);
        if (d->rim)
            mca_out_printf(out, "\" stroke=\"black\" stroke-width=\"%.3g", l->rim_width);
        mca_out_printf(out, "\"/>\n");
    }
    mca_out_printf(out, "</g>\n");
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++)
            if ((dx != 0 || dy != 0) && (dy == 0 || l->periodic_y))
                mca_out_printf(out, "<use xlink:href=\"#automata\" x=\"%.2f\" y=\"%.2f\"/>\n",
                               dx * l->shift[0], dy * l->shift[1]);
}

static void legend(mca_out *out, const mca_layout *l)
{
    for (size_t k = 0; k < MCA_LEGEND_ENTRIES; k++) {
        const mca_legend_entry *e = &l->legend[k];
        double x, y;
        mca_layout_legend_position(l, k, &x, &y);
        mca_out_printf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"12\" height=\"12\" fill=\"", x,
                       y);
        colour(out, e->rgb);
        mca_out_printf(out, "\"%s/>\n<text x=\"%.2f\" y=\"%.2f\">%s</text>\n",
                       e->rim ? " stroke=\"black\" stroke-width=\"2\"" : "", x + 18, y + 10,
                       e->text);
    }
}

static void write_svg(mca_out *out, const mca_layout *l)
{
    mca_out_printf(out,
                   "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                   "<svg xmlns=\"http://www.w3.org/2000/svg\" "
                   "xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"%.0f\" height=\"%.0f\" "
                   "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"12\">\n"
                   "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
                   "<text x=\"%.2f\" y=\"20\" text-anchor=\"middle\" font-weight=\"bold\">%s"
                   "</text>\n"
                   "<defs><clipPath id=\"cell\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" "
                   "height=\"%.2f\"/></clipPath></defs>\n<g clip-path=\"url(#cell)\">\n",
                   l->width, l->height, l->width, l->height, 0.5 * l->width, l->title, l->left,
                   l->top, l->right - l->left, l->bottom - l->top);
    discs(out, l);
    mca_out_printf(out, "</g>\n<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
                        "fill=\"none\" stroke=\"#999\"/>\n",
                   l->left, l->top, l->right - l->left, l->bottom - l->top);
    legend(out, l);
    mca_out_printf(out, "</svg>\n");
}

int mca_picture_svg(const qf_mca *mca, const char *path, char *message, size_t size)
{
    mca_layout l;
    int bad = mca_layout_of(&l, mca, message, size);
    mca_out out;
    if (!bad)
        bad = mca_out_open(&out, path, message, size);
    if (!bad) {
        write_svg(&out, &l);
        bad = mca_out_finish(&out, message, size);
    }
    mca_layout_free(&l);
    return bad;
}
