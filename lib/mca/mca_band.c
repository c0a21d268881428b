/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The absorbing band of mca_band.h. The damping is a drag -m rate(row) v (and -J rate omega)
 * integrated exactly over each step after the closing half kick: first order in the split,
 * but unconditionally stable at any rate. The linear taper from the base up avoids the
 * reflection a sudden jump of the damping would cause at the band's top. Off (absorbing_rows
 * = 0), band_hi = 0 and the sweep skips it with one comparison per block.
 */
#include <math.h>
#include <stdlib.h>

#include "core/message.h"
#include "mca_band.h"
#include "mca_scene.h"

qf_status qf_mca_band_check(qf_mca_config *full, char *msg, size_t msg_size)
{
    if (full->absorbing_rows == 0)
        return QF_OK;
    if (full->boundary != QF_MCA_BOUNDARY_FRICTION)
        return qf_message_set(msg, msg_size, QF_ERR_NOT_SUPPORTED,
                              "mca parameter 'absorbing_rows' = %lld: the absorbing band needs "
                              "boundary = friction",
                              (long long)full->absorbing_rows);
    /* The lower body's rows 1 .. rows/2 - 1, less those the rough interface may take. */
    int64_t most = full->rows / 2 - 1 - (full->roughness > 0 ? QF_MCA_SCENE_BULK_ROWS : 0);
    if (full->absorbing_rows > most)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'absorbing_rows' = %lld: the band must lie in the "
                              "lower body's bulk, at most %lld rows for 'rows' = %lld%s",
                              (long long)full->absorbing_rows, (long long)most,
                              (long long)full->rows,
                              full->roughness > 0 ? " with a rough interface" : "");
    if (isnan(full->absorbing_rate)) {
        mca_coeffs co; /* the Lame constants of the pair law */
        qf_mca_coeffs_from(full, &co);
        double cp = sqrt((co.lambda + 2 * co.G) / full->density);
        double band = (double)full->absorbing_rows * full->diameter * sqrt(3.0) / 2.0;
        full->absorbing_rate = 2.0 * cp / band;
    }
    return QF_OK;
}

qf_status qf_mca_band_build(qf_mca *m)
{
    m->band_hi = 0;
    int64_t rows = m->cfg.absorbing_rows;
    if (rows == 0 || !m->coeffs.friction)
        return QF_OK;
    size_t hi = m->free_lo;
    while (hi < m->n && m->row[hi] <= rows)
        hi++;
    m->band_rate = malloc((hi - m->free_lo + 1) * sizeof *m->band_rate);
    if (m->band_rate == NULL)
        return QF_ERR_OUT_OF_MEMORY;
    for (size_t k = m->free_lo; k < hi; k++)
        m->band_rate[k - m->free_lo] =
            m->cfg.absorbing_rate * (1.0 - (double)(m->row[k] - 1) / (double)rows);
    m->band_hi = hi;
    return QF_OK;
}

double qf_mca_band_damp(qf_mca *m, size_t lo, size_t hi, double h)
{
    size_t a = lo > m->free_lo ? lo : m->free_lo, z = hi < m->band_hi ? hi : m->band_hi;
    int rot = m->coeffs.rotation != 0;
    double mass = m->coeffs.m, inertia = m->coeffs.J, absorbed = 0.0;
    for (size_t k = a; k < z; k++) {
        double f = exp(-m->band_rate[k - m->free_lo] * h);
        /* The kinetic energy the decay takes out, (1 - f^2) of the automaton's. */
        double twice = mass * (m->vx[k] * m->vx[k] + m->vy[k] * m->vy[k]);
        if (rot)
            twice += inertia * m->omega[k] * m->omega[k];
        absorbed += 0.5 * (1.0 - f * f) * twice;
        m->vx[k] *= f;
        m->vy[k] *= f;
        if (rot)
            m->omega[k] *= f;
    }
    return absorbed;
}
