/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The "verlet" scheme, fused and vectorisable: velocity Verlet for the conservative force with
 * a corrected velocity-dependent kick, which keeps second order although the damping force
 * depends on the velocity (plain velocity Verlet that evaluates the damping at the half-step
 * velocity is only first order):
 *
 *   v_h   = v_n + h/2 a_n                    x_{n+1} = x_n + h v_h
 *   c     = F_cons(x_{n+1}) / m
 *   v*    = v_h + h/2 (c + D(v_h))           (predictor, O(h^2) error)
 *   v_n+1 = v_h + h/2 (c + D(v*))            (corrector, O(h^3) local error)
 *   a_n+1 = c + D(v_n+1)
 *
 * One sine per interface and step (the expensive part), three cheap damping stencils. The
 * ledgers (input work, dissipation, integral of the top stress) use the trapezoid rule,
 * consistent with the scheme's order. Loops are written for the compiler's vectoriser: no
 * calls, no branches in the bodies, restrict pointers; with the vector sine and multiversioned
 * clones (AVX-512, AVX2, baseline) they run as SIMD. The fixed operation order of ISO C mode
 * (no contraction, no reassociation) gives the same bits in every clone.
 */
#include <math.h>
#include <string.h>

#include "chain_internal.h"
#include "chain_simd.h"
#include "core/vector_sin.h"

/* v += h/2 a; x += h v over the free sheets. */
QF_MULTIVERSIONED
static void kick_drift(double *restrict x, double *restrict v, const double *restrict a,
                       size_t count, double h)
{
    double hh = 0.5 * h;
    for (size_t i = 0; i < count; i++) {
        double vh = v[i] + hh * a[i];
        v[i] = vh;
        x[i] += h * vh;
    }
}

/* s_i = f0 sin k(x_i - x_{i+1}) for i < count; returns nonzero if an argument was beyond the
 * accurate range of the vector sine (the caller then recomputes with libm). */
QF_MULTIVERSIONED
static int interface_forces(double *restrict s, const double *restrict x, size_t count,
                            double f0, double k)
{
    int out_of_range = 0;
#if defined(QF_USE_VECTOR_SIN)
    for (size_t i = 0; i < count; i++) {
        double arg = k * (x[i] - x[i + 1]);
        out_of_range |= fabs(arg) >= QF_VSIN_LIMIT;
        s[i] = f0 * qf_vsin(arg);
    }
#else
    out_of_range = 1;
#endif
    return out_of_range;
}

static void interface_forces_libm(double *s, const double *x, size_t count, double f0,
                                  double k)
{
    for (size_t i = 0; i < count; i++)
        s[i] = f0 * sin(k * (x[i] - x[i + 1]));
}

void qf_chain_interface_sines(double *s, const double *x, size_t count, double f0, double k)
{
    if (interface_forces(s, x, count, f0, k))
        interface_forces_libm(s, x, count, f0, k);
}

/* Adds sin^2(half_k (x_i - x_{i+1})), i < count, to eight partial sums (part[i % 8] over the
 * whole groups of eight, part[0] the rest); returns nonzero if an argument was beyond the
 * accurate range of the vector sine (the caller then sums again with libm). */
QF_MULTIVERSIONED
static int half_angle_squares(double *restrict part, const double *restrict x, size_t count,
                              double half_k)
{
    int out_of_range = 0;
#if defined(QF_USE_VECTOR_SIN)
    size_t i = 0;
    for (; i + 8 <= count; i += 8)
        for (size_t j = 0; j < 8; j++) {
            double arg = half_k * (x[i + j] - x[i + j + 1]);
            out_of_range |= fabs(arg) >= QF_VSIN_LIMIT;
            double s = qf_vsin(arg);
            part[j] += s * s;
        }
    for (; i < count; i++) {
        double arg = half_k * (x[i] - x[i + 1]);
        out_of_range |= fabs(arg) >= QF_VSIN_LIMIT;
        double s = qf_vsin(arg);
        part[0] += s * s;
    }
#else
    (void)part;
    (void)x;
    (void)count;
    (void)half_k;
    out_of_range = 1;
#endif
    return out_of_range;
}

static double sum_of_parts(const double *part)
{
    return ((part[0] + part[1]) + (part[2] + part[3])) + ((part[4] + part[5]) + (part[6] + part[7]));
}

/* Eight partial sums of v_i^2 as in half_angle_squares: a reduction the vectoriser can take. */
QF_MULTIVERSIONED
static void add_squares(double *restrict part, const double *restrict v, size_t count)
{
    size_t i = 0;
    for (; i + 8 <= count; i += 8)
        for (size_t j = 0; j < 8; j++)
            part[j] += v[i + j] * v[i + j];
    for (; i < count; i++)
        part[0] += v[i] * v[i];
}

double qf_chain_sum_of_squares(const double *v, size_t count)
{
    double part[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    add_squares(part, v, count);
    return sum_of_parts(part);
}

double qf_chain_interface_energy(const double *x, size_t count, double f0, double k)
{
    double part[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    if (half_angle_squares(part, x, count, 0.5 * k)) {
        memset(part, 0, sizeof part);
        size_t whole = count - count % 8; /* the same grouping as the vector loop */
        for (size_t i = 0; i < count; i++) {
            double s = sin(0.5 * k * (x[i] - x[i + 1]));
            part[i < whole ? i % 8 : 0] += s * s;
        }
    }
    return 2.0 * (f0 / k) * sum_of_parts(part);
}

/* c_n = (s_{n-1} - s_n)/m for sheets lo..hi-1 (interior: both neighbours are sheets). */
QF_MULTIVERSIONED
static void conservative_accel(double *restrict c, const double *restrict s, size_t lo,
                               size_t hi, double inv_m)
{
    for (size_t i = lo; i < hi; i++)
        c[i] = (s[i - 1] - s[i]) * inv_m;
}

/* out_n = base_n + h/2 (c_n + alpha (u_{n-1} - 2 u_n + u_{n+1}) / m) for interior sheets.
 * `base` may be `out` (element-wise update). */
QF_MULTIVERSIONED
static void damped_kick(double *out, const double *base, const double *restrict u,
                        const double *restrict c, size_t lo, size_t hi, double hh,
                        double alpha_over_m)
{
    for (size_t i = lo; i < hi; i++)
        out[i] = base[i] + hh * (c[i] + alpha_over_m * ((u[i - 1] - u[i]) - (u[i] - u[i + 1])));
}

/* a_n = c_n + D(v)_n for interior sheets. */
QF_MULTIVERSIONED
static void final_accel(double *restrict a, const double *restrict v, const double *restrict c,
                        size_t lo, size_t hi, double alpha_over_m)
{
    for (size_t i = lo; i < hi; i++)
        a[i] = c[i] + alpha_over_m * ((v[i - 1] - v[i]) - (v[i] - v[i + 1]));
}

/* Adds (v_i - v_{i+1})^2 for interfaces from <= i < to (from a multiple of 8) to eight
 * fixed partial sums: part[i % 8] for the whole groups of eight below `count`, part[0] for the
 * last count % 8. Called tile by tile in increasing order, it sums in the same order as one
 * call over [0, count). */
QF_MULTIVERSIONED
void qf_chain_add_squared_slip(double *restrict part, const double *restrict v, size_t from,
                               size_t to, size_t count)
{
    double acc[8];
    for (size_t j = 0; j < 8; j++)
        acc[j] = part[j];
    size_t i = from;
    for (; i + 8 <= to; i += 8)
        for (size_t j = 0; j < 8; j++) {
            double dv = v[i + j] - v[i + j + 1];
            acc[j] += dv * dv;
        }
    if (to == count)
        for (; i < count; i++) {
            double dv = v[i] - v[i + 1];
            acc[0] += dv * dv;
        }
    for (size_t j = 0; j < 8; j++)
        part[j] = acc[j];
}

/* Damping acceleration of one boundary sheet n (top free sheet or the last sheet). */
static double damping_at(const chain_coeffs *co, const double *u, size_t n)
{
    double above = n == 0 ? 0.0 : co->alpha * (u[n - 1] - u[n]);
    double below = n == co->n ? co->alpha1 * u[n] : co->alpha * (u[n] - u[n + 1]);
    return (above - below) * co->inv_m;
}

/* Conservative acceleration of one boundary sheet n. */
static double conservative_at(const qf_chain *c, const double *s, size_t n, double t)
{
    double above = n == 0 ? qf_chain_applied_stress(c, t) : s[n - 1];
    return (above - s[n]) * c->co.inv_m;
}

void qf_chain_verlet_prepare(qf_chain *c)
{
    c->tau_top = qf_chain_accelerations(c, c->st.time, c->x, c->v, c->a, &c->p_in, &c->p_diss);
}

/* Sheets per tile: the six arrays of one tile (x, v, a, s, c, vs: 24 KiB) stay in L1. A
 * multiple of 8 (the dissipation sum's groups); overridable so that a test can check that the
 * result does not depend on it. */
#ifndef QF_VERLET_TILE
#define QF_VERLET_TILE 512
#endif

/* [a, b) clipped to [lo, hi); nonzero when not empty. */
static int clip(long a, long b, long lo, long hi, size_t *r0, size_t *r1)
{
    long from = a > lo ? a : lo, to = b < hi ? b : hi;
    *r0 = (size_t)(from > 0 ? from : 0);
    *r1 = (size_t)(to > 0 ? to : 0);
    return from < to;
}

static int holds(long a, long b, size_t i) { return a <= (long)i && (long)i < b; }

/*
 * One step, tiled: the six passes (kick-drift, interface forces, conservative accelerations,
 * predictor, corrector, final accelerations) run tile by tile, each pass lagging the one before
 * it by one sheet, which is all its stencil needs (the dissipation sum lags by 8), so a tile's data is reused from L1 instead of
 * streaming the whole chain six times (at N = 1e5 the arrays are 5.6 MB, beyond L2). Every
 * element gets the same operations in the same order as in the untiled passes: the result does
 * not depend on the tile size. Lags: pass k covers [p - k, q - k) of tile [p, q); a pass reads
 * only neighbours that the passes before it have finished, and the corrector overwrites v[i]
 * only after the predictor has read it (the predictor runs one sheet ahead).
 */
void qf_chain_verlet_step(qf_chain *c, double h)
{
    const chain_coeffs *co = &c->co;
    size_t n = co->n, first = co->first;
    double *x = c->x, *v = c->v, *a = c->a, *s = c->s, *cc = c->c, *vs = c->vs;
    double t1 = c->st.time + h, hh = 0.5 * h;
    double aom = co->alpha * co->inv_m;
    /* Interior sheets have a sheet on both sides; the boundary ones are done one by one. */
    long lo = first > 0 ? (long)first : 1, hi = (long)n, end = (long)n + 1;
    int top_is_boundary = first == 0;
    size_t r0, r1;
    double part[8] = {0, 0, 0, 0, 0, 0, 0, 0}; /* partial sums of the squared slip rates */

    for (long p = 0; p - 8 < end; p += QF_VERLET_TILE) {
        long q = p + QF_VERLET_TILE;
        /* 1. kick and drift (the prescribed top in the velocity drive) */
        if (clip(p, q, (long)first, end, &r0, &r1))
            kick_drift(x + r0, v + r0, a + r0, r1 - r0, h);
        if (co->velocity_drive && holds(p, q, 0))
            qf_chain_set_top(c, t1, &x[0], &v[0]);
        /* 2. interface forces s_i, i < N, and the base interface s_N */
        if (clip(p - 1, q - 1, 0, hi, &r0, &r1) &&
            interface_forces(s + r0, x + r0, r1 - r0, co->f0, co->k))
            interface_forces_libm(s + r0, x + r0, r1 - r0, co->f0, co->k);
        if (holds(p - 1, q - 1, n))
            s[n] = co->bottom_spring ? co->f0 * co->k * x[n] : co->f0 * sin(co->k * x[n]);
        /* 3. conservative accelerations */
        if (clip(p - 2, q - 2, lo, hi, &r0, &r1))
            conservative_accel(cc, s, r0, r1, co->inv_m);
        if (top_is_boundary && holds(p - 2, q - 2, 0))
            cc[0] = conservative_at(c, s, 0, t1);
        if (((long)n >= lo || !top_is_boundary) && holds(p - 2, q - 2, n))
            cc[n] = conservative_at(c, s, n, t1);
        /* 4. predictor v* */
        if (holds(p - 3, q - 3, 0))
            vs[0] = v[0];
        if (clip(p - 3, q - 3, lo, hi, &r0, &r1))
            damped_kick(vs, v, v, cc, r0, r1, hh, aom);
        if (top_is_boundary && holds(p - 3, q - 3, 0))
            vs[0] = v[0] + hh * (cc[0] + damping_at(co, v, 0));
        if (n != 0 && holds(p - 3, q - 3, n))
            vs[n] = v[n] + hh * (cc[n] + damping_at(co, v, n));
        /* 5. corrected velocities (element-wise in place: reads v[i] and v*) */
        if (clip(p - 4, q - 4, lo, hi, &r0, &r1))
            damped_kick(v, v, vs, cc, r0, r1, hh, aom);
        if (top_is_boundary && holds(p - 4, q - 4, 0))
            v[0] = v[0] + hh * (cc[0] + damping_at(co, vs, 0));
        if (n != 0 && holds(p - 4, q - 4, n))
            v[n] = v[n] + hh * (cc[n] + damping_at(co, vs, n));
        /* 6. accelerations at the new state */
        if (clip(p - 5, q - 5, lo, hi, &r0, &r1))
            final_accel(a, v, cc, r0, r1, aom);
        if (top_is_boundary && holds(p - 5, q - 5, 0))
            a[0] = cc[0] + damping_at(co, v, 0);
        if (n != 0 && holds(p - 5, q - 5, n))
            a[n] = cc[n] + damping_at(co, v, n);
        /* 7. dissipation: interfaces whose two sheets are final (8 behind keeps groups of
         * eight aligned) */
        if (clip(p - 8, q - 8, 0, hi, &r0, &r1))
            qf_chain_add_squared_slip(part, v, r0, r1, n);
    }

    double slip2 = ((part[0] + part[1]) + (part[2] + part[3])) +
                   ((part[4] + part[5]) + (part[6] + part[7]));
    double p_diss = co->alpha * slip2 + co->alpha1 * v[n] * v[n];
    double tau_top = co->velocity_drive ? s[0] + co->alpha * (v[0] - v[1])
                                        : qf_chain_applied_stress(c, t1);
    double p_in = tau_top * v[0];
    c->st.w_in += hh * (c->p_in + p_in);
    c->st.w_diss += hh * (c->p_diss + p_diss);
    c->st.tau_int += hh * (c->tau_top + tau_top);
    c->p_in = p_in;
    c->p_diss = p_diss;
    c->tau_top = tau_top;
}
