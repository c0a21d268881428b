/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Pair kinematics and the elastic many-body pair law (physics.md §1.3, §1.4, §1.7; the shear
 * factor deviates from §1.3, see docs/mca.md):
 *   eps_ij  = (r - r0)/r0,  theta_i = (2/N_i) sum_j eps_ij over linked and touching pairs,
 *   sigma_n = 2G eps_ij + lambda (theta_i + theta_j)/2,
 *   tau     = 2G u_t / r0,  u_t = r0 [phi_ij - (theta_i + theta_j - theta_0)/2],
 * phi_ij the rotation of the bond since linking: du_t/dt = (r0/r) v_t with
 * v_t = (V_j - V_i).t - (r/2)(w_i + w_j). The tangential force is S tau r0/r, the torques
 * (r0/2) S tau, so that the law is the exact gradient of
 *   W = S r0 [G sum eps^2 + sum_i lambda N_i theta_i^2 / 8] + sum G S u_t^2 / r0
 * (energy conserving: check M5; the literal increment 2G v_t dt/r0 is not, docs/mca.md),
 * and whose Love-Weber average is sigma = 2G eps + lambda tr(eps) I exactly (check M1).
 * Unlinked pairs in contact: the same normal stress, clipped to compression, and with
 * viscous_forces the force eta (S/r) (v_cj - v_ci) of the contact-point velocities.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "mca_internal.h"

#define QF_MULTIVERSIONED QF_MCA_MULTIVERSIONED

/* Minimum image without the division and the rounding in the common case: for |d| < l/4,
 * d/l rounds to (signed) zero and d - l*nearbyint(d/l) is d itself (d is never -0: it is a
 * difference of positions), so the result has the same bits as qf_mca_min_image. */
static inline double min_image(double d, double l)
{
    double w = d - l * nearbyint(d / l); /* computed anyway: a select, no branch */
    return fabs(d) < 0.25 * l ? d : w;
}

/* v where ok is 1, +0 where it is 0: a bit mask, which GCC vectorises where a conditional
 * expression over a possibly trapping value (-ftrapping-math) stays a branch. */
static inline double keep_if(double v, int ok)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    u &= (uint64_t)0 - (uint64_t)ok;
    memcpy(&v, &u, sizeof v);
    return v;
}

/* Geometry of contact p at the current positions. */
static inline void geometry(const qf_mca *m, mca_pair *p)
{
    double dx = min_image(m->x[p->j] - m->x[p->i], m->sc.lx);
    double dy = m->y[p->j] - m->y[p->i];
    if (m->co.periodic_y)
        dy = min_image(dy, m->sc.ly);
    double r = sqrt(dx * dx + dy * dy);
    p->r = r;
    p->nx = dx / r;
    p->ny = dy / r;
    p->eps = (r - p->r0) / p->r0;
}

/* Linked pairs per block of the kinematics pass: the old normals of a block are kept (in
 * L1) for the rare pairs that need atan2. */
#define BOND_BLOCK 256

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
 */
QF_MULTIVERSIONED
static size_t bond_kinematics(size_t count, const int32_t *restrict bi,
                              const int32_t *restrict bj, const double *restrict x,
                              const double *restrict y, const double *restrict th,
                              const double *restrict r0, const double *restrict th0,
                              double *restrict phi, double *restrict ut, double *restrict nx,
                              double *restrict ny, double *restrict rr, double *restrict eps,
                              const double *restrict ox, const double *restrict oy, double lx,
                              double ly, int rot)
{
    size_t slow = 0;
    for (size_t b = 0; b < count; b++) {
        size_t i = (size_t)bi[b], j = (size_t)bj[b];
        double dx = x[j] - x[i], dy = y[j] - y[i];
        dx = dx - lx * nearbyint(dx / lx);
        dy = dy - ly * nearbyint(dy / ly);
        double r = sqrt(dx * dx + dy * dy);
        double n_x = dx / r, n_y = dy / r;
        double o_x = ox[b], o_y = oy[b];
        double cross = o_x * n_y - o_y * n_x, dot = o_x * n_x + o_y * n_y;
        int ok = (dot > 0) & (fabs(cross) < 1e-3 * dot);
        double t = cross / dot, t2 = t * t;
        double turn = t * (1.0 - t2 * (1.0 / 3.0 - t2 * 0.2));
        double p = phi[b] + keep_if(turn, ok); /* phi is never -0: + 0 keeps its bits */
        slow += (size_t)!ok;
        phi[b] = p;
        double spin = keep_if(th[i] + th[j] - th0[b], rot);
        ut[b] = r0[b] * (p - 0.5 * spin);
        rr[b] = r;
        nx[b] = n_x;
        ny[b] = n_y;
        eps[b] = (r - r0[b]) / r0[b];
    }
    return slow;
}

/* The pairs of a block that turned too far for the series: phi advanced with atan2. */
static void bond_turn_fixup(qf_mca *m, size_t b0, size_t count, const double *ox,
                            const double *oy)
{
    mca_bonds *bd = &m->bond;
    for (size_t k = 0; k < count; k++) {
        size_t b = b0 + k;
        double cross = ox[k] * bd->ny[b] - oy[k] * bd->nx[b];
        double dot = ox[k] * bd->nx[b] + oy[k] * bd->ny[b];
        if (dot > 0 && fabs(cross) < 1e-3 * dot)
            continue;
        bd->phi[b] += atan2(cross, dot);
        size_t i = (size_t)bd->i[b], j = (size_t)bd->j[b];
        double spin = m->co.rotation ? m->th[i] + m->th[j] - bd->th0[b] : 0.0;
        bd->ut[b] = bd->r0[b] * (bd->phi[b] - 0.5 * spin);
    }
}

/* Stresses of the linked pairs and their forces on the i end and torques (both ends). */
QF_MULTIVERSIONED
static void bond_forces(size_t count, const int32_t *restrict bi, const int32_t *restrict bj,
                        const double *restrict theta, const double *restrict r0,
                        const double *restrict eps, const double *restrict ut,
                        const double *restrict rr, const double *restrict nx,
                        const double *restrict ny, double *restrict fx, double *restrict fy, double *restrict tq,
                        double G2, double hl, double S)
{
    for (size_t b = 0; b < count; b++) {
        size_t i = (size_t)bi[b], j = (size_t)bj[b];
        double s_n = G2 * eps[b] + hl * (theta[i] + theta[j]);
        double t = G2 * ut[b] / r0[b];
        /* F on i = S (sigma_n n + tau (r0/r) t), t = (-n_y, n_x); torque (r0/2) tau S on
         * both ends. */
        double ft = t * r0[b] / rr[b];
        double f_x = S * (s_n * nx[b] - ft * ny[b]), f_y = S * (s_n * ny[b] + ft * nx[b]);
        fx[2 * b] = f_x;
        fx[2 * b + 1] = -f_x;
        fy[2 * b] = f_y;
        fy[2 * b + 1] = -f_y;
        tq[b] = 0.5 * r0[b] * t * S;
    }
}

/* Per automaton: the sum of the strains of its linked pairs, in pair order (the padding
 * slots add +0), and their number. */
QF_MULTIVERSIONED
static void bond_strain_sums(size_t n, const int32_t *restrict inc, const int32_t *restrict nl,
                             const double *restrict eps, double *restrict esum,
                             int32_t *restrict ncount)
{
    for (size_t k = 0; k < n; k++) {
        const int32_t *s = inc + QF_MCA_MAX_BONDS * k;
        double acc = 0.0;
        for (int q = 0; q < QF_MCA_MAX_BONDS; q++)
            acc += eps[s[q] >> 1];
        esum[k] = acc;
        ncount[k] = nl[k];
    }
}

/* Per automaton: the forces and torques of its linked pairs, added in pair order (the same
 * terms in the same order as the scatter fx[i] += f, fx[j] -= f over the pairs: x - f and
 * x + (-f) are the same number; bfx holds f and -f, indexed by the incidence entry). */
QF_MULTIVERSIONED
static void bond_gather_forces(size_t n, const int32_t *restrict inc, const double *restrict bfx,
                               const double *restrict bfy, const double *restrict btq,
                               double *restrict fx, double *restrict fy, double *restrict tq,
                               int rot)
{
    for (size_t k = 0; k < n; k++) {
        const int32_t *s = inc + QF_MCA_MAX_BONDS * k;
        double ax = 0.0, ay = 0.0, at = 0.0;
        for (int q = 0; q < QF_MCA_MAX_BONDS; q++) {
            int32_t e = s[q];
            ax += bfx[e];
            ay += bfy[e];
            at += btq[e >> 1];
        }
        fx[k] = ax;
        fy[k] = ay;
        tq[k] = keep_if(at, rot);
    }
}

static inline void add_strain(qf_mca *m, const mca_pair *p)
{
    m->esum[p->i] += p->eps;
    m->esum[p->j] += p->eps;
    m->ncount[p->i]++;
    m->ncount[p->j]++;
}

static void finish_stresses(qf_mca *m);

/* 1 when some |eps| exceeds limit or is NaN. */
QF_MULTIVERSIONED
static int strain_beyond(size_t count, const double *restrict eps, double limit)
{
    int any = 0;
    for (size_t b = 0; b < count; b++)
        any |= !(fabs(eps[b]) <= limit);
    return any;
}

/* theta_i = (2/N_i) sum eps, 0 without pairs. */
QF_MULTIVERSIONED
static void volumetric_strains(size_t n, const double *restrict esum,
                               const int32_t *restrict ncount, double *restrict theta)
{
    for (size_t i = 0; i < n; i++)
        theta[i] = keep_if(2.0 * esum[i] / (double)ncount[i], ncount[i] != 0);
}

/* The strain sums of the automata: linked pairs, then active contacts (the order of the
 * original scatter over bonds then contacts). */
static void strain_sums(qf_mca *m)
{
    mca_bonds *bd = &m->bond;
    bond_strain_sums(m->n, bd->inc, bd->nlinks, bd->eps, m->esum, m->ncount);
    size_t active = 0;
    for (size_t c = 0; c < m->ncontacts; c++) {
        if (m->contacts[c].active) {
            active++;
            add_strain(m, &m->contacts[c]);
        }
    }
    m->active_contacts = active;
}

void qf_mca_forces(qf_mca *m)
{
    mca_bonds *bd = &m->bond;
    double ox[BOND_BLOCK], oy[BOND_BLOCK];
    for (size_t b0 = 0; b0 < m->nbonds; b0 += BOND_BLOCK) {
        size_t cnt = m->nbonds - b0 < BOND_BLOCK ? m->nbonds - b0 : BOND_BLOCK;
        memcpy(ox, bd->nx + b0, cnt * sizeof *ox);
        memcpy(oy, bd->ny + b0, cnt * sizeof *oy);
        size_t slow = bond_kinematics(cnt, bd->i + b0, bd->j + b0, m->x, m->y, m->th,
                                      bd->r0 + b0, bd->th0 + b0, bd->phi + b0, bd->ut + b0,
                                      bd->nx + b0, bd->ny + b0, bd->r + b0, bd->eps + b0, ox,
                                      oy, m->sc.lx, m->co.periodic_y ? m->sc.ly : DBL_MAX,
                                      m->co.rotation != 0);
        if (slow)
            bond_turn_fixup(m, b0, cnt, ox, oy);
    }
    for (size_t c = 0; c < m->ncontacts; c++) {
        mca_pair *p = &m->contacts[c];
        geometry(m, p);
        p->active = p->r < p->r0;
    }
    strain_sums(m);
    finish_stresses(m);
}

static inline void apply(qf_mca *m, const mca_pair *p, double fx, double fy, double torque)
{
    size_t i = (size_t)p->i, j = (size_t)p->j;
    m->fx[i] += fx;
    m->fy[i] += fy;
    m->fx[j] -= fx;
    m->fy[j] -= fy;
    if (m->co.rotation) {
        m->tq[i] += torque;
        m->tq[j] += torque;
    }
}

void qf_mca_pair_stresses(qf_mca *m)
{
    strain_sums(m);
    finish_stresses(m);
}

/* theta from the strain sums, then pair stresses, forces and torques. */
static void finish_stresses(qf_mca *m)
{
    const mca_coeffs *co = &m->co;
    mca_bonds *bd = &m->bond;
    size_t n = m->n;
    volumetric_strains(n, m->esum, m->ncount, m->theta);
    double G2 = 2.0 * co->G, hl = 0.5 * co->lambda, S = co->S;
    /* The largest strain and its pair only matter beyond the blow-up strain: a vectorised
     * screen first, the ordered search (first pair of the largest |eps|, NaN counting as
     * largest) only then. */
    double worst = 0.0;
    int32_t worst_i = -1;
    if (strain_beyond(m->nbonds, bd->eps, QF_MCA_BLOWUP_STRAIN)) {
        for (size_t b = 0; b < m->nbonds; b++) {
            if (!(fabs(bd->eps[b]) <= worst)) { /* NaN counts as worst */
                worst = fabs(bd->eps[b]);
                worst_i = bd->i[b];
            }
        }
    }
    m->worst_strain = worst;
    m->worst_pair_i = worst_i;
    bond_forces(m->nbonds, bd->i, bd->j, m->theta, bd->r0, bd->eps, bd->ut, bd->r, bd->nx,
                bd->ny, bd->fx, bd->fy, bd->tq, G2, hl, S);
    bond_gather_forces(m->n, bd->inc, bd->fx, bd->fy, bd->tq, m->fx, m->fy, m->tq,
                       m->co.rotation != 0);
    for (size_t c = 0; c < m->ncontacts; c++) {
        mca_pair *p = &m->contacts[c];
        if (!p->active) {
            p->sn = p->tau = 0.0;
            continue;
        }
        double sn = G2 * p->eps + hl * (m->theta[p->i] + m->theta[p->j]);
        p->sn = sn < 0 ? sn : 0.0;
        double fx = S * p->sn * p->nx, fy = S * p->sn * p->ny, torque = 0.0;
        p->tau = 0.0;
        if (co->viscous) {
            size_t i = (size_t)p->i, j = (size_t)p->j;
            double wx = m->vx[j] - m->vx[i], wy = m->vy[j] - m->vy[i];
            if (co->rotation) {
                double w = 0.5 * p->r * (m->om[i] + m->om[j]);
                wx += w * p->ny; /* - w t */
                wy -= w * p->nx;
            }
            double c_ = co->eta * S / p->r;
            double vfx = c_ * wx, vfy = c_ * wy;
            fx += vfx;
            fy += vfy;
            double ft = -vfx * p->ny + vfy * p->nx;
            p->tau = ft / S; /* the tangential viscous traction, reported as the pair's tau */
            torque = 0.5 * p->r * ft;
        }
        apply(m, p, fx, fy, torque);
    }
}

static void add_stress_of(double *s, double nx, double ny, double r, double r0, double sn,
                          double tau, double scale)
{
    /* Love-Weber: branch (r/2) n times the pair force S (sigma_n n + tau (r0/r) t), i.e.
     * S [(r/2) sigma_n n n + (r0/2) tau (n t + t n)/2]. */
    double tx = -ny, ty = nx;
    double a = scale * 0.5 * r, b = scale * 0.5 * r0;
    s[0] += a * sn * nx * nx + b * tau * nx * tx;
    s[1] += a * sn * ny * ny + b * tau * ny * ty;
    s[2] += a * sn * nx * ny + b * 0.5 * tau * (nx * ty + tx * ny);
}

static void add_stress(double *s, const mca_pair *p, double scale)
{
    add_stress_of(s, p->nx, p->ny, p->r, p->r0, p->sn, p->tau, scale);
}

double qf_mca_bond_sn(const qf_mca *m, size_t b)
{
    double G2 = 2.0 * m->co.G, hl = 0.5 * m->co.lambda;
    const mca_bonds *bd = &m->bond;
    return G2 * bd->eps[b] + hl * (m->theta[bd->i[b]] + m->theta[bd->j[b]]);
}

double qf_mca_bond_tau(const qf_mca *m, size_t b)
{
    double G2 = 2.0 * m->co.G;
    return G2 * m->bond.ut[b] / m->bond.r0[b];
}

static void add_bond_stress(double *s, const qf_mca *m, size_t b, double scale)
{
    const mca_bonds *bd = &m->bond;
    add_stress_of(s, bd->nx[b], bd->ny[b], bd->r[b], bd->r0[b], qf_mca_bond_sn(m, b),
                  qf_mca_bond_tau(m, b), scale);
}

void qf_mca_all_stresses(const qf_mca *m, double *s)
{
    double scale = m->co.S / ((sqrt(3.0) / 2.0) * m->co.d * m->co.d * m->co.tz);
    memset(s, 0, 3 * m->n * sizeof *s);
    /* The contribution is the same at both ends (n -> -n, t -> -t). */
    for (size_t b = 0; b < m->nbonds; b++) {
        add_bond_stress(s + 3 * (size_t)m->bond.i[b], m, b, scale);
        add_bond_stress(s + 3 * (size_t)m->bond.j[b], m, b, scale);
    }
    for (size_t c = 0; c < m->ncontacts; c++) {
        if (!m->contacts[c].active)
            continue;
        add_stress(s + 3 * (size_t)m->contacts[c].i, &m->contacts[c], scale);
        add_stress(s + 3 * (size_t)m->contacts[c].j, &m->contacts[c], scale);
    }
}

double qf_mca_elastic_energy(const qf_mca *m)
{
    const mca_coeffs *co = &m->co;
    double sr0 = co->S * co->d, w = 0.0;
    const mca_bonds *bd = &m->bond;
    for (size_t b = 0; b < m->nbonds; b++)
        w += sr0 * co->G * bd->eps[b] * bd->eps[b] +
             co->G * co->S * bd->ut[b] * bd->ut[b] / bd->r0[b];
    for (size_t c = 0; c < m->ncontacts; c++)
        if (m->contacts[c].active)
            w += sr0 * co->G * m->contacts[c].eps * m->contacts[c].eps;
    for (size_t i = 0; i < m->n; i++)
        w += sr0 * co->lambda * (double)m->ncount[i] * m->theta[i] * m->theta[i] / 8.0;
    return w;
}

double qf_mca_kinetic_energy(const qf_mca *m)
{
    double k = 0.0;
    for (size_t i = 0; i < m->n; i++) {
        if (m->kind[i] != MCA_FREE)
            continue;
        k += 0.5 * m->co.m * (m->vx[i] * m->vx[i] + m->vy[i] * m->vy[i]);
        if (m->co.rotation)
            k += 0.5 * m->co.J * m->om[i] * m->om[i];
    }
    if (m->co.friction)
        k += 0.5 * m->top_mass * m->sc.top_vy * m->sc.top_vy;
    return k;
}
