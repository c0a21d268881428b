/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The handle core every model steps with: the step count of a span and its budget at the
 * edges (2^42 steps per call, dt >= 2^-42 of the end time), the drive callback's protocol,
 * the blank observation (every field after `step` NaN, whatever their number) and the last
 * error, cleared by a call that changes the handle but kept by the callback setters.
 */
#include <string.h>

#include "core/handle.h"
#include "qf_test.h"

static const double two42 = 4398046511104.0; /* 2^42 */

static qf_handle fresh(void)
{
    qf_handle h;
    qf_handle_init(&h, "toy");
    return h;
}

static void assert_mentions(const char *text, const char *needle)
{
    if (strstr(text, needle) == NULL) {
        print_error("\"%s\" does not mention \"%s\"\n", text, needle);
        fail();
    }
}

static void test_budget_constant(void **state)
{
    (void)state;
    assert_true(QF_MAX_STEPS_PER_CALL == (1ull << 42));
    assert_true((double)QF_MAX_STEPS_PER_CALL == two42);
}

/* Whole numbers of steps (to 1e-6 of a step) take that number; a sliver takes one more. */
static void test_count_of_a_span(void **state)
{
    (void)state;
    qf_handle h = fresh();
    uint64_t n = 99;
    assert_status(qf_handle_count_steps(&h, "f", 0, 1.0, 0.1, &n), QF_OK, h.last_error);
    assert_true(n == 10); /* 1/0.1 = 10.000000000000002 in doubles: still 10 */
    assert_status(qf_handle_count_steps(&h, "f", 0, 1.0 + 1e-3, 0.1, &n), QF_OK, h.last_error);
    assert_true(n == 11);
    assert_status(qf_handle_count_steps(&h, "f", 0, 1e-9, 0.1, &n), QF_OK, h.last_error);
    assert_true(n == 1); /* a span shorter than a step is one short step */
    assert_status(qf_handle_count_steps(&h, "f", 5, 5, 0.1, &n), QF_OK, h.last_error);
    assert_true(n == 0);
}

/* 2^42 steps are allowed, 2^42 + 1 refused with the numbers named; nothing is counted. */
static void test_count_at_the_budget(void **state)
{
    (void)state;
    qf_handle h = fresh();
    uint64_t n = 0;
    const double dt = 0.005;
    assert_status(qf_handle_count_steps(&h, "f", 0, two42 * dt, dt, &n), QF_OK, h.last_error);
    assert_true(n == QF_MAX_STEPS_PER_CALL);
    n = 7;
    assert_status(qf_handle_count_steps(&h, "qf_toy_advance", 0, (two42 + 1) * dt, dt, &n),
                  QF_ERR_OUT_OF_RANGE, h.last_error);
    assert_true(n == 0);
    assert_mentions(h.last_error, "qf_toy_advance");
    assert_mentions(h.last_error, "4398046511105 steps");
    assert_mentions(h.last_error, "dt = 0.005 s");
    assert_mentions(h.last_error, "at most 2^42 = 4398046511104 steps");
    /* what overflowed before: a step of 1e-300 s over 12000 s, and a span of 1e30 s */
    assert_status(qf_handle_count_steps(&h, "f", 0, 12000, 1e-300, &n), QF_ERR_OUT_OF_RANGE,
                  h.last_error);
    assert_mentions(h.last_error, "1.2e+304 steps");
    assert_status(qf_handle_count_steps(&h, "f", 0, 1e30, 0.02, &n), QF_ERR_OUT_OF_RANGE,
                  h.last_error);
    assert_status(qf_handle_count_steps(&h, "f", 0, 1e300, 1e-300, &n), QF_ERR_OUT_OF_RANGE,
                  h.last_error); /* span/dt = inf */
    assert_status(qf_handle_count_steps(&h, "f", 1e308, HUGE_VAL, 1, &n), QF_ERR_OUT_OF_RANGE,
                  h.last_error);
    assert_mentions(h.last_error, "must be finite");
}

/* The clock: dt >= 2^-42 of the end time; just below it is refused, naming the bound. */
static void test_clock_resolution(void **state)
{
    (void)state;
    qf_handle h = fresh();
    uint64_t n = 0;
    const double t0 = 0x1p50; /* the clock's spacing is 2^-2 here; 2^-42 t0 = 256 */
    assert_status(qf_handle_count_steps(&h, "f", t0, t0 + 1024, 256.5, &n), QF_OK, h.last_error);
    assert_true(n == 4);
    assert_status(qf_handle_count_steps(&h, "qf_toy_advance", t0, t0 + 1024, 256, &n),
                  QF_ERR_OUT_OF_RANGE, h.last_error);
    assert_mentions(h.last_error, "dt = 256 s");
    assert_mentions(h.last_error, "resolution of the clock");
    assert_mentions(h.last_error, "2^-42 t = 256");
    assert_status(qf_handle_check_steps(&h, "f", t0, 4, 256.5), QF_OK, h.last_error);
    assert_status(qf_handle_check_steps(&h, "f", t0, 1, 256), QF_ERR_OUT_OF_RANGE, h.last_error);
    assert_mentions(h.last_error, "resolution of the clock");
}

/* n steps: up to 2^42 (from t = 0 the clock allows them all), none beyond; dt = 0 is free. */
static void test_check_of_n_steps(void **state)
{
    (void)state;
    qf_handle h = fresh();
    assert_status(qf_handle_check_steps(&h, "f", 0, QF_MAX_STEPS_PER_CALL, 0.02), QF_OK,
                  h.last_error);
    assert_status(qf_handle_check_steps(&h, "qf_toy_step", 0, QF_MAX_STEPS_PER_CALL + 1, 0.02),
                  QF_ERR_OUT_OF_RANGE, h.last_error);
    assert_mentions(h.last_error, "qf_toy_step: n = 4398046511105 steps");
    assert_status(qf_handle_check_steps(&h, "f", 0, UINT64_MAX, 0.02), QF_ERR_OUT_OF_RANGE,
                  h.last_error);
    assert_status(qf_handle_check_steps(&h, "f", 1e300, 10, 0.0), QF_OK, h.last_error);
    assert_status(qf_handle_check_steps(&h, "f", 1e308, 1000, 1e306), QF_ERR_OUT_OF_RANGE,
                  h.last_error); /* ends at inf */
    assert_mentions(h.last_error, "must be finite");
}

typedef struct drive_toy {
    int answer;
    int busy_seen;
    const qf_handle *h;
} drive_toy;

static int toy_drive(qf_drive *d, void *user)
{
    drive_toy *t = user;
    t->busy_seen = t->h->busy;
    d->velocity = 3.0;
    return t->answer;
}

static void test_drive_protocol(void **state)
{
    (void)state;
    qf_handle h = fresh();
    drive_toy t = {0, 0, &h};
    assert_status(qf_handle_set_drive(&h, toy_drive, &t, "f"), QF_OK, h.last_error);
    qf_drive d = {.velocity = 1.0, .pressure = 2.0};
    assert_status(qf_handle_drive(&h, &d, "update", 7, 1.5), QF_OK, h.last_error);
    assert_true(d.struct_size == sizeof d && d.step == 7 && d.time == 1.5);
    assert_true(d.velocity == 3.0 && d.pressure == 2.0); /* what it set, what it kept */
    assert_int_equal(t.busy_seen, 1);
    assert_int_equal(h.busy, 0); /* as before the call */
    t.answer = 2;
    assert_status(qf_handle_drive(&h, &d, "update", 8, 2.0), QF_STOPPED, h.last_error);
    t.answer = -3;
    assert_status(qf_handle_drive(&h, &d, "update", 9, 2.5), QF_ERR_ABORTED, h.last_error);
    assert_string_equal(h.last_error, "drive callback returned -3 before update 9");
    /* a refused value names the field, its value, the unit, the unit of stepping, the rule */
    assert_status(qf_handle_drive_refuse(&h, &d, "pressure", -1.0, "Pa", "must be > %d", 0),
                  QF_ERR_INVALID_ARGUMENT, h.last_error);
    assert_string_equal(h.last_error,
                        "drive callback set pressure = -1 Pa before update 9: must be > 0");
}

/* Every double after `step` is NaN: a field appended to the struct later is NaN as well. */
static void test_blank_observation(void **state)
{
    (void)state;
    qf_observation o;
    memset(&o, 0x5a, sizeof o);
    qf_handle_blank_observation(&o);
    assert_true(o.struct_size == sizeof o);
    assert_true(o.step == 0);
    size_t fields = 0;
    for (size_t at = offsetof(qf_observation, time); at < sizeof o; at += sizeof(double)) {
        double v;
        memcpy(&v, (const char *)&o + at, sizeof v);
        assert_true(isnan(v));
        fields++;
    }
    assert_int_equal(fields, (sizeof o - offsetof(qf_observation, time)) / sizeof(double));
    assert_true(isnan(o.dissipated_energy)); /* the last field, by name */
}

static void test_last_error(void **state)
{
    (void)state;
    qf_handle h = fresh();
    qf_handle_fail(&h, QF_ERR_IO, "old");
    assert_status(qf_handle_set_observer(&h, NULL, NULL, 1, "f"), QF_OK, h.last_error);
    assert_string_equal(h.last_error, "old"); /* the setters keep it */
    assert_status(qf_handle_set_drive(&h, NULL, NULL, "f"), QF_OK, h.last_error);
    assert_string_equal(h.last_error, "old");
    h.busy = 1;
    assert_status(qf_handle_idle(&h, "qf_toy_step"), QF_ERR_BUSY, h.last_error);
    assert_mentions(h.last_error, "qf_toy_step: the toy is busy");
    h.busy = 0;
    assert_status(qf_handle_idle(&h, "qf_toy_step"), QF_OK, h.last_error);
    assert_string_equal(h.last_error, ""); /* a call that changes the handle clears it */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_budget_constant),   cmocka_unit_test(test_count_of_a_span),
        cmocka_unit_test(test_count_at_the_budget), cmocka_unit_test(test_clock_resolution),
        cmocka_unit_test(test_check_of_n_steps),  cmocka_unit_test(test_drive_protocol),
        cmocka_unit_test(test_blank_observation), cmocka_unit_test(test_last_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
