/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Dynamics of the MCA domain (docs/physics-mca.md, docs/mca.md):
 * M5 energy and momentum of a free periodic elastic block (eta = 0, no switching) under
 *    velocity Verlet over 1e5 steps;
 * M8 viscous traction between two unlinked rows sheared at dv;
 * M9 similarity: d, box, dt, t and eta all x2 give the same trajectories (bit-identical:
 *    every scaling is by a power of two);
 * threads: two domains stepped in two threads hash as when stepped one after the other.
 */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "mca/mca_testing.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca *create(qf_mca_config *c)
{
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

static void test_m5_energy_momentum(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    c.columns = 6;
    c.rows = 6;
    c.viscous_forces = 0;
    c.velocity_noise = 5.0; /* thermal-like motion, strains ~1e-3 */
    qf_mca *m = create(&c);
    qf_mca_energy e = {.struct_size = sizeof e};
    qf_mca_energy_get(m, &e);
    double e0 = e.kinetic + e.elastic, pscale = 0, mass = qf_mca_testing_coeffs(m).m;
    const double *vx = qf_mca_testing_array(m, QF_MCA_TESTING_VX);
    const double *vy = qf_mca_testing_array(m, QF_MCA_TESTING_VY);
    for (size_t i = 0; i < qf_mca_testing_info(m).automata; i++)
        pscale += mass * (fabs(vx[i]) + fabs(vy[i]));
    /* Drift = change of the energy averaged over the first and the last 1e4 steps: Verlet's
     * bounded O((omega h)^2) swing of the measured energy averages out, a secular drift of a
     * non-conservative force law does not. */
    double worst = 0, pworst = 0, emin_k = HUGE_VAL, first = 0, last = 0;
    int samples = 10000, window = 1000;
    for (int k = 0; k < samples; k++) {
        assert_status(qf_mca_step(m, 10), QF_OK, qf_mca_last_error(m));
        qf_mca_energy_get(m, &e);
        double et = e.kinetic + e.elastic;
        worst = fmax(worst, fabs(et - e0) / e0);
        if (k < window)
            first += et / window;
        if (k >= samples - window)
            last += et / window;
        pworst = fmax(pworst, fmax(fabs(e.momentum_x), fabs(e.momentum_y)) / pscale);
        emin_k = fmin(emin_k, e.kinetic / e0);
    }
    double drift = fabs(last - first) / first;
    qf_mca_stats st = {.struct_size = sizeof st};
    qf_mca_stats_get(m, &st);
    print_message("# M5: 1e5 steps, dt = %.4g s (limit %.4g s): drift of the windowed mean "
                  "%.3g, max instantaneous |E - E0|/E0 %.3g, max |P|/sum m|v| = %.3g\n",
                  st.dt, st.stable_dt, drift, worst, pworst);
    assert_true(drift < 1e-4);
    assert_true(pworst < 1e-12);
    assert_true(emin_k > 0.05); /* the energy really moves between kinetic and elastic */
    qf_mca_destroy(m);
}

static void test_m8_viscous_traction(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 8;
    c.rows = 4; /* base, lower row 1, upper row 2, top */
    qf_mca *m = create(&c);
    size_t nc = 8;
    mca_coeffs co = qf_mca_testing_coeffs(m);
    double dv = 5.0, d = co.d, eta = co.eta;
    size_t n = qf_mca_testing_info(m).automata, count;
    double *y = qf_mca_testing_array(m, QF_MCA_TESTING_Y);
    double *vx = qf_mca_testing_array(m, QF_MCA_TESTING_VX);
    double *vy = qf_mca_testing_array(m, QF_MCA_TESTING_VY);
    double *om = qf_mca_testing_array(m, QF_MCA_TESTING_OMEGA);
    double row[8 * 4];
    assert_status(qf_mca_copy_array(m, QF_MCA_ORIGIN_ROWS, row, 8 * 4, &count), QF_OK, "rows");
    /* Close the interface by a hair so that the unlinked pairs touch; shear at dv. */
    for (size_t i = 0; i < n; i++) {
        vx[i] = vy[i] = om[i] = 0;
        if (row[i] == 2) {
            y[i] -= 1e-9 * d;
            vx[i] = dv;
        }
    }
    qf_mca_testing_moved(m);
    qf_mca_testing_forces(m);
    double fx = 0;
    size_t ncontacts;
    const mca_contact *contacts = qf_mca_testing_contacts(m, &ncontacts);
    for (size_t k = 0; k < ncontacts; k++) {
        const mca_contact *p = &contacts[k];
        assert_true(p->active);
        /* Per pair the viscous stress on the contact face is eta dv / r along dv; its
         * tangential part, reported as the pair's tau, is eta dv |n_y| / r. */
        assert_close(fabs(p->tau), eta * dv * fabs(p->ny) / p->r, 0, 1e-12);
    }
    const double *f_x = qf_mca_testing_array(m, QF_MCA_TESTING_FX);
    for (size_t i = 2 * nc; i < 3 * nc; i++)
        fx += f_x[i];
    double area = qf_mca_testing_info(m).lx * co.tz;
    double traction = -fx / area;
    double pitch = d * sqrt(3.0) / 2.0;
    print_message("# M8: traction %.6g Pa; eta dv/r0 = %.6g Pa; eta dv/row pitch = %.6g Pa "
                  "(ratio to eta dv/r0: %.6f)\n",
                  traction, eta * dv / d, eta * dv / pitch, traction / (eta * dv / d));
    assert_int_equal(ncontacts, 2 * nc);
    /* The pair law of §1.7 with S = t_z d/sqrt(3) and two contacts per automaton transmits
     * 2 eta S dv / (r L t_z) = eta dv / (d sqrt(3)/2): the Newtonian traction of a velocity jump
     * dv over one row pitch, i.e. (2/sqrt 3) eta dv/r0 (docs/mca.md). */
    assert_close(traction, eta * dv / pitch, 0, 0.01);
    qf_mca_destroy(m);
}

static void run_similar(double scale, double *pos, double *vel, double *mu, size_t n)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 6;
    c.rows = 8;
    c.diameter = 2.5e-9 * scale;
    c.viscosity = 0.41 * scale;
    c.dt = 1e-14 * scale;
    c.ramp_time = 2e-12 * scale;
    c.velocity_noise = 2.0;
    qf_mca *m = create(&c);
    assert_status(qf_mca_advance(m, 3000 * 1e-14 * scale), QF_OK, qf_mca_last_error(m));
    size_t count;
    assert_status(qf_mca_copy_array(m, QF_MCA_POSITIONS, pos, n, &count), QF_OK, "pos");
    assert_status(qf_mca_copy_array(m, QF_MCA_VELOCITIES, vel, n, &count), QF_OK, "vel");
    qf_observation o = {.struct_size = sizeof o};
    qf_mca_observe(m, &o);
    *mu = o.friction_coefficient;
    qf_mca_stats st = {.struct_size = sizeof st};
    qf_mca_stats_get(m, &st);
    assert_true(st.contacts > 0); /* the unlinked interface is in contact: viscosity acts */
    qf_mca_destroy(m);
}

static void test_m9_similarity(void **state)
{
    (void)state;
    size_t n = 2 * 48;
    double p1[96], v1[96], p2[96], v2[96], mu1, mu2;
    run_similar(1.0, p1, v1, &mu1, n);
    run_similar(2.0, p2, v2, &mu2, n);
    double dp = 0, dv = 0;
    for (size_t k = 0; k < n; k++) {
        dp = fmax(dp, fabs(p2[k] - 2.0 * p1[k]) / (2.0 * 2.5e-9));
        dv = fmax(dv, fabs(v2[k] - v1[k]));
    }
    print_message("# M9: max |x2 - 2 x1|/d = %.3g, max |v2 - v1| = %.3g m/s, mu %.17g / %.17g\n",
                  dp, dv, mu1, mu2);
    assert_true(dp == 0 && dv == 0);
    assert_true(mu1 == mu2);
    assert_true(mu1 != 0);
}

typedef struct job {
    qf_mca_config cfg;
    uint64_t hash;
    qf_status status;
} job;

static void *run_job(void *arg)
{
    job *j = arg;
    qf_mca *m = NULL;
    j->status = qf_mca_create(&j->cfg, &m, NULL, 0);
    if (j->status == QF_OK) {
        j->status = qf_mca_step(m, 2000);
        qf_mca_state_hash(m, &j->hash);
        qf_mca_destroy(m);
    }
    return NULL;
}

static void test_threads(void **state)
{
    (void)state;
    job jobs[2];
    for (int k = 0; k < 2; k++) {
        qf_mca_config_init(&jobs[k].cfg);
        jobs[k].cfg.columns = 10;
        jobs[k].cfg.rows = 10;
        jobs[k].cfg.velocity_noise = 3.0;
        jobs[k].cfg.seed = 7 + k;
    }
    job seq[2] = {jobs[0], jobs[1]};
    run_job(&seq[0]);
    run_job(&seq[1]);
    pthread_t t[2];
    for (int k = 0; k < 2; k++)
        assert_int_equal(pthread_create(&t[k], NULL, run_job, &jobs[k]), 0);
    for (int k = 0; k < 2; k++)
        pthread_join(t[k], NULL);
    for (int k = 0; k < 2; k++) {
        assert_status(jobs[k].status, QF_OK, "threaded run");
        assert_true(jobs[k].hash == seq[k].hash);
    }
    assert_true(seq[0].hash != seq[1].hash);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_m5_energy_momentum),
        cmocka_unit_test(test_m8_viscous_traction),
        cmocka_unit_test(test_m9_similarity),
        cmocka_unit_test(test_threads),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
