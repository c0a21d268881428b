/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Pair switching (pair_switching = 1, lib/mca/mca_switch.h; docs/mca.md):
 * - a periodic block stretched in x in increments: every pair along x breaks in the increment
 *   whose strain first exceeds breaking_strain, and no pair before it or at 60 degrees; with
 *   plasticity too;
 * - compressed back: the broken pairs weld in the first increment with an overlap of at least
 *   weld_overlap, and their normal stress goes on without a jump across the weld;
 * - with switching on and nothing switching, the step gives the bits of switching off;
 * - a friction run with breaks and welds inside fused blocks: fused blocks, single steps and
 *   split calls give the same bits, and the events do not send the call to single steps;
 * - a blow-up after breaks restores the pair states, the counters and the released energy;
 * - the new parameters refused out of their bounds, naming themselves and the bound.
 */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "switch_tests.h"

static double sum_of(const qf_mca *m, int which)
{
    size_t count;
    double *a = copy_of(m, which, &count), s = 0.0;
    for (size_t k = 0; k < count; k++)
        s += a[k];
    free(a);
    return s;
}

/* A periodic block at rest with switching (no viscosity: the loading is quasi-static). */
static qf_mca *block(int columns, int rows)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    c.columns = columns;
    c.rows = rows;
    c.pair_switching = 1;
    return create(&c);
}

/* The mean sigma_n and |tau| of the pairs along x (both ends in one row) of the pair array. */
static void x_pairs(const qf_mca *m, size_t columns, double *sn, double *tau, size_t *count)
{
    size_t len;
    double *p = copy_of(m, QF_MCA_PAIRS, &len);
    *sn = *tau = 0.0;
    *count = 0;
    for (size_t b = 0; b < len / 5; b++) {
        size_t i = (size_t)p[5 * b], j = (size_t)p[5 * b + 1];
        if (i / columns != j / columns)
            continue;
        *sn += p[5 * b + 2];
        *tau += fabs(p[5 * b + 3]);
        (*count)++;
    }
    *sn /= (double)*count;
    *tau /= (double)*count;
    free(p);
}

static void test_break_and_weld_under_uniaxial_strain(void **state)
{
    (void)state;
    const int columns = 10, rows = 8;
    const size_t n = (size_t)columns * (size_t)rows;
    qf_mca *m = block(columns, rows);
    qf_mca_config c = {.struct_size = sizeof c};
    assert_status(qf_mca_get_config(m, &c), QF_OK, "config");
    assert_true(c.weld_stress == c.elastic_limit); /* the automatic weld stress */
    mca_coeffs co = qf_mca_testing_coeffs(m);
    /* Stretch in steps of 0.15 %: the pairs along x take the strain of the box, the others
     * a quarter of it; 1.0015^26 - 1 = 0.0397 and 1.0015^27 - 1 = 0.0413 straddle eps_c. */
    double stretch = 1.0, de = 0.0015, sn, tau;
    size_t nx;
    int broke_at = -1;
    for (int k = 0; k < 40 && broke_at < 0; k++) {
        assert_status(qf_mca_apply_strain(m, de, 0), QF_OK, qf_mca_last_error(m));
        stretch *= 1.0 + de;
        double strain = stretch - 1.0;
        qf_mca_stats s = stats_of(m);
        if (strain <= c.breaking_strain) {
            assert_int_equal(s.pair_breaks, 0);
            assert_int_equal(s.linked_pairs, 3 * n);
            continue;
        }
        /* the first increment beyond eps_c: every pair along x (one per automaton) */
        assert_int_equal(s.pair_breaks, n);
        assert_int_equal(s.linked_pairs, 2 * n);
        assert_true(sum_of(m, QF_MCA_PAIR_BREAKS) == 2.0 * (double)n);
        assert_true(sum_of(m, QF_MCA_PAIR_WELDS) == 0.0);
        /* the energy they stored: G S d eps^2 each (no shear in a homogeneous strain) */
        double released = qf_mca_released_energy(m);
        double expected = (double)n * co.G * co.S * co.d * strain * strain;
        print_message("# broke at strain %.5f: released %.6g J (expected %.6g J)\n", strain,
                      released, expected);
        assert_true(fabs(released - expected) <= 1e-9 * expected);
        x_pairs(m, (size_t)columns, &sn, &tau, &nx);
        assert_int_equal(nx, n);
        assert_true(sn == 0.0); /* broken and apart: no force */
        broke_at = k;
    }
    assert_true(broke_at > 0);
    /* Compress back past the weld overlap (0.005) in steps of 0.1 %: the broken pairs touch
     * at zero strain and weld at the first increment with eps <= -0.005, where their
     * compression (2G |eps| + ...) exceeds sigma_w = elastic_limit. */
    double prev_sn = NAN, prev_strain = NAN, prev_slope = NAN;
    int welded_at = -1;
    for (int k = 0; k < 60; k++) {
        double e = k == 0 ? 1.001 / stretch - 1.0 : -0.001; /* first back to +0.1 % */
        assert_status(qf_mca_apply_strain(m, e, 0), QF_OK, qf_mca_last_error(m));
        stretch *= 1.0 + e;
        double strain = stretch - 1.0;
        qf_mca_stats s = stats_of(m);
        x_pairs(m, (size_t)columns, &sn, &tau, &nx);
        double slope = (sn - prev_sn) / (strain - prev_strain);
        if (s.pair_welds == 0) {
            assert_true(strain > -c.weld_overlap);
            assert_true(strain < 0 ? sn < 0 : sn == 0); /* touching: compression only */
            if (prev_strain < 0)
                prev_slope = slope;
            prev_sn = sn;
            prev_strain = strain;
            continue;
        }
        assert_true(strain <= -c.weld_overlap);
        assert_int_equal(s.pair_welds, n);
        assert_int_equal(s.linked_pairs, 3 * n);
        assert_true(sum_of(m, QF_MCA_PAIR_WELDS) == 2.0 * (double)n);
        /* No jump: sigma_n changes across the weld at the slope of the increments before
         * (which varies by O(increment) = 1e-3 from the geometry of the 60-degree pairs);
         * a lost normal stress would change it by |sigma_n| ~ 0.9 GPa, six times the
         * change of an increment. */
        print_message("# welded at strain %.5f: sigma_n %.6g Pa, slope %.6g Pa (before %.6g "
                      "Pa), tau %.3g Pa\n",
                      strain, sn, slope, prev_slope, tau);
        assert_true(sn < -c.weld_stress);
        assert_true(fabs(slope - prev_slope) <= 1e-3 * fabs(prev_slope));
        assert_true(tau == 0.0);
        welded_at = k;
        break;
    }
    assert_true(welded_at > 0);
    assert_status(qf_mca_apply_strain(m, 0.01, 0), QF_OK, qf_mca_last_error(m));
    x_pairs(m, (size_t)columns, &sn, &tau, &nx);
    assert_true(sn > 0);
    assert_int_equal(stats_of(m).pair_breaks, n);
    qf_mca_destroy(m);
}

/* With plasticity a pair breaks beyond eps_c or by its stress once an end is at point C of
 * the hardening curve: a plastic block stretched in x breaks in the first increment in which
 * either holds, and not before. (In uniaxial strain the strain comes first: eps_p is 0.032 at
 * eps_c, short of eps_p(C) = 0.0373.) */
static void test_plastic_block_breaks_within_one_increment(void **state)
{
    (void)state;
    const int columns = 6, rows = 6;
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    qf_mca_config_set_string(&c, "plasticity", "radial_return");
    c.columns = columns;
    c.rows = rows;
    c.pair_switching = 1;
    qf_mca *m = create(&c);
    double E = c.youngs_modulus, ep_c = c.breaking_strain - c.ultimate_strength / E;
    double stretch = 1.0, de = 0.001;
    int broke = 0;
    for (int k = 0; k < 80 && !broke; k++) {
        assert_status(qf_mca_apply_strain(m, de, 0), QF_OK, qf_mca_last_error(m));
        stretch *= 1.0 + de;
        double ep = max_of(m, QF_MCA_PLASTIC_STRAIN);
        qf_mca_stats s = stats_of(m);
        int due = ep >= ep_c || stretch - 1.0 > c.breaking_strain;
        if (s.pair_breaks > 0 || due)
            print_message("# increment %d: strain %.4f, max eps_p %.5f (C: %.5f), %llu breaks\n",
                          k, stretch - 1.0, ep, ep_c, (unsigned long long)s.pair_breaks);
        assert_int_equal(s.pair_breaks > 0, due);
        broke = s.pair_breaks > 0;
    }
    assert_true(broke);
    qf_mca_destroy(m);
}

/* A friction domain with switching whose pairs break at a small strain, so that a short run
 * has breaks and welds (the noise shakes the bonds). */
static qf_mca *friction(int columns, int rows, int fuse, double margin)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    c.columns = columns;
    c.rows = rows;
    c.velocity = 10.0;
    c.ramp_time = 0;
    c.velocity_noise = 20.0;
    c.pair_switching = 1;
    c.yield_strain = 0.002;
    c.breaking_strain = 0.003;
    c.weld_overlap = 0.001;
    c.weld_stress = 50e6;
    qf_mca *m = create(&c);
    assert_status(qf_mca_testing_set_fusion(m, fuse, margin), QF_OK, "fuse steps");
    return m;
}

static void test_fused_single_split_same_bits_with_events(void **state)
{
    (void)state;
    /* Wide enough that the steps of a block overlap (step lag < automata). */
    const int columns = 60, rows = 40;
    const uint64_t steps = 240;
    qf_mca *a = friction(columns, rows, 8, 2.0);  /* one call, fused blocks */
    qf_mca *b = friction(columns, rows, 1, 2.0);  /* one call, single steps */
    qf_mca *c = friction(columns, rows, 8, 2.0);  /* calls of 7 and 1 steps, fused */
    step_three_ways(a, b, c, steps);
    mca_testing_info ia = qf_mca_testing_info(a);
    qf_mca_stats sa = stats_of(a);
    print_message("# %llu breaks, %llu welds in %llu steps; %llu fused, %llu reruns, step lag "
                  "%lld of %zu automata\n",
                  (unsigned long long)sa.pair_breaks, (unsigned long long)sa.pair_welds,
                  (unsigned long long)steps, (unsigned long long)ia.fused_steps,
                  (unsigned long long)ia.reruns, (long long)ia.step_lag, ia.automata);
    assert_true(sa.pair_breaks > 0 && sa.pair_welds > 0);
    assert_true(ia.step_lag < (int64_t)ia.automata);
    /* the events happen inside fused blocks and do not end them */
    assert_true(ia.fused_steps > steps / 2);
    assert_int_equal(qf_mca_testing_info(b).fused_steps, 0);
    assert_same(a, b);
    assert_same(a, c);
    qf_mca_destroy(a);
    qf_mca_destroy(b);
    qf_mca_destroy(c);
}

/* The domain of the rollback test after 60 steps, free automaton k then thrown down at
 * 0.4 d per step (below the screen's d/2): its bonds break at once, and it blows up a few
 * steps later against its neighbours. */
static qf_mca *thrown(size_t *k)
{
    qf_mca *m = friction(30, 20, 8, 2.0);
    assert_status(qf_mca_step(m, 60), QF_OK, qf_mca_last_error(m));
    mca_testing_info info = qf_mca_testing_info(m);
    *k = info.free_lo + 10 * 30 + 7;
    qf_mca_testing_array(m, QF_MCA_TESTING_VY)[*k] =
        -0.4 * qf_mca_testing_coeffs(m).d / info.dt;
    qf_mca_testing_moved(m);
    return m;
}

static void test_blow_up_restores_the_pair_states(void **state)
{
    (void)state;
    size_t k;
    qf_mca *m = thrown(&k);
    qf_mca_stats before = stats_of(m);
    uint64_t hash = hash_of(m), full = qf_mca_testing_hash(m);
    double released = qf_mca_released_energy(m);
    size_t count;
    double *breaks = copy_of(m, QF_MCA_PAIR_BREAKS, &count);
    /* The same state one step on: that step broke pairs of the thrown automaton. */
    qf_mca *probe = thrown(&k);
    assert_status(qf_mca_step(probe, 2), QF_OK, qf_mca_last_error(probe));
    double *probe_breaks = copy_of(probe, QF_MCA_PAIR_BREAKS, &count);
    assert_true(probe_breaks[k] > breaks[k]);
    assert_true(qf_mca_released_energy(probe) > released);
    qf_mca_destroy(probe);
    free(probe_breaks);
    /* The call that breaks them and then blows up gives the state back as it was. */
    qf_status s = qf_mca_step(m, 50);
    print_message("# %s | %s\n", qf_status_name(s), qf_mca_last_error(m));
    assert_int_equal(s, QF_ERR_UNSTABLE);
    assert_int_equal(hash_of(m), hash);
    assert_int_equal(qf_mca_testing_hash(m), full);
    qf_mca_stats after = stats_of(m);
    assert_int_equal(after.pair_breaks, before.pair_breaks);
    assert_int_equal(after.pair_welds, before.pair_welds);
    assert_int_equal(after.linked_pairs, before.linked_pairs);
    assert_true(qf_mca_released_energy(m) == released);
    double *again = copy_of(m, QF_MCA_PAIR_BREAKS, &count);
    assert_memory_equal(again, breaks, count * sizeof *again);
    /* and the handle steps on as it would have without the call */
    assert_status(qf_mca_step(m, 1), QF_OK, qf_mca_last_error(m));
    free(again);
    free(breaks);
    qf_mca_destroy(m);
}

static void test_parameters_refused_naming_the_bound(void **state)
{
    (void)state;
    const char *names[] = {"weld_overlap", "weld_stress"};
    const double bad[][4] = {{NAN, INFINITY, 0.0, 0.6}, {INFINITY, -INFINITY, 0.0, -1e6}};
    const char *bound[] = {"0.5", "0"};
    for (int p = 0; p < 2; p++) {
        for (int b = 0; b < 4; b++) {
            qf_mca_config c, copy;
            qf_mca_config_init(&c);
            copy = c;
            assert_status(qf_mca_config_set(&c, names[p], bad[p][b]), QF_ERR_OUT_OF_RANGE,
                          names[p]);
            const char *msg = qf_mca_config_last_error(&c);
            assert_non_null(strstr(msg, names[p]));
            if (b == 3)
                assert_non_null(strstr(msg, bound[p]));
            assert_memory_equal(&c, &copy, offsetof(qf_mca_config, last_error));
        }
    }
    /* NaN is the automatic weld stress: the elastic limit */
    qf_mca_config c;
    qf_mca_config_init(&c);
    assert_status(qf_mca_config_set(&c, "weld_stress", NAN), QF_OK, "auto");
    c.pair_switching = 1;
    c.elastic_limit = 200e6;
    c.columns = 6;
    c.rows = 6;
    qf_mca *m = create(&c);
    qf_mca_config got = {.struct_size = sizeof got};
    assert_status(qf_mca_get_config(m, &got), QF_OK, "config");
    assert_true(got.weld_stress == 200e6);
    qf_mca_destroy(m);
}

/* Switching on without a switch changes nothing: the bits of switching off. */
static void test_no_switch_same_bits_as_off(void **state)
{
    (void)state;
    qf_mca *on = NULL, *off = NULL;
    for (int k = 0; k < 2; k++) {
        qf_mca_config c;
        qf_mca_config_init(&c);
        c.columns = 30;
        c.rows = 20;
        c.velocity = 10.0;
        c.velocity_noise = 5.0;
        c.pair_switching = k;
        *(k ? &on : &off) = create(&c);
    }
    assert_status(qf_mca_step(on, 120), QF_OK, qf_mca_last_error(on));
    assert_status(qf_mca_step(off, 120), QF_OK, qf_mca_last_error(off));
    assert_int_equal(stats_of(on).pair_breaks, 0);
    assert_int_equal(stats_of(on).pair_welds, 0);
    assert_true(qf_mca_testing_info(on).fused_steps > 60);
    const int arrays[] = {QF_MCA_POSITIONS, QF_MCA_VELOCITIES, QF_MCA_ANGLES, QF_MCA_OMEGAS,
                          QF_MCA_PAIRS, QF_MCA_STRESS};
    for (size_t a = 0; a < sizeof arrays / sizeof arrays[0]; a++) {
        size_t na, nb;
        double *x = copy_of(on, arrays[a], &na), *y = copy_of(off, arrays[a], &nb);
        assert_int_equal(na, nb);
        assert_memory_equal(x, y, na * sizeof *x);
        free(x);
        free(y);
    }
    qf_mca_destroy(on);
    qf_mca_destroy(off);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_break_and_weld_under_uniaxial_strain),
        cmocka_unit_test(test_plastic_block_breaks_within_one_increment),
        cmocka_unit_test(test_fused_single_split_same_bits_with_events),
        cmocka_unit_test(test_blow_up_restores_the_pair_states),
        cmocka_unit_test(test_parameters_refused_naming_the_bound),
        cmocka_unit_test(test_no_switch_same_bits_as_off),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
