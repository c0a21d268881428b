/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The rigid top row of the friction set-up: its x offset follows the drive's velocity along
 * the ramp, its y state is one rigid body loaded by the pressure against the pair forces of
 * the bodies (mca_top.c). */
#ifndef QF_MCA_TOP_H
#define QF_MCA_TOP_H

#include "mca_domain.h"

/* The top's velocity ramp (a factor in [0, 1]) at time t, and its time integral. */
double qf_mca_ramp(const qf_mca *m, double t);
double qf_mca_ramp_integral(const qf_mca *m, double t);
/* Places the row at the top's x offset and rigid-body y state with x velocity vx. */
void qf_mca_top_place(qf_mca *m, double vx);
/* The pair forces on the row from the bodies, summed into the top's state. */
void qf_mca_top_sum_forces(qf_mca *m);
/* The opening update of a step h from the current time: the x offset follows the drive, the y
 * state gets the half kick and the drift; the row is placed. */
void qf_mca_top_open(qf_mca *m, double h);
/* The closing update of a step h: the forces on the row, the second half kick, the velocity
 * at the end of the step. */
void qf_mca_top_close(qf_mca *m, double h);
/* The largest squared displacement since the last rebuild of the row at its next position for
 * a step h, and that step's squared displacement; both 0 without the friction set-up. */
void qf_mca_top_ahead(const qf_mca *m, double h, double *moved2, double *stride2);
/* The y range an automaton of the friction set-up stays in (two diameters beyond the base
 * and the top as it is now): beyond it the automaton is lost. */
void qf_mca_lost_bounds(const qf_mca *m, double *ylo, double *yhi);

#endif
