/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The computed stability limit of velocity Verlet (docs/physics-mca.md §6): at 0.9x it is stable
 * over a long run, at 1.5x the run is reported as QF_ERR_UNSTABLE naming the step and the
 * automaton, the state of the start of the call comes back and no observable is NaN.
 * (The config refuses dt beyond the limit, so the 1.5x run sets the handle's step
 * directly through the testing seam.) Also: a lost automaton is QF_ERR_LOST.
 */
#include <math.h>
#include <string.h>

#include "mca/mca_testing.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca *block(double dt_factor, int viscous, int rotation)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    c.columns = 6;
    c.rows = 6;
    c.viscous_forces = viscous;
    c.rotation = rotation;
    c.velocity_noise = 2.0;
    double elastic;
    assert_status(qf_mca_stable_dt(&c, &elastic, NULL), QF_OK, "limit");
    c.dt = fmin(dt_factor, 1.0) * elastic;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    qf_mca_testing_set_dt(m, dt_factor * elastic);
    return m;
}

static void observables_finite(const qf_mca *m)
{
    qf_observation o = {.struct_size = sizeof o};
    assert_status(qf_mca_observe(m, &o), QF_OK, "observe");
    assert_true(isfinite(o.kinetic_energy) && isfinite(o.potential_energy));
    qf_mca_energy e = {.struct_size = sizeof e};
    qf_mca_energy_get(m, &e);
    assert_true(isfinite(e.kinetic) && isfinite(e.elastic));
}

static void check_limit(int rotation)
{
    qf_mca *m = block(0.9, 0, rotation);
    qf_mca_energy e = {.struct_size = sizeof e};
    qf_mca_energy_get(m, &e);
    double e0 = e.kinetic + e.elastic, emax = 0;
    for (int k = 0; k < 100; k++) {
        assert_status(qf_mca_step(m, 1000), QF_OK, qf_mca_last_error(m));
        qf_mca_energy_get(m, &e);
        emax = fmax(emax, (e.kinetic + e.elastic) / e0);
    }
    /* Stable Verlet keeps the energy bounded but, at omega h = 0.9 x 2, far from E0: the
     * measured energy of a mode at omega h = x swings by up to 1/(1 - x^2/4) = 5.26 (its
     * kinetic part is that of the half-step velocities' shadow). */
    qf_mca_stats st = {.struct_size = sizeof st};
    qf_mca_stats_get(m, &st);
    print_message("# rotation %d: 0.9 x limit (%.4g s), 1e5 steps: max E/E0 = %.4f\n", rotation,
                  st.stable_dt, emax);
    assert_true(emax < 1.0 / (1.0 - 0.81));
    observables_finite(m);
    qf_mca_destroy(m);

    m = block(1.5, 0, rotation);
    uint64_t h0, h1;
    qf_mca_state_hash(m, &h0);
    qf_status s = qf_mca_step(m, 100000);
    print_message("# rotation %d: 1.5 x limit: %s\n", rotation, qf_mca_last_error(m));
    assert_status(s, QF_ERR_UNSTABLE, "1.5 x limit");
    assert_non_null(strstr(qf_mca_last_error(m), "step"));
    assert_non_null(strstr(qf_mca_last_error(m), "automaton"));
    qf_mca_state_hash(m, &h1);
    assert_true(h0 == h1);
    observables_finite(m);
    qf_mca_destroy(m);
}

static void test_limit_with_rotation(void **state)
{
    (void)state;
    check_limit(1);
}

static void test_limit_without_rotation(void **state)
{
    (void)state;
    check_limit(0);
}

static void test_lost_automaton(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 6;
    c.rows = 6;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_step(m, 3), QF_OK, "steps");
    uint64_t h0, h1;
    qf_mca_state_hash(m, &h0);
    /* Teleport one automaton of the lower body below the base (bonds never break in part 1,
     * so only a poke can do this): the first step finds it outside. */
    qf_mca_testing_array(m, QF_MCA_TESTING_Y)[2 * 6 + 3] = -5 * qf_mca_testing_coeffs(m).d;
    qf_mca_testing_moved(m);
    qf_mca_testing_forces(m); /* make the pair state consistent with the poke */
    qf_mca_state_hash(m, &h0);
    qf_status s = qf_mca_step(m, 1000);
    assert_status(s, QF_ERR_LOST, qf_mca_last_error(m));
    assert_non_null(strstr(qf_mca_last_error(m), "automaton 15"));
    qf_mca_state_hash(m, &h1);
    assert_true(h0 == h1);
    qf_mca_destroy(m);
}

/* Friction set-up at d = 2.5 nm, where the viscosity sets the step: the automatic step
 * runs a sliding start-up without trouble. */
static void test_friction_viscous_limited(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 10;
    c.rows = 10;
    c.ramp_time = 1e-11;
    double elastic, viscous;
    qf_mca_stable_dt(&c, &elastic, &viscous);
    c.dt = 0.9 * viscous;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_step(m, 20000), QF_OK, qf_mca_last_error(m));
    observables_finite(m);
    qf_observation o = {.struct_size = sizeof o};
    qf_mca_observe(m, &o);
    print_message("# friction, 0.9 x viscous limit %.4g s: t = %.3g s, mu = %.4g, v = %g\n",
                  viscous, o.time, o.friction_coefficient, o.sliding_velocity);
    assert_true(isfinite(o.friction_coefficient));
    qf_mca_destroy(m);
    /* The viscous limit is a Gershgorin bound: the measured threshold of this set-up is
     * 1.4-1.5x (2.5 nm) and 1.2-1.3x (1 nm); at 2x it must be reported. */
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    qf_mca_testing_set_dt(m, 2.0 * viscous);
    assert_status(qf_mca_step(m, 20000), QF_ERR_UNSTABLE, "2 x viscous limit");
    observables_finite(m);
    qf_mca_destroy(m);
}

/* The paper's range: d = 2.5 and 10 nm, V0 = 1 and 10 m/s, Fig. 2 pressure, automatic step;
 * a start-up over 2000 steps stays finite with the top sliding at V0. */
static void test_paper_range(void **state)
{
    (void)state;
    double ds[] = {2.5e-9, 10e-9}, vs[] = {1.0, 10.0};
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            qf_mca_config c;
            qf_mca_config_init(&c);
            c.columns = 8;
            c.rows = 8;
            c.diameter = ds[a];
            c.velocity = vs[b];
            c.ramp_time = 0;
            qf_mca *m = NULL;
            char msg[QF_ERROR_MESSAGE_SIZE];
            assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
            assert_status(qf_mca_step(m, 2000), QF_OK, qf_mca_last_error(m));
            observables_finite(m);
            qf_observation o = {.struct_size = sizeof o};
            qf_mca_observe(m, &o);
            print_message("# d = %g m, V0 = %g m/s: dt = %.3g s, t = %.3g s, mu = %.4g\n", ds[a],
                          vs[b], qf_mca_testing_info(m).dt, o.time, o.friction_coefficient);
            assert_true(isfinite(o.friction_coefficient));
            assert_close(o.sliding_velocity, vs[b], 0, 0);
            qf_mca_destroy(m);
        }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_limit_with_rotation),
        cmocka_unit_test(test_limit_without_rotation),
        cmocka_unit_test(test_lost_automaton),
        cmocka_unit_test(test_friction_viscous_limited),
        cmocka_unit_test(test_paper_range),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
