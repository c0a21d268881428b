/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Fused sweeps (several steps in one pass over the automata, lib/mca/mca_sweep.c) must give
 * the bits of one step at a time: the same state, the same neighbour rebuilds at the same
 * steps, the same observations, the same errors with the same messages, whatever the
 * geometry, the features and the calls. A block that cannot keep the contacts of its first
 * step, or that blows up, is run again step by step from the start of the call; with the
 * planner's safety margin off (fuse_margin = 0) that happens often, and must change nothing
 * either. Each check also asserts that fused blocks did run, so that it cannot pass by
 * never fusing. With plasticity the same holds with automata yielding inside the blocks.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mca/mca_testing.h"
#include "qf_test.h"
#include "qf_test_state.h"
#include "quasifluid/quasifluid.h"

typedef struct setup {
    const char *boundary;
    int columns, rows, rotation, viscous;
    double velocity, noise, skin_fraction; /* skin as a fraction of d; 0: the default */
} setup;

/* With plastic, plasticity = radial_return (the default grade). */
static qf_mca *make_with(const setup *u, int fuse, double margin, int plastic)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", u->boundary);
    c.columns = u->columns;
    c.rows = u->rows;
    c.rotation = u->rotation;
    c.viscous_forces = u->viscous;
    c.velocity = u->velocity;
    c.ramp_time = 0;
    c.velocity_noise = u->noise;
    if (u->skin_fraction > 0)
        c.skin = u->skin_fraction * c.diameter;
    if (plastic)
        assert_status(qf_mca_config_set_string(&c, "plasticity", "radial_return"), QF_OK,
                      c.last_error);
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_testing_set_fusion(m, fuse, margin), QF_OK, "fuse steps");
    return m;
}

static qf_mca *make(const setup *u, int fuse, double margin)
{
    return make_with(u, fuse, margin, 0);
}

QF_TEST_DEFINE_HASH_OF(mca)

static qf_mca_stats stats_of(const qf_mca *m)
{
    qf_mca_stats s = {.struct_size = sizeof s};
    assert_status(qf_mca_stats_get(m, &s), QF_OK, "stats");
    return s;
}

/* a and b hold the same state, bit for bit (forces, torques, volumetric strains and the
 * scalars of the step and the top included), and have rebuilt their contacts as often. */
static void assert_same(const qf_mca *a, const qf_mca *b)
{
    assert_int_equal(hash_of(a), hash_of(b));
    assert_int_equal(qf_mca_testing_hash(a), qf_mca_testing_hash(b));
    qf_mca_stats sa = stats_of(a), sb = stats_of(b);
    assert_int_equal(sa.steps, sb.steps);
    assert_int_equal(sa.neighbour_rebuilds, sb.neighbour_rebuilds);
    assert_int_equal(sa.contacts, sb.contacts);
    qf_observation oa = {.struct_size = sizeof oa}, ob = {.struct_size = sizeof ob};
    assert_status(qf_mca_observe(a, &oa), QF_OK, "observe");
    assert_status(qf_mca_observe(b, &ob), QF_OK, "observe");
    assert_memory_equal(&oa.potential_energy, &ob.potential_energy, sizeof(double));
    assert_memory_equal(&oa.kinetic_energy, &ob.kinetic_energy, sizeof(double));
    assert_memory_equal(&oa.friction_coefficient, &ob.friction_coefficient, sizeof(double));
}

/* `steps` steps in calls of `per_call` with fused blocks of up to `fuse` steps against one
 * step per call without fusion. With the margin, most steps are fused; without it, blocks
 * fail and are run again (the call then goes on step by step). */
static void compare_fused(const setup *u, int fuse, double margin, uint64_t steps,
                          uint64_t per_call, int overlap, int plastic)
{
    qf_mca *a = make_with(u, fuse, margin, plastic);
    qf_mca *b = make_with(u, 1, margin, plastic);
    for (uint64_t done = 0; done < steps; done += per_call)
        assert_status(qf_mca_step(a, per_call), QF_OK, qf_mca_last_error(a));
    for (uint64_t k = 0; k < steps; k++)
        assert_status(qf_mca_step(b, 1), QF_OK, qf_mca_last_error(b));
    mca_testing_info ia = qf_mca_testing_info(a);
    print_message("# %s %dx%d rot %d visc %d fuse %d margin %g: %llu of %llu steps fused, "
                  "%llu reruns, %llu rebuilds, reach %zu, step lag %lld of %zu\n",
                  u->boundary, u->columns, u->rows, u->rotation, u->viscous, fuse, margin,
                  (unsigned long long)ia.fused_steps, (unsigned long long)steps,
                  (unsigned long long)ia.reruns, (unsigned long long)stats_of(a).neighbour_rebuilds,
                  ia.reach, (long long)ia.step_lag, ia.automata);
    if (overlap) /* the next step starts before the last one has ended */
        assert_true(ia.step_lag < (int64_t)ia.automata);
    if (margin > 0)
        assert_true(ia.fused_steps > steps / 2);
    else
        assert_true(ia.reruns > 0);
    assert_int_equal(qf_mca_testing_info(b).fused_steps, 0);
    assert_same(a, b);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

static void fused_against_single(const setup *u, int fuse, double margin, uint64_t steps,
                                 uint64_t per_call, int overlap)
{
    compare_fused(u, fuse, margin, steps, per_call, overlap, 0);
}

static void test_fused_same_bits(void **state)
{
    (void)state;
    /* Narrow, wide and tall friction set-ups (the reach, the chunk and the top row against
     * the step lag), each feature off in turn, a periodic block (reach of the whole domain),
     * blocks of 2 to QF_MCA_FUSE_MAX steps. */
    const setup narrow = {"friction", 23, 17, 1, 1, 10.0, 5.0, 0};
    const setup wide = {"friction", 150, 12, 1, 1, 10.0, 5.0, 0};
    const setup tall = {"friction", 12, 60, 1, 1, 10.0, 5.0, 0};
    const setup still = {"friction", 23, 17, 0, 0, 10.0, 5.0, 0};
    const setup block = {"periodic", 10, 8, 1, 1, 0.0, 5.0, 0};
    fused_against_single(&narrow, 4, QF_MCA_FUSE_MARGIN, 2000, 2000, 0);
    fused_against_single(&narrow, 2, QF_MCA_FUSE_MARGIN, 600, 600, 0);
    fused_against_single(&narrow, 3, QF_MCA_FUSE_MARGIN, 600, 100, 0);
    fused_against_single(&narrow, QF_MCA_FUSE_MAX, QF_MCA_FUSE_MARGIN, 600, 600, 0);
    fused_against_single(&wide, 4, QF_MCA_FUSE_MARGIN, 400, 400, 0);
    fused_against_single(&tall, 8, QF_MCA_FUSE_MARGIN, 400, 400, 0);
    fused_against_single(&still, 4, QF_MCA_FUSE_MARGIN, 600, 600, 0);
    fused_against_single(&block, 4, QF_MCA_FUSE_MARGIN, 400, 400, 0);
    /* Domains longer than the step lag, where the steps of a block overlap in the pass: a
     * reach of a few chunks, a reach below one chunk, a reach beyond the chunk. */
    const setup deep = {"friction", 30, 300, 1, 1, 10.0, 5.0, 0};
    const setup thin = {"friction", 3, 2000, 1, 1, 10.0, 5.0, 0};
    const setup broad = {"friction", 1500, 12, 1, 1, 10.0, 5.0, 0};
    fused_against_single(&deep, 4, QF_MCA_FUSE_MARGIN, 400, 400, 1);
    fused_against_single(&deep, QF_MCA_FUSE_MAX, QF_MCA_FUSE_MARGIN, 200, 100, 1);
    fused_against_single(&thin, 4, QF_MCA_FUSE_MARGIN, 300, 300, 1);
    fused_against_single(&broad, 2, QF_MCA_FUSE_MARGIN, 60, 60, 1);
}

static void test_failed_blocks_rerun_same_bits(void **state)
{
    (void)state;
    /* A thin skin and fast, noisy automata: the contacts are rebuilt every few steps. Without
     * the margin most blocks cross a rebuild, fail and are run again. */
    const setup busy = {"friction", 16, 10, 1, 1, 200.0, 50.0, 0.02};
    fused_against_single(&busy, QF_MCA_FUSE_MAX, 0.0, 300, 50, 0);
    fused_against_single(&busy, 4, QF_MCA_FUSE_MARGIN, 300, 300, 0);
    /* The same where the steps of a block overlap. */
    const setup deep = {"friction", 30, 300, 1, 1, 200.0, 50.0, 0.02};
    fused_against_single(&deep, 4, 0.0, 200, 200, 1);
    fused_against_single(&deep, 4, QF_MCA_FUSE_MARGIN, 200, 200, 1);
}

/* Automata of m with a plastic strain, and whether some changed since `before` (n values). */
static size_t yielded(const qf_mca *m, const double *before, size_t n, int *changed)
{
    static double ep[20000];
    size_t count = 0, with = 0;
    assert_status(qf_mca_copy_array(m, QF_MCA_PLASTIC_STRAIN, ep, 20000, &count), QF_OK, "copy");
    assert_true(count == n);
    *changed = 0;
    for (size_t k = 0; k < count; k++) {
        with += ep[k] > 0;
        *changed |= before && ep[k] != before[k];
    }
    return with;
}

/* With plasticity, fused blocks (the return and the corrections as two more stages of the
 * sweep, a reach apart) against single steps, against split calls and against the stages as
 * separate passes over the whole domain; in set-ups where automata yield inside the blocks
 * (the default grade under fast, noisy automata) and some stay elastic. */
static void test_plastic_same_bits(void **state)
{
    (void)state;
    const setup narrow = {"friction", 23, 17, 1, 1, 10.0, 20.0, 0};
    const setup deep = {"friction", 30, 300, 1, 1, 10.0, 20.0, 0};
    const setup block = {"periodic", 10, 8, 1, 1, 0.0, 20.0, 0};
    const setup busy = {"friction", 16, 10, 1, 1, 200.0, 50.0, 0.02};
    static double before[9000];
    size_t count = 0;
    {
        /* yielding starts within the first blocks and goes on in the later ones */
        qf_mca *a = make_with(&narrow, 4, QF_MCA_FUSE_MARGIN, 1);
        assert_status(qf_mca_step(a, 200), QF_OK, qf_mca_last_error(a));
        assert_status(qf_mca_copy_array(a, QF_MCA_PLASTIC_STRAIN, before, 9000, &count), QF_OK,
                      "copy");
        assert_status(qf_mca_step(a, 200), QF_OK, qf_mca_last_error(a));
        int changed;
        size_t with = yielded(a, before, count, &changed);
        print_message("# plastic narrow: %zu of %zu automata yielded after 400 steps\n", with,
                      count);
        assert_true(changed && with > count / 10 && with < count);
        qf_mca_destroy(a);
    }
    compare_fused(&narrow, 4, QF_MCA_FUSE_MARGIN, 400, 400, 0, 1);
    compare_fused(&narrow, QF_MCA_FUSE_MAX, QF_MCA_FUSE_MARGIN, 300, 100, 0, 1);
    compare_fused(&deep, 4, QF_MCA_FUSE_MARGIN, 200, 200, 1, 1);
    compare_fused(&block, 4, QF_MCA_FUSE_MARGIN, 300, 300, 0, 1);
    compare_fused(&busy, QF_MCA_FUSE_MAX, 0.0, 300, 50, 0, 1); /* reruns */
    /* Calls of qf_mca_advance that end with a shorter step, fused and step by step. */
    qf_mca *a = make_with(&narrow, 4, QF_MCA_FUSE_MARGIN, 1);
    qf_mca *b = make_with(&narrow, 1, QF_MCA_FUSE_MARGIN, 1);
    double dt = qf_mca_testing_info(a).dt;
    for (int k = 0; k < 3; k++) {
        assert_status(qf_mca_advance(a, 123.4 * dt), QF_OK, qf_mca_last_error(a));
        assert_status(qf_mca_advance(b, 123.4 * dt), QF_OK, qf_mca_last_error(b));
    }
    assert_true(qf_mca_testing_info(a).fused_steps > 300);
    assert_int_equal(hash_of(a), hash_of(b));
    assert_int_equal(qf_mca_testing_hash(a), qf_mca_testing_hash(b));
    qf_mca_destroy(a);
    qf_mca_destroy(b);
    /* The stages as separate passes over the whole domain (a reach of n: every automaton's
     * trial stress, then every return, then every correction) against the fused sweep. */
    const setup *where[2] = {&narrow, &deep};
    for (int w = 0; w < 2; w++) {
        qf_mca *fused = make_with(where[w], 4, QF_MCA_FUSE_MARGIN, 1);
        qf_mca *passes = make_with(where[w], 1, QF_MCA_FUSE_MARGIN, 1);
        mca_testing_info info = qf_mca_testing_info(passes);
        assert_status(qf_mca_testing_rebuild(passes, info.automata), QF_OK, "separate passes");
        assert_int_equal(qf_mca_testing_hash(fused), qf_mca_testing_hash(passes));
        assert_status(qf_mca_step(fused, 200), QF_OK, qf_mca_last_error(fused));
        assert_status(qf_mca_step(passes, 200), QF_OK, qf_mca_last_error(passes));
        assert_true(qf_mca_testing_info(fused).fused_steps > 100);
        assert_true(qf_mca_testing_info(passes).reach >= info.automata);
        assert_int_equal(qf_mca_testing_hash(fused), qf_mca_testing_hash(passes));
        qf_mca_destroy(fused);
        qf_mca_destroy(passes);
    }
}

typedef struct watch {
    int calls;
    uint64_t steps[200];
    double energy[200];
} watch;

static int record(const qf_observation *o, void *user)
{
    watch *w = user;
    assert_true(w->calls < 200);
    w->steps[w->calls] = o->step;
    w->energy[w->calls] = o->potential_energy;
    w->calls++;
    return 0;
}

static void test_observers_see_each_step_once(void **state)
{
    (void)state;
    const setup busy = {"friction", 16, 10, 1, 1, 200.0, 50.0, 0.02};
    static watch wa, wb;
    memset(&wa, 0, sizeof wa);
    memset(&wb, 0, sizeof wb);
    qf_mca *a = make(&busy, QF_MCA_FUSE_MAX, 0.0);
    qf_mca *b = make(&busy, 1, 0.0);
    assert_status(qf_mca_set_observer(a, record, &wa, 7), QF_OK, "observer");
    assert_status(qf_mca_set_observer(b, record, &wb, 7), QF_OK, "observer");
    assert_status(qf_mca_step(a, 700), QF_OK, qf_mca_last_error(a));
    for (int k = 0; k < 700; k++)
        assert_status(qf_mca_step(b, 1), QF_OK, qf_mca_last_error(b));
    mca_testing_info ia = qf_mca_testing_info(a);
    assert_true(ia.fused_steps > 0 && ia.reruns > 0);
    assert_int_equal(wa.calls, 100);
    assert_int_equal(wb.calls, 100);
    assert_memory_equal(wa.steps, wb.steps, sizeof wa.steps);
    assert_memory_equal(wa.energy, wb.energy, sizeof wa.energy);
    assert_same(a, b);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

static int keep_drive(qf_drive *d, void *user)
{
    (void)d;
    (void)user;
    return 0;
}

static void test_drive_callback_steps_singly(void **state)
{
    (void)state;
    /* The drive callback may change the loading before every step: no block. */
    const setup narrow = {"friction", 23, 17, 1, 1, 10.0, 5.0, 0};
    qf_mca *a = make(&narrow, 4, QF_MCA_FUSE_MARGIN);
    assert_status(qf_mca_set_drive(a, keep_drive, NULL), QF_OK, "drive");
    assert_status(qf_mca_step(a, 200), QF_OK, qf_mca_last_error(a));
    assert_int_equal(qf_mca_testing_info(a).fused_steps, 0);
    qf_mca_destroy(a);
}

static void test_advance_same_bits(void **state)
{
    (void)state;
    /* Durations that end with a shorter step: the blocks stop short of it. */
    const setup narrow = {"friction", 23, 17, 1, 1, 10.0, 5.0, 0};
    qf_mca *a = make(&narrow, 4, QF_MCA_FUSE_MARGIN);
    qf_mca *b = make(&narrow, 1, QF_MCA_FUSE_MARGIN);
    double dt = qf_mca_testing_info(a).dt;
    for (int k = 0; k < 3; k++) {
        assert_status(qf_mca_advance(a, 123.4 * dt), QF_OK, qf_mca_last_error(a));
        assert_status(qf_mca_advance(b, 123.4 * dt), QF_OK, qf_mca_last_error(b));
    }
    assert_true(qf_mca_testing_info(a).fused_steps > 300);
    assert_same(a, b);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

/* Free automaton k pulled down fast: its bonds stretch beyond the blow-up strain some steps
 * into the call. */
static void throw_one(qf_mca *m, size_t k)
{
    qf_mca_testing_array(m, QF_MCA_TESTING_VY)[k] =
        -0.1 * qf_mca_testing_coeffs(m).d / qf_mca_testing_info(m).dt;
    qf_mca_testing_moved(m);
}

/* `steps` steps of a (fused) and b (single steps) from the same state end in the same error
 * with the same message, after a rerun of a, and leave both at the start of the call. */
static qf_status fail_alike(qf_mca *a, qf_mca *b, uint64_t steps)
{
    uint64_t before = hash_of(a);
    assert_int_equal(before, hash_of(b));
    qf_status sa = qf_mca_step(a, steps), sb = qf_mca_step(b, steps);
    print_message("# %s | %s\n", qf_status_name(sa), qf_mca_last_error(a));
    assert_int_equal(sa, sb);
    assert_string_equal(qf_mca_last_error(a), qf_mca_last_error(b));
    assert_true(qf_mca_testing_info(a).reruns > 0);
    assert_int_equal(hash_of(a), before);
    assert_int_equal(hash_of(b), before);
    return sa;
}

static void test_errors_same_as_single(void **state)
{
    (void)state;
    /* Without the margin the blocks run on into the blow-up: under the top of a small block,
     * and in the middle and near the start of a block where the steps overlap. */
    const setup narrow = {"friction", 23, 17, 1, 1, 10.0, 5.0, 0};
    const setup deep = {"friction", 30, 300, 1, 1, 10.0, 5.0, 0};
    const setup *where[3] = {&narrow, &deep, &deep};
    for (int w = 0; w < 3; w++) {
        qf_mca *a = make(where[w], 8, 0.0);
        qf_mca *b = make(where[w], 1, 0.0);
        mca_testing_info ia = qf_mca_testing_info(a);
        size_t k = w == 0 ? ia.free_hi - 3 : w == 1 ? ia.automata / 2 : ia.free_lo + 40;
        assert_status(qf_mca_step(a, 50), QF_OK, qf_mca_last_error(a));
        assert_status(qf_mca_step(b, 50), QF_OK, qf_mca_last_error(b));
        throw_one(a, k);
        throw_one(b, k);
        assert_int_equal(fail_alike(a, b, 400), QF_ERR_UNSTABLE);
        qf_mca_destroy(a);
        qf_mca_destroy(b);
    }
}

static void test_lost_same_as_single(void **state)
{
    (void)state;
    /* One automaton teleported above the top (a poke: bonds never break in part 1) and a
     * prediction that lets the next step start a block: the block finds it outside. */
    const setup narrow = {"friction", 23, 17, 1, 1, 10.0, 5.0, 0};
    qf_mca *a = make(&narrow, 8, QF_MCA_FUSE_MARGIN);
    qf_mca *b = make(&narrow, 1, QF_MCA_FUSE_MARGIN);
    qf_mca *pair[2] = {a, b};
    for (int k = 0; k < 2; k++) {
        qf_mca *m = pair[k];
        assert_status(qf_mca_step(m, 20), QF_OK, qf_mca_last_error(m));
        mca_testing_info im = qf_mca_testing_info(m);
        mca_coeffs co = qf_mca_testing_coeffs(m);
        qf_mca_testing_array(m, QF_MCA_TESTING_Y)[im.free_hi - 5] = co.ly + im.top_y + 5.0 * co.d;
        qf_mca_testing_forces(m); /* the pair state consistent with the poke */
        qf_mca_testing_predict_no_rebuild(m);
    }
    assert_int_equal(fail_alike(a, b, 100), QF_ERR_LOST);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fused_same_bits),
        cmocka_unit_test(test_failed_blocks_rerun_same_bits),
        cmocka_unit_test(test_observers_see_each_step_once),
        cmocka_unit_test(test_drive_callback_steps_singly),
        cmocka_unit_test(test_advance_same_bits),
        cmocka_unit_test(test_errors_same_as_single),
        cmocka_unit_test(test_lost_same_as_single),
        cmocka_unit_test(test_plastic_same_bits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
