/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What an MCA domain reports: the observation, copy-out arrays, energies, stats and the state
 * hash. All read-only: callable from inside callbacks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/hash.h"
#include "core/sized.h"
#include "mca_energy.h"
#include "mca_neighbours.h"
#include "mca_observe.h"
#include "mca_pair_plastic.h"
#include "mca_plastic.h"
#include "mca_readouts.h"
#include "mca_stress.h"
#include "mca_top.h"

void qf_mca_fill_observation(const qf_mca *m, qf_observation *o)
{
    /* Energies per unit area of the x-z plane, L_x t_z: per length of the domain and per unit
     * thickness (with L_x as it is now). */
    double area = m->scalars.lx * m->coeffs.tz;
    /* NaN for what the domain does not know: the layer depth, the wear and, in the periodic
     * block, the loading */
    qf_handle_blank_observation(o);
    o->step = m->scalars.step;
    o->time = m->scalars.time;
    if (m->coeffs.friction) {
        /* The drive holds the top against the pull of the bodies: shear = -F_x / area. */
        double shear = -m->scalars.top_fx / area;
        o->sliding_velocity = m->drive.velocity * qf_mca_ramp(m, m->scalars.time);
        o->normal_stress = m->drive.pressure;
        o->shear_stress = shear;
        o->friction_coefficient = shear / m->drive.pressure;
        /* With a readout window: its steady means, NaN until a steady part is found. */
        const qf_mca_readouts *r = qf_mca_readouts_now(m, NULL);
        if (r != NULL) {
            o->shear_stress = r->shear_stress;
            o->friction_coefficient = r->friction_coefficient;
            o->layer_depth = r->layer_depth;
        }
    }
    qf_mca_energy e;
    qf_mca_ledger_read(m, &e);
    o->kinetic_energy = e.kinetic / area;
    /* The stored elastic energy relative to the start (the packing as built stores none). */
    o->potential_energy = (e.elastic - m->scalars.ledger.start_elastic) / area;
    o->input_work = e.input_work / area;
    o->dissipated_energy = e.dissipated_energy / area;
}

qf_status qf_mca_observe(const qf_mca *m, qf_observation *obs)
{
    if (m == NULL || obs == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_observation full;
    qf_mca_fill_observation(m, &full);
    return qf_sized_copy_out(obs, &full, sizeof full);
}

/* Mean vx per row-high bin of the current y (the buffer holds the sums, then the means). */
static void velocity_profile(const qf_mca *m, double *out, size_t bins)
{
    double pitch = m->coeffs.d * sqrt(3.0) / 2.0;
    memset(out, 0, bins * sizeof *out);
    size_t *count = calloc(bins, sizeof *count);
    if (count == NULL) {
        for (size_t b = 0; b < bins; b++)
            out[b] = NAN;
        return;
    }
    double ly = m->scalars.ly;
    for (size_t i = 0; i < m->n; i++) {
        double y = m->coeffs.periodic_y ? m->y[i] - ly * floor(m->y[i] / ly) : m->y[i];
        double f = floor(y / (pitch * ly / m->coeffs.ly) + 0.5);
        long b = (long)fmin(fmax(f, 0.0), (double)(bins - 1));
        if (m->coeffs.periodic_y && (size_t)b == bins - 1 && f >= (double)bins)
            b = 0;
        out[b] += m->vx[i];
        count[b]++;
    }
    for (size_t b = 0; b < bins; b++)
        out[b] = count[b] ? out[b] / (double)count[b] : NAN;
    free(count);
}

static size_t array_length(const qf_mca *m, int which)
{
    switch (which) {
    case QF_MCA_POSITIONS:
    case QF_MCA_VELOCITIES:
        return 2 * m->n;
    case QF_MCA_STRESS:
        return 3 * m->n;
    case QF_MCA_PAIRS:
        return 5 * m->nbonds;
    case QF_MCA_VELOCITY_PROFILE:
        return (size_t)m->cfg.rows;
    default:
        return m->n;
    }
}

qf_status qf_mca_copy_array(const qf_mca *m, int which, double *buffer, size_t capacity,
                            size_t *count)
{
    if (m == NULL || count == NULL)
        return QF_ERR_NULL_ARGUMENT;
    if (which < QF_MCA_POSITIONS || which > QF_MCA_PAIR_WELDS)
        return QF_ERR_INVALID_ARGUMENT;
    size_t len = array_length(m, which);
    *count = len;
    if (buffer == NULL)
        return QF_OK;
    if (capacity < len)
        return QF_ERR_BUFFER_TOO_SMALL;
    switch (which) {
    case QF_MCA_POSITIONS:
        for (size_t i = 0; i < m->n; i++) {
            buffer[2 * i] = m->x[i];
            buffer[2 * i + 1] = m->y[i];
        }
        break;
    case QF_MCA_VELOCITIES:
        for (size_t i = 0; i < m->n; i++) {
            buffer[2 * i] = m->vx[i];
            buffer[2 * i + 1] = m->vy[i];
        }
        break;
    case QF_MCA_ANGLES:
        memcpy(buffer, m->angle, m->n * sizeof *buffer);
        break;
    case QF_MCA_OMEGAS:
        memcpy(buffer, m->omega, m->n * sizeof *buffer);
        break;
    case QF_MCA_STRESS:
        qf_mca_all_stresses(m, buffer);
        break;
    case QF_MCA_BODY_IDS:
        for (size_t i = 0; i < m->n; i++)
            buffer[i] = m->body[i];
        break;
    case QF_MCA_ORIGIN_ROWS:
        for (size_t i = 0; i < m->n; i++)
            buffer[i] = m->row[i];
        break;
    case QF_MCA_VELOCITY_PROFILE:
        velocity_profile(m, buffer, len);
        break;
    case QF_MCA_PLASTIC_STRAIN:
        for (size_t i = 0; i < m->n; i++)
            buffer[i] = m->plastic_strain ? m->plastic_strain[i]
                        : m->bond.kappa   ? qf_mca_pair_plastic_strain(m, i)
                                          : 0.0;
        break;
    case QF_MCA_STRESS_ZZ:
        for (size_t i = 0; i < m->n; i++)
            buffer[i] = qf_mca_zz_stress(m, i);
        break;
    case QF_MCA_PAIR_BREAKS:
    case QF_MCA_PAIR_WELDS: {
        const double *events = which == QF_MCA_PAIR_BREAKS ? m->pair_breaks : m->pair_welds;
        for (size_t i = 0; i < m->n; i++)
            buffer[i] = events ? events[i] : 0.0;
        break;
    }
    default:
        for (size_t b = 0; b < m->nbonds; b++) {
            double *o = buffer + 5 * b;
            o[0] = m->bond.i[b];
            o[1] = m->bond.j[b];
            o[2] = qf_mca_bond_sn(m, b);
            o[3] = qf_mca_bond_tau(m, b);
            o[4] = m->bond.ut[b];
        }
        break;
    }
    return QF_OK;
}

qf_status qf_mca_mean_stress(const qf_mca *m, double stress[3])
{
    if (m == NULL || stress == NULL)
        return QF_ERR_NULL_ARGUMENT;
    double *s = malloc(3 * m->n * sizeof *s);
    if (s == NULL)
        return QF_ERR_OUT_OF_MEMORY;
    qf_mca_all_stresses(m, s);
    double acc[3] = {0, 0, 0};
    size_t count = 0;
    for (size_t i = 0; i < m->n; i++) {
        if (m->kind[i] != MCA_FREE)
            continue;
        for (int k = 0; k < 3; k++)
            acc[k] += s[3 * i + (size_t)k];
        count++;
    }
    free(s);
    for (int k = 0; k < 3; k++)
        stress[k] = count ? acc[k] / (double)count : NAN;
    return QF_OK;
}

qf_status qf_mca_energy_get(const qf_mca *m, qf_mca_energy *e)
{
    if (m == NULL || e == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_mca_energy full;
    qf_mca_ledger_read(m, &full);
    double px = 0, py = 0;
    for (size_t i = 0; i < m->n; i++) {
        if (m->kind[i] != MCA_FREE)
            continue;
        px += m->coeffs.m * m->vx[i];
        py += m->coeffs.m * m->vy[i];
    }
    full.momentum_x = px;
    full.momentum_y = py;
    return qf_sized_copy_out(e, &full, sizeof full);
}

size_t qf_mca_stats_size(void) { return sizeof(qf_mca_stats); }

qf_status qf_mca_stats_get(const qf_mca *m, qf_mca_stats *stats)
{
    if (m == NULL || stats == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_mca_stats full = m->stats;
    /* pair switching: the packing's pairs linked now and the welded candidates */
    full.linked_pairs = m->nbonds - m->scalars.unlinked_pairs + qf_mca_linked_candidates(m);
    full.pair_breaks = m->scalars.breaks;
    full.pair_welds = m->scalars.welds;
    return qf_sized_copy_out(stats, &full, sizeof full);
}

qf_status qf_mca_state_hash(const qf_mca *m, uint64_t *hash)
{
    if (m == NULL || hash == NULL)
        return QF_ERR_NULL_ARGUMENT;
    uint64_t h = QF_HASH_INIT;
    size_t n = m->n;
    h = qf_hash_bytes(h, &m->scalars.time, sizeof m->scalars.time);
    h = qf_hash_bytes(h, &m->scalars.step, sizeof m->scalars.step);
    h = qf_hash_bytes(h, &m->scalars.top_x, sizeof m->scalars.top_x);
    h = qf_hash_bytes(h, &m->scalars.top_y, sizeof m->scalars.top_y);
    h = qf_hash_bytes(h, &m->scalars.top_vy, sizeof m->scalars.top_vy);
    const double *a[] = {m->x, m->y, m->vx, m->vy, m->angle, m->omega};
    for (size_t k = 0; k < 6; k++)
        h = qf_hash_bytes(h, a[k], n * sizeof(double));
    h = qf_hash_bytes(h, m->bond.ut, m->nbonds * sizeof *m->bond.ut);
    if (m->coeffs.plastic) { /* only then: the hashes of elastic domains stay as they were */
        h = qf_hash_bytes(h, m->plastic_strain, n * sizeof(double));
        h = qf_hash_bytes(h, m->zz_plastic_strain, n * sizeof(double));
        h = qf_hash_bytes(h, m->bond.eps_p, m->nbonds * sizeof(double));
        h = qf_hash_bytes(h, m->bond.u_p, m->nbonds * sizeof(double));
    }
    if (m->coeffs.pair_plastic) {
        h = qf_hash_bytes(h, m->bond.eps_p, m->nbonds * sizeof(double));
        h = qf_hash_bytes(h, m->bond.kappa, m->nbonds * sizeof(double));
    }
    if (m->coeffs.switching) { /* the pairs' states and the event counters */
        h = qf_hash_bytes(h, m->bond.unlinked, m->nbonds * sizeof(double));
        h = qf_hash_bytes(h, m->pair_breaks, n * sizeof(double));
        h = qf_hash_bytes(h, m->pair_welds, n * sizeof(double));
        h = qf_hash_bytes(h, &m->scalars.released_energy, sizeof m->scalars.released_energy);
        h = qf_mca_hash_pair_history(m, h); /* the candidates that welded */
    }
    *hash = h;
    return QF_OK;
}
