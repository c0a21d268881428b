/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The pairs of automata: the linked pairs of the packing (bonds) as a structure of arrays, the
 * contact candidates of the neighbour search as a list of records, with pair switching each
 * with its history. Built by mca_lattice.c and mca_neighbours.c. */
#ifndef QF_MCA_PAIRS_H
#define QF_MCA_PAIRS_H

#include <stddef.h>
#include <stdint.h>

/* Bonds per automaton in a perfect hexagonal packing. */
#define QF_MCA_MAX_BONDS 6

/* An unlinked contact candidate and its geometry and forces at the last evaluation. */
typedef struct mca_contact {
    int32_t i, j;
    double r0;      /* reference distance */
    double sn, tau; /* normal and (viscous) shear stress, Pa */
    double eps;     /* central strain (r - r0)/r0 */
    double nx, ny;  /* unit normal i -> j */
    double r;       /* current distance */
    double fx, fy;  /* force on the i end at the last evaluation (-f on j), N */
    double torque;  /* torque on both ends, N m */
    int32_t active; /* 1 when touching at the last evaluation */
} mca_contact;

/* With pair switching, what a contact candidate keeps of its linked life (mca_switch.h): a
 * candidate welds in place and then feels the law of a linked pair, from the shear
 * displacement it builds up after the weld. A candidate that was ever linked stays in the list
 * with this record through every rebuild of the list (merged by its ends, mca_neighbours.c).
 * No padding, so that its bytes (state hash, checkpoint) are its values. */
typedef struct mca_pair_history {
    double th0;       /* theta_i + theta_j at the weld, rad (0 without rotations) */
    double phi;       /* the pair's rotation since the weld, rad (accumulated continuously) */
    double ut;        /* u_t at the last evaluation, m */
    double eps_p, u_p; /* the plastic offsets of the pair law (eps_p moves with plasticity =
                        * pair; u_p stays 0: no model moves it for a candidate yet) */
    double kappa;     /* the accumulated plastic strain (plasticity = pair) */
    uint8_t linked;      /* 1 while welded */
    uint8_t ever_linked; /* 1 once it has welded: it then stays in the list */
    uint8_t linked_force; /* 1 when the force of the last evaluation was the linked law */
    uint8_t unused[5];    /* 0 */
} mca_pair_history;

/* The contact candidates (mca_neighbours.c) and the list a call saved. */
typedef struct mca_contacts {
    mca_contact *list;
    /* With pair switching, the history of list[c] in history[c] (NULL without). */
    mca_pair_history *history, *history_backup;
    size_t count, cap;
    size_t active; /* touching at the last evaluation */
    /* Contacts of each automaton in list order: inc[start[k] .. start[k + 1]) holds 2c where
     * k is the i end of contact c, 2c + 1 where it is the j end. */
    int32_t *start, *inc;
    size_t inc_cap;
    mca_contact *backup; /* the list at the start of a call (cap entries) */
    size_t backup_count;
} mca_contacts;

/* The cell lists of the neighbour search. */
typedef struct mca_cells {
    int32_t *head, *next;
    size_t cap;
} mca_cells;

/* Dynamic per-pair fields of the linked pairs, stored as one block of MCA_BOND_FIELDS arrays
 * (saved and restored as a whole); with plasticity MCA_BOND_PLASTIC_FIELDS more follow in the
 * same block (the plastic offsets), so that the saved block covers them. */
#define MCA_BOND_FIELDS 6
#define MCA_BOND_PLASTIC_FIELDS 2
/* With plasticity = pair one more: the pairs' accumulated plastic strains. */
#define MCA_BOND_PAIR_PLASTIC_FIELDS 1
/* With pair switching one more array follows in the block: the state column. */
#define MCA_BOND_SWITCH_FIELDS 1

/* Entries per slot of the sweep's ring for the return's terms of a pair (xx, yy, xy, volume),
 * next to each other: an automaton reads them of its pairs' slots. */
#define MCA_RING_TERMS 4

/* The linked pairs as a structure of arrays: the hot loops stream them and the compiler
 * vectorises them. The list is kept in increasing order of the i end (the sweep of
 * mca_sweep.c walks it with the automata; qf_mca_index_bonds refuses another order). The
 * list, its order and the incidence lists are fixed once qf_mca_build (or qf_mca_index_bonds
 * after an edit) has run: with pair switching a pair of the list breaks and welds in place
 * (its state column, mca_switch.h), so the pairs that were ever linked stay in the list with
 * their history, linked or not, and the sweep's structure never changes. */
typedef struct mca_bonds {
    int32_t *i, *j;   /* the ends */
    double *r0, *th0; /* reference distance; theta_i + theta_j at linking, rad */
    /* Views into state: the bond's rotation since linking (rad, accumulated continuously),
     * the relative tangential displacement u_t (m), the unit normal i -> j, the distance and
     * the central strain (r - r0)/r0. sigma_n and tau are not stored: qf_mca_bond_sn/_tau
     * recompute them. ut, r and eps are as of the last qf_mca_measure_pairs (the stepping
     * sweep keeps them in its ring only). */
    double *phi, *ut, *nx, *ny, *r, *eps;
    /* With plasticity, views into state after the six above: the plastic offsets eps_p,ij of
     * the strain and u_p,ij of u_t (m) of the pair law (mca_law.h); NULL without. */
    double *eps_p, *u_p;
    /* With plasticity = pair, a view after those: the accumulated plastic strain kappa_ij
     * of the pair's response (mca_pair_plastic.h); NULL otherwise. */
    double *kappa;
    /* With pair switching, the view into state after those: 1 where the pair is unlinked
     * (broken; it then acts as an unlinked contact), 0 where it is linked; NULL without. */
    double *unlinked;
    double *state, *backup; /* fields x cap */
    size_t fields; /* arrays in state: MCA_BOND_FIELDS (+ MCA_BOND_PLASTIC_FIELDS, + MCA_BOND_
                    * PAIR_PLASTIC_FIELDS, + MCA_BOND_SWITCH_FIELDS) */
    /* The list as the last qf_mca_bonds_save found it (saved): its count, and its entries
     * once it is about to change (list_saved; the arrays are allocated at the first change). */
    int32_t *backup_i, *backup_j;
    double *backup_r0, *backup_th0;
    size_t backup_count;
    int saved, list_saved;
    /* start[k]: the first pair whose i end is >= k (n + 1 entries). */
    int32_t *start;
    /* Scratch ring of the sweep (qf_mca_size_ring): for pair b in slot s = b & ring_mask,
     * ring_fx[2s] its force on its i end, ring_fx[2s + 1] = -ring_fx[2s] on its j end
     * (likewise ring_fy), ring_torque[s] its torque on both ends. The ring holds the pairs
     * between their force and their last gather (about 2 reaches of automata), so it stays in
     * cache; with a reach of the whole domain it holds every pair. The slot after the ring
     * (ring_fx[2 ring], ring_torque[ring]) holds +0 for the padding pair. */
    double *ring_fx, *ring_fy, *ring_torque;
    double *ring_eps, *ring_ut, *ring_r; /* r, eps and u_t of pair b in slot b & ring_mask (+0 at
                                          * slot ring: the padding pair's strain) */
    /* With plasticity, in slot b & ring_mask: the trial sigma_n and tau of pair b, and at
     * ring_terms[MCA_RING_TERMS b ...] what the return sums over an automaton's pairs
     * (mca_plastic_kernels.h): the pair's Love-Weber term times the volume (xx, yy, xy) and
     * its share of the volume its ends' contact faces enclose (+0 at slot ring: the padding
     * pair's). */
    double *ring_sn, *ring_tau, *ring_terms;
    size_t ring_mask;                    /* ring size - 1, a power of two minus one */
    /* Per automaton k, its pairs in increasing pair index in QF_MCA_MAX_BONDS slots:
     * inc[6k + s] holds 2b + 1 where k is the pair's j end, 2b where it is the i end; unused
     * slots point at the padding pair nbonds, whose eps and forces are +0. Summing forces
     * along them adds the same terms in the same order as a scatter over the pairs in index
     * order would (adding +0 to a sum that is never -0 changes no bit). nlinks[k] is the
     * number of used slots. */
    int32_t *inc, *nlinks;
    int32_t *ring_inc; /* per incidence slot, its entry in the ring of the sweep (below) */
    size_t cap;        /* >= nbonds + 1 (the padding pair) */
} mca_bonds;

#endif
