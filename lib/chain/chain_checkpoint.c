/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The chain's checkpoint: its state as a table of fields for the core format
 * (docs/checkpoint.md). Everything a continued run reads is here: the sheets, the ledgers, the
 * cached accelerations and rates of the verlet scheme, the drive's current values, the time
 * step an automatic dt has come to, the averaging window and the adaptive integrators' step
 * size. The config is the effective one (qf_chain_get_config), from which the load creates
 * the handle again before it fills in these fields. The chain draws from its generator only
 * at creation (the initial noise), so the generator is no part of its state; a scheme that
 * draws while it runs adds its state as a row (QF_CKPT_BYTES of gsl_rng_state).
 */
#include <math.h>
#include <string.h>

#include "chain_internal.h"
#include "core/checkpoint.h"

static size_t sheets(const qf_chain *c)
{
    return c->co.n + 1;
}

QF_CKPT_SPAN_FN(positions, qf_chain, c, c->x, sheets(c))
QF_CKPT_SPAN_FN(velocities, qf_chain, c, c->v, sheets(c))
QF_CKPT_SPAN_FN(accelerations, qf_chain, c, c->a, sheets(c))
QF_CKPT_SPAN_FN(window_positions, qf_chain, c, c->ring.x, c->ring.slots * sheets(c))
QF_CKPT_SPAN_FN(window_times, qf_chain, c, c->ring.t, c->ring.slots)
QF_CKPT_SPAN_FN(window_stress, qf_chain, c, c->ring.tau, c->ring.slots)
/* The step size the adaptive integrators go on with (none for verlet and rk4). GSL's driver
 * keeps no other state between the output intervals of rkf45 and rk8pd; msbdf's multistep
 * history is not reachable through GSL's interface (docs/checkpoint.md). */
static qf_ckpt_span solver_step(void *h)
{
    qf_chain *c = h;
    return c->gsl_driver ? qf_ckpt_span_of(&c->gsl_driver->h, 1) : qf_ckpt_span_of(NULL, 0);
}

#define M(name, type, member) QF_CKPT_MEMBER(name, type, qf_chain, member)

static const qf_ckpt_field chain_fields[] = {
    M("time", QF_CKPT_F64, st.time),
    M("step", QF_CKPT_U64, st.step),
    M("input_work", QF_CKPT_F64, st.w_in),
    M("dissipated_energy", QF_CKPT_F64, st.w_diss),
    M("top_stress_integral", QF_CKPT_F64, st.tau_int),
    M("top_reference", QF_CKPT_F64, st.x0_ref),
    QF_CKPT_ARRAY("positions", QF_CKPT_F64, positions),
    QF_CKPT_ARRAY("velocities", QF_CKPT_F64, velocities),
    QF_CKPT_ARRAY("accelerations", QF_CKPT_F64, accelerations),
    M("input_power", QF_CKPT_F64, p_in),
    M("dissipated_power", QF_CKPT_F64, p_diss),
    M("top_stress", QF_CKPT_F64, tau_top),
    M("initial_potential_energy", QF_CKPT_F64, pe0),
    M("drive_velocity", QF_CKPT_F64, drive.velocity),
    M("drive_shear_stress", QF_CKPT_F64, drive.shear_stress),
    M("drive_pressure", QF_CKPT_F64, drive.pressure),
    M("drive_layer_depth", QF_CKPT_F64, drive.layer_depth),
    M("dt_auto", QF_CKPT_I32, dt_auto),
    M("window_count", QF_CKPT_SIZE, ring.count),
    M("window_head", QF_CKPT_SIZE, ring.head),
    QF_CKPT_ARRAY("window_positions", QF_CKPT_F64, window_positions),
    QF_CKPT_ARRAY("window_times", QF_CKPT_F64, window_times),
    QF_CKPT_ARRAY("window_stress_integral", QF_CKPT_F64, window_stress),
    QF_CKPT_ARRAY("solver_step", QF_CKPT_F64, solver_step),
    M("stats_internal_steps", QF_CKPT_U64, stats.internal_steps),
    M("stats_rhs_evaluations", QF_CKPT_U64, stats.rhs_evaluations),
    M("stats_rejected_steps", QF_CKPT_U64, stats.rejected_steps),
    M("stats_jacobian_evaluations", QF_CKPT_U64, stats.jacobian_evaluations),
};

QF_DEFINE_CHECKPOINT_HANDLE_OPS(chain)

/* What the fields must satisfy for the chain to step on: a window that indexes its own
 * slots, a finite state, a step size the solver can take. */
static qf_status restored(void *handle, char *msg, size_t msg_size)
{
    qf_chain *c = handle;
    size_t n1 = sheets(c);
    if (c->ring.count < 1 || c->ring.count > c->ring.slots || c->ring.head >= c->ring.slots)
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "chain checkpoint refused: window_count = %zu, window_head = %zu "
                              "for %zu slots",
                              c->ring.count, c->ring.head, c->ring.slots);
    if (!qf_ckpt_all_finite(c->x, n1) || !qf_ckpt_all_finite(c->v, n1) ||
        !qf_ckpt_all_finite(c->a, n1) ||
        !isfinite(c->st.time) || !isfinite(c->st.w_in) || !isfinite(c->st.w_diss) ||
        !isfinite(c->st.tau_int))
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "chain checkpoint refused: a non-finite state (positions, "
                              "velocities, accelerations, time or ledgers)");
    if (c->gsl_driver && !(c->gsl_driver->h > 0 && isfinite(c->gsl_driver->h)))
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "chain checkpoint refused: solver_step = %g s, must be finite "
                              "and > 0",
                              c->gsl_driver->h);
    c->stats.steps = c->st.step;
    c->stats.dt = c->cfg.dt;
    c->ring.undo_saved = 0;
    qf_chain_ring_mark(c);
    return QF_OK;
}

/* msbdf's multistep history (its Nordsieck array, order and order control), which GSL keeps
 * private, starts afresh in the saved chain as it does in a loaded one, so both go on alike
 * (docs/checkpoint.md). rkf45 and rk8pd keep theirs: the derivative at the start of the next
 * interval, which a loaded chain recomputes with the same bits. */
static void saved(void *handle)
{
    qf_chain *c = handle;
    if (c->cfg.integrator == QF_CHAIN_MSBDF)
        qf_chain_gsl_reset(c);
}

/* positions, velocities, accelerations and the window's positions: 8 bytes a value */
static double state_bytes(const void *cfg)
{
    const qf_chain_config *c = cfg;
    return 8.0 * (3.0 + QF_CHAIN_RING_SLOTS + 1.0) * ((double)c->layers + 1.0);
}

static const qf_ckpt_model chain_checkpoint = {
    "chain",
    &qf_chain_param_table,
    chain_fields,
    sizeof chain_fields / sizeof chain_fields[0],
    qf_chain_ckpt_create,
    qf_chain_ckpt_destroy,
    restored,
    state_bytes,
    saved,
};

QF_DEFINE_CHECKPOINT_FUNCTIONS(chain, chain_checkpoint)
