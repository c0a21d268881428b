/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * `quasifluid friction [preset=fig2|soft] [duration=SECONDS] [name=value ...]`: the friction
 * scene of the MCA domain run over `duration` of simulated time with a readout window, then
 * the steady readouts: layer thicknesses, friction coefficient with its block error, shear
 * stress, the profiles across the layer. On a terminal a progress line on stderr; --csv=PATH
 * writes the observations; snapshot=PATTERN with snapshot_every=N writes the domain every N
 * steps as extended XYZ or VTK; Ctrl-C stops after the current sample and writes what
 * there is.
 *
 * The command's own names are the rows of `extras` (an enum index each): a new one is a row
 * there and its parse in parse_run.
 */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli_csv.h"
#include "cli_json.h"
#include "cli_params.h"
#include "commands.h"
#include "mca_snapshot.h"
#include "quasifluid/qf_mca.h"

CLI_MODEL_DEFINE(friction_model, mca);

/* Exit status of a run stopped by SIGINT (128 + the signal, as a shell reports it). */
#define EXIT_INTERRUPTED 130
/* Samples of the readout window when sample_every is automatic, and the fewest steps
 * between two. */
#define AUTO_SAMPLES 2000
/* Seconds of wall time between two progress lines. */
#define PROGRESS_INTERVAL 0.5

static const char synopsis[] =
    "Runs the friction scene of the movable-cellular-automata domain (boundary=friction: a\n"
    "rigid top driven at `velocity` under `pressure`, an upper and a lower body, a fixed\n"
    "base) over `duration` seconds of simulated time, sampling the domain every\n"
    "`sample_every` steps, and prints the steady readouts: the start of the steady state\n"
    "(MSER-5 on the friction coefficient after the velocity ramp), the friction coefficient\n"
    "and shear stress averaged from there with their block-averaged errors, the thickness of\n"
    "the sheared layer (between 0.1 and 0.9 of V0, and 6 Int u(1-u) dy) against eq. (1)'s\n"
    "eta V0/sigma_0, and the profiles across the layer. `preset` is applied before every\n"
    "other name, wherever it stands. On a terminal a progress line goes to stderr; --csv=PATH\n"
    "writes the observations; Ctrl-C stops the run and writes what it has (exit status 130).\n"
    "Readouts a run cannot give (no steady part yet) are NaN (null in JSON), and the reason\n"
    "is printed on stderr.";

enum {
    EXTRA_PRESET,
    EXTRA_DURATION,
    EXTRA_SAMPLE_EVERY,
    EXTRA_MAX_STEPS,
    EXTRA_SNAPSHOT,
    EXTRA_SNAPSHOT_EVERY,
    EXTRA_CHECKPOINT_EVERY,
    EXTRA_COUNT
};

/* Steps a run may take unless max_steps says otherwise: a guard against a time step made tiny
 * by a typo (10^8 steps of 2 500 automata take about an hour; 100 ns of the fig2 scene at
 * d = 2.5 nm takes 7 10^6). */
#define DEFAULT_MAX_STEPS UINT64_C(100000000)
/* Round-off of the simulated time, in steps, that the step count disregards. */
#define STEP_ROUND_OFF 1e-6

static volatile sig_atomic_t interrupted;

static void on_sigint(int signal_number)
{
    (void)signal_number;
    interrupted = 1;
}

static double seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* What the observer keeps between its calls. */
typedef struct run_state {
    qf_mca *mca;
    cli_csv csv;
    int csv_open;
    uint64_t rows;
    int progress;   /* stderr is a terminal */
    double start_wall, next_progress, end_time, start_time;
    uint64_t start_step;
    uint64_t sample_every;    /* steps between two CSV rows (the readout window's samples) */
    const char *snapshot;     /* file-name pattern of the snapshots, or NULL */
    int snapshot_vtk;         /* 1: VTK, 0: extended XYZ (from the pattern's extension) */
    uint64_t snapshot_every;  /* steps between two snapshots */
    uint64_t snapshots;       /* written so far */
    int failed;               /* a snapshot could not be written: message holds why */
    char message[512];
} run_state;

static void print_progress(run_state *rs, const qf_observation *obs, int last)
{
    qf_mca_readouts r = {.struct_size = sizeof r};
    qf_mca_readouts_get(rs->mca, &r);
    double wall = seconds() - rs->start_wall;
    double done = (obs->time - rs->start_time) / (rs->end_time - rs->start_time);
    double left = done > 0 ? wall * (1.0 - done) / done : NAN;
    double rate = wall > 0 ? (double)(obs->step - rs->start_step) / wall : NAN;
    double mu = r.steady ? r.friction_coefficient : r.current_friction_coefficient;
    fprintf(stderr, "\rfriction: t = %.4g of %.4g ns, %.3g steps/s, %.0f s left, mu = %.4g%s, "
            "h = %.3g nm   %s",
            obs->time * 1e9, rs->end_time * 1e9, rate, left, mu, r.steady ? "" : " (now)",
            r.layer_depth * 1e9, last ? "\n" : "");
    fflush(stderr);
}

/* Writes the snapshot of the domain at `step` (its file name from the pattern); 0, or 1 with
 * rs->message saying why not. */
static int write_snapshot(run_state *rs, uint64_t step)
{
    char path[4096];
    if (mca_snapshot_path(rs->snapshot, step, path, sizeof path, rs->message,
                          sizeof rs->message) != 0)
        return 1;
    int failed = rs->snapshot_vtk
                     ? mca_snapshot_save_vtk(rs->mca, path, rs->message, sizeof rs->message)
                     : mca_snapshot_save_xyz(rs->mca, path, rs->message, sizeof rs->message);
    if (failed)
        return 1;
    rs->snapshots++;
    return 0;
}

/* The observer runs every gcd(sample_every, snapshot_every) steps: a CSV row at the samples,
 * a snapshot at the multiples of snapshot_every. */
static int observe(const qf_observation *obs, void *user)
{
    run_state *rs = user;
    if (rs->snapshot && obs->step % rs->snapshot_every == 0 && write_snapshot(rs, obs->step)) {
        rs->failed = 1;
        return 1; /* stops the run; the command reports the failure */
    }
    if (obs->step % rs->sample_every != 0)
        return interrupted ? 1 : 0;
    if (rs->csv_open) {
        cli_csv_observation_row(&rs->csv, obs);
        rs->rows++;
    }
    if (rs->progress && seconds() >= rs->next_progress) {
        print_progress(rs, obs, 0);
        rs->next_progress = seconds() + PROGRESS_INTERVAL;
    }
    return interrupted ? 1 : 0; /* > 0: the stepping call stops cleanly */
}

/* The preset, before cli_parse applies the other names: 0 or CLI_EXIT_USAGE; *preset is its
 * name (NULL without one). */
static int apply_preset(qf_mca_config *cfg, int argc, char **argv, const char **preset)
{
    *preset = NULL;
    for (int k = 1; k < argc; k++) {
        if (strncmp(argv[k], "preset=", 7) != 0)
            continue;
        const char *name = argv[k] + 7;
        *preset = name;
        if (strcmp(name, "none") != 0 && qf_mca_config_set_preset(cfg, name) != QF_OK) {
            cli_error("friction", "%s", qf_mca_config_last_error(cfg));
            return CLI_EXIT_USAGE;
        }
    }
    return 0;
}

typedef struct run_plan {
    double duration;
    uint64_t steps;          /* the run's steps */
    uint64_t every, max_steps;
    const char *snapshot;    /* pattern, or NULL */
    int snapshot_vtk;
    uint64_t snapshot_every; /* 0 without snapshots */
    uint64_t checkpoint_every; /* 0: --checkpoint saves at the end only */
} run_plan;

/* snapshot=PATTERN and snapshot_every=N, both or neither; 0 or CLI_EXIT_USAGE. */
static int parse_snapshots(const cli_extra *extras, run_plan *plan)
{
    const cli_extra *pattern = &extras[EXTRA_SNAPSHOT], *every = &extras[EXTRA_SNAPSHOT_EVERY];
    plan->snapshot = NULL;
    plan->snapshot_every = 0;
    if (pattern->value == NULL && every->value == NULL)
        return 0;
    if (pattern->value == NULL || every->value == NULL) {
        cli_error("friction", "%s = %s needs %s as well (snapshot=PATTERN with one run of # for "
                  "the step, snapshot_every=STEPS)", pattern->value ? "snapshot" : "snapshot_every",
                  pattern->value ? pattern->value : every->value,
                  pattern->value ? "snapshot_every" : "snapshot");
        return CLI_EXIT_USAGE;
    }
    if (cli_parse_uint("friction", every, 1, UINT64_C(1000000000), &plan->snapshot_every))
        return CLI_EXIT_USAGE;
    size_t len = strlen(pattern->value);
    int xyz = len > 4 && strcmp(pattern->value + len - 4, ".xyz") == 0;
    int vtk = len > 4 && strcmp(pattern->value + len - 4, ".vtk") == 0;
    char path[4096], message[512];
    if (!xyz && !vtk) {
        cli_error("friction", "snapshot = %s: the pattern must end in .xyz (extended XYZ) or "
                  ".vtk (legacy VTK)", pattern->value);
        return CLI_EXIT_USAGE;
    }
    if (mca_snapshot_path(pattern->value, 0, path, sizeof path, message, sizeof message) != 0) {
        cli_error("friction", "snapshot = %s: %s", pattern->value, message);
        return CLI_EXIT_USAGE;
    }
    plan->snapshot = pattern->value;
    plan->snapshot_vtk = vtk;
    return 0;
}

static uint64_t gcd(uint64_t a, uint64_t b)
{
    while (b != 0) {
        uint64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

/* The command's own names after cli_parse, for a domain of time step dt at time `start` (0,
 * or the checkpoint's time after --restart: `duration` is then the simulated time to go on
 * to); 0 or CLI_EXIT_USAGE. */
static int parse_run(const cli_extra *extras, double dt, double start, run_plan *plan)
{
    plan->duration = 2e-9;
    if (cli_parse_real("friction", &extras[EXTRA_DURATION], 1e-15, 1.0, &plan->duration))
        return CLI_EXIT_USAGE;
    if (!(plan->duration > start)) {
        cli_error("friction", "duration = %.17g s ends before the checkpoint's time %.17g s: "
                  "after --restart, duration is the simulated time to go on to",
                  plan->duration, start);
        return CLI_EXIT_USAGE;
    }
    plan->checkpoint_every = 0;
    if (cli_parse_uint("friction", &extras[EXTRA_CHECKPOINT_EVERY], 1, QF_MAX_STEPS_PER_CALL,
                       &plan->checkpoint_every))
        return CLI_EXIT_USAGE;
    plan->max_steps = DEFAULT_MAX_STEPS;
    if (cli_parse_uint("friction", &extras[EXTRA_MAX_STEPS], 1, QF_MAX_STEPS_PER_CALL,
                       &plan->max_steps))
        return CLI_EXIT_USAGE;
    /* Whole steps, the last at or after `duration` (a millionth of a step of round-off in the
     * checkpoint's accumulated time taken as none), so that a run split at a checkpoint takes
     * the same steps as the run in one go. */
    double steps = ceil((plan->duration - start) / dt - STEP_ROUND_OFF);
    if (!(steps <= (double)plan->max_steps)) {
        cli_error("friction", "duration = %g s needs %.3g steps of dt = %g s (the step follows "
                  "from diameter, density, youngs_modulus, poisson_ratio and viscosity, or "
                  "is dt): more than max_steps = %llu (at most 2^42 = %llu)", plan->duration,
                  steps, dt, (unsigned long long)plan->max_steps, QF_MAX_STEPS_PER_CALL);
        return CLI_EXIT_USAGE;
    }
    plan->steps = steps < 1 ? 1 : (uint64_t)steps;
    plan->every = steps > AUTO_SAMPLES ? (uint64_t)floor(steps / AUTO_SAMPLES) : 1;
    if (cli_parse_uint("friction", &extras[EXTRA_SAMPLE_EVERY], 1, UINT64_C(1000000000),
                       &plan->every))
        return CLI_EXIT_USAGE;
    return parse_snapshots(extras, plan);
}

typedef struct outcome {
    qf_observation obs;
    qf_mca_readouts r;
    qf_mca_stats stats;
    double rate; /* automaton-steps per second of wall time */
    int restarted;            /* --restart: the run went on from a checkpoint */
    uint64_t checkpoints_written; /* saves of --checkpoint */
    size_t bins;
    double *profile[6]; /* depth, velocity, mixing, plastic strain, break rate, weld rate */
} outcome;

static const int profile_kind[6] = {QF_MCA_PROFILE_DEPTH,          QF_MCA_PROFILE_VELOCITY,
                                    QF_MCA_PROFILE_MIXING,         QF_MCA_PROFILE_PLASTIC_STRAIN,
                                    QF_MCA_PROFILE_BREAK_RATE,     QF_MCA_PROFILE_WELD_RATE};
static const char *const profile_key[6] = {"depth",          "velocity",   "mixing",
                                           "plastic_strain", "break_rate", "weld_rate"};

static void outcome_free(outcome *o)
{
    for (int k = 0; k < 6; k++)
        free(o->profile[k]);
}

static qf_status gather(qf_mca *m, outcome *o)
{
    o->r.struct_size = sizeof o->r;
    o->stats.struct_size = sizeof o->stats;
    o->obs.struct_size = sizeof o->obs;
    qf_status st = qf_mca_readouts_get(m, &o->r);
    if (st == QF_OK)
        st = qf_mca_observe(m, &o->obs);
    if (st == QF_OK)
        st = qf_mca_stats_get(m, &o->stats);
    if (st == QF_OK)
        st = qf_mca_profile_copy(m, QF_MCA_PROFILE_DEPTH, NULL, 0, &o->bins);
    for (int k = 0; st == QF_OK && k < 6; k++) {
        o->profile[k] = malloc(o->bins * sizeof(double));
        st = o->profile[k] ? qf_mca_profile_copy(m, profile_kind[k], o->profile[k], o->bins,
                                                 &o->bins)
                           : QF_ERR_OUT_OF_MEMORY;
    }
    return st;
}

static void write_json(const outcome *o)
{
    const qf_mca_readouts *r = &o->r;
    cli_json j;
    cli_json_init(&j, stdout);
    cli_json_begin_object(&j, NULL);
    cli_json_number(&j, "layer_depth", r->layer_depth);
    cli_json_number(&j, "layer_depth_integral", r->layer_depth_integral);
    cli_json_number(&j, "eq1_layer_depth", r->eq1_layer_depth);
    cli_json_number(&j, "friction_coefficient", r->friction_coefficient);
    cli_json_number(&j, "friction_coefficient_error", r->friction_coefficient_error);
    cli_json_number(&j, "shear_stress", r->shear_stress);
    cli_json_number(&j, "steady_from", r->steady_from);
    cli_json_number(&j, "simulated_time", o->obs.time);
    cli_json_uint(&j, "steps", o->stats.steps);
    cli_json_uint(&j, "automata", o->stats.automata);
    cli_json_number(&j, "automaton_steps_per_second", o->rate);
    cli_json_uint(&j, "breaks", o->stats.pair_breaks);
    cli_json_uint(&j, "welds", o->stats.pair_welds);
    cli_json_string(&j, "started_from", o->restarted ? "checkpoint" : "config");
    cli_json_uint(&j, "checkpoints_written", o->checkpoints_written);
    cli_json_begin_array(&j, "profile");
    for (size_t b = 0; b < o->bins; b++) {
        cli_json_begin_object(&j, NULL);
        for (int k = 0; k < 6; k++)
            cli_json_number(&j, profile_key[k], o->profile[k][b]);
        cli_json_end_object(&j);
    }
    cli_json_end_array(&j);
    cli_json_end_object(&j);
}

static void print_summary(const outcome *o, const char *csv_path, uint64_t rows)
{
    const qf_mca_readouts *r = &o->r;
    printf("quasifluid friction: %llu automata, %llu steps to t = %.6g s (%.3g automaton-steps/s)\n",
           (unsigned long long)o->stats.automata, (unsigned long long)o->stats.steps,
           o->obs.time, o->rate);
    printf("  steady from    %.6g s (%llu samples of %llu, every %llu steps)\n", r->steady_from,
           (unsigned long long)r->steady_samples, (unsigned long long)r->samples,
           (unsigned long long)r->every_n_steps);
    printf("  friction       mu = %.5g +- %.2g%s, shear stress %.5g Pa\n",
           r->friction_coefficient, r->friction_coefficient_error,
           r->steady && !r->error_settled ? " (error not settled: a lower bound)" : "",
           r->shear_stress);
    printf("  layer          %.4g m (0.1-0.9 V0), %.4g m (6 Int u(1-u) dy); eq. (1): %.4g m\n",
           r->layer_depth, r->layer_depth_integral, r->eq1_layer_depth);
    printf("  pairs          %llu breaks, %llu welds since the start\n",
           (unsigned long long)o->stats.pair_breaks, (unsigned long long)o->stats.pair_welds);
    printf("  %10s %12s %8s %10s\n", "depth (m)", "v_x (m/s)", "mixing", "eps_p");
    for (size_t b = o->bins; b-- > 0;)
        printf("  %10.4g %12.5g %8.3g %10.3g\n", o->profile[0][b], o->profile[1][b],
               o->profile[2][b], o->profile[3][b]);
    if (csv_path)
        printf("  wrote %s (%llu observations)\n", csv_path, (unsigned long long)rows);
}

/* Takes `steps` steps. With a checkpoint path the state is saved there every `every` steps
 * (0: only at the end) and at the end, also after a Ctrl-C; the domain's bits do not depend
 * on how its steps are grouped into calls, so the saves change nothing. */
static qf_status run_steps(qf_mca *m, uint64_t steps, const char *path, uint64_t every,
                           uint64_t *saves)
{
    qf_status status = QF_OK;
    uint64_t done = 0;
    while (path != NULL && every > 0 && status == QF_OK && steps - done > every) {
        status = qf_mca_step(m, every);
        done += every;
        if (status == QF_OK && (status = qf_mca_save_file(m, path)) == QF_OK)
            ++*saves;
    }
    if (status == QF_OK)
        status = qf_mca_step(m, steps - done);
    if ((status == QF_OK || status == QF_STOPPED) && path != NULL) {
        qf_status saved = qf_mca_save_file(m, path);
        if (saved != QF_OK)
            return saved;
        ++*saves;
    }
    return status;
}

/* The domain a run starts from: created from the config, or loaded from --restart=PATH (its
 * config then replaces *cfg, for the messages). */
static qf_status start_domain(qf_mca_config *cfg, const cli_options *opt, qf_mca **m,
                              char *message, size_t size)
{
    if (opt->restart_path == NULL)
        return qf_mca_create(cfg, m, message, size);
    qf_status status = qf_mca_load_file(opt->restart_path, m, message, size);
    if (status == QF_OK)
        qf_mca_get_config(*m, cfg);
    return status;
}

int cmd_friction(int argc, char **argv)
{
    cli_extra extras[EXTRA_COUNT] = {
        [EXTRA_PRESET] = {"preset", "", "none", "fig2|soft|none: the named scene, applied "
                          "before the other names", NULL},
        [EXTRA_DURATION] = {"duration", "s", "2e-9",
                            "simulated time of the run, in whole steps (the last at or after "
                            "it); after --restart the time to go on to", NULL},
        [EXTRA_SAMPLE_EVERY] = {"sample_every", "1", "auto",
                                "steps between two samples of the readout window and two "
                                "observations (auto: about 2000 in the run)", NULL},
        [EXTRA_MAX_STEPS] = {"max_steps", "1", "1e8", "a run that needs more steps is refused "
                             "before it starts (at most 2^42)", NULL},
        [EXTRA_SNAPSHOT] = {"snapshot", "", "none",
                            "file-name pattern of the snapshots, one run of # for the step "
                            "(snap_######.xyz): .xyz extended XYZ (OVITO), .vtk legacy VTK "
                            "(ParaView)", NULL},
        [EXTRA_SNAPSHOT_EVERY] = {"snapshot_every", "1", "none",
                                  "steps between two snapshots, the first at the start (needs "
                                  "snapshot)", NULL},
        [EXTRA_CHECKPOINT_EVERY] = {"checkpoint_every", "1", "end",
                                    "steps between the saves of --checkpoint=PATH; end = only "
                                    "at the end of the run", NULL},
    };
    cli_spec spec = {"friction", synopsis, &friction_model, extras, EXTRA_COUNT, NULL, NULL, 0};
    qf_mca_config cfg;
    qf_mca_config_init(&cfg);
    const char *preset = NULL;
    if (apply_preset(&cfg, argc, argv, &preset) != 0)
        return CLI_EXIT_USAGE;
    cli_options opt;
    int r = cli_parse(&spec, &cfg, argc, argv, &opt);
    if (r != 0)
        return r;
    if (cli_handle_help(&spec, &opt))
        return CLI_EXIT_OK;
    if (opt.svg_path) {
        cli_error("friction", "the friction command writes no SVG file");
        return CLI_EXIT_USAGE;
    }
    if (opt.json && opt.csv_path && strcmp(opt.csv_path, "-") == 0) {
        cli_error("friction", "--json and --csv=- would both write to stdout: give --csv a file");
        return CLI_EXIT_USAGE;
    }
    if (opt.restart_path && (opt.parameters_given > 0 || preset)) {
        cli_error("friction", "--restart=%s goes on with the checkpoint's config: give no preset "
                  "and no name=value parameters of the domain (only duration, sample_every, "
                  "max_steps, snapshot, snapshot_every, checkpoint_every)", opt.restart_path);
        return CLI_EXIT_USAGE;
    }
    if (opt.restart_path && extras[EXTRA_DURATION].value == NULL) {
        cli_error("friction", "--restart=%s needs duration= (the simulated time to go on to)",
                  opt.restart_path);
        return CLI_EXIT_USAGE;
    }
    if (!opt.restart_path && cfg.boundary != QF_MCA_BOUNDARY_FRICTION) {
        cli_error("friction", "boundary = periodic has no sliding interface: the friction "
                  "command needs boundary = friction");
        return CLI_EXIT_USAGE;
    }
    if (!opt.restart_path && qf_mca_config_validate(&cfg) != QF_OK) {
        if (preset) /* the preset's values and the line's together */
            cli_error("friction", "with preset = %s: %s", preset, qf_mca_config_last_error(&cfg));
        else
            cli_error("friction", "%s", qf_mca_config_last_error(&cfg));
        return CLI_EXIT_USAGE;
    }
    char message[QF_ERROR_MESSAGE_SIZE] = "";
    run_state rs;
    memset(&rs, 0, sizeof rs);
    if (start_domain(&cfg, &opt, &rs.mca, message, sizeof message) != QF_OK) {
        cli_error("friction", "%s", message);
        return CLI_EXIT_RUNTIME;
    }
    qf_mca *m = rs.mca;
    if (cfg.boundary != QF_MCA_BOUNDARY_FRICTION) { /* a checkpoint of a periodic block */
        cli_error("friction", "--restart=%s holds a domain with boundary = periodic: the friction "
                  "command needs boundary = friction", opt.restart_path);
        qf_mca_destroy(m);
        return CLI_EXIT_USAGE;
    }
    run_plan plan;
    qf_mca_stats stats = {.struct_size = sizeof stats};
    qf_mca_stats_get(m, &stats);
    qf_observation start = {.struct_size = sizeof start};
    qf_mca_observe(m, &start);
    if (parse_run(extras, stats.dt, start.time, &plan) != 0) {
        qf_mca_destroy(m);
        return CLI_EXIT_USAGE;
    }
    if (opt.csv_path) {
        if (cli_csv_open(&rs.csv, "friction", opt.csv_path) != 0) {
            qf_mca_destroy(m);
            return CLI_EXIT_RUNTIME;
        }
        rs.csv_open = 1;
        cli_csv_observation_header(&rs.csv);
    }
    rs.progress = isatty(STDERR_FILENO) && !opt.quiet;
    rs.start_wall = seconds();
    rs.next_progress = rs.start_wall + PROGRESS_INTERVAL;
    rs.end_time = plan.duration;
    rs.start_time = start.time;
    rs.start_step = stats.steps;
    rs.sample_every = plan.every;
    rs.snapshot = plan.snapshot;
    rs.snapshot_vtk = plan.snapshot_vtk;
    rs.snapshot_every = plan.snapshot_every;
    if (rs.snapshot && write_snapshot(&rs, stats.steps) != 0) {
        cli_error("friction", "%s", rs.message);
        if (rs.csv_open)
            cli_csv_close(&rs.csv, "friction", opt.csv_path);
        qf_mca_destroy(m);
        return CLI_EXIT_RUNTIME;
    }
    qf_mca_readouts_start(m, plan.every);
    qf_mca_set_observer(m, observe, &rs,
                        rs.snapshot ? gcd(plan.every, plan.snapshot_every) : plan.every);
    struct sigaction action, previous;
    memset(&action, 0, sizeof action);
    action.sa_handler = on_sigint;
    action.sa_flags = SA_RESETHAND; /* a second Ctrl-C ends the program at once */
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous);
    uint64_t saves = 0;
    qf_status status = run_steps(m, plan.steps, opt.checkpoint_path, plan.checkpoint_every,
                                 &saves);
    sigaction(SIGINT, &previous, NULL);
    double wall = seconds() - rs.start_wall;
    int exit_status = CLI_EXIT_OK;
    if (rs.failed) {
        cli_error("friction", "%s", rs.message);
        exit_status = CLI_EXIT_RUNTIME;
    } else if (status == QF_ERR_UNSTABLE || status == QF_ERR_LOST) {
        /* What the scene was loaded with: the usual cause of a blow-up or a lost automaton. */
        cli_error("friction", "%s (load: pressure = %g Pa, velocity = %g m/s, top_mass_factor = "
                  "%g)", qf_mca_last_error(m), cfg.pressure, cfg.velocity, cfg.top_mass_factor);
        exit_status = CLI_EXIT_RUNTIME;
    } else if (status != QF_OK && status != QF_STOPPED) {
        cli_error("friction", "%s", qf_mca_last_error(m));
        exit_status = CLI_EXIT_RUNTIME;
    }
    outcome out;
    memset(&out, 0, sizeof out);
    qf_status read = gather(m, &out);
    if (read == QF_OK && !isfinite(out.r.eq1_layer_depth)) {
        cli_error("friction", "eq. (1)'s eta V0/sigma_0 = %g m is not finite (viscosity = %g "
                  "Pa*s, velocity = %g m/s, ultimate_strength = %g Pa)", out.r.eq1_layer_depth,
                  cfg.viscosity, cfg.velocity, cfg.ultimate_strength);
        exit_status = CLI_EXIT_RUNTIME;
    } else if (read != QF_OK) {
        cli_error("friction", "reading the readouts: %s", qf_mca_last_error(m));
        exit_status = CLI_EXIT_RUNTIME;
    } else if (exit_status == CLI_EXIT_OK) { /* a failed run restored its start: no output */
        out.rate = wall > 0 ? (double)out.stats.automata *
                                  (double)(out.stats.steps - rs.start_step) / wall
                            : NAN;
        out.restarted = opt.restart_path != NULL;
        out.checkpoints_written = saves;
        if (rs.progress)
            print_progress(&rs, &out.obs, 1);
        if (opt.json)
            write_json(&out);
        else if (!opt.quiet)
            print_summary(&out, opt.csv_path, rs.rows);
        if (saves && !opt.json && !opt.quiet)
            printf("  saved %s (%llu checkpoint%s)\n", opt.checkpoint_path,
                   (unsigned long long)saves, saves == 1 ? "" : "s");
        if (rs.snapshots && !opt.json && !opt.quiet)
            printf("  wrote %llu snapshot%s (%s)\n", (unsigned long long)rs.snapshots,
                   rs.snapshots == 1 ? "" : "s", rs.snapshot);
        if (status == QF_STOPPED)
            cli_error("friction", "interrupted at t = %.6g s of %.6g s: the readouts are those "
                      "of the samples so far", out.obs.time, plan.duration);
        /* Not a failure of the run: the missing readouts are null (NaN) and this says why. */
        if (!out.r.steady || isnan(out.r.layer_depth))
            cli_error("friction", "no steady readouts: %s", out.r.reason);
    }
    if (status == QF_STOPPED && !rs.failed && exit_status != CLI_EXIT_USAGE)
        exit_status = EXIT_INTERRUPTED;
    if (rs.csv_open && cli_csv_close(&rs.csv, "friction", opt.csv_path) != 0)
        exit_status = CLI_EXIT_RUNTIME;
    outcome_free(&out);
    qf_mca_destroy(m);
    return exit_status;
}
