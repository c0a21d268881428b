/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The MCA parameter table: defaults, set/get by name, and bad input for every parameter
 * (NaN, +-Inf, negative, zero, out of range): a clear message naming the parameter, and
 * nothing changed. Combinations (orders of the strengths, periodic rows, step limit). */
#include <math.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static void test_defaults_and_table(void **state)
{
    (void)state;
    qf_mca_config c;
    assert_status(qf_mca_config_init(&c), QF_OK, "init");
    assert_close(c.youngs_modulus, 206e9, 0, 0);
    assert_close(c.poisson_ratio, 0.3, 0, 0);
    assert_close(c.density, 7800, 0, 0);
    assert_close(c.viscosity, 0.41, 0, 0);
    assert_close(c.diameter, 2.5e-9, 0, 0);
    assert_close(c.top_mass_factor, 10, 0, 0);
    assert_true(isnan(c.thickness) && isnan(c.dt) && isnan(c.skin));
    assert_int_equal(c.boundary, QF_MCA_BOUNDARY_FRICTION);
    assert_int_equal(c.viscous_forces, 1);
    assert_int_equal(c.rotation, 1);
    assert_int_equal(c.pair_switching, 0);
    assert_status(qf_mca_config_validate(&c), QF_OK, qf_mca_config_last_error(&c));
    const char *names[] = {"youngs_modulus", "poisson_ratio", "density", "elastic_limit",
                           "yield_stress", "yield_strain", "ultimate_strength",
                           "breaking_strain", "viscosity", "diameter", "columns", "rows",
                           "thickness", "velocity", "ramp_time", "pressure", "dt", "boundary",
                           "viscous_forces", "rotation", "pair_switching", "top_mass_factor",
                           "seed", "skin", "weld_overlap", "weld_stress"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        size_t index;
        assert_status(qf_mca_param_find(names[k], &index), QF_OK, names[k]);
        qf_param_info info = {.struct_size = sizeof info};
        assert_status(qf_mca_param_info(index, &info), QF_OK, names[k]);
        assert_string_equal(info.name, names[k]);
        assert_true(strlen(info.doc) > 10);
    }
    assert_status(qf_mca_config_set_string(&c, "boundary", "periodic"), QF_OK, "periodic");
    assert_int_equal(c.boundary, QF_MCA_BOUNDARY_PERIODIC);
    char text[32];
    assert_status(qf_mca_config_get_string(&c, "boundary", text, sizeof text), QF_OK, "get");
    assert_string_equal(text, "periodic");
    double v;
    assert_status(qf_mca_config_set(&c, "columns", 12), QF_OK, "columns");
    assert_status(qf_mca_config_get(&c, "columns", &v), QF_OK, "get columns");
    assert_close(v, 12, 0, 0);
}

static void test_strength_grades(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    for (int g = 1; g <= 6; g++) {
        double s = 80e6 * g;
        assert_status(qf_mca_config_set_strength_grade(&c, s), QF_OK, "grade");
        assert_close(c.yield_stress, s, 0, 1e-15);
        assert_close(c.elastic_limit, 0.6375 * s, 0, 1e-15);
        assert_close(c.ultimate_strength, 1.15 * s, 0, 1e-15);
        assert_status(qf_mca_config_validate(&c), QF_OK, qf_mca_config_last_error(&c));
    }
    /* Table 1's ends: 51 / 80 / 92 MPa and 306 / 480 / 552 MPa. */
    qf_mca_config_set_strength_grade(&c, 80e6);
    assert_close(c.elastic_limit, 51e6, 0, 1e-12);
    assert_close(c.ultimate_strength, 92e6, 0, 1e-12);
    qf_mca_config before = c;
    assert_status(qf_mca_config_set_strength_grade(&c, NAN), QF_ERR_OUT_OF_RANGE, "nan grade");
    assert_status(qf_mca_config_set_strength_grade(&c, -1), QF_ERR_OUT_OF_RANGE, "neg grade");
    assert_non_null(strstr(qf_mca_config_last_error(&c), "sigma_y2"));
    assert_true(c.yield_stress == before.yield_stress && c.elastic_limit == before.elastic_limit);
}

/* Every parameter refuses the values its bounds exclude, names itself, and changes nothing. */
static void test_bad_input_every_parameter(void **state)
{
    (void)state;
    size_t count = qf_mca_param_count();
    assert_true(count >= 24);
    for (size_t k = 0; k < count; k++) {
        qf_param_info info = {.struct_size = sizeof info};
        assert_status(qf_mca_param_info(k, &info), QF_OK, "info");
        double bad[16];
        size_t nb = 0;
        if (!(info.flags & QF_PARAM_NAN_IS_AUTO))
            bad[nb++] = NAN;
        bad[nb++] = HUGE_VAL;
        bad[nb++] = -HUGE_VAL;
        if (isfinite(info.lower)) {
            bad[nb++] = info.lower - 1.0 - fabs(info.lower);
            if (!(info.flags & QF_PARAM_LOWER_INCLUSIVE))
                bad[nb++] = info.lower; /* zero for the positive quantities */
        }
        if (isfinite(info.upper)) {
            bad[nb++] = info.upper + 1.0 + fabs(info.upper);
            /* (a choice's upper bound is its last index, which is valid) */
            if (!(info.flags & QF_PARAM_UPPER_INCLUSIVE) && info.kind != QF_PARAM_CHOICE)
                bad[nb++] = info.upper;
        }
        if (info.kind != QF_PARAM_REAL)
            bad[nb++] = (isfinite(info.lower) ? info.lower : 0) + 0.5;
        for (size_t b = 0; b < nb; b++) {
            qf_mca_config c, before;
            qf_mca_config_init(&c);
            before = c;
            qf_status s = qf_mca_config_set(&c, info.name, bad[b]);
            if (s != QF_ERR_OUT_OF_RANGE) {
                print_error("%s = %g accepted (status %d)\n", info.name, bad[b], s);
                fail();
            }
            assert_non_null(strstr(qf_mca_config_last_error(&c), info.name));
            assert_memory_equal(&c, &before, offsetof(qf_mca_config, last_error));
        }
    }
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_status(qf_mca_config_set(&c, "no_such_name", 1), QF_ERR_UNKNOWN_PARAMETER, "unknown");
    assert_status(qf_mca_config_set_string(&c, "boundary", "wobbly"), QF_ERR_OUT_OF_RANGE,
                  "bad choice");
}

static void expect_invalid(qf_mca_config *c, qf_status expected, const char *needle)
{
    assert_status(qf_mca_config_validate(c), expected, qf_mca_config_last_error(c));
    if (!strstr(qf_mca_config_last_error(c), needle)) {
        print_error("message '%s' does not mention '%s'\n", qf_mca_config_last_error(c), needle);
        fail();
    }
    qf_mca *m = (qf_mca *)1;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(c, &m, msg, sizeof msg), expected, msg);
    assert_null(m);
    assert_non_null(strstr(msg, needle));
}

static void test_combinations(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.yield_stress = c.ultimate_strength * 2;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "ultimate_strength");
    qf_mca_config_init(&c);
    c.yield_strain = 0.05;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "breaking_strain");
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    c.rows = 7;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "even");
    qf_mca_config_init(&c);
    c.pair_switching = 1; /* available: its thresholds are checked in test_mca_switch.c */
    assert_status(qf_mca_config_validate(&c), QF_OK, qf_mca_config_last_error(&c));
    qf_mca_config_init(&c);
    c.skin = 0.6 * c.diameter;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "skin");
    qf_mca_config_init(&c);
    c.velocity = 500; /* > 0.1 c_s = 319 m/s */
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "velocity");
    /* The step: beyond the limit refused with the limit named; at the limit accepted. */
    qf_mca_config_init(&c);
    double elastic, viscous;
    assert_status(qf_mca_stable_dt(&c, &elastic, &viscous), QF_OK, "stable_dt");
    assert_close(viscous, 0.25 * 7800 * 2.5e-9 * 2.5e-9 / 0.41, 0, 1e-12); /* 2.97e-14 s */
    assert_true(viscous < elastic); /* 2.5 nm: the viscosity sets the step (physics §8.2) */
    c.dt = 1.01 * viscous;
    expect_invalid(&c, QF_ERR_STEP_TOO_LARGE, "viscous");
    c.dt = viscous;
    assert_status(qf_mca_config_validate(&c), QF_OK, qf_mca_config_last_error(&c));
    c.viscous_forces = 0;
    c.dt = 1.01 * elastic;
    expect_invalid(&c, QF_ERR_STEP_TOO_LARGE, "elastic");
}

/* The speeds are bounded by the shear-wave speed c_s = sqrt(G/rho), G = E/(2(1+nu)): the
 * refusal names the speed and the three material parameters it comes from (a modulus of 1e-24
 * Pa refused "velocity = 5" without saying why c_s was tiny), and the random initial
 * velocities have the same bound as the sliding one (1e300 blew up in the first step). */
static void test_speeds_below_the_shear_wave_speed(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.youngs_modulus = 1e-24;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "'velocity' = 5 m/s");
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "c_s = sqrt(G/rho) of 'youngs_modulus' = 1e-24 Pa, "
                                            "'poisson_ratio' = 0.3, 'density' = 7800 kg/m^3");
    qf_mca_config_init(&c);
    c.density = 1e24;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "'density' = 1e+24 kg/m^3");
    qf_mca_config_init(&c);
    double cs = sqrt(c.youngs_modulus / (2.0 * (1.0 + c.poisson_ratio)) / c.density);
    c.velocity_noise = 0.1 * cs * (1.0 + 1e-9);
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "'velocity_noise' = 318.7");
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "must be <= 0.1 c_s = 318.71");
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "'youngs_modulus' = 2.06e+11 Pa");
    c.velocity_noise = 1e300;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "'velocity_noise' = 1e+300 m/s");
    c.velocity_noise = 0.1 * cs * (1.0 - 1e-12); /* at the bound: a domain that steps */
    c.columns = 6;
    c.rows = 6;
    assert_status(qf_mca_config_validate(&c), QF_OK, qf_mca_config_last_error(&c));
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_step(m, 2), QF_OK, qf_mca_last_error(m));
    qf_mca_destroy(m);
}

/* The domain budget, 2^24 automata, is checked before anything is allocated and names both
 * counts (1e7 columns took minutes of allocation and initialisation before). */
static void test_domain_budget(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 4096;
    c.rows = 4096; /* exactly 2^24: allowed (validated only, not allocated here) */
    assert_status(qf_mca_config_validate(&c), QF_OK, qf_mca_config_last_error(&c));
    c.rows = 4098;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "'columns' = 4096 x 'rows' = 4098 = 16785408 "
                                            "automata: must be <= 16777216");
    /* The memory it names is that of the mode: elastic, then with each plastic mode and pair
     * switching (bench_mca run measures 862, 1 054, 1 006 and 1 102 bytes at 2 500 automata,
     * so each figure is at or above what the mode takes). */
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "(about 15 GB at 870 bytes per automaton)");
    qf_mca_config_set_string(&c, "plasticity", "radial_return");
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "(about 18 GB at 1062 bytes per automaton)");
    c.pair_switching = 1;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "(about 19 GB at 1110 bytes per automaton)");
    qf_mca_config_set_string(&c, "plasticity", "pair");
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "(about 18 GB at 1062 bytes per automaton)");
    c.pair_switching = 0;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "(about 17 GB at 1014 bytes per automaton)");
    qf_mca_config_init(&c);
    c.columns = 10000000;
    c.rows = 6;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "'columns' = 10000000");
    qf_mca_config_init(&c); /* a domain given by its length is counted the same */
    c.length = 1e7 * c.diameter;
    expect_invalid(&c, QF_ERR_OUT_OF_RANGE, "'columns' = 10000000 x 'rows' = 40");
}

/* The magnitudes behind the derived constants: beyond 1e-24 .. 1e24 of their unit each is
 * refused by name with its bound (1e240 was reported as out of memory, 1e-240 named no
 * parameter); at every corner of those bounds the constants are finite and a domain steps. */
static void test_magnitudes(void **state)
{
    (void)state;
    const struct {
        const char *name;
        double value;
        const char *bound;
    } bad[] = {{"youngs_modulus", 1e240, "'youngs_modulus' = 1e+240 Pa is out of range: must be "
                                         "<= 1e+24 Pa"},
               {"thickness", 1e240, "'thickness' = 1e+240 m is out of range: must be <= 1e+24 m"},
               {"density", 1e-240, "'density' = 1e-240 kg/m^3 is out of range: must be >= "
                                   "1e-24 kg/m^3"},
               {"diameter", 1e-240, "'diameter' = 1e-240 m is out of range: must be >= 1e-24 m"}};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        qf_mca_config c;
        qf_mca_config_init(&c);
        assert_status(qf_mca_config_set(&c, bad[k].name, bad[k].value), QF_ERR_OUT_OF_RANGE,
                      bad[k].name);
        if (!strstr(qf_mca_config_last_error(&c), bad[k].bound)) {
            print_error("'%s' does not say '%s'\n", qf_mca_config_last_error(&c), bad[k].bound);
            fail();
        }
    }
    const char *names[] = {"youngs_modulus", "density", "diameter", "thickness"};
    for (int corner = 0; corner < 16; corner++) {
        qf_mca_config c;
        qf_mca_config_init(&c);
        qf_mca_config_set_string(&c, "boundary", "periodic");
        qf_mca_config_set(&c, "columns", 6);
        qf_mca_config_set(&c, "rows", 6);
        qf_mca_config_set(&c, "velocity", 0);
        for (int b = 0; b < 4; b++)
            assert_status(qf_mca_config_set(&c, names[b], (corner >> b & 1) ? 1e24 : 1e-24),
                          QF_OK, c.last_error);
        qf_mca *m = NULL;
        char msg[QF_ERROR_MESSAGE_SIZE];
        assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
        qf_mca_stats st = {.struct_size = sizeof st};
        assert_status(qf_mca_stats_get(m, &st), QF_OK, "stats");
        assert_true(st.dt > 0 && isfinite(st.dt) && st.stable_dt > 0 && isfinite(st.stable_dt));
        assert_status(qf_mca_step(m, 2), QF_OK, qf_mca_last_error(m));
        qf_observation o = {.struct_size = sizeof o};
        assert_status(qf_mca_observe(m, &o), QF_OK, "observe");
        assert_true(isfinite(o.kinetic_energy) && isfinite(o.potential_energy));
        qf_mca_destroy(m);
    }
}

/* A domain given by its lengths: the counts follow, rounded to the nearest automaton (and to
 * an even number of rows when periodic in y); too short a length names the parameter. */
static void test_domain_by_lengths(void **state)
{
    (void)state;
    const double d = 2.5e-9, pitch = d * sqrt(3.0) / 2.0;
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_status(qf_mca_config_set(&c, "length", 20.4e-9), QF_OK, c.last_error);
    assert_status(qf_mca_config_set(&c, "height", 9.2 * pitch), QF_OK, c.last_error);
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    qf_mca_config e;
    e.struct_size = sizeof e;
    assert_status(qf_mca_get_config(m, &e), QF_OK, "get_config");
    assert_int_equal(e.columns, 8);            /* 20.4 / 2.5 = 8.16 */
    assert_int_equal(e.rows, 9);               /* friction: nearest, 9.2 -> 9 */
    assert_close(e.length, 8 * d, 0, 1e-15);   /* the realised lengths */
    assert_close(e.height, 9 * pitch, 0, 1e-15);
    qf_mca_destroy(m);

    qf_mca_config_set_string(&c, "boundary", "periodic");
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_get_config(m, &e), QF_OK, "get_config");
    assert_int_equal(e.rows, 10);              /* periodic: even, 9.2 -> 10 */
    qf_mca_destroy(m);

    qf_mca_config_set(&c, "length", 5e-9);     /* 2 columns: below the periodic minimum 3 */
    assert_int_equal(qf_mca_config_validate(&c), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_mca_config_last_error(&c), "'length'"));
    assert_non_null(strstr(qf_mca_config_last_error(&c), "3 to 1e7"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_and_table),
        cmocka_unit_test(test_strength_grades),
        cmocka_unit_test(test_bad_input_every_parameter),
        cmocka_unit_test(test_combinations),
        cmocka_unit_test(test_domain_by_lengths),
        cmocka_unit_test(test_magnitudes),
        cmocka_unit_test(test_speeds_below_the_shear_wave_speed),
        cmocka_unit_test(test_domain_budget),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
