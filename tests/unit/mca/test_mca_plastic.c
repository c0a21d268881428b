/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Plasticity of the automata at the material point (lib/mca/mca_hardening.h, mca_return.h;
 * docs/mca-plasticity.md):
 * - the hardening curve of the 480 MPa grade (points A, B, C and the tangent moduli) and its
 *   refusal of curves that do not harden, naming the parameters;
 * - the plastic increment across the segments of the curve (the exact root, not the
 *   first-order formula);
 * - the radial return of one automaton: pressure kept and deviator scaled by M at full
 *   coordination; at a free surface (fewer pairs) what happens with the cell's volume and
 *   with the volume the pairs enclose; the end a pair takes its correction from;
 * - the pair offsets reproduce the corrected stresses through the total law, and the stored
 *   elastic energy drops by exactly the plastic work, in the perfect cell and in a block whose
 *   automata differ;
 * - M6: a perfect periodic hexagonal cell loaded in uniaxial in-plane stress (sigma_yy = 0
 *   solved at every increment) follows A -> B -> C in von Mises stress against eps_p;
 * - M7: unloading from B has the plane-strain uniaxial modulus E/(1 - nu^2), eps_p at B is
 *   0.01267, and the residual axial strain is the plastic one eps_p,xx + nu eps_p,zz.
 */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_rng.h>

#include "mca/mca_hardening.h"
#include "mca/mca_return.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

/* The 480 MPa grade of Table 1 (the defaults) as docs/mca-plasticity.md tabulates it. */
#define SPEC_ELASTIC_LIMIT 306e6
#define SPEC_YIELD_STRESS 480e6
#define SPEC_ULTIMATE 552e6
#define SPEC_EPS_P_B 0.012670
#define SPEC_EPS_P_C 0.037320
#define SPEC_UNIAXIAL_MODULUS 226.37e9 /* E/(1 - nu^2), plane strain */

typedef struct material {
    double E, nu, G, lambda;
    mca_hardening curve;
} material;

static material default_material(void)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    material m;
    m.E = c.youngs_modulus;
    m.nu = c.poisson_ratio;
    m.G = m.E / (2 * (1 + m.nu));
    m.lambda = m.E * m.nu / ((1 + m.nu) * (1 - 2 * m.nu));
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_hardening_from_config(&m.curve, &c, msg, sizeof msg), QF_OK, msg);
    return m;
}

/* ----------------------------------------------------------------------------------------- */
/* The hardening curve                                                                        */

static void test_curve_points_and_moduli(void **state)
{
    (void)state;
    material m = default_material();
    const mca_hardening *h = &m.curve;
    double E = m.E;
    /* Points from their definition (uniaxial curve minus sigma/E) and as tabulated (five
     * significant digits). */
    assert_close(h->plastic_strain[0], 0, 0, 0);
    assert_close(h->plastic_strain[1], 0.015 - 480e6 / E, 0, 1e-15);
    assert_close(h->plastic_strain[2], 0.04 - 552e6 / E, 0, 1e-15);
    assert_close(h->plastic_strain[1], SPEC_EPS_P_B, 0, 1e-4);
    assert_close(h->plastic_strain[2], SPEC_EPS_P_C, 0, 1e-4);
    assert_close(h->yield_stress[0], SPEC_ELASTIC_LIMIT, 0, 1e-15);
    assert_close(h->yield_stress[1], SPEC_YIELD_STRESS, 0, 1e-15);
    assert_close(h->yield_stress[2], SPEC_ULTIMATE, 0, 1e-15);
    /* H: 13.7 GPa on A-B and 2.9 GPa on B-C for this grade. */
    print_message("# H on A-B %.6g Pa, on B-C %.6g Pa\n", h->modulus[0], h->modulus[1]);
    assert_close(h->modulus[0], 13.7e9, 0, 0.005);
    assert_close(h->modulus[1], 2.9e9, 0, 0.01);
    assert_close(h->modulus[0], (480e6 - 306e6) / h->plastic_strain[1], 0, 1e-14);
    assert_close(h->modulus[1], (552e6 - 480e6) / (h->plastic_strain[2] - h->plastic_strain[1]),
                 0, 1e-14);
    /* The curve through the points, linear between them, flat and flagged beyond C. */
    double mid_ab = 0.5 * h->plastic_strain[1], mid_bc = 0.5 * (h->plastic_strain[1] +
                                                               h->plastic_strain[2]);
    assert_close(qf_mca_hardening_stress(h, 0), 306e6, 0, 1e-15);
    assert_close(qf_mca_hardening_stress(h, mid_ab), 0.5 * (306e6 + 480e6), 0, 1e-14);
    assert_close(qf_mca_hardening_stress(h, h->plastic_strain[1]), 480e6, 0, 1e-14);
    assert_close(qf_mca_hardening_stress(h, mid_bc), 0.5 * (480e6 + 552e6), 0, 1e-14);
    assert_close(qf_mca_hardening_stress(h, h->plastic_strain[2]), 552e6, 0, 1e-14);
    assert_close(qf_mca_hardening_stress(h, 0.1), 552e6, 0, 1e-15);
    assert_int_equal(qf_mca_hardening_segment(h, 0), MCA_HARDENING_AB);
    assert_int_equal(qf_mca_hardening_segment(h, mid_ab), MCA_HARDENING_AB);
    assert_int_equal(qf_mca_hardening_segment(h, mid_bc), MCA_HARDENING_BC);
    assert_int_equal(qf_mca_hardening_segment(h, nextafter(h->plastic_strain[2], 0)),
                     MCA_HARDENING_BC);
    assert_int_equal(qf_mca_hardening_segment(h, h->plastic_strain[2]), MCA_HARDENING_BEYOND_C);
    assert_true(isnan(qf_mca_hardening_stress(h, NAN)));

    /* Other grades keep the table's ratios: the 80 MPa grade. */
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_int_equal(qf_mca_config_set_strength_grade(&c, 80e6), QF_OK);
    mca_hardening low;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_hardening_from_config(&low, &c, msg, sizeof msg), QF_OK, msg);
    assert_close(low.plastic_strain[1], 0.015 - 80e6 / E, 0, 1e-15);
    assert_close(low.modulus[0], (80e6 - 51e6) / (0.015 - 80e6 / E), 0, 1e-14);
}

/* One refused curve: the status, the names and values in the message, the curve untouched. */
static void refused(double E, double s1, double s2, double e2, double s0, double ec,
                    const char *name, const char *value, const char *bound)
{
    mca_hardening h, before;
    memset(&h, 0x5a, sizeof h);
    before = h;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_status s = qf_mca_hardening_init(&h, E, s1, s2, e2, s0, ec, msg, sizeof msg);
    print_message("# refused: %s\n", msg);
    assert_int_equal(s, QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(msg, name));
    assert_non_null(strstr(msg, value));
    if (bound != NULL)
        assert_non_null(strstr(msg, bound));
    assert_memory_equal(&h, &before, sizeof h);
}

static void test_curve_refuses_what_does_not_harden(void **state)
{
    (void)state;
    const double E = 206e9, s1 = 306e6, s2 = 480e6, e2 = 0.015, s0 = 552e6, ec = 0.04;
    /* Non-finite or non-positive inputs, each named. */
    refused(NAN, s1, s2, e2, s0, ec, "'youngs_modulus'", "nan", NULL);
    refused(E, -1, s2, e2, s0, ec, "'elastic_limit'", "-1", NULL);
    refused(E, s1, INFINITY, e2, s0, ec, "'yield_stress'", "inf", NULL);
    refused(E, s1, s2, 0, s0, ec, "'yield_strain'", "= 0", NULL);
    refused(E, s1, s2, e2, -INFINITY, ec, "'ultimate_strength'", "-inf", NULL);
    refused(E, s1, s2, e2, s0, NAN, "'breaking_strain'", "nan", NULL);
    /* Stresses that do not rise (H <= 0). */
    refused(E, 480e6, s2, e2, s0, ec, "'yield_stress' = 4.8e+08", "'elastic_limit' = 4.8e+08",
            NULL);
    refused(E, s1, s2, e2, 400e6, ec, "'ultimate_strength' = 4e+08", "'yield_stress' = 4.8e+08",
            NULL);
    /* The yield point on or inside the elastic line: eps_p(B) <= 0 (bound 480e6/206e9). */
    refused(E, s1, s2, 0.002, s0, ec, "'yield_strain' = 0.002", "0.00233", NULL);
    refused(E, s1, s2, 480e6 / E, s0, ec, "'yield_strain'", "0.00233", NULL);
    /* B-C steeper than E: eps_p(C) <= eps_p(B) (bound 0.015 + 72e6/206e9 = 0.0153495). */
    refused(E, s1, s2, e2, s0, 0.0153, "'breaking_strain' = 0.0153", "0.0153495", NULL);
    /* Just inside every bound is accepted. */
    mca_hardening h;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_hardening_init(&h, E, s1, s2, 480e6 / E * (1 + 1e-9), s0,
                                         0.015 + 72e6 / E + 1e-9, msg, sizeof msg),
                  QF_OK, msg);
    assert_true(h.modulus[0] > 0 && h.modulus[1] > 0);
}

static void test_increment_across_segments(void **state)
{
    (void)state;
    material m = default_material();
    const mca_hardening *h = &m.curve;
    double G3 = 3 * m.G;
    /* Not above the yield stress: nothing. */
    assert_true(qf_mca_hardening_increment(h, 0, 300e6, G3) == 0);
    assert_true(qf_mca_hardening_increment(h, 0.005, qf_mca_hardening_stress(h, 0.005), G3) == 0);
    /* Within A-B: the first-order formula is the root. */
    double trial = 400e6, d = qf_mca_hardening_increment(h, 0.001, trial, G3);
    assert_close(d, (trial - qf_mca_hardening_stress(h, 0.001)) / (G3 + h->modulus[0]), 0,
                 1e-14);
    /* Roots placed on B-C and beyond C, reached from A: the trial stress that has them. */
    const double targets[] = {0.02, h->plastic_strain[1] + 1e-7, 0.05, h->plastic_strain[2]};
    for (size_t k = 0; k < sizeof targets / sizeof targets[0]; k++) {
        double root = targets[k];
        trial = qf_mca_hardening_stress(h, root) + G3 * root;
        d = qf_mca_hardening_increment(h, 0, trial, G3);
        double first_order = (trial - 306e6) / (G3 + h->modulus[0]);
        print_message("# root %.9g: increment %.17g, first-order %.9g (%.3g off)\n", root, d,
                      first_order, first_order / root - 1);
        assert_close(d, root, 0, 1e-13);
        assert_close(trial - G3 * d, qf_mca_hardening_stress(h, d), 0, 1e-13);
        /* Well past B the first-order formula is off by more than a percent. */
        if (root > 1.5 * h->plastic_strain[1])
            assert_true(fabs(first_order / root - 1) > 0.01);
    }
    /* From B-C into beyond C. */
    trial = 552e6 + G3 * (0.06 - 0.03);
    assert_close(qf_mca_hardening_increment(h, 0.03, trial, G3), 0.03, 0, 1e-13);
    assert_true(isnan(qf_mca_hardening_increment(h, 0, NAN, G3)));
    assert_true(isnan(qf_mca_hardening_increment(h, NAN, 1e9, G3)));
}

/* ----------------------------------------------------------------------------------------- */
/* One automaton                                                                              */

/* The perfect cell: d, t_z = d, r0 = d, lever d/2, face S = t_z d/sqrt(3), volume
 * (sqrt(3)/2) d^2 t_z: the Love-Weber weight of every pair is q S/V = 1/3. */
#define PI 3.14159265358979323846 /* M_PI is not ISO C */
#define DIAMETER 2.5e-9
static const double R0 = DIAMETER;
static double face_area(void) { return DIAMETER * DIAMETER / sqrt(3.0); }
static double cell_volume(void) { return 0.5 * sqrt(3.0) * DIAMETER * DIAMETER * DIAMETER; }
static double cell_weight(void) { return 0.5 * DIAMETER * face_area() / cell_volume(); }

/* An end along angle k * 60 degrees with weight w. */
static mca_pair_end end_at(int k, double w, double sn, double tau)
{
    double a = PI / 3 * k;
    mca_pair_end e = {cos(a), sin(a), w, w, sn, tau};
    return e;
}

/* The homogenised stress (sxx, syy, sxy, szz) of corrected ends. */
static void stress_of(size_t count, const mca_pair_end *ends, double szz, double s[4])
{
    qf_mca_homogenised_stress(count, ends, s);
    s[3] = szz;
}

/* Applies the automaton's own correction to every end (as if its neighbours were elastic)
 * through the offsets and the total law: sn - 2G d_eps_p, tau - 2G d_u_p/r0. */
static double correct_from(const material *m, const mca_return *r, size_t count,
                           mca_pair_end *ends, double szz)
{
    mca_return elastic = *r;
    elastic.scale = 1.0;
    for (size_t k = 0; k < count; k++) {
        const mca_return *end = qf_mca_pair_yielding_end(&elastic, r);
        assert_ptr_equal(end, r);
        double de, du;
        qf_mca_pair_plastic_offsets(end, m->G, R0, ends[k].sn, ends[k].tau, &de, &du);
        ends[k].sn -= 2 * m->G * de;
        ends[k].tau -= 2 * m->G * du / R0;
    }
    return szz - 2 * m->G * r->zz_plastic_increment;
}

static double uniform(gsl_rng *rng, double lo, double hi)
{
    return lo + (hi - lo) * gsl_rng_uniform(rng);
}

static void test_return_full_coordination(void **state)
{
    (void)state;
    material m = default_material();
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 11);
    double worst_p = 0, worst_dev = 0, worst_yield = 0;
    int plastic = 0;
    for (int trial = 0; trial < 2000; trial++) {
        /* Six ends with unrelated stresses (not a homogeneous state), a pressure offset of
         * either sign and a plastic history. */
        double offset = uniform(rng, -800e6, 800e6), eps_p = uniform(rng, 0, 0.05);
        mca_pair_end ends[6];
        for (int k = 0; k < 6; k++)
            ends[k] = end_at(k, cell_weight(), offset + uniform(rng, -900e6, 900e6),
                             uniform(rng, -600e6, 600e6));
        double szz = offset + uniform(rng, -900e6, 900e6);
        mca_return r;
        qf_mca_radial_return(&m.curve, m.G, eps_p, szz, 6, ends, &r);
        if (r.scale == 1.0)
            continue;
        plastic++;
        double szz_new = correct_from(&m, &r, 6, ends, szz), s[4];
        stress_of(6, ends, szz_new, s);
        double p = (s[0] + s[1] + s[3]) / 3;
        worst_p = fmax(worst_p, fabs(p - r.mean) / fabs(r.mean));
        /* Deviator scaled by M component by component; von Mises at sigma_Y. */
        const double tr[4] = {r.stress[0] - r.mean, r.stress[1] - r.mean, r.stress[2],
                              r.stress[3] - r.mean};
        const double now[4] = {s[0] - p, s[1] - p, s[2], s[3] - p};
        for (int c = 0; c < 4; c++)
            worst_dev = fmax(worst_dev, fabs(now[c] - r.scale * tr[c]) / r.von_mises);
        worst_yield = fmax(worst_yield, fabs(qf_mca_von_mises(s) / r.yield - 1));
        assert_close(r.yield, qf_mca_hardening_stress(&m.curve, eps_p + r.plastic_increment), 0,
                     1e-15);
    }
    gsl_rng_free(rng);
    print_message("# full coordination, %d plastic returns: pressure %.3g, deviator %.3g, von "
                  "Mises/yield %.3g (max relative errors)\n",
                  plastic, worst_p, worst_dev, worst_yield);
    assert_true(plastic > 1000);
    assert_true(worst_p < 1e-12);
    assert_true(worst_dev < 1e-12);
    assert_true(worst_yield < 1e-12);
}

/* A surface automaton: the ends present of the six (k = angle / 60 degrees). */
static void surface_case(const material *m, const int *present, size_t count)
{
    double S = face_area(), lever[6], area[6];
    for (size_t k = 0; k < count; k++) {
        lever[k] = 0.5 * DIAMETER;
        area[k] = S;
    }
    double v_contact = qf_mca_contact_volume(count, lever, area);
    /* Stresses of a homogeneous state in compression with shear: the pairs as in the bulk. */
    const double sn[6] = {-700e6, -100e6, -450e6, -700e6, -100e6, -450e6};
    const double tau[6] = {150e6, -80e6, 30e6, 150e6, -80e6, 30e6};
    double szz = -500e6;
    for (int pass = 0; pass < 2; pass++) {
        /* Pass 0: weights with the cell's volume; pass 1: with the volume the pairs enclose. */
        double w = pass == 0 ? cell_weight() : 0.5 * DIAMETER * S / v_contact, sum_w = 0;
        mca_pair_end ends[6];
        for (size_t k = 0; k < count; k++) {
            ends[k] = end_at(present[k], w, sn[present[k]], tau[present[k]]);
            sum_w += w;
        }
        mca_return r;
        qf_mca_radial_return(&m->curve, m->G, 0.0, szz, count, ends, &r);
        assert_true(r.scale < 1.0);
        double szz_new = correct_from(m, &r, count, ends, szz), s[4];
        stress_of(count, ends, szz_new, s);
        double p = (s[0] + s[1] + s[3]) / 3;
        /* Exactly: in-plane trace (1 - M) mean sum_w + M trace, szz returned radially. */
        double predicted = r.mean * ((1 - r.scale) * (sum_w + 1) / 3 + r.scale);
        print_message("# surface, %zu pairs, %s volume: weights sum %.4g, pressure %.6g -> "
                      "%.6g Pa (%.3g relative), von Mises after %.4g x sigma_Y\n",
                      count, pass == 0 ? "cell" : "contact", sum_w, r.mean, p,
                      p / r.mean - 1, qf_mca_von_mises(s) / r.yield);
        assert_close(p, predicted, 0, 1e-12);
        if (pass == 0)
            assert_true(fabs(p / r.mean - 1) > 1e-3); /* the pressure is not kept */
        else
            assert_close(p, r.mean, 0, 1e-12); /* it is, with the enclosed volume */
    }
}

static void test_return_free_surface(void **state)
{
    (void)state;
    material m = default_material();
    /* The contact volume at full coordination is the cell's. */
    double lever[6], area[6];
    for (int k = 0; k < 6; k++) {
        lever[k] = 0.5 * DIAMETER;
        area[k] = face_area();
    }
    assert_close(qf_mca_contact_volume(6, lever, area), cell_volume(), 0, 1e-15);
    const int flat[] = {0, 2, 3, 4, 5};     /* one neighbour missing (a vacancy) */
    const int surface[] = {0, 3, 4, 5};     /* a flat free surface, normal +y */
    const int corner[] = {3, 4, 5};         /* a corner */
    surface_case(&m, flat, 5);
    surface_case(&m, surface, 4);
    surface_case(&m, corner, 3);

    /* What the Love-Weber estimate does at a surface: pairs under a pure pressure P (the
     * bulk would show no von Mises stress at all) give the four-pair surface automaton the
     * stress -P diag(5/4, 3/4) in plane (weights 1/2 with the enclosed volume) and
     * szz = -P, a von Mises stress of (sqrt(3)/4) P, which yields beyond P = 4 sigma_y1 /
     * sqrt(3) = 707 MPa for this grade. */
    double P = 1e9, S = face_area(), v = 0;
    mca_pair_end ends[4];
    for (int k = 0; k < 4; k++)
        v += 0.25 * DIAMETER * S;
    for (int k = 0; k < 4; k++)
        ends[k] = end_at(surface[k], 0.5 * DIAMETER * S / v, -P, 0);
    mca_return r;
    qf_mca_radial_return(&m.curve, m.G, 0.0, -P, 4, ends, &r);
    assert_close(r.stress[0], -1.25 * P, 0, 1e-15);
    assert_close(r.stress[1], -0.75 * P, 0, 1e-15);
    assert_close(r.von_mises, sqrt(3.0) / 4 * P, 0, 1e-15);
    assert_true(r.scale < 1);
}

static void test_pair_takes_the_more_yielded_end(void **state)
{
    (void)state;
    material m = default_material();
    mca_return a, b;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    a.scale = 0.9;
    b.scale = 0.8;
    assert_ptr_equal(qf_mca_pair_yielding_end(&a, &b), &b);
    assert_ptr_equal(qf_mca_pair_yielding_end(&b, &a), &b);
    b.scale = 0.9;
    assert_ptr_equal(qf_mca_pair_yielding_end(&a, &b), &a);
    assert_ptr_equal(qf_mca_pair_yielding_end(&b, &a), &b);

    /* An automaton that yields among elastic neighbours ends on its yield surface: every
     * pair takes its correction (the mean of the two ends would leave it at half). */
    mca_pair_end ends[6];
    for (int k = 0; k < 6; k++)
        ends[k] = end_at(k, cell_weight(), k % 3 == 0 ? 700e6 : -50e6, k % 3 == 1 ? 90e6 : 0);
    mca_return r;
    qf_mca_radial_return(&m.curve, m.G, 0.004, 0.0, 6, ends, &r);
    assert_true(r.scale < 0.95);
    double szz = correct_from(&m, &r, 6, ends, 0.0), s[4];
    stress_of(6, ends, szz, s);
    assert_close(qf_mca_von_mises(s), r.yield, 0, 1e-12);
}

static void test_offsets_reproduce_the_corrected_stresses(void **state)
{
    (void)state;
    material m = default_material();
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    double worst = 0;
    for (int trial = 0; trial < 1000; trial++) {
        /* A pair with strain eps, offsets, neighbours' theta: its total-law stresses. */
        double eps = uniform(rng, -0.03, 0.03), eps_p = uniform(rng, -0.02, 0.02);
        double ut = uniform(rng, -0.03, 0.03) * R0, up = uniform(rng, -0.02, 0.02) * R0;
        double theta = uniform(rng, -0.02, 0.02);
        double sn = 2 * m.G * (eps - eps_p) + m.lambda * theta, tau = 2 * m.G * (ut - up) / R0;
        mca_return end;
        memset(&end, 0, sizeof end);
        end.scale = uniform(rng, 0.2, 1.0);
        end.mean = uniform(rng, -1e9, 1e9);
        double de, du;
        qf_mca_pair_plastic_offsets(&end, m.G, R0, sn, tau, &de, &du);
        double sn_law = 2 * m.G * (eps - (eps_p + de)) + m.lambda * theta;
        double tau_law = 2 * m.G * (ut - (up + du)) / R0;
        double scale = fabs(sn) + fabs(tau) + fabs(end.mean);
        worst = fmax(worst, fabs(sn_law - (end.mean + (sn - end.mean) * end.scale)) / scale);
        worst = fmax(worst, fabs(tau_law - tau * end.scale) / scale);
    }
    gsl_rng_free(rng);
    print_message("# total law with the offsets against the corrected stresses: %.3g\n", worst);
    assert_true(worst < 1e-13);
}

/* ----------------------------------------------------------------------------------------- */
/* The perfect periodic cell under a homogeneous strain                                       */

/* The state of the cell: its three pairs (along 0, 60 and 120 degrees; each seen from both
 * ends, both the one automaton) and the automaton. */
typedef struct cell {
    double pair_eps_p[3], pair_u_p[3]; /* plastic offsets of the pairs */
    double eps_p, eps_zz;              /* equivalent and out-of-plane plastic strain */
} cell;

typedef struct strain {
    double xx, yy, xy;
} strain;

/* The pair strain n.eps.n and the shear strain t.eps.n (linearised kinematics). */
static void pair_strains(strain e, int k, double *normal, double *shear)
{
    double a = PI / 3 * k, nx = cos(a), ny = sin(a);
    double ex = e.xx * nx + e.xy * ny, ey = e.xy * nx + e.yy * ny;
    *normal = nx * ex + ny * ey;
    *shear = -ny * ex + nx * ey;
}

/* The six ends of the cell under the strain, with the stresses of the total law; returns
 * sigma_zz. elastic[p] = (eps - eps_p, (u_t - u_p)/r0) of pair p when not NULL. */
static double cell_ends(const material *m, const cell *c, strain e, mca_pair_end ends[6],
                        double elastic[3][2])
{
    double normal[3], shear[3], theta = 0;
    for (int p = 0; p < 3; p++) {
        pair_strains(e, p, &normal[p], &shear[p]);
        theta += 2 * normal[p]; /* both ends of each pair */
    }
    theta *= 2.0 / 6.0; /* (2/N) sum over the six pairs of the automaton */
    for (int k = 0; k < 6; k++) {
        int p = k % 3;
        double en = normal[p] - c->pair_eps_p[p], g = shear[p] - c->pair_u_p[p] / R0;
        ends[k] = end_at(k, cell_weight(), 2 * m->G * en + m->lambda * theta, 2 * m->G * g);
        if (elastic != NULL && k < 3) {
            elastic[p][0] = en;
            elastic[p][1] = g;
        }
    }
    return m->lambda * theta - 2 * m->G * c->eps_zz;
}

/* The cell's plastic strain tensor (xx, yy, xy, zz): in plane the Love-Weber sum of the
 * offsets eps_p,ij and u_p,ij/r0 in place of the pair stresses (exact at full coordination),
 * out of plane eps_p,zz. */
static void cell_plastic_strain(const cell *c, double ep[4])
{
    mca_pair_end ends[6];
    for (int k = 0; k < 6; k++)
        ends[k] = end_at(k, cell_weight(), c->pair_eps_p[k % 3], c->pair_u_p[k % 3] / R0);
    qf_mca_homogenised_stress(6, ends, ep);
    ep[3] = c->eps_zz;
}

/* Equivalent (von Mises) strain of the plastic strain increment between two states. */
static double equivalent_increment(const cell *before, const cell *after)
{
    double a[4], b[4];
    cell_plastic_strain(before, a);
    cell_plastic_strain(after, b);
    double dxx = b[0] - a[0], dyy = b[1] - a[1], dxy = b[2] - a[2], dzz = b[3] - a[3];
    return sqrt(2.0 / 3.0 * (dxx * dxx + dyy * dyy + 2 * dxy * dxy + dzz * dzz));
}

static void cell_stress(const material *m, const cell *c, strain e, double s[4])
{
    mca_pair_end ends[6];
    double szz = cell_ends(m, c, e, ends, NULL);
    stress_of(6, ends, szz, s);
}

/* Stored elastic energy of the cell's automaton, J: its three pairs, the many-body term and
 * the out-of-plane part. */
static double cell_energy(const material *m, const cell *c, strain e)
{
    mca_pair_end ends[6];
    double elastic[3][2];
    cell_ends(m, c, e, ends, elastic);
    double S = face_area(), w = 0, theta = e.xx + e.yy;
    for (int p = 0; p < 3; p++)
        w += S * R0 * m->G * (elastic[p][0] * elastic[p][0] + elastic[p][1] * elastic[p][1]);
    return w + cell_volume() * (0.5 * m->lambda * theta * theta + m->G * c->eps_zz * c->eps_zz);
}

/* One return of the cell at the strain; the plastic work of its pairs and out-of-plane part
 * into *work when not NULL. */
static void cell_return(const material *m, cell *c, strain e, mca_return *r, double *work)
{
    mca_pair_end ends[6];
    double elastic[3][2];
    double szz = cell_ends(m, c, e, ends, elastic);
    qf_mca_radial_return(&m->curve, m->G, c->eps_p, szz, 6, ends, r);
    double w = 0;
    for (int p = 0; p < 3; p++) {
        double de, du;
        qf_mca_pair_plastic_offsets(qf_mca_pair_yielding_end(r, r), m->G, R0, ends[p].sn,
                                    ends[p].tau, &de, &du);
        w += qf_mca_pair_plastic_work(m->G, face_area(), R0, 2 * m->G * elastic[p][0],
                                      ends[p].tau, de, du);
        c->pair_eps_p[p] += de;
        c->pair_u_p[p] += du;
    }
    w += qf_mca_zz_plastic_work(m->G, cell_volume(), -2 * m->G * c->eps_zz,
                                r->zz_plastic_increment);
    c->eps_p += r->plastic_increment;
    c->eps_zz += r->zz_plastic_increment;
    if (work != NULL)
        *work = w;
}

static void test_plastic_work_is_the_energy_drop(void **state)
{
    (void)state;
    material m = default_material();
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 5);
    double worst_ledger = 0, worst_tensor = 0;
    int plastic = 0;
    for (int trial = 0; trial < 500; trial++) {
        /* A plastic history made by returns at other strains (offsets of arbitrary values
         * would not be a state the returns can reach), then a strain beyond yield. */
        cell c = {{0}, {0}, 0, 0};
        mca_return r;
        for (int k = 0; k < 3; k++) {
            strain h = {uniform(rng, -0.02, 0.02), uniform(rng, -0.02, 0.02),
                        uniform(rng, -0.02, 0.02)};
            cell_return(&m, &c, h, &r, NULL);
        }
        strain e = {uniform(rng, -0.02, 0.02), uniform(rng, -0.02, 0.02),
                    uniform(rng, -0.02, 0.02)};
        double before = cell_energy(&m, &c, e), work;
        cell_return(&m, &c, e, &r, &work);
        if (r.scale == 1.0)
            continue;
        plastic++;
        double drop = before - cell_energy(&m, &c, e);
        /* The work of the homogenised stress on the equivalent plastic strain: the stress
         * falls linearly from the trial value to sigma_Y along the return. */
        double tensor = cell_volume() * 0.5 * (r.von_mises + r.yield) * r.plastic_increment;
        worst_ledger = fmax(worst_ledger, fabs(work - drop) / drop);
        worst_tensor = fmax(worst_tensor, fabs(tensor - drop) / drop);
    }
    gsl_rng_free(rng);
    print_message("# %d returns: plastic work of the offsets vs energy drop %.3g, "
                  "V mean(sigma_vM) d eps_p vs drop %.3g (max relative)\n",
                  plastic, worst_ledger, worst_tensor);
    assert_true(plastic > 300);
    /* Round-off: the drop is a difference of energies up to ~1e3 times larger than it. */
    assert_true(worst_ledger < 1e-12);
    assert_true(worst_tensor < 1e-12);
}

/* A periodic 4 x 4 block with its own displacement at every automaton, so that neighbours
 * differ in pressure and in M and each pair takes one end's correction: the plastic work of
 * all corrections is the drop of the block's stored energy. Linearised kinematics without
 * rotations: eps_ij = n.(u_j - u_i)/r0, u_t = t.(u_j - u_i). */
#define BLOCK 4
#define BLOCK_N (BLOCK * BLOCK)
#define BLOCK_PAIRS (3 * BLOCK_N)

typedef struct block {
    int i[BLOCK_PAIRS], j[BLOCK_PAIRS];
    double nx[BLOCK_PAIRS], ny[BLOCK_PAIRS];
    double eps_p[BLOCK_PAIRS], u_p[BLOCK_PAIRS]; /* offsets */
    double eq[BLOCK_N], zz[BLOCK_N];             /* eps_p and eps_p,zz of the automata */
} block;

static void block_build(block *b)
{
    memset(b, 0, sizeof *b);
    int n = 0;
    for (int r = 0; r < BLOCK; r++)
        for (int c = 0; c < BLOCK; c++) {
            /* Three of the six neighbours (the others own the pair): +x, and the two above. */
            int up_left = r % 2 == 0 ? c - 1 : c, up_right = up_left + 1;
            const int to[3][2] = {{r, c + 1}, {r + 1, up_right}, {r + 1, up_left}};
            const int angle[3] = {0, 1, 2};
            for (int k = 0; k < 3; k++) {
                int rr = (to[k][0] + BLOCK) % BLOCK, cc = (to[k][1] + BLOCK) % BLOCK;
                b->i[n] = r * BLOCK + c;
                b->j[n] = rr * BLOCK + cc;
                b->nx[n] = cos(PI / 3 * angle[k]);
                b->ny[n] = sin(PI / 3 * angle[k]);
                n++;
            }
        }
}

/* Pair strains and theta of the displacements u (x, y per automaton). */
static void block_strains(const block *b, const double *u, double *eps, double *ut,
                          double *theta)
{
    memset(theta, 0, BLOCK_N * sizeof *theta);
    for (int p = 0; p < BLOCK_PAIRS; p++) {
        double dx = u[2 * b->j[p]] - u[2 * b->i[p]], dy = u[2 * b->j[p] + 1] - u[2 * b->i[p] + 1];
        eps[p] = (b->nx[p] * dx + b->ny[p] * dy) / R0;
        ut[p] = -b->ny[p] * dx + b->nx[p] * dy;
        theta[b->i[p]] += eps[p] / 3; /* (2/N) sum, N = 6 */
        theta[b->j[p]] += eps[p] / 3;
    }
}

static double block_energy(const material *m, const block *b, const double *u)
{
    double eps[BLOCK_PAIRS], ut[BLOCK_PAIRS], theta[BLOCK_N], S = face_area(), w = 0;
    block_strains(b, u, eps, ut, theta);
    for (int p = 0; p < BLOCK_PAIRS; p++) {
        double e = eps[p] - b->eps_p[p], g = (ut[p] - b->u_p[p]) / R0;
        w += S * R0 * m->G * (e * e + g * g);
    }
    for (int i = 0; i < BLOCK_N; i++)
        w += m->lambda * 6 * theta[i] * theta[i] * S * R0 / 8 +
             cell_volume() * m->G * b->zz[i] * b->zz[i];
    return w;
}

/* One return of every automaton and the correction of every pair; the plastic work. */
static double block_return(const material *m, block *b, const double *u, int *plastic)
{
    double eps[BLOCK_PAIRS], ut[BLOCK_PAIRS], theta[BLOCK_N], sn[BLOCK_PAIRS], tau[BLOCK_PAIRS];
    block_strains(b, u, eps, ut, theta);
    mca_pair_end ends[BLOCK_N][6];
    size_t count[BLOCK_N] = {0};
    for (int p = 0; p < BLOCK_PAIRS; p++) {
        int i = b->i[p], j = b->j[p];
        sn[p] = 2 * m->G * (eps[p] - b->eps_p[p]) + m->lambda * 0.5 * (theta[i] + theta[j]);
        tau[p] = 2 * m->G * (ut[p] - b->u_p[p]) / R0;
        double w = cell_weight();
        ends[i][count[i]++] = (mca_pair_end){b->nx[p], b->ny[p], w, w, sn[p], tau[p]};
        ends[j][count[j]++] = (mca_pair_end){-b->nx[p], -b->ny[p], w, w, sn[p], tau[p]};
    }
    mca_return r[BLOCK_N];
    double work = 0;
    *plastic = 0;
    for (int i = 0; i < BLOCK_N; i++) {
        assert_int_equal(count[i], 6);
        double szz = m->lambda * theta[i] - 2 * m->G * b->zz[i];
        qf_mca_radial_return(&m->curve, m->G, b->eq[i], szz, 6, ends[i], &r[i]);
        *plastic += r[i].scale < 1;
        work += qf_mca_zz_plastic_work(m->G, cell_volume(), -2 * m->G * b->zz[i],
                                       r[i].zz_plastic_increment);
    }
    for (int p = 0; p < BLOCK_PAIRS; p++) {
        int i = b->i[p], j = b->j[p];
        double de, du;
        qf_mca_pair_plastic_offsets(qf_mca_pair_yielding_end(&r[i], &r[j]), m->G, R0, sn[p],
                                    tau[p], &de, &du);
        double sn_elastic = sn[p] - m->lambda * 0.5 * (theta[i] + theta[j]);
        work += qf_mca_pair_plastic_work(m->G, face_area(), R0, sn_elastic, tau[p], de, du);
        b->eps_p[p] += de;
        b->u_p[p] += du;
    }
    for (int i = 0; i < BLOCK_N; i++) {
        b->eq[i] += r[i].plastic_increment;
        b->zz[i] += r[i].zz_plastic_increment;
    }
    return work;
}

static void test_plastic_work_in_a_block(void **state)
{
    (void)state;
    material m = default_material();
    static block b;
    block_build(&b);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 3);
    double u[2 * BLOCK_N], worst = 0, total = 0;
    int returns = 0;
    /* A growing shear plus random displacements (a few 1e-3 of d): a history of returns at
     * states where neighbours differ. */
    for (int step = 1; step <= 40; step++) {
        for (int i = 0; i < BLOCK_N; i++) {
            double y = (i / BLOCK) * R0 * sqrt(3.0) / 2;
            u[2 * i] = 2e-4 * step * y + uniform(rng, -4e-3, 4e-3) * R0;
            u[2 * i + 1] = uniform(rng, -4e-3, 4e-3) * R0;
        }
        double before = block_energy(&m, &b, u);
        int plastic;
        double work = block_return(&m, &b, u, &plastic);
        double drop = before - block_energy(&m, &b, u);
        returns += plastic;
        total += work;
        if (plastic > 0)
            worst = fmax(worst, fabs(work - drop) / drop);
    }
    gsl_rng_free(rng);
    print_message("# block of %d automata, %d returns in 40 steps: plastic work %.4g J, max "
                  "relative difference to the energy drop %.3g\n",
                  BLOCK_N, returns, total, worst);
    assert_true(returns > 100);
    assert_true(worst < 1e-12);
}

/* ----------------------------------------------------------------------------------------- */
/* Uniaxial in-plane stress of the cell: M6 and M7                                            */

typedef struct load_point {
    double exx, eyy;
    double s[4];      /* homogenised stress after the return */
    double von_mises; /* of s */
    double eps_p;
    int segment;
    double mean_trial, mean; /* pressure before and after the return */
    double d_eps_p, d_flow;  /* increment of eps_p, equivalent strain of the plastic flow */
} load_point;

typedef struct uniaxial {
    const material *m;
    const cell *committed;
    double exx;
} uniaxial;

/* sigma_yy after the return from the committed state, at eps_yy. */
static double syy_after(double eyy, void *params)
{
    const uniaxial *u = params;
    cell c = *u->committed;
    mca_return r;
    strain e = {u->exx, eyy, 0};
    cell_return(u->m, &c, e, &r, NULL);
    double s[4];
    cell_stress(u->m, &c, e, s);
    return s[1];
}

/* eps_yy with sigma_yy = 0 after the return, within guess +- width (GSL's Brent solver). */
static double solve_eyy(const material *m, const cell *c, double exx, double guess,
                        double width)
{
    uniaxial u = {m, c, exx};
    gsl_function f = {syy_after, &u};
    double lo = guess - width, hi = guess + width;
    double flo = syy_after(lo, &u), fhi = syy_after(hi, &u);
    assert_true(flo < 0 && fhi > 0);
    gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    assert_non_null(solver);
    gsl_root_fsolver_set(solver, &f, lo, hi);
    int status = GSL_CONTINUE;
    for (int it = 0; it < 200 && status == GSL_CONTINUE; it++) {
        gsl_root_fsolver_iterate(solver);
        status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver),
                                        gsl_root_fsolver_x_upper(solver), 1e-17, 1e-15);
    }
    double root = gsl_root_fsolver_root(solver);
    gsl_root_fsolver_free(solver);
    assert_int_equal(status, GSL_SUCCESS);
    return root;
}

/* One increment to exx: solve eps_yy, commit the return, record. */
static load_point increment(const material *m, cell *c, double exx, double *eyy,
                            double width)
{
    *eyy = solve_eyy(m, c, exx, *eyy, width);
    strain e = {exx, *eyy, 0};
    mca_return r;
    cell before = *c;
    cell_return(m, c, e, &r, NULL);
    load_point pt = {exx, *eyy, {0}, 0, c->eps_p, r.segment, r.mean, 0,
                     r.plastic_increment, equivalent_increment(&before, c)};
    cell_stress(m, c, e, pt.s);
    pt.von_mises = qf_mca_von_mises(pt.s);
    pt.mean = (pt.s[0] + pt.s[1] + pt.s[3]) / 3;
    return pt;
}

/* von Mises stress at eps_p on the recorded path, by linear interpolation between the
 * plastic increments that bracket it. */
static double von_mises_at(const load_point *pts, size_t n, double eps_p)
{
    for (size_t k = 1; k < n; k++)
        if (pts[k - 1].eps_p > 0 && pts[k - 1].eps_p <= eps_p && pts[k].eps_p >= eps_p &&
            pts[k].eps_p > pts[k - 1].eps_p) {
            double f = (eps_p - pts[k - 1].eps_p) / (pts[k].eps_p - pts[k - 1].eps_p);
            return pts[k - 1].von_mises + f * (pts[k].von_mises - pts[k - 1].von_mises);
        }
    fail_msg("eps_p = %g not reached on the path", eps_p);
    return NAN;
}

#define MAX_POINTS 8192

/* Loads the cell in increments of de until eps_p passes C; checks A, B, C. */
static void m6_path(double de, double tol_abc)
{
    material m = default_material();
    static load_point pts[MAX_POINTS];
    cell c = {{0}, {0}, 0, 0};
    double eyy = 0;
    size_t n = 0;
    size_t first_plastic = 0, first_beyond = 0;
    double worst_curve = 0, worst_p = 0, worst_zz = 0, worst_flow = 0;
    while (n < MAX_POINTS) {
        load_point pt = increment(&m, &c, (double)(n + 1) * de, &eyy, 2 * de);
        pts[n] = pt;
        if (pt.eps_p == 0) {
            /* Elastic: sigma_zz = nu (sxx + syy), no shear. */
            worst_zz = fmax(worst_zz, fabs(pt.s[3] - m.nu * (pt.s[0] + pt.s[1])) / pt.s[0]);
        } else {
            if (first_plastic == 0)
                first_plastic = n + 1;
            /* On the curve and at the pressure of the trial, to round-off. */
            worst_curve = fmax(worst_curve, fabs(pt.von_mises /
                                                 qf_mca_hardening_stress(&m.curve, pt.eps_p) - 1));
            worst_p = fmax(worst_p, fabs(pt.mean / pt.mean_trial - 1));
            /* eps_p grows as the plastic flow of the offsets does. */
            worst_flow = fmax(worst_flow, fabs(pt.d_flow / pt.d_eps_p - 1));
        }
        assert_true(fabs(pt.s[2]) < 1e-9 * pt.s[0]);
        n++;
        if (pt.segment == MCA_HARDENING_BEYOND_C) {
            first_beyond = n;
            break;
        }
    }
    assert_true(first_plastic > 0 && first_beyond > 0);
    const load_point *a = &pts[first_plastic - 1], *last = &pts[first_beyond - 1];
    /* A: the von Mises stress extrapolated to eps_p = 0 from the first two plastic
     * increments (both on A-B). At first yield sigma_zz = nu sigma_xx, so there
     * sigma_xx = sigma_y1/sqrt(1 - nu + nu^2). */
    double vm_a = a->von_mises - a->eps_p * (a[1].von_mises - a->von_mises) /
                                     (a[1].eps_p - a->eps_p);
    double sxx_first_yield = SPEC_ELASTIC_LIMIT / sqrt(1 - m.nu + m.nu * m.nu);
    double vm_b = von_mises_at(pts, first_beyond, SPEC_EPS_P_B);
    double vm_c = von_mises_at(pts, first_beyond, SPEC_EPS_P_C);
    print_message("# M6, increments %g, %zu points: A vM %.6g Pa (first plastic increment: "
                  "eps_p %.3g, sxx %.6g, vM/sxx %.4f); B vM %.6g; C vM %.6g; beyond C at "
                  "eps_xx %.5g (eps_p %.6g, vM/sxx %.4f)\n",
                  de, first_beyond, vm_a, a->eps_p, a->s[0], a->von_mises / a->s[0], vm_b, vm_c,
                  last->exx, last->eps_p, last->von_mises / last->s[0]);
    print_message("#    on the curve %.3g, pressure kept %.3g, eps_p increment against the "
                  "flow %.3g, elastic szz = nu(sxx+syy) %.3g (max relative)\n",
                  worst_curve, worst_p, worst_flow, worst_zz);
    assert_true(a[1].eps_p < m.curve.plastic_strain[1]);
    assert_close(vm_a, SPEC_ELASTIC_LIMIT, 0, tol_abc);
    if (a->eps_p < 1e-4) /* an increment close to first yield */
        assert_close(a->s[0], sxx_first_yield, 0, 0.002);
    assert_close(vm_b, SPEC_YIELD_STRESS, 0, tol_abc);
    assert_close(vm_c, SPEC_ULTIMATE, 0, tol_abc);
    /* Beyond C reported at the first increment past it, not before. */
    assert_true(last->eps_p >= SPEC_EPS_P_C * (1 - 1e-4));
    assert_true(pts[first_beyond - 2].eps_p < m.curve.plastic_strain[2]);
    assert_true(worst_curve < 1e-12);
    assert_true(worst_p < 1e-12);
    assert_true(worst_flow < 1e-9); /* a difference of offsets: rounding of eps_p / d eps_p */
    assert_true(worst_zz < 1e-12);
}

static void test_m6_hardening_path(void **state)
{
    (void)state;
    m6_path(1e-5, 0.01);
    /* Coarse increments (40 to C): still on the curve after every return (the increment is
     * the exact root of the return equation); A, B, C within 1 % through the interpolation. */
    m6_path(1e-3, 0.01);
}

static void test_m7_unloading_from_b(void **state)
{
    (void)state;
    material m = default_material();
    const double de = 1e-5;
    cell c = {{0}, {0}, 0, 0};
    double eyy = 0, exx = 0;
    load_point b;
    for (int k = 1;; k++) {
        assert_true(k < MAX_POINTS);
        exx = k * de;
        b = increment(&m, &c, exx, &eyy, 2 * de);
        if (b.von_mises >= SPEC_YIELD_STRESS)
            break;
    }
    /* Unload to sigma_xx = 0 in the same increments: elastic, eps_p unchanged. */
    load_point prev = b, pt = b;
    while (pt.s[0] > 0) {
        prev = pt;
        exx -= de;
        pt = increment(&m, &c, exx, &eyy, 2 * de);
        assert_true(pt.eps_p == b.eps_p);
    }
    double slope = (b.s[0] - pt.s[0]) / (b.exx - pt.exx);
    double residual = prev.exx - prev.s[0] * (prev.exx - pt.exx) / (prev.s[0] - pt.s[0]);
    /* The plastic residual strain eps_p,xx + nu eps_p,zz of the plane-strain state with
     * sxx = syy = 0. */
    double ep[4];
    cell_plastic_strain(&c, ep);
    double expected_residual = ep[0] + m.nu * c.eps_zz;
    print_message("# M7: B at eps_xx %.6g, sxx %.6g Pa, eps_p %.6g; unloading slope %.6g Pa "
                  "(E/(1-nu^2) %.6g); residual eps_xx %.6g = %.4f eps_p(B) (plastic eps_xx "
                  "%.6g, eps_zz %.4g; expected %.6g); in-plane + out-of-plane plastic trace "
                  "%.3g\n",
                  b.exx, b.s[0], b.eps_p, slope, m.E / (1 - m.nu * m.nu), residual,
                  residual / b.eps_p, ep[0], c.eps_zz, expected_residual,
                  ep[0] + ep[1] + c.eps_zz);
    assert_close(slope, SPEC_UNIAXIAL_MODULUS, 0, 0.01);
    assert_close(b.eps_p, SPEC_EPS_P_B, 0, 0.03);
    assert_close(residual, expected_residual, 0, 1e-9);
    /* Plastic flow is isochoric: the in-plane trace of the offsets is -eps_p,zz. */
    assert_close(ep[0] + ep[1] + c.eps_zz, 0, 1e-15, 0);
}

static void test_non_finite_is_not_hidden(void **state)
{
    (void)state;
    material m = default_material();
    mca_pair_end ends[6];
    for (int k = 0; k < 6; k++)
        ends[k] = end_at(k, cell_weight(), k == 2 ? NAN : 100e6, 0);
    mca_return r;
    qf_mca_radial_return(&m.curve, m.G, 0.0, 0.0, 6, ends, &r);
    assert_true(isnan(r.von_mises));
    assert_true(isnan(r.plastic_increment));
    assert_true(isnan(r.scale));
    ends[2].sn = 100e6;
    qf_mca_radial_return(&m.curve, m.G, NAN, 0.0, 6, ends, &r);
    assert_true(isnan(r.plastic_increment));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curve_points_and_moduli),
        cmocka_unit_test(test_curve_refuses_what_does_not_harden),
        cmocka_unit_test(test_increment_across_segments),
        cmocka_unit_test(test_return_full_coordination),
        cmocka_unit_test(test_return_free_surface),
        cmocka_unit_test(test_pair_takes_the_more_yielded_end),
        cmocka_unit_test(test_offsets_reproduce_the_corrected_stresses),
        cmocka_unit_test(test_plastic_work_is_the_energy_drop),
        cmocka_unit_test(test_plastic_work_in_a_block),
        cmocka_unit_test(test_m6_hardening_path),
        cmocka_unit_test(test_m7_unloading_from_b),
        cmocka_unit_test(test_non_finite_is_not_hidden),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
