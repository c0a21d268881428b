/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The wear parameter table and the contract on bad input: the table covers every field of
 * the config; every real or integer parameter fed NaN, +-Inf, zero or a negative value is
 * refused exactly when its documented bounds say so, with a message naming the parameter,
 * and the config stays unchanged; the combinations (P >= sigma_y, L <= h, lambda >= 1) are
 * refused by validate and create; a handle fed bad inputs stays usable.
 */
#include <string.h>

#include <stdlib.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"
#include "wear/wear_internal.h"

static int by_offset(const void *a, const void *b)
{
    size_t x = (*(const qf_param_def *const *)a)->offset;
    size_t y = (*(const qf_param_def *const *)b)->offset;
    return x < y ? -1 : x > y;
}

/* struct_size + one 8-byte field per row + last_error + the rows appended after it tile the
 * struct: no gap, no overlap, and every row's kind matches its field (REAL = double, others
 * int64_t: NaN-is-auto only on real rows). */
static void test_rows_tile_the_struct(void **state)
{
    (void)state;
    const qf_param_table *t = &qf_wear_param_table;
    assert_int_equal(t->config_size, sizeof(qf_wear_config));
    assert_int_equal(t->error_offset, offsetof(qf_wear_config, last_error));
    const qf_param_def *sorted[64];
    assert_true(t->count > 0 && t->count <= 64);
    for (size_t i = 0; i < t->count; i++) {
        sorted[i] = &t->defs[i];
        if (t->defs[i].kind != QF_PARAM_REAL)
            assert_false(t->defs[i].flags & QF_PARAM_NAN_IS_AUTO);
    }
    qsort(sorted, t->count, sizeof sorted[0], by_offset);
    size_t next = sizeof(size_t);
    for (size_t i = 0; i < t->count; i++) {
        if (next == offsetof(qf_wear_config, last_error))
            next += QF_ERROR_MESSAGE_SIZE; /* the appended fields follow the message */
        if (sorted[i]->offset != next)
            fail_msg("row '%s' at offset %zu, expected %zu", sorted[i]->name,
                     sorted[i]->offset, next);
        next += 8;
    }
    assert_int_equal(next, sizeof(qf_wear_config));
    /* the first fields are the smallest struct accepted */
    assert_int_equal(t->min_size, offsetof(qf_wear_config, prefactor));
    /* defaults lie within the bounds */
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    for (size_t i = 0; i < t->count; i++) {
        double v = qf_params_read(&t->defs[i], &cfg);
        qf_wear_config copy = cfg;
        assert_status(qf_wear_config_set(&copy, t->defs[i].name, v), QF_OK,
                      qf_wear_config_last_error(&copy));
    }
}

static void test_table_covers_config(void **state)
{
    (void)state;
    /* Every 8-byte field but last_error has one row. */
    size_t fields = (sizeof(qf_wear_config) - sizeof(size_t) - QF_ERROR_MESSAGE_SIZE) / 8;
    assert_int_equal(qf_wear_param_count(), fields);
    assert_int_equal(qf_wear_config_size(), sizeof(qf_wear_config));
    for (size_t i = 0; i < qf_wear_param_count(); i++) {
        qf_param_info info = {.struct_size = sizeof info};
        assert_int_equal(qf_wear_param_info(i, &info), QF_OK);
        assert_non_null(info.doc);
        assert_true(strlen(info.doc) > 10);
        size_t j;
        assert_int_equal(qf_wear_param_find(info.name, &j), QF_OK);
        assert_int_equal(j, i);
    }
    const char *names[] = {"velocity", "pressure", "yield_stress", "zone_length", "layer_depth",
                           "layer_depth_source", "viscosity", "ultimate_strength",
                           "contact_fraction", "model", "particles", "seed", "dimension",
                           "stroke", "rod_length", "rpm", "ring_pressure", "ring_width",
                           "boundary_fraction", "hardness"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        size_t j;
        assert_int_equal(qf_wear_param_find(names[i], &j), QF_OK);
    }
    qf_wear_config cfg;
    assert_int_equal(qf_wear_config_init(&cfg), QF_OK);
    assert_int_equal(qf_wear_config_validate(&cfg), QF_OK);
}

/* Is `v` allowed by the row's bounds? (the contract the table documents) */
static int allowed(const qf_param_info *d, double v)
{
    if (isnan(v))
        return (d->flags & QF_PARAM_NAN_IS_AUTO) != 0;
    if (!isfinite(v))
        return 0;
    int lo = (d->flags & QF_PARAM_LOWER_INCLUSIVE) ? v >= d->lower : v > d->lower;
    int hi = (d->flags & QF_PARAM_UPPER_INCLUSIVE) ? v <= d->upper : v < d->upper;
    return lo && hi;
}

static void test_bad_values_named(void **state)
{
    (void)state;
    const double bad[] = {NAN, HUGE_VAL, -HUGE_VAL, 0.0, -1.0, -1e-9};
    int refused = 0;
    for (size_t i = 0; i < qf_wear_param_count(); i++) {
        qf_param_info info = {.struct_size = sizeof info};
        assert_int_equal(qf_wear_param_info(i, &info), QF_OK);
        if (info.kind == QF_PARAM_CHOICE)
            continue;
        for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
            qf_wear_config cfg, copy;
            qf_wear_config_init(&cfg);
            memcpy(&copy, &cfg, sizeof cfg);
            qf_status s = qf_wear_config_set(&cfg, info.name, bad[k]);
            if (allowed(&info, bad[k])) {
                assert_status(s, QF_OK, qf_wear_config_last_error(&cfg));
                continue;
            }
            refused++;
            assert_status(s, QF_ERR_OUT_OF_RANGE, qf_wear_config_last_error(&cfg));
            if (strstr(qf_wear_config_last_error(&cfg), info.name) == NULL)
                fail_msg("message '%s' does not name '%s'", qf_wear_config_last_error(&cfg),
                         info.name);
            /* the parameters are unchanged (only the message buffer differs) */
            assert_memory_equal(&cfg, &copy, offsetof(qf_wear_config, last_error));
        }
    }
    assert_true(refused > 100);
    /* the physical inputs refuse zero and negatives */
    const char *strict[] = {"velocity", "pressure", "yield_stress", "zone_length",
                            "layer_depth", "viscosity", "ultimate_strength", "stroke",
                            "rod_length", "rpm", "ring_pressure", "ring_width"};
    for (size_t i = 0; i < sizeof strict / sizeof strict[0]; i++) {
        qf_wear_config cfg;
        qf_wear_config_init(&cfg);
        assert_int_equal(qf_wear_config_set(&cfg, strict[i], 0.0), QF_ERR_OUT_OF_RANGE);
        assert_int_equal(qf_wear_config_set(&cfg, strict[i], -2.0), QF_ERR_OUT_OF_RANGE);
        assert_int_equal(qf_wear_config_set(&cfg, strict[i], NAN), QF_ERR_OUT_OF_RANGE);
    }
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    assert_int_equal(qf_wear_config_set(&cfg, "contact_fraction", NAN), QF_OK);
    assert_int_equal(qf_wear_config_set(&cfg, "contact_fraction", 1.5), QF_ERR_OUT_OF_RANGE);
    assert_int_equal(qf_wear_config_set(&cfg, "dimension", 3), QF_ERR_OUT_OF_RANGE);
    assert_int_equal(qf_wear_config_set(&cfg, "particles", 2.5), QF_ERR_OUT_OF_RANGE);
    assert_int_equal(qf_wear_config_set(&cfg, "nonsense", 1), QF_ERR_UNKNOWN_PARAMETER);
}

static void test_choices_by_name(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    char buf[64];
    assert_int_equal(qf_wear_config_set_string(&cfg, "layer_depth_source", "eq1"), QF_OK);
    assert_int_equal(qf_wear_config_get_string(&cfg, "layer_depth_source", buf, sizeof buf),
                     QF_OK);
    assert_string_equal(buf, "eq1");
    assert_int_equal(qf_wear_config_set_string(&cfg, "model", "montecarlo"), QF_OK);
    assert_int_equal(qf_wear_config_set_string(&cfg, "model", "exact"), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_wear_config_last_error(&cfg), "analytic|montecarlo"));
    assert_int_equal(qf_wear_config_set_string(&cfg, "contact_fraction", "auto"), QF_OK);
    assert_int_equal(qf_wear_config_set_string(&cfg, "pressure", "1 MPa"), QF_ERR_WRONG_TYPE);
    double v;
    assert_int_equal(qf_wear_config_set_string(&cfg, "pressure", "2e6"), QF_OK);
    assert_int_equal(qf_wear_config_get(&cfg, "pressure", &v), QF_OK);
    assert_close(v, 2e6, 0, 0);
}

/* validate and create refuse the combination and name it; the config stays as it was. */
static void expect_combination(const char *name, double value, const char *named)
{
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    assert_int_equal(qf_wear_config_set(&cfg, name, value), QF_OK);
    assert_int_equal(qf_wear_config_validate(&cfg), QF_ERR_OUT_OF_RANGE);
    if (strstr(qf_wear_config_last_error(&cfg), named) == NULL)
        fail_msg("'%s' does not name '%s'", qf_wear_config_last_error(&cfg), named);
    qf_wear *w = (qf_wear *)&cfg; /* must be overwritten with NULL */
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_int_equal(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_ERR_OUT_OF_RANGE);
    assert_null(w);
    assert_non_null(strstr(msg, named));
}

static void test_combinations(void **state)
{
    (void)state;
    expect_combination("pressure", 480e6, "pressure");     /* P = sigma_y */
    expect_combination("pressure", 500e6, "yield_stress"); /* P > sigma_y */
    expect_combination("zone_length", 20e-9, "zone_length"); /* L = h */
    expect_combination("zone_length", 1e-9, "layer_depth");  /* L < h */
    expect_combination("rod_length", 0.043, "rod_length");   /* lambda = 1 */
    expect_combination("ring_width", 1e-8, "ring_width");    /* b < h */
    expect_combination("gas_pressure_peak", 480e6, "gas_pressure_peak");
    /* the engine's zone is its ring face (zone_length = ring_width): the message names the
     * ring width, not the zone length the engine user never set */
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    assert_int_equal(qf_wear_config_set(&cfg, "ring_width", 1e-300), QF_OK);
    assert_int_equal(qf_wear_config_set(&cfg, "zone_length", 1e-300), QF_OK);
    assert_int_equal(qf_wear_config_validate(&cfg), QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_wear_config_last_error(&cfg), "'ring_width' = 1e-300"));
}

/* The defaults fit together: an MCA observation at the MCA's default pressure is a valid
 * input of a default wear estimator (the same material: sigma_y = the MCA's sigma_y2). */
static void test_defaults_fit_the_mca(void **state)
{
    (void)state;
    qf_mca_config mc;
    qf_wear_config wc;
    qf_mca_config_init(&mc);
    qf_wear_config_init(&wc);
    double p, sy2, sy, s0m, s0w;
    assert_int_equal(qf_mca_config_get(&mc, "pressure", &p), QF_OK);
    assert_int_equal(qf_mca_config_get(&mc, "yield_stress", &sy2), QF_OK);
    assert_int_equal(qf_mca_config_get(&mc, "ultimate_strength", &s0m), QF_OK);
    assert_int_equal(qf_wear_config_get(&wc, "yield_stress", &sy), QF_OK);
    assert_int_equal(qf_wear_config_get(&wc, "ultimate_strength", &s0w), QF_OK);
    assert_true(sy == sy2 && s0w == s0m);
    qf_wear *w = NULL;
    assert_int_equal(qf_wear_create(&wc, &w, NULL, 0), QF_OK);
    qf_observation o = {.struct_size = sizeof o};
    assert_int_equal(qf_wear_observe(w, &o), QF_OK);
    o.sliding_velocity = 5.0;
    o.normal_stress = p;
    assert_status(qf_wear_update(w, &o, 1e-9), QF_OK, qf_wear_last_error(w));
    qf_wear_destroy(w);
}

/* A given prefactor is applied and reported; with the Monte Carlo (which measures it) it is
 * refused; an older, shorter config (without the field) gets the automatic value. */
static void test_prefactor(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear *w = NULL;
    qf_wear_estimate a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    assert_int_equal(qf_wear_create(&cfg, &w, NULL, 0), QF_OK);
    assert_int_equal(qf_wear_estimate_get(w, &a), QF_OK);
    qf_wear_destroy(w);
    assert_true(a.prefactor == 1.0);
    assert_int_equal(qf_wear_config_set(&cfg, "prefactor", 5.5), QF_OK);
    assert_int_equal(qf_wear_create(&cfg, &w, NULL, 0), QF_OK);
    assert_int_equal(qf_wear_estimate_get(w, &b), QF_OK);
    assert_true(b.prefactor == 5.5);
    assert_close(b.wear_velocity, 5.5 * a.wear_velocity, 0, 1e-15);
    assert_true(b.paper_wear_velocity == a.paper_wear_velocity);
    qf_wear_destroy(w);
    assert_int_equal(qf_wear_config_set_string(&cfg, "model", "montecarlo"), QF_OK);
    assert_int_equal(qf_wear_config_validate(&cfg), QF_ERR_NOT_SUPPORTED);
    assert_non_null(strstr(qf_wear_config_last_error(&cfg), "'prefactor' = 5.5"));
    /* the struct of the first release ends with last_error */
    size_t old = offsetof(qf_wear_config, prefactor);
    qf_wear_config *small = calloc(1, sizeof *small);
    assert_int_equal(qf_wear_config_init_sized(small, old), QF_OK);
    assert_int_equal(qf_wear_create(small, &w, NULL, 0), QF_OK);
    assert_int_equal(qf_wear_estimate_get(w, &b), QF_OK);
    assert_true(b.prefactor == 1.0);
    double value;
    assert_int_equal(qf_wear_config_get(small, "prefactor", &value), QF_ERR_ABI_MISMATCH);
    qf_wear_destroy(w);
    free(small);
}

static void test_handle_survives_bad_inputs(void **state)
{
    (void)state;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear *w = NULL;
    assert_int_equal(qf_wear_create(&cfg, &w, NULL, 0), QF_OK);
    qf_wear_estimate e = {.struct_size = sizeof e};
    struct {
        double v, p, h;
        const char *named;
    } bad[] = {
        {NAN, 1e6, 20e-9, "velocity"},      {HUGE_VAL, 1e6, 20e-9, "velocity"},
        {-HUGE_VAL, 1e6, 20e-9, "velocity"}, {10, NAN, 20e-9, "pressure"},
        {10, -1, 20e-9, "pressure"},        {10, HUGE_VAL, 20e-9, "pressure"},
        {10, 480e6, 20e-9, "pressure"},     {10, 1e6, 0, "layer_depth"},
        {10, 1e6, -1e-9, "layer_depth"},    {10, 1e6, HUGE_VAL, "layer_depth"},
        {10, 1e6, 1.5e-3, "layer_depth"},   {10, 1e6, 2e-3, "zone_length"},
    };
    qf_observation before = {.struct_size = sizeof before}, after = {.struct_size = sizeof after};
    assert_int_equal(qf_wear_update_inputs(w, 10, 1e6, NAN, 1.0), QF_OK);
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_int_equal(qf_wear_evaluate(w, bad[i].v, bad[i].p, bad[i].h, &e),
                         QF_ERR_OUT_OF_RANGE);
        if (strstr(qf_wear_last_error(w), bad[i].named) == NULL)
            fail_msg("case %zu: '%s' does not name '%s'", i, qf_wear_last_error(w),
                     bad[i].named);
        assert_int_equal(qf_wear_observe(w, &before), QF_OK);
        assert_int_equal(qf_wear_update_inputs(w, bad[i].v, bad[i].p, bad[i].h, 1.0),
                         QF_ERR_OUT_OF_RANGE);
        assert_non_null(strstr(qf_wear_last_error(w), bad[i].named));
        assert_int_equal(qf_wear_observe(w, &after), QF_OK);
        assert_memory_equal(&before, &after, sizeof before);
        /* still usable */
        assert_int_equal(qf_wear_evaluate(w, 10, 1e6, NAN, &e), QF_OK);
    }
    const double bad_dt[] = {NAN, HUGE_VAL, -1};
    for (size_t i = 0; i < 3; i++) {
        assert_int_equal(qf_wear_update_inputs(w, 10, 1e6, NAN, bad_dt[i]), QF_ERR_OUT_OF_RANGE);
        assert_non_null(strstr(qf_wear_last_error(w), "dt"));
    }
    assert_int_equal(qf_wear_update_inputs(w, 10, 1e6, NAN, 1.0), QF_OK);
    assert_int_equal(qf_wear_observe(w, &after), QF_OK);
    assert_int_equal(after.step, 2);
    qf_wear_destroy(w);
    qf_wear_destroy(NULL);
}

static void test_null_and_abi(void **state)
{
    (void)state;
    assert_int_equal(qf_wear_config_init_sized(NULL, sizeof(qf_wear_config)),
                     QF_ERR_NULL_ARGUMENT);
    qf_wear_config cfg;
    assert_int_equal(qf_wear_config_init_sized(&cfg, 16), QF_ERR_ABI_MISMATCH);
    assert_int_equal(qf_wear_create(NULL, NULL, NULL, 0), QF_ERR_NULL_ARGUMENT);
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_int_equal(qf_wear_create(NULL, &w, msg, sizeof msg), QF_ERR_NULL_ARGUMENT);
    qf_wear_config_init(&cfg);
    assert_int_equal(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK);
    qf_wear_estimate e = {.struct_size = 3};
    assert_int_equal(qf_wear_estimate_get(w, &e), QF_ERR_ABI_MISMATCH);
    /* a short record gets only its leading fields */
    qf_wear_estimate shortrec;
    memset(&shortrec, 0xab, sizeof shortrec);
    shortrec.struct_size = offsetof(qf_wear_estimate, zone_length);
    assert_int_equal(qf_wear_estimate_get(w, &shortrec), QF_OK);
    assert_close(shortrec.velocity, 10, 0, 0);
    unsigned char tail[8];
    memset(tail, 0xab, sizeof tail);
    assert_memory_equal(&shortrec.zone_length, tail, sizeof tail);
    qf_wear_config back = {.struct_size = sizeof back};
    assert_int_equal(qf_wear_get_config(w, &back), QF_OK);
    assert_close(back.pressure, cfg.pressure, 0, 0);
    assert_string_equal(qf_wear_last_error(NULL), "");
    assert_int_equal(qf_wear_estimate_size(), sizeof(qf_wear_estimate));
    assert_int_equal(qf_wear_mc_result_size(), sizeof(qf_wear_mc_result));
    assert_int_equal(qf_wear_engine_result_size(), sizeof(qf_wear_engine_result));
    assert_int_equal(qf_wear_engine_point_size(), sizeof(qf_wear_engine_point));
    qf_wear_destroy(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rows_tile_the_struct),
        cmocka_unit_test(test_table_covers_config),
        cmocka_unit_test(test_bad_values_named),
        cmocka_unit_test(test_choices_by_name),
        cmocka_unit_test(test_combinations),
        cmocka_unit_test(test_defaults_fit_the_mca),
        cmocka_unit_test(test_prefactor),
        cmocka_unit_test(test_handle_survives_bad_inputs),
        cmocka_unit_test(test_null_and_abi),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
