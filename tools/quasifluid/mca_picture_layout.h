/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The picture of the domain as shapes in pixels, shared by its SVG and PNG renderers so that
 * the two show the same: the canvas, the frame of the periodic cell, one disc per automaton
 * (centre, radius, colour, rim), the title and the legend.
 */
#ifndef QF_CLI_MCA_PICTURE_LAYOUT_H
#define QF_CLI_MCA_PICTURE_LAYOUT_H

#include <stddef.h>

#include "mca_snapshot_state.h"

typedef struct mca_disc {
    double x, y;      /**< centre, px (y down) */
    double rgb[3];    /**< fill, 0..1 */
    int rim;          /**< 1: one of its pairs broke (black rim) */
} mca_disc;

typedef struct mca_legend_entry {
    double rgb[3];    /**< swatch */
    int rim;          /**< swatch with the rim */
    const char *text;
} mca_legend_entry;

#define MCA_LEGEND_ENTRIES 6

typedef struct mca_layout {
    double width, height;        /**< canvas, px */
    double left, top, right, bottom; /**< the frame the discs are clipped to, px */
    double shift[2];             /**< cell lengths in px: the copies across the seams */
    int periodic_y;              /**< copies across the y seam too */
    double radius;               /**< disc radius, px */
    double rim_width;            /**< px */
    size_t n;
    mca_disc *disc;
    char title[160];
    mca_legend_entry legend[MCA_LEGEND_ENTRIES];
    char plastic_text[96];       /**< storage of the plastic-strain legend text */
    double legend_top;           /**< y of the legend's first row, px */
} mca_layout;

/** Lays out the state. 0, or 1 with the reason in `message`. */
int mca_layout_make(mca_layout *l, const mca_state *s, char *message, size_t size);
/** Copies the domain's state and lays it out (the state is not kept). 0, or 1 with the reason. */
int mca_layout_of(mca_layout *l, const qf_mca *mca, char *message, size_t size);
void mca_layout_free(mca_layout *l);
/** Top left corner of legend entry k's row (a 12 px swatch, then its text), px. */
void mca_layout_legend_position(const mca_layout *l, size_t k, double *x, double *y);

#endif
