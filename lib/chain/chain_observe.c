/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a chain reports: the observation, the window averages, copy-out arrays, counts,
 * stats and the state hash. All read-only: callable from inside callbacks. */
#include <math.h>
#include <string.h>

#include "chain_internal.h"
#include "chain_simd.h"
#include "core/hash.h"
#include "core/sized.h"

/* Net slip of interface i since the window opened (x_{N+1} = 0 is the base). */
static double window_slip(const qf_chain *c, const double *x_then, size_t i)
{
    size_t n = c->co.n;
    double now = c->x[i] - (i < n ? c->x[i + 1] : 0.0);
    double then = x_then[i] - (i < n ? x_then[i + 1] : 0.0);
    return now - then;
}

static const double *window_start(const qf_chain *c, double *span)
{
    size_t oldest = qf_chain_ring_oldest(c);
    *span = c->st.time - c->ring.t[oldest];
    return c->ring.x + oldest * (c->co.n + 1);
}

/* An interface slides when it slipped by more than one period over the window: a locked
 * interface only oscillates within one well. */
static int sliding(const qf_chain *c, const double *x_then, size_t i)
{
    return fabs(window_slip(c, x_then, i)) > c->cfg.period;
}

/* Interfaces i < count that slipped by more than `period` since `then`: a branch-free loop
 * the compiler vectorises (an observation walks the whole chain). */
QF_MULTIVERSIONED
static uint64_t count_slipped(const double *restrict x, const double *restrict then,
                              size_t count, double period)
{
    uint64_t all = 0;
    for (size_t i = 0; i < count; i++)
        all += fabs((x[i] - x[i + 1]) - (then[i] - then[i + 1])) > period;
    return all;
}

static void count_sliding(const qf_chain *c, uint64_t *total, uint64_t *top)
{
    double span;
    const double *then = window_start(c, &span);
    size_t n = c->co.n;
    *total = count_slipped(c->x, then, n, c->cfg.period) + (uint64_t)sliding(c, then, n);
    uint64_t contiguous = 0;
    while (contiguous <= n && sliding(c, then, contiguous))
        contiguous++;
    *top = contiguous;
}

static void fill(const qf_chain *c, qf_observation *o)
{
    double span;
    size_t oldest = qf_chain_ring_oldest(c);
    window_start(c, &span);
    uint64_t total, top;
    count_sliding(c, &total, &top);
    double shear = span > 0 ? (c->st.tau_int - c->ring.tau[oldest]) / span : c->tau_top;
    qf_handle_blank_observation(o); /* NaN for the wear, which the chain does not know */
    o->step = c->st.step;
    o->time = c->st.time;
    o->sliding_velocity = c->v[0];
    o->normal_stress = c->drive.pressure;
    o->shear_stress = shear;
    o->friction_coefficient = shear / c->drive.pressure;
    o->layer_depth = c->cfg.spacing * (double)total;
    o->kinetic_energy = qf_chain_kinetic(c, c->v);
    o->potential_energy = qf_chain_potential(c, c->x) - c->pe0;
    o->input_work = c->st.w_in;
    o->dissipated_energy = c->st.w_diss;
}

void qf_chain_fill_observation(const qf_chain *c, qf_observation *o) { fill(c, o); }

qf_status qf_chain_observe(const qf_chain *c, qf_observation *obs)
{
    if (c == NULL || obs == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_observation full;
    fill(c, &full);
    return qf_sized_copy_out(obs, &full, sizeof full);
}

qf_status qf_chain_copy_array(const qf_chain *c, int which, double *buffer, size_t capacity,
                              size_t *count)
{
    if (c == NULL || count == NULL)
        return QF_ERR_NULL_ARGUMENT;
    size_t n1 = c->co.n + 1;
    if (which < QF_CHAIN_POSITIONS || which > QF_CHAIN_SLIDING)
        return QF_ERR_INVALID_ARGUMENT;
    *count = n1;
    if (buffer == NULL)
        return QF_OK;
    if (capacity < n1)
        return QF_ERR_BUFFER_TOO_SMALL;
    double span;
    const double *then = window_start(c, &span);
    for (size_t i = 0; i < n1; i++) {
        switch (which) {
        case QF_CHAIN_POSITIONS:
            buffer[i] = c->x[i];
            break;
        case QF_CHAIN_VELOCITIES:
            buffer[i] = c->v[i];
            break;
        case QF_CHAIN_MEAN_VELOCITIES:
            buffer[i] = span > 0 ? (c->x[i] - then[i]) / span : c->v[i];
            break;
        case QF_CHAIN_MEAN_SLIP_RATES:
            buffer[i] = span > 0 ? window_slip(c, then, i) / span
                                 : c->v[i] - (i < c->co.n ? c->v[i + 1] : 0.0);
            break;
        default:
            buffer[i] = sliding(c, then, i) ? 1.0 : 0.0;
            break;
        }
    }
    return QF_OK;
}

qf_status qf_chain_sliding_interfaces(const qf_chain *c, uint64_t *total,
                                      uint64_t *top_contiguous)
{
    if (c == NULL || total == NULL || top_contiguous == NULL)
        return QF_ERR_NULL_ARGUMENT;
    count_sliding(c, total, top_contiguous);
    return QF_OK;
}

/* Depth of the resting bulk from the window-averaged profile: 1 + the deepest sheet whose
 * net displacement over the window exceeds one period (the sliding criterion applied to the
 * sheet against the base), 0 when no sheet moved. */
static uint64_t first_resting_sheet(const qf_chain *c)
{
    double span;
    const double *then = window_start(c, &span);
    for (size_t n = c->co.n + 1; n-- > 0;)
        if (fabs(c->x[n] - then[n]) > c->cfg.period)
            return (uint64_t)n + 1;
    return 0;
}

size_t qf_chain_layer_size(void) { return sizeof(qf_chain_layer); }

qf_status qf_chain_layer_get(const qf_chain *c, qf_chain_layer *layer)
{
    if (c == NULL || layer == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_chain_layer full;
    full.struct_size = sizeof full;
    count_sliding(c, &full.sliding_interfaces, &full.top_sliding_interfaces);
    double a = c->cfg.spacing;
    full.layer_depth = a * (double)full.sliding_interfaces;
    full.surface_layer_depth = a * (double)full.top_sliding_interfaces;
    full.moving_depth = a * (double)first_resting_sheet(c);
    return qf_sized_copy_out(layer, &full, sizeof full);
}

size_t qf_chain_stats_size(void) { return sizeof(qf_chain_stats); }

qf_status qf_chain_stats_get(const qf_chain *c, qf_chain_stats *stats)
{
    if (c == NULL || stats == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_sized_copy_out(stats, &c->stats, sizeof c->stats);
}

qf_status qf_chain_state_hash(const qf_chain *c, uint64_t *hash)
{
    if (c == NULL || hash == NULL)
        return QF_ERR_NULL_ARGUMENT;
    size_t n1 = c->co.n + 1;
    uint64_t h = QF_HASH_INIT;
    const chain_state *st = &c->st;
    h = qf_hash_bytes(h, &st->time, sizeof st->time);
    h = qf_hash_bytes(h, &st->step, sizeof st->step);
    h = qf_hash_bytes(h, &st->w_in, sizeof st->w_in);
    h = qf_hash_bytes(h, &st->w_diss, sizeof st->w_diss);
    h = qf_hash_bytes(h, &st->tau_int, sizeof st->tau_int);
    h = qf_hash_bytes(h, c->x, n1 * sizeof *c->x);
    h = qf_hash_bytes(h, c->v, n1 * sizeof *c->v);
    *hash = h;
    return QF_OK;
}
