/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The size idioms: qf_chain_copy_array's size query (NULL buffer gives the count, a small
 * buffer is refused, a bad `which` too), and size-prefixed records (qf_chain_observe,
 * qf_chain_stats_get, qf_chain_get_config) written only up to the caller's struct_size.
 * Fields the chain cannot know (wear) are NaN.
 */
#include "chain_contract.h"

#define N_LAYERS 7
#define N1 (N_LAYERS + 1)

static qf_chain *stepped_chain(void)
{
    qf_chain_config cfg;
    small_config(&cfg, N_LAYERS);
    assert_int_equal(qf_chain_config_set(&cfg, "initial_noise", 0.1), QF_OK);
    qf_chain *c = make_chain(&cfg);
    assert_int_equal(qf_chain_step(c, 25), QF_OK);
    return c;
}

static void test_copy_array_size_query(void **state)
{
    (void)state;
    qf_chain *c = stepped_chain();
    const int arrays[] = {QF_CHAIN_POSITIONS, QF_CHAIN_VELOCITIES, QF_CHAIN_MEAN_VELOCITIES,
                          QF_CHAIN_MEAN_SLIP_RATES, QF_CHAIN_SLIDING};
    for (size_t k = 0; k < sizeof arrays / sizeof *arrays; k++) {
        size_t count = 12345;
        assert_int_equal(qf_chain_copy_array(c, arrays[k], NULL, 0, &count), QF_OK);
        assert_int_equal(count, N1);
        assert_int_equal(qf_chain_copy_array(c, arrays[k], NULL, 1000, &count), QF_OK);
        assert_int_equal(count, N1);
        /* too small: refused, the needed count reported, the buffer untouched */
        double buf[N1 + 4];
        for (size_t i = 0; i < N1 + 4; i++)
            buf[i] = -777.0;
        count = 0;
        assert_int_equal(qf_chain_copy_array(c, arrays[k], buf, N1 - 1, &count),
                         QF_ERR_BUFFER_TOO_SMALL);
        assert_int_equal(count, N1);
        assert_int_equal(qf_chain_copy_array(c, arrays[k], buf, 0, &count),
                         QF_ERR_BUFFER_TOO_SMALL);
        for (size_t i = 0; i < N1 + 4; i++)
            assert_true(buf[i] == -777.0);
        /* large enough: exactly N+1 elements written, finite */
        assert_int_equal(qf_chain_copy_array(c, arrays[k], buf, N1 + 4, &count), QF_OK);
        assert_int_equal(count, N1);
        for (size_t i = 0; i < N1; i++)
            assert_true(isfinite(buf[i]));
        for (size_t i = N1; i < N1 + 4; i++)
            assert_true(buf[i] == -777.0);
        if (arrays[k] == QF_CHAIN_SLIDING)
            for (size_t i = 0; i < N1; i++)
                assert_true(buf[i] == 0.0 || buf[i] == 1.0);
    }
    /* positions and velocities are the state: with noise they are not all equal */
    double x[N1];
    size_t count;
    assert_int_equal(qf_chain_copy_array(c, QF_CHAIN_POSITIONS, x, N1, &count), QF_OK);
    assert_true(x[1] != x[2]);
    /* bad `which`: refused whatever the buffer */
    const int bad[] = {-1, QF_CHAIN_SLIDING + 1, 1000, -2147483647 - 1};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        count = 99;
        assert_int_equal(qf_chain_copy_array(c, bad[k], NULL, 0, &count),
                         QF_ERR_INVALID_ARGUMENT);
        assert_int_equal(qf_chain_copy_array(c, bad[k], x, N1, &count),
                         QF_ERR_INVALID_ARGUMENT);
        assert_int_equal(count, 99);
    }
    qf_chain_destroy(c);
}

/* An older caller's smaller record gets exactly its bytes; the rest is not written. */
static void test_observe_smaller_struct(void **state)
{
    (void)state;
    qf_chain *c = stepped_chain();
    qf_observation full = observe(c);
    assert_int_equal(full.struct_size, sizeof full);
    const size_t sizes[] = {sizeof(size_t), offsetof(qf_observation, time),
                            offsetof(qf_observation, layer_depth),
                            offsetof(qf_observation, dissipated_energy), sizeof full - 1};
    for (size_t k = 0; k < sizeof sizes / sizeof *sizes; k++) {
        union {
            qf_observation o;
            unsigned char raw[sizeof(qf_observation) + 16];
        } u;
        unsigned char *raw = u.raw;
        memset(raw, 0xC3, sizeof u.raw);
        size_t size = sizes[k];
        memcpy(raw, &size, sizeof size);
        assert_int_equal(qf_chain_observe(c, &u.o), QF_OK);
        size_t back;
        memcpy(&back, raw, sizeof back);
        assert_int_equal(back, size); /* the caller's size, not the library's */
        assert_memory_equal(raw + sizeof(size_t), (unsigned char *)&full + sizeof(size_t),
                            size - sizeof(size_t));
        for (size_t i = size; i < sizeof u.raw; i++)
            assert_int_equal(raw[i], 0xC3);
    }
    /* sizes the library cannot serve */
    const size_t bad[] = {0, sizeof(size_t) - 1, sizeof full + 1, (size_t)-1};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        qf_observation o;
        memset(&o, 0xC3, sizeof o);
        o.struct_size = bad[k];
        assert_int_equal(qf_chain_observe(c, &o), QF_ERR_ABI_MISMATCH);
        assert_int_equal(o.struct_size, bad[k]);
    }
    qf_chain_destroy(c);
}

static void test_stats_smaller_struct(void **state)
{
    (void)state;
    qf_chain *c = stepped_chain();
    qf_chain_stats full;
    full.struct_size = sizeof full;
    assert_int_equal(qf_chain_stats_get(c, &full), QF_OK);
    assert_int_equal(qf_chain_stats_size(), sizeof full);
    assert_true(full.steps == 25 && full.internal_steps == 25);
    assert_true(full.rhs_evaluations >= 25);
    const size_t sizes[] = {sizeof(size_t), offsetof(qf_chain_stats, rhs_evaluations),
                            offsetof(qf_chain_stats, stable_dt)};
    for (size_t k = 0; k < sizeof sizes / sizeof *sizes; k++) {
        union {
            qf_chain_stats s;
            unsigned char raw[sizeof(qf_chain_stats) + 16];
        } u;
        unsigned char *raw = u.raw;
        memset(raw, 0x5A, sizeof u.raw);
        memcpy(raw, &sizes[k], sizeof(size_t));
        assert_int_equal(qf_chain_stats_get(c, &u.s), QF_OK);
        assert_memory_equal(raw + sizeof(size_t), (unsigned char *)&full + sizeof(size_t),
                            sizes[k] - sizeof(size_t));
        for (size_t i = sizes[k]; i < sizeof u.raw; i++)
            assert_int_equal(raw[i], 0x5A);
    }
    qf_chain_stats s;
    s.struct_size = sizeof s + 8;
    assert_int_equal(qf_chain_stats_get(c, &s), QF_ERR_ABI_MISMATCH);
    s.struct_size = 0;
    assert_int_equal(qf_chain_stats_get(c, &s), QF_ERR_ABI_MISMATCH);
    qf_chain_destroy(c);
}

/* The chain has no wear: those fields are NaN; everything else it reports is finite. */
static void test_unknown_fields_are_nan(void **state)
{
    (void)state;
    qf_chain *c = stepped_chain();
    for (int round = 0; round < 2; round++) {
        qf_observation o = observe(c);
        assert_true(isnan(o.wear_velocity));
        assert_true(isnan(o.worn_depth));
        const double known[] = {o.time,           o.sliding_velocity,     o.normal_stress,
                                o.shear_stress,   o.friction_coefficient, o.layer_depth,
                                o.kinetic_energy, o.potential_energy,     o.input_work,
                                o.dissipated_energy};
        for (size_t i = 0; i < sizeof known / sizeof *known; i++)
            assert_true(isfinite(known[i]));
        assert_true(o.step == (round == 0 ? 25u : 26u));
        assert_int_equal(qf_chain_step(c, 1), QF_OK);
    }
    /* also at creation, before any step */
    qf_chain_config cfg;
    small_config(&cfg, 3);
    qf_chain *fresh = make_chain(&cfg);
    qf_observation o = observe(fresh);
    assert_true(isnan(o.wear_velocity) && isnan(o.worn_depth));
    assert_true(o.step == 0 && o.time == 0.0);
    assert_true(o.input_work == 0.0 && o.dissipated_energy == 0.0);
    assert_true(o.potential_energy == 0.0 && o.layer_depth == 0.0);
    assert_true(isfinite(o.shear_stress) && isfinite(o.friction_coefficient));
    qf_chain_destroy(fresh);
    qf_chain_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_copy_array_size_query),
        cmocka_unit_test(test_observe_smaller_struct),
        cmocka_unit_test(test_stats_smaller_struct),
        cmocka_unit_test(test_unknown_fields_are_nan),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
