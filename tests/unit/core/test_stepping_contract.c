/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * What every model's stepping calls share, tried on each model through its public API:
 * - the step budget at the edge: a call of 2^42 steps (or a span of 2^42 steps) starts (an
 *   observer stops it after its first step), one of 2^42 + 1 is refused before any step with
 *   the numbers named; spans that overflowed a step count before (1e30 s, dt = 1e-300 s);
 * - the last error is cleared by a successful stepping call after a failed one;
 * - an observation's fields that a model does not know are NaN (each starts from the blank
 *   observation, so a field appended later is NaN too), pulled and pushed alike;
 * - one seed convention: 1 to 2^32 - 1 (GSL's mt19937 keeps 32 bits and maps 0 to 4357).
 */
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static const double two42 = 4398046511104.0; /* 2^42 = QF_MAX_STEPS_PER_CALL */

typedef struct model {
    const char *name;
    void *(*create)(void);
    void (*destroy)(void *);
    qf_status (*step)(void *, uint64_t);
    qf_status (*advance)(void *, double); /* the wear has none: NULL */
    qf_status (*set_observer)(void *, qf_observe_fn, void *, uint64_t);
    qf_status (*observe)(const void *, qf_observation *);
    const char *(*last_error)(const void *);
    double dt; /* the step the model takes (the wear's step call is given it) */
} model;

static void assert_mentions(const char *text, const char *needle)
{
    if (strstr(text, needle) == NULL) {
        print_error("\"%s\" does not mention \"%s\"\n", text, needle);
        fail();
    }
}

/* ---- the four models behind one shape ---------------------------------------------------- */

static void *chain_create(void)
{
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    qf_chain_config_set_string(&cfg, "units", "reduced"); /* dt and spans of the reduced set */
    qf_chain_config_set(&cfg, "layers", 4);
    qf_chain *c = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_chain_create(&cfg, &c, msg, sizeof msg), QF_OK, msg);
    return c;
}
static void chain_destroy(void *h) { qf_chain_destroy(h); }
static qf_status chain_step(void *h, uint64_t n) { return qf_chain_step(h, n); }
static qf_status chain_advance(void *h, double t) { return qf_chain_advance(h, t); }
static qf_status chain_observer(void *h, qf_observe_fn fn, void *u, uint64_t every)
{
    return qf_chain_set_observer(h, fn, u, every);
}
static qf_status chain_observe(const void *h, qf_observation *o) { return qf_chain_observe(h, o); }
static const char *chain_error(const void *h) { return qf_chain_last_error(h); }

static void *mca_create(void)
{
    qf_mca_config cfg;
    qf_mca_config_init(&cfg);
    qf_mca_config_set(&cfg, "columns", 6);
    qf_mca_config_set(&cfg, "rows", 6);
    qf_mca_config_set(&cfg, "dt", 1e-14);
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&cfg, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}
static void mca_destroy(void *h) { qf_mca_destroy(h); }
static qf_status mca_step(void *h, uint64_t n) { return qf_mca_step(h, n); }
static qf_status mca_advance(void *h, double t) { return qf_mca_advance(h, t); }
static qf_status mca_observer(void *h, qf_observe_fn fn, void *u, uint64_t every)
{
    return qf_mca_set_observer(h, fn, u, every);
}
static qf_status mca_observe(const void *h, qf_observation *o) { return qf_mca_observe(h, o); }
static const char *mca_error(const void *h) { return qf_mca_last_error(h); }

static void *surface_create(void)
{
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "points", 16);
    qf_surface *s = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_create(&cfg, &s, msg, sizeof msg), QF_OK, msg);
    return s;
}
static void surface_destroy(void *h) { qf_surface_destroy(h); }
static qf_status surface_step(void *h, uint64_t n) { return qf_surface_step(h, n); }
static qf_status surface_advance(void *h, double t) { return qf_surface_advance(h, t); }
static qf_status surface_observer(void *h, qf_observe_fn fn, void *u, uint64_t every)
{
    return qf_surface_set_observer(h, fn, u, every);
}
static qf_status surface_observe(const void *h, qf_observation *o)
{
    return qf_surface_observe(h, o);
}
static const char *surface_error(const void *h) { return qf_surface_last_error(h); }

static void *wear_create(void)
{
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_wear_create(&cfg, &w, msg, sizeof msg), QF_OK, msg);
    return w;
}
static void wear_destroy(void *h) { qf_wear_destroy(h); }
static qf_status wear_step(void *h, uint64_t n) { return qf_wear_step(h, n, 1.0); }
static qf_status wear_observer(void *h, qf_observe_fn fn, void *u, uint64_t every)
{
    return qf_wear_set_observer(h, fn, u, every);
}
static qf_status wear_observe(const void *h, qf_observation *o) { return qf_wear_observe(h, o); }
static const char *wear_error(const void *h) { return qf_wear_last_error(h); }

static const model models[] = {
    {"chain", chain_create, chain_destroy, chain_step, chain_advance, chain_observer,
     chain_observe, chain_error, 0.005}, /* the automatic dt of the defaults: 0.25/(k V) */
    {"mca", mca_create, mca_destroy, mca_step, mca_advance, mca_observer, mca_observe,
     mca_error, 1e-14},
    {"surface", surface_create, surface_destroy, surface_step, surface_advance,
     surface_observer, surface_observe, surface_error, 1e-3},
    {"wear", wear_create, wear_destroy, wear_step, NULL, wear_observer, wear_observe,
     wear_error, 1.0},
};
#define MODELS (sizeof models / sizeof models[0])

static int stop_at_once(const qf_observation *o, void *user)
{
    (void)o;
    (void)user;
    return 1;
}

static uint64_t steps_of(const model *md, const void *h)
{
    qf_observation o = {.struct_size = sizeof o};
    assert_status(md->observe(h, &o), QF_OK, md->name);
    return o.step;
}

/* ---- the budget --------------------------------------------------------------------------- */

static void test_budget_of_every_model(void **state)
{
    (void)state;
    for (size_t k = 0; k < MODELS; k++) {
        const model *md = &models[k];
        void *h = md->create();
        assert_status(md->set_observer(h, stop_at_once, NULL, 1), QF_OK, md->name);
        /* 2^42 + 1 steps: refused before a step, naming the count and the budget */
        assert_status(md->step(h, QF_MAX_STEPS_PER_CALL + 1), QF_ERR_OUT_OF_RANGE,
                      md->last_error(h));
        assert_mentions(md->last_error(h), "n = 4398046511105 steps");
        assert_mentions(md->last_error(h), "2^42");
        assert_true(steps_of(md, h) == 0);
        assert_status(md->step(h, UINT64_MAX), QF_ERR_OUT_OF_RANGE, md->last_error(h));
        /* 2^42 steps: the call starts (and the observer stops it after the first) */
        assert_status(md->step(h, QF_MAX_STEPS_PER_CALL), QF_STOPPED, md->last_error(h));
        assert_true(steps_of(md, h) == 1);
        if (md->advance) {
            double dt = md->dt;
            /* a span of 2^42 + 1 steps from t = dt: refused; of 2^42 - 1 steps: starts */
            assert_status(md->advance(h, (two42 + 1) * dt), QF_ERR_OUT_OF_RANGE,
                          md->last_error(h));
            assert_mentions(md->last_error(h), "in steps of dt");
            assert_mentions(md->last_error(h), "at most 2^42 = 4398046511104 steps");
            assert_true(steps_of(md, h) == 1);
            assert_status(md->advance(h, (two42 - 1) * dt), QF_STOPPED, md->last_error(h));
            assert_true(steps_of(md, h) == 2);
            /* what overflowed a step count or ran until killed before */
            assert_status(md->advance(h, 1e30), QF_ERR_OUT_OF_RANGE, md->last_error(h));
            assert_status(md->advance(h, 1e17), QF_ERR_OUT_OF_RANGE, md->last_error(h));
            assert_status(md->advance(h, 1.7e308), QF_ERR_OUT_OF_RANGE, md->last_error(h));
            assert_true(steps_of(md, h) == 2);
        }
        md->destroy(h);
    }
}

/* The chain's fixed dt = 1e-300: run and advance(1) ran one step over the whole span. */
static void test_chain_tiny_step(void **state)
{
    (void)state;
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    qf_chain_config_set_string(&cfg, "units", "reduced"); /* dt and spans of the reduced set */
    qf_chain_config_set(&cfg, "layers", 4);
    qf_chain_config_set(&cfg, "dt", 1e-300);
    qf_chain *c = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_chain_create(&cfg, &c, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_chain_run(c), QF_ERR_OUT_OF_RANGE, qf_chain_last_error(c));
    assert_mentions(qf_chain_last_error(c), "qf_chain_run (fixed dt): 12000 s in steps of dt = 1e-300 s");
    assert_mentions(qf_chain_last_error(c), "1.2e+304 steps");
    assert_status(qf_chain_advance(c, 1), QF_ERR_OUT_OF_RANGE, qf_chain_last_error(c));
    assert_mentions(qf_chain_last_error(c), "1e+300 steps");
    qf_observation o = {.struct_size = sizeof o};
    assert_status(qf_chain_observe(c, &o), QF_OK, "observe");
    assert_true(o.step == 0 && o.time == 0);
    assert_status(qf_chain_step(c, 3), QF_OK, qf_chain_last_error(c)); /* still usable */
    qf_chain_destroy(c);
}

/* The clock: a wear update of 1e-10 s at t = 1e10 s would not move the time. */
static void test_wear_clock(void **state)
{
    (void)state;
    qf_wear *w = wear_create();
    assert_status(qf_wear_update_inputs(w, 10, 1e6, NAN, 1e10), QF_OK, qf_wear_last_error(w));
    uint64_t before, after;
    qf_wear_state_hash(w, &before);
    assert_status(qf_wear_update_inputs(w, 10, 1e6, NAN, 1e-10), QF_ERR_OUT_OF_RANGE,
                  qf_wear_last_error(w));
    assert_mentions(qf_wear_last_error(w), "dt = 1e-10 s is below the resolution of the clock");
    assert_status(qf_wear_step(w, 5, 1e-10), QF_ERR_OUT_OF_RANGE, qf_wear_last_error(w));
    qf_wear_state_hash(w, &after);
    assert_true(before == after);
    assert_status(qf_wear_update_inputs(w, 10, 1e6, NAN, 1e-2), QF_OK, qf_wear_last_error(w));
    qf_wear_destroy(w);
}

/* ---- the last error ----------------------------------------------------------------------- */

static void test_last_error_cleared_by_success(void **state)
{
    (void)state;
    for (size_t k = 0; k < MODELS; k++) {
        const model *md = &models[k];
        void *h = md->create();
        assert_status(md->step(h, UINT64_MAX), QF_ERR_OUT_OF_RANGE, md->name);
        assert_true(md->last_error(h)[0] != '\0');
        /* a setter keeps the message of the failed call ... */
        assert_status(md->set_observer(h, NULL, NULL, 1), QF_OK, md->name);
        assert_true(md->last_error(h)[0] != '\0');
        /* ... a successful stepping call clears it */
        assert_status(md->step(h, 1), QF_OK, md->last_error(h));
        assert_string_equal(md->last_error(h), "");
        if (md->advance) {
            assert_status(md->advance(h, -1), QF_ERR_OUT_OF_RANGE, md->name);
            assert_true(md->last_error(h)[0] != '\0');
            assert_status(md->advance(h, md->dt), QF_OK, md->last_error(h));
            assert_string_equal(md->last_error(h), "");
        }
        md->destroy(h);
    }
    /* the wear's updates too (a stale message stayed after a successful one) */
    qf_wear *w = wear_create();
    assert_status(qf_wear_update_inputs(w, 10, 1e6, NAN, -1), QF_ERR_OUT_OF_RANGE, "update");
    assert_mentions(qf_wear_last_error(w), "'dt'");
    assert_status(qf_wear_update_inputs(w, 10, 1e6, NAN, 1), QF_OK, qf_wear_last_error(w));
    assert_string_equal(qf_wear_last_error(w), "");
    qf_wear_destroy(w);
}

/* ---- observations: what a model does not know is NaN -------------------------------------- */

typedef struct pushed {
    qf_observation last;
} pushed;

static int keep(const qf_observation *o, void *user)
{
    ((pushed *)user)->last = *o;
    return 0;
}

/* The offsets of the fields model k cannot know. */
static size_t unknown_fields(size_t k, size_t *at)
{
    size_t n = 0;
#define F(field) at[n++] = offsetof(qf_observation, field)
    switch (k) {
    case 0: /* chain */
        F(wear_velocity), F(worn_depth);
        break;
    case 1: /* mca (friction set-up): the layer, the wear */
        F(layer_depth), F(wear_velocity), F(worn_depth);
        break;
    case 2: /* surface */
        F(normal_stress), F(shear_stress), F(friction_coefficient), F(wear_velocity),
            F(worn_depth), F(kinetic_energy), F(potential_energy), F(input_work),
            F(dissipated_energy);
        break;
    default: /* wear */
        F(shear_stress), F(friction_coefficient), F(kinetic_energy), F(potential_energy),
            F(input_work), F(dissipated_energy);
    }
#undef F
    return n;
}

static void assert_unknown_nan(const model *md, size_t k, const qf_observation *o)
{
    size_t at[16], n = unknown_fields(k, at);
    for (size_t i = 0; i < n; i++) {
        double v;
        memcpy(&v, (const char *)o + at[i], sizeof v);
        if (!isnan(v)) {
            print_error("%s: the field at offset %zu is %g, not NaN\n", md->name, at[i], v);
            fail();
        }
    }
    assert_true(o->struct_size == sizeof *o);
}

static void test_unknown_fields_are_nan(void **state)
{
    (void)state;
    for (size_t k = 0; k < MODELS; k++) {
        const model *md = &models[k];
        void *h = md->create();
        pushed p;
        memset(&p, 0x5a, sizeof p);
        assert_status(md->set_observer(h, keep, &p, 1), QF_OK, md->name);
        assert_status(md->step(h, 2), QF_OK, md->last_error(h));
        assert_unknown_nan(md, k, &p.last);
        qf_observation o;
        memset(&o, 0x5a, sizeof o); /* garbage where the model would forget a field */
        o.struct_size = sizeof o;
        assert_status(md->observe(h, &o), QF_OK, md->name);
        assert_unknown_nan(md, k, &o);
        assert_true(o.step == 2 && p.last.step == 2);
        md->destroy(h);
    }
}

/* ---- seeds -------------------------------------------------------------------------------- */

typedef qf_status (*find_fn)(const char *, size_t *);
typedef qf_status (*info_fn)(size_t, qf_param_info *);

static void test_one_seed_convention(void **state)
{
    (void)state;
    const struct {
        const char *name;
        find_fn find;
        info_fn info;
    } tables[] = {{"chain", qf_chain_param_find, qf_chain_param_info},
                  {"mca", qf_mca_param_find, qf_mca_param_info},
                  {"surface", qf_surface_param_find, qf_surface_param_info},
                  {"wear", qf_wear_param_find, qf_wear_param_info}};
    for (size_t k = 0; k < 4; k++) {
        size_t i;
        assert_status(tables[k].find("seed", &i), QF_OK, tables[k].name);
        qf_param_info info = {.struct_size = sizeof info};
        assert_status(tables[k].info(i, &info), QF_OK, tables[k].name);
        assert_int_equal(info.kind, QF_PARAM_INTEGER);
        assert_true(info.lower == 1 && info.upper == 4294967295.0);
        assert_true((info.flags & (QF_PARAM_LOWER_INCLUSIVE | QF_PARAM_UPPER_INCLUSIVE)) ==
                    (QF_PARAM_LOWER_INCLUSIVE | QF_PARAM_UPPER_INCLUSIVE));
        assert_true(info.default_value == 1);
    }
    /* the MCA's aliases: 0 (= 4357 in GSL) and 2^32 + 1 (= 1) are refused with the bound */
    qf_mca_config cfg;
    qf_mca_config_init(&cfg);
    assert_status(qf_mca_config_set(&cfg, "seed", 0), QF_ERR_OUT_OF_RANGE, "seed 0");
    assert_mentions(qf_mca_config_last_error(&cfg), "'seed' = 0");
    assert_mentions(qf_mca_config_last_error(&cfg), ">= 1");
    assert_status(qf_mca_config_set(&cfg, "seed", 4294967297.0), QF_ERR_OUT_OF_RANGE, "2^32+1");
    assert_mentions(qf_mca_config_last_error(&cfg), "<= 4294967295");
    assert_true(cfg.seed == 1); /* unchanged */
    /* and the seeds in range give distinct streams, as the other models' do */
    uint64_t hash[3];
    const double seeds[] = {1, 4357, 4294967295.0};
    for (int j = 0; j < 3; j++) {
        qf_mca_config_init(&cfg);
        qf_mca_config_set(&cfg, "columns", 6);
        qf_mca_config_set(&cfg, "rows", 6);
        qf_mca_config_set(&cfg, "velocity_noise", 1.0);
        assert_status(qf_mca_config_set(&cfg, "seed", seeds[j]), QF_OK, cfg.last_error);
        qf_mca *m = NULL;
        char msg[QF_ERROR_MESSAGE_SIZE];
        assert_status(qf_mca_create(&cfg, &m, msg, sizeof msg), QF_OK, msg);
        qf_mca_state_hash(m, &hash[j]);
        qf_mca_destroy(m);
    }
    assert_true(hash[0] != hash[1] && hash[0] != hash[2] && hash[1] != hash[2]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_budget_of_every_model),
        cmocka_unit_test(test_chain_tiny_step),
        cmocka_unit_test(test_wear_clock),
        cmocka_unit_test(test_last_error_cleared_by_success),
        cmocka_unit_test(test_unknown_fields_are_nan),
        cmocka_unit_test(test_one_seed_convention),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
