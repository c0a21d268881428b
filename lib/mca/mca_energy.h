/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The energy ledger's readout and its quasi-static loading term (mca_energy.c). */
#ifndef QF_MCA_ENERGY_H
#define QF_MCA_ENERGY_H

#include "mca_domain.h"

/* The energies and the ledger of the domain as it is (qf_mca_energy_get's fields, J). */
void qf_mca_ledger_read(const qf_mca *m, qf_mca_energy *e);

/* The xx and yy components of the pair virial sum over pairs of f_i (x) r_ij (f_i the elastic
 * force of the pair on its i end, r_ij from i to j) from the stored pair values, N m: the box
 * volume times the domain's mean stress, the rate of work of an affine stretch. */
void qf_mca_virial(const qf_mca *m, double virial[2]);

/* The work of an affine stretch by (exx, eyy) whose path begins with the virial `before` and
 * ends with `after` (both in the same units), by the trapezoidal rule in the strain, J. */
double qf_mca_stretch_work(double exx, double eyy, const double before[2], const double after[2]);

#endif
