/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A tiny JSON writer for the --json output: nested objects and arrays, numbers with %.17g
 * (NaN and +-Inf become null, which JSON lacks), integers, strings with escaping, booleans.
 * Keys are given with each value inside an object and are NULL inside an array.
 */
#ifndef QF_CLI_JSON_H
#define QF_CLI_JSON_H

#include <stdint.h>
#include <stdio.h>

#define CLI_JSON_MAX_DEPTH 16

typedef struct cli_json {
    FILE *out;
    int depth;
    int count[CLI_JSON_MAX_DEPTH]; /* values written at each level (for commas) */
} cli_json;

/** Starts a writer on `out` (stdout for --json). */
void cli_json_init(cli_json *j, FILE *out);
void cli_json_begin_object(cli_json *j, const char *key);
/** Ends an object; ending the outermost one writes a newline. */
void cli_json_end_object(cli_json *j);
void cli_json_begin_array(cli_json *j, const char *key);
void cli_json_end_array(cli_json *j);
/** A real number: %.17g (round-trips a double); NaN and +-Inf as null. */
void cli_json_number(cli_json *j, const char *key, double value);
void cli_json_uint(cli_json *j, const char *key, uint64_t value);
void cli_json_int(cli_json *j, const char *key, int64_t value);
/** A string, escaped (quotes, backslash, control characters); NULL writes null. */
void cli_json_string(cli_json *j, const char *key, const char *value);
void cli_json_bool(cli_json *j, const char *key, int value);
void cli_json_null(cli_json *j, const char *key);

#endif
