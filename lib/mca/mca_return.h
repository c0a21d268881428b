/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Plasticity of one automaton: Wilkins' radial return on its homogenised (Love-Weber) stress,
 * in plane strain with the out-of-plane stress tracked, and the plastic offsets it gives the
 * automaton's pairs (docs/mca-plasticity.md).
 *
 * The pair law with plastic offsets eps_p,ij and u_p,ij of each linked pair is the total law
 *
 *     sigma_n = 2G (eps_ij - eps_p,ij) + lambda (theta_i + theta_j)/2
 *     tau     = 2G (u_t - u_p,ij) / r0
 *     sigma_zz(i) = lambda theta_i - 2G eps_p,zz(i)      (total eps_zz = 0: plane strain)
 *
 * with eps_p,zz(i) the out-of-plane plastic strain of automaton i. A step of the domain takes
 * the trial (elastic) pair stresses, returns every automaton (qf_mca_return_stress on its
 * homogenised trial stress, which it forms from its pairs as qf_mca_radial_return does from
 * pair ends), then for every pair picks the end whose correction it takes
 * (qf_mca_pair_yielding_end) and adds qf_mca_pair_plastic_offsets to its offsets, and adds each automaton's increments to its
 * eps_p and eps_p,zz. Recomputing the stresses from the total law then gives the corrected
 * ones, and the stored elastic energy drops by exactly the plastic work of
 * qf_mca_pair_plastic_work and qf_mca_zz_plastic_work.
 */
#ifndef QF_MCA_RETURN_H
#define QF_MCA_RETURN_H

#include <math.h>
#include <stddef.h>

#include "mca_hardening.h"

/* One pair as its automaton sees it. */
typedef struct mca_pair_end {
    double nx, ny;        /* unit normal from the automaton towards its neighbour */
    double normal_weight; /* q_n S / V: lever of the normal traction times the face area, over
                           * the automaton's volume (Love-Weber) */
    double shear_weight;  /* q_t S / V, the same for the shear traction */
    double sn, tau;       /* trial normal and shear stress of the pair, Pa */
} mca_pair_end;

/* The homogenised stress of one automaton and its return. */
typedef struct mca_return {
    double stress[4];   /* trial sxx, syy, sxy (Love-Weber) and szz (as given), Pa */
    double mean;        /* (sxx + syy + szz)/3, the reference of the correction, Pa */
    double von_mises;   /* von Mises intensity of the trial stress, Pa */
    double yield;       /* sigma_Y after the return, Pa */
    double scale;       /* M: factor on the deviatoric parts, 1 when elastic */
    double plastic_increment;    /* increment of the equivalent plastic strain eps_p */
    double zz_plastic_increment; /* increment of the out-of-plane plastic strain eps_p,zz */
    int segment;        /* MCA_HARDENING_* of eps_p after the return (BEYOND_C: it breaks) */
} mca_return;

/* Love-Weber stress of `count` pair ends: s[0..2] = sxx, syy, sxy, Pa. */
void qf_mca_homogenised_stress(size_t count, const mca_pair_end *ends, double s[3]);

/* The term of one pair end in the Love-Weber stress: the branch q n times the traction
 * S (sigma_n n + tau t), t = (-n_y, n_x), symmetrised, with a = normal weight times sigma_n
 * and b = shear weight times tau (the same for n and -n). Inline and written once: for
 * qf_mca_homogenised_stress and for the pairs of a domain (mca_plastic_kernels.c). */
static inline void qf_mca_love_weber_term(double a, double b, double nx, double ny, double *sxx,
                                          double *syy, double *sxy)
{
    double nxy = nx * ny;
    *sxx = a * nx * nx - b * nxy;
    *syy = a * ny * ny + b * nxy;
    *sxy = a * nxy + 0.5 * b * (nx * nx - ny * ny);
}

/* von Mises intensity of (sxx, syy, sxy, szz), Pa (inline for the domain's loop, as above). */
static inline double qf_mca_von_mises_of(double sxx, double syy, double sxy, double szz)
{
    double dxy = sxx - syy, dyz = syy - szz, dzx = szz - sxx;
    return sqrt(0.5 * (dxy * dxy + dyz * dyz + dzx * dzx) + 3.0 * sxy * sxy);
}

/* von Mises intensity of (sxx, syy, sxy, szz), Pa. */
double qf_mca_von_mises(const double stress[4]);

/*
 * The radial return of an automaton with equivalent plastic strain eps_p, out-of-plane trial
 * stress szz and the trial stresses of its pairs. Elastic (scale 1, no increments) when the
 * von Mises stress is at most sigma_Y(eps_p); otherwise the increment solves
 * von_mises - 3G d = sigma_Y(eps_p + d) (qf_mca_hardening_increment) and scale = sigma_Y(eps_p
 * + d)/von_mises. The pressure `mean` is kept exactly when the normal weights sum to 2, i.e.
 * when V is the volume the pairs enclose (full coordination with V the cell's volume, or
 * qf_mca_contact_volume at any coordination). NaN in gives NaN out.
 */
void qf_mca_radial_return(const mca_hardening *curve, double G, double eps_p, double szz,
                          size_t count, const mca_pair_end *ends, mca_return *out);

/* The same return for the homogenised trial stress (sxx, syy, sxy, szz) = stress[0..3] formed
 * by the caller (qf_mca_radial_return: from the pair ends; the domain: from its pairs' terms,
 * mca_plastic.c). */
void qf_mca_return_stress(const mca_hardening *curve, double G, double eps_p,
                          const double stress[4], mca_return *out);

/* The share (r/4) S of a pair at distance r with face area S in the volume its ends'
 * contact faces enclose (qf_mca_automaton_volume, the terms of the domain's return). */
static inline double qf_mca_face_volume(double r, double S) { return 0.25 * r * S; }

/* The volume sum_j q_j S_j / 2 enclosed by the contact faces of an automaton's pairs (each
 * face with the centre: a triangle of base S_j/t_z and height q_j, times t_z); at full
 * coordination it is the hexagonal cell's, (sqrt(3)/2) d^2 t_z. */
double qf_mca_contact_volume(size_t count, const double *lever, const double *area);

/* The end whose correction a pair takes: the one with the smaller scale factor (the
 * automaton further above its yield stress); `a` when both are equal. */
static inline const mca_return *qf_mca_pair_yielding_end(const mca_return *a,
                                                         const mca_return *b)
{
    return b->scale < a->scale ? b : a;
}

/* Increments of the plastic offsets of a pair with trial stresses sn, tau corrected from the
 * end `end`: sn -> mean + (sn - mean) M, tau -> tau M, i.e. d_eps_p = (1 - M)(sn - mean)/(2G)
 * and d_u_p = r0 (1 - M) tau/(2G). */
void qf_mca_pair_plastic_offsets(const mca_return *end, double G, double r0, double sn,
                                 double tau, double *d_eps_p, double *d_u_p);

/* Plastic work of a pair correction, J: the drop of the pair's stored energy S r0 G
 * [(eps - eps_p)^2 + ((u_t - u_p)/r0)^2], with sn_elastic = sn - lambda (theta_i + theta_j)/2
 * and tau the trial stresses and S the face area. */
static inline double qf_mca_pair_plastic_work(double G, double area, double r0,
                                              double sn_elastic, double tau, double d_eps_p,
                                              double d_u_p)
{
    /* S r0 G [e^2 - (e - de)^2] = S r0 de (2G e - G de), with 2G e = sn_elastic; the same
     * for the shear strain (u_t - u_p)/r0, 2G times which is tau. Inline for the vectorised
     * corrections (mca_plastic_kernels.c). */
    double d_gamma = d_u_p / r0;
    return area * r0 * (d_eps_p * (sn_elastic - G * d_eps_p) + d_gamma * (tau - G * d_gamma));
}

/* Plastic work of an automaton's out-of-plane increment, J: the drop of V G eps_p,zz^2, with
 * szz_elastic = szz - lambda theta = -2G eps_p,zz the trial value and V its volume. */
double qf_mca_zz_plastic_work(double G, double volume, double szz_elastic, double d_eps_zz);

#endif
