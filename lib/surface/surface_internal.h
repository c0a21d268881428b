/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The surface's private state and helpers, shared by the files of lib/surface/. */
#ifndef QF_SURFACE_INTERNAL_H
#define QF_SURFACE_INTERNAL_H

#include <gsl/gsl_fft_complex.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_rng.h>

#include "core/handle.h"
#include "core/params.h"
#include "quasifluid/qf_surface.h"

extern const qf_param_table qf_surface_param_table;

/* Largest side accepted (1-D points, 2-D points per side) and largest map (points^2). */
#define QF_SURFACE_MAX_POINTS_1D (1u << 24)
#define QF_SURFACE_MAX_POINTS_2D 8192u

/* FFT plan over a periodic grid: 1-D real mixed-radix (halfcomplex storage, n doubles) or
 * 2-D complex mixed-radix by rows and columns (interleaved complex, 2 nx ny doubles). */
typedef struct surface_fft {
    int dim;
    size_t nx, ny, n; /* n = nx * ny */
    double lx, ly, dx, dy;
    gsl_fft_real_wavetable *rw;
    gsl_fft_halfcomplex_wavetable *hw;
    gsl_fft_real_workspace *rws;
    gsl_fft_complex_wavetable *cwx, *cwy;
    gsl_fft_complex_workspace *cwsx, *cwsy; /* GSL wants a workspace of the exact length */
} surface_fft;

/* Checks that an FFT side length is usable: even, >= 4, prime factors <= 7, <= max. */
qf_status qf_surface_check_side(const char *what, size_t n, size_t max, char *msg,
                                size_t msg_size);
/* Allocates a plan (sizes already checked); `with_inverse` 0 skips the 1-D inverse's table
 * (analysis only). Returns QF_ERR_OUT_OF_MEMORY on failure. */
qf_status qf_surface_fft_init(surface_fft *f, int dim, size_t nx, size_t ny, double lx,
                              double ly, int with_inverse);
void qf_surface_fft_free(surface_fft *f);
/* Doubles of spectrum storage: n (1-D halfcomplex) or 2n (2-D complex). */
size_t qf_surface_spec_len(const surface_fft *f);
/* Modes stored: n/2 + 1 (1-D) or n (2-D). */
size_t qf_surface_mode_count(const surface_fft *f);
/* zhat = dx (dy) * DFT(z); spec has qf_surface_spec_len doubles. */
void qf_surface_fft_forward(const surface_fft *f, const double *z, double *spec);
/* z = inverse of the above; work has qf_surface_spec_len doubles (spec is not modified). */
void qf_surface_fft_inverse(const surface_fft *f, const double *spec, double *z, double *work);
/* |q| of mode m (1/m) and the number of (+-) modes it stands for in Parseval sums. */
double qf_surface_mode_q(const surface_fft *f, size_t m, double *weight);
/* Pointers to the real and imaginary part of mode m (im NULL for a real-only mode). */
void qf_surface_mode_ptr(const surface_fft *f, double *spec, size_t m, double **re,
                         double **im);

/* The PSD model, resolved from a config. */
typedef struct surface_model {
    int dim;
    double q_l, q_r, q_s, exponent, c_r;
} surface_model;
double qf_surface_model_eval(const surface_model *m, double q);
/* Fills the model from a resolved config and normalises C_r to rms_height on the grid. */
qf_status qf_surface_model_from(const qf_surface_config *cfg, surface_model *m, char *msg,
                                size_t msg_size);

/* Validates and fills a full config with automatic values resolved. */
qf_status qf_surface_resolve(const qf_surface_config *cfg, qf_surface_config *full,
                             char *msg, size_t msg_size);

/* A spectrum computed from heights z / 2^z_exp on a grid of lengths L / 2^l_exp (exact
 * power-of-two scaling, so that extreme heights and lengths neither overflow the transform nor
 * lose precision); {0, 0} for a spectrum of the physical heights. */
typedef struct surface_scale {
    int z_exp, l_exp;
} surface_scale;

/* Per-mode spectrum to a PSD: spec -> (q, C, modes) arrays per mode or binned, physical units;
 * QF_ERR_OUT_OF_RANGE (message) if a q or C overflows, QF_ERR_BUFFER_TOO_SMALL. */
qf_status qf_surface_psd_from_spec(const surface_fft *f, double *spec, surface_scale sc,
                                   size_t bins, double *q, double *c, double *modes,
                                   size_t capacity, size_t *count, char *msg, size_t msg_size);
/* Statistics from a spectrum (mean from the q = 0 mode); QF_ERR_OUT_OF_RANGE (message) if
 * one overflows. */
qf_status qf_surface_stats_from_spec(const surface_fft *f, double *spec, surface_scale sc,
                                     qf_surface_stats *st, char *msg, size_t msg_size);
/* Multiplies z by the separable normalised Hann window (mean of w^2 = 1). */
void qf_surface_apply_hann(const surface_fft *f, double *z);

/* Fills spec with a realisation of the model: white noise -> FFT -> filter (work: n). */
void qf_surface_synthesise(const surface_fft *f, const surface_model *m, int exact,
                           gsl_rng *rng, double *spec, double *work);

struct qf_surface {
    qf_surface_config cfg; /* resolved */
    surface_fft fft;
    surface_model model;
    double *z;    /* heights, n */
    double *spec; /* spectrum, spec_len */
    double *work; /* scratch, spec_len */
    double *decay, *gain; /* per mode OU coefficients for (dt_cached, d_cached) */
    double dt_cached, d_cached;
    int z_valid, spec_valid;
    gsl_rng *rng;
    double time;
    uint64_t step;
    qf_drive drive;
    qf_handle core; /* callbacks, busy flag, last error */
};

/* Makes z (or spec) current from the other one. */
void qf_surface_sync_heights(qf_surface *s);
void qf_surface_sync_spec(qf_surface *s);

#endif
