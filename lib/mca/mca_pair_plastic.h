/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Plasticity of the pairs (plasticity = pair; docs/mca-plasticity.md, "Pair-level
 * plasticity"): each linked pair is a bar of the material along its axis. Its response stress
 *
 *     s_ij = E (eps_ij - eps_p,ij)
 *
 * (the stress a uniaxial bar carries at the pair's elastic strain) follows the uniaxial curve
 * of the hardening model (mca_hardening.h) on loading, |s_ij| <= sigma_Y(kappa_ij), and
 * unloads with slope E; kappa_ij = sum |d eps_p,ij| is the pair's accumulated plastic strain
 * (isotropic hardening, the same in tension and compression). The plastic strain eps_p,ij is
 * the offset of the pair law (mca_law.h): sigma_n = 2G (eps - eps_p) + lambda (theta_i +
 * theta_j)/2; the shear of the pair stays elastic (u_p,ij = 0). A monotonic load therefore
 * takes s through A (sigma_y1/E, sigma_y1), B (eps_y2, sigma_y2) and C (eps_c, sigma_0) of the
 * curve in total strain; beyond C, s stays at sigma_0 (the curve ends there: a pair that can
 * switch breaks at eps_c).
 *
 * The update is local to the pair: the sweep runs it on each pair in its force stage, before
 * the force, in every step and loading increment (fused blocks included).
 */
#ifndef QF_MCA_PAIR_PLASTIC_H
#define QF_MCA_PAIR_PLASTIC_H

#include <stddef.h>

#include "mca_domain.h"
#include "mca_hardening.h"

/*
 * One pair of total strain eps: returns its response stress E (eps - eps_p) after the
 * update, Pa, and updates eps_p and kappa. Elastic (nothing changes) when |E (eps - eps_p)|
 * <= sigma_Y(kappa); otherwise the increment d > 0 solves |s| - E d = sigma_Y(kappa + d)
 * across the segments of the curve (qf_mca_hardening_increment), eps_p moves by d in the
 * direction of s and kappa by d. NaN in gives NaN out.
 */
double qf_mca_pair_response(const mca_hardening *curve, double E, double eps, double *eps_p,
                            double *kappa);

/* The update of `count` pairs of strains eps and reference distances r0 (one step or loading
 * increment), skipping the pairs marked in `unlinked` (pair switching; NULL without); adds its
 * plastic work, J, to *work pair by pair in pair order (so that the sum does not depend on
 * how the pairs come in pieces): the drop of the pairs' stored energy S r0 G (eps - eps_p)^2
 * (qf_mca_pair_plastic_work, with G the shear modulus and S = area the face area), for the
 * energy ledger. */
void qf_mca_pair_plastic_update(const mca_hardening *curve, double E, double G, double area,
                                size_t count, const double *eps, const double *r0,
                                const double *unlinked, double *eps_p, double *kappa,
                                double *work);

/* The equivalent plastic strain of automaton k in this mode: the mean kappa of its linked
 * pairs (0 without linked pairs). */
double qf_mca_pair_plastic_strain(const qf_mca *m, size_t k);

#endif
