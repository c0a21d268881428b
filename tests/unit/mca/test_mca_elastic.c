/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The elastic medium (docs/physics-mca.md §3):
 * M1 homogenised Hooke's law on the hexagonal cell, exact: the library's pair law and
 *    Love-Weber average under the linearised kinematics of a homogeneous strain give
 *    sigma = 2G eps + lambda tr(eps) I to round-off, for any symmetric eps;
 * M2 plane-strain uniaxial modulus E/(1-nu^2) = 226.37 GPa and apparent Poisson ratio
 *    nu/(1-nu) = 0.42857 of a periodic block under a finite affine strain;
 * M4 rigid translation and rotation (finite angle) of a linked cluster: no pair forces,
 *    torques or shear displacement.
 */
#include <math.h>
#include <string.h>

#include "mca/mca_testing.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca *periodic_block(int columns, int rows)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    c.columns = columns;
    c.rows = rows;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

static void m1_case(qf_mca *m, double exx, double eyy, double exy)
{
    /* Linearised kinematics of the homogeneous strain: eps_ij = n.eps.n, u_t = r0 t.eps.n. */
    mca_testing_bonds bd = qf_mca_testing_bonds(m);
    for (size_t b = 0; b < bd.count; b++) {
        double nx = bd.nx[b], ny = bd.ny[b], tx = -ny, ty = nx;
        double en_x = exx * nx + exy * ny, en_y = exy * nx + eyy * ny;
        bd.eps[b] = nx * en_x + ny * en_y;
        bd.ut[b] = bd.r0[b] * (tx * en_x + ty * en_y);
        bd.r[b] = bd.r0[b];
    }
    qf_mca_testing_pair_stresses(m);
    double s[3 * 64];
    size_t n = qf_mca_testing_info(m).automata;
    assert_true(3 * n <= sizeof s / sizeof s[0]);
    qf_mca_testing_stresses(m, s);
    mca_coeffs co = qf_mca_testing_coeffs(m);
    double G = co.G, lam = co.lambda, tr = exx + eyy;
    double ex[3] = {2 * G * exx + lam * tr, 2 * G * eyy + lam * tr, 2 * G * exy};
    double scale = fabs(ex[0]) + fabs(ex[1]) + fabs(ex[2]);
    double worst = 0;
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            worst = fmax(worst, fabs(s[3 * i + (size_t)k] - ex[k]) / scale);
    print_message("# M1 eps = (%g, %g, %g): max relative residual %.3g\n", exx, eyy, exy, worst);
    assert_true(worst < 1e-12);
}

static void test_m1_exact_hooke(void **state)
{
    (void)state;
    qf_mca *m = periodic_block(6, 6);
    m1_case(m, 1e-3, 0, 0);
    m1_case(m, 0, 1e-3, 0);
    m1_case(m, 0, 0, 1e-3);
    m1_case(m, 3e-4, -7e-4, 2.5e-4);
    m1_case(m, -1e-3, -1e-3, 0);
    /* The shear factor matters: with v_t/(2 r0) (the tensorial half, docs/physics-mca.md §3) the shear stress
     * of this law would be half of 2G eps_xy; check that ours is not. */
    m1_case(m, 0, 0, -4e-4);
    qf_mca_destroy(m);
}

static void mean_stress_after(double exx, double eyy, double s[3])
{
    qf_mca *m = periodic_block(8, 8);
    assert_status(qf_mca_apply_strain(m, exx, eyy), QF_OK, qf_mca_last_error(m));
    assert_status(qf_mca_mean_stress(m, s), QF_OK, "mean stress");
    qf_mca_destroy(m);
}

static void test_m2_uniaxial_plane_strain(void **state)
{
    (void)state;
    /* sigma_yy = 0 is reached by linear superposition of two affine probes (the block's
     * response is linear to O(strain) = 1e-4): eps_yy* = -(d syy/d exx)/(d syy/d eyy) eps_xx;
     * then the block is strained by (eps_xx, eps_yy*) through the library and measured. */
    double e = 1e-4, sx[3], sy[3], s[3];
    mean_stress_after(e, 0, sx);
    mean_stress_after(0, e, sy);
    double eyy = -sx[1] / sy[1] * e;
    mean_stress_after(e, eyy, s);
    double modulus = s[0] / e, poisson = -eyy / e;
    double E = 206e9, nu = 0.3;
    print_message("# M2: modulus %.6g Pa (expected %.6g), Poisson %.6g (expected %.6g), "
                  "residual syy/sxx %.3g\n",
                  modulus, E / (1 - nu * nu), poisson, nu / (1 - nu), s[1] / s[0]);
    assert_true(fabs(s[1] / s[0]) < 1e-3);
    assert_close(modulus, 226.37e9, 0, 0.01);
    assert_close(poisson, 0.42857, 0, 0.01);
    assert_close(fabs(s[2]), 0, 1e-6 * s[0], 0);
}

/* Linked pairs that do not close the period in x. */
static int within_period(size_t i, size_t j, void *context)
{
    qf_mca *m = context;
    const double *x = qf_mca_testing_array(m, QF_MCA_TESTING_X);
    return fabs(x[j] - x[i]) < 1.5 * qf_mca_testing_coeffs(m).d;
}

/* Moves a linked open cluster rigidly: rotation by phi about its centre with angular
 * velocity w (positions, spins and velocities) plus a translation velocity. */
static qf_mca *cluster(void)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 8;
    c.rows = 8;
    c.viscous_forces = 0;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    /* Cut the bonds that close the period in x and open the box, so that the cluster is a
     * free linked body; drop the interface contacts. */
    assert_status(qf_mca_testing_keep_bonds(m, within_period, m), QF_OK, "keep bonds");
    qf_mca_testing_isolate(m, 1e6);
    return m;
}

static double max_abs(const double *a, size_t n)
{
    double w = 0;
    for (size_t i = 0; i < n; i++)
        w = fmax(w, fabs(a[i]));
    return w;
}

static void rigid_motion(qf_mca *m, double phi, double w, double vx, double vy, int spin)
{
    double d = qf_mca_testing_coeffs(m).d;
    double cx = 4 * d, cy = 3 * d, c = cos(phi), s = sin(phi);
    double *x = qf_mca_testing_array(m, QF_MCA_TESTING_X);
    double *y = qf_mca_testing_array(m, QF_MCA_TESTING_Y);
    double *th = qf_mca_testing_array(m, QF_MCA_TESTING_ANGLE);
    double *v_x = qf_mca_testing_array(m, QF_MCA_TESTING_VX);
    double *v_y = qf_mca_testing_array(m, QF_MCA_TESTING_VY);
    double *om = qf_mca_testing_array(m, QF_MCA_TESTING_OMEGA);
    const double *x0 = qf_mca_testing_array(m, QF_MCA_TESTING_X0);
    const double *y0 = qf_mca_testing_array(m, QF_MCA_TESTING_Y0);
    for (size_t i = 0; i < qf_mca_testing_info(m).automata; i++) {
        double rx = x0[i] - cx, ry = y0[i] - cy;
        double px = c * rx - s * ry, py = s * rx + c * ry;
        x[i] = cx + px;
        y[i] = cy + py;
        th[i] = spin ? phi : 0.0;
        v_x[i] = vx - w * py;
        v_y[i] = vy + w * px;
        om[i] = spin ? w : 0.0;
    }
    qf_mca_testing_moved(m);
}

/* The largest |u_t| of the linked pairs. */
static double max_shear_displacement(qf_mca *m)
{
    mca_testing_bonds bd = qf_mca_testing_bonds(m);
    double ut = 0;
    for (size_t b = 0; b < bd.count; b++)
        ut = fmax(ut, fabs(bd.ut[b]));
    return ut;
}

static void test_m4_rigid_motions(void **state)
{
    (void)state;
    qf_mca *m = cluster();
    mca_coeffs co = qf_mca_testing_coeffs(m);
    double d = co.d;
    size_t n = qf_mca_testing_info(m).automata;
    /* Force scale: one bond at strain 1e-3; torque scale: that force x d. */
    double f0 = co.S * co.G * 1e-3;
    double w = 2e10; /* rim speed ~ 100 m/s */
    double cases[][4] = {{0, 0, 3, -2}, {0.3, w, 0, 0}, {-1.1, -w, 5, 7}};
    for (int k = 0; k < 3; k++) {
        rigid_motion(m, cases[k][0], cases[k][1], cases[k][2], cases[k][3], 1);
        qf_mca_testing_forces(m);
        double ff = fmax(max_abs(qf_mca_testing_array(m, QF_MCA_TESTING_FX), n),
                         max_abs(qf_mca_testing_array(m, QF_MCA_TESTING_FY), n));
        double ft = max_abs(qf_mca_testing_array(m, QF_MCA_TESTING_TORQUE), n);
        double ut = max_shear_displacement(m);
        print_message("# M4 case %d: max |F| / f0 = %.3g, max |M| / (f0 d) = %.3g, "
                      "max |u_t| / d = %.3g\n",
                      k, ff / f0, ft / (f0 * d), ut / d);
        assert_true(ff < 1e-9 * f0);
        assert_true(ft < 1e-9 * f0 * d);
        assert_true(ut < 1e-14 * d);
        /* undo: back to the reference packing, whose bond normals the next case starts from */
        rigid_motion(m, 0, 0, 0, 0, 1);
        qf_mca_testing_forces(m);
    }
    /* Control: the same orbit without the automata turning with it is not rigid, and the pair
     * law must see it (the spin terms are what cancel the orbit): u_t = r0 phi. */
    rigid_motion(m, 0.3, w, 0, 0, 0);
    qf_mca_testing_forces(m);
    assert_close(max_shear_displacement(m), 0.3 * d, 0, 1e-9);
    qf_mca_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_m1_exact_hooke),
        cmocka_unit_test(test_m2_uniaxial_plane_strain),
        cmocka_unit_test(test_m4_rigid_motions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
