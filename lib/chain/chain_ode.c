/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The chain as a first-order system for the general integrators (rk4 and GSL odeiv2):
 * y = [x_0..x_N, v_0..v_N, input work, dissipated energy, integral of top stress].
 * In the velocity drive the top entries of y are not state: the right-hand side reads the
 * prescribed motion and gives them zero derivative. The ledgers are integrated with the
 * state, so they are as accurate as the integrator.
 */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "chain_internal.h"


static size_t ledger(const qf_chain *c) { return 2 * (c->co.n + 1); }

void qf_chain_pack(const qf_chain *c, double *y)
{
    size_t n1 = c->co.n + 1;
    memcpy(y, c->x, n1 * sizeof *y);
    memcpy(y + n1, c->v, n1 * sizeof *y);
    y[ledger(c)] = c->st.w_in;
    y[ledger(c) + 1] = c->st.w_diss;
    y[ledger(c) + 2] = c->st.tau_int;
}

void qf_chain_unpack(qf_chain *c, const double *y)
{
    size_t n1 = c->co.n + 1, first = c->co.first;
    memcpy(c->x + first, y + first, (n1 - first) * sizeof *y);
    memcpy(c->v + first, y + n1 + first, (n1 - first) * sizeof *y);
    c->st.w_in = y[ledger(c)];
    c->st.w_diss = y[ledger(c) + 1];
    c->st.tau_int = y[ledger(c) + 2];
}

int qf_chain_rhs(double t, const double y[], double dydt[], void *params)
{
    qf_chain *c = params;
    size_t n1 = c->co.n + 1;
    double p_in, p_diss;
    double tau = qf_chain_accelerations_from(c, t, c->st.x0_ref, y, y + n1, dydt + n1, &p_in,
                                             &p_diss);
    memcpy(dydt, y + n1, n1 * sizeof *dydt);
    if (c->co.velocity_drive)
        dydt[0] = 0.0;
    dydt[ledger(c)] = p_in;
    dydt[ledger(c) + 1] = p_diss;
    dydt[ledger(c) + 2] = tau;
    c->stats.rhs_evaluations++;
    return isfinite(p_diss) && isfinite(tau) ? GSL_SUCCESS : GSL_EBADFUNC;
}

void qf_chain_rk4_step(qf_chain *c, double h)
{
    size_t dim = c->dim;
    double t = c->st.time, *y = c->y, *tmp = c->ytmp;
    double *k1 = c->k1, *k2 = c->k2, *k3 = c->k3, *k4 = c->k4;
    qf_chain_pack(c, y);
    qf_chain_rhs(t, y, k1, c);
    for (size_t i = 0; i < dim; i++)
        tmp[i] = y[i] + 0.5 * h * k1[i];
    qf_chain_rhs(t + 0.5 * h, tmp, k2, c);
    for (size_t i = 0; i < dim; i++)
        tmp[i] = y[i] + 0.5 * h * k2[i];
    qf_chain_rhs(t + 0.5 * h, tmp, k3, c);
    for (size_t i = 0; i < dim; i++)
        tmp[i] = y[i] + h * k3[i];
    qf_chain_rhs(t + h, tmp, k4, c);
    for (size_t i = 0; i < dim; i++)
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    qf_chain_unpack(c, y);
    c->stats.internal_steps++;
}

/* Stiffness of interface i (derivative of its conservative force by x_i). */
static double stiffness(const qf_chain *c, const double *x, double x0, size_t i)
{
    const chain_coeffs *co = &c->co;
    double xi = i == 0 ? x0 : x[i];
    if (i == co->n)
        return co->bottom_spring ? co->f0 * co->k : co->f0 * co->k * cos(co->k * xi);
    return co->f0 * co->k * cos(co->k * (xi - x[i + 1]));
}

/* Dense Jacobian for msbdf; dfdt by a forward difference in time (only the drive's ramp
 * depends on t explicitly). */
static int jacobian(double t, const double y[], double *dfdy, double dfdt[], void *params)
{
    qf_chain *c = params;
    const chain_coeffs *co = &c->co;
    size_t n = co->n, n1 = n + 1, dim = c->dim, first = co->first, L = ledger(c);
    const double *x = y, *v = y + n1;
    double x0 = x[0], v0 = v[0];
    if (co->velocity_drive)
        qf_chain_set_top(c, t, &x0, &v0);
    memset(dfdy, 0, dim * dim * sizeof *dfdy);
#define J(row, col) dfdy[(row) * dim + (col)]
    for (size_t i = first; i <= n; i++)
        J(i, n1 + i) = 1.0;
    for (size_t i = 0; i <= n; i++) {
        /* interface i: force F_i pushes sheet i back (-F_i/m) and sheet i+1 on (+F_i/m) */
        double g = stiffness(c, x, x0, i) * co->inv_m;
        double damp = (i == n ? co->alpha1 : co->alpha) * co->inv_m;
        if (i >= first) { /* dF_i/dx_i, dF_i/dv_i */
            J(n1 + i, i) -= g;
            J(n1 + i, n1 + i) -= damp;
            if (i + 1 <= n) {
                J(n1 + i + 1, i) += g;
                J(n1 + i + 1, n1 + i) += damp;
            }
        }
        if (i < n) { /* dF_i/dx_{i+1} = -g, dF_i/dv_{i+1} = -alpha */
            if (i >= first) {
                J(n1 + i, i + 1) += g;
                J(n1 + i, n1 + i + 1) += damp;
            }
            J(n1 + i + 1, i + 1) -= g;
            J(n1 + i + 1, n1 + i + 1) -= damp;
        }
    }
    /* ledgers */
    for (size_t j = first; j <= n; j++) {
        double vj = j == 0 ? v0 : v[j];
        double d = 0.0;
        if (j < n)
            d += 2.0 * co->alpha * (vj - v[j + 1]);
        else
            d += 2.0 * co->alpha1 * vj;
        if (j >= 1)
            d -= 2.0 * co->alpha * ((j - 1 == 0 ? v0 : v[j - 1]) - vj);
        J(L + 1, n1 + j) = d;
    }
    if (co->velocity_drive) {
        double g0 = stiffness(c, x, x0, 0);
        J(L, 1) = -g0 * v0;
        J(L, n1 + 1) = -co->alpha * v0;
        J(L + 2, 1) = -g0;
        J(L + 2, n1 + 1) = -co->alpha;
    } else {
        J(L, n1) = qf_chain_applied_stress(c, t);
    }
#undef J
    double delta = 1e-7 * fmax(fabs(t), c->time_scale);
    qf_chain_rhs(t, y, c->k1, c);
    qf_chain_rhs(t + delta, y, c->k2, c);
    for (size_t i = 0; i < dim; i++)
        dfdt[i] = (c->k2[i] - c->k1[i]) / delta;
    c->stats.jacobian_evaluations++;
    return GSL_SUCCESS;
}

qf_status qf_chain_gsl_init(qf_chain *c)
{
    const gsl_odeiv2_step_type *type = c->cfg.integrator == QF_CHAIN_RKF45   ? gsl_odeiv2_step_rkf45
                                       : c->cfg.integrator == QF_CHAIN_RK8PD ? gsl_odeiv2_step_rk8pd
                                                                             : gsl_odeiv2_step_msbdf;
    c->sys.function = qf_chain_rhs;
    c->sys.jacobian = jacobian;
    c->sys.dimension = c->dim;
    c->sys.params = c;
    /* All arguments are validated above, so GSL's error handler is never reached. */
    /* Free stepping (no dt) starts from the model's time scale. */
    double h0 = c->free_steps ? c->time_scale : c->cfg.dt;
    c->gsl_driver = gsl_odeiv2_driver_alloc_y_new(&c->sys, type, h0, c->cfg.atol, c->cfg.rtol);
    if (c->gsl_driver == NULL)
        return QF_ERR_OUT_OF_MEMORY;
    gsl_odeiv2_driver_set_nmax(c->gsl_driver, QF_CHAIN_MAX_INTERNAL_STEPS);
    return QF_OK;
}

void qf_chain_gsl_free(qf_chain *c)
{
    if (c->gsl_driver)
        gsl_odeiv2_driver_free(c->gsl_driver);
    c->gsl_driver = NULL;
}

void qf_chain_gsl_reset(qf_chain *c)
{
    if (c->gsl_driver)
        gsl_odeiv2_driver_reset(c->gsl_driver);
}

/* GSL's answer as ours; the new state taken when it succeeded. */
static qf_status finish(qf_chain *c, int status, unsigned long failed_before)
{
    c->stats.rejected_steps += c->gsl_driver->e->failed_steps - failed_before;
    if (status == GSL_EBADFUNC)
        return QF_ERR_UNSTABLE;
    if (status != GSL_SUCCESS)
        return QF_ERR_SOLVER;
    qf_chain_unpack(c, c->y);
    return QF_OK;
}

qf_status qf_chain_gsl_step(qf_chain *c, double h)
{
    double t = c->st.time, t1 = t + h;
    gsl_odeiv2_evolve *e = c->gsl_driver->e;
    unsigned long before = e->count, failed = e->failed_steps;
    qf_chain_pack(c, c->y);
    int status = gsl_odeiv2_driver_apply(c->gsl_driver, &t, t1, c->y);
    c->stats.internal_steps += e->count - before;
    return finish(c, status, failed);
}

qf_status qf_chain_gsl_free_step(qf_chain *c, double t_end, double *t_new)
{
    gsl_odeiv2_driver *d = c->gsl_driver;
    double t = c->st.time;
    unsigned long failed = d->e->failed_steps;
    qf_chain_pack(c, c->y);
    int status = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &c->sys, &t, t_end, &d->h, c->y);
    c->stats.internal_steps++;
    *t_new = t;
    return finish(c, status, failed);
}
