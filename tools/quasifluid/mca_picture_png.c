/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The domain's picture as PNG, drawn with cairo (the same layout as the SVG): the discs are
 * clipped to the periodic cell and those within a radius of a seam drawn again on its other
 * side. Without cairo (QF_CLI_HAVE_CAIRO undefined) only the refusal is compiled.
 */
#include <stdio.h>

#include "mca_picture.h"

#ifdef QF_CLI_HAVE_CAIRO
#include <cairo.h>
#ifdef QF_CLI_HAVE_FONTCONFIG
#include <fontconfig/fontconfig.h>
#endif

#include "mca_picture_layout.h"
#include "mca_snapshot_file.h"

const int mca_picture_have_png = 1;

static void disc(cairo_t *cr, const mca_layout *l, const mca_disc *d, double dx, double dy)
{
    cairo_new_path(cr);
    cairo_arc(cr, d->x + dx, d->y + dy, l->radius, 0, 6.283185307179586);
    cairo_set_source_rgb(cr, d->rgb[0], d->rgb[1], d->rgb[2]);
    if (d->rim) {
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, l->rim_width);
        cairo_stroke(cr);
    } else {
        cairo_fill(cr);
    }
}

/* A disc's copies: itself, and across each periodic seam it lies within a radius of. */
static void disc_copies(cairo_t *cr, const mca_layout *l, const mca_disc *d)
{
    double reach = l->radius + l->rim_width;
    for (int iy = -1; iy <= 1; iy++)
        for (int ix = -1; ix <= 1; ix++) {
            if (iy != 0 && !l->periodic_y)
                continue;
            double x = d->x + ix * l->shift[0], y = d->y + iy * l->shift[1];
            if (x + reach < l->left || x - reach > l->right || y + reach < l->top ||
                y - reach > l->bottom)
                continue;
            disc(cr, l, d, ix * l->shift[0], iy * l->shift[1]);
        }
}

static void text(cairo_t *cr, double x, double y, const char *s, int centred)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    cairo_move_to(cr, centred ? x - 0.5 * e.x_advance : x, y);
    cairo_show_text(cr, s);
}

static void draw(cairo_t *cr, const mca_layout *l)
{
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 12);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, 0.5 * l->width, 20, l->title, 1);
    cairo_save(cr);
    cairo_rectangle(cr, l->left, l->top, l->right - l->left, l->bottom - l->top);
    cairo_clip(cr);
    for (size_t i = 0; i < l->n; i++)
        disc_copies(cr, l, &l->disc[i]);
    cairo_restore(cr);
    cairo_rectangle(cr, l->left + 0.5, l->top + 0.5, l->right - l->left - 1,
                    l->bottom - l->top - 1);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    for (size_t k = 0; k < MCA_LEGEND_ENTRIES; k++) {
        const mca_legend_entry *e = &l->legend[k];
        double x, y;
        mca_layout_legend_position(l, k, &x, &y);
        cairo_rectangle(cr, x, y, 12, 12);
        cairo_set_source_rgb(cr, e->rgb[0], e->rgb[1], e->rgb[2]);
        if (e->rim) {
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_set_line_width(cr, 2);
            cairo_stroke(cr);
        } else {
            cairo_fill(cr);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, x + 18, y + 10, e->text, 0);
    }
}

/* Renders the layout into `part` (a PNG). 0, or 1 with cairo's reason. */
static int render(const mca_layout *l, const char *path, const char *part, char *message,
                  size_t size)
{
    cairo_surface_t *surface =
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)l->width, (int)l->height);
    cairo_t *cr = cairo_create(surface);
    draw(cr, l);
    cairo_status_t status = cairo_status(cr);
    cairo_destroy(cr);
    if (status == CAIRO_STATUS_SUCCESS)
        status = cairo_surface_write_to_png(surface, part);
    cairo_surface_destroy(surface);
    /* cairo keeps its font caches, and fontconfig (which cairo's text uses) its configuration,
     * for the life of the process; with no cairo object left both are released, so that a
     * picture leaves nothing allocated behind it (the sanitizer builds' leak checker counts
     * what is left at exit) */
    cairo_debug_reset_static_data();
#ifdef QF_CLI_HAVE_FONTCONFIG
    FcFini(); /* fontconfig's configuration and cache: initialised again by the next picture */
#endif
    if (status != CAIRO_STATUS_SUCCESS) {
        snprintf(message, size, "writing '%s' failed: %s", path, cairo_status_to_string(status));
        return 1;
    }
    return 0;
}

int mca_picture_png(const qf_mca *mca, const char *path, char *message, size_t size)
{
    mca_layout l;
    if (mca_layout_of(&l, mca, message, size) != 0) {
        mca_layout_free(&l);
        return 1;
    }
    int bad;
    /* the same all-or-nothing rule as the text files: PATH.part, renamed when complete */
    char part[4096];
    bad = mca_part_path(path, part, sizeof part, message, size);
    if (!bad && render(&l, path, part, message, size) != 0) {
        remove(part);
        bad = 1;
    }
    bad = bad || mca_part_commit(part, path, message, size);
    mca_layout_free(&l);
    return bad;
}

#else

const int mca_picture_have_png = 0;

int mca_picture_png(const qf_mca *mca, const char *path, char *message, size_t size)
{
    (void)mca;
    snprintf(message, size,
             "cannot write '%s': this quasifluid was built without cairo, so it writes no PNG "
             "(the SVG picture has the same content)",
             path);
    return 1;
}

#endif
