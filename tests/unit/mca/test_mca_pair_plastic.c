/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Pair-level plasticity (plasticity = pair, lib/mca/mca_pair_plastic.h; docs/mca-plasticity.md)
 * for one pair: the response stress E (eps - eps_p) of a pair loaded in tension follows the
 * uniaxial curve through A, B and C within round-off, in fine increments and in one increment
 * across the segments; unloading from B has slope E and changes no plastic strain; the
 * response in compression is the mirror image, and a pair loaded to B and then compressed
 * yields again at -sigma_y2 (isotropic hardening on the accumulated plastic strain); the
 * stored energy of the pair's own term drops by exactly the plastic work of the update.
 * The curve is the 480 MPa grade of the defaults; the test builds the uniaxial curve in total
 * strain from the parameters itself, not from the library's hardening model.
 */
#include <math.h>
#include <string.h>

#include <gsl/gsl_rng.h>

#include "mca/mca_hardening.h"
#include "mca/mca_pair_plastic.h"
#include "mca/mca_return.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

typedef struct material {
    double E, G;
    double strain[4], stress[4]; /* the uniaxial curve: O, A, B, C in total strain */
    mca_hardening curve;
} material;

static material default_material(void)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    material m;
    m.E = c.youngs_modulus;
    m.G = m.E / (2 * (1 + c.poisson_ratio));
    double strain[4] = {0, c.elastic_limit / m.E, c.yield_strain, c.breaking_strain};
    double stress[4] = {0, c.elastic_limit, c.yield_stress, c.ultimate_strength};
    memcpy(m.strain, strain, sizeof strain);
    memcpy(m.stress, stress, sizeof stress);
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_hardening_from_config(&m.curve, &c, msg, sizeof msg), QF_OK, msg);
    return m;
}

/* The uniaxial curve at total strain eps >= 0 on monotonic loading: linear between O, A, B
 * and C, flat at sigma_0 beyond C. */
static double curve_at(const material *m, double eps)
{
    for (int k = 1; k < 4; k++)
        if (eps <= m->strain[k])
            return m->stress[k - 1] + (m->stress[k] - m->stress[k - 1]) *
                                          (eps - m->strain[k - 1]) /
                                          (m->strain[k] - m->strain[k - 1]);
    return m->stress[3];
}

/* A pair loaded in tension from rest to beyond C in `steps` equal increments, with the
 * points A, B and C themselves among them: the response equals the curve at every increment
 * within round-off, and at A, B and C equals sigma_y1, sigma_y2 and sigma_0. */
static void load_along_curve(const material *m, int steps)
{
    double eps_p = 0, kappa = 0, last = 1.2 * m->strain[3];
    int hit = 0;
    for (int k = 1; k <= steps; k++) {
        double eps = last * k / steps;
        /* Land on the next point exactly when this increment passes it. */
        if (hit < 3 && eps >= m->strain[hit + 1]) {
            eps = m->strain[++hit];
            k--;
        }
        double s = qf_mca_pair_response(&m->curve, m->E, eps, &eps_p, &kappa);
        assert_close(s, curve_at(m, eps), 0, 1e-12);
        if (eps == m->strain[hit] && hit > 0)
            assert_close(s, m->stress[hit], 0, 1e-12);
        /* On the curve the offset is the plastic strain eps - s/E, and in tension the
         * accumulated plastic strain is the offset itself. */
        assert_close(eps_p, eps - s / m->E, 1e-15, 0);
        assert_true(kappa == eps_p);
    }
    assert_int_equal(hit, 3);
}

static void test_tension_through_a_b_c(void **state)
{
    (void)state;
    material m = default_material();
    load_along_curve(&m, 5000);
    load_along_curve(&m, 17);
    /* One increment from rest to C crosses both segments: the same point. */
    double eps_p = 0, kappa = 0;
    double s = qf_mca_pair_response(&m.curve, m.E, m.strain[3], &eps_p, &kappa);
    print_message("# one increment to eps_c = %g: s = %.9g Pa (sigma_0 %.9g), eps_p %.9g\n",
                  m.strain[3], s, m.stress[3], eps_p);
    assert_close(s, m.stress[3], 0, 1e-12);
    assert_close(eps_p, m.strain[3] - m.stress[3] / m.E, 1e-15, 0);
    /* Below A nothing yields. */
    eps_p = kappa = 0;
    s = qf_mca_pair_response(&m.curve, m.E, 0.999 * m.strain[1], &eps_p, &kappa);
    assert_true(eps_p == 0 && kappa == 0);
    assert_close(s, 0.999 * m.stress[1], 0, 1e-15);
}

/* Loads a pair from rest to eps_end in 100 equal increments. */
static double load_to(const material *m, double eps_end, double *eps_p, double *kappa)
{
    double s = 0;
    for (int k = 1; k <= 100; k++)
        s = qf_mca_pair_response(&m->curve, m->E, k == 100 ? eps_end : eps_end * k / 100, eps_p,
                                 kappa);
    return s;
}

static void test_unloading_from_b_has_slope_e(void **state)
{
    (void)state;
    material m = default_material();
    double eps_p = 0, kappa = 0, eps_b = m.strain[2];
    double at_b = load_to(&m, eps_b, &eps_p, &kappa);
    assert_close(at_b, m.stress[2], 0, 1e-12);
    double eps_p_b = eps_p, kappa_b = kappa;
    /* Unloading by 0.2 %, then reloading to B: elastic, slope E, no plastic strain. */
    for (int k = 1; k <= 20; k++) {
        double eps = eps_b - 1e-4 * k;
        double s = qf_mca_pair_response(&m.curve, m.E, eps, &eps_p, &kappa);
        assert_close((s - at_b) / (eps - eps_b), m.E, 0, 1e-10);
        assert_true(eps_p == eps_p_b && kappa == kappa_b);
    }
    double s = qf_mca_pair_response(&m.curve, m.E, eps_b, &eps_p, &kappa);
    assert_close(s, at_b, 0, 1e-12);
    assert_true(eps_p == eps_p_b && kappa == kappa_b);
    /* Beyond B the pair is back on the curve. */
    for (int k = 1; k <= 10; k++) {
        double eps = eps_b + 1e-3 * k;
        s = qf_mca_pair_response(&m.curve, m.E, eps, &eps_p, &kappa);
        assert_close(s, curve_at(&m, eps), 0, 1e-12);
    }
    print_message("# at B: s = %.9g Pa, eps_p = %.6f; unloading slope E = %g Pa\n", at_b,
                  eps_p_b, m.E);
}

static void test_compression_is_the_mirror_image(void **state)
{
    (void)state;
    material m = default_material();
    /* The same path in compression: the same values with the opposite sign, bit for bit. */
    double ep_t = 0, k_t = 0, ep_c = 0, k_c = 0;
    for (int k = 1; k <= 300; k++) {
        double eps = 1.5e-4 * k;
        double st = qf_mca_pair_response(&m.curve, m.E, eps, &ep_t, &k_t);
        double sc = qf_mca_pair_response(&m.curve, m.E, -eps, &ep_c, &k_c);
        assert_true(sc == -st && ep_c == -ep_t && k_c == k_t);
    }
    /* Loaded to B, then compressed: elastic until -sigma_Y(kappa_B) = -sigma_y2, not the
     * elastic limit (the hardening is isotropic on the accumulated plastic strain); then
     * the pair hardens further along the same curve. */
    double eps_p = 0, kappa = 0;
    load_to(&m, m.strain[2], &eps_p, &kappa);
    double eps_p_b = eps_p, kappa_b = kappa;
    double reverse = eps_p_b - m.stress[2] / m.E; /* where s reaches -sigma_y2 */
    double s = qf_mca_pair_response(&m.curve, m.E, reverse + 1e-9, &eps_p, &kappa);
    assert_true(eps_p == eps_p_b && kappa == kappa_b);
    assert_close(s, -m.stress[2], 0, 1e-6);
    for (int k = 1; k <= 20; k++) {
        s = qf_mca_pair_response(&m.curve, m.E, reverse - 5e-4 * k, &eps_p, &kappa);
        assert_true(s < -m.stress[2]);
        assert_close(kappa - kappa_b, eps_p_b - eps_p, 1e-15, 0);
        /* |s| is the tensile curve at the accumulated plastic strain. */
        assert_close(-s, curve_at(&m, kappa - s / m.E), 0, 1e-12);
    }
    print_message("# loaded to B, compressed by 1 %% beyond the reverse yield: s = %.6g Pa, "
                  "kappa = %.6f, eps_p = %.6f\n",
                  s, kappa, eps_p);
}

static double uniform(gsl_rng *rng, double lo, double hi)
{
    return lo + (hi - lo) * gsl_rng_uniform(rng);
}

/* Random states of one pair (strain, offset, accumulated plastic strain): the update never
 * leaves |s| above sigma_Y(kappa), ends on it when it yields, dissipates (the plastic work is
 * >= 0), and the pair's own stored energy S r0 G (eps - eps_p)^2 (the term of the domain's
 * energy that the offset enters, mca_law.h) drops by exactly the plastic work, the work of the
 * pair term 2G (eps - eps_p) on the offset's increment. NaN in gives NaN out. */
static void test_plastic_work_is_the_energy_drop(void **state)
{
    (void)state;
    material m = default_material();
    double d = 2.5e-9, area = d * d / sqrt(3.0);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 11);
    int yielded = 0;
    for (int trial = 0; trial < 20000; trial++) {
        double eps_p = uniform(rng, -0.02, 0.02);
        double kappa = fabs(eps_p) + uniform(rng, 0, 0.03);
        double eps = uniform(rng, -0.06, 0.06);
        double before_p = eps_p, before_k = kappa, e_trial = eps - eps_p;
        double s = qf_mca_pair_response(&m.curve, m.E, eps, &eps_p, &kappa);
        double yield = qf_mca_hardening_stress(&m.curve, kappa);
        assert_true(fabs(s) <= yield * (1 + 1e-12));
        double de = eps_p - before_p, e_after = eps - eps_p;
        if (kappa == before_k) {
            assert_true(de == 0);
            continue;
        }
        yielded++;
        assert_close(fabs(s), yield, 0, 1e-12);
        assert_close(fabs(de), kappa - before_k, 1e-17, 0);
        double work = area * d * de * m.G * (e_trial + e_after); /* trapezoid: exact, linear */
        double drop = area * d * m.G * (e_trial * e_trial - e_after * e_after);
        assert_true(work >= 0);
        assert_close(drop, work, 0, 1e-12);
        assert_close(qf_mca_pair_plastic_work(m.G, area, d, 2 * m.G * e_trial, 0, de, 0), work, 0,
                     1e-12);
    }
    gsl_rng_free(rng);
    print_message("# %d of 20000 random states yielded\n", yielded);
    assert_true(yielded > 5000);
    double eps_p = 0, kappa = 0;
    double s = qf_mca_pair_response(&m.curve, m.E, NAN, &eps_p, &kappa);
    assert_true(isnan(s) && isnan(eps_p) && isnan(kappa));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tension_through_a_b_c),
        cmocka_unit_test(test_unloading_from_b_has_slope_e),
        cmocka_unit_test(test_compression_is_the_mirror_image),
        cmocka_unit_test(test_plastic_work_is_the_energy_drop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
