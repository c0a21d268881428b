/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Checkpoints of the surface: a profile and a map saved part-way through their stochastic
 * evolution and loaded go on bit for bit (heights, spectrum, clock and the noise generator);
 * a clone is independent; a checkpoint of a surface is not taken for a chain's.
 */
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "qf_test_state.h"
#include "quasifluid/quasifluid.h"

static qf_surface *make(int dimension)
{
    qf_surface_config cfg;
    assert_int_equal(qf_surface_config_init(&cfg), QF_OK);
    assert_int_equal(qf_surface_config_set(&cfg, "dimension", dimension), QF_OK);
    assert_int_equal(qf_surface_config_set(&cfg, "points", dimension == 1 ? 128 : 32), QF_OK);
    qf_surface *s = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_surface_create(&cfg, &s, msg, sizeof msg), QF_OK, msg);
    return s;
}

QF_TEST_DEFINE_HASH_OF(surface)

static qf_surface *reload(qf_surface *s, unsigned char **buf, size_t *size)
{
    assert_status(qf_surface_save(s, NULL, 0, size), QF_OK, qf_surface_last_error(s));
    *buf = malloc(*size);
    assert_non_null(*buf);
    assert_status(qf_surface_save(s, *buf, *size, size), QF_OK, qf_surface_last_error(s));
    qf_surface *b = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_surface_load(*buf, *size, &b, msg, sizeof msg), QF_OK, msg);
    return b;
}

static void test_restart_is_bit_identical(void **state)
{
    (void)state;
    for (int dim = 1; dim <= 2; dim++) {
        qf_surface *a = make(dim);
        assert_int_equal(qf_surface_step(a, 17), QF_OK);
        unsigned char *buf;
        size_t size;
        qf_surface *b = reload(a, &buf, &size);
        free(buf);
        assert_true(hash_of(a) == hash_of(b));
        assert_int_equal(qf_surface_step(a, 23), QF_OK);
        assert_int_equal(qf_surface_step(b, 23), QF_OK);
        assert_true(hash_of(a) == hash_of(b));
        qf_surface_stats sa = {.struct_size = sizeof sa}, sb = {.struct_size = sizeof sb};
        assert_int_equal(qf_surface_stats_get(a, &sa), QF_OK);
        assert_int_equal(qf_surface_stats_get(b, &sb), QF_OK);
        assert_memory_equal(&sa, &sb, sizeof sa);
        /* a new realisation draws the same numbers too */
        assert_int_equal(qf_surface_generate(a), QF_OK);
        assert_int_equal(qf_surface_generate(b), QF_OK);
        assert_true(hash_of(a) == hash_of(b));
        qf_surface_destroy(a);
        qf_surface_destroy(b);
    }
}

static void test_clone_is_independent(void **state)
{
    (void)state;
    qf_surface *a = make(1), *b = NULL;
    assert_int_equal(qf_surface_step(a, 5), QF_OK);
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_surface_clone(a, &b, msg, sizeof msg), QF_OK, msg);
    uint64_t before = hash_of(a);
    assert_true(hash_of(b) == before);
    assert_int_equal(qf_surface_step(b, 5), QF_OK);
    assert_true(hash_of(a) == before && hash_of(b) != before);
    qf_surface_destroy(b);
    assert_int_equal(qf_surface_step(a, 5), QF_OK);
    qf_surface_destroy(a);
}

static void test_other_model_refused(void **state)
{
    (void)state;
    qf_surface *a = make(1);
    unsigned char *buf;
    size_t size;
    qf_surface *b = reload(a, &buf, &size);
    qf_chain *c = (qf_chain *)buf;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_int_equal(qf_chain_load(buf, size, &c, msg, sizeof msg), QF_ERR_FORMAT);
    assert_null(c);
    assert_non_null(strstr(msg, "surface"));
    free(buf);
    qf_surface_destroy(a);
    qf_surface_destroy(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_restart_is_bit_identical),
        cmocka_unit_test(test_clone_is_independent),
        cmocka_unit_test(test_other_model_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
