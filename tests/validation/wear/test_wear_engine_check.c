/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Engine check of docs/physics-wear.md §5-§7: the liner of a passenger-car engine.
 *
 * Every input (SI):
 *   stroke S = 0.086 m, rod length l = 0.14333 m (lambda = r/l = 0.3, r = S/2),
 *   3000 rpm, four-stroke, firing TDC at crank angle 0;
 *   grey-iron liner yield stress sigma_y = 250 MPa (contact fraction c = P/sigma_y);
 *   quasi-fluid layer h = 20 nm (also 40 and 70 nm; the measured range is 10-70 nm);
 *   ring tension pressure 0.25 MPa; gas pressure behind the top ring: built-in gaussian,
 *   peak 6 MPa at 15 deg after firing TDC, standard deviation 25 deg;
 *   L = b = 0.4 mm, the loaded contact band of a barrel-faced top ring (0.3-0.5 mm; the ring's
 *   axial height, 1.5 mm, is not in contact across its whole face). The meaning of L: the
 *   length of the real friction zone along the sliding direction, which a particle must cross
 *   to leave it. For the ring that is its contact band b; a point of the liner is in the zone
 *   only while the band passes.
 *   Boundary contact: boundary_fraction = 0.5 of the load in solid contact at speeds well
 *   above film_velocity = 2 m/s, rising to 1 as the film collapses near the reversals.
 *
 * Expected: the mean liner wear rate (over the band swept by the ring face) lies in
 * 0.1-10 nm/h (good serial engines ~0.2 nm/h, older ones several nm/h); it scales as h^2;
 * the profile along the stroke peaks at the reversals: its maximum lies within b of the TDC
 * position, and near BDC it rises above the mid-stroke plateau to a local peak.
 */
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define DEG (3.14159265358979323846 / 180)

static qf_wear_config engine_inputs(double h)
{
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear_config_set(&cfg, "stroke", 0.086);
    qf_wear_config_set(&cfg, "rod_length", 0.043 / 0.3);
    qf_wear_config_set(&cfg, "rpm", 3000);
    qf_wear_config_set_string(&cfg, "cycle", "four_stroke");
    qf_wear_config_set(&cfg, "yield_stress", 250e6);
    qf_wear_config_set(&cfg, "layer_depth", h);
    qf_wear_config_set(&cfg, "ring_pressure", 0.25e6);
    qf_wear_config_set(&cfg, "gas_pressure_peak", 6e6);
    qf_wear_config_set(&cfg, "gas_peak_angle", 15 * DEG);
    qf_wear_config_set(&cfg, "gas_peak_width", 25 * DEG);
    qf_wear_config_set(&cfg, "ring_width", 0.4e-3);
    qf_wear_config_set(&cfg, "boundary_fraction", 0.5);
    qf_wear_config_set(&cfg, "film_velocity", 2.0);
    assert_int_equal(qf_wear_config_validate(&cfg), QF_OK);
    return cfg;
}

static void test_liner_wear_rate(void **state)
{
    (void)state;
    const double hs[] = {10e-9, 20e-9, 40e-9, 70e-9};
    double base = 0;
    for (int k = 0; k < 4; k++) {
        qf_wear_config cfg = engine_inputs(hs[k]);
        qf_wear *w = NULL;
        char msg[QF_ERROR_MESSAGE_SIZE];
        assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
        qf_wear_engine_result r = {.struct_size = sizeof r};
        assert_int_equal(qf_wear_engine(w, &r), QF_OK);
        print_message("h = %.0f nm: mean liner wear %.4f nm/h, ring face %.3f nm/h, mid stroke "
                      "%.4f nm/h, TDC peak %.4f nm/h, BDC peak %.4f nm/h, mean P %.3g Pa\n",
                      hs[k] * 1e9, r.mean_liner_wear_nm_per_hour,
                      r.mean_ring_wear_velocity * 3.6e12, r.mid_stroke_wear_velocity * 3.6e12,
                      r.reversal_wear_velocity_tdc * 3.6e12,
                      r.reversal_wear_velocity_bdc * 3.6e12, r.mean_pressure);
        assert_true(r.mean_liner_wear_nm_per_hour >= 0.1);
        assert_true(r.mean_liner_wear_nm_per_hour <= 10);
        assert_close(r.mean_liner_wear_nm_per_hour, r.mean_liner_wear_velocity * 3.6e12, 0,
                     1e-12);
        if (k == 0)
            base = r.mean_liner_wear_velocity;
        else /* h is given, so the rate goes as h^2 */
            assert_close(r.mean_liner_wear_velocity, base * pow(hs[k] / hs[0], 2), 0, 1e-9);
        /* the ring, always in the zone, wears far faster than the liner (dwell time) */
        assert_true(r.mean_ring_wear_velocity > 10 * r.mean_liner_wear_velocity);
        qf_wear_destroy(w);
    }
}

static void test_profile_peaks_at_reversals(void **state)
{
    (void)state;
    qf_wear_config cfg = engine_inputs(20e-9);
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
    qf_wear_engine_result r = {.struct_size = sizeof r};
    assert_int_equal(qf_wear_engine(w, &r), QF_OK);
    size_t n;
    double y[401], z[401];
    assert_int_equal(qf_wear_engine_profile(w, y, z, 401, &n), QF_OK);
    const double S = 0.086, b = 0.4e-3;
    /* global maximum within b of the TDC position */
    assert_true(r.max_wear_position >= -0.5 * b && r.max_wear_position <= b);
    assert_close(r.max_liner_wear_velocity, r.reversal_wear_velocity_tdc, 0, 0);
    /* BDC: a local peak above everything between mid stroke and S - 2b */
    double plateau = 0, bdc = 0, bdc_at = 0;
    for (size_t i = 0; i < n; i++) {
        if (y[i] >= 0.5 * S && y[i] <= S - 2 * b && z[i] > plateau)
            plateau = z[i];
        if (y[i] >= S - b && z[i] > bdc) {
            bdc = z[i];
            bdc_at = y[i];
        }
    }
    print_message("TDC peak %.4f nm/h at %.3f mm, BDC peak %.4f nm/h at %.3f mm, plateau "
                  "%.4f nm/h\n",
                  r.max_liner_wear_velocity * 3.6e12, r.max_wear_position * 1e3, bdc * 3.6e12,
                  bdc_at * 1e3, plateau * 3.6e12);
    assert_true(bdc > 1.1 * plateau);
    assert_true(bdc_at >= S - b && bdc_at <= S);
    assert_true(r.reversal_wear_velocity_tdc > 3 * r.mid_stroke_wear_velocity);
    /* the reversal points themselves: v = 0, the ring wears nothing there (no sliding) */
    qf_wear_engine_point p = {.struct_size = sizeof p};
    assert_int_equal(qf_wear_engine_at(w, 0.0, &p), QF_OK);
    assert_close(p.ring_wear_velocity, 0, 1e-30, 0);
    assert_close(p.boundary_fraction, 1.0, 0, 1e-12);
    qf_wear_destroy(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_liner_wear_rate),
        cmocka_unit_test(test_profile_peaks_at_reversals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
