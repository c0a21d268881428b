/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The surface's checkpoint: its state as a table of fields for the core format
 * (docs/checkpoint.md): the heights and the spectrum with the flags that say which of them
 * is current (they are kept in sync lazily, and the stale one is saved as it is, so that a
 * load changes no bits), the clock, the drive's current values and the generator of the
 * transport's noise. The per-mode transition coefficients are a cache of (dt, D) and are
 * derived again after a load.
 */
#include <math.h>

#include "core/checkpoint.h"
#include "surface_internal.h"

QF_CKPT_SPAN_FN(heights, qf_surface, s, s->z, s->fft.n)
QF_CKPT_SPAN_FN(spectrum, qf_surface, s, s->spec, qf_surface_spec_len(&s->fft))
QF_CKPT_SPAN_FN(generator, qf_surface, s, gsl_rng_state(s->rng), gsl_rng_size(s->rng))

#define M(name, type, member) QF_CKPT_MEMBER(name, type, qf_surface, member)

static const qf_ckpt_field surface_fields[] = {
    M("time", QF_CKPT_F64, time),
    M("step", QF_CKPT_U64, step),
    QF_CKPT_ARRAY("heights", QF_CKPT_F64, heights),
    QF_CKPT_ARRAY("spectrum", QF_CKPT_F64, spectrum),
    M("heights_current", QF_CKPT_I32, z_valid),
    M("spectrum_current", QF_CKPT_I32, spec_valid),
    M("drive_velocity", QF_CKPT_F64, drive.velocity),
    M("drive_layer_depth", QF_CKPT_F64, drive.layer_depth),
    M("drive_shear_stress", QF_CKPT_F64, drive.shear_stress),
    M("drive_pressure", QF_CKPT_F64, drive.pressure),
    QF_CKPT_ARRAY("generator_mt19937", QF_CKPT_BYTES, generator),
};

QF_DEFINE_CHECKPOINT_HANDLE_OPS(surface)

static qf_status restored(void *handle, char *msg, size_t msg_size)
{
    qf_surface *s = handle;
    if (!(s->z_valid == 0 || s->z_valid == 1) || !(s->spec_valid == 0 || s->spec_valid == 1) ||
        !(s->z_valid || s->spec_valid))
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "surface checkpoint refused: heights_current = %d, "
                              "spectrum_current = %d: each 0 or 1, one of them 1",
                              s->z_valid, s->spec_valid);
    if (!isfinite(s->time) || s->time < 0)
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "surface checkpoint refused: time = %g s", s->time);
    s->dt_cached = NAN; /* the transition coefficients follow from dt and D again */
    s->d_cached = NAN;
    return QF_OK;
}

/* heights and spectrum, 8 bytes a value */
static double state_bytes(const void *cfg)
{
    const qf_surface_config *c = cfg;
    double side = (double)c->points, n = c->dimension == 2 ? side * side : side;
    return 8.0 * (n + (c->dimension == 2 ? 2.0 * n : n));
}

static const qf_ckpt_model surface_checkpoint = {
    "surface",
    &qf_surface_param_table,
    surface_fields,
    sizeof surface_fields / sizeof surface_fields[0],
    qf_surface_ckpt_create,
    qf_surface_ckpt_destroy,
    restored,
    state_bytes,
    NULL,
};

QF_DEFINE_CHECKPOINT_FUNCTIONS(surface, surface_checkpoint)
