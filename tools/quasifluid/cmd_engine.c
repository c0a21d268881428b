/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * `quasifluid engine [name=value ...] [pressure_table=PATH]`: the liner wear of a piston
 * engine over its duty cycle (docs/physics-wear.md §5-§7): slider-crank kinematics, ring tension
 * plus the gas pressure behind the ring (built-in trace or a CSV of crank angle in degrees
 * and pressure in Pa), the ring face as the friction zone (L = ring_width), and the liner
 * wear profile along the stroke with its mean in nm/h.
 *
 * Files: without --json the profile goes to engine.csv and its plot to engine.svg unless
 * --csv/--svg name other paths or --no-files is given; with --json only the files asked for.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_csv.h"
#include "cli_json.h"
#include "cli_params.h"
#include "cli_prefactor.h"
#include "cli_svg.h"
#include "commands.h"
#include "quasifluid/qf_wear.h"

CLI_MODEL_DEFINE(engine_model, wear);

#define NM_PER_H (1e9 * 3600.0)
#define DEFAULT_CSV "engine.csv"
#define DEFAULT_SVG "engine.svg"

static const char synopsis[] =
    "Liner wear of a piston engine over its duty cycle (docs/physics-wear.md): slider-crank\n"
    "kinematics (stroke, rod_length, rpm), ring-liner pressure = ring_pressure + gas pressure\n"
    "behind the ring (built-in gaussian peak, or pressure_table=PATH: CSV of crank angle in\n"
    "degrees from firing TDC and pressure in Pa over one cycle), the ring face of width\n"
    "ring_width as the friction zone (L = ring_width; zone_length is not used), and the share\n"
    "of the load in boundary contact (boundary_fraction, rising to 1 below film_velocity).\n"
    "A point of the liner loses c h^2/ring_width per pass of the ring. Prints the mean liner\n"
    "wear in nm/h and the reversal zones; the profile goes to " DEFAULT_CSV " and its plot to\n"
    DEFAULT_SVG " (--csv/--svg choose other paths, --no-files writes none; with --json only\n"
    "the files asked for).";

enum { EXTRA_TABLE, EXTRA_COUNT };

typedef struct engine_out {
    qf_wear_engine_result r;
    qf_wear_estimate ring; /* closed form at c_m and the mean pressure */
    qf_wear_config cfg;
    size_t n;
    double *y, *z;
} engine_out;

static void print_json(const engine_out *o)
{
    const qf_wear_engine_result *r = &o->r;
    cli_json j;
    cli_json_init(&j, stdout);
    cli_json_begin_object(&j, NULL);
    cli_json_number(&j, "mean_wear_velocity", r->mean_liner_wear_velocity);
    cli_json_number(&j, "mean_wear_nm_per_hour", r->mean_liner_wear_nm_per_hour);
    cli_json_number(&j, "mean_ring_wear_velocity", r->mean_ring_wear_velocity);
    cli_json_number(&j, "mid_stroke_wear_velocity", r->mid_stroke_wear_velocity);
    cli_json_number(&j, "mid_stroke_wear_per_pass", r->mid_stroke_wear_per_pass);
    cli_json_number(&j, "max_wear_velocity", r->max_liner_wear_velocity);
    cli_json_number(&j, "max_wear_position", r->max_wear_position);
    cli_json_number(&j, "reversal_wear_velocity_tdc", r->reversal_wear_velocity_tdc);
    cli_json_number(&j, "reversal_wear_velocity_bdc", r->reversal_wear_velocity_bdc);
    cli_json_number(&j, "crank_radius", r->crank_radius);
    cli_json_number(&j, "rod_ratio", r->rod_ratio);
    cli_json_number(&j, "revolutions_per_second", r->revolutions_per_second);
    cli_json_number(&j, "mean_piston_speed", r->mean_piston_speed);
    cli_json_number(&j, "max_piston_speed", r->max_piston_speed);
    cli_json_number(&j, "mean_pressure", r->mean_pressure);
    cli_json_number(&j, "ring_width", o->cfg.ring_width);
    /* the ring face in the closed form at the mean piston speed and the mean pressure */
    cli_json_number(&j, "wear_velocity", o->ring.wear_velocity);
    cli_json_number(&j, "diffusion_coefficient", o->ring.diffusion_coefficient);
    cli_json_number(&j, "escape_time", o->ring.escape_time);
    cli_json_number(&j, "contact_fraction", o->ring.contact_fraction);
    cli_json_number(&j, "layer_depth", o->ring.layer_depth);
    cli_json_number(&j, "prefactor", o->ring.prefactor);
    cli_json_string(&j, "prefactor_source", cli_prefactor_source(&o->cfg));
    cli_json_begin_array(&j, "profile");
    for (size_t i = 0; i < o->n; i++) {
        cli_json_begin_object(&j, NULL);
        cli_json_number(&j, "position", o->y[i]);
        cli_json_number(&j, "wear_velocity", o->z[i]);
        cli_json_end_object(&j);
    }
    cli_json_end_array(&j);
    cli_json_end_object(&j);
}

static void print_summary(const engine_out *o, const char *csv, const char *svg)
{
    const qf_wear_engine_result *r = &o->r;
    printf("quasifluid engine: S = %.6g m, lambda = %.4g, %.6g rpm, c_m = %.4g m/s, v_max = "
           "%.4g m/s, mean P = %.4g Pa\n",
           o->cfg.stroke, r->rod_ratio, o->cfg.rpm, r->mean_piston_speed, r->max_piston_speed,
           r->mean_pressure);
    printf("  zone                L = ring_width = %.6g m, h = %.6g m, prefactor %.6g (%s)\n",
           o->cfg.ring_width, o->ring.layer_depth, o->ring.prefactor,
           cli_prefactor_source(&o->cfg));
    printf("  liner, mean         %.6g nm/h (%.6g m/s)\n", r->mean_liner_wear_nm_per_hour,
           r->mean_liner_wear_velocity);
    printf("  liner, mid stroke   %.6g nm/h (%.4g m per pass)\n",
           r->mid_stroke_wear_velocity * NM_PER_H, r->mid_stroke_wear_per_pass);
    printf("  liner, TDC zone     %.6g nm/h; maximum at %.4g m from TDC\n",
           r->reversal_wear_velocity_tdc * NM_PER_H, r->max_wear_position);
    printf("  liner, BDC zone     %.6g nm/h\n", r->reversal_wear_velocity_bdc * NM_PER_H);
    printf("  ring face           %.6g nm/h\n", r->mean_ring_wear_velocity * NM_PER_H);
    if (csv)
        printf("  wrote %s (position, wear_velocity, nm/h)\n", csv);
    if (svg)
        printf("  wrote %s (liner wear rate along the stroke)\n", svg);
}

static int write_csv(const engine_out *o, const char *path)
{
    cli_csv csv;
    if (cli_csv_open(&csv, "engine", path) != 0)
        return 1;
    const char *header[] = {"position", "wear_velocity", "wear_nm_per_hour"};
    cli_csv_header(&csv, header, 3);
    for (size_t i = 0; i < o->n; i++) {
        double row[3] = {o->y[i], o->z[i], o->z[i] * NM_PER_H};
        cli_csv_row(&csv, row, 3);
    }
    return cli_csv_close(&csv, "engine", path);
}

static int write_svg(const engine_out *o, const char *path)
{
    double *x = malloc(o->n * sizeof *x), *v = malloc(o->n * sizeof *v);
    if (x == NULL || v == NULL) {
        free(x);
        free(v);
        return 1;
    }
    for (size_t i = 0; i < o->n; i++) {
        x[i] = o->y[i] * 1e3;
        v[i] = o->z[i] * NM_PER_H;
    }
    char title[160], message[256];
    snprintf(title, sizeof title, "Liner wear along the stroke: mean %.3g nm/h",
             o->r.mean_liner_wear_nm_per_hour);
    cli_svg_series series = {"liner wear rate", x, v, o->n, CLI_SVG_LINE, NULL};
    cli_svg_plot plot = {title, "position of the ring from its TDC position, mm",
                         "liner wear rate, nm/h", 0, 0, &series, 1, 0, 0};
    int rc = cli_svg_write(path, &plot, message, sizeof message);
    if (rc != 0)
        cli_error("engine", "%s", message);
    free(x);
    free(v);
    return rc;
}

/* The library names the table by what it is ("pressure table '<path>': ..."); on this command
 * line it is the parameter pressure_table, so the message opens with that name instead. */
static void report_table_error(const char *path, const char *message)
{
    char noun[QF_ERROR_MESSAGE_SIZE];
    int n = snprintf(noun, sizeof noun, "pressure table '%s'", path);
    if (n > 0 && (size_t)n < sizeof noun && strncmp(message, noun, (size_t)n) == 0)
        cli_error("engine", "pressure_table = '%s'%s", path, message + n);
    else
        cli_error("engine", "pressure_table = '%s': %s", path, message);
}

int cmd_engine(int argc, char **argv)
{
    cli_extra extras[EXTRA_COUNT] = {
        {"pressure_table", "", "built-in",
         "table of crank angle (deg from firing TDC) and gas pressure behind the ring (Pa): two "
         "fields a row by ',' ';' or blanks, '#' comments, one optional header", NULL},
    };
    static const cli_unused unused[] = {
        {"velocity", "the sliding velocity is the piston's, from stroke, rod_length and rpm"},
        {"pressure", "the contact pressure is ring_pressure plus the gas pressure behind the "
                     "ring (gas_pressure_peak or pressure_table)"},
        {"zone_length", "the friction zone of ring and liner is the ring face: set ring_width"},
    };
    cli_spec spec = {"engine", synopsis, &engine_model, extras, EXTRA_COUNT,
                     "the CSV and the SVG", unused, sizeof unused / sizeof unused[0]};
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    cli_options opt;
    int r = cli_parse(&spec, &cfg, argc, argv, &opt);
    if (r != 0)
        return r;
    if (cli_handle_help(&spec, &opt))
        return CLI_EXIT_OK;
    /* L = b: the ring face is the friction zone (docs/physics-wear.md §6) */
    if (qf_wear_config_set(&cfg, "zone_length", cfg.ring_width) != QF_OK ||
        qf_wear_config_validate(&cfg) != QF_OK) {
        /* zone_length is refused on this command line: a message about it is about ring_width */
        const char *msg = qf_wear_config_last_error(&cfg);
        if (strstr(msg, "zone_length") != NULL)
            cli_error("engine", "ring_width = %g m (the friction zone, zone_length = ring_width): "
                      "%s", cfg.ring_width, msg);
        else
            cli_error("engine", "%s", msg);
        return CLI_EXIT_USAGE;
    }
    const char *csv_path = opt.csv_path, *svg_path = opt.svg_path;
    if (!opt.json && !opt.no_files) {
        csv_path = csv_path ? csv_path : DEFAULT_CSV;
        svg_path = svg_path ? svg_path : DEFAULT_SVG;
    }
    char message[QF_ERROR_MESSAGE_SIZE] = "";
    qf_wear *w = NULL;
    qf_status status = qf_wear_create(&cfg, &w, message, sizeof message);
    if (status != QF_OK) { /* the wear estimator's zone is the ring face */
        /* zone_length is ring_width here: a small zone for the prefactor is the wear command's */
        const char *where = cfg.model == QF_WEAR_MONTECARLO
                                ? "engine: zone_length = ring_width; measure the prefactor with "
                                  "`quasifluid wear model=montecarlo zone_length=<small>`"
                                : "engine: zone_length = ring_width";
        cli_error("engine", "%s (%s)", message[0] ? message : qf_status_string(status), where);
        return status == QF_ERR_OUT_OF_MEMORY ? CLI_EXIT_RUNTIME : CLI_EXIT_USAGE;
    }
    const char *table_path = extras[EXTRA_TABLE].value;
    if (table_path && qf_wear_read_pressure_table(w, table_path) != QF_OK) {
        report_table_error(table_path, qf_wear_last_error(w));
        qf_wear_destroy(w);
        return CLI_EXIT_USAGE;
    }
    engine_out o;
    memset(&o, 0, sizeof o);
    o.cfg = cfg;
    o.r.struct_size = sizeof o.r;
    o.ring.struct_size = sizeof o.ring;
    int code = CLI_EXIT_OK;
    if (qf_wear_engine(w, &o.r) != QF_OK ||
        qf_wear_evaluate(w, o.r.mean_piston_speed, o.r.mean_pressure, NAN, &o.ring) != QF_OK ||
        qf_wear_engine_profile(w, NULL, NULL, 0, &o.n) != QF_OK) {
        cli_error("engine", "%s", qf_wear_last_error(w));
        qf_wear_destroy(w);
        return CLI_EXIT_RUNTIME;
    }
    o.y = malloc(o.n * sizeof *o.y);
    o.z = malloc(o.n * sizeof *o.z);
    if (o.y == NULL || o.z == NULL || qf_wear_engine_profile(w, o.y, o.z, o.n, &o.n) != QF_OK) {
        cli_error("engine", "out of memory for the profile");
        code = CLI_EXIT_RUNTIME;
    } else {
        if (csv_path && write_csv(&o, csv_path) != 0)
            code = CLI_EXIT_RUNTIME;
        if (svg_path && write_svg(&o, svg_path) != 0)
            code = CLI_EXIT_RUNTIME;
        if (opt.json)
            print_json(&o);
        else if (!opt.quiet)
            print_summary(&o, csv_path, svg_path);
    }
    free(o.y);
    free(o.z);
    qf_wear_destroy(w);
    return code;
}
