/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The "dop853" scheme: the explicit Dormand-Prince pair of order 8 with the 5th- and
 * 3rd-order error estimators of DOP853 (chain_dop853_tableau.h), with step-size control,
 * written for the chain: the stage sums and the forces run as vectorisable loops over the
 * sheets (the vector sine of the verlet kernel, multiversioned clones), with no per-step
 * overhead of a general ODE driver.
 *
 * The state is (x, v) of the sheets and the three ledgers; a stage derivative is (V, A): the
 * stage's velocities and accelerations, stored side by side so that one sum over 2(N+1)
 * entries gives a stage's positions and velocities. In the velocity drive the top sheet is
 * prescribed at every stage time from its position at the start of the step.
 *
 * Control (as in Hairer, Norsett & Wanner, section II.4, and scipy's DOP853): error norm
 * err = h |e5|^2 / sqrt(n (|e5|^2 + 0.01 |e3|^2)) of the scaled estimators over the free
 * sheets' x and v, scale atol + rtol max(|y_n|, |y_n+1|); accepted when err <= 1, the next
 * step h min(10, 0.9 err^-1/8) (not above h after a rejection in the same step), a rejected
 * one retried with h max(0.2, 0.9 err^-1/8). The first step is chosen from the derivatives
 * (ibid., section II.4, "Starting step size"). The step to try next and the last error are
 * the whole adaptive state (chain_adaptive); the derivative at the current state (first
 * stage, "first same as last") is a cache recomputed when invalid, with the same bits.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chain_dop853_tableau.h"
#include "chain_internal.h"
#include "chain_simd.h"

#define SAFETY 0.9
#define MIN_FACTOR 0.2
#define MAX_FACTOR 10.0
#define ERROR_EXPONENT (-1.0 / 8.0) /* 1/(q+1) for the order q = 7 of the estimator */

/* Work arrays: 12 stage derivatives, the stage state and the new state, each 2(N+1) long, and
 * 3 ledger rates per stage. */
enum { WORK_STAGE = DOP853_STAGES, WORK_NEW, WORK_ARRAYS };

static size_t len2(const qf_chain *c) { return 2 * (c->co.n + 1); }
static double *stage(const qf_chain *c, int j) { return c->dop_work + (size_t)j * len2(c); }
static double *ledger_rates(const qf_chain *c, int j)
{
    return c->dop_work + WORK_ARRAYS * len2(c) + 3 * (size_t)j;
}

qf_status qf_chain_dop853_init(qf_chain *c)
{
    c->dop_work = calloc(WORK_ARRAYS * len2(c) + 3 * DOP853_STAGES, sizeof *c->dop_work);
    c->adapt.h = 0.0;
    c->adapt.error = 0.0;
    c->dop_fsal = 0;
    return c->dop_work ? QF_OK : QF_ERR_OUT_OF_MEMORY;
}

void qf_chain_dop853_reset(qf_chain *c) { c->dop_fsal = 0; }

/* Entries per block of the stage sums: the block's partial sums stay in L1 while each stage
 * derivative is read once (a pass per stage over the whole array would stream the block out
 * and in again for every term). */
#define BLOCK 256

/* acc[0..m) = sum of coef_j k_j[off..off+m) over the stages j < count with coef_j != 0, four
 * terms per pass over the block (fewer loads and stores of acc than one term per pass). */
QF_MULTIVERSIONED
static void block_sum(double *restrict acc, double *const *k, const double *coef, int count,
                      size_t off, size_t m)
{
    const double *kk[DOP853_STAGES];
    double cc[DOP853_STAGES];
    int terms = 0;
    for (int j = 0; j < count; j++)
        if (coef[j] != 0.0) {
            kk[terms] = k[j] + off;
            cc[terms++] = coef[j];
        }
    int j = 0;
    for (size_t e = 0; e < m; e++)
        acc[e] = 0.0;
    for (; j + 4 <= terms; j += 4) {
        const double *restrict a = kk[j], *restrict b = kk[j + 1], *restrict c = kk[j + 2],
                                           *restrict d = kk[j + 3];
        double ca = cc[j], cb = cc[j + 1], cc2 = cc[j + 2], cd = cc[j + 3];
        for (size_t e = 0; e < m; e++)
            acc[e] += ((ca * a[e] + cb * b[e]) + (cc2 * c[e] + cd * d[e]));
    }
    for (; j + 2 <= terms; j += 2) {
        const double *restrict a = kk[j], *restrict b = kk[j + 1];
        double ca = cc[j], cb = cc[j + 1];
        for (size_t e = 0; e < m; e++)
            acc[e] += ca * a[e] + cb * b[e];
    }
    for (; j < terms; j++) {
        const double *restrict a = kk[j];
        double ca = cc[j];
        for (size_t e = 0; e < m; e++)
            acc[e] += ca * a[e];
    }
}

/* out[off + e] = base[e] + h acc[e]. */
QF_MULTIVERSIONED
static void block_step(double *restrict out, const double *restrict base,
                       const double *restrict acc, size_t m, double h)
{
    for (size_t e = 0; e < m; e++)
        out[e] = base[e] + h * acc[e];
}

/* y = (x, v) + h sum of coef_j k_j: a stage's state or the new state. */
static void stage_state(const qf_chain *c, double *y, double *const *k, const double *coef,
                        int count, double h)
{
    size_t n1 = c->co.n + 1;
    double acc[BLOCK];
    for (int half = 0; half < 2; half++) {
        const double *base = half == 0 ? c->x : c->v;
        size_t off = (size_t)half * n1;
        for (size_t p = 0; p < n1; p += BLOCK) {
            size_t m = n1 - p < BLOCK ? n1 - p : BLOCK;
            block_sum(acc, k, coef, count, off + p, m);
            block_step(y + off + p, base + p, acc, m, h);
        }
    }
}

/* r = (e / (atol + rtol max(|y|, |ynew|)))^2, element-wise. */
QF_MULTIVERSIONED
static void block_scaled_squares(double *restrict r, const double *restrict e,
                                 const double *restrict y, const double *restrict ynew, size_t m,
                                 double atol, double rtol)
{
    for (size_t i = 0; i < m; i++) {
        double a = fabs(y[i]), b = fabs(ynew[i]);
        double q = e[i] / (atol + rtol * (a > b ? a : b)); /* not fmax: NaN ends as NaN anyway */
        r[i] = q * q;
    }
}

/* Adds r[0..m) to eight partial sums, part[i % 8] over whole groups, part[0] the rest. */
QF_MULTIVERSIONED
static void block_add(double *restrict part, const double *restrict r, size_t m)
{
    size_t i = 0;
    for (; i + 8 <= m; i += 8)
        for (size_t j = 0; j < 8; j++)
            part[j] += r[i + j];
    for (; i < m; i++)
        part[0] += r[i];
}

static double total(const double *part)
{
    return ((part[0] + part[1]) + (part[2] + part[3])) + ((part[4] + part[5]) + (part[6] + part[7]));
}

/* a_i = (s_{i-1} - s_i + alpha ((v_{i-1} - v_i) - (v_i - v_{i+1}))) / m, lo <= i < hi. */
QF_MULTIVERSIONED
static void interior_accel(double *restrict a, const double *restrict s,
                           const double *restrict v, size_t lo, size_t hi, double alpha,
                           double inv_m)
{
    for (size_t i = lo; i < hi; i++)
        a[i] = ((s[i - 1] - s[i]) + alpha * ((v[i - 1] - v[i]) - (v[i] - v[i + 1]))) * inv_m;
}

/* The top's prescribed motion at time t from its position x_start at the start time t0. */
static void top_at(const qf_chain *c, double t0, double x_start, double t, double *x0,
                   double *v0)
{
    double vel = c->drive.velocity;
    *x0 = x_start + vel * (qf_chain_ramp_integral(&c->co, t) -
                           qf_chain_ramp_integral(&c->co, t0));
    *v0 = vel * qf_chain_ramp(&c->co, t);
}

/*
 * The derivative (V, A) and the ledger rates at time t of the stage y = (X, V) (2(N+1)
 * entries); in the velocity drive X[0], V[0] are first set to the prescribed top (from x_start
 * at t0). The same forces as qf_chain_accelerations_from, written as vector loops.
 */
static void derivative(qf_chain *c, double t0, double x_start, double t, double *y, double *k,
                       double *rates)
{
    const chain_coeffs *co = &c->co;
    size_t n = co->n, n1 = n + 1;
    double *x = y, *v = y + n1, *a = k + n1, *s = c->s;
    double f0 = co->f0, kk = co->k, alpha = co->alpha;
    if (co->velocity_drive)
        top_at(c, t0, x_start, t, &x[0], &v[0]);
    if (n > 0)
        qf_chain_interface_sines(s, x, n, f0, kk);
    s[n] = co->bottom_spring ? f0 * kk * x[n] : f0 * sin(kk * x[n]);
    double applied = co->velocity_drive ? 0.0 : qf_chain_applied_stress(c, t);
    double f_top = n > 0 ? s[0] + alpha * (v[0] - v[1]) : s[0] + co->alpha1 * v[0];
    a[0] = co->velocity_drive ? 0.0 : (applied - f_top) * co->inv_m;
    if (n > 1)
        interior_accel(a, s, v, 1, n, alpha, co->inv_m);
    if (n > 0)
        a[n] = ((s[n - 1] + alpha * (v[n - 1] - v[n])) - (s[n] + co->alpha1 * v[n])) * co->inv_m;
    double part[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    qf_chain_add_squared_slip(part, v, 0, n, n);
    double slip2 = total(part);
    double tau = co->velocity_drive ? f_top : applied;
    rates[0] = tau * v[0];
    rates[1] = alpha * slip2 + co->alpha1 * v[n] * v[n];
    rates[2] = tau;
    memcpy(k, v, n1 * sizeof *k);
    if (co->velocity_drive)
        k[0] = 0.0;
    c->stats.rhs_evaluations++;
}

/* The first-stage derivative at the current state (time t, top at x[0]). */
static void derivative_now(qf_chain *c, double t)
{
    size_t n1 = c->co.n + 1;
    double *y = stage(c, WORK_STAGE);
    memcpy(y, c->x, n1 * sizeof *y);
    memcpy(y + n1, c->v, n1 * sizeof *y);
    derivative(c, t, c->x[0], t, y, stage(c, 0), ledger_rates(c, 0));
    c->dop_fsal = 1;
}

/* RMS over the free sheets' x and v of a / scale, scale = atol + rtol |y| (y = the state). */
static double rms_scaled(const qf_chain *c, const double *a)
{
    size_t n1 = c->co.n + 1, first = c->co.first;
    double sum = 0.0;
    for (int half = 0; half < 2; half++) {
        const double *y = half == 0 ? c->x : c->v;
        for (size_t i = first; i < n1; i++) {
            double r = a[half * n1 + i] / (c->cfg.atol + c->cfg.rtol * fabs(y[i]));
            sum += r * r;
        }
    }
    return sqrt(sum / (double)(2 * (n1 - first)));
}

/* The starting step (Hairer, Norsett & Wanner, section II.4): h0 from the sizes of the state
 * and its derivative, then h1 from the second derivative estimated with one explicit Euler
 * step; h = min(100 h0, h1). `fallback` (the model's time scale) replaces the absolute 1e-6 of
 * the published rule, which assumes time of order 1. */
static double starting_step(qf_chain *c, double t, double span, double fallback)
{
    size_t n1 = c->co.n + 1, len = len2(c);
    double *f0 = stage(c, 0), *y1 = stage(c, WORK_NEW), *f1 = stage(c, 1);
    double *xv = stage(c, WORK_STAGE);
    memcpy(xv, c->x, n1 * sizeof *xv);
    memcpy(xv + n1, c->v, n1 * sizeof *xv);
    double d0 = rms_scaled(c, xv), d1 = rms_scaled(c, f0);
    double h0 = d0 < 1e-5 || d1 < 1e-5 ? fallback : 0.01 * d0 / d1;
    h0 = fmin(h0, span);
    for (size_t e = 0; e < len; e++)
        y1[e] = xv[e] + h0 * f0[e];
    double rates[3];
    derivative(c, t, c->x[0], t + h0, y1, f1, rates);
    for (size_t e = 0; e < len; e++)
        y1[e] = f1[e] - f0[e];
    double d2 = rms_scaled(c, y1) / h0;
    double h1 = d1 <= 1e-15 && d2 <= 1e-15 ? fmax(fallback, h0 * 1e-3)
                                          : pow(0.01 / fmax(d1, d2), 1.0 / 8.0);
    return fmin(100.0 * h0, h1);
}

/* The error norm of the step (see the head of the file) from the stages and the new state;
 * NaN when it is not finite. */
static double error_norm(qf_chain *c, double h)
{
    size_t n1 = c->co.n + 1, first = c->co.first;
    double *k[DOP853_STAGES], e3c[DOP853_STAGES];
    for (int j = 0; j < DOP853_STAGES; j++) {
        k[j] = stage(c, j);
        e3c[j] = dop853_b[j] - dop853_bhh[j];
    }
    const double *ynew = stage(c, WORK_NEW);
    double p5[8] = {0, 0, 0, 0, 0, 0, 0, 0}, p3[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    double e[BLOCK], r[BLOCK];
    for (int half = 0; half < 2; half++) {
        const double *y = half == 0 ? c->x : c->v;
        size_t off = (size_t)half * n1;
        for (size_t p = 0; p < n1; p += BLOCK) {
            size_t m = n1 - p < BLOCK ? n1 - p : BLOCK;
            for (int which = 0; which < 2; which++) {
                block_sum(e, k, which == 0 ? dop853_e5 : e3c, DOP853_STAGES, off + p, m);
                block_scaled_squares(r, e, y + p, ynew + off + p, m, c->cfg.atol, c->cfg.rtol);
                if (p == 0 && first == 1)
                    r[0] = 0.0; /* the prescribed top is not state */
                block_add(which == 0 ? p5 : p3, r, m);
            }
        }
    }
    double s5 = total(p5), s3 = total(p3);
    if (!isfinite(s5) || !isfinite(s3))
        return NAN;
    if (s5 == 0.0 && s3 == 0.0)
        return 0.0;
    return fabs(h) * s5 / sqrt((s5 + 0.01 * s3) * (double)(2 * (n1 - first)));
}

/* One attempt of a step of h from (t, state): the stages and the new state in WORK_NEW and
 * its ledgers in new_ledger. */
static void attempt(qf_chain *c, double t, double h, double *new_ledger)
{
    double *k[DOP853_STAGES], *y = stage(c, WORK_STAGE), x_start = c->x[0];
    for (int j = 0; j < DOP853_STAGES; j++)
        k[j] = stage(c, j);
    for (int i = 1; i < DOP853_STAGES; i++) {
        stage_state(c, y, k, dop853_a[i], i, h);
        derivative(c, t, x_start, t + dop853_c[i] * h, y, k[i], ledger_rates(c, i));
    }
    stage_state(c, stage(c, WORK_NEW), k, dop853_b, DOP853_STAGES, h);
    double led[3] = {c->st.w_in, c->st.w_diss, c->st.tau_int};
    for (int q = 0; q < 3; q++) {
        double sum = 0.0;
        for (int j = 0; j < DOP853_STAGES; j++)
            sum += dop853_b[j] * ledger_rates(c, j)[q];
        new_ledger[q] = led[q] + h * sum;
    }
}

/* Takes the attempted step: the new state and ledgers at t_new, the top prescribed there,
 * and the derivative at the new state as the next step's first stage. */
static void accept(qf_chain *c, double t, double t_new, const double *new_ledger)
{
    size_t n1 = c->co.n + 1;
    const double *ynew = stage(c, WORK_NEW);
    double x_start = c->x[0];
    memcpy(c->x, ynew, n1 * sizeof *c->x);
    memcpy(c->v, ynew + n1, n1 * sizeof *c->v);
    if (c->co.velocity_drive)
        top_at(c, t, x_start, t_new, &c->x[0], &c->v[0]);
    c->st.w_in = new_ledger[0];
    c->st.w_diss = new_ledger[1];
    c->st.tau_int = new_ledger[2];
    derivative_now(c, t_new);
    const double *rates = ledger_rates(c, 0);
    c->p_in = rates[0];
    c->p_diss = rates[1];
    c->tau_top = rates[2];
    c->stats.internal_steps++;
}

qf_status qf_chain_dop853_step(qf_chain *c, double t, double t_end, double fallback,
                               double *t_new)
{
    if (!c->dop_fsal)
        derivative_now(c, t);
    if (!(c->adapt.h > 0))
        c->adapt.h = starting_step(c, t, t_end - t, fallback);
    int rejected = 0;
    for (;;) {
        double span = t_end - t, h = c->adapt.h;
        int lands = h >= span;
        if (lands)
            h = span;
        double min_step = 10.0 * (nextafter(t, INFINITY) - t);
        if (!(h >= min_step))
            return isfinite(c->adapt.error) ? QF_ERR_SOLVER : QF_ERR_UNSTABLE;
        double new_ledger[3];
        attempt(c, t, h, new_ledger);
        double err = error_norm(c, h);
        if (isfinite(err) && isfinite(new_ledger[1]) && isfinite(new_ledger[2]) &&
            err <= 1.0) {
            double factor = err == 0.0 ? MAX_FACTOR
                                       : fmin(MAX_FACTOR, SAFETY * pow(err, ERROR_EXPONENT));
            if (rejected)
                factor = fmin(1.0, factor);
            /* A step cut short to land on t_end says nothing against the step that was to
             * be tried: keep it unless this step's error asks for less. */
            double next = h * factor;
            c->adapt.h = lands && factor >= 1.0 ? fmax(c->adapt.h, next) : next;
            c->adapt.error = err;
            *t_new = lands ? t_end : t + h;
            accept(c, t, *t_new, new_ledger);
            return QF_OK;
        }
        rejected = 1;
        c->stats.rejected_steps++;
        c->adapt.error = err;
        c->adapt.h = h * fmax(MIN_FACTOR, SAFETY * pow(err, ERROR_EXPONENT));
    }
}
