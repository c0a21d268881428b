/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The radial return of the automata of a domain and the pairs' plastic offsets (mca_plastic.h). */
#include "mca_plastic.h"

#include <stdint.h>

#include "mca_plastic_kernels.h"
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

void qf_mca_plastic_trial(qf_mca *m, size_t lo, size_t hi, int stored)
{
    mca_bonds *bd = &m->bond;
    pair_values v = values_of(m, stored);
    size_t b = (size_t)bd->start[lo], end = (size_t)bd->start[hi];
    while (b < end) { /* in pieces that do not wrap around the ring */
        size_t slot = b & bd->ring_mask, cnt = bd->ring_mask + 1 - slot;
        if (cnt > end - b)
            cnt = end - b;
        size_t at = b & v.mask;
        mca_trial_input in = {.i = bd->i + b,
                              .j = bd->j + b,
                              .theta = m->theta,
                              .r0 = bd->r0 + b,
                              .eps = v.eps + at,
                              .ut = v.ut + at,
                              .r = v.r + at,
                              .nx = bd->nx + b,
                              .ny = bd->ny + b,
                              .eps_p = bd->eps_p + b,
                              .u_p = bd->u_p + b,
                              .G2 = 2.0 * m->coeffs.G,
                              .hl = 0.5 * m->coeffs.lambda,
                              .S = m->coeffs.S};
        mca_trial_output out = {.sn = bd->ring_sn + slot,
                                .tau = bd->ring_tau + slot,
                                .lw_xx = bd->ring_lw_xx + slot,
                                .lw_yy = bd->ring_lw_yy + slot,
                                .lw_xy = bd->ring_lw_xy + slot,
                                .volume = bd->ring_volume + slot};
        qf_mca_trial_stresses(cnt, &in, &out);
        b += cnt;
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

/* The trial stress (sxx, syy, sxy, szz) of automaton k with linked pairs: the Love-Weber
 * average of its pairs as the readout forms it, (r/2) S on the normal and (r0/2) S on the
 * shear traction (the terms qf_mca_plastic_trial left in the ring), over the volume V its
 * contact faces enclose (sum of (r/2) S/2, the bits of qf_mca_automaton_volume), so that the
 * return keeps the pressure at any coordination (docs/mca-plasticity.md), and
 * sigma_zz = lambda theta - 2G eps_p,zz. */
static void trial_stress(const qf_mca *m, size_t k, double stress[4])
{
    const mca_bonds *bd = &m->bond;
    const int32_t *entry = bd->ring_inc + QF_MCA_MAX_BONDS * k;
    double volume = 0.0, xx = 0.0, yy = 0.0, xy = 0.0;
    for (int q = 0; q < QF_MCA_MAX_BONDS; q++) { /* in incidence order; padding slots +0 */
        size_t slot = (size_t)(entry[q] >> 1);
        volume += bd->ring_volume[slot];
        xx += bd->ring_lw_xx[slot];
        yy += bd->ring_lw_yy[slot];
        xy += bd->ring_lw_xy[slot];
    }
    double per_volume = 1.0 / volume;
    stress[0] = xx * per_volume;
    stress[1] = yy * per_volume;
    stress[2] = xy * per_volume;
    stress[3] = qf_mca_zz_stress(m, k);
}

int64_t qf_mca_plastic_return_automata(qf_mca *m, size_t lo, size_t hi)
{
    const mca_bonds *bd = &m->bond;
    int64_t last = -1;
    for (size_t k = lo; k < hi; k++) {
        m->return_scale[k] = 1.0;
        m->return_mean[k] = 0.0;
        if (bd->nlinks[k] == 0)
            continue; /* nothing to average: elastic */
        double s[4];
        trial_stress(m, k, s);
        /* The elastic test of qf_mca_return_stress first, inline: most automata pass it. */
        double eps_p = m->plastic_strain[k];
        if (qf_mca_von_mises_of(s[0], s[1], s[2], s[3]) <= qf_mca_hardening_stress(&m->curve,
                                                                                   eps_p)) {
            m->return_mean[k] = (s[0] + s[1] + s[3]) / 3.0;
            continue;
        }
        mca_return ret; /* a NaN comes here and out as NaN */
        qf_mca_return_stress(&m->curve, m->coeffs.G, eps_p, s, &ret);
        m->return_scale[k] = ret.scale;
        m->return_mean[k] = ret.mean;
        m->plastic_strain[k] = eps_p + ret.plastic_increment;
        m->zz_plastic_strain[k] += ret.zz_plastic_increment;
        last = (int64_t)k;
    }
    return last;
}

void qf_mca_plastic_correct(qf_mca *m, size_t lo, size_t hi)
{
    mca_bonds *bd = &m->bond;
    size_t b = (size_t)bd->start[lo], end = (size_t)bd->start[hi];
    while (b < end) {
        size_t slot = b & bd->ring_mask, cnt = bd->ring_mask + 1 - slot;
        if (cnt > end - b)
            cnt = end - b;
        qf_mca_correct_pairs(cnt, bd->i + b, bd->j + b, m->return_scale, m->return_mean,
                             bd->r0 + b, bd->ring_sn + slot, bd->ring_tau + slot, bd->eps_p + b,
                             bd->u_p + b, m->coeffs.G);
        b += cnt;
    }
}
