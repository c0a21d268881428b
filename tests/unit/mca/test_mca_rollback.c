/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A call that fails (a blow-up) brings back the domain of its start, the linked pairs
 * included: an edit of the pair list made inside the call (here by a callback through the
 * testing seam, as switching pairs will) is undone with the rest, so that the domain goes on
 * exactly as one whose failed call had no edit.
 */
#include <math.h>
#include <string.h>

#include "mca/mca_testing.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca *make(void)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 12;
    c.rows = 12;
    c.velocity = 10.0;
    c.ramp_time = 0;
    c.velocity_noise = 5.0;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

static uint64_t hash_of(const qf_mca *m)
{
    uint64_t h;
    assert_status(qf_mca_state_hash(m, &h), QF_OK, "hash");
    return h;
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
static void watch(qf_mca *m, edit *e, int in_observer)
{
    if (in_observer) {
        assert_status(qf_mca_testing_set_fusion(m, 1, QF_MCA_FUSE_MARGIN), QF_OK, "fusion");
        assert_status(qf_mca_set_observer(m, edit_in_observer, e, 1), QF_OK, "observer");
    } else {
        assert_status(qf_mca_set_drive(m, edit_in_drive, e), QF_OK, "drive");
    }
}

static void unwatch(qf_mca *m)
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
    qf_mca *a = make(), *b = make();
    assert_status(qf_mca_step(a, 50), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(b, 50), QF_OK, qf_mca_last_error(b));
    size_t before = qf_mca_testing_info(a).linked_pairs;
    edit e = {.m = a, .edit_step = 60, .fail_step = 70};
    edit f = {.m = b, .edit_step = UINT64_MAX, .fail_step = 70};
    watch(a, &e, in_observer);
    watch(b, &f, in_observer);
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
    unwatch(a);
    unwatch(b);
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
        cmocka_unit_test(test_edit_undone_from_drive),
        cmocka_unit_test(test_edit_undone_from_observer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
