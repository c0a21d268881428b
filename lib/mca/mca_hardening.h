/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The hardening curve of the automata's material: the von Mises yield stress sigma_Y as a
 * function of the equivalent plastic strain eps_p (docs/mca-plasticity.md).
 *
 * The input is the uniaxial tensile curve of the paper's Table 1, piecewise linear in total
 * strain: (0, 0) -> (sigma_y1/E, sigma_y1) -> (eps_y2, sigma_y2) -> (eps_c, sigma_0), then
 * fracture. Subtracting the elastic strain sigma/E gives three points of sigma_Y(eps_p):
 *
 *     A (0, sigma_y1),  B (eps_y2 - sigma_y2/E, sigma_y2),  C (eps_c - sigma_0/E, sigma_0)
 *
 * joined linearly, with the tangent modulus H = d sigma_Y / d eps_p constant on A-B and on
 * B-C. Beyond C the material breaks: the curve stays flat at sigma_0 there (so that a state
 * past C remains finite until its bonds are broken) and says so (MCA_HARDENING_BEYOND_C).
 */
#ifndef QF_MCA_HARDENING_H
#define QF_MCA_HARDENING_H

#include <stddef.h>

#include "quasifluid/qf_common.h"
#include "quasifluid/qf_mca.h"

/* Where an equivalent plastic strain lies on the curve. */
enum {
    MCA_HARDENING_AB = 0,       /* 0 <= eps_p < eps_p(B) */
    MCA_HARDENING_BC = 1,       /* eps_p(B) <= eps_p < eps_p(C) */
    MCA_HARDENING_BEYOND_C = 2, /* eps_p >= eps_p(C): the material breaks */
};

/* The curve: its three points A, B, C and the tangent modulus of the segment starting at
 * each (the last one, beyond C, is 0). */
typedef struct mca_hardening {
    double plastic_strain[3]; /* eps_p at A, B, C (A: 0) */
    double yield_stress[3];   /* sigma_Y at A, B, C, Pa */
    double modulus[3];        /* H on A-B, on B-C and beyond C (0), Pa */
} mca_hardening;

/*
 * Builds the curve from Young's modulus and the five points of the uniaxial curve. Refuses
 * (QF_ERR_OUT_OF_RANGE, message naming the parameters, their values and the bound) a
 * non-finite or non-positive value and a curve whose sigma_Y(eps_p) would not rise strictly
 * from A to B to C: sigma_y1 < sigma_y2 < sigma_0, eps_p(B) > 0 (the yield point beyond the
 * elastic line) and eps_p(C) > eps_p(B) (the B-C segment less steep than E). `curve` is
 * written only on success.
 */
qf_status qf_mca_hardening_init(mca_hardening *curve, double youngs_modulus,
                                double elastic_limit, double yield_stress, double yield_strain,
                                double ultimate_strength, double breaking_strain, char *message,
                                size_t message_size);

/* The same from a configuration's youngs_modulus, elastic_limit, yield_stress, yield_strain,
 * ultimate_strength and breaking_strain. */
qf_status qf_mca_hardening_from_config(mca_hardening *curve, const qf_mca_config *cfg,
                                       char *message, size_t message_size);

/* The segment (MCA_HARDENING_*) that eps_p (>= 0) lies on. Inline: every automaton asks for
 * its yield stress every step. */
static inline int qf_mca_hardening_segment(const mca_hardening *curve, double eps_p)
{
    if (eps_p < curve->plastic_strain[1])
        return MCA_HARDENING_AB;
    if (eps_p < curve->plastic_strain[2])
        return MCA_HARDENING_BC;
    return MCA_HARDENING_BEYOND_C;
}

/* sigma_Y on segment k at eps_p. */
static inline double qf_mca_hardening_stress_on(const mca_hardening *curve, int k, double eps_p)
{
    return curve->yield_stress[k] + curve->modulus[k] * (eps_p - curve->plastic_strain[k]);
}

/* sigma_Y(eps_p) for eps_p >= 0, Pa (sigma_0 beyond C; NaN for NaN). */
static inline double qf_mca_hardening_stress(const mca_hardening *curve, double eps_p)
{
    /* A NaN compares false everywhere: segment BEYOND_C, and 0 * NaN keeps it NaN. */
    return qf_mca_hardening_stress_on(curve, qf_mca_hardening_segment(curve, eps_p), eps_p);
}

/*
 * The plastic increment of a radial return: the d >= 0 that solves
 *
 *     trial - three_G d = sigma_Y(eps_p + d)
 *
 * for a von Mises stress `trial` above sigma_Y(eps_p) (three_G = 3G > 0), across segment
 * boundaries (the first-order (trial - sigma_Y)/(3G + H) with the H of the starting segment
 * is exact only within one segment). 0 when trial <= sigma_Y(eps_p). A NaN input gives NaN.
 */
double qf_mca_hardening_increment(const mca_hardening *curve, double eps_p, double trial,
                                  double three_G);

#endif
