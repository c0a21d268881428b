/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Reproducibility: the state hash pins a run bit for bit. Same config and seed give the same
 * bits; the seed matters exactly when there is initial noise; how the steps are grouped into
 * calls does not matter; advance and run land exactly on their end times; two handles stepped
 * in two threads give the same bits as one after the other (no shared mutable state).
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif

#include <pthread.h>

#include "chain_contract.h"

static const char *const integrators[] = {"verlet", "rk4", "rkf45", "rk8pd", "msbdf", "dop853"};
#define N_INTEGRATORS (sizeof integrators / sizeof *integrators)

static void noisy_config(qf_chain_config *cfg, const char *integrator, double seed)
{
    small_config(cfg, 12);
    assert_int_equal(qf_chain_config_set_string(cfg, "integrator", integrator), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "initial_noise", 0.3), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "seed", seed), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "dt", 0.05), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "rtol", 1e-6), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "atol", 1e-8), QF_OK);
}

static void test_same_seed_same_bits(void **state)
{
    (void)state;
    for (size_t k = 0; k < N_INTEGRATORS; k++) {
        qf_chain_config cfg;
        noisy_config(&cfg, integrators[k], 12345);
        qf_chain *a = make_chain(&cfg), *b = make_chain(&cfg);
        assert_true(hash_of(a) == hash_of(b));
        assert_int_equal(qf_chain_step(a, 20), QF_OK);
        assert_int_equal(qf_chain_step(b, 20), QF_OK);
        assert_true(hash_of(a) == hash_of(b));
        qf_observation oa = observe(a), ob = observe(b);
        assert_memory_equal(&oa, &ob, sizeof oa);
        /* and the hash moves as the state moves */
        uint64_t h = hash_of(a);
        assert_int_equal(qf_chain_step(a, 1), QF_OK);
        assert_true(hash_of(a) != h);
        qf_chain_destroy(a);
        qf_chain_destroy(b);
    }
}

static void test_seed_matters_only_with_noise(void **state)
{
    (void)state;
    qf_chain_config c1, c2;
    noisy_config(&c1, "verlet", 1);
    noisy_config(&c2, "verlet", 2);
    qf_chain *a = make_chain(&c1), *b = make_chain(&c2);
    assert_true(hash_of(a) != hash_of(b));
    assert_int_equal(qf_chain_step(a, 5), QF_OK);
    assert_int_equal(qf_chain_step(b, 5), QF_OK);
    assert_true(hash_of(a) != hash_of(b));
    qf_chain_destroy(a);
    qf_chain_destroy(b);
    /* the noise is within its amplitude, on the free sheets only */
    a = make_chain(&c1);
    double x[13];
    size_t n;
    assert_int_equal(qf_chain_copy_array(a, QF_CHAIN_POSITIONS, x, 13, &n), QF_OK);
    assert_true(x[0] == 0.0); /* the driven top starts at 0 */
    int moved = 0;
    for (size_t i = 1; i < 13; i++) {
        assert_true(fabs(x[i]) <= 0.3);
        moved += x[i] != 0.0;
    }
    assert_int_equal(moved, 12);
    qf_chain_destroy(a);
    /* without noise the seed is not used */
    assert_int_equal(qf_chain_config_set(&c1, "initial_noise", 0), QF_OK);
    assert_int_equal(qf_chain_config_set(&c2, "initial_noise", 0), QF_OK);
    a = make_chain(&c1);
    b = make_chain(&c2);
    assert_int_equal(qf_chain_step(a, 5), QF_OK);
    assert_int_equal(qf_chain_step(b, 5), QF_OK);
    assert_true(hash_of(a) == hash_of(b));
    qf_chain_destroy(a);
    qf_chain_destroy(b);
}

/* step(n) is n x step(1), and any grouping in between, for every integrator. */
static void test_grouping_of_steps(void **state)
{
    (void)state;
    for (size_t k = 0; k < N_INTEGRATORS; k++) {
        qf_chain_config cfg;
        noisy_config(&cfg, integrators[k], 7);
        qf_chain *a = make_chain(&cfg), *b = make_chain(&cfg), *c = make_chain(&cfg);
        assert_int_equal(qf_chain_step(a, 12), QF_OK);
        for (int i = 0; i < 12; i++)
            assert_int_equal(qf_chain_step(b, 1), QF_OK);
        assert_int_equal(qf_chain_step(c, 5), QF_OK);
        assert_int_equal(qf_chain_step(c, 0), QF_OK);
        assert_int_equal(qf_chain_step(c, 7), QF_OK);
        if (hash_of(a) != hash_of(b) || hash_of(a) != hash_of(c)) {
            print_error("integrator %s: grouping changed the bits\n", integrators[k]);
            fail();
        }
        qf_chain_stats sa, sb;
        sa.struct_size = sb.struct_size = sizeof sa;
        assert_int_equal(qf_chain_stats_get(a, &sa), QF_OK);
        assert_int_equal(qf_chain_stats_get(b, &sb), QF_OK);
        assert_true(sa.steps == 12 && sb.steps == 12);
        assert_true(sa.rhs_evaluations == sb.rhs_evaluations);
        qf_chain_destroy(a);
        qf_chain_destroy(b);
        qf_chain_destroy(c);
    }
}

/* advance(T) lands on time + T exactly; run() lands on duration exactly and then idles. */
static void test_advance_and_run_land_exactly(void **state)
{
    (void)state;
    for (size_t k = 0; k < N_INTEGRATORS; k++) {
        qf_chain_config cfg;
        noisy_config(&cfg, integrators[k], 3);
        qf_chain *c = make_chain(&cfg);
        const double spans[] = {0.5, 0.123, 0.05, 0.01, 1.0 / 3.0};
        double t = 0;
        uint64_t steps = 0;
        for (size_t j = 0; j < sizeof spans / sizeof *spans; j++) {
            t = observe(c).time + spans[j];
            assert_int_equal(qf_chain_advance(c, spans[j]), QF_OK);
            qf_observation o = observe(c);
            assert_true(o.time == t);
            /* whole steps of dt plus at most one shortened one */
            uint64_t taken = o.step - steps;
            assert_true(taken == (uint64_t)ceil(spans[j] / 0.05 - 1e-9));
            steps = o.step;
        }
        assert_true(t < 2.0);
        assert_int_equal(qf_chain_run(c), QF_OK);
        qf_observation o = observe(c);
        assert_true(o.time == 2.0);
        uint64_t h = hash_of(c);
        assert_int_equal(qf_chain_run(c), QF_OK); /* already there */
        assert_true(hash_of(c) == h);
        qf_chain_destroy(c);
    }
    /* run from the start reaches duration in ceil(duration/dt) steps */
    qf_chain_config cfg;
    noisy_config(&cfg, "verlet", 3);
    assert_int_equal(qf_chain_config_set(&cfg, "duration", 1.01), QF_OK);
    qf_chain *c = make_chain(&cfg);
    assert_int_equal(qf_chain_run(c), QF_OK);
    qf_observation o = observe(c);
    assert_true(o.time == 1.01);
    assert_true(o.step == 21);
    qf_chain_destroy(c);
}

typedef struct job {
    qf_chain_config cfg;
    uint64_t hash;
    qf_status status;
} job;

static void *run_job(void *arg)
{
    job *j = arg;
    qf_chain *c = NULL;
    j->status = qf_chain_create(&j->cfg, &c, NULL, 0);
    if (j->status != QF_OK)
        return NULL;
    for (int i = 0; i < 40 && j->status == QF_OK; i++)
        j->status = qf_chain_step(c, 5);
    if (j->status == QF_OK)
        j->status = qf_chain_state_hash(c, &j->hash);
    qf_chain_destroy(c);
    return NULL;
}

static void test_threads_are_independent(void **state)
{
    (void)state;
    job seq[2], par[2];
    noisy_config(&seq[0].cfg, "verlet", 11);
    noisy_config(&seq[1].cfg, "rkf45", 22);
    assert_int_equal(qf_chain_config_set(&seq[0].cfg, "layers", 200), QF_OK);
    par[0] = seq[0];
    par[1] = seq[1];
    run_job(&seq[0]);
    run_job(&seq[1]);
    assert_int_equal(seq[0].status, QF_OK);
    assert_int_equal(seq[1].status, QF_OK);
    pthread_t t[2];
    assert_int_equal(pthread_create(&t[0], NULL, run_job, &par[0]), 0);
    assert_int_equal(pthread_create(&t[1], NULL, run_job, &par[1]), 0);
    assert_int_equal(pthread_join(t[0], NULL), 0);
    assert_int_equal(pthread_join(t[1], NULL), 0);
    assert_int_equal(par[0].status, QF_OK);
    assert_int_equal(par[1].status, QF_OK);
    assert_true(par[0].hash == seq[0].hash);
    assert_true(par[1].hash == seq[1].hash);
    assert_true(seq[0].hash != seq[1].hash);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_same_seed_same_bits),
        cmocka_unit_test(test_seed_matters_only_with_noise),
        cmocka_unit_test(test_grouping_of_steps),
        cmocka_unit_test(test_advance_and_run_land_exactly),
        cmocka_unit_test(test_threads_are_independent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
