/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The Monte Carlo of the transport against the analytic laws (docs/physics-wear.md §4).
 *
 * Model: particles of size h on a lattice of spacing h, one jump of +-h (1D) or to one of
 * the four neighbours (2D) per jump time h/v, made with probability c (the real-contact
 * fraction); zone [0, L] or [0, L]^2, L = M h, absorbing edges; a particle that leaves is
 * wear and a new one is seeded. Inputs unless stated: v = 10 m/s, h = 20 nm, sigma_y =
 * 250 MPa, P = 1 MPa.
 *
 * Tolerances are four standard errors of the sample (estimated from the sample itself), and
 * the sample sizes are chosen so that four standard errors meet the spec's bound:
 *  W1 MSD = h v t within 2 %: Var(x^2) = 2 n^2 h^4 (1D) so 4 SE = 4 sqrt(2/N) = 1.8 % for
 *     N = 1e5 walkers; mean exit time from the centre of a 1D zone L^2/(4 h v) (exact on the
 *     lattice: m^2 jumps from m = M/2 sites), relative SD sqrt(2/3), 4 SE = 2.3 % for N = 2e4.
 *  W2 exponent of L = -2.0 +- 0.1 (weighted fit, M = 16 ... 128); the discrete renewal rate
 *     of a uniform layer is 6 M / (M + 1) v (h/L)^2 in 1D, so the prefactor is checked too.
 *  W3 linear in P: the fitted exponent of P is 1 within four of its standard errors.
 */
#include <string.h>
#include <time.h>

#include <gsl/gsl_fit.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static const double V = 10, H = 20e-9;

static qf_wear *make_mc(int dim, double cells, int particles, const char *start, double c)
{
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear_config_set(&cfg, "velocity", V);
    qf_wear_config_set(&cfg, "layer_depth", H);
    qf_wear_config_set(&cfg, "zone_length", cells * H);
    qf_wear_config_set(&cfg, "dimension", dim);
    qf_wear_config_set(&cfg, "particles", particles);
    qf_wear_config_set_string(&cfg, "mc_start", start);
    qf_wear_config_set(&cfg, "contact_fraction", c); /* NaN: P / sigma_y */
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
    return w;
}

static void run(qf_wear *w, qf_wear_mc_result *r)
{
    r->struct_size = sizeof *r;
    assert_status(qf_wear_monte_carlo(w, r), QF_OK, qf_wear_last_error(w));
}

static void test_w1_msd(void **state)
{
    (void)state;
    const uint64_t walkers = 100000;
    for (int dim = 1; dim <= 2; dim++) {
        qf_wear *w = make_mc(dim, 64, 10, "uniform", NAN);
        const uint64_t jumps[] = {100, 400};
        for (int k = 0; k < 2; k++) {
            double msd, se;
            assert_int_equal(qf_wear_mc_msd(w, jumps[k], walkers, &msd, &se), QF_OK);
            double t = (double)jumps[k] * H / V;
            double expected = H * V * t;
            double tol = 4 * se;
            print_message("W1 %dD: t = %g s, MSD = %.6g m^2, h v t = %.6g, rel diff %.4f, 4 SE "
                          "= %.4f\n",
                          dim, t, msd, expected, msd / expected - 1, tol / expected);
            assert_true(tol <= 0.02 * expected); /* the sample is big enough for 2 % */
            assert_close(msd, expected, tol, 0);
        }
        qf_wear_destroy(w);
    }
}

static void test_w1_exit_time_centre(void **state)
{
    (void)state;
    const int n = 20000;
    const double M = 64, L = M * H;
    qf_wear *w = make_mc(1, M, n, "centre", 1.0);
    qf_wear_mc_result r;
    run(w, &r);
    double expected = L * L / (4 * H * V);
    double tol = 4 * r.contact_exit_time_std / sqrt((double)n);
    print_message("W1 exit from centre: %.6g s, L^2/(4hv) = %.6g s, rel diff %.4f, 4 SE = %.4f\n",
                  r.mean_contact_exit_time, expected, r.mean_contact_exit_time / expected - 1,
                  tol / expected);
    assert_true(tol <= 0.03 * expected);
    assert_close(r.mean_contact_exit_time, expected, tol, 0);
    /* with c = 1 nothing waits: the exit time is the contact time */
    assert_close(r.mean_exit_time, r.mean_contact_exit_time, 0, 1e-12);
    /* the distribution: relative SD of the gambler's-ruin time from the middle,
     * sqrt((2 m^2 - 2)/3)/m with m = M/2, checked to 10 % (the SD of a sample SD of a
     * skewed law is larger than for a gaussian; 10 % is > 5 of its SEs at N = 2e4) */
    double m = M / 2, rel_sd = sqrt((2 * m * m - 2) / 3) / m;
    assert_close(r.contact_exit_time_std / r.mean_contact_exit_time, rel_sd, 0, 0.10);
    size_t count;
    assert_int_equal(qf_wear_mc_exit_times(w, NULL, 0, &count), QF_OK);
    assert_int_equal(count, (size_t)n);
    qf_wear_destroy(w);
}

/* Fits ln y = a + s ln x with weights from the standard errors; returns s and its SE. */
static void fit_exponent(const double *x, const double *y, const double *se, size_t n,
                         double *slope, double *slope_se)
{
    double lx[8], ly[8], wt[8];
    for (size_t i = 0; i < n; i++) {
        lx[i] = log(x[i]);
        ly[i] = log(y[i]);
        double s = se[i] / y[i];
        wt[i] = 1 / (s * s);
    }
    double c0, c1, cov00, cov01, cov11, chisq;
    assert_int_equal(gsl_fit_wlinear(lx, 1, wt, 1, ly, 1, n, &c0, &c1, &cov00, &cov01, &cov11,
                                     &chisq),
                     0);
    *slope = c1;
    *slope_se = sqrt(cov11);
}

static void test_w2_exponent_and_prefactor(void **state)
{
    (void)state;
    for (int dim = 1; dim <= 2; dim++) {
        const double cells[] = {16, 32, 64, 128};
        size_t n = dim == 1 ? 4 : 3;
        const int particles = dim == 1 ? 20000 : 10000;
        double L[4], rate[4], se[4];
        for (size_t i = 0; i < n; i++) {
            qf_wear *w = make_mc(dim, cells[i], particles, "uniform", NAN);
            qf_wear_mc_result r;
            run(w, &r);
            L[i] = r.zone_length;
            rate[i] = r.wear_velocity;
            se[i] = r.wear_velocity_stderr;
            print_message("W2 %dD: M = %g, wear velocity %.5g m/s, prefactor %.4f +- %.4f\n",
                          dim, cells[i], r.wear_velocity, r.prefactor, r.prefactor_stderr);
            if (dim == 1) { /* exact discrete renewal rate of the uniform layer */
                double expected = 6 * cells[i] / (cells[i] + 1);
                assert_close(r.prefactor, expected, 4 * r.prefactor_stderr, 0);
            } else {
                /* continuum: 1/(4 * 0.0351443) = 7.1135 for a square, D = h v / 4; the
                 * lattice lowers it by O(1/M) as in 1D (6 M/(M+1)) */
                assert_true(r.prefactor < 7.1135 + 4 * r.prefactor_stderr);
                assert_true(r.prefactor > 7.1135 * (1 - 4.0 / cells[i]));
            }
            qf_wear_destroy(w);
        }
        double s, s_se;
        fit_exponent(L, rate, se, n, &s, &s_se);
        print_message("W2 %dD: exponent of L = %.4f +- %.4f\n", dim, s, s_se);
        assert_true(s_se < 0.03); /* the check can tell -2.0 from -1.9 */
        assert_close(s, -2.0, 0.1, 0);
    }
}

static void test_w3_linear_in_pressure(void **state)
{
    (void)state;
    const double P[] = {0.5e6, 1e6, 2e6, 4e6, 8e6};
    double rate[5], se[5];
    const double M = 32;
    for (size_t i = 0; i < 5; i++) {
        qf_wear_config cfg;
        qf_wear *w = NULL;
        qf_wear_config_init(&cfg);
        qf_wear_config_set(&cfg, "zone_length", M * H);
        qf_wear_config_set(&cfg, "particles", 20000);
        qf_wear_config_set(&cfg, "pressure", P[i]);
        char msg[QF_ERROR_MESSAGE_SIZE];
        assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
        qf_wear_mc_result r;
        run(w, &r);
        rate[i] = r.wear_velocity;
        se[i] = r.wear_velocity_stderr;
        assert_close(r.contact_fraction, P[i] / cfg.yield_stress, 0, 1e-12);
        /* the rate per unit contact fraction is the c = 1 renewal rate 6M/(M+1) v (h/L)^2 */
        double per_c = 6 * M / (M + 1) * V / (M * M);
        assert_close(rate[i] / r.contact_fraction, per_c, 4 * se[i] / r.contact_fraction, 0);
        qf_wear_destroy(w);
    }
    double s, s_se;
    fit_exponent(P, rate, se, 5, &s, &s_se);
    print_message("W3: exponent of P = %.4f +- %.4f\n", s, s_se);
    assert_true(s_se < 0.02);
    assert_close(s, 1.0, 4 * s_se, 0);
}

static void test_reproducible_bits(void **state)
{
    (void)state;
    double a[500], b[500];
    size_t n;
    uint64_t hash[2];
    for (int k = 0; k < 2; k++) {
        qf_wear *w = make_mc(2, 24, 500, "uniform", NAN);
        qf_wear_mc_result r;
        run(w, &r);
        assert_int_equal(qf_wear_mc_exit_times(w, k ? b : a, 500, &n), QF_OK);
        assert_int_equal(qf_wear_state_hash(w, &hash[k]), QF_OK);
        qf_wear_destroy(w);
    }
    assert_memory_equal(a, b, sizeof a);
    assert_true(hash[0] == hash[1]);
    {   /* another seed: another stream */
        qf_wear_config cfg;
        qf_wear_config_init(&cfg);
        qf_wear_config_set(&cfg, "zone_length", 24 * H);
        qf_wear_config_set(&cfg, "dimension", 2);
        qf_wear_config_set(&cfg, "particles", 500);
        qf_wear_config_set(&cfg, "seed", 2);
        qf_wear *w = NULL;
        char msg[QF_ERROR_MESSAGE_SIZE];
        assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
        qf_wear_mc_result r;
        run(w, &r);
        uint64_t other;
        assert_int_equal(qf_wear_state_hash(w, &other), QF_OK);
        assert_true(other != hash[0]);
        qf_wear_destroy(w);
    }
    /* a second run on the same handle continues the stream: different times */
    qf_wear *w = make_mc(2, 24, 500, "uniform", NAN);
    qf_wear_mc_result r;
    run(w, &r);
    run(w, &r);
    assert_int_equal(qf_wear_mc_exit_times(w, b, 500, &n), QF_OK);
    assert_true(memcmp(a, b, sizeof a) != 0);
    qf_wear_destroy(w);
}

static void test_budget_and_montecarlo_model(void **state)
{
    (void)state;
    /* the engine zone (L/h = 75000) is far beyond the budget: refused, handle usable */
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_int_equal(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK);
    qf_wear_mc_result r = {.struct_size = sizeof r};
    assert_int_equal(qf_wear_mc_result_get(w, &r), QF_ERR_INVALID_ARGUMENT);
    assert_int_equal(qf_wear_monte_carlo(w, &r), QF_ERR_NOT_SUPPORTED);
    assert_non_null(strstr(qf_wear_last_error(w), "max_particle_steps"));
    /* the refusal opens with what asked for the run: here the function called */
    assert_int_equal(strncmp(qf_wear_last_error(w), "qf_wear_monte_carlo: particles = ", 33), 0);
    qf_wear_estimate e = {.struct_size = sizeof e};
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    qf_wear_destroy(w);
    qf_wear_config_set_string(&cfg, "model", "montecarlo");
    assert_int_equal(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_ERR_NOT_SUPPORTED);
    assert_null(w);
    /* at creation it is the model choice: the parameter a user changes (or the budget) */
    assert_int_equal(strncmp(msg, "model = montecarlo: particles = ", 32), 0);
    assert_non_null(strstr(msg, "above max_particle_steps"));
    /* on a small zone the measured prefactor multiplies the estimate */
    qf_wear_config_set(&cfg, "zone_length", 32 * H);
    assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    assert_close(e.prefactor, 6 * 32.0 / 33, 0, 0.05);
    assert_close(e.wear_velocity, e.prefactor * e.paper_wear_velocity, 0, 1e-12);
    r.struct_size = sizeof r;
    assert_int_equal(qf_wear_mc_result_get(w, &r), QF_OK);
    assert_close(r.prefactor, e.prefactor, 0, 0);
    qf_wear_destroy(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_w1_msd),
        cmocka_unit_test(test_w1_exit_time_centre),
        cmocka_unit_test(test_w2_exponent_and_prefactor),
        cmocka_unit_test(test_w3_linear_in_pressure),
        cmocka_unit_test(test_reproducible_bits),
        cmocka_unit_test(test_budget_and_montecarlo_model),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
