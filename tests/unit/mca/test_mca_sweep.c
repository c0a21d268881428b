/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The sweep of the MCA step (lib/mca/mca_sweep.c) runs its stages a reach apart over the
 * automata and keeps the per-pair values between them in a ring. It must give the bits of
 * separate passes over the whole domain (the stages forced a whole domain apart), whatever
 * the calls, callbacks and neighbour rebuilds around it; and the pair values it stores for
 * the observers must be the ones it used. A call that fails brings back the domain of its
 * start, the linked pairs included: an edit of the pair list made inside the call (by a
 * callback through the testing seam, as switching pairs will) is undone with the rest.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mca/mca_testing.h"
#include "qf_test.h"
#include "qf_test_state.h"
#include "quasifluid/quasifluid.h"

static qf_mca *make(const char *boundary, int columns, int rows, int rotation, int viscous)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", boundary);
    c.columns = columns;
    c.rows = rows;
    c.rotation = rotation;
    c.viscous_forces = viscous;
    c.velocity = 10.0;
    c.ramp_time = 0;
    c.velocity_noise = 5.0;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

QF_TEST_DEFINE_HASH_OF(mca)

/* The stages forced apart by the whole domain: every stage finishes before the next. */
static void separate_passes(qf_mca *m)
{
    size_t n = qf_mca_testing_info(m).automata;
    assert_status(qf_mca_testing_rebuild(m, n), QF_OK, "rebuild");
    assert_true(qf_mca_testing_info(m).reach >= n);
}

static void same_bits_as_passes(const char *boundary, int columns, int rows, int rotation,
                                int viscous, uint64_t steps)
{
    qf_mca *a = make(boundary, columns, rows, rotation, viscous);
    qf_mca *b = make(boundary, columns, rows, rotation, viscous);
    assert_status(qf_mca_testing_rebuild(a, 0), QF_OK, "rebuild");
    separate_passes(b);
    assert_int_equal(hash_of(a), hash_of(b));
    assert_status(qf_mca_step(a, steps), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(b, steps), QF_OK, qf_mca_last_error(b));
    qf_mca_stats sa = {.struct_size = sizeof sa}, sb = {.struct_size = sizeof sb};
    qf_mca_stats_get(a, &sa);
    qf_mca_stats_get(b, &sb);
    mca_testing_info ia = qf_mca_testing_info(a);
    print_message("# %s %dx%d rotation %d viscous %d: reach %zu of %zu automata, %llu rebuilds, "
                  "%llu contacts\n",
                  boundary, columns, rows, rotation, viscous, ia.reach, ia.automata,
                  (unsigned long long)sa.neighbour_rebuilds, (unsigned long long)sa.contacts);
    assert_int_equal(hash_of(a), hash_of(b));
    assert_int_equal(sa.neighbour_rebuilds, sb.neighbour_rebuilds);
    qf_observation oa = {.struct_size = sizeof oa}, ob = {.struct_size = sizeof ob};
    qf_mca_observe(a, &oa);
    qf_mca_observe(b, &ob);
    assert_memory_equal(&oa.potential_energy, &ob.potential_energy, sizeof(double));
    assert_memory_equal(&oa.friction_coefficient, &ob.friction_coefficient, sizeof(double));
    assert_int_equal(qf_mca_testing_hash(a), qf_mca_testing_hash(b));
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

static void test_same_bits_as_separate_passes(void **state)
{
    (void)state;
    /* Friction set-ups where the reach (two rows) is a small part of the domain, with
     * contacts at the interface and neighbour rebuilds on the way; widths that are not
     * multiples of the chunk. */
    same_bits_as_passes("friction", 23, 17, 1, 1, 3000);
    same_bits_as_passes("friction", 23, 17, 0, 1, 1000);
    same_bits_as_passes("friction", 23, 17, 1, 0, 1000);
    same_bits_as_passes("friction", 150, 12, 1, 1, 300);
    same_bits_as_passes("periodic", 10, 8, 1, 1, 500);
}

typedef struct watch {
    qf_mca *m;
    int calls;
    double pairs[5 * 500];
    qf_observation last;
} watch;

static int keep_drive(qf_drive *d, void *user)
{
    (void)d;
    ((watch *)user)->calls++;
    return 0;
}

static int record(const qf_observation *o, void *user)
{
    watch *w = user;
    w->calls++;
    w->last = *o;
    size_t n;
    assert_status(qf_mca_copy_array(w->m, QF_MCA_PAIRS, w->pairs, 5 * 500, &n), QF_OK, "pairs");
    return 0;
}

static void test_calls_and_callbacks_keep_bits(void **state)
{
    (void)state;
    const uint64_t steps = 700;
    qf_mca *one = make("friction", 12, 12, 1, 1);
    assert_status(qf_mca_step(one, steps), QF_OK, qf_mca_last_error(one));
    /* Step by step: the next step's rebuild test carries over between calls. */
    qf_mca *each = make("friction", 12, 12, 1, 1);
    for (uint64_t k = 0; k < steps; k++)
        assert_status(qf_mca_step(each, 1), QF_OK, qf_mca_last_error(each));
    assert_int_equal(hash_of(one), hash_of(each));
    /* Callbacks that read the domain change nothing and see the domain as it is. */
    qf_mca *cb = make("friction", 12, 12, 1, 1);
    static watch w;
    memset(&w, 0, sizeof w);
    w.m = cb;
    assert_true(qf_mca_testing_info(cb).linked_pairs <= 500);
    assert_status(qf_mca_set_observer(cb, record, &w, 7), QF_OK, "observer");
    assert_status(qf_mca_set_drive(cb, keep_drive, &w), QF_OK, "drive");
    assert_status(qf_mca_step(cb, steps), QF_OK, qf_mca_last_error(cb));
    assert_int_equal(hash_of(one), hash_of(cb));
    assert_int_equal(w.calls, (int)(steps + steps / 7));
    assert_status(qf_mca_set_observer(cb, record, &w, 1), QF_OK, "observer");
    assert_status(qf_mca_step(cb, 1), QF_OK, qf_mca_last_error(cb));
    qf_observation now = {.struct_size = sizeof now};
    qf_mca_observe(cb, &now);
    assert_memory_equal(&now.potential_energy, &w.last.potential_energy, sizeof(double));
    double pairs[5 * 500];
    size_t n;
    assert_status(qf_mca_copy_array(cb, QF_MCA_PAIRS, pairs, 5 * 500, &n), QF_OK, "pairs");
    assert_memory_equal(pairs, w.pairs, n * sizeof(double));
    qf_mca_destroy(one);
    qf_mca_destroy(each);
    qf_mca_destroy(cb);
}

/* After every step the contact list is valid: no automaton has moved beyond the skin test
 * since the last rebuild (the step rebuilt it, or its drift was predicted not to need it). */
static int list_valid(const qf_observation *o, void *user)
{
    (void)o;
    watch *w = user;
    w->calls++;
    assert_false(qf_mca_testing_needs_rebuild(w->m));
    return 0;
}

static void test_rebuild_test_predicted(void **state)
{
    (void)state;
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "friction");
    c.columns = 16;
    c.rows = 10;
    c.velocity = 200.0;
    c.ramp_time = 0;
    c.velocity_noise = 50.0;
    c.skin = 0.02 * 2.5e-9;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    static watch w;
    memset(&w, 0, sizeof w);
    w.m = m;
    assert_status(qf_mca_set_observer(m, list_valid, &w, 1), QF_OK, "observer");
    /* Steps of dt, then calls whose last step is shorter: a prediction made for it does not
     * hold for the full step of the next call. */
    assert_status(qf_mca_step(m, 300), QF_OK, qf_mca_last_error(m));
    for (int k = 0; k < 200; k++)
        assert_status(qf_mca_advance(m, 1.25 * qf_mca_testing_info(m).dt), QF_OK,
                      qf_mca_last_error(m));
    qf_mca_stats st = {.struct_size = sizeof st};
    qf_mca_stats_get(m, &st);
    print_message("# %llu steps, %llu rebuilds\n", (unsigned long long)st.steps,
                  (unsigned long long)st.neighbour_rebuilds);
    assert_int_equal(w.calls, (int)st.steps);
    assert_true(st.neighbour_rebuilds > 10 && st.neighbour_rebuilds < st.steps / 2);
    qf_mca_destroy(m);
}

static void test_stored_pairs_are_the_sweeps(void **state)
{
    (void)state;
    /* Without viscous forces (which the step takes at the half-step velocities) the forces
     * from the stored r, eps and u_t are the ones the sweep made from its ring. */
    qf_mca *m = make("friction", 23, 17, 1, 0);
    assert_status(qf_mca_step(m, 500), QF_OK, qf_mca_last_error(m));
    size_t n = qf_mca_testing_info(m).automata;
    const int which[3] = {QF_MCA_TESTING_FX, QF_MCA_TESTING_FY, QF_MCA_TESTING_TORQUE};
    double *f = malloc(3 * n * sizeof *f);
    for (int k = 0; k < 3; k++)
        memcpy(f + (size_t)k * n, qf_mca_testing_array(m, which[k]), n * sizeof *f);
    qf_mca_testing_pair_stresses(m);
    for (int k = 0; k < 3; k++)
        assert_memory_equal(f + (size_t)k * n, qf_mca_testing_array(m, which[k]), n * sizeof *f);
    free(f);
    qf_mca_destroy(m);
}

typedef struct edit {
    qf_mca *m;
    uint64_t edit_step, fail_step; /* the step counts at which the callback edits, then fails */
    size_t kept;                   /* linked pairs left by the edit */
} edit;

/* Drops every third linked pair. */
static int drop_some(size_t i, size_t j, void *context)
{
    size_t *seen = context;
    (void)i;
    (void)j;
    return (*seen)++ % 3 != 0;
}

/* At edit_step: cuts pairs out of the list; at fail_step: a non-finite velocity, which the
 * next step reports as a blow-up. */
static void act(edit *e, uint64_t step)
{
    if (step == e->edit_step) {
        size_t seen = 0;
        assert_status(qf_mca_testing_keep_bonds(e->m, drop_some, &seen), QF_OK, "edit");
        e->kept = qf_mca_testing_info(e->m).linked_pairs;
    }
    if (step == e->fail_step) {
        size_t k = qf_mca_testing_info(e->m).automata / 2;
        qf_mca_testing_array(e->m, QF_MCA_TESTING_VX)[k] = NAN;
        qf_mca_testing_moved(e->m);
    }
}

static int edit_in_drive(qf_drive *d, void *user)
{
    act(user, d->step);
    return 0;
}

static int edit_in_observer(const qf_observation *o, void *user)
{
    act(user, o->step);
    return 0;
}

/* The linked pairs of a and b: the same list, bit for bit. */
static void assert_same_bonds(qf_mca *a, qf_mca *b)
{
    mca_testing_bonds ba = qf_mca_testing_bonds(a), bb = qf_mca_testing_bonds(b);
    assert_int_equal(ba.count, bb.count);
    assert_memory_equal(ba.i, bb.i, ba.count * sizeof *ba.i);
    assert_memory_equal(ba.j, bb.j, ba.count * sizeof *ba.j);
    assert_memory_equal(ba.r0, bb.r0, ba.count * sizeof *ba.r0);
}

/* The callback of e on m, in the drive or (after every step, one step per block, so that no
 * rerun replays steps the observer has seen) in the observer. */
static void call_back(qf_mca *m, edit *e, int in_observer)
{
    if (in_observer) {
        assert_status(qf_mca_testing_set_fusion(m, 1, QF_MCA_FUSE_MARGIN), QF_OK, "fusion");
        assert_status(qf_mca_set_observer(m, edit_in_observer, e, 1), QF_OK, "observer");
    } else {
        assert_status(qf_mca_set_drive(m, edit_in_drive, e), QF_OK, "drive");
    }
}

static void no_call_back(qf_mca *m)
{
    assert_status(qf_mca_set_drive(m, NULL, NULL), QF_OK, "drive");
    assert_status(qf_mca_set_observer(m, NULL, NULL, 1), QF_OK, "observer");
    assert_status(qf_mca_testing_set_fusion(m, QF_MCA_FUSE_DEFAULT, QF_MCA_FUSE_MARGIN), QF_OK,
                  "fusion");
}

/* a edits its pair list inside a call that then fails, b fails in the same call without the
 * edit (a failed call restores the state, not the path: its contact list is rebuilt). */
static void edit_then_fail(int in_observer)
{
    qf_mca *a = make("friction", 12, 12, 1, 1), *b = make("friction", 12, 12, 1, 1);
    assert_status(qf_mca_step(a, 50), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(b, 50), QF_OK, qf_mca_last_error(b));
    size_t before = qf_mca_testing_info(a).linked_pairs;
    edit e = {.m = a, .edit_step = 60, .fail_step = 70};
    edit f = {.m = b, .edit_step = UINT64_MAX, .fail_step = 70};
    call_back(a, &e, in_observer);
    call_back(b, &f, in_observer);
    uint64_t start = hash_of(a);
    assert_int_equal(start, hash_of(b));
    assert_status(qf_mca_step(a, 100), QF_ERR_UNSTABLE, "the call fails");
    assert_status(qf_mca_step(b, 100), QF_ERR_UNSTABLE, "the call fails");
    print_message("# %s: %zu linked pairs, %zu after the edit; %s\n",
                  in_observer ? "observer" : "drive", before, e.kept, qf_mca_last_error(a));
    assert_true(e.kept < before); /* the edit happened inside the failed call */
    assert_non_null(strstr(qf_mca_last_error(a), "step 70"));
    assert_int_equal(hash_of(a), start);
    assert_int_equal(qf_mca_testing_info(a).linked_pairs, before);
    assert_same_bonds(a, b);
    /* The restored domain goes on as the one without the edit. */
    no_call_back(a);
    no_call_back(b);
    assert_status(qf_mca_step(a, 400), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(b, 400), QF_OK, qf_mca_last_error(b));
    assert_int_equal(hash_of(a), hash_of(b));
    assert_int_equal(qf_mca_testing_hash(a), qf_mca_testing_hash(b));
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

static void test_edit_undone_from_drive(void **state)
{
    (void)state;
    edit_then_fail(0);
}

static void test_edit_undone_from_observer(void **state)
{
    (void)state;
    edit_then_fail(1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_same_bits_as_separate_passes),
        cmocka_unit_test(test_calls_and_callbacks_keep_bits),
        cmocka_unit_test(test_rebuild_test_predicted),
        cmocka_unit_test(test_stored_pairs_are_the_sweeps),
        cmocka_unit_test(test_edit_undone_from_drive),
        cmocka_unit_test(test_edit_undone_from_observer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
