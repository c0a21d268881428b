/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The window accumulator of mca_profile.h: sums per bin and per initial row over the samples;
 * the means are formed when read. Averages per bin are over automaton-samples (an automaton
 * counts in every sample it sits in the bin), so a bin's mean velocity is the mean over x and
 * over the window of the velocities of whatever automata pass through it.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/message.h"
#include "mca_profile.h"

/* The per-bin sums, in this order, then one per initial row. */
enum { S_COUNT, S_VX, S_FOREIGN, S_PLASTIC, S_KINETIC, S_BREAKS, S_WELDS, S_PER_BIN };

static size_t bin_of(const mca_profile_layout *l, double y)
{
    double f = floor((y - l->origin) / l->pitch + 0.5);
    return (size_t)fmin(fmax(f, 0.0), (double)(l->bins - 1));
}

static double *bin_sums(const mca_profile *p, int what)
{
    return p->sums + (size_t)what * p->layout.bins;
}

qf_status qf_mca_profile_init(mca_profile *p, const mca_profile_layout *l, char *msg,
                              size_t msg_size)
{
    if (p == NULL || l == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT, "profile: NULL argument");
    memset(p, 0, sizeof *p);
    if (l->y0 == NULL || l->body == NULL || l->row == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "profile: the layout's y0, body and row arrays are required");
    if (l->bins == 0 || l->rows == 0)
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "profile: bins = %zu, rows = %zu: both must be >= 1", l->bins,
                              l->rows);
    if (!isfinite(l->origin) || !(l->pitch > 0) || !isfinite(l->pitch))
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "profile: origin = %g m, pitch = %g m: finite, pitch > 0",
                              l->origin, l->pitch);
    if (!(l->mass > 0) || !isfinite(l->mass) || !(l->inertia >= 0) || !isfinite(l->inertia))
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "profile: mass = %g kg, inertia = %g kg m^2: finite, mass > 0, "
                              "inertia >= 0",
                              l->mass, l->inertia);
    for (size_t i = 0; i < l->n; i++) {
        if (!isfinite(l->y0[i]))
            return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                                  "profile: initial height of automaton %zu = %g", i, l->y0[i]);
        if (l->row[i] < 0 || (size_t)l->row[i] >= l->rows)
            return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                                  "profile: automaton %zu has row %d, not in 0 .. %zu", i,
                                  (int)l->row[i], l->rows - 1);
        if (l->body[i] < 0 || l->body[i] > MCA_PROFILE_MAX_BODY)
            return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                                  "profile: automaton %zu has body %d, not in 0 .. %d", i,
                                  (int)l->body[i], MCA_PROFILE_MAX_BODY);
    }
    p->layout = *l;
    p->majority = malloc(l->bins * sizeof *p->majority);
    p->sums = calloc(S_PER_BIN * l->bins + l->rows, sizeof *p->sums);
    p->last = calloc(2 * (l->n ? l->n : 1), sizeof *p->last);
    /* The majority body of each bin at t = 0, from a table of automata per bin and body. */
    size_t bodies = 1;
    for (size_t i = 0; i < l->n; i++)
        bodies = (size_t)l->body[i] + 1 > bodies ? (size_t)l->body[i] + 1 : bodies;
    size_t *table = calloc(l->bins * bodies, sizeof *table);
    if (!p->majority || !p->sums || !p->last || !table) {
        free(table);
        qf_mca_profile_free(p);
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY, "profile: out of memory");
    }
    for (size_t i = 0; i < l->n; i++)
        table[bin_of(l, l->y0[i]) * bodies + (size_t)l->body[i]]++;
    for (size_t b = 0; b < l->bins; b++) {
        int32_t best = -1; /* ties go to the smaller id */
        size_t best_count = 0;
        for (size_t k = 0; k < bodies; k++)
            if (table[b * bodies + k] > best_count) {
                best = (int32_t)k;
                best_count = table[b * bodies + k];
            }
        p->majority[b] = best;
    }
    free(table);
    return QF_OK;
}

void qf_mca_profile_free(mca_profile *p)
{
    if (p == NULL)
        return;
    free(p->majority);
    free(p->sums);
    free(p->last);
    p->majority = NULL;
    p->sums = NULL;
    p->last = NULL;
}

/* The checks of a sample, before anything is added. */
static qf_status check_sample(const mca_profile *p, const mca_profile_sample *s, char *msg,
                              size_t msg_size)
{
    const mca_profile_layout *l = &p->layout;
    if (s->y == NULL || s->vx == NULL || s->vy == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "profile: a sample needs y, vx and vy");
    int baseline = p->samples > 0 || p->continued;
    if (!isfinite(s->time) || (baseline && !(s->time > p->last_time)))
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "profile: sample time %.9g s must be finite and after the "
                              "previous sample's %.9g s",
                              s->time, p->last_time);
    int switching = s->breaks != NULL && s->welds != NULL;
    if ((s->breaks != NULL) != (s->welds != NULL) || (baseline && switching != p->switching))
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "profile: break and weld counters must be given together, in "
                              "every sample of a window or in none");
    for (size_t i = 0; i < l->n; i++) {
        if (!isfinite(s->y[i]))
            return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                                  "profile: height of automaton %zu = %g at t = %.9g s", i,
                                  s->y[i], s->time);
        if (switching && baseline &&
            (s->breaks[i] < p->last[2 * i] || s->welds[i] < p->last[2 * i + 1]))
            return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                                  "profile: the break or weld counter of automaton %zu "
                                  "decreased at t = %.9g s",
                                  i, s->time);
    }
    return QF_OK;
}

qf_status qf_mca_profile_add(mca_profile *p, const mca_profile_sample *s, char *msg,
                             size_t msg_size)
{
    if (p == NULL || s == NULL || p->sums == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT, "profile: NULL argument");
    qf_status status = check_sample(p, s, msg, msg_size);
    if (status != QF_OK)
        return status;
    const mca_profile_layout *l = &p->layout;
    int switching = s->breaks != NULL;
    double *count = bin_sums(p, S_COUNT), *vx = bin_sums(p, S_VX);
    double *foreign = bin_sums(p, S_FOREIGN), *plastic = bin_sums(p, S_PLASTIC);
    double *kinetic = bin_sums(p, S_KINETIC), *breaks = bin_sums(p, S_BREAKS);
    double *welds = bin_sums(p, S_WELDS), *msd = bin_sums(p, S_PER_BIN);
    for (size_t i = 0; i < l->n; i++) {
        size_t b = bin_of(l, s->y[i]);
        double w = s->omega ? s->omega[i] : 0.0;
        count[b] += 1.0;
        vx[b] += s->vx[i];
        foreign[b] += l->body[i] != p->majority[b];
        plastic[b] += s->plastic_strain ? s->plastic_strain[i] : 0.0;
        kinetic[b] += 0.5 * l->mass * (s->vx[i] * s->vx[i] + s->vy[i] * s->vy[i]) +
                      0.5 * l->inertia * w * w;
        double dy = s->y[i] - l->y0[i];
        msd[l->row[i]] += dy * dy;
        if (switching) {
            /* Each event is counted by both of its automata: half a count at each end. */
            if (p->samples > 0 || p->continued) {
                breaks[b] += 0.5 * (double)(s->breaks[i] - p->last[2 * i]);
                welds[b] += 0.5 * (double)(s->welds[i] - p->last[2 * i + 1]);
            }
            p->last[2 * i] = s->breaks[i];
            p->last[2 * i + 1] = s->welds[i];
        }
    }
    if (p->samples == 0 && !p->continued)
        p->first_time = s->time;
    p->last_time = s->time;
    p->switching = switching;
    p->samples++;
    return QF_OK;
}

void qf_mca_profile_continue(mca_profile *p, const mca_profile *prev)
{
    memcpy(p->last, prev->last, 2 * (p->layout.n ? p->layout.n : 1) * sizeof *p->last);
    p->first_time = p->last_time = prev->last_time;
    p->switching = prev->switching;
    p->continued = prev->samples > 0 || prev->continued;
}

void qf_mca_profile_merge(mca_profile *into, const mca_profile *later)
{
    const mca_profile_layout *l = &into->layout;
    size_t sums = S_PER_BIN * l->bins + l->rows;
    for (size_t k = 0; k < sums; k++)
        into->sums[k] += later->sums[k];
    if (into->samples == 0 && !into->continued) {
        into->first_time = later->first_time;
        into->continued = later->continued;
    }
    memcpy(into->last, later->last, 2 * (l->n ? l->n : 1) * sizeof *into->last);
    into->samples += later->samples;
    into->last_time = later->last_time;
    into->switching = later->switching;
}

qf_status qf_mca_profile_get(const mca_profile *p, int which, double *out, size_t capacity,
                             size_t *count)
{
    if (p == NULL || count == NULL || p->sums == NULL)
        return QF_ERR_NULL_ARGUMENT;
    if (which < 0 || which >= MCA_PROFILE_READOUTS)
        return QF_ERR_INVALID_ARGUMENT;
    const mca_profile_layout *l = &p->layout;
    size_t len = which == MCA_PROFILE_ROW_DISPLACEMENT ? l->rows : l->bins;
    *count = len;
    if (out == NULL)
        return QF_OK;
    if (capacity < len)
        return QF_ERR_BUFFER_TOO_SMALL;
    if (which == MCA_PROFILE_ROW_DISPLACEMENT) {
        /* Automata per initial row: fixed, counted from the layout. */
        const double *msd = bin_sums(p, S_PER_BIN);
        for (size_t r = 0; r < len; r++)
            out[r] = 0.0;
        for (size_t i = 0; i < l->n; i++)
            out[l->row[i]] += 1.0;
        for (size_t r = 0; r < len; r++)
            out[r] = out[r] > 0 && p->samples > 0 ? msd[r] / (out[r] * (double)p->samples)
                                                  : NAN;
        return QF_OK;
    }
    const double *n = bin_sums(p, S_COUNT);
    double span = p->last_time - p->first_time;
    int rates = p->switching && p->samples > (p->continued ? 0u : 1u);
    static const int sum_of[] = {
        [MCA_PROFILE_VELOCITY] = S_VX,          [MCA_PROFILE_MIXING] = S_FOREIGN,
        [MCA_PROFILE_PLASTIC_STRAIN] = S_PLASTIC, [MCA_PROFILE_KINETIC_ENERGY] = S_KINETIC,
        [MCA_PROFILE_BREAK_RATE] = S_BREAKS,    [MCA_PROFILE_WELD_RATE] = S_WELDS,
        [MCA_PROFILE_OCCUPANCY] = S_COUNT,
    };
    const double *sum = bin_sums(p, sum_of[which]);
    for (size_t b = 0; b < len; b++) {
        switch (which) {
        case MCA_PROFILE_BREAK_RATE:
        case MCA_PROFILE_WELD_RATE:
            out[b] = rates ? sum[b] / span : NAN;
            break;
        case MCA_PROFILE_OCCUPANCY:
            out[b] = p->samples > 0 ? n[b] / (double)p->samples : NAN;
            break;
        case MCA_PROFILE_MIXING:
            out[b] = n[b] > 0 && p->majority[b] >= 0 ? sum[b] / n[b] : NAN;
            break;
        default:
            out[b] = n[b] > 0 ? sum[b] / n[b] : NAN;
        }
    }
    return QF_OK;
}
