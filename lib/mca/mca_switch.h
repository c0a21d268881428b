/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Pair switching (pair_switching = 1): the pairs of the linked list break (linked -> unlinked)
 * and weld (unlinked -> linked) in place, by their state column (mca_pairs.h), and so do the
 * contact candidates of the neighbour search, by the state in their history record (a welded
 * candidate keeps it through the rebuilds of the list, mca_neighbours.c). A switch is
 * decided by the force stage of a step from the stresses it has just evaluated, and acts from
 * the next step: every later stage of the same step has already read the pair, and the next
 * step reads it at least a step lag behind, so a fused block, the same steps one by one and
 * split calls see the same states (mca_sweep.c). An unlinked pair of the list feels the law of
 * an unlinked contact (compression only, viscous force; mca_unlinked_law.h) and counts in the
 * volumetric strains only while it touches.
 *   break: strain eps > breaking_strain, or (plasticity) sqrt(sigma_n^2 + 3 tau^2) >=
 *          ultimate_strength while the equivalent plastic strain of an end is at point C;
 *   weld:  unlinked, eps <= -weld_overlap and -sigma_n >= weld_stress (plasticity: both
 *          ends short of point C).
 * At either switch u_t and its plastic offset are set to 0 (tau = 0) and eps_p is kept, so
 * that sigma_n in compression goes on without a jump; an unlinked pair's eps_p then moves
 * towards 0 whenever its contact law gives no compression (mca_switch.c).
 */
#ifndef QF_MCA_SWITCH_H
#define QF_MCA_SWITCH_H

#include "mca_sweep.h"

/* Per automaton k of [lo, hi): the sum in pair order of the strains of its pairs that are
 * linked or touching (eps < 0) into esum[k - lo] and their number into ncount[k]; the pair of
 * a slot from inc, its strain from eps at value_inc (inc itself, or the ring's ring_inc). With
 * every pair linked: the bits of qf_mca_bond_strain_sums. */
void qf_mca_switch_strain_sums(size_t lo, size_t hi, const int32_t *restrict inc,
                               const int32_t *restrict value_inc, const int32_t *restrict nl,
                               const double *restrict eps, const double *restrict unlinked,
                               double *restrict esum, int32_t *restrict ncount);

/* Forces of the linked-list pairs [b, b + count) (ring slots from slot; with stored their
 * stored r, eps and u_t) by their states into the ring, the blow-up screen of the linked ones
 * into tally->beyond, and with decide their switches, counted into tally. With every pair
 * linked: the bits of qf_mca_bond_forces (qf_mca_bond_plastic_forces). */
void qf_mca_switch_forces(qf_mca *m, size_t b, size_t count, size_t slot, int stored, int decide,
                          mca_tally *tally);

/* Contact candidate c, welded, after its geometry: its rotation since the weld from the
 * normal old_nx, old_ny of the last evaluation, its u_t, and active (it counts in the
 * volumetric strains). */
void qf_mca_candidate_turn(qf_mca *m, size_t c, double old_nx, double old_ny);

/* The force of contact candidate c by its state (welded: the linked law with its plastic
 * offsets, after the pair plastic update with pair_return; else the contacts' law from its
 * normal strain offset), its count into tally->active, and with decide its switch, counted
 * into tally. Never welded: the bits of a candidate without pair switching. */
void qf_mca_candidate_forces(qf_mca *m, size_t c, int pair_return, int decide, mca_tally *tally);

/* A step's switches into the domain's totals (at the end of its force stage). */
void qf_mca_switch_commit(qf_mca *m, const mca_tally *tally);

#endif
