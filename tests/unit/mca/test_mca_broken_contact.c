/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Pair switching with the radial return beyond point C (lib/mca/mca_switch.c; docs/mca.md): a
 * periodic block shortened in x and lengthened in y by the same strain in increments (an
 * isochoric flow: the pairs along x shorten at a normal stress below sigma_0):
 * - the pairs at 60 degrees break by their stress at point C, then the pairs along x, whose
 *   stress stayed below sigma_0 until then, before their strain passes -breaking_strain by
 *   more than an increment;
 * - the broken pairs, moved apart and pressed again, repel by their geometric overlap (not from
 *   the plastic shortening their bonds had), and do not weld, since their automata are beyond
 *   point C.
 */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "switch_tests.h"

/* The mean sigma_n of the pairs along x (both ends in one row) and their number. */
static double x_pairs_sn(const qf_mca *m, size_t columns, size_t *count)
{
    size_t len;
    double *p = copy_of(m, QF_MCA_PAIRS, &len), sn = 0.0;
    *count = 0;
    for (size_t b = 0; b < len / 5; b++) {
        if ((size_t)p[5 * b] / columns != (size_t)p[5 * b + 1] / columns)
            continue;
        sn += p[5 * b + 2];
        (*count)++;
    }
    free(p);
    return sn / (double)*count;
}

static void test_shortened_pairs_break_beyond_c(void **state)
{
    (void)state;
    size_t columns = 6, rows = 6, n = columns * rows, count;
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "periodic");
    qf_mca_config_set_string(&c, "plasticity", "radial_return");
    c.columns = (int64_t)columns;
    c.rows = (int64_t)rows;
    c.pair_switching = 1;
    qf_mca *m = create(&c);
    double E = c.youngs_modulus, ep_c = c.breaking_strain - c.ultimate_strength / E;
    /* the pairs along x take the box's strain in x (affine loading) */
    double sx = 1.0, sy = 1.0, de = 0.002, sn = 0.0;
    int broke = 0;
    for (int k = 0; k < 200 && !broke; k++) {
        int due = max_of(m, QF_MCA_PLASTIC_STRAIN) >= ep_c && sx - 1.0 < -c.breaking_strain;
        (void)sy;
        assert_status(qf_mca_apply_strain(m, -de, de), QF_OK, qf_mca_last_error(m));
        sx *= 1.0 - de;
        sy *= 1.0 + de;
        qf_mca_stats s = stats_of(m);
        /* the pairs at +-60 degrees (stretched and sheared) break first, by their stress
         * once an end is at C; the pairs along x stay linked at a stress below sigma_0
         * until then */
        if (s.pair_breaks < 3 * n) {
            assert_false(due);
            sn = x_pairs_sn(m, columns, &count);
            assert_true(fabs(sn) < c.ultimate_strength);
            continue;
        }
        print_message("# pairs along x broke at strain %.4f: max eps_p %.4f (C %.4f), sigma_n "
                      "before %.4g Pa, sigma_0 %.4g Pa\n",
                      sx - 1.0, max_of(m, QF_MCA_PLASTIC_STRAIN), ep_c, sn, c.ultimate_strength);
        assert_int_equal(s.pair_breaks, 3 * n);
        assert_true(sx - 1.0 >= -c.breaking_strain - 2.0 * de);
        broke = 1;
    }
    assert_true(broke);
    /* Apart along x (+0.1 %), then pressed to -1 % with y held: the broken pairs repel from
     * zero overlap (from their bonds' plastic offset, about -breaking_strain, they would not
     * touch), and none welds although overlap and stress pass the weld criterion. */
    assert_status(qf_mca_apply_strain(m, 1.001 / sx - 1.0, 0.0), QF_OK, qf_mca_last_error(m));
    assert_true(x_pairs_sn(m, columns, &count) == 0.0);
    assert_status(qf_mca_apply_strain(m, 0.99 / 1.001 - 1.0, 0.0), QF_OK, qf_mca_last_error(m));
    sn = x_pairs_sn(m, columns, &count);
    print_message("# pressed to -0.01 along x: sigma_n %.4g Pa\n", sn);
    assert_int_equal(count, n);
    /* theta = (2/N) sum eps = 2 (-0.01) at both ends (N = 2: only the pairs along x touch),
     * so sigma_n = 2G (-0.01) + lambda (-0.02); from an offset c it would be 2G |c| higher */
    mca_coeffs co = qf_mca_testing_coeffs(m);
    double geometric = -0.02 * (co.G + co.lambda);
    assert_true(fabs(sn / geometric - 1.0) <= 1e-9);
    assert_true(-sn >= co.weld_stress);
    assert_int_equal(stats_of(m).pair_welds, 0);
    qf_mca_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shortened_pairs_break_beyond_c),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
