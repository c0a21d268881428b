/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The contact candidates: cell lists, the skin test, with pair switching the candidates'
 * history over the rebuilds (mca_neighbours.c). */
#ifndef QF_MCA_NEIGHBOURS_H
#define QF_MCA_NEIGHBOURS_H

#include <stdint.h>

#include "mca_domain.h"

/* The candidates from the current positions (the sweep's ring is sized by the caller). */
qf_status qf_mca_rebuild_contacts(qf_mca *m);
/* The contacts of each automaton and the reach for the contact list as it is (after it was
 * rebuilt or restored). */
qf_status qf_mca_index_contacts(qf_mca *m);
/* Room for cap candidates in the list, its saved copy and (pair switching) their histories. */
qf_status qf_mca_reserve_contacts(qf_mca *m, size_t cap);
/* The list and the histories as they are into the saved copy a call restores, and back. */
void qf_mca_save_contacts(qf_mca *m);
void qf_mca_restore_contacts(qf_mca *m);
/* The candidates welded now (0 without pair switching). */
size_t qf_mca_linked_candidates(const qf_mca *m);
/* hash with the candidates that were ever linked folded in (their ends, geometry and
 * history), independent of their order in the list (a rebuild may reorder them). */
uint64_t qf_mca_hash_pair_history(const qf_mca *m, uint64_t hash);
/* 1 when some automaton moved more than skin/2 since the last rebuild. */
int qf_mca_needs_rebuild(const qf_mca *m);
/* The same test on the automata [lo, hi) at positions x, y. */
int qf_mca_moved_beyond(const qf_mca *m, const double *x, const double *y, size_t lo, size_t hi);
/* The squared displacement since the last rebuild beyond which the contacts are rebuilt. */
double qf_mca_skin_limit2(const qf_mca *m);
double qf_mca_min_image(double d, double l);

#endif
