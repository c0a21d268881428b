/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Drive and observe callbacks: when they are called and with what, what a drive may change,
 * the return-value protocol (0 continue, > 0 QF_STOPPED, < 0 QF_ERR_ABORTED), the lock that
 * refuses mutating calls from inside a callback and lets read-only ones through.
 */
#include <stdio.h>

#include "chain_contract.h"

#define MAX_CALLS 64

typedef struct recorder {
    size_t calls;
    uint64_t step[MAX_CALLS];
    double time[MAX_CALLS];
    int stop_at;  /* call index at which to return `verdict` (-1: never) */
    int verdict;
    double velocity, shear_stress, pressure; /* NaN: leave as given */
    qf_chain *chain;
    qf_observation obs[MAX_CALLS];
    qf_observation pulled[MAX_CALLS];
} recorder;

static void recorder_init(recorder *r, qf_chain *c)
{
    memset(r, 0, sizeof *r);
    r->stop_at = -1;
    r->velocity = r->shear_stress = r->pressure = NAN;
    r->chain = c;
}

static int record_drive(qf_drive *d, void *user)
{
    recorder *r = user;
    assert_int_equal(d->struct_size, sizeof *d);
    assert_true(r->calls < MAX_CALLS);
    r->step[r->calls] = d->step;
    r->time[r->calls] = d->time;
    /* the chain has not stepped yet: its observation shows the state before this step */
    if (r->chain) {
        qf_observation o = observe(r->chain);
        assert_true(o.step == d->step);
        assert_true(o.time == d->time);
    }
    if (!isnan(r->velocity))
        d->velocity = r->velocity;
    if (!isnan(r->shear_stress))
        d->shear_stress = r->shear_stress;
    if (!isnan(r->pressure))
        d->pressure = r->pressure;
    return (int)r->calls++ == r->stop_at ? r->verdict : 0;
}

static int record_observe(const qf_observation *o, void *user)
{
    recorder *r = user;
    assert_true(r->calls < MAX_CALLS);
    assert_int_equal(o->struct_size, sizeof *o);
    r->step[r->calls] = o->step;
    r->time[r->calls] = o->time;
    r->obs[r->calls] = *o;
    r->pulled[r->calls] = observe(r->chain); /* pull form inside the callback */
    return (int)r->calls++ == r->stop_at ? r->verdict : 0;
}

static qf_chain *small_chain(const char *drive)
{
    qf_chain_config cfg;
    small_config(&cfg, 5);
    assert_int_equal(qf_chain_config_set_string(&cfg, "drive", drive), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "shear_stress", 0.3), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "dt", 0.05), QF_OK);
    return make_chain(&cfg);
}

/* Before every step, with the index and start time of the coming step. */
static void test_drive_called_before_every_step(void **state)
{
    (void)state;
    qf_chain *c = small_chain("velocity");
    recorder r;
    recorder_init(&r, c);
    assert_int_equal(qf_chain_set_drive(c, record_drive, &r), QF_OK);
    assert_int_equal(qf_chain_step(c, 4), QF_OK);
    assert_int_equal(qf_chain_step(c, 1), QF_OK);
    assert_int_equal(qf_chain_advance(c, 0.12), QF_OK); /* 0.05 + 0.05 + 0.02 */
    assert_int_equal(r.calls, 8);
    double t = 0;
    for (size_t i = 0; i < r.calls; i++) {
        assert_true(r.step[i] == i);
        assert_true(r.time[i] == t); /* the same sum the chain forms */
        t += i < 7 ? 0.05 : 0.02;
    }
    /* removing it stops the calls */
    assert_int_equal(qf_chain_set_drive(c, NULL, NULL), QF_OK);
    assert_int_equal(qf_chain_step(c, 3), QF_OK);
    assert_int_equal(r.calls, 8);
    qf_chain_destroy(c);
}

/* The drive can change the velocity, the shear stress and the pressure of a step. */
static void test_drive_changes_take_effect(void **state)
{
    (void)state;
    /* velocity: the top moves at the new speed (ramp_time = 0) */
    qf_chain *c = small_chain("velocity");
    recorder r;
    recorder_init(&r, NULL);
    r.velocity = 7.5;
    r.pressure = 2.0;
    assert_int_equal(qf_chain_set_drive(c, record_drive, &r), QF_OK);
    double x[6];
    size_t n = 0;
    assert_int_equal(qf_chain_step(c, 2), QF_OK);
    assert_int_equal(qf_chain_copy_array(c, QF_CHAIN_POSITIONS, x, 6, &n), QF_OK);
    qf_observation o = observe(c);
    assert_close(o.sliding_velocity, 7.5, 0, 1e-15);
    assert_close(x[0], 7.5 * o.time, 0, 1e-12);
    assert_true(o.normal_stress == 2.0);
    assert_close(o.friction_coefficient, o.shear_stress / 2.0, 0, 1e-15);
    /* the change persists for the following steps without the callback */
    assert_int_equal(qf_chain_set_drive(c, NULL, NULL), QF_OK);
    assert_int_equal(qf_chain_step(c, 1), QF_OK);
    o = observe(c);
    assert_close(o.sliding_velocity, 7.5, 0, 1e-15);
    assert_true(o.normal_stress == 2.0);
    qf_chain_destroy(c);

    /* shear stress: in the stress drive the top stress is the applied one */
    c = small_chain("stress");
    recorder_init(&r, NULL);
    r.shear_stress = 0.45;
    assert_int_equal(qf_chain_set_drive(c, record_drive, &r), QF_OK);
    assert_int_equal(qf_chain_step(c, 10), QF_OK);
    o = observe(c);
    assert_close(o.shear_stress, 0.45, 0, 1e-12);
    /* and the (larger) stress pushes the free top forward, doing work on it */
    assert_int_equal(qf_chain_copy_array(c, QF_CHAIN_POSITIONS, x, 6, &n), QF_OK);
    assert_true(x[0] > 0 && o.sliding_velocity > 0 && o.input_work > 0);
    qf_chain_destroy(c);
}

/* Bad values from a drive: QF_ERR_INVALID_ARGUMENT naming the field; the step is not taken. */
static void test_drive_bad_values(void **state)
{
    (void)state;
    struct {
        const char *field;
        double velocity, shear_stress, pressure;
    } cases[] = {
        {"velocity", HUGE_VAL, NAN, NAN},
        {"velocity", -HUGE_VAL, NAN, NAN}, {"shear_stress", NAN, HUGE_VAL, NAN},
        {"shear_stress", NAN, -HUGE_VAL, NAN},
        {"pressure", NAN, NAN, 0.0},      {"pressure", NAN, NAN, -1.0},
        {"pressure", NAN, NAN, HUGE_VAL}, {"pressure", NAN, NAN, -0.0},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        qf_chain *c = small_chain("velocity");
        assert_int_equal(qf_chain_step(c, 2), QF_OK);
        uint64_t h = hash_of(c);
        recorder r;
        recorder_init(&r, NULL);
        /* NaN in the table means "leave as given" (NaN itself: test_drive_nan_velocity) */
        r.velocity = cases[k].velocity;
        r.shear_stress = cases[k].shear_stress;
        r.pressure = cases[k].pressure;
        assert_int_equal(qf_chain_set_drive(c, record_drive, &r), QF_OK);
        assert_int_equal(qf_chain_step(c, 3), QF_ERR_INVALID_ARGUMENT);
        assert_mentions(qf_chain_last_error(c), cases[k].field);
        assert_mentions(qf_chain_last_error(c), "step 2");
        /* and only that field: the host must learn which value was bad */
        const char *fields[] = {"velocity", "shear_stress", "pressure"};
        for (size_t j = 0; j < 3; j++)
            if (strcmp(fields[j], cases[k].field) != 0 &&
                strstr(qf_chain_last_error(c), fields[j]) != NULL) {
                print_error("message \"%s\" names '%s' too\n", qf_chain_last_error(c),
                            fields[j]);
                fail();
            }
        assert_true(hash_of(c) == h);
        /* usable afterwards */
        assert_int_equal(qf_chain_set_drive(c, NULL, NULL), QF_OK);
        assert_int_equal(qf_chain_step(c, 1), QF_OK);
        qf_chain_destroy(c);
    }
}

static int nan_velocity_drive(qf_drive *d, void *user)
{
    (void)user;
    d->velocity = NAN;
    return 0;
}

static void test_drive_nan_velocity(void **state)
{
    (void)state;
    qf_chain *c = small_chain("velocity");
    uint64_t h = hash_of(c);
    assert_int_equal(qf_chain_set_drive(c, nan_velocity_drive, NULL), QF_OK);
    assert_int_equal(qf_chain_step(c, 1), QF_ERR_INVALID_ARGUMENT);
    assert_mentions(qf_chain_last_error(c), "velocity");
    assert_mentions(qf_chain_last_error(c), "step 0");
    assert_true(hash_of(c) == h);
    qf_chain_destroy(c);
}

/* > 0 stops cleanly before the step; the chain is as if stepped that far and continues. */
static void test_drive_stop_and_abort(void **state)
{
    (void)state;
    qf_chain *a = small_chain("velocity"), *b = small_chain("velocity");
    recorder r;
    recorder_init(&r, NULL);
    r.stop_at = 3;
    r.verdict = 1;
    assert_int_equal(qf_chain_set_drive(a, record_drive, &r), QF_OK);
    assert_int_equal(qf_chain_step(a, 10), QF_STOPPED);
    assert_int_equal(observe(a).step, 3);
    assert_int_equal(qf_chain_step(b, 3), QF_OK);
    assert_true(hash_of(a) == hash_of(b));
    assert_int_equal(qf_chain_step(a, 7), QF_OK);
    assert_int_equal(qf_chain_step(b, 7), QF_OK);
    assert_true(hash_of(a) == hash_of(b));
    /* < 0 aborts with a message naming the value and the step */
    r.stop_at = (int)r.calls + 2;
    r.verdict = -5;
    assert_int_equal(qf_chain_step(a, 10), QF_ERR_ABORTED);
    assert_mentions(qf_chain_last_error(a), "-5");
    assert_mentions(qf_chain_last_error(a), "drive");
    assert_int_equal(observe(a).step, 12);
    assert_int_equal(qf_chain_step(b, 2), QF_OK);
    assert_true(hash_of(a) == hash_of(b));
    /* a successful call clears the message */
    assert_int_equal(qf_chain_step(a, 1), QF_OK);
    assert_string_equal(qf_chain_last_error(a), "");
    qf_chain_destroy(a);
    qf_chain_destroy(b);
}

/* Every N steps, with the right step numbers and the same record as the pull form. */
static void test_observer_every_n(void **state)
{
    (void)state;
    qf_chain *c = small_chain("velocity");
    recorder r;
    recorder_init(&r, c);
    assert_int_equal(qf_chain_set_observer(c, record_observe, &r, 3), QF_OK);
    assert_int_equal(qf_chain_step(c, 10), QF_OK);
    assert_int_equal(qf_chain_step(c, 2), QF_OK);
    assert_int_equal(r.calls, 4);
    for (size_t i = 0; i < r.calls; i++) {
        assert_true(r.step[i] == 3 * (i + 1));
        assert_memory_equal(&r.obs[i], &r.pulled[i], sizeof(qf_observation));
    }
    /* the last one (after step 12) is also what a pull after the call returns */
    qf_observation now = observe(c);
    assert_memory_equal(&r.obs[3], &now, sizeof now);
    /* every_n_steps = 0 is refused and keeps the registered observer */
    assert_int_equal(qf_chain_set_observer(c, record_observe, &r, 0), QF_ERR_OUT_OF_RANGE);
    assert_mentions(qf_chain_last_error(c), "every_n_steps");
    assert_int_equal(qf_chain_step(c, 3), QF_OK);
    assert_int_equal(r.calls, 5);
    assert_true(r.step[4] == 15);
    qf_chain_destroy(c);
}

/* advance's shortened last step: the observer sees the time the call lands on. */
static void test_observer_sees_landing_time(void **state)
{
    (void)state;
    const double spans[] = {0.12, 0.3, 1.0 / 3.0, 0.7, 2.0 / 7.0};
    for (size_t k = 0; k < sizeof spans / sizeof *spans; k++) {
        qf_chain *c = small_chain("velocity");
        recorder r;
        recorder_init(&r, c);
        assert_int_equal(qf_chain_set_observer(c, record_observe, &r, 1), QF_OK);
        assert_int_equal(qf_chain_step(c, 1), QF_OK);
        double t_end = observe(c).time + spans[k];
        assert_int_equal(qf_chain_advance(c, spans[k]), QF_OK);
        qf_observation now = observe(c);
        assert_true(now.time == t_end);
        assert_memory_equal(&r.obs[r.calls - 1], &now, sizeof now);
        qf_chain_destroy(c);
    }
}

/* Observer > 0: stops after the step it saw; < 0: aborts with a message. */
static void test_observer_stop_and_abort(void **state)
{
    (void)state;
    qf_chain *a = small_chain("velocity"), *b = small_chain("velocity");
    recorder r;
    recorder_init(&r, a);
    r.stop_at = 1;
    r.verdict = 2;
    assert_int_equal(qf_chain_set_observer(a, record_observe, &r, 2), QF_OK);
    assert_int_equal(qf_chain_step(a, 10), QF_STOPPED);
    assert_int_equal(observe(a).step, 4);
    assert_int_equal(qf_chain_step(b, 4), QF_OK);
    assert_true(hash_of(a) == hash_of(b));
    r.stop_at = 3;
    r.verdict = -1;
    assert_int_equal(qf_chain_run(a), QF_ERR_ABORTED);
    assert_mentions(qf_chain_last_error(a), "observe");
    assert_mentions(qf_chain_last_error(a), "-1");
    assert_int_equal(observe(a).step, 8);
    assert_int_equal(qf_chain_step(b, 4), QF_OK);
    assert_true(hash_of(a) == hash_of(b));
    qf_chain_destroy(a);
    qf_chain_destroy(b);
}

/* Mutating calls from inside callbacks: QF_ERR_BUSY, nothing changes. Read-only ones work. */
typedef struct intruder {
    qf_chain *c;
    size_t calls;
    qf_status seen[8];
    int observer_calls;
} intruder;

static int intrude(qf_chain *c, intruder *in)
{
    in->seen[0] = qf_chain_step(c, 1);
    in->seen[1] = qf_chain_set_drive(c, NULL, NULL);
    in->seen[2] = qf_chain_set_observer(c, NULL, NULL, 1);
    in->seen[3] = qf_chain_advance(c, 1.0);
    in->seen[4] = qf_chain_run(c);
    qf_chain_destroy(c); /* ignored while busy (ASan would catch a free) */
    /* read-only calls */
    qf_observation o;
    o.struct_size = sizeof o;
    double buf[6];
    size_t n;
    uint64_t u, w;
    qf_chain_stats st;
    st.struct_size = sizeof st;
    qf_chain_config cfg;
    cfg.struct_size = sizeof cfg;
    in->seen[5] = qf_chain_observe(c, &o) | qf_chain_copy_array(c, QF_CHAIN_VELOCITIES, buf, 6, &n) |
                  qf_chain_sliding_interfaces(c, &u, &w) | qf_chain_stats_get(c, &st) |
                  qf_chain_state_hash(c, &u) | qf_chain_get_config(c, &cfg);
    assert_non_null(qf_chain_last_error(c));
    in->calls++;
    return 0;
}

static int intruding_drive(qf_drive *d, void *user)
{
    (void)d;
    intruder *in = user;
    return intrude(in->c, in);
}

static int intruding_observer(const qf_observation *o, void *user)
{
    (void)o;
    intruder *in = user;
    in->observer_calls++;
    return intrude(in->c, in);
}

static void test_mutating_calls_are_busy(void **state)
{
    (void)state;
    for (int which = 0; which < 2; which++) {
        qf_chain *c = small_chain("velocity"), *ref = small_chain("velocity");
        intruder in;
        memset(&in, 0, sizeof in);
        in.c = c;
        if (which == 0)
            assert_int_equal(qf_chain_set_drive(c, intruding_drive, &in), QF_OK);
        else
            assert_int_equal(qf_chain_set_observer(c, intruding_observer, &in, 1), QF_OK);
        assert_int_equal(qf_chain_step(c, 3), QF_OK);
        assert_int_equal(in.calls, 3);
        for (int k = 0; k < 5; k++)
            assert_int_equal(in.seen[k], QF_ERR_BUSY);
        assert_int_equal(in.seen[5], QF_OK);
        assert_mentions(qf_chain_last_error(c), "busy");
        /* nothing changed: same state as three plain steps, callbacks still registered */
        assert_int_equal(qf_chain_step(ref, 3), QF_OK);
        assert_true(hash_of(c) == hash_of(ref));
        assert_int_equal(qf_chain_step(c, 1), QF_OK);
        assert_int_equal(in.calls, 4);
        assert_int_equal(in.observer_calls, which == 1 ? 4 : 0);
        /* and unlocked after the call */
        assert_int_equal(qf_chain_set_drive(c, NULL, NULL), QF_OK);
        assert_int_equal(qf_chain_set_observer(c, NULL, NULL, 1), QF_OK);
        assert_int_equal(qf_chain_step(c, 1), QF_OK);
        assert_int_equal(in.calls, 4);
        qf_chain_destroy(c);
        qf_chain_destroy(ref);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_drive_called_before_every_step),
        cmocka_unit_test(test_drive_changes_take_effect),
        cmocka_unit_test(test_drive_bad_values),
        cmocka_unit_test(test_drive_nan_velocity),
        cmocka_unit_test(test_drive_stop_and_abort),
        cmocka_unit_test(test_observer_every_n),
        cmocka_unit_test(test_observer_sees_landing_time),
        cmocka_unit_test(test_observer_stop_and_abort),
        cmocka_unit_test(test_mutating_calls_are_busy),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
