/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The energy ledger of the MCA domain (qf_mca_energy, docs/physics-mca.md "Energy ledger"):
 *  - quasi-static cyclic shear of a plastic periodic block at eta = 0: the work of the applied
 *    strains equals the stored energy plus the plastic work to 1e-9 of the input, and the
 *    residual is the trapezoidal rule's (it falls as the square of the increment);
 *  - one radial return: the plastic work equals the drop of stored energy to round-off;
 *  - the friction set-up under its normal load: the residual is velocity Verlet's, O(dt^2),
 *    viscous forces included; O(dt) with plasticity (the return's splitting); sliding with
 *    everything on, bounded;
 *  - the observation's energies are the ledger's per unit area L_x t_z.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca_config block_config(const char *plasticity)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_status(qf_mca_config_set_string(&c, "boundary", "periodic"), QF_OK, c.last_error);
    assert_status(qf_mca_config_set_string(&c, "plasticity", plasticity), QF_OK, c.last_error);
    c.columns = 6;
    c.rows = 6;
    c.viscous_forces = 0; /* eta = 0 */
    return c;
}

static qf_mca *create(const qf_mca_config *c)
{
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

static qf_mca_energy energy_of(const qf_mca *m)
{
    qf_mca_energy e = {.struct_size = sizeof e};
    assert_status(qf_mca_energy_get(m, &e), QF_OK, qf_mca_last_error(m));
    return e;
}

/* Pure shear: stretches 1 + g in x and 1 - g in y of the block as built, reached from g in
 * increments of at most `increment` (each an affine step of qf_mca_apply_strain). */
static void shear_to(qf_mca *m, double *g, double target, double increment)
{
    while (*g != target) {
        double next = target > *g ? fmin(*g + increment, target) : fmax(*g - increment, target);
        double exx = (1.0 + next) / (1.0 + *g) - 1.0, eyy = (1.0 - next) / (1.0 - *g) - 1.0;
        assert_status(qf_mca_apply_strain(m, exx, eyy), QF_OK, qf_mca_last_error(m));
        *g = next;
    }
}

/* Two cycles of pure shear to +-4e-3 (about 3.6 times the strain of first yield, 1.1e-3 at
 * the 480 MPa grade) and back to 0, in increments of `increment`. */
static qf_mca_energy cyclic_shear(const char *plasticity, double increment)
{
    qf_mca_config c = block_config(plasticity);
    qf_mca *m = create(&c);
    double g = 0.0;
    for (int cycle = 0; cycle < 2; cycle++) {
        shear_to(m, &g, 4e-3, increment);
        shear_to(m, &g, -4e-3, increment);
    }
    shear_to(m, &g, 0.0, increment);
    qf_mca_energy e = energy_of(m);
    qf_mca_destroy(m);
    return e;
}

/*
 * What is exact: the perfect periodic packing stays homogeneous, so the forces vanish by
 * symmetry and nothing moves (kinetic energy 0); each return removes exactly the energy its
 * offsets take out of the stored energy (to round-off); between returns the stored energy is
 * an exact potential of the pair forces. What is not: the strain work is the virial integrated
 * by the trapezoidal rule along each affine increment, whose error is O(increment^2) per unit
 * work: 7.8e-11 of the input at increments of 5e-5, 3.1e-10 at 1e-4 (measured).
 */
static void assert_cyclic_shear_closes(const char *plasticity)
{
    qf_mca_energy fine = cyclic_shear(plasticity, 5e-5), coarse = cyclic_shear(plasticity, 1e-4);
    double relative = fine.residual / fine.input_work;
    print_message("# cyclic shear, plasticity = %s: input %.6g J, stored %.6g J, plastic %.6g J, "
                  "residual %.3g (relative %.3g; %.3g at twice the increment)\n",
                  plasticity, fine.input_work, fine.elastic, fine.plastic_work, fine.residual,
                  relative, coarse.residual / coarse.input_work);
    assert_true(fine.kinetic == 0.0 && fine.viscous_dissipation == 0.0);
    assert_true(fine.input_work == fine.strain_work && fine.drive_work == 0.0);
    /* The cycles are plastic: the hysteresis takes most of the input. */
    assert_true(fine.plastic_work > 0.5 * fine.input_work);
    assert_true(fabs(relative) < 1e-9);
    /* The residual is the quadrature's: twice the increment, about four times the residual. */
    double ratio = coarse.residual / fine.residual;
    assert_true(ratio > 3.0 && ratio < 5.0);
}

static void test_cyclic_shear_closes(void **state)
{
    (void)state;
    assert_cyclic_shear_closes("radial_return");
}

/* The same with the pairs' own plasticity (plasticity = pair): its plastic work is booked by
 * the pair update in the step's force stage, so the same exactness holds. */
static void test_cyclic_shear_closes_pair_plasticity(void **state)
{
    (void)state;
    assert_cyclic_shear_closes("pair");
}

/* One return, in uniaxial strain (the out-of-plane plastic strain takes part): the plastic
 * domain and an elastic twin take the same affine increments, so before the return the
 * plastic one is in the elastic twin's state, and the energy the return takes out is the
 * difference of the two stored energies. */
static void test_plastic_work_of_one_return(void **state)
{
    (void)state;
    qf_mca_config cp = block_config("radial_return"), ce = block_config("none");
    qf_mca *plastic = create(&cp), *elastic = create(&ce);
    const double strains[2] = {1e-3, 2e-3}; /* below first yield, then beyond it */
    for (int k = 0; k < 2; k++) {
        assert_status(qf_mca_apply_strain(plastic, strains[k], 0.0), QF_OK, "plastic block");
        assert_status(qf_mca_apply_strain(elastic, strains[k], 0.0), QF_OK, "elastic block");
        qf_mca_energy p = energy_of(plastic), e = energy_of(elastic);
        /* The same path to the trial state: the same strain work, to the bit. */
        assert_memory_equal(&p.strain_work, &e.strain_work, sizeof(double));
        if (k == 0) {
            assert_true(p.plastic_work == 0.0 && p.elastic == e.elastic);
            continue;
        }
        double drop = e.elastic - p.elastic;
        print_message("# one return: trial energy %.9g J, drop %.9g J, plastic work %.9g J, "
                      "difference %.3g J\n",
                      e.elastic, drop, p.plastic_work, p.plastic_work - drop);
        assert_true(drop > 0.1 * e.elastic); /* a real return, not round-off */
        /* Round-off: a few units in the last place of the energies subtracted. */
        assert_true(fabs(p.plastic_work - drop) <= 16 * 2.2e-16 * e.elastic);
    }
    qf_mca_destroy(plastic);
    qf_mca_destroy(elastic);
}

/* A run of the friction set-up: `side` x `side` automata at the default material with the
 * viscous forces, `plasticity`, the top driven at `velocity` (ramped up over a quarter of the
 * run) under the default load, started abruptly (the top falls onto the bodies and rings),
 * for `duration` at dt = `fraction` of the stability limit (here the viscous one). Returns the
 * ledger's residual relative to the input. */
typedef struct friction_run {
    int side;
    const char *plasticity;
    double velocity, duration;
} friction_run;

static double friction_residual(const friction_run *run, double fraction, qf_mca_energy *out)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_status(qf_mca_config_set_string(&c, "boundary", "friction"), QF_OK, c.last_error);
    assert_status(qf_mca_config_set_string(&c, "plasticity", run->plasticity), QF_OK,
                  c.last_error);
    c.columns = run->side;
    c.rows = run->side;
    c.velocity = run->velocity;
    c.ramp_time = 0.25 * run->duration;
    double elastic, viscous;
    assert_status(qf_mca_stable_dt(&c, &elastic, &viscous), QF_OK, "stable dt");
    c.dt = fraction * fmin(elastic, viscous);
    qf_mca *m = create(&c);
    assert_status(qf_mca_advance(m, run->duration), QF_OK, qf_mca_last_error(m));
    *out = energy_of(m);
    qf_observation o = {.struct_size = sizeof o};
    assert_status(qf_mca_observe(m, &o), QF_OK, qf_mca_last_error(m));
    /* The observation: the ledger per unit area of the x-z plane, L_x t_z (t_z = d). */
    double area = run->side * c.diameter * c.diameter;
    assert_true(fabs(o.input_work * area - out->input_work) <= 1e-14 * out->input_work);
    assert_true(fabs(o.dissipated_energy * area - out->dissipated_energy) <=
                1e-14 * out->dissipated_energy);
    assert_true(fabs(o.kinetic_energy * area - out->kinetic) <= 1e-14 * out->kinetic);
    assert_true(fabs(o.potential_energy * area - (out->elastic - out->start_energy)) <=
                1e-14 * out->elastic);
    qf_mca_destroy(m);
    return out->residual / out->input_work;
}

/* The residuals at `count` steps, each half the one before, from `fraction`. */
static void residuals(const friction_run *run, double fraction, int count, double *r,
                      qf_mca_energy *last)
{
    for (int k = 0; k < count; k++, fraction *= 0.5)
        r[k] = friction_residual(run, fraction, last);
}

/* Each residual over the next (dt halved) within [lo, hi]: 2^order. */
static void assert_ratios(const double *r, int count, double lo, double hi)
{
    for (int k = 0; k + 1 < count; k++) {
        double ratio = r[k] / r[k + 1];
        assert_true(ratio > lo && ratio < hi);
    }
}

/*
 * Elastic, under the load only (the contacts between the bodies stay the same ones): the
 * residual is velocity Verlet's, O(dt^2): halving dt quarters it. The viscous forces count
 * exactly what they take at the two half kicks around their evaluation (docs/physics-mca.md),
 * so they keep the order. Measured: 1.02e-6, 2.55e-7 and 6.4e-8 of the input at 0.4, 0.2 and
 * 0.1 of the limit (ratios 4.0 and 4.0). Bounds: ratios within [3.5, 4.5] (order 1.8 to 2.2);
 * the finest residual below 1.3e-7 (twice the measured one: the run is deterministic, the
 * margin is for changes of the set-up's defaults).
 */
static void test_loaded_friction_residual_is_verlets(void **state)
{
    (void)state;
    friction_run run = {.side = 12, .plasticity = "none", .velocity = 0.0, .duration = 2e-11};
    qf_mca_energy e;
    double r[3];
    residuals(&run, 0.4, 3, r, &e);
    print_message("# loaded friction set-up, 20 ps: input %.6g J (normal load), viscous %.3g J, "
                  "residual %.3g / %.3g / %.3g of the input at dt = 0.4 / 0.2 / 0.1 of the "
                  "limit\n",
                  e.input_work, e.viscous_dissipation, r[0], r[1], r[2]);
    assert_true(e.normal_work > 0.0 && e.drive_work == 0.0 && e.viscous_dissipation > 0.0);
    assert_ratios(r, 3, 3.5, 4.5);
    assert_true(fabs(r[2]) < 1.3e-7);
}

/*
 * With plasticity the residual is O(dt): the return at the end of each step splits the plastic
 * flow from the motion, and the kicks use the returned forces where the stored energy rose along
 * the trial path (a first-order splitting). Measured under the load only: -2.42e-4, -1.22e-4 and
 * -6.14e-5 at 0.4, 0.2 and 0.1 of the limit, ratios 1.98 and 1.99. Bounds: ratios within
 * [1.7, 2.3] (order 0.77 to 1.2).
 */
static void test_plastic_friction_residual_is_first_order(void **state)
{
    (void)state;
    friction_run run = {
        .side = 12, .plasticity = "radial_return", .velocity = 0.0, .duration = 2e-11};
    qf_mca_energy e;
    double r[3];
    residuals(&run, 0.4, 3, r, &e);
    print_message("# loaded plastic friction set-up, 20 ps: plastic work %.3g of the input, "
                  "residual %.3g / %.3g / %.3g\n",
                  e.plastic_work / e.input_work, r[0], r[1], r[2]);
    assert_true(e.plastic_work > 0.1 * e.input_work);
    assert_ratios(r, 3, 1.7, 2.3);
}

/*
 * Everything on and sliding (8 x 8, 20 m/s, plastic, viscous, rotating, 50 ps): the residual
 * has the return's O(dt) part and a part that does not fall with dt: when an automaton's count
 * of touching pairs changes, its volumetric strain theta = (2/N) sum eps jumps, and so does the
 * stored energy, with no force doing the work (in an elastic sliding run of 12 x 12 over 0.2 ns
 * this is 1.35 % of the input at any dt; an estimate of the jumps' energy, credited, leaves
 * 0.04-0.25 %).
 * Measured here: -5.5e-3 and -3.3e-3 of the input at 0.5 (the default) and 0.25 of the limit.
 * Bounds: below 1e-2 at the default step, and falling with dt by a factor within [1.3, 2.3]:
 * an input or dissipation term counted wrongly (half the drive work is 50 % of the input) or a
 * term that grows as dt falls would fail them.
 */
static void test_sliding_friction_residual_is_bounded(void **state)
{
    (void)state;
    friction_run run = {
        .side = 8, .plasticity = "radial_return", .velocity = 20.0, .duration = 5e-11};
    qf_mca_energy e;
    double r[2];
    residuals(&run, 0.5, 2, r, &e);
    print_message("# sliding friction set-up, everything on: input %.4g J (drive %.4g J), "
                  "viscous %.3g, plastic %.3g of it; residual %.3g / %.3g at 0.5 / 0.25\n",
                  e.input_work, e.drive_work, e.viscous_dissipation / e.input_work,
                  e.plastic_work / e.input_work, r[0], r[1]);
    assert_true(e.drive_work > 0.5 * e.input_work && e.viscous_dissipation > 0.0);
    assert_true(fabs(r[0]) < 1e-2);
    assert_ratios(r, 2, 1.3, 2.3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cyclic_shear_closes),
        cmocka_unit_test(test_cyclic_shear_closes_pair_plasticity),
        cmocka_unit_test(test_plastic_work_of_one_return),
        cmocka_unit_test(test_loaded_friction_residual_is_verlets),
        cmocka_unit_test(test_plastic_friction_residual_is_first_order),
        cmocka_unit_test(test_sliding_friction_residual_is_bounded),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
