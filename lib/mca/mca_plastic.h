/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Plasticity of an MCA domain: the radial return of every automaton on the trial stresses of
 * a step and the plastic offsets it gives the linked pairs (mca_return.h for one automaton;
 * docs/mca-plasticity.md). */
#ifndef QF_MCA_PLASTIC_H
#define QF_MCA_PLASTIC_H

#include "mca_domain.h"

/* The plastic stages of a step, run by the sweep (mca_sweep.c) between the volumetric
 * strains and the forces, each on the automata [lo, hi) or the linked pairs whose i end is in
 * it, a reach apart (the pairs' strains, u_t and distances in the sweep's ring, or with
 * stored in the pair arrays):
 *  - trial: the trial sigma_n and tau of the pairs from the total law with their offsets, into
 *    the ring (ring_sn, ring_tau); needs the theta of both ends;
 *  - return_automata: the radial return of the automata (qf_mca_return_stress on the
 *    Love-Weber average of the trial stresses); adds the increments to their eps_p and
 *    eps_p,zz and leaves the scale factor M and the mean stress of each in return_scale and
 *    return_mean; needs the trial stresses of every pair of the automaton; returns the last
 *    automaton that yielded (-1: none did: every scale is 1); adds the plastic work of each
 *    return (qf_mca_zz_plastic_work) to *work in automaton order;
 *  - correct: each pair corrected from its more-yielded end by adding to its offsets; needs
 *    the return of both ends; adds the plastic work of each correction
 *    (qf_mca_pair_plastic_work) to work[b mod MCA_WORK_LANES] in pair order.
 * With pair switching a broken pair's trial stresses are those of an unlinked contact (the
 * normal stress clipped to compression while it touches, no shear) and it is not corrected.
 * The sweep books the two sums when the step ends, so that fused and single steps agree. */
/* The lanes of the corrections' plastic work: pair b's into lane b mod 4, each summed in pair
 * order (a fixed order whatever the pieces of a sweep, and four add chains side by side). */
#define MCA_WORK_LANES 4

void qf_mca_plastic_trial(qf_mca *m, size_t lo, size_t hi, int stored);
int64_t qf_mca_plastic_return_automata(qf_mca *m, size_t lo, size_t hi, double *work);
void qf_mca_plastic_correct(qf_mca *m, size_t lo, size_t hi, double work[MCA_WORK_LANES]);

/* The volume V that automaton k's contact faces enclose, sum of (r/2) S/2 over its linked
 * pairs in incidence order, with the pair distances r[b & mask] (the sweep's ring, or the
 * stored distances with mask = SIZE_MAX): the volume its out-of-plane energy is counted in.
 * The return averages over the same sum of the same terms (qf_mca_face_volume, in incidence
 * order), so that the two agree bit for bit. */
double qf_mca_automaton_volume(const qf_mca *m, const double *r, size_t mask, size_t k);

/* The same volume at the pairs' reference distances r0: the volume the out-of-plane elastic
 * energy V G eps_p,zz^2 of automaton k is counted in, constant between changes of its pairs
 * like the factor S r0 of the pair terms, so that the stored energy is a potential of the pair
 * forces (the energy ledger; the current volume would change the energy with no force doing
 * work). */
double qf_mca_reference_volume(const qf_mca *m, size_t k);

/* The out-of-plane stress lambda theta - 2G eps_p,zz of automaton k, Pa (plane strain; the
 * elastic value lambda theta without plasticity). */
double qf_mca_zz_stress(const qf_mca *m, size_t k);

#endif
