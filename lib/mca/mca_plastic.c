/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The radial return of the automata of a domain and the pairs' plastic offsets (mca_plastic.h). */
#include "mca_plastic.h"

#include <stdint.h>

#include "mca_kernels.h"
#include "mca_law.h"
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

/* Pairs per block of broken_trials' screen of the state column (vectorised), so that the
 * blocks without a broken pair skip the check pair by pair. */
#define TRIAL_BLOCK 64

/* Pair k of a run (in, out as the kernel had them) as broken: the stresses of an unlinked
 * contact instead, the normal stress clipped to compression while it touches and no shear,
 * and its terms for the return from those. */
static void broken_trial(const mca_trial_input *in, const mca_trial_output *out, size_t k)
{
    double sn = in->eps[k] < 0 ? mca_law_contact_stress(out->sn[k]) : 0.0, tau = 0.0;
    out->sn[k] = sn;
    out->tau[k] = tau;
    double a = 0.5 * in->r[k] * in->S * sn, c = 0.5 * in->r0[k] * in->S * tau;
    double *term = out->terms + MCA_RING_TERMS * k;
    qf_mca_love_weber_term(a, c, in->nx[k], in->ny[k], &term[0], &term[1], &term[2]);
}

/* Pair switching: the broken pairs of the run [b0, b0 + count) as broken_trial, the blocks of
 * TRIAL_BLOCK pairs without one skipped after a screen. */
static void broken_trials(const qf_mca *m, size_t b0, size_t count, const mca_trial_input *in,
                          const mca_trial_output *out)
{
    const double *unlinked = m->bond.unlinked + b0;
    for (size_t k0 = 0; k0 < count; k0 += TRIAL_BLOCK) {
        size_t k1 = count - k0 < TRIAL_BLOCK ? count : k0 + TRIAL_BLOCK;
        if (!qf_mca_any_unlinked(k1 - k0, unlinked + k0))
            continue; /* none broken: the kernel's trial stresses stand */
        for (size_t k = k0; k < k1; k++)
            if (unlinked[k] != 0)
                broken_trial(in, out, k);
    }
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
                                .terms = bd->ring_terms + MCA_RING_TERMS * slot};
        qf_mca_trial_stresses(cnt, &in, &out);
        if (bd->unlinked && m->scalars.unlinked_pairs) /* none broken: nothing to redo */
            broken_trials(m, b, cnt, &in, &out);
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
        volume += qf_mca_face_volume(
            r[((size_t)bd->inc[QF_MCA_MAX_BONDS * k + (size_t)q] >> 1) & mask], m->coeffs.S);
    return volume;
}

double qf_mca_reference_volume(const qf_mca *m, size_t k)
{
    return qf_mca_automaton_volume(m, m->bond.r0, SIZE_MAX, k);
}

/* Automata per piece of the return: the chunk of the sweep (mca_sweep.c) in one piece. */
#define RETURN_PIECE 1024

int64_t qf_mca_plastic_return_automata(qf_mca *m, size_t lo, size_t hi, double *work)
{
    const mca_bonds *bd = &m->bond;
    int64_t last = -1;
    for (size_t a = lo; a < hi; a += RETURN_PIECE) {
        size_t z = hi - a < RETURN_PIECE ? hi : a + RETURN_PIECE;
        /* The trial stress of each automaton: the Love-Weber average of its pairs as the
         * readout forms it, (r/2) S on the normal and (r0/2) S on the shear traction (the
         * terms qf_mca_plastic_trial left in the ring), over the volume V its contact faces
         * enclose (sum of (r/2) S/2, the bits of qf_mca_automaton_volume), so that the return
         * keeps the pressure at any coordination (docs/mca-plasticity.md). */
        double stress[4 * RETURN_PIECE];
        qf_mca_automaton_stresses(a, z, bd->ring_inc, bd->ring_terms, m->theta,
                                  m->zz_plastic_strain, m->coeffs.lambda, m->coeffs.G, stress);
        size_t returns = qf_mca_elastic_test(z - a, stress, bd->nlinks + a, m->plastic_strain + a,
                                             &m->curve, m->return_scale + a, m->return_mean + a);
        for (size_t k = a; returns && k < z; k++) {
            if (m->return_scale[k] != 0.0)
                continue; /* elastic */
            mca_return ret; /* a NaN comes here and out as NaN */
            double eps_p = m->plastic_strain[k];
            qf_mca_return_stress(&m->curve, m->coeffs.G, eps_p, stress + 4 * (k - a), &ret);
            m->return_scale[k] = ret.scale;
            m->return_mean[k] = ret.mean;
            if (ret.scale != 1.0) /* the ledger: the drop of the out-of-plane energy */
                *work += qf_mca_zz_plastic_work(m->coeffs.G, qf_mca_reference_volume(m, k),
                                                -2.0 * m->coeffs.G * m->zz_plastic_strain[k],
                                                ret.zz_plastic_increment);
            m->plastic_strain[k] = eps_p + ret.plastic_increment;
            m->zz_plastic_strain[k] += ret.zz_plastic_increment;
            last = (int64_t)k;
            returns--;
        }
    }
    return last;
}

/* Pair b0 + k's work w[k] into lane (b0 + k) mod MCA_WORK_LANES, k < count: each lane sums
 * its pairs in pair order whatever the pieces, the lanes side by side (one vector add per
 * MCA_WORK_LANES pairs, the lanes rotated to the piece's first pair). */
static void add_to_lanes(double work[MCA_WORK_LANES], size_t b0, const double *w, size_t count)
{
    double acc[MCA_WORK_LANES];
    for (size_t j = 0; j < MCA_WORK_LANES; j++)
        acc[j] = work[(b0 + j) % MCA_WORK_LANES];
    size_t k = 0;
    for (; k + MCA_WORK_LANES <= count; k += MCA_WORK_LANES)
        for (size_t j = 0; j < MCA_WORK_LANES; j++)
            acc[j] += w[k + j];
    for (size_t j = 0; k + j < count; j++)
        acc[j] += w[k + j];
    for (size_t j = 0; j < MCA_WORK_LANES; j++)
        work[(b0 + j) % MCA_WORK_LANES] = acc[j];
}

/* Pairs per piece of the corrections (their plastic work on the stack). */
#define CORRECTION_PIECE 256

void qf_mca_plastic_correct(qf_mca *m, size_t lo, size_t hi, double work[MCA_WORK_LANES])
{
    mca_bonds *bd = &m->bond;
    /* Pair switching: a broken pair has no plastic flow of its own; a piece without one takes
     * the corrections of switching off (unlinked NULL: the same bits, no state column read). */
    int broken = bd->unlinked && m->scalars.unlinked_pairs;
    size_t b = (size_t)bd->start[lo], end = (size_t)bd->start[hi];
    double w[CORRECTION_PIECE];
    while (b < end) { /* in pieces that do not wrap around the ring */
        size_t slot = b & bd->ring_mask, cnt = bd->ring_mask + 1 - slot;
        cnt = cnt < CORRECTION_PIECE ? cnt : CORRECTION_PIECE;
        cnt = cnt < end - b ? cnt : end - b;
        mca_correction c = {.i = bd->i + b,
                            .j = bd->j + b,
                            .scale = m->return_scale,
                            .mean = m->return_mean,
                            .theta = m->theta,
                            .r0 = bd->r0 + b,
                            .sn = bd->ring_sn + slot,
                            .tau = bd->ring_tau + slot,
                            .unlinked = broken && qf_mca_any_unlinked(cnt, bd->unlinked + b)
                                            ? bd->unlinked + b
                                            : NULL,
                            .G = m->coeffs.G,
                            .hl = 0.5 * m->coeffs.lambda,
                            .S = m->coeffs.S};
        qf_mca_correct_pairs(cnt, &c, bd->eps_p + b, bd->u_p + b, w);
        add_to_lanes(work, b, w, cnt);
        b += cnt;
    }
}
