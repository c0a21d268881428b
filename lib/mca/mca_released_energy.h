/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The elastic energy released by breaking (pair switching): the running sum, since the
 * domain's creation, of the stored energy each pair of the linked list held in its shear and,
 * when not in contact, in its normal strain at the step it broke (the energy the break takes
 * out of the elastic energy; docs/mca.md). 0 without pair switching. Rolled back with the
 * state. For the energy ledger. */
#ifndef QF_MCA_RELEASED_ENERGY_H
#define QF_MCA_RELEASED_ENERGY_H

#include "quasifluid/qf_mca.h"

/* J (absolute, not per area). */
double qf_mca_released_energy(const qf_mca *m);

#endif
