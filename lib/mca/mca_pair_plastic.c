/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Plasticity of the pairs: the bar response of each linked pair (mca_pair_plastic.h). */
#include "mca_pair_plastic.h"

#include <math.h>

#include "mca_kernels.h"
#include "mca_return.h"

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

/* 1 when some pair's |E (eps - eps_p)| exceeds limit or is NaN: a loop without branches, which
 * the compiler vectorises. */
QF_MCA_MULTIVERSIONED
static int any_beyond(size_t count, const double *restrict eps, const double *restrict eps_p,
                      double E, double limit)
{
    int any = 0;
    for (size_t b = 0; b < count; b++)
        any |= !(fabs(E * (eps[b] - eps_p[b])) <= limit);
    return any;
}

void qf_mca_pair_plastic_update(const mca_hardening *curve, double E, double G, double area,
                                size_t count, const double *eps, const double *r0,
                                const double *unlinked, double *eps_p, double *kappa,
                                double *work)
{
    /* The curve rises from A: a pair below the elastic limit is elastic whatever its kappa,
     * so a stretch of pairs that all are needs no search on the curve. */
    if (!any_beyond(count, eps, eps_p, E, curve->yield_stress[MCA_HARDENING_AB]))
        return;
    for (size_t b = 0; b < count; b++) {
        if (unlinked && unlinked[b] != 0.0)
            continue; /* a broken pair carries no bar stress: its offsets wait for a weld */
        double before = eps_p[b];
        qf_mca_pair_response(curve, E, eps[b], &eps_p[b], &kappa[b]);
        if (eps_p[b] != before) /* the pair's own term 2G (eps - eps_p) of the law */
            *work += qf_mca_pair_plastic_work(G, area, r0[b], 2.0 * G * (eps[b] - before), 0.0,
                                              eps_p[b] - before, 0.0);
    }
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
