/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Host-driven accumulation: the worn depth is the time integral of v_wear over the inputs
 * fed; a chain observation (its sliding_velocity, normal_stress and layer_depth) drives it;
 * the drive callback changes the inputs of qf_wear_step; the observe callback sees every
 * N-th update with NaN for what the wear model cannot know; a mutating call from a callback
 * is refused with QF_ERR_BUSY; callbacks stop (> 0) and abort (< 0).
 */
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_wear *make(qf_wear_config *cfg)
{
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_status s = qf_wear_create(cfg, &w, msg, sizeof msg);
    assert_status(s, QF_OK, msg);
    return w;
}

static double paper(double v, double P, double h)
{
    double r = h / 1.5e-3; /* L = zone_length default, 1.5 mm */
    return fabs(v) * (P / 480e6) * r * r; /* sigma_y = yield_stress default, 480 MPa */
}

static void test_accumulates_integral(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear *w = make(&cfg);
    /* a two-level duty cycle: 1 h at 10 m/s and 1 MPa, then 2 h at 4 m/s and 3 MPa */
    double expected = 0;
    for (int i = 0; i < 60; i++) {
        assert_int_equal(qf_wear_update_inputs(w, 10, 1e6, NAN, 60.0), QF_OK);
        expected += paper(10, 1e6, 20e-9) * 60.0;
    }
    for (int i = 0; i < 120; i++) {
        assert_int_equal(qf_wear_update_inputs(w, -4, 3e6, NAN, 60.0), QF_OK);
        expected += paper(4, 3e6, 20e-9) * 60.0;
    }
    qf_observation o = {.struct_size = sizeof o};
    assert_int_equal(qf_wear_observe(w, &o), QF_OK);
    assert_int_equal(o.step, 180);
    assert_close(o.time, 3 * 3600.0, 0, 1e-12);
    assert_close(o.worn_depth, expected, 0, 1e-12);
    assert_close(o.wear_velocity, paper(4, 3e6, 20e-9), 0, 1e-12);
    assert_close(o.layer_depth, 20e-9, 0, 0);
    assert_true(isnan(o.shear_stress) && isnan(o.friction_coefficient));
    assert_true(isnan(o.kinetic_energy) && isnan(o.dissipated_energy));
    /* v = 0: time passes, nothing wears */
    assert_int_equal(qf_wear_update_inputs(w, 0, 1e6, NAN, 100.0), QF_OK);
    assert_int_equal(qf_wear_observe(w, &o), QF_OK);
    assert_close(o.worn_depth, expected, 0, 1e-12);
    assert_int_equal(qf_wear_reset(w), QF_OK);
    assert_int_equal(qf_wear_observe(w, &o), QF_OK);
    assert_close(o.worn_depth, 0, 0, 0);
    assert_int_equal(o.step, 0);
    qf_wear_destroy(w);
}

/* Streams a sheet chain into the estimator: the observed layer depth sets h. */
static void test_chain_observation(void **state)
{
    (void)state;
    qf_chain_config cc;
    qf_chain_config_init(&cc);
    cc.units = QF_CHAIN_UNITS_REDUCED;
    qf_chain_config_set(&cc, "layers", 20);
    qf_chain_config_set(&cc, "ramp_time", 0);
    qf_chain_config_set(&cc, "average_time", 100);
    qf_chain_config_set(&cc, "spacing", 2.5e-9); /* sheet spacing: an automaton, 2.5 nm */
    qf_chain *chain = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_chain_create(&cc, &chain, msg, sizeof msg), QF_OK, msg);

    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear_config_set_string(&cfg, "layer_depth_source", "observed");
    qf_wear *w = make(&cfg);
    double expected = 0;
    int nonzero = 0;
    for (int i = 0; i < 4; i++) {
        assert_int_equal(qf_chain_advance(chain, 100.0), QF_OK);
        qf_observation co = {.struct_size = sizeof co};
        assert_int_equal(qf_chain_observe(chain, &co), QF_OK);
        assert_int_equal(qf_wear_update(w, &co, 100.0), QF_OK);
        expected += paper(co.sliding_velocity, co.normal_stress, co.layer_depth) * 100.0;
        nonzero += co.layer_depth > 0;
        qf_observation wo = {.struct_size = sizeof wo};
        assert_int_equal(qf_wear_observe(w, &wo), QF_OK);
        assert_close(wo.layer_depth, co.layer_depth, 0, 0);
        assert_close(wo.sliding_velocity, co.sliding_velocity, 0, 0);
        assert_close(wo.normal_stress, co.normal_stress, 0, 0);
    }
    assert_true(nonzero > 0); /* the chain formed a layer */
    qf_observation wo = {.struct_size = sizeof wo};
    qf_wear_observe(w, &wo);
    assert_close(wo.worn_depth, expected, 0, 1e-12);
    assert_true(wo.worn_depth > 0);
    /* the estimate now uses the observed depth */
    qf_wear_estimate e = {.struct_size = sizeof e};
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    assert_close(e.layer_depth, wo.layer_depth, 0, 0);
    /* NaN fields fall back to the config; a zero depth (no layer) wears nothing */
    qf_observation partial = {.struct_size = sizeof partial};
    partial.sliding_velocity = NAN;
    partial.normal_stress = NAN;
    partial.layer_depth = 0;
    assert_int_equal(qf_wear_update(w, &partial, 10.0), QF_OK);
    qf_wear_observe(w, &wo);
    assert_close(wo.worn_depth, expected, 0, 1e-12);
    assert_close(wo.sliding_velocity, cfg.velocity, 0, 0);
    qf_wear_destroy(w);
    qf_chain_destroy(chain);
}

typedef struct ctx {
    qf_wear *w;
    int calls, observed;
    double last_worn;
    qf_status busy_status;
    int stop_at, abort_at;
} ctx;

static int drive(qf_drive *d, void *user)
{
    ctx *c = user;
    c->calls++;
    d->velocity = d->time < 50 ? 2.0 : 8.0; /* speed up at t = 50 s */
    d->pressure = 2e6;
    if (c->stop_at && c->calls == c->stop_at)
        return 1;
    return 0;
}

static int observe(const qf_observation *o, void *user)
{
    ctx *c = user;
    c->observed++;
    c->last_worn = o->worn_depth;
    assert_true(isnan(o->shear_stress));
    c->busy_status = qf_wear_update_inputs(c->w, 1, 1e6, NAN, 1.0);
    if (c->abort_at && c->observed == c->abort_at)
        return -3;
    return 0;
}

static void test_callbacks(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear *w = make(&cfg);
    ctx c = {.w = w};
    assert_int_equal(qf_wear_set_drive(w, drive, &c), QF_OK);
    assert_int_equal(qf_wear_set_observer(w, observe, &c, 0), QF_ERR_OUT_OF_RANGE);
    assert_int_equal(qf_wear_set_observer(w, observe, &c, 10), QF_OK);
    assert_int_equal(qf_wear_step(w, 100, 1.0), QF_OK);
    assert_int_equal(c.calls, 100);
    assert_int_equal(c.observed, 10);
    assert_int_equal(c.busy_status, QF_ERR_BUSY);
    double expected = 50 * paper(2, 2e6, 20e-9) + 50 * paper(8, 2e6, 20e-9);
    qf_observation o = {.struct_size = sizeof o};
    qf_wear_observe(w, &o);
    assert_close(o.worn_depth, expected, 0, 1e-12);
    assert_close(c.last_worn, expected, 0, 1e-12);
    /* stop cleanly before an update */
    c.stop_at = c.calls + 3;
    assert_int_equal(qf_wear_step(w, 10, 1.0), QF_STOPPED);
    qf_wear_observe(w, &o);
    assert_int_equal(o.step, 102);
    /* abort from the observer */
    c.stop_at = 0;
    c.abort_at = c.observed + 1;
    assert_int_equal(qf_wear_step(w, 100, 1.0), QF_ERR_ABORTED);
    assert_non_null(strstr(qf_wear_last_error(w), "observe callback"));
    /* usable afterwards */
    assert_int_equal(qf_wear_set_observer(w, NULL, NULL, 1), QF_OK);
    assert_int_equal(qf_wear_step(w, 5, 1.0), QF_OK);
    qf_wear_destroy(w);
}

static int bad_drive(qf_drive *d, void *user)
{
    (void)user;
    d->pressure = NAN;
    return 0;
}

static void test_bad_drive_refused(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear *w = make(&cfg);
    assert_int_equal(qf_wear_set_drive(w, bad_drive, NULL), QF_OK);
    assert_int_equal(qf_wear_step(w, 3, 1.0), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_wear_last_error(w), "pressure"));
    qf_observation o = {.struct_size = sizeof o};
    qf_wear_observe(w, &o);
    assert_int_equal(o.step, 0);
    qf_wear_set_drive(w, NULL, NULL);
    assert_int_equal(qf_wear_step(w, 3, 1.0), QF_OK);
    qf_wear_destroy(w);
}

/* A worn depth that cannot be finite is an error and leaves the state as it was; one handle
 * gives one rate, known from creation; a missing observed depth is an error. */
static void test_overflow_one_rate_missing_depth(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear_config_set_string(&cfg, "layer_depth_source", "observed");
    qf_wear *w = make(&cfg);
    qf_observation o = {.struct_size = sizeof o};
    qf_wear_estimate e = {.struct_size = sizeof e};
    assert_int_equal(qf_wear_observe(w, &o), QF_OK);
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    assert_close(o.wear_velocity, paper(10, 1e6, 20e-9), 0, 1e-12); /* before any update */
    assert_true(o.wear_velocity == e.wear_velocity);
    /* 1e300 m/s for 1e300 s: the rate is finite, the worn depth is not */
    assert_int_equal(qf_wear_update_inputs(w, 1e300, 1e6, NAN, 1e300), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_wear_last_error(w), "worn depth overflows"));
    assert_int_equal(qf_wear_observe(w, &o), QF_OK);
    assert_true(o.step == 0 && o.worn_depth == 0 && o.time == 0);
    assert_int_equal(qf_wear_step(w, 3, 1.0), QF_OK); /* later steps: finite and honest */
    assert_int_equal(qf_wear_observe(w, &o), QF_OK);
    assert_close(o.worn_depth, 3 * paper(10, 1e6, 20e-9), 0, 1e-12);
    /* the explicit inputs become the current ones: observe and estimate agree */
    assert_int_equal(qf_wear_update_inputs(w, 20.0, 1e6, 25e-9, 1.0), QF_OK);
    assert_int_equal(qf_wear_observe(w, &o), QF_OK);
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    assert_close(o.wear_velocity, paper(20, 1e6, 25e-9), 0, 1e-12);
    assert_true(e.wear_velocity == o.wear_velocity && e.velocity == 20.0 &&
                e.layer_depth == 25e-9);
    /* an observation without a layer depth, fed to the observed source */
    o.sliding_velocity = 5.0;
    o.normal_stress = 1e6;
    o.layer_depth = NAN;
    uint64_t before;
    assert_int_equal(qf_wear_state_hash(w, &before), QF_OK);
    assert_int_equal(qf_wear_update(w, &o, 1.0), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(qf_wear_last_error(w), "layer_depth is NaN"));
    uint64_t after;
    assert_int_equal(qf_wear_state_hash(w, &after), QF_OK);
    assert_true(before == after);
    qf_wear_destroy(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_accumulates_integral),
        cmocka_unit_test(test_overflow_one_rate_missing_depth),
        cmocka_unit_test(test_chain_observation),
        cmocka_unit_test(test_callbacks),
        cmocka_unit_test(test_bad_drive_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
