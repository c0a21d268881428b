/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The testing seam of the MCA domain: what the tests and benchmarks under tests/ read and set
 * inside a domain, as functions (mca_testing.c), so that they depend on these and not on the
 * layout of the handle. Not part of the public API.
 */
#ifndef QF_MCA_TESTING_H
#define QF_MCA_TESTING_H

#include <stddef.h>
#include <stdint.h>

#include "mca_config.h"
#include "mca_fusion.h"
#include "mca_pairs.h"

/* What the tests read about a domain. */
typedef struct mca_testing_info {
    size_t automata, linked_pairs, contacts; /* contacts: candidates in the list */
    size_t reach;                 /* the largest index distance of a pair (the sweep's lag) */
    int64_t step_lag;             /* the index distance between the steps of a fused sweep */
    size_t free_lo, free_hi;      /* the free automata [free_lo, free_hi) */
    uint64_t fused_steps, reruns; /* steps run in fused blocks; calls run again */
    double dt;                    /* the step, s */
    double top_y;                 /* the rigid top's y offset, m */
    double lx;                    /* the box length in x, m */
} mca_testing_info;
mca_testing_info qf_mca_testing_info(const qf_mca *m);
mca_coeffs qf_mca_testing_coeffs(const qf_mca *m);

/* The arrays of n per automaton that qf_mca_testing_array hands out (writable: a test that
 * writes positions or velocities calls qf_mca_testing_moved before the next step). */
enum {
    QF_MCA_TESTING_X,
    QF_MCA_TESTING_Y,
    QF_MCA_TESTING_VX,
    QF_MCA_TESTING_VY,
    QF_MCA_TESTING_ANGLE,
    QF_MCA_TESTING_OMEGA,
    QF_MCA_TESTING_FX,
    QF_MCA_TESTING_FY,
    QF_MCA_TESTING_TORQUE,
    QF_MCA_TESTING_X0, /* the positions of the packing */
    QF_MCA_TESTING_Y0,
    QF_MCA_TESTING_THETA /* the volumetric strains */
};
double *qf_mca_testing_array(qf_mca *m, int which);
/* The state was edited: the next step makes no use of the last sweep's prediction. */
void qf_mca_testing_moved(qf_mca *m);
/* The next step h = dt is predicted to need no rebuild of the contacts (lets a fused block
 * start where an edit would otherwise prevent it). */
void qf_mca_testing_predict_no_rebuild(qf_mca *m);
void qf_mca_testing_set_dt(qf_mca *m, double dt);

/* The state hash with the forces, torques, volumetric strains and every dynamic scalar. */
uint64_t qf_mca_testing_hash(const qf_mca *m);

/* Pair kinematics and forces at the current positions; forces from the stored pair values. */
void qf_mca_testing_forces(qf_mca *m);
void qf_mca_testing_pair_stresses(qf_mca *m);
/* Homogenised stress sxx, syy, sxy of every automaton into s[3n]. */
void qf_mca_testing_stresses(const qf_mca *m, double *s);
/* Rebuilds the contacts with the stages of the sweep at least min_reach apart (the number of
 * automata: separate passes over the whole domain), sizes the ring, evaluates the forces. */
qf_status qf_mca_testing_rebuild(qf_mca *m, size_t min_reach);
/* 1 when some automaton has moved beyond the skin test since the last rebuild. */
int qf_mca_testing_needs_rebuild(const qf_mca *m);
/* Sets the most steps per fused block and the planner's margin (QF_MCA_FUSE_MARGIN). */
qf_status qf_mca_testing_set_fusion(qf_mca *m, int max_steps, double margin);

/* The linked pairs (i, j, r0 read-only; the kinematic values writable). */
typedef struct mca_testing_bonds {
    size_t count;
    const int32_t *i, *j;
    const double *r0;
    double *nx, *ny, *r, *eps, *ut;
} mca_testing_bonds;
mca_testing_bonds qf_mca_testing_bonds(qf_mca *m);
/* Keeps the linked pairs for which keep(i, j, context) is 1, in their order, re-indexed. */
qf_status qf_mca_testing_keep_bonds(qf_mca *m, int (*keep)(size_t i, size_t j, void *context),
                                    void *context);
/* The contact candidates as they are. */
const mca_contact *qf_mca_testing_contacts(const qf_mca *m, size_t *count);
/* With pair switching, the candidates' histories in list order (NULL without). */
const mca_pair_history *qf_mca_testing_contact_history(const qf_mca *m);
/* Drops every contact candidate and sets the box length in x (a large one frees a body of
 * the period). */
void qf_mca_testing_isolate(qf_mca *m, double lx);

/* The heap bytes of the domain's arrays and lists. */
double qf_mca_testing_bytes(const qf_mca *m);

#endif
