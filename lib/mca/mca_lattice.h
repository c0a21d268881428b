/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The domain's arrays, the hexagonal packing and its linked pairs (mca_lattice.c). */
#ifndef QF_MCA_LATTICE_H
#define QF_MCA_LATTICE_H

#include "mca_domain.h"

/* Allocates the arrays of the config's domain, packs the automata, links the pairs and builds
 * the contact list (the sweep's ring is sized by the caller: qf_mca_size_ring). */
qf_status qf_mca_build(qf_mca *m);
void qf_mca_free_arrays(qf_mca *m);
/* (Re)builds the incidence lists, start offsets and reach of the linked pairs after the pair
 * list changed; QF_ERR_INVALID_ARGUMENT when the list is not in increasing i order or not a
 * hexagonal packing. */
qf_status qf_mca_index_bonds(qf_mca *m);
/* Copies linked pair from into slot to (all fields; for editing the list). */
void qf_mca_bond_copy(qf_mca *m, size_t to, size_t from);

#endif
