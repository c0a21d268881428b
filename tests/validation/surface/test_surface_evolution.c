/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Checks T1-T3 of docs/physics-surface.md §4 for the stochastic transport model (a reconstruction).
 * From a flat start every mode is an Ornstein-Uhlenbeck process, so the ensemble PSD is
 *   C(q, t) = (Gamma / (2 lambda)) (1 - exp(-2 lambda t)),  lambda = D q^order,
 * for any dt (the step is the exact transition). Tolerances come from the sample: for each bin
 * of modes the per-realisation ratio C/C_theory is averaged, and the mean must lie within
 * 5 standard errors of 1 (standard error = sample std / sqrt(n)); where 5 standard errors are
 * below 5 % the 5 % claim of T1 is asserted too.
 * T1: PSD against the closed form (orders 2 and 4). T2: log-log slope -2 (order 2) and -4
 * (order 4) for q >> q_1 = (2 D t)^(-1/2), +- 0.1. T3: h_rms^2 grows as sqrt(t) (beta = 1/4).
 */
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define PI 3.14159265358979323846
#define LEN 1e-6
#define DIFF 1e-12
#define GAMMA 1e-22

static qf_surface *make(int n, int order, double coeff, double dt, unsigned seed)
{
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "points", n);
    qf_surface_config_set(&cfg, "length", LEN);
    qf_surface_config_set_string(&cfg, "initial", "flat");
    qf_surface_config_set(&cfg, "smoothing_order", order);
    qf_surface_config_set(&cfg, "transport_coefficient", coeff);
    qf_surface_config_set(&cfg, "noise_strength", GAMMA);
    qf_surface_config_set(&cfg, "dt", dt);
    qf_surface_config_set(&cfg, "seed", seed);
    qf_surface *s = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_create(&cfg, &s, msg, sizeof msg), QF_OK, msg);
    return s;
}

static double theory(double q, double coeff, int order, double t)
{
    double lambda = coeff * (order == 2 ? q * q : q * q * q * q);
    return GAMMA / (2 * lambda) * -expm1(-2 * lambda * t);
}

/* Ensemble-mean PSD ratio per bin of `bin` modes: mean and standard error over realisations. */
static void t1(int order, double coeff, double t, int steps)
{
    enum { N = 512, M = N / 2, REAL = 1000, BIN = 32, NB = M / BIN };
    qf_surface *s = make(N, order, coeff, t / steps, 3 + (unsigned)order);
    double q[M], c[M], sum[NB] = {0}, sum2[NB] = {0}, mode_mean[M] = {0};
    for (int r = 0; r < REAL; r++) {
        assert_status(qf_surface_reset(s), QF_OK, "reset");
        assert_status(qf_surface_step(s, (uint64_t)steps), QF_OK, qf_surface_last_error(s));
        size_t count;
        assert_status(qf_surface_copy_psd(s, q, c, NULL, M, &count), QF_OK, "psd");
        for (int b = 0; b < NB; b++) {
            double ratio = 0;
            for (int k = b * BIN; k < (b + 1) * BIN; k++)
                ratio += c[k] / theory(q[k], coeff, order, t) / BIN;
            sum[b] += ratio;
            sum2[b] += ratio * ratio;
        }
        for (int k = 0; k < M; k++)
            mode_mean[k] += c[k] / theory(q[k], coeff, order, t) / REAL;
    }
    double worst = 0, worst_z = 0;
    int checked = 0;
    for (int b = 0; b < NB; b++) {
        double mean = sum[b] / REAL;
        double var = (sum2[b] / REAL - mean * mean) * REAL / (REAL - 1);
        double se = sqrt(var / REAL);
        /* theory for comparison: 1/sqrt(REAL * BIN) (exponential modes) */
        assert_true(se < 2.0 / sqrt((double)REAL * BIN));
        assert_true(fabs(mean - 1) <= 5 * se);
        worst_z = fmax(worst_z, fabs(mean - 1) / se);
        if (5 * se <= 0.05) {
            assert_true(fabs(mean - 1) <= 0.05);
            worst = fmax(worst, fabs(mean - 1));
            checked++;
        }
    }
    assert_int_equal(checked, NB);
    for (int k = 0; k < M - 1; k++) /* single modes: 5 sigma, sigma = 1/sqrt(REAL) */
        assert_true(fabs(mode_mean[k] - 1) <= 5 / sqrt((double)REAL));
    printf("# T1 order %d, t = %g s in %d steps, q1 = %.3g 1/m: %d realisations, worst %d-mode "
           "bin |mean/theory - 1| = %.4f (%.2f standard errors)\n",
           order, t, steps,
           order == 2 ? 1 / sqrt(2 * coeff * t) : pow(2 * coeff * t, -0.25), REAL, BIN, worst,
           worst_z);
    qf_surface_destroy(s);
}

static void test_t1_order2(void **state)
{
    (void)state;
    /* q1 = 5e7 1/m in the middle of the grid's 6.3e6 .. 1.6e9 */
    t1(2, DIFF, 2e-4, 4);
}

static void test_t1_order4(void **state)
{
    (void)state;
    /* K such that q1 = (2 K t)^(-1/4) = 5e7 1/m at t = 2e-4 s; one single step */
    double k = 1.0 / (2 * 2e-4 * pow(5e7, 4));
    t1(4, k, 2e-4, 1);
}

/* T2: fitted slope of the ensemble mean in q >= 3 q1 (exp(-18): saturated, C ~ q^-order). */
static void t2(int order, double coeff, double t)
{
    enum { N = 1024, M = N / 2, REAL = 50 };
    qf_surface *s = make(N, order, coeff, t, 7);
    static double q[M], c[M], mean[M];
    memset(mean, 0, sizeof mean);
    for (int r = 0; r < REAL; r++) {
        qf_surface_reset(s);
        assert_status(qf_surface_step(s, 1), QF_OK, qf_surface_last_error(s));
        size_t count;
        qf_surface_copy_psd(s, q, c, NULL, M, &count);
        for (int k = 0; k < M; k++)
            mean[k] += c[k] / REAL;
    }
    double q1 = order == 2 ? 1 / sqrt(2 * coeff * t) : pow(2 * coeff * t, -0.25);
    qf_surface_fit fit = {.struct_size = sizeof fit};
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_fit_psd(q, mean, M, 3 * q1, q[M - 1], 1, &fit, msg, sizeof msg),
                  QF_OK, msg);
    printf("# T2 order %d: slope %.4f +- %.4f over %zu modes (q >= 3 q1 = %.3g 1/m), expected "
           "%d; H = %.3f; plateau meets the line at %.3g 1/m (q1 = %.3g)\n",
           order, fit.slope, fit.slope_error, fit.points, 3 * q1, -order, fit.hurst,
           fit.rolloff_wavevector, q1);
    assert_close(fit.slope, -order, 0.1, 0);
    assert_close(fit.slope, -order, 5 * fit.slope_error, 0);
    qf_surface_destroy(s);
}

static void test_t2_slope(void **state)
{
    (void)state;
    t2(2, DIFF, 1.0 / (2 * DIFF * 2e7 * 2e7)); /* q1 = 2e7 1/m */
    t2(4, 1.0 / (2 * 1e-3 * pow(2e7, 4)), 1e-3);
}

/* Exact expectation of h_rms^2 on the grid: (1/L) sum over +-k of C(q_k, t). */
static double h2_expected(int n, double t)
{
    double sum = 0;
    for (int k = 1; k <= n / 2; k++)
        sum += (k == n / 2 ? 1.0 : 2.0) * theory(2 * PI * k / LEN, DIFF, 2, t);
    return sum / LEN;
}

static void test_t3_growth(void **state)
{
    (void)state;
    enum { N = 16384, REAL = 64, NT = 8 };
    /* q1 from 0.02 q_nyquist down to 10 q_min: before saturation, away from the grid scale */
    double q_min = 2 * PI / LEN, q_max = PI * N / LEN;
    double t_lo = 1 / (2 * DIFF * pow(0.02 * q_max, 2)), t_hi = 1 / (2 * DIFF * pow(10 * q_min, 2));
    double t[NT], sum[NT] = {0}, sum2[NT] = {0};
    for (int i = 0; i < NT; i++)
        t[i] = t_lo * pow(t_hi / t_lo, (double)i / (NT - 1));
    qf_surface *s = make(N, 2, DIFF, t_hi, 17);
    for (int r = 0; r < REAL; r++) {
        qf_surface_reset(s);
        double now = 0;
        for (int i = 0; i < NT; i++) {
            assert_status(qf_surface_advance(s, t[i] - now), QF_OK, qf_surface_last_error(s));
            now = t[i];
            qf_surface_stats st = {.struct_size = sizeof st};
            qf_surface_stats_get(s, &st);
            double h2 = st.rms_height * st.rms_height;
            sum[i] += h2;
            sum2[i] += h2 * h2;
        }
    }
    double sx = 0, sy = 0, sxx = 0, sxy = 0, ex = 0, ey = 0, exx = 0, exy = 0;
    for (int i = 0; i < NT; i++) {
        double mean = sum[i] / REAL;
        double se = sqrt((sum2[i] / REAL - mean * mean) / (REAL - 1));
        double expected = h2_expected(N, t[i]);
        double continuum = GAMMA * sqrt(2 * DIFF * t[i]) / (2 * sqrt(PI) * DIFF);
        printf("# T3 t = %.3e s: h_rms^2 = %.4e +- %.1e m^2, grid expectation %.4e, continuum "
               "sqrt(t) law %.4e\n",
               t[i], mean, se, expected, continuum);
        assert_close(mean, expected, 5 * se, 0);
        double x = log(t[i]), y = log(mean), ye = log(expected);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        ex += x;
        ey += ye;
        exx += x * x;
        exy += x * ye;
    }
    double slope = (NT * sxy - sx * sy) / (NT * sxx - sx * sx);
    double slope_expected = (NT * exy - ex * ey) / (NT * exx - ex * ex);
    printf("# T3: d ln h_rms^2 / d ln t = %.4f (simulated), %.4f (grid expectation), 0.5 "
           "(continuum); growth exponent beta = %.4f\n",
           slope, slope_expected, slope / 2);
    assert_close(slope_expected, 0.5, 0.02, 0);
    assert_close(slope, 0.5, 0.05, 0);
    qf_surface_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_t1_order2),
        cmocka_unit_test(test_t1_order4),
        cmocka_unit_test(test_t2_slope),
        cmocka_unit_test(test_t3_growth),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
