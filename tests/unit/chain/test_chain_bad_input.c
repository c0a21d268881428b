/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Bad input, every parameter: each value is accepted or refused exactly as the row's bounds
 * say; a refusal returns the documented status, leaves every parameter byte as it was, and
 * its message names the parameter, the value and the bound. Unknown names, NULL arguments
 * and wrong struct sizes are refused everywhere in the public API.
 */
#include <float.h>
#include <stdio.h>

#include "chain_contract.h"

/* Parameter bytes of a config (everything but the message buffer). */
#define PARAM_BYTES offsetof(qf_chain_config, last_error)

static void check_refusal_message(const qf_param_def *d, double v, const char *msg)
{
    assert_mentions(msg, d->name);
    assert_mentions(msg, "chain");
    if (isnan(v)) {
        assert_mentions(msg, "nan");
        assert_mentions(msg, "finite");
        return;
    }
    if (isinf(v)) {
        assert_mentions(msg, v > 0 ? "inf" : "-inf");
        assert_mentions(msg, "finite");
        return;
    }
    if (!message_states(msg, v, 0)) {
        print_error("message \"%s\" does not state the value %.17g exactly\n", msg, v);
        fail();
    }
    if (d->kind == QF_PARAM_CHOICE) {
        assert_mentions(msg, d->choices);
    } else if (d->kind == QF_PARAM_INTEGER && v != floor(v)) {
        assert_mentions(msg, "integer");
    } else {
        int low = (d->flags & QF_PARAM_LOWER_INCLUSIVE) ? !(v >= d->lower) : !(v > d->lower);
        double bound = low ? d->lower : d->upper;
        if (!message_states(msg, bound, 0)) {
            print_error("message \"%s\" does not state the bound %.17g\n", msg, bound);
            fail();
        }
        assert_mentions(msg, low ? ">" : "<");
    }
}

/* Sets `v` on a fresh config and checks the outcome against the row. */
static void try_value(const qf_param_def *d, double v)
{
    qf_chain_config cfg, before;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    /* a non-default starting point, so that "unchanged" is not "reset to default" */
    qf_chain_config_set(&cfg, "damping", 0.25);
    before = cfg;
    qf_status s = qf_chain_config_set(&cfg, d->name, v);
    if (row_accepts(d, v)) {
        if (s != QF_OK) {
            print_error("'%s' = %.17g refused (%s) but the bounds allow it: %s\n", d->name, v,
                        qf_status_name(s), qf_chain_config_last_error(&cfg));
            fail();
        }
        double got;
        assert_int_equal(qf_chain_config_get(&cfg, d->name, &got), QF_OK);
        assert_true(isnan(v) ? isnan(got) : got == v);
        return;
    }
    if (s != QF_ERR_OUT_OF_RANGE) {
        print_error("'%s' = %.17g gave %s, expected QF_ERR_OUT_OF_RANGE\n", d->name, v,
                    qf_status_name(s));
        fail();
    }
    assert_memory_equal(&cfg, &before, PARAM_BYTES);
    check_refusal_message(d, v, qf_chain_config_last_error(&cfg));
    /* the config stays usable */
    assert_status(qf_chain_config_validate(&cfg), QF_OK, qf_chain_config_last_error(&cfg));
}

static void test_every_parameter_every_bad_number(void **state)
{
    (void)state;
    for (size_t i = 0; i < qf_chain_param_count(); i++) {
        const qf_param_def *d = row_at(i);
        const double common[] = {NAN,      HUGE_VAL, -HUGE_VAL, -1.0,    0.0,    -0.0,
                                 1.0,      0.5,      -0.5,      DBL_MAX, -DBL_MAX, DBL_MIN,
                                 4.9e-324, 1e300,    -1e300,    1e15 + 0.5};
        for (size_t k = 0; k < sizeof common / sizeof common[0]; k++)
            try_value(d, common[k]);
        if (isfinite(d->lower)) {
            try_value(d, d->lower);
            try_value(d, nextafter(d->lower, -HUGE_VAL));
            try_value(d, d->lower - 1);
            try_value(d, nextafter(d->lower, HUGE_VAL));
        }
        if (isfinite(d->upper)) {
            try_value(d, d->upper);
            try_value(d, nextafter(d->upper, HUGE_VAL));
            try_value(d, fmax(d->upper + 1, nextafter(d->upper, HUGE_VAL)));
            try_value(d, 2 * d->upper + 1);
        }
        if (d->kind != QF_PARAM_REAL) {
            try_value(d, d->default_value + 0.5); /* non-integer */
            try_value(d, d->default_value + 1e-9);
        }
        if (d->kind == QF_PARAM_CHOICE) {
            try_value(d, (double)choice_total(d->choices));
            try_value(d, (double)choice_total(d->choices) - 0.5);
        }
    }
}

/* Text that is not a number (numeric rows) or not a listed name (choices). */
static void test_every_parameter_bad_text(void **state)
{
    (void)state;
    const char *garbage[] = {"1e", "", "abc", "1 2", "1,5", "--1", " ", "+",
                             "0.1.2", "five", "1 m"};
    const char *bad_names[] = {"", "abc", "1", "0", "VERLET", "Spring", "rk4|msbdf", "|",
                               "spring|", "verlet ", " rk4", "velocity\n"};
    for (size_t i = 0; i < qf_chain_param_count(); i++) {
        const qf_param_def *d = row_at(i);
        int choice = d->kind == QF_PARAM_CHOICE;
        const char **list = choice ? bad_names : garbage;
        size_t count = choice ? sizeof bad_names / sizeof *bad_names : sizeof garbage / sizeof *garbage;
        for (size_t k = 0; k < count; k++) {
            qf_chain_config cfg, before;
            qf_chain_config_init(&cfg);
            cfg.units = QF_CHAIN_UNITS_REDUCED;
            before = cfg;
            qf_status s = qf_chain_config_set_string(&cfg, d->name, list[k]);
            qf_status want = choice ? QF_ERR_OUT_OF_RANGE : QF_ERR_WRONG_TYPE;
            if (s != want) {
                print_error("'%s' = '%s' gave %s, expected %s\n", d->name, list[k],
                            qf_status_name(s), qf_status_name(want));
                fail();
            }
            assert_memory_equal(&cfg, &before, PARAM_BYTES);
            const char *msg = qf_chain_config_last_error(&cfg);
            assert_mentions(msg, d->name);
            char quoted[64];
            snprintf(quoted, sizeof quoted, "'%s'", list[k]);
            assert_mentions(msg, quoted);
            assert_mentions(msg, choice ? d->choices : "number");
        }
        /* numbers given as text obey the same bounds as config_set */
        if (!choice) {
            const char *texts[] = {"nan", "inf", "-inf", "-1", "0", "1", "0.5", "1e300"};
            for (size_t k = 0; k < sizeof texts / sizeof *texts; k++) {
                qf_chain_config cfg, before;
                qf_chain_config_init(&cfg);
                cfg.units = QF_CHAIN_UNITS_REDUCED;
                before = cfg;
                double v = strtod(texts[k], NULL);
                qf_status s = qf_chain_config_set_string(&cfg, d->name, texts[k]);
                if (row_accepts(d, v)) {
                    assert_status(s, QF_OK, qf_chain_config_last_error(&cfg));
                } else {
                    assert_status(s, QF_ERR_OUT_OF_RANGE, qf_chain_config_last_error(&cfg));
                    assert_memory_equal(&cfg, &before, PARAM_BYTES);
                    check_refusal_message(d, v, qf_chain_config_last_error(&cfg));
                }
            }
        }
    }
}

static void test_unknown_names(void **state)
{
    (void)state;
    const char *names[] = {"", "Layers", "layers ", " layers", "layer", "foo", "last_error",
                           "struct_size", "integrator\n", "sheet-mass"};
    qf_chain_config cfg, before;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    before = cfg;
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        double v = 0;
        size_t index = 99;
        char text[32];
        assert_int_equal(qf_chain_config_set(&cfg, names[k], 1.0), QF_ERR_UNKNOWN_PARAMETER);
        assert_mentions(qf_chain_config_last_error(&cfg), names[k]);
        assert_mentions(qf_chain_config_last_error(&cfg), "unknown");
        assert_int_equal(qf_chain_config_set_string(&cfg, names[k], "1"),
                         QF_ERR_UNKNOWN_PARAMETER);
        assert_mentions(qf_chain_config_last_error(&cfg), names[k]);
        assert_int_equal(qf_chain_config_get(&cfg, names[k], &v), QF_ERR_UNKNOWN_PARAMETER);
        assert_int_equal(qf_chain_config_get_string(&cfg, names[k], text, sizeof text),
                         QF_ERR_UNKNOWN_PARAMETER);
        assert_int_equal(qf_chain_param_find(names[k], &index), QF_ERR_UNKNOWN_PARAMETER);
        assert_int_equal(index, 99);
        assert_memory_equal(&cfg, &before, PARAM_BYTES);
    }
}

static int drive_nop(qf_drive *d, void *u)
{
    (void)d;
    (void)u;
    return 0;
}

static int observe_nop(const qf_observation *o, void *u)
{
    (void)o;
    (void)u;
    return 0;
}

/* Every public function with a pointer argument refuses NULL with QF_ERR_NULL_ARGUMENT. */
static void test_null_arguments(void **state)
{
    (void)state;
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    qf_chain_config_set(&cfg, "layers", 4);
    qf_chain *c = make_chain(&cfg);
    double v;
    size_t index, count;
    uint64_t u, w;
    char text[32], msg[QF_ERROR_MESSAGE_SIZE];
    qf_param_info info;
    info.struct_size = sizeof info;
    qf_observation obs;
    obs.struct_size = sizeof obs;
    qf_chain_stats stats;
    stats.struct_size = sizeof stats;
    qf_chain *out = (qf_chain *)&cfg; /* a sentinel: create must set it to NULL */
    double buffer[8];
    uint64_t h0 = hash_of(c);

    assert_int_equal(qf_chain_config_init_sized(NULL, sizeof cfg), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_init(NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_param_info(0, NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_param_find(NULL, &index), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_param_find("layers", NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_set(NULL, "layers", 1), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_set(&cfg, NULL, 1), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_get(NULL, "layers", &v), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_get(&cfg, NULL, &v), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_get(&cfg, "layers", NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_set_string(NULL, "layers", "1"), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_set_string(&cfg, NULL, "1"), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_set_string(&cfg, "layers", NULL), QF_ERR_NULL_ARGUMENT);
    assert_mentions(qf_chain_config_last_error(&cfg), "layers");
    assert_int_equal(qf_chain_config_get_string(NULL, "layers", text, sizeof text),
                     QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_get_string(&cfg, NULL, text, sizeof text),
                     QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_get_string(&cfg, "layers", NULL, sizeof text),
                     QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_config_validate(NULL), QF_ERR_NULL_ARGUMENT);
    assert_string_equal(qf_chain_config_last_error(NULL), "");
    assert_int_equal(qf_chain_stable_dt(NULL, &v), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_stable_dt(&cfg, NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_create(NULL, &out, msg, sizeof msg), QF_ERR_NULL_ARGUMENT);
    assert_null(out);
    assert_true(strlen(msg) > 0);
    assert_int_equal(qf_chain_create(&cfg, NULL, msg, sizeof msg), QF_ERR_NULL_ARGUMENT);
    assert_true(strlen(msg) > 0);
    qf_chain_destroy(NULL); /* ignored */
    assert_string_equal(qf_chain_last_error(NULL), "");
    assert_int_equal(qf_chain_get_config(NULL, &cfg), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_get_config(c, NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_set_drive(NULL, drive_nop, NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_set_observer(NULL, observe_nop, NULL, 1), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_step(NULL, 1), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_advance(NULL, 1.0), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_run(NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_observe(NULL, &obs), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_observe(c, NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_copy_array(NULL, QF_CHAIN_POSITIONS, buffer, 8, &count),
                     QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_copy_array(c, QF_CHAIN_POSITIONS, buffer, 8, NULL),
                     QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_sliding_interfaces(NULL, &u, &w), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_sliding_interfaces(c, NULL, &w), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_sliding_interfaces(c, &u, NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_stats_get(NULL, &stats), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_stats_get(c, NULL), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_state_hash(NULL, &u), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_chain_state_hash(c, NULL), QF_ERR_NULL_ARGUMENT);
    /* NULL callbacks are allowed: they remove the callback */
    assert_int_equal(qf_chain_set_drive(c, NULL, NULL), QF_OK);
    assert_int_equal(qf_chain_set_observer(c, NULL, NULL, 1), QF_OK);
    /* the handle is untouched and usable */
    assert_true(hash_of(c) == h0);
    assert_int_equal(qf_chain_step(c, 2), QF_OK);
    qf_chain_destroy(c);
}

/* A config whose struct_size this library does not know is refused, not misread. */
static void test_wrong_struct_size(void **state)
{
    (void)state;
    const size_t sizes[] = {0, 1, sizeof(size_t), offsetof(qf_chain_config, last_error),
                            offsetof(qf_chain_config, units) - 1, sizeof(qf_chain_config) + 8,
                            (size_t)-1};
    for (size_t k = 0; k < sizeof sizes / sizeof *sizes; k++) {
        qf_chain_config cfg;
        qf_chain_config_init(&cfg);
        cfg.units = QF_CHAIN_UNITS_REDUCED;
        cfg.struct_size = sizes[k];
        qf_chain_config before = cfg;
        double v;
        char text[32], msg[QF_ERROR_MESSAGE_SIZE] = "";
        qf_chain *c = (qf_chain *)&cfg;
        assert_int_equal(qf_chain_config_set(&cfg, "layers", 3), QF_ERR_ABI_MISMATCH);
        assert_int_equal(qf_chain_config_set_string(&cfg, "layers", "3"), QF_ERR_ABI_MISMATCH);
        assert_int_equal(qf_chain_config_get(&cfg, "layers", &v), QF_ERR_ABI_MISMATCH);
        assert_int_equal(qf_chain_config_get_string(&cfg, "layers", text, sizeof text),
                         QF_ERR_ABI_MISMATCH);
        assert_int_equal(qf_chain_config_validate(&cfg), QF_ERR_ABI_MISMATCH);
        assert_int_equal(qf_chain_stable_dt(&cfg, &v), QF_ERR_ABI_MISMATCH);
        assert_int_equal(qf_chain_create(&cfg, &c, msg, sizeof msg), QF_ERR_ABI_MISMATCH);
        assert_null(c);
        assert_mentions(msg, "struct_size");
        assert_memory_equal(&cfg, &before, PARAM_BYTES);
        if (sizes[k] < sizeof(size_t) || sizes[k] > sizeof cfg) {
            assert_int_equal(qf_chain_config_init_sized(&cfg, sizes[k]), QF_ERR_ABI_MISMATCH);
        }
    }
    /* get_config into a record of an unknown size */
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    qf_chain_config_set(&cfg, "layers", 4);
    /* a failed set leaves a message in the caller's config, which create must not carry */
    assert_int_equal(qf_chain_config_set(&cfg, "layers", -3), QF_ERR_OUT_OF_RANGE);
    qf_chain *c = make_chain(&cfg);
    cfg.struct_size = sizeof cfg + 8;
    assert_int_equal(qf_chain_get_config(c, &cfg), QF_ERR_ABI_MISMATCH);
    cfg.struct_size = 0;
    assert_int_equal(qf_chain_get_config(c, &cfg), QF_ERR_ABI_MISMATCH);
    cfg.struct_size = sizeof cfg;
    assert_int_equal(qf_chain_get_config(c, &cfg), QF_OK);
    assert_false(isnan(cfg.bottom_damping)); /* automatic values resolved */
    assert_string_equal(qf_chain_config_last_error(&cfg), ""); /* no stale message */
    assert_false(isnan(cfg.dt));
    assert_int_equal(cfg.layers, 4);
    qf_chain_destroy(c);
}

/* Handle calls with bad plain values: refused, handle unchanged. */
static void test_bad_handle_values(void **state)
{
    (void)state;
    qf_chain_config cfg;
    small_config(&cfg, 4);
    qf_chain *c = make_chain(&cfg);
    assert_int_equal(qf_chain_step(c, 3), QF_OK);
    uint64_t h = hash_of(c);
    const double bad[] = {NAN, HUGE_VAL, -HUGE_VAL, -1.0, -1e-300};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        assert_int_equal(qf_chain_advance(c, bad[k]), QF_ERR_OUT_OF_RANGE);
        assert_mentions(qf_chain_last_error(c), "duration");
        assert_true(hash_of(c) == h);
    }
    assert_int_equal(qf_chain_set_observer(c, observe_nop, NULL, 0), QF_ERR_OUT_OF_RANGE);
    assert_mentions(qf_chain_last_error(c), "every_n_steps");
    assert_int_equal(qf_chain_advance(c, 0.0), QF_OK);
    assert_int_equal(qf_chain_step(c, 0), QF_OK);
    assert_true(hash_of(c) == h);
    qf_chain_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_parameter_every_bad_number),
        cmocka_unit_test(test_every_parameter_bad_text),
        cmocka_unit_test(test_unknown_names),
        cmocka_unit_test(test_null_arguments),
        cmocka_unit_test(test_wrong_struct_size),
        cmocka_unit_test(test_bad_handle_values),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
