/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * CSV output: a header of column names, then rows of numbers with %.17g (NaN and Inf written
 * as "nan", "inf", "-inf", which Python's float() and numpy read). Write errors are remembered
 * and reported by cli_csv_close.
 */
#ifndef QF_CLI_CSV_H
#define QF_CLI_CSV_H

#include <stddef.h>
#include <stdio.h>

#include "quasifluid/qf_common.h"

typedef struct cli_csv {
    FILE *file;
    int failed;
} cli_csv;

/** Opens PATH for writing ("-" is stdout); 0 on success, else prints why and returns 1. */
int cli_csv_open(cli_csv *csv, const char *command, const char *path);
/** Writes a header line from `count` names. */
void cli_csv_header(cli_csv *csv, const char *const *names, size_t count);
/** Writes one row of `count` values. */
void cli_csv_row(cli_csv *csv, const double *values, size_t count);
/** The header of the qf_observation fields. */
void cli_csv_observation_header(cli_csv *csv);
/** One row of an observation. */
void cli_csv_observation_row(cli_csv *csv, const qf_observation *obs);
/** Closes; 0 if every write succeeded, else prints why and returns 1. */
int cli_csv_close(cli_csv *csv, const char *command, const char *path);

#endif
