/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "cli_csv.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <string.h>

#include "cli_observation.h"
#include "cli_params.h"

int cli_csv_open(cli_csv *csv, const char *command, const char *path)
{
    csv->failed = 0;
    csv->file = strcmp(path, "-") == 0 ? stdout : fopen(path, "w");
    if (csv->file == NULL) {
        cli_error(command, "cannot write '%s': %s", path, strerror(errno));
        return 1;
    }
    return 0;
}

static void value(FILE *f, double v)
{
    if (isnan(v))
        fputs("nan", f);
    else if (isinf(v))
        fputs(v > 0 ? "inf" : "-inf", f);
    else
        fprintf(f, "%.17g", v);
}

void cli_csv_header(cli_csv *csv, const char *const *names, size_t count)
{
    for (size_t i = 0; i < count; i++)
        fprintf(csv->file, "%s%s", i ? "," : "", names[i]);
    if (fputc('\n', csv->file) == EOF)
        csv->failed = 1;
}

void cli_csv_row(cli_csv *csv, const double *values, size_t count)
{
    for (size_t i = 0; i < count; i++) {
        if (i)
            fputc(',', csv->file);
        value(csv->file, values[i]);
    }
    if (fputc('\n', csv->file) == EOF)
        csv->failed = 1;
}

void cli_csv_observation_header(cli_csv *csv)
{
    for (size_t i = 0; i < cli_observation_field_count; i++)
        fprintf(csv->file, "%s%s", i ? "," : "", cli_observation_fields[i].name);
    if (fputc('\n', csv->file) == EOF)
        csv->failed = 1;
}

void cli_csv_observation_row(cli_csv *csv, const qf_observation *obs)
{
    for (size_t i = 0; i < cli_observation_field_count; i++) {
        const cli_observation_field *f = &cli_observation_fields[i];
        if (i)
            fputc(',', csv->file);
        if (f->is_step)
            fprintf(csv->file, "%" PRIu64, obs->step);
        else
            value(csv->file, cli_observation_value(obs, f));
    }
    if (fputc('\n', csv->file) == EOF)
        csv->failed = 1;
}

int cli_csv_close(cli_csv *csv, const char *command, const char *path)
{
    if (csv->file == NULL)
        return 0;
    int bad = csv->failed || ferror(csv->file);
    if (csv->file == stdout)
        bad = fflush(stdout) != 0 || bad;
    else
        bad = fclose(csv->file) != 0 || bad;
    csv->file = NULL;
    if (bad) {
        cli_error(command, "writing '%s' failed", path);
        return 1;
    }
    return 0;
}
