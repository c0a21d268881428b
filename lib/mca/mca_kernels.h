/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vectorised loops of the MCA step (mca_kernels.c) and the small helpers they share with
 * the sweep (mca_sweep.c). Each loop is compiled for AVX-512, AVX2 and baseline x86-64 and
 * chosen at load time; ISO C mode (no contraction) gives the same bits in every clone. */
#ifndef QF_MCA_KERNELS_H
#define QF_MCA_KERNELS_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "mca_pairs.h"

/* Hot loops compiled for AVX-512, AVX2 and baseline x86-64, chosen at load time. ISO C mode
 * (no contraction, no reassociation) gives the same bits in every clone. */
#if defined(QF_HAVE_TARGET_CLONES)
#define QF_MCA_MULTIVERSIONED                                                                      \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define QF_MCA_MULTIVERSIONED
#endif

/* Minimum image without the division and the rounding in the common case: for |d| < l/4,
 * d/l rounds to (signed) zero and d - l*nearbyint(d/l) is d itself (d is never -0: it is a
 * difference of positions), so the result has the same bits as qf_mca_min_image. */
static inline double min_image(double d, double l)
{
    double w = d - l * nearbyint(d / l); /* computed anyway: a select, no branch */
    return fabs(d) < 0.25 * l ? d : w;
}

/* v where ok is 1, +0 where it is 0: a bit mask, which GCC vectorises where a conditional
 * expression over a possibly trapping value (-ftrapping-math) stays a branch. */
static inline double keep_if(double v, int ok)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    u &= (uint64_t)0 - (uint64_t)ok;
    memcpy(&v, &u, sizeof v);
    return v;
}

/* The separation (dx, dy) from automaton i to j, by minimum image in both directions (ly =
 * DBL_MAX when y is not periodic: then nearbyint(dy/ly) = 0), and its length: the one
 * expression of the kinematics and of the measure of the stored pair values (same bits). */
static inline double pair_separation(const double *x, const double *y, size_t i, size_t j,
                                     double lx, double ly, double *dx, double *dy)
{
    double sx = x[j] - x[i], sy = y[j] - y[i];
    sx = sx - lx * nearbyint(sx / lx);
    sy = sy - ly * nearbyint(sy / ly);
    *dx = sx;
    *dy = sy;
    return sqrt(sx * sx + sy * sy);
}

/* The automata as the pair kinematics read them: positions, angles (used with rotation) and
 * the box, ly = DBL_MAX when y is not periodic. */
typedef struct mca_frame {
    const double *x, *y, *angle;
    double lx, ly;
    int rotation;
} mca_frame;

/* A block of linked pairs [0, count) for the kinematics kernels, each array starting at the
 * block's first pair: what they read, and where they write the pairs' distance, strain and
 * u_t (the sweep's ring or the stored values). */
typedef struct mca_bond_block {
    size_t count;
    const int32_t *i, *j;
    const double *r0, *th0;
    double *phi;                   /* advanced by the kinematics, read by the measure */
    double *nx, *ny;               /* written by the kinematics */
    const double *old_nx, *old_ny; /* the kinematics: the normals before the step */
    double *r, *eps, *ut;          /* written */
} mca_bond_block;

/* Linked-pair kernels over pairs [0, count) of the arrays given (see mca_kernels.c). */
size_t qf_mca_bond_kinematics(const mca_bond_block *block, const mca_frame *frame);
void qf_mca_bond_measure(const mca_bond_block *block, const mca_frame *frame);
void qf_mca_bond_forces(size_t count, const int32_t *restrict bi, const int32_t *restrict bj,
                        const double *restrict theta, const double *restrict r0,
                        const double *restrict eps, const double *restrict ut,
                        const double *restrict dist, const double *restrict nx,
                        const double *restrict ny, double *restrict fx, double *restrict fy,
                        double *restrict torque, double G2, double hl, double S);
void qf_mca_bond_plastic_forces(size_t count, const int32_t *restrict bi,
                                const int32_t *restrict bj, const double *restrict theta,
                                const double *restrict r0, const double *restrict eps,
                                const double *restrict ut, const double *restrict eps_p,
                                const double *restrict u_p, const double *restrict dist,
                                const double *restrict nx, const double *restrict ny,
                                double *restrict fx, double *restrict fy,
                                double *restrict torque, double G2, double hl, double S);
void qf_mca_bond_strain_sums(size_t lo, size_t hi, const int32_t *restrict inc,
                             const int32_t *restrict nl, const double *restrict eps,
                             double *restrict esum, int32_t *restrict ncount);
void qf_mca_bond_gather_forces(size_t lo, size_t hi, const int32_t *restrict ring_inc,
                               const double *restrict bfx, const double *restrict bfy,
                               const double *restrict bond_torque, double *restrict fx,
                               double *restrict fy, double *restrict torque, int rot);
int qf_mca_strain_beyond(size_t count, const double *restrict eps, double limit);
int qf_mca_any_unlinked(size_t count, const double *restrict unlinked);
void qf_mca_volumetric_strains(size_t lo, size_t hi, const double *restrict esum,
                               const int32_t *restrict ncount, double *restrict theta);
void qf_mca_kick(size_t lo, size_t hi, double *restrict v, const double *restrict f, double hm);
void qf_mca_kick_drift(size_t lo, size_t hi, double *restrict x, double *restrict v,
                       const double *restrict f, double hm, double h);
/* For the automata [lo, hi) at the positions the next kick_drift will give them: the largest
 * squared displacement since the rebuild at (xr, yr) and the largest of that drift, into
 * *moved2 and *stride2 (kept when larger). */
void qf_mca_drift_extent(size_t lo, size_t hi, const double *restrict x, const double *restrict y,
                         const double *restrict vx, const double *restrict vy,
                         const double *restrict fx, const double *restrict fy, double hm, double h,
                         const double *restrict xr, const double *restrict yr, double *moved2,
                         double *stride2);
/* The largest v[lo .. hi) (a NaN counts as larger or smaller than every number, by its sign
 * bit: the screen reports it anyway). */
double qf_mca_max(size_t lo, size_t hi, const double *restrict v);
int qf_mca_screen(size_t lo, size_t hi, const double *restrict x, const double *restrict y,
                  const double *restrict vx, const double *restrict vy,
                  const double *restrict angle, const double *restrict omega, double vmax,
                  double wmax, double ylo, double yhi, int friction);

#endif
