/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The generic parameter machinery on a toy model with two struct versions: the paths the
 * chain's single-version table cannot reach (an older caller's smaller struct, a field the
 * caller's struct does not have), the message formats, and text parsing.
 */
#include <float.h>
#include <string.h>

#include "core/params.h"
#include "qf_test.h"

/* Release 1 of the toy config, and release 2 with a field appended after the message. */
typedef struct toy_v1 {
    size_t struct_size;
    double gap;
    int64_t count;
    int64_t mode;
    char last_error[QF_ERROR_MESSAGE_SIZE];
} toy_v1;

typedef struct toy_v2 {
    size_t struct_size;
    double gap;
    int64_t count;
    int64_t mode;
    char last_error[QF_ERROR_MESSAGE_SIZE];
    double tolerance;
} toy_v2;

static const qf_param_def toy_defs[] = {
    {"gap", "m", "a gap", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, 1,
     NULL, offsetof(toy_v2, gap)},
    {"count", "1", "a count", QF_PARAM_INTEGER, QF_GE_LE, 3, 1, 1e6, NULL,
     offsetof(toy_v2, count)},
    {"mode", "", "a mode", QF_PARAM_CHOICE, QF_GE_LE, 1, 0, 2, "fast|slow|exact",
     offsetof(toy_v2, mode)},
    {"tolerance", "1", "a tolerance", QF_PARAM_REAL, QF_GT | QF_PARAM_UPPER_INCLUSIVE, 1e-6,
     0, 1, NULL, offsetof(toy_v2, tolerance)},
};

static const qf_param_table toy = {
    "toy", toy_defs, 4, sizeof(toy_v2), sizeof(toy_v1), offsetof(toy_v2, last_error),
};

static void test_old_caller_struct(void **state)
{
    (void)state;
    /* init of a release-1 struct writes only its bytes */
    union {
        toy_v1 v1;
        unsigned char raw[sizeof(toy_v2)];
    } u;
    memset(u.raw, 0xEE, sizeof u.raw);
    assert_int_equal(qf_params_init(&toy, &u.v1, sizeof(toy_v1)), QF_OK);
    assert_int_equal(u.v1.struct_size, sizeof(toy_v1));
    assert_true(isnan(u.v1.gap) && u.v1.count == 3 && u.v1.mode == 1);
    for (size_t i = sizeof(toy_v1); i < sizeof u.raw; i++)
        assert_int_equal(u.raw[i], 0xEE);
    /* the appended field is not there: refused by name, nothing written past the struct */
    assert_int_equal(qf_params_set(&toy, &u.v1, "tolerance", 0.5), QF_ERR_ABI_MISMATCH);
    assert_non_null(strstr(qf_params_last_error(&toy, &u.v1), "tolerance"));
    for (size_t i = sizeof(toy_v1); i < sizeof u.raw; i++)
        assert_int_equal(u.raw[i], 0xEE);
    double v;
    assert_int_equal(qf_params_get(&toy, &u.v1, "tolerance", &v), QF_ERR_ABI_MISMATCH);
    /* the fields it has work */
    assert_int_equal(qf_params_set(&toy, &u.v1, "count", 10), QF_OK);
    /* loading it into the library's full struct fills the new field with its default */
    toy_v2 full;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_int_equal(qf_params_load(&toy, &u.v1, &full, msg, sizeof msg), QF_OK);
    assert_true(full.count == 10 && full.mode == 1 && isnan(full.gap));
    assert_true(full.tolerance == 1e-6);
    assert_int_equal(qf_params_check_all(&toy, &full, msg, sizeof msg), QF_OK);
    /* sizes between the releases, or beyond the newest, are refused */
    toy_v2 odd;
    assert_int_equal(qf_params_init(&toy, &odd, sizeof(toy_v1) - 8), QF_ERR_ABI_MISMATCH);
    assert_int_equal(qf_params_init(&toy, &odd, sizeof(toy_v2) + 8), QF_ERR_ABI_MISMATCH);
    assert_int_equal(qf_params_init(&toy, &odd, sizeof(toy_v2)), QF_OK);
    odd.struct_size = sizeof(toy_v2) + 8;
    assert_int_equal(qf_params_load(&toy, &odd, &full, msg, sizeof msg), QF_ERR_ABI_MISMATCH);
    assert_non_null(strstr(msg, "struct_size"));
}

/* Messages state the value so that it reads back exactly, and the bound likewise. */
static void test_messages_state_exact_values(void **state)
{
    (void)state;
    toy_v2 cfg;
    qf_params_init(&toy, &cfg, sizeof cfg);
    double just_above = nextafter(1.0, 2.0);
    assert_int_equal(qf_params_set(&toy, &cfg, "tolerance", just_above), QF_ERR_OUT_OF_RANGE);
    const char *msg = qf_params_last_error(&toy, &cfg);
    assert_non_null(strstr(msg, "'tolerance' = 1.0000000000000002"));
    assert_non_null(strstr(msg, "<= 1"));
    assert_null(strstr(msg, " 1 is")); /* the unit "1" is not printed */
    assert_int_equal(qf_params_set(&toy, &cfg, "gap", -2.5), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_params_last_error(&toy, &cfg), "'gap' = -2.5 m"));
    assert_non_null(strstr(qf_params_last_error(&toy, &cfg), "> 0 m"));
    assert_int_equal(qf_params_set(&toy, &cfg, "count", 1000001), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_params_last_error(&toy, &cfg), "= 1000001 "));
    assert_non_null(strstr(qf_params_last_error(&toy, &cfg), "<= 1000000"));
    assert_int_equal(qf_params_set(&toy, &cfg, "count", 2.5), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_params_last_error(&toy, &cfg), "= 2.5: must be an integer"));
    assert_int_equal(qf_params_set(&toy, &cfg, "mode", 3), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_params_last_error(&toy, &cfg), "fast|slow|exact"));
    assert_int_equal(qf_params_set(&toy, &cfg, "gap", HUGE_VAL), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_params_last_error(&toy, &cfg), "(or NaN/auto)"));
    /* the model's name starts every message */
    assert_memory_equal(qf_params_last_error(&toy, &cfg), "toy ", 4);
}

static void test_text(void **state)
{
    (void)state;
    toy_v2 cfg;
    qf_params_init(&toy, &cfg, sizeof cfg);
    char text[32];
    assert_int_equal(qf_params_set_string(&toy, &cfg, "gap", " 0.25 "), QF_OK);
    assert_true(cfg.gap == 0.25);
    assert_int_equal(qf_params_set_string(&toy, &cfg, "gap", "auto"), QF_OK);
    assert_true(isnan(cfg.gap));
    assert_int_equal(qf_params_get_string(&toy, &cfg, "gap", text, sizeof text), QF_OK);
    assert_string_equal(text, "auto");
    assert_int_equal(qf_params_set_string(&toy, &cfg, "count", "1e3"), QF_OK);
    assert_int_equal(qf_params_get_string(&toy, &cfg, "count", text, sizeof text), QF_OK);
    assert_string_equal(text, "1000");
    assert_int_equal(qf_params_set_string(&toy, &cfg, "mode", "exact"), QF_OK);
    assert_int_equal(qf_params_get_string(&toy, &cfg, "mode", text, sizeof text), QF_OK);
    assert_string_equal(text, "exact");
    assert_int_equal(qf_params_get_string(&toy, &cfg, "mode", text, 5), QF_ERR_BUFFER_TOO_SMALL);
    assert_int_equal(qf_params_get_string(&toy, &cfg, "mode", text, 6), QF_OK);
    assert_int_equal(qf_params_get_string(&toy, &cfg, "mode", text, 0), QF_ERR_NULL_ARGUMENT);
    /* a stored index outside the list (written past the API) reads as an error, not a name */
    cfg.mode = 7;
    assert_int_equal(qf_params_get_string(&toy, &cfg, "mode", text, sizeof text),
                     QF_ERR_OUT_OF_RANGE);
    cfg.mode = -1;
    assert_int_equal(qf_params_get_string(&toy, &cfg, "mode", text, sizeof text),
                     QF_ERR_OUT_OF_RANGE);
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_int_equal(qf_params_check_all(&toy, &cfg, msg, sizeof msg), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(msg, "'mode' = -1"));
}

/* A struct too small to hold the message buffer: calls still answer, nothing is written. */
static void test_no_message_buffer(void **state)
{
    (void)state;
    size_t tiny = sizeof(size_t);
    assert_null(qf_params_error_buffer(&toy, &tiny));
    assert_string_equal(qf_params_last_error(&toy, &tiny), "");
    assert_int_equal(qf_params_set(&toy, &tiny, "gap", 0.5), QF_ERR_ABI_MISMATCH);
    assert_int_equal(tiny, sizeof(size_t));
    qf_param_info info;
    info.struct_size = sizeof info;
    assert_int_equal(qf_params_info(&toy, 2, &info), QF_OK);
    assert_string_equal(info.choices, "fast|slow|exact");
    assert_int_equal(qf_params_info(&toy, 4, &info), QF_ERR_OUT_OF_RANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_old_caller_struct),
        cmocka_unit_test(test_messages_state_exact_values),
        cmocka_unit_test(test_text),
        cmocka_unit_test(test_no_message_buffer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
