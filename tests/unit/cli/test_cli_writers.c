/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The CLI's writers that other subcommands reuse: the JSON writer's exact output (commas,
 * nesting, escaping, NaN/Inf as null, %.17g round trip) and the SVG plot's log axes and
 * skipping of points a log axis cannot show. */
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
    assert_int_equal(cli_svg_write(path, &plot, msg, sizeof msg), 0);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    char *text = slurp(f);
    fclose(f);
    remove(path);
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_json_exact),
        cmocka_unit_test(test_svg_log_axes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
