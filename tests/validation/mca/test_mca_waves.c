/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * M3 (docs/physics-mca.md §3): P- and S-pulse arrival across a periodic block. A Gaussian velocity
 * pulse (width 6 row pitches, plane in x) splits into two halves travelling at the wave speed;
 * the peak of the row-averaged velocity 80 rows away arrives after 80 pitch / c. Expected
 * c_p = sqrt((lambda + 2G)/rho) = 5962.6 m/s (vy pulse) and c_s = sqrt(G/rho) = 3187.1 m/s
 * (vx pulse, rotations free), within 3 %. Measured 0.7 % (P) and 0.16 % (S) slow at this
 * width, falling to 0.19 % and 0.04 % at twice the width: lattice dispersion, ~ 1/width^2.
 */
#include <math.h>
#include <stdlib.h>

#include "mca/mca_testing.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define ROWS 240
#define DIST 80

static double arrival_speed(int component)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    c.columns = 4;
    c.rows = ROWS;
    c.viscous_forces = 0;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    double pitch = qf_mca_testing_coeffs(m).d * sqrt(3.0) / 2.0, w = 6.0 * pitch, y0 = 40.0 * pitch;
    size_t n = qf_mca_testing_info(m).automata;
    const double *y = qf_mca_testing_array(m, QF_MCA_TESTING_Y);
    double *vx = qf_mca_testing_array(m, QF_MCA_TESTING_VX);
    double *vy = qf_mca_testing_array(m, QF_MCA_TESTING_VY);
    for (size_t i = 0; i < n; i++) {
        double g = exp(-0.5 * pow((y[i] - y0) / w, 2));
        if (component == 0)
            vy[i] = 1.0 * g;
        else
            vx[i] = 1.0 * g;
    }
    qf_mca_testing_moved(m);
    double *row = malloc(n * sizeof *row);
    size_t count;
    assert_status(qf_mca_copy_array(m, QF_MCA_ORIGIN_ROWS, row, n, &count), QF_OK, "rows");
    double profile[ROWS], t[3] = {0}, v[3] = {-1, -1, -1};
    int target = 40 + DIST, done = 0;
    /* Track the moving pulse's component at the target row: vy for P, vx for S. */
    for (int step = 0; step < 4000 && !done; step++) {
        assert_status(qf_mca_step(m, 1), QF_OK, qf_mca_last_error(m));
        double val;
        if (component == 1) {
            assert_status(qf_mca_copy_array(m, QF_MCA_VELOCITY_PROFILE, profile, ROWS, &count),
                          QF_OK, "profile");
            val = profile[target];
        } else {
            val = 0;
            for (size_t i = 0; i < n; i++)
                if (row[i] == target)
                    val += vy[i] / (double)c.columns;
        }
        t[0] = t[1], v[0] = v[1];
        t[1] = t[2], v[1] = v[2];
        qf_observation o = {.struct_size = sizeof o};
        assert_status(qf_mca_observe(m, &o), QF_OK, "observe");
        t[2] = o.time, v[2] = val;
        if (v[1] > 0.1 && v[1] >= v[0] && v[1] > v[2])
            done = 1;
    }
    assert_true(done);
    /* Parabola through the three samples around the peak. */
    double h = t[2] - t[1];
    double denom = v[0] - 2 * v[1] + v[2];
    double tpeak = t[1] + 0.5 * h * (v[0] - v[2]) / denom;
    free(row);
    qf_mca_destroy(m);
    return DIST * pitch / tpeak;
}

static void test_m3_wave_speeds(void **state)
{
    (void)state;
    double E = 206e9, nu = 0.3, rho = 7800;
    double G = E / (2 * (1 + nu)), lam = E * nu / ((1 + nu) * (1 - 2 * nu));
    double cp = arrival_speed(0), cs = arrival_speed(1);
    print_message("# M3: c_p = %.6g m/s (expected %.6g), c_s = %.6g m/s (expected %.6g)\n", cp,
                  sqrt((lam + 2 * G) / rho), cs, sqrt(G / rho));
    assert_close(cp, sqrt((lam + 2 * G) / rho), 0, 0.03);
    assert_close(cs, sqrt(G / rho), 0, 0.03);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_m3_wave_speeds),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
