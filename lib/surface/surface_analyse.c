/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Power spectral analysis of a periodic profile or map: PSD per mode (1-D), radial average in
 * rings (2-D), or logarithmic bins; statistics from the spectrum; Hann window; power-law fit
 * of the Hurst exponent and of the cut-offs with gsl_fit_linear (uncertainty from the scatter).
 */
#include <gsl/gsl_fit.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/message.h"
#include "surface_internal.h"

/* Largest |q| analysed: the Nyquist wave number of the coarser direction (2-D: corners of
 * the Brillouin zone are left out, as usual for radial averages). */
static double q_limit(const surface_fft *f)
{
    double qx = QF_PI / f->dx;
    if (f->dim == 1)
        return qx;
    double qy = QF_PI / f->dy;
    return qx < qy ? qx : qy;
}

static double q_step(const surface_fft *f)
{
    double l = f->dim == 1 ? f->lx : (f->lx > f->ly ? f->lx : f->ly);
    return 2.0 * QF_PI / l;
}

/* The largest |entry| of a spectrum as a power of two (its exponent), so that squares of the
 * scaled modes cannot overflow; QF_ERR_OUT_OF_RANGE if an entry is not finite. */
static qf_status spectrum_exponent(const surface_fft *f, const double *spec, int *e, char *msg,
                                   size_t msg_size)
{
    double a = 0;
    size_t len = qf_surface_spec_len(f);
    for (size_t i = 0; i < len; i++)
        a = fmax(a, fabs(spec[i]));
    int nonfinite = 0;
    for (size_t i = 0; i < len && !nonfinite; i++)
        nonfinite = !isfinite(spec[i]);
    if (nonfinite)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface: the spectrum of the heights overflows (not finite): "
                              "the heights are too large to transform");
    *e = a > 0 ? ilogb(a) : 0;
    return QF_OK;
}

/* |zhat_m|^2 of the spectrum scaled by 2^-e (exact). */
static double mode_power(const surface_fft *f, double *spec, size_t m, int e)
{
    double *re, *im;
    qf_surface_mode_ptr(f, spec, m, &re, &im);
    double r = ldexp(*re, -e), i = im ? ldexp(*im, -e) : 0.0;
    return r * r + i * i;
}

static qf_status overflow(const char *what, double value, char *msg, size_t msg_size)
{
    return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                          "surface: %s overflows (%g): the heights or lengths are too extreme "
                          "for it to be a finite number",
                          what, value);
}

qf_status qf_surface_psd_from_spec(const surface_fft *f, double *spec, surface_scale sc,
                                   size_t bins, double *q, double *c, double *modes,
                                   size_t capacity, size_t *count, char *msg, size_t msg_size)
{
    int ea;
    qf_status status = spectrum_exponent(f, spec, &ea, msg, msg_size);
    if (status != QF_OK)
        return status;
    /* C = |zhat|^2 / area: physical = scaled * 2^(2 (ea + z_exp) + dim l_exp); q / 2^l_exp */
    int ec = 2 * (ea + sc.z_exp) + f->dim * sc.l_exp;
    size_t mcount = qf_surface_mode_count(f);
    if (bins == 0 && f->dim == 1) { /* per mode: no accumulator (and no allocation) */
        *count = f->n / 2;
        if (q == NULL)
            return QF_OK;
        if (capacity < *count)
            return qf_message_set(msg, msg_size, QF_ERR_BUFFER_TOO_SMALL,
                                  "surface PSD: capacity %zu < %zu PSD points", capacity,
                                  *count);
        for (size_t m = 1; m <= f->n / 2; m++) {
            q[m - 1] = ldexp(qf_surface_mode_q(f, m, NULL), -sc.l_exp);
            if (c)
                c[m - 1] = ldexp(mode_power(f, spec, m, ea) / f->lx, ec);
            if (modes)
                modes[m - 1] = 1.0;
            if (!isfinite(q[m - 1]))
                return overflow("the wave vector q", q[m - 1], msg, msg_size);
            if (c && !isfinite(c[m - 1]))
                return overflow("the PSD C(q)", c[m - 1], msg, msg_size);
        }
        return QF_OK;
    }
    double area = f->lx * f->ly, qmax = q_limit(f) * (1.0 + 1e-9), dq = q_step(f);
    double dq_ring = 2.0 * QF_PI / (f->dim == 1 ? f->lx : (f->lx < f->ly ? f->lx : f->ly));
    size_t nb;
    double qlo = dq * (1.0 - 1e-9), log_span = log(qmax / qlo);
    if (bins > 0)
        nb = bins;
    else if (f->dim == 1)
        nb = f->n / 2;
    else
        nb = (size_t)floor(q_limit(f) / dq_ring + 0.5);
    double *acc = calloc(3 * (nb + 1), sizeof *acc);
    if (acc == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY, "surface PSD: out of memory");
    for (size_t m = 1; m < mcount; m++) {
        double qm = qf_surface_mode_q(f, m, NULL);
        if (qm > qmax || qm <= 0)
            continue;
        double p = mode_power(f, spec, m, ea) / area;
        size_t b;
        if (bins > 0) {
            double x = (double)bins * log(qm / qlo) / log_span;
            b = x < 0 ? 0 : (size_t)x;
            if (b >= bins)
                b = bins - 1;
        } else if (f->dim == 1) {
            b = m - 1;
        } else {
            b = (size_t)floor(qm / dq_ring + 0.5);
            if (b == 0)
                b = 1;
            b -= 1;
            if (b >= nb)
                continue;
        }
        acc[3 * b] += qm;
        acc[3 * b + 1] += p;
        acc[3 * b + 2] += 1.0;
    }
    size_t used = 0;
    for (size_t b = 0; b < nb; b++)
        used += acc[3 * b + 2] > 0;
    *count = used;
    if (q != NULL) {
        if (capacity < used) {
            status = qf_message_set(msg, msg_size, QF_ERR_BUFFER_TOO_SMALL,
                                    "surface PSD: capacity %zu < %zu PSD points", capacity,
                                    used);
        } else {
            size_t j = 0;
            for (size_t b = 0; b < nb && status == QF_OK; b++) {
                double k = acc[3 * b + 2];
                if (!(k > 0))
                    continue;
                q[j] = ldexp(acc[3 * b] / k, -sc.l_exp);
                if (!isfinite(q[j]))
                    status = overflow("the wave vector q", q[j], msg, msg_size);
                if (c) {
                    c[j] = ldexp(acc[3 * b + 1] / k, ec);
                    if (status == QF_OK && !isfinite(c[j]))
                        status = overflow("the PSD C(q)", c[j], msg, msg_size);
                }
                if (modes)
                    modes[j] = k;
                j++;
            }
        }
    }
    free(acc);
    return status;
}

qf_status qf_surface_stats_from_spec(const surface_fft *f, double *spec, surface_scale sc,
                                     qf_surface_stats *st, char *msg, size_t msg_size)
{
    int ea;
    qf_status status = spectrum_exponent(f, spec, &ea, msg, msg_size);
    if (status != QF_OK)
        return status;
    /* q scaled by 2^-eq (the largest |q|, a power of two) so that q^4 cannot overflow */
    size_t mcount = qf_surface_mode_count(f);
    double qtop = 0;
    for (size_t m = 1; m < mcount; m++)
        qtop = fmax(qtop, qf_surface_mode_q(f, m, NULL));
    int eq = qtop > 0 ? ilogb(qtop) : 0;
    double area = f->lx * f->ly, h2 = 0, s2 = 0, c2 = 0;
    for (size_t m = 1; m < mcount; m++) {
        double w, qm = ldexp(qf_surface_mode_q(f, m, &w), -eq);
        double p = w * mode_power(f, spec, m, ea);
        double q2 = qm * qm;
        h2 += p;
        s2 += p * q2;
        c2 += p * q2 * q2;
    }
    /* zhat/area does not depend on the length unit: heights scale by 2^(ea + z_exp), each
     * derivative adds 2^(eq - l_exp) */
    int eh = ea + sc.z_exp, es = eh + eq - sc.l_exp, ek = es + eq - sc.l_exp;
    st->mean_height = ldexp(ldexp(spec[0], -ea) / area, eh);
    st->rms_height = ldexp(sqrt(h2) / area, eh);
    st->rms_slope = ldexp(sqrt(s2) / area, es);
    /* 1-D: z''; 2-D: mean curvature (1/2) Laplacian z. */
    st->rms_curvature = ldexp(sqrt(c2) / area * (f->dim == 2 ? 0.5 : 1.0), ek);
    if (!isfinite(st->rms_height))
        return overflow("rms_height", st->rms_height, msg, msg_size);
    if (!isfinite(st->rms_slope))
        return overflow("rms_slope", st->rms_slope, msg, msg_size);
    if (!isfinite(st->rms_curvature))
        return overflow("rms_curvature", st->rms_curvature, msg, msg_size);
    return QF_OK;
}

/* Hann window w = 0.5 (1 - cos 2 pi j/n) has mean w^2 = 3/8; sqrt(8/3) restores the power. */
static double hann(size_t j, size_t n)
{
    return sqrt(8.0 / 3.0) * 0.5 * (1.0 - cos(2.0 * QF_PI * (double)j / (double)n));
}

void qf_surface_apply_hann(const surface_fft *f, double *z)
{
    for (size_t iy = 0; iy < f->ny; iy++) {
        double wy = f->dim == 2 ? hann(iy, f->ny) : 1.0;
        for (size_t ix = 0; ix < f->nx; ix++)
            z[iy * f->nx + ix] *= wy * hann(ix, f->nx);
    }
}

/*
 * Checks the arguments of the analysis functions and copies z with the mean removed, scaled
 * exactly: heights by 2^-z_exp (the largest |z| to [1, 2)) and lengths by 2^-l_exp (lx to
 * [1, 2)), so that heights up to the largest double and lengths from the smallest to the
 * largest transform without overflow; the results are scaled back, and what cannot be
 * represented then is an error. `mean` is the mean height.
 */
static qf_status prepare(const double *z, size_t nx, size_t ny, double lx, double ly,
                         surface_fft *f, double **copy, surface_scale *sc, double *mean,
                         char *msg, size_t msg_size)
{
    if (z == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "surface analysis: the heights pointer is NULL");
    int dim = ny == 1 ? 1 : 2;
    qf_status status = qf_surface_check_side("surface analysis: nx", nx,
                                             dim == 1 ? QF_SURFACE_MAX_POINTS_1D
                                                      : QF_SURFACE_MAX_POINTS_2D,
                                             msg, msg_size);
    if (status == QF_OK && dim == 2)
        status = qf_surface_check_side("surface analysis: ny (1 for a profile)", ny,
                                       QF_SURFACE_MAX_POINTS_2D, msg, msg_size);
    if (status != QF_OK)
        return status;
    if (!(lx > 0) || !isfinite(lx))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface analysis: length lx = %g m: must be finite and > 0", lx);
    if (dim == 2 && (!(ly > 0) || !isfinite(ly)))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface analysis: length ly = %g m: must be finite and > 0", ly);
    sc->l_exp = ilogb(lx);
    double lx1 = ldexp(lx, -sc->l_exp), ly1 = dim == 2 ? ldexp(ly, -sc->l_exp) : 1.0;
    if (!isfinite(ly1) || !(ly1 / (double)ny > 0))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface analysis: lengths lx = %g m, ly = %g m: their ratio is "
                              "beyond the range of a double",
                              lx, ly);
    size_t n = nx * ny;
    double top = 0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(z[i]))
            return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                                  "surface analysis: height %zu (ix = %zu, iy = %zu) = %g: "
                                  "must be finite",
                                  i, i % nx, i / nx, z[i]);
        top = fmax(top, fabs(z[i]));
    }
    sc->z_exp = top > 0 ? ilogb(top) : 0;
    *copy = malloc(2 * n * sizeof **copy);
    if (*copy == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "surface analysis: out of memory for %zu points", n);
    double m = 0;
    for (size_t i = 0; i < n; i++) {
        (*copy)[i] = ldexp(z[i], -sc->z_exp);
        m += (*copy)[i];
    }
    m /= (double)n;
    for (size_t i = 0; i < n; i++)
        (*copy)[i] -= m;
    *mean = ldexp(m, sc->z_exp);
    if (qf_surface_fft_init(f, dim, nx, ny, lx1, ly1, 0) != QF_OK) {
        free(*copy);
        *copy = NULL;
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "surface analysis: out of memory for the FFT of %zu points", n);
    }
    return QF_OK;
}

qf_status qf_surface_analyse_psd(const double *z, size_t nx, size_t ny, double lx, double ly,
                                 int window, size_t bins, double *q, double *c, double *modes,
                                 size_t capacity, size_t *count, char *msg, size_t msg_size)
{
    if (count == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "qf_surface_analyse_psd: the count pointer is NULL");
    if (window != QF_SURFACE_WINDOW_NONE && window != QF_SURFACE_WINDOW_HANN)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "qf_surface_analyse_psd: window = %d: must be 0 (none) or 1 "
                              "(hann)",
                              window);
    if (bins > 100000)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "qf_surface_analyse_psd: bins = %zu: must be <= 100000", bins);
    surface_fft f;
    double *buf, mean;
    surface_scale sc;
    qf_status status = prepare(z, nx, ny, lx, ly, &f, &buf, &sc, &mean, msg, msg_size);
    if (status != QF_OK)
        return status;
    /* 1-D: the halfcomplex spectrum fits in the second half of the copy */
    double *own = f.dim == 2 ? malloc(qf_surface_spec_len(&f) * sizeof *own) : NULL;
    double *spec = f.dim == 2 ? own : buf + f.n;
    if (spec == NULL) {
        status = qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                                "qf_surface_analyse_psd: out of memory");
    } else {
        if (window == QF_SURFACE_WINDOW_HANN)
            qf_surface_apply_hann(&f, buf);
        qf_surface_fft_forward(&f, buf, spec);
        status = qf_surface_psd_from_spec(&f, spec, sc, bins, q, c, modes, capacity, count,
                                          msg, msg_size);
    }
    free(own);
    free(buf);
    qf_surface_fft_free(&f);
    return status;
}

qf_status qf_surface_analyse_stats(const double *z, size_t nx, size_t ny, double lx, double ly,
                                   qf_surface_stats *stats, char *msg, size_t msg_size)
{
    if (stats == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "qf_surface_analyse_stats: the stats pointer is NULL");
    if (stats->struct_size < sizeof(size_t) || stats->struct_size > sizeof *stats)
        return qf_message_set(msg, msg_size, QF_ERR_ABI_MISMATCH,
                              "qf_surface_analyse_stats: stats->struct_size = %zu: set it to "
                              "sizeof(qf_surface_stats) = %zu",
                              stats->struct_size, sizeof *stats);
    surface_fft f;
    double *buf, mean;
    surface_scale sc;
    qf_status status = prepare(z, nx, ny, lx, ly, &f, &buf, &sc, &mean, msg, msg_size);
    if (status != QF_OK)
        return status;
    double *spec = buf + f.n; /* room for 1-D halfcomplex; 2-D needs 2n */
    double *spec2 = f.dim == 2 ? malloc(2 * f.n * sizeof *spec2) : NULL;
    if (f.dim == 2 && spec2 == NULL) {
        free(buf);
        qf_surface_fft_free(&f);
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "qf_surface_analyse_stats: out of memory");
    }
    if (spec2)
        spec = spec2;
    qf_surface_fft_forward(&f, buf, spec);
    qf_surface_stats st;
    status = qf_surface_stats_from_spec(&f, spec, sc, &st, msg, msg_size);
    st.mean_height = mean;
    free(spec2);
    free(buf);
    qf_surface_fft_free(&f);
    if (status != QF_OK)
        return status;
    size_t size = stats->struct_size;
    st.struct_size = size;
    memcpy(stats, &st, size);
    return QF_OK;
}

qf_status qf_surface_fit_psd(const double *q, const double *c, size_t count, double q_min,
                             double q_max, int dimension, qf_surface_fit *fit, char *msg,
                             size_t msg_size)
{
    if (q == NULL || c == NULL || fit == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "qf_surface_fit_psd: q, c and fit must not be NULL");
    if (fit->struct_size < sizeof(size_t) || fit->struct_size > sizeof *fit)
        return qf_message_set(msg, msg_size, QF_ERR_ABI_MISMATCH,
                              "qf_surface_fit_psd: fit->struct_size = %zu: set it to "
                              "sizeof(qf_surface_fit) = %zu",
                              fit->struct_size, sizeof *fit);
    if (dimension != 1 && dimension != 2)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "qf_surface_fit_psd: dimension = %d: must be 1 or 2", dimension);
    if (!(q_min > 0) || !isfinite(q_min) || !(q_max > q_min) || !isfinite(q_max))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "qf_surface_fit_psd: band q_min = %g, q_max = %g 1/m: must be "
                              "finite with 0 < q_min < q_max",
                              q_min, q_max);
    double *x = malloc(2 * (count + 1) * sizeof *x);
    if (x == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "qf_surface_fit_psd: out of memory");
    double *y = x + count + 1;
    size_t n = 0;
    double plateau = 0, plateau2 = 0, plateau_low = HUGE_VAL;
    size_t np = 0;
    for (size_t i = 0; i < count; i++) {
        if (!(q[i] > 0) || !isfinite(q[i]) || !(c[i] > 0) || !isfinite(c[i]))
            continue;
        if (q[i] >= q_min && q[i] <= q_max) {
            x[n] = log10(q[i]);
            y[n] = log10(c[i]);
            n++;
        } else if (q[i] < q_min) {
            double l = log10(c[i]);
            plateau += l;
            plateau2 += l * l;
            plateau_low = fmin(plateau_low, q[i]);
            np++;
        }
    }
    double xmin = HUGE_VAL, xmax = -HUGE_VAL;
    for (size_t i = 0; i < n; i++) {
        xmin = fmin(xmin, x[i]);
        xmax = fmax(xmax, x[i]);
    }
    if (n < 3 || !(xmax > xmin)) {
        free(x);
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "qf_surface_fit_psd: %zu usable points (q > 0, C > 0, distinct q) "
                              "in the band %g <= q <= %g 1/m: need at least 3",
                              n, q_min, q_max);
    }
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(x, 1, y, 1, n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    qf_surface_fit r;
    memset(&r, 0, sizeof r);
    r.points = n;
    r.slope = c1;
    r.slope_error = sqrt(cov11);
    r.hurst = (-c1 - (double)dimension) / 2.0;
    r.hurst_error = r.slope_error / 2.0;
    r.prefactor = pow(10.0, c0);
    r.rolloff_wavevector = NAN;
    r.rolloff_error = NAN;
    if (np >= 2 && c1 != 0) {
        double mean = plateau / (double)np;
        double var = fmax(plateau2 / (double)np - mean * mean, 0.0) * (double)np /
                     (double)(np - 1);
        double f = (mean - c0) / c1;
        double vf = (var / (double)np + cov00 + 2.0 * f * cov01 + f * f * cov11) / (c1 * c1);
        /* A meeting point outside the wave vectors of the points it comes from (the plateau's
         * lowest to the band's highest) is an extrapolation of two levels, not a roll-off
         * seen in the PSD: a line nearly flat meets the plateau anywhere. */
        if (f >= log10(plateau_low) && f <= xmax) {
            r.rolloff_wavevector = pow(10.0, f);
            r.rolloff_error = r.rolloff_wavevector * log(10.0) * sqrt(fmax(vf, 0.0));
        }
    }
    /* The short cut-off: the first point above q_max beyond which C stays below 1e-3 of the
     * line (single noisy modes below the threshold do not count). */
    r.short_cutoff_wavevector = NAN;
    double last_above = q_max;
    for (size_t i = 0; i < count; i++) {
        if (!(q[i] > q_max) || !isfinite(q[i]) || isnan(c[i]))
            continue;
        double line = pow(10.0, c0 + c1 * log10(q[i]));
        if (!(c[i] < 1e-3 * line))
            last_above = fmax(last_above, q[i]);
    }
    for (size_t i = 0; i < count; i++)
        if (q[i] > last_above && isfinite(q[i]) &&
            (isnan(r.short_cutoff_wavevector) || q[i] < r.short_cutoff_wavevector))
            r.short_cutoff_wavevector = q[i];
    free(x);
    size_t size = fit->struct_size;
    r.struct_size = size;
    memcpy(fit, &r, size);
    return QF_OK;
}
