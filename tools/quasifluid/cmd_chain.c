/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * `quasifluid chain [name=value ...]`: runs the sheet chain (eq. 2) over `duration` with an
 * observer that records every `observe_every` steps, then prints the layer depth, mu, the
 * sliding interfaces and the energy balance; writes the observations as CSV and the
 * window-averaged velocity of sheet n against its depth n*spacing as SVG (the paper's Fig. 4).
 *
 * Files: without --json the CSV and SVG go to chain.csv and chain.svg in the current
 * directory unless --csv/--svg name other paths or --no-files is given; with --json only the
 * files asked for are written, so that a toolchain gets no side effects.
 */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_csv.h"
#include "cli_json.h"
#include "cli_observation.h"
#include "cli_params.h"
#include "cli_svg.h"
#include "commands.h"
#include "quasifluid/qf_chain.h"

CLI_MODEL_DEFINE(chain_model, chain);

#define DEFAULT_CSV "chain.csv"
#define DEFAULT_SVG "chain.svg"
/* Rows of the CSV when observe_every is automatic: enough to plot, small enough to read. */
#define AUTO_ROWS 1000
/* Fewest fixed steps between two automatic observations (see auto_observe_every). */
#define MIN_STEPS_PER_OBSERVATION 20

static const char synopsis[] =
    "Runs the multi-layer sheet chain of Popov & Psakhie (2006), eq. (2), over `duration`\n"
    "and reports the depth of the sliding (quasi-fluid) layer, the friction coefficient\n"
    "mu = shear_stress/pressure, the sliding interfaces (net slip of more than one period\n"
    "over the averaging window) and the energy balance, with eq. (1)'s estimate\n"
    "eta V0 / sigma0 of the layer depth. The defaults (units=material) are the 92 MPa grade\n"
    "of the paper's Table 1 steel on 40 nm sheets at 30 m/s under P = 60 MPa, an underdamped\n"
    "chain (gamma = 0.41) that forms a layer; units=reduced gives the dimensionless set\n"
    "m = f0 = k = a = 1 (gamma = 0.1, v = 50, N = 60).\n"
    "Without --json the observations go to " DEFAULT_CSV " and the velocity profile to\n"
    DEFAULT_SVG " in the current directory (--csv/--svg choose other paths, --no-files\n"
    "writes none); with --json only the files asked for are written.";

typedef struct run_state {
    cli_csv csv;
    int csv_open;
    uint64_t last_row_step;
    int have_row;
    uint64_t rows;
    /* Without a dt an adaptive integrator observes at each of its own steps, whose number is
     * not known ahead: a row is written once per row_interval of time (0: every one). */
    double row_interval, next_row_time;
} run_state;

static int observe(const qf_observation *obs, void *user)
{
    run_state *rs = user;
    if (rs->row_interval > 0 && obs->time < rs->next_row_time)
        return 0;
    if (rs->row_interval > 0)
        rs->next_row_time = (floor(obs->time / rs->row_interval) + 1.0) * rs->row_interval;
    if (rs->csv_open) {
        cli_csv_observation_row(&rs->csv, obs);
        rs->last_row_step = obs->step;
        rs->have_row = 1;
        rs->rows++;
    }
    return 0;
}

typedef struct summary {
    qf_observation obs;
    qf_chain_stats stats;
    qf_chain_config eff; /* effective config: automatic values resolved */
    qf_chain_layer layer;
    uint64_t sliding, top_sliding;
    char integrator[32];
    double residual; /* (W - D - K - U) / max(|W|, |D|, |K|, |U|), 0 for an all-zero ledger */
    double gamma, v_star, reduced_velocity; /* docs/chain.md: gamma, V* = omega0/k, V0/V* */
    double estimate; /* eq. (1): eta V0 / sigma0 = alpha a V0 / f0, in either unit system */
    int material;    /* units = material: SI quantities; else dimensionless numbers */
    size_t n1;
    double *depth, *mean_velocity, *sliding_flags;
    int restarted;               /* --restart: the run went on from a checkpoint */
    uint64_t start_step;         /* where the run started */
    double start_time;
    uint64_t checkpoints_written; /* saves of --checkpoint */
} summary;

static int gather(qf_chain *chain, summary *s)
{
    memset(s, 0, sizeof *s);
    s->obs.struct_size = sizeof s->obs;
    s->stats.struct_size = sizeof s->stats;
    s->eff.struct_size = sizeof s->eff;
    s->layer.struct_size = sizeof s->layer;
    if (qf_chain_observe(chain, &s->obs) != QF_OK ||
        qf_chain_layer_get(chain, &s->layer) != QF_OK ||
        qf_chain_stats_get(chain, &s->stats) != QF_OK ||
        qf_chain_get_config(chain, &s->eff) != QF_OK ||
        qf_chain_sliding_interfaces(chain, &s->sliding, &s->top_sliding) != QF_OK ||
        qf_chain_config_get_string(&s->eff, "integrator", s->integrator,
                                   sizeof s->integrator) != QF_OK ||
        qf_chain_copy_array(chain, QF_CHAIN_MEAN_VELOCITIES, NULL, 0, &s->n1) != QF_OK)
        return 1;
    s->depth = malloc(s->n1 * sizeof *s->depth);
    s->mean_velocity = malloc(s->n1 * sizeof *s->mean_velocity);
    s->sliding_flags = malloc(s->n1 * sizeof *s->sliding_flags);
    if (s->depth == NULL || s->mean_velocity == NULL || s->sliding_flags == NULL)
        return 1;
    size_t count = 0;
    if (qf_chain_copy_array(chain, QF_CHAIN_MEAN_VELOCITIES, s->mean_velocity, s->n1, &count) !=
            QF_OK ||
        qf_chain_copy_array(chain, QF_CHAIN_SLIDING, s->sliding_flags, s->n1, &count) != QF_OK)
        return 1;
    for (size_t n = 0; n < s->n1; n++)
        s->depth[n] = (double)n * s->eff.spacing;
    const qf_observation *o = &s->obs;
    /* Relative to the largest term of the ledger, not to the input alone: a run whose input
     * is 0 (v = 1e-300, a ramp that has not started) still has a finite, meaningful residual,
     * and an all-zero ledger closes exactly. Where the input dominates, as in any run that
     * slides, this is the residual relative to the input. */
    double rest = o->input_work - o->dissipated_energy - o->kinetic_energy - o->potential_energy;
    double scale = fmax(fmax(fabs(o->input_work), fabs(o->dissipated_energy)),
                        fmax(fabs(o->kinetic_energy), fabs(o->potential_energy)));
    s->residual = scale > 0 ? rest / scale : 0.0;
    /* The groups that alone set the dimensionless solution (with gamma1 and N). */
    double k = 2 * 3.14159265358979323846 / s->eff.period;
    double omega0 = sqrt(s->eff.amplitude * k / s->eff.sheet_mass);
    s->gamma = s->eff.damping / (s->eff.sheet_mass * omega0);
    s->v_star = omega0 / k;
    s->reduced_velocity = s->eff.velocity / s->v_star;
    s->estimate = s->eff.damping * s->eff.spacing * fabs(s->eff.velocity) / s->eff.amplitude;
    s->material = s->eff.units == QF_CHAIN_UNITS_MATERIAL;
    return 0;
}

static void print_json(const summary *s)
{
    cli_json j;
    cli_json_init(&j, stdout);
    cli_json_begin_object(&j, NULL);
    cli_observation_json(&j, &s->obs);
    cli_json_string(&j, "units", s->material ? "material" : "reduced");
    cli_json_number(&j, "estimated_layer_depth", s->estimate);
    cli_json_number(&j, "layer_depth_ratio", s->obs.layer_depth / s->estimate);
    cli_json_uint(&j, "sliding_interfaces", s->sliding);
    cli_json_uint(&j, "top_sliding_interfaces", s->top_sliding);
    cli_json_number(&j, "surface_layer_depth", s->layer.surface_layer_depth);
    cli_json_number(&j, "moving_depth", s->layer.moving_depth);
    cli_json_number(&j, "gamma", s->gamma);
    cli_json_number(&j, "reduced_velocity", s->reduced_velocity);
    cli_json_int(&j, "layers", s->eff.layers);
    cli_json_string(&j, "integrator", s->integrator);
    cli_json_uint(&j, "steps", s->stats.steps);
    cli_json_number(&j, "dt", s->eff.dt);
    cli_json_number(&j, "duration", s->eff.duration);
    cli_json_number(&j, "average_time", s->eff.average_time);
    cli_json_number(&j, "spacing", s->eff.spacing);
    cli_json_number(&j, "energy_residual", s->residual);
    cli_json_uint(&j, "rhs_evaluations", s->stats.rhs_evaluations);
    cli_json_uint(&j, "rejected_steps", s->stats.rejected_steps);
    cli_json_number(&j, "stable_dt", s->stats.stable_dt);
    /* where the run started from (a new chain or a checkpoint), at which step and time */
    cli_json_string(&j, "started_from", s->restarted ? "checkpoint" : "config");
    cli_json_uint(&j, "start_step", s->start_step);
    cli_json_number(&j, "start_time", s->start_time);
    cli_json_uint(&j, "checkpoints_written", s->checkpoints_written);
    cli_json_begin_array(&j, "depth");
    for (size_t n = 0; n < s->n1; n++)
        cli_json_number(&j, NULL, s->depth[n]);
    cli_json_end_array(&j);
    cli_json_begin_array(&j, "mean_velocity");
    for (size_t n = 0; n < s->n1; n++)
        cli_json_number(&j, NULL, s->mean_velocity[n]);
    cli_json_end_array(&j);
    cli_json_end_object(&j);
}

/* The sliding interfaces below the block at the surface, under locked interfaces: slip planes
 * that the layer depth counts but that are no part of a surface layer. */
static void print_deep_planes(const summary *s)
{
    uint64_t deep = s->sliding - s->top_sliding;
    if (deep == 0)
        return;
    printf("  deep slip planes    %" PRIu64 " (interface", deep);
    const char *sep = deep > 1 ? "s " : " ";
    int listed = 0;
    for (size_t i = (size_t)s->top_sliding; i < s->n1; i++) {
        if (s->sliding_flags[i] == 0.0)
            continue;
        if (listed == 8) {
            printf(", ...");
            break;
        }
        printf("%s%zu", sep, i);
        sep = ", ";
        listed++;
    }
    if (s->top_sliding == 0)
        printf(") under locked interfaces; no surface layer: the sheets above move rigidly\n");
    else
        printf(") under locked interfaces, not part of the surface layer\n");
}

/* A quantity as the unit system has it: with SI units an engineering prefix ("160 nm",
 * "78.3 MPa"), with reduced units the bare number (no unit: it is dimensionless). */
typedef struct quantity {
    char s[48];
} quantity;

static quantity q(const summary *s, double value, const char *unit)
{
    static const char *const prefixes[] = {"a", "f", "p", "n", "u", "m", "", "k", "M", "G", "T"};
    quantity out;
    if (!s->material || !isfinite(value) || value == 0.0) {
        snprintf(out.s, sizeof out.s, s->material ? "%.6g %s" : "%.6g", value, unit);
        return out;
    }
    int e = (int)floor(log10(fabs(value)) / 3.0);
    e = e < -6 ? -6 : e > 4 ? 4 : e;
    snprintf(out.s, sizeof out.s, "%.4g %s%s", value / pow(10.0, 3 * e), prefixes[e + 6], unit);
    return out;
}

static void print_units(const summary *s)
{
    const qf_chain_config *c = &s->eff;
    if (!s->material) {
        printf("  units               reduced: every number below is dimensionless (m, f0, k "
               "and a as given; defaults m = f0 = k = a = 1)\n");
        return;
    }
    double g = c->youngs_modulus / (2 * (1 + c->poisson_ratio));
    printf("  units               material, SI: sheets of d = %s, rho = %.6g kg/m^3, G = %s, "
           "sigma0 = %s, eta = %.4g Pa s\n",
           q(s, c->diameter, "m").s, c->density, q(s, g, "Pa").s,
           q(s, c->ultimate_strength, "Pa").s, c->viscosity);
    printf("                      (m = rho d, f0 = sigma0, alpha = eta/d, f0 k = G/d: "
           "docs/chain.md, \"Material units\")\n");
}

static void print_summary(const summary *s, const char *csv_path, uint64_t rows,
                          const char *svg_path)
{
    const qf_observation *o = &s->obs;
    printf("quasifluid chain: %" PRId64 " layers, integrator %s, dt = %s, %" PRIu64
           " steps, t = %s\n",
           s->eff.layers, s->integrator,
           isnan(s->eff.dt) ? "none (its own steps)" : q(s, s->eff.dt, "s").s, s->stats.steps,
           q(s, o->time, "s").s);
    print_units(s);
    printf("  sliding interfaces  %" PRIu64 " in all, %" PRIu64
           " contiguous from the top (over the last %s)\n",
           s->sliding, s->top_sliding, q(s, s->eff.average_time, "s").s);
    printf("  layer depth         %s  (= spacing %s x %" PRIu64
           ", the sliding interfaces in all)\n",
           q(s, o->layer_depth, "m").s, q(s, s->eff.spacing, "m").s, s->sliding);
    printf("  eq. (1)             eta V0 / sigma0 = %s%s; layer depth / eq. (1) = %.3g\n",
           q(s, s->estimate, "m").s, s->material ? "" : " (eta = alpha a, sigma0 = f0)",
           o->layer_depth / s->estimate);
    printf("  surface layer       %s  (= spacing x %" PRIu64 ", the block contiguous from the "
           "top)\n",
           q(s, s->layer.surface_layer_depth, "m").s, s->top_sliding);
    printf("  moving depth        %s  (mean velocity profile: at rest from there down)\n",
           q(s, s->layer.moving_depth, "m").s);
    print_deep_planes(s);
    /* 1.19: the edge of the interface law's bistability (docs/chain.md) */
    const char *regime = s->gamma < 1.19
                             ? "eq. (1) expects about gamma v sliding interfaces"
                             : "overdamped (gamma >= 1.19), not bistable: no layer expected";
    if (s->eff.drive == QF_CHAIN_DRIVE_VELOCITY)
        printf("  dimensionless       gamma = %.4g, v = V/V* = %.4g (V* = omega0/k = %s), "
               "gamma v = %.4g: %s\n",
               s->gamma, s->reduced_velocity, q(s, s->v_star, "m/s").s,
               s->gamma * s->reduced_velocity, regime);
    else
        printf("  dimensionless       gamma = %.4g%s\n", s->gamma,
               s->gamma < 1.19 ? "" : ": overdamped (gamma >= 1.19), not bistable");
    printf("  friction            shear stress %s, mu = %.6g  (= shear stress / P, P = %s, "
           "V = %s; P does not enter eq. (2))\n",
           q(s, o->shear_stress, "Pa").s, o->friction_coefficient, q(s, o->normal_stress, "Pa").s,
           q(s, o->sliding_velocity, "m/s").s);
    printf("  energy%s  input %.6g = dissipated %.6g + kinetic %.6g + potential "
           "%.6g; residual %.2e of the largest term\n",
           s->material ? ", J/m^2     " : "            ", o->input_work, o->dissipated_energy,
           o->kinetic_energy, o->potential_energy, s->residual);
    if (s->stats.rejected_steps || s->eff.integrator >= QF_CHAIN_RKF45)
        printf("  work                %" PRIu64 " internal steps, %" PRIu64
               " force evaluations, %" PRIu64 " rejected\n",
               s->stats.internal_steps, s->stats.rhs_evaluations, s->stats.rejected_steps);
    if (csv_path)
        printf("  wrote %s (%" PRIu64 " observations)\n", csv_path, rows);
    if (svg_path)
        printf("  wrote %s (mean velocity of sheet n against depth n*spacing)\n", svg_path);
}

static int write_svg(const summary *s, const char *path)
{
    char title[128], message[256];
    snprintf(title, sizeof title, "Velocity profile: %" PRId64 " layers, %" PRIu64
             " sliding interface%s", s->eff.layers, s->sliding, cli_plural(s->sliding));
    cli_svg_series series = {"mean velocity of sheet n", s->depth, s->mean_velocity, s->n1,
                             CLI_SVG_LINE | CLI_SVG_MARKERS, NULL};
    cli_svg_plot plot = {title, s->material ? "depth n*spacing, m" : "depth n*spacing (reduced)",
                         s->material ? "window-averaged velocity, m/s"
                                     : "window-averaged velocity (reduced)",
                         0, 0, &series, 1, 0, 0};
    if (cli_svg_write(path, &plot, message, sizeof message) != 0) {
        cli_error("chain", "%s", message);
        return 1;
    }
    return 0;
}

/* The automatic observation interval in steps: about AUTO_ROWS rows over the run, and at
 * least MIN_STEPS_PER_OBSERVATION steps of a fixed-step scheme between two observations, so
 * that observing costs under a tenth of the run (an observation costs about as much as one
 * verlet step, docs/performance.md). Without a dt (an adaptive integrator: a step is one of
 * its own, of a dozen force evaluations) every step is observed and a row written once per
 * AUTO_ROWS-th of the duration (*row_interval). */
static uint64_t auto_observe_every(const qf_chain_config *eff, double *row_interval)
{
    if (isnan(eff->dt)) {
        *row_interval = eff->duration / AUTO_ROWS;
        return 1;
    }
    double steps = ceil(eff->duration / eff->dt);
    uint64_t every = steps > AUTO_ROWS ? (uint64_t)(steps / AUTO_ROWS) : 1;
    return every < MIN_STEPS_PER_OBSERVATION ? MIN_STEPS_PER_OBSERVATION : every;
}

/* The extras of this command, in help order. */
enum { EXTRA_OBSERVE_EVERY, EXTRA_CHECKPOINT_EVERY, EXTRA_COUNT };

/* Runs to `end` (the configured duration: qf_chain_run, which lands on it; another end, as
 * after --restart with duration=: qf_chain_advance). With a checkpoint path the state is saved
 * there every `every` steps (0: only at the end) and at the end; the steps between saves
 * are the steps of the run without them (the chain's bits do not depend on how its steps are
 * grouped into calls). */
static qf_status run_to(qf_chain *chain, double end, const char *path, uint64_t every,
                        uint64_t *saves)
{
    qf_chain_config eff;
    eff.struct_size = sizeof eff;
    qf_chain_get_config(chain, &eff);
    qf_observation o;
    o.struct_size = sizeof o;
    qf_status status = QF_OK;
    while (path != NULL && every > 0 && status == QF_OK) {
        qf_chain_stats st;
        st.struct_size = sizeof st;
        qf_chain_observe(chain, &o);
        qf_chain_stats_get(chain, &st);
        if (!(o.time + (double)every * st.dt < end))
            break;
        status = qf_chain_step(chain, every);
        if (status == QF_OK && (status = qf_chain_save_file(chain, path)) == QF_OK)
            ++*saves;
    }
    if (status != QF_OK)
        return status;
    qf_chain_observe(chain, &o);
    if (end == eff.duration)
        status = qf_chain_run(chain);
    else if (end > o.time)
        status = qf_chain_advance(chain, end - o.time);
    if (status == QF_OK && path != NULL && (status = qf_chain_save_file(chain, path)) == QF_OK)
        ++*saves;
    return status;
}

/* The chain a run starts from: created from the config, or loaded from --restart=PATH (to go
 * on to `duration` when it is given, else to the checkpoint's own duration). */
static qf_status start_chain(const qf_chain_config *cfg, const cli_options *opt,
                             qf_chain **chain, double *end, char *message, size_t size)
{
    if (opt->restart_path == NULL) {
        qf_status status = qf_chain_create(cfg, chain, message, size);
        if (status == QF_OK) {
            qf_chain_config eff;
            eff.struct_size = sizeof eff;
            qf_chain_get_config(*chain, &eff);
            *end = eff.duration;
        }
        return status;
    }
    qf_status status = qf_chain_load_file(opt->restart_path, chain, message, size);
    if (status != QF_OK)
        return status;
    qf_chain_config eff;
    eff.struct_size = sizeof eff;
    qf_chain_get_config(*chain, &eff);
    *end = isnan(cfg->duration) ? eff.duration : cfg->duration;
    return QF_OK;
}

int cmd_chain(int argc, char **argv)
{
    cli_extra extras[EXTRA_COUNT] = {
        {"observe_every", "1", "auto",
         "steps between observations (CSV rows); auto = about 1000 rows over the run, at "
         "least 20 steps apart (verlet, rk4); without a dt an adaptive integrator observes "
         "each of its steps and about 1000 rows are written",
         NULL},
        {"checkpoint_every", "1", "end",
         "steps between the saves of --checkpoint=PATH; end = only at the end of the run", NULL},
    };
    cli_spec spec = {"chain", synopsis, &chain_model, extras, EXTRA_COUNT, "the CSV and the SVG",
                     NULL, 0};
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);

    cli_options opt;
    int r = cli_parse(&spec, &cfg, argc, argv, &opt);
    if (r != 0)
        return r;
    if (cli_handle_help(&spec, &opt))
        return CLI_EXIT_OK;
    uint64_t every = 0; /* 0 = auto */
    if (cli_parse_uint("chain", &extras[EXTRA_OBSERVE_EVERY], 1, UINT64_MAX, &every) != 0)
        return CLI_EXIT_USAGE;
    uint64_t checkpoint_every = 0; /* 0 = at the end only */
    if (cli_parse_uint("chain", &extras[EXTRA_CHECKPOINT_EVERY], 1, UINT64_MAX,
                       &checkpoint_every) != 0)
        return CLI_EXIT_USAGE;
    double asked_duration = NAN;
    qf_chain_config_get(&cfg, "duration", &asked_duration);
    if (opt.restart_path != NULL && opt.parameters_given > (isnan(asked_duration) ? 0u : 1u)) {
        cli_error("chain", "--restart=%s goes on with the checkpoint's config: of the chain's "
                  "parameters only duration= (where the run ends) may be given with it",
                  opt.restart_path);
        return CLI_EXIT_USAGE;
    }

    if (opt.json && opt.csv_path && strcmp(opt.csv_path, "-") == 0) {
        cli_error("chain", "--json and --csv=- would both write to stdout: give --csv a file");
        return CLI_EXIT_USAGE;
    }
    if (opt.restart_path == NULL && qf_chain_config_validate(&cfg) != QF_OK) {
        cli_error("chain", "%s", qf_chain_config_last_error(&cfg));
        return CLI_EXIT_USAGE;
    }
    const char *csv_path = opt.csv_path, *svg_path = opt.svg_path;
    if (!opt.json && !opt.no_files) {
        csv_path = csv_path ? csv_path : DEFAULT_CSV;
        svg_path = svg_path ? svg_path : DEFAULT_SVG;
    }

    char message[QF_ERROR_MESSAGE_SIZE] = "";
    qf_chain *chain = NULL;
    double end = NAN;
    qf_status status = start_chain(&cfg, &opt, &chain, &end, message, sizeof message);
    if (status != QF_OK) {
        cli_error("chain", "%s", message[0] ? message : qf_status_string(status));
        return status == QF_ERR_OUT_OF_MEMORY || status == QF_ERR_IO ? CLI_EXIT_RUNTIME
                                                                     : CLI_EXIT_USAGE;
    }
    qf_observation start;
    start.struct_size = sizeof start;
    qf_chain_observe(chain, &start);
    if (opt.restart_path != NULL && end < start.time) {
        cli_error("chain", "duration = %.17g s ends before the checkpoint's time %.17g s in %s",
                  end, start.time, opt.restart_path);
        qf_chain_destroy(chain);
        return CLI_EXIT_USAGE;
    }
    run_state rs;
    memset(&rs, 0, sizeof rs);
    if (every == 0) {
        qf_chain_config eff;
        eff.struct_size = sizeof eff;
        qf_chain_get_config(chain, &eff);
        every = auto_observe_every(&eff, &rs.row_interval);
    }
    int exit_code = CLI_EXIT_OK;
    if (csv_path) {
        if (cli_csv_open(&rs.csv, "chain", csv_path) != 0) {
            qf_chain_destroy(chain);
            return CLI_EXIT_RUNTIME;
        }
        rs.csv_open = 1;
        cli_csv_observation_header(&rs.csv);
        qf_observation first;
        first.struct_size = sizeof first;
        qf_chain_observe(chain, &first);
        observe(&first, &rs);
    }
    qf_chain_set_observer(chain, observe, &rs, every);
    uint64_t saves = 0;
    status = run_to(chain, end, opt.checkpoint_path, checkpoint_every, &saves);

    summary s;
    if (status != QF_OK) {
        cli_error("chain", "%s", qf_chain_last_error(chain)[0] ? qf_chain_last_error(chain)
                                                               : qf_status_string(status));
        exit_code = CLI_EXIT_RUNTIME;
    } else if (gather(chain, &s) != 0) {
        cli_error("chain", "cannot read the results: %s", qf_chain_last_error(chain));
        exit_code = CLI_EXIT_RUNTIME;
    } else {
        rs.row_interval = 0; /* the final state closes the series, whatever its time */
        if (rs.csv_open && (!rs.have_row || rs.last_row_step != s.obs.step))
            observe(&s.obs, &rs);
        if (svg_path && write_svg(&s, svg_path) != 0)
            exit_code = CLI_EXIT_RUNTIME;
        s.restarted = opt.restart_path != NULL;
        s.checkpoints_written = saves;
        s.start_step = start.step;
        s.start_time = start.time;
        if (opt.json)
            print_json(&s);
        else if (!opt.quiet)
            print_summary(&s, csv_path, rs.rows, svg_path);
    }
    if (rs.csv_open && cli_csv_close(&rs.csv, "chain", csv_path) != 0)
        exit_code = CLI_EXIT_RUNTIME;
    if (status == QF_OK) {
        free(s.depth);
        free(s.mean_velocity);
        free(s.sliding_flags);
    }
    qf_chain_destroy(chain);
    return exit_code;
}
