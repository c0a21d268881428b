/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * `quasifluid surface [name=value ...]`: generates a rough profile or map from the PSD model
 * (docs/physics-surface.md §2-§3), optionally evolves it for `steps` steps of the stochastic transport model
 * (§4.1), and analyses it: h_rms, rms slope and curvature, the PSD, and a power-law fit of the
 * Hurst exponent over a band. Writes the heights as text, the PSD as CSV (q, psd, modes,
 * model) and a log-log plot of the PSD with the model line as SVG.
 *
 * Files: without --json the heights go to surface.txt, the PSD to surface_psd.csv and the
 * plot to surface_psd.svg unless --csv/--svg/heights= name other paths or --no-files is given;
 * with --json only the files asked for are written.
 */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_csv.h"
#include "cli_json.h"
#include "cli_params.h"
#include "cli_svg.h"
#include "commands.h"
#include "quasifluid/qf_surface.h"
#include "surface_band.h"

CLI_MODEL_DEFINE(surface_model, surface);

#define DEFAULT_HEIGHTS "surface.txt"
#define DEFAULT_CSV "surface_psd.csv"
#define DEFAULT_SVG "surface_psd.svg"

static const char synopsis[] =
    "Generates a periodic rough profile (dimension=1) or square map (dimension=2) by Fourier\n"
    "filtering a self-affine PSD (Hurst exponent, roll-off, cut-offs, target rms height;\n"
    "docs/physics-surface.md section 3), optionally evolves it for `steps` exact\n"
    "Ornstein-Uhlenbeck steps of the stochastic transport model\n"
    "dz/dt = -D (-d2/dx2)^(order/2) z + noise (section 4 there, a reconstruction), and\n"
    "analyses it: rms height, slope and curvature, the PSD\n"
    "C1D = |zhat|^2/L (C2D = |zhat|^2/A, radially averaged), and a least-squares fit of\n"
    "log C against log q over [fit_min, fit_max] giving the Hurst exponent and its error.\n"
    "Without --json it writes the heights to " DEFAULT_HEIGHTS ", the PSD to " DEFAULT_CSV "\n"
    "and a log-log plot with the model line to " DEFAULT_SVG " (--csv/--svg/heights= choose\n"
    "other paths, --no-files writes none); with --json only the files asked for are written.";

enum { EXTRA_STEPS, EXTRA_FIT_MIN, EXTRA_FIT_MAX, EXTRA_HEIGHTS, EXTRA_COUNT };

typedef struct result {
    qf_surface_config eff;
    qf_surface_stats stats;
    qf_surface_fit fit;
    qf_observation obs;
    size_t count;
    double *q, *c, *modes, *model;
    double fit_min, fit_max, d;
    uint64_t steps;
    const char *rolloff; /* what the fit says of the roll-off (surface_band_rolloff) */
} result;

/* The expectation of the PSD after `t` of evolution from a realisation of the model: the
 * initial PSD decays as exp(-2 lambda t) and the noise adds (Gamma/2 lambda)(1 - exp(-2
 * lambda t)); at t = 0 it is the generator's model (0 for a flat start). */
static void model_line(result *r)
{
    qf_surface_model_psd(&r->eff, r->q, r->count, r->model);
    double t = r->obs.time;
    int flat = r->eff.initial == QF_SURFACE_INITIAL_FLAT;
    for (size_t i = 0; i < r->count; i++) {
        double c0 = flat ? 0.0 : r->model[i];
        if (!(t > 0)) {
            r->model[i] = c0;
            continue;
        }
        double q2 = r->q[i] * r->q[i];
        double lambda = r->d * (r->eff.smoothing_order == 2 ? q2 : q2 * q2);
        double x = 2.0 * lambda * t;
        double grow = x > 1e-12 ? -expm1(-x) / (2.0 * lambda) : t;
        r->model[i] = c0 * exp(-x) + r->eff.noise_strength * grow;
    }
}

static int analyse(qf_surface *s, result *r)
{
    r->eff.struct_size = sizeof r->eff;
    r->stats.struct_size = sizeof r->stats;
    r->fit.struct_size = sizeof r->fit;
    r->obs.struct_size = sizeof r->obs;
    if (qf_surface_get_config(s, &r->eff) != QF_OK || qf_surface_stats_get(s, &r->stats) != QF_OK ||
        qf_surface_observe(s, &r->obs) != QF_OK ||
        qf_surface_transport_coefficient(s, &r->d) != QF_OK ||
        qf_surface_copy_psd(s, NULL, NULL, NULL, 0, &r->count) != QF_OK)
        return 1;
    r->q = malloc(4 * (r->count + 1) * sizeof *r->q);
    if (r->q == NULL)
        return 1;
    r->c = r->q + r->count + 1;
    r->modes = r->c + r->count + 1;
    r->model = r->modes + r->count + 1;
    if (qf_surface_copy_psd(s, r->q, r->c, r->modes, r->count, &r->count) != QF_OK)
        return 1;
    model_line(r);
    return 0;
}

/* The band the fit uses, from what the user gave and the state the analysis saw. */
static surface_band band_of(const result *r, int min_given, int max_given)
{
    surface_band b = {&r->eff, r->obs.time, r->d, r->steps, r->fit_min, r->fit_max,
                      min_given, max_given};
    return b;
}

static void print_json(const result *r)
{
    cli_json j;
    cli_json_init(&j, stdout);
    cli_json_begin_object(&j, NULL);
    cli_json_int(&j, "dimension", r->eff.dimension);
    cli_json_int(&j, "points", r->eff.points);
    cli_json_number(&j, "length", r->eff.length);
    char initial[32] = "";
    qf_surface_config_get_string(&r->eff, "initial", initial, sizeof initial);
    cli_json_string(&j, "initial", initial);
    cli_json_number(&j, "hurst", r->eff.hurst);
    cli_json_number(&j, "target_rms_height", r->eff.rms_height);
    cli_json_int(&j, "seed", r->eff.seed);
    cli_json_uint(&j, "steps", r->steps);
    cli_json_number(&j, "time", r->obs.time);
    cli_json_number(&j, "mean_height", r->stats.mean_height);
    cli_json_number(&j, "rms_height", r->stats.rms_height);
    cli_json_number(&j, "rms_slope", r->stats.rms_slope);
    cli_json_number(&j, "rms_curvature", r->stats.rms_curvature);
    cli_json_number(&j, "hurst_exponent", r->fit.hurst);
    cli_json_number(&j, "hurst_exponent_error", r->fit.hurst_error);
    cli_json_number(&j, "psd_slope", r->fit.slope);
    cli_json_number(&j, "psd_slope_error", r->fit.slope_error);
    cli_json_number(&j, "fit_min", r->fit_min);
    cli_json_number(&j, "fit_max", r->fit_max);
    cli_json_uint(&j, "fit_points", r->fit.points);
    cli_json_string(&j, "rolloff", r->rolloff);
    cli_json_number(&j, "rolloff_wavevector", r->fit.rolloff_wavevector);
    cli_json_number(&j, "rolloff_wavevector_error", r->fit.rolloff_error);
    cli_json_number(&j, "short_cutoff_wavevector", r->fit.short_cutoff_wavevector);
    cli_json_uint(&j, "psd_points", r->count);
    cli_json_end_object(&j);
}

static void print_summary(const result *r, const char *heights, const char *csv,
                          const char *svg)
{
    /* A flat start has no generator: its H and target height would describe nothing. */
    int flat = r->eff.initial == QF_SURFACE_INITIAL_FLAT;
    char start[64];
    if (flat)
        snprintf(start, sizeof start, "flat start");
    else
        snprintf(start, sizeof start, "H = %.4g", r->eff.hurst);
    printf("quasifluid surface: %s of %" PRId64 "%s points, L = %.6g m, %s, seed %" PRId64
           "%s\n",
           r->eff.dimension == 1 ? "profile" : "map", r->eff.points,
           r->eff.dimension == 2 ? "^2" : "", r->eff.length, start, r->eff.seed,
           r->steps ? ", evolved" : "");
    if (r->steps)
        printf("  evolution           %" PRIu64 " steps, t = %.6g s, D = %.6g, order %" PRId64
               "\n",
               r->steps, r->obs.time, r->d, r->eff.smoothing_order);
    if (flat)
        printf("  rms height          %.6g m\n", r->stats.rms_height);
    else
        printf("  rms height          %.6g m (target %.6g m)\n", r->stats.rms_height,
               r->eff.rms_height);
    printf("  rms slope           %.6g\n", r->stats.rms_slope);
    printf("  rms curvature       %.6g 1/m\n", r->stats.rms_curvature);
    printf("  PSD fit             slope %.4f +- %.4f over %zu points in [%.4g, %.4g] 1/m\n",
           r->fit.slope, r->fit.slope_error, r->fit.points, r->fit_min, r->fit_max);
    printf("  Hurst exponent      %.4f +- %.4f\n", r->fit.hurst, r->fit.hurst_error);
    if (isfinite(r->fit.rolloff_wavevector))
        printf("  roll-off            q_r = %.4g +- %.2g 1/m\n", r->fit.rolloff_wavevector,
               r->fit.rolloff_error);
    else if (strcmp(r->rolloff, "no_plateau") == 0)
        printf("  roll-off            not located: fewer than 2 PSD points below the band\n");
    else
        printf("  roll-off            not located: the line meets the level below the band "
               "outside the PSD\n");
    if (heights)
        printf("  wrote %s (heights)\n", heights);
    if (csv)
        printf("  wrote %s (%zu PSD points: q, psd, modes, model)\n", csv, r->count);
    if (svg)
        printf("  wrote %s (log-log PSD with the model line)\n", svg);
}

static int write_csv(const result *r, const char *path)
{
    cli_csv csv;
    if (cli_csv_open(&csv, "surface", path) != 0)
        return 1;
    static const char *const names[] = {"q", "psd", "modes", "model"};
    cli_csv_header(&csv, names, 4);
    for (size_t i = 0; i < r->count; i++) {
        double row[4] = {r->q[i], r->c[i], r->modes[i], r->model[i]};
        cli_csv_row(&csv, row, 4);
    }
    return cli_csv_close(&csv, "surface", path);
}

static int write_svg(const result *r, const char *path)
{
    char title[160], message[256];
    snprintf(title, sizeof title, "PSD: %s, N = %" PRId64 ", H fit = %.3f +- %.3f",
             r->eff.dimension == 1 ? "profile" : "map", r->eff.points, r->fit.hurst,
             r->fit.hurst_error);
    double fx[2] = {r->fit_min, r->fit_max};
    double fy[2] = {r->fit.prefactor * pow(r->fit_min, r->fit.slope),
                    r->fit.prefactor * pow(r->fit_max, r->fit.slope)};
    cli_svg_series series[3] = {
        {"measured PSD", r->q, r->c, r->count, CLI_SVG_MARKERS, NULL},
        {"model", r->q, r->model, r->count, CLI_SVG_LINE, NULL},
        {"fit", fx, fy, 2, CLI_SVG_LINE, NULL},
    };
    cli_svg_plot plot = {title,
                         "wave vector q, 1/m",
                         r->eff.dimension == 1 ? "C1D = |zhat|^2/L, m^3"
                                               : "C2D = |zhat|^2/A, m^4",
                         1,
                         1,
                         series,
                         3,
                         0,
                         0};
    if (cli_svg_write(path, &plot, message, sizeof message) != 0) {
        cli_error("surface", "%s", message);
        return 1;
    }
    return 0;
}

int cmd_surface(int argc, char **argv)
{
    cli_extra extras[EXTRA_COUNT] = {
        {"steps", "1", "0", "evolution steps of dt before the analysis (0: the generated surface)",
         NULL},
        {"fit_min", "1/m", "auto",
         "lower end of the fit band; auto = max(1.01 q_r, 4 pi/L), or 3 q_1 after evolution",
         NULL},
        {"fit_max", "1/m", "auto", "upper end of the fit band; auto = min(q_s, q_Nyquist)/2",
         NULL},
        {"heights", "", DEFAULT_HEIGHTS, "path of the heights file (x z lines, or a matrix)",
         NULL},
    };
    cli_spec spec = {"surface", synopsis, &surface_model, extras, EXTRA_COUNT,
                     "heights, CSV and SVG", NULL, 0};
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    cli_options opt;
    int rc = cli_parse(&spec, &cfg, argc, argv, &opt);
    if (rc != 0)
        return rc;
    if (cli_handle_help(&spec, &opt))
        return CLI_EXIT_OK;
    result r;
    memset(&r, 0, sizeof r);
    r.fit_min = NAN;
    r.fit_max = NAN;
    if (cli_parse_uint("surface", &extras[EXTRA_STEPS], 0, UINT64_C(100000000), &r.steps) != 0 ||
        cli_parse_real("surface", &extras[EXTRA_FIT_MIN], 0, HUGE_VAL, &r.fit_min) != 0 ||
        cli_parse_real("surface", &extras[EXTRA_FIT_MAX], 0, HUGE_VAL, &r.fit_max) != 0)
        return CLI_EXIT_USAGE;
    if (qf_surface_config_validate(&cfg) != QF_OK) {
        cli_error("surface", "%s", qf_surface_config_last_error(&cfg));
        return CLI_EXIT_USAGE;
    }
    int min_given = extras[EXTRA_FIT_MIN].value != NULL;
    int max_given = extras[EXTRA_FIT_MAX].value != NULL;
    if (surface_band_check_grid(&cfg, min_given, max_given) != 0)
        return CLI_EXIT_USAGE;
    const char *heights = extras[EXTRA_HEIGHTS].value, *csv = opt.csv_path, *svg = opt.svg_path;
    if (!opt.json && !opt.no_files) {
        heights = heights ? heights : DEFAULT_HEIGHTS;
        csv = csv ? csv : DEFAULT_CSV;
        svg = svg ? svg : DEFAULT_SVG;
    }
    char message[QF_ERROR_MESSAGE_SIZE] = "";
    qf_surface *s = NULL;
    qf_status status = qf_surface_create(&cfg, &s, message, sizeof message);
    if (status != QF_OK) {
        cli_error("surface", "%s", message[0] ? message : qf_status_string(status));
        return status == QF_ERR_OUT_OF_MEMORY ? CLI_EXIT_RUNTIME : CLI_EXIT_USAGE;
    }
    int exit_code = CLI_EXIT_OK;
    if (r.steps > 0 && (status = qf_surface_step(s, r.steps)) != QF_OK) {
        cli_error("surface", "%s", qf_surface_last_error(s));
        exit_code = CLI_EXIT_RUNTIME;
    } else if (analyse(s, &r) != 0) {
        cli_error("surface", "cannot read the results: %s", qf_surface_last_error(s));
        exit_code = CLI_EXIT_RUNTIME;
    } else {
        surface_band band = band_of(&r, min_given, max_given);
        surface_band_resolve(&band);
        r.fit_min = band.fit_min;
        r.fit_max = band.fit_max;
        status = qf_surface_fit_psd(r.q, r.c, r.count, r.fit_min, r.fit_max,
                                    (int)r.eff.dimension, &r.fit, message, sizeof message);
        if (status != QF_OK) {
            /* name what set the band's ends and why it holds no fit */
            surface_band_report(&band, r.q, r.c, r.model, r.count, message);
            exit_code = CLI_EXIT_USAGE; /* the band or the parameters leave too few points */
        } else {
            r.rolloff = surface_band_rolloff(&band, &r.fit, r.q, r.c, r.count);
            if (heights && qf_surface_write_file(s, heights) != QF_OK) {
                cli_error("surface", "%s", qf_surface_last_error(s));
                exit_code = CLI_EXIT_RUNTIME;
            }
            if (csv && write_csv(&r, csv) != 0)
                exit_code = CLI_EXIT_RUNTIME;
            if (svg && write_svg(&r, svg) != 0)
                exit_code = CLI_EXIT_RUNTIME;
            if (opt.json)
                print_json(&r);
            else if (!opt.quiet)
                print_summary(&r, heights, csv, svg);
        }
    }
    free(r.q);
    qf_surface_destroy(s);
    return exit_code;
}
