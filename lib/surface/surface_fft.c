/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * FFTs of periodic grids with GSL's mixed-radix routines, in the convention of docs/physics-surface.md §1
 * zhat = dx sum z exp(-i q x). Sizes are validated before GSL is called (its default error
 * handler aborts): even sides >= 4 whose prime factors are 2, 3, 5, 7 (GSL's fast radices;
 * larger factors fall back to an O(n^2) generic pass, so they are refused).
 */
#include <math.h>
#include <string.h>

#include "core/message.h"
#include "surface_internal.h"

qf_status qf_surface_check_side(const char *what, size_t n, size_t max, char *msg,
                                size_t msg_size)
{
    if (n < 4 || n > max)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "%s = %zu is out of range: must be >= 4 and <= %zu", what, n, max);
    if (n % 2 != 0)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "%s = %zu is not usable for the FFT: must be even (the Nyquist "
                              "mode must exist)",
                              what, n);
    size_t r = n;
    static const size_t primes[] = {2, 3, 5, 7};
    for (size_t i = 0; i < 4; i++)
        while (r % primes[i] == 0)
            r /= primes[i];
    if (r != 1)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "%s = %zu is not usable for the FFT: has the prime factor(s) %zu; "
                              "use a size whose prime factors are 2, 3, 5 and 7 (e.g. 2^k)",
                              what, n, r);
    return QF_OK;
}

qf_status qf_surface_fft_init(surface_fft *f, int dim, size_t nx, size_t ny, double lx,
                              double ly, int with_inverse)
{
    memset(f, 0, sizeof *f);
    f->dim = dim;
    f->nx = nx;
    f->ny = dim == 2 ? ny : 1;
    f->n = f->nx * f->ny;
    f->lx = lx;
    f->ly = dim == 2 ? ly : 1.0;
    f->dx = lx / (double)nx;
    f->dy = dim == 2 ? ly / (double)ny : 1.0;
    int ok;
    if (dim == 1) {
        f->rw = gsl_fft_real_wavetable_alloc(nx);
        f->hw = with_inverse ? gsl_fft_halfcomplex_wavetable_alloc(nx) : NULL;
        f->rws = gsl_fft_real_workspace_alloc(nx);
        ok = f->rw && (f->hw || !with_inverse) && f->rws;
    } else {
        f->cwx = gsl_fft_complex_wavetable_alloc(nx);
        f->cwy = gsl_fft_complex_wavetable_alloc(ny);
        f->cwsx = gsl_fft_complex_workspace_alloc(nx);
        f->cwsy = gsl_fft_complex_workspace_alloc(ny);
        ok = f->cwx && f->cwy && f->cwsx && f->cwsy;
    }
    if (!ok) {
        qf_surface_fft_free(f);
        return QF_ERR_OUT_OF_MEMORY;
    }
    return QF_OK;
}

void qf_surface_fft_free(surface_fft *f)
{
    if (f->rw)
        gsl_fft_real_wavetable_free(f->rw);
    if (f->hw)
        gsl_fft_halfcomplex_wavetable_free(f->hw);
    if (f->rws)
        gsl_fft_real_workspace_free(f->rws);
    if (f->cwx)
        gsl_fft_complex_wavetable_free(f->cwx);
    if (f->cwy)
        gsl_fft_complex_wavetable_free(f->cwy);
    if (f->cwsx)
        gsl_fft_complex_workspace_free(f->cwsx);
    if (f->cwsy)
        gsl_fft_complex_workspace_free(f->cwsy);
    f->rw = NULL;
    f->hw = NULL;
    f->rws = NULL;
    f->cwx = f->cwy = NULL;
    f->cwsx = f->cwsy = NULL;
}

size_t qf_surface_spec_len(const surface_fft *f) { return f->dim == 1 ? f->n : 2 * f->n; }

size_t qf_surface_mode_count(const surface_fft *f) { return f->dim == 1 ? f->n / 2 + 1 : f->n; }

/* In-place transpose of an n x n interleaved complex matrix, in cache-sized tiles. */
static void transpose_square(double *data, size_t n)
{
    enum { TILE = 32 };
    for (size_t ib = 0; ib < n; ib += TILE)
        for (size_t jb = ib; jb < n; jb += TILE)
            for (size_t i = ib; i < ib + TILE && i < n; i++)
                for (size_t j = (jb == ib ? i + 1 : jb); j < jb + TILE && j < n; j++) {
                    double *a = data + 2 * (i * n + j), *b = data + 2 * (j * n + i);
                    double re = a[0], im = a[1];
                    a[0] = b[0];
                    a[1] = b[1];
                    b[0] = re;
                    b[1] = im;
                }
}

static void fft_rows(double *data, size_t rows, size_t len, const gsl_fft_complex_wavetable *w,
                     gsl_fft_complex_workspace *ws, int inverse)
{
    for (size_t r = 0; r < rows; r++) {
        gsl_complex_packed_array row = data + 2 * r * len;
        if (inverse)
            gsl_fft_complex_inverse(row, 1, len, w, ws);
        else
            gsl_fft_complex_forward(row, 1, len, w, ws);
    }
}

/* 2-D transform in place: every row, then every column (row-major, interleaved complex).
 * Square grids transpose so that the column pass runs on contiguous rows too (a strided
 * column pass misses the cache and the TLB on every element for large maps). */
static void fft2(const surface_fft *f, double *data, int inverse)
{
    fft_rows(data, f->ny, f->nx, f->cwx, f->cwsx, inverse);
    if (f->nx == f->ny) {
        transpose_square(data, f->nx);
        fft_rows(data, f->nx, f->ny, f->cwy, f->cwsy, inverse);
        transpose_square(data, f->nx);
        return;
    }
    for (size_t ix = 0; ix < f->nx; ix++) {
        gsl_complex_packed_array col = data + 2 * ix;
        if (inverse)
            gsl_fft_complex_inverse(col, f->nx, f->ny, f->cwy, f->cwsy);
        else
            gsl_fft_complex_forward(col, f->nx, f->ny, f->cwy, f->cwsy);
    }
}

void qf_surface_fft_forward(const surface_fft *f, const double *z, double *spec)
{
    if (f->dim == 1) {
        memcpy(spec, z, f->n * sizeof *z);
        gsl_fft_real_transform(spec, 1, f->n, f->rw, f->rws);
        for (size_t i = 0; i < f->n; i++)
            spec[i] *= f->dx;
        return;
    }
    for (size_t i = 0; i < f->n; i++) {
        spec[2 * i] = z[i];
        spec[2 * i + 1] = 0.0;
    }
    fft2(f, spec, 0);
    double area = f->dx * f->dy;
    for (size_t i = 0; i < 2 * f->n; i++)
        spec[i] *= area;
}

void qf_surface_fft_inverse(const surface_fft *f, const double *spec, double *z, double *work)
{
    if (f->dim == 1) {
        memcpy(work, spec, f->n * sizeof *spec);
        gsl_fft_halfcomplex_inverse(work, 1, f->n, f->hw, f->rws); /* includes 1/N */
        for (size_t i = 0; i < f->n; i++)
            z[i] = work[i] / f->dx;
        return;
    }
    memcpy(work, spec, 2 * f->n * sizeof *spec);
    fft2(f, work, 1); /* includes 1/(nx ny) */
    double inv_area = 1.0 / (f->dx * f->dy);
    for (size_t i = 0; i < f->n; i++)
        z[i] = work[2 * i] * inv_area;
}

double qf_surface_mode_q(const surface_fft *f, size_t m, double *weight)
{
    if (f->dim == 1) {
        if (weight)
            *weight = (m == 0 || m == f->n / 2) ? 1.0 : 2.0;
        return 2.0 * QF_PI * (double)m / f->lx;
    }
    size_t ix = m % f->nx, iy = m / f->nx;
    double kx = ix <= f->nx / 2 ? (double)ix : (double)ix - (double)f->nx;
    double ky = iy <= f->ny / 2 ? (double)iy : (double)iy - (double)f->ny;
    if (weight)
        *weight = 1.0;
    double qx = 2.0 * QF_PI * kx / f->lx, qy = 2.0 * QF_PI * ky / f->ly;
    return sqrt(qx * qx + qy * qy);
}

void qf_surface_mode_ptr(const surface_fft *f, double *spec, size_t m, double **re,
                         double **im)
{
    if (f->dim == 2) {
        *re = spec + 2 * m;
        *im = spec + 2 * m + 1;
        return;
    }
    if (m == 0) {
        *re = spec;
        *im = NULL;
    } else if (m == f->n / 2) {
        *re = spec + f->n - 1;
        *im = NULL;
    } else {
        *re = spec + 2 * m - 1;
        *im = spec + 2 * m;
    }
}
