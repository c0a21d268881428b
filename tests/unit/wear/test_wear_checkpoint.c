/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Checkpoints of the wear estimator: the accumulation, a Monte Carlo run (its result, exit
 * times and the generator it leaves), an engine run's profile and a host's pressure table
 * survive a save and load bit for bit, and the loaded estimator goes on as the saved one; a
 * clone is independent.
 */
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "qf_test_state.h"
#include "quasifluid/quasifluid.h"

static qf_wear *make(void)
{
    qf_wear_config cfg;
    assert_int_equal(qf_wear_config_init(&cfg), QF_OK);
    assert_int_equal(qf_wear_config_set(&cfg, "particles", 200), QF_OK);
    /* a zone of 50 cells: a Monte Carlo run of milliseconds */
    assert_int_equal(qf_wear_config_set(&cfg, "zone_length", 50 * 40e-9), QF_OK);
    assert_int_equal(qf_wear_config_set(&cfg, "layer_depth", 40e-9), QF_OK);
    assert_int_equal(qf_wear_config_set(&cfg, "profile_points", 21), QF_OK);
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
    return w;
}

QF_TEST_DEFINE_HASH_OF(wear)

QF_TEST_DEFINE_RELOAD(wear)

/* A table of the four-stroke cycle (0 to 4 pi) with a peak at pi. */
static void host_table(qf_wear *w)
{
    double a[5], p[5] = {1e5, 2e6, 8e6, 1e6, 1e5};
    for (int i = 0; i < 5; i++)
        a[i] = 4.0 * 3.14159265358979323846 * i / 4.0;
    assert_status(qf_wear_set_pressure_table(w, a, p, 5), QF_OK, qf_wear_last_error(w));
}

static void test_restart_is_bit_identical(void **state)
{
    (void)state;
    qf_wear *a = make();
    qf_wear_mc_result mc = {.struct_size = sizeof mc};
    assert_status(qf_wear_monte_carlo(a, &mc), QF_OK, qf_wear_last_error(a));
    host_table(a);
    qf_wear_engine_result er = {.struct_size = sizeof er};
    assert_status(qf_wear_engine(a, &er), QF_OK, qf_wear_last_error(a));
    assert_int_equal(qf_wear_step(a, 10, 0.01), QF_OK);
    qf_wear *b = reload(a);
    assert_true(hash_of(a) == hash_of(b));
    qf_wear_mc_result ma = {.struct_size = sizeof ma}, mb = {.struct_size = sizeof mb};
    assert_int_equal(qf_wear_mc_result_get(a, &ma), QF_OK);
    assert_int_equal(qf_wear_mc_result_get(b, &mb), QF_OK);
    assert_memory_equal(&ma, &mb, sizeof ma);
    /* the pressure table in use is the host's: the engine point at the same angle agrees */
    qf_wear_engine_point pa = {.struct_size = sizeof pa}, pb = {.struct_size = sizeof pb};
    assert_int_equal(qf_wear_engine_at(a, 2.0, &pa), QF_OK);
    assert_int_equal(qf_wear_engine_at(b, 2.0, &pb), QF_OK);
    assert_memory_equal(&pa, &pb, sizeof pa);
    /* and both go on alike: accumulation, and a Monte Carlo run from the saved generator */
    assert_int_equal(qf_wear_step(a, 10, 0.01), QF_OK);
    assert_int_equal(qf_wear_step(b, 10, 0.01), QF_OK);
    assert_status(qf_wear_monte_carlo(a, &ma), QF_OK, qf_wear_last_error(a));
    assert_int_equal(qf_wear_monte_carlo(b, &mb), QF_OK);
    assert_memory_equal(&ma, &mb, sizeof ma);
    assert_true(hash_of(a) == hash_of(b));
    qf_wear_destroy(a);
    qf_wear_destroy(b);
}

static void test_clone_is_independent(void **state)
{
    (void)state;
    qf_wear *a = make(), *b = NULL;
    assert_int_equal(qf_wear_step(a, 3, 0.01), QF_OK);
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_wear_clone(a, &b, msg, sizeof msg), QF_OK, msg);
    uint64_t before = hash_of(a);
    assert_true(hash_of(b) == before);
    assert_int_equal(qf_wear_step(b, 3, 0.01), QF_OK);
    assert_true(hash_of(a) == before && hash_of(b) != before);
    qf_wear_destroy(b);
    qf_wear_destroy(a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_restart_is_bit_identical),
        cmocka_unit_test(test_clone_is_independent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
