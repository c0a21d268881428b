/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Engine kinematics and the duty-cycle integral, unit level:
 *  - slider crank (docs/physics-wear.md §5): S = 86 mm, 3000 rpm, lambda = 0.3 give c_m = 2 S n =
 *    8.6 m/s and v_max = 14.1 m/s near A = 75 deg; x(0) = 0, x(pi) = S, v = 0 at both;
 *  - the per-pass law of §9.1: with constant pressure and boundary share, mid stroke loses
 *    c h^2 / b per pass, two passes per revolution, whatever the speed;
 *  - the host's gas table is checked before gsl_interp sees it (GSL's aborting handler is in
 *    place) and interpolated linearly.
 */
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define PI 3.14159265358979323846

static qf_wear *make(qf_wear_config *cfg)
{
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_status s = qf_wear_create(cfg, &w, msg, sizeof msg);
    assert_status(s, QF_OK, msg);
    return w;
}

static void test_kinematics(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg); /* S = 86 mm, l = 143.3 mm (lambda = 0.3), 3000 rpm */
    qf_wear *w = make(&cfg);
    qf_wear_engine_point p = {.struct_size = sizeof p};
    assert_int_equal(qf_wear_engine_at(w, 0.0, &p), QF_OK);
    assert_close(p.position, 0, 1e-15, 0);
    assert_close(p.velocity, 0, 1e-12, 0);
    assert_int_equal(qf_wear_engine_at(w, PI, &p), QF_OK);
    assert_close(p.position, 0.086, 0, 1e-12);
    assert_close(p.velocity, 0, 1e-9, 0);
    /* the approximate form r w (sin A + lambda/2 sin 2A) of docs/physics-wear.md §5 to O(lambda^3) */
    double r = 0.043, om = 2 * PI * 50, lam = 0.3;
    for (double a = 0.1; a < 2 * PI; a += 0.37) {
        assert_int_equal(qf_wear_engine_at(w, a, &p), QF_OK);
        double approx = r * om * (sin(a) + 0.5 * lam * sin(2 * a));
        assert_close(p.velocity, approx, 0.02 * r * om, 0);
    }
    qf_wear_engine_result res = {.struct_size = sizeof res};
    assert_int_equal(qf_wear_engine(w, &res), QF_OK);
    assert_close(res.mean_piston_speed, 8.6, 0, 1e-12);
    assert_close(res.rod_ratio, 0.3, 0, 1e-12);
    assert_close(res.max_piston_speed, 14.1, 0.05, 0);
    assert_close(res.max_speed_angle * 180 / PI, 75, 2.0, 0);
    assert_int_equal(qf_wear_engine_at(w, NAN, &p), QF_ERR_OUT_OF_RANGE);
    qf_wear_destroy(w);
}

static void test_per_pass_law(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    /* constant P = 1 MPa (no gas), phi = 1 (boundary contact everywhere), h = 20 nm, b = 1.5 mm */
    qf_wear_config_set(&cfg, "ring_pressure", 1e6);
    qf_wear_config_set(&cfg, "gas_pressure_peak", 0);
    qf_wear_config_set(&cfg, "boundary_fraction", 1);
    qf_wear_config_set(&cfg, "film_velocity", 0);
    qf_wear_config_set(&cfg, "ring_width", 1.5e-3); /* the worked example of docs/physics-wear.md §6 */
    qf_wear_config_set(&cfg, "yield_stress", 250e6); /* its grey-iron liner */
    const double rpms[] = {1500, 3000, 6000};
    for (int k = 0; k < 3; k++) {
        qf_wear_config_set(&cfg, "rpm", rpms[k]);
        qf_wear *w = make(&cfg);
        qf_wear_engine_result res = {.struct_size = sizeof res};
        assert_int_equal(qf_wear_engine(w, &res), QF_OK);
        double dz = (1e6 / 250e6) * 20e-9 * 20e-9 / 1.5e-3; /* 1.07e-15 m per pass */
        assert_close(res.mid_stroke_wear_per_pass, dz, 0, 1e-4);
        assert_close(res.mid_stroke_wear_velocity, 2 * rpms[k] / 60 * dz, 0, 1e-4);
        if (k == 1) /* docs/physics-wear.md §6: 0.38 nm/h at 3000 rpm */
            assert_close(res.mid_stroke_wear_velocity * 1e9 * 3600, 0.38, 0.01, 0);
        /* the ring face wears at the time average of |v| c (h/b)^2 = c_m c (h/b)^2 */
        double ring = 2 * 0.086 * rpms[k] / 60 * (1e6 / 250e6) * pow(20e-9 / 1.5e-3, 2);
        assert_close(res.mean_ring_wear_velocity, ring, 0, 1e-4);
        /* worn volume: the liner takes what the ring face carries out over its width:
         * integral of the profile dy = b * mean ring wear rate */
        size_t n;
        assert_int_equal(qf_wear_engine_profile(w, NULL, NULL, 0, &n), QF_OK);
        assert_int_equal(n, 401);
        double y[401], z[401];
        assert_int_equal(qf_wear_engine_profile(w, y, z, 10, &n), QF_ERR_BUFFER_TOO_SMALL);
        assert_int_equal(qf_wear_engine_profile(w, y, z, 401, &n), QF_OK);
        double integral = 0;
        for (size_t i = 1; i < n; i++)
            integral += 0.5 * (z[i] + z[i - 1]) * (y[i] - y[i - 1]);
        assert_close(integral, 1.5e-3 * res.mean_ring_wear_velocity, 0, 2e-3);
        /* with everything constant the reversal bands see half the path: less wear */
        assert_true(res.reversal_wear_velocity_bdc <= res.mid_stroke_wear_velocity * 1.0001);
        qf_wear_destroy(w);
    }
}

static void test_pressure_table(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear *w = make(&cfg);
    double a[] = {0, PI, 2 * PI, 3 * PI, 4 * PI};
    double p[] = {4e6, 1e6, 0, 0, 4e6};
    assert_int_equal(qf_wear_set_pressure_table(w, a, p, 5), QF_OK);
    qf_wear_engine_point pt = {.struct_size = sizeof pt};
    assert_int_equal(qf_wear_engine_at(w, 0.5 * PI, &pt), QF_OK);
    assert_close(pt.gas_pressure, 2.5e6, 0, 1e-12);
    assert_close(pt.pressure, cfg.ring_pressure + 2.5e6, 0, 1e-12);
    assert_close(pt.contact_fraction, (cfg.ring_pressure + 2.5e6) / cfg.yield_stress, 0, 1e-12);
    assert_int_equal(qf_wear_engine_at(w, 4 * PI + 0.5 * PI, &pt), QF_OK); /* wraps */
    assert_close(pt.gas_pressure, 2.5e6, 0, 1e-9);
    assert_int_equal(qf_wear_engine_at(w, -3.5 * PI, &pt), QF_OK);
    assert_close(pt.gas_pressure, 2.5e6, 0, 1e-9);

    /* bad tables: each refused with a message, the old table kept */
    double a_dup[] = {0, PI, PI, 3 * PI, 4 * PI};
    double a_down[] = {0, 2 * PI, PI, 3 * PI, 4 * PI};
    double a_short[] = {0, PI, 2 * PI, 3 * PI, 3.5 * PI};
    double a_nan[] = {0, NAN, 2 * PI, 3 * PI, 4 * PI};
    double p_neg[] = {4e6, -1, 0, 0, 4e6};
    double p_inf[] = {4e6, HUGE_VAL, 0, 0, 4e6};
    double p_big[] = {4e6, 500e6, 0, 0, 4e6};
    struct {
        const double *a, *p;
        size_t n;
        const char *named;
    } bad[] = {
        {a_dup, p, 5, "strictly increasing"}, {a_down, p, 5, "strictly increasing"},
        {a_short, p, 5, "span"},              {a_nan, p, 5, "finite"},
        {a, p_neg, 5, "gas_pressure[1]"},     {a, p_inf, 5, "gas_pressure[1]"},
        {a, p_big, 5, "yield_stress"},        {a, p, 1, "at least 2"},
        {NULL, p, 5, "NULL"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        qf_status s = qf_wear_set_pressure_table(w, bad[i].a, bad[i].p, bad[i].n);
        assert_true(s < 0);
        if (strstr(qf_wear_last_error(w), bad[i].named) == NULL)
            fail_msg("case %zu: '%s' lacks '%s'", i, qf_wear_last_error(w), bad[i].named);
        assert_int_equal(qf_wear_engine_at(w, 0.5 * PI, &pt), QF_OK);
        assert_close(pt.gas_pressure, 2.5e6, 0, 1e-12);
    }
    /* back to the built-in trace: its peak at gas_peak_angle */
    assert_int_equal(qf_wear_set_pressure_table(w, NULL, NULL, 0), QF_OK);
    assert_int_equal(qf_wear_engine_at(w, cfg.gas_peak_angle, &pt), QF_OK);
    assert_close(pt.gas_pressure, cfg.gas_pressure_peak, 0, 1e-3);
    assert_int_equal(qf_wear_engine_at(w, 2 * PI + cfg.gas_peak_angle, &pt), QF_OK);
    assert_true(pt.gas_pressure < 1e-6 * cfg.gas_pressure_peak); /* no firing at gas-exchange TDC */
    qf_wear_destroy(w);
}

/* Two-stroke tables span 2 pi; eq. (1) makes the reversals the least worn (h ~ |v| -> 0). */
static void test_two_stroke_and_eq1(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear_config_set_string(&cfg, "cycle", "two_stroke");
    qf_wear *w = make(&cfg);
    double a2[] = {0, PI, 2 * PI}, a4[] = {0, 2 * PI, 4 * PI}, p[] = {1e6, 0, 1e6};
    assert_int_equal(qf_wear_set_pressure_table(w, a4, p, 3), QF_ERR_FORMAT);
    assert_non_null(strstr(qf_wear_last_error(w), "two_stroke"));
    assert_int_equal(qf_wear_set_pressure_table(w, a2, p, 3), QF_OK);
    qf_wear_engine_point pt = {.struct_size = sizeof pt};
    assert_int_equal(qf_wear_engine_at(w, 2 * PI + 0.5 * PI, &pt), QF_OK);
    assert_close(pt.gas_pressure, 0.5e6, 0, 1e-9);
    qf_wear_engine_result r = {.struct_size = sizeof r};
    assert_int_equal(qf_wear_engine(w, &r), QF_OK);
    qf_wear_destroy(w);

    qf_wear_config_init(&cfg);
    qf_wear_config_set_string(&cfg, "layer_depth_source", "eq1");
    qf_wear_config_set(&cfg, "gas_pressure_peak", 0);
    qf_wear_config_set(&cfg, "film_velocity", 0);
    w = make(&cfg);
    assert_int_equal(qf_wear_engine_at(w, 0.5 * PI, &pt), QF_OK);
    assert_close(pt.layer_depth, 0.41 * fabs(pt.velocity) / 552e6, 0, 1e-12);
    assert_int_equal(qf_wear_engine(w, &r), QF_OK);
    assert_true(r.reversal_wear_velocity_tdc < r.mid_stroke_wear_velocity);
    assert_true(r.reversal_wear_velocity_bdc < r.mid_stroke_wear_velocity);
    /* wear ~ h^2 ~ v^2: the profile peaks where the piston is fastest (74.6 deg, 37.8 mm) */
    assert_int_equal(qf_wear_engine_at(w, r.max_speed_angle, &pt), QF_OK);
    assert_close(r.max_wear_position, pt.position, 2e-3, 0);
    qf_wear_destroy(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kinematics),
        cmocka_unit_test(test_per_pass_law),
        cmocka_unit_test(test_pressure_table),
        cmocka_unit_test(test_two_stroke_and_eq1),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
