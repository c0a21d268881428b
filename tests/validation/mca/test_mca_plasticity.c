/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The plastic MCA domain (plasticity = radial_return) through the public API: M6 (the
 * homogenised von Mises stress of a periodic block under quasi-static uniaxial stress against
 * its equivalent plastic strain passes through A, B and C of the hardening curve), M7
 * (unloading from B: the M2 slope, eps_p at B), the elastic response below yield unchanged,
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
    assert_true(fabs(s1.stress_yy) <= 1e-7 * fabs(s1.stress_xx));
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
    /* Every automaton alike: the block stays homogeneous (no force, no motion). */
    double buffer[36];
    size_t n = 0;
    assert_status(qf_mca_copy_array(b.m, QF_MCA_PLASTIC_STRAIN, buffer, 36, &n), QF_OK, "copy");
    for (size_t k = 0; k < n; k++)
        assert_close(buffer[k], ep[count - 1], 1e-12, 0);
    qf_mca_destroy(b.m);
}

static void test_m7_unloading_from_b(void **state)
{
    (void)state;
    block b = {create("periodic", "radial_return", 6, 6), 0.0};
    qf_mca_load_state st = state_of(&b);
    double prev_vm = 0, prev_ep = 0, ep = 0;
    /* Load to B: the von Mises stress reaches sigma_y2 = 480 MPa. */
    for (int k = 0; k < MAX_INCREMENTS; k++) {
        uniaxial_increment(&b, INCREMENT);
        st = state_of(&b);
        ep = st.equivalent_plastic_strain;
        if (st.von_mises_stress >= 480e6)
            break;
        prev_vm = st.von_mises_stress;
        prev_ep = ep;
    }
    double vm = st.von_mises_stress;
    assert_true(vm >= 480e6);
    double ep_at_b = prev_ep + (ep - prev_ep) * (480e6 - prev_vm) / (vm - prev_vm);
    /* Unload elastically by 0.1 % in 10 increments: sigma_xx against eps_xx = L/L0 - 1. */
    double sxx0 = st.stress_xx, exx0 = st.strain_xx;
    /* Along the loading the stored energy rose by less than the work (the plastic work);
     * along the elastic unloading it falls by the work the block does, which checks that the
     * stored energy is that of the elastic strains (with the total strains it would exceed
     * the loading work and fall faster). */
    double loaded = stored_energy(b.m), loading_work = b.work;
    double ep_before = mean_of(b.m, QF_MCA_PLASTIC_STRAIN);
    b.work = 0;
    for (int k = 0; k < 10; k++)
        uniaxial_increment(&b, -INCREMENT);
    double unloaded = stored_energy(b.m);
    print_message("# M7: loading work %.6g J, stored %.6g J; unloading: work %.6g J, change of "
                  "the stored energy %.6g J\n",
                  loading_work, loaded, b.work, unloaded - loaded);
    assert_true(loaded > 0 && loaded < 0.5 * loading_work);
    assert_close(unloaded - loaded, b.work, 0, 1e-3);
    st = state_of(&b);
    double slope = (st.stress_xx - sxx0) / (st.strain_xx - exx0);
    double ep_after = mean_of(b.m, QF_MCA_PLASTIC_STRAIN);
    print_message("# M7: eps_p at B %.6f (expected 0.01267); unloading slope %.6g Pa (M2: "
                  "%.6g Pa, +%.2f %%); eps_p after unloading %.6f\n",
                  ep_at_b, slope, 206e9 / (1 - 0.09), 100 * (slope / 226.37e9 - 1), ep_after);
    assert_close(ep_at_b, 0.01267, 0, 0.03);
    assert_true(ep_after == ep_before); /* unloading is elastic */
    /* The slope is not the M2 modulus within 1 %: at B the block is stretched by 1.5 % and
     * the lattice of the domain (pair strains and normals from the current positions) is
     * stiffer along x by the change of its geometry; the elastic block stretched as far
     * shows +3.8 % (docs/mca-plasticity.md). Asserted: the slope lies between the M2
     * modulus and 3 % above it, the geometric stiffening of the plastic block measured once. */
    assert_true(slope > 226.37e9 && slope < 1.03 * 226.37e9);
    qf_mca_destroy(b.m);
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
