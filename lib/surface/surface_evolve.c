/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The stochastic transport model (docs/physics-surface.md §4, a reconstruction, our proposal) stepped by the host:
 * dz/dt = -D (-Laplacian)^(order/2) z + xi. Every Fourier mode is an independent
 * Ornstein-Uhlenbeck process with rate lambda = D |q|^order (the continuum symbol, so the
 * ensemble matches the closed form exactly); a step applies its exact transition
 *   zhat <- exp(-lambda dt) zhat + sqrt(Gamma (1 - exp(-2 lambda dt)) / (2 lambda cell)) what,
 * with what the transform of unit real white noise (<|what|^2> = cell A, Hermitian by
 * construction). There is no stability limit on dt. The q = 0 mode (mean height) is a random
 * walk with variance Gamma A dt per step: the net normal transfer between the bodies.
 */
#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/sized.h"
#include "surface_internal.h"

static double qf_surface_d_of(const qf_surface *s)
{
    if (s->cfg.transport == QF_SURFACE_TRANSPORT_LAYER)
        return 0.5 * s->drive.layer_depth * fabs(s->drive.velocity);
    return s->cfg.transport_coefficient;
}

qf_status qf_surface_transport_coefficient(const qf_surface *s, double *d)
{
    if (s == NULL || d == NULL)
        return QF_ERR_NULL_ARGUMENT;
    *d = qf_surface_d_of(s);
    return QF_OK;
}

qf_status qf_surface_set_drive(qf_surface *s, qf_drive_fn fn, void *user)
{
    if (s == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_handle_set_drive(&s->core, fn, user, "qf_surface_set_drive");
}

qf_status qf_surface_set_observer(qf_surface *s, qf_observe_fn fn, void *user,
                                  uint64_t every_n_steps)
{
    if (s == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_handle_set_observer(&s->core, fn, user, every_n_steps, "qf_surface_set_observer");
}

static void fill(const qf_surface *s, qf_observation *o)
{
    qf_handle_blank_observation(o);
    o->step = s->step;
    o->time = s->time;
    o->sliding_velocity = s->drive.velocity;
    o->layer_depth = s->drive.layer_depth;
}

qf_status qf_surface_observe(const qf_surface *s, qf_observation *obs)
{
    if (s == NULL || obs == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_observation full;
    fill(s, &full);
    return qf_sized_copy_out(obs, &full, sizeof full);
}

/* Per-mode decay and gain for (dt, D); recomputed only when either changes. */
static qf_status coefficients(qf_surface *s, double dt, double d)
{
    size_t modes = qf_surface_mode_count(&s->fft);
    if (s->decay == NULL) {
        s->decay = malloc(modes * sizeof *s->decay);
        s->gain = malloc(modes * sizeof *s->gain);
        if (s->decay == NULL || s->gain == NULL) {
            free(s->decay);
            free(s->gain);
            s->decay = s->gain = NULL;
            return QF_ERR_OUT_OF_MEMORY;
        }
    }
    if (dt == s->dt_cached && d == s->d_cached)
        return QF_OK;
    double gamma = s->cfg.noise_strength, cell = s->fft.dx * s->fft.dy;
    int order = (int)s->cfg.smoothing_order;
    for (size_t m = 0; m < modes; m++) {
        double q = qf_surface_mode_q(&s->fft, m, NULL), q2 = q * q;
        /* q = 0: lambda = 0 exactly (d * 0 would be NaN for an infinite d) */
        double lambda = q2 > 0 ? d * (order == 2 ? q2 : q2 * q2) : 0.0;
        double x = lambda * dt;
        /* (1 - exp(-2x)) / (2 lambda) = dt (1 - exp(-2x)) / (2x), -> dt as x -> 0 */
        double var = x > 1e-12 ? -expm1(-2.0 * x) / (2.0 * lambda) : dt * (1.0 - x);
        s->decay[m] = exp(-x);
        s->gain[m] = sqrt(gamma * var / cell);
        if (!isfinite(s->gain[m]) || !isfinite(s->decay[m])) {
            s->dt_cached = s->d_cached = NAN;
            return QF_ERR_UNSTABLE;
        }
    }
    s->dt_cached = dt;
    s->d_cached = d;
    return QF_OK;
}

static qf_status apply_drive(qf_surface *s)
{
    qf_drive d = s->drive;
    qf_status status = qf_handle_drive(&s->core, &d, "step", s->step, s->time);
    if (status != QF_OK)
        return status;
    /* Each step is the exact transition of its D, valid for any dt: nothing to re-derive. */
    if (!isfinite(d.velocity))
        return qf_handle_drive_refuse(&s->core, &d, "velocity", d.velocity, "m/s",
                                      "must be finite");
    if (s->cfg.transport == QF_SURFACE_TRANSPORT_LAYER) {
        double dd = 0.5 * d.layer_depth * fabs(d.velocity);
        if (!isfinite(d.velocity) || !isfinite(d.layer_depth) || d.layer_depth < 0 ||
            !isfinite(dd))
            return qf_handle_fail(&s->core, QF_ERR_INVALID_ARGUMENT,
                                  "drive callback set velocity = %g m/s, layer_depth = %g m "
                                  "before step %llu: both must be finite, layer_depth >= 0 "
                                  "(D = h |v|/2 finite)",
                                  d.velocity, d.layer_depth, (unsigned long long)s->step);
    }
    s->drive.velocity = d.velocity;
    s->drive.layer_depth = d.layer_depth;
    s->drive.shear_stress = d.shear_stress;
    s->drive.pressure = d.pressure;
    return QF_OK;
}

static qf_status step_once(qf_surface *s, double h)
{
    if (s->core.drive_fn) {
        qf_status status = apply_drive(s);
        if (status != QF_OK)
            return status;
    }
    double d = qf_surface_d_of(s);
    if (!isfinite(d))
        return qf_handle_fail(&s->core, QF_ERR_INVALID_ARGUMENT,
                              "transport coefficient D = %g before step %llu: must be finite", d,
                              (unsigned long long)s->step);
    qf_status status = coefficients(s, h, d);
    if (status == QF_ERR_UNSTABLE)
        return qf_handle_fail(&s->core, status,
                              "noise_strength = %g with dt = %g s gives a non-finite noise "
                              "amplitude before step %llu; nothing was changed",
                              s->cfg.noise_strength, h, (unsigned long long)s->step);
    if (status != QF_OK)
        return qf_handle_fail(&s->core, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for the evolution coefficients");
    qf_surface_sync_spec(s);
    /* The heights buffer is the white-noise buffer during the step: they are stale anyway. */
    double *noise = s->z;
    for (size_t i = 0; i < s->fft.n; i++)
        noise[i] = gsl_ran_gaussian_ziggurat(s->rng, 1.0);
    qf_surface_fft_forward(&s->fft, noise, s->work);
    s->z_valid = 0;
    size_t modes = qf_surface_mode_count(&s->fft);
    for (size_t m = 0; m < modes; m++) {
        double *re, *im, *wre, *wim;
        qf_surface_mode_ptr(&s->fft, s->spec, m, &re, &im);
        qf_surface_mode_ptr(&s->fft, s->work, m, &wre, &wim);
        *re = s->decay[m] * *re + s->gain[m] * *wre;
        if (im)
            *im = s->decay[m] * *im + s->gain[m] * *wim;
    }
    s->time += h;
    s->step++;
    if (!qf_handle_observer_due(&s->core, s->step))
        return QF_OK;
    qf_observation obs;
    fill(s, &obs);
    return qf_handle_observe(&s->core, &obs, "step", s->step);
}

static qf_status run_steps(qf_surface *s, uint64_t count, double t_end, const char *what)
{
    double dt = s->cfg.dt;
    /* The step budget: the loop below adds steps of dt until t_end, which the clock check
     * keeps to the count (to 1/1024 of a step each), so it ends within the budget. */
    uint64_t planned;
    qf_status status =
        isnan(t_end) ? qf_handle_check_steps(&s->core, what, s->time, count, dt)
                     : qf_handle_count_steps(&s->core, what, s->time, t_end, dt, &planned);
    if (status != QF_OK)
        return status;
    s->core.busy = 1;
    if (isnan(t_end)) {
        for (uint64_t i = 0; i < count && status == QF_OK; i++)
            status = step_once(s, dt);
    } else {
        while (status == QF_OK && s->time < t_end) {
            double left = t_end - s->time;
            double h = left <= dt * (1.0 + 1e-9) ? left : dt;
            status = step_once(s, h);
            if (h == left && status == QF_OK)
                s->time = t_end;
        }
    }
    s->core.busy = 0;
    return status;
}

qf_status qf_surface_step(qf_surface *s, uint64_t n)
{
    if (s == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status idle = qf_handle_idle(&s->core, "qf_surface_step");
    if (idle != QF_OK)
        return idle;
    return run_steps(s, n, NAN, "qf_surface_step");
}

qf_status qf_surface_advance(qf_surface *s, double duration)
{
    if (s == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&s->core, "qf_surface_advance");
    if (status == QF_OK)
        status = qf_handle_check_duration(&s->core, "qf_surface_advance", duration);
    if (status != QF_OK)
        return status;
    return run_steps(s, 0, s->time + duration, "qf_surface_advance");
}

qf_status qf_surface_run(qf_surface *s)
{
    if (s == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status idle = qf_handle_idle(&s->core, "qf_surface_run");
    if (idle != QF_OK)
        return idle;
    if (s->time >= s->cfg.duration)
        return QF_OK;
    return run_steps(s, 0, s->cfg.duration, "qf_surface_run");
}
