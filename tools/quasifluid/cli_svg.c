/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The SVG plot writer: data range -> nice ticks -> pixel transform -> paths and markers. */
#include "cli_svg.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                      "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

typedef struct axis {
    int log;
    double lo, hi;  /* in transformed units (log10 for log axes) */
    double step;    /* tick spacing in transformed units */
} axis;

static int usable(double v, int log) { return isfinite(v) && (!log || v > 0); }
static double tr(double v, int log) { return log ? log10(v) : v; }

/* Spacing 1, 2 or 5 x 10^k giving about `target` intervals over `span`. */
static double nice_step(double span, double target)
{
    double raw = span / target;
    double mag = pow(10.0, floor(log10(raw)));
    double f = raw / mag;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

static void finish_axis(axis *a, double lo, double hi)
{
    if (!(hi > lo)) {
        double pad = a->log ? 0.5 : (lo != 0 ? fabs(lo) * 0.1 : 1.0);
        lo -= pad;
        hi += pad;
    }
    if (a->log) {
        a->lo = floor(lo);
        a->hi = ceil(hi);
        if (a->hi == a->lo)
            a->hi = a->lo + 1;
        a->step = a->hi - a->lo > 10 ? ceil((a->hi - a->lo) / 10) : 1;
    } else {
        a->step = nice_step(hi - lo, 6);
        a->lo = floor(lo / a->step) * a->step;
        a->hi = ceil(hi / a->step) * a->step;
    }
}

static void escape(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '&': fputs("&amp;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc(*s, f);
        }
    }
}

static void tick_label(char *buffer, size_t size, double v, const axis *a)
{
    if (a->log)
        snprintf(buffer, size, "%g", pow(10.0, v));
    else
        snprintf(buffer, size, "%g", fabs(v) < a->step * 1e-9 ? 0.0 : v);
}

typedef struct frame {
    double left, right, top, bottom;
    axis x, y;
} frame;

static double px(const frame *fr, double v)
{
    return fr->left + (tr(v, fr->x.log) - fr->x.lo) / (fr->x.hi - fr->x.lo) *
                          (fr->right - fr->left);
}

static double py(const frame *fr, double v)
{
    return fr->bottom - (tr(v, fr->y.log) - fr->y.lo) / (fr->y.hi - fr->y.lo) *
                            (fr->bottom - fr->top);
}

static void draw_axes(FILE *f, const frame *fr, const cli_svg_plot *p)
{
    fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" "
               "stroke=\"black\"/>\n",
            fr->left, fr->top, fr->right - fr->left, fr->bottom - fr->top);
    char label[64];
    int n = (int)floor((fr->x.hi - fr->x.lo) / fr->x.step + 0.5);
    for (int i = 0; i <= n; i++) {
        double t = fr->x.lo + i * fr->x.step;
        double x = fr->left + (t - fr->x.lo) / (fr->x.hi - fr->x.lo) * (fr->right - fr->left);
        tick_label(label, sizeof label, t, &fr->x);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"black\"/>\n",
                x, fr->bottom, x, fr->bottom + 5);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%s</text>\n", x,
                fr->bottom + 18, label);
    }
    n = (int)floor((fr->y.hi - fr->y.lo) / fr->y.step + 0.5);
    for (int i = 0; i <= n; i++) {
        double t = fr->y.lo + i * fr->y.step;
        double y = fr->bottom - (t - fr->y.lo) / (fr->y.hi - fr->y.lo) * (fr->bottom - fr->top);
        tick_label(label, sizeof label, t, &fr->y);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"black\"/>\n",
                fr->left - 5, y, fr->left, y);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%s</text>\n", fr->left - 8,
                y + 4, label);
    }
    double cx = (fr->left + fr->right) / 2, cy = (fr->top + fr->bottom) / 2;
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">", cx, fr->bottom + 40);
    escape(f, p->x_label);
    fprintf(f, "</text>\n<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" "
               "transform=\"rotate(-90 %.2f %.2f)\">",
            fr->left - 55, cy, fr->left - 55, cy);
    escape(f, p->y_label);
    fprintf(f, "</text>\n<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" "
               "font-weight=\"bold\">",
            cx, fr->top - 12);
    escape(f, p->title);
    fputs("</text>\n", f);
}

/* A line point per pixel column is all the eye can see: of a run of points that fall in the
 * same column, the first, the lowest, the highest and the last draw the same pixels as all of
 * them (the line is continuous through the column), so only those four are written. */
typedef struct column {
    long index; /* pixel column of the run */
    double first[2], low[2], high[2], last[2];
    size_t count;
} column;

static void emit(FILE *f, int *pen, const double p[2])
{
    fprintf(f, "%c%.2f %.2f ", *pen ? 'L' : 'M', p[0], p[1]);
    *pen = 1;
}

static void flush_column(FILE *f, column *c, int *pen)
{
    if (c->count == 0)
        return;
    emit(f, pen, c->first);
    /* the extremes left to right: within one pixel column either order paints the same */
    int low_first = c->low[0] <= c->high[0];
    const double *a = low_first ? c->low : c->high, *b = low_first ? c->high : c->low;
    if (c->count > 2) {
        emit(f, pen, a);
        emit(f, pen, b);
    }
    if (c->count > 1)
        emit(f, pen, c->last);
    c->count = 0;
}

static void add_to_column(FILE *f, column *c, int *pen, double x, double y)
{
    long index = (long)floor(x);
    if (c->count > 0 && index != c->index)
        flush_column(f, c, pen);
    double p[2] = {x, y};
    if (c->count == 0) {
        c->index = index;
        memcpy(c->first, p, sizeof p);
        memcpy(c->low, p, sizeof p);
        memcpy(c->high, p, sizeof p);
    }
    /* SVG y grows downwards: the highest point has the smallest y */
    if (y > c->low[1])
        memcpy(c->low, p, sizeof p);
    if (y < c->high[1])
        memcpy(c->high, p, sizeof p);
    memcpy(c->last, p, sizeof p);
    c->count++;
}

static void draw_line(FILE *f, const frame *fr, const cli_svg_series *s, const char *color)
{
    fprintf(f, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" d=\"", color);
    int pen = 0;
    column c = {.count = 0};
    for (size_t i = 0; i < s->n; i++) {
        if (!usable(s->x[i], fr->x.log) || !usable(s->y[i], fr->y.log)) {
            flush_column(f, &c, &pen);
            pen = 0;
            continue;
        }
        /* columns of the positions as written (2 decimals) */
        add_to_column(f, &c, &pen, round(px(fr, s->x[i]) * 100) / 100,
                      round(py(fr, s->y[i]) * 100) / 100);
    }
    flush_column(f, &c, &pen);
    fputs("\"/>\n", f);
}

/* The most pixels a marker disc can touch: its bounding square, one pixel wider each way. */
#define DISC_MAX_PIXELS 64

/* The pixels (indices into a w x h picture) whose centres lie inside the marker disc at
 * (x, y): the pixels a renderer paints. Returns their count. */
static size_t disc_pixels(size_t w, size_t h, double x, double y, size_t *out)
{
    const double r = CLI_SVG_MARKER_RADIUS;
    size_t n = 0;
    for (long j = (long)floor(y - r); j <= (long)floor(y + r); j++)
        for (long i = (long)floor(x - r); i <= (long)floor(x + r); i++) {
            double dx = (double)i + 0.5 - x, dy = (double)j + 0.5 - y;
            if (i >= 0 && j >= 0 && (size_t)i < w && (size_t)j < h && dx * dx + dy * dy <= r * r &&
                n < DISC_MAX_PIXELS)
                out[n++] = (size_t)j * w + (size_t)i;
        }
    return n;
}

/* Where marker i of the series is drawn, rounded as written; 0 if it is not drawn. */
static int marker_at(const frame *fr, const cli_svg_series *s, size_t i, double *x, double *y)
{
    if (!usable(s->x[i], fr->x.log) || !usable(s->y[i], fr->y.log))
        return 0;
    *x = round(px(fr, s->x[i]) * 100) / 100;
    *y = round(py(fr, s->y[i]) * 100) / 100;
    return 1;
}

/* Markers of one colour paint the union of their discs; a marker whose every pixel another
 * drawn marker paints too changes nothing the eye can see. Each pixel counts the discs on it,
 * and a marker whose pixels all count two or more is left out (its counts removed), so a
 * dense cloud costs about its outline, not its point count, and paints the same pixels.
 * Returns the flags of the markers to draw (NULL without memory: draw them all). */
static unsigned char *needed_markers(const frame *fr, const cli_svg_series *s, size_t w,
                                     size_t h)
{
    uint32_t *count = calloc(w * h, sizeof *count);
    unsigned char *keep = malloc(s->n ? s->n : 1);
    if (count == NULL || keep == NULL) {
        free(count);
        free(keep);
        return NULL;
    }
    size_t pixels[DISC_MAX_PIXELS];
    double x, y;
    for (size_t i = 0; i < s->n; i++) {
        keep[i] = (unsigned char)marker_at(fr, s, i, &x, &y);
        if (keep[i])
            for (size_t k = 0, n = disc_pixels(w, h, x, y, pixels); k < n; k++)
                count[pixels[k]]++;
    }
    for (size_t i = 0; i < s->n; i++) {
        if (!keep[i])
            continue;
        marker_at(fr, s, i, &x, &y);
        size_t n = disc_pixels(w, h, x, y, pixels), k = 0;
        while (k < n && count[pixels[k]] >= 2)
            k++;
        if (k < n)
            continue; /* the only marker on one of its pixels */
        for (k = 0; k < n; k++)
            count[pixels[k]]--;
        keep[i] = 0;
    }
    free(count);
    return keep;
}

static void draw_markers(FILE *f, const frame *fr, const cli_svg_series *s, const char *color,
                         size_t width, size_t height)
{
    unsigned char *keep = needed_markers(fr, s, width, height);
    double x, y;
    for (size_t i = 0; i < s->n; i++)
        if ((keep == NULL || keep[i]) && marker_at(fr, s, i, &x, &y))
            fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%g\" fill=\"%s\"/>\n", x, y,
                    CLI_SVG_MARKER_RADIUS, color);
    free(keep);
}

static void draw_series(FILE *f, const frame *fr, const cli_svg_series *s, const char *color,
                        size_t width, size_t height)
{
    int style = s->style ? s->style : CLI_SVG_LINE;
    if (style & CLI_SVG_LINE)
        draw_line(f, fr, s, color);
    if (style & CLI_SVG_MARKERS)
        draw_markers(f, fr, s, color, width, height);
}

static const char *series_color(const cli_svg_plot *p, size_t k)
{
    const char *color = p->series[k].color;
    return color ? color : palette[k % (sizeof palette / sizeof *palette)];
}

/* Width of a label in px at font-size 12: sans-serif glyphs average about 0.6 em, so 7.2 px
 * a character is a safe upper estimate for the box that has to hold it. */
static double label_width(const char *text) { return 7.2 * (double)strlen(text); }

/* The legend in a white box in the top right corner of the plot area, as wide as its longest
 * label, so that no label runs past the frame (or the picture's edge). */
static void draw_legend(FILE *f, const frame *fr, const cli_svg_plot *p)
{
    double text_width = 0;
    size_t rows = 0;
    for (size_t k = 0; k < p->series_count; k++)
        if (p->series[k].label) {
            text_width = fmax(text_width, label_width(p->series[k].label));
            rows++;
        }
    if (rows == 0)
        return;
    const double pad = 6, swatch = 20, gap = 6, row_height = 16;
    double box_width = pad + swatch + gap + text_width + pad;
    double x0 = fmax(fr->left + 1, fr->right - 4 - box_width), y0 = fr->top + 4;
    fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"white\" "
               "fill-opacity=\"0.85\" stroke=\"#999\"/>\n",
            x0, y0, box_width, pad + row_height * (double)rows);
    double y = y0 + pad + 10;
    for (size_t k = 0; k < p->series_count; k++) {
        const cli_svg_series *s = &p->series[k];
        if (!s->label)
            continue;
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" "
                   "stroke-width=\"2\"/>\n<text x=\"%.2f\" y=\"%.2f\">",
                x0 + pad, y - 4, x0 + pad + swatch, y - 4, series_color(p, k),
                x0 + pad + swatch + gap, y);
        escape(f, s->label);
        fputs("</text>\n", f);
        y += row_height;
    }
}

static int data_range(const cli_svg_plot *p, frame *fr)
{
    double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
    for (size_t k = 0; k < p->series_count; k++) {
        const cli_svg_series *s = &p->series[k];
        for (size_t i = 0; i < s->n; i++) {
            if (!usable(s->x[i], p->x_log) || !usable(s->y[i], p->y_log))
                continue;
            double x = tr(s->x[i], p->x_log), y = tr(s->y[i], p->y_log);
            xlo = fmin(xlo, x);
            xhi = fmax(xhi, x);
            ylo = fmin(ylo, y);
            yhi = fmax(yhi, y);
        }
    }
    if (!(xlo <= xhi))
        return 0;
    fr->x.log = p->x_log;
    fr->y.log = p->y_log;
    finish_axis(&fr->x, xlo, xhi);
    finish_axis(&fr->y, ylo, yhi);
    return 1;
}

int cli_svg_write(const char *path, const cli_svg_plot *p, char *message, size_t size)
{
    frame fr;
    if (!data_range(p, &fr)) {
        snprintf(message, size, "nothing finite to plot in '%s'", path);
        return 1;
    }
    double w = p->width > 0 ? p->width : 640, h = p->height > 0 ? p->height : 480;
    fr.left = 80;
    fr.right = w - 20;
    fr.top = 40;
    fr.bottom = h - 60;
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        snprintf(message, size, "cannot write '%s': %s", path, strerror(errno));
        return 1;
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
               "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"12\">\n"
               "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
            w, h, w, h);
    draw_axes(f, &fr, p);
    for (size_t k = 0; k < p->series_count; k++)
        draw_series(f, &fr, &p->series[k], series_color(p, k), (size_t)w, (size_t)h);
    draw_legend(f, &fr, p);
    fputs("</svg>\n", f);
    int bad = ferror(f);
    bad = fclose(f) != 0 || bad;
    if (bad) {
        snprintf(message, size, "writing '%s' failed", path);
        return 1;
    }
    return 0;
}
