/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chain handle: creation, host-driven stepping with drive and observe callbacks, the
 * lock that keeps callbacks from mutating a running handle, and rollback on blow-up. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chain_internal.h"
#include "core/message.h"

static const char *integrator_name(const qf_chain *c)
{
    static const char *const names[] = {"verlet", "rk4", "rkf45", "rk8pd", "msbdf"};
    return names[c->cfg.integrator];
}

static int uses_gsl(const qf_chain *c)
{
    return c->cfg.integrator == QF_CHAIN_RKF45 || c->cfg.integrator == QF_CHAIN_RK8PD ||
           c->cfg.integrator == QF_CHAIN_MSBDF;
}

static double *alloc_array(size_t count, int *ok)
{
    double *p = calloc(count, sizeof *p);
    if (p == NULL)
        *ok = 0;
    return p;
}

static void free_arrays(qf_chain *c)
{
    double *arrays[] = {c->x, c->v, c->a, c->s, c->c, c->vs, c->backup,
                        c->y, c->k1, c->k2, c->k3, c->k4, c->ytmp};
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++)
        free(arrays[i]);
}

void qf_chain_destroy(qf_chain *c)
{
    if (c == NULL || c->core.busy)
        return;
    qf_chain_gsl_free(c);
    qf_chain_ring_free(c);
    if (c->rng)
        gsl_rng_free(c->rng);
    free_arrays(c);
    free(c);
}

qf_status qf_chain_create(const qf_chain_config *cfg, qf_chain **out, char *msg,
                          size_t msg_size)
{
    if (out == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "qf_chain_create: the handle pointer is NULL");
    *out = NULL;
    qf_chain_config full;
    qf_status status = qf_chain_resolve(cfg, &full, msg, msg_size);
    if (status != QF_OK)
        return status;
    qf_chain *c = calloc(1, sizeof *c);
    if (c == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY, "out of memory for a chain");
    c->cfg = full;
    /* the caller's config may carry the message of an earlier failed set; the effective
     * config handed back by qf_chain_get_config must not */
    c->cfg.last_error[0] = '\0';
    qf_chain_coeffs_from(&c->cfg, &c->co);
    size_t n1 = c->co.n + 1;
    c->dim = 2 * n1 + 3;
    int ok = 1;
    c->x = alloc_array(n1, &ok);
    c->v = alloc_array(n1, &ok);
    c->a = alloc_array(n1, &ok);
    c->s = alloc_array(n1, &ok);
    c->c = alloc_array(n1, &ok);
    c->vs = alloc_array(n1, &ok);
    c->backup = alloc_array(3 * n1 + 3, &ok); /* x, v, a, then p_in, p_diss, tau_top */
    if (c->cfg.integrator != QF_CHAIN_VERLET) {
        c->y = alloc_array(c->dim, &ok);
        c->k1 = alloc_array(c->dim, &ok);
        c->k2 = alloc_array(c->dim, &ok);
    }
    if (c->cfg.integrator == QF_CHAIN_RK4) {
        c->k3 = alloc_array(c->dim, &ok);
        c->k4 = alloc_array(c->dim, &ok);
        c->ytmp = alloc_array(c->dim, &ok);
    }
    if (ok)
        ok = qf_chain_ring_init(c) == QF_OK;
    if (ok && uses_gsl(c))
        ok = qf_chain_gsl_init(c) == QF_OK;
    if (ok)
        ok = (c->rng = gsl_rng_alloc(gsl_rng_mt19937)) != NULL;
    if (!ok) {
        qf_chain_destroy(c);
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for a chain of %zu layers", n1 - 1);
    }
    gsl_rng_set(c->rng, (unsigned long)c->cfg.seed);
    for (size_t i = c->co.first; i < n1 && c->cfg.initial_noise > 0; i++)
        c->x[i] = c->cfg.initial_noise * (2.0 * gsl_rng_uniform(c->rng) - 1.0);
    c->drive.struct_size = sizeof c->drive;
    c->drive.velocity = c->cfg.velocity;
    c->drive.shear_stress = c->cfg.shear_stress;
    c->drive.pressure = c->cfg.pressure;
    if (c->co.velocity_drive)
        c->v[0] = c->drive.velocity * qf_chain_ramp(&c->co, 0.0);
    c->pe0 = qf_chain_potential(c, c->x);
    qf_chain_verlet_prepare(c);
    qf_chain_ring_reset(c);
    qf_handle_init(&c->core, "chain");
    c->stats.struct_size = sizeof c->stats;
    c->stats.dt = c->cfg.dt;
    c->stats.stable_dt = qf_chain_stable_dt_of(&c->cfg);
    *out = c;
    return QF_OK;
}

const char *qf_chain_last_error(const qf_chain *c) { return c ? c->core.last_error : ""; }

qf_status qf_chain_get_config(const qf_chain *c, qf_chain_config *cfg)
{
    if (c == NULL || cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_params_copy_out(&qf_chain_param_table, &c->cfg, cfg);
}

qf_status qf_chain_set_drive(qf_chain *c, qf_drive_fn fn, void *user)
{
    if (c == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_handle_set_drive(&c->core, fn, user, "qf_chain_set_drive");
}

qf_status qf_chain_set_observer(qf_chain *c, qf_observe_fn fn, void *user,
                                uint64_t every_n_steps)
{
    if (c == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_handle_set_observer(&c->core, fn, user, every_n_steps, "qf_chain_set_observer");
}

/* Calls the drive callback and takes what it set, after checking it. */
static qf_status apply_drive(qf_chain *c)
{
    qf_drive d = c->drive;
    d.struct_size = sizeof d;
    d.step = c->st.step;
    d.time = c->st.time;
    int r = c->core.drive_fn(&d, c->core.drive_user);
    if (r > 0)
        return QF_STOPPED;
    if (r < 0)
        return qf_handle_fail(&c->core, QF_ERR_ABORTED,
                              "drive callback returned %d before step %llu", r,
                              (unsigned long long)c->st.step);
    /* One message per field, so that the host learns which value was bad. */
    if (!isfinite(d.velocity))
        return qf_handle_fail(
            &c->core, QF_ERR_INVALID_ARGUMENT,
            "drive callback set velocity = %g m/s before step %llu: must be finite", d.velocity,
            (unsigned long long)c->st.step);
    if (!isfinite(d.shear_stress))
        return qf_handle_fail(
            &c->core, QF_ERR_INVALID_ARGUMENT,
            "drive callback set shear_stress = %g Pa before step %llu: must be finite",
            d.shear_stress, (unsigned long long)c->st.step);
    if (!(d.pressure > 0) || !isfinite(d.pressure))
        return qf_handle_fail(
            &c->core, QF_ERR_INVALID_ARGUMENT,
            "drive callback set pressure = %g Pa before step %llu: must be finite "
            "and > 0",
            d.pressure, (unsigned long long)c->st.step);
    int changed = d.velocity != c->drive.velocity || d.shear_stress != c->drive.shear_stress;
    c->drive.velocity = d.velocity;
    c->drive.shear_stress = d.shear_stress;
    c->drive.pressure = d.pressure;
    if (changed) {
        if (c->co.velocity_drive)
            c->v[0] = c->drive.velocity * qf_chain_ramp(&c->co, c->st.time);
        qf_chain_verlet_prepare(c);
        qf_chain_gsl_reset(c);
    }
    return QF_OK;
}

static qf_status step_once(qf_chain *c, double h)
{
    if (c->core.drive_fn) {
        qf_status status = apply_drive(c);
        if (status != QF_OK)
            return status;
    }
    double t1 = c->st.time + h;
    c->st.x0_ref = c->x[0];
    qf_status status = QF_OK;
    switch (c->cfg.integrator) {
    case QF_CHAIN_VERLET:
        qf_chain_verlet_step(c, h);
        c->stats.rhs_evaluations++;
        c->stats.internal_steps++;
        break;
    case QF_CHAIN_RK4:
        qf_chain_rk4_step(c, h);
        break;
    default:
        status = qf_chain_gsl_step(c, h);
        break;
    }
    if (status == QF_OK && c->cfg.integrator != QF_CHAIN_VERLET && c->co.velocity_drive)
        qf_chain_set_top(c, t1, &c->x[0], &c->v[0]);
    if (status == QF_OK && !(isfinite(c->st.w_diss) && isfinite(c->st.tau_int) &&
                             isfinite(c->x[c->co.n]) && isfinite(c->v[c->co.n])))
        status = QF_ERR_UNSTABLE;
    if (status == QF_ERR_UNSTABLE)
        return qf_handle_fail(
            &c->core, status,
            "chain state became non-finite in step %llu (t = %.6g s), integrator "
            "'%s', dt = %.6g s (stable limit %.6g s); the state of the start of the "
            "call is restored",
            (unsigned long long)c->st.step, c->st.time, integrator_name(c), h, c->stats.stable_dt);
    if (status == QF_ERR_SOLVER)
        return qf_handle_fail(
            &c->core, status,
            "integrator '%s' failed in step %llu (t = %.6g s): no progress within the "
            "tolerances rtol = %g, atol = %g; the state of the start of the call is "
            "restored",
            integrator_name(c), (unsigned long long)c->st.step, c->st.time, c->cfg.rtol,
            c->cfg.atol);
    c->st.time = t1;
    c->st.step++;
    c->stats.steps = c->st.step;
    qf_chain_ring_update(c);
    if (!qf_handle_observer_due(&c->core, c->st.step))
        return QF_OK;
    qf_observation obs;
    qf_chain_fill_observation(c, &obs);
    return qf_handle_observe(&c->core, &obs, "step", c->st.step);
}

static void save(qf_chain *c, qf_drive *drive)
{
    size_t n1 = c->co.n + 1;
    memcpy(c->backup, c->x, n1 * sizeof *c->x);
    memcpy(c->backup + n1, c->v, n1 * sizeof *c->v);
    memcpy(c->backup + 2 * n1, c->a, n1 * sizeof *c->a);
    c->backup[3 * n1] = c->p_in;
    c->backup[3 * n1 + 1] = c->p_diss;
    c->backup[3 * n1 + 2] = c->tau_top;
    c->backup_st = c->st;
    *drive = c->drive;
    qf_chain_ring_mark(c);
}

static void restore(qf_chain *c, const qf_drive *drive)
{
    size_t n1 = c->co.n + 1;
    memcpy(c->x, c->backup, n1 * sizeof *c->x);
    memcpy(c->v, c->backup + n1, n1 * sizeof *c->v);
    memcpy(c->a, c->backup + 2 * n1, n1 * sizeof *c->a);
    /* The saved accelerations and rates, not recomputed ones: the verlet kernel's vector
     * sine and the general force routine's libm sine differ in the last bits, and the
     * chain must continue exactly as if the failed call had never been made. */
    c->p_in = c->backup[3 * n1];
    c->p_diss = c->backup[3 * n1 + 1];
    c->tau_top = c->backup[3 * n1 + 2];
    c->st = c->backup_st;
    c->drive = *drive;
    c->stats.steps = c->st.step;
    qf_chain_gsl_reset(c);
    qf_chain_ring_rollback(c);
}

/* Runs steps of dt until `t_end` (or `count` steps when t_end is NaN). */
static qf_status run_steps(qf_chain *c, uint64_t count, double t_end)
{
    qf_drive drive;
    c->core.last_error[0] = '\0';
    save(c, &drive);
    c->core.busy = 1;
    qf_status status = QF_OK;
    double dt = c->cfg.dt;
    if (isnan(t_end)) {
        for (uint64_t i = 0; i < count && status == QF_OK; i++)
            status = step_once(c, dt);
    } else {
        /* Count the steps up front: summed step times drift by rounding, and a tolerance on
         * the remainder would add a spurious sliver step. The last step lands on t_end. */
        double span = t_end - c->st.time;
        uint64_t steps = span > 0 ? (uint64_t)ceil(span / dt - 1e-6) : 0;
        if (span > 0 && steps == 0)
            steps = 1;
        for (uint64_t k = 1; k <= steps && status == QF_OK; k++) {
            double h = k == steps ? t_end - c->st.time : dt;
            status = step_once(c, h);
            if (k == steps && status == QF_OK)
                c->st.time = t_end;
        }
    }
    c->core.busy = 0;
    if (status == QF_ERR_UNSTABLE || status == QF_ERR_SOLVER)
        restore(c, &drive);
    return status;
}

qf_status qf_chain_step(qf_chain *c, uint64_t n)
{
    if (c == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&c->core, "qf_chain_step");
    return status != QF_OK ? status : run_steps(c, n, NAN);
}

qf_status qf_chain_advance(qf_chain *c, double duration)
{
    if (c == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&c->core, "qf_chain_advance");
    if (status != QF_OK)
        return status;
    status = qf_handle_check_duration(&c->core, "qf_chain_advance", duration);
    if (status != QF_OK)
        return status;
    return run_steps(c, 0, c->st.time + duration);
}

qf_status qf_chain_run(qf_chain *c)
{
    if (c == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&c->core, "qf_chain_run");
    if (status != QF_OK)
        return status;
    if (c->st.time >= c->cfg.duration)
        return QF_OK;
    return run_steps(c, 0, c->cfg.duration);
}
