/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vectorised loops of the plastic stages of the step (mca_plastic_kernels.c, called by
 * mca_plastic.c): the pairs' trial stresses and terms, the automata's averaged stresses and
 * elastic test, the pairs' corrections. Compiled like mca_kernels.c for AVX-512, AVX2 and
 * baseline x86-64; ISO C mode gives the same bits in every clone. */
#ifndef QF_MCA_PLASTIC_KERNELS_H
#define QF_MCA_PLASTIC_KERNELS_H

#include <stddef.h>
#include <stdint.h>

#include "mca_hardening.h"
#include "mca_pairs.h"

/* What the trial stresses of a run of linked pairs read (each array at the run's first pair:
 * the pairs' ends, r0, strains, u_t, distances, normals and offsets) and write (the ring's
 * entries of the run, mca_pairs.h). */
typedef struct mca_trial_input {
    const int32_t *i, *j;
    const double *theta, *r0, *eps, *ut, *r, *nx, *ny, *eps_p, *u_p;
    double G2, hl, S; /* 2G, lambda/2, the face area */
} mca_trial_input;
typedef struct mca_trial_output {
    double *sn, *tau;
    double *terms; /* MCA_RING_TERMS per pair (mca_pairs.h) */
} mca_trial_output;

/* Trial sigma_n and tau of linked pairs [0, count) from the total law with their offsets
 * (mca_law.h), and for the return of their ends each pair's Love-Weber term times the volume
 * (qf_mca_love_weber_term of the tractions times (r/2) S and (r0/2) S) and its share (r/4) S
 * of the volume its ends' contact faces enclose. */
void qf_mca_trial_stresses(size_t count, const mca_trial_input *in, const mca_trial_output *out);

/* The trial stress (sxx, syy, sxy, szz) of each automaton k of [lo, hi) with linked pairs into
 * stress[4 (k - lo) ...]: the sums of its pairs' terms (in its incidence slots' ring entries,
 * ring_inc; the padding slots' entry holds +0) over the volume they enclose, and
 * sigma_zz = lambda theta - 2G eps_p,zz. An automaton without pairs gets NaN in plane. */
void qf_mca_automaton_stresses(size_t lo, size_t hi, const int32_t *restrict ring_inc,
                               const double *restrict terms, const double *restrict theta,
                               const double *restrict zz_plastic_strain, double lambda, double G,
                               double *restrict stress);

/* The elastic test of qf_mca_return_stress for automata [0, count) with trial stresses
 * stress[4 k ...], linked pairs nlinks[k] and plastic strains eps_p[k]: the von Mises stress
 * at most sigma_Y(eps_p), with the same operations. An elastic automaton, or one without
 * linked pairs, gets scale[k] = 1 and mean[k] its mean stress (0 without pairs); the others
 * (a NaN included) scale[k] = 0, for the caller's return. Returns how many those are. */
size_t qf_mca_elastic_test(size_t count, const double *restrict stress,
                           const int32_t *restrict nlinks, const double *restrict eps_p,
                           const mca_hardening *restrict curve, double *restrict scale,
                           double *restrict mean);

/* What the corrections of a run of linked pairs read: the pairs' ends, r0, trial stresses
 * (the ring's entries of the run) and, with pair switching, their state column (NULL
 * without), at the run's first pair; the automata's return_scale, return_mean and theta. */
typedef struct mca_correction {
    const int32_t *i, *j;
    const double *scale, *mean, *theta, *r0, *sn, *tau, *unlinked;
    double G, hl, S; /* G, lambda/2, the face area */
} mca_correction;

/* The corrections of linked pairs [0, count): each takes the offsets of its more-yielded
 * end (qf_mca_pair_yielding_end, qf_mca_pair_plastic_offsets) unless both ends are elastic
 * (scale exactly 1) or it is broken; a NaN is corrected and stays NaN. work[b] is the plastic
 * work of pair b's correction (qf_mca_pair_plastic_work; +0 where it is not corrected). */
void qf_mca_correct_pairs(size_t count, const mca_correction *c, double *eps_p, double *u_p,
                          double *work);

#endif
