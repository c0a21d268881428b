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
 *    automaton that yielded (-1: none did: every scale is 1);
 *  - correct: each pair corrected from its more-yielded end by adding to its offsets; needs
 *    the return of both ends. */
void qf_mca_plastic_trial(qf_mca *m, size_t lo, size_t hi, int stored);
int64_t qf_mca_plastic_return_automata(qf_mca *m, size_t lo, size_t hi);
void qf_mca_plastic_correct(qf_mca *m, size_t lo, size_t hi);

/* The volume V that automaton k's contact faces enclose, sum of (r/2) S/2 over its linked
 * pairs in incidence order, with the pair distances r[b & mask] (the sweep's ring, or the
 * stored distances with mask = SIZE_MAX): the volume its out-of-plane energy is counted in.
 * The return averages over the same sum of the same terms (qf_mca_face_volume, in incidence
 * order), so that the two agree bit for bit. */
double qf_mca_automaton_volume(const qf_mca *m, const double *r, size_t mask, size_t k);

/* The out-of-plane stress lambda theta - 2G eps_p,zz of automaton k, Pa (plane strain; the
 * elastic value lambda theta without plasticity). */
double qf_mca_zz_stress(const qf_mca *m, size_t k);

#endif
