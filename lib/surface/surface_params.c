/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The surface's parameter table, the public config functions and whole-config validation.
 * Defaults: a 1 um profile of 1024 points with H = 0.8 and h_rms = 2 nm (a nm roughness at
 * the MCA scale, docs/physics-surface.md §2), and an evolution whose saturated roughness is of the order of nm.
 */
#include <math.h>
#include <stddef.h>

#include "core/message.h"
#include "core/params.h"
#include "surface_internal.h"

#define ROW(name_, unit_, kind_, flags_, def_, lo_, hi_, choices_, doc_)                        \
    {                                                                                           \
        #name_, unit_, doc_, kind_, flags_, def_, lo_, hi_, choices_,                           \
            offsetof(qf_surface_config, name_)                                                  \
    }
#define AUTO QF_PARAM_NAN_IS_AUTO

static const qf_param_def surface_params[] = {
    ROW(dimension, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 1, 2, NULL,
        "1 for a profile z(x), 2 for a square map z(x, y)"),
    ROW(points, "1", QF_PARAM_INTEGER, QF_GE_LE, 1024, 4, QF_SURFACE_MAX_POINTS_1D, NULL,
        "grid points per side N: even, prime factors <= 7 (maps: N <= 8192)"),
    ROW(length, "m", QF_PARAM_REAL, QF_GT, 1e-6, 0, QF_INF, NULL,
        "side L of the periodic domain"),
    ROW(hurst, "1", QF_PARAM_REAL, QF_PARAM_UPPER_INCLUSIVE, 0.8, 0, 2, NULL,
        "Hurst exponent H: C1D ~ q^(-1-2H), C2D ~ q^(-2-2H) between q_r and q_s"),
    ROW(rms_height, "m", QF_PARAM_REAL, QF_GT, 2e-9, 0, QF_INF, NULL,
        "expected rms height of a generated surface (C_r normalised on the grid's modes)"),
    ROW(rolloff_wavelength, "m", QF_PARAM_REAL, QF_GT | AUTO, NAN, 0, QF_INF, NULL,
        "roll-off wavelength 2*pi/q_r: flat PSD above it; auto = long_cutoff_wavelength"),
    ROW(short_cutoff_wavelength, "m", QF_PARAM_REAL, QF_GT | AUTO, NAN, 0, QF_INF, NULL,
        "short-wavelength cut-off 2*pi/q_s: no modes with q > q_s; auto = 2 L/N (Nyquist)"),
    ROW(long_cutoff_wavelength, "m", QF_PARAM_REAL, QF_GT | AUTO, NAN, 0, QF_INF, NULL,
        "long-wavelength cut-off 2*pi/q_L: no modes with q < q_L; auto = L (keeps all)"),
    ROW(amplitude_distribution, "", QF_PARAM_CHOICE, QF_GE, 0, 0, 1, "gaussian|exact",
        "random amplitudes: gaussian (PSD per mode exponential) or exact magnitude, phase"),
    ROW(window, "", QF_PARAM_CHOICE, QF_GE, 0, 0, 1, "none|hann",
        "window before the handle's PSD: none (periodic) or hann (power-normalised)"),
    ROW(psd_bins, "1", QF_PARAM_INTEGER, QF_GE_LE, 0, 0, 100000, NULL,
        "logarithmic bins of the handle's PSD; 0 = every mode (1-D) or ring (2-D)"),
    ROW(initial, "", QF_PARAM_CHOICE, QF_GE, 0, 0, 1, "generated|flat",
        "initial surface: a realisation of the PSD model, or flat (for the evolution)"),
    ROW(seed, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 1, 4294967295.0, NULL,
        "seed of the handle's mt19937 generator, 1 to 2^32-1 (all distinct streams)"),
    ROW(smoothing_order, "1", QF_PARAM_INTEGER, QF_GE_LE, 2, 2, 4, NULL,
        "order of the smoothing operator: 2 (lateral diffusion) or 4 (surface diffusion)"),
    ROW(transport, "", QF_PARAM_CHOICE, QF_GE, 0, 0, 1, "fixed|layer",
        "transport coefficient: fixed, or layer: D = layer_depth*|velocity|/2 (from drive)"),
    ROW(transport_coefficient, "m^order/s", QF_PARAM_REAL, QF_GE, 1e-12, 0, QF_INF, NULL,
        "D of dz/dt = -D (-d2/dx2)^(order/2) z + noise (m^2/s for order 2, m^4/s for 4)"),
    ROW(noise_strength, "m^(2+dim)/s", QF_PARAM_REAL, QF_GE, 1e-22, 0, QF_INF, NULL,
        "Gamma of the noise <xi xi> = Gamma delta(x) delta(t) (m^3/s 1-D, m^4/s 2-D)"),
    ROW(layer_depth, "m", QF_PARAM_REAL, QF_GE, 1e-8, 0, QF_INF, NULL,
        "sliding-layer depth h for transport = layer when no drive callback sets it"),
    ROW(velocity, "m/s", QF_PARAM_REAL, QF_GT, 1, -QF_INF, QF_INF, NULL,
        "sliding velocity v for transport = layer when no drive callback sets it"),
    ROW(dt, "s", QF_PARAM_REAL, QF_GT, 1e-3, 0, QF_INF, NULL,
        "evolution step (exact per mode: any dt is stable)"),
    ROW(duration, "s", QF_PARAM_REAL, QF_GT, 1, 0, QF_INF, NULL,
        "time span evolved by qf_surface_run (and the command-line program)"),
};

const qf_param_table qf_surface_param_table = {
    "surface",
    surface_params,
    sizeof surface_params / sizeof surface_params[0],
    sizeof(qf_surface_config),
    sizeof(qf_surface_config), /* the first release's struct: nothing older exists */
    offsetof(qf_surface_config, last_error),
};

QF_DEFINE_CONFIG_FUNCTIONS(surface, qf_surface_param_table)

qf_status qf_surface_config_validate(qf_surface_config *cfg)
{
    if (cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_surface_config full;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_status status = qf_surface_resolve(cfg, &full, msg, sizeof msg);
    if (status != QF_OK) {
        char *buffer = qf_params_error_buffer(&qf_surface_param_table, cfg);
        qf_message_copy(buffer, QF_ERROR_MESSAGE_SIZE, msg);
    }
    return status;
}

qf_status qf_surface_resolve(const qf_surface_config *cfg, qf_surface_config *full, char *msg,
                             size_t msg_size)
{
    qf_status status = qf_params_load(&qf_surface_param_table, cfg, full, msg, msg_size);
    if (status == QF_OK)
        status = qf_params_check_all(&qf_surface_param_table, full, msg, msg_size);
    if (status != QF_OK)
        return status;
    size_t n = (size_t)full->points;
    status = qf_surface_check_side("surface parameter 'points'", n,
                                   full->dimension == 2 ? QF_SURFACE_MAX_POINTS_2D
                                                        : QF_SURFACE_MAX_POINTS_1D,
                                   msg, msg_size);
    if (status != QF_OK)
        return status;
    if (full->smoothing_order == 3)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface parameter 'smoothing_order' = 3: must be 2 (lateral "
                              "diffusion) or 4 (surface diffusion)");
    if (full->transport == QF_SURFACE_TRANSPORT_LAYER && full->smoothing_order != 2)
        return qf_message_set(msg, msg_size, QF_ERR_NOT_SUPPORTED,
                              "surface parameter 'transport' = layer needs smoothing_order = 2 "
                              "(D = h v/2 is a diffusivity, m^2/s); smoothing_order = %lld",
                              (long long)full->smoothing_order);
    if (full->transport == QF_SURFACE_TRANSPORT_LAYER &&
        !isfinite(0.5 * full->layer_depth * fabs(full->velocity)))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface parameters 'layer_depth' = %g m, 'velocity' = %g m/s "
                              "give D = h |v|/2 that is not finite",
                              full->layer_depth, full->velocity);
    double dx = full->length / (double)n;
    /* The largest noise amplitude of a step is sqrt(Gamma dt / cell) (the q = 0 mode). */
    double cell = full->dimension == 2 ? dx * dx : dx;
    if (!isfinite(sqrt(full->noise_strength * full->dt / cell)))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface parameters 'noise_strength' = %g, 'dt' = %g s: the noise "
                              "amplitude sqrt(Gamma dt / cell) of a step is not finite "
                              "(cell = %g)",
                              full->noise_strength, full->dt, cell);
    if (!(dx > 0) || !isfinite(dx))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface parameters 'length' = %g m, 'points' = %lld give a "
                              "spacing %g m that is not a positive finite number",
                              full->length, (long long)full->points, dx);
    /* An automatic wavelength follows another one: a message names the one the user set. */
    int long_auto = isnan(full->long_cutoff_wavelength);
    int rolloff_auto = isnan(full->rolloff_wavelength);
    int short_auto = isnan(full->short_cutoff_wavelength);
    if (long_auto)
        full->long_cutoff_wavelength = full->length;
    if (rolloff_auto)
        full->rolloff_wavelength = full->long_cutoff_wavelength;
    if (short_auto)
        full->short_cutoff_wavelength = 2.0 * dx;
    const char *long_origin = long_auto ? " (auto: length)" : "";
    if (full->rolloff_wavelength > full->long_cutoff_wavelength) /* rolloff_wavelength given */
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface parameter 'rolloff_wavelength' = %g m is out of range: "
                              "must be <= long_cutoff_wavelength = %g m%s",
                              full->rolloff_wavelength, full->long_cutoff_wavelength,
                              long_origin);
    if (full->short_cutoff_wavelength > full->rolloff_wavelength) {
        if (!short_auto)
            return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                                  "surface parameter 'short_cutoff_wavelength' = %g m is out of "
                                  "range: must be <= rolloff_wavelength = %g m%s",
                                  full->short_cutoff_wavelength, full->rolloff_wavelength,
                                  rolloff_auto ? (long_auto ? " (auto: long_cutoff_wavelength "
                                                              "= length)"
                                                            : " (auto: long_cutoff_wavelength)")
                                               : "");
        /* the short cut-off is the grid's: the roll-off's wavelength, or what it follows, is
         * below the shortest wavelength the grid resolves (long_auto cannot be: L >= 2 L/N) */
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface parameter '%s' = %g m is out of range: must be >= "
                              "short_cutoff_wavelength = %g m (auto: 2 length/points, the grid's "
                              "Nyquist wavelength)%s",
                              rolloff_auto ? "long_cutoff_wavelength" : "rolloff_wavelength",
                              full->rolloff_wavelength, full->short_cutoff_wavelength,
                              rolloff_auto ? "; rolloff_wavelength (auto) follows it" : "");
    }
    if (full->short_cutoff_wavelength < 2.0 * dx * (1.0 - 1e-12))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface parameter 'short_cutoff_wavelength' = %g m is out of "
                              "range: must be >= 2 L/N = %g m (the grid's Nyquist wavelength)",
                              full->short_cutoff_wavelength, 2.0 * dx);
    surface_model model;
    return qf_surface_model_from(full, &model, msg, msg_size);
}
