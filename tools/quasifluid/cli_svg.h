/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A minimal SVG plot writer: one panel with axes, ticks, tick labels, axis labels, a title,
 * a legend, and several series drawn as lines and/or markers; optional log axes. Non-finite
 * points (and non-positive ones on a log axis) are skipped and break a line. Dense series
 * are thinned to what the picture can show: a line keeps the first, lowest, highest and last
 * of its points in each pixel column, and a marker that falls on pixels the series' earlier
 * markers already cover is left out.
 * Used for the chain's velocity-against-depth profile (Fig. 4 of the paper) and meant for
 * PSDs and wear profiles too.
 */
#ifndef QF_CLI_SVG_H
#define QF_CLI_SVG_H

#include <stddef.h>

/** Radius of a marker, px. */
#define CLI_SVG_MARKER_RADIUS 2.5

/** How a series is drawn (bitwise or). */
enum cli_svg_style { CLI_SVG_LINE = 1, CLI_SVG_MARKERS = 2 };

typedef struct cli_svg_series {
    const char *label;  /**< legend text (NULL: not in the legend) */
    const double *x;    /**< n abscissae */
    const double *y;    /**< n ordinates */
    size_t n;
    int style;          /**< ::cli_svg_style bits; 0 means line */
    const char *color;  /**< SVG colour, NULL for the palette's next one */
} cli_svg_series;

typedef struct cli_svg_plot {
    const char *title;
    const char *x_label;
    const char *y_label;
    int x_log;          /**< logarithmic x axis */
    int y_log;          /**< logarithmic y axis */
    const cli_svg_series *series;
    size_t series_count;
    double width;       /**< px, 0 = 640 */
    double height;      /**< px, 0 = 480 */
} cli_svg_plot;

/**
 * Writes the plot to `path`. Returns 0, or 1 after writing the reason into `message`
 * (of `size` bytes): cannot open, nothing finite to plot, write error.
 */
int cli_svg_write(const char *path, const cli_svg_plot *plot, char *message, size_t size);

#endif
