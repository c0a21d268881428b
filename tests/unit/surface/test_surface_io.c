/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Plain-text profiles and maps: round trip through a file, strict parsing with the line
 * number in the message, and a seeded, bounded fuzz over random and mutated bytes (no crash,
 * no leak under the sanitizers; either a clean parse or QF_ERR_FORMAT with an empty result).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_status parse(const char *text, int dim, qf_surface_data *d, char *msg, size_t size)
{
    memset(d, 0, sizeof *d);
    d->struct_size = sizeof *d;
    return qf_surface_parse_text(text, strlen(text), dim, d, msg, size);
}

static void test_round_trip(void **state)
{
    (void)state;
    for (int dim = 1; dim <= 2; dim++) {
        qf_surface_config cfg;
        qf_surface_config_init(&cfg);
        qf_surface_config_set(&cfg, "dimension", dim);
        qf_surface_config_set(&cfg, "points", dim == 1 ? 512 : 32);
        qf_surface_config_set(&cfg, "length", 3e-6);
        qf_surface *s = NULL;
        char msg[QF_ERROR_MESSAGE_SIZE];
        assert_status(qf_surface_create(&cfg, &s, msg, sizeof msg), QF_OK, msg);
        char path[64];
        snprintf(path, sizeof path, "test_surface_io_%d.txt", dim);
        assert_status(qf_surface_write_file(s, path), QF_OK, qf_surface_last_error(s));
        qf_surface_data d = {.struct_size = sizeof d};
        assert_status(qf_surface_read_file(path, dim, &d, msg, sizeof msg), QF_OK, msg);
        size_t count;
        qf_surface_copy_heights(s, NULL, 0, &count);
        double *z = malloc(count * sizeof *z);
        qf_surface_copy_heights(s, z, count, &count);
        assert_int_equal(d.nx * d.ny, count);
        assert_memory_equal(z, d.heights, count * sizeof *z);
        assert_close(d.length_x, 3e-6, 0, 1e-12);
        if (dim == 2)
            assert_close(d.length_y, 3e-6, 0, 1e-12);
        /* the data go back into a handle */
        assert_status(qf_surface_set_heights(s, d.heights, d.nx * d.ny), QF_OK, "set");
        qf_surface_data_free(&d);
        assert_null(d.heights);
        free(z);
        remove(path);
        qf_surface_destroy(s);
    }
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_surface_data d = {.struct_size = sizeof d};
    assert_status(qf_surface_read_file("/nonexistent/dir/x.txt", 1, &d, msg, sizeof msg),
                  QF_ERR_IO, msg);
}

static void test_malformed(void **state)
{
    (void)state;
    struct {
        const char *text;
        int dim;
        size_t line; /* line named in the message; 0 = no line number */
    } cases[] = {
        {"0 1\n1 2\n2 x\n", 1, 3},
        {"0 1\n1 2 3\n", 1, 2},
        {"0 1\n1\n", 1, 2},
        {"# c\n0 1\n1 nan\n", 1, 3},
        {"0 1\n1 inf\n", 1, 2},
        {"0 1\n1 1e999\n", 1, 2},
        {"0 1\n1 0x1p3junk\n", 1, 2},
        {"0 1\n2 1\n3 1\n", 1, 0},     /* non-uniform x */
        {"0 1\n0 1\n", 1, 0},          /* x not increasing */
        {"0 1\n", 1, 0},               /* one point */
        {"", 1, 0},                    /* empty */
        {"1 2 3\n4 5\n", 2, 2},        /* ragged rows */
        {"# length_x=1 length_y=\n1 2\n3 4\n", 2, 1},
        {"# length_x=-1 length_y=1\n1 2\n3 4\n", 2, 1},
        {"1 2\n3 4\n5 6,\n", 2, 3},
        {"0 1\n1 2\n2 3" "\x01" "\n", 1, 3},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        qf_surface_data d;
        char msg[QF_ERROR_MESSAGE_SIZE];
        qf_status st = parse(cases[i].text, cases[i].dim, &d, msg, sizeof msg);
        if (st != QF_ERR_FORMAT)
            print_error("case %zu: '%s'\n", i, cases[i].text);
        assert_status(st, QF_ERR_FORMAT, msg);
        assert_null(d.heights);
        if (cases[i].line) {
            char want[32];
            snprintf(want, sizeof want, "line %zu", cases[i].line);
            if (strstr(msg, want) == NULL)
                print_error("case %zu: message '%s' lacks '%s'\n", i, msg, want);
            assert_non_null(strstr(msg, want));
        }
    }
    /* an embedded NUL byte */
    const char nul[] = "0 1\n1\0 2\n";
    qf_surface_data d = {.struct_size = sizeof d};
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_parse_text(nul, sizeof nul - 1, 1, &d, msg, sizeof msg),
                  QF_ERR_FORMAT, msg);
    assert_non_null(strstr(msg, "line 2"));
    /* good text with comments, blank lines, CRLF and tabs */
    assert_status(parse("# profile\r\n\r\n0\t1e-9\r\n1e-9 -2e-9\r\n  2e-9   3e-9  \r\n3e-9 0\n",
                        1, &d, msg, sizeof msg),
                  QF_OK, msg);
    assert_int_equal(d.nx, 4);
    assert_close(d.length_x, 4e-9, 0, 1e-12);
    assert_close(d.heights[1], -2e-9, 0, 0);
    qf_surface_data_free(&d);
    assert_status(parse("1 2 3 4\n5 6 7 8\n", 2, &d, msg, sizeof msg), QF_OK, msg);
    assert_int_equal(d.nx, 4);
    assert_int_equal(d.ny, 2);
    assert_true(isnan(d.length_x));
    qf_surface_data_free(&d);
    assert_status(parse("1 2\n", 3, &d, msg, sizeof msg), QF_ERR_OUT_OF_RANGE, msg);
}

/* Numbers the reader must keep (subnormals), refuse with the right reason (underflow to 0,
 * overflow), and lengths that would overflow. */
static void test_extreme_numbers(void **state)
{
    (void)state;
    qf_surface_data d;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(parse("0 4e-320\n1 -4e-320\n", 1, &d, msg, sizeof msg), QF_OK, msg);
    assert_true(d.heights[0] == 4e-320 && d.heights[1] == -4e-320);
    qf_surface_data_free(&d);
    assert_status(parse("0 1\n1 1e-400\n", 1, &d, msg, sizeof msg), QF_ERR_FORMAT, msg);
    assert_non_null(strstr(msg, "underflows"));
    assert_status(parse("0 1\n1 1e400\n", 1, &d, msg, sizeof msg), QF_ERR_FORMAT, msg);
    assert_non_null(strstr(msg, "overflows"));
    assert_status(parse("0 1\n1 nan\n", 1, &d, msg, sizeof msg), QF_ERR_FORMAT, msg);
    assert_non_null(strstr(msg, "not a finite number"));
    /* x from 0 to 1.5e308 in 3 points: the spacing 7.5e307 is finite, the periodic length
     * 3 x 7.5e307 is not */
    assert_status(parse("0 1\n7.5e307 2\n1.5e308 3\n", 1, &d, msg, sizeof msg), QF_ERR_FORMAT,
                  msg);
    assert_non_null(strstr(msg, "overflows"));
    assert_null(d.heights);
    /* x across the whole range: the spacing is computed without overflow */
    assert_status(parse("-8e307 1\n0 2\n8e307 3\n", 1, &d, msg, sizeof msg), QF_ERR_FORMAT,
                  msg);
    assert_non_null(strstr(msg, "overflows"));
    assert_status(parse("-8e307 1\n-4e307 2\n0 3\n4e307 4\n", 1, &d, msg, sizeof msg), QF_OK,
                  msg);
    assert_close(d.length_x, 1.6e308, 0, 1e-15); /* 4 x 4e307 */
    qf_surface_data_free(&d);
}

/* A file is streamed: an endless binary input is refused at its first chunk, and a file of
 * endless data lines at the point limit, not after buffering it. */
static void test_read_file_refuses_early(void **state)
{
    (void)state;
    qf_surface_data d = {.struct_size = sizeof d};
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_read_file("/dev/zero", 1, &d, msg, sizeof msg), QF_ERR_FORMAT,
                  msg);
    assert_non_null(strstr(msg, "NUL byte"));
    assert_null(d.heights);
    const char *path = "qf_test_surface_io_long_line.txt";
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs("0 1\n1 2\n# ", f);
    static char xs[1 << 16];
    memset(xs, 'x', sizeof xs);
    for (int i = 0; i < 65; i++) /* a comment line of 4 MiB + 64 KiB */
        fwrite(xs, 1, sizeof xs, f);
    fclose(f);
    assert_status(qf_surface_read_file(path, 1, &d, msg, sizeof msg), QF_ERR_FORMAT, msg);
    assert_non_null(strstr(msg, "line 3: longer than 4 MiB"));
    /* the same rules as the text parser: a file without a final newline, CRLF */
    f = fopen(path, "wb");
    fputs("# profile\r\n0 1\r\n1 2\r\n2 3", f);
    fclose(f);
    assert_status(qf_surface_read_file(path, 1, &d, msg, sizeof msg), QF_OK, msg);
    assert_int_equal(d.nx, 3);
    assert_close(d.heights[2], 3, 0, 0);
    qf_surface_data_free(&d);
    remove(path);
}

/* Seeded xorshift: the fuzz is reproducible and needs no library generator. */
static uint64_t next(uint64_t *x)
{
    *x ^= *x << 13;
    *x ^= *x >> 7;
    *x ^= *x << 17;
    return *x;
}

static void test_fuzz(void **state)
{
    (void)state;
    static const char alphabet[] = "0123456789 .-+eE\n\t#xnaif,\r";
    uint64_t seed = 0x9e3779b97f4a7c15u;
    char buf[512];
    int ok = 0, format = 0;
    for (int iter = 0; iter < 20000; iter++) {
        size_t len = next(&seed) % sizeof buf;
        int mode = (int)(next(&seed) % 4);
        for (size_t i = 0; i < len; i++) {
            uint64_t r = next(&seed);
            buf[i] = mode == 0 ? (char)(r & 0xff)
                               : alphabet[r % (sizeof alphabet - 1)];
        }
        if (mode == 2 && len > 8) /* a valid header and then noise */
            memcpy(buf, "# length_x=1", 12 < len ? 12 : len);
        if (mode == 3) { /* valid text with a few mutated bytes */
            static const char valid[] = "# length_x=1 length_y=2\n0 1.5\n1 -2e-9\n2 3\n3 4\n";
            len = sizeof valid - 1;
            memcpy(buf, valid, len);
            int flips = (int)(next(&seed) % 3);
            for (int f = 0; f < flips; f++)
                buf[next(&seed) % len] = (char)(next(&seed) & 0xff);
        }
        for (int dim = 1; dim <= 2; dim++) {
            qf_surface_data d = {.struct_size = sizeof d};
            char msg[QF_ERROR_MESSAGE_SIZE];
            qf_status st = qf_surface_parse_text(buf, len, dim, &d, msg, sizeof msg);
            assert_true(st == QF_OK || st == QF_ERR_FORMAT);
            if (st == QF_OK) {
                ok++;
                assert_non_null(d.heights);
                for (size_t i = 0; i < d.nx * d.ny; i++)
                    assert_true(isfinite(d.heights[i]));
                qf_surface_data_free(&d);
            } else {
                format++;
                assert_null(d.heights);
                assert_true(strlen(msg) > 0);
            }
        }
    }
    printf("# fuzz: 20000 inputs x 2 dimensions: %d parsed, %d QF_ERR_FORMAT\n", ok, format);
    assert_true(ok > 0 && format > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_malformed),
        cmocka_unit_test(test_fuzz),
        cmocka_unit_test(test_extreme_numbers),
        cmocka_unit_test(test_read_file_refuses_early),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
