/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Numerical extremes of the chain (docs/physics-chain.md §6): no damping, stiff damping,
 * sliding velocities over six decades, N = 1 and N = 1e5, and forced blow-ups, which must be
 * reported with the step and roll the state back.
 */
#include <stdio.h>

#include "chain_validation.h"

static int all_finite(const qf_observation *o)
{
    /* wear_velocity and worn_depth are NaN by design: the chain has no wear model */
    return isfinite(o->time) && isfinite(o->sliding_velocity) && isfinite(o->normal_stress) &&
           isfinite(o->shear_stress) && isfinite(o->friction_coefficient) &&
           isfinite(o->layer_depth) && isfinite(o->kinetic_energy) &&
           isfinite(o->potential_energy) && isfinite(o->input_work) &&
           isfinite(o->dissipated_energy);
}

/* ---- alpha -> 0: energy conservation ------------------------------------------------- */

/*
 * damping = bottom_damping = 0, no drive (stress drive with zero stress), all sheets free on
 * the unbreakable base, started from random displacements of amplitude 0.5 (rest). The
 * energy KE + PE is conserved by the equations; the schemes keep it to their order: the
 * largest error over tau = 200 (30 oscillations of the fastest mode) shrinks like dt^2
 * for verlet (symplectic without damping: a bounded O(dt^2) error, no secular drift) and
 * like dt^5 for rk4: its leading error is a phase error, the amplitude decays per step by
 * (omega dt)^6/144, i.e. an energy drift of order dt^5 over a fixed time.
 */
static double energy_error(const char *integrator, double dt)
{
    qf_chain_config cfg = cv_config();
    cv_set_s(&cfg, "drive", "stress");
    cv_set(&cfg, "shear_stress", 0);
    cv_set(&cfg, "layers", 16);
    cv_set(&cfg, "damping", 0);
    cv_set(&cfg, "bottom_damping", 0);
    cv_set(&cfg, "initial_noise", 0.5);
    cv_set(&cfg, "ramp_time", 0);
    cv_set_s(&cfg, "integrator", integrator);
    cv_set(&cfg, "dt", dt);
    qf_chain *c = cv_create(&cfg);
    qf_observation o = cv_observe(c);
    /* potential_energy is the change since the start; the initial energy (all potential,
     * the sheets start at rest) is computed here from the positions */
    size_t n1;
    double *x = cv_array(c, QF_CHAIN_POSITIONS, &n1), e0 = 0.5 * x[n1 - 1] * x[n1 - 1];
    for (size_t i = 0; i + 1 < n1; i++)
        e0 += 1 - cos(x[i] - x[i + 1]);
    free(x);
    double worst = 0;
    assert_true(o.kinetic_energy == 0 && o.potential_energy == 0);
    assert_true(e0 > 0.5); /* a real excitation: 17 sheets displaced by up to 0.5 */
    uint64_t steps = (uint64_t)(200 / dt + 0.5);
    for (uint64_t i = 0; i < steps; i++) {
        cv_step(c, 1);
        o = cv_observe(c);
        assert_true(o.input_work == 0 && o.dissipated_energy == 0);
        worst = fmax(worst, fabs(o.kinetic_energy + o.potential_energy));
    }
    qf_chain_destroy(c);
    return worst / e0;
}

static void check_energy_order(const char *integrator, const double *dts, double order,
                               double tol)
{
    double e[3];
    for (int j = 0; j < 3; j++)
        e[j] = energy_error(integrator, dts[j]);
    for (int j = 1; j < 3; j++) {
        double p = log2(e[j - 1] / e[j]) / log2(dts[j - 1] / dts[j]);
        printf("# alpha=0 %s: dt %g -> %g: max relative energy error %.3e -> %.3e, order %.3f\n",
               integrator, dts[j - 1], dts[j], e[j - 1], e[j], p);
        assert_close(p, order, tol, 0);
    }
}

static void test_no_damping_energy(void **state)
{
    (void)state;
    const double dv[] = {0.1, 0.05, 0.025}, dr[] = {0.1, 0.05, 0.025};
    check_energy_order("verlet", dv, 2.0, 0.1);
    check_energy_order("rk4", dr, 5.0, 0.3);
}

/* ---- alpha large: explicit refused, implicit works -------------------------------------- */

static qf_chain_config stiff_config(const char *integrator, double dt)
{
    qf_chain_config cfg = cv_config();
    cv_set(&cfg, "layers", 10);
    cv_set(&cfg, "damping", 1e4); /* gamma = 1e4: zeta_max = 2e4 */
    cv_set(&cfg, "velocity", 1);
    cv_set(&cfg, "ramp_time", 10);
    cv_set(&cfg, "duration", 50);
    cv_set(&cfg, "average_time", 20);
    cv_set_s(&cfg, "integrator", integrator);
    cv_set(&cfg, "dt", dt);
    return cfg;
}

static void test_stiff_damping(void **state)
{
    (void)state;
    const char *names[] = {"verlet", "rk4"};
    double limits[2];
    for (int j = 0; j < 2; j++) {
        qf_chain_config cfg = stiff_config(names[j], 1e-3);
        assert_status(qf_chain_stable_dt(&cfg, &limits[j]), QF_OK, "stable_dt");
        /* damping, not stiffness, sets the step (docs/physics-chain.md §6): with the Gershgorin damping
         * rate c = 4 alpha/m = 4e4, rk4's real-axis bound is 2.785/c and verlet's predictor-
         * corrector kick (1-z)(1-z+z^2) = -1, z = hc/2, gives 3.087/c */
        double expect = (j == 0 ? 3.087 : 2.785) / 4e4;
        assert_close(limits[j], expect, 0, 2e-3);
        char msg[QF_ERROR_MESSAGE_SIZE] = "", limit_text[64];
        qf_chain *c = NULL;
        cv_set(&cfg, "dt", 1.01 * limits[j]);
        assert_status(qf_chain_create(&cfg, &c, msg, sizeof msg), QF_ERR_STEP_TOO_LARGE, msg);
        assert_null(c);
        snprintf(limit_text, sizeof limit_text, "%.17g", limits[j]);
        printf("# stiff %s: stable_dt = %.6g; dt = 1.01x refused: \"%s\"\n", names[j], limits[j],
               msg);
        assert_non_null(strstr(msg, "'dt'"));
        assert_non_null(strstr(msg, limit_text));
        assert_status(qf_chain_config_validate(&cfg), QF_ERR_STEP_TOO_LARGE,
                      qf_chain_config_last_error(&cfg));
        /* just below the limit it is accepted and stays finite */
        cv_set(&cfg, "dt", 0.99 * limits[j]);
        c = cv_create(&cfg);
        cv_step(c, 20000);
        qf_observation o = cv_observe(c);
        assert_true(all_finite(&o));
        qf_chain_destroy(c);
    }
    /* msbdf with an output interval 2000x the explicit limit, against verlet at its limit/2 */
    qf_chain_config cm = stiff_config("msbdf", 0.5);
    assert_status(qf_chain_stable_dt(&cm, &limits[0]), QF_OK, "stable_dt msbdf");
    assert_true(isinf(limits[0]));
    qf_chain *m = cv_create(&cm);
    assert_status(qf_chain_run(m), QF_OK, qf_chain_last_error(m));
    qf_chain_config cv = stiff_config("verlet", 0.5 * limits[1 - 1 + 0] * 0 + 1e-5);
    double lv;
    assert_status(qf_chain_stable_dt(&cv, &lv), QF_OK, "stable_dt verlet");
    cv_set(&cv, "dt", 0.5 * lv);
    qf_chain *r = cv_create(&cv);
    assert_status(qf_chain_run(r), QF_OK, qf_chain_last_error(r));
    size_t n1;
    double *xm = cv_array(m, QF_CHAIN_POSITIONS, &n1), *xr = cv_array(r, QF_CHAIN_POSITIONS, NULL);
    double diff = 0, scale = 0;
    for (size_t i = 0; i < n1; i++) {
        diff = fmax(diff, fabs(xm[i] - xr[i]));
        scale = fmax(scale, fabs(xr[i]));
    }
    qf_chain_stats sm, sr;
    sm.struct_size = sr.struct_size = sizeof sm;
    assert_status(qf_chain_stats_get(m, &sm), QF_OK, "stats");
    assert_status(qf_chain_stats_get(r, &sr), QF_OK, "stats");
    qf_observation om = cv_observe(m);
    double ledger = (om.input_work - om.dissipated_energy - om.kinetic_energy -
                     om.potential_energy) / om.input_work;
    printf("# stiff msbdf dt=0.5: %llu internal steps, %llu rhs, %llu jacobians; verlet dt=%.3g: "
           "%llu steps; max position difference %.2e of %.3g; msbdf ledger residual %.1e\n",
           (unsigned long long)sm.internal_steps, (unsigned long long)sm.rhs_evaluations,
           (unsigned long long)sm.jacobian_evaluations, 0.5 * lv,
           (unsigned long long)sr.internal_steps, diff, scale, ledger);
    assert_true(diff <= 1e-5 * scale);
    assert_true(sm.internal_steps * 100 < sr.internal_steps);
    assert_close(ledger, 0, 0.01, 0);
    free(xm);
    free(xr);
    qf_chain_destroy(m);
    qf_chain_destroy(r);
}

/* ---- V0 over six decades ----------------------------------------------------------------- */

static void test_velocity_range(void **state)
{
    (void)state;
    for (double v = 1e-3; v <= 1.0001e3; v *= 10) {
        qf_chain_config cfg = cv_config();
        cv_set(&cfg, "layers", 20);
        cv_set(&cfg, "velocity", v);
        cv_set(&cfg, "ramp_time", 100);
        cv_set(&cfg, "duration", 400);
        cv_set(&cfg, "average_time", 200);
        qf_chain *c = cv_create(&cfg);
        assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
        qf_observation o = cv_observe(c);
        uint64_t total, top;
        assert_status(qf_chain_sliding_interfaces(c, &total, &top), QF_OK, "sliding");
        double ledger = o.input_work > 0 ? (o.input_work - o.dissipated_energy -
                                            o.kinetic_energy - o.potential_energy) /
                                               o.input_work
                                         : 0;
        printf("# V0 = %g: sliding %llu (top %llu), shear/f0 %.4g, ledger residual %+.2e\n", v,
               (unsigned long long)total, (unsigned long long)top, o.shear_stress, ledger);
        assert_true(all_finite(&o));
        assert_close(ledger, 0, 0.01, 0);
        if (v < 0.5) /* creeping top: nothing slips (top displacement < one period) */
            assert_int_equal(total, 0);
        if (v > 500) /* gamma v = 100 > N: every sinusoidal interface slides */
            assert_int_equal(top, 20);
        qf_chain_destroy(c);
    }
}

/* ---- N = 1 and N = 1e5 -------------------------------------------------------------------- */

static void test_one_layer(void **state)
{
    (void)state;
    qf_chain_config cfg = cv_config();
    cv_set(&cfg, "layers", 1);
    cv_set(&cfg, "duration", 2000);
    cv_set(&cfg, "ramp_time", 1000);
    cv_set(&cfg, "average_time", 1000);
    qf_chain *c = cv_create(&cfg);
    assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
    qf_observation o = cv_observe(c);
    uint64_t total, top;
    assert_status(qf_chain_sliding_interfaces(c, &total, &top), QF_OK, "sliding");
    double ledger = (o.input_work - o.dissipated_energy - o.kinetic_energy - o.potential_energy) /
                    o.input_work;
    printf("# N = 1: sliding %llu (the top interface), shear/f0 %.4f, ledger residual %+.2e\n",
           (unsigned long long)total, o.shear_stress, ledger);
    assert_true(all_finite(&o));
    assert_int_equal(top, 1); /* one sinusoid (interface 0) over the unbreakable base */
    assert_int_equal(total, 1);
    assert_close(ledger, 0, 0.01, 0);
    qf_chain_destroy(c);
}

static void test_huge_chain(void **state)
{
    (void)state;
    const char *names[] = {"verlet", "rk4", "rkf45"};
    for (int j = 0; j < 3; j++) {
        qf_chain_config cfg = cv_config();
        cv_set(&cfg, "layers", 1e5);
        cv_set(&cfg, "ramp_time", 0);
        cv_set(&cfg, "initial_noise", 0.1);
        cv_set_s(&cfg, "integrator", names[j]);
        qf_chain *c = cv_create(&cfg);
        uint64_t h0 = cv_hash(c);
        cv_step(c, 5);
        qf_observation o = cv_observe(c);
        assert_true(all_finite(&o));
        assert_true(cv_hash(c) != h0);
        assert_int_equal(o.step, 5);
        printf("# N = 1e5 %s: 5 steps, KE %.4g, W_in %.4g\n", names[j], o.kinetic_energy,
               o.input_work);
        qf_chain_destroy(c);
    }
    qf_chain_config cfg = cv_config();
    cv_set(&cfg, "layers", 1e5);
    cv_set_s(&cfg, "integrator", "msbdf");
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_chain *c = NULL;
    assert_status(qf_chain_create(&cfg, &c, msg, sizeof msg), QF_ERR_NOT_SUPPORTED, msg);
    assert_non_null(strstr(msg, "layers"));
}

/* ---- forced blow-up ------------------------------------------------------------------------ */

typedef struct blowup {
    uint64_t from_step;
    int stress;   /* feed a huge stress (stress drive) instead of a huge velocity */
    long nonfinite_seen;
} blowup;

/* A drive may not make a fixed dt coarser than the configuration did: the velocity case is
 * configured at 1e300 m/s, which the drive holds at 50 m/s until the blow-up. */
static int blowup_drive(qf_drive *d, void *user)
{
    blowup *b = user;
    if (b->stress)
        d->shear_stress = d->step >= b->from_step ? 1e300 : d->shear_stress;
    else
        d->velocity = d->step >= b->from_step ? 1e300 : 50.0;
    return 0;
}

static int blowup_observe(const qf_observation *o, void *user)
{
    blowup *b = user;
    if (!all_finite(o))
        b->nonfinite_seen++;
    return 0;
}

static void check_blowup(const char *integrator, const char *drive, double average_time)
{
    qf_chain_config cfg = cv_config();
    cv_set(&cfg, "layers", 10);
    cv_set(&cfg, "ramp_time", 0);
    cv_set_s(&cfg, "drive", drive);
    cv_set(&cfg, "shear_stress", 0.5);
    cv_set(&cfg, "dt", 0.02);
    cv_set(&cfg, "average_time", average_time);
    cv_set_s(&cfg, "integrator", integrator);
    int stress = strcmp(drive, "stress") == 0;
    if (!stress)
        cv_set(&cfg, "velocity", 1e300);
    qf_chain *c = cv_create(&cfg), *twin = cv_create(&cfg);
    blowup b = {150, stress, 0}, b_twin = {UINT64_MAX, stress, 0};
    assert_status(qf_chain_set_drive(c, blowup_drive, &b), QF_OK, "set_drive");
    assert_status(qf_chain_set_drive(twin, blowup_drive, &b_twin), QF_OK, "set_drive");
    cv_step(c, 100);
    cv_step(twin, 100);
    uint64_t before = cv_hash(c);
    qf_observation o_before = cv_observe(c);
    assert_status(qf_chain_set_observer(c, blowup_observe, &b, 1), QF_OK, "set_observer");
    qf_status s = qf_chain_step(c, 100);
    const char *msg = qf_chain_last_error(c);
    printf("# blow-up %s/%s: %s: \"%s\"\n", integrator, drive, qf_status_name(s), msg);
    assert_status(s, QF_ERR_UNSTABLE, msg);
    char expect[64];
    snprintf(expect, sizeof expect, "step %llu", (unsigned long long)b.from_step);
    assert_non_null(strstr(msg, expect));
    assert_int_equal(cv_hash(c), before);
    qf_observation o = cv_observe(c);
    assert_true(all_finite(&o));
    assert_int_equal(o.step, 100);
    assert_true(o.input_work == o_before.input_work && o.time == o_before.time);
    printf("# blow-up %s/%s: window shear before %.17g, after rollback %.17g\n", integrator,
           drive, o_before.shear_stress, o.shear_stress);
    assert_true(o.shear_stress == o_before.shear_stress);
    assert_true(o.layer_depth == o_before.layer_depth);
    assert_int_equal(b.nonfinite_seen, 0);
    /* the handle stays usable, and the fixed-step schemes continue bit for bit like a twin
     * that never failed (this caught verlet's cached accelerations being recomputed with a
     * stale top position after a rollback: 1.6e-2 off after 100 steps). The GSL drivers are
     * reset by the rollback, so their step-size history differs from the twin's. */
    assert_status(qf_chain_set_drive(c, NULL, NULL), QF_OK, "clear drive");
    cv_step(c, 100);
    cv_step(twin, 100);
    o = cv_observe(c);
    assert_true(all_finite(&o));
    if (strcmp(integrator, "verlet") == 0 || strcmp(integrator, "rk4") == 0) {
        size_t n1;
        double *xa = cv_array(c, QF_CHAIN_POSITIONS, &n1), *xb = cv_array(twin, QF_CHAIN_POSITIONS, NULL);
        double diff = 0;
        for (size_t i = 0; i < n1; i++)
            diff = fmax(diff, fabs(xa[i] - xb[i]));
        printf("# blow-up %s/%s: after rollback + 100 steps, max |x - x_twin| = %.2e%s\n",
               integrator, drive, diff, cv_hash(c) == cv_hash(twin) ? " (bit-identical)" : "");
        assert_int_equal(cv_hash(c), cv_hash(twin));
        free(xa);
        free(xb);
    }
    qf_chain_destroy(c);
    qf_chain_destroy(twin);
}

static void test_forced_blowup(void **state)
{
    (void)state;
    const char *names[] = {"verlet", "rk4", "rkf45", "rk8pd", "msbdf"};
    for (int j = 0; j < 5; j++) {
        check_blowup(names[j], "velocity", 3000);
        check_blowup(names[j], "stress", 3000);
    }
}

/*
 * The rollback must restore the window averages too. With a short window (snapshots every
 * 5 steps, the ring of 17 full after 85 steps) the failing call pushes snapshots over the
 * oldest ones. Before main's 12de8aa the rollback could not bring them back and shear_stress
 * changed from 4.5223 to 4.3797 across a failed call.
 */
static void test_rollback_window(void **state)
{
    (void)state;
    check_blowup("verlet", "velocity", 1.6);
    check_blowup("rk4", "stress", 1.6);
    check_blowup("msbdf", "velocity", 1.6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_no_damping_energy),
        cmocka_unit_test(test_stiff_damping),
        cmocka_unit_test(test_velocity_range),
        cmocka_unit_test(test_one_layer),
        cmocka_unit_test(test_huge_chain),
        cmocka_unit_test(test_forced_blowup),
        cmocka_unit_test(test_rollback_window),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
