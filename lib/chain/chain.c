/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chain handle: creation, host-driven stepping with drive and observe callbacks, the
 * lock that keeps callbacks from mutating a running handle, and rollback on blow-up. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chain_internal.h"
#include "core/message.h"

static const char *integrator_name(const qf_chain *c)
{
    static const char *const names[] = {"verlet", "rk4", "rkf45", "rk8pd", "msbdf", "dop853"};
    return names[c->cfg.integrator];
}

static int uses_gsl(const qf_chain *c)
{
    return c->cfg.integrator == QF_CHAIN_RKF45 || c->cfg.integrator == QF_CHAIN_RK8PD ||
           c->cfg.integrator == QF_CHAIN_MSBDF;
}

/* The integrators that choose their own steps. */
static int adaptive(const qf_chain_config *cfg)
{
    return cfg->integrator != QF_CHAIN_VERLET && cfg->integrator != QF_CHAIN_RK4;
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
                        c->y, c->k1, c->k2, c->k3, c->k4, c->ytmp, c->dop_work,
                        c->dop_xnew, c->dop_vnew};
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

/* The random displacements at creation give a finite state: positions and their potential
 * energy (the bottom spring's 0.5 f0 k x_N^2 overflows first). Otherwise a run could only fail
 * in its first step, with a message that would not name the cause. Forces that overflow from
 * the model's own scales are left to the step's check, as without noise. */
static int noise_state_finite(const qf_chain *c)
{
    if (!(c->cfg.initial_noise > 0))
        return 1;
    if (!isfinite(c->pe0))
        return 0;
    for (size_t i = 0; i <= c->co.n; i++)
        if (!isfinite(c->x[i]))
            return 0;
    return 1;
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
    double asked_dt = NAN;
    qf_chain_config_get(cfg, "dt", &asked_dt);
    c->dt_auto = isnan(asked_dt);
    c->free_steps = adaptive(&c->cfg) && c->dt_auto;
    /* the caller's config may carry the message of an earlier failed set; the effective
     * config handed back by qf_chain_get_config must not */
    c->cfg.last_error[0] = '\0';
    qf_chain_coeffs_from(&c->cfg, &c->co);
    c->time_scale = qf_chain_auto_dt(&c->co, qf_chain_stable_dt_of(&c->cfg), c->cfg.velocity);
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
    if (c->cfg.integrator != QF_CHAIN_VERLET && c->cfg.integrator != QF_CHAIN_DOP853) {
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
    if (ok && c->cfg.integrator == QF_CHAIN_DOP853)
        ok = qf_chain_dop853_init(c) == QF_OK;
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
    if (!noise_state_finite(c)) {
        qf_status refused = qf_message_set(
            msg, msg_size, QF_ERR_OUT_OF_RANGE,
            "chain parameter 'initial_noise' = %g m gives a non-finite initial state "
            "(potential energy %g J/m^2; the %s bottom interface): use a smaller initial_noise",
            c->cfg.initial_noise, c->pe0, c->co.bottom_spring ? "spring" : "sinusoid");
        qf_chain_destroy(c);
        return refused;
    }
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

/* The step after the drive set the top's velocity v. An automatic dt is derived again when v
 * leaves its validity (the same rule as at creation: it only shrinks); a fixed dt is the
 * host's and the drive may not make it coarser than the configuration did: k |v| dt up to
 * 0.25 rad or the configured velocity's, whichever is larger. */
static qf_status follow_velocity(qf_chain *c, const qf_drive *d)
{
    if (!c->co.velocity_drive || c->free_steps)
        return QF_OK;
    double dt = c->cfg.dt, speed = fabs(d->velocity);
    if (c->dt_auto) {
        double derived = qf_chain_auto_dt(&c->co, c->stats.stable_dt, d->velocity);
        if (derived < dt)
            c->cfg.dt = c->stats.dt = derived;
        return QF_OK;
    }
    double limit = fmax(fabs(c->cfg.velocity), 0.25 / (c->co.k * dt));
    if (speed <= limit)
        return QF_OK;
    return qf_handle_drive_refuse(&c->core, d, "velocity", d->velocity, "m/s",
                                  "with the fixed dt = %g s the top crosses k |velocity| dt = "
                                  "%g rad of the interaction per step: |velocity| must be <= "
                                  "%g m/s (0.25 rad per step or the configured velocity); use "
                                  "a smaller dt or dt = auto",
                                  dt, c->co.k * speed * dt, limit);
}

/* Calls the drive callback and takes what it set, after checking it. */
static qf_status apply_drive(qf_chain *c)
{
    qf_drive d = c->drive;
    qf_status status = qf_handle_drive(&c->core, &d, "step", c->st.step, c->st.time);
    if (status != QF_OK)
        return status;
    /* One message per field, so that the host learns which value was bad. */
    if (!isfinite(d.velocity))
        return qf_handle_drive_refuse(&c->core, &d, "velocity", d.velocity, "m/s",
                                      "must be finite");
    if (!isfinite(d.shear_stress))
        return qf_handle_drive_refuse(&c->core, &d, "shear_stress", d.shear_stress, "Pa",
                                      "must be finite");
    if (!(d.pressure > 0) || !isfinite(d.pressure))
        return qf_handle_drive_refuse(&c->core, &d, "pressure", d.pressure, "Pa",
                                      "must be finite and > 0");
    if (d.velocity != c->drive.velocity && (status = follow_velocity(c, &d)) != QF_OK)
        return status;
    int changed = d.velocity != c->drive.velocity || d.shear_stress != c->drive.shear_stress;
    c->drive.velocity = d.velocity;
    c->drive.shear_stress = d.shear_stress;
    c->drive.pressure = d.pressure;
    if (changed) {
        if (c->co.velocity_drive)
            c->v[0] = c->drive.velocity * qf_chain_ramp(&c->co, c->st.time);
        qf_chain_verlet_prepare(c);
        qf_chain_gsl_reset(c);
        qf_chain_dop853_reset(c);
    }
    return QF_OK;
}

/* Says what sets the steps, for a message: the dt and whether it is the library's. */
static int describe_dt(const qf_chain *c, char *buf, size_t size)
{
    if (c->free_steps)
        return snprintf(buf, size, "no dt (the integrator's own steps)");
    return snprintf(buf, size, "%s dt = %.6g s", c->dt_auto ? "automatic" : "fixed", c->cfg.dt);
}

/* dop853 over [t, t1], in as many accepted steps as it needs (an output interval). */
static qf_status dop853_span(qf_chain *c, double t1)
{
    double t = c->st.time;
    qf_status status = QF_OK;
    for (unsigned long k = 0; status == QF_OK && t < t1; k++)
        status = k < QF_CHAIN_MAX_INTERNAL_STEPS
                     ? qf_chain_dop853_step(c, t, t1, c->time_scale, &t)
                     : QF_ERR_SOLVER;
    return status;
}

/* One step of length h (after the drive, which may have changed dt); with free steps, one
 * accepted step of the integrator of at most t_bound - t (h is ignored). */
static qf_status step_once(qf_chain *c, double h, double t_bound)
{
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
    case QF_CHAIN_DOP853:
        status = c->free_steps
                     ? qf_chain_dop853_step(c, c->st.time, t_bound, c->time_scale, &t1)
                     : dop853_span(c, t1);
        break;
    default:
        status = c->free_steps ? qf_chain_gsl_free_step(c, t_bound, &t1)
                               : qf_chain_gsl_step(c, h);
        break;
    }
    if (c->free_steps) /* the step taken, or the last one tried */
        h = status == QF_OK                         ? t1 - c->st.time
            : c->cfg.integrator == QF_CHAIN_DOP853 ? c->adapt.h
                                                   : c->gsl_driver->h;
    /* dop853 prescribes the top itself, at the end of each of its steps */
    if (status == QF_OK && c->cfg.integrator != QF_CHAIN_VERLET &&
        c->cfg.integrator != QF_CHAIN_DOP853 && c->co.velocity_drive)
        qf_chain_set_top(c, t1, &c->x[0], &c->v[0]);
    if (status == QF_OK && !(isfinite(c->st.w_diss) && isfinite(c->st.tau_int) &&
                             isfinite(c->x[c->co.n]) && isfinite(c->v[c->co.n])))
        status = QF_ERR_UNSTABLE;
    if (status == QF_ERR_UNSTABLE) {
        char dt[96];
        describe_dt(c, dt, sizeof dt);
        return qf_handle_fail(
            &c->core, status,
            "chain state became non-finite in step %llu (t = %.6g s, a step of %.6g s), "
            "integrator '%s', %s (stable limit %.6g s); the state of the start of the call "
            "is restored",
            (unsigned long long)c->st.step, c->st.time, h, integrator_name(c), dt,
            c->stats.stable_dt);
    }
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
    c->backup_adapt = c->adapt;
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
    c->adapt = c->backup_adapt;
    c->drive = *drive;
    if (c->dt_auto && !c->free_steps) /* as it was for the restored drive */
        c->cfg.dt = c->stats.dt = qf_chain_auto_dt(&c->co, c->stats.stable_dt, c->drive.velocity);
    c->stats.steps = c->st.step;
    qf_chain_gsl_reset(c);
    qf_chain_dop853_reset(c);
    qf_chain_ring_rollback(c);
}

/* A call refused by the step budget: the message says what made dt short (the limit and the
 * parameters of an automatic dt, or the host's dt) and then what made the span long (the
 * configured duration of qf_chain_run), so that the user learns which value to change. The
 * buffer has a fixed size: the dt comes first, as the span is the culprit mostly when the dt
 * is the usual one, whose cause is short. */
static qf_status explain_budget(qf_chain *c, qf_status status, int whole_run)
{
    char *msg = c->core.last_error;
    size_t size = sizeof c->core.last_error, used = strlen(msg);
    if (used + 2 >= size)
        return status;
    used += (size_t)snprintf(msg + used, size - used, "; ");
    int n = c->free_steps ? describe_dt(c, msg + used, size - used)
            : c->dt_auto ? qf_chain_auto_dt_cause(&c->cfg, &c->co, c->stats.stable_dt,
                                                c->drive.velocity, msg + used, size - used)
                       : snprintf(msg + used, size - used, "dt = %g s as configured", c->cfg.dt);
    used += (size_t)n;
    if (whole_run && used < size)
        snprintf(msg + used, size - used, "; the span is duration = %g s", c->cfg.duration);
    return status;
}

/* Runs `count` steps, or (t_end not NaN) steps of dt up to t_end, the last one landing on it;
 * a drive that derives dt again recounts the rest. whole_run: the span is the configured
 * duration. */
static qf_status run_free_steps(qf_chain *c, uint64_t count, double t_end, const char *what,
                                int whole_run);

static qf_status run_steps(qf_chain *c, uint64_t count, double t_end, const char *call,
                           int whole_run)
{
    if (c->free_steps) {
        char what[64];
        snprintf(what, sizeof what, "%s (no dt)", call);
        return run_free_steps(c, count, t_end, what, whole_run);
    }
    char what[64]; /* the call, and whether its dt is the library's */
    snprintf(what, sizeof what, "%s (%s dt)", call, c->dt_auto ? "automatic" : "fixed");
    int until = !isnan(t_end);
    uint64_t steps = count;
    qf_status status = until ? qf_handle_count_steps(&c->core, what, c->st.time, t_end,
                                                     c->cfg.dt, &steps)
                             : qf_handle_check_steps(&c->core, what, c->st.time, count,
                                                     c->cfg.dt);
    if (status != QF_OK)
        return explain_budget(c, status, whole_run);
    qf_drive drive;
    save(c, &drive);
    c->core.busy = 1;
    for (uint64_t k = 1; k <= steps && status == QF_OK; k++) {
        double dt = c->cfg.dt;
        if (c->core.drive_fn && (status = apply_drive(c)) != QF_OK)
            break;
        if (c->cfg.dt != dt) {
            uint64_t rest = steps - k + 1;
            status = until ? qf_handle_count_steps(&c->core, what, c->st.time, t_end,
                                                   c->cfg.dt, &rest)
                           : qf_handle_check_steps(&c->core, what, c->st.time, rest, c->cfg.dt);
            if (status != QF_OK) {
                explain_budget(c, status, whole_run);
                break;
            }
            steps = k - 1 + rest;
        }
        int last = until && k == steps;
        status = step_once(c, last ? t_end - c->st.time : c->cfg.dt, NAN);
        if (last && status == QF_OK)
            c->st.time = t_end;
    }
    c->core.busy = 0;
    if (status == QF_ERR_UNSTABLE || status == QF_ERR_SOLVER)
        restore(c, &drive);
    return status;
}

/* Free steps: `count` accepted steps, or (t_end not NaN) steps up to t_end, the last landing
 * on it; a call takes at most QF_MAX_STEPS_PER_CALL of them. */
static qf_status run_free_steps(qf_chain *c, uint64_t count, double t_end, const char *what,
                                int whole_run)
{
    int until = !isnan(t_end);
    qf_status status = until ? QF_OK
                             : qf_handle_check_steps(&c->core, what, c->st.time, count, 0.0);
    if (status != QF_OK)
        return explain_budget(c, status, whole_run);
    qf_drive drive;
    save(c, &drive);
    c->core.busy = 1;
    for (uint64_t k = 1; status == QF_OK && (until ? c->st.time < t_end : k <= count); k++) {
        if (k > QF_MAX_STEPS_PER_CALL) {
            status = qf_handle_fail(&c->core, QF_ERR_OUT_OF_RANGE,
                                    "%s: reaching t = %g s from t = %g s takes more than 2^42 "
                                    "= %llu steps: advance in shorter spans",
                                    what, t_end, c->backup_st.time,
                                    (unsigned long long)QF_MAX_STEPS_PER_CALL);
            explain_budget(c, status, whole_run);
            break;
        }
        if (c->core.drive_fn && (status = apply_drive(c)) != QF_OK)
            break;
        status = step_once(c, NAN, until ? t_end : INFINITY);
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
    return status != QF_OK ? status : run_steps(c, n, NAN, "qf_chain_step", 0);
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
    return run_steps(c, 0, c->st.time + duration, "qf_chain_advance", 0);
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
    return run_steps(c, 0, c->cfg.duration, "qf_chain_run", 1);
}
