/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The chain of docs/physics-chain.md §4 (checks C5-C7): N = 60 sheets, reduced units m = f0 = k = a = 1,
 * velocity drive ramped over 3000, averages over the trailing window 3000 of a run of 6000,
 * unbreakable base spring with the matched dashpot gamma1 = 1.
 */
#include "chain_validation.h"

/*
 * Results of one run. The window is [duration - average_time, duration] exactly, from two
 * snapshots taken here: the library's own trailing window spans between average_time and 17/16
 * of it (ring of 16 snapshots), so at t = 6000 it reaches back into the ramp (t < 3000).
 */
typedef struct layer_run {
    size_t n1;            /* interfaces 0..N */
    double *slip;         /* mean slip rate per interface over the window */
    uint64_t total, top;  /* sliding interfaces (net slip > one period over the window) */
    uint64_t lib_total, lib_top; /* the library's count over its own window */
    double shear;         /* mean top shear stress / f0 = input work / (V0 T f0) */
    double bottom_stress; /* mean f0 k x_N + alpha1 x_N' / f0 (sampled, see run_layer) */
    double bottom_max;    /* largest |spring stress| / f0 seen in the window */
    double momentum_change; /* (P(end) - P(start)) / (T f0) of the free sheets */
    double diss_sampled;  /* our trapezoid sum of alpha (dv)^2 + alpha1 v_N^2 (every = 1 only) */
    qf_observation at_window, at_end;
} layer_run;

static qf_chain_config layer_config(double gamma, double v, double dt)
{
    qf_chain_config cfg = cv_config(); /* N=60, ramp 3000, duration 6000, window 3000 */
    cv_set(&cfg, "damping", gamma);
    cv_set(&cfg, "velocity", v);
    cv_set_s(&cfg, "integrator", "verlet");
    cv_set(&cfg, "dt", dt);
    return cfg;
}

/* Dissipated power alpha sum (v_i - v_{i+1})^2 + alpha1 v_N^2 from a velocity array. */
static double dissipation(const qf_chain_config *eff, const double *v, size_t n)
{
    double p = eff->bottom_damping * v[n] * v[n];
    for (size_t i = 0; i < n; i++)
        p += eff->damping * (v[i] - v[i + 1]) * (v[i] - v[i + 1]);
    return p;
}

/* Runs the configured chain; the base stress (and, with every = 1, the dissipation) is
 * sampled every `every` steps of the window. */
static layer_run run_layer(const qf_chain_config *cfg, uint64_t every)
{
    layer_run r;
    memset(&r, 0, sizeof r);
    qf_chain *c = cv_create(cfg);
    qf_chain_config eff;
    eff.struct_size = sizeof eff;
    assert_status(qf_chain_get_config(c, &eff), QF_OK, "get_config");
    double span = eff.average_time, t_start = eff.duration - span;
    cv_advance(c, t_start);
    r.at_window = cv_observe(c);
    size_t n1 = (size_t)eff.layers + 1, n = n1 - 1, cnt;
    double *x0 = cv_array(c, QF_CHAIN_POSITIONS, &cnt);
    double *v0 = cv_array(c, QF_CHAIN_VELOCITIES, &cnt);
    double *x = malloc(n1 * sizeof *x), *v = malloc(n1 * sizeof *v);
    assert_non_null(x);
    assert_non_null(v);
    double k = 2 * CV_PI / eff.period, sum = 0, h = eff.dt;
    long samples = 0;
    r.bottom_max = 0;
    uint64_t steps = (uint64_t)(span / h + 0.5);
    double p_prev = dissipation(&eff, v0, n), diss = 0;
    assert_close((double)steps * h, span, 1e-9 * span, 0); /* whole steps fill the window */
    for (uint64_t i = 0; i < steps; i += every) {
        cv_step(c, steps - i < every ? steps - i : every);
        assert_status(qf_chain_copy_array(c, QF_CHAIN_POSITIONS, x, n1, &cnt), QF_OK, "x");
        assert_status(qf_chain_copy_array(c, QF_CHAIN_VELOCITIES, v, n1, &cnt), QF_OK, "v");
        double spring = eff.amplitude * k * x[n];
        sum += spring + eff.bottom_damping * v[n];
        double p_now = dissipation(&eff, v, n);
        diss += 0.5 * h * (p_prev + p_now);
        p_prev = p_now;
        r.bottom_max = fmax(r.bottom_max, fabs(spring));
        samples++;
    }
    r.bottom_stress = sum / (double)samples / eff.amplitude;
    r.diss_sampled = every == 1 ? diss : NAN;
    r.bottom_max /= eff.amplitude;
    r.at_end = cv_observe(c);
    double dp = 0;
    for (size_t i = 1; i < n1; i++)
        dp += eff.sheet_mass * (v[i] - v0[i]);
    r.momentum_change = dp / span / eff.amplitude;
    free(v0);
    r.shear = (r.at_end.input_work - r.at_window.input_work) / (eff.velocity * span) /
              eff.amplitude;
    r.n1 = n1;
    r.slip = malloc(n1 * sizeof *r.slip);
    assert_non_null(r.slip);
    int still_top = 1;
    for (size_t i = 0; i < n1; i++) {
        double now = x[i] - (i < n ? x[i + 1] : 0), then = x0[i] - (i < n ? x0[i + 1] : 0);
        r.slip[i] = (now - then) / span;
        int sliding = fabs(now - then) > eff.period;
        r.total += (uint64_t)sliding;
        still_top = still_top && sliding;
        r.top += (uint64_t)still_top;
    }
    assert_status(qf_chain_sliding_interfaces(c, &r.lib_total, &r.lib_top), QF_OK, "sliding");
    free(x0);
    free(x);
    free(v);
    qf_chain_destroy(c);
    return r;
}

/* ---- C5: localized layer -------------------------------------------------------------- */

/*
 * gamma = 0.1, v in {20, 50, 100, 200}, averaged over [9000, 12000] rather than the default
 * [3000, 6000]: at t = 6000 the layers of v = 100 and 200 are still forming (measured momentum
 * change (P(6000) - P(3000))/(T f0) = 0.047 and 0.17: the top and base stresses differ by that
 * much, and at v = 200 the drops in the top block fall by 40 % with depth); by [9000, 12000]
 * it is below 1e-3 for every v. dt = 0.01 resolves the fastest slip (about 11 per unit time:
 * 0.11 rad per step) and the fastest linear mode (omega_max dt = 0.02); at dt = 0.0025 the
 * counts and drops agree (the positions of the stray deep interfaces differ: the start-up is
 * chaotic). Each run takes about 0.3 s.
 */

static void check_layer(double v, double dt)
{
    double gamma = 0.1;
    qf_chain_config cfg = layer_config(gamma, v, dt);
    cv_set(&cfg, "duration", 12000);
    layer_run r = run_layer(&cfg, 10);
    double fr = 4.0 / CV_PI * gamma * 0.9975; /* retrapping force, docs/physics-chain.md §3 */
    double lo = gamma * v, hi = gamma * v / fr;
    double mean = 0, dev = 0, sum = 0;
    for (size_t i = 0; i < r.top; i++)
        mean += r.slip[i] / (double)r.top;
    for (size_t i = 0; i < r.top; i++)
        dev = fmax(dev, fabs(r.slip[i] / mean - 1));
    for (size_t i = 0; i < r.n1; i++)
        sum += r.slip[i];
    printf("# C5 v=%g dt=%g, window [9000, 12000]: M_total = %llu (bounds [%g, %.1f]), top block %llu, mean drop %.3f, "
           "max dev %.2f%%, shear/f0 = %.4f, bottom stress/f0 = %.4f (max |spring| %.4f), dP/(T f0) %.4f\n",
           v, dt, (unsigned long long)r.total, lo, hi, (unsigned long long)r.top, mean, 100 * dev,
           r.shear, r.bottom_stress, r.bottom_max, r.momentum_change);
    printf("#   library count over its window: %llu total, %llu top; drops:",
           (unsigned long long)r.lib_total, (unsigned long long)r.lib_top);
    for (size_t i = 0; i < r.n1; i++)
        if (fabs(r.slip[i]) * 3000 > 2 * CV_PI)
            printf(" [%zu] %.4g", i, r.slip[i]);
    printf("\n");
    assert_true((double)r.total >= lo && (double)r.total <= hi);
    assert_true(r.top >= 2);
    assert_true(dev <= 0.05);
    /* the layer carries a stress inside the bistability window (f_r, 1) */
    assert_true(r.shear > fr && r.shear < 1.0);
    /* the window is steady: momentum change rate below 0.5 % of f0 */
    assert_true(fabs(r.momentum_change) < 0.005);
    /* the static base carries the same mean stress (force balance), below f0 */
    assert_true(fabs(r.bottom_stress) < 1.0);
    assert_close(r.bottom_stress, r.shear, 0.02, 0);
    /* the drops add up to the imposed velocity */
    assert_close(sum, v, 0, 1e-9);
    free(r.slip);
}

static void test_c5_layer_v20(void **state) { (void)state; check_layer(20, 0.01); }
static void test_c5_layer_v50(void **state) { (void)state; check_layer(50, 0.01); }
static void test_c5_layer_v100(void **state) { (void)state; check_layer(100, 0.01); }
static void test_c5_layer_v200(void **state) { (void)state; check_layer(200, 0.01); }


/* ---- C6: no localization when overdamped ---------------------------------------------- */

/*
 * gamma >= 1.3 > gamma_c: no bistability, so every interface carries the same mean stress
 * and slides (shear spreads over the whole chain). Interfaces 0..N-1 are sinusoids; with the
 * sinusoidal base the base interface N slides too.
 */
static void check_overdamped(double gamma, double v, int layers, const char *bottom)
{
    qf_chain_config cfg = layer_config(gamma, v, 0.01);
    cv_set(&cfg, "layers", layers);
    cv_set_s(&cfg, "bottom_interface", bottom);
    cv_set(&cfg, "duration", 12000);
    layer_run r = run_layer(&cfg, 10);
    size_t last = strcmp(bottom, "spring") == 0 ? r.n1 - 1 : r.n1; /* interfaces that can slip */
    double lo = HUGE_VAL, hi = 0;
    for (size_t i = 0; i < last; i++) {
        lo = fmin(lo, r.slip[i]);
        hi = fmax(hi, r.slip[i]);
    }
    printf("# C6 gamma=%g v=%g N=%d base %s: drops in [%.4f, %.4f] (v/%zu = %.4f), sliding %llu "
           "of %zu, shear/f0 %.4f, dP/(T f0) %.1e\n",
           gamma, v, layers, bottom, lo, hi, last, v / (double)last, (unsigned long long)r.total,
           last, r.shear, r.momentum_change);
    assert_true(lo > 0);
    assert_int_equal(r.total, last);
    free(r.slip);
}

static void test_c6_overdamped_chain(void **state)
{
    (void)state;
    check_overdamped(1.3, 50, 60, "spring");
    check_overdamped(2.0, 5, 30, "spring");
    check_overdamped(1.3, 20, 60, "sinusoid");
}


/* ---- C7: energy balance --------------------------------------------------------------- */

/*
 * Two balances from the observation fields. (a) The ledger since the start: input_work =
 * dissipated_energy + kinetic_energy + potential_energy (change). (b) Steady state over the
 * window: the input work V0 <tau> T equals the dissipation sum gamma <drop^2> + alpha1 <v_N^2>
 * integrated by this test from the sheet velocities at every step, independently of the
 * library's ledger (KE and PE are bounded, so their change over the window is small).
 */
static void check_energy(const char *integrator, double dt, double duration)
{
    qf_chain_config cfg = layer_config(0.1, 50, dt);
    cv_set_s(&cfg, "integrator", integrator);
    cv_set(&cfg, "duration", duration);
    layer_run r = run_layer(&cfg, 1);
    qf_observation e = r.at_end, w = r.at_window;
    double ledger = (e.input_work - e.dissipated_energy - e.kinetic_energy - e.potential_energy) /
                    e.input_work;
    double d_in = e.input_work - w.input_work, d_diss = e.dissipated_energy - w.dissipated_energy;
    double d_mech = (e.kinetic_energy + e.potential_energy) - (w.kinetic_energy + w.potential_energy);
    printf("# C7 %s dt=%g: W_in = %.6g, ledger residual (W_in - W_diss - KE - dPE)/W_in = %+.2e; "
           "window: W_in %.6g, our dissipation %.6g (rel %+.2e), library %.6g (rel %+.2e), "
           "d(KE+PE) %.3g\n",
           integrator, dt, e.input_work, ledger, d_in, r.diss_sampled, r.diss_sampled / d_in - 1,
           d_diss, d_diss / d_in - 1, d_mech);
    assert_close(ledger, 0, 0.01, 0);
    assert_close(r.diss_sampled, d_in, 0, 0.01);
    assert_close(d_diss, d_in, 0, 0.01);
    free(r.slip);
}

static void test_c7_energy_verlet(void **state) { (void)state; check_energy("verlet", 0.01, 12000); }
static void test_c7_energy_rk4(void **state) { (void)state; check_energy("rk4", 0.04, 12000); }

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_c5_layer_v20),
        cmocka_unit_test(test_c5_layer_v50),
        cmocka_unit_test(test_c5_layer_v100),
        cmocka_unit_test(test_c5_layer_v200),
        cmocka_unit_test(test_c6_overdamped_chain),
        cmocka_unit_test(test_c7_energy_verlet),
        cmocka_unit_test(test_c7_energy_rk4),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
