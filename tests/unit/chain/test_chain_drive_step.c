/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A drive that speeds the top up must not leave the step behind. The automatic dt resolves
 * the top dragged over the washboard (k |V| dt <= 0.25 rad): configured at 1 m/s (dt = 0.02 s)
 * and driven at 100 m/s, a step crossed 2 rad and the run reported 13 sliding interfaces
 * and mu = 0.769 against 11 and 0.909 when configured at 100. Now an automatic dt is derived
 * again from the drive's velocity (shrinking only; an advance recounts the rest of its span),
 * and a fixed dt, the host's, refuses a drive that makes it coarser than the configuration
 * did (0.25 rad per step or the configured velocity's, whichever is larger).
 */
#include "chain_contract.h"

typedef struct speed_up {
    uint64_t from_step;
    double velocity;
} speed_up;

static int speed_drive(qf_drive *d, void *user)
{
    const speed_up *s = user;
    if (d->step >= s->from_step)
        d->velocity = s->velocity;
    return 0;
}

static qf_chain_config at_velocity(double velocity, double dt)
{
    qf_chain_config cfg;
    small_config(&cfg, 10);
    assert_int_equal(qf_chain_config_set(&cfg, "velocity", velocity), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "dt", dt), QF_OK);
    return cfg;
}

static double dt_of(const qf_chain *c)
{
    qf_chain_config e;
    e.struct_size = sizeof e;
    assert_int_equal(qf_chain_get_config(c, &e), QF_OK);
    qf_chain_stats st = {.struct_size = sizeof st};
    assert_int_equal(qf_chain_stats_get(c, &st), QF_OK);
    assert_true(st.dt == e.dt);
    return e.dt;
}

/* Driven at 100 m/s from the start, a chain configured at 1 m/s is the chain configured at
 * 100 m/s, bit for bit: the same dt, the same steps. */
static void test_automatic_dt_follows_the_drive(void **state)
{
    (void)state;
    qf_chain_config slow = at_velocity(1.0, NAN), fast = at_velocity(100.0, NAN);
    qf_chain *driven = make_chain(&slow), *configured = make_chain(&fast);
    assert_close(dt_of(driven), 0.02, 0, 1e-15);        /* 0.02/omega0 at 1 m/s */
    assert_close(dt_of(configured), 0.0025, 0, 1e-15);  /* 0.25/(k V) at 100 m/s */
    speed_up s = {0, 100.0};
    assert_int_equal(qf_chain_set_drive(driven, speed_drive, &s), QF_OK);
    assert_status(qf_chain_advance(driven, 20.0), QF_OK, qf_chain_last_error(driven));
    assert_status(qf_chain_advance(configured, 20.0), QF_OK, qf_chain_last_error(configured));
    assert_close(dt_of(driven), 0.0025, 0, 1e-15);
    qf_observation a = observe(driven), b = observe(configured);
    assert_true(a.step == 8000 && b.step == 8000 && a.time == 20.0);
    assert_true(hash_of(driven) == hash_of(configured));
    /* slower again, the step stays: it is still valid */
    s.velocity = 1.0;
    assert_status(qf_chain_step(driven, 3), QF_OK, qf_chain_last_error(driven));
    assert_close(dt_of(driven), 0.0025, 0, 1e-15);
    qf_chain_destroy(driven);
    qf_chain_destroy(configured);
}

/* A speed-up during an advance: the rest of the span is recounted in the new steps, and the
 * call still lands on its end. */
static void test_advance_recounts_after_a_speed_up(void **state)
{
    (void)state;
    qf_chain_config cfg = at_velocity(1.0, NAN);
    qf_chain *c = make_chain(&cfg);
    speed_up s = {10, 100.0};
    assert_int_equal(qf_chain_set_drive(c, speed_drive, &s), QF_OK);
    assert_status(qf_chain_advance(c, 1.0), QF_OK, qf_chain_last_error(c));
    qf_observation o = observe(c);
    assert_true(o.step == 10 + 320); /* 10 steps of 0.02 s, then 0.8 s in steps of 0.0025 s */
    assert_true(o.time == 1.0);
    qf_chain_destroy(c);
}

/* A speed-up the step budget cannot follow fails, naming it; the state reached is kept. */
static void test_speed_up_beyond_the_budget(void **state)
{
    (void)state;
    qf_chain_config cfg = at_velocity(1.0, NAN);
    qf_chain *c = make_chain(&cfg);
    speed_up s = {3, 1e200};
    assert_int_equal(qf_chain_set_drive(c, speed_drive, &s), QF_OK);
    assert_status(qf_chain_advance(c, 1.0), QF_ERR_OUT_OF_RANGE, qf_chain_last_error(c));
    assert_mentions(qf_chain_last_error(c), "qf_chain_advance");
    assert_mentions(qf_chain_last_error(c), "at most 2^42");
    qf_observation o = observe(c);
    assert_true(o.step == 3);
    assert_true(o.sliding_velocity == 1e200); /* the drive's values were taken, dt with them */
    assert_close(dt_of(c), 0.25 / 1e200, 0, 1e-15);
    qf_chain_destroy(c);
}

/* A fixed dt: the drive may go up to 0.25 rad per step (12.5 m/s at dt = 0.02 s, k = 1) or
 * to the configured velocity's resolution, not beyond; the refusal names both. */
static void test_fixed_dt_refuses_a_coarser_step(void **state)
{
    (void)state;
    qf_chain_config cfg = at_velocity(1.0, 0.02);
    qf_chain *c = make_chain(&cfg);
    speed_up s = {2, 12.5};
    assert_int_equal(qf_chain_set_drive(c, speed_drive, &s), QF_OK);
    assert_status(qf_chain_step(c, 5), QF_OK, qf_chain_last_error(c));
    s.velocity = 12.6;
    assert_status(qf_chain_step(c, 5), QF_ERR_INVALID_ARGUMENT, qf_chain_last_error(c));
    const char *msg = qf_chain_last_error(c);
    assert_mentions(msg, "drive callback set velocity = 12.6 m/s before step 5");
    assert_mentions(msg, "fixed dt = 0.02 s");
    assert_mentions(msg, "0.252 rad");
    assert_mentions(msg, "<= 12.5 m/s");
    assert_true(observe(c).step == 5 && observe(c).sliding_velocity == 12.5);
    assert_true(dt_of(c) == 0.02);
    s.velocity = -12.5; /* either direction */
    assert_status(qf_chain_step(c, 1), QF_OK, qf_chain_last_error(c));
    qf_chain_destroy(c);

    /* configured at 50 m/s with dt = 0.02 s (1 rad per step, the host's choice): up to 50 */
    cfg = at_velocity(50.0, 0.02);
    c = make_chain(&cfg);
    s = (speed_up){0, 50.0};
    assert_int_equal(qf_chain_set_drive(c, speed_drive, &s), QF_OK);
    assert_status(qf_chain_step(c, 2), QF_OK, qf_chain_last_error(c));
    s.velocity = 50.5;
    assert_status(qf_chain_step(c, 2), QF_ERR_INVALID_ARGUMENT, qf_chain_last_error(c));
    assert_mentions(qf_chain_last_error(c), "<= 50 m/s");
    qf_chain_destroy(c);
}

/* In the stress drive the velocity is not the drive's: nothing to follow. */
static void test_stress_drive_keeps_its_step(void **state)
{
    (void)state;
    qf_chain_config cfg = at_velocity(1.0, NAN);
    assert_int_equal(qf_chain_config_set_string(&cfg, "drive", "stress"), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "shear_stress", 0.5), QF_OK);
    qf_chain *c = make_chain(&cfg);
    double dt = dt_of(c);
    speed_up s = {0, 1e6};
    assert_int_equal(qf_chain_set_drive(c, speed_drive, &s), QF_OK);
    assert_status(qf_chain_step(c, 3), QF_OK, qf_chain_last_error(c));
    assert_true(dt_of(c) == dt);
    qf_chain_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_automatic_dt_follows_the_drive),
        cmocka_unit_test(test_advance_recounts_after_a_speed_up),
        cmocka_unit_test(test_speed_up_beyond_the_budget),
        cmocka_unit_test(test_fixed_dt_refuses_a_coarser_step),
        cmocka_unit_test(test_stress_drive_keeps_its_step),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
