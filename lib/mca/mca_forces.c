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
#include <math.h>
#include <string.h>

#include "mca_internal.h"

/* Minimum image without the division and the rounding call in the common case: for
 * |d| < l/4, d/l rounds to (signed) zero and d - l*nearbyint(d/l) is d itself, so the result
 * has the same bits as qf_mca_min_image (which handles the rest). */
static inline double min_image(double d, double l)
{
    return fabs(d) < 0.25 * l ? d : qf_mca_min_image(d, l);
}

/* Geometry of pair p at the current positions. */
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

/* Angle from the old to the new normal. Per step a bond turns by far less than 1e-3 rad,
 * where atan(x) = x (1 - x^2/3 + x^4/5) is exact to below half an ulp (next term x^7/7):
 * the series is several times cheaper than atan2. */
static inline double turn_angle(double ox, double oy, double nx, double ny)
{
    double cross = ox * ny - oy * nx, dot = ox * nx + oy * ny;
    if (dot > 0 && fabs(cross) < 1e-3 * dot) {
        double x = cross / dot, x2 = x * x;
        return x * (1.0 - x2 * (1.0 / 3.0 - x2 * 0.2));
    }
    return atan2(cross, dot);
}

static void clear_sums(qf_mca *m)
{
    memset(m->esum, 0, m->n * sizeof *m->esum);
    memset(m->ncount, 0, m->n * sizeof *m->ncount);
}

static inline void add_strain(qf_mca *m, const mca_pair *p)
{
    m->esum[p->i] += p->eps;
    m->esum[p->j] += p->eps;
    m->ncount[p->i]++;
    m->ncount[p->j]++;
}

static void finish_stresses(qf_mca *m);

/* One pass over the pairs for the kinematics and the strain sums (the sums get the same
 * terms in the same order as in qf_mca_pair_stresses: bonds, then active contacts), then
 * the stresses and forces. */
void qf_mca_forces(qf_mca *m)
{
    int rot = m->co.rotation;
    clear_sums(m);
    for (size_t b = 0; b < m->nbonds; b++) {
        mca_pair *p = &m->bonds[b];
        double ox = p->nx, oy = p->ny;
        geometry(m, p);
        /* The bond's rotation since the last evaluation, summed: a continuous angle. */
        p->phi += turn_angle(ox, oy, p->nx, p->ny);
        double spin = rot ? m->th[p->i] + m->th[p->j] - p->th0 : 0.0;
        p->ut = p->r0 * (p->phi - 0.5 * spin);
        add_strain(m, p);
    }
    size_t active = 0;
    for (size_t c = 0; c < m->ncontacts; c++) {
        mca_pair *p = &m->contacts[c];
        geometry(m, p);
        p->active = p->r < p->r0;
        if (p->active) {
            active++;
            add_strain(m, p);
        }
    }
    m->active_contacts = active;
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
    clear_sums(m);
    for (size_t b = 0; b < m->nbonds; b++)
        add_strain(m, &m->bonds[b]);
    size_t active = 0;
    for (size_t c = 0; c < m->ncontacts; c++) {
        if (m->contacts[c].active) {
            active++;
            add_strain(m, &m->contacts[c]);
        }
    }
    m->active_contacts = active;
    finish_stresses(m);
}

/* theta from the strain sums, then pair stresses, forces and torques. */
static void finish_stresses(qf_mca *m)
{
    const mca_coeffs *co = &m->co;
    size_t n = m->n;
    memset(m->fx, 0, n * sizeof *m->fx);
    memset(m->fy, 0, n * sizeof *m->fy);
    memset(m->tq, 0, n * sizeof *m->tq);
    for (size_t i = 0; i < n; i++)
        m->theta[i] = m->ncount[i] ? 2.0 * m->esum[i] / (double)m->ncount[i] : 0.0;
    double G2 = 2.0 * co->G, hl = 0.5 * co->lambda, S = co->S;
    double worst = 0.0;
    int32_t worst_i = -1;
    for (size_t b = 0; b < m->nbonds; b++) {
        mca_pair *p = &m->bonds[b];
        if (!(fabs(p->eps) <= worst)) { /* NaN counts as worst */
            worst = fabs(p->eps);
            worst_i = p->i;
        }
        p->sn = G2 * p->eps + hl * (m->theta[p->i] + m->theta[p->j]);
        p->tau = G2 * p->ut / p->r0;
        /* F on i = S (sigma_n n + tau (r0/r) t), t = (-n_y, n_x); torque (r0/2) tau S on
         * both ends. */
        double ft = p->tau * p->r0 / p->r;
        double fx = S * (p->sn * p->nx - ft * p->ny);
        double fy = S * (p->sn * p->ny + ft * p->nx);
        apply(m, p, fx, fy, 0.5 * p->r0 * p->tau * S);
    }
    m->worst_strain = worst;
    m->worst_pair_i = worst_i;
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

static void add_stress(double *s, const mca_pair *p, double scale)
{
    /* Love-Weber: branch (r/2) n times the pair force S (sigma_n n + tau (r0/r) t), i.e.
     * S [(r/2) sigma_n n n + (r0/2) tau (n t + t n)/2]. */
    double nx = p->nx, ny = p->ny, tx = -ny, ty = nx;
    double a = scale * 0.5 * p->r, b = scale * 0.5 * p->r0;
    s[0] += a * p->sn * nx * nx + b * p->tau * nx * tx;
    s[1] += a * p->sn * ny * ny + b * p->tau * ny * ty;
    s[2] += a * p->sn * nx * ny + b * 0.5 * p->tau * (nx * ty + tx * ny);
}

void qf_mca_all_stresses(const qf_mca *m, double *s)
{
    double scale = m->co.S / ((sqrt(3.0) / 2.0) * m->co.d * m->co.d * m->co.tz);
    memset(s, 0, 3 * m->n * sizeof *s);
    /* The contribution is the same at both ends (n -> -n, t -> -t). */
    for (size_t b = 0; b < m->nbonds; b++) {
        add_stress(s + 3 * (size_t)m->bonds[b].i, &m->bonds[b], scale);
        add_stress(s + 3 * (size_t)m->bonds[b].j, &m->bonds[b], scale);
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
    for (size_t b = 0; b < m->nbonds; b++) {
        const mca_pair *p = &m->bonds[b];
        w += sr0 * co->G * p->eps * p->eps + co->G * co->S * p->ut * p->ut / p->r0;
    }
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
