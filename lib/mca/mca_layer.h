/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The thickness of the sheared layer from a velocity profile (mca_layer.c,
 * docs/mca-readouts.md), by two definitions: the distance between the heights where the mean
 * velocity is 10 % and 90 % of the sliding velocity, and the integral thickness
 * 6 Int u(1 - u) dy, u = v/V0. Plain arrays: bin heights y (increasing), mean velocities v;
 * NaN entries (empty bins) are skipped, and the profile between the others is taken as
 * linear.
 */
#ifndef QF_MCA_LAYER_H
#define QF_MCA_LAYER_H

#include <stddef.h>

#include "quasifluid/qf_common.h"

typedef struct mca_layer {
    double lower;    /* height where u first reaches 0.1 going up from the lowest bin, m */
    double upper;    /* height where u first falls to 0.9 going down from the highest, m */
    double width;    /* upper - lower: the 10-90 % thickness, m */
    double integral; /* 6 Int u(1 - u) dy over the profile, m */
} mca_layer;

/* Both thicknesses of the profile (y[k], v[k]), k < count, for the sliding velocity v0 (the
 * sign of v0 is that of the profile: u = v/v0). The 10-90 % heights are found by linear
 * interpolation between the bins around each crossing; the outermost crossings are taken, so
 * that a non-monotonic profile inside the layer does not shorten it. The integral is exact on
 * the piecewise-linear profile, and u is not clipped to [0, 1] (noise about 0 or 1 in the
 * bulk then adds nothing on average, where clipping would add a bias). A linear ramp from 0
 * to V0 over W gives width 0.8 W and integral W (exactly when its ends lie on bins);
 * (1 + tanh(y/delta))/2 gives 2 atanh(0.8) delta and 3 delta, the integral on bins of pitch p
 * high by p^2/(3 delta) wherever the bins lie, the 10-90 % width by an amount that depends on
 * where they lie. Refused with QF_ERR_INVALID_ARGUMENT, naming the value: v0 zero or not
 * finite, heights not increasing or not finite, fewer than 2 values, a lowest value with
 * u >= 0.1 or a highest with u <= 0.9 (no layer inside the profile). */
qf_status qf_mca_layer_measure(const double *y, const double *v, size_t count, double v0,
                               mca_layer *out, char *msg, size_t msg_size);

#endif
