/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sheet chain's private state, shared by the files of lib/chain/. */
#ifndef QF_CHAIN_INTERNAL_H
#define QF_CHAIN_INTERNAL_H

#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_rng.h>

#include "core/handle.h"
#include "core/params.h"
#include "quasifluid/qf_chain.h"

extern const qf_param_table qf_chain_param_table;

/* Largest chain the dense-Jacobian implicit integrator accepts (2N x 2N doubles). */
#define QF_CHAIN_MSBDF_MAX_LAYERS 1000
/* Internal steps allowed for one output interval before the solver is declared stuck. */
#define QF_CHAIN_MAX_INTERNAL_STEPS 10000000ul
/* Finest rtol of dop853: 100 x DBL_EPSILON, below which rounding exceeds the tolerance. */
#define QF_CHAIN_DOP853_MIN_RTOL 2.220446049250313e-14
/* Snapshots of the trailing averaging window: resolution average_time / slots. */
#define QF_CHAIN_RING_SLOTS 16

/* Physical coefficients derived once from the config. */
typedef struct chain_coeffs {
    size_t n;      /* N: index of the last sheet */
    size_t first;  /* first free sheet: 1 in the velocity drive, 0 in the stress drive */
    int velocity_drive;
    int bottom_spring;
    double m, inv_m, f0, k, alpha, alpha1, ramp_time;
} chain_coeffs;

/* Snapshots for trailing time averages: mean rates are differences of cumulative values. */
typedef struct chain_ring {
    size_t slots, count, head; /* head: next slot to write */
    double interval;           /* time between snapshots */
    double *x;                 /* slots x (N+1) positions */
    double *t;                 /* time of each snapshot */
    double *tau;               /* cumulative integral of the top shear stress */
    /* Undo log of one stepping call, so that a rollback restores the window too: the
     * snapshots a push overwrote (the first `slots` of them, consecutive from undo_first). */
    double *undo_x, *undo_t, *undo_tau;
    size_t mark_head, mark_count; /* head and count when the call started */
    size_t undo_first, undo_saved;
} chain_ring;

/* The dynamic state; everything a rollback restores. */
typedef struct chain_state {
    double time;
    uint64_t step;
    double w_in, w_diss; /* input work, dissipated energy, J/m^2 */
    double tau_int;      /* integral of the top shear stress over time, Pa*s */
    double x0_ref;       /* prescribed top position at the start of the step */
} chain_state;

/* The adaptive state of the dop853 integrator: with the dynamic state it is all that a
 * restart needs to continue with the same bits (the cached first-stage derivative is
 * recomputed, with the same bits, when dop_fsal is 0). */
typedef struct chain_adaptive {
    double h;     /* step size to try next; 0 until the first step chooses it */
    double error; /* error norm of the last attempt (<= 1 when it was accepted) */
} chain_adaptive;

struct qf_chain {
    qf_chain_config cfg; /* resolved: no automatic values left */
    chain_coeffs co;
    chain_state st;
    double *x, *v, *a;       /* sheets 0..N; a is valid for the verlet scheme */
    double *s, *c, *vs;      /* verlet scratch: interface forces, accelerations, velocities */
    double *y; /* first-order state for rk4 and GSL: x, v, w_in, w_diss, tau_int */
    double *k1, *k2, *k3, *k4, *ytmp; /* rk4 stages */
    double *backup;          /* x, v, a at the start of a stepping call */
    chain_state backup_st;
    size_t dim; /* 2(N+1) + 3 */
    double pe0; /* potential energy at creation */
    double p_in, p_diss, tau_top; /* rates at the current state */
    qf_drive drive;           /* boundary conditions of the current step */
    int dt_auto;              /* dt was automatic: it follows the drive's velocity */
    double time_scale;        /* the automatic dt rule's value at creation, s */
    qf_handle core;           /* callbacks, busy flag, last error */
    chain_ring ring;
    gsl_rng *rng;
    gsl_odeiv2_system sys;
    gsl_odeiv2_driver *gsl_driver; /* rkf45, rk8pd, msbdf */
    /* Adaptive integrators without a dt step freely: one step is one accepted step. */
    int free_steps;
    chain_adaptive adapt, backup_adapt; /* dop853 */
    double *dop_work;                   /* dop853 stages and scratch */
    double *dop_xnew, *dop_vnew; /* dop853's new state; accept swaps it with x and v */
    int dop_fsal;                       /* the first stage holds the derivative at the state */
    int dop_first; /* which of dop853's two first-stage arrays is the current one */
    qf_chain_stats stats;
};

/* chain_units.c: the rows that depend on the unit system, in a loaded full-size config
 * (`caller_size`: the caller's struct_size, which tells whether it knows `units`). */
qf_status qf_chain_units_resolve(size_t caller_size, qf_chain_config *cfg, char *msg,
                                 size_t msg_size);

/* chain_resolve.c: full validation, automatic values, stability limit. qf_chain_load_config is its
 * first part: a caller's config loaded, its rows checked and its unit system resolved. */
qf_status qf_chain_load_config(const qf_chain_config *cfg, qf_chain_config *full, char *msg,
                        size_t msg_size);
qf_status qf_chain_resolve(const qf_chain_config *cfg, qf_chain_config *full, char *msg,
                           size_t msg_size);
void qf_chain_coeffs_from(const qf_chain_config *cfg, chain_coeffs *co);
double qf_chain_stable_dt_of(const qf_chain_config *cfg);
/* The automatic dt at a top velocity (the velocity drive), for a stability limit. */
double qf_chain_auto_dt(const chain_coeffs *co, double limit, double velocity);
/* The limit that sets the automatic dt (the same rule as qf_chain_auto_dt). */
typedef enum { CHAIN_DT_OSCILLATION, CHAIN_DT_WASHBOARD, CHAIN_DT_STABILITY } chain_dt_limit;
/* Says in buf which limit set the automatic dt and from which parameters (snprintf's
 * return), for a message when that dt is too small for a call. */
int qf_chain_auto_dt_cause(const qf_chain_config *cfg, const chain_coeffs *co, double limit,
                           double velocity, char *buf, size_t size);

/* chain_forces.c */
double qf_chain_ramp(const chain_coeffs *co, double t);
double qf_chain_ramp_integral(const chain_coeffs *co, double t);
void qf_chain_set_top(const qf_chain *c, double t, double *x0, double *v0);
double qf_chain_applied_stress(const qf_chain *c, double t);
/* Accelerations of the free sheets and the power ledgers at (t, x, v); x[0], v[0] must hold
 * the top sheet, which in the velocity drive is prescribed from its position x[0] at the
 * current time st.time (used between steps: verlet's cached accelerations). Returns the top
 * shear stress. */
double qf_chain_accelerations(const qf_chain *c, double t, const double *x, const double *v,
                              double *acc, double *p_in, double *p_diss);
/* The same with the top's position at st.time given: the integrators' right-hand side passes
 * st.x0_ref (set at the start of each step), not y[0], which a multistep method (msbdf) may
 * carry over from its history of the previous step. The cached verlet accelerations used
 * x0_ref between steps too, which after a drive change or a rollback still held the start of
 * the previous step and so displaced the top by V dt in the force on sheet 1. */
double qf_chain_accelerations_from(const qf_chain *c, double t, double x0_now, const double *x,
                                   const double *v, double *acc, double *p_in, double *p_diss);
double qf_chain_potential(const qf_chain *c, const double *x);
double qf_chain_kinetic(const qf_chain *c, const double *v);

/* chain_verlet.c */
/* s_i = f0 sin k(x_i - x_{i+1}) for i < count, with the vector sine (libm beyond its range). */
void qf_chain_interface_sines(double *s, const double *x, size_t count, double f0, double k);
/* Energy (f0/k)(1 - cos k(x_i - x_{i+1})) = (2 f0/k) sin^2(k (x_i - x_{i+1}) / 2) of the
 * interfaces i < count, with the vector sine (libm beyond its range); the half-angle form
 * keeps full relative precision at small slips, where 1 - cos cancels. */
double qf_chain_interface_energy(const double *x, size_t count, double f0, double k);
/* Sum of v_i^2, i < count, in a vectorisable order (the kinetic energy). */
double qf_chain_sum_of_squares(const double *v, size_t count);
void qf_chain_verlet_prepare(qf_chain *c);
void qf_chain_verlet_step(qf_chain *c, double h);

/* chain_rk4.c and chain_gsl.c: integrate the first-order system y over [t, t+h]. */
void qf_chain_pack(const qf_chain *c, double *y);
void qf_chain_unpack(qf_chain *c, const double *y);
int qf_chain_rhs(double t, const double y[], double dydt[], void *params);
void qf_chain_rk4_step(qf_chain *c, double h);
qf_status qf_chain_gsl_init(qf_chain *c);
void qf_chain_gsl_free(qf_chain *c);
void qf_chain_gsl_reset(qf_chain *c);
qf_status qf_chain_gsl_step(qf_chain *c, double h);
/* One accepted step of the GSL integrator (free stepping), at most t_end - t. */
qf_status qf_chain_gsl_free_step(qf_chain *c, double t_end, double *t_new);

/* chain_dop853.c: one accepted step from time t (the handle's state) of at most t_end - t,
 * landing on t_end when it reaches it; *t_new is the time reached. `fallback` is a time scale
 * of the model for the starting step. QF_ERR_SOLVER when the step size falls below the
 * clock's resolution, QF_ERR_UNSTABLE when that happens on a non-finite state. */
qf_status qf_chain_dop853_init(qf_chain *c);
void qf_chain_dop853_reset(qf_chain *c); /* the state changed outside the integrator */
qf_status qf_chain_dop853_step(qf_chain *c, double t, double t_end, double fallback,
                               double *t_new);
/* chain_verlet.c: adds the squared slip rates (v_i - v_{i+1})^2, from <= i < to, to eight
 * fixed partial sums (the dissipation; the same order whatever the split into calls). */
void qf_chain_add_squared_slip(double *part, const double *v, size_t from, size_t to,
                               size_t count);

/* chain_observe.c */
void qf_chain_fill_observation(const qf_chain *c, qf_observation *o);

/* chain_window.c: trailing averages. */
qf_status qf_chain_ring_init(qf_chain *c);
void qf_chain_ring_free(qf_chain *c);
void qf_chain_ring_reset(qf_chain *c);
void qf_chain_ring_update(qf_chain *c);
/* Starts the undo log of a stepping call; rollback puts the ring back as it was then. */
void qf_chain_ring_mark(qf_chain *c);
void qf_chain_ring_rollback(qf_chain *c);
/* Index of the oldest snapshot (the window start). */
size_t qf_chain_ring_oldest(const qf_chain *c);

#endif
