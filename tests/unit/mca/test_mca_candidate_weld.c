/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Welding of the contact candidates (pair_switching = 1, lib/mca/mca_switch.h; docs/mca.md):
 * - a periodic block cut along one row (the pairs across the cut are candidates, not linked)
 *   compressed across the cut: the candidates weld in the first increment with an overlap of at
 *   least weld_overlap, their normal stress goes on without a jump, and stretched back they
 *   carry tension up to breaking_strain and break beyond it;
 * - with plasticity = pair, a welded candidate's u_t and plastic offsets are the same bit for
 *   bit after a forced rebuild of the candidate list, and so is the state hash;
 * - the two bodies of the friction set-up, pressed together by the normal load, weld across
 *   their interface;
 * - a friction run with candidate welds inside fused blocks: fused blocks, single steps and
 *   split calls give the same bits, and a checkpoint and a clone go on with the same bits;
 *   with plasticity = pair and blocks that fail and run again, too;
 * - a blow-up after candidate welds restores them;
 * - the energy ledger closes with welds to velocity Verlet's order.
 */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "switch_tests.h"

/* The block is cut between rows CUT and CUT + 1. */
#define CUT 3

static int off_the_cut(size_t i, size_t j, void *context)
{
    size_t columns = *(const size_t *)context, ri = i / columns, rj = j / columns;
    return !((ri == CUT && rj == CUT + 1) || (ri == CUT + 1 && rj == CUT));
}

static int across_the_cut(const mca_contact *p, size_t columns)
{
    return !off_the_cut((size_t)p->i, (size_t)p->j, &columns);
}

/* A periodic block with switching whose pairs across the cut are candidates. */
static qf_mca *cut_block(size_t columns, size_t rows, const char *plasticity)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    qf_mca_config_set_string(&c, "plasticity", plasticity);
    c.columns = (int64_t)columns;
    c.rows = (int64_t)rows;
    c.pair_switching = 1;
    qf_mca *m = create(&c);
    assert_status(qf_mca_testing_keep_bonds(m, off_the_cut, &columns), QF_OK, "cut");
    assert_status(qf_mca_testing_rebuild(m, 0), QF_OK, "rebuild");
    return m;
}

/* The candidates across the cut at the current state: how many, how many welded, their mean
 * sigma_n, strain and |tau| (stresses by their states now: qf_mca_testing_pair_stresses). */
typedef struct across {
    size_t count, linked;
    double sn, eps, tau;
} across;

static across across_of(qf_mca *m, size_t columns)
{
    qf_mca_testing_pair_stresses(m);
    size_t count;
    const mca_contact *p = qf_mca_testing_contacts(m, &count);
    const mca_pair_history *h = qf_mca_testing_contact_history(m);
    assert_non_null(h);
    across a = {0};
    for (size_t c = 0; c < count; c++) {
        if (!across_the_cut(&p[c], columns))
            continue;
        a.count++;
        a.linked += h[c].linked;
        a.sn += p[c].sn;
        a.eps += p[c].eps;
        a.tau += fabs(p[c].tau);
    }
    a.sn /= (double)a.count;
    a.eps /= (double)a.count;
    a.tau /= (double)a.count;
    return a;
}

/* Compresses the cut block across the cut in increments of 0.1 % until its candidates weld;
 * checks the weld criterion and the continuity of sigma_n. Returns the increments taken. */
static int compress_until_welded(qf_mca *m, size_t columns, const qf_mca_config *c)
{
    double prev_sn = NAN, prev_eps = NAN, prev_slope = NAN;
    uint64_t linked_before = stats_of(m).linked_pairs;
    for (int k = 0; k < 40; k++) {
        assert_status(qf_mca_apply_strain(m, 0, -0.001), QF_OK, qf_mca_last_error(m));
        across a = across_of(m, columns);
        assert_int_equal(a.count, 2 * columns); /* two per automaton of a row, hexagonal */
        double slope = (a.sn - prev_sn) / (a.eps - prev_eps);
        if (a.linked == 0) {
            assert_int_equal(stats_of(m).pair_welds, 0);
            assert_true(a.eps < 0 ? a.sn <= 0 : a.sn == 0); /* compression only */
            if (k > 0)
                prev_slope = slope;
            prev_sn = a.sn;
            prev_eps = a.eps;
            continue;
        }
        /* Homogeneous: every candidate welds in the same increment, at an overlap of at least
         * weld_overlap and a compression of at least weld_stress. */
        print_message("# welded at pair strain %.5f: sigma_n %.6g Pa, slope %.6g Pa (before "
                      "%.6g Pa), tau %.3g Pa\n",
                      a.eps, a.sn, slope, prev_slope, a.tau);
        assert_int_equal(a.linked, a.count);
        assert_int_equal(stats_of(m).pair_welds, a.count);
        assert_int_equal(stats_of(m).linked_pairs, linked_before + a.count);
        assert_true(a.eps <= -c->weld_overlap);
        assert_true(a.eps > -c->weld_overlap - 0.001); /* not an increment later */
        assert_true(-a.sn >= c->weld_stress);
        /* No jump: sigma_n changes across the weld at the slope of the increments before
         * (which varies by O(increment) = 1e-3 from the geometry); the weld starts tau at 0 */
        assert_true(fabs(slope - prev_slope) <= 1e-3 * fabs(prev_slope));
        assert_true(a.tau == 0.0);
        return k + 1;
    }
    fail_msg("the candidates did not weld");
    return -1;
}

static void test_candidates_weld_then_carry_tension_to_breaking(void **state)
{
    (void)state;
    const size_t columns = 10;
    qf_mca *m = cut_block(columns, 8, "none");
    qf_mca_config c = {.struct_size = sizeof c};
    assert_status(qf_mca_get_config(m, &c), QF_OK, "config");
    int compressed = compress_until_welded(m, columns, &c);
    /* Back and on into tension in increments of 0.1 %: welded, they carry tension (sigma_n >
     * 0) while their strain is at most breaking_strain, and break in the first increment
     * beyond it. */
    double most_tension = 0.0;
    int broke = 0;
    for (int k = 0; k < compressed + 80 && !broke; k++) {
        assert_status(qf_mca_apply_strain(m, 0, 0.001), QF_OK, qf_mca_last_error(m));
        size_t count;
        qf_mca_testing_pair_stresses(m);
        const mca_contact *p = qf_mca_testing_contacts(m, &count);
        const mca_pair_history *h = qf_mca_testing_contact_history(m);
        size_t linked = 0, across = 0;
        for (size_t q = 0; q < count; q++) {
            if (!across_the_cut(&p[q], columns))
                continue;
            across++;
            assert_true(h[q].ever_linked);
            if (!h[q].linked) {
                assert_true(p[q].eps > c.breaking_strain);
                continue;
            }
            linked++;
            assert_true(p[q].eps <= c.breaking_strain);
            if (p[q].eps > 0) {
                assert_true(p[q].sn > 0);
                most_tension = fmax(most_tension, p[q].eps);
            }
        }
        assert_int_equal(across, 2 * columns);
        broke = linked == 0;
    }
    print_message("# the welded candidates held up to strain %.5f (breaking strain %.3g)\n",
                  most_tension, c.breaking_strain);
    assert_true(broke);
    /* the last increment before the break: within one increment (0.1 %) of eps_c */
    assert_true(most_tension > c.breaking_strain - 0.001);
    qf_mca_destroy(m);
}

/* The histories of the candidates across the cut, matched by their ends. */
static const mca_pair_history *history_of(const qf_mca *m, int32_t i, int32_t j,
                                          const mca_contact **record)
{
    size_t count;
    const mca_contact *p = qf_mca_testing_contacts(m, &count);
    const mca_pair_history *h = qf_mca_testing_contact_history(m);
    for (size_t c = 0; c < count; c++)
        if (p[c].i == i && p[c].j == j) {
            *record = &p[c];
            return &h[c];
        }
    return NULL;
}

static void test_history_survives_a_rebuild(void **state)
{
    (void)state;
    const size_t columns = 10;
    qf_mca *m = cut_block(columns, 8, "pair");
    qf_mca_config c = {.struct_size = sizeof c};
    assert_status(qf_mca_get_config(m, &c), QF_OK, "config");
    compress_until_welded(m, columns, &c);
    /* Further and unequally (the pairs turn: u_t), beyond the pairs' yield (eps_p) */
    for (int k = 0; k < 4; k++)
        assert_status(qf_mca_apply_strain(m, 0.002, -0.001), QF_OK, qf_mca_last_error(m));
    size_t count;
    const mca_contact *p = qf_mca_testing_contacts(m, &count);
    const mca_pair_history *h = qf_mca_testing_contact_history(m);
    mca_contact *before = malloc(count * sizeof *before);
    mca_pair_history *kept = malloc(count * sizeof *kept);
    assert_non_null(before);
    assert_non_null(kept);
    memcpy(before, p, count * sizeof *before);
    memcpy(kept, h, count * sizeof *kept);
    size_t shear = 0, plastic = 0, welded = 0;
    for (size_t q = 0; q < count; q++) {
        if (!kept[q].linked)
            continue;
        welded++;
        shear += kept[q].ut != 0.0;
        plastic += kept[q].eps_p != 0.0;
    }
    print_message("# %zu welded candidates, %zu with u_t != 0, %zu with eps_p != 0\n", welded,
                  shear, plastic);
    assert_int_equal(welded, 2 * columns);
    assert_true(shear > 0 && plastic > 0);
    uint64_t hash = hash_of(m);
    /* A forced rebuild of the list: the same histories bit for bit, wherever they are now. */
    assert_status(qf_mca_testing_rebuild(m, 0), QF_OK, "rebuild");
    for (size_t q = 0; q < count; q++) {
        if (!kept[q].ever_linked)
            continue;
        const mca_contact *now = NULL;
        const mca_pair_history *after = history_of(m, before[q].i, before[q].j, &now);
        assert_non_null(after);
        assert_memory_equal(after, &kept[q], sizeof *after);
        assert_memory_equal(&now->nx, &before[q].nx, sizeof now->nx);
        assert_memory_equal(&now->eps, &before[q].eps, sizeof now->eps);
    }
    assert_int_equal(hash_of(m), hash);
    free(before);
    free(kept);
    qf_mca_destroy(m);
}

/* The number of candidates that have welded. */
static size_t welded_candidates(const qf_mca *m)
{
    size_t count, welded = 0;
    qf_mca_testing_contacts(m, &count);
    const mca_pair_history *h = qf_mca_testing_contact_history(m);
    for (size_t c = 0; h && c < count; c++)
        welded += h[c].ever_linked;
    return welded;
}

/* The friction set-up (two bodies, unlinked across a flat interface) with switching, a weld
 * threshold below the normal load's stress and an overlap the load reaches. */
static qf_mca *friction(int columns, int rows, double velocity, double noise, int fuse)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = columns;
    c.rows = rows;
    c.velocity = velocity;
    c.ramp_time = 0;
    c.velocity_noise = noise;
    c.pair_switching = 1;
    c.weld_overlap = 0.001;
    c.weld_stress = 100e6;
    qf_mca *m = create(&c);
    assert_status(qf_mca_testing_set_fusion(m, fuse, 2.0), QF_OK, "fuse steps");
    return m;
}

static void test_normal_load_welds_the_interface(void **state)
{
    (void)state;
    const int columns = 20, rows = 16;
    qf_mca *m = friction(columns, rows, 0.0, 0.0, 8);
    assert_int_equal(welded_candidates(m), 0);
    /* The load's wave reaches the interface and presses it beyond the weld overlap within
     * about 800 steps (1.2e-11 s). */
    assert_status(qf_mca_step(m, 1200), QF_OK, qf_mca_last_error(m));
    size_t count, welded = 0, interface = 0;
    const mca_contact *p = qf_mca_testing_contacts(m, &count);
    const mca_pair_history *h = qf_mca_testing_contact_history(m);
    /* The interface lies between the rows rows/2 - 1 and rows/2 (the two bodies' halves). */
    for (size_t c = 0; c < count; c++) {
        if (!h[c].ever_linked)
            continue;
        welded++;
        int ri = (int)p[c].i / columns, rj = (int)p[c].j / columns;
        interface += (ri < rows / 2) != (rj < rows / 2);
    }
    qf_mca_stats s = stats_of(m);
    print_message("# %zu candidates welded (%zu across the interface), %llu welds, %llu "
                  "breaks in 1200 steps\n",
                  welded, interface, (unsigned long long)s.pair_welds,
                  (unsigned long long)s.pair_breaks);
    assert_true(welded > 0);
    assert_int_equal(interface, welded);
    assert_true(s.pair_welds >= welded);
    qf_mca_destroy(m);
}

static void test_fused_single_split_and_checkpoint_same_bits(void **state)
{
    (void)state;
    /* Long enough for the load to weld the interface and for rebuilds of the list after it */
    const int columns = 60, rows = 30;
    const uint64_t steps = 1600;
    qf_mca *a = friction(columns, rows, 10.0, 20.0, 8); /* one call, fused blocks */
    qf_mca *b = friction(columns, rows, 10.0, 20.0, 1); /* one call, single steps */
    qf_mca *c = friction(columns, rows, 10.0, 20.0, 8); /* calls of 7 and 1 steps */
    step_three_ways(a, b, c, steps);
    mca_testing_info ia = qf_mca_testing_info(a);
    qf_mca_stats sa = stats_of(a);
    print_message("# %zu candidates welded; %llu welds, %llu breaks, %llu rebuilds in %llu "
                  "steps; %llu fused, %llu reruns\n",
                  welded_candidates(a), (unsigned long long)sa.pair_welds,
                  (unsigned long long)sa.pair_breaks, (unsigned long long)sa.neighbour_rebuilds,
                  (unsigned long long)steps, (unsigned long long)ia.fused_steps,
                  (unsigned long long)ia.reruns);
    assert_true(welded_candidates(a) > 0);
    assert_true(sa.neighbour_rebuilds > 2);
    assert_true(ia.fused_steps > steps / 2);
    assert_true(ia.step_lag < (int64_t)ia.automata);
    assert_same(a, b);
    assert_same(a, c);
    assert_int_equal(welded_candidates(a), welded_candidates(b));
    assert_int_equal(welded_candidates(a), welded_candidates(c));
    /* A checkpoint of the welded state and a clone go on with the same bits. */
    size_t size = 0;
    assert_status(qf_mca_save(a, NULL, 0, &size), QF_OK, qf_mca_last_error(a));
    void *buffer = malloc(size);
    assert_non_null(buffer);
    assert_status(qf_mca_save(a, buffer, size, &size), QF_OK, qf_mca_last_error(a));
    qf_mca *loaded = NULL, *clone = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_load(buffer, size, &loaded, msg, sizeof msg), QF_OK, msg);
    assert_status(qf_mca_clone(a, &clone, msg, sizeof msg), QF_OK, msg);
    assert_int_equal(hash_of(loaded), hash_of(a));
    assert_int_equal(welded_candidates(loaded), welded_candidates(a));
    qf_mca *goes_on[] = {a, loaded, clone};
    for (int k = 0; k < 3; k++)
        assert_status(qf_mca_step(goes_on[k], 80), QF_OK, qf_mca_last_error(goes_on[k]));
    assert_same(a, loaded);
    assert_same(a, clone);
    assert_int_equal(welded_candidates(a), welded_candidates(clone));
    free(buffer);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
    qf_mca_destroy(c);
    qf_mca_destroy(loaded);
    qf_mca_destroy(clone);
}

/* With plasticity = pair (the welded candidates' own plastic update in the force stage) and
 * blocks planned without margin, so that some fail the skin test and the call runs them again
 * from its start: still the bits of single steps. */
static void test_pair_plastic_welds_and_reruns_same_bits(void **state)
{
    (void)state;
    const int columns = 60, rows = 30;
    const uint64_t steps = 1200;
    qf_mca *m[3];
    for (int k = 0; k < 3; k++) {
        qf_mca_config c;
        qf_mca_config_init(&c);
        c.columns = columns;
        c.rows = rows;
        c.velocity = 10.0;
        c.ramp_time = 0;
        c.velocity_noise = 20.0;
        c.pair_switching = 1;
        c.weld_overlap = 0.001;
        c.weld_stress = 100e6;
        c.elastic_limit = 150e6; /* the welded pairs yield under the load */
        assert_status(qf_mca_config_set_string(&c, "plasticity", "pair"), QF_OK, "pair");
        m[k] = create(&c);
        assert_status(qf_mca_testing_set_fusion(m[k], k == 1 ? 1 : 8, 0.0), QF_OK, "fusion");
    }
    step_three_ways(m[0], m[1], m[2], steps);
    mca_testing_info info = qf_mca_testing_info(m[0]);
    size_t count, yielded = 0;
    qf_mca_testing_contacts(m[0], &count);
    const mca_pair_history *h = qf_mca_testing_contact_history(m[0]);
    for (size_t q = 0; q < count; q++)
        yielded += h[q].linked && h[q].eps_p != 0.0;
    print_message("# plasticity = pair: %zu candidates welded, %zu of them yielded; %llu fused "
                  "steps, %llu reruns\n",
                  welded_candidates(m[0]), yielded, (unsigned long long)info.fused_steps,
                  (unsigned long long)info.reruns);
    assert_true(yielded > 0);
    assert_true(info.reruns > 0 && info.fused_steps > steps / 2);
    assert_same(m[0], m[1]);
    assert_same(m[0], m[2]);
    for (int k = 0; k < 3; k++)
        qf_mca_destroy(m[k]);
}

static void test_blow_up_restores_the_welds(void **state)
{
    (void)state;
    qf_mca *m = friction(30, 20, 10.0, 20.0, 8);
    assert_status(qf_mca_step(m, 1000), QF_OK, qf_mca_last_error(m));
    size_t welded = welded_candidates(m);
    assert_true(welded > 0);
    /* An automaton of the lower body next to the interface thrown down at 0.4 d per step: the
     * call blows up a few steps later. */
    mca_testing_info info = qf_mca_testing_info(m);
    size_t k = info.free_lo + 8 * 30 + 7;
    qf_mca_testing_array(m, QF_MCA_TESTING_VY)[k] = -0.4 * qf_mca_testing_coeffs(m).d / info.dt;
    qf_mca_testing_moved(m);
    uint64_t edited = hash_of(m);
    qf_status s = qf_mca_step(m, 50);
    print_message("# %s | %s\n", qf_status_name(s), qf_mca_last_error(m));
    assert_int_equal(s, QF_ERR_UNSTABLE);
    assert_int_equal(hash_of(m), edited);
    assert_int_equal(welded_candidates(m), welded);
    qf_mca_destroy(m);
}

/* The loaded friction set-up (12 x 12, 30 ps) with candidate welds at dt = `fraction` of the
 * stability limit: the ledger's residual relative to the input, and the welds. */
static double loaded_residual(double fraction, size_t *welded)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = 12;
    c.rows = 12;
    c.velocity = 0.0;
    c.pair_switching = 1;
    c.weld_overlap = 0.001;
    c.weld_stress = 100e6;
    double elastic, viscous;
    assert_status(qf_mca_stable_dt(&c, &elastic, &viscous), QF_OK, "stable dt");
    c.dt = fraction * fmin(elastic, viscous);
    qf_mca *m = create(&c);
    assert_status(qf_mca_advance(m, 3e-11), QF_OK, qf_mca_last_error(m));
    qf_mca_energy e = {.struct_size = sizeof e};
    assert_status(qf_mca_energy_get(m, &e), QF_OK, qf_mca_last_error(m));
    *welded = welded_candidates(m);
    assert_int_equal(stats_of(m).pair_breaks, 0);
    qf_mca_destroy(m);
    return e.residual / e.input_work;
}

/* A weld changes no stored energy (tau starts at 0, sigma_n goes on) and the viscous force
 * the welded pair loses is booked where it acted: with welds the residual stays velocity
 * Verlet's, O(dt^2) (halving dt quarters it, ratios within [3, 5]), as without switching
 * (tests/validation/mca/test_mca_ledger.c). */
static void test_ledger_closes_with_welds(void **state)
{
    (void)state;
    double r[3];
    size_t welded[3];
    for (int k = 0; k < 3; k++)
        r[k] = loaded_residual(0.4 / (double)(1 << k), &welded[k]);
    print_message("# loaded, 30 ps: %zu / %zu / %zu candidates welded; residual %.3g / %.3g / "
                  "%.3g of the input at dt = 0.4 / 0.2 / 0.1 of the limit\n",
                  welded[0], welded[1], welded[2], r[0], r[1], r[2]);
    for (int k = 0; k < 3; k++)
        assert_true(welded[k] > 0);
    for (int k = 0; k + 1 < 3; k++) {
        double ratio = r[k] / r[k + 1];
        assert_true(ratio > 3.0 && ratio < 5.0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_candidates_weld_then_carry_tension_to_breaking),
        cmocka_unit_test(test_history_survives_a_rebuild),
        cmocka_unit_test(test_normal_load_welds_the_interface),
        cmocka_unit_test(test_fused_single_split_and_checkpoint_same_bits),
        cmocka_unit_test(test_pair_plastic_welds_and_reruns_same_bits),
        cmocka_unit_test(test_blow_up_restores_the_welds),
        cmocka_unit_test(test_ledger_closes_with_welds),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
