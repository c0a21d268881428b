/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The plastic MCA domain (plasticity = radial_return) through the public API: M6 (the
 * homogenised von Mises stress of a periodic block under quasi-static uniaxial stress against
 * its equivalent plastic strain passes through A, B and C of the hardening curve), M7
 * (unloading from B: the lattice's elastic tangent there, which is the M2 slope in the
 * small-strain limit; eps_p at B), the elastic response below yield unchanged,
 * the parameter refused when bad, and a blow-up with plasticity on reported and rolled back.
 * plasticity = pair: one pair alone in a domain through A, B, C, unloading with slope E;
 * the homogenised curve of the same block (its x pairs on the uniaxial
 * curve; the figures against radial return's), the plastic work of an increment as the drop
 * of the stored energy against an elastic twin, fused, single and split steps bit-identical
 * while pairs yield, and the same elastic bits below yield, refusals and rollback.
 * Defaults: the 480 MPa grade, E = 206 GPa, nu = 0.3 (docs/mca-plasticity.md).
 */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "mca/mca_testing.h"
#include "qf_test.h"
#include "qf_test_state.h"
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

/* The mean plastic strain of a domain of any size. */
static double mean_of_all(const qf_mca *m)
{
    size_t count = 0;
    assert_status(qf_mca_copy_array(m, QF_MCA_PLASTIC_STRAIN, NULL, 0, &count), QF_OK, "size");
    double *buffer = malloc(count * sizeof *buffer), sum = 0;
    assert_non_null(buffer);
    assert_status(qf_mca_copy_array(m, QF_MCA_PLASTIC_STRAIN, buffer, count, &count), QF_OK,
                  "copy");
    for (size_t k = 0; k < count; k++)
        sum += buffer[k];
    free(buffer);
    return sum / (double)count;
}

/*
 * A periodic 6 x 6 block (a perfect hexagonal packing: every automaton sees the same state,
 * so the forces vanish by symmetry and the quasi-static state needs no relaxation) loaded in
 * uniaxial stress by the library's quasi-static increments (qf_mca_load_increment: an affine
 * increment of exx, then lateral corrections until sigma_yy = 0), each of which returns the
 * automata as a step does; the stress and eps_p are read as the return sees them
 * (qf_mca_load_state_get).
 */
typedef struct block {
    qf_mca *m;
    double work; /* the work of the loading on the block, J (trapezoids of the readout) */
} block;

static qf_mca_load_state state_of(const block *b)
{
    qf_mca_load_state st = {.struct_size = sizeof st};
    assert_status(qf_mca_load_state_get(b->m, &st), QF_OK, qf_mca_last_error(b->m));
    return st;
}

/* The volume of the block's cells, m^3 (36 automata of diameter and thickness 2.5 nm). */
#define BLOCK_VOLUME (36 * (sqrt(3.0) / 2.0) * 2.5e-9 * 2.5e-9 * 2.5e-9)

/* An increment exx of uniaxial stress. Its work is the sum of the pair forces times the
 * displacements e.r of their separations, which is e : (the readout's stress) times the
 * cells' volume (the readout is the virial over V0): by the trapezoid over the increment,
 * whose strain is the relative change of the box. */
static void uniaxial_increment(block *b, double exx)
{
    double before[3], after[3];
    qf_mca_load_state s0 = state_of(b);
    assert_status(qf_mca_mean_stress(b->m, before), QF_OK, qf_mca_last_error(b->m));
    assert_status(qf_mca_load_increment(b->m, QF_MCA_LOAD_UNIAXIAL, exx), QF_OK,
                  qf_mca_last_error(b->m));
    assert_status(qf_mca_mean_stress(b->m, after), QF_OK, qf_mca_last_error(b->m));
    qf_mca_load_state s1 = state_of(b);
    double dx = (1.0 + s1.strain_xx) / (1.0 + s0.strain_xx) - 1.0;
    double dy = (1.0 + s1.strain_yy) / (1.0 + s0.strain_yy) - 1.0;
    b->work += 0.5 * BLOCK_VOLUME * ((before[0] + after[0]) * dx + (before[1] + after[1]) * dy);
    /* The lateral tolerance of qf_mca_load_increment (qf_mca.h), lambda + 2G of the defaults. */
    double largest = fmax(fabs(s1.stress_xx), fmax(fabs(s1.stress_xy), fabs(s1.stress_zz)));
    double lambda = 206e9 * 0.3 / (1.3 * 0.4), G = 206e9 / 2.6;
    assert_true(fabs(s1.stress_yy) <= 1e-7 * largest + 1e-12 * (lambda + 2.0 * G));
}

static double stored_energy(const qf_mca *m)
{
    qf_mca_energy e = {.struct_size = sizeof e};
    assert_status(qf_mca_energy_get(m, &e), QF_OK, qf_mca_last_error(m));
    return e.elastic;
}

/* The state's stress against the readout's: the readout averages over the volume of the
 * packing's cell V0, the return over the volume its six contact faces enclose,
 * V0 (r1 + 2 r2)/(3d) for the pair distances r1 (along x) and r2 (the diagonals) of the
 * strained perfect packing; sigma_zz is the automata's mean. */
static void check_state_against_readout(const block *b)
{
    qf_mca_load_state st = state_of(b);
    double s[3];
    assert_status(qf_mca_mean_stress(b->m, s), QF_OK, qf_mca_last_error(b->m));
    double x = 1.0 + st.strain_xx, y = 1.0 + st.strain_yy;
    double ratio = (x + 2.0 * sqrt(0.25 * x * x + 0.75 * y * y)) / 3.0;
    assert_close(st.stress_xx, s[0] / ratio, 0, 1e-12);
    assert_close(st.stress_yy, s[1] / ratio, 1e-12 * fabs(st.stress_xx), 0);
    assert_close(st.stress_zz, mean_of(b->m, QF_MCA_STRESS_ZZ), 0, 1e-12);
    assert_close(st.equivalent_plastic_strain, mean_of(b->m, QF_MCA_PLASTIC_STRAIN), 0, 1e-12);
    double zz = st.stress_zz, a = st.stress_xx - st.stress_yy, c = zz - st.stress_xx,
           d = st.stress_yy - zz;
    assert_close(st.von_mises_stress,
                 sqrt(0.5 * (a * a + c * c + d * d) + 3.0 * st.stress_xy * st.stress_xy), 0,
                 1e-14);
    print_message("# state at strain %.5f: sigma_xx %.6g Pa = readout / %.6f\n", st.strain_xx,
                  st.stress_xx, ratio);
}

/* Every automaton of the 6 x 6 block has the plastic strain ep: the block stays homogeneous
 * (no force, no motion). */
static void assert_homogeneous(const qf_mca *m, double ep)
{
    double buffer[36];
    size_t n = 0;
    assert_status(qf_mca_copy_array(m, QF_MCA_PLASTIC_STRAIN, buffer, 36, &n), QF_OK, "copy");
    for (size_t k = 0; k < n; k++)
        assert_close(buffer[k], ep, 1e-12, 0);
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
    block b = {create("periodic", "radial_return", 6, 6), 0.0};
    double E = 206e9, ep_b = 0.015 - 480e6 / E, ep_c = 0.04 - 552e6 / E;
    static double ep[MAX_INCREMENTS], vm[MAX_INCREMENTS];
    size_t count = 0, first_plastic = 0;
    ep[count] = 0;
    vm[count++] = 0;
    while (count < MAX_INCREMENTS && ep[count - 1] < ep_c * 1.02) {
        uniaxial_increment(&b, INCREMENT);
        qf_mca_load_state st = state_of(&b);
        ep[count] = st.equivalent_plastic_strain;
        vm[count] = st.von_mises_stress;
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
    check_state_against_readout(&b);
    assert_homogeneous(b.m, ep[count - 1]);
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
    block b = {NULL, 0.0};
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &b.m, msg, sizeof msg), QF_OK, msg);
    unloading u = {0};
    qf_mca_load_state st = state_of(&b);
    double prev_vm = 0, prev_ep = 0, ep = 0, increment = INCREMENT / scale;
    /* Load to B: the von Mises stress reaches sigma_y2. */
    for (int k = 0; k < MAX_INCREMENTS; k++) {
        uniaxial_increment(&b, increment);
        st = state_of(&b);
        ep = st.equivalent_plastic_strain;
        if (st.von_mises_stress >= sigma_b)
            break;
        prev_vm = st.von_mises_stress;
        prev_ep = ep;
    }
    double vm = st.von_mises_stress;
    assert_true(vm >= sigma_b);
    u.ep_at_b = prev_ep + (ep - prev_ep) * (sigma_b - prev_vm) / (vm - prev_vm);
    u.ep = mean_of(b.m, QF_MCA_PLASTIC_STRAIN);
    /* sigma_xx of the readout against eps_xx = L/L0 - 1 along the unloading. */
    double r[3];
    assert_status(qf_mca_mean_stress(b.m, r), QF_OK, qf_mca_last_error(b.m));
    double sxx0 = r[0], exx0 = st.strain_xx, eyy0 = st.strain_yy;
    u.loaded = stored_energy(b.m);
    u.loading_work = b.work;
    b.work = 0;
    for (int k = 0; k < 10; k++)
        uniaxial_increment(&b, -increment);
    u.unloaded = stored_energy(b.m);
    u.unloading_work = b.work;
    assert_status(qf_mca_mean_stress(b.m, r), QF_OK, qf_mca_last_error(b.m));
    st = state_of(&b);
    double exx1 = st.strain_xx, eyy1 = st.strain_yy;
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
    qf_mca *elastic[3];
    const char *kinds[3] = {"none", "radial_return", "pair"};
    double x[3][2 * 64];
    for (int k = 0; k < 3; k++) {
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
    assert_memory_equal(x[0], x[2], sizeof x[0]);
    assert_true(mean_of(elastic[1], QF_MCA_PLASTIC_STRAIN) == 0.0);
    assert_true(mean_of(elastic[2], QF_MCA_PLASTIC_STRAIN) == 0.0);
    for (int k = 0; k < 3; k++)
        qf_mca_destroy(elastic[k]);
}

/* A periodic 8 x 8 block stretched by 2e-3 in x (beyond the elastic limit) and set moving. */
static qf_mca *stretched_moving_block(const char *plasticity)
{
    qf_mca *m = create("periodic", plasticity, 8, 8);
    assert_status(qf_mca_apply_strain(m, 2e-3, 0), QF_OK, qf_mca_last_error(m));
    double *vx = qf_mca_testing_array(m, QF_MCA_TESTING_VX);
    for (size_t k = 0; k < 64; k++)
        vx[k] = 20.0 * sin(0.7 * (double)k);
    qf_mca_testing_moved(m);
    return m;
}

/* Yielding in steps: a stretched periodic block set moving yields in the step's return; one
 * call of n steps and n calls of one give the same state. */
static void test_steps_split_with_yielding(void **state)
{
    (void)state;
    uint64_t hash[2];
    double ep[2];
    for (int split = 0; split < 2; split++) {
        qf_mca *m = stretched_moving_block("radial_return");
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
static void blow_up_restored(const char *plasticity)
{
    qf_mca *m = create("periodic", plasticity, 8, 8);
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

static void test_blow_up_restored(void **state)
{
    (void)state;
    blow_up_restored("radial_return");
    blow_up_restored("pair");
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
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    /* A curve that does not harden matters only with plasticity on (either kind): the yield
     * point inside the elastic line (yield_strain < yield_stress / E = 0.00233). */
    const char *kinds[] = {"radial_return", "pair"};
    for (int k = 0; k < 2; k++) {
        qf_mca_config_init(&c);
        c.columns = c.rows = 6;
        c.yield_strain = 0.002;
        assert_status(qf_mca_config_validate(&c), QF_OK, c.last_error);
        qf_mca_config_set_string(&c, "plasticity", kinds[k]);
        assert_int_equal(qf_mca_config_validate(&c), QF_ERR_OUT_OF_RANGE);
        assert_non_null(strstr(qf_mca_config_last_error(&c), "'yield_strain' = 0.002"));
        assert_int_equal(qf_mca_create(&c, &m, msg, sizeof msg), QF_ERR_OUT_OF_RANGE);
        assert_null(m);
        print_message("# %s: %s\n", kinds[k], msg);
    }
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

/* ----------------------------------------------------------------------------------------- */
/* plasticity = pair: each linked pair a bar on the uniaxial curve (docs/mca-plasticity.md)     */

#define E_DEFAULT 206e9

/* The uniaxial curve of the defaults at total strain eps >= 0 (monotonic loading): O, A, B, C
 * joined linearly, flat beyond C. */
static double uniaxial_curve(double eps)
{
    const double strain[4] = {0, 306e6 / E_DEFAULT, 0.015, 0.04};
    const double stress[4] = {0, 306e6, 480e6, 552e6};
    for (int k = 1; k < 4; k++)
        if (eps <= strain[k])
            return stress[k - 1] +
                   (stress[k] - stress[k - 1]) * (eps - strain[k - 1]) / (strain[k] - strain[k - 1]);
    return stress[3];
}

/* Keeps the pair of automata 0 and 1 (along x in the first row) only. */
static int first_pair_only(size_t i, size_t j, void *context)
{
    (void)context;
    return i == 0 && j == 1;
}

/* The strain of the single pair (automata 0 and 1 on one row) from the positions. */
static double pair_strain(const qf_mca *m)
{
    double x[72];
    size_t n = 0;
    assert_status(qf_mca_copy_array(m, QF_MCA_POSITIONS, x, 72, &n), QF_OK, "positions");
    assert_true(x[1] == x[3]);
    return (x[2] - x[0]) / 2.5e-9 - 1.0;
}

/* Strains the domain affinely in x so that the single pair reaches eps; returns its response
 * E (eps - kappa), kappa = the readout of automaton 0 (its one linked pair; in tension the
 * offset equals kappa). */
static double pair_to(qf_mca *m, double eps, double *kappa)
{
    double now = pair_strain(m);
    assert_status(qf_mca_apply_strain(m, (1.0 + eps) / (1.0 + now) - 1.0, 0), QF_OK,
                  qf_mca_last_error(m));
    double buffer[36];
    size_t n = 0;
    assert_status(qf_mca_copy_array(m, QF_MCA_PLASTIC_STRAIN, buffer, 36, &n), QF_OK, "copy");
    *kappa = buffer[0];
    assert_true(buffer[1] == buffer[0] && buffer[2] == 0.0); /* automata without pairs: 0 */
    return E_DEFAULT * (pair_strain(m) - *kappa);
}

/* One pair in a domain (every other link cut; unlinked neighbours out of contact), loaded in
 * tension through the step's own update (qf_mca_apply_strain): A, B and C of the uniaxial
 * curve within round-off, unloading from B with slope E and no plastic strain, on the curve
 * again after reloading, flat at sigma_0 beyond C. */
static void test_pair_single_pair_in_a_domain(void **state)
{
    (void)state;
    qf_mca *m = create("periodic", "pair", 6, 6);
    assert_status(qf_mca_testing_keep_bonds(m, first_pair_only, NULL), QF_OK, "keep one pair");
    double kappa, eps_a = 306e6 / E_DEFAULT, eps_b = 0.015, eps_c = 0.04;
    assert_close(pair_to(m, eps_a, &kappa), 306e6, 0, 1e-10);
    assert_true(kappa <= 1e-15);
    double s = 0;
    for (int k = 1; k <= 50; k++) {
        double eps = eps_a + (eps_b - eps_a) * k / 50;
        s = pair_to(m, eps, &kappa);
        assert_close(s, uniaxial_curve(pair_strain(m)), 0, 1e-10);
    }
    assert_close(s, 480e6, 0, 1e-10);
    double at_b = s, kappa_b = kappa, strain_b = pair_strain(m);
    for (int k = 1; k <= 4; k++) {
        s = pair_to(m, eps_b - 5e-4 * k, &kappa);
        assert_close((s - at_b) / (pair_strain(m) - strain_b), E_DEFAULT, 0, 1e-9);
        assert_true(kappa == kappa_b);
    }
    for (int k = 0; k <= 50; k++) {
        double eps = eps_b + (eps_c - eps_b) * k / 50;
        s = pair_to(m, eps, &kappa);
        assert_close(s, uniaxial_curve(pair_strain(m)), 0, 1e-10);
    }
    assert_close(s, 552e6, 0, 1e-10);
    s = pair_to(m, 0.045, &kappa);
    assert_close(s, 552e6, 0, 1e-10);
    print_message("# pair alone in a domain: s at B %.9g Pa (kappa %.6f), at C and beyond "
                  "%.9g Pa (kappa %.6f)\n",
                  at_b, kappa_b, s, kappa);
    qf_mca_destroy(m);
}

/*
 * The periodic block of M6 with plasticity = pair, in uniaxial in-plane stress. The pairs
 * along x (two of each automaton's six) carry the load alone until they reach the elastic
 * limit: the block yields first in the increment whose strain e_xx passes sigma_y1/E, and
 * from then on, while the diagonal pairs stay elastic, each x pair is a bar on the curve at
 * its strain e_xx: E (e_xx - kappa_x) = the uniaxial curve at e_xx, with kappa_x three times
 * the readout (the mean over six pairs). The homogenised curve is reported against the von
 * Mises one of radial return (it is not that curve: see the documentation).
 */
static void test_pair_block_homogenised_curve(void **state)
{
    (void)state;
    block b = {create("periodic", "pair", 6, 6), 0.0};
    double limit = 306e6 / E_DEFAULT, ep_b = 0.015 - 480e6 / E_DEFAULT,
           ep_c = 0.04 - 552e6 / E_DEFAULT;
    static double ep[700], vm[700], sxx[700], exx[700];
    size_t count = 0, first_plastic = 0, checked = 0, diagonal_yield = 0;
    ep[count] = vm[count] = sxx[count] = exx[count] = 0;
    count++;
    while (count < 700 && exx[count - 1] < 0.06) {
        uniaxial_increment(&b, INCREMENT);
        qf_mca_load_state st = state_of(&b);
        exx[count] = st.strain_xx;
        ep[count] = mean_of(b.m, QF_MCA_PLASTIC_STRAIN);
        vm[count] = st.von_mises_stress;
        sxx[count] = st.stress_xx;
        if (!first_plastic && ep[count] > 0) {
            first_plastic = count;
            assert_true(exx[count - 1] < limit && exx[count] >= limit);
        }
        /* The diagonal pairs' strain from the stretches (their length over d, minus 1). */
        double x = 1.0 + st.strain_xx, y = 1.0 + st.strain_yy;
        double e2 = sqrt(0.25 * x * x + 0.75 * y * y) - 1;
        if (!diagonal_yield && fabs(E_DEFAULT * e2) > 306e6)
            diagonal_yield = count;
        if (first_plastic && !diagonal_yield) {
            assert_close(E_DEFAULT * (exx[count] - 3.0 * ep[count]), uniaxial_curve(exx[count]), 0,
                         1e-6);
            checked++;
        }
        count++;
    }
    assert_true(first_plastic > 0 && checked > 100);
    print_message("# pair: first yield at increment %zu (e_xx %.5f): sigma_xx %.2f MPa, "
                  "sigma_vM %.2f MPa (radial return: 306 MPa), eps_p %.3g\n",
                  first_plastic, exx[first_plastic], sxx[first_plastic] / 1e6,
                  vm[first_plastic] / 1e6, ep[first_plastic]);
    if (diagonal_yield)
        print_message("# pair: the diagonal pairs yield at increment %zu (e_xx %.5f)\n",
                      diagonal_yield, exx[diagonal_yield]);
    else
        print_message("# pair: the diagonal pairs stay elastic up to e_xx %.4f\n",
                      exx[count - 1]);
    print_message("# pair: x pairs on the bar curve at %zu increments\n", checked);
    for (size_t k = 1; k < count; k++) {
        int at_b = ep[k - 1] < ep_b && ep[k] >= ep_b, at_c = ep[k - 1] < ep_c && ep[k] >= ep_c;
        if (at_b || at_c || k % 100 == 0 || k == count - 1)
            print_message("# pair: e_xx %.4f  sigma_xx %7.2f MPa  sigma_vM %7.2f MPa  eps_p %.5f%s\n",
                          exx[k], sxx[k] / 1e6, vm[k] / 1e6, ep[k],
                          at_b ? "  (radial return's eps_p at B: 480 MPa)"
                               : at_c ? "  (radial return's eps_p at C: 552 MPa)" : "");
    }
    assert_homogeneous(b.m, ep[count - 1]);
    qf_mca_destroy(b.m);
}

/*
 * One loading increment of a perfect block from rest, exx = 3e-3 with eyy = 0: the x pairs
 * (one per automaton) yield, the diagonals (E e_2 = 155 MPa) do not. Their offset d solves
 * E (exx - d) = sigma_y1 + H d (H the modulus on A-B) and the stored energy is that of the
 * elastic twin (plasticity = none, the same positions) less the plastic work of the update,
 * 36 S d G d (2 exx - d): exactly the drop of the pairs' own term S d G (eps - eps_p)^2.
 */
static void test_pair_plastic_work_is_the_energy_drop(void **state)
{
    (void)state;
    qf_mca *elastic = create("periodic", "none", 6, 6), *plastic = create("periodic", "pair", 6, 6);
    double e = 3e-3;
    assert_status(qf_mca_apply_strain(elastic, e, 0), QF_OK, qf_mca_last_error(elastic));
    assert_status(qf_mca_apply_strain(plastic, e, 0), QF_OK, qf_mca_last_error(plastic));
    double E = E_DEFAULT, G = E / 2.6, d = 2.5e-9, S = d * d / sqrt(3.0);
    double H = (480e6 - 306e6) / (0.015 - 480e6 / E);
    double offset = (E * e - 306e6) / (E + H);
    double work = 36 * S * d * G * offset * (2 * e - offset);
    double drop = stored_energy(elastic) - stored_energy(plastic);
    print_message("# pair: one increment to exx = %g: offset %.6g, stored %.6g J (elastic twin "
                  "%.6g J), drop %.9g J, plastic work %.9g J\n",
                  e, offset, stored_energy(plastic), stored_energy(elastic), drop, work);
    assert_close(drop, work, 0, 1e-9);
    /* The readout: the x pairs' kappa over six pairs. */
    assert_close(mean_of(plastic, QF_MCA_PLASTIC_STRAIN), offset / 3, 0, 1e-12);
    qf_mca_destroy(elastic);
    qf_mca_destroy(plastic);
}

/* A periodic block stretched beyond the elastic limit and set moving, and a friction domain
 * under a high pressure, with plasticity = pair: one call of many steps (fused blocks), one
 * step per call without fusion and advance calls that end in a shorter step give the same
 * bits, and the pairs yield during the fused blocks. */
static qf_mca *moving_block(int fuse)
{
    qf_mca *m = stretched_moving_block("pair");
    assert_status(qf_mca_testing_set_fusion(m, fuse, QF_MCA_FUSE_MARGIN), QF_OK, "fusion");
    return m;
}

static qf_mca *pressed_friction(int fuse)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_status(qf_mca_config_set_string(&c, "plasticity", "pair"), QF_OK, c.last_error);
    c.columns = 23;
    c.rows = 17;
    c.velocity = 10;
    c.ramp_time = 0;
    c.velocity_noise = 5;
    c.pressure = 900e6;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_testing_set_fusion(m, fuse, QF_MCA_FUSE_MARGIN), QF_OK, "fusion");
    return m;
}

QF_TEST_DEFINE_HASH_OF(mca)

static void same_bits_with_yielding(qf_mca *(*make)(int), uint64_t steps, const char *what)
{
    qf_mca *fused = make(QF_MCA_FUSE_DEFAULT), *single = make(1);
    qf_mca *advanced = make(QF_MCA_FUSE_DEFAULT), *advanced_single = make(1);
    /* The first step is single in every run (no prediction after the set-up). */
    assert_status(qf_mca_step(fused, 1), QF_OK, qf_mca_last_error(fused));
    double before = mean_of_all(fused);
    assert_status(qf_mca_step(fused, steps - 1), QF_OK, qf_mca_last_error(fused));
    for (uint64_t k = 0; k < steps; k++)
        assert_status(qf_mca_step(single, 1), QF_OK, qf_mca_last_error(single));
    double dt = qf_mca_testing_info(advanced).dt;
    for (int k = 0; k < 4; k++) {
        assert_status(qf_mca_advance(advanced, 30.4 * dt), QF_OK, qf_mca_last_error(advanced));
        assert_status(qf_mca_advance(advanced_single, 30.4 * dt), QF_OK,
                      qf_mca_last_error(advanced_single));
    }
    double after = mean_of_all(fused);
    mca_testing_info info = qf_mca_testing_info(fused);
    print_message("# pair, %s: %llu of %llu steps fused (advance: %llu), mean eps_p %.6g after "
                  "step 1, %.6g after %llu\n",
                  what, (unsigned long long)info.fused_steps, (unsigned long long)steps,
                  (unsigned long long)qf_mca_testing_info(advanced).fused_steps, before, after,
                  (unsigned long long)steps);
    assert_true(after > before); /* the pairs yielded in the fused steps */
    assert_true(info.fused_steps > steps / 2);
    assert_true(qf_mca_testing_info(advanced).fused_steps > 60);
    assert_int_equal(qf_mca_testing_info(single).fused_steps, 0);
    assert_true(hash_of(fused) == hash_of(single));
    assert_true(qf_mca_testing_hash(fused) == qf_mca_testing_hash(single));
    assert_true(hash_of(advanced) == hash_of(advanced_single));
    assert_true(qf_mca_testing_hash(advanced) == qf_mca_testing_hash(advanced_single));
    qf_mca_destroy(fused);
    qf_mca_destroy(single);
    qf_mca_destroy(advanced);
    qf_mca_destroy(advanced_single);
}

static void test_pair_fused_single_split_same_bits(void **state)
{
    (void)state;
    same_bits_with_yielding(moving_block, 120, "periodic block");
    same_bits_with_yielding(pressed_friction, 200, "friction at 900 MPa");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_m6_curve_through_a_b_c), cmocka_unit_test(test_m7_unloading_from_b),
        cmocka_unit_test(test_elastic_below_yield),    cmocka_unit_test(test_steps_split_with_yielding),
        cmocka_unit_test(test_blow_up_restored),       cmocka_unit_test(test_parameter_refused),
        cmocka_unit_test(test_pair_single_pair_in_a_domain),
        cmocka_unit_test(test_pair_block_homogenised_curve),
        cmocka_unit_test(test_pair_plastic_work_is_the_energy_drop),
        cmocka_unit_test(test_pair_fused_single_split_same_bits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
