/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * `quasifluid wear [name=value ...]`: the wear estimate of Popov & Psakhie (2006) §5 with
 * every term (D = h v/2, escape time L^2/(h v), contact fraction, v_wear = v c (h/L)^2, the
 * logarithmic sensitivities, Archard's equivalent K), the worn depth accumulated over
 * `duration` at those inputs, and with model=montecarlo the Monte Carlo of the zone (its
 * prefactor multiplies the estimate; --csv=PATH writes its exit times).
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
#include "cli_prefactor.h"
#include "commands.h"
#include "quasifluid/qf_wear.h"

CLI_MODEL_DEFINE(wear_model, wear);

#define NM_PER_H (1e9 * 3600.0)

static const char synopsis[] =
    "Estimates the wear velocity of a friction zone as mass transport out of it (Popov &\n"
    "Psakhie 2006, section 5): particles of the quasi-fluid layer of depth h jump by ~h every\n"
    "h/v (D = h v/2) and leave a zone of size L after L^2/(h v), so v_wear = v c (h/L)^2 with\n"
    "the real-contact fraction c = P/yield_stress (or contact_fraction). L is the length of\n"
    "the real friction zone along the sliding direction (a ring face: its width). Prints every\n"
    "term, the sensitivities d ln v_wear / d ln x, Archard's equivalent K, and the worn depth\n"
    "after `duration`. With model=montecarlo the zone is simulated (keep zone_length/layer_depth\n"
    "small, e.g. 64) and --csv=PATH writes the particles' exit times; its prefactor does not\n"
    "depend on the zone size, so a real zone takes it as prefactor=<value> (model=analytic).";

enum { EXTRA_DURATION, EXTRA_COUNT };

static void print_json(const qf_observation *o, const qf_wear_estimate *e,
                       const qf_wear_mc_result *mc, double duration, const char *source)
{
    cli_json j;
    cli_json_init(&j, stdout);
    cli_json_begin_object(&j, NULL);
    /* the sheet chain's fields: the wear model has no shear stress or energies */
    static const char *const not_computed[] = {"shear_stress", "friction_coefficient",
                                               "kinetic_energy", "potential_energy",
                                               "input_work", "dissipated_energy", NULL};
    cli_observation_json_except(&j, o, not_computed);
    cli_json_number(&j, "duration", duration);
    cli_json_number(&j, "wear_rate_nm_per_hour", e->wear_velocity * NM_PER_H);
    cli_json_number(&j, "velocity", e->velocity);
    cli_json_number(&j, "pressure", e->pressure);
    cli_json_number(&j, "yield_stress", e->yield_stress);
    cli_json_number(&j, "zone_length", e->zone_length);
    cli_json_number(&j, "contact_fraction", e->contact_fraction);
    cli_json_number(&j, "step_time", e->step_time);
    cli_json_number(&j, "diffusion_coefficient", e->diffusion_coefficient);
    cli_json_number(&j, "escape_time", e->escape_time);
    cli_json_number(&j, "prefactor", e->prefactor);
    cli_json_string(&j, "prefactor_source", source);
    cli_json_number(&j, "paper_wear_velocity", e->paper_wear_velocity);
    cli_json_number(&j, "hardness", e->hardness);
    cli_json_number(&j, "archard_equivalent_k", e->archard_equivalent_k);
    cli_json_number(&j, "archard_coefficient", e->archard_coefficient);
    cli_json_number(&j, "archard_wear_velocity", e->archard_wear_velocity);
    cli_json_begin_object(&j, "sensitivity");
    cli_json_number(&j, "velocity", e->sensitivity_velocity);
    cli_json_number(&j, "pressure", e->sensitivity_pressure);
    cli_json_number(&j, "yield_stress", e->sensitivity_yield_stress);
    cli_json_number(&j, "zone_length", e->sensitivity_zone_length);
    cli_json_number(&j, "layer_depth", e->sensitivity_layer_depth);
    cli_json_number(&j, "viscosity", e->sensitivity_viscosity);
    cli_json_number(&j, "ultimate_strength", e->sensitivity_ultimate_strength);
    cli_json_number(&j, "contact_fraction", e->sensitivity_contact_fraction);
    cli_json_end_object(&j);
    if (mc) {
        cli_json_begin_object(&j, "monte_carlo");
        cli_json_uint(&j, "particles", mc->particles);
        cli_json_uint(&j, "cells", mc->cells);
        cli_json_int(&j, "dimension", mc->dimension);
        cli_json_uint(&j, "total_steps", mc->total_steps);
        cli_json_number(&j, "zone_length", mc->zone_length);
        cli_json_number(&j, "mean_exit_jumps", mc->mean_exit_jumps);
        cli_json_number(&j, "mean_contact_exit_time", mc->mean_contact_exit_time);
        cli_json_number(&j, "mean_exit_time", mc->mean_exit_time);
        cli_json_number(&j, "exit_time_std", mc->exit_time_std);
        cli_json_number(&j, "exit_time_stderr", mc->exit_time_stderr);
        cli_json_number(&j, "wear_velocity", mc->wear_velocity);
        cli_json_number(&j, "wear_velocity_stderr", mc->wear_velocity_stderr);
        cli_json_number(&j, "prefactor", mc->prefactor);
        cli_json_number(&j, "prefactor_stderr", mc->prefactor_stderr);
        cli_json_end_object(&j);
    }
    cli_json_end_object(&j);
}

static void print_summary(const qf_observation *o, const qf_wear_estimate *e,
                          const qf_wear_mc_result *mc, double duration, const char *source)
{
    printf("quasifluid wear: v = %.6g m/s, P = %.6g Pa, sigma_y = %.6g Pa, L = %.6g m, "
           "h = %.6g m\n",
           e->velocity, e->pressure, e->yield_stress, e->zone_length, e->layer_depth);
    printf("  contact fraction    c = %.6g\n", e->contact_fraction);
    printf("  diffusion           D = h v/2 = %.6g m^2/s, jump time h/v = %.6g s\n",
           e->diffusion_coefficient, e->step_time);
    printf("  escape time         L^2/(h v) = %.6g s\n", e->escape_time);
    printf("  wear velocity       %.6g m/s = %.6g nm/h (prefactor %.6g, %s)\n", e->wear_velocity,
           e->wear_velocity * NM_PER_H, e->prefactor, source);
    printf("  sensitivities       d ln v_wear/d ln: v %g, P %g, sigma_y %g, L %g, h %g, "
           "eta %g, sigma_0 %g, c %g\n",
           e->sensitivity_velocity, e->sensitivity_pressure, e->sensitivity_yield_stress,
           e->sensitivity_zone_length, e->sensitivity_layer_depth, e->sensitivity_viscosity,
           e->sensitivity_ultimate_strength, e->sensitivity_contact_fraction);
    printf("  Archard             equivalent K = %.6g (H = %.6g Pa); K = %.6g gives %.6g m/s\n",
           e->archard_equivalent_k, e->hardness, e->archard_coefficient,
           e->archard_wear_velocity);
    printf("  worn depth          %.6g m after %.6g s\n", o->worn_depth, duration);
    if (mc)
        printf("  Monte Carlo         %" PRIu64 " particles, %" PRIu64 " cells (%" PRId64
               "D): mean exit time %.6g s, prefactor %.5g +- %.2g\n",
               mc->particles, mc->cells, mc->dimension, mc->mean_exit_time, mc->prefactor,
               mc->prefactor_stderr);
}

static int write_exit_times(qf_wear *w, const char *path)
{
    size_t n = 0;
    qf_wear_mc_exit_times(w, NULL, 0, &n);
    double *t = malloc((n ? n : 1) * sizeof *t);
    if (t == NULL)
        return 1;
    qf_wear_mc_exit_times(w, t, n, &n);
    cli_csv csv;
    if (cli_csv_open(&csv, "wear", path) != 0) {
        free(t);
        return 1;
    }
    const char *header[] = {"exit_time"};
    cli_csv_header(&csv, header, 1);
    for (size_t i = 0; i < n; i++)
        cli_csv_row(&csv, &t[i], 1);
    free(t);
    return cli_csv_close(&csv, "wear", path);
}

int cmd_wear(int argc, char **argv)
{
    cli_extra extras[EXTRA_COUNT] = {
        {"duration", "s", "3600", "time over which the worn depth is accumulated", NULL},
    };
    /* The engine's names: only `quasifluid engine` reads them. */
#define ENGINE_ONLY "a parameter of the engine study (quasifluid engine)"
    static const cli_unused unused[] = {
        {"stroke", ENGINE_ONLY},           {"rod_length", ENGINE_ONLY},
        {"rpm", ENGINE_ONLY},              {"cycle", ENGINE_ONLY},
        {"ring_pressure", ENGINE_ONLY},    {"ring_width", ENGINE_ONLY},
        {"gas_pressure_peak", ENGINE_ONLY}, {"gas_peak_angle", ENGINE_ONLY},
        {"gas_peak_width", ENGINE_ONLY},   {"boundary_fraction", ENGINE_ONLY},
        {"film_velocity", ENGINE_ONLY},    {"crank_steps", ENGINE_ONLY},
        {"profile_points", ENGINE_ONLY},
    };
#undef ENGINE_ONLY
    cli_spec spec = {"wear", synopsis, &wear_model, extras, EXTRA_COUNT, NULL,
                     unused, sizeof unused / sizeof unused[0]};
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    cli_options opt;
    int r = cli_parse(&spec, &cfg, argc, argv, &opt);
    if (r != 0)
        return r;
    if (cli_handle_help(&spec, &opt))
        return CLI_EXIT_OK;
    double duration = 3600;
    if (cli_parse_real("wear", &extras[EXTRA_DURATION], 0, HUGE_VAL, &duration) != 0)
        return CLI_EXIT_USAGE;
    if (opt.svg_path) {
        cli_error("wear", "the wear command draws no plot (--svg); see `quasifluid engine`");
        return CLI_EXIT_USAGE;
    }
    if (opt.csv_path && cfg.model != QF_WEAR_MONTECARLO) {
        cli_error("wear", "--csv writes the Monte Carlo exit times: needs model=montecarlo");
        return CLI_EXIT_USAGE;
    }
    if (qf_wear_config_validate(&cfg) != QF_OK) {
        cli_error("wear", "%s", qf_wear_config_last_error(&cfg));
        return CLI_EXIT_USAGE;
    }
    char message[QF_ERROR_MESSAGE_SIZE] = "";
    qf_wear *w = NULL;
    qf_status status = qf_wear_create(&cfg, &w, message, sizeof message);
    if (status != QF_OK) {
        cli_error("wear", "%s", message[0] ? message : qf_status_string(status));
        return status == QF_ERR_OUT_OF_MEMORY ? CLI_EXIT_RUNTIME : CLI_EXIT_USAGE;
    }
    int code = CLI_EXIT_OK;
    qf_wear_estimate e = {.struct_size = sizeof e};
    qf_observation o = {.struct_size = sizeof o};
    qf_wear_mc_result mc = {.struct_size = sizeof mc};
    int have_mc = cfg.model == QF_WEAR_MONTECARLO && qf_wear_mc_result_get(w, &mc) == QF_OK;
    if (qf_wear_estimate_get(w, &e) != QF_OK || qf_wear_step(w, 1, duration) != QF_OK ||
        qf_wear_observe(w, &o) != QF_OK) {
        cli_error("wear", "%s", qf_wear_last_error(w));
        code = CLI_EXIT_RUNTIME;
    } else {
        if (opt.csv_path && write_exit_times(w, opt.csv_path) != 0)
            code = CLI_EXIT_RUNTIME;
        if (opt.json)
            print_json(&o, &e, have_mc ? &mc : NULL, duration, cli_prefactor_source(&cfg));
        else if (!opt.quiet)
            print_summary(&o, &e, have_mc ? &mc : NULL, duration, cli_prefactor_source(&cfg));
    }
    qf_wear_destroy(w);
    return code;
}
