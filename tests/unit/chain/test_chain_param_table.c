/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The chain's parameter table covers every field of qf_chain_config, and the public
 * introspection and set/get functions agree with it row by row.
 */
#include <stdio.h>

#include "chain_contract.h"

static int by_offset(const void *a, const void *b)
{
    size_t x = (*(const qf_param_def *const *)a)->offset;
    size_t y = (*(const qf_param_def *const *)b)->offset;
    return x < y ? -1 : x > y;
}

/* struct_size + one 8-byte field per row + last_error + the appended rows tile the struct:
 * no gap, no overlap; the smallest struct accepted is the first one, ending at last_error. */
static void test_rows_tile_the_struct(void **state)
{
    (void)state;
    const qf_param_table *t = &qf_chain_param_table;
    assert_int_equal(t->config_size, sizeof(qf_chain_config));
    assert_int_equal(t->error_offset, offsetof(qf_chain_config, last_error));
    assert_true(t->min_size <= t->config_size);
    assert_int_equal(t->min_size, t->error_offset + QF_ERROR_MESSAGE_SIZE);
    assert_int_equal(t->min_size, offsetof(qf_chain_config, units));
    assert_int_equal(offsetof(qf_chain_config, struct_size), 0);
    assert_int_equal(sizeof(((qf_chain_config *)0)->struct_size), 8);

    const qf_param_def *sorted[64];
    assert_true(t->count > 0 && t->count <= 64);
    for (size_t i = 0; i < t->count; i++)
        sorted[i] = &t->defs[i];
    qsort(sorted, t->count, sizeof sorted[0], by_offset);
    size_t next = sizeof(size_t);
    for (size_t i = 0; i < t->count; i++) {
        if (sorted[i]->offset != next) {
            print_error("row '%s' at offset %zu, expected %zu (gap or overlap)\n",
                        sorted[i]->name, sorted[i]->offset, next);
            fail();
        }
        next += 8;
        if (next == t->error_offset)
            next += QF_ERROR_MESSAGE_SIZE;
    }
    assert_int_equal(next, sizeof(qf_chain_config));
}

/* Each row's kind matches the C type of the field it names (double for REAL, int64_t
 * otherwise); every row is checked (a new field without a line here fails). */
static void test_kinds_match_field_types(void **state)
{
    (void)state;
    qf_chain_config cfg;
    size_t checked = 0;
#define KIND_OF_(field) _Generic((cfg.field), double: QF_PARAM_REAL, int64_t: -1)
#define CHECK_(field)                                                                          \
    do {                                                                                       \
        size_t i_;                                                                             \
        assert_int_equal(qf_chain_param_find(#field, &i_), QF_OK);                             \
        assert_int_equal(row_at(i_)->offset, offsetof(qf_chain_config, field));                \
        assert_int_equal(sizeof cfg.field, 8);                                                 \
        if (KIND_OF_(field) == QF_PARAM_REAL)                                                  \
            assert_int_equal(row_at(i_)->kind, QF_PARAM_REAL);                                 \
        else                                                                                   \
            assert_true(row_at(i_)->kind == QF_PARAM_INTEGER ||                                \
                        row_at(i_)->kind == QF_PARAM_CHOICE);                                  \
        checked++;                                                                             \
    } while (0)
    CHECK_(layers);
    CHECK_(sheet_mass);
    CHECK_(amplitude);
    CHECK_(period);
    CHECK_(spacing);
    CHECK_(damping);
    CHECK_(bottom_damping);
    CHECK_(bottom_interface);
    CHECK_(pressure);
    CHECK_(drive);
    CHECK_(velocity);
    CHECK_(ramp_time);
    CHECK_(shear_stress);
    CHECK_(integrator);
    CHECK_(dt);
    CHECK_(rtol);
    CHECK_(atol);
    CHECK_(duration);
    CHECK_(average_time);
    CHECK_(initial_noise);
    CHECK_(seed);
    CHECK_(units);
    CHECK_(diameter);
    CHECK_(density);
    CHECK_(youngs_modulus);
    CHECK_(poisson_ratio);
    CHECK_(ultimate_strength);
    CHECK_(viscosity);
#undef CHECK_
#undef KIND_OF_
    assert_int_equal(checked, qf_chain_param_count());
}

/* Unique names, a unit, a doc, a default within bounds, parseable choices. */
static void test_rows_are_complete(void **state)
{
    (void)state;
    size_t n = qf_chain_param_count();
    assert_int_equal(n, qf_chain_param_table.count);
    for (size_t i = 0; i < n; i++) {
        const qf_param_def *d = row_at(i);
        assert_non_null(d->name);
        assert_true(strlen(d->name) > 0);
        for (const char *p = d->name; *p; p++)
            assert_true(islower((unsigned char)*p) || isdigit((unsigned char)*p) || *p == '_');
        for (size_t j = 0; j < i; j++)
            assert_string_not_equal(d->name, row_at(j)->name);
        assert_non_null(d->doc);
        assert_true(strlen(d->doc) > 10);
        assert_null(strchr(d->doc, '\n'));
        assert_non_null(d->unit);
        assert_true(d->kind == QF_PARAM_REAL || d->kind == QF_PARAM_INTEGER ||
                    d->kind == QF_PARAM_CHOICE);
        assert_false(isnan(d->lower) || isnan(d->upper));
        assert_true(d->lower <= d->upper);
        if (isnan(d->default_value)) {
            assert_true(d->flags & QF_PARAM_NAN_IS_AUTO);
        } else if (!row_accepts(d, d->default_value)) {
            print_error("default %g of '%s' is outside its bounds\n", d->default_value, d->name);
            fail();
        }
        if (d->kind == QF_PARAM_CHOICE) {
            assert_string_equal(d->unit, "");
            assert_non_null(d->choices);
            assert_false(d->flags & QF_PARAM_NAN_IS_AUTO);
            size_t count = choice_total(d->choices);
            /* the advertised bounds are the index range */
            assert_true(d->lower == 0 && d->upper == (double)(count - 1));
            assert_int_equal(d->flags & QF_GE_LE, QF_GE_LE);
            /* names are non-empty and distinct */
            char names[256];
            assert_true(strlen(d->choices) < sizeof names);
            strcpy(names, d->choices);
            const char *seen[16];
            size_t k = 0;
            for (char *tok = strtok(names, "|"); tok; tok = strtok(NULL, "|")) {
                assert_true(k < 16);
                for (size_t j = 0; j < k; j++)
                    assert_string_not_equal(tok, seen[j]);
                seen[k++] = tok;
            }
            assert_int_equal(k, count);
            assert_null(strstr(d->choices, "||"));
            assert_true(d->choices[0] != '|' && d->choices[strlen(d->choices) - 1] != '|');
        } else {
            assert_true(strlen(d->unit) > 0);
            assert_null(d->choices);
        }
        if (d->kind == QF_PARAM_INTEGER) {
            assert_true(d->lower == floor(d->lower) || isinf(d->lower));
            /* an int64_t field cannot hold NaN: "auto" is for real rows only */
            assert_false(d->flags & QF_PARAM_NAN_IS_AUTO);
        }
    }
}

/* param_info copies the row; param_find finds it back; bad index and small info refused. */
static void test_info_find_round_trip(void **state)
{
    (void)state;
    size_t n = qf_chain_param_count();
    for (size_t i = 0; i < n; i++) {
        qf_param_info info;
        memset(&info, 0, sizeof info);
        info.struct_size = sizeof info;
        assert_int_equal(qf_chain_param_info(i, &info), QF_OK);
        const qf_param_def *d = row_at(i);
        assert_string_equal(info.name, d->name);
        assert_string_equal(info.unit, d->unit);
        assert_string_equal(info.doc, d->doc);
        assert_int_equal(info.kind, d->kind);
        assert_int_equal(info.flags, d->flags);
        assert_memory_equal(&info.default_value, &d->default_value, sizeof(double));
        assert_true(info.lower == d->lower && info.upper == d->upper);
        assert_ptr_equal(info.choices, d->choices);
        size_t index = n + 7;
        assert_int_equal(qf_chain_param_find(info.name, &index), QF_OK);
        assert_int_equal(index, i);
    }
    qf_param_info info;
    info.struct_size = sizeof info;
    assert_int_equal(qf_chain_param_info(n, &info), QF_ERR_OUT_OF_RANGE);
    assert_int_equal(qf_chain_param_info((size_t)-1, &info), QF_ERR_OUT_OF_RANGE);
    info.struct_size = sizeof(size_t);
    assert_int_equal(qf_chain_param_info(0, &info), QF_ERR_ABI_MISMATCH);
}

/* config_init writes the table's defaults into every field and an empty message. */
static void test_init_gives_defaults(void **state)
{
    (void)state;
    qf_chain_config cfg;
    memset(&cfg, 0xA5, sizeof cfg);
    assert_int_equal(qf_chain_config_init(&cfg), QF_OK);
    assert_int_equal(cfg.struct_size, sizeof cfg);
    assert_string_equal(qf_chain_config_last_error(&cfg), "");
    for (size_t i = 0; i < qf_chain_param_count(); i++) {
        const qf_param_def *d = row_at(i);
        const char *field = (const char *)&cfg + d->offset;
        if (d->kind == QF_PARAM_REAL) {
            double v;
            memcpy(&v, field, sizeof v);
            if (isnan(d->default_value))
                assert_true(isnan(v));
            else
                assert_true(v == d->default_value);
        } else {
            int64_t v;
            memcpy(&v, field, sizeof v);
            assert_true((double)v == d->default_value);
        }
        double got = 0;
        assert_int_equal(qf_chain_config_get(&cfg, d->name, &got), QF_OK);
        assert_true(isnan(d->default_value) ? isnan(got) : got == d->default_value);
    }
    assert_int_equal(qf_chain_config_size(), sizeof cfg);
    /* the whole default config is valid */
    assert_status(qf_chain_config_validate(&cfg), QF_OK, qf_chain_config_last_error(&cfg));
}

/* A legal value different from the default, for the round trips. */
static double other_value(const qf_param_def *d)
{
    if (d->kind == QF_PARAM_CHOICE)
        return fmod(d->default_value + 1, (double)choice_total(d->choices));
    const double candidates[] = {
        d->default_value + 1, d->default_value - 1, 0.7317 * d->default_value,
        0.7317,               1.37e-3,              0.5 * (d->lower + d->upper),
        d->lower + 0.25,      d->upper - 0.25,
    };
    for (size_t i = 0; i < sizeof candidates / sizeof candidates[0]; i++) {
        double v = candidates[i];
        if (d->kind == QF_PARAM_INTEGER)
            v = floor(v);
        if (isfinite(v) && v != d->default_value && row_accepts(d, v))
            return v;
    }
    print_error("no legal second value found for '%s'\n", d->name);
    fail();
    return NAN;
}

/* Only the named field changes; get reads back exactly what set stored. */
static void test_set_get_round_trip(void **state)
{
    (void)state;
    for (size_t i = 0; i < qf_chain_param_count(); i++) {
        const qf_param_def *d = row_at(i);
        qf_chain_config cfg, before;
        qf_chain_config_init(&cfg);
        before = cfg;
        double v = other_value(d);
        assert_status(qf_chain_config_set(&cfg, d->name, v), QF_OK,
                      qf_chain_config_last_error(&cfg));
        double got = NAN;
        assert_int_equal(qf_chain_config_get(&cfg, d->name, &got), QF_OK);
        assert_true(got == v);
        /* every other byte is as before */
        const unsigned char *a = (const unsigned char *)&cfg, *b = (const unsigned char *)&before;
        for (size_t k = 0; k < offsetof(qf_chain_config, last_error); k++)
            if (k < d->offset || k >= d->offset + 8)
                assert_int_equal(a[k], b[k]);
        /* NaN means auto where allowed, and reads back as NaN */
        if (d->flags & QF_PARAM_NAN_IS_AUTO) {
            assert_int_equal(qf_chain_config_set(&cfg, d->name, NAN), QF_OK);
            assert_int_equal(qf_chain_config_get(&cfg, d->name, &got), QF_OK);
            assert_true(isnan(got));
        }
    }
}

/* Text round trip: numbers exactly through "%.17g", choices by name. */
static void test_string_round_trip(void **state)
{
    (void)state;
    for (size_t i = 0; i < qf_chain_param_count(); i++) {
        const qf_param_def *d = row_at(i);
        qf_chain_config cfg, copy;
        qf_chain_config_init(&cfg);
        qf_chain_config_init(&copy);
        char text[64];
        if (d->kind == QF_PARAM_CHOICE) {
            char names[256];
            strcpy(names, d->choices);
            double index = 0;
            for (char *tok = strtok(names, "|"); tok; tok = strtok(NULL, "|"), index++) {
                assert_status(qf_chain_config_set_string(&cfg, d->name, tok), QF_OK,
                              qf_chain_config_last_error(&cfg));
                double got = -1;
                assert_int_equal(qf_chain_config_get(&cfg, d->name, &got), QF_OK);
                assert_true(got == index);
                assert_int_equal(qf_chain_config_get_string(&cfg, d->name, text, sizeof text),
                                 QF_OK);
                assert_string_equal(text, tok);
                /* a buffer one byte short of the name is refused, not silently truncated */
                assert_int_equal(qf_chain_config_get_string(&cfg, d->name, text, strlen(tok)),
                                 QF_ERR_BUFFER_TOO_SMALL);
            }
            continue;
        }
        double v = other_value(d);
        if (d->kind == QF_PARAM_REAL)
            v = nextafter(v, HUGE_VAL); /* needs all 17 digits */
        if (!row_accepts(d, v))
            v = other_value(d);
        assert_int_equal(qf_chain_config_set(&cfg, d->name, v), QF_OK);
        assert_int_equal(qf_chain_config_get_string(&cfg, d->name, text, sizeof text), QF_OK);
        if (d->kind == QF_PARAM_REAL) {
            char expect[64];
            snprintf(expect, sizeof expect, "%.17g", v);
            assert_string_equal(text, expect);
        } else {
            assert_null(strpbrk(text, ".eE"));
        }
        assert_status(qf_chain_config_set_string(&copy, d->name, text), QF_OK,
                      qf_chain_config_last_error(&copy));
        double got = NAN;
        assert_int_equal(qf_chain_config_get(&copy, d->name, &got), QF_OK);
        assert_true(got == v);
        /* too small a buffer is reported */
        assert_int_equal(qf_chain_config_get_string(&cfg, d->name, text, strlen(text)),
                         QF_ERR_BUFFER_TOO_SMALL);
        /* automatic values travel as "auto" */
        if (d->flags & QF_PARAM_NAN_IS_AUTO) {
            assert_int_equal(qf_chain_config_set(&cfg, d->name, NAN), QF_OK);
            assert_int_equal(qf_chain_config_get_string(&cfg, d->name, text, sizeof text),
                             QF_OK);
            assert_string_equal(text, "auto");
            assert_int_equal(qf_chain_config_set_string(&copy, d->name, "auto"), QF_OK);
            assert_int_equal(qf_chain_config_get(&copy, d->name, &got), QF_OK);
            assert_true(isnan(got));
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rows_tile_the_struct),
        cmocka_unit_test(test_kinds_match_field_types),
        cmocka_unit_test(test_rows_are_complete),
        cmocka_unit_test(test_info_find_round_trip),
        cmocka_unit_test(test_init_gives_defaults),
        cmocka_unit_test(test_set_get_round_trip),
        cmocka_unit_test(test_string_round_trip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
