/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Checks T4-T6 of docs/physics-surface.md §1-§3 for the Fourier-filter generator.
 * T4: the ensemble mean of |zhat_k|^2/L over 1000 realisations equals the model C(q_k).
 *   Gaussian amplitudes: |zhat_k|^2/L is exponential (relative std 1; the real Nyquist mode
 *   chi^2_1, relative std sqrt 2), so the mean of n = 1000 has relative std 1/sqrt(n) = 3.2 %
 *   per mode. A 3 % check is only meaningful on bins of m modes (std 1/sqrt(n m)); bins of
 *   m >= 32 modes have std <= 0.56 %, and 3 % is > 5 sigma. Each single mode is checked at
 *   5 sigma (5/sqrt(n)). Exact magnitudes: every realisation equals the model to round-off.
 * T5: the realised h_rms^2 equals (1/L) sum_k C_k (both signs of k) to round-off.
 * T6: the fitted log-log slope equals -1-2H (1-D) and -2-2H (2-D) within 0.05.
 */
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_surface *make(int dim, int n, double hurst, const char *amplitude, double rolloff,
                        unsigned seed)
{
    qf_surface_config cfg;
    assert_status(qf_surface_config_init(&cfg), QF_OK, "init");
    qf_surface_config_set(&cfg, "dimension", dim);
    qf_surface_config_set(&cfg, "points", n);
    qf_surface_config_set(&cfg, "hurst", hurst);
    qf_surface_config_set(&cfg, "seed", seed);
    if (rolloff > 0)
        assert_status(qf_surface_config_set(&cfg, "rolloff_wavelength", rolloff), QF_OK,
                      qf_surface_config_last_error(&cfg));
    assert_status(qf_surface_config_set_string(&cfg, "amplitude_distribution", amplitude), QF_OK,
                  qf_surface_config_last_error(&cfg));
    qf_surface *s = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_create(&cfg, &s, msg, sizeof msg), QF_OK, msg);
    return s;
}

static void per_mode_psd(qf_surface *s, double *q, double *c, size_t n)
{
    size_t count;
    assert_status(qf_surface_copy_psd(s, q, c, NULL, n, &count), QF_OK, qf_surface_last_error(s));
    assert_int_equal(count, n);
}

static void t4_ensemble(const char *amplitude)
{
    enum { N = 1024, M = N / 2, REAL = 1000, BIN = 32 };
    const double length = 1e-6;
    qf_surface *s = make(1, N, 0.8, amplitude, length / 8, 11);
    static double q[M], c[M], mean[M], model[M];
    memset(mean, 0, sizeof mean);
    qf_surface_config cfg;
    cfg.struct_size = sizeof cfg;
    assert_status(qf_surface_get_config(s, &cfg), QF_OK, "get_config");
    double worst_rel = 0;
    for (int r = 0; r < REAL; r++) {
        if (r > 0)
            assert_status(qf_surface_generate(s), QF_OK, qf_surface_last_error(s));
        per_mode_psd(s, q, c, M);
        for (int k = 0; k < M; k++)
            mean[k] += c[k] / REAL;
        if (r == 0)
            assert_status(qf_surface_model_psd(&cfg, q, M, model), QF_OK, "model");
        if (strcmp(amplitude, "exact") == 0)
            for (int k = 0; k < M; k++)
                worst_rel = fmax(worst_rel, fabs(c[k] / model[k] - 1));
    }
    if (strcmp(amplitude, "exact") == 0) {
        printf("# T4 exact: worst per-mode |C/model - 1| over %d realisations = %.3g\n", REAL,
               worst_rel);
        assert_true(worst_rel < 1e-12);
    } else {
        double sigma_mode = 1.0 / sqrt((double)REAL);
        double worst_mode = 0, worst_bin = 0;
        int checked = 0;
        for (int k = 0; k < M; k++) {
            double rel = mean[k] / model[k] - 1;
            double sig = k == M - 1 ? sqrt(2.0) * sigma_mode : sigma_mode;
            worst_mode = fmax(worst_mode, fabs(rel) / sig);
            assert_true(fabs(rel) <= 5 * sig);
        }
        for (int b = 0; b < M / BIN; b++) {
            double sm = 0, sc = 0;
            for (int k = b * BIN; k < (b + 1) * BIN; k++) {
                sm += model[k];
                sc += mean[k];
            }
            /* relative std of the bin mean, from the modes' weights (no mode dominates far) */
            double w2 = 0;
            for (int k = b * BIN; k < (b + 1) * BIN; k++)
                w2 += (k == M - 1 ? 2.0 : 1.0) * model[k] * model[k];
            double sigma_bin = sqrt(w2) / sm / sqrt((double)REAL);
            double rel = sc / sm - 1;
            assert_true(fabs(rel) <= 5 * sigma_bin);
            if (5 * sigma_bin <= 0.03) { /* the 3 % claim is testable on this bin */
                worst_bin = fmax(worst_bin, fabs(rel));
                assert_true(fabs(rel) <= 0.03);
                checked++;
            }
        }
        printf("# T4 gaussian: %d realisations, worst mode %.2f sigma (sigma = %.3f), worst "
               "%d-mode bin |mean/model - 1| = %.4f (limit 0.03) over %d of %d bins\n",
               REAL, worst_mode, sigma_mode, BIN, worst_bin, checked, M / BIN);
        assert_true(checked >= M / BIN / 2); /* low-k bins hold too few modes for 3 % */
    }
    qf_surface_destroy(s);
}

static void test_t4_gaussian(void **state)
{
    (void)state;
    t4_ensemble("gaussian");
}

static void test_t4_exact(void **state)
{
    (void)state;
    t4_ensemble("exact");
}

static void t5_parseval(int dim, const char *amplitude)
{
    int n = dim == 1 ? 4096 : 128;
    qf_surface *s = make(dim, n, 0.7, amplitude, 0, 5);
    size_t nx, ny, count;
    qf_surface_shape(s, &nx, &ny);
    double *z = malloc(nx * ny * sizeof *z);
    assert_status(qf_surface_copy_heights(s, z, nx * ny, &count), QF_OK, "heights");
    double mean = 0, h2 = 0;
    for (size_t i = 0; i < count; i++)
        mean += z[i] / (double)count;
    for (size_t i = 0; i < count; i++)
        h2 += (z[i] - mean) * (z[i] - mean) / (double)count;
    /* (1/A) sum over every mode of C: the analysis of the same heights, all modes */
    qf_surface_stats st = {.struct_size = sizeof st};
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_analyse_stats(z, nx, ny, 1e-6, 1e-6, &st, msg, sizeof msg), QF_OK,
                  msg);
    double sum = 0;
    if (dim == 1) {
        size_t m = nx / 2;
        double *q = malloc(m * sizeof *q), *c = malloc(m * sizeof *c);
        assert_status(qf_surface_analyse_psd(z, nx, 1, 1e-6, 0, 0, 0, q, c, NULL, m, &count,
                                             msg, sizeof msg),
                      QF_OK, msg);
        for (size_t k = 0; k < m; k++)
            sum += (k == m - 1 ? 1.0 : 2.0) * c[k] / 1e-6;
        free(q);
        free(c);
        assert_close(sum, h2, 0, 1e-12);
    }
    assert_close(st.rms_height * st.rms_height, h2, 0, 1e-12);
    printf("# T5 %dD %s: h_rms^2 from heights %.17g, from the PSD %.17g (rel diff %.2g)\n", dim,
           amplitude, h2, dim == 1 ? sum : st.rms_height * st.rms_height,
           fabs((dim == 1 ? sum : st.rms_height * st.rms_height) / h2 - 1));
    if (strcmp(amplitude, "exact") == 0) /* exact magnitudes: h_rms is the target itself */
        assert_close(sqrt(h2), 2e-9, 0, 1e-12);
    free(z);
    qf_surface_destroy(s);
}

static void test_t5_parseval(void **state)
{
    (void)state;
    t5_parseval(1, "gaussian");
    t5_parseval(1, "exact");
    t5_parseval(2, "gaussian");
    t5_parseval(2, "exact");
}

/* Slope of the PSD of one realisation, fitted per mode (1-D) or per ring (2-D) between
 * 1.01 q_r (the plateau is q <= q_r) and q_nyquist/2. Per mode, log C has the same bias (-gamma/ln 10 for an exponential)
 * at every q, so the slope is unbiased; log-binned means are not (the bias of log of a mean
 * of m modes, -1/(2m), varies with m and q). */
static void t6_slope(int dim, int n, double hurst, const char *amplitude)
{
    const double length = 1e-6, rolloff = length / 16;
    qf_surface *s = make(dim, n, hurst, amplitude, rolloff, 21);
    qf_surface_config cfg = {.struct_size = sizeof cfg};
    qf_surface_get_config(s, &cfg);
    size_t nx, ny, count;
    qf_surface_shape(s, &nx, &ny);
    double *z = malloc(nx * ny * sizeof *z);
    double *q = malloc(nx * sizeof *q), *c = malloc(nx * sizeof *c);
    qf_surface_copy_heights(s, z, nx * ny, &count);
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_analyse_psd(z, nx, ny, length, length, 0, 0, q, c, NULL, nx,
                                         &count, msg, sizeof msg),
                  QF_OK, msg);
    double q_r = 2 * 3.14159265358979323846 / rolloff, q_nyq = 3.14159265358979323846 * n / length;
    qf_surface_fit fit = {.struct_size = sizeof fit};
    assert_status(qf_surface_fit_psd(q, c, count, 1.01 * q_r, q_nyq / 2, dim, &fit, msg,
                                     sizeof msg),
                  QF_OK, msg);
    double expected = -(double)dim - 2 * hurst;
    printf("# T6 %dD N=%d H=%.2f %s: slope %.4f +- %.4f (expected %.2f), H = %.4f +- %.4f, "
           "%zu points; roll-off q_r fit %.4g +- %.2g (true %.4g) 1/m\n",
           dim, n, hurst, amplitude, fit.slope, fit.slope_error, expected, fit.hurst,
           fit.hurst_error, fit.points, fit.rolloff_wavevector, fit.rolloff_error, q_r);
    assert_close(fit.slope, expected, 0.05, 0);
    assert_true(fit.slope_error < 0.05 / 2); /* the check resolves 0.05 */
    assert_close(fit.rolloff_wavevector, q_r, 3 * fit.rolloff_error, 0);
    assert_true(fit.rolloff_error < 0.5 * q_r);
    free(q);
    free(c);
    free(z);
    qf_surface_destroy(s);
}

static void test_t6_slope(void **state)
{
    (void)state;
    t6_slope(1, 1 << 16, 0.8, "gaussian");
    t6_slope(1, 1 << 16, 0.3, "gaussian");
    t6_slope(1, 1 << 12, 0.8, "exact");
    t6_slope(2, 512, 0.8, "gaussian");
    t6_slope(2, 512, 0.5, "exact");
}

/* The short cut-off: no power above q_s; the fit finds it. */
static void test_short_cutoff(void **state)
{
    (void)state;
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "points", 4096);
    qf_surface_config_set(&cfg, "short_cutoff_wavelength", 1e-6 / 512);
    qf_surface *s = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_create(&cfg, &s, msg, sizeof msg), QF_OK, msg);
    static double q[2048], c[2048];
    size_t count;
    qf_surface_copy_psd(s, q, c, NULL, 2048, &count);
    double q_s = 2 * 3.14159265358979323846 * 512 / 1e-6;
    for (size_t k = 0; k < count; k++)
        if (q[k] > q_s * 1.0001)
            assert_true(c[k] < 1e-30 * c[0]);
    qf_surface_fit fit = {.struct_size = sizeof fit};
    assert_status(qf_surface_fit_psd(q, c, count, q[0], q_s * 0.9, 1, &fit, msg, sizeof msg),
                  QF_OK, msg);
    assert_close(fit.short_cutoff_wavevector, q_s, 0, 0.01);
    qf_surface_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_t4_gaussian), cmocka_unit_test(test_t4_exact),
        cmocka_unit_test(test_t5_parseval), cmocka_unit_test(test_t6_slope),
        cmocka_unit_test(test_short_cutoff),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
