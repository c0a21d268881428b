/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The readout window of mca_readouts.h: sampling as the steps run, and the steady readouts
 * (MSER-5 start, block-averaged means, profiles and layer thicknesses) when asked. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/message.h"
#include "core/sized.h"
#include "core/series.h"
#include "mca_layer.h"
#include "mca_pair_plastic.h"
#include "mca_readouts.h"
#include "mca_top.h"
#include "mca_window.h"

static void free_parts(mca_readouts *r)
{
    for (size_t k = 0; k < r->parts_used; k++)
        qf_mca_profile_free(&r->parts[k]);
    r->parts_used = 0;
    qf_mca_profile_free(&r->steady);
}

void qf_mca_readouts_close(qf_mca *m)
{
    mca_readouts *r = m->readouts;
    if (r == NULL)
        return;
    free_parts(r);
    free(r->time);
    free(r->events);
    free(r->strain);
    free(r);
    m->readouts = NULL;
}

/* No samples, parts of one sample; the series' room kept. */
static void empty(mca_readouts *r, uint64_t step)
{
    free_parts(r);
    r->count = 0;
    r->per_part = 1;
    r->last_step = step;
    r->computed = SIZE_MAX;
}

qf_status qf_mca_readouts_open(qf_mca *m, uint64_t every)
{
    mca_profile_layout layout;
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_status status = qf_mca_window_layout(m, &layout, msg, sizeof msg);
    if (status != QF_OK)
        return qf_handle_fail(&m->core, status, "qf_mca_readouts_start: %s", msg);
    mca_readouts *r = calloc(1, sizeof *r);
    if (r == NULL || (m->coeffs.switching && !(r->events = malloc(2 * m->n * sizeof *r->events))) ||
        (m->coeffs.pair_plastic && !(r->strain = malloc(m->n * sizeof *r->strain)))) {
        if (r) {
            free(r->events);
            free(r);
        }
        return qf_handle_fail(&m->core, QF_ERR_OUT_OF_MEMORY,
                              "qf_mca_readouts_start: out of memory");
    }
    qf_mca_readouts_close(m);
    r->every = every;
    r->layout = layout;
    empty(r, m->scalars.step);
    m->readouts = r;
    return QF_OK;
}

int qf_mca_readouts_due(const qf_mca *m, uint64_t step)
{
    return m->readouts != NULL && step % m->readouts->every == 0;
}

void qf_mca_readouts_discard(qf_mca *m)
{
    mca_readouts *r = m->readouts;
    if (r == NULL || r->last_step <= m->scalars.step)
        return; /* nothing was sampled after the restored state */
    empty(r, m->scalars.step);
    r->restarted = 1 + m->scalars.step;
}

/* Room for one more sample in the series (the five share one block). */
static int grow(mca_readouts *r)
{
    if (r->count < r->cap)
        return 1;
    size_t cap = r->cap ? 2 * r->cap : 256;
    double *block = malloc(5 * cap * sizeof *block);
    if (block == NULL)
        return 0;
    double **series[] = {&r->time, &r->mu, &r->shear, &r->pressure, &r->velocity};
    for (size_t k = 0; k < 5; k++) {
        if (r->count)
            memcpy(block + k * cap, *series[k], r->count * sizeof *block);
    }
    free(r->time);
    for (size_t k = 0; k < 5; k++)
        *series[k] = block + k * cap;
    r->cap = cap;
    return 1;
}

/* The part the next sample goes in: a new one when the last is full, after merging the
 * parts in pairs when all are in use. */
static qf_status next_part(mca_readouts *r, mca_profile **part)
{
    if (r->parts_used > 0 && r->parts[r->parts_used - 1].samples < r->per_part) {
        *part = &r->parts[r->parts_used - 1];
        return QF_OK;
    }
    if (r->parts_used == MCA_READOUTS_PARTS) {
        for (size_t j = 0; j < MCA_READOUTS_PARTS / 2; j++) {
            qf_mca_profile_merge(&r->parts[2 * j], &r->parts[2 * j + 1]);
            qf_mca_profile_free(&r->parts[2 * j + 1]);
            if (j > 0)
                r->parts[j] = r->parts[2 * j];
        }
        r->parts_used = MCA_READOUTS_PARTS / 2;
        r->per_part *= 2;
    }
    mca_profile *p = &r->parts[r->parts_used];
    qf_status status = qf_mca_profile_init(p, &r->layout, NULL, 0);
    if (status != QF_OK)
        return status;
    if (r->parts_used > 0)
        qf_mca_profile_continue(p, &r->parts[r->parts_used - 1]);
    r->parts_used++;
    *part = p;
    return QF_OK;
}

qf_status qf_mca_readouts_sample(qf_mca *m)
{
    mca_readouts *r = m->readouts;
    uint64_t step = m->scalars.step;
    if (r == NULL || step % r->every != 0 || step <= r->last_step)
        return QF_OK;
    mca_profile *part = NULL;
    qf_status status = grow(r) ? next_part(r, &part) : QF_ERR_OUT_OF_MEMORY;
    if (status != QF_OK)
        return qf_handle_fail(&m->core, status,
                              "out of memory for the readout window's sample after step %llu",
                              (unsigned long long)step);
    mca_profile_sample s;
    qf_mca_window_sample(m, &s);
    if (r->events) {
        for (size_t i = 0; i < m->n; i++) {
            r->events[i] = (uint64_t)m->pair_breaks[i];
            r->events[m->n + i] = (uint64_t)m->pair_welds[i];
        }
        s.breaks = r->events;
        s.welds = r->events + m->n;
    }
    if (r->strain) {
        for (size_t i = 0; i < m->n; i++)
            r->strain[i] = qf_mca_pair_plastic_strain(m, i);
        s.plastic_strain = r->strain;
    }
    char msg[QF_ERROR_MESSAGE_SIZE];
    status = qf_mca_profile_add(part, &s, msg, sizeof msg);
    if (status != QF_OK)
        return qf_handle_fail(&m->core, status, "readout window after step %llu: %s",
                              (unsigned long long)step, msg);
    double area = m->scalars.lx * m->coeffs.tz;
    double shear = -m->scalars.top_fx / area;
    size_t k = r->count++;
    r->time[k] = m->scalars.time;
    r->shear[k] = shear;
    r->pressure[k] = m->drive.pressure;
    r->mu[k] = shear / m->drive.pressure;
    r->velocity[k] = m->drive.velocity * qf_mca_ramp(m, m->scalars.time);
    r->last_step = step;
    return QF_OK;
}

static double mean_of(const double *x, size_t n)
{
    double sum = 0.0;
    for (size_t k = 0; k < n; k++)
        sum += x[k];
    return sum / (double)n;
}

#define REASON(res, ...) snprintf((res)->reason, sizeof (res)->reason, __VA_ARGS__)

/* The profiles from the first part that starts at or after sample `start`; 0 and the reason
 * when there is none. */
static int steady_profiles(mca_readouts *r, size_t start, qf_mca_readouts *res)
{
    size_t first = (start + r->per_part - 1) / r->per_part;
    if (first >= r->parts_used) {
        REASON(res, "the steady part starts at sample %zu, after the last of the profiles' "
                    "parts of %zu samples began: run longer", start, r->per_part);
        return 0;
    }
    if (qf_mca_profile_init(&r->steady, &r->layout, NULL, 0) != QF_OK) {
        REASON(res, "out of memory for the steady profiles");
        return 0;
    }
    for (size_t k = first; k < r->parts_used; k++)
        qf_mca_profile_merge(&r->steady, &r->parts[k]);
    res->profile_from = r->time[first * r->per_part];
    return 1;
}

/* The layer thicknesses and the domain's break and weld rates from the steady profiles. */
static void layer_readouts(mca_readouts *r, qf_mca_readouts *res)
{
    size_t bins = r->layout.bins, count;
    double *y = malloc(3 * bins * sizeof *y);
    if (y == NULL) {
        REASON(res, "out of memory for the layer thickness");
        return;
    }
    double *v = y + bins, *rate = v + bins;
    for (size_t b = 0; b < bins; b++)
        y[b] = r->layout.origin + (double)b * r->layout.pitch;
    qf_mca_profile_get(&r->steady, MCA_PROFILE_VELOCITY, v, bins, &count);
    const int which[2] = {MCA_PROFILE_BREAK_RATE, MCA_PROFILE_WELD_RATE};
    double *total[2] = {&res->break_rate, &res->weld_rate};
    for (int k = 0; k < 2; k++) {
        qf_mca_profile_get(&r->steady, which[k], rate, bins, &count);
        *total[k] = 0.0;
        for (size_t b = 0; b < bins; b++)
            *total[k] += rate[b]; /* NaN without pair switching */
    }
    mca_layer layer;
    char msg[QF_ERROR_MESSAGE_SIZE];
    if (qf_mca_layer_measure(y, v, bins, res->sliding_velocity, &layer, msg, sizeof msg) ==
        QF_OK) {
        res->layer_depth = layer.width;
        res->layer_depth_integral = layer.integral;
        res->layer_lower = layer.lower;
        res->layer_upper = layer.upper;
    } else {
        REASON(res, "steady velocity profile: %.280s", msg);
    }
    free(y);
}

/* Readouts with every value NaN (the counts 0, no reason yet). */
static void blank(const qf_mca *m, qf_mca_readouts *res)
{
    double *fields[] = {&res->window_start,  &res->window_end,
                        &res->steady_from,   &res->profile_from,
                        &res->friction_coefficient, &res->friction_coefficient_error,
                        &res->shear_stress,  &res->shear_stress_error,
                        &res->normal_stress, &res->sliding_velocity,
                        &res->layer_depth,   &res->layer_depth_integral,
                        &res->layer_lower,   &res->layer_upper,
                        &res->break_rate,    &res->weld_rate,
                        &res->current_friction_coefficient};
    memset(res, 0, sizeof *res);
    for (size_t k = 0; k < sizeof fields / sizeof fields[0]; k++)
        *fields[k] = NAN;
    res->struct_size = sizeof *res;
    res->eq1_layer_depth = m->cfg.viscosity * m->drive.velocity / m->cfg.ultimate_strength;
}

/* The steady readouts of the samples so far. */
static void compute(const qf_mca *m, mca_readouts *r, qf_mca_readouts *res)
{
    blank(m, res);
    res->every_n_steps = r->every;
    res->samples = r->count;
    qf_mca_profile_free(&r->steady);
    if (r->count > 0) {
        res->window_start = r->time[0];
        res->window_end = r->time[r->count - 1];
        res->current_friction_coefficient = r->mu[r->count - 1];
    }
    if (r->count < MCA_READOUTS_MIN_SAMPLES) {
        int n = REASON(res, "%zu samples in the readout window; the steady start needs %d",
                       r->count, MCA_READOUTS_MIN_SAMPLES);
        if (r->restarted && n > 0 && (size_t)n < sizeof res->reason)
            snprintf(res->reason + n, sizeof res->reason - (size_t)n,
                     " (the window lost its samples when a call failed and restored step %llu)",
                     (unsigned long long)(r->restarted - 1));
        return;
    }
    /* The drive is steady only after its ramp: the search starts at the first sample there. */
    size_t ramped = 0;
    while (ramped < r->count && r->time[ramped] < m->cfg.ramp_time)
        ramped++;
    if (r->count - ramped < MCA_READOUTS_MIN_SAMPLES) {
        REASON(res, "%zu samples after the velocity ramp ends (t = %.6g s); the steady start "
                    "needs %d: run longer", r->count - ramped, m->cfg.ramp_time,
               MCA_READOUTS_MIN_SAMPLES);
        return;
    }
    qf_series_steady_mean sm;
    char msg[QF_ERROR_MESSAGE_SIZE];
    size_t n = r->count - ramped;
    qf_status status = qf_series_steady_mean_of(r->mu + ramped, n, &sm, msg, sizeof msg);
    size_t start = ramped + sm.steady.start;
    if (status == QF_OK && !sm.steady.steady) {
        REASON(res, "no steady state: MSER-5 puts the end of the transient at sample %zu of "
                    "%zu (t = %.6g s), beyond the first half of the friction coefficient's "
                    "series after the ramp: run longer", start, r->count, r->time[start]);
        return;
    }
    if (status != QF_OK) {
        REASON(res, "friction coefficient: %.280s", msg);
        return;
    }
    n = r->count - start;
    qf_series_mean shear;
    status = qf_series_block_mean(r->shear + start, n, &shear, msg, sizeof msg);
    if (status != QF_OK) {
        REASON(res, "shear stress: %.280s", msg);
        return;
    }
    res->steady = 1;
    res->steady_samples = n;
    res->steady_from = r->time[start];
    res->friction_coefficient = sm.mean.mean;
    res->friction_coefficient_error = sm.mean.error;
    res->error_settled = sm.mean.plateau && shear.plateau;
    res->shear_stress = shear.mean;
    res->shear_stress_error = shear.error;
    res->normal_stress = mean_of(r->pressure + start, n);
    res->sliding_velocity = mean_of(r->velocity + start, n);
    if (steady_profiles(r, start, res))
        layer_readouts(r, res);
}

const qf_mca_readouts *qf_mca_readouts_now(const qf_mca *m, const mca_profile **steady)
{
    mca_readouts *r = m->readouts;
    if (r == NULL)
        return NULL;
    if (r->computed != r->count) {
        compute(m, r, &r->result);
        r->computed = r->count;
    }
    if (steady)
        *steady = r->steady.sums ? &r->steady : NULL;
    return &r->result;
}

/* The public calls (qf_mca.h). */

qf_status qf_mca_readouts_start(qf_mca *m, uint64_t every_n_steps)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, "qf_mca_readouts_start");
    if (status != QF_OK)
        return status;
    if (every_n_steps == 0)
        return qf_handle_fail(&m->core, QF_ERR_INVALID_ARGUMENT,
                              "qf_mca_readouts_start: every_n_steps = 0: must be >= 1");
    return qf_mca_readouts_open(m, every_n_steps);
}

qf_status qf_mca_readouts_stop(qf_mca *m)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, "qf_mca_readouts_stop");
    if (status == QF_OK)
        qf_mca_readouts_close(m);
    return status;
}

size_t qf_mca_readouts_size(void) { return sizeof(qf_mca_readouts); }

qf_status qf_mca_readouts_get(const qf_mca *m, qf_mca_readouts *out)
{
    if (m == NULL || out == NULL)
        return QF_ERR_NULL_ARGUMENT;
    const qf_mca_readouts *now = qf_mca_readouts_now(m, NULL);
    qf_mca_readouts none;
    if (now == NULL) {
        blank(m, &none);
        snprintf(none.reason, sizeof none.reason,
                 "no readout window: open one with qf_mca_readouts_start");
        now = &none;
    }
    return qf_sized_copy_out(out, now, sizeof *now);
}

qf_status qf_mca_profile_copy(const qf_mca *m, int which, double *buffer, size_t capacity,
                              size_t *count)
{
    if (m == NULL || count == NULL)
        return QF_ERR_NULL_ARGUMENT;
    if (which < QF_MCA_PROFILE_DEPTH || which > QF_MCA_PROFILE_ROW_DISPLACEMENT)
        return QF_ERR_INVALID_ARGUMENT;
    const mca_profile *steady = NULL;
    if (qf_mca_readouts_now(m, &steady) == NULL)
        return QF_ERR_NOT_SUPPORTED;
    const mca_profile_layout *l = &m->readouts->layout;
    size_t len = which == QF_MCA_PROFILE_ROW_DISPLACEMENT ? l->rows : l->bins;
    *count = len;
    if (buffer == NULL)
        return QF_OK;
    if (capacity < len)
        return QF_ERR_BUFFER_TOO_SMALL;
    if (which == QF_MCA_PROFILE_DEPTH) {
        /* The flat interface lies between rows rows/2 - 1 and rows/2 (docs/mca-scene.md). */
        double interface = ((double)(m->cfg.rows / 2) - 0.5) * l->pitch;
        for (size_t b = 0; b < len; b++)
            buffer[b] = interface - (l->origin + (double)b * l->pitch);
        return QF_OK;
    }
    if (steady == NULL) {
        for (size_t b = 0; b < len; b++)
            buffer[b] = NAN;
        return QF_OK;
    }
    /* The public profiles after the depth are the accumulator's readouts in their order. */
    _Static_assert(QF_MCA_PROFILE_VELOCITY - 1 == MCA_PROFILE_VELOCITY &&
                       QF_MCA_PROFILE_ROW_DISPLACEMENT - 1 == MCA_PROFILE_ROW_DISPLACEMENT,
                   "the public profiles follow the accumulator's readouts");
    return qf_mca_profile_get(steady, which - 1, buffer, capacity, count);
}
