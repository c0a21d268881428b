/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The "dop853" scheme: the explicit Dormand-Prince pair of order 8 with the 5th- and
 * 3rd-order error estimators of DOP853 (chain_dop853_tableau.h), with step-size control,
 * written for the chain: the stage sums and the forces run as vectorisable loops over the
 * sheets (the vector sine of the verlet kernel, multiversioned clones), with no per-step
 * overhead of a general ODE driver.
 *
 * The state is (x, v) of the sheets and the three ledgers; a stage derivative is (V, A): the
 * stage's velocities and accelerations. In the velocity drive the top sheet is prescribed at
 * every stage time from its position at the start of the step.
 *
 * Control (as in Hairer, Norsett & Wanner, section II.4, and scipy's DOP853): error norm
 * err = h |e5|^2 / sqrt(n (|e5|^2 + 0.01 |e3|^2)) of the scaled estimators over the free
 * sheets' x and v, scale atol + rtol max(|y_n|, |y_n+1|) (the squares summed in eight lanes
 * by sheet for x and for v, whatever the tiles below); accepted when err <= 1, the next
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

/* The step runs tile by tile along the chain: a tile of TILE sheets goes through all the
 * stages, the new state, the error estimate and the new state's derivative before the next
 * tile starts, so that its stage derivatives stay in cache (the whole set, 12 arrays of
 * 2(N+1) doubles, does not from a few thousand sheets on, and a pass per stage over memory
 * made the step memory-bound: 1.9 misses of an 8 MB last-level cache per sheet-evaluation at
 * N = 1e5 in a cache simulation, against 0.12 tile by tile). The force is nearest-neighbour:
 * stage j's derivative on a range needs stage j's state one sheet beyond it on each side, and
 * so a tile's stage j derivative is computed over 12 - j extra sheets on each side and its
 * state one sheet further (HALO for the first stage), which the neighbouring tiles compute
 * again with the same operations, so the same bits (2 x 66 extra sheet-evaluations per tile of
 * 12 x TILE; only where a sine argument exceeds the vector sine's range, 8e5 rad, does its
 * libm fallback, taken per call, make the bits depend on the tiles). Only the state, the first
 * stage's accelerations, the new state and its accelerations are arrays of the whole chain. */
#define BLOCK 256
#define TILE 1024 /* a multiple of BLOCK, so that every lane of the sums keeps its sheets */
#define HALO DOP853_STAGES
_Static_assert(TILE % BLOCK == 0 && BLOCK % 8 == 0, "lanes of eight within blocks and tiles");

/* Arrays of the whole chain: the accelerations of the first stage, N+1 each, the current one
 * and the next step's (accept swaps them; the first stage's velocities are the state's), and
 * the new state (dop_xnew, dop_vnew; accept swaps them with the state). */
enum { FIRST_ARRAYS = 2 };
/* Ledger-rate slots: one per stage, the next step's first stage last. */
enum { RATES_NEXT = DOP853_STAGES, RATE_SLOTS };

/* Sheets held by a tile's local arrays: the tile and its halos, at most the chain. */
static size_t span(const qf_chain *c)
{
    size_t n1 = c->co.n + 1;
    return n1 < TILE + 2 * HALO ? n1 : TILE + 2 * HALO;
}
static double *first_stage(const qf_chain *c)
{
    return c->dop_work + (size_t)c->dop_first * (c->co.n + 1);
}
static double *next_first_stage(const qf_chain *c)
{
    return c->dop_work + (size_t)(1 - c->dop_first) * (c->co.n + 1);
}
/* A tile's stage j derivative (V then A, span(c) each), its stage state (X then V) and its
 * interface forces. */
static double *local_stage(const qf_chain *c, int j)
{
    return c->dop_work + FIRST_ARRAYS * (c->co.n + 1) + (size_t)j * 2 * span(c);
}
static double *local_state(const qf_chain *c) { return local_stage(c, DOP853_STAGES); }
static double *local_forces(const qf_chain *c) { return local_stage(c, DOP853_STAGES + 1); }
static double *ledger_rates(const qf_chain *c, int j)
{
    return local_stage(c, DOP853_STAGES + 1) + span(c) + 3 * (size_t)j;
}

qf_status qf_chain_dop853_init(qf_chain *c)
{
    size_t n1 = c->co.n + 1;
    size_t count = FIRST_ARRAYS * n1 + (DOP853_STAGES + 1) * 2 * span(c) + span(c) +
                   3 * RATE_SLOTS;
    c->dop_work = calloc(count, sizeof *c->dop_work);
    c->dop_xnew = calloc(n1, sizeof *c->dop_xnew);
    c->dop_vnew = calloc(n1, sizeof *c->dop_vnew);
    c->adapt.h = 0.0;
    c->adapt.error = 0.0;
    c->dop_fsal = 0;
    c->dop_first = 0;
    return c->dop_work && c->dop_xnew && c->dop_vnew ? QF_OK : QF_ERR_OUT_OF_MEMORY;
}

void qf_chain_dop853_reset(qf_chain *c) { c->dop_fsal = 0; }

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

/* out[e] = base[e] + h acc[e]. */
QF_MULTIVERSIONED
static void block_step(double *restrict out, const double *restrict base,
                       const double *restrict acc, size_t m, double h)
{
    for (size_t e = 0; e < m; e++)
        out[e] = base[e] + h * acc[e];
}

/* One half (positions or velocities) of a stage's state on the local entries [lo, hi):
 * y[e] = base[e] + h sum of coef_j k_j[e], the arrays indexed alike. */
static void stage_half(double *y, const double *base, double *const *k, const double *coef,
                       int count, double h, size_t lo, size_t hi)
{
    double acc[BLOCK];
    for (size_t p = lo; p < hi; p += BLOCK) {
        size_t m = hi - p < BLOCK ? hi - p : BLOCK;
        block_sum(acc, k, coef, count, p, m);
        block_step(y + p, base + p, acc, m, h);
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

/* Where a stage is evaluated: its time t, and the top's position x_start at the step's start
 * t0 (the velocity drive prescribes the top from it). */
typedef struct stage_time {
    double t0, x_start, t;
} stage_time;

/* What a stage gives the ledgers: the top's velocity and interface force (from the piece that
 * holds sheet 0), the last sheet's velocity (from the piece that holds sheet N) and the
 * squared slip rates in eight lanes (summed over the pieces in order). */
typedef struct stage_ledger {
    double v_top, f_top, v_last;
    double slip[8];
} stage_ledger;

/*
 * The derivative (V, A) on the sheets [lo, hi) of the stage state (X, V) (V not copied when
 * kv is NULL: the stage's velocities, the prescribed top's aside, are its V); the local arrays
 * hold sheet p at index p - g0, and X, V must be valid on the sheets lo - 1 ... hi (within
 * 0 ... N). In the velocity drive, when lo = 0, X[0] and V[0] are first set to the prescribed
 * top. The same forces as qf_chain_accelerations_from, written as vector loops.
 */
static void derivative_range(const qf_chain *c, const stage_time *when, double *x, double *v,
                             double *kv, double *ka, double *s, size_t g0, size_t lo,
                             size_t hi, stage_ledger *led)
{
    const chain_coeffs *co = &c->co;
    size_t n = co->n, n1 = n + 1;
    double f0 = co->f0, kk = co->k, alpha = co->alpha;
    if (lo == 0 && co->velocity_drive)
        top_at(c, when->t0, when->x_start, when->t, &x[0], &v[0]);
    size_t s_lo = lo > 0 ? lo - 1 : 0, s_hi = hi < n ? hi : n;
    if (s_hi > s_lo)
        qf_chain_interface_sines(s + (s_lo - g0), x + (s_lo - g0), s_hi - s_lo, f0, kk);
    if (hi == n1)
        s[n - g0] = co->bottom_spring ? f0 * kk * x[n - g0] : f0 * sin(kk * x[n - g0]);
    if (lo == 0) {
        double applied = co->velocity_drive ? 0.0 : qf_chain_applied_stress(c, when->t);
        double f_top = n > 0 ? s[0] + alpha * (v[0] - v[1]) : s[0] + co->alpha1 * v[0];
        ka[0] = co->velocity_drive ? 0.0 : (applied - f_top) * co->inv_m;
        led->f_top = f_top;
        led->v_top = v[0];
    }
    size_t i_lo = lo > 1 ? lo : 1, i_hi = hi < n ? hi : n;
    if (i_hi > i_lo)
        interior_accel(ka, s, v, i_lo - g0, i_hi - g0, alpha, co->inv_m);
    if (hi == n1) {
        size_t q = n - g0;
        if (n > 0)
            ka[q] = ((s[q - 1] + alpha * (v[q - 1] - v[q])) - (s[q] + co->alpha1 * v[q])) *
                    co->inv_m;
        led->v_last = v[q];
    }
    if (kv == NULL)
        return;
    memcpy(kv + (lo - g0), v + (lo - g0), (hi - lo) * sizeof *kv);
    if (lo == 0 && co->velocity_drive)
        kv[0] = 0.0;
}

/* Adds the squared slip rates of the interfaces [lo, min(hi, N)) of the stage velocities v
 * (local: sheet p at p - g0) to the stage's lanes. */
static void add_slip(const qf_chain *c, const double *v, size_t g0, size_t lo, size_t hi,
                     stage_ledger *led)
{
    size_t n = c->co.n, to = hi < n ? hi : n;
    if (to > lo)
        qf_chain_add_squared_slip(led->slip, v, lo - g0, to - g0, n - g0);
}

/* The ledger rates of a stage at time t: input power, dissipated power, top shear stress. */
static void stage_rates(const qf_chain *c, double t, const stage_ledger *led, double *rates)
{
    const chain_coeffs *co = &c->co;
    double tau = co->velocity_drive ? led->f_top : qf_chain_applied_stress(c, t);
    rates[0] = tau * led->v_top;
    rates[1] = co->alpha * total(led->slip) + co->alpha1 * led->v_last * led->v_last;
    rates[2] = tau;
}

/* The accelerations a and the ledger rates of a whole stage (x, v). */
static void derivative(qf_chain *c, const stage_time *when, double *x, double *v, double *a,
                       double *rates)
{
    size_t n1 = c->co.n + 1;
    stage_ledger led = {0};
    derivative_range(c, when, x, v, NULL, a, c->s, 0, 0, n1, &led);
    add_slip(c, v, 0, 0, n1, &led);
    stage_rates(c, when->t, &led, rates);
    c->stats.rhs_evaluations++;
}

/* The first-stage derivative at the current state (time t, top at x[0]), from a copy of the
 * state (the velocity drive sets the copy's top). */
static void derivative_now(qf_chain *c, double t)
{
    size_t n1 = c->co.n + 1;
    memcpy(c->dop_xnew, c->x, n1 * sizeof *c->x);
    memcpy(c->dop_vnew, c->v, n1 * sizeof *c->v);
    stage_time when = {t, c->x[0], t};
    derivative(c, &when, c->dop_xnew, c->dop_vnew, first_stage(c), ledger_rates(c, 0));
    c->dop_fsal = 1;
}

/* RMS over the free sheets of (ax, av) / scale, scale = atol + rtol |y| (y = the state's x
 * and v). */
static double rms_scaled(const qf_chain *c, const double *ax, const double *av)
{
    size_t n1 = c->co.n + 1, first = c->co.first;
    double sum = 0.0;
    for (int half = 0; half < 2; half++) {
        const double *y = half == 0 ? c->x : c->v, *a = half == 0 ? ax : av;
        for (size_t i = first; i < n1; i++) {
            double r = a[i] / (c->cfg.atol + c->cfg.rtol * fabs(y[i]));
            sum += r * r;
        }
    }
    return sqrt(sum / (double)(2 * (n1 - first)));
}

/* The starting step (Hairer, Norsett & Wanner, section II.4): h0 from the sizes of the state
 * and its derivative, then h1 from the second derivative estimated with one explicit Euler
 * step; h = min(100 h0, h1). `fallback` (the model's time scale) replaces the absolute 1e-6 of
 * the published rule, which assumes time of order 1. The derivative's velocities are the
 * state's (the prescribed top is not among the free sheets the norms run over). */
static double starting_step(qf_chain *c, double t, double interval, double fallback)
{
    size_t n1 = c->co.n + 1;
    double *a0 = first_stage(c), *a1 = next_first_stage(c);
    double *x1 = c->dop_xnew, *v1 = c->dop_vnew;
    double d0 = rms_scaled(c, c->x, c->v), d1 = rms_scaled(c, c->v, a0);
    double h0 = d0 < 1e-5 || d1 < 1e-5 ? fallback : 0.01 * d0 / d1;
    h0 = fmin(h0, interval);
    for (size_t i = 0; i < n1; i++) {
        x1[i] = c->x[i] + h0 * c->v[i];
        v1[i] = c->v[i] + h0 * a0[i];
    }
    double rates[3];
    stage_time when = {t, c->x[0], t + h0};
    derivative(c, &when, x1, v1, a1, rates);
    for (size_t i = 0; i < n1; i++) {
        x1[i] = v1[i] - c->v[i];
        v1[i] = a1[i] - a0[i];
    }
    double d2 = rms_scaled(c, x1, v1) / h0;
    double h1 = d1 <= 1e-15 && d2 <= 1e-15 ? fmax(fallback, h0 * 1e-3)
                                          : pow(0.01 / fmax(d1, d2), 1.0 / 8.0);
    return fmin(100.0 * h0, h1);
}

/* The sums of one attempt over the tiles: each stage's ledger values (the next step's first
 * stage last) and the squared scaled error estimates, in eight lanes per estimator (5th and
 * 3rd order) and half (positions and velocities). */
typedef struct attempt_sums {
    stage_ledger stages[RATE_SLOTS];
    double err[2][2][8];
} attempt_sums;

/* Adds a tile's squared scaled error estimates on its sheets [lo, hi) (a multiple of BLOCK
 * from sheet 0, so that the lanes hold the same sheets whatever the tile), from its stage
 * derivatives k (local: sheet p at p - g0, V and A halves) and the new state. */
static void tile_error(const qf_chain *c, double *k[2][DOP853_STAGES], size_t g0,
                       size_t lo, size_t hi, attempt_sums *sums)
{
    double e3c[DOP853_STAGES], e[BLOCK], r[BLOCK];
    for (int j = 0; j < DOP853_STAGES; j++)
        e3c[j] = dop853_b[j] - dop853_bhh[j];
    for (int half = 0; half < 2; half++) {
        const double *y = half == 0 ? c->x : c->v;
        const double *ynew = half == 0 ? c->dop_xnew : c->dop_vnew;
        for (size_t p = lo; p < hi; p += BLOCK) {
            size_t m = hi - p < BLOCK ? hi - p : BLOCK;
            for (int which = 0; which < 2; which++) {
                block_sum(e, k[half], which == 0 ? dop853_e5 : e3c, DOP853_STAGES, p - g0, m);
                block_scaled_squares(r, e, y + p, ynew + p, m, c->cfg.atol, c->cfg.rtol);
                if (p == 0 && c->co.first == 1)
                    r[0] = 0.0; /* the prescribed top is not state */
                block_add(sums->err[which][half], r, m);
            }
        }
    }
}

/* One tile, the sheets [lo, hi), of an attempt of a step of h from (t, state) to t_new: its
 * stages (each over its halo), its part of the new state and of the new state's derivative
 * (the next first stage) and of the error estimates. */
static void attempt_tile(qf_chain *c, double t, double h, double t_new, size_t lo, size_t hi,
                         attempt_sums *sums)
{
    size_t n1 = c->co.n + 1, g0 = lo > HALO ? lo - HALO : 0, sp = span(c);
    double *xnew = c->dop_xnew, *vnew = c->dop_vnew, *next = next_first_stage(c);
    double *k[2][DOP853_STAGES];
    /* the first stage's V is the state's v; in the velocity drive its top entry (0 in V) adds
     * h b v_0 to the stages' and the new state's top positions, which are then replaced by
     * the prescribed top, and the error estimate leaves the top out */
    k[0][0] = c->v + g0;
    k[1][0] = first_stage(c) + g0;
    for (int j = 1; j < DOP853_STAGES; j++) {
        k[0][j] = local_stage(c, j);
        k[1][j] = local_stage(c, j) + sp;
    }
    double *x = local_state(c), *v = local_state(c) + sp, *s = local_forces(c);
    stage_time when = {t, c->x[0], t};
    for (int j = 1; j < DOP853_STAGES; j++) {
        /* the stage's derivative over its halo, HALO - j sheets beyond the tile, and its
         * state one sheet further */
        size_t d = HALO - (size_t)j, a = lo > d ? lo - d : 0, b = hi + d < n1 ? hi + d : n1;
        size_t ya = a > 0 ? a - 1 : 0, yb = b < n1 ? b + 1 : n1;
        stage_half(x, c->x + g0, k[0], dop853_a[j], j, h, ya - g0, yb - g0);
        stage_half(v, c->v + g0, k[1], dop853_a[j], j, h, ya - g0, yb - g0);
        when.t = t + dop853_c[j] * h;
        derivative_range(c, &when, x, v, k[0][j], k[1][j], s, g0, a, b, &sums->stages[j]);
        add_slip(c, v, g0, lo, hi, &sums->stages[j]);
    }
    /* the new state one sheet beyond the tile, its derivative on the tile */
    size_t ya = lo > 0 ? lo - 1 : 0, yb = hi < n1 ? hi + 1 : n1;
    stage_half(xnew + g0, c->x + g0, k[0], dop853_b, DOP853_STAGES, h, ya - g0, yb - g0);
    stage_half(vnew + g0, c->v + g0, k[1], dop853_b, DOP853_STAGES, h, ya - g0, yb - g0);
    tile_error(c, k, g0, lo, hi, sums);
    when.t = t_new;
    derivative_range(c, &when, xnew + g0, vnew + g0, NULL, next + g0, s, g0, lo, hi,
                     &sums->stages[RATES_NEXT]);
    add_slip(c, vnew + g0, g0, lo, hi, &sums->stages[RATES_NEXT]);
}

/* The error norm of the step (see the head of the file) from its sums; NaN when it is not
 * finite. */
static double error_norm(const qf_chain *c, double h, const attempt_sums *sums)
{
    size_t n1 = c->co.n + 1, first = c->co.first;
    double s5 = total(sums->err[0][0]) + total(sums->err[0][1]);
    double s3 = total(sums->err[1][0]) + total(sums->err[1][1]);
    if (!isfinite(s5) || !isfinite(s3))
        return NAN;
    if (s5 == 0.0 && s3 == 0.0)
        return 0.0;
    return fabs(h) * s5 / sqrt((s5 + 0.01 * s3) * (double)(2 * (n1 - first)));
}

/* One attempt of a step of h from (t, state) to t_new: the new state, its derivative and
 * ledger rates (the next first stage), its ledgers in new_ledger; returns the error norm. */
static double attempt(qf_chain *c, double t, double h, double t_new, double *new_ledger)
{
    size_t n1 = c->co.n + 1;
    attempt_sums sums;
    memset(&sums, 0, sizeof sums);
    for (size_t lo = 0; lo < n1; lo += TILE)
        attempt_tile(c, t, h, t_new, lo, n1 - lo < TILE ? n1 : lo + TILE, &sums);
    for (int j = 1; j < DOP853_STAGES; j++)
        stage_rates(c, t + dop853_c[j] * h, &sums.stages[j], ledger_rates(c, j));
    stage_rates(c, t_new, &sums.stages[RATES_NEXT], ledger_rates(c, RATES_NEXT));
    c->stats.rhs_evaluations += DOP853_STAGES; /* 11 stages and the next first one */
    double led[3] = {c->st.w_in, c->st.w_diss, c->st.tau_int};
    for (int q = 0; q < 3; q++) {
        double sum = 0.0;
        for (int j = 0; j < DOP853_STAGES; j++)
            sum += dop853_b[j] * ledger_rates(c, j)[q];
        new_ledger[q] = led[q] + h * sum;
    }
    return error_norm(c, h, &sums);
}

/* Takes the attempted step: the new state and ledgers at t_new, the top prescribed there,
 * and the derivative at the new state as the next step's first stage. */
static void accept(qf_chain *c, double t, double t_new, const double *new_ledger)
{
    double x_start = c->x[0], *x = c->x, *v = c->v;
    c->x = c->dop_xnew;
    c->v = c->dop_vnew;
    c->dop_xnew = x;
    c->dop_vnew = v;
    if (c->co.velocity_drive)
        top_at(c, t, x_start, t_new, &c->x[0], &c->v[0]);
    c->st.w_in = new_ledger[0];
    c->st.w_diss = new_ledger[1];
    c->st.tau_int = new_ledger[2];
    c->dop_first = 1 - c->dop_first;
    memcpy(ledger_rates(c, 0), ledger_rates(c, RATES_NEXT), 3 * sizeof(double));
    c->dop_fsal = 1;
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
        double err = attempt(c, t, h, lands ? t_end : t + h, new_ledger);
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
