/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * `quasifluid mca [name=value ...]`: a periodic MCA block (material and size from the names of
 * the library's table) loaded quasi-statically in uniaxial plane-strain stress: two affine
 * probes of `strain` give the response, sigma_yy = 0 fixes the lateral strain, and the block
 * strained by (strain, lateral) is measured: modulus = sigma_xx/strain, apparent Poisson ratio
 * = -lateral/strain. Then `steps` velocity-Verlet steps of the loaded block time the engine
 * (automaton-steps per second) and show that the loaded state is an equilibrium.
 * With loading=tension|shear|cycle the block is also loaded to `strain` in `increments`
 * (mca_loading.c) and its curve is printed; the measurement above then uses the strain of
 * one increment.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "cli_json.h"
#include "cli_params.h"
#include "commands.h"
#include "mca_loading.h"
#include "quasifluid/qf_mca.h"

CLI_MODEL_DEFINE(mca_model, mca);

static const char synopsis[] =
    "Runs a periodic movable-cellular-automata block (boundary=periodic) through quasi-static\n"
    "uniaxial loading in plane strain and prints the measured elastic constants: the uniaxial\n"
    "modulus sigma_xx/eps_xx at sigma_yy = 0 (expected E/(1-nu^2)) and the apparent Poisson\n"
    "ratio -eps_yy/eps_xx (expected nu/(1-nu)); then steps the loaded block to time the engine.\n"
    "With loading=tension|shear|cycle it also loads a block quasi-statically to the strain\n"
    "`strain` in `increments` and prints the curve: stress_xx, von Mises stress, equivalent\n"
    "plastic strain and broken pairs after every increment (--csv=PATH writes it).";

enum { EXTRA_STRAIN, EXTRA_STEPS, EXTRA_LOADING, EXTRA_INCREMENTS, EXTRA_COUNT };

/* The largest strain of a loading and of one of its increments (quasi-static); the smallest
 * increment, which is also the strain of the elastic measurement (its lower bound). */
#define LOADING_MAX_STRAIN 0.2
#define LOADING_MAX_INCREMENT 0.01
#define LOADING_MIN_INCREMENT 1e-9

/* The loading's names: its kind, the final strain (default: breaking_strain) and the
 * increments; 0 or CLI_EXIT_USAGE after the message. */
static int parse_loading(const cli_extra *extras, const qf_mca_config *cfg,
                         mca_loading_run *run)
{
    const cli_extra *kind = &extras[EXTRA_LOADING], *increments = &extras[EXTRA_INCREMENTS];
    int k = kind->value ? mca_loading_parse(kind->value) : MCA_LOADING_NONE;
    if (k < 0) {
        cli_error("mca", "loading = '%s': must be one of %s", kind->value, mca_loading_choices);
        return CLI_EXIT_USAGE;
    }
    run->kind = (mca_loading_kind)k;
    if (run->kind == MCA_LOADING_NONE) {
        if (increments->value) {
            cli_error("mca", "increments = %s: used only with loading=tension|shear|cycle",
                      increments->value);
            return CLI_EXIT_USAGE;
        }
        return 0;
    }
    run->strain = cfg->breaking_strain;
    run->increments = 400;
    if (cli_parse_real("mca", &extras[EXTRA_STRAIN], 1e-6, LOADING_MAX_STRAIN, &run->strain) ||
        cli_parse_uint("mca", increments, 1, 1000000, &run->increments))
        return CLI_EXIT_USAGE;
    double step = run->strain / (double)run->increments;
    if (step > LOADING_MAX_INCREMENT) {
        cli_error("mca", "increments = %llu: the increment strain/increments = %g exceeds %g "
                  "(quasi-static); give increments >= %.0f", (unsigned long long)run->increments,
                  step, LOADING_MAX_INCREMENT, ceil(run->strain / LOADING_MAX_INCREMENT));
        return CLI_EXIT_USAGE;
    }
    if (step < LOADING_MIN_INCREMENT) {
        cli_error("mca", "increments = %llu: the increment strain/increments = %g is below %g "
                  "(the elastic measurement's bound); give increments <= %.0f",
                  (unsigned long long)run->increments, step, LOADING_MIN_INCREMENT,
                  floor(run->strain / LOADING_MIN_INCREMENT));
        return CLI_EXIT_USAGE;
    }
    return 0;
}

typedef struct result {
    double modulus, poisson, sxx, syy, sxx_after, syy_after, rate, dt, stable_dt;
    uint64_t automata, steps;
    qf_observation energies; /* the ledger of the loaded and stepped block, J/m^2 */
    double residual;         /* the ledger's residual, J/m^2 */
} result;

static qf_status strained_stress(const qf_mca_config *cfg, double exx, double eyy, double s[3],
                                 qf_mca **keep, char *msg, size_t size)
{
    qf_mca *m = NULL;
    qf_status st = qf_mca_create(cfg, &m, msg, size);
    if (st != QF_OK)
        return st;
    st = qf_mca_apply_strain(m, exx, eyy);
    if (st == QF_OK)
        st = qf_mca_mean_stress(m, s);
    if (st != QF_OK)
        snprintf(msg, size, "%s", qf_mca_last_error(m));
    if (keep && st == QF_OK)
        *keep = m;
    else
        qf_mca_destroy(m);
    return st;
}

static double seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static qf_status measure(const qf_mca_config *cfg, double e, uint64_t steps, result *r,
                         char *msg, size_t size)
{
    double sx[3], sy[3], s[3];
    qf_status st = strained_stress(cfg, e, 0, sx, NULL, msg, size);
    if (st == QF_OK)
        st = strained_stress(cfg, 0, e, sy, NULL, msg, size);
    if (st != QF_OK)
        return st;
    double lateral = -sx[1] / sy[1] * e; /* linear superposition: sigma_yy = 0 */
    qf_mca *m = NULL;
    st = strained_stress(cfg, e, lateral, s, &m, msg, size);
    if (st != QF_OK)
        return st;
    r->modulus = s[0] / e;
    r->poisson = -lateral / e;
    r->sxx = s[0];
    r->syy = s[1];
    double t0 = seconds();
    st = qf_mca_step(m, steps);
    double elapsed = seconds() - t0;
    qf_mca_stats stats = {.struct_size = sizeof stats};
    qf_mca_stats_get(m, &stats);
    if (st == QF_OK)
        st = qf_mca_mean_stress(m, s);
    qf_mca_energy energy = {.struct_size = sizeof energy};
    r->energies.struct_size = sizeof r->energies;
    if (st == QF_OK)
        st = qf_mca_energy_get(m, &energy);
    if (st == QF_OK)
        st = qf_mca_observe(m, &r->energies);
    if (st != QF_OK)
        snprintf(msg, size, "%s", qf_mca_last_error(m));
    /* Per unit area L_x t_z of the strained block, as the observation's energies. */
    qf_mca_config resolved;
    qf_mca_config_init(&resolved);
    qf_mca_get_config(m, &resolved);
    r->residual = energy.residual / (resolved.length * (1.0 + e) * resolved.thickness);
    r->sxx_after = s[0];
    r->syy_after = s[1];
    r->automata = stats.automata;
    r->steps = stats.steps;
    r->dt = stats.dt;
    r->stable_dt = stats.stable_dt;
    r->rate = elapsed > 0 ? (double)stats.automata * (double)steps / elapsed : NAN;
    qf_mca_destroy(m);
    return st;
}

int cmd_mca(int argc, char **argv)
{
    cli_extra extras[EXTRA_COUNT] = {
        {"strain", "1", "1e-4", "eps_xx of the elastic probe (<= 0.01); with a loading its final "
         "strain (default breaking_strain, <= 0.2)", NULL},
        {"steps", "1", "1000", "Verlet steps of the loaded block (timing, equilibrium; 0: none)",
         NULL},
        {"loading", "", "none", "none|tension|shear|cycle (the quasi-static test to `strain`; "
         "none: the elastic probe alone)", NULL},
        {"increments", "1", "400", "load increments of the test (each <= 0.01 in strain)", NULL},
    };
    cli_spec spec = {"mca", synopsis, &mca_model, extras, EXTRA_COUNT, NULL, NULL, 0};
    qf_mca_config cfg;
    qf_mca_config_init(&cfg);
    qf_mca_config_set_string(&cfg, "boundary", "periodic");
    cli_options opt;
    int r = cli_parse(&spec, &cfg, argc, argv, &opt);
    if (r != 0)
        return r;
    if (cli_handle_help(&spec, &opt))
        return CLI_EXIT_OK;
    double strain = 1e-4;
    uint64_t steps = 1000;
    mca_loading_run load;
    memset(&load, 0, sizeof load);
    if (parse_loading(extras, &cfg, &load) != 0)
        return CLI_EXIT_USAGE;
    int loading = load.kind != MCA_LOADING_NONE;
    if (loading)
        strain = load.strain / (double)load.increments; /* the measurement's probe */
    else if (cli_parse_real("mca", &extras[EXTRA_STRAIN], 1e-9, 0.01, &strain) != 0)
        return CLI_EXIT_USAGE;
    if (cli_parse_uint("mca", &extras[EXTRA_STEPS], 0, UINT64_C(1000000000), &steps) != 0)
        return CLI_EXIT_USAGE;
    if (opt.svg_path || (opt.csv_path && !loading)) {
        cli_error("mca", "the mca command writes no SVG file, and a CSV file (the curve) "
                  "only with loading=tension|shear|cycle");
        return CLI_EXIT_USAGE;
    }
    if (cfg.boundary != QF_MCA_BOUNDARY_PERIODIC) {
        cli_error("mca", "the mca command loads a periodic block: boundary must be 'periodic'");
        return CLI_EXIT_USAGE;
    }
    if (qf_mca_config_validate(&cfg) != QF_OK) {
        cli_error("mca", "%s", qf_mca_config_last_error(&cfg));
        return CLI_EXIT_USAGE;
    }
    char message[QF_ERROR_MESSAGE_SIZE] = "";
    result res;
    memset(&res, 0, sizeof res);
    qf_status status = measure(&cfg, strain, steps, &res, message, sizeof message);
    if (status == QF_OK && loading)
        status = mca_loading_run_test(&cfg, &load, res.modulus, message, sizeof message);
    if (status != QF_OK) {
        cli_error("mca", "%s", message[0] ? message : qf_status_string(status));
        mca_loading_free(&load);
        return CLI_EXIT_RUNTIME;
    }
    if (loading && opt.csv_path && mca_loading_csv("mca", opt.csv_path, &load) != 0) {
        mca_loading_free(&load);
        return CLI_EXIT_RUNTIME;
    }
    double E = cfg.youngs_modulus, nu = cfg.poisson_ratio;
    if (opt.json) {
        cli_json j;
        cli_json_init(&j, stdout);
        cli_json_begin_object(&j, NULL);
        cli_json_number(&j, "modulus", res.modulus);
        cli_json_number(&j, "poisson_ratio", res.poisson);
        cli_json_number(&j, "expected_modulus", E / (1 - nu * nu));
        cli_json_number(&j, "expected_poisson_ratio", nu / (1 - nu));
        cli_json_number(&j, "strain", loading ? load.strain : strain);
        cli_json_number(&j, "sigma_xx", res.sxx);
        cli_json_number(&j, "sigma_yy", res.syy);
        cli_json_number(&j, "sigma_xx_after_steps", res.sxx_after);
        cli_json_number(&j, "sigma_yy_after_steps", res.syy_after);
        cli_json_uint(&j, "automata", res.automata);
        cli_json_uint(&j, "steps", res.steps);
        cli_json_number(&j, "dt", res.dt);
        cli_json_number(&j, "stable_dt", res.stable_dt);
        if (steps > 0) /* no steps, nothing timed: no key rather than a null */
            cli_json_number(&j, "automaton_steps_per_second", res.rate);
        cli_json_number(&j, "input_work", res.energies.input_work);
        cli_json_number(&j, "dissipated_energy", res.energies.dissipated_energy);
        cli_json_number(&j, "kinetic_energy", res.energies.kinetic_energy);
        cli_json_number(&j, "potential_energy", res.energies.potential_energy);
        cli_json_number(&j, "energy_residual", res.residual);
        if (loading) {
            cli_json_number(&j, "probe_strain", strain);
            mca_loading_json(&j, &load);
        }
        cli_json_end_object(&j);
    } else if (!opt.quiet) {
        printf("quasifluid mca: periodic block of %llu automata, uniaxial strain %g\n",
               (unsigned long long)res.automata, strain);
        if (loading)
            printf("  loading        %s to strain %g in %llu increments (the measurement "
                   "below: at one increment)\n", mca_loading_name(load.kind), load.strain,
                   (unsigned long long)load.increments);
        printf("  modulus        %.6g Pa (plane strain E/(1-nu^2) = %.6g Pa)\n", res.modulus,
               E / (1 - nu * nu));
        printf("  Poisson ratio  %.6g (apparent nu/(1-nu) = %.6g)\n", res.poisson,
               nu / (1 - nu));
        printf("  stress         sxx = %.6g Pa, syy = %.3g Pa; after %llu steps %.6g, %.3g Pa\n",
               res.sxx, res.syy, (unsigned long long)res.steps, res.sxx_after, res.syy_after);
        if (steps > 0)
            printf("  speed          %.3g automaton-steps/s (dt = %.4g s, limit %.4g s)\n",
                   res.rate, res.dt, res.stable_dt);
        else
            printf("  speed          not measured (steps = 0); dt = %.4g s, limit %.4g s\n",
                   res.dt, res.stable_dt);
        if (loading)
            mca_loading_print(stdout, &load, (int)cfg.pair_switching);
    }
    mca_loading_free(&load);
    return CLI_EXIT_OK;
}
