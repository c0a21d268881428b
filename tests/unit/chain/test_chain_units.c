/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The unit system (docs/chain.md, "Material units"): units = material derives the mechanical
 * rows from the material and refuses a mechanical row given as well; units = reduced takes
 * them as given and refuses a material row; a struct from before the unit system reads as
 * reduced, bit for bit.
 */
#include "chain_contract.h"

/* |a - b| <= tol, naming both on failure. */
#define assert_double_equal(a, b, tol) assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static qf_chain_config material_config(void)
{
    qf_chain_config cfg;
    assert_int_equal(qf_chain_config_init(&cfg), QF_OK);
    assert_int_equal(cfg.units, QF_CHAIN_UNITS_MATERIAL); /* the default */
    return cfg;
}

static qf_chain_config resolved(const qf_chain_config *cfg)
{
    qf_chain *c = make_chain(cfg);
    qf_chain_config eff;
    eff.struct_size = sizeof eff;
    assert_int_equal(qf_chain_get_config(c, &eff), QF_OK);
    qf_chain_destroy(c);
    return eff;
}

/* The mapping, restated: a = d, m = rho d, f0 = sigma0, alpha = eta / d, f0 k = G / d. */
static void test_material_mapping(void **state)
{
    (void)state;
    qf_chain_config cfg = material_config();
    assert_int_equal(qf_chain_config_set(&cfg, "diameter", 25e-9), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "ultimate_strength", 552e6), QF_OK);
    qf_chain_config eff = resolved(&cfg);
    double g = 206e9 / (2 * 1.3), k = 2 * QF_PI / eff.period;
    assert_double_equal(eff.spacing, 25e-9, 0);
    assert_double_equal(eff.sheet_mass, 7800 * 25e-9, 1e-15 * eff.sheet_mass);
    assert_double_equal(eff.amplitude, 552e6, 0);
    assert_double_equal(eff.damping, 0.41 / 25e-9, 1e-12 * eff.damping);
    assert_double_equal(eff.amplitude * k, g / 25e-9, 1e-12 * g / 25e-9);
    /* the reference run in units of 1/omega0 = d / c_s */
    double omega0 = sqrt(g / 7800) / 25e-9;
    assert_double_equal(eff.duration * omega0, 12000, 1e-9);
    assert_double_equal(eff.ramp_time * omega0, 3000, 1e-9);
    assert_double_equal(eff.average_time * omega0, 3000, 1e-9);
    assert_double_equal(eff.velocity, 30, 0);
    assert_double_equal(eff.pressure, 60e6, 0);
    /* the effective config is accepted back: its derived rows equal the derivation */
    qf_chain_destroy(make_chain(&eff));
}

/* A mechanical row given with units = material is refused, naming it and its source. */
static void test_derived_row_conflict(void **state)
{
    (void)state;
    const char *rows[] = {"sheet_mass", "amplitude", "period", "spacing", "damping"};
    const char *sources[] = {"density", "ultimate_strength", "youngs_modulus", "diameter",
                             "viscosity"};
    for (size_t i = 0; i < 5; i++) {
        qf_chain_config cfg = material_config();
        assert_int_equal(qf_chain_config_set(&cfg, rows[i], 2.0), QF_OK);
        assert_int_equal(qf_chain_config_validate(&cfg), QF_ERR_OUT_OF_RANGE);
        const char *msg = qf_chain_config_last_error(&cfg);
        assert_mentions(msg, rows[i]);
        assert_mentions(msg, sources[i]);
        assert_mentions(msg, "units");
        qf_chain *c = NULL;
        char text[QF_ERROR_MESSAGE_SIZE] = "";
        assert_int_equal(qf_chain_create(&cfg, &c, text, sizeof text), QF_ERR_OUT_OF_RANGE);
        assert_null(c);
        assert_mentions(text, rows[i]);
        /* the same row with units = reduced is simply used */
        assert_int_equal(qf_chain_config_set_string(&cfg, "units", "reduced"), QF_OK);
        assert_int_equal(qf_chain_config_validate(&cfg), QF_OK);
    }
}

/* A material row given with units = reduced would do nothing: refused, naming it. */
static void test_material_row_in_reduced(void **state)
{
    (void)state;
    const char *rows[] = {"diameter", "density", "youngs_modulus", "poisson_ratio",
                          "ultimate_strength", "viscosity"};
    const double values[] = {20e-9, 2700, 70e9, 0.25, 300e6, 1}; /* each within its bounds */
    for (size_t i = 0; i < 6; i++) {
        qf_chain_config cfg = material_config();
        assert_int_equal(qf_chain_config_set_string(&cfg, "units", "reduced"), QF_OK);
        assert_int_equal(qf_chain_config_set(&cfg, rows[i], values[i]), QF_OK);
        assert_int_equal(qf_chain_config_validate(&cfg), QF_ERR_OUT_OF_RANGE);
        assert_mentions(qf_chain_config_last_error(&cfg), rows[i]);
        assert_mentions(qf_chain_config_last_error(&cfg), "units = reduced");
    }
}

/* A material beyond the range of real solids is refused at its own row, naming it and the
 * bound, before a derived row could overflow; written into the struct directly, it is refused
 * by the validation the same way. */
static void test_material_overflow(void **state)
{
    (void)state;
    qf_chain_config cfg = material_config();
    assert_int_equal(qf_chain_config_set(&cfg, "density", 1e300), QF_ERR_OUT_OF_RANGE);
    assert_mentions(qf_chain_config_last_error(&cfg), "density");
    assert_mentions(qf_chain_config_last_error(&cfg), "1e+05");
    cfg = material_config();
    cfg.diameter = 1e300;
    assert_int_equal(qf_chain_config_validate(&cfg), QF_ERR_OUT_OF_RANGE);
    assert_mentions(qf_chain_config_last_error(&cfg), "diameter");
}

/* units = reduced resolves to the reduced reference set: the same bits as that set given
 * row by row; and a struct of the size before `units` existed reads as reduced. */
static void test_reduced_bits(void **state)
{
    (void)state;
    qf_chain_config red = material_config(), explicit_set = material_config();
    red.units = QF_CHAIN_UNITS_REDUCED;
    explicit_set.units = QF_CHAIN_UNITS_REDUCED;
    const char *names[] = {"sheet_mass", "amplitude", "period", "spacing", "damping",
                           "velocity", "pressure", "ramp_time", "duration", "average_time",
                           "atol"};
    const double values[] = {1, 1, 2 * QF_PI, 1, 0.1, 50, 1, 3000, 12000, 3000, 1e-10};
    for (size_t i = 0; i < 11; i++)
        assert_int_equal(qf_chain_config_set(&explicit_set, names[i], values[i]), QF_OK);
    qf_chain_config old;
    assert_int_equal(qf_chain_config_init_sized(&old, offsetof(qf_chain_config, units)),
                     QF_OK);
    const qf_chain_config *cfgs[] = {&red, &explicit_set, &old};
    uint64_t hashes[3];
    for (int j = 0; j < 3; j++) {
        qf_chain_config cfg = *cfgs[j];
        cfg.layers = 8;
        qf_chain *c = make_chain(&cfg);
        assert_int_equal(qf_chain_step(c, 2000), QF_OK);
        hashes[j] = hash_of(c);
        qf_chain_destroy(c);
    }
    assert_true(hashes[0] == hashes[1]);
    assert_true(hashes[0] == hashes[2]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_material_mapping),
        cmocka_unit_test(test_derived_row_conflict),
        cmocka_unit_test(test_material_row_in_reduced),
        cmocka_unit_test(test_material_overflow),
        cmocka_unit_test(test_reduced_bits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
