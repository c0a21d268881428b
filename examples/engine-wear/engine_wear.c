/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * engine-wear: a small engine-wear toolchain around libquasifluid's wear estimator.
 *
 *     engine-wear [DUTY_CYCLE.csv [PROFILE.csv [PROFILE.svg]]] [name=value ...]
 *
 * Reads a duty cycle with qf_wear_read_pressure_table (CSV: crank angle in degrees from
 * firing TDC, gas pressure behind the ring in Pa; '#' comments and a header line are
 * skipped; one four-stroke cycle 0-720 deg) as the gas-pressure table, integrates the cycle, prints the
 * liner's mean wear rate in nm/h and writes the wear profile along the stroke as CSV and as
 * an SVG plot. Any parameter of the wear table can be set as name=value (e.g.
 * layer_depth=40e-9 ring_width=1.2e-3 rpm=2000). Uses only the public API; builds in-tree
 * (meson) and out of tree (checked by tests/abi/install_test.sh):
 *
 *     cc engine_wear.c $(pkg-config --cflags --libs libquasifluid) -lm -o engine-wear
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <quasifluid/quasifluid.h>

#define PI 3.14159265358979323846
#define NM_PER_H (1e9 * 3600.0) /* m/s -> nm/h */

static int write_profile_csv(const char *path, const double *y, const double *z, size_t n)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        fprintf(stderr, "engine-wear: cannot write %s: %s\n", path, strerror(errno));
        return 1;
    }
    fprintf(f, "position_m,wear_velocity_m_per_s,wear_rate_nm_per_h\n");
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%.9g,%.9g,%.9g\n", y[i], z[i], z[i] * NM_PER_H);
    return fclose(f) != 0;
}

/* A tick spacing of 1, 2 or 5 times a power of ten that cuts `span` into 4 to 10 intervals:
 * few enough labels to read, round enough to interpolate between. */
static double nice_step(double span)
{
    double magnitude = pow(10, floor(log10(span / 5)));
    double fraction = span / 5 / magnitude; /* in [1, 10) */
    return (fraction < 1.5 ? 1 : fraction < 3.5 ? 2 : fraction < 7.5 ? 5 : 10) * magnitude;
}

/* A line plot of nm/h against position in mm, with axes, ticks and the reversals marked. */
static int write_profile_svg(const char *path, const double *y, const double *z, size_t n,
                             double stroke, double mean_nm_h)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        fprintf(stderr, "engine-wear: cannot write %s: %s\n", path, strerror(errno));
        return 1;
    }
    const double W = 720, H = 420, left = 70, right = 20, top = 40, bottom = 55;
    double xmin = y[0] * 1e3, xmax = y[n - 1] * 1e3, zmax = 0;
    for (size_t i = 0; i < n; i++)
        zmax = fmax(zmax, z[i] * NM_PER_H);
    if (!(zmax > 0))
        zmax = 1;
    double step = nice_step(zmax), ztop = ceil(zmax / step) * step;
    double xstep = nice_step(xmax - xmin);
#define PX(v) (left + ((v) - xmin) / (xmax - xmin) * (W - left - right))
#define PY(v) (H - bottom - (v) / ztop * (H - top - bottom))
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" "
               "font-family=\"sans-serif\" font-size=\"12\">\n", W, H);
    fprintf(f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    fprintf(f, "<text x=\"%g\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">Liner wear "
               "along the stroke (mean %.3g nm/h)</text>\n", W / 2, mean_nm_h);
    fprintf(f, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"black\"/>\n", left,
            H - bottom, W - right, H - bottom);
    fprintf(f, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"black\"/>\n", left, top,
            left, H - bottom);
    for (int k = 0; k * step <= ztop * (1 + 1e-9); k++) {
        double t = k * step;
        fprintf(f, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#ddd\"/>\n", left,
                PY(t), W - right, PY(t));
        fprintf(f, "<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%g</text>\n", left - 6,
                PY(t) + 4, t);
    }
    for (double k = ceil(xmin / xstep); k * xstep <= xmax; k++) {
        double t = k * xstep + 0.0; /* + 0.0: no "-0" label */
        fprintf(f, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"black\"/>\n", PX(t),
                H - bottom, PX(t), H - bottom + 5);
        fprintf(f, "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%g</text>\n", PX(t),
                H - bottom + 18, t);
    }
    const char *names[2] = {"TDC", "BDC"};
    double at[2] = {0, stroke * 1e3};
    for (int k = 0; k < 2; k++)
        fprintf(f, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#c33\" "
                   "stroke-dasharray=\"4 3\"/><text x=\"%g\" y=\"%g\" fill=\"#c33\" "
                   "text-anchor=\"middle\">%s</text>\n",
                PX(at[k]), top, PX(at[k]), H - bottom, PX(at[k]), top - 4, names[k]);
    fprintf(f, "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">position of the ring centre "
               "from its TDC position, mm</text>\n", (left + W - right) / 2, H - 15);
    fprintf(f, "<text transform=\"translate(18 %g) rotate(-90)\" text-anchor=\"middle\">liner "
               "wear rate, nm/h</text>\n", (top + H - bottom) / 2);
    fprintf(f, "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\" points=\"");
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%.2f,%.2f ", PX(y[i] * 1e3), PY(z[i] * NM_PER_H));
    fprintf(f, "\"/>\n</svg>\n");
#undef PX
#undef PY
    return fclose(f) != 0;
}

int main(int argc, char **argv)
{
    const char *files[3] = {NULL, "wear_profile.csv", "wear_profile.svg"};
    int nfiles = 0;
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    for (int i = 1; i < argc; i++) {
        char *eq = strchr(argv[i], '=');
        if (eq == NULL) {
            if (nfiles == 3) {
                fprintf(stderr, "usage: engine-wear [DUTY.csv [PROFILE.csv [PROFILE.svg]]] "
                                "[name=value ...]\n");
                return 2;
            }
            files[nfiles++] = argv[i];
            continue;
        }
        *eq = '\0';
        if (qf_wear_config_set_string(&cfg, argv[i], eq + 1) != QF_OK) {
            fprintf(stderr, "engine-wear: %s\n", qf_wear_config_last_error(&cfg));
            return 2;
        }
    }
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_wear *w = NULL;
    if (qf_wear_create(&cfg, &w, msg, sizeof msg) != QF_OK) {
        fprintf(stderr, "engine-wear: %s\n", msg);
        return 2;
    }
    int status = 0;
    if (files[0] && qf_wear_read_pressure_table(w, files[0]) != QF_OK) {
        fprintf(stderr, "engine-wear: %s\n", qf_wear_last_error(w));
        status = 1;
    }
    qf_wear_engine_result r = {.struct_size = sizeof r};
    if (status == 0 && qf_wear_engine(w, &r) != QF_OK) {
        fprintf(stderr, "engine-wear: %s\n", qf_wear_last_error(w));
        status = 1;
    }
    if (status == 0) {
        size_t n;
        qf_wear_engine_profile(w, NULL, NULL, 0, &n);
        double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
        if (y == NULL || z == NULL || qf_wear_engine_profile(w, y, z, n, &n) != QF_OK) {
            fprintf(stderr, "engine-wear: out of memory\n");
            status = 1;
        } else {
            printf("duty cycle      %s\n", files[0] ? files[0] : "built-in");
            printf("engine          S = %.4g m, lambda = %.3g, %.0f rpm, c_m = %.3g m/s, "
                   "v_max = %.3g m/s\n",
                   cfg.stroke, r.rod_ratio, cfg.rpm, r.mean_piston_speed, r.max_piston_speed);
            printf("contact         L = ring width %.3g m, h = %.3g m, sigma_y = %.3g Pa, "
                   "mean P = %.3g Pa\n",
                   cfg.ring_width, cfg.layer_depth, cfg.yield_stress, r.mean_pressure);
            printf("ring face       %.4g nm/h\n", r.mean_ring_wear_velocity * NM_PER_H);
            printf("liner, mean     %.4g nm/h\n", r.mean_liner_wear_nm_per_hour);
            printf("liner, mid      %.4g nm/h (%.3g m per pass)\n",
                   r.mid_stroke_wear_velocity * NM_PER_H, r.mid_stroke_wear_per_pass);
            printf("liner, TDC zone %.4g nm/h (maximum at %.4g m)\n",
                   r.reversal_wear_velocity_tdc * NM_PER_H, r.max_wear_position);
            printf("liner, BDC zone %.4g nm/h\n", r.reversal_wear_velocity_bdc * NM_PER_H);
            if (write_profile_csv(files[1], y, z, n) != 0 ||
                write_profile_svg(files[2], y, z, n, cfg.stroke,
                                  r.mean_liner_wear_nm_per_hour) != 0)
                status = 1;
            else
                printf("wrote           %s, %s\n", files[1], files[2]);
        }
        free(y);
        free(z);
    }
    qf_wear_destroy(w);
    return status;
}
