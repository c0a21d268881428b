/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * qf_mca_set_array: the state a copy gave, set again, changes no bit of the hash and none of
 * the future (the forces, pair strains and contacts it makes again are the step's); a state
 * set into a handle that had left it continues as the original does; a set state moves the
 * ledger's start energy so that its residual stays; every refusal names the array, the index,
 * the value and the bound, and changes nothing.
 */
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "qf_test_state.h"
#include "quasifluid/quasifluid.h"

static const int settable[] = {QF_MCA_POSITIONS, QF_MCA_VELOCITIES, QF_MCA_ANGLES,
                               QF_MCA_OMEGAS};
#define SETTABLE (sizeof settable / sizeof *settable)

/* The friction set-up of 8 x 8 automata (or 16 x 16 with every material feature). */
static qf_mca_config config(const char *boundary, const char *plasticity, int switching)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_int_equal(qf_mca_config_set_string(&c, "boundary", boundary), QF_OK);
    assert_int_equal(qf_mca_config_set_string(&c, "plasticity", plasticity), QF_OK);
    c.columns = 8;
    c.rows = 8;
    c.velocity_noise = 0.5;
    if (strcmp(boundary, "friction") == 0) {
        c.velocity = 20.0;
        c.ramp_time = 0.0;
    }
    if (switching) { /* thresholds low enough that pairs yield, break and weld */
        c.columns = 16;
        c.rows = 16;
        c.velocity = 10.0;
        c.velocity_noise = 20.0;
        c.pair_switching = 1;
        c.yield_strain = 0.0028;
        c.breaking_strain = 0.004;
        c.weld_overlap = 0.0005;
        c.weld_stress = 20e6;
        c.absorbing_rows = 3;
    }
    return c;
}

static qf_mca *make(const qf_mca_config *c)
{
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_create(c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

QF_TEST_DEFINE_HASH_OF(mca)

/* A copy of array `which` (count set to its length). */
static double *copy_of(const qf_mca *m, int which, size_t *count)
{
    assert_int_equal(qf_mca_copy_array(m, which, NULL, 0, count), QF_OK);
    double *a = malloc(*count * sizeof *a);
    assert_non_null(a);
    assert_int_equal(qf_mca_copy_array(m, which, a, *count, count), QF_OK);
    return a;
}

/* The four settable arrays of `from` set into `to`. */
static void set_all(qf_mca *to, const qf_mca *from)
{
    for (size_t k = 0; k < SETTABLE; k++) {
        size_t count = 0;
        double *a = copy_of(from, settable[k], &count);
        assert_status(qf_mca_set_array(to, settable[k], a, count), QF_OK, qf_mca_last_error(to));
        free(a);
    }
}

/* The same state hash, observation and energies. With `moved`, for runs whose ledger's start
 * energy moved at sets there and back: the ledger's start energy (and so the residual and the
 * observed potential energy) to the round-off of the moves, 1e-13 of the energies. */
static void assert_same(qf_mca *a, qf_mca *b, int moved, const char *what)
{
    qf_observation oa = {.struct_size = sizeof oa}, ob = {.struct_size = sizeof ob};
    qf_mca_energy ea = {.struct_size = sizeof ea}, eb = {.struct_size = sizeof eb};
    assert_int_equal(qf_mca_observe(a, &oa), QF_OK);
    assert_int_equal(qf_mca_observe(b, &ob), QF_OK);
    assert_int_equal(qf_mca_energy_get(a, &ea), QF_OK);
    assert_int_equal(qf_mca_energy_get(b, &eb), QF_OK);
    if (moved) {
        double scale = ea.kinetic + ea.elastic;
        assert_close(eb.start_energy, ea.start_energy, 1e-13 * scale, 0);
        assert_close(eb.residual, ea.residual, 1e-13 * scale, 0);
        assert_close(ob.potential_energy, oa.potential_energy,
                     1e-13 * fabs(oa.potential_energy), 0);
        ob.potential_energy = oa.potential_energy;
        eb.start_energy = ea.start_energy;
        eb.residual = ea.residual;
    }
    if (hash_of(a) != hash_of(b) || memcmp(&oa, &ob, sizeof oa) != 0 ||
        memcmp(&ea, &eb, sizeof ea) != 0) {
        print_error("%s: the runs differ (hash %016llx against %016llx)\n", what,
                    (unsigned long long)hash_of(a), (unsigned long long)hash_of(b));
        fail();
    }
}

/* A domain of config c after `steps` steps, and (*clone) its clone. */
static qf_mca *stepped(const qf_mca_config *c, uint64_t steps, qf_mca **clone)
{
    qf_mca *a = make(c);
    assert_status(qf_mca_step(a, steps), QF_OK, qf_mca_last_error(a));
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_mca_clone(a, clone, msg, sizeof msg), QF_OK, msg);
    return a;
}

/* A run that sets its own copied state back part-way stays bit for bit with one that does
 * not. */
static void set_what_copy_gave(const qf_mca_config *c, uint64_t before, uint64_t after,
                               const char *what)
{
    qf_mca *a = make(c), *r = make(c);
    assert_status(qf_mca_step(a, before), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(r, before), QF_OK, qf_mca_last_error(r));
    set_all(a, a);
    assert_same(a, r, 0, what);
    assert_status(qf_mca_step(a, after), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(r, after), QF_OK, qf_mca_last_error(r));
    assert_same(a, r, 0, what);
    qf_mca_destroy(a);
    qf_mca_destroy(r);
}

static void test_friction_set_what_copy_gave(void **state)
{
    (void)state;
    qf_mca_config c = config("friction", "none", 0);
    set_what_copy_gave(&c, 400, 600, "friction");
}

static void test_periodic_set_what_copy_gave(void **state)
{
    (void)state;
    qf_mca_config c = config("periodic", "none", 0);
    set_what_copy_gave(&c, 300, 300, "periodic");
}

static void test_plastic_set_what_copy_gave(void **state)
{
    (void)state;
    qf_mca_config c = config("friction", "radial_return", 0);
    set_what_copy_gave(&c, 300, 300, "radial return");
}

static void test_switching_set_what_copy_gave(void **state)
{
    (void)state;
    qf_mca_config c = config("friction", "pair", 1);
    set_what_copy_gave(&c, 300, 300, "pair plasticity and switching");
}

/* The entries of a copy that belong to free automata (body upper or lower). */
static int *free_automata(const qf_mca *m, size_t *n)
{
    double *body = copy_of(m, QF_MCA_BODY_IDS, n);
    int *free_ = malloc(*n * sizeof *free_);
    assert_non_null(free_);
    for (size_t k = 0; k < *n; k++)
        free_[k] = body[k] == QF_MCA_BODY_UPPER || body[k] == QF_MCA_BODY_LOWER;
    free(body);
    return free_;
}

/* Array `which` of m with the free automata's entries scaled by `scale` and shifted by
 * `shift`, set back. */
static void change(qf_mca *m, int which, double scale, double shift)
{
    size_t n = 0, count = 0;
    int *free_ = free_automata(m, &n);
    double *a = copy_of(m, which, &count);
    size_t width = count / n;
    for (size_t e = 0; e < count; e++)
        if (free_[e / width])
            a[e] = a[e] * scale + shift;
    assert_status(qf_mca_set_array(m, which, a, count), QF_OK, qf_mca_last_error(m));
    free(a);
    free(free_);
}

/* A clone whose velocities and spins were set to others and then to the original's goes on
 * as the original: the forces, the contacts and the prediction it made again are the step's.
 * Without viscous forces, whose forces are formed from the velocities of the closing kick
 * (docs/checkpoint.md). */
static void test_set_state_continues_like_a_restart(void **state)
{
    (void)state;
    qf_mca_config c = config("friction", "none", 0);
    c.viscous_forces = 0;
    qf_mca *b = NULL, *a = stepped(&c, 400, &b);
    change(b, QF_MCA_VELOCITIES, 0.5, 1.0);
    change(b, QF_MCA_OMEGAS, -1.0, 0.0);
    assert_true(hash_of(a) != hash_of(b));
    set_all(b, a);
    assert_same(a, b, 1, "at the set");
    assert_status(qf_mca_step(a, 600), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(b, 600), QF_OK, qf_mca_last_error(b));
    assert_same(a, b, 1, "after 600 more steps");
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

static uint64_t rebuilds(const qf_mca *m)
{
    qf_mca_stats st = {.struct_size = sizeof st};
    assert_int_equal(qf_mca_stats_get(m, &st), QF_OK);
    return st.neighbour_rebuilds;
}

/* Positions moved within the skin keep the contact list, beyond it rebuild it; set back, the
 * positions are the original's and the pairs' u_t, which follows their turn there and back,
 * is the original's to round-off. */
static void test_positions_and_the_contact_list(void **state)
{
    (void)state;
    qf_mca_config c = config("friction", "none", 0);
    qf_mca *b = NULL, *a = stepped(&c, 400, &b);
    double d = c.diameter; /* the default skin is 0.1 d: rebuilt beyond 0.05 d */
    uint64_t before = rebuilds(b);
    change(b, QF_MCA_POSITIONS, 1.0, 1e-4 * d);
    assert_true(rebuilds(b) == before);
    change(b, QF_MCA_POSITIONS, 1.0, 0.2 * d);
    assert_true(rebuilds(b) == before + 1);
    size_t count = 0;
    double *x = copy_of(a, QF_MCA_POSITIONS, &count);
    assert_status(qf_mca_set_array(b, QF_MCA_POSITIONS, x, count), QF_OK, qf_mca_last_error(b));
    double *xb = copy_of(b, QF_MCA_POSITIONS, &count);
    assert_memory_equal(x, xb, count * sizeof *x);
    double *pa = copy_of(a, QF_MCA_PAIRS, &count), *pb = copy_of(b, QF_MCA_PAIRS, &count);
    double worst = 0.0;
    for (size_t k = 4; k < count; k += 5)
        worst = fmax(worst, fabs(pa[k] - pb[k]));
    print_message("# u_t after a turn there and back: %.3g d at most\n", worst / d);
    assert_true(worst <= 1e-14 * d); /* sums of turns of O(0.1) rad, round-off 1e-16 rad */
    free(x);
    free(xb);
    free(pa);
    free(pb);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

/* A periodic block at rest set moving as one body: its momentum and kinetic energy are the
 * set velocities' and it translates without deforming (no pair force acts); the ledger's
 * residual is the one before the set. */
static void test_uniform_velocity_translates(void **state)
{
    (void)state;
    qf_mca_config c = config("periodic", "none", 0);
    c.velocity_noise = 0.0;
    qf_mca *m = make(&c);
    size_t count = 0;
    double *x0 = copy_of(m, QF_MCA_POSITIONS, &count);
    double *v = malloc(count * sizeof *v);
    assert_non_null(v);
    const double vx = 3.0, vy = -2.0;
    for (size_t k = 0; k < count; k += 2)
        v[k] = vx, v[k + 1] = vy;
    qf_mca_energy e0 = {.struct_size = sizeof e0}, e1 = {.struct_size = sizeof e1};
    assert_int_equal(qf_mca_energy_get(m, &e0), QF_OK);
    assert_status(qf_mca_set_array(m, QF_MCA_VELOCITIES, v, count), QF_OK, qf_mca_last_error(m));
    assert_int_equal(qf_mca_energy_get(m, &e1), QF_OK);
    size_t n = count / 2;
    qf_mca_config eff;
    qf_mca_config_init(&eff);
    assert_int_equal(qf_mca_get_config(m, &eff), QF_OK);
    double mass = c.density * sqrt(3.0) / 2.0 * c.diameter * c.diameter * eff.thickness;
    assert_close(e1.momentum_x, (double)n * mass * vx, 0, 1e-13);
    assert_close(e1.momentum_y, (double)n * mass * vy, 0, 1e-13);
    assert_close(e1.kinetic, 0.5 * (double)n * mass * (vx * vx + vy * vy), 0, 1e-13);
    assert_close(e1.residual, e0.residual, 1e-12 * e1.kinetic, 0);
    assert_status(qf_mca_step(m, 200), QF_OK, qf_mca_last_error(m));
    qf_observation o = {.struct_size = sizeof o};
    assert_int_equal(qf_mca_observe(m, &o), QF_OK);
    double *x = copy_of(m, QF_MCA_POSITIONS, &count);
    for (size_t k = 0; k < count; k += 2) { /* |x| ~ 1e-7 m, dx ~ 1e-8 m: 1e-20 m round-off */
        assert_close(x[k], x0[k] + vx * o.time, 1e-12 * c.diameter, 0);
        assert_close(x[k + 1], x0[k + 1] + vy * o.time, 1e-12 * c.diameter, 0);
    }
    free(x0);
    free(x);
    free(v);
    qf_mca_destroy(m);
}

/* Changing the velocities of a sliding friction domain moves the ledger's start energy by the
 * change of kinetic energy, so its residual stays. */
static void test_ledger_residual_stays(void **state)
{
    (void)state;
    qf_mca_config c = config("friction", "none", 0);
    qf_mca *m = make(&c);
    assert_status(qf_mca_step(m, 300), QF_OK, qf_mca_last_error(m));
    qf_mca_energy e0 = {.struct_size = sizeof e0}, e1 = {.struct_size = sizeof e1};
    assert_int_equal(qf_mca_energy_get(m, &e0), QF_OK);
    change(m, QF_MCA_VELOCITIES, 2.0, 0.5);
    change(m, QF_MCA_POSITIONS, 1.0, 0.01 * c.diameter);
    assert_int_equal(qf_mca_energy_get(m, &e1), QF_OK);
    print_message("# kinetic %.4g -> %.4g J, elastic %.4g -> %.4g J, residual %.3g -> %.3g J\n",
                  e0.kinetic, e1.kinetic, e0.elastic, e1.elastic, e0.residual, e1.residual);
    assert_true(e1.kinetic > 2.0 * e0.kinetic);
    double scale = e1.kinetic + e1.elastic;
    assert_close(e1.residual, e0.residual, 1e-13 * scale, 0);
    assert_close(e1.start_energy - e0.start_energy,
                 e1.kinetic + e1.elastic - e0.kinetic - e0.elastic, 1e-13 * scale, 0);
    qf_mca_destroy(m);
}

/* A refused set: its status, a message with every fragment given, no bit changed, and the
 * handle steps on. */
static void refused(qf_mca *m, int which, const double *a, size_t count, qf_status expected,
                    const char *const *fragments)
{
    uint64_t h = hash_of(m);
    qf_status status = qf_mca_set_array(m, which, a, count);
    const char *msg = qf_mca_last_error(m);
    print_message("# %s\n", msg);
    assert_status(status, expected, msg);
    for (const char *const *f = fragments; *f; f++)
        if (strstr(msg, *f) == NULL) {
            print_error("the message lacks '%s': %s\n", *f, msg);
            fail();
        }
    assert_true(hash_of(m) == h);
}

static void test_refusals(void **state)
{
    (void)state;
    qf_mca_config c = config("friction", "none", 0);
    qf_mca *m = make(&c);
    assert_status(qf_mca_step(m, 100), QF_OK, qf_mca_last_error(m));
    size_t n = 0, count = 0;
    int *free_ = free_automata(m, &n);
    size_t f = 0, rigid = 0; /* a free automaton and a rigid one */
    while (!free_[f])
        f++;
    while (free_[rigid])
        rigid++;
    double *x = copy_of(m, QF_MCA_POSITIONS, &count);
    char index[64];

    refused(m, QF_MCA_STRESS, x, count, QF_ERR_INVALID_ARGUMENT,
            (const char *[]){"array 4 cannot be set", "positions 0", NULL});
    refused(m, QF_MCA_POSITIONS, x, count - 1, QF_ERR_INVALID_ARGUMENT,
            (const char *[]){"positions for a domain of", "2 each", NULL});
    refused(m, QF_MCA_POSITIONS, NULL, count, QF_ERR_NULL_ARGUMENT,
            (const char *[]){"values is NULL", NULL});

    double keep = x[2 * f + 1];
    x[2 * f + 1] = NAN;
    snprintf(index, sizeof index, "positions[%zu] = nan", 2 * f + 1);
    refused(m, QF_MCA_POSITIONS, x, count, QF_ERR_OUT_OF_RANGE,
            (const char *[]){index, "must be finite", NULL});
    x[2 * f + 1] = -3.0 * c.diameter;
    snprintf(index, sizeof index, "positions[%zu] = ", 2 * f + 1);
    refused(m, QF_MCA_POSITIONS, x, count, QF_ERR_OUT_OF_RANGE,
            (const char *[]){index, "outside [", "two diameters", NULL});
    x[2 * f + 1] = keep;
    x[2 * f] += 0.6 * c.diameter; /* strains its pairs by about 0.6 */
    refused(m, QF_MCA_POSITIONS, x, count, QF_ERR_OUT_OF_RANGE,
            (const char *[]){"strain the linked pair", "beyond 0.5", NULL});
    x[2 * f] -= 0.6 * c.diameter;
    x[2 * rigid] += 1e-3 * c.diameter;
    snprintf(index, sizeof index, "positions[%zu] = ", 2 * rigid);
    refused(m, QF_MCA_POSITIONS, x, count, QF_ERR_INVALID_ARGUMENT,
            (const char *[]){index, "row, which is no degree of freedom", "must keep", NULL});
    free(x);

    qf_mca_stats st = {.struct_size = sizeof st};
    assert_int_equal(qf_mca_stats_get(m, &st), QF_OK);
    double *v = copy_of(m, QF_MCA_VELOCITIES, &count);
    v[2 * f] = 0.6 * c.diameter / st.dt;
    snprintf(index, sizeof index, "velocities[%zu] = ", 2 * f);
    refused(m, QF_MCA_VELOCITIES, v, count, QF_ERR_OUT_OF_RANGE,
            (const char *[]){index, "beyond d/(2 dt)", NULL});
    free(v);
    double *w = copy_of(m, QF_MCA_OMEGAS, &count);
    w[f] = -2.0 / st.dt;
    snprintf(index, sizeof index, "omegas[%zu] = ", f);
    refused(m, QF_MCA_OMEGAS, w, count, QF_ERR_OUT_OF_RANGE,
            (const char *[]){index, "beyond 1/dt", NULL});
    free(w);
    assert_status(qf_mca_step(m, 10), QF_OK, qf_mca_last_error(m));
    qf_mca_destroy(m);

    c.rotation = 0;
    m = make(&c);
    double *angle = copy_of(m, QF_MCA_ANGLES, &count);
    angle[f] = 0.1;
    snprintf(index, sizeof index, "angles[%zu] = 0.1 rad", f);
    refused(m, QF_MCA_ANGLES, angle, count, QF_ERR_INVALID_ARGUMENT,
            (const char *[]){index, "rotation = 0", NULL});
    free(angle);
    free(free_);
    qf_mca_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_friction_set_what_copy_gave),
        cmocka_unit_test(test_periodic_set_what_copy_gave),
        cmocka_unit_test(test_plastic_set_what_copy_gave),
        cmocka_unit_test(test_switching_set_what_copy_gave),
        cmocka_unit_test(test_set_state_continues_like_a_restart),
        cmocka_unit_test(test_positions_and_the_contact_list),
        cmocka_unit_test(test_uniform_velocity_translates),
        cmocka_unit_test(test_ledger_residual_stays),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
