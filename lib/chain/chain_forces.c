/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The forces of eq. (2) for the general (non-fused) integrators, the prescribed drive, and
 * the energies. Interface i carries f_i = s_i + d_i (conservative + damping); a free sheet n
 * feels f_{n-1} - f_n, with f_{-1} the applied stress in the stress drive.
 */
#include <math.h>

#include "chain_internal.h"

double qf_chain_ramp(const chain_coeffs *co, double t)
{
    if (co->ramp_time <= 0.0 || t >= co->ramp_time)
        return 1.0;
    return t > 0.0 ? t / co->ramp_time : 0.0;
}

double qf_chain_ramp_integral(const chain_coeffs *co, double t)
{
    if (t <= 0.0)
        return 0.0;
    if (co->ramp_time <= 0.0)
        return t;
    if (t < co->ramp_time)
        return 0.5 * t * t / co->ramp_time;
    return t - 0.5 * co->ramp_time;
}

/* The drive values hold for a whole step; the ramp varies inside it. */
void qf_chain_set_top(const qf_chain *c, double t, double *x0, double *v0)
{
    const chain_coeffs *co = &c->co;
    double v = c->drive.velocity;
    *x0 = c->st.x0_ref +
          v * (qf_chain_ramp_integral(co, t) - qf_chain_ramp_integral(co, c->st.time));
    *v0 = v * qf_chain_ramp(co, t);
}

double qf_chain_applied_stress(const qf_chain *c, double t)
{
    return c->drive.shear_stress * qf_chain_ramp(&c->co, t);
}

static inline double interaction(const chain_coeffs *co, double dx)
{
    return co->f0 * sin(co->k * dx);
}

double qf_chain_accelerations(const qf_chain *c, double t, const double *x, const double *v,
                              double *acc, double *p_in, double *p_diss)
{
    return qf_chain_accelerations_from(c, t, x[0], x, v, acc, p_in, p_diss);
}

double qf_chain_accelerations_from(const qf_chain *c, double t, double x0_now, const double *x,
                                   const double *v, double *acc, double *p_in, double *p_diss)
{
    const chain_coeffs *co = &c->co;
    size_t n = co->n;
    double f0 = co->f0, k = co->k, alpha = co->alpha;
    double *s = c->s; /* scratch owned by the handle: one force call at a time */
    /* The top sheet: prescribed at time t in the velocity drive, else from the state. The
     * prescribed motion starts from x0_now, the top position at the current time st.time. */
    double x0 = x[0], v0 = v[0];
    if (co->velocity_drive) {
        double vel = c->drive.velocity;
        x0 = x0_now + vel * (qf_chain_ramp_integral(co, t) - qf_chain_ramp_integral(co, c->st.time));
        v0 = vel * qf_chain_ramp(co, t);
    }
    /* conservative interface forces: the top one by hand (x0 may be prescribed), the rest
     * through the vectorised kernel, the base last */
    if (n > 0) {
        s[0] = f0 * sin(k * (x0 - x[1]));
        if (n > 1)
            qf_chain_interface_sines(s + 1, x + 1, n - 1, f0, k);
    }
    s[n] = co->bottom_spring ? f0 * k * (n == 0 ? x0 : x[n]) : interaction(co, n == 0 ? x0 : x[n]);
    double vn = n == 0 ? v0 : v[n];
    double diss = co->alpha1 * vn * vn;
    double above = co->velocity_drive ? 0.0 : qf_chain_applied_stress(c, t);
    double f_top = n > 0 ? s[0] + alpha * (v0 - v[1]) : s[0] + co->alpha1 * v0;
    double tau_top = co->velocity_drive ? f_top : above;
    if (!co->velocity_drive)
        acc[0] = (above - f_top) * co->inv_m;
    else
        acc[0] = 0.0;
    if (n > 0) {
        double dv0 = v0 - v[1];
        diss += alpha * dv0 * dv0;
    }
    /* interior sheets 1..n-1: f_{i-1} - f_i with f_i = s_i + alpha (v_i - v_{i+1}) */
    double f_prev = f_top;
    for (size_t i = 1; i < n; i++) {
        double dv = v[i] - v[i + 1];
        double f = s[i] + alpha * dv;
        diss += alpha * dv * dv;
        acc[i] = (f_prev - f) * co->inv_m;
        f_prev = f;
    }
    if (n > 0)
        acc[n] = (f_prev - (s[n] + co->alpha1 * v[n])) * co->inv_m;
    *p_in = tau_top * v0;
    *p_diss = diss;
    return tau_top;
}

/* (f0/k)(1 - cos k dx) as (2 f0/k) sin^2(k dx / 2): the same value without the cancellation
 * of 1 - cos, which near dx = 0 loses all digits (cos(1e-8) rounds to 1), so that at small
 * amplitudes the potential energy and the ledger residual keep full relative precision. */
static inline double interaction_energy(const chain_coeffs *co, double dx)
{
    double s = sin(0.5 * co->k * dx);
    return 2.0 * (co->f0 / co->k) * (s * s);
}

double qf_chain_potential(const qf_chain *c, const double *x)
{
    const chain_coeffs *co = &c->co;
    double pe = qf_chain_interface_energy(x, co->n, co->f0, co->k);
    double xn = x[co->n];
    pe += co->bottom_spring ? 0.5 * co->f0 * co->k * xn * xn : interaction_energy(co, xn);
    return pe;
}

double qf_chain_kinetic(const qf_chain *c, const double *v)
{
    size_t first = c->co.first;
    return 0.5 * c->co.m * qf_chain_sum_of_squares(v + first, c->co.n + 1 - first);
}
