/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The radial return of the automata of a domain and the pairs' plastic offsets (mca_plastic.h). */
#include "mca_plastic.h"

#include <stdint.h>

#include "mca_law.h"
#include "mca_return.h"

/* Where the step left pair b's strain, u_t and distance. */
typedef struct pair_values {
    const double *eps, *ut, *r;
    size_t mask; /* slot of pair b: b & mask (the ring), or b itself (stored: mask all ones) */
} pair_values;

static pair_values values_of(const qf_mca *m, int stored)
{
    const mca_bonds *bd = &m->bond;
    if (stored)
        return (pair_values){bd->eps, bd->ut, bd->r, SIZE_MAX};
    return (pair_values){bd->ring_eps, bd->ring_ut, bd->ring_r, bd->ring_mask};
}

/* The trial stresses of every linked pair from the total law with its offsets (mca_law.h),
 * into trial_sn and trial_tau: each is read by both ends and by the correction. */
static void trial_stresses(qf_mca *m, const pair_values *v)
{
    const mca_bonds *bd = &m->bond;
    double G2 = 2.0 * m->coeffs.G, hl = 0.5 * m->coeffs.lambda;
    for (size_t b = 0; b < m->nbonds; b++) {
        size_t s = b & v->mask;
        m->trial_sn[b] = mca_law_plastic_normal_stress(G2, hl, v->eps[s], bd->eps_p[b],
                                                       m->theta[bd->i[b]], m->theta[bd->j[b]]);
        m->trial_tau[b] = mca_law_plastic_shear_stress(G2, v->ut[s], bd->u_p[b], bd->r0[b]);
        if (bd->unlinked && bd->unlinked[b] != 0) { /* broken: an unlinked contact's stress */
            m->trial_sn[b] = v->eps[s] < 0 ? mca_law_contact_stress(m->trial_sn[b]) : 0.0;
            m->trial_tau[b] = 0.0;
        }
    }
}

double qf_mca_zz_stress(const qf_mca *m, size_t k)
{
    double zz = m->zz_plastic_strain ? m->zz_plastic_strain[k] : 0.0;
    return m->coeffs.lambda * m->theta[k] - 2.0 * m->coeffs.G * zz;
}

double qf_mca_automaton_volume(const qf_mca *m, const double *r, size_t mask, size_t k)
{
    const mca_bonds *bd = &m->bond;
    double volume = 0.0;
    for (int q = 0; q < bd->nlinks[k]; q++)
        volume += 0.25 * r[((size_t)bd->inc[QF_MCA_MAX_BONDS * k + (size_t)q] >> 1) & mask] *
                  m->coeffs.S;
    return volume;
}

double qf_mca_reference_volume(const qf_mca *m, size_t k)
{
    return qf_mca_automaton_volume(m, m->bond.r0, SIZE_MAX, k);
}

/* The return of automaton k: its pairs as it sees them (normal towards the neighbour; the
 * shear stress is the same at both ends), weighted as the Love-Weber average of the stress
 * readout, (r/2) S/V for the normal and (r0/2) S/V for the shear traction, over the volume V
 * its contact faces enclose (sum of (r/2) S/2), so that the return keeps the pressure at any
 * coordination (docs/mca-plasticity.md). */
static void return_automaton(qf_mca *m, const pair_values *v, size_t k)
{
    const mca_bonds *bd = &m->bond;
    const mca_coeffs *coeffs = &m->coeffs;
    size_t count = (size_t)bd->nlinks[k];
    m->return_scale[k] = 1.0;
    m->return_mean[k] = 0.0;
    if (count == 0)
        return;
    mca_pair_end ends[QF_MCA_MAX_BONDS];
    for (size_t q = 0; q < count; q++) {
        int32_t e = bd->inc[QF_MCA_MAX_BONDS * k + q];
        size_t b = (size_t)e >> 1;
        double sign = e & 1 ? -1.0 : 1.0, r = v->r[b & v->mask];
        mca_pair_end *end = &ends[q];
        end->nx = sign * bd->nx[b];
        end->ny = sign * bd->ny[b];
        end->normal_weight = 0.5 * r * coeffs->S;
        end->shear_weight = 0.5 * bd->r0[b] * coeffs->S;
        end->sn = m->trial_sn[b];
        end->tau = m->trial_tau[b];
    }
    double per_volume = 1.0 / qf_mca_automaton_volume(m, v->r, v->mask, k);
    for (size_t q = 0; q < count; q++) {
        ends[q].normal_weight *= per_volume;
        ends[q].shear_weight *= per_volume;
    }
    mca_return ret;
    qf_mca_radial_return(&m->curve, coeffs->G, m->plastic_strain[k], qf_mca_zz_stress(m, k),
                         count, ends, &ret);
    m->return_scale[k] = ret.scale;
    m->return_mean[k] = ret.mean;
    if (ret.scale != 1.0) /* the ledger: the drop of the out-of-plane energy (mca_return.h) */
        m->scalars.ledger.plastic += qf_mca_zz_plastic_work(
            coeffs->G, qf_mca_reference_volume(m, k), -2.0 * coeffs->G * m->zz_plastic_strain[k],
            ret.zz_plastic_increment);
    m->plastic_strain[k] += ret.plastic_increment;
    m->zz_plastic_strain[k] += ret.zz_plastic_increment;
}

void qf_mca_plastic_return(qf_mca *m, int stored)
{
    pair_values v = values_of(m, stored);
    trial_stresses(m, &v);
    for (size_t k = 0; k < m->n; k++)
        return_automaton(m, &v, k);
    mca_bonds *bd = &m->bond;
    double G = m->coeffs.G, hl = 0.5 * m->coeffs.lambda, work = 0.0;
    for (size_t b = 0; b < m->nbonds; b++) {
        size_t i = (size_t)bd->i[b], j = (size_t)bd->j[b];
        mca_return at_i = {.scale = m->return_scale[i], .mean = m->return_mean[i]};
        mca_return at_j = {.scale = m->return_scale[j], .mean = m->return_mean[j]};
        if (at_i.scale == 1.0 && at_j.scale == 1.0)
            continue; /* both ends elastic (a NaN is corrected: it stays NaN) */
        if (bd->unlinked && bd->unlinked[b] != 0)
            continue; /* broken: no plastic flow of its own (pair switching) */
        double d_eps, d_u;
        qf_mca_pair_plastic_offsets(qf_mca_pair_yielding_end(&at_i, &at_j), G, bd->r0[b],
                                    m->trial_sn[b], m->trial_tau[b], &d_eps, &d_u);
        bd->eps_p[b] += d_eps;
        bd->u_p[b] += d_u;
        /* The ledger: the drop of the pair's stored energy (mca_return.h). */
        double sn_elastic = m->trial_sn[b] - hl * (m->theta[i] + m->theta[j]);
        work += qf_mca_pair_plastic_work(G, m->coeffs.S, bd->r0[b], sn_elastic, m->trial_tau[b],
                                         d_eps, d_u);
    }
    m->scalars.ledger.plastic += work;
}
