/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The vectorised loops of the step: pair kinematics and the linked pairs' forces by the pair
 * law of mca_law.h, the gathers onto the automata, the kicks and the screens. phi_ij, the
 * rotation of a bond since linking, follows du_t/dt = (r0/r) v_t with
 * v_t = (V_j - V_i).t - (r/2)(w_i + w_j): the total u_t is then the exact potential of the
 * shear force (energy conserving: check M5; the literal increment 2G v_t dt/r0 is not,
 * docs/physics-mca.md §3), and the law's Love-Weber average is sigma = 2G eps + lambda tr(eps) I
 * exactly (check M1).
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "mca_kernels.h"
#include "mca_law.h"

#define QF_MULTIVERSIONED QF_MCA_MULTIVERSIONED

/*
 * Kinematics of linked pairs [0, count) of the block starting at the given arrays: geometry,
 * eps, the rotation phi advanced from the old normal and u_t. A bond turns by far less than
 * 1e-3 rad per step, where atan(x) = x (1 - x^2/3 + x^4/5) is exact to below half an ulp
 * (next term x^7/7) and several times cheaper than atan2; pairs outside that range keep phi
 * and are counted; ox, oy hold the old normals (saved by the caller for bond_turn_fixup).
 * The minimum image is taken in y too, with ly = DBL_MAX when y is not periodic: then
 * nearbyint(dy/ly) = 0 and dy is unchanged for every finite dy. Branch-free for
 * the vectoriser (gathers of the positions; sqrt and division are correctly rounded in
 * every clone, ISO C mode forbids contraction, so all clones give the same bits).
 * The kernel takes its block and frame as structs and runs this loop, which takes the arrays
 * as restrict parameters: GCC vectorises the loop only then (restrict on pointers read from a
 * struct is not used; the loop then costs half as many instructions again per step).
 */
QF_MULTIVERSIONED
static size_t bond_kinematics(size_t count, const int32_t *restrict bi, const int32_t *restrict bj,
                              const double *restrict x, const double *restrict y,
                              const double *restrict angle, const double *restrict r0,
                              const double *restrict th0, double *restrict phi, double *restrict ut,
                              double *restrict nx, double *restrict ny, double *restrict dist,
                              double *restrict eps, const double *restrict ox,
                              const double *restrict oy, double lx, double ly, int rot)
{
    size_t slow = 0;
    for (size_t b = 0; b < count; b++) {
        size_t i = (size_t)bi[b], j = (size_t)bj[b];
        double dx, dy, r = pair_separation(x, y, i, j, lx, ly, &dx, &dy);
        double n_x = dx / r, n_y = dy / r;
        double o_x = ox[b], o_y = oy[b];
        double cross = o_x * n_y - o_y * n_x, dot = o_x * n_x + o_y * n_y;
        int ok = (dot > 0) & (fabs(cross) < 1e-3 * dot);
        double t = cross / dot, t2 = t * t;
        double turn = t * (1.0 - t2 * (1.0 / 3.0 - t2 * 0.2));
        double p = phi[b] + keep_if(turn, ok); /* phi is never -0: + 0 keeps its bits */
        slow += (size_t)!ok;
        phi[b] = p;
        double spin = keep_if(angle[i] + angle[j] - th0[b], rot);
        ut[b] = mca_law_shear_displacement(r0[b], p, spin);
        dist[b] = r;
        nx[b] = n_x;
        ny[b] = n_y;
        eps[b] = mca_law_strain(r, r0[b]);
    }
    return slow;
}

size_t qf_mca_bond_kinematics(const mca_bond_block *block, const mca_frame *frame)
{
    const mca_bond_block *b = block;
    const mca_frame *f = frame;
    return bond_kinematics(b->count, b->i, b->j, f->x, f->y, f->angle, b->r0, b->th0, b->phi, b->ut,
                           b->nx, b->ny, b->r, b->eps, b->old_nx, b->old_ny, f->lx, f->ly,
                           f->rotation);
}

/* r, eps and u_t of linked pairs [0, count) from the positions and the stored rotations: the
 * expressions of bond_kinematics, hence its bits. */
QF_MULTIVERSIONED
static void bond_measure(size_t count, const int32_t *restrict bi, const int32_t *restrict bj,
                         const double *restrict x, const double *restrict y,
                         const double *restrict angle, const double *restrict r0,
                         const double *restrict th0, const double *restrict phi,
                         double *restrict ut, double *restrict dist, double *restrict eps,
                         double lx, double ly, int rot)
{
    for (size_t b = 0; b < count; b++) {
        size_t i = (size_t)bi[b], j = (size_t)bj[b];
        double dx, dy, r = pair_separation(x, y, i, j, lx, ly, &dx, &dy);
        double spin = keep_if(angle[i] + angle[j] - th0[b], rot);
        ut[b] = mca_law_shear_displacement(r0[b], phi[b], spin);
        dist[b] = r;
        eps[b] = mca_law_strain(r, r0[b]);
    }
}

void qf_mca_bond_measure(const mca_bond_block *block, const mca_frame *frame)
{
    const mca_bond_block *b = block;
    const mca_frame *f = frame;
    bond_measure(b->count, b->i, b->j, f->x, f->y, f->angle, b->r0, b->th0, b->phi, b->ut, b->r,
                 b->eps, f->lx, f->ly, f->rotation);
}

/* The force of pair b from its stresses into the ring's entries (f on the i end, -f on j). */
static inline void store_bond_force(size_t b, double S, double s_n, double t, double r0,
                                    double dist, double nx, double ny, double *restrict fx,
                                    double *restrict fy, double *restrict torque)
{
    double f_x, f_y, moment;
    mca_law_bond_force(S, s_n, t, r0, dist, nx, ny, &f_x, &f_y, &moment);
    fx[2 * b] = f_x;
    fx[2 * b + 1] = -f_x;
    fy[2 * b] = f_y;
    fy[2 * b + 1] = -f_y;
    torque[b] = moment;
}

/* Stresses of the linked pairs and their forces on the i end and torques (both ends). */
QF_MULTIVERSIONED
void qf_mca_bond_forces(size_t count, const int32_t *restrict bi, const int32_t *restrict bj,
                        const double *restrict theta, const double *restrict r0,
                        const double *restrict eps, const double *restrict ut,
                        const double *restrict dist, const double *restrict nx,
                        const double *restrict ny, double *restrict fx, double *restrict fy,
                        double *restrict torque, double G2, double hl, double S)
{
    for (size_t b = 0; b < count; b++) {
        size_t i = (size_t)bi[b], j = (size_t)bj[b];
        double s_n = mca_law_normal_stress(G2, hl, eps[b], theta[i], theta[j]);
        double t = mca_law_shear_stress(G2, ut[b], r0[b]);
        store_bond_force(b, S, s_n, t, r0[b], dist[b], nx[b], ny[b], fx, fy, torque);
    }
}

/* The same with the pairs' plastic offsets (plasticity). */
QF_MULTIVERSIONED
void qf_mca_bond_plastic_forces(size_t count, const int32_t *restrict bi,
                                const int32_t *restrict bj, const double *restrict theta,
                                const double *restrict r0, const double *restrict eps,
                                const double *restrict ut, const double *restrict eps_p,
                                const double *restrict u_p, const double *restrict dist,
                                const double *restrict nx, const double *restrict ny,
                                double *restrict fx, double *restrict fy,
                                double *restrict torque, double G2, double hl, double S)
{
    for (size_t b = 0; b < count; b++) {
        size_t i = (size_t)bi[b], j = (size_t)bj[b];
        double s_n = mca_law_plastic_normal_stress(G2, hl, eps[b], eps_p[b], theta[i], theta[j]);
        double t = mca_law_plastic_shear_stress(G2, ut[b], u_p[b], r0[b]);
        store_bond_force(b, S, s_n, t, r0[b], dist[b], nx[b], ny[b], fx, fy, torque);
    }
}

/* Per automaton k of [lo, hi): the sum of the strains of its linked pairs in pair order (the
 * padding slots add +0) into esum[k - lo], and their number. */
QF_MULTIVERSIONED
void qf_mca_bond_strain_sums(size_t lo, size_t hi, const int32_t *restrict inc,
                             const int32_t *restrict nl, const double *restrict eps,
                             double *restrict esum, int32_t *restrict ncount)
{
    for (size_t k = lo; k < hi; k++) {
        const int32_t *s = inc + QF_MCA_MAX_BONDS * k;
        double acc = 0.0;
        for (int q = 0; q < QF_MCA_MAX_BONDS; q++)
            acc += eps[s[q] >> 1];
        esum[k - lo] = acc;
        ncount[k] = nl[k];
    }
}

/* Per automaton k of [lo, hi): the forces and torques of its linked pairs, added in pair
 * order (the same terms in the same order as the scatter fx[i] += f, fx[j] -= f over the
 * pairs: x - f and x + (-f) are the same number; the ring holds f and -f, ring_inc the ring entry
 * of each incidence slot, the padding slots an entry that holds +0). */
QF_MULTIVERSIONED
void qf_mca_bond_gather_forces(size_t lo, size_t hi, const int32_t *restrict ring_inc,
                               const double *restrict bfx, const double *restrict bfy,
                               const double *restrict bond_torque, double *restrict fx,
                               double *restrict fy, double *restrict torque, int rot)
{
    for (size_t k = lo; k < hi; k++) {
        const int32_t *s = ring_inc + QF_MCA_MAX_BONDS * k;
        double ax = 0.0, ay = 0.0, at = 0.0;
        for (int q = 0; q < QF_MCA_MAX_BONDS; q++) {
            int32_t e = s[q];
            ax += bfx[e];
            ay += bfy[e];
            at += bond_torque[e >> 1];
        }
        fx[k] = ax;
        fy[k] = ay;
        torque[k] = keep_if(at, rot);
    }
}

/* 1 when some |eps| exceeds limit or is NaN. */
QF_MULTIVERSIONED
int qf_mca_strain_beyond(size_t count, const double *restrict eps, double limit)
{
    int any = 0;
    for (size_t b = 0; b < count; b++)
        any |= !(fabs(eps[b]) <= limit);
    return any;
}

/* 0 when every pair of [0, count) is linked: the screen that lets the plastic stages and the
 * volumetric strains skip the per-pair state checks of pair switching where no pair is
 * broken. The state column holds 0 (linked) or 1 (unlinked), so the OR of its bit patterns
 * is 0 when all are linked: one vector OR per four pairs, no compare. A -0 (linked, as a
 * checkpoint may hold it) answers 1, which only sends its block through the checks. */
QF_MULTIVERSIONED
int qf_mca_any_unlinked(size_t count, const double *restrict unlinked)
{
    uint64_t bits = 0;
    for (size_t b = 0; b < count; b++) {
        uint64_t state;
        memcpy(&state, unlinked + b, sizeof state);
        bits |= state;
    }
    return bits != 0;
}

/* theta_k = (2/N_k) sum eps for k in [lo, hi), 0 without pairs. */
QF_MULTIVERSIONED
void qf_mca_volumetric_strains(size_t lo, size_t hi, const double *restrict esum,
                               const int32_t *restrict ncount, double *restrict theta)
{
    for (size_t k = lo; k < hi; k++)
        theta[k] = keep_if(2.0 * esum[k - lo] / (double)ncount[k], ncount[k] != 0);
}

/* The closing half kick of the free automata [lo, hi). */
QF_MULTIVERSIONED
void qf_mca_kick(size_t lo, size_t hi, double *restrict v, const double *restrict f, double hm)
{
    for (size_t i = lo; i < hi; i++)
        v[i] += hm * f[i];
}

/* The opening half kick and drift of the free automata [lo, hi) (velocity Verlet). */
QF_MULTIVERSIONED
void qf_mca_kick_drift(size_t lo, size_t hi, double *restrict x, double *restrict v,
                       const double *restrict f, double hm, double h)
{
    for (size_t i = lo; i < hi; i++) {
        v[i] += hm * f[i];
        x[i] += h * v[i];
    }
}

/* The bits of a double >= 0 (or NaN) as an unsigned integer: for such values the integer
 * order is the numerical order (NaN above +inf), and integer maxima vectorise where
 * floating-point ones do not without -ffast-math. */
static inline uint64_t order_bits(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return u;
}

static inline double from_bits(uint64_t u)
{
    double v;
    memcpy(&v, &u, sizeof v);
    return v;
}

QF_MULTIVERSIONED
void qf_mca_drift_extent(size_t lo, size_t hi, const double *restrict x, const double *restrict y,
                         const double *restrict vx, const double *restrict vy,
                         const double *restrict fx, const double *restrict fy, double hm, double h,
                         const double *restrict xr, const double *restrict yr, double *moved2,
                         double *stride2)
{
    uint64_t mv = order_bits(*moved2), st = order_bits(*stride2);
    for (size_t i = lo; i < hi; i++) {
        /* The positions kick_drift will give: the same expressions, the same bits. */
        double px = x[i] + h * (vx[i] + hm * fx[i]), py = y[i] + h * (vy[i] + hm * fy[i]);
        double ax = px - xr[i], ay = py - yr[i], sx = px - x[i], sy = py - y[i];
        uint64_t a = order_bits(ax * ax + ay * ay), s = order_bits(sx * sx + sy * sy);
        mv = a > mv ? a : mv;
        st = s > st ? s : st;
    }
    *moved2 = from_bits(mv);
    *stride2 = from_bits(st);
}

/* A signed integer in the numerical order of finite doubles (negative ones have their
 * magnitude bits flipped), and back. */
static inline int64_t signed_order(double v)
{
    int64_t i;
    memcpy(&i, &v, sizeof i);
    return i ^ (int64_t)((uint64_t)(i >> 63) >> 1);
}

static inline double from_signed_order(int64_t i)
{
    i ^= (int64_t)((uint64_t)(i >> 63) >> 1);
    double v;
    memcpy(&v, &i, sizeof v);
    return v;
}

QF_MULTIVERSIONED
double qf_mca_max(size_t lo, size_t hi, const double *restrict v)
{
    int64_t top = signed_order(-HUGE_VAL);
    for (size_t i = lo; i < hi; i++) {
        int64_t k = signed_order(v[i]);
        top = k > top ? k : top;
    }
    return from_signed_order(top);
}

/* Branch-free (vectorised) screen of the automata [lo, hi) for the tests of check_state in
 * mca.c (isfinite(s) is |s| <= DBL_MAX); check_state then finds which and why. */
QF_MULTIVERSIONED
int qf_mca_screen(size_t lo, size_t hi, const double *restrict x, const double *restrict y,
                  const double *restrict vx, const double *restrict vy,
                  const double *restrict angle, const double *restrict omega, double vmax,
                  double wmax, double ylo, double yhi, int friction)
{
    int bad = 0;
    for (size_t i = lo; i < hi; i++) {
        double s = x[i] + y[i] + vx[i] + vy[i] + angle[i] + omega[i];
        bad |= !(fabs(s) <= DBL_MAX);
        bad |= !(fabs(vx[i]) <= vmax) | !(fabs(vy[i]) <= vmax) | !(fabs(omega[i]) <= wmax);
        bad |= friction & ((y[i] < ylo) | (y[i] > yhi));
    }
    return bad;
}
