/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Plasticity of an MCA domain: the radial return of every automaton on the trial stresses of
 * a step and the plastic offsets it gives the linked pairs (mca_return.h for one automaton;
 * docs/mca-plasticity.md). */
#ifndef QF_MCA_PLASTIC_H
#define QF_MCA_PLASTIC_H

#include "mca_domain.h"

/* After the trial stresses of a step (the pairs' strains and u_t in the sweep's ring, or with
 * stored in the pair arrays, and every automaton's theta): returns every automaton with linked
 * pairs to its yield surface, adds the increments to its eps_p and eps_p,zz and corrects each
 * pair from its more-yielded end by adding to its offsets. Needs a ring that holds every pair
 * (a reach of n). */
void qf_mca_plastic_return(qf_mca *m, int stored);

/* The volume V that automaton k's contact faces enclose, sum of (r/2) S/2 over its linked
 * pairs in incidence order, with the pair distances r[b & mask] (the sweep's ring, or the
 * stored distances with mask = SIZE_MAX): the volume its return averages over and its
 * out-of-plane energy is counted in, so that the two agree bit for bit. */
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
