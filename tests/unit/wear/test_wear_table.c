/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The text form of the gas-pressure table: every separator the format accepts gives the same
 * table; every malformed input (nothing in it, a third or empty field, a non-finite or
 * unrepresentable number, a control byte, a second header, angles out of order) is refused
 * with QF_ERR_FORMAT naming the line and the old table is kept; comments of any length stay
 * comments; a file that is binary, endless or too large is refused without reading it whole.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define PI 3.14159265358979323846

static qf_wear *make(void)
{
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
    return w;
}

static double gas_at(qf_wear *w, double angle)
{
    qf_wear_engine_point pt = {.struct_size = sizeof pt};
    assert_int_equal(qf_wear_engine_at(w, angle, &pt), QF_OK);
    return pt.gas_pressure;
}

static void parse_ok(qf_wear *w, const char *text)
{
    assert_status(qf_wear_parse_pressure_table(w, text, strlen(text)), QF_OK,
                  qf_wear_last_error(w));
}

static void test_accepted_forms(void **state)
{
    (void)state;
    qf_wear *w = make();
    const char *forms[] = {
        "0,0\n360,2e6\n720,0\n",
        "crank_angle_deg,gas_pressure_pa\n0,0\n360,2e6\n720,0",      /* no final newline */
        "# comment\n\n  # indented comment\nangle;Pa\r\n0;0\r\n360;2e6\r\n720;0\r\n",
        "0 0\n360\t2e6\n   720    0   \n",                            /* blanks alone */
        "0 , 0\n360 ;2e6\n720; 0\n",                                  /* blanks around */
        "0x0,0\n3.6e2,2000000\n720.000,0.0e0\n",                      /* any strtod number */
    };
    for (size_t i = 0; i < sizeof forms / sizeof forms[0]; i++) {
        assert_int_equal(qf_wear_set_pressure_table(w, NULL, NULL, 0), QF_OK); /* built-in */
        parse_ok(w, forms[i]);
        assert_close(gas_at(w, PI), 1e6, 0, 1e-12);     /* 180 deg: halfway up */
        assert_close(gas_at(w, 2 * PI), 2e6, 0, 1e-12); /* the row at 360 deg */
    }
    qf_wear_destroy(w);
}

static void test_long_comment_is_one_comment(void **state)
{
    (void)state;
    qf_wear *w = make();
    /* a comment of 4 KiB whose tail looks like a row: no fixed line buffer splits it */
    size_t n = 4096;
    char *text = malloc(3 * n);
    assert_non_null(text);
    strcpy(text, "# ");
    memset(text + 2, 'x', n);
    strcpy(text + 2 + n, " 360,5e6\n0,0\n720,0\n");
    parse_ok(w, text);
    assert_close(gas_at(w, 2 * PI), 0, 0, 0);
    free(text);
    /* a subnormal pressure is a number */
    parse_ok(w, "0,4e-320\n720,4e-320\n");
    assert_true(gas_at(w, 1.0) > 0);
    qf_wear_destroy(w);
}

static void test_malformed_refused(void **state)
{
    (void)state;
    qf_wear *w = make();
    parse_ok(w, "0,1e6\n720,1e6\n");
    const struct {
        const char *text;
        size_t size; /* 0: strlen */
        const char *named;
    } bad[] = {
        {"", 0, "0 data rows in 0 lines"},
        {"\n\n   \n# only comments\n", 0, "0 data rows"},
        {"crank_angle_deg,gas_pressure_pa\n", 0, "a header and comments only"},
        {"0,1e6\n", 0, "1 data row"},
        {"0,1e6\n15,1,2\n720,1e6\n", 0, "line 2: more than 2 fields"},
        {"0,1e6\n15\n720,1e6\n", 0, "line 2: 1 field"},
        {"0,1e6\n15,\n720,1e6\n", 0, "line 2: an empty field"},
        {"0,1e6\n,15\n720,1e6\n", 0, "line 2: an empty field"},
        {"0,1e6\n15,,2\n720,1e6\n", 0, "line 2: an empty field"},
        {"0,1e6\n15,2e6x\n720,1e6\n", 0, "line 2, field 2 (gas pressure): '2e6x' is not a number"},
        {"0,1e6\n15abc,2e6\n720,1e6\n", 0, "line 2, field 1"},
        {"0,1e6\nnan,2e6\n720,1e6\n", 0, "not a finite number"},
        {"0,1e6\n15,inf\n720,1e6\n", 0, "not a finite number"},
        {"0,1e6\n15,1e999\n720,1e6\n", 0, "overflows"},
        {"0,1e6\n15,1e-999\n720,1e6\n", 0, "underflows"},
        {"a,b\n0,1e6\nc,d\n720,1e6\n", 0, "line 3, field 1"},
        {"0,1e6\n1,2\x01\n720,1e6\n", 0, "line 2, column 4: byte 0x01"},
        {"0,1e6\n\x00,2\n720,1e6\n", 11, "byte 0x00"},
        {"0,1e6\n360,1e6\n200,1e6\n720,1e6\n", 0,
         "line 3: crank angle 200 deg is not above 360 deg on line 2"},
        {"0,1e6\n360,1e6\n360,1e6\n720,1e6\n", 0, "strictly increasing"},
        {"0,1e6\n700,1e6\n", 0, "span"},
        {"0,1e6\n360,-1\n720,1e6\n", 0, "gas_pressure[1]"},
        {"0,1e6\n360,5e8\n720,1e6\n", 0, "yield_stress"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        size_t size = bad[i].size ? bad[i].size : strlen(bad[i].text);
        qf_status s = qf_wear_parse_pressure_table(w, bad[i].text, size);
        if (s != QF_ERR_FORMAT && s != QF_ERR_OUT_OF_RANGE)
            fail_msg("case %zu: status %d (%s)", i, s, qf_wear_last_error(w));
        if (strstr(qf_wear_last_error(w), bad[i].named) == NULL)
            fail_msg("case %zu: '%s' does not say '%s'", i, qf_wear_last_error(w),
                     bad[i].named);
        assert_close(gas_at(w, 1.0), 1e6, 0, 1e-12); /* the old table stays */
    }
    assert_int_equal(qf_wear_parse_pressure_table(w, NULL, 1), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_wear_parse_pressure_table(NULL, "", 0), QF_ERR_NULL_ARGUMENT);
    qf_wear_destroy(w);
}

/* In the test's working directory (the build tree), which only this test writes to. */
static char *temp_path(const char *name)
{
    static char path[256];
    snprintf(path, sizeof path, "qf_test_wear_table_%s", name);
    return path;
}

static void test_files(void **state)
{
    (void)state;
    qf_wear *w = make();
    char *path = temp_path("ok.csv");
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs("crank_angle_deg,gas_pressure_pa\n0,1e6\n720,1e6\n", f);
    fclose(f);
    assert_status(qf_wear_read_pressure_table(w, path), QF_OK, qf_wear_last_error(w));
    assert_close(gas_at(w, 1.0), 1e6, 0, 1e-12);
    /* header only: the path and the reason */
    f = fopen(path, "wb");
    fputs("crank_angle_deg,gas_pressure_pa\n", f);
    fclose(f);
    assert_int_equal(qf_wear_read_pressure_table(w, path), QF_ERR_FORMAT);
    assert_non_null(strstr(qf_wear_last_error(w), path));
    assert_non_null(strstr(qf_wear_last_error(w), "0 data rows"));
    /* larger than 64 MiB: refused, whatever it holds */
    f = fopen(path, "wb");
    static char blanks[1 << 16];
    memset(blanks, '\n', sizeof blanks);
    for (int i = 0; i < 1025; i++)
        fwrite(blanks, 1, sizeof blanks, f);
    fclose(f);
    assert_int_equal(qf_wear_read_pressure_table(w, path), QF_ERR_FORMAT);
    assert_non_null(strstr(qf_wear_last_error(w), "larger than 64 MiB"));
    remove(path);
    /* an endless binary input is refused at its first chunk */
    assert_int_equal(qf_wear_read_pressure_table(w, "/dev/zero"), QF_ERR_FORMAT);
    assert_non_null(strstr(qf_wear_last_error(w), "NUL byte"));
    assert_int_equal(qf_wear_read_pressure_table(w, "/nonexistent/table.csv"), QF_ERR_IO);
    assert_non_null(strstr(qf_wear_last_error(w), "/nonexistent/table.csv"));
    assert_close(gas_at(w, 1.0), 1e6, 0, 1e-12);
    qf_wear_destroy(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_accepted_forms),
        cmocka_unit_test(test_long_comment_is_one_comment),
        cmocka_unit_test(test_malformed_refused),
        cmocka_unit_test(test_files),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
