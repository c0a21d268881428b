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
                           double *restrict tau, double *restrict lw_xx, double *restrict lw_yy,
                           double *restrict lw_xy, double *restrict volume, double G2,
                           double hl, double S)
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
        qf_mca_love_weber_term(a, c, nx[b], ny[b], &lw_xx[b], &lw_yy[b], &lw_xy[b]);
        volume[b] = 0.25 * dist[b] * S;
    }
}

void qf_mca_trial_stresses(size_t count, const mca_trial_input *in, const mca_trial_output *out)
{
    trial_stresses(count, in->i, in->j, in->theta, in->r0, in->eps, in->ut, in->r, in->nx, in->ny,
                   in->eps_p, in->u_p, out->sn, out->tau, out->lw_xx, out->lw_yy, out->lw_xy,
                   out->volume, in->G2, in->hl, in->S);
}

QF_MULTIVERSIONED
void qf_mca_correct_pairs(size_t count, const int32_t *restrict bi, const int32_t *restrict bj,
                          const double *restrict scale, const double *restrict mean,
                          const double *restrict r0, const double *restrict sn,
                          const double *restrict tau, double *restrict eps_p,
                          double *restrict u_p, double G)
{
    for (size_t b = 0; b < count; b++) {
        double si = scale[bi[b]], sj = scale[bj[b]];
        /* qf_mca_pair_yielding_end and qf_mca_pair_plastic_offsets */
        int take_j = sj < si;
        double s = choose(sj, si, take_j), m = choose(mean[bj[b]], mean[bi[b]], take_j);
        double f = (1.0 - s) / (2.0 * G);
        double d_eps = f * (sn[b] - m), d_u = r0[b] * f * tau[b];
        int corrected = !(si == 1.0 && sj == 1.0); /* a NaN is corrected: it stays NaN */
        eps_p[b] = choose(eps_p[b] + d_eps, eps_p[b], corrected);
        u_p[b] = choose(u_p[b] + d_u, u_p[b], corrected);
    }
}
