/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The wear estimator's accumulators from the host: the values a read gave, set again, change
 * no bit; set into an estimator that had gone on, they make it go on as the original; an
 * update after a set adds its rate times dt to the set depth; bad values are refused naming
 * the field and change nothing.
 */
#include <string.h>

#include "qf_test.h"
#include "qf_test_state.h"
#include "quasifluid/quasifluid.h"

static qf_wear *make(void)
{
    qf_wear_config cfg;
    assert_int_equal(qf_wear_config_init(&cfg), QF_OK);
    assert_int_equal(qf_wear_config_set(&cfg, "layer_depth", 40e-9), QF_OK);
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
    return w;
}

QF_TEST_DEFINE_HASH_OF(wear)

static qf_wear_accumulators read(const qf_wear *w)
{
    qf_wear_accumulators a = {.struct_size = sizeof a};
    assert_int_equal(qf_wear_accumulators_get(w, &a), QF_OK);
    return a;
}

static void test_set_what_get_gave(void **state)
{
    (void)state;
    qf_wear *a = make(), *r = make();
    assert_status(qf_wear_step(a, 100, 1e-3), QF_OK, qf_wear_last_error(a));
    assert_status(qf_wear_step(r, 100, 1e-3), QF_OK, qf_wear_last_error(r));
    qf_wear_accumulators acc = read(a);
    assert_true(acc.step == 100 && acc.worn_depth > 0);
    assert_status(qf_wear_accumulators_set(a, &acc), QF_OK, qf_wear_last_error(a));
    assert_true(hash_of(a) == hash_of(r));
    assert_status(qf_wear_step(a, 50, 1e-3), QF_OK, qf_wear_last_error(a));
    assert_status(qf_wear_step(r, 50, 1e-3), QF_OK, qf_wear_last_error(r));
    assert_true(hash_of(a) == hash_of(r));
    qf_wear_destroy(a);
    qf_wear_destroy(r);
}

/* A clone that went on alone, set back to the original's accumulators, goes on with it. */
static void test_set_state_continues_like_a_restart(void **state)
{
    (void)state;
    qf_wear *a = make(), *b = NULL;
    assert_status(qf_wear_step(a, 100, 1e-3), QF_OK, qf_wear_last_error(a));
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_wear_clone(a, &b, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_wear_step(b, 70, 1e-3), QF_OK, qf_wear_last_error(b));
    assert_true(hash_of(a) != hash_of(b));
    qf_wear_accumulators acc = read(a);
    assert_status(qf_wear_accumulators_set(b, &acc), QF_OK, qf_wear_last_error(b));
    assert_true(hash_of(a) == hash_of(b));
    assert_status(qf_wear_step(a, 30, 2e-3), QF_OK, qf_wear_last_error(a));
    assert_status(qf_wear_step(b, 30, 2e-3), QF_OK, qf_wear_last_error(b));
    assert_true(hash_of(a) == hash_of(b));
    qf_wear_destroy(a);
    qf_wear_destroy(b);
}

/* After a set, an update adds the rate of its inputs times dt to the set depth and dt to the
 * set time, and counts one more step. */
static void test_update_goes_on_from_the_set_values(void **state)
{
    (void)state;
    qf_wear *w = make();
    qf_wear_accumulators acc = {.struct_size = sizeof acc,
                                .time = 12.5,
                                .step = 1000,
                                .worn_depth = 3e-6};
    assert_status(qf_wear_accumulators_set(w, &acc), QF_OK, qf_wear_last_error(w));
    qf_observation o = {.struct_size = sizeof o};
    assert_int_equal(qf_wear_observe(w, &o), QF_OK);
    assert_true(o.time == 12.5 && o.step == 1000 && o.worn_depth == 3e-6);
    assert_status(qf_wear_update_inputs(w, 2.0, 1e8, NAN, 0.25), QF_OK, qf_wear_last_error(w));
    qf_wear_estimate e = {.struct_size = sizeof e};
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    qf_wear_accumulators after = read(w);
    assert_true(after.step == 1001 && after.time == 12.75);
    assert_true(after.worn_depth == 3e-6 + e.wear_velocity * 0.25);
    assert_true(e.wear_velocity > 0);
    qf_wear_destroy(w);
}

static void refused(qf_wear *w, const qf_wear_accumulators *acc, qf_status expected,
                    const char *fragment)
{
    uint64_t h = hash_of(w);
    qf_status status = qf_wear_accumulators_set(w, acc);
    const char *msg = qf_wear_last_error(w);
    print_message("# %s\n", msg);
    assert_status(status, expected, msg);
    if (acc != NULL && strstr(msg, fragment) == NULL) {
        print_error("the message lacks '%s': %s\n", fragment, msg);
        fail();
    }
    assert_true(hash_of(w) == h);
}

static void test_refusals(void **state)
{
    (void)state;
    qf_wear *w = make();
    assert_status(qf_wear_step(w, 10, 1e-3), QF_OK, qf_wear_last_error(w));
    qf_wear_accumulators acc = read(w);
    acc.time = -1.0;
    refused(w, &acc, QF_ERR_OUT_OF_RANGE, "time = -1 s: must be finite and >= 0");
    acc.time = INFINITY;
    refused(w, &acc, QF_ERR_OUT_OF_RANGE, "time = inf s");
    acc = read(w);
    acc.worn_depth = -1e-9;
    refused(w, &acc, QF_ERR_OUT_OF_RANGE, "worn_depth = -1e-09 m: must be finite and >= 0");
    acc.worn_depth = NAN;
    refused(w, &acc, QF_ERR_OUT_OF_RANGE, "worn_depth = nan m");
    acc = read(w);
    char expected[96];
    acc.struct_size = sizeof acc - 8;
    snprintf(expected, sizeof expected, "struct_size = %zu, must be %zu to %zu bytes",
             sizeof acc - 8, sizeof acc, sizeof acc);
    refused(w, &acc, QF_ERR_ABI_MISMATCH, expected);
    acc.struct_size = sizeof acc + 8; /* a caller built against newer headers */
    snprintf(expected, sizeof expected, "struct_size = %zu, must be", sizeof acc + 8);
    refused(w, &acc, QF_ERR_ABI_MISMATCH, expected);
    refused(w, NULL, QF_ERR_NULL_ARGUMENT, "");
    assert_int_equal(qf_wear_accumulators_size(), sizeof acc);
    assert_status(qf_wear_step(w, 10, 1e-3), QF_OK, qf_wear_last_error(w));
    qf_wear_destroy(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_set_what_get_gave),
        cmocka_unit_test(test_set_state_continues_like_a_restart),
        cmocka_unit_test(test_update_goes_on_from_the_set_values),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
