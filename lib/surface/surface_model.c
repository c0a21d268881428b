/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The self-affine PSD model with roll-off and cut-offs (docs/physics-surface.md §2 and §3) and Fourier
 * filtering. A realisation is a real white-noise field taken to Fourier space and filtered
 * there: the transform of real noise is Hermitian by construction (no symmetry to enforce by
 * hand), with <|what|^2> = cell * A, so what * sqrt(C/cell) has <|zhat|^2>/A = C (Gaussian
 * amplitudes) and what/|what| * sqrt(C A) has |zhat|^2/A = C exactly (random phases only).
 * Our own implementation of the Hu & Tonder / Ramisetti algorithm, tested by T4 and T5.
 */
#include <gsl/gsl_randist.h>
#include <math.h>

#include "core/message.h"
#include "surface_internal.h"

/* The band limits carry a relative slack so that q_s = Nyquist keeps the Nyquist mode. */
#define BAND_SLACK 1e-9

static double shape(const surface_model *m, double q)
{
    if (q < m->q_l * (1.0 - BAND_SLACK) || q > m->q_s * (1.0 + BAND_SLACK) || q <= 0)
        return 0.0;
    if (q < m->q_r)
        return 1.0;
    return pow(q / m->q_r, -m->exponent);
}

double qf_surface_model_eval(const surface_model *m, double q) { return m->c_r * shape(m, q); }

qf_status qf_surface_model_from(const qf_surface_config *cfg, surface_model *m, char *msg,
                                size_t msg_size)
{
    m->dim = (int)cfg->dimension;
    m->q_l = 2.0 * QF_PI / cfg->long_cutoff_wavelength;
    m->q_r = 2.0 * QF_PI / cfg->rolloff_wavelength;
    m->q_s = 2.0 * QF_PI / cfg->short_cutoff_wavelength;
    m->exponent = (double)m->dim + 2.0 * cfg->hurst;
    m->c_r = 1.0;
    /* Normalise on the grid: (1/A) sum over all modes q != 0 of C = rms_height^2. The 2-D
     * sum runs over one quadrant and uses the symmetry of |q| (kx -> -kx, ky -> -ky). */
    size_t n = (size_t)cfg->points;
    double dq = 2.0 * QF_PI / cfg->length, sum = 0.0, area;
    if (m->dim == 1) {
        for (size_t k = 1; k <= n / 2; k++)
            sum += (k == n / 2 ? 1.0 : 2.0) * shape(m, dq * (double)k);
        area = cfg->length;
    } else {
        for (size_t iy = 0; iy <= n / 2; iy++) {
            double wy = (iy == 0 || iy == n / 2) ? 1.0 : 2.0;
            for (size_t ix = 0; ix <= n / 2; ix++) {
                double wx = (ix == 0 || ix == n / 2) ? 1.0 : 2.0;
                double q = dq * hypot((double)ix, (double)iy);
                sum += wx * wy * shape(m, q);
            }
        }
        area = cfg->length * cfg->length;
    }
    if (!(sum > 0))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface cut-offs leave no grid mode: q_L = %g 1/m, q_s = %g 1/m, "
                              "grid modes 2 pi/L = %g to pi N/L = %g 1/m "
                              "(long_cutoff_wavelength = %g m, short_cutoff_wavelength = %g m)",
                              m->q_l, m->q_s, dq, dq * (double)(n / 2),
                              cfg->long_cutoff_wavelength, cfg->short_cutoff_wavelength);
    m->c_r = cfg->rms_height * cfg->rms_height * area / sum;
    if (!isfinite(m->c_r) || !(m->c_r > 0))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "surface parameter 'rms_height' = %g m gives a PSD plateau C_r = "
                              "%g that is not a positive finite number",
                              cfg->rms_height, m->c_r);
    return QF_OK;
}

void qf_surface_synthesise(const surface_fft *f, const surface_model *m, int exact,
                           gsl_rng *rng, double *spec, double *work)
{
    for (size_t i = 0; i < f->n; i++)
        work[i] = gsl_ran_gaussian_ziggurat(rng, 1.0);
    qf_surface_fft_forward(f, work, spec);
    double cell = f->dx * f->dy, area = f->lx * f->ly;
    size_t modes = qf_surface_mode_count(f);
    for (size_t k = 0; k < modes; k++) {
        double *re, *im;
        qf_surface_mode_ptr(f, spec, k, &re, &im);
        double c = qf_surface_model_eval(m, qf_surface_mode_q(f, k, NULL));
        double factor;
        if (exact) {
            double mag = im ? hypot(*re, *im) : fabs(*re);
            if (!(mag > 0)) { /* probability zero: the magnitude with phase 0 */
                *re = 1.0;
                mag = 1.0;
            }
            factor = sqrt(c * area) / mag;
        } else {
            factor = sqrt(c / cell);
        }
        *re *= factor;
        if (im)
            *im *= factor;
    }
}

qf_status qf_surface_model_psd(const qf_surface_config *cfg, const double *q, size_t count,
                               double *c)
{
    if (cfg == NULL || (count > 0 && (q == NULL || c == NULL)))
        return QF_ERR_NULL_ARGUMENT;
    qf_surface_config full;
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_status status = qf_surface_resolve(cfg, &full, msg, sizeof msg);
    if (status != QF_OK)
        return status;
    surface_model m;
    status = qf_surface_model_from(&full, &m, msg, sizeof msg);
    if (status != QF_OK)
        return status;
    for (size_t i = 0; i < count; i++)
        c[i] = isfinite(q[i]) ? qf_surface_model_eval(&m, fabs(q[i])) : NAN;
    return QF_OK;
}
