/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The fit band of `quasifluid surface`: its automatic ends, the grid it needs, and, when a
 * band leaves too few PSD points, a message that names what set each end and why the band
 * holds no fit (out of the resolved range, empty, or a PSD that underflows).
 */
#ifndef QF_CLI_SURFACE_BAND_H
#define QF_CLI_SURFACE_BAND_H

#include <stddef.h>
#include <stdint.h>

#include "quasifluid/qf_surface.h"

/* A least-squares line in log-log needs this many PSD points. */
#define SURFACE_BAND_MIN_POINTS 3

typedef struct surface_band {
    const qf_surface_config *eff; /* the handle's resolved configuration */
    double time;                  /* evolution time t, s (0: the generated surface) */
    double d;                     /* transport coefficient D used by the evolution */
    uint64_t steps;               /* steps of dt taken */
    double fit_min, fit_max;      /* 1/m; NaN = automatic until surface_band_resolve */
    int min_given, max_given;     /* the user gave fit_min / fit_max */
} surface_band;

/* Refuses (message on stderr, nonzero) a grid that cannot hold a fit in the band whichever the
 * other parameters: too few points per side for the band's ends, or psd_bins of 1 or 2. */
int surface_band_check_grid(const qf_surface_config *cfg, int min_given, int max_given);

/* Sets the automatic ends: above the roll-off (and the lowest modes) up to half the short
 * cut-off, or after an evolution above 3 q_1 where the PSD is the saturated power law. */
void surface_band_resolve(surface_band *b);

/* The message for a band in which qf_surface_fit_psd found no fit (its `fit_message`), with
 * the PSD (q increasing), its model expectation and `count` points. */
void surface_band_report(const surface_band *b, const double *q, const double *c,
                         const double *model, size_t count, const char *fit_message);

/* What the fit says of the roll-off: "located" (a value), "no_plateau" (fewer than 2 PSD points
 * below fit_min) or "not_met" (the line meets the plateau's level only outside the PSD). */
const char *surface_band_rolloff(const surface_band *b, const qf_surface_fit *fit,
                                 const double *q, const double *c, size_t count);

#endif
