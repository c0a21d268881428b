/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fused blocks: several steps in one sweep over the automata (mca_sweep.c), planned by the
 * stepping code (mca.c). Their limits, and what a domain keeps about them. */
#ifndef QF_MCA_FUSION_H
#define QF_MCA_FUSION_H

#include <stdint.h>

/* The most steps a fused sweep runs in one pass. */
#define QF_MCA_FUSE_MAX 16
/* The most steps per fused sweep by default: enough for the cache to serve every step of a
 * block but the first (docs/performance.md). */
#define QF_MCA_FUSE_DEFAULT 4
/* The planner's default safety factor on the skin test. */
#define QF_MCA_FUSE_MARGIN 2.0

typedef struct mca_fusion {
    int max_steps;               /* the most steps per fused sweep (1: none); sizes the ring */
    double margin;               /* the planner's safety factor on the skin test (tests: 0 plans
                                  * blocks that ignore the test, to exercise the reruns) */
    uint64_t single_steps_until; /* after a failed fused block, single steps up to this step */
    uint64_t reruns;             /* calls run again after a failed block (bench, tests) */
    uint64_t fused_steps;        /* steps run in fused blocks (bench, tests) */
} mca_fusion;

#endif
