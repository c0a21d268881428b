/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The layer thicknesses of mca_layer.h. */
#include <math.h>

#include "core/message.h"
#include "mca_layer.h"

/* Int_a^b u(1 - u) dy for u linear from ua at a to ub at b. */
static double segment_integral(double dy, double ua, double ub)
{
    return dy * (0.5 * (ua + ub) - (ua * ua + ua * ub + ub * ub) / 3.0);
}

/* Height at which the segment from (ya, ua) to (yb, ub) has u = level. */
static double crossing(double ya, double ua, double yb, double ub, double level)
{
    return ya + (level - ua) / (ub - ua) * (yb - ya);
}

qf_status qf_mca_layer_measure(const double *y, const double *v, size_t count, double v0,
                               mca_layer *out, char *msg, size_t msg_size)
{
    if (y == NULL || v == NULL || out == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT, "layer: NULL argument");
    if (!isfinite(v0) || v0 == 0)
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "layer: sliding velocity %g m/s: must be finite and non-zero",
                              v0);
    size_t first = count, last = 0, valid = 0;
    double prev = -INFINITY;
    for (size_t k = 0; k < count; k++) {
        if (!isfinite(y[k]) || !(y[k] > prev))
            return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                                  "layer: height %zu = %g m: heights must be finite and "
                                  "increasing",
                                  k, y[k]);
        prev = y[k];
        if (isnan(v[k]))
            continue;
        if (!isfinite(v[k]))
            return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                                  "layer: velocity %zu = %g m/s is not finite", k, v[k]);
        first = first == count ? k : first;
        last = k;
        valid++;
    }
    if (valid < 2)
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "layer: %zu bins with a velocity; at least 2 are needed", valid);
    double ulo = v[first] / v0, uhi = v[last] / v0;
    if (ulo >= 0.1 || uhi <= 0.9)
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "layer: the profile goes from u = %.4g at its lowest bin to "
                              "u = %.4g at its highest (u = v/V0, V0 = %g m/s): no layer "
                              "between u = 0.1 and 0.9 inside it",
                              ulo, uhi, v0);
    double integral = 0.0, lower = NAN, upper = NAN;
    for (size_t a = first, b = first + 1; b <= last; b++) {
        if (isnan(v[b]))
            continue;
        double ua = v[a] / v0, ub = v[b] / v0;
        integral += segment_integral(y[b] - y[a], ua, ub);
        if (isnan(lower) && ub >= 0.1)
            lower = crossing(y[a], ua, y[b], ub, 0.1);
        a = b;
    }
    for (size_t b = last, a = last; a-- > first;) {
        if (isnan(v[a]))
            continue;
        double ua = v[a] / v0, ub = v[b] / v0;
        if (ua <= 0.9) {
            upper = crossing(y[a], ua, y[b], ub, 0.9);
            break;
        }
        b = a;
    }
    out->lower = lower;
    out->upper = upper;
    out->width = upper - lower;
    out->integral = 6.0 * integral;
    return QF_OK;
}
