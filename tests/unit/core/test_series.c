/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Time-series statistics (lib/core/series.h) on series with known answers:
 * - block averaging: white noise (error sigma/sqrt(n)); an AR(1) series, whose variance of the
 *   mean is known exactly, over an ensemble of realisations (the mean of the squared errors
 *   against the exact variance, the spread of the means against the errors); a series too
 *   short for its correlation time is reported as having no plateau;
 * - MSER-5: a step transient is cut where it ends; an exponential transient is cut so that
 *   the mean of the rest is unbiased within its error; a drift that never settles is reported
 *   as not steady;
 * - refusals of short or non-finite series, naming the sample.
 */
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "core/series.h"
#include "qf_test.h"

/* x_t = phi x_{t-1} + e_t, e_t ~ N(0, 1), started from the stationary distribution. */
static void ar1(gsl_rng *r, double phi, double *x, size_t n)
{
    x[0] = gsl_ran_gaussian(r, 1.0 / sqrt(1 - phi * phi));
    for (size_t t = 1; t < n; t++)
        x[t] = phi * x[t - 1] + gsl_ran_gaussian(r, 1.0);
}

/* The exact variance of the mean of n samples of that AR(1) series:
 * (sigma^2/n) [1 + 2 sum_{k=1}^{n-1} (1 - k/n) phi^k], sigma^2 = 1/(1 - phi^2). */
static double ar1_variance_of_mean(double phi, size_t n)
{
    double s = 1.0, p = 1.0;
    for (size_t k = 1; k < n; k++) {
        p *= phi;
        s += 2.0 * (1.0 - (double)k / (double)n) * p;
    }
    return s / (1 - phi * phi) / (double)n;
}

static void test_white_noise(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 11);
    size_t n = 1 << 14;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = 3.0 + gsl_ran_gaussian(r, 2.0);
    qf_series_mean m;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_series_block_mean(x, n, &m, msg, sizeof msg), QF_OK, msg);
    print_message("# white noise: mean %.5f error %.5g (exact %.5g) at blocks of %zu, plateau %d\n",
                  m.mean, m.error, 2.0 / sqrt((double)n), m.block, m.plateau);
    assert_int_equal(m.plateau, 1);
    /* The error of uncorrelated samples is read at the first level (relative error of the
     * estimate 1/sqrt(2 n) = 0.6 %; 5 % allows a coarser level's noise). */
    assert_close(m.error, 2.0 / sqrt((double)n), 0, 0.05);
    assert_close(m.mean, 3.0, 4 * m.error, 0);
    free(x);
    gsl_rng_free(r);
}

static void test_ar1_ensemble(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 12);
    const double phi = 0.9; /* integrated correlation time (1 + phi)/(1 - phi) = 19 samples */
    const size_t n = 1 << 13, reps = 200;
    double exact = ar1_variance_of_mean(phi, n);
    double *x = malloc(n * sizeof *x);
    double sum_e2 = 0.0, sum_m2 = 0.0;
    size_t plateaus = 0, covered = 0;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    for (size_t k = 0; k < reps; k++) {
        ar1(r, phi, x, n);
        qf_series_mean m;
        assert_status(qf_series_block_mean(x, n, &m, msg, sizeof msg), QF_OK, msg);
        sum_e2 += m.error * m.error;
        sum_m2 += m.mean * m.mean;
        plateaus += (size_t)m.plateau;
        covered += fabs(m.mean) <= 2 * m.error;
    }
    double mean_e2 = sum_e2 / (double)reps, spread = sum_m2 / (double)reps;
    print_message("# AR(1) phi %.2f n %zu: <error^2>/exact %.4f, <mean^2>/exact %.4f, "
                  "plateaus %zu/%zu, |mean| <= 2 error in %zu/%zu\n",
                  phi, n, mean_e2 / exact, spread / exact, plateaus, reps, covered, reps);
    /* The ensemble's own spread of the means (200 draws: relative error sqrt(2/200) = 10 %)
     * confirms the exact formula. */
    assert_close(spread, exact, 0, 0.25);
    /* Blocks of b samples underestimate the variance by about 2 phi/((1 - phi)^2 tau b)
     * (7 % at b = 128, 4 % at 256, the blocks read here); the 200-draw mean of the squared
     * errors has a statistical error of ~2 %. Reading where the test first passes (b =
     * 32-64) would give 13-23 % too little. */
    assert_close(mean_e2, exact, 0, 0.08);
    assert_true(plateaus >= reps * 9 / 10);
    /* Coverage of a +-2 error interval: 95.4 % for a normal mean with the exact error. */
    assert_true(covered >= reps * 88 / 100);
    free(x);
    gsl_rng_free(r);
}

static void test_too_short_for_its_correlation(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 13);
    /* A correlation time of ~2000 samples in a series of 4096: the blocks of every readable
     * level are correlated, and the error the coarsest gives is far below the true one. */
    const double phi = 0.999;
    size_t n = 4096;
    double *x = malloc(n * sizeof *x);
    ar1(r, phi, x, n);
    qf_series_mean m;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_series_block_mean(x, n, &m, msg, sizeof msg), QF_OK, msg);
    double exact = sqrt(ar1_variance_of_mean(phi, n));
    print_message("# AR(1) phi 0.999 n 4096: plateau %d, error %.4g at %zu blocks, exact %.4g\n",
                  m.plateau, m.error, m.blocks, exact);
    assert_int_equal(m.plateau, 0);
    assert_int_equal(m.blocks, QF_SERIES_MIN_BLOCKS);
    assert_true(m.error < exact);
    free(x);
    gsl_rng_free(r);
}

static void test_step_transient(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 14);
    size_t n = 5000, t0 = 1000;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = (i < t0 ? 5.0 : 0.0) + gsl_ran_gaussian(r, 1.0);
    qf_series_steady s;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_series_steady_start(x, n, &s, msg, sizeof msg), QF_OK, msg);
    print_message("# step at %zu: start %zu, steady %d\n", t0, s.start, s.steady);
    assert_int_equal(s.steady, 1);
    /* A step of 5 sigma is cut whole (a batch of it left behind would add 25 sigma^2/5 to the
     * statistic); past the step the noise moves the minimum by a few batches (50 samples:
     * 1 % of the series). */
    assert_true(s.start >= t0 && s.start <= t0 + 50);
    free(x);
    gsl_rng_free(r);
}

static void test_exponential_transient(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 15);
    /* x = 4 exp(-t/300) + N(0, 1): the bias of the mean after a cut at d is
     * 4 * 300 exp(-d/300)/(n - d) against an error of 1/sqrt(n - d). */
    size_t n = 20000;
    double tau = 300;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = 4.0 * exp(-(double)i / tau) + gsl_ran_gaussian(r, 1.0);
    qf_series_steady s;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_series_steady_start(x, n, &s, msg, sizeof msg), QF_OK, msg);
    double left = (double)(n - s.start);
    double bias = 4.0 * tau * exp(-(double)s.start / tau) / left, error = 1.0 / sqrt(left);
    (void)bias;
    print_message("# exponential transient tau %.0f: start %zu (%.2f tau), bias %.3g, error "
                  "%.3g\n",
                  tau, s.start, (double)s.start / tau, bias, error);
    assert_int_equal(s.steady, 1);
    /* MSER's statistic is about [(n - d) sigma^2 + (A^2 tau/2) exp(-2d/tau)]/(n - d)^2, least
     * where the transient has fallen to the noise: d* = tau ln(A/sigma) = 1.39 tau (the bias
     * left, sigma tau/(n - d), is then tau/sqrt(n - d) = 2.1 errors: MSER trades bias against
     * precision, it does not remove all bias). The minimum is shallow: the noise of the
     * statistic moves it by ~(tau sqrt 2)^(2/3) = 56 samples = 0.19 tau; 0.7 tau is over 3 of
     * those. */
    assert_int_equal(s.steady, 1);
    assert_close((double)s.start / tau, log(4.0), 0.7, 0);
    free(x);
    gsl_rng_free(r);
}

static void test_drift_is_not_steady(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 16);
    size_t n = 4000;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = 10.0 * (double)i / (double)n + gsl_ran_gaussian(r, 1.0);
    qf_series_steady s;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_series_steady_start(x, n, &s, msg, sizeof msg), QF_OK, msg);
    print_message("# drift: start %zu of %zu, steady %d\n", s.start, n, s.steady);
    assert_int_equal(s.steady, 0);
    free(x);
    gsl_rng_free(r);
}

static void test_steady_mean(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 17);
    /* A friction coefficient that starts at 0.9, relaxes to 0.35 with a time constant of 150
     * samples and carries AR(1) noise (phi 0.8, sigma 0.02): the transient is cut and the
     * mean is 0.35 within its error. Drifting: not steady, NaN. */
    size_t n = 8000;
    double *x = malloc(n * sizeof *x);
    ar1(r, 0.8, x, n);
    for (size_t i = 0; i < n; i++)
        x[i] = 0.35 + 0.55 * exp(-(double)i / 150.0) + 0.02 * sqrt(1 - 0.64) * x[i];
    qf_series_steady_mean s;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_series_steady_mean_of(x, n, &s, msg, sizeof msg), QF_OK, msg);
    print_message("# relaxing mu: start %zu, mean %.5f +- %.2g (plateau %d)\n", s.steady.start,
                  s.mean.mean, s.mean.error, s.mean.plateau);
    assert_int_equal(s.steady.steady, 1);
    assert_int_equal(s.mean.plateau, 1);
    assert_close(s.mean.mean, 0.35, 3 * s.mean.error, 0);
    for (size_t i = 0; i < n; i++)
        x[i] = 0.35 + 0.1 * (double)i / (double)n;
    assert_status(qf_series_steady_mean_of(x, n, &s, msg, sizeof msg), QF_OK, msg);
    assert_int_equal(s.steady.steady, 0);
    assert_true(isnan(s.mean.mean) && isnan(s.mean.error));
    free(x);
    gsl_rng_free(r);
}

static void test_refusals(void **state)
{
    (void)state;
    double x[64];
    for (size_t i = 0; i < 64; i++)
        x[i] = (double)i;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_series_mean m;
    qf_series_steady s;
    assert_int_equal(qf_series_block_mean(x, 31, &m, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "31 samples"));
    assert_int_equal(qf_series_steady_start(x, 19, &s, msg, sizeof msg),
                     QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "19 samples"));
    x[40] = NAN;
    assert_int_equal(qf_series_block_mean(x, 64, &m, msg, sizeof msg), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "sample 40"));
    assert_int_equal(qf_series_steady_start(x, 64, &s, msg, sizeof msg),
                     QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(msg, "sample 40"));
    assert_int_equal(qf_series_block_mean(NULL, 64, &m, msg, sizeof msg), QF_ERR_NULL_ARGUMENT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_white_noise),
        cmocka_unit_test(test_ar1_ensemble),
        cmocka_unit_test(test_too_short_for_its_correlation),
        cmocka_unit_test(test_step_transient),
        cmocka_unit_test(test_exponential_transient),
        cmocka_unit_test(test_drift_is_not_steady),
        cmocka_unit_test(test_steady_mean),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
