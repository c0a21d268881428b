/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The CLI's writers that other subcommands reuse: the JSON writer's exact output (commas,
 * nesting, escaping, NaN/Inf as null, %.17g round trip) and the SVG plot's log axes,
 * skipping of points a log axis cannot show, decimation of dense series that loses no pixel,
 * and a legend that fits. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_json.h"
#include "cli_svg.h"
#include "qf_test.h"

/* Reads a whole stream into a NUL-terminated malloc'ed string. */
static char *slurp(FILE *f)
{
    long n = ftell(f);
    assert_true(n >= 0);
    rewind(f);
    char *text = calloc((size_t)n + 1, 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    return text;
}

/* Writes the plot to `path` and returns the file's text (the file removed). */
static char *plot_text(const cli_svg_plot *plot, const char *path)
{
    char msg[256] = "";
    assert_int_equal(cli_svg_write(path, plot, msg, sizeof msg), 0);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    char *text = slurp(f);
    fclose(f);
    remove(path);
    return text;
}

static void test_json_exact(void **state)
{
    (void)state;
    FILE *f = tmpfile();
    assert_non_null(f);
    cli_json j;
    cli_json_init(&j, f);
    cli_json_begin_object(&j, NULL);
    cli_json_number(&j, "a", 0.1);
    cli_json_number(&j, "nan", NAN);
    cli_json_number(&j, "inf", -HUGE_VAL);
    cli_json_string(&j, "s", "q\"b\\n\n\x01");
    cli_json_uint(&j, "u", 18446744073709551615ull);
    cli_json_begin_array(&j, "rows");
    cli_json_begin_object(&j, NULL);
    cli_json_bool(&j, "t", 1);
    cli_json_end_object(&j);
    cli_json_begin_object(&j, NULL);
    cli_json_end_object(&j);
    cli_json_end_array(&j);
    cli_json_begin_array(&j, "empty");
    cli_json_end_array(&j);
    cli_json_end_object(&j);
    char *text = slurp(f);
    const char *expected = "{\n"
                           "  \"a\": 0.10000000000000001,\n"
                           "  \"nan\": null,\n"
                           "  \"inf\": null,\n"
                           "  \"s\": \"q\\\"b\\\\n\\n\\u0001\",\n"
                           "  \"u\": 18446744073709551615,\n"
                           "  \"rows\": [\n"
                           "    {\n"
                           "      \"t\": true\n"
                           "    },\n"
                           "    {}\n"
                           "  ],\n"
                           "  \"empty\": []\n"
                           "}\n";
    assert_string_equal(text, expected);
    free(text);
    fclose(f);
}

static int count(const char *text, const char *what)
{
    int n = 0;
    for (const char *p = strstr(text, what); p; p = strstr(p + 1, what))
        n++;
    return n;
}

static void test_svg_log_axes(void **state)
{
    (void)state;
    /* A power law over three decades, with points a log axis cannot show mixed in. */
    double x[] = {1, 10, 100, 1000, 0, -1, NAN};
    double y[] = {1e-3, 1e-2, 1e-1, 1, 5, 5, 5};
    cli_svg_series s = {"psd", x, y, 7, CLI_SVG_LINE | CLI_SVG_MARKERS, NULL};
    cli_svg_plot plot = {"t<&>", "q", "C", 1, 1, &s, 1, 0, 0};
    char path[] = "test_cli_writers.svg";
    char msg[256] = "";
    char *text = plot_text(&plot, path);
    assert_int_equal(count(text, "<circle"), 4); /* the 3 unusable points are skipped */
    assert_non_null(strstr(text, ">1000</text>"));  /* decade ticks on x: 1 ... 1000 */
    assert_non_null(strstr(text, ">0.001</text>")); /* and on y: 0.001 ... 1 */
    assert_null(strstr(text, "nan"));
    assert_non_null(strstr(text, "t&lt;&amp;&gt;")); /* the title is escaped */
    free(text);

    /* Nothing plottable is an error with a message, and no file. */
    double bad[] = {-1, 0};
    cli_svg_series b = {NULL, bad, bad, 2, 0, NULL};
    cli_svg_plot p2 = {NULL, NULL, NULL, 1, 0, &b, 1, 0, 0};
    assert_int_equal(cli_svg_write(path, &p2, msg, sizeof msg), 1);
    assert_non_null(strstr(msg, "nothing finite"));
    assert_null(fopen(path, "r"));
}

/* The numbers after `key="` in each occurrence of it, in order, into out[] (at most max). */
static size_t attributes(const char *text, const char *key, double *out, size_t max)
{
    size_t n = 0;
    for (const char *p = strstr(text, key); p && n < max; p = strstr(p + 1, key))
        out[n++] = strtod(p + strlen(key), NULL);
    return n;
}

/* The plot area of a 640 x 480 picture whose axes end on the data's own range (x in [0, 100],
 * y in [0, 1]: round numbers, so the ticks add no margin): x 80..620 px, y 420..40 px. */
static double pixel_x(double x) { return 80 + x / 100 * 540; }
static double pixel_y(double y) { return 420 - y * 380; }

static void test_svg_dense_series_decimated(void **state)
{
    (void)state;
    /* 65 536 noisy points: far more than the 540 pixel columns can show. */
    enum { N = 65536 };
    double *x = malloc(N * sizeof *x), *y = malloc(N * sizeof *y);
    assert_non_null(x);
    assert_non_null(y);
    unsigned long long seed = 12345;
    for (size_t i = 0; i < N; i++) {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        x[i] = 100.0 * (double)i / (N - 1);
        y[i] = 0.5 + 0.4 * sin(x[i] / 7) + 0.1 * ((double)(seed >> 11) / 9007199254740992.0 - 0.5);
    }
    y[0] = 0;
    y[N - 1] = 1;
    cli_svg_series s[2] = {{"line", x, y, N, CLI_SVG_LINE, NULL},
                           {"markers", x, y, N, CLI_SVG_MARKERS, NULL}};
    cli_svg_plot plot = {"dense", "x", "y", 0, 0, s, 2, 0, 0};
    char *text = plot_text(&plot, "test_cli_writers_dense.svg");
    /* Small: a few points per column for the line, a marker per pixel at most. */
    assert_true(strlen(text) < 200000); /* undecimated: about 4 MB */

    /* The line: within every pixel column it reaches the lowest and the highest point. */
    const char *d = strstr(text, " d=\"");
    assert_non_null(d);
    double *lo = malloc(640 * sizeof *lo), *hi = malloc(640 * sizeof *hi);
    assert_non_null(lo);
    assert_non_null(hi);
    for (int c = 0; c < 640; c++) {
        lo[c] = HUGE_VAL;
        hi[c] = -HUGE_VAL;
    }
    size_t drawn = 0;
    for (const char *p = d + 4; *p == 'M' || *p == 'L'; drawn++) {
        char *end;
        double px = strtod(p + 1, &end), py = strtod(end, &end);
        int c = (int)floor(px);
        assert_true(c >= 0 && c < 640);
        lo[c] = fmin(lo[c], py);
        hi[c] = fmax(hi[c], py);
        p = end + 1;
    }
    assert_true(drawn <= 4 * 541);
    for (size_t i = 0; i < N; i++) {
        int c = (int)floor(round(pixel_x(x[i]) * 100) / 100);
        double py = round(pixel_y(y[i]) * 100) / 100;
        assert_true(py >= lo[c] - 0.01 && py <= hi[c] + 0.01);
    }

    /* The markers: every pixel that some point's marker would paint, a drawn marker paints
     * (a pixel is painted when its centre lies in the disc). */
    static double cx[N], cy[N];
    size_t markers = attributes(text, "cx=\"", cx, N);
    assert_int_equal(attributes(text, "cy=\"", cy, N), markers);
    assert_true(markers > 540 && markers < N / 4);
    unsigned char *hit = calloc(640 * 480, 1);
    assert_non_null(hit);
    const double r = CLI_SVG_MARKER_RADIUS;
    for (size_t k = 0; k < markers; k++)
        for (int j = (int)(cy[k] - r) - 1; j <= (int)(cy[k] + r) + 1; j++)
            for (int i = (int)(cx[k] - r) - 1; i <= (int)(cx[k] + r) + 1; i++)
                if (hypot(i + 0.5 - cx[k], j + 0.5 - cy[k]) <= r)
                    hit[j * 640 + i] = 1;
    for (size_t n = 0; n < N; n++) {
        double mx = round(pixel_x(x[n]) * 100) / 100, my = round(pixel_y(y[n]) * 100) / 100;
        for (int j = (int)(my - r) - 1; j <= (int)(my + r) + 1; j++)
            for (int i = (int)(mx - r) - 1; i <= (int)(mx + r) + 1; i++)
                if (hypot(i + 0.5 - mx, j + 0.5 - my) <= r - 1e-9)
                    assert_true(hit[j * 640 + i]);
    }
    free(hit);
    free(lo);
    free(hi);
    free(text);
    free(x);
    free(y);
}

/* The legend's box holds its longest label inside the picture. */
static void test_svg_legend_fits(void **state)
{
    (void)state;
    double x[] = {0, 1}, y[] = {0, 1};
    cli_svg_series s[2] = {{"mean velocity of sheet n (window-averaged)", x, y, 2, 0, NULL},
                           {"b", x, y, 2, 0, NULL}};
    cli_svg_plot plot = {"t", "x", "y", 0, 0, s, 2, 0, 0};
    char *text = plot_text(&plot, "test_cli_writers_legend.svg");
    const char *box = strstr(text, "fill-opacity");
    assert_non_null(box);
    const char *rect = box;
    while (rect > text && strncmp(rect, "<rect", 5) != 0)
        rect--;
    double bx = 0, bw = 0;
    assert_int_equal(attributes(rect, "x=\"", &bx, 1), 1);
    assert_int_equal(attributes(rect, "width=\"", &bw, 1), 1);
    assert_true(bx >= 80 && bx + bw <= 620); /* inside the plot area */
    const char *label = strstr(box, ">mean velocity");
    assert_non_null(label);
    const char *t = label;
    while (strncmp(t, "<text", 5) != 0)
        t--;
    double tx = 0;
    assert_int_equal(attributes(t, "x=\"", &tx, 1), 1);
    /* 7.2 px a glyph bounds sans-serif at 12 px */
    assert_true(tx + 7.2 * (double)strlen(s[0].label) <= bx + bw);
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_json_exact),
        cmocka_unit_test(test_svg_log_axes),
        cmocka_unit_test(test_svg_dense_series_decimated),
        cmocka_unit_test(test_svg_legend_fits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
