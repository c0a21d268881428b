/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The domain's picture in pixels: scale, frame, discs and their colours, title, legend. */
#include "mca_picture_layout.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* At most 12 px per automaton (a disc with room for its rim), and a canvas of at most
 * 1600 px each way: a large domain is drawn smaller, never cut. */
#define PX_PER_DIAMETER 12.0
#define MAX_EXTENT 1600.0
#define MARGIN 20.0
#define TITLE_HEIGHT 30.0
#define LEGEND_ROW 18.0
#define LEGEND_ROWS 3
#define LEGEND_COLUMN 310.0
#define MIN_WIDTH (2 * MARGIN + 2 * LEGEND_COLUMN)

/* The bodies' colours: the driven top and the fixed base grey, the two bodies blue and
 * orange, distinguishable with the common colour-vision deficiencies. */
static const double body_rgb[4][3] = {
    {0.55, 0.55, 0.55}, {0.23, 0.46, 0.69}, {0.88, 0.51, 0.17}, {0.30, 0.30, 0.30}};
static const double unknown_rgb[3] = {0.8, 0.0, 0.8};

static const double *colour_of(double body)
{
    return body >= 0 && body < 4 && body == floor(body) ? body_rgb[(int)body] : unknown_rgb;
}

/* Darker with the plastic strain, on a log scale: plastic strains in a friction run span
 * from a fraction of the breaking strain eps_c in the bulk to hundreds of times it in the
 * layer, so the fill keeps 1 - 0.8 f of its brightness with
 *     f = ln(1 + eps_p/eps_c) / ln(1 + eps_top/eps_c),
 * eps_top the largest plastic strain of the picture (at least eps_c): the most strained
 * automaton is nearly black, and a picture whose strains stay below eps_c is not darkened as
 * if they were large. */
static void shade(double out[3], const double rgb[3], double plastic, double reference,
                  double top)
{
    double f = reference > 0 && plastic > 0
                   ? fmin(1.0, log1p(plastic / reference) / log1p(top / reference))
                   : 0.0;
    for (int c = 0; c < 3; c++)
        out[c] = rgb[c] * (1.0 - 0.8 * f);
}

static double top_plastic_strain(const mca_state *s)
{
    double top = s->cfg.breaking_strain;
    for (size_t i = 0; i < s->n; i++)
        top = fmax(top, s->plastic_strain[i]); /* fmax ignores a NaN */
    return top;
}

static void legend(mca_layout *l, const mca_state *s, double top)
{
    static const char *const names[4] = {"top row (driven)", "upper body", "lower body",
                                         "base row (fixed)"};
    for (int b = 0; b < 4; b++) {
        memcpy(l->legend[b].rgb, body_rgb[b], sizeof l->legend[b].rgb);
        l->legend[b].rim = 0;
        l->legend[b].text = names[b];
    }
    snprintf(l->plastic_text, sizeof l->plastic_text,
             "darker: plastic strain, log scale to %.3g", top);
    shade(l->legend[4].rgb, body_rgb[2], top, s->cfg.breaking_strain, top);
    l->legend[4].rim = 0;
    l->legend[4].text = l->plastic_text;
    memcpy(l->legend[5].rgb, body_rgb[2], sizeof l->legend[5].rgb);
    l->legend[5].rim = 1;
    l->legend[5].text = "black rim: one of its pairs broke";
}

int mca_layout_make(mca_layout *l, const mca_state *s, char *message, size_t size)
{
    memset(l, 0, sizeof *l);
    double r = 0.5 * s->cfg.diameter, ylo = HUGE_VAL, yhi = -HUGE_VAL;
    for (size_t i = 0; i < s->n; i++) {
        ylo = fmin(ylo, s->wrapped[2 * i + 1] - r);
        yhi = fmax(yhi, s->wrapped[2 * i + 1] + r);
    }
    if (s->periodic_y) {
        ylo = 0;
        yhi = s->cell[1];
    }
    double lx = s->cell[0], ly = yhi - ylo;
    if (!(isfinite(ylo) && isfinite(yhi) && ly > 0)) {
        snprintf(message, size, "the automata's heights are not finite: nothing to draw");
        return 1;
    }
    double scale = fmin(PX_PER_DIAMETER / s->cfg.diameter, fmin(MAX_EXTENT / lx, MAX_EXTENT / ly));
    double w = lx * scale, h = ly * scale;
    l->width = ceil(fmax(MIN_WIDTH, w + 2 * MARGIN));
    l->left = 0.5 * (l->width - w);
    l->right = l->left + w;
    l->top = TITLE_HEIGHT;
    l->bottom = l->top + h;
    l->legend_top = l->bottom + MARGIN;
    l->height = ceil(l->legend_top + LEGEND_ROWS * LEGEND_ROW + MARGIN);
    l->shift[0] = w;
    l->shift[1] = s->cell[1] * scale;
    l->periodic_y = s->periodic_y;
    l->radius = r * scale;
    l->rim_width = fmax(0.5, 0.2 * l->radius);
    l->disc = malloc(s->n * sizeof *l->disc);
    if (l->disc == NULL) {
        snprintf(message, size, "out of memory for %zu discs", s->n);
        return 1;
    }
    l->n = s->n;
    double top = top_plastic_strain(s);
    for (size_t i = 0; i < s->n; i++) {
        mca_disc *d = &l->disc[i];
        d->x = l->left + s->wrapped[2 * i] * scale;
        d->y = l->bottom - (s->wrapped[2 * i + 1] - ylo) * scale;
        shade(d->rgb, colour_of(s->body[i]), s->plastic_strain[i], s->cfg.breaking_strain, top);
        d->rim = s->breaks[i] > 0;
    }
    snprintf(l->title, sizeof l->title, "MCA domain at t = %.4g ns (step %" PRIu64 "), %zu automata",
             s->time * 1e9, s->step, s->n);
    legend(l, s, top);
    return 0;
}

int mca_layout_of(mca_layout *l, const qf_mca *mca, char *message, size_t size)
{
    memset(l, 0, sizeof *l);
    mca_state s;
    if (mca_state_load(&s, mca, message, size) != 0)
        return 1;
    int bad = mca_layout_make(l, &s, message, size);
    mca_state_free(&s);
    return bad;
}

void mca_layout_free(mca_layout *l)
{
    free(l->disc);
    l->disc = NULL;
    l->n = 0;
}

/* Where legend entry k goes: three rows of two columns under the frame. */
void mca_layout_legend_position(const mca_layout *l, size_t k, double *x, double *y)
{
    *x = 0.5 * l->width - LEGEND_COLUMN + (double)(k / LEGEND_ROWS) * LEGEND_COLUMN;
    *y = l->legend_top + (double)(k % LEGEND_ROWS) * LEGEND_ROW;
}
