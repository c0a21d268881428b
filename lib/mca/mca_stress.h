/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the observers compute from the stored pair state (mca_stress.c). */
#ifndef QF_MCA_STRESS_H
#define QF_MCA_STRESS_H

#include "mca_domain.h"

/* Normal and shear stress of linked pair b at the last evaluation (from its eps, u_t and the
 * automata's theta: the same expressions, hence the same bits, as in the force loop). */
double qf_mca_bond_sn(const qf_mca *m, size_t b);
double qf_mca_bond_tau(const qf_mca *m, size_t b);
/* Homogenised (Love-Weber) stress sxx, syy, sxy of every automaton into s[3n]. */
void qf_mca_all_stresses(const qf_mca *m, double *s);
double qf_mca_elastic_energy(const qf_mca *m);
double qf_mca_kinetic_energy(const qf_mca *m);

#endif
