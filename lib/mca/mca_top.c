/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The rigid top row (docs/physics-mca.md §5): rigid in x, where it follows the prescribed sliding
 * velocity ramped up over ramp_time, and one rigid body in y of mass top_mass under the
 * pressure and the pair forces of the bodies, integrated by velocity Verlet like the free
 * automata (the opening half kick and drift, then the closing half kick after the forces).
 */
#include "mca_top.h"

double qf_mca_ramp(const qf_mca *m, double t)
{
    double tr = m->cfg.ramp_time;
    return (tr > 0 && t < tr) ? t / tr : 1.0;
}

double qf_mca_ramp_integral(const qf_mca *m, double t)
{
    double tr = m->cfg.ramp_time;
    if (tr > 0 && t < tr)
        return 0.5 * t * t / tr;
    return tr > 0 ? t - 0.5 * tr : t;
}

void qf_mca_top_place(qf_mca *m, double vx)
{
    size_t first = m->n - m->ntop;
    for (size_t k = first; k < m->n; k++) {
        m->x[k] = m->x0[k] + m->scalars.top_x;
        m->y[k] = m->y0[k] + m->scalars.top_y;
        m->vx[k] = vx;
        m->vy[k] = m->scalars.top_vy;
    }
}

void qf_mca_lost_bounds(const qf_mca *m, double *ylo, double *yhi)
{
    *ylo = -2.0 * m->coeffs.d;
    *yhi = m->coeffs.ly + m->scalars.top_y + 2.0 * m->coeffs.d;
}

void qf_mca_top_sum_forces(qf_mca *m)
{
    double fx = 0.0, fy = 0.0;
    for (size_t k = m->n - m->ntop; k < m->n; k++) {
        fx += m->fx[k];
        fy += m->fy[k];
    }
    m->scalars.top_fx = fx;
    m->scalars.top_fy = fy;
}

/* The top's x shift over a step h from the current time: the drive's velocity along its ramp. */
static double top_shift(const qf_mca *m, double h)
{
    double t0 = m->scalars.time, t1 = t0 + h;
    return m->drive.velocity * (qf_mca_ramp_integral(m, t1) - qf_mca_ramp_integral(m, t0));
}

/* The normal load on the top, N. */
static double normal_force(const qf_mca *m)
{
    return m->drive.pressure * m->scalars.lx * m->coeffs.tz;
}

/* The top's y velocity after a half kick of a step h by the net normal force (the pair
 * forces from the bodies against the load). */
static double top_vy_kicked(const qf_mca *m, double h)
{
    return m->scalars.top_vy + 0.5 * h * (m->scalars.top_fy - normal_force(m)) / m->top_mass;
}

/* The ledger's input over a step (mca_ledger.h): the load does -F_N dy on the top; the top
 * row moved by dx does -F_x dx on the bodies, F_x the force of the bodies on it, taken as the
 * mean of its values at both ends of the step (half at the opening, half at the closing). */
void qf_mca_top_open(qf_mca *m, double h)
{
    mca_ledger *ledger = &m->scalars.ledger;
    double x1 = m->scalars.top_x + top_shift(m, h);
    double vhalf = (x1 - m->scalars.top_x) / h;
    ledger->top_shift = x1 - m->scalars.top_x;
    ledger->drive_work -= 0.5 * m->scalars.top_fx * ledger->top_shift;
    m->scalars.top_vy = top_vy_kicked(m, h);
    ledger->normal_work -= normal_force(m) * (h * m->scalars.top_vy);
    m->scalars.top_y += h * m->scalars.top_vy;
    m->scalars.top_x = x1;
    qf_mca_top_place(m, vhalf);
}

void qf_mca_top_close(qf_mca *m, double h)
{
    qf_mca_top_sum_forces(m);
    m->scalars.ledger.drive_work -= 0.5 * m->scalars.top_fx * m->scalars.ledger.top_shift;
    m->scalars.top_vy = top_vy_kicked(m, h);
    qf_mca_top_place(m, m->drive.velocity * qf_mca_ramp(m, m->scalars.time + h));
}

void qf_mca_top_ahead(const qf_mca *m, double h, double *moved2, double *stride2)
{
    *moved2 = *stride2 = 0.0;
    if (!m->coeffs.friction)
        return;
    double sx = top_shift(m, h), sy = h * top_vy_kicked(m, h);
    size_t k = m->n - 1;
    double dx = m->x[k] + sx - m->xref[k], dy = m->y[k] + sy - m->yref[k];
    *moved2 = dx * dx + dy * dy;
    *stride2 = sx * sx + sy * sy;
}
