/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "cli_observation.h"

#include <stdint.h>
#include <string.h>

#define FIELD(name_, unit_, step_) {#name_, unit_, offsetof(qf_observation, name_), step_}

const cli_observation_field cli_observation_fields[] = {
    FIELD(step, "1", 1),
    FIELD(time, "s", 0),
    FIELD(sliding_velocity, "m/s", 0),
    FIELD(normal_stress, "Pa", 0),
    FIELD(shear_stress, "Pa", 0),
    FIELD(friction_coefficient, "1", 0),
    FIELD(layer_depth, "m", 0),
    FIELD(wear_velocity, "m/s", 0),
    FIELD(worn_depth, "m", 0),
    FIELD(kinetic_energy, "J/m^2", 0),
    FIELD(potential_energy, "J/m^2", 0),
    FIELD(input_work, "J/m^2", 0),
    FIELD(dissipated_energy, "J/m^2", 0),
};

const size_t cli_observation_field_count =
    sizeof cli_observation_fields / sizeof cli_observation_fields[0];

double cli_observation_value(const qf_observation *obs, const cli_observation_field *f)
{
    const char *base = (const char *)obs + f->offset;
    if (f->is_step) {
        uint64_t v;
        memcpy(&v, base, sizeof v);
        return (double)v;
    }
    double v;
    memcpy(&v, base, sizeof v);
    return v;
}

static int listed(const char *name, const char *const *names)
{
    for (; names != NULL && *names != NULL; names++)
        if (strcmp(name, *names) == 0)
            return 1;
    return 0;
}

void cli_observation_json_except(cli_json *j, const qf_observation *obs,
                                 const char *const *omit)
{
    for (size_t i = 0; i < cli_observation_field_count; i++) {
        const cli_observation_field *f = &cli_observation_fields[i];
        if (listed(f->name, omit))
            continue;
        if (f->is_step)
            cli_json_uint(j, f->name, obs->step);
        else
            cli_json_number(j, f->name, cli_observation_value(obs, f));
    }
}

void cli_observation_json(cli_json *j, const qf_observation *obs)
{
    cli_observation_json_except(j, obs, NULL);
}
