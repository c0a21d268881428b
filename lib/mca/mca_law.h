/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The elastic many-body pair law (docs/physics-mca.md §3 and §4; why the shear factor is
 * 2G u_t/r0: §3 there), written once for the force kernels, the measure of the stored pair
 * values and the stress and energy readouts, which therefore give the same bits:
 *   eps_ij  = (r - r0)/r0,  theta_i = (2/N_i) sum_j eps_ij over linked and touching pairs,
 *   sigma_n = 2G eps_ij + lambda (theta_i + theta_j)/2,
 *   tau     = 2G u_t / r0,  u_t = r0 [phi_ij - (theta_i + theta_j - theta_0)/2],
 * phi_ij the rotation of the bond since linking. The force on the i end is
 * S (sigma_n n + tau (r0/r) t), t = (-n_y, n_x), the torque (r0/2) S tau on both ends: the exact
 * gradient of W = S r0 [G sum eps^2 + sum_i lambda N_i theta_i^2 / 8] + sum G S u_t^2 / r0.
 * Unlinked pairs in contact feel the same normal stress, clipped to compression.
 * The constants come as G2 = 2G and hl = lambda/2.
 */
#ifndef QF_MCA_LAW_H
#define QF_MCA_LAW_H

/* The central strain of a pair at distance r. */
static inline double mca_law_strain(double r, double r0) { return (r - r0) / r0; }

/* The relative tangential displacement of a linked pair turned by phi, its automata by spin
 * (theta_i + theta_j - theta_0; +0 without rotations). */
static inline double mca_law_shear_displacement(double r0, double phi, double spin)
{
    return r0 * (phi - 0.5 * spin);
}

/* The normal stress of a pair of strain eps between automata of volumetric strains theta_i
 * and theta_j. */
static inline double mca_law_normal_stress(double G2, double hl, double eps, double theta_i,
                                           double theta_j)
{
    return G2 * eps + hl * (theta_i + theta_j);
}

/* The same with the plastic offsets eps_p of the strain and u_p of u_t (plasticity):
 * sigma_n = 2G (eps - eps_p) + lambda (theta_i + theta_j)/2, tau = 2G (u_t - u_p)/r0. */
static inline double mca_law_plastic_normal_stress(double G2, double hl, double eps, double eps_p,
                                                   double theta_i, double theta_j)
{
    return G2 * (eps - eps_p) + hl * (theta_i + theta_j);
}
static inline double mca_law_plastic_shear_stress(double G2, double ut, double u_p, double r0)
{
    return G2 * (ut - u_p) / r0;
}

/* The normal stress of an unlinked pair in contact: compression only. */
static inline double mca_law_contact_stress(double sn) { return sn < 0 ? sn : 0.0; }

/* The shear stress of a linked pair. */
static inline double mca_law_shear_stress(double G2, double ut, double r0) { return G2 * ut / r0; }

/* The force (fx, fy) of a linked pair on its i end (-f on its j end) and its torque on both
 * ends, for unit normal (nx, ny) from i to j at distance r. */
static inline void mca_law_bond_force(double S, double sn, double tau, double r0, double r,
                                      double nx, double ny, double *fx, double *fy, double *torque)
{
    double ft = tau * r0 / r;
    *fx = S * (sn * nx - ft * ny);
    *fy = S * (sn * ny + ft * nx);
    *torque = 0.5 * r0 * tau * S;
}

/* The pair terms of W: sr0 = S d; G S u_t^2 / r0 for a linked pair only. */
static inline double mca_law_pair_energy(double G, double sr0, double eps)
{
    return sr0 * G * eps * eps;
}
static inline double mca_law_shear_energy(double G, double S, double ut, double r0)
{
    return G * S * ut * ut / r0;
}
/* The volumetric term of W of an automaton with N touching or linked pairs. */
static inline double mca_law_volumetric_energy(double lambda, double sr0, double N, double theta)
{
    return sr0 * lambda * N * theta * theta / 8.0;
}

#endif
