/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The closed form of docs/physics-wear.md §1 against the formulas, term by term, to 1e-12 relative;
 * the logarithmic sensitivities against central finite differences of the library's own
 * wear velocity; the Archard comparison of §3.3; eq. (1) and the host's contact fraction.
 *
 * Inputs: v = 10 m/s, P = 1 MPa, sigma_y = 250 MPa, L = 1.5 mm (the friction-zone size, here
 * a ring face), h = 20 nm: docs/physics-wear.md §2 gives v_wear = 22 nm/h for the ring at 8.6 m/s.
 */
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define REL 1e-12

static qf_wear *make(qf_wear_config *cfg)
{
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_status s = qf_wear_create(cfg, &w, msg, sizeof msg);
    assert_status(s, QF_OK, msg);
    return w;
}

static void test_closed_form_terms(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    const double v = 10, P = 1e6, sy = 250e6, L = 1.5e-3, h = 20e-9;
    qf_wear_config_set(&cfg, "yield_stress", sy); /* the grey-iron liner of docs/physics-wear.md §6 */
    qf_wear *w = make(&cfg);
    qf_wear_estimate e = {.struct_size = sizeof e};
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    assert_close(e.velocity, v, 0, REL);
    assert_close(e.layer_depth, h, 0, REL);
    assert_close(e.contact_fraction, P / sy, 0, REL);
    assert_close(e.diffusion_coefficient, h * v / 2, 0, REL);
    assert_close(e.step_time, h / v, 0, REL);
    assert_close(e.escape_time, L * L / (h * v), 0, REL);
    assert_close(e.prefactor, 1.0, 0, 0);
    assert_close(e.wear_velocity, v * (P / sy) * (h / L) * (h / L), 0, REL);
    assert_close(e.paper_wear_velocity, e.wear_velocity, 0, 0);
    /* Archard: H = 3 sigma_y, K = (H/sigma_y)(h/L)^2 and K P v / H = v_wear */
    assert_close(e.hardness, 3 * sy, 0, REL);
    assert_close(e.archard_equivalent_k, 3 * (h / L) * (h / L), 0, REL);
    assert_close(e.archard_wear_velocity, e.wear_velocity, 0, REL);
    assert_true(e.archard_equivalent_k > 1e-13 && e.archard_equivalent_k < 1e-8);
    /* the worked number of docs/physics-wear.md §2: at the mean piston speed c_m = 8.6 m/s the ring
     * face loses 22 nm/h */
    qf_wear_estimate ring = {.struct_size = sizeof ring};
    assert_int_equal(qf_wear_evaluate(w, 8.6, 1e6, NAN, &ring), QF_OK);
    assert_close(ring.wear_velocity * 1e9 * 3600, 22.0, 0.05, 0);

    /* explicit inputs: P = 40 MPa, h = 50 nm, v = -3 m/s (direction does not matter) */
    assert_int_equal(qf_wear_evaluate(w, -3.0, 40e6, 50e-9, &e), QF_OK);
    assert_close(e.wear_velocity, 3.0 * (40e6 / sy) * (50e-9 / L) * (50e-9 / L), 0, REL);
    assert_close(e.escape_time, L * L / (50e-9 * 3.0), 0, REL);
    /* v = 0: nothing moves, nothing leaves */
    assert_int_equal(qf_wear_evaluate(w, 0.0, 1e6, 20e-9, &e), QF_OK);
    assert_close(e.wear_velocity, 0, 0, 0);
    assert_true(isinf(e.escape_time));
    qf_wear_destroy(w);

    /* a handbook Archard K overpredicts: K = 1e-4 */
    qf_wear_config_set(&cfg, "archard_coefficient", 1e-4);
    qf_wear_config_set(&cfg, "hardness", 2e9);
    w = make(&cfg);
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    assert_close(e.archard_wear_velocity, 1e-4 * P * v / 2e9, 0, REL);
    assert_close(e.archard_equivalent_k, (2e9 / sy) * (h / L) * (h / L), 0, REL);
    assert_close(e.archard_wear_velocity / e.wear_velocity, 1e-4 / e.archard_equivalent_k, 0, 1e-12);
    assert_true(e.archard_wear_velocity > 1e4 * e.wear_velocity); /* orders of magnitude */
    qf_wear_destroy(w);
}

static void test_eq1_and_host_fraction(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear_config_set_string(&cfg, "layer_depth_source", "eq1");
    qf_wear_config_set(&cfg, "velocity", 5.0);
    qf_wear *w = make(&cfg);
    qf_wear_estimate e = {.struct_size = sizeof e};
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    double h = 0.41 * 5.0 / 552e6; /* eq. (1) with Table 1 values: 3.7 nm */
    assert_close(e.layer_depth, h, 0, REL);
    assert_close(e.wear_velocity, 5.0 * (1e6 / 480e6) * (h / 1.5e-3) * (h / 1.5e-3), 0, REL);
    assert_close(e.sensitivity_velocity, 3, 0, 0);
    assert_close(e.sensitivity_layer_depth, 0, 0, 0);
    qf_wear_destroy(w);

    qf_wear_config_init(&cfg);
    qf_wear_config_set(&cfg, "contact_fraction", 0.05);
    w = make(&cfg);
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    assert_close(e.contact_fraction, 0.05, 0, 0);
    assert_close(e.wear_velocity, 10 * 0.05 * (20e-9 / 1.5e-3) * (20e-9 / 1.5e-3), 0, REL);
    assert_close(e.sensitivity_pressure, 0, 0, 0);
    assert_close(e.sensitivity_contact_fraction, 1, 0, 0);
    qf_wear_destroy(w);
}

/* d ln v_wear / d ln x by central differences of the library's own v_wear. */
static double numeric_sensitivity(qf_wear_config base, const char *name)
{
    double x0;
    assert_int_equal(qf_wear_config_get(&base, name, &x0), QF_OK);
    const double eps = 1e-4;
    double out[2];
    for (int k = 0; k < 2; k++) {
        qf_wear_config c = base;
        assert_int_equal(qf_wear_config_set(&c, name, x0 * (k ? 1 + eps : 1 - eps)), QF_OK);
        qf_wear *w = make(&c);
        qf_wear_estimate e = {.struct_size = sizeof e};
        assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
        out[k] = e.wear_velocity;
        qf_wear_destroy(w);
    }
    return (log(out[1]) - log(out[0])) / (log(1 + eps) - log(1 - eps));
}

static void check_sensitivities(qf_wear_config cfg)
{
    qf_wear *w = make(&cfg);
    qf_wear_estimate e = {.struct_size = sizeof e};
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_OK);
    qf_wear_destroy(w);
    struct {
        const char *name;
        double analytic;
    } rows[] = {
        {"velocity", e.sensitivity_velocity},
        {"pressure", e.sensitivity_pressure},
        {"yield_stress", e.sensitivity_yield_stress},
        {"zone_length", e.sensitivity_zone_length},
        {"layer_depth", e.sensitivity_layer_depth},
        {"viscosity", e.sensitivity_viscosity},
        {"ultimate_strength", e.sensitivity_ultimate_strength},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
        assert_close(numeric_sensitivity(cfg, rows[i].name), rows[i].analytic, 1e-6, 0);
}

static void test_sensitivities(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    check_sensitivities(cfg); /* given h, Bowden-Tabor c */
    qf_wear_config_set_string(&cfg, "layer_depth_source", "eq1");
    check_sensitivities(cfg); /* eq. (1) */
    qf_wear_config_init(&cfg);
    qf_wear_config_set(&cfg, "contact_fraction", 0.01);
    check_sensitivities(cfg); /* host c */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_closed_form_terms),
        cmocka_unit_test(test_eq1_and_host_fraction),
        cmocka_unit_test(test_sensitivities),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
