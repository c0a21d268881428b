/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The vectorised loops of the plastic stages of the step (mca_plastic_kernels.h). Branch-free
 * for the vectoriser: the selects are bit masks over values computed anyway (choose). The
 * corrections are those of qf_mca_pair_yielding_end and qf_mca_pair_plastic_offsets
 * (mca_return.h), with the same operations in the same order.
 */
#include "mca_plastic_kernels.h"

#include <string.h>

#include "mca_kernels.h"
#include "mca_law.h"
#include "mca_return.h"

#define QF_MULTIVERSIONED QF_MCA_MULTIVERSIONED

/* The four terms of a pair for the return (mca_pairs.h) as one vector of the compiler's
 * vector extension (GCC, Clang): its + is four IEEE additions, one per element. */
typedef double mca_terms __attribute__((vector_size(MCA_RING_TERMS * sizeof(double))));

/* a where c is 1, b where it is 0, bit for bit. */
static inline double choose(double a, double b, int c)
{
    uint64_t ua, ub, m = (uint64_t)0 - (uint64_t)(c != 0);
    memcpy(&ua, &a, sizeof ua);
    memcpy(&ub, &b, sizeof ub);
    ua = (ua & m) | (ub & ~m);
    memcpy(&a, &ua, sizeof a);
    return a;
}

/* The loop of qf_mca_trial_stresses with its inputs as restrict arrays (GCC vectorises it only
 * then, as bond_kinematics in mca_kernels.c). */
QF_MULTIVERSIONED
static void trial_stresses(size_t count, const int32_t *restrict bi, const int32_t *restrict bj,
                           const double *restrict theta, const double *restrict r0,
                           const double *restrict eps, const double *restrict ut,
                           const double *restrict dist, const double *restrict nx,
                           const double *restrict ny, const double *restrict eps_p,
                           const double *restrict u_p, double *restrict sn,
                           double *restrict tau, double *restrict terms, double G2, double hl,
                           double S)
{
    for (size_t b = 0; b < count; b++) {
        double s_n = mca_law_plastic_normal_stress(G2, hl, eps[b], eps_p[b], theta[bi[b]],
                                                   theta[bj[b]]);
        double t = mca_law_plastic_shear_stress(G2, ut[b], u_p[b], r0[b]);
        sn[b] = s_n;
        tau[b] = t;
        /* The Love-Weber term of the pair times the volume of either end (the same at both:
         * n n and n t are even in n) and its share of that volume (qf_mca_automaton_volume's
         * term). */
        double a = 0.5 * dist[b] * S * s_n, c = 0.5 * r0[b] * S * t;
        double *term = terms + MCA_RING_TERMS * b;
        qf_mca_love_weber_term(a, c, nx[b], ny[b], &term[0], &term[1], &term[2]);
        term[3] = qf_mca_face_volume(dist[b], S);
    }
}

void qf_mca_trial_stresses(size_t count, const mca_trial_input *in, const mca_trial_output *out)
{
    trial_stresses(count, in->i, in->j, in->theta, in->r0, in->eps, in->ut, in->r, in->nx, in->ny,
                   in->eps_p, in->u_p, out->sn, out->tau, out->terms, in->G2, in->hl, in->S);
}

QF_MULTIVERSIONED
void qf_mca_automaton_stresses(size_t lo, size_t hi, const int32_t *restrict ring_inc,
                               const double *restrict terms, const double *restrict theta,
                               const double *restrict zz_plastic_strain, double lambda, double G,
                               double *restrict stress)
{
    for (size_t k = lo; k < hi; k++) {
        const int32_t *entry = ring_inc + QF_MCA_MAX_BONDS * k;
        /* xx, yy, xy, volume as one vector: four sums, each in incidence order (the padding
         * slots add +0), as four scalar sums would give them. */
        mca_terms acc = {0.0, 0.0, 0.0, 0.0};
        for (int q = 0; q < QF_MCA_MAX_BONDS; q++) {
            mca_terms term;
            memcpy(&term, terms + MCA_RING_TERMS * (size_t)(entry[q] >> 1), sizeof term);
            acc += term;
        }
        double sum[MCA_RING_TERMS];
        memcpy(sum, &acc, sizeof sum);
        double per_volume = 1.0 / sum[3], *s = stress + 4 * (k - lo);
        s[0] = sum[0] * per_volume;
        s[1] = sum[1] * per_volume;
        s[2] = sum[2] * per_volume;
        s[3] = lambda * theta[k] - 2.0 * G * zz_plastic_strain[k]; /* qf_mca_zz_stress */
    }
}

QF_MULTIVERSIONED
size_t qf_mca_elastic_test(size_t count, const double *restrict stress,
                           const int32_t *restrict nlinks, const double *restrict eps_p,
                           const mca_hardening *restrict curve, double *restrict scale,
                           double *restrict mean)
{
    double e1 = curve->plastic_strain[1], e2 = curve->plastic_strain[2];
    double e0 = curve->plastic_strain[0];
    double y0 = curve->yield_stress[0], y1 = curve->yield_stress[1], y2 = curve->yield_stress[2];
    double h0 = curve->modulus[0], h1 = curve->modulus[1], h2 = curve->modulus[2];
    size_t returns = 0;
    for (size_t k = 0; k < count; k++) {
        const double *s = stress + 4 * k;
        double von_mises = qf_mca_von_mises_of(s[0], s[1], s[2], s[3]);
        /* qf_mca_hardening_stress in branch-free form: sigma_Y on the segment of eps_p (a
         * NaN: beyond C), the same expression on each segment */
        double ep = eps_p[k];
        int past_b = !(ep < e1), past_c = !(ep < e2);
        double yield = choose(y2 + h2 * (ep - e2),
                              choose(y1 + h1 * (ep - e1), y0 + h0 * (ep - e0), past_b), past_c);
        int linked = nlinks[k] != 0;
        int elastic = (von_mises <= yield) | !linked; /* a NaN is not */
        scale[k] = choose(1.0, 0.0, elastic);
        mean[k] = keep_if((s[0] + s[1] + s[3]) / 3.0, linked);
        returns += (size_t)!elastic;
    }
    return returns;
}

/* The loop of qf_mca_correct_pairs; with_unlinked a constant of each caller, so that the
 * loop without pair switching reads no state column. */
static inline void correct_pairs(size_t count, const mca_correction *restrict c,
                                 int with_unlinked, double *restrict eps_p,
                                 double *restrict u_p, double *restrict work)
{
    const int32_t *restrict bi = c->i, *restrict bj = c->j;
    const double *restrict scale = c->scale, *restrict mean = c->mean, *restrict r0 = c->r0;
    const double *restrict sn = c->sn, *restrict tau = c->tau, *restrict theta = c->theta;
    const double *restrict unlinked = c->unlinked;
    double G = c->G, hl = c->hl, S = c->S;
    for (size_t b = 0; b < count; b++) {
        double si = scale[bi[b]], sj = scale[bj[b]];
        /* qf_mca_pair_yielding_end and qf_mca_pair_plastic_offsets */
        int take_j = sj < si;
        double s = choose(sj, si, take_j), m = choose(mean[bj[b]], mean[bi[b]], take_j);
        double f = (1.0 - s) / (2.0 * G);
        double d_eps = f * (sn[b] - m), d_u = r0[b] * f * tau[b];
        int corrected = !(si == 1.0 && sj == 1.0); /* a NaN is corrected: it stays NaN */
        if (with_unlinked)
            corrected &= unlinked[b] == 0; /* broken: no plastic flow of its own */
        eps_p[b] = choose(eps_p[b] + d_eps, eps_p[b], corrected);
        u_p[b] = choose(u_p[b] + d_u, u_p[b], corrected);
        /* The ledger: the drop of the pair's stored energy (mca_return.h). */
        double sn_elastic = sn[b] - hl * (theta[bi[b]] + theta[bj[b]]);
        double w = qf_mca_pair_plastic_work(G, S, r0[b], sn_elastic, tau[b], d_eps, d_u);
        work[b] = choose(w, 0.0, corrected);
    }
}

QF_MULTIVERSIONED
static void correct_linked_pairs(size_t count, const mca_correction *c, double *restrict eps_p,
                                 double *restrict u_p, double *restrict work)
{
    correct_pairs(count, c, 0, eps_p, u_p, work);
}

QF_MULTIVERSIONED
static void correct_switched_pairs(size_t count, const mca_correction *c,
                                   double *restrict eps_p, double *restrict u_p,
                                   double *restrict work)
{
    correct_pairs(count, c, 1, eps_p, u_p, work);
}

void qf_mca_correct_pairs(size_t count, const mca_correction *c, double *eps_p, double *u_p,
                          double *work)
{
    if (c->unlinked)
        correct_switched_pairs(count, c, eps_p, u_p, work);
    else
        correct_linked_pairs(count, c, eps_p, u_p, work);
}
