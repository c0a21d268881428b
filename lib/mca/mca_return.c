/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Radial return of one automaton and the plastic offsets of its pairs (mca_return.h). */
#include "mca_return.h"

#include <math.h>

void qf_mca_homogenised_stress(size_t count, const mca_pair_end *ends, double s[3])
{
    double sxx = 0, syy = 0, sxy = 0;
    for (size_t k = 0; k < count; k++) {
        const mca_pair_end *e = &ends[k];
        double txx, tyy, txy;
        qf_mca_love_weber_term(e->normal_weight * e->sn, e->shear_weight * e->tau, e->nx, e->ny,
                               &txx, &tyy, &txy);
        sxx += txx;
        syy += tyy;
        sxy += txy;
    }
    s[0] = sxx;
    s[1] = syy;
    s[2] = sxy;
}

double qf_mca_von_mises(const double stress[4])
{
    return qf_mca_von_mises_of(stress[0], stress[1], stress[2], stress[3]);
}

void qf_mca_radial_return(const mca_hardening *curve, double G, double eps_p, double szz,
                          size_t count, const mca_pair_end *ends, mca_return *out)
{
    double stress[4];
    qf_mca_homogenised_stress(count, ends, stress);
    stress[3] = szz;
    qf_mca_return_stress(curve, G, eps_p, stress, out);
}

void qf_mca_return_stress(const mca_hardening *curve, double G, double eps_p,
                          const double stress[4], mca_return *out)
{
    for (int k = 0; k < 4; k++)
        out->stress[k] = stress[k];
    double szz = stress[3];
    out->mean = (out->stress[0] + out->stress[1] + szz) / 3.0;
    out->von_mises = qf_mca_von_mises(out->stress);
    double yield = qf_mca_hardening_stress(curve, eps_p);
    /* Written so that a NaN takes the plastic branch and comes out as NaN increments. */
    if (out->von_mises <= yield) {
        out->yield = yield;
        out->scale = 1.0;
        out->plastic_increment = 0.0;
        out->zz_plastic_increment = 0.0;
        out->segment = qf_mca_hardening_segment(curve, eps_p);
        return;
    }
    double d = qf_mca_hardening_increment(curve, eps_p, out->von_mises, 3.0 * G);
    out->plastic_increment = d;
    out->yield = qf_mca_hardening_stress(curve, eps_p + d);
    out->scale = out->yield / out->von_mises;
    /* sigma_zz -> mean + (sigma_zz - mean) M through sigma_zz = lambda theta - 2G eps_p,zz. */
    out->zz_plastic_increment = (1.0 - out->scale) * (szz - out->mean) / (2.0 * G);
    out->segment = qf_mca_hardening_segment(curve, eps_p + d);
}

double qf_mca_contact_volume(size_t count, const double *lever, const double *area)
{
    double v = 0;
    for (size_t k = 0; k < count; k++)
        v += 0.5 * lever[k] * area[k];
    return v;
}

void qf_mca_pair_plastic_offsets(const mca_return *end, double G, double r0, double sn,
                                 double tau, double *d_eps_p, double *d_u_p)
{
    double f = (1.0 - end->scale) / (2.0 * G);
    *d_eps_p = f * (sn - end->mean);
    *d_u_p = r0 * f * tau;
}

double qf_mca_zz_plastic_work(double G, double volume, double szz_elastic, double d_eps_zz)
{
    /* V G [z^2 - (z + dz)^2] = V dz (-2G z - G dz), with -2G z = szz_elastic: the same form
     * as the pair's normal part (the elastic out-of-plane strain is -z). */
    return volume * d_eps_zz * (szz_elastic - G * d_eps_zz);
}
