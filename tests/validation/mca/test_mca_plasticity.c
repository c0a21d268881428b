/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The plastic MCA domain (plasticity = radial_return) through the public API: M6 (the
 * homogenised von Mises stress of a periodic block under quasi-static uniaxial stress against
 * its equivalent plastic strain passes through A, B and C of the hardening curve), M7
 * (unloading from B: the lattice's elastic tangent there, which is the M2 slope in the
 * small-strain limit; eps_p at B), the elastic response below yield unchanged,
 * the parameter refused when bad, and a blow-up with plasticity on reported and rolled back.
 * Defaults: the 480 MPa grade, E = 206 GPa, nu = 0.3 (docs/mca-plasticity.md).
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "mca/mca_testing.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca *create(const char *boundary, const char *plasticity, int columns, int rows)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_status(qf_mca_config_set_string(&c, "boundary", boundary), QF_OK, c.last_error);
    assert_status(qf_mca_config_set_string(&c, "plasticity", plasticity), QF_OK, c.last_error);
    c.columns = columns;
    c.rows = rows;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

/* The mean of a per-automaton array. */
static double mean_of(const qf_mca *m, int which)
{
    double buffer[64];
    size_t count = 0;
    assert_status(qf_mca_copy_array(m, which, NULL, 0, &count), QF_OK, "size query");
    assert_true(count <= 64);
    assert_status(qf_mca_copy_array(m, which, buffer, count, &count), QF_OK, "copy");
    double s = 0;
    for (size_t k = 0; k < count; k++)
        s += buffer[k];
    return s / (double)count;
}

/*
 * A periodic 6 x 6 block (a perfect hexagonal packing: every automaton sees the same state,
 * so the forces vanish by symmetry and the quasi-static state needs no relaxation) strained
 * affinely in increments of qf_mca_apply_strain, each of which returns the automata as a step
 * does. The lateral strain is corrected after each increment until sigma_yy = 0 (secant
 * iteration): uniaxial stress in plane strain.
 */
typedef struct block {
    qf_mca *m;
    double stretch_x, stretch_y; /* L/L0 in x and y */
    double work; /* the work of the loading on the block, J (trapezoids of the readout) */
} block;

/* The stress (sxx, syy, sxy, szz) the return acts on. The readout averages over the volume of
 * the packing's cell V0, the return over the volume its six contact faces enclose,
 * V0 (r1 + 2 r2)/(3d) for the pair distances r1 (along x) and r2 (the diagonals); converted. */
static void return_stress(const block *b, double s[4])
{
    assert_status(qf_mca_mean_stress(b->m, s), QF_OK, qf_mca_last_error(b->m));
    double r1 = b->stretch_x;
    double r2 = sqrt(0.25 * b->stretch_x * b->stretch_x + 0.75 * b->stretch_y * b->stretch_y);
    double ratio = (r1 + 2.0 * r2) / 3.0;
    for (int k = 0; k < 3; k++)
        s[k] /= ratio;
    s[3] = mean_of(b->m, QF_MCA_STRESS_ZZ);
}

static double von_mises(const double s[4])
{
    double a = s[0] - s[1], b = s[1] - s[3], c = s[3] - s[0];
    return sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * s[2] * s[2]);
}

/* The volume of the block's cells, m^3 (36 automata of diameter and thickness 2.5 nm). */
#define BLOCK_VOLUME (36 * (sqrt(3.0) / 2.0) * 2.5e-9 * 2.5e-9 * 2.5e-9)

/* An affine increment. Its work is the sum of the pair forces times the displacements e.r of
 * their separations, which is e : (the readout's stress) times the cells' volume (the readout
 * is the virial over V0): by the trapezoid over the increment. */
static void strain(block *b, double exx, double eyy)
{
    double before[3], after[3];
    assert_status(qf_mca_mean_stress(b->m, before), QF_OK, qf_mca_last_error(b->m));
    assert_status(qf_mca_apply_strain(b->m, exx, eyy), QF_OK, qf_mca_last_error(b->m));
    assert_status(qf_mca_mean_stress(b->m, after), QF_OK, qf_mca_last_error(b->m));
    b->work += 0.5 * BLOCK_VOLUME *
               ((before[0] + after[0]) * exx + (before[1] + after[1]) * eyy);
    b->stretch_x *= 1.0 + exx;
    b->stretch_y *= 1.0 + eyy;
}

static double stored_energy(const qf_mca *m)
{
    qf_mca_energy e = {.struct_size = sizeof e};
    assert_status(qf_mca_energy_get(m, &e), QF_OK, qf_mca_last_error(m));
    return e.elastic;
}

/* An increment exx, then lateral corrections until |syy| < 1e-7 |sxx|. */
static void uniaxial_increment(block *b, double exx)
{
    double s[4], c = 1.0 / 326e9; /* start: 1/(lambda + 2G) of the defaults, Pa^-1 */
    strain(b, exx, 0.0);
    return_stress(b, s);
    for (int it = 0; it < 40 && fabs(s[1]) > 1e-7 * fabs(s[0]); it++) {
        double before = s[1], d = -c * s[1];
        strain(b, 0.0, d);
        return_stress(b, s);
        if (s[1] != before)
            c = fabs(d / (s[1] - before)); /* the secant compliance */
    }
    assert_true(fabs(s[1]) <= 1e-7 * fabs(s[0]));
}

/* sigma_vM where the recorded eps_p reaches target (linear between increments). */
static double stress_at(const double *ep, const double *vm, size_t count, double target)
{
    for (size_t k = 1; k < count; k++)
        if (ep[k - 1] <= target && ep[k] >= target && ep[k] > ep[k - 1])
            return vm[k - 1] + (vm[k] - vm[k - 1]) * (target - ep[k - 1]) / (ep[k] - ep[k - 1]);
    fail_msg("eps_p %g not reached", target);
    return NAN;
}

#define INCREMENT 1e-4
#define MAX_INCREMENTS 420

static void test_m6_curve_through_a_b_c(void **state)
{
    (void)state;
    block b = {create("periodic", "radial_return", 6, 6), 1.0, 1.0, 0.0};
    double E = 206e9, ep_b = 0.015 - 480e6 / E, ep_c = 0.04 - 552e6 / E;
    static double ep[MAX_INCREMENTS], vm[MAX_INCREMENTS];
    size_t count = 0, first_plastic = 0;
    ep[count] = 0;
    vm[count++] = 0;
    while (count < MAX_INCREMENTS && ep[count - 1] < ep_c * 1.02) {
        uniaxial_increment(&b, INCREMENT);
        double s[4];
        return_stress(&b, s);
        ep[count] = mean_of(b.m, QF_MCA_PLASTIC_STRAIN);
        vm[count] = von_mises(s);
        if (!first_plastic && ep[count] > 0)
            first_plastic = count;
        count++;
    }
    assert_true(first_plastic > 0);
    double a = vm[first_plastic], at_b = stress_at(ep, vm, count, ep_b),
           at_c = stress_at(ep, vm, count, ep_c);
    print_message("# M6: first yield at increment %zu: sigma_vM %.2f MPa (eps_p %.3g); at "
                  "eps_p(B) = %.5f %.2f MPa; at eps_p(C) = %.5f %.2f MPa\n",
                  first_plastic, a / 1e6, ep[first_plastic], ep_b, at_b / 1e6, ep_c, at_c / 1e6);
    assert_close(a, 306e6, 0, 0.01);
    assert_close(at_b, 480e6, 0, 0.01);
    assert_close(at_c, 552e6, 0, 0.01);
    /* Every automaton alike: the block stays homogeneous (no force, no motion). */
    double buffer[36];
    size_t n = 0;
    assert_status(qf_mca_copy_array(b.m, QF_MCA_PLASTIC_STRAIN, buffer, 36, &n), QF_OK, "copy");
    for (size_t k = 0; k < n; k++)
        assert_close(buffer[k], ep[count - 1], 1e-12, 0);
    qf_mca_destroy(b.m);
}

/*
 * The elastic tangent of the domain's lattice under uniaxial stress in plane strain at a
 * finite deformation, to first order. The pair strains and normals come from the current
 * positions, so the slope of the readout's sigma_xx against eps_xx = L_x/L_x0 - 1 is not the
 * small-strain modulus E/(1 - nu^2) (M2) once the block is stretched: with a, b the total
 * strains in x and y and p_x, p_y the plastic ones (the pairs' offsets being their
 * projections),
 *
 *     slope = E/(1 - nu^2) [1 + k_a a + k_b b + k_x p_x + k_y p_y],
 *     k_a = (48 nu^2 - 70 nu + 29) / (16 (1 - nu)(1 - 2 nu)),
 *     k_b = (2 nu + 1)(8 nu - 1) / (16 (1 - nu)(1 - 2 nu)),
 *     k_x = -(16 nu^2 - 24 nu + 15) / (16 (1 - nu)),  k_y = -(16 nu^2 - 8 nu + 5) / (16 (1 - nu)),
 *
 * (2.75, 0.5, -0.825, -0.3607 at nu = 0.3), from the derivative of the hexagonal cell's
 * readout, sum over its three pair directions of (2/3)[(r/r0) sigma_n n n + tau sym(n t)], in
 * F = diag(1 + a, 1 + b) with sigma_yy = 0 held (docs/mca-plasticity.md). It tends to the M2
 * modulus as the strains go to zero.
 */
static double lattice_tangent(double E, double nu, double a, double b, double px, double py)
{
    double ka = (48 * nu * nu - 70 * nu + 29) / (16 * (1 - nu) * (1 - 2 * nu));
    double kb = (2 * nu + 1) * (8 * nu - 1) / (16 * (1 - nu) * (1 - 2 * nu));
    double kx = -(16 * nu * nu - 24 * nu + 15) / (16 * (1 - nu));
    double ky = -(16 * nu * nu - 8 * nu + 5) / (16 * (1 - nu));
    return E / (1 - nu * nu) * (1 + ka * a + kb * b + kx * px + ky * py);
}

/* What unloading from B gives. */
typedef struct unloading {
    double ep_at_b;          /* eps_p where sigma_vM reaches sigma_y2 (interpolated) */
    double slope;            /* d sigma_xx / d eps_xx of the readout along the unloading */
    double predicted;        /* lattice_tangent at the unloading's mid-point */
    double loaded, unloaded; /* stored energy at B and after the unloading, J */
    double loading_work, unloading_work; /* work of the loading on the block, J */
    double ep, ep_after;     /* mean eps_p at the start and at the end of the unloading */
} unloading;

/*
 * The block loaded uniaxially to B of the grade with every stress and strain of its curve
 * divided by `scale` (1: the default 480 MPa grade, B at a total strain of 1.3 %; 10: B at
 * 0.13 %, where the small-strain theory holds), then unloaded elastically by a tenth of the
 * yield strain (the 0.1 % of the default grade) in 10 increments.
 */
static unloading unload_from_b(double scale)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_status(qf_mca_config_set_string(&c, "boundary", "periodic"), QF_OK, c.last_error);
    assert_status(qf_mca_config_set_string(&c, "plasticity", "radial_return"), QF_OK,
                  c.last_error);
    c.columns = 6;
    c.rows = 6;
    c.elastic_limit /= scale;
    c.yield_stress /= scale;
    c.ultimate_strength /= scale;
    c.yield_strain /= scale;
    c.breaking_strain /= scale;
    double E = c.youngs_modulus, nu = c.poisson_ratio, sigma_b = c.yield_stress;
    block b = {NULL, 1.0, 1.0, 0.0};
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &b.m, msg, sizeof msg), QF_OK, msg);
    unloading u = {0};
    double s[4] = {0}, prev_vm = 0, prev_ep = 0, ep = 0, increment = INCREMENT / scale;
    /* Load to B: the von Mises stress reaches sigma_y2. */
    for (int k = 0; k < MAX_INCREMENTS; k++) {
        uniaxial_increment(&b, increment);
        return_stress(&b, s);
        ep = mean_of(b.m, QF_MCA_PLASTIC_STRAIN);
        if (von_mises(s) >= sigma_b)
            break;
        prev_vm = von_mises(s);
        prev_ep = ep;
    }
    double vm = von_mises(s);
    assert_true(vm >= sigma_b);
    u.ep_at_b = prev_ep + (ep - prev_ep) * (sigma_b - prev_vm) / (vm - prev_vm);
    u.ep = ep;
    /* sigma_xx of the readout against eps_xx = L/L0 - 1 along the unloading. */
    double r[3];
    assert_status(qf_mca_mean_stress(b.m, r), QF_OK, qf_mca_last_error(b.m));
    double sxx0 = r[0], exx0 = b.stretch_x - 1.0, eyy0 = b.stretch_y - 1.0;
    u.loaded = stored_energy(b.m);
    u.loading_work = b.work;
    b.work = 0;
    for (int k = 0; k < 10; k++)
        uniaxial_increment(&b, -increment);
    u.unloaded = stored_energy(b.m);
    u.unloading_work = b.work;
    assert_status(qf_mca_mean_stress(b.m, r), QF_OK, qf_mca_last_error(b.m));
    double exx1 = b.stretch_x - 1.0, eyy1 = b.stretch_y - 1.0;
    u.slope = (r[0] - sxx0) / (exx1 - exx0);
    /* The plastic strains at B: the total ones less the elastic strains of sigma_xx in plane
     * strain, (1 - nu^2) sigma/E and -nu (1 + nu) sigma/E. */
    double px = exx0 - (1 - nu * nu) * sxx0 / E, py = eyy0 + nu * (1 + nu) * sxx0 / E;
    u.predicted = lattice_tangent(E, nu, 0.5 * (exx0 + exx1), 0.5 * (eyy0 + eyy1), px, py);
    u.ep_after = mean_of(b.m, QF_MCA_PLASTIC_STRAIN);
    qf_mca_destroy(b.m);
    return u;
}

#define M2_MODULUS (206e9 / (1 - 0.09)) /* E/(1 - nu^2) of the defaults, Pa */

static void test_m7_unloading_from_b(void **state)
{
    (void)state;
    unloading u = unload_from_b(1.0);
    /* Along the loading the stored energy rose by less than the work (the plastic work);
     * along the elastic unloading it falls by the work the block does, which checks that the
     * stored energy is that of the elastic strains (with the total strains it would exceed
     * the loading work and fall faster). */
    print_message("# M7: loading work %.6g J, stored %.6g J; unloading: work %.6g J, change of "
                  "the stored energy %.6g J\n",
                  u.loading_work, u.loaded, u.unloading_work, u.unloaded - u.loaded);
    assert_true(u.loaded > 0 && u.loaded < 0.5 * u.loading_work);
    assert_close(u.unloaded - u.loaded, u.unloading_work, 0, 1e-3);
    print_message("# M7: eps_p at B %.6f (expected 0.01267); unloading slope %.6g Pa: the "
                  "lattice's tangent at that deformation %.6g Pa (%+.1e), the M2 modulus "
                  "%.6g Pa (%+.2f %%); eps_p after unloading %.6f\n",
                  u.ep_at_b, u.slope, u.predicted, u.slope / u.predicted - 1, M2_MODULUS,
                  100 * (u.slope / M2_MODULUS - 1), u.ep_after);
    assert_close(u.ep_at_b, 0.01267, 0, 0.03);
    assert_true(u.ep_after == u.ep); /* unloading is elastic */
    /* At B the block is stretched by 1.3 % in x and shortened by 1.2 % in y: the slope is the
     * elastic tangent of the lattice there (2.4 % above the M2 modulus), which the first-order
     * formula gives to its second-order rest (6e-5 here); the bound is eight times that. */
    assert_close(u.slope, u.predicted, 0, 5e-4);
    /* The same from B of the grade scaled down tenfold: the strains are small, the tangent is
     * the M2 modulus within M7's 1 % (0.25 % above it), and still the formula's. */
    unloading small = unload_from_b(10.0);
    print_message("# M7, grade / 10: eps_p at B %.7f (expected 0.001267); slope %.6g Pa: "
                  "tangent %.6g Pa (%+.1e), M2 %+.2f %%\n",
                  small.ep_at_b, small.slope, small.predicted, small.slope / small.predicted - 1,
                  100 * (small.slope / M2_MODULUS - 1));
    assert_close(small.ep_at_b, 0.001267, 0, 0.03);
    assert_true(small.ep_after == small.ep);
    assert_close(small.slope, M2_MODULUS, 0, 0.01);
    assert_close(small.slope, small.predicted, 0, 5e-4);
}

/* Below yield plasticity changes nothing: a periodic block with small random velocities gives
 * the same positions, bit for bit, with plasticity on and off, and no plastic strain. */
static void test_elastic_below_yield(void **state)
{
    (void)state;
    qf_mca *elastic[2];
    const char *kinds[2] = {"none", "radial_return"};
    double x[2][2 * 64];
    for (int k = 0; k < 2; k++) {
        qf_mca_config c;
        qf_mca_config_init(&c);
        qf_mca_config_set_string(&c, "boundary", "periodic");
        qf_mca_config_set_string(&c, "plasticity", kinds[k]);
        c.columns = 8;
        c.rows = 8;
        c.velocity_noise = 1.0;
        char msg[QF_ERROR_MESSAGE_SIZE];
        assert_status(qf_mca_create(&c, &elastic[k], msg, sizeof msg), QF_OK, msg);
        assert_status(qf_mca_step(elastic[k], 200), QF_OK, qf_mca_last_error(elastic[k]));
        size_t count;
        assert_status(qf_mca_copy_array(elastic[k], QF_MCA_POSITIONS, x[k], 128, &count), QF_OK,
                      "positions");
    }
    assert_memory_equal(x[0], x[1], sizeof x[0]);
    assert_true(mean_of(elastic[1], QF_MCA_PLASTIC_STRAIN) == 0.0);
    for (int k = 0; k < 2; k++)
        qf_mca_destroy(elastic[k]);
}

/* Yielding in steps: a stretched periodic block set moving yields in the step's return; one
 * call of n steps and n calls of one give the same state. */
static void test_steps_split_with_yielding(void **state)
{
    (void)state;
    uint64_t hash[2];
    double ep[2];
    for (int split = 0; split < 2; split++) {
        qf_mca *m = create("periodic", "radial_return", 8, 8);
        assert_status(qf_mca_apply_strain(m, 2e-3, 0), QF_OK, qf_mca_last_error(m));
        double *vx = qf_mca_testing_array(m, QF_MCA_TESTING_VX);
        for (size_t k = 0; k < 64; k++)
            vx[k] = 20.0 * sin(0.7 * (double)k);
        qf_mca_testing_moved(m);
        double before = mean_of(m, QF_MCA_PLASTIC_STRAIN);
        if (split)
            for (int s = 0; s < 60; s++)
                assert_status(qf_mca_step(m, 1), QF_OK, qf_mca_last_error(m));
        else
            assert_status(qf_mca_step(m, 60), QF_OK, qf_mca_last_error(m));
        ep[split] = mean_of(m, QF_MCA_PLASTIC_STRAIN);
        assert_true(ep[split] > before); /* the steps yielded */
        assert_status(qf_mca_state_hash(m, &hash[split]), QF_OK, "hash");
        qf_mca_destroy(m);
    }
    print_message("# mean eps_p after 60 steps: %.6g\n", ep[0]);
    assert_true(hash[0] == hash[1]);
}

/* A blow-up with plasticity on is reported with its step and automaton, and the state of the
 * start of the call (plastic strains and offsets included) is restored. */
static void test_blow_up_restored(void **state)
{
    (void)state;
    qf_mca *m = create("periodic", "radial_return", 8, 8);
    assert_status(qf_mca_apply_strain(m, 4e-3, 0), QF_OK, qf_mca_last_error(m));
    assert_status(qf_mca_step(m, 5), QF_OK, qf_mca_last_error(m));
    double ep0 = mean_of(m, QF_MCA_PLASTIC_STRAIN);
    assert_true(ep0 > 0); /* the block has yielded: there is plastic state to restore */
    double *vx = qf_mca_testing_array(m, QF_MCA_TESTING_VX);
    vx[27] = 1e6; /* more than d/2 per step (d/2/dt = 8.4e4 m/s) */
    qf_mca_testing_moved(m);
    uint64_t before, after;
    assert_status(qf_mca_state_hash(m, &before), QF_OK, "hash");
    assert_int_equal(qf_mca_step(m, 10), QF_ERR_UNSTABLE);
    const char *why = qf_mca_last_error(m);
    print_message("# %s\n", why);
    assert_non_null(strstr(why, "step 5"));
    /* The first automaton of the screen's order that fails it: 27's neighbour 25 or 27. */
    assert_true(strstr(why, "at automaton 25 ") || strstr(why, "at automaton 27 "));
    assert_status(qf_mca_state_hash(m, &after), QF_OK, "hash");
    assert_true(before == after);
    assert_true(mean_of(m, QF_MCA_PLASTIC_STRAIN) == ep0);
    /* The handle stays usable. */
    vx[27] = 0;
    qf_mca_testing_moved(m);
    assert_status(qf_mca_step(m, 2), QF_OK, qf_mca_last_error(m));
    qf_mca_destroy(m);
}

/* Bad values of the parameter are refused naming it; the config keeps its value. */
static void test_parameter_refused(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    double bad[] = {NAN, INFINITY, -INFINITY, -1, 3, 0.5, 1e300};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        assert_status(qf_mca_config_set(&c, "plasticity", 1), QF_OK, c.last_error);
        assert_int_equal(qf_mca_config_set(&c, "plasticity", bad[k]), QF_ERR_OUT_OF_RANGE);
        assert_non_null(strstr(qf_mca_config_last_error(&c), "'plasticity'"));
        assert_int_equal(c.plasticity, 1);
    }
    assert_int_not_equal(qf_mca_config_set_string(&c, "plasticity", "plastic"), QF_OK);
    assert_non_null(strstr(qf_mca_config_last_error(&c), "plasticity"));
    assert_int_equal(c.plasticity, 1);
    /* pair: not implemented, refused at creation naming it. */
    assert_status(qf_mca_config_set_string(&c, "plasticity", "pair"), QF_OK, c.last_error);
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_int_equal(qf_mca_create(&c, &m, msg, sizeof msg), QF_ERR_NOT_SUPPORTED);
    assert_null(m);
    assert_non_null(strstr(msg, "'plasticity' = pair"));
    /* A curve that does not harden matters only with plasticity on: the yield point inside
     * the elastic line (yield_strain < yield_stress / E = 0.00233). */
    qf_mca_config_init(&c);
    c.columns = c.rows = 6;
    c.yield_strain = 0.002;
    assert_status(qf_mca_config_validate(&c), QF_OK, c.last_error);
    qf_mca_config_set_string(&c, "plasticity", "radial_return");
    assert_int_equal(qf_mca_config_validate(&c), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_mca_config_last_error(&c), "'yield_strain' = 0.002"));
    assert_int_equal(qf_mca_create(&c, &m, msg, sizeof msg), QF_ERR_OUT_OF_RANGE);
    print_message("# %s\n", msg);
    /* A caller built before the field existed passes the smaller struct and gets none. */
    qf_mca_config old;
    assert_status(qf_mca_config_init_sized(&old, offsetof(qf_mca_config, plasticity)), QF_OK,
                  "older struct");
    old.columns = old.rows = 6;
    assert_status(qf_mca_create(&old, &m, msg, sizeof msg), QF_OK, msg);
    qf_mca_config full;
    qf_mca_config_init(&full);
    full.plasticity = 1;
    assert_status(qf_mca_get_config(m, &full), QF_OK, "get_config");
    assert_int_equal(full.plasticity, QF_MCA_PLASTICITY_NONE);
    qf_mca_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_m6_curve_through_a_b_c), cmocka_unit_test(test_m7_unloading_from_b),
        cmocka_unit_test(test_elastic_below_yield),    cmocka_unit_test(test_steps_split_with_yielding),
        cmocka_unit_test(test_blow_up_restored),       cmocka_unit_test(test_parameter_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
