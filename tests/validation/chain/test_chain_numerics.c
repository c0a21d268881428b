/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * C8 dimensionless scaling (docs/physics-chain.md §2) and the measured convergence order of the
 * fixed-step integrators (§8.1).
 */
#include "chain_validation.h"

/* ---- C8: dimensionless scaling -------------------------------------------------------- */

/*
 * Set B scales mass by 1/4, amplitude (and pressure) by 4 and length (period, spacing) by 4:
 * omega0 = sqrt(f0 k/m) = 2, so time scales by 1/2, velocity by omega0/k = 8, damping by
 * m omega0 = 1/2, stress by 4, energy per area by 16. (gamma, v, gamma1 = 1, N) are equal.
 * Every factor is a power of two and every operation of the schemes is a product, quotient,
 * sum or sine of such scaled values (sin sees identical arguments), so the dimensionless
 * results must agree bit for bit.
 */
static qf_chain_config scaled_config(const char *integrator, double s_m, double s_f,
                                     double s_l, double duration)
{
    double omega0 = sqrt(s_f / (s_l * s_m)); /* the reduced set has omega0 = 1 */
    double s_t = 1.0 / omega0, s_v = s_l / s_t;
    qf_chain_config cfg = cv_config();
    cv_set(&cfg, "sheet_mass", 1.0 * s_m);
    cv_set(&cfg, "amplitude", 1.0 * s_f);
    cv_set(&cfg, "pressure", 1.0 * s_f);
    cv_set(&cfg, "period", 2 * CV_PI * s_l);
    cv_set(&cfg, "spacing", 1.0 * s_l);
    cv_set(&cfg, "damping", 0.1 * (s_m * omega0));
    /* bottom_damping automatic: sqrt(m f0 k), i.e. gamma1 = 1 in both */
    cv_set(&cfg, "velocity", 50 * s_v);
    cv_set(&cfg, "ramp_time", 0.5 * duration * s_t);
    cv_set(&cfg, "duration", duration * s_t);
    cv_set(&cfg, "average_time", 0.5 * duration * s_t);
    cv_set(&cfg, "dt", 0.01 * s_t);
    cv_set_s(&cfg, "integrator", integrator);
    return cfg;
}

typedef struct dimless {
    size_t n1;
    double *x, *v, *mean_v, *slip; /* k x, v k/omega0, ... */
    double shear, mu, w_in, w_diss, ke, pe, depth;
    uint64_t total, top;
} dimless;

static dimless run_dimless(const qf_chain_config *cfg, double s_m, double s_f, double s_l)
{
    double omega0 = sqrt(s_f / (s_l * s_m)), s_v = s_l * omega0, s_e = s_f * s_l;
    dimless d;
    qf_chain *c = cv_create(cfg);
    assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
    d.x = cv_array(c, QF_CHAIN_POSITIONS, &d.n1);
    d.v = cv_array(c, QF_CHAIN_VELOCITIES, NULL);
    d.mean_v = cv_array(c, QF_CHAIN_MEAN_VELOCITIES, NULL);
    d.slip = cv_array(c, QF_CHAIN_MEAN_SLIP_RATES, NULL);
    for (size_t i = 0; i < d.n1; i++) {
        d.x[i] /= s_l;
        d.v[i] /= s_v;
        d.mean_v[i] /= s_v;
        d.slip[i] /= s_v;
    }
    qf_observation o = cv_observe(c);
    d.shear = o.shear_stress / s_f;
    d.mu = o.friction_coefficient;
    d.w_in = o.input_work / s_e;
    d.w_diss = o.dissipated_energy / s_e;
    d.ke = o.kinetic_energy / s_e;
    d.pe = o.potential_energy / s_e;
    d.depth = o.layer_depth / s_l;
    assert_status(qf_chain_sliding_interfaces(c, &d.total, &d.top), QF_OK, "sliding");
    qf_chain_destroy(c);
    return d;
}

static void free_dimless(dimless *d)
{
    free(d->x);
    free(d->v);
    free(d->mean_v);
    free(d->slip);
}

/* Largest difference of two profiles relative to the profile's largest magnitude. */
static double profile_diff(const double *p, const double *q, size_t n)
{
    double scale = 0, diff = 0;
    for (size_t i = 0; i < n; i++) {
        scale = fmax(scale, fabs(p[i]));
        diff = fmax(diff, fabs(p[i] - q[i]));
    }
    return scale > 0 ? diff / scale : diff;
}

/* Largest relative difference of the dimensionless results (0 when bit-identical): profiles
 * relative to their largest entry, scalars relative to themselves. */
static double compare(const dimless *a, const dimless *b)
{
    assert_int_equal(a->n1, b->n1);
    double worst = 0;
    worst = fmax(worst, profile_diff(a->x, b->x, a->n1));
    worst = fmax(worst, profile_diff(a->v, b->v, a->n1));
    worst = fmax(worst, profile_diff(a->mean_v, b->mean_v, a->n1));
    worst = fmax(worst, profile_diff(a->slip, b->slip, a->n1));
#define CMP_(p, q) worst = fmax(worst, fabs((p) - (q)) / fmax(fabs(p), 1e-300))
    CMP_(a->shear, b->shear);
    CMP_(a->mu, b->mu);
    CMP_(a->w_in, b->w_in);
    CMP_(a->w_diss, b->w_diss);
    CMP_(a->ke, b->ke);
    CMP_(a->depth + 1, b->depth + 1);
#undef CMP_
    assert_int_equal(a->total, b->total);
    assert_int_equal(a->top, b->top);
    return worst;
}

static void check_power_of_two(const char *integrator, double duration)
{
    qf_chain_config ca = scaled_config(integrator, 1, 1, 1, duration);
    qf_chain_config cb = scaled_config(integrator, 0.25, 4, 4, duration);
    dimless a = run_dimless(&ca, 1, 1, 1), b = run_dimless(&cb, 0.25, 4, 4);
    int identical = memcmp(a.x, b.x, a.n1 * sizeof *a.x) == 0 &&
                    memcmp(a.v, b.v, a.n1 * sizeof *a.v) == 0 &&
                    memcmp(a.mean_v, b.mean_v, a.n1 * sizeof *a.v) == 0 &&
                    a.shear == b.shear && a.mu == b.mu && a.w_in == b.w_in &&
                    a.w_diss == b.w_diss && a.ke == b.ke && a.pe == b.pe;
    double diff = compare(&a, &b);
    printf("# C8 %s, powers of two, tau = %g: sliding %llu, largest relative difference %.3g, "
           "bit-identical %s\n",
           integrator, duration, (unsigned long long)a.total, diff, identical ? "yes" : "no");
    assert_true(identical);
    free_dimless(&a);
    free_dimless(&b);
}

static void test_c8_scaling_verlet(void **state) { (void)state; check_power_of_two("verlet", 6000); }
static void test_c8_scaling_rk4(void **state) { (void)state; check_power_of_two("rk4", 600); }

/*
 * Steel-like SI magnitudes (m = 1.95e-5 kg/m^2, f0 = 3e8 Pa, period 1.5e-9 m, a = 2.5e-9 m):
 * round-off differs, so the comparison is at 1e-12 relative over a horizon on which the
 * round-off of ~1e-16 per step has not been amplified: tau = 20 (2000 steps, ramp over 10).
 * Profiles are compared relative to their largest entry (deep sheets barely move).
 */
static void test_c8_scaling_si(void **state)
{
    (void)state;
    double s_m = 1.95e-5, s_f = 3e8, s_l = 1.5e-9 / (2 * CV_PI);
    qf_chain_config ca = scaled_config("verlet", 1, 1, 1, 20);
    qf_chain_config cb = scaled_config("verlet", s_m, s_f, s_l, 20);
    cv_set(&ca, "spacing", 1.0);
    cv_set(&cb, "spacing", s_l);
    dimless a = run_dimless(&ca, 1, 1, 1), b = run_dimless(&cb, s_m, s_f, s_l);
    double diff = compare(&a, &b);
    printf("# C8 verlet, SI magnitudes, tau = 20: largest relative difference %.3g\n", diff);
    assert_true(diff <= 1e-12);
    free_dimless(&a);
    free_dimless(&b);
}


/* ---- Convergence order of the fixed-step schemes -------------------------------------- */

/*
 * A short, non-chaotic case: N = 8, gamma = 0.1, v = 1 started abruptly (ramp 0, so the
 * drive is smooth for t > 0 and no ramp kink falls inside a step), tau = 16. The same in
 * the stress drive (free top sheet, f = 0.5: the boundary-sheet code paths of the schemes).
 * The error is the largest deviation of any x_n or v_n from rk8pd at rtol = atol = 1e-14
 * (reference error ~1e-13, far below the smallest measured error, 2e-9).
 */
static const char *order_drive = "velocity";

static qf_chain_config order_config(const char *integrator, double dt)
{
    qf_chain_config cfg = cv_config();
    cv_set_s(&cfg, "drive", order_drive);
    cv_set(&cfg, "shear_stress", 0.5);
    cv_set(&cfg, "layers", 8);
    cv_set(&cfg, "velocity", 1);
    cv_set(&cfg, "ramp_time", 0);
    cv_set(&cfg, "duration", 16);
    cv_set(&cfg, "average_time", 16);
    cv_set_s(&cfg, "integrator", integrator);
    cv_set(&cfg, "dt", dt);
    return cfg;
}

static void final_state(const qf_chain_config *cfg, double *xv, size_t *n1)
{
    qf_chain *c = cv_create(cfg);
    assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
    size_t cnt;
    assert_status(qf_chain_copy_array(c, QF_CHAIN_POSITIONS, xv, 16, &cnt), QF_OK, "x");
    assert_status(qf_chain_copy_array(c, QF_CHAIN_VELOCITIES, xv + cnt, 16, &cnt), QF_OK, "v");
    *n1 = cnt;
    qf_chain_destroy(c);
}

static void check_order(const char *integrator, const double *dts, int count, double expect,
                        double tol)
{
    double ref[32], got[32];
    size_t n1;
    qf_chain_config rc = order_config("rk8pd", 16);
    cv_set(&rc, "rtol", 1e-14);
    cv_set(&rc, "atol", 1e-14);
    final_state(&rc, ref, &n1);
    double err[8];
    for (int j = 0; j < count; j++) {
        qf_chain_config cfg = order_config(integrator, dts[j]);
        final_state(&cfg, got, &n1);
        err[j] = 0;
        for (size_t i = 0; i < 2 * n1; i++)
            err[j] = fmax(err[j], fabs(got[i] - ref[i]));
    }
    for (int j = 1; j < count; j++) {
        double order = log2(err[j - 1] / err[j]) / log2(dts[j - 1] / dts[j]);
        printf("# order %s (%s drive): dt %g -> %g: error %.3e -> %.3e, order %.3f\n", integrator, order_drive,
               dts[j - 1], dts[j], err[j - 1], err[j], order);
        /* the asymptotic pairs (all but the coarsest) must show the scheme's order */
        if (j >= 2)
            assert_close(order, expect, tol, 0);
    }
}

static void test_order_verlet(void **state)
{
    (void)state;
    const double dts[] = {0.2, 0.1, 0.05, 0.025, 0.0125};
    order_drive = "velocity";
    check_order("verlet", dts, 5, 2.0, 0.1);
    order_drive = "stress";
    check_order("verlet", dts, 5, 2.0, 0.1);
}

static void test_order_rk4(void **state)
{
    (void)state;
    const double dts[] = {0.4, 0.2, 0.1, 0.05, 0.025};
    order_drive = "velocity";
    check_order("rk4", dts, 5, 4.0, 0.2);
    order_drive = "stress";
    check_order("rk4", dts, 5, 4.0, 0.2);
}

/*
 * dop853's tableau: with rtol = 1 and atol = 1e6 every attempted step is accepted and the
 * output interval dt caps it, so each interval is exactly one step of dt (checked) and the
 * error must fall as dt^8: a wrong digit in a coefficient drops the order to 5 or less. The
 * coarsest pair is left out as for the others, and pairs whose finer error is below 1e-11
 * (within 100x of the reference's ~1e-13). Measured: 8.5 and 8.9 in the velocity drive (its
 * leading error term is small in this case, the next order shows), 8.1 in the stress drive;
 * the bound is 8 - 0.5 below and 9.5 above.
 */
static void check_order_dop853(void)
{
    const double dts[] = {1.6, 0.8, 0.4, 0.2, 0.1};
    double ref[32], got[32], err[5];
    size_t n1;
    qf_chain_config rc = order_config("rk8pd", 16);
    cv_set(&rc, "rtol", 1e-14);
    cv_set(&rc, "atol", 1e-14);
    final_state(&rc, ref, &n1);
    for (int j = 0; j < 5; j++) {
        qf_chain_config cfg = order_config("dop853", dts[j]);
        cv_set(&cfg, "rtol", 1);
        cv_set(&cfg, "atol", 1e6);
        qf_chain *c = cv_create(&cfg);
        assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
        qf_chain_stats st;
        st.struct_size = sizeof st;
        assert_status(qf_chain_stats_get(c, &st), QF_OK, "stats");
        assert_int_equal(st.internal_steps, st.steps); /* one step per output interval */
        assert_int_equal(st.rejected_steps, 0);
        size_t cnt;
        assert_status(qf_chain_copy_array(c, QF_CHAIN_POSITIONS, got, 16, &cnt), QF_OK, "x");
        assert_status(qf_chain_copy_array(c, QF_CHAIN_VELOCITIES, got + cnt, 16, &cnt), QF_OK,
                      "v");
        qf_chain_destroy(c);
        err[j] = 0;
        for (size_t i = 0; i < 2 * n1; i++)
            err[j] = fmax(err[j], fabs(got[i] - ref[i]));
    }
    for (int j = 1; j < 5; j++) {
        double order = log2(err[j - 1] / err[j]) / log2(dts[j - 1] / dts[j]);
        printf("# order dop853 (%s drive): dt %g -> %g: error %.3e -> %.3e, order %.3f\n",
               order_drive, dts[j - 1], dts[j], err[j - 1], err[j], order);
        if (j >= 2 && err[j] > 1e-11) {
            assert_true(order > 7.5);
            assert_true(order < 9.5);
        }
    }
}

static void test_order_dop853(void **state)
{
    (void)state;
    order_drive = "velocity";
    check_order_dop853();
    order_drive = "stress";
    check_order_dop853();
}

/*
 * A host-driven velocity: the drive callback sets, before every step, the mean of
 * V(t) = 1 + 0.5 sin(0.7 t) over the coming step (exact integral), so the top follows
 * x0(t) = integral of V exactly at the step ends and the discrete problem converges to the
 * smooth one at second order. Every step then changes the drive, which makes the verlet
 * scheme recompute its cached accelerations: with the top sheet misplaced by V dt in that
 * recomputation (the bug fixed in chain_forces.c) the measured order was 1.1-1.2 and the
 * error at dt = 0.1 85x larger (0.119 against 1.4e-3). rk4 shows 2.00 here too: the
 * host's step-mean drive limits it. Reference: rk8pd with the same callback at output
 * interval 1e-3 (drive error ~1e-6 of the measured errors). The error is over the free
 * sheets; the top's velocity is by definition the host's mean over the last step.
 */
typedef struct host_drive {
    double h;
} host_drive;

static double host_x0(double t) { return t - 0.5 / 0.7 * (cos(0.7 * t) - 1.0); }

static int host_velocity(qf_drive *d, void *user)
{
    const host_drive *hd = user;
    d->velocity = (host_x0(d->time + hd->h) - host_x0(d->time)) / hd->h;
    return 0;
}

static void host_final_state(const char *integrator, double dt, double *xv, size_t *n1)
{
    qf_chain_config cfg = order_config(integrator, dt);
    if (strcmp(integrator, "rk8pd") == 0) {
        cv_set(&cfg, "rtol", 1e-13);
        cv_set(&cfg, "atol", 1e-13);
    }
    qf_chain *c = cv_create(&cfg);
    host_drive hd = {dt};
    assert_status(qf_chain_set_drive(c, host_velocity, &hd), QF_OK, "set_drive");
    cv_step(c, (uint64_t)(16 / dt + 0.5));
    size_t cnt;
    assert_status(qf_chain_copy_array(c, QF_CHAIN_POSITIONS, xv, 16, &cnt), QF_OK, "x");
    assert_status(qf_chain_copy_array(c, QF_CHAIN_VELOCITIES, xv + cnt, 16, &cnt), QF_OK, "v");
    *n1 = cnt;
    qf_chain_destroy(c);
}

static void test_order_host_drive(void **state)
{
    (void)state;
    order_drive = "velocity";
    double ref[32], got[32], err[5];
    size_t n1;
    host_final_state("rk8pd", 1e-3, ref, &n1);
    const double dts[] = {0.1, 0.05, 0.025, 0.0125};
    for (int j = 0; j < 4; j++) {
        host_final_state("verlet", dts[j], got, &n1);
        err[j] = 0;
        /* the free sheets only: the top's velocity is the host's mean over the last step */
        for (size_t i = 1; i < n1; i++)
            err[j] = fmax(err[j], fmax(fabs(got[i] - ref[i]), fabs(got[n1 + i] - ref[n1 + i])));
    }
    for (int j = 1; j < 4; j++) {
        double order = log2(err[j - 1] / err[j]);
        printf("# order verlet, host drive changing every step: dt %g -> %g: error %.3e -> "
               "%.3e, order %.3f\n",
               dts[j - 1], dts[j], err[j - 1], err[j], order);
        if (j >= 2)
            assert_close(order, 2.0, 0.1, 0);
    }
}


/*
 * The adaptive and implicit integrators on the same case, output every 0.1 (160 intervals,
 * so the drive is re-packed 160 times): the deviation from the rk8pd reference must follow
 * the tolerance (tolerance proportionality: 100x tighter rtol = atol gives > 10x smaller
 * error) and stay below 1e-6 at rtol = atol = 1e-10 (global error of a BDF/RK local-error
 * control over 160 intervals). msbdf carries y[0] over from its own history, so the
 * right-hand side takes the top position from st.x0_ref; with y[0] its error was 4.5e-7.
 */
static double adaptive_error(const char *integrator, double tol, const double *ref)
{
    double got[32];
    size_t n1;
    qf_chain_config cfg = order_config(integrator, 0.1);
    cv_set(&cfg, "rtol", tol);
    cv_set(&cfg, "atol", tol);
    final_state(&cfg, got, &n1);
    double err = 0;
    for (size_t i = 0; i < 2 * n1; i++)
        err = fmax(err, fabs(got[i] - ref[i]));
    return err;
}

static void test_adaptive_accuracy(void **state)
{
    (void)state;
    const char *drives[] = {"velocity", "stress"};
    const char *names[] = {"rkf45", "rk8pd", "msbdf"};
    for (int d = 0; d < 2; d++) {
        order_drive = drives[d];
        double ref[32];
        size_t n1;
        qf_chain_config rc = order_config("rk8pd", 16);
        cv_set(&rc, "rtol", 1e-14);
        cv_set(&rc, "atol", 1e-14);
        final_state(&rc, ref, &n1);
        for (int j = 0; j < 3; j++) {
            double e8 = adaptive_error(names[j], 1e-8, ref);
            double e10 = adaptive_error(names[j], 1e-10, ref);
            printf("# %s (%s drive), output every 0.1: deviation from rk8pd(1e-14) %.2e at "
                   "tol 1e-8, %.2e at tol 1e-10\n",
                   names[j], drives[d], e8, e10);
            assert_true(e10 < 1e-6);
            /* rk8pd's steps are capped by the 0.1 output interval: already at 1e-12 */
            assert_true(e8 > 10 * e10 || e8 < 1e-10);
        }
    }
}

/*
 * dop853 on a chain of 2 600 sheets, long enough that the step is computed in pieces along
 * the chain (the stages of each piece over a margin of neighbours): from seeded displacements
 * of up to 0.5, in both drives, its state at t = 4 must stay within the tolerance's reach of
 * a much tighter rk8pd reference, sheet by sheet. A piece whose margin were a sheet short, or
 * that read a neighbour's stage from the wrong step, would be off by the size of a stage
 * increment there, not by the 1e-10 the control allows per step (a margin one sheet short
 * fails). The bound 1e-8 is 100x that tolerance, for the error's growth over the run;
 * measured: 2.2e-11 in both drives.
 */
static void long_chain_state(const char *integrator, double tol, double *xv, size_t n1)
{
    qf_chain_config cfg = order_config(integrator, 4); /* one output interval: the run */
    cv_set(&cfg, "layers", (double)(n1 - 1));
    cv_set(&cfg, "duration", 4);
    cv_set(&cfg, "average_time", 4);
    cv_set(&cfg, "damping", 0.5);
    cv_set(&cfg, "initial_noise", 0.5);
    cv_set(&cfg, "seed", 3);
    cv_set(&cfg, "rtol", tol);
    cv_set(&cfg, "atol", tol);
    qf_chain *c = cv_create(&cfg);
    assert_status(qf_chain_run(c), QF_OK, qf_chain_last_error(c));
    size_t cnt;
    assert_status(qf_chain_copy_array(c, QF_CHAIN_POSITIONS, xv, n1, &cnt), QF_OK, "x");
    assert_status(qf_chain_copy_array(c, QF_CHAIN_VELOCITIES, xv + n1, n1, &cnt), QF_OK, "v");
    qf_chain_destroy(c);
}

static void test_dop853_long_chain(void **state)
{
    (void)state;
    const size_t n1 = 2601;
    const char *drives[] = {"velocity", "stress"};
    double *ref = malloc(4 * n1 * sizeof *ref), *got = ref + 2 * n1;
    assert_non_null(ref);
    for (int d = 0; d < 2; d++) {
        order_drive = drives[d];
        long_chain_state("rk8pd", 1e-13, ref, n1);
        long_chain_state("dop853", 1e-10, got, n1);
        double err = 0, moved = 0;
        size_t worst = 0;
        for (size_t i = 0; i < 2 * n1; i++) {
            if (fabs(got[i] - ref[i]) > err)
                err = fabs(got[i] - ref[i]), worst = i % n1;
            moved = fmax(moved, fabs(ref[i]));
        }
        printf("# dop853 on %zu sheets (%s drive): max deviation from rk8pd(1e-13) %.2e "
               "(sheet %zu), largest |x| or |v| %.3g\n",
               n1, drives[d], err, worst, moved);
        assert_true(err < 1e-8);
    }
    free(ref);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_c8_scaling_verlet),
        cmocka_unit_test(test_c8_scaling_rk4),
        cmocka_unit_test(test_c8_scaling_si),
        cmocka_unit_test(test_order_verlet),
        cmocka_unit_test(test_order_rk4),
        cmocka_unit_test(test_order_dop853),
        cmocka_unit_test(test_order_host_drive),
        cmocka_unit_test(test_adaptive_accuracy),
        cmocka_unit_test(test_dop853_long_chain),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
