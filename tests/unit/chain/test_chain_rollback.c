/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A step that makes the state non-finite returns QF_ERR_UNSTABLE naming the step and restores
 * the state the call started from: the same hash, the same observation, and (for the
 * fixed-step schemes, whose whole state the handle holds) the same bits afterwards as a
 * chain that never attempted the failed call. The blow-up is provoked through the drive: a
 * finite but huge top velocity makes the dissipation rate overflow. A drive may not make a
 * fixed dt coarser than the configuration did, so the chains are configured at that velocity
 * and the drive holds the top at 50 m/s until the bomb.
 */
#include <stdio.h>

#include "chain_contract.h"

typedef struct bomb {
    uint64_t at_step; /* drive velocity 1e200 from this step on, 50 m/s before */
} bomb;

static int bomb_drive(qf_drive *d, void *user)
{
    const bomb *b = user;
    d->velocity = d->step >= b->at_step ? 1e200 : 50.0;
    return 0;
}

static const bomb never = {UINT64_MAX};

static qf_chain *rollback_chain(const char *integrator)
{
    qf_chain_config cfg;
    small_config(&cfg, 6);
    assert_int_equal(qf_chain_config_set_string(&cfg, "integrator", integrator), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "dt", 0.05), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "average_time", 1.0), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "initial_noise", 0.2), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "velocity", 1e200), QF_OK);
    qf_chain *c = make_chain(&cfg);
    assert_int_equal(qf_chain_set_drive(c, bomb_drive, (void *)&never), QF_OK);
    return c;
}

static void rollback_case(const char *integrator, uint64_t warm, int exact_after)
{
    qf_chain *c = rollback_chain(integrator), *ref = rollback_chain(integrator);
    assert_int_equal(qf_chain_step(c, warm), QF_OK);
    assert_int_equal(qf_chain_step(ref, warm), QF_OK);
    uint64_t h = hash_of(c);
    qf_observation before = observe(c);
    double mean_before[7], mean_after[7];
    size_t n;
    assert_int_equal(qf_chain_copy_array(c, QF_CHAIN_MEAN_VELOCITIES, mean_before, 7, &n),
                     QF_OK);

    /* blow up in the 10th step of a call that crosses a few window snapshots */
    bomb b = {warm + 9};
    assert_int_equal(qf_chain_set_drive(c, bomb_drive, &b), QF_OK);
    assert_int_equal(qf_chain_step(c, 30), QF_ERR_UNSTABLE);
    char step[32];
    snprintf(step, sizeof step, "step %llu", (unsigned long long)(warm + 9));
    assert_mentions(qf_chain_last_error(c), step);
    assert_mentions(qf_chain_last_error(c), integrator);

    /* restored: state, observation (window averages included), stats' step count */
    assert_true(hash_of(c) == h);
    qf_observation after = observe(c);
    assert_memory_equal(&after, &before, sizeof after);
    assert_int_equal(qf_chain_copy_array(c, QF_CHAIN_MEAN_VELOCITIES, mean_after, 7, &n),
                     QF_OK);
    assert_memory_equal(mean_after, mean_before, sizeof mean_after);
    qf_chain_stats st;
    st.struct_size = sizeof st;
    assert_int_equal(qf_chain_stats_get(c, &st), QF_OK);
    assert_true(st.steps == warm);

    /* and it continues like a chain that never failed */
    assert_int_equal(qf_chain_set_drive(c, NULL, NULL), QF_OK); /* the restored 50 m/s stays */
    assert_int_equal(qf_chain_step(c, 30), QF_OK);
    assert_int_equal(qf_chain_step(ref, 30), QF_OK);
    if (exact_after) {
        if (hash_of(c) != hash_of(ref)) {
            print_error("%s: bits differ after a rollback and 30 more steps\n", integrator);
            fail();
        }
    } else {
        qf_observation oc = observe(c), or = observe(ref);
        assert_close(oc.input_work, or.input_work, 1e-9, 1e-6);
    }
    qf_chain_destroy(c);
    qf_chain_destroy(ref);
}

/* The window ring is still filling (warm-up shorter than average_time). */
static void test_rollback_early(void **state)
{
    (void)state;
    rollback_case("verlet", 5, 1);
    rollback_case("rk4", 5, 1);
    rollback_case("rkf45", 5, 0);
}

/* The ring is full: the failed call's snapshots overwrote the oldest ones. */
static void test_rollback_with_full_window(void **state)
{
    (void)state;
    rollback_case("verlet", 100, 1);
    rollback_case("rk4", 100, 1);
    rollback_case("rkf45", 100, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rollback_early),
        cmocka_unit_test(test_rollback_with_full_window),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
