/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The observation's ledger is consistent: input_work = dissipated_energy + kinetic_energy +
 * potential_energy up to the integrator's error, shown by how the residual shrinks with dt
 * (order p: halving dt divides it by about 2^p, which a bookkeeping error would not do), and
 * layer_depth = spacing x (sliding interfaces in all), matching the copy-out arrays.
 *
 * Case: N = 10, reduced units (m = f0 = k = 1), gamma = 0.1, V0 = 5 ramped over 5 s, 20 s:
 * the top interfaces slide, so all ledger terms are of order 1 to 100.
 */
#include <float.h>
#include <stdio.h>

#include "chain_contract.h"

static qf_chain *ledger_chain(const char *integrator, const char *drive, double dt,
                              double spacing)
{
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    assert_int_equal(qf_chain_config_set(&cfg, "layers", 10), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "ramp_time", 5), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "velocity", 5), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "average_time", 5), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "duration", 20), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "spacing", spacing), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "dt", dt), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "rtol", 1e-10), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "atol", 1e-12), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "shear_stress", 1.5), QF_OK);
    assert_int_equal(qf_chain_config_set_string(&cfg, "integrator", integrator), QF_OK);
    assert_int_equal(qf_chain_config_set_string(&cfg, "drive", drive), QF_OK);
    qf_chain *c = make_chain(&cfg);
    assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
    return c;
}

/* input - (dissipated + kinetic + potential), and the input work for scale. */
static double residual(const char *integrator, const char *drive, double dt, double *work)
{
    qf_chain *c = ledger_chain(integrator, drive, dt, 1.0);
    qf_observation o = observe(c);
    assert_true(o.time == 20.0);
    assert_true(o.input_work > 1.0);
    assert_true(o.dissipated_energy > 0.0 && o.kinetic_energy > 0.0);
    assert_true(o.dissipated_energy < o.input_work);
    *work = o.input_work;
    qf_chain_destroy(c);
    return o.input_work - (o.dissipated_energy + o.kinetic_energy + o.potential_energy);
}

/* Fixed-step schemes: the residual is the scheme's error, of its order. */
static void test_fixed_step_ledger_converges(void **state)
{
    (void)state;
    /* Each case's dt is in the asymptotic range and above the round-off floor (about
     * 1e-13 W), from a ladder dt = 0.04 ... 0.00125: rk4's residual changes sign near
     * dt = 0.02 in the stress drive (its leading terms cancel there), so rk4 starts lower. */
    const struct {
        const char *name, *drive;
        int order;
        double dt;
    } cases[] = {{"verlet", "velocity", 2, 0.02},
                 {"verlet", "stress", 2, 0.02},
                 {"rk4", "velocity", 4, 0.01},
                 {"rk4", "stress", 4, 0.005}};
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        double w1, w2;
        double h = cases[k].dt;
        double r1 = residual(cases[k].name, cases[k].drive, h, &w1);
        double r2 = residual(cases[k].name, cases[k].drive, h / 2, &w2);
        double ratio = fabs(r1) / fabs(r2);
        printf("# %s %s: residual %.3e (dt %g), %.3e (dt %g), ratio %.2f, W %.4g\n",
               cases[k].name, cases[k].drive, r1, h, r2, h / 2, ratio, w1);
        /* small against the energy that went through the ledger */
        assert_true(fabs(r1) <= 1e-4 * w1);
        /* and shrinking at the scheme's order: 2^p, approached from below at finite dt
         * (next-order terms), so with a 25% margin */
        double want = 0.75 * pow(2.0, cases[k].order);
        if (!(ratio >= want)) {
            print_error("%s %s: ratio %.3g, expected >= %.3g\n", cases[k].name,
                        cases[k].drive, ratio, want);
            fail();
        }
    }
}

/* Adaptive and implicit schemes integrate the ledger with the state, to the tolerance:
 * a global error of at most 1000 x rtol relative (20 s at dt output 0.02: 1000 intervals). */
static void test_adaptive_ledger_within_tolerance(void **state)
{
    (void)state;
    const char *schemes[] = {"rkf45", "rk8pd", "msbdf", "dop853"};
    for (size_t k = 0; k < 4; k++) {
        double w;
        double r = residual(schemes[k], "velocity", 0.02, &w);
        printf("# %s: residual %.3e of W %.4g\n", schemes[k], r, w);
        assert_true(fabs(r) <= 1e3 * 1e-10 * w);
    }
}

/* Relative ledger residual (W - D - K - U) / W of the ledger case at drive velocity V, with
 * the adaptive schemes held by rtol alone (atol far below every amplitude here). */
static double relative_residual_at(const char *integrator, double velocity)
{
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    assert_int_equal(qf_chain_config_set(&cfg, "layers", 10), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "ramp_time", 5), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "velocity", velocity), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "average_time", 5), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "duration", 20), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "dt", 0.01), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "rtol", 1e-10), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "atol", 1e-30), QF_OK);
    assert_int_equal(qf_chain_config_set_string(&cfg, "integrator", integrator), QF_OK);
    qf_chain *c = make_chain(&cfg);
    assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
    qf_observation o = observe(c);
    qf_chain_destroy(c);
    assert_true(o.input_work > 0.0 && o.potential_energy > 0.0);
    return (o.input_work - (o.dissipated_energy + o.kinetic_energy + o.potential_energy)) /
           o.input_work;
}

/* At small amplitudes the chain is linear, and a linear system's relative ledger residual
 * does not depend on the amplitude: it is the integrator's error, the same at V = 1e-9 and
 * 1e-6 as at V = 1e-3 (where the top moves 0.015 m against the period 6.28 m, so the
 * interaction's nonlinearity changes the residual by about 1e-6 of itself). Allowed: 5 % of
 * that reference (the adaptive schemes choose their steps from rounded error estimates) plus
 * the round-off of accumulating 2000 steps, 2000 x DBL_EPSILON. An energy of the form
 * 1 - cos(k dx) fails this by orders of magnitude: cos rounds to 1 below k dx ~ 1e-8, so at
 * V = 1e-9 the potential energy vanishes and the residual is most of the input. */
static void test_ledger_at_small_amplitudes(void **state)
{
    (void)state;
    const char *schemes[] = {"verlet", "rk4", "rkf45", "rk8pd", "msbdf", "dop853"};
    const double velocities[] = {1e-9, 1e-6};
    const double floor_ = 2000 * DBL_EPSILON;
    for (size_t k = 0; k < sizeof schemes / sizeof *schemes; k++) {
        double ref = relative_residual_at(schemes[k], 1e-3);
        for (size_t j = 0; j < 2; j++) {
            double r = relative_residual_at(schemes[k], velocities[j]);
            double allowed = 0.05 * fabs(ref) + floor_;
            printf("# %s: V %g residual %.3e, at V 1e-3 %.3e\n", schemes[k], velocities[j], r,
                   ref);
            if (!(fabs(r - ref) <= allowed)) {
                print_error("%s at V = %g: relative residual %.3e, expected %.3e +- %.2e\n",
                            schemes[k], velocities[j], r, ref, allowed);
                fail();
            }
        }
    }
}

/* layer_depth = spacing x total sliding interfaces; the arrays and counts agree. */
static void test_layer_depth(void **state)
{
    (void)state;
    const double spacings[] = {0.37, 2.5e-9};
    const double velocities[] = {5, 50};
    for (size_t s = 0; s < 2; s++) {
        qf_chain *c = ledger_chain("verlet", "velocity", 0.02, spacings[s]);
        for (size_t v = 0; v < 2; v++) {
            if (v == 1) { /* faster: more interfaces slide */
                qf_chain_destroy(c);
                qf_chain_config cfg;
                qf_chain_config_init(&cfg);
                cfg.units = QF_CHAIN_UNITS_REDUCED;
                qf_chain_config_set(&cfg, "layers", 10);
                qf_chain_config_set(&cfg, "ramp_time", 5);
                qf_chain_config_set(&cfg, "velocity", velocities[v]);
                qf_chain_config_set(&cfg, "average_time", 5);
                qf_chain_config_set(&cfg, "spacing", spacings[s]);
                qf_chain_config_set(&cfg, "dt", 0.01);
                qf_chain_config_set(&cfg, "duration", 20);
                c = make_chain(&cfg);
                assert_int_equal(qf_chain_run(c), QF_OK);
            }
            qf_observation o = observe(c);
            uint64_t total = 0, top = 0;
            assert_int_equal(qf_chain_sliding_interfaces(c, &total, &top), QF_OK);
            assert_true(total >= 1);
            assert_true(top <= total);
            assert_true(o.layer_depth == spacings[s] * (double)total);
            double sl[11], rate[11];
            size_t n;
            assert_int_equal(qf_chain_copy_array(c, QF_CHAIN_SLIDING, sl, 11, &n), QF_OK);
            assert_int_equal(
                qf_chain_copy_array(c, QF_CHAIN_MEAN_SLIP_RATES, rate, 11, &n), QF_OK);
            double sum = 0;
            for (size_t i = 0; i < n; i++)
                sum += sl[i];
            assert_true(sum == (double)total);
            for (size_t i = 0; i < top; i++)
                assert_true(sl[i] == 1.0);
            if (top < n)
                assert_true(sl[top] == 0.0);
            /* the top interface slides at about the drive speed minus sheet 1's: positive */
            assert_true(sl[0] == 1.0 && rate[0] > 0);
            printf("# spacing %g V0 %g: %llu sliding (%llu from the top), depth %g\n",
                   spacings[s], velocities[v], (unsigned long long)total,
                   (unsigned long long)top, o.layer_depth);
        }
        qf_chain_destroy(c);
    }
}

/* The three layer measures of qf_chain_layer_get. Case A (N = 10, V0 = 10 ramped over 20 s,
 * 220 s) ends with interfaces 0 and 4 sliding: a surface block of one and a deep slip plane
 * under three locked interfaces, so the measures differ; case B (the same at V0 = 50)
 * slides in one block of six from the top, where all three agree. Both average over
 * 100 s. The moving depth is checked on the mean velocity profile itself: every sheet above
 * it moves (the slowest at a sliding interface's slip rate, V0 / 2 or more here: above
 * V0 / 10), every sheet from it down moved by less than one period 2 pi over the window (at
 * least 100 s long): a mean speed below 2 pi / 100 m/s. */
static void check_layer(qf_chain *c, double spacing, double velocity, uint64_t want_total,
                        uint64_t want_top, uint64_t want_resting)
{
    qf_chain_layer layer;
    layer.struct_size = sizeof layer;
    assert_int_equal(qf_chain_layer_get(c, &layer), QF_OK);
    printf("# layer: %llu sliding, %llu from the top; depths %g, %g, moving %g\n",
           (unsigned long long)layer.sliding_interfaces,
           (unsigned long long)layer.top_sliding_interfaces, layer.layer_depth,
           layer.surface_layer_depth, layer.moving_depth);
    assert_int_equal(layer.sliding_interfaces, want_total);
    assert_int_equal(layer.top_sliding_interfaces, want_top);
    qf_observation o = observe(c);
    assert_true(layer.layer_depth == o.layer_depth);
    assert_true(layer.layer_depth == spacing * (double)want_total);
    assert_true(layer.surface_layer_depth == spacing * (double)want_top);
    assert_true(layer.moving_depth == spacing * (double)want_resting);
    double mean[11];
    size_t n;
    assert_int_equal(qf_chain_copy_array(c, QF_CHAIN_MEAN_VELOCITIES, mean, 11, &n), QF_OK);
    for (size_t i = 0; i < n; i++) {
        if (i < want_resting)
            assert_true(mean[i] > 0.1 * velocity);
        else
            assert_true(fabs(mean[i]) < 2 * QF_PI / 100);
    }
}

/* The cases A and B: N = 10, V0 ramped over 20 s, 220 s, window 100 s. */
static qf_chain *layer_case(double velocity, double spacing)
{
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    assert_int_equal(qf_chain_config_set(&cfg, "layers", 10), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "velocity", velocity), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "ramp_time", 20), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "duration", 220), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "average_time", 100), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "spacing", spacing), QF_OK);
    qf_chain *c = make_chain(&cfg);
    assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
    return c;
}

static void test_layer_measures(void **state)
{
    (void)state;
    qf_chain *c = layer_case(10, 0.25);
    double flags[11];
    size_t n;
    assert_int_equal(qf_chain_copy_array(c, QF_CHAIN_SLIDING, flags, 11, &n), QF_OK);
    for (size_t i = 0; i < n; i++)
        assert_true(flags[i] == (i == 0 || i == 4 ? 1.0 : 0.0));
    check_layer(c, 0.25, 10, 2, 1, 5);
    /* a struct from an older build (only the counts) gets the counts; a zero size nothing */
    qf_chain_layer old;
    memset(&old, 0xff, sizeof old);
    old.struct_size = offsetof(qf_chain_layer, layer_depth);
    assert_int_equal(qf_chain_layer_get(c, &old), QF_OK);
    assert_int_equal(old.sliding_interfaces, 2);
    assert_true(isnan(old.layer_depth)); /* 0xff bytes untouched: a NaN pattern */
    old.struct_size = 0;
    assert_int_equal(qf_chain_layer_get(c, &old), QF_ERR_ABI_MISMATCH);
    assert_int_equal(qf_chain_layer_get(c, NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_layer_size(), sizeof(qf_chain_layer));
    qf_chain_destroy(c);

    c = layer_case(50, 0.5);
    check_layer(c, 0.5, 50, 6, 6, 6);
    qf_chain_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fixed_step_ledger_converges),
        cmocka_unit_test(test_adaptive_ledger_within_tolerance),
        cmocka_unit_test(test_ledger_at_small_amplitudes),
        cmocka_unit_test(test_layer_depth),
        cmocka_unit_test(test_layer_measures),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
