/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Plasticity of the pairs: the bar response of each linked pair (mca_pair_plastic.h). */
#include "mca_pair_plastic.h"

#include <math.h>

double qf_mca_pair_response(const mca_hardening *curve, double E, double eps, double *eps_p,
                            double *kappa)
{
    double s = E * (eps - *eps_p);
    /* Written so that a NaN takes the plastic branch and comes out as NaN offsets. */
    if (fabs(s) <= qf_mca_hardening_stress(curve, *kappa))
        return s;
    double d = qf_mca_hardening_increment(curve, *kappa, fabs(s), E);
    *eps_p += copysign(d, s);
    *kappa += d;
    return E * (eps - *eps_p);
}

void qf_mca_pair_plastic_update(const mca_hardening *curve, double E, size_t count,
                                const double *eps, double *eps_p, double *kappa)
{
    for (size_t b = 0; b < count; b++)
        qf_mca_pair_response(curve, E, eps[b], &eps_p[b], &kappa[b]);
}

double qf_mca_pair_plastic_strain(const qf_mca *m, size_t k)
{
    const mca_bonds *bd = &m->bond;
    int count = bd->nlinks[k];
    if (count == 0)
        return 0.0;
    double sum = 0.0;
    for (int q = 0; q < count; q++)
        sum += bd->kappa[(size_t)bd->inc[QF_MCA_MAX_BONDS * k + (size_t)q] >> 1];
    return sum / count;
}
