/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file qf_surface.h
 * @brief Surface topography: self-affine rough profiles and maps by Fourier filtering, their
 *        power spectral analysis, and the stochastic transport model of Popov & Psakhie (2006)
 *        §6 (docs/physics-surface.md).
 *
 * Conventions (docs/physics-surface.md §1). A 1-D profile of length L has N points, dx = L/N, periodic.
 * Its transform is zhat(q_k) = dx sum_j z_j exp(-i q_k x_j), q_k = 2 pi k / L, and its PSD is
 * C1D(q) = |zhat(q)|^2 / L (m^3), so that h_rms^2 = (1/pi) Int_0^inf C1D dq; on the grid
 * h_rms^2 = (1/L) sum_{k != 0} C1D(q_k) over positive and negative k (Parseval). A 2-D map of
 * Lx x Ly (A = Lx Ly, nx = ny = N points per side) has C2D = |zhat|^2 / A (m^4) and
 * h_rms^2 = (1/2 pi) Int_0^inf q C2D dq.
 *
 * PSD model: C(q) = C_r for q_L <= q < q_r, C_r (q/q_r)^(-1-2H) (1-D; -2-2H in 2-D) for
 * q_r <= q <= q_s, 0 otherwise, with q_L = 2 pi/long_cutoff_wavelength, q_r = 2 pi /
 * rolloff_wavelength, q_s = 2 pi / short_cutoff_wavelength. C_r is chosen so that the
 * expected h_rms over the grid's modes equals `rms_height` exactly (discrete sum, not the
 * continuum integral).
 *
 * Evolution (docs/physics-surface.md §4, a reconstruction, our proposal): dz/dt = -D (-Laplacian)^(order/2) z + xi,
 * <xi(x,t) xi(x',t')> = Gamma delta(x-x') delta(t-t'). Each Fourier mode is an independent
 * Ornstein-Uhlenbeck process with rate lambda = D |q|^order; a step uses its exact transition
 * (decay exp(-lambda dt), added variance Gamma A (1-exp(-2 lambda dt))/(2 lambda)), so any dt
 * is stable and the ensemble PSD equals (Gamma/(2 lambda))(1 - exp(-2 lambda t)) from a flat
 * start, for every dt. The mean height (q = 0) performs a random walk (normal transfer).
 *
 * A handle is used by one thread at a time; distinct handles are independent.
 */
#ifndef QUASIFLUID_QF_SURFACE_H
#define QUASIFLUID_QF_SURFACE_H

#include "qf_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Opaque handle of a surface. */
typedef struct qf_surface qf_surface;

/** Random amplitudes of the generator ("amplitude_distribution"). */
typedef enum qf_surface_amplitude {
    QF_SURFACE_GAUSSIAN = 0, /**< "gaussian": complex Gaussian amplitudes (PSD exponential) */
    QF_SURFACE_EXACT = 1     /**< "exact": |zhat|^2 = C(q) L exactly, random phases only */
} qf_surface_amplitude;

/** Window applied before a PSD is taken ("window"). */
typedef enum qf_surface_window {
    QF_SURFACE_WINDOW_NONE = 0, /**< "none": the profile is taken as periodic */
    QF_SURFACE_WINDOW_HANN = 1  /**< "hann": Hann window normalised to keep the mean power */
} qf_surface_window;

/** The surface a handle starts from ("initial"). */
typedef enum qf_surface_initial {
    QF_SURFACE_INITIAL_GENERATED = 0, /**< "generated": a realisation of the PSD model */
    QF_SURFACE_INITIAL_FLAT = 1       /**< "flat": z = 0 (the evolution's natural start) */
} qf_surface_initial;

/** Where the transport coefficient comes from ("transport"). */
typedef enum qf_surface_transport {
    QF_SURFACE_TRANSPORT_FIXED = 0, /**< "fixed": D = transport_coefficient */
    QF_SURFACE_TRANSPORT_LAYER = 1  /**< "layer": D = layer_depth * |velocity| / 2 (order 2) */
} qf_surface_transport;

/**
 * Configuration of a surface. Fill with qf_surface_config_init() and change by name with
 * qf_surface_config_set() / qf_surface_config_set_string(); the parameter table
 * (qf_surface_param_info()) documents every field with its unit and bounds. All fields are
 * 8 bytes wide so that appended fields never change the layout of the old ones.
 */
typedef struct qf_surface_config {
    size_t struct_size;             /**< sizeof(qf_surface_config) as the caller knows it */
    int64_t dimension;              /**< 1: profile z(x); 2: map z(x, y) */
    int64_t points;                 /**< N, points per side (even, prime factors <= 7) */
    double length;                  /**< L, side of the periodic domain, m */
    double hurst;                   /**< H, Hurst exponent of the self-affine range, 1 */
    double rms_height;              /**< expected h_rms of a generated surface, m */
    double rolloff_wavelength;      /**< 2 pi/q_r, m; NaN = long_cutoff_wavelength (no plateau) */
    double short_cutoff_wavelength; /**< 2 pi/q_s, m; NaN = 2 L/N (Nyquist) */
    double long_cutoff_wavelength;  /**< 2 pi/q_L, m; NaN = L */
    int64_t amplitude_distribution; /**< a ::qf_surface_amplitude */
    int64_t window;                 /**< a ::qf_surface_window (the handle's PSD) */
    int64_t psd_bins;               /**< logarithmic bins of the handle's PSD; 0 = per mode */
    int64_t initial;                /**< a ::qf_surface_initial */
    int64_t seed;                   /**< seed of the handle's random number generator */
    int64_t smoothing_order;        /**< 2 (lateral diffusion) or 4 (surface diffusion) */
    int64_t transport;              /**< a ::qf_surface_transport */
    double transport_coefficient;   /**< D, m^2/s (order 2) or m^4/s (order 4) */
    double noise_strength;          /**< Gamma, m^3/s (1-D) or m^4/s (2-D) */
    double layer_depth;             /**< h for transport = layer (if no drive sets it), m */
    double velocity;                /**< v for transport = layer (if no drive sets it), m/s */
    double dt;                      /**< step of the evolution, s */
    double duration;                /**< span evolved by qf_surface_run(), s */
    char last_error[QF_ERROR_MESSAGE_SIZE]; /**< message of the last failed config call */
} qf_surface_config;

/** Fills `cfg` (of `size` bytes, the caller's sizeof) with the defaults. */
QF_API qf_status qf_surface_config_init_sized(qf_surface_config *cfg, size_t size);

/** Fills `cfg` with the defaults (inline: records the caller's struct size). */
static inline qf_status qf_surface_config_init(qf_surface_config *cfg)
{
    return qf_surface_config_init_sized(cfg, sizeof *cfg);
}

/** sizeof(qf_surface_config) as compiled into the library. */
QF_API size_t qf_surface_config_size(void);
/** Number of rows of the surface's parameter table. */
QF_API size_t qf_surface_param_count(void);
/** Row `index` of the parameter table (set info->struct_size first). */
QF_API qf_status qf_surface_param_info(size_t index, qf_param_info *info);
/** Index of the parameter called `name`. */
QF_API qf_status qf_surface_param_find(const char *name, size_t *index);
/** Sets a real or integer parameter by name; on error nothing changes (see last_error). */
QF_API qf_status qf_surface_config_set(qf_surface_config *cfg, const char *name, double value);
/** Reads a parameter by name (a choice reads as the index of its value). */
QF_API qf_status qf_surface_config_get(const qf_surface_config *cfg, const char *name,
                                       double *value);
/** Sets any parameter from text: a choice by its name, a number by its decimal form. */
QF_API qf_status qf_surface_config_set_string(qf_surface_config *cfg, const char *name,
                                              const char *value);
/** Writes a parameter as text (choice name or "%.17g") into `buffer` of `size` bytes. */
QF_API qf_status qf_surface_config_get_string(const qf_surface_config *cfg, const char *name,
                                              char *buffer, size_t size);
/** Checks every field and the combinations; on error the message is in last_error. */
QF_API qf_status qf_surface_config_validate(qf_surface_config *cfg);
/** Message of the last failed call on this config ("" if none). */
QF_API const char *qf_surface_config_last_error(const qf_surface_config *cfg);

/**
 * The PSD model of a configuration at wave vector magnitudes q[0..count-1] (1/m), written to
 * c (m^3 in 1-D, m^4 in 2-D), with C_r normalised to rms_height over the grid's modes.
 */
QF_API qf_status qf_surface_model_psd(const qf_surface_config *cfg, const double *q,
                                      size_t count, double *c);

/**
 * Creates a surface (generated or flat, see `initial`). On failure `*surface` is NULL and,
 * when `message` is not NULL, the reason is written there (at most `message_size` bytes).
 */
QF_API qf_status qf_surface_create(const qf_surface_config *cfg, qf_surface **surface,
                                   char *message, size_t message_size);
/** Frees the surface; NULL is ignored. */
QF_API void qf_surface_destroy(qf_surface *surface);
/** Message of the last failure on this handle ("" if none). */
QF_API const char *qf_surface_last_error(const qf_surface *surface);
/** Copies the effective configuration (automatic values resolved) into `cfg`. */
QF_API qf_status qf_surface_get_config(const qf_surface *surface, qf_surface_config *cfg);

/** Draws a new realisation of the PSD model (from the handle's generator); time is kept. */
QF_API qf_status qf_surface_generate(qf_surface *surface);
/** Back to the initial state kind (`initial`: new realisation or flat), time and step 0. */
QF_API qf_status qf_surface_reset(qf_surface *surface);

/** Points per side: nx = N, ny = N for a map, ny = 1 for a profile. */
QF_API qf_status qf_surface_shape(const qf_surface *surface, size_t *nx, size_t *ny);
/**
 * Copies the heights (row-major, z[iy * nx + ix], m) into `buffer` (capacity in elements).
 * With `buffer` NULL only `*count` is set; a too small buffer gives QF_ERR_BUFFER_TOO_SMALL.
 */
QF_API qf_status qf_surface_copy_heights(const qf_surface *surface, double *buffer,
                                         size_t capacity, size_t *count);
/** Replaces the heights with `count` (= nx*ny) finite values from the host (m). */
QF_API qf_status qf_surface_set_heights(qf_surface *surface, const double *heights,
                                        size_t count);

/**
 * The PSD of the handle's current surface with its `window` and `psd_bins` (1-D: per mode
 * k = 1..N/2 or log-binned; 2-D: radial average in rings of width 2 pi/L or log-binned):
 * q (1/m), c (m^3 or m^4) and, if `modes` is not NULL, the number of modes per bin. With `q`
 * NULL only `*count` is set. Works from an observe callback, so the host can watch the PSD
 * develop.
 */
QF_API qf_status qf_surface_copy_psd(const qf_surface *surface, double *q, double *c,
                                     double *modes, size_t capacity, size_t *count);

/** Statistics of a surface (spectral derivatives, mean removed). */
typedef struct qf_surface_stats {
    size_t struct_size;  /**< caller sets sizeof(qf_surface_stats) */
    double mean_height;  /**< m */
    double rms_height;   /**< h_rms, m */
    double rms_slope;    /**< rms of dz/dx (1-D) or |grad z| (2-D), 1 */
    double rms_curvature; /**< rms of d2z/dx2 (1-D) or of the mean curvature Laplacian/2, 1/m */
} qf_surface_stats;

/** Statistics of the handle's current surface (set stats->struct_size first). */
QF_API qf_status qf_surface_stats_get(const qf_surface *surface, qf_surface_stats *stats);

/** Registers the drive callback (NULL removes it): velocity and layer_depth feed D_s. */
QF_API qf_status qf_surface_set_drive(qf_surface *surface, qf_drive_fn fn, void *user);
/** Registers the observe callback, called after every `every_n_steps` steps (>= 1). */
QF_API qf_status qf_surface_set_observer(qf_surface *surface, qf_observe_fn fn, void *user,
                                         uint64_t every_n_steps);
/** Takes `n` exact Ornstein-Uhlenbeck steps of `dt`. */
QF_API qf_status qf_surface_step(qf_surface *surface, uint64_t n);
/** Evolves over `duration` seconds (the last step is shortened to land exactly). */
QF_API qf_status qf_surface_advance(qf_surface *surface, double duration);
/** Evolves from the current time up to the configured `duration`. */
QF_API qf_status qf_surface_run(qf_surface *surface);
/**
 * Pull form of the observation (set obs->struct_size first): step, time, sliding_velocity
 * and layer_depth of the transport; the friction, wear and energy fields are NaN.
 */
QF_API qf_status qf_surface_observe(const qf_surface *surface, qf_observation *obs);
/** The transport coefficient D of the coming step (m^2/s or m^4/s). */
QF_API qf_status qf_surface_transport_coefficient(const qf_surface *surface, double *d);
/**
 * Saves the surface's whole state (heights, spectrum, clock, drive, generator) into `buffer` as a checkpoint
 * (docs/checkpoint.md). `*size` is set to the bytes it needs; with `buffer` NULL nothing else
 * is done (the size query), with `capacity` below it ::QF_ERR_BUFFER_TOO_SMALL. Callbacks are
 * not saved.
 */
QF_API qf_status qf_surface_save(qf_surface *surface, void *buffer, size_t capacity, size_t *size);
/** Writes the checkpoint to `path` atomically (a temporary file beside it, flushed to disk and
 * renamed over it): a crash leaves the old file or the new one. ::QF_ERR_IO names the reason. */
QF_API qf_status qf_surface_save_file(qf_surface *surface, const char *path);
/**
 * Creates a surface from a checkpoint of `size` bytes; it continues bit for bit as the saved one
 * would. A checkpoint that is truncated, changed, of a newer format or of another model is
 * refused with ::QF_ERR_FORMAT and a message saying what is wrong; `*surface` is then NULL.
 */
QF_API qf_status qf_surface_load(const void *data, size_t size, qf_surface **surface,
                               char *message, size_t message_size);
/** qf_surface_load() from a file written by qf_surface_save_file() (::QF_ERR_IO when unreadable). */
QF_API qf_status qf_surface_load_file(const char *path, qf_surface **surface, char *message,
                                    size_t message_size);
/** An independent surface with the same config, state and generator state; no callbacks. */
QF_API qf_status qf_surface_clone(qf_surface *surface, qf_surface **clone, char *message,
                                size_t message_size);

/** 64-bit hash of the state (time, step, heights). */
QF_API qf_status qf_surface_state_hash(const qf_surface *surface, uint64_t *hash);

/* ---------------------------------------------------------------------------------------- */
/* Analysis of any profile or map                                                            */
/* ---------------------------------------------------------------------------------------- */

/**
 * The PSD of host-supplied heights z (nx x ny row-major; ny = 1 for a profile) over a
 * periodic domain lx x ly (ly ignored for a profile), mean removed, with `window` (a
 * ::qf_surface_window) and `bins` (0: per mode / per ring, else logarithmic bins). Outputs
 * as for qf_surface_copy_psd(); the message names the bad argument.
 */
QF_API qf_status qf_surface_analyse_psd(const double *z, size_t nx, size_t ny, double lx,
                                        double ly, int window, size_t bins, double *q,
                                        double *c, double *modes, size_t capacity,
                                        size_t *count, char *message, size_t message_size);

/** Statistics of host-supplied heights (as for qf_surface_analyse_psd; no window). */
QF_API qf_status qf_surface_analyse_stats(const double *z, size_t nx, size_t ny, double lx,
                                          double ly, qf_surface_stats *stats, char *message,
                                          size_t message_size);

/** Result of a power-law fit of a PSD. */
typedef struct qf_surface_fit {
    size_t struct_size;        /**< caller sets sizeof(qf_surface_fit) */
    size_t points;             /**< PSD points used in the band */
    double slope;              /**< d log C / d log q */
    double slope_error;        /**< standard error of the slope (scatter about the line) */
    double hurst;              /**< H = (-slope - dimension) / 2 */
    double hurst_error;        /**< slope_error / 2 */
    double prefactor;          /**< C at q = 1/m on the fitted line (units of C) */
    double rolloff_wavevector; /**< q where the line meets the plateau below the band, 1/m */
    double rolloff_error;      /**< its standard error, 1/m (NaN with rolloff_wavevector) */
    double short_cutoff_wavevector; /**< first q above which C stays < 1e-3 x line, 1/m */
} qf_surface_fit;

/**
 * Least-squares fit (gsl_fit_linear in log-log) of C = prefactor q^slope to the points with
 * q_min <= q <= q_max and C > 0 (at least 3). The roll-off is where the fitted line meets the
 * mean log C of the points below q_min: NaN if fewer than 2 points lie below q_min (no plateau
 * to meet), or if the meeting point lies outside the wave vectors of the points it is read from
 * (below the lowest of the plateau or above the highest of the band: an extrapolation, not a
 * roll-off in the data); the short cut-off is
 * the first q above q_max beyond which C stays below 1e-3 of the line (NaN if none; the
 * points must be in increasing q, as the PSD functions give them).
 */
QF_API qf_status qf_surface_fit_psd(const double *q, const double *c, size_t count,
                                    double q_min, double q_max, int dimension,
                                    qf_surface_fit *fit, char *message, size_t message_size);

/* ---------------------------------------------------------------------------------------- */
/* Plain-text profiles and maps                                                              */
/* ---------------------------------------------------------------------------------------- */

/** Heights read from text; free `heights` with qf_surface_data_free(). */
typedef struct qf_surface_data {
    size_t struct_size; /**< caller sets sizeof(qf_surface_data) */
    size_t nx;          /**< columns (profile: points) */
    size_t ny;          /**< rows (profile: 1) */
    double length_x;    /**< profile: N dx from the x column; map: from the header, else NaN */
    double length_y;    /**< map: from the header, else NaN; profile: NaN */
    double *heights;    /**< nx * ny values, row-major, m */
} qf_surface_data;

/**
 * Parses `size` bytes of text. Profile (`dimension` 1): lines "x z", x strictly increasing
 * with uniform spacing dx (relative 1e-6), length = N dx. Map (`dimension` 2): rows of equal
 * numbers of heights, optional first line "# length_x=<m> length_y=<m>". '#' starts a
 * comment line; blank lines are ignored. Malformed text gives QF_ERR_FORMAT and a message
 * with the line number; `data` is left empty.
 */
QF_API qf_status qf_surface_parse_text(const char *text, size_t size, int dimension,
                                       qf_surface_data *data, char *message,
                                       size_t message_size);
/** Reads a file with qf_surface_parse_text() (QF_ERR_IO if it cannot be read). */
QF_API qf_status qf_surface_read_file(const char *path, int dimension, qf_surface_data *data,
                                      char *message, size_t message_size);
/** Frees the heights of `data` and empties it. */
QF_API void qf_surface_data_free(qf_surface_data *data);
/** Writes the handle's surface as text in the format qf_surface_parse_text() reads. */
QF_API qf_status qf_surface_write_file(const qf_surface *surface, const char *path);

#ifdef __cplusplus
}
#endif

#endif /* QUASIFLUID_QF_SURFACE_H */
