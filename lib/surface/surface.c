/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The surface handle: creation, realisations, heights in and out, the handle's PSD and
 * statistics. Heights and spectrum are kept lazily in sync (whichever was written last). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/hash.h"
#include "core/message.h"
#include "core/sized.h"
#include "surface_internal.h"

void qf_surface_destroy(qf_surface *s)
{
    if (s == NULL || s->core.busy)
        return;
    qf_surface_fft_free(&s->fft);
    if (s->rng)
        gsl_rng_free(s->rng);
    free(s->z);
    free(s->spec);
    free(s->work);
    free(s->decay);
    free(s->gain);
    free(s);
}

void qf_surface_sync_heights(qf_surface *s)
{
    if (!s->z_valid) {
        qf_surface_fft_inverse(&s->fft, s->spec, s->z, s->work);
        s->z_valid = 1;
    }
}

void qf_surface_sync_spec(qf_surface *s)
{
    if (!s->spec_valid) {
        qf_surface_fft_forward(&s->fft, s->z, s->spec);
        s->spec_valid = 1;
    }
}

static void start(qf_surface *s)
{
    if (s->cfg.initial == QF_SURFACE_INITIAL_FLAT) {
        memset(s->z, 0, s->fft.n * sizeof *s->z);
        memset(s->spec, 0, qf_surface_spec_len(&s->fft) * sizeof *s->spec);
    } else {
        qf_surface_synthesise(&s->fft, &s->model,
                              s->cfg.amplitude_distribution == QF_SURFACE_EXACT, s->rng,
                              s->spec, s->work);
    }
    s->spec_valid = 1;
    s->z_valid = s->cfg.initial == QF_SURFACE_INITIAL_FLAT;
    s->time = 0;
    s->step = 0;
}

qf_status qf_surface_create(const qf_surface_config *cfg, qf_surface **out, char *msg,
                            size_t msg_size)
{
    if (out == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "qf_surface_create: the handle pointer is NULL");
    *out = NULL;
    qf_surface_config full;
    qf_status status = qf_surface_resolve(cfg, &full, msg, msg_size);
    if (status != QF_OK)
        return status;
    qf_surface *s = calloc(1, sizeof *s);
    if (s == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for a surface");
    s->cfg = full;
    s->cfg.last_error[0] = '\0';
    qf_surface_model_from(&s->cfg, &s->model, NULL, 0);
    size_t n = (size_t)full.points;
    int dim = (int)full.dimension;
    int ok = qf_surface_fft_init(&s->fft, dim, n, dim == 2 ? n : 1, full.length,
                                 full.length, 1) == QF_OK;
    if (ok) {
        size_t len = qf_surface_spec_len(&s->fft);
        s->z = malloc(s->fft.n * sizeof *s->z);
        s->spec = malloc(len * sizeof *s->spec);
        s->work = malloc(len * sizeof *s->work);
        ok = s->z && s->spec && s->work;
    }
    if (ok)
        ok = (s->rng = gsl_rng_alloc(gsl_rng_mt19937)) != NULL;
    if (!ok) {
        qf_surface_destroy(s);
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for a surface of %zu x %zu points", n,
                              dim == 2 ? n : (size_t)1);
    }
    gsl_rng_set(s->rng, (unsigned long)s->cfg.seed);
    s->drive.struct_size = sizeof s->drive;
    s->drive.velocity = s->cfg.velocity;
    s->drive.layer_depth = s->cfg.layer_depth;
    s->drive.shear_stress = NAN;
    s->drive.pressure = NAN;
    qf_handle_init(&s->core, "surface");
    s->dt_cached = NAN;
    s->d_cached = NAN;
    start(s);
    *out = s;
    return QF_OK;
}

const char *qf_surface_last_error(const qf_surface *s) { return s ? s->core.last_error : ""; }

qf_status qf_surface_get_config(const qf_surface *s, qf_surface_config *cfg)
{
    if (s == NULL || cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_params_copy_out(&qf_surface_param_table, &s->cfg, cfg);
}

qf_status qf_surface_generate(qf_surface *s)
{
    if (s == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&s->core, "qf_surface_generate");
    if (status != QF_OK)
        return status;
    qf_surface_synthesise(&s->fft, &s->model, s->cfg.amplitude_distribution == QF_SURFACE_EXACT,
                          s->rng, s->spec, s->work);
    s->spec_valid = 1;
    s->z_valid = 0;
    return QF_OK;
}

qf_status qf_surface_reset(qf_surface *s)
{
    if (s == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&s->core, "qf_surface_reset");
    if (status != QF_OK)
        return status;
    start(s);
    return QF_OK;
}

qf_status qf_surface_shape(const qf_surface *s, size_t *nx, size_t *ny)
{
    if (s == NULL || nx == NULL || ny == NULL)
        return QF_ERR_NULL_ARGUMENT;
    *nx = s->fft.nx;
    *ny = s->fft.ny;
    return QF_OK;
}

/* Reading functions bring the lazily kept representation up to date: logically const. */
static qf_surface *mutable_cache(const qf_surface *s) { return (qf_surface *)s; }

qf_status qf_surface_copy_heights(const qf_surface *s, double *buffer, size_t capacity,
                                  size_t *count)
{
    if (s == NULL || count == NULL)
        return QF_ERR_NULL_ARGUMENT;
    *count = s->fft.n;
    if (buffer == NULL)
        return QF_OK;
    if (capacity < s->fft.n)
        return QF_ERR_BUFFER_TOO_SMALL;
    qf_surface_sync_heights(mutable_cache(s));
    memcpy(buffer, s->z, s->fft.n * sizeof *buffer);
    return QF_OK;
}

qf_status qf_surface_set_heights(qf_surface *s, const double *heights, size_t count)
{
    if (s == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&s->core, "qf_surface_set_heights");
    if (status != QF_OK)
        return status;
    if (heights == NULL)
        return qf_handle_fail(&s->core, QF_ERR_NULL_ARGUMENT,
                              "qf_surface_set_heights: the heights pointer is NULL");
    if (count != s->fft.n)
        return qf_handle_fail(&s->core, QF_ERR_INVALID_ARGUMENT,
                              "qf_surface_set_heights: count = %zu: the surface has %zu x %zu "
                              "= %zu points",
                              count, s->fft.nx, s->fft.ny, s->fft.n);
    for (size_t i = 0; i < count; i++)
        if (!isfinite(heights[i]))
            return qf_handle_fail(&s->core, QF_ERR_INVALID_ARGUMENT,
                                  "qf_surface_set_heights: height %zu = %g m: must be finite", i,
                                  heights[i]);
    memcpy(s->z, heights, count * sizeof *heights);
    s->z_valid = 1;
    s->spec_valid = 0;
    return QF_OK;
}

/* The PSD of a spectrum of the handle's heights; a failure is the handle's last error. */
static qf_status psd_of(qf_surface *m, double *spec, double *q, double *c, double *modes,
                        size_t capacity, size_t *count)
{
    char msg[QF_ERROR_MESSAGE_SIZE];
    surface_scale physical = {0, 0};
    qf_status status = qf_surface_psd_from_spec(&m->fft, spec, physical,
                                                (size_t)m->cfg.psd_bins, q, c, modes, capacity,
                                                count, msg, sizeof msg);
    return status == QF_OK ? status : qf_handle_fail(&m->core, status, "%s", msg);
}

qf_status qf_surface_copy_psd(const qf_surface *s, double *q, double *c, double *modes,
                              size_t capacity, size_t *count)
{
    if (s == NULL || count == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_surface *m = mutable_cache(s);
    double *spec = NULL;
    if (s->cfg.window == QF_SURFACE_WINDOW_HANN) {
        qf_surface_sync_heights(m);
        double *buf = malloc((s->fft.n + qf_surface_spec_len(&s->fft)) * sizeof *buf);
        if (buf == NULL)
            return QF_ERR_OUT_OF_MEMORY;
        qf_status status;
        double mean = 0;
        for (size_t i = 0; i < s->fft.n; i++)
            mean += s->z[i];
        mean /= (double)s->fft.n;
        for (size_t i = 0; i < s->fft.n; i++)
            buf[i] = s->z[i] - mean;
        qf_surface_apply_hann(&s->fft, buf);
        spec = buf + s->fft.n;
        qf_surface_fft_forward(&s->fft, buf, spec);
        status = psd_of(m, spec, q, c, modes, capacity, count);
        free(buf);
        return status;
    }
    qf_surface_sync_spec(m);
    return psd_of(m, m->spec, q, c, modes, capacity, count);
}

qf_status qf_surface_stats_get(const qf_surface *s, qf_surface_stats *stats)
{
    if (s == NULL || stats == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_surface *m = mutable_cache(s);
    qf_surface_sync_spec(m);
    qf_surface_stats st;
    char msg[QF_ERROR_MESSAGE_SIZE];
    surface_scale physical = {0, 0};
    qf_status status = qf_surface_stats_from_spec(&s->fft, s->spec, physical, &st, msg,
                                                  sizeof msg);
    if (status != QF_OK)
        return qf_handle_fail(&m->core, status, "%s", msg);
    return qf_sized_copy_out(stats, &st, sizeof st);
}

qf_status qf_surface_state_hash(const qf_surface *s, uint64_t *hash)
{
    if (s == NULL || hash == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_surface_sync_heights(mutable_cache(s));
    uint64_t h = QF_HASH_INIT;
    h = qf_hash_bytes(h, &s->time, sizeof s->time);
    h = qf_hash_bytes(h, &s->step, sizeof s->step);
    h = qf_hash_bytes(h, s->z, s->fft.n * sizeof *s->z);
    *hash = h;
    return QF_OK;
}
