/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The readout window of a friction domain through the public API (qf_mca_readouts_start,
 * qf_mca_readouts_get, qf_mca_profile_copy; docs/mca-readouts.md):
 * - the window only reads: the run's state hash is that of a run without it;
 * - its series is the domain's own: the steady start and mean friction coefficient equal
 *   those of MSER-5 and blocking applied to the friction coefficients an observer of an
 *   identical run without a window records at the same steps (from the end of the ramp);
 * - the layer thicknesses are those of the copied steady velocity profile, the observation's
 *   layer_depth, friction_coefficient and shear_stress the window's steady means;
 * - before a steady part exists every steady value is NaN with a reason, and the observation
 *   fields are NaN: a wear estimator fed the observation refuses it, and once the window is
 *   steady it wears at the window's layer depth;
 * - the size query, a short buffer, an unknown profile, every = 0, the periodic boundary.
 */
#include <stdlib.h>
#include <string.h>

#include "core/series.h"
#include "mca/mca_layer.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define EVERY 10
/* The run goes on in pieces of PIECE steps until the window finds a steady part, at most
 * STEPS (the scene settles after about 3 000; MSER-5's verdict comes and goes as the series
 * grows, so the test stops at the first piece where it holds). */
#define PIECE 300
#define STEPS 9000

static qf_mca_config scene(void)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 16;
    c.rows = 16;
    c.ramp_time = 2e-12;
    c.seed = 3;
    c.velocity_noise = 1.0;
    c.velocity = 100.0; /* fast: the interface slips within a few hundred steps */
    c.absorbing_rows = 4;
    c.plasticity = QF_MCA_PLASTICITY_RADIAL_RETURN;
    c.pair_switching = 1;
    return c;
}

static qf_mca *make(const qf_mca_config *c)
{
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_create(c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

typedef struct record {
    double mu[STEPS / EVERY], time[STEPS / EVERY];
    size_t count;
} record;

static int keep(const qf_observation *o, void *user)
{
    record *r = user;
    r->mu[r->count] = o->friction_coefficient;
    r->time[r->count++] = o->time;
    return 0;
}

static void test_window_reads_the_run(void **state)
{
    (void)state;
    qf_mca_config c = scene();
    qf_mca *plain = make(&c), *seen = make(&c);
    record *rec = calloc(1, sizeof *rec);
    assert_status(qf_mca_set_observer(plain, keep, rec, EVERY), QF_OK, "observer");
    assert_status(qf_mca_readouts_start(seen, EVERY), QF_OK, qf_mca_last_error(seen));
    qf_mca_readouts r = {.struct_size = sizeof r};
    uint64_t steps = 0;
    do {
        assert_status(qf_mca_step(seen, PIECE), QF_OK, qf_mca_last_error(seen));
        steps += PIECE;
        assert_status(qf_mca_readouts_get(seen, &r), QF_OK, "readouts");
    } while (!r.steady && steps < STEPS);
    /* In one call: the window's samples do not depend on how the steps are called. */
    assert_status(qf_mca_step(plain, steps), QF_OK, qf_mca_last_error(plain));
    uint64_t h1, h2;
    qf_mca_state_hash(plain, &h1);
    qf_mca_state_hash(seen, &h2);
    assert_true(h1 == h2);

    assert_int_equal(r.samples, steps / EVERY);
    assert_int_equal(rec->count, steps / EVERY);
    assert_true(r.window_start == rec->time[0]);
    assert_true(r.window_end == rec->time[rec->count - 1]);
    assert_true(r.current_friction_coefficient == rec->mu[rec->count - 1]);
    size_t ramped = 0;
    while (rec->time[ramped] < c.ramp_time)
        ramped++;
    qf_series_steady_mean sm;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_series_steady_mean_of(rec->mu + ramped, rec->count - ramped, &sm, msg,
                                           sizeof msg),
                  QF_OK, msg);
    assert_int_equal(r.steady, sm.steady.steady);
    if (r.steady != 1) /* this scene settles: the rest of the test needs it */
        fail_msg("not steady: %s", r.reason);
    assert_string_equal(r.reason, "");
    assert_true(r.steady_from == rec->time[ramped + sm.steady.start]);
    assert_true(r.steady_from >= c.ramp_time);
    assert_true(r.friction_coefficient == sm.mean.mean);
    assert_true(r.friction_coefficient_error == sm.mean.error);
    assert_int_equal(r.steady_samples, rec->count - ramped - sm.steady.start);
    /* Constant pressure: shear = mu P, to rounding. */
    assert_close(r.shear_stress, r.friction_coefficient * c.pressure, 0, 1e-12);
    assert_close(r.normal_stress, c.pressure, 0, 0);
    assert_close(r.sliding_velocity, c.velocity, 0, 1e-15);
    assert_true(r.profile_from >= r.steady_from);
    assert_close(r.eq1_layer_depth, c.viscosity * c.velocity / c.ultimate_strength, 0, 1e-15);

    /* The profiles: size query, then the copy; the thicknesses are the velocity profile's. */
    size_t bins = 0;
    assert_status(qf_mca_profile_copy(seen, QF_MCA_PROFILE_VELOCITY, NULL, 0, &bins), QF_OK, "");
    assert_int_equal(bins, (size_t)c.rows);
    double depth[16], v[16], y[16], occupancy[16];
    assert_int_equal(qf_mca_profile_copy(seen, QF_MCA_PROFILE_VELOCITY, v, 15, &bins),
                     QF_ERR_BUFFER_TOO_SMALL);
    assert_status(qf_mca_profile_copy(seen, QF_MCA_PROFILE_VELOCITY, v, 16, &bins), QF_OK, "");
    assert_status(qf_mca_profile_copy(seen, QF_MCA_PROFILE_DEPTH, depth, 16, &bins), QF_OK, "");
    assert_status(qf_mca_profile_copy(seen, QF_MCA_PROFILE_OCCUPANCY, occupancy, 16, &bins),
                  QF_OK, "");
    double pitch = c.diameter * sqrt(3.0) / 2.0, occupied = 0.0;
    for (size_t b = 0; b < 16; b++) {
        y[b] = (double)b * pitch;
        assert_close(depth[b], (7.5 - (double)b) * pitch, 0, 1e-12);
        occupied += occupancy[b];
    }
    qf_mca_stats stats = {.struct_size = sizeof stats};
    qf_mca_stats_get(seen, &stats);
    assert_close(occupied, (double)stats.automata, 0, 1e-12); /* each automaton in one bin */
    assert_close(v[0], 0.0, 0, 1e-3 * c.velocity); /* the fixed base's bin */
    mca_layer layer;
    assert_status(qf_mca_layer_measure(y, v, 16, r.sliding_velocity, &layer, msg, sizeof msg),
                  QF_OK, msg);
    assert_true(layer.width == r.layer_depth);
    assert_true(layer.integral == r.layer_depth_integral);
    assert_true(r.layer_depth > 0 && r.layer_depth < 15 * pitch);
    /* The domain's break and weld rates are the sums of their profiles. */
    double rate[16], sum = 0.0;
    assert_status(qf_mca_profile_copy(seen, QF_MCA_PROFILE_BREAK_RATE, rate, 16, &bins), QF_OK,
                  "");
    for (size_t b = 0; b < 16; b++)
        sum += rate[b];
    assert_true(sum == r.break_rate);
    assert_true(r.break_rate > 0 && r.weld_rate > 0);

    /* The observation carries the window's steady means. */
    qf_observation o = {.struct_size = sizeof o};
    assert_status(qf_mca_observe(seen, &o), QF_OK, "observe");
    assert_true(o.layer_depth == r.layer_depth);
    assert_true(o.friction_coefficient == r.friction_coefficient);
    assert_true(o.shear_stress == r.shear_stress);
    /* Closed, the readouts say so and the observation is instantaneous again. */
    assert_status(qf_mca_readouts_stop(seen), QF_OK, "stop");
    assert_status(qf_mca_readouts_get(seen, &r), QF_OK, "readouts");
    assert_int_equal(r.every_n_steps, 0);
    assert_true(isnan(r.friction_coefficient));
    assert_non_null(strstr(r.reason, "no readout window"));
    assert_int_equal(qf_mca_profile_copy(seen, QF_MCA_PROFILE_VELOCITY, v, 16, &bins),
                     QF_ERR_NOT_SUPPORTED);
    assert_status(qf_mca_observe(seen, &o), QF_OK, "observe");
    assert_true(isnan(o.layer_depth));
    assert_true(o.friction_coefficient == rec->mu[rec->count - 1]);
    free(rec);
    qf_mca_destroy(plain);
    qf_mca_destroy(seen);
}

static void test_window_feeds_wear(void **state)
{
    (void)state;
    qf_mca_config c = scene();
    qf_mca *m = make(&c);
    assert_status(qf_mca_readouts_start(m, EVERY), QF_OK, qf_mca_last_error(m));
    qf_wear_config wc;
    qf_wear_config_init(&wc);
    assert_status(qf_wear_config_set_string(&wc, "layer_depth_source", "observed"), QF_OK,
                  qf_wear_config_last_error(&wc));
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_wear_create(&wc, &w, msg, sizeof msg), QF_OK, msg);
    /* Too early: no steady window, no layer depth, and the estimator refuses to guess. */
    assert_status(qf_mca_step(m, 200), QF_OK, qf_mca_last_error(m));
    qf_mca_readouts r = {.struct_size = sizeof r};
    assert_status(qf_mca_readouts_get(m, &r), QF_OK, "readouts");
    assert_int_equal(r.steady, 0);
    assert_true(isnan(r.layer_depth) && isnan(r.friction_coefficient));
    assert_non_null(strstr(r.reason, "samples"));
    qf_observation o = {.struct_size = sizeof o};
    assert_status(qf_mca_observe(m, &o), QF_OK, "observe");
    assert_true(isnan(o.layer_depth) && isnan(o.friction_coefficient) && isnan(o.shear_stress));
    assert_int_equal(qf_wear_update(w, &o, 1e-9), QF_ERR_INVALID_ARGUMENT);
    /* Steady: the wear estimator takes the window's layer depth, velocity and pressure. */
    for (uint64_t steps = 200; !r.steady && steps < STEPS; steps += PIECE) {
        assert_status(qf_mca_step(m, PIECE), QF_OK, qf_mca_last_error(m));
        assert_status(qf_mca_readouts_get(m, &r), QF_OK, "readouts");
    }
    assert_int_equal(r.steady, 1);
    assert_status(qf_mca_observe(m, &o), QF_OK, "observe");
    assert_status(qf_wear_update(w, &o, 1.0), QF_OK, qf_wear_last_error(w));
    qf_observation wo = {.struct_size = sizeof wo};
    assert_status(qf_wear_observe(w, &wo), QF_OK, "wear observe");
    assert_true(wo.layer_depth == r.layer_depth);
    qf_wear_estimate e = {.struct_size = sizeof e};
    assert_status(qf_wear_evaluate(w, o.sliding_velocity, o.normal_stress, r.layer_depth, &e),
                  QF_OK, qf_wear_last_error(w));
    assert_close(wo.worn_depth, e.wear_velocity * 1.0, 0, 1e-12);
    assert_true(wo.worn_depth > 0);
    qf_wear_destroy(w);
    qf_mca_destroy(m);
}

static void test_window_refusals(void **state)
{
    (void)state;
    qf_mca_config c = scene();
    qf_mca *m = make(&c);
    assert_int_equal(qf_mca_readouts_start(m, 0), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(qf_mca_last_error(m), "every_n_steps = 0"));
    assert_status(qf_mca_readouts_start(m, 5), QF_OK, qf_mca_last_error(m));
    size_t count = 0;
    assert_int_equal(qf_mca_profile_copy(m, 9, NULL, 0, &count), QF_ERR_INVALID_ARGUMENT);
    assert_int_equal(qf_mca_profile_copy(m, -1, NULL, 0, &count), QF_ERR_INVALID_ARGUMENT);
    /* Before a steady part: the depths are known, every profile value is NaN. */
    double v[16];
    assert_status(qf_mca_profile_copy(m, QF_MCA_PROFILE_MIXING, v, 16, &count), QF_OK, "");
    for (size_t b = 0; b < count; b++)
        assert_true(isnan(v[b]));
    assert_status(qf_mca_profile_copy(m, QF_MCA_PROFILE_ROW_DISPLACEMENT, NULL, 0, &count), QF_OK,
                  "");
    assert_int_equal(count, (size_t)c.rows);
    /* The handle stays usable after the refusals. */
    assert_status(qf_mca_step(m, 20), QF_OK, qf_mca_last_error(m));
    qf_mca_readouts r = {.struct_size = sizeof r};
    assert_status(qf_mca_readouts_get(m, &r), QF_OK, "");
    assert_int_equal(r.samples, 4);
    assert_int_equal(r.every_n_steps, 5);
    qf_mca_destroy(m);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    c.absorbing_rows = 0;
    m = make(&c);
    assert_int_equal(qf_mca_readouts_start(m, 5), QF_ERR_NOT_SUPPORTED);
    assert_non_null(strstr(qf_mca_last_error(m), "boundary = friction"));
    qf_mca_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_window_reads_the_run),
        cmocka_unit_test(test_window_feeds_wear),
        cmocka_unit_test(test_window_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
