/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The state of an MCA domain (struct qf_mca): the automata, their pairs, the rigid top, the
 * step and what a call saves to roll back. */
#ifndef QF_MCA_DOMAIN_H
#define QF_MCA_DOMAIN_H

#include <gsl/gsl_rng.h>

#include "core/handle.h"
#include "mca_config.h"
#include "mca_fusion.h"
#include "mca_hardening.h"
#include "mca_ledger.h"
#include "mca_pairs.h"

/* A linked pair stretched or squeezed beyond this strain means the step blew up (part 1
 * has no fracture; physical strains stay below the breaking strain 0.04). */
#define QF_MCA_BLOWUP_STRAIN 0.5

/* Kinds of automata for the integrator. */
enum { MCA_FREE = 0, MCA_TOP = 1, MCA_FIXED = 2 };

typedef struct mca_readouts mca_readouts; /* the readout window (mca_readouts.h) */

/* Dynamic scalars; everything a rollback restores besides the arrays. */
typedef struct mca_scalars {
    double time;
    uint64_t step;
    double top_x, top_y, top_vy; /* rigid top: x offset, y offset, y velocity */
    double top_fx, top_fy;       /* pair forces on the top row from the bodies, N */
    double lx, ly;               /* box lengths (changed by qf_mca_apply_strain) */
    mca_ledger ledger;           /* the energy ledger's sums */
    /* Pair switching (mca_switch.h): events since creation and the stored energy of the
     * pairs at their breaks, J (added at the end of each step), and the pairs of the linked
     * list unlinked now (changed at each switch). */
    uint64_t breaks, welds, unlinked_pairs;
    double released_energy;
} mca_scalars;

/* The dynamic arrays of n saved at the start of a call; with plasticity the automata's two
 * plastic strains as well. */
#define MCA_BACKUP_ARRAYS 11
#define MCA_BACKUP_PLASTIC_ARRAYS 2
/* and with pair switching the automata's break and weld counters */
#define MCA_BACKUP_SWITCH_ARRAYS 2
/* The next step's rebuild test as the closing sweep of a step ran it on the free automata,
 * at the positions the next drift will give for a step h: the largest squared displacement
 * since the rebuild (moved2; beyond qf_mca_skin_limit2 the next step rebuilds) and of that
 * drift (stride2). Valid until any other change of the state. */
typedef struct mca_prediction {
    int valid;
    double h, moved2, stride2;
} mca_prediction;

/* What a call saves at its start to roll back to, besides the pairs (mca_pairs.h). */
typedef struct mca_saved {
    double *arrays; /* MCA_BACKUP_ARRAYS arrays of n: x, y, vx, vy, angle, omega, fx, fy,
                     * torque, xref, yref (then, with plasticity, MCA_BACKUP_PLASTIC_ARRAYS:
                     * plastic_strain, zz_plastic_strain; then, with pair switching,
                     * MCA_BACKUP_SWITCH_ARRAYS: pair_breaks, pair_welds) */
    mca_scalars scalars;
    qf_mca_stats stats;
    mca_prediction next;
} mca_saved;

struct qf_mca {
    qf_mca_config cfg; /* resolved */
    mca_coeffs coeffs;
    mca_scalars scalars;
    size_t n;
    double *x, *y, *vx, *vy, *angle, *omega, *fx, *fy, *torque;
    double *x0, *y0;     /* initial positions (top row reference) */
    double *xref, *yref; /* positions at the last neighbour rebuild */
    double *theta;       /* in-plane volumetric strain */
    /* With plasticity (NULL without): the equivalent plastic strain eps_p and the out-of-plane
     * plastic strain eps_p,zz of each automaton (state), the scale factor M and the mean
     * stress of its last return (scratch of the step, mca_plastic.c; the pairs' trial
     * stresses are in the sweep's ring). */
    double *plastic_strain, *zz_plastic_strain;
    double *return_scale, *return_mean;
    /* With pair switching (NULL without): the break and weld events of each automaton's
     * pairs since creation (state; doubles, as copied out). */
    double *pair_breaks, *pair_welds;
    mca_hardening curve; /* sigma_Y(eps_p), with plasticity */
    int32_t *ncount;     /* contacting pairs */
    unsigned char *kind;
    int32_t *body, *row;
    mca_bonds bond;
    size_t nbonds;
    mca_contacts contacts;
    /* The largest index distance |i - j| of a linked pair (bond_reach) and of any pair
     * (reach): the lag between the stages of the sweep. */
    size_t bond_reach, reach;
    size_t min_reach; /* the stages at least this far apart (tests: n makes them separate
                       * passes over the whole domain); 0 by default */
    mca_cells cells;
    size_t ntop;             /* automata in the top row */
    size_t free_lo, free_hi; /* the free automata are [free_lo, free_hi) when free_range */
    int free_range;
    double top_mass;
    mca_saved saved; /* the start of the current call */
    qf_drive drive;
    qf_handle core;      /* callbacks, busy flag, last error */
    mca_prediction next; /* the next step's rebuild test, as the last sweep predicted it */
    mca_fusion fusion;   /* fused blocks: their limits, the planner's state, counters */
    int ring_too_small;  /* the sweep's ring could not grow to the reach (out of memory) */
    uint64_t observed;   /* the last step the observer has seen in this call */
    double dt, stable_dt;
    double worst_strain;  /* largest |eps| of a linked pair at the last evaluation when some
                           * |eps| exceeds QF_MCA_BLOWUP_STRAIN (or is NaN), else 0 */
    int32_t worst_pair_i; /* an automaton of that pair (-1 when not searched) */
    gsl_rng *rng;
    qf_mca_stats stats;
    /* The absorbing band (mca_band.c): the free automata [free_lo, band_hi) are damped at
     * band_rate[k - free_lo]; band_hi = 0 without a band. */
    size_t band_hi;
    double *band_rate;
    mca_readouts *readouts; /* the readout window, NULL when none is open */
};

#endif
