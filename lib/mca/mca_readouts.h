/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The readout window of a friction domain (mca_readouts.c, docs/mca-readouts.md): samples
 * taken as the steps run, the time series of the friction coefficient, shear and normal
 * stress and sliding velocity, and the profiles summed in consecutive parts, so that once
 * MSER-5 has found where the steady state starts the profiles can be averaged from there on.
 */
#ifndef QF_MCA_READOUTS_H
#define QF_MCA_READOUTS_H

#include "mca_domain.h"
#include "mca_profile.h"

/* Parts the profiles are summed in: when all are full, neighbours are merged in pairs and
 * the parts hold twice as many samples, so the steady start is found to within 1/32 of the
 * series (at worst) at a cost in memory that does not grow with the run. */
#define MCA_READOUTS_PARTS 64

/* Batches MSER-5 needs: two QF_SERIES_MSER_KEEP of QF_SERIES_MSER_BATCH samples. */
#define MCA_READOUTS_MIN_SAMPLES 50

struct mca_readouts {
    uint64_t every;     /* sampling interval, steps */
    uint64_t last_step; /* step of the last sample, or of the window's opening */
    uint64_t restarted; /* 1 + the step at which a failed call discarded the samples; 0 */
    mca_profile_layout layout;
    size_t count, cap; /* samples taken, and room for */
    double *time, *mu, *shear, *pressure, *velocity; /* the series, cap each */
    mca_profile parts[MCA_READOUTS_PARTS];
    size_t parts_used, per_part; /* parts begun; samples per part */
    uint64_t *events;            /* 2n: break then weld counters as integers (switching) */
    double *strain;              /* n: pair plasticity's plastic strain per automaton */
    /* The readouts as last computed (for `computed` samples; SIZE_MAX: none yet). */
    size_t computed;
    qf_mca_readouts result;
    mca_profile steady; /* the profiles of the steady window; sums NULL when none */
};

/* The window of `every` steps, replacing any open one. */
qf_status qf_mca_readouts_open(qf_mca *m, uint64_t every);
void qf_mca_readouts_close(qf_mca *m);
/* 1 when the window wants a sample after step `step` (a block must end there). */
int qf_mca_readouts_due(const qf_mca *m, uint64_t step);
/* A sample of the domain after a completed step, if due and not taken already. */
qf_status qf_mca_readouts_sample(qf_mca *m);
/* After a failed call restored the state of its start: the samples are dropped. */
void qf_mca_readouts_discard(qf_mca *m);
/* The readouts now (computed when new samples came since last asked) and, when `steady` is
 * not NULL, the profiles of the steady window (NULL when there is none). NULL without a
 * window. */
const qf_mca_readouts *qf_mca_readouts_now(const qf_mca *m, const mca_profile **steady);

#endif
