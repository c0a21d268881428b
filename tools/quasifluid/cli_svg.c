/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The SVG plot writer: data range -> nice ticks -> pixel transform -> paths and markers. */
#include "cli_svg.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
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

static void draw_series(FILE *f, const frame *fr, const cli_svg_series *s, const char *color)
{
    int style = s->style ? s->style : CLI_SVG_LINE;
    if (style & CLI_SVG_LINE) {
        fprintf(f, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" d=\"", color);
        int pen = 0;
        for (size_t i = 0; i < s->n; i++) {
            if (!usable(s->x[i], fr->x.log) || !usable(s->y[i], fr->y.log)) {
                pen = 0;
                continue;
            }
            fprintf(f, "%c%.2f %.2f ", pen ? 'L' : 'M', px(fr, s->x[i]), py(fr, s->y[i]));
            pen = 1;
        }
        fputs("\"/>\n", f);
    }
    if (style & CLI_SVG_MARKERS)
        for (size_t i = 0; i < s->n; i++)
            if (usable(s->x[i], fr->x.log) && usable(s->y[i], fr->y.log))
                fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"2.5\" fill=\"%s\"/>\n",
                        px(fr, s->x[i]), py(fr, s->y[i]), color);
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
    double ly = fr.top + 16;
    for (size_t k = 0; k < p->series_count; k++) {
        const cli_svg_series *s = &p->series[k];
        const char *color = s->color ? s->color : palette[k % (sizeof palette / sizeof *palette)];
        draw_series(f, &fr, s, color);
        if (s->label) {
            fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" "
                       "stroke-width=\"2\"/>\n<text x=\"%.2f\" y=\"%.2f\">",
                    fr.right - 170, ly - 4, fr.right - 150, ly - 4, color, fr.right - 144, ly);
            escape(f, s->label);
            fputs("</text>\n", f);
            ly += 16;
        }
    }
    fputs("</svg>\n", f);
    int bad = ferror(f);
    bad = fclose(f) != 0 || bad;
    if (bad) {
        snprintf(message, size, "writing '%s' failed", path);
        return 1;
    }
    return 0;
}
