/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The fields of qf_observation by name, in declaration order (struct_size excluded): the CSV
 * header, the --json keys and the list in docs/cli.md all come from this one table.
 */
#ifndef QF_CLI_OBSERVATION_H
#define QF_CLI_OBSERVATION_H

#include <stddef.h>
#include <stdio.h>

#include "cli_json.h"
#include "quasifluid/qf_common.h"

typedef struct cli_observation_field {
    const char *name; /**< the C field name, used as the CSV column and JSON key */
    const char *unit; /**< SI unit */
    size_t offset;    /**< offsetof(qf_observation, name) */
    int is_step;      /**< 1 for the uint64_t step, 0 for doubles */
} cli_observation_field;

extern const cli_observation_field cli_observation_fields[];
extern const size_t cli_observation_field_count;

/** The value of field `f` of `obs` as a double. */
double cli_observation_value(const qf_observation *obs, const cli_observation_field *f);
/** Writes every field as a key of the current JSON object. */
void cli_observation_json(cli_json *j, const qf_observation *obs);
/**
 * As cli_observation_json, leaving out the fields named in `omit` (NULL-terminated): those a
 * model never computes, so that its JSON holds no key that is null by construction.
 */
void cli_observation_json_except(cli_json *j, const qf_observation *obs,
                                 const char *const *omit);

#endif
