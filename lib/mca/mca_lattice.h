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
/* Copies linked pair from into slot to (all fields; for editing the list, which is then
 * indexed again by qf_mca_index_bonds). QF_ERR_OUT_OF_MEMORY when the list cannot be saved
 * first (qf_mca_bonds_will_change). */
qf_status qf_mca_bond_copy(qf_mca *m, size_t to, size_t from);
/* Saves the linked pairs for a rollback: their dynamic state and count now, the list itself
 * when it is first about to change (qf_mca_bonds_will_change), so that a call that changes no
 * pair copies no list. */
void qf_mca_bonds_save(qf_mca *m);
/* Called before the list of linked pairs (ends, reference distances and angles) is written
 * or indexed: copies it, as at the last qf_mca_bonds_save, on the first change since. Every
 * writer of the list calls it (qf_mca_bond_copy, qf_mca_index_bonds do). */
qf_status qf_mca_bonds_will_change(qf_mca *m);
/* Brings the saved linked pairs back; where the list changed since, with its incidence lists,
 * start offsets and reach (the caller then indexes the contacts and sizes the ring). */
void qf_mca_bonds_restore(qf_mca *m);

#endif
