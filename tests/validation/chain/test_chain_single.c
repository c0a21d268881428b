/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Single interface (docs/physics-chain.md §3, checks C1-C4): layers = 0 in the stress drive is one free
 * sheet on a sinusoidal base with a dashpot alpha1 to ground, m x'' + alpha1 x' + f0 sin kx = F.
 * In reduced units m = f0 = k = 1 this is phi'' + gamma phi' + sin phi = f with gamma = alpha1,
 * the tilted washboard / RCSJ junction.
 */
#include "chain_validation.h"

/* One free sheet on the sinusoidal base, reduced units, damping gamma on the base dashpot. */
static qf_chain_config single(double gamma, double dt)
{
    qf_chain_config cfg = cv_config();
    cv_set_s(&cfg, "drive", "stress");
    cv_set(&cfg, "layers", 0);
    cv_set_s(&cfg, "bottom_interface", "sinusoid");
    cv_set(&cfg, "damping", gamma);
    cv_set(&cfg, "bottom_damping", gamma);
    cv_set_s(&cfg, "integrator", "rk4");
    cv_set(&cfg, "dt", dt);
    cv_set(&cfg, "ramp_time", 0);
    return cfg;
}

/* ---- C1: static threshold ------------------------------------------------------------- */

/*
 * f ramped slowly from 0 (a sudden f = 0.999 at phi = 0 overshoots the saddle, docs/physics-chain.md §3).
 * Ramp 20000: near the end the equilibrium moves at d(asin f)/dt = r/sqrt(1-f^2) = 1.1e-3,
 * kinetic energy 6e-7, against a barrier of (2 sqrt2/3)(1-f)^(3/2) = 3e-5 at f = 0.999, so
 * the adiabatic lag cannot carry it over (50x margin). dt = 0.02 (rk4, omega <= 1).
 */
static void run_threshold(double f, double *x_end, double *x_max)
{
    qf_chain_config cfg = single(0.1, 0.02);
    cv_set(&cfg, "shear_stress", f);
    cv_set(&cfg, "ramp_time", 20000);
    cv_set(&cfg, "average_time", 2000);
    qf_chain *c = cv_create(&cfg);
    double xmax = -HUGE_VAL;
    for (int chunk = 0; chunk < 250; chunk++) { /* 25000 time units */
        cv_advance(c, 100.0);
        double x = cv_value(c, QF_CHAIN_POSITIONS, 0);
        xmax = fmax(xmax, x);
    }
    *x_end = cv_value(c, QF_CHAIN_POSITIONS, 0);
    *x_max = xmax;
    qf_chain_destroy(c);
}

static void test_c1_static_threshold(void **state)
{
    (void)state;
    double x_end, x_max;
    run_threshold(0.999, &x_end, &x_max);
    double saddle = CV_PI - asin(0.999);
    printf("# C1 f=0.999: x_end = %.6f (equilibrium asin f = %.6f, saddle %.6f), max x %.6f\n",
           x_end, asin(0.999), saddle, x_max);
    assert_true(x_max < saddle);
    assert_close(x_end, asin(0.999), 0.02, 0);
    run_threshold(1.001, &x_end, &x_max);
    printf("# C1 f=1.001: x_end = %.1f = %.1f periods\n", x_end, x_end / (2 * CV_PI));
    /* running: after f crosses 1 at t = 19980 the sheet slides at about f/gamma = 10 */
    assert_true(x_end > 100 * 2 * CV_PI);
}

/* ---- C2: retrapping force ------------------------------------------------------------- */

/* Drive schedule for the sweeps: `kick` until the main loop sees the sheet running, then a
 * linear sweep from f_start at `rate` (per unit time), optionally held at f_hold. */
typedef struct sweep {
    int phase; /* 0 kick, 1 sweeping */
    double kick, f_start, rate, f_floor, t_switch, f_now;
} sweep;

static int sweep_drive(qf_drive *d, void *user)
{
    sweep *s = user;
    if (s->phase == 0)
        s->f_now = s->kick;
    else
        s->f_now = fmax(s->f_floor, s->f_start - s->rate * (d->time - s->t_switch));
    d->shear_stress = s->f_now;
    return 0;
}

/*
 * Start running with f = 1.2 > 1, then sweep f down from 1.3 f_r at rate r = 1e-3 gamma^2
 * until the sheet locks (first backward swing, v < 0: a running orbit has phi' > 0
 * everywhere). The running state relaxes on 1/gamma, so the sweep lags by about r/gamma =
 * 1e-3 gamma, 0.08 % of f_r = 1.27 gamma; the lock is detected within one step.
 */
static double retrap(double gamma, double dt, double rate_factor)
{
    qf_chain_config cfg = single(gamma, dt);
    cv_set(&cfg, "shear_stress", 1.2);
    cv_set(&cfg, "average_time", 100);
    qf_chain *c = cv_create(&cfg);
    double fr_expect = 4.0 / CV_PI * gamma;
    sweep s = {0, 1.2, 1.3 * fr_expect, rate_factor * gamma * gamma, 0.0, 0, 0};
    assert_status(qf_chain_set_drive(c, sweep_drive, &s), QF_OK, "set_drive");
    double f_lock = NAN;
    uint64_t max_steps = (uint64_t)((5.0 / gamma + 0.6 * fr_expect / s.rate) / dt);
    for (uint64_t i = 0; i < max_steps; i++) {
        cv_step(c, 1);
        double x = cv_value(c, QF_CHAIN_POSITIONS, 0);
        double v = cv_value(c, QF_CHAIN_VELOCITIES, 0);
        if (s.phase == 0 && x > 2 * 2 * CV_PI) {
            s.phase = 1;
            s.t_switch = cv_observe(c).time;
        } else if (s.phase == 1 && s.f_now < s.f_start - 0.05 * fr_expect && v < 0) {
            f_lock = s.f_now;
            break;
        }
    }
    qf_chain_destroy(c);
    return f_lock;
}

static void test_c2_retrapping(void **state)
{
    (void)state;
    /* docs/physics-chain.md §3: f_r / (4 gamma / pi) by an independent RK4 computation */
    const double gammas[] = {0.01, 0.05, 0.1};
    const double ratio[] = {1.0000, 0.9994, 0.9975};
    for (int i = 0; i < 3; i++) {
        double g = gammas[i];
        double expect = 4.0 / CV_PI * g * ratio[i];
        double f = retrap(g, 0.02, 1e-3);
        printf("# C2 gamma=%.3g: f_lock = %.6f, (4/pi) gamma ratio = %.6f, rel diff %+.2e\n", g, f,
               expect, f / expect - 1);
        assert_close(f, expect, 0, 0.01);
    }
}

/* ---- C3: bistability edge ------------------------------------------------------------- */

/*
 * Running at f = 1.05, then f swept down to 1 - 1e-4 over 200 time units and held for 4000.
 * The running state survives iff f_r(gamma) < 1 - 1e-4: by docs/physics-chain.md §3 f_r(1.18) = 0.99988,
 * and no running state exists at f = 1- for gamma >= 1.19. Survival: no backward swing and
 * still advancing (> 2 periods) over the last 2000 time units.
 */
static int survives(double gamma)
{
    qf_chain_config cfg = single(gamma, 0.02);
    cv_set(&cfg, "shear_stress", 1.05);
    cv_set(&cfg, "average_time", 100);
    qf_chain *c = cv_create(&cfg);
    double f_hold = 1.0 - 1e-4;
    sweep s = {0, 1.05, 1.05, (1.05 - f_hold) / 200.0, f_hold, 0, 0};
    assert_status(qf_chain_set_drive(c, sweep_drive, &s), QF_OK, "set_drive");
    int locked = 0;
    double x_mid = NAN, t_mid = NAN;
    for (uint64_t i = 0; i < 400000 && !locked; i++) { /* 8000 time units at most */
        cv_step(c, 1);
        double x = cv_value(c, QF_CHAIN_POSITIONS, 0);
        double v = cv_value(c, QF_CHAIN_VELOCITIES, 0);
        double t = (double)(i + 1) * 0.02;
        if (s.phase == 0 && x > 2 * 2 * CV_PI) {
            s.phase = 1;
            s.t_switch = t;
        } else if (s.phase == 1) {
            locked = v < 0;
            double held = t - s.t_switch - 200.0;
            if (held >= 2000.0 && isnan(x_mid)) {
                x_mid = x;
                t_mid = t;
            }
            if (held >= 4000.0) {
                locked = x - x_mid < 2 * 2 * CV_PI;
                printf("# C3 gamma=%.3f: %.1f periods over the last %.0f time units\n", gamma,
                       (x - x_mid) / (2 * CV_PI), t - t_mid);
                break;
            }
        }
    }
    if (locked)
        printf("# C3 gamma=%.3f: locked at f = %.5f\n", gamma, s.f_now);
    qf_chain_destroy(c);
    return !locked;
}

static void test_c3_bistability_edge(void **state)
{
    (void)state;
    assert_true(survives(1.17));
    assert_false(survives(1.20));
    /* locate the edge to 0.005 between the two */
    double g_c = NAN;
    for (double g = 1.175; g < 1.1999; g += 0.005)
        if (!survives(g)) {
            g_c = g;
            break;
        }
    printf("# C3 running state at f = 1-1e-4 lost first at gamma = %.3f\n", g_c);
    assert_true(g_c >= 1.17 && g_c <= 1.20);
}


/* ---- C4: overdamped force-velocity law ------------------------------------------------ */

/*
 * Physical units, f0 = k = 1, alpha = alpha1 = 1, so gamma = alpha/(m omega0) = m^(-1/2) and
 * in reduced units (tau = omega0 t, u = k V/omega0) the law u = sqrt(f^2-1)/gamma reads
 * V = sqrt(F^2 - f0^2)/alpha, independent of m. The inertia term is a small correction: measured
 * below it falls 100x per 10x in m, i.e. it is of order 1/gamma^4 = m^2 (5e-5 at gamma = 10,
 * 5e-7 at gamma = 31.6, below the 1e-8 integrator tolerance at gamma = 100). The stiff system
 * (alpha/m up to 1e4) runs on msbdf, output every 0.05 s; the period is timed between
 * crossings of x = 2 pi j by cubic Hermite interpolation of (x, v) at the outputs (error
 * ~1e-9 of the period, far below 1e-3).
 */
static double overdamped_velocity(double m, double f)
{
    qf_chain_config cfg = single(1.0, 0.05);
    cv_set(&cfg, "sheet_mass", m);
    cv_set(&cfg, "shear_stress", f);
    cv_set_s(&cfg, "integrator", "msbdf");
    cv_set(&cfg, "rtol", 1e-11);
    cv_set(&cfg, "atol", 1e-12);
    qf_chain *c = cv_create(&cfg);
    double h = 0.05, x0 = 0, v0 = 0, t0 = 0, t_first = NAN, t_last = NAN;
    int next = 1, first = 2, last = 6; /* time crossings 2..6: four whole periods */
    while (next <= last) {
        cv_step(c, 1);
        double x1 = cv_value(c, QF_CHAIN_POSITIONS, 0), v1 = cv_value(c, QF_CHAIN_VELOCITIES, 0);
        double t1 = t0 + h, target = 2 * CV_PI * next;
        if (x1 >= target) {
            /* root of the cubic Hermite interpolant on [t0, t1] by bisection */
            double lo = 0, hi = 1;
            for (int it = 0; it < 60; it++) {
                double s = 0.5 * (lo + hi), s2 = s * s, s3 = s2 * s;
                double x = (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * h * v0 +
                           (-2 * s3 + 3 * s2) * x1 + (s3 - s2) * h * v1;
                if (x < target)
                    lo = s;
                else
                    hi = s;
            }
            double tc = t0 + 0.5 * (lo + hi) * h;
            if (next == first)
                t_first = tc;
            if (next == last)
                t_last = tc;
            next++;
        }
        x0 = x1;
        v0 = v1;
        t0 = t1;
        assert_true(t0 < 1e4);
    }
    qf_chain_destroy(c);
    return 2 * CV_PI * (last - first) / (t_last - t_first);
}

static void test_c4_overdamped(void **state)
{
    (void)state;
    const double forces[] = {1.05, 1.5, 3.0};
    for (int i = 0; i < 3; i++) {
        double f = forces[i], exact = sqrt(f * f - 1.0); /* V = sqrt(F^2-f0^2)/alpha */
        double e2 = overdamped_velocity(1e-2, f) / exact - 1;
        double e3 = overdamped_velocity(1e-3, f) / exact - 1;
        double v4 = overdamped_velocity(1e-4, f);
        printf("# C4 f=%.2f: rel error %+.2e (m=1e-2, gamma=10), %+.2e (m=1e-3), %+.2e "
               "(m=1e-4, gamma=100)\n",
               f, e2, e3, v4 / exact - 1);
        assert_close(v4, exact, 0, 1e-3);
        /* the residual is inertia: it shrinks with m (measured: as m^2) */
        assert_true(fabs(e3) < 0.2 * fabs(e2));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_c1_static_threshold),
        cmocka_unit_test(test_c2_retrapping),
        cmocka_unit_test(test_c3_bistability_edge),
        cmocka_unit_test(test_c4_overdamped),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
