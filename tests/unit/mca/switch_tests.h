/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the tests of pair switching share (test_mca_switch.c, test_mca_candidate_weld.c,
 * test_mca_broken_contact.c): a domain from a config, its statistics and state hash, the
 * check that two domains hold the same state bit for bit with the same events, and copies of
 * its arrays. */
#ifndef QF_TEST_SWITCH_TESTS_H
#define QF_TEST_SWITCH_TESTS_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mca/mca_released_energy.h"
#include "mca/mca_testing.h"
#include "qf_test.h"
#include "qf_test_state.h"
#include "quasifluid/quasifluid.h"

static inline qf_mca *create(qf_mca_config *c)
{
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

static inline qf_mca_stats stats_of(const qf_mca *m)
{
    qf_mca_stats s = {.struct_size = sizeof s};
    assert_status(qf_mca_stats_get(m, &s), QF_OK, "stats");
    return s;
}

QF_TEST_DEFINE_HASH_OF(mca)

/* a and b hold the same state bit for bit (the pair states, the candidates' histories, the
 * counters and the released energy are in the state hash) with the same events. */
static inline void assert_same(const qf_mca *a, const qf_mca *b)
{
    assert_int_equal(hash_of(a), hash_of(b));
    assert_int_equal(qf_mca_testing_hash(a), qf_mca_testing_hash(b));
    qf_mca_stats sa = stats_of(a), sb = stats_of(b);
    assert_int_equal(sa.steps, sb.steps);
    assert_int_equal(sa.neighbour_rebuilds, sb.neighbour_rebuilds);
    assert_int_equal(sa.pair_breaks, sb.pair_breaks);
    assert_int_equal(sa.pair_welds, sb.pair_welds);
    assert_int_equal(sa.linked_pairs, sb.linked_pairs);
    double ea = qf_mca_released_energy(a), eb = qf_mca_released_energy(b);
    assert_memory_equal(&ea, &eb, sizeof ea);
}

/* `steps` steps of a (fused blocks) and b (single steps) in one call each, of c in calls of 7
 * and 1 steps. */
static inline void step_three_ways(qf_mca *a, qf_mca *b, qf_mca *c, uint64_t steps)
{
    assert_status(qf_mca_step(a, steps), QF_OK, qf_mca_last_error(a));
    assert_status(qf_mca_step(b, steps), QF_OK, qf_mca_last_error(b));
    for (uint64_t done = 0; done < steps;) {
        uint64_t k = done % 8 == 0 ? 7 : 1;
        assert_status(qf_mca_step(c, k), QF_OK, qf_mca_last_error(c));
        done += k;
    }
}

/* A copy of array `which` (free it) and its length. */
static inline double *copy_of(const qf_mca *m, int which, size_t *count)
{
    assert_status(qf_mca_copy_array(m, which, NULL, 0, count), QF_OK, "length");
    double *a = malloc(*count * sizeof *a + 1);
    assert_non_null(a);
    assert_status(qf_mca_copy_array(m, which, a, *count, count), QF_OK, "copy");
    return a;
}

/* The largest value of array `which`. */
static inline double max_of(const qf_mca *m, int which)
{
    size_t count;
    double *a = copy_of(m, which, &count), top = -HUGE_VAL;
    for (size_t k = 0; k < count; k++)
        top = fmax(top, a[k]);
    free(a);
    return top;
}

#endif
