/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The force of an unlinked pair in contact (docs/mca.md, unlinked pairs), written once for the
 * contact candidates (mca_sweep.c) and for the pairs of the linked list that have broken
 * (mca_switch.c), which therefore feel the same law with the same bits: the normal stress,
 * already clipped to compression (mca_law_contact_stress), along the normal, and with viscous
 * forces eta (S/r) (v_cj - v_ci), v_c the velocities of the contact points (rotation
 * included), whose tangential part gives the torque (r/2) f_t on both ends; the power that
 * viscous force dissipates, damping |w|^2 with w the relative contact-point velocity, is added
 * to *power (the energy ledger's viscous term).
 */
#ifndef QF_MCA_UNLINKED_LAW_H
#define QF_MCA_UNLINKED_LAW_H

#include <stddef.h>

#include "mca_config.h"

/* The force (fx, fy) on the i end (-f on j) of an unlinked pair of normal stress sn at
 * distance r along (nx, ny), its torque on both ends, its tangential viscous traction and
 * (added to *power) the power its viscous force dissipates. */
static inline void mca_unlinked_force(const mca_coeffs *coeffs, const double *vx, const double *vy,
                                      const double *omega, size_t i, size_t j, double sn,
                                      double r, double nx, double ny, double *fx, double *fy,
                                      double *torque, double *tau, double *power)
{
    double S = coeffs->S;
    double f_x = S * sn * nx, f_y = S * sn * ny, moment = 0.0, traction = 0.0;
    if (coeffs->viscous) {
        double wx = vx[j] - vx[i], wy = vy[j] - vy[i];
        if (coeffs->rotation) {
            double w = 0.5 * r * (omega[i] + omega[j]);
            wx += w * ny; /* - w t */
            wy -= w * nx;
        }
        double damping = coeffs->eta * S / r;
        *power += damping * (wx * wx + wy * wy);
        double vfx = damping * wx, vfy = damping * wy;
        f_x += vfx;
        f_y += vfy;
        double ft = -vfx * ny + vfy * nx;
        traction = ft / S;
        moment = 0.5 * r * ft;
    }
    *fx = f_x;
    *fy = f_y;
    *torque = moment;
    *tau = traction;
}

#endif
