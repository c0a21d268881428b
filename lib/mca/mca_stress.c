/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the observers compute from the pair state: the pair stresses, the homogenised
 * (Love-Weber) stress of every automaton and the energies (the pair law: mca_law.h). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "mca_law.h"
#include "mca_plastic.h"
#include "mca_stress.h"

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

static void add_stress(double *s, const mca_contact *p, double scale)
{
    add_stress_of(s, p->nx, p->ny, p->r, p->r0, p->sn, p->tau, scale);
}

/* 1 when pair b of the linked list has broken (pair switching). */
static int broken(const mca_bonds *bd, size_t b) { return bd->unlinked && bd->unlinked[b] != 0; }

double qf_mca_bond_sn(const qf_mca *m, size_t b)
{
    double G2 = 2.0 * m->coeffs.G, hl = 0.5 * m->coeffs.lambda;
    const mca_bonds *bd = &m->bond;
    double ti = m->theta[bd->i[b]], tj = m->theta[bd->j[b]];
    double sn = bd->eps_p ? mca_law_plastic_normal_stress(G2, hl, bd->eps[b], bd->eps_p[b], ti, tj)
                          : mca_law_normal_stress(G2, hl, bd->eps[b], ti, tj);
    if (broken(bd, b)) /* the law of an unlinked contact (mca_switch.h) */
        return bd->eps[b] < 0 ? mca_law_contact_stress(sn) : 0.0;
    return sn;
}

double qf_mca_bond_tau(const qf_mca *m, size_t b)
{
    double G2 = 2.0 * m->coeffs.G;
    const mca_bonds *bd = &m->bond;
    if (broken(bd, b))
        return 0.0; /* no elastic shear (the viscous traction is not stored) */
    if (bd->u_p)
        return mca_law_plastic_shear_stress(G2, bd->ut[b], bd->u_p[b], bd->r0[b]);
    return mca_law_shear_stress(G2, bd->ut[b], bd->r0[b]);
}

/* The elastic parts of pair b's strain and u_t (the totals without plasticity). */
static double elastic_strain(const mca_bonds *bd, size_t b)
{
    return bd->eps_p ? bd->eps[b] - bd->eps_p[b] : bd->eps[b];
}
static double elastic_shear_displacement(const mca_bonds *bd, size_t b)
{
    return bd->u_p ? bd->ut[b] - bd->u_p[b] : bd->ut[b];
}

/* The energy V G eps_p,zz^2 of the out-of-plane elastic strain -eps_p,zz that plane strain
 * locks into a yielded automaton, V its reference volume (mca_plastic.h). */
static double zz_energy(const qf_mca *m)
{
    double w = 0.0;
    for (size_t k = 0; m->zz_plastic_strain && k < m->n; k++) {
        double z = m->zz_plastic_strain[k];
        w += qf_mca_reference_volume(m, k) * m->coeffs.G * z * z;
    }
    return w;
}

static void add_bond_stress(double *s, const qf_mca *m, size_t b, double scale)
{
    const mca_bonds *bd = &m->bond;
    add_stress_of(s, bd->nx[b], bd->ny[b], bd->r[b], bd->r0[b], qf_mca_bond_sn(m, b),
                  qf_mca_bond_tau(m, b), scale);
}

void qf_mca_all_stresses(const qf_mca *m, double *s)
{
    double scale = m->coeffs.S / ((sqrt(3.0) / 2.0) * m->coeffs.d * m->coeffs.d * m->coeffs.tz);
    memset(s, 0, 3 * m->n * sizeof *s);
    /* The contribution is the same at both ends (n -> -n, t -> -t). */
    for (size_t b = 0; b < m->nbonds; b++) {
        add_bond_stress(s + 3 * (size_t)m->bond.i[b], m, b, scale);
        add_bond_stress(s + 3 * (size_t)m->bond.j[b], m, b, scale);
    }
    for (size_t c = 0; c < m->contacts.count; c++) {
        if (!m->contacts.list[c].active)
            continue;
        add_stress(s + 3 * (size_t)m->contacts.list[c].i, &m->contacts.list[c], scale);
        add_stress(s + 3 * (size_t)m->contacts.list[c].j, &m->contacts.list[c], scale);
    }
}

double qf_mca_elastic_energy(const qf_mca *m)
{
    const mca_coeffs *coeffs = &m->coeffs;
    double sr0 = coeffs->S * coeffs->d, w = 0.0;
    const mca_bonds *bd = &m->bond;
    for (size_t b = 0; b < m->nbonds; b++) {
        if (broken(bd, b)) { /* as an unlinked contact: its normal term while it touches */
            if (bd->eps[b] < 0)
                w += mca_law_pair_energy(coeffs->G, sr0, elastic_strain(bd, b));
            continue;
        }
        w += mca_law_pair_energy(coeffs->G, sr0, elastic_strain(bd, b)) +
             mca_law_shear_energy(coeffs->G, coeffs->S, elastic_shear_displacement(bd, b),
                                  bd->r0[b]);
    }
    const mca_pair_history *history = m->contacts.history;
    for (size_t c = 0; c < m->contacts.count; c++) {
        const mca_contact *p = &m->contacts.list[c];
        if (!history) {
            if (p->active)
                w += mca_law_pair_energy(coeffs->G, sr0, p->eps);
            continue;
        }
        /* Pair switching: as a linked pair while welded, else its normal term while it
         * touches, from its elastic strain (as the broken pairs above) */
        const mca_pair_history *h = &history[c];
        if (h->linked)
            w += mca_law_pair_energy(coeffs->G, sr0, p->eps - h->eps_p) +
                 mca_law_shear_energy(coeffs->G, coeffs->S, h->ut - h->u_p, p->r0);
        else if (p->eps < 0)
            w += mca_law_pair_energy(coeffs->G, sr0, p->eps - h->eps_p);
    }
    for (size_t i = 0; i < m->n; i++)
        w += mca_law_volumetric_energy(coeffs->lambda, sr0, (double)m->ncount[i], m->theta[i]);
    return w + zz_energy(m);
}

double qf_mca_kinetic_energy(const qf_mca *m)
{
    double k = 0.0;
    for (size_t i = 0; i < m->n; i++) {
        if (m->kind[i] != MCA_FREE)
            continue;
        k += 0.5 * m->coeffs.m * (m->vx[i] * m->vx[i] + m->vy[i] * m->vy[i]);
        if (m->coeffs.rotation)
            k += 0.5 * m->coeffs.J * m->omega[i] * m->omega[i];
    }
    if (m->coeffs.friction)
        k += 0.5 * m->top_mass * m->scalars.top_vy * m->scalars.top_vy;
    return k;
}
