/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Free stepping (docs/chain.md, "Integrators"): without a dt the adaptive integrators take
 * their own steps: a step is one accepted step, the effective dt is NaN, advance and run land
 * on their end time, and the observer sees each step; an output interval the user gives
 * does not throttle dop853 (its steps inside an interval stay its own).
 */
#include "chain_contract.h"

static const char *const adaptive[] = {"rkf45", "rk8pd", "dop853"};

/* The peer's smooth case: damping 0.5, top at 0.5, from rest; the old automatic dt of this
 * case is 0.02 (0.02/omega0, omega0 = 1). */
static void smooth_config(qf_chain_config *cfg, const char *integrator)
{
    small_config(cfg, 20);
    assert_int_equal(qf_chain_config_set(cfg, "damping", 0.5), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "velocity", 0.5), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "duration", 20), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "rtol", 1e-6), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "atol", 1e-9), QF_OK);
    assert_int_equal(qf_chain_config_set_string(cfg, "integrator", integrator), QF_OK);
}

static qf_chain_stats stats_of(const qf_chain *c)
{
    qf_chain_stats st;
    st.struct_size = sizeof st;
    assert_int_equal(qf_chain_stats_get(c, &st), QF_OK);
    return st;
}

static int count_observer(const qf_observation *obs, void *user)
{
    (void)obs;
    ++*(uint64_t *)user;
    return 0;
}

static void test_a_step_is_an_accepted_step(void **state)
{
    (void)state;
    for (size_t k = 0; k < sizeof adaptive / sizeof *adaptive; k++) {
        qf_chain_config cfg;
        smooth_config(&cfg, adaptive[k]);
        qf_chain *c = make_chain(&cfg);
        qf_chain_config eff;
        eff.struct_size = sizeof eff;
        assert_int_equal(qf_chain_get_config(c, &eff), QF_OK);
        assert_true(isnan(eff.dt));
        assert_true(isnan(stats_of(c).dt));
        uint64_t seen = 0;
        assert_int_equal(qf_chain_set_observer(c, count_observer, &seen, 1), QF_OK);
        assert_status(qf_chain_step(c, 7), QF_OK, qf_chain_last_error(c));
        qf_chain_stats st = stats_of(c);
        assert_int_equal(st.steps, 7);
        assert_int_equal(st.internal_steps, 7);
        assert_int_equal(seen, 7);
        double t = observe(c).time;
        assert_true(t > 0 && isfinite(t));
        qf_chain_destroy(c);
    }
}

/* advance and run end exactly on their end time, in far fewer steps than the old automatic
 * dt took (1000 intervals of 0.02 over the duration 20). */
static void test_advance_lands_and_is_not_throttled(void **state)
{
    (void)state;
    for (size_t k = 0; k < sizeof adaptive / sizeof *adaptive; k++) {
        qf_chain_config cfg;
        smooth_config(&cfg, adaptive[k]);
        qf_chain *c = make_chain(&cfg);
        assert_status(qf_chain_advance(c, 3.7), QF_OK, qf_chain_last_error(c));
        assert_true(observe(c).time == 3.7);
        assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
        assert_true(observe(c).time == 20.0);
        qf_chain_stats st = stats_of(c);
        printf("# %s: %llu steps over the duration 20\n", adaptive[k],
               (unsigned long long)st.steps);
        assert_int_equal(st.steps, st.internal_steps);
        assert_true(st.steps < 1000 / 4);
        qf_chain_destroy(c);
    }
}

/* With an output interval dop853 keeps its own steps: over many short intervals it takes at
 * most one step more per interval than stepping freely (the one cut short to land). */
static void test_output_interval_keeps_own_steps(void **state)
{
    (void)state;
    qf_chain_config cfg;
    smooth_config(&cfg, "dop853");
    qf_chain *free_run = make_chain(&cfg);
    assert_status(qf_chain_run(free_run), QF_OK, qf_chain_last_error(free_run));
    uint64_t free_steps = stats_of(free_run).internal_steps;
    assert_int_equal(qf_chain_config_set(&cfg, "dt", 2.0), QF_OK);
    qf_chain *c = make_chain(&cfg);
    assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
    qf_chain_stats st = stats_of(c);
    printf("# dop853: %llu steps free, %llu in 10 intervals of 2\n",
           (unsigned long long)free_steps, (unsigned long long)st.internal_steps);
    assert_int_equal(st.steps, 10);
    assert_true(st.internal_steps <= free_steps + 10);
    qf_chain_destroy(free_run);
    qf_chain_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_step_is_an_accepted_step),
        cmocka_unit_test(test_advance_lands_and_is_not_throttled),
        cmocka_unit_test(test_output_interval_keeps_own_steps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
