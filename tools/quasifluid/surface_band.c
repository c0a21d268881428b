/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The fit band of `quasifluid surface` (see surface_band.h). The grid resolves the wave
 * vectors q_k = 2 pi k/L, k = 1 ... N/2 (rings of the same spacing for a map); the automatic
 * band starts at mode 2 or above and ends at mode N/4 or below, so it is the grid, and then
 * each parameter an end derives from, that a message about a band without a fit names.
 */
#include "surface_band.h"

#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include "cli_params.h"

#define PI 3.14159265358979323846

static int evolved(const surface_band *b) { return b->time > 0 && b->d > 0; }

/* q_1 = (2 D t)^(-1/order): below it the evolution has not reached its saturated power law. */
static double q1_of(const surface_band *b)
{
    double x = 2 * b->d * b->time;
    return b->eff->smoothing_order == 2 ? 1 / sqrt(x) : pow(x, -0.25);
}

/* The two terms of each automatic end, as surface_band_resolve takes them. */
static double low_mode_end(const qf_surface_config *e) { return 4 * PI / e->length; }
static double rolloff_end(const qf_surface_config *e)
{
    return 1.01 * 2 * PI / e->rolloff_wavelength;
}
static double nyquist(const qf_surface_config *e) { return PI * (double)e->points / e->length; }
static double short_cutoff(const qf_surface_config *e)
{
    return 2 * PI / e->short_cutoff_wavelength;
}

int surface_band_check_grid(const qf_surface_config *cfg, int min_given, int max_given)
{
    if (cfg->psd_bins > 0 && cfg->psd_bins < SURFACE_BAND_MIN_POINTS) {
        cli_error("surface", "psd_bins = %" PRId64 ": the PSD fit needs %d points: psd_bins "
                  "must be 0 (every mode) or >= %d", cfg->psd_bins, SURFACE_BAND_MIN_POINTS,
                  SURFACE_BAND_MIN_POINTS);
        return 1;
    }
    /* modes k_low ... N/den can be in the band: an automatic fit_min is at mode 2 or above,
     * an automatic fit_max at mode N/4 or below */
    int64_t k_low = min_given ? 1 : 2, den = max_given ? 2 : 4;
    int64_t least = den * (k_low + SURFACE_BAND_MIN_POINTS - 1);
    if (cfg->points >= least)
        return 0;
    int64_t held = cfg->points / den - k_low + 1;
    cli_error("surface", "points = %" PRId64 ": of the grid's wave vectors 2 pi k/length, k = 1 "
              "... N/2, the fit band can hold k = %s to %s: %" PRId64 ", where a fit needs %d; "
              "points must be >= %" PRId64 "%s", cfg->points,
              min_given ? "1" : "2 (fit_min auto >= 4 pi/length)",
              max_given ? "N/2" : "N/4 (fit_max auto <= pi points/(2 length))",
              held > 0 ? held : 0, SURFACE_BAND_MIN_POINTS, least,
              min_given && max_given ? "" : " (or give fit_min and fit_max)");
    return 1;
}

void surface_band_resolve(surface_band *b)
{
    const qf_surface_config *e = b->eff;
    double lo = fmax(rolloff_end(e), low_mode_end(e));
    double hi = 0.5 * fmin(short_cutoff(e), nyquist(e));
    if (evolved(b)) {
        lo = fmax(3 * q1_of(b), low_mode_end(e));
        hi = 0.5 * nyquist(e);
    }
    if (!b->min_given)
        b->fit_min = lo;
    if (!b->max_given)
        b->fit_max = hi;
}

static void append(char *buf, size_t size, const char *format, ...)
{
    size_t used = 0;
    while (used < size && buf[used])
        used++;
    if (used + 1 >= size)
        return;
    va_list args;
    va_start(args, format);
    vsnprintf(buf + used, size - used, format, args);
    va_end(args);
}

/* "D = transport_coefficient = 1e-12 m^2/s" or the layer's D, for messages. */
static void describe_d(const surface_band *b, char *buf, size_t size)
{
    const qf_surface_config *e = b->eff;
    if (e->transport == QF_SURFACE_TRANSPORT_LAYER)
        append(buf, size, "D = layer_depth |velocity|/2 = %g m^2/s", b->d);
    else
        append(buf, size, "D = transport_coefficient = %g m^%" PRId64 "/s", b->d,
               e->smoothing_order);
}

static void describe_min(const surface_band *b, char *buf, size_t size)
{
    const qf_surface_config *e = b->eff;
    append(buf, size, "fit_min = %g 1/m ", b->fit_min);
    if (b->min_given) {
        append(buf, size, "(given)");
    } else if (evolved(b) && 3 * q1_of(b) >= low_mode_end(e)) {
        append(buf, size, "(auto: 3 q_1 = 3 (2 D t)^(-1/%" PRId64 ") after the evolution, ",
               e->smoothing_order);
        describe_d(b, buf, size);
        append(buf, size, ", t = steps dt = %g s with steps = %" PRIu64 ", dt = %g s)", b->time,
               b->steps, e->dt);
    } else if (!evolved(b) && rolloff_end(e) >= low_mode_end(e)) {
        append(buf, size, "(auto: 1.01 q_r, q_r = 2 pi/rolloff_wavelength, rolloff_wavelength = "
               "%g m)", e->rolloff_wavelength);
    } else {
        append(buf, size, "(auto: 4 pi/length, length = %g m)", e->length);
    }
}

static void describe_max(const surface_band *b, char *buf, size_t size)
{
    const qf_surface_config *e = b->eff;
    append(buf, size, "fit_max = %g 1/m ", b->fit_max);
    if (b->max_given)
        append(buf, size, "(given)");
    else if (!evolved(b) && short_cutoff(e) < nyquist(e))
        append(buf, size, "(auto: q_s/2, q_s = 2 pi/short_cutoff_wavelength, "
               "short_cutoff_wavelength = %g m)", e->short_cutoff_wavelength);
    else
        append(buf, size, "(auto: q_Nyquist/2 = pi points/(2 length), points = %" PRId64
               ", length = %g m)", e->points, e->length);
}

/* Why the band holds no fit; 0 if none of the known reasons applies. */
static int diagnose(const surface_band *b, const double *q, const double *c,
                    const double *model, size_t count, char *buf, size_t size)
{
    const qf_surface_config *e = b->eff;
    if (count == 0)
        return 0;
    if (b->fit_min > q[count - 1]) {
        append(buf, size, "fit_min is above the PSD's highest wave vector %g 1/m (q_Nyquist = "
               "pi points/length, points = %" PRId64 ", length = %g m)", q[count - 1], e->points,
               e->length);
        return 1;
    }
    if (b->fit_max < q[0]) {
        append(buf, size, "fit_max is below the PSD's lowest wave vector %g 1/m (2 pi/length, "
               "length = %g m)", q[0], e->length);
        return 1;
    }
    if (!(b->fit_max > b->fit_min)) {
        append(buf, size, "the band is empty (fit_min >= fit_max)");
        return 1;
    }
    size_t inside = 0, positive = 0, first = count;
    for (size_t i = 0; i < count; i++)
        if (q[i] >= b->fit_min && q[i] <= b->fit_max) {
            if (inside++ == 0)
                first = i;
            positive += c[i] > 0 && isfinite(c[i]);
        }
    if (inside < SURFACE_BAND_MIN_POINTS) {
        append(buf, size, "the band holds %zu of the PSD's %zu wave vectors, a fit needs %d",
               inside, count, SURFACE_BAND_MIN_POINTS);
        if (e->psd_bins > 0)
            append(buf, size, " (psd_bins = %" PRId64 " logarithmic bins)", e->psd_bins);
        return 1;
    }
    if (positive >= SURFACE_BAND_MIN_POINTS)
        return 0;
    /* The PSD is 0 in the band: below the smallest double. Name what sets its level there. */
    append(buf, size, "the PSD is 0 at %zu of the %zu wave vectors in the band (it underflows "
           "below the smallest double", inside - positive, inside);
    if (evolved(b)) {
        append(buf, size, "%s; after the evolution it relaxes to Gamma/(2 D q^%" PRId64 "), "
               "noise_strength = %g, ", model[first] > 0 ? "" : ", and so does its expectation",
               e->smoothing_order, e->noise_strength);
        describe_d(b, buf, size);
        append(buf, size, ")");
    } else {
        append(buf, size, "; rms_height = %g m sets its level)", e->rms_height);
    }
    return 1;
}

void surface_band_report(const surface_band *b, const double *q, const double *c,
                         const double *model, size_t count, const char *fit_message)
{
    char band[1024] = "", why[512] = "";
    describe_min(b, band, sizeof band);
    append(band, sizeof band, " to ");
    describe_max(b, band, sizeof band);
    if (diagnose(b, q, c, model, count, why, sizeof why))
        cli_error("surface", "fit band %s: %s", band, why);
    else
        cli_error("surface", "fit band %s: %s", band, fit_message);
}

const char *surface_band_rolloff(const surface_band *b, const qf_surface_fit *fit,
                                 const double *q, const double *c, size_t count)
{
    if (isfinite(fit->rolloff_wavevector))
        return "located";
    size_t below = 0; /* the points qf_surface_fit_psd reads the plateau from */
    for (size_t i = 0; i < count; i++)
        below += q[i] > 0 && isfinite(q[i]) && q[i] < b->fit_min && c[i] > 0 && isfinite(c[i]);
    return below < 2 ? "no_plateau" : "not_met";
}
