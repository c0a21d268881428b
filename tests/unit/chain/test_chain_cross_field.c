/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Checks that involve more than one field: they pass the per-row bounds and are refused by
 * qf_chain_config_validate() and qf_chain_create() with the documented status and a message
 * naming what to change; a failed create writes the message and leaves *chain NULL.
 */
#include <float.h>
#include <stdio.h>

#include "chain_contract.h"

#define PARAM_BYTES offsetof(qf_chain_config, last_error)

/* validate and create agree: same status; create leaves the handle NULL and writes `msg`. */
static void expect_refused(qf_chain_config *cfg, qf_status want, const char *needle)
{
    qf_chain_config before = *cfg;
    qf_status s = qf_chain_config_validate(cfg);
    assert_status(s, want, qf_chain_config_last_error(cfg));
    assert_mentions(qf_chain_config_last_error(cfg), needle);
    assert_memory_equal(cfg, &before, PARAM_BYTES);
    qf_chain *c = (qf_chain *)cfg; /* sentinel */
    char msg[QF_ERROR_MESSAGE_SIZE];
    memset(msg, 'x', sizeof msg);
    assert_int_equal(qf_chain_create(cfg, &c, msg, sizeof msg), want);
    assert_null(c);
    assert_non_null(memchr(msg, '\0', sizeof msg));
    assert_string_equal(msg, qf_chain_config_last_error(cfg));
    /* a NULL or tiny message buffer is fine too */
    c = (qf_chain *)cfg;
    assert_int_equal(qf_chain_create(cfg, &c, NULL, 0), want);
    assert_null(c);
    char tiny[5] = "abcd";
    c = (qf_chain *)cfg;
    assert_int_equal(qf_chain_create(cfg, &c, tiny, sizeof tiny), want);
    assert_null(c);
    assert_int_equal(strlen(tiny), 4);
    assert_memory_equal(tiny, msg, 4);
}

static void test_velocity_drive_needs_a_layer(void **state)
{
    (void)state;
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    assert_int_equal(qf_chain_config_set(&cfg, "layers", 0), QF_OK); /* row allows 0 */
    expect_refused(&cfg, QF_ERR_OUT_OF_RANGE, "layers");
    assert_mentions(qf_chain_config_last_error(&cfg), "velocity");
    /* the stress drive has a free top sheet: N = 0 is a single sheet on the base */
    assert_int_equal(qf_chain_config_set_string(&cfg, "drive", "stress"), QF_OK);
    assert_status(qf_chain_config_validate(&cfg), QF_OK, qf_chain_config_last_error(&cfg));
    qf_chain *c = make_chain(&cfg);
    assert_int_equal(qf_chain_step(c, 3), QF_OK);
    qf_chain_destroy(c);
}

static void test_msbdf_layer_limit(void **state)
{
    (void)state;
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    assert_int_equal(qf_chain_config_set_string(&cfg, "integrator", "msbdf"), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "layers", QF_CHAIN_MSBDF_MAX_LAYERS + 1), QF_OK);
    expect_refused(&cfg, QF_ERR_NOT_SUPPORTED, "msbdf");
    char limit[32];
    snprintf(limit, sizeof limit, "%d", QF_CHAIN_MSBDF_MAX_LAYERS);
    assert_mentions(qf_chain_config_last_error(&cfg), limit);
    assert_mentions(qf_chain_config_last_error(&cfg), "layers");
    /* the limit itself is accepted (validation only: no 2000 x 2000 Jacobian here) */
    assert_int_equal(qf_chain_config_set(&cfg, "layers", QF_CHAIN_MSBDF_MAX_LAYERS), QF_OK);
    assert_status(qf_chain_config_validate(&cfg), QF_OK, qf_chain_config_last_error(&cfg));
    /* other integrators take the large chain */
    assert_int_equal(qf_chain_config_set(&cfg, "layers", QF_CHAIN_MSBDF_MAX_LAYERS + 1), QF_OK);
    assert_int_equal(qf_chain_config_set_string(&cfg, "integrator", "rkf45"), QF_OK);
    assert_status(qf_chain_config_validate(&cfg), QF_OK, qf_chain_config_last_error(&cfg));
}

/* dop853 refuses an rtol finer than 100 x machine epsilon, naming rtol; at it, it runs. */
static void test_dop853_finest_rtol(void **state)
{
    (void)state;
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    assert_int_equal(qf_chain_config_set_string(&cfg, "integrator", "dop853"), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "rtol", 1e-15), QF_OK); /* the row allows it */
    expect_refused(&cfg, QF_ERR_OUT_OF_RANGE, "'rtol' = 1e-15");
    assert_mentions(qf_chain_config_last_error(&cfg), "dop853");
    assert_mentions(qf_chain_config_last_error(&cfg), "2.22045e-14");
    assert_int_equal(qf_chain_config_set(&cfg, "rtol", 100 * DBL_EPSILON), QF_OK);
    qf_chain *c = make_chain(&cfg);
    assert_int_equal(qf_chain_step(c, 3), QF_OK);
    qf_chain_destroy(c);
    /* the GSL integrators keep their own behaviour */
    assert_int_equal(qf_chain_config_set(&cfg, "rtol", 1e-15), QF_OK);
    assert_int_equal(qf_chain_config_set_string(&cfg, "integrator", "rk8pd"), QF_OK);
    assert_status(qf_chain_config_validate(&cfg), QF_OK, qf_chain_config_last_error(&cfg));
}

/* A fixed dt beyond qf_chain_stable_dt is refused naming the limit; at the limit it runs. */
static void test_fixed_dt_beyond_stable_limit(void **state)
{
    (void)state;
    const char *schemes[] = {"verlet", "rk4"};
    for (size_t k = 0; k < 2; k++) {
        qf_chain_config cfg;
        small_config(&cfg, 6);
        assert_int_equal(qf_chain_config_set_string(&cfg, "integrator", schemes[k]), QF_OK);
        double limit = 0;
        assert_int_equal(qf_chain_stable_dt(&cfg, &limit), QF_OK);
        assert_true(isfinite(limit) && limit > 0);
        /* omega_max = 2 sqrt(f0 k / m) = 2 here: any scheme's limit is of order 1/omega */
        assert_true(limit > 0.1 && limit < 10.0);
        const double beyond[] = {nextafter(limit, HUGE_VAL), 1.01 * limit, 10 * limit, 1e300};
        for (size_t j = 0; j < 4; j++) {
            assert_int_equal(qf_chain_config_set(&cfg, "dt", beyond[j]), QF_OK);
            expect_refused(&cfg, QF_ERR_STEP_TOO_LARGE, "dt");
            const char *msg = qf_chain_config_last_error(&cfg);
            assert_mentions(msg, schemes[k]);
            if (!message_states(msg, limit, 1e-5)) {
                print_error("message \"%s\" does not state the limit %.9g\n", msg, limit);
                fail();
            }
        }
        assert_int_equal(qf_chain_config_set(&cfg, "dt", limit), QF_OK);
        assert_status(qf_chain_config_validate(&cfg), QF_OK, qf_chain_config_last_error(&cfg));
        qf_chain *c = make_chain(&cfg);
        qf_chain_stats stats;
        stats.struct_size = sizeof stats;
        assert_int_equal(qf_chain_stats_get(c, &stats), QF_OK);
        assert_true(stats.stable_dt == limit);
        assert_true(stats.dt == limit);
        assert_int_equal(qf_chain_step(c, 20), QF_OK);
        qf_chain_destroy(c);
        /* the automatic dt is within the limit */
        assert_int_equal(qf_chain_config_set(&cfg, "dt", NAN), QF_OK);
        c = make_chain(&cfg);
        qf_chain_config eff;
        eff.struct_size = sizeof eff;
        assert_int_equal(qf_chain_get_config(c, &eff), QF_OK);
        assert_true(eff.dt > 0 && eff.dt <= limit);
        qf_chain_destroy(c);
    }
    /* adaptive and implicit schemes have no fixed-step limit */
    qf_chain_config cfg;
    small_config(&cfg, 6);
    assert_int_equal(qf_chain_config_set_string(&cfg, "integrator", "msbdf"), QF_OK);
    double limit = 0;
    assert_int_equal(qf_chain_stable_dt(&cfg, &limit), QF_OK);
    assert_true(isinf(limit) && limit > 0);
    assert_int_equal(qf_chain_config_set(&cfg, "dt", 100.0), QF_OK);
    assert_status(qf_chain_config_validate(&cfg), QF_OK, qf_chain_config_last_error(&cfg));
}

/* stable_dt refuses a config with a bad field rather than computing from it. */
static void test_stable_dt_refuses_bad_config(void **state)
{
    (void)state;
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    cfg.sheet_mass = -1.0; /* written directly, past config_set's check */
    double limit = 42;
    assert_int_equal(qf_chain_stable_dt(&cfg, &limit), QF_ERR_OUT_OF_RANGE);
    assert_true(limit == 42);
    expect_refused(&cfg, QF_ERR_OUT_OF_RANGE, "sheet_mass");
    cfg.sheet_mass = 1.0;
    cfg.integrator = 7; /* not a choice index */
    expect_refused(&cfg, QF_ERR_OUT_OF_RANGE, "integrator");
}

/* Displacements whose bottom-spring energy 0.5 f0 k x_N^2 overflows: refused at creation,
 * naming initial_noise (before, the first step failed with a message about dt). The
 * sinusoidal bottom bounds every force and energy, so the same noise is a state there. */
static void test_initial_noise_of_a_non_finite_state(void **state)
{
    (void)state;
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    assert_int_equal(qf_chain_config_set_string(&cfg, "units", "reduced"), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "layers", 4), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "initial_noise", 1e300), QF_OK);
    assert_int_equal(qf_chain_config_validate(&cfg), QF_OK); /* a state, not a config, fails */
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_chain *c = (qf_chain *)&cfg; /* sentinel */
    assert_int_equal(qf_chain_create(&cfg, &c, msg, sizeof msg), QF_ERR_OUT_OF_RANGE);
    assert_null(c);
    assert_mentions(msg, "'initial_noise' = 1e+300 m");
    assert_mentions(msg, "non-finite initial state");
    assert_mentions(msg, "spring bottom interface");
    assert_int_equal(qf_chain_config_set(&cfg, "initial_noise", 1e100), QF_OK);
    assert_int_equal(qf_chain_create(&cfg, &c, msg, sizeof msg), QF_OK);
    qf_chain_destroy(c);
    assert_int_equal(qf_chain_config_set(&cfg, "initial_noise", 1e300), QF_OK);
    assert_int_equal(qf_chain_config_set_string(&cfg, "bottom_interface", "sinusoid"), QF_OK);
    assert_int_equal(qf_chain_create(&cfg, &c, msg, sizeof msg), QF_OK);
    qf_chain_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_velocity_drive_needs_a_layer),
        cmocka_unit_test(test_msbdf_layer_limit),
        cmocka_unit_test(test_dop853_finest_rtol),
        cmocka_unit_test(test_fixed_dt_beyond_stable_limit),
        cmocka_unit_test(test_stable_dt_refuses_bad_config),
        cmocka_unit_test(test_initial_noise_of_a_non_finite_state),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
