/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The sites of the friction scene (mca_scene.h). The rough interface follows
 * docs/physics-surface.md §3: each body's facing surface is a periodic self-affine profile of
 * length L_x by Fourier filtering (qf_surface, Gaussian amplitudes), rms height
 * roughness x d, Hurst exponent roughness_hurst, flat power below the roll-off wave vector
 * 2 pi/(L_x/4), none above 2 pi/(4 d); the lower body's surface is the first realisation of the
 * generator, the upper body's the second. About the middle height y_m of the flat interface,
 * the lower body holds the sites below y_m + z_l(x) - c, the upper body those above
 * y_m + z_u(x) + c, with c = max_x (z_l - z_u)/2: the two surfaces touch at one point and are
 * apart elsewhere, as two rough bodies brought into contact are before the load presses them
 * together. The sites between are empty.
 */
#include <math.h>
#include <stdlib.h>

#include "core/message.h"
#include "mca_scene.h"
#include "quasifluid/qf_surface.h"

/* The smallest even number >= n whose prime factors are all <= 7 (the surface's FFT sizes). */
static size_t smooth_size(size_t n)
{
    for (size_t k = n + (n % 2);; k += 2) {
        size_t r = k;
        for (size_t p = 2; p <= 7; p++)
            while (r % p == 0)
                r /= p;
        if (r == 1)
            return k;
    }
}

/* The two profiles on np points over L_x (lower, then upper). */
static qf_status generate(const qf_mca_config *full, size_t np, double *lower, double *upper,
                          char *msg, size_t msg_size)
{
    qf_surface_config sc;
    qf_surface_config_init(&sc);
    double d = full->diameter, lx = (double)full->columns * d;
    sc.dimension = 1;
    sc.points = (int64_t)np;
    sc.length = lx;
    sc.hurst = full->roughness_hurst;
    sc.rms_height = full->roughness * d;
    sc.rolloff_wavelength = lx / QF_MCA_SCENE_ROLLOFF_PARTS;
    sc.short_cutoff_wavelength = QF_MCA_SCENE_SHORTEST_D * d;
    sc.seed = full->roughness_seed;
    qf_surface *s = NULL;
    char why[QF_ERROR_MESSAGE_SIZE] = "";
    qf_status status = qf_surface_create(&sc, &s, why, sizeof why);
    size_t count = 0;
    if (status == QF_OK)
        status = qf_surface_copy_heights(s, lower, np, &count);
    if (status == QF_OK)
        status = qf_surface_generate(s);
    if (status == QF_OK)
        status = qf_surface_copy_heights(s, upper, np, &count);
    if (status != QF_OK && s != NULL)
        qf_message_copy(why, sizeof why, qf_surface_last_error(s));
    qf_surface_destroy(s);
    if (status != QF_OK)
        return qf_message_set(msg, msg_size, status,
                              "mca parameter 'roughness' = %g: the surface generator refused "
                              "(%s)",
                              full->roughness, why);
    return QF_OK;
}

/* The profile z at x (periodic over np points of spacing dx, linear between them). */
static double height_at(const double *z, size_t np, double dx, double x)
{
    double f = x / dx, k = floor(f);
    size_t a = (size_t)k % np, b = (a + 1) % np;
    return z[a] + (f - k) * (z[b] - z[a]);
}

/* The body of a site of the flat scene. */
static int32_t flat_body(const qf_mca_config *full, size_t r)
{
    size_t nr = (size_t)full->rows;
    if (full->boundary == QF_MCA_BOUNDARY_PERIODIC)
        return QF_MCA_BODY_UPPER;
    if (r == 0)
        return QF_MCA_BODY_BASE;
    if (r == nr - 1)
        return QF_MCA_BODY_TOP;
    return r < nr / 2 ? QF_MCA_BODY_LOWER : QF_MCA_BODY_UPPER;
}

void qf_mca_scene_sites_free(mca_sites *sites)
{
    free(sites->body);
    sites->body = NULL;
}

qf_status qf_mca_scene_sites(const qf_mca_config *full, mca_sites *sites, char *msg,
                             size_t msg_size)
{
    size_t nc = (size_t)full->columns, nr = (size_t)full->rows;
    sites->count = nc * nr;
    sites->kept = sites->count;
    sites->lower_min = sites->upper_max = NAN;
    sites->body = malloc((sites->count ? sites->count : 1) * sizeof *sites->body);
    if (sites->body == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY, "mca: out of memory");
    for (size_t r = 0; r < nr; r++)
        for (size_t c = 0; c < nc; c++)
            sites->body[r * nc + c] = flat_body(full, r);
    if (!(full->roughness > 0) || full->boundary != QF_MCA_BOUNDARY_FRICTION)
        return QF_OK;
    size_t np = smooth_size(QF_MCA_SCENE_POINTS_PER_D * nc);
    double *z = malloc(2 * np * sizeof *z);
    if (z == NULL) {
        qf_mca_scene_sites_free(sites);
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY, "mca: out of memory");
    }
    double *zl = z, *zu = z + np;
    qf_status status = generate(full, np, zl, zu, msg, msg_size);
    if (status != QF_OK) {
        free(z);
        qf_mca_scene_sites_free(sites);
        return status;
    }
    double d = full->diameter, pitch = d * sqrt(3.0) / 2.0, dx = (double)nc * d / (double)np;
    double c = -INFINITY;
    for (size_t k = 0; k < np; k++)
        c = fmax(c, 0.5 * (zl[k] - zu[k]));
    /* The middle of the flat interface: between rows nr/2 - 1 and nr/2. */
    double ym = ((double)(nr / 2) - 0.5) * pitch;
    double lower_min = INFINITY, upper_max = -INFINITY;
    sites->kept = 0;
    for (size_t r = 0; r < nr; r++) {
        for (size_t col = 0; col < nc; col++) {
            size_t s = r * nc + col;
            double x = ((double)col + 0.5 * (double)(r % 2)) * d, y = (double)r * pitch;
            double top_of_lower = ym + height_at(zl, np, dx, x) - c;
            double foot_of_upper = ym + height_at(zu, np, dx, x) + c;
            lower_min = fmin(lower_min, top_of_lower);
            upper_max = fmax(upper_max, foot_of_upper);
            if (r > 0 && r + 1 < nr)
                sites->body[s] = y <= top_of_lower    ? QF_MCA_BODY_LOWER
                                 : y >= foot_of_upper ? QF_MCA_BODY_UPPER
                                                      : -1;
            sites->kept += sites->body[s] >= 0;
        }
    }
    free(z);
    sites->lower_min = lower_min;
    sites->upper_max = upper_max;
    /* Each body keeps whole rows between its rigid row and the interface: the rough surface
     * must not reach the base or the top. */
    double lowest = (double)QF_MCA_SCENE_BULK_ROWS * pitch;
    double highest = (double)(nr - 1 - QF_MCA_SCENE_BULK_ROWS) * pitch;
    if (lower_min < lowest || upper_max > highest) {
        qf_mca_scene_sites_free(sites);
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'roughness' = %g (x diameter %g m): the surfaces "
                              "reach from %.3g to %.3g rows, beyond rows %d to %lld that keep "
                              "%d whole rows in each body of 'rows' = %lld; use more rows or "
                              "less roughness",
                              full->roughness, d, lower_min / pitch, upper_max / pitch,
                              QF_MCA_SCENE_BULK_ROWS,
                              (long long)(nr - 1 - QF_MCA_SCENE_BULK_ROWS),
                              QF_MCA_SCENE_BULK_ROWS, (long long)nr);
    }
    return QF_OK;
}

qf_status qf_mca_scene_check(const qf_mca_config *full, char *msg, size_t msg_size)
{
    if (!(full->roughness > 0))
        return QF_OK;
    if (full->boundary != QF_MCA_BOUNDARY_FRICTION)
        return qf_message_set(msg, msg_size, QF_ERR_NOT_SUPPORTED,
                              "mca parameter 'roughness' = %g: a rough interface needs "
                              "boundary = friction",
                              full->roughness);
    double shortest = QF_MCA_SCENE_SHORTEST_D * QF_MCA_SCENE_ROLLOFF_PARTS;
    if (!((double)full->columns > shortest))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'roughness' = %g: the roll-off at length/%g must "
                              "exceed the shortest wavelength %g diameters: 'columns' = %lld "
                              "must be > %g",
                              full->roughness, QF_MCA_SCENE_ROLLOFF_PARTS,
                              QF_MCA_SCENE_SHORTEST_D, (long long)full->columns, shortest);
    mca_sites sites;
    qf_status status = qf_mca_scene_sites(full, &sites, msg, msg_size);
    if (status == QF_OK)
        qf_mca_scene_sites_free(&sites);
    return status;
}
