/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vectorised loops of the plastic stages of the step (mca_plastic_kernels.c, called by
 * mca_plastic.c): the pairs' trial stresses, the screen of the automata against their yield
 * stress and the pairs' corrections. Compiled like mca_kernels.c for AVX-512, AVX2 and
 * baseline x86-64; ISO C mode gives the same bits in every clone, and the same bits as the
 * scalar return of mca_return.c. */
#ifndef QF_MCA_PLASTIC_KERNELS_H
#define QF_MCA_PLASTIC_KERNELS_H

#include <stddef.h>
#include <stdint.h>


/* What the trial stresses of a run of linked pairs read (each array at the run's first pair:
 * the pairs' ends, r0, strains, u_t, distances, normals and offsets) and write (the ring's
 * entries of the run, mca_pairs.h). */
typedef struct mca_trial_input {
    const int32_t *i, *j;
    const double *theta, *r0, *eps, *ut, *r, *nx, *ny, *eps_p, *u_p;
    double G2, hl, S; /* 2G, lambda/2, the face area */
} mca_trial_input;
typedef struct mca_trial_output {
    double *sn, *tau, *lw_xx, *lw_yy, *lw_xy, *volume;
} mca_trial_output;

/* Trial sigma_n and tau of linked pairs [0, count) from the total law with their offsets
 * (mca_law.h), and for the return of their ends each pair's Love-Weber term times the volume
 * (qf_mca_love_weber_term of the tractions times (r/2) S and (r0/2) S) and its share (r/4) S
 * of the volume its ends' contact faces enclose. */
void qf_mca_trial_stresses(size_t count, const mca_trial_input *in, const mca_trial_output *out);

/* The corrections of linked pairs [0, count): each takes the offsets of its more-yielded
 * end (qf_mca_pair_yielding_end, qf_mca_pair_plastic_offsets) unless both ends are elastic
 * (scale exactly 1); a NaN is corrected and stays NaN. */
void qf_mca_correct_pairs(size_t count, const int32_t *restrict bi, const int32_t *restrict bj,
                          const double *restrict scale, const double *restrict mean,
                          const double *restrict r0, const double *restrict sn,
                          const double *restrict tau, double *restrict eps_p,
                          double *restrict u_p, double G);

#endif
