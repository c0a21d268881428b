/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sweep of the MCA step (mca_sweep.c): one pass over the automata in index order runs,
 * stage after stage a reach apart, the opening half kick and drift (optional), the pair
 * kinematics, the volumetric strains, the pair forces and the automata's forces with
 * (optionally) the closing half kick and the state screen; the per-pair values between the
 * stages live in a ring that stays in cache. */
#ifndef QF_MCA_SWEEP_H
#define QF_MCA_SWEEP_H

#include "mca_domain.h"
#include "mca_plastic.h"

/* What a sweep found in one of its steps. */
typedef struct mca_tally {
    int beyond, suspect; /* a strain beyond the blow-up limit; an automaton to look at */
    size_t active;       /* touching contacts */
    double ymax;         /* fused: the largest y of the automata (for the lost test) */
    double moved2;       /* the largest squared displacement since the rebuild at the
                          * positions the next step's drift will give (free automata) */
    double stride2;      /* the largest squared displacement of that drift */
    /* The power the viscous forces dissipate at the two half kicks of the step: the new
     * forces at the velocities they were formed from (the closing kick's), the last step's at
     * the velocities after the opening kick (before a rebuild: qf_mca_viscous_opening_power),
     * W; the step dissipates h/2 times it. */
    double viscous_power;
    /* The plastic work of the step's pair updates (plasticity = pair), J. */
    double pair_plastic_work;
    /* The power the viscous forces of the broken pairs of the linked list dissipate at the
     * step's closing kick, in pair order, W; the step dissipates h times it. */
    double broken_viscous_power;
    /* The kinetic energy the absorbing band took out in the step, in automaton order, J. */
    double absorbed;
    /* Pair switching: the events the step decided and the stored energy of the pairs it
     * broke, in pair order (added to the domain's totals when the step ends). */
    uint64_t breaks, welds;
    double released;
    /* Plasticity (radial return): the plastic work of the step's returns in automaton order
     * and of its pair corrections in pair order per lane (mca_plastic.h), J, booked when the
     * step ends, so that fused and single steps sum them alike. */
    double return_work, correction_work[MCA_WORK_LANES];
    int64_t last_return; /* plasticity: the last automaton the step has returned so far (-1:
                          * none; the pairs before it need no correction) */
} mca_tally;
typedef struct mca_sweep mca_sweep;
/* What the caller of a fused sweep does between steps t and t + 1 (with opens_next, else
 * after its last step), tally what step t found: closes step t (the rigid top's update and
 * screen, the lost test, the time and step count) and opens step t + 1 (the top's opening
 * update); returns 1 when the block must be run again step by step (a failed screen, or a
 * step that needs a rebuild of the contacts). */
typedef int mca_between_steps(void *context, const mca_sweep *how, const mca_tally *tally,
                              int opens_next);
struct mca_sweep {
    int drift;      /* the opening half kick and drift of the free automata (free_range) */
    int kinematics; /* advance the pair kinematics from the positions (else use the stored) */
    int kick;       /* the closing half kick of velocity Verlet, the state screen and the
                     * prediction of the next step's rebuild test (free_range) */
    int plastic_return; /* the radial return of every automaton after the trial stresses
                         * and the pairs' corrections before the forces (plasticity) */
    int pair_return; /* the pairs' plastic update before their forces (plasticity = pair) */
    int decide;     /* pair switching: decide breaks and welds from this sweep's forces
                     * (a step or a loading increment; they act from the next sweep) */
    double h;       /* the step, s */
    double hm, hj;  /* half-kick factors h/(2m), h/(2J) */
    double vmax, wmax, ylo, yhi; /* state screen bounds (see check_state in mca.c) */
    int fused; /* steps > 1 in one pass (qf_mca_sweep_steps; needs drift, kinematics,
                * kick and free_range); the steps are closed by between_steps */
    int steps; /* steps of a fused sweep, 1 ... QF_MCA_FUSE_MAX */
    mca_between_steps *between_steps; /* fused: called with context between the steps */
    void *context;
};
/* The power contact p's viscous force of the last evaluation dissipates at the current
 * velocities, W (0 when it is not touching). */
double qf_mca_viscous_opening_power(const qf_mca *m, const mca_contact *p);
/* Runs a sweep; returns 1 when the state screen found an automaton to look at. */
int qf_mca_sweep(qf_mca *m, const mca_sweep *how);
/* Runs how->steps steps in one pass when how->fused (else one sweep), tally[t] what step t
 * found; returns -1 when a fused block stopped because a step needs to run on its own (a
 * rebuild of the contacts, a blow-up, a lost automaton: the state is then part-way and must
 * be restored), else as qf_mca_sweep. */
int qf_mca_sweep_steps(qf_mca *m, const mca_sweep *how, mca_tally *tally);
/* 1 when some automaton of [lo, hi) fails the state screen. */
int qf_mca_state_suspect(const qf_mca *m, size_t lo, size_t hi, const mca_sweep *how);
/* Pair kinematics (advancing each bond's rotation from its last normal) and forces and
 * torques at the current positions and angles. */
void qf_mca_forces(qf_mca *m);
/* Pair stresses, forces and torques from the stored pair kinematics (eps, n, ut, r). */
void qf_mca_pair_stresses(qf_mca *m);
/* The same with the radial return of the automata before the forces when the domain is
 * plastic (a loading increment after qf_mca_forces: the same bits as a return in a step);
 * qf_mca_pair_stresses otherwise. */
void qf_mca_pair_stresses_returned(qf_mca *m);
/* Stores r, eps and u_t of every linked pair at the current positions (the same bits as the
 * sweep computed): what the observers read. */
void qf_mca_measure_pairs(qf_mca *m);
/* Sizes the ring of the sweep for the current pairs and reach (after the lists changed);
 * without the memory for it, sets ring_too_small (no sweep runs until a later call succeeds). */
qf_status qf_mca_size_ring(qf_mca *m);
/* The index distance between consecutive steps of a fused sweep. */
int64_t qf_mca_step_lag(const qf_mca *m);
/* Sets the most steps per fused sweep (1 ... QF_MCA_FUSE_MAX; 1: none) and sizes the ring. */
qf_status qf_mca_set_fuse_steps(qf_mca *m, int steps);

#endif
