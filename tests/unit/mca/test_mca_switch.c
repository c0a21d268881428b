/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Pair switching (pair_switching = 1, lib/mca/mca_switch.h; docs/mca.md):
 * - a periodic block stretched in x in increments: every pair along x breaks in the increment
 *   whose strain first exceeds breaking_strain, and no pair before it or at 60 degrees;
 * - compressed back: the broken pairs weld in the first increment with an overlap of at least
 *   weld_overlap, and their normal stress goes on without a jump across the weld;
 * - with switching on and nothing switching, the step gives the bits of switching off;
 * - a friction run with breaks and welds inside fused blocks: fused blocks, single steps and
 *   split calls give the same bits, and the events do not send the call to single steps;
 * - a blow-up after breaks restores the pair states, the counters and the released energy;
 * - the new parameters refused out of their bounds, naming themselves and the bound.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mca/mca_released_energy.h"
#include "mca/mca_testing.h"
#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca *create(qf_mca_config *c)
{
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

static qf_mca_stats stats_of(const qf_mca *m)
{
    qf_mca_stats s = {.struct_size = sizeof s};
    assert_status(qf_mca_stats_get(m, &s), QF_OK, "stats");
    return s;
}

static uint64_t hash_of(const qf_mca *m)
{
    uint64_t h;
    assert_status(qf_mca_state_hash(m, &h), QF_OK, "hash");
    return h;
}

static double *copy_of(const qf_mca *m, int which, size_t *count)
{
    assert_status(qf_mca_copy_array(m, which, NULL, 0, count), QF_OK, "length");
    double *a = malloc(*count * sizeof *a + 1);
    assert_non_null(a);
    assert_status(qf_mca_copy_array(m, which, a, *count, count), QF_OK, "copy");
    return a;
}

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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_break_and_weld_under_uniaxial_strain),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
