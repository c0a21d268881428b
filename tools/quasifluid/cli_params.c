/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Command-line parsing against a model's parameter table; help generated from the table. */
#include "cli_params.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"

void cli_error(const char *command, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    fprintf(stderr, "quasifluid %s: ", command);
    vfprintf(stderr, format, args);
    fputc('\n', stderr);
    va_end(args);
}

cli_extra *cli_find_extra(const cli_spec *spec, const char *name)
{
    for (size_t i = 0; i < spec->extra_count; i++)
        if (strcmp(spec->extras[i].name, name) == 0)
            return &spec->extras[i];
    return NULL;
}

const cli_unused *cli_find_unused(const cli_spec *spec, const char *name)
{
    for (size_t i = 0; i < spec->unused_count; i++)
        if (strcmp(spec->unused[i].name, name) == 0)
            return &spec->unused[i];
    return NULL;
}

const char *cli_plural(uint64_t count) { return count == 1 ? "" : "s"; }

/* Edit distance of a and b (each shorter than 128 bytes) counting an insertion, a deletion,
 * a substitution and a swap of neighbouring letters as one edit each (optimal string
 * alignment): the usual typos are one edit away from the name meant. */
static size_t edit_distance(const char *a, const char *b)
{
    size_t na = strlen(a), nb = strlen(b);
    if (na >= 128 || nb >= 128)
        return (size_t)-1;
    size_t rows[3][128], *before = rows[0], *previous = rows[1], *current = rows[2];
    for (size_t j = 0; j <= nb; j++)
        previous[j] = j;
    for (size_t i = 1; i <= na; i++) {
        current[0] = i;
        for (size_t j = 1; j <= nb; j++) {
            size_t best = previous[j - 1] + (a[i - 1] != b[j - 1]);
            if (previous[j] + 1 < best)
                best = previous[j] + 1;
            if (current[j - 1] + 1 < best)
                best = current[j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                before[j - 2] + 1 < best)
                best = before[j - 2] + 1;
            current[j] = best;
        }
        size_t *spare = before;
        before = previous;
        previous = current;
        current = spare;
    }
    return previous[nb];
}

static int row(const cli_spec *spec, size_t i, qf_param_info *info)
{
    memset(info, 0, sizeof *info);
    info->struct_size = sizeof *info;
    return spec->model->param_info(i, info) == QF_OK;
}

/* Whether row i of the table is one of this command's parameters (and is filled in). */
static int used_row(const cli_spec *spec, size_t i, qf_param_info *info)
{
    return row(spec, i, info) && cli_find_unused(spec, info->name) == NULL;
}

/* Keeps `candidate` when it is nearer to `name` than the best so far. */
static void consider(const char *name, const char *candidate, const char **best,
                     size_t *best_distance)
{
    size_t d = edit_distance(name, candidate);
    if (d < *best_distance) {
        *best = candidate;
        *best_distance = d;
    }
}

const char *cli_nearest_name(const cli_spec *spec, const char *name)
{
    const char *best = NULL;
    size_t best_distance = (size_t)-1;
    size_t n = spec->model->param_count();
    for (size_t i = 0; i < n; i++) {
        qf_param_info info;
        if (used_row(spec, i, &info))
            consider(name, info.name, &best, &best_distance);
    }
    for (size_t i = 0; i < spec->extra_count; i++)
        consider(name, spec->extras[i].name, &best, &best_distance);
    /* A typo changes a few letters: up to a third of the name, at least two. */
    size_t limit = strlen(name) / 3 > 2 ? strlen(name) / 3 : 2;
    return best_distance <= limit ? best : NULL;
}

/* Matches "--flag=VALUE" or "--flag VALUE" (consuming the next argument unless it is another
 * option: `--csv --no-files` must not write a file named --no-files). Returns 1 on a match,
 * 0 when arg is not this flag, -1 (message printed) when the flag has no value. */
static int flag_value(const char *command, const char *flag, int argc, char **argv, int *i,
                      const char **value)
{
    size_t n = strlen(flag);
    const char *arg = argv[*i];
    if (strncmp(arg, flag, n) != 0 || (arg[n] != '=' && arg[n] != '\0'))
        return 0;
    if (arg[n] == '=')
        *value = arg + n + 1;
    else if (*i + 1 < argc && (argv[*i + 1][0] != '-' || strcmp(argv[*i + 1], "-") == 0))
        *value = argv[++*i];
    else {
        cli_error(command, "option '%s' needs a PATH (%s=PATH)", flag, flag);
        return -1;
    }
    if (**value == '\0') {
        cli_error(command, "option '%s' needs a non-empty PATH", flag);
        return -1;
    }
    return 1;
}

static int parse_flag(const cli_spec *spec, int argc, char **argv, int *i, cli_options *opt)
{
    const char *arg = argv[*i];
    const char *value = NULL;
    int m;
    if (strcmp(arg, "--json") == 0)
        opt->json = 1;
    else if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0)
        opt->help = 1;
    else if (strcmp(arg, "--help-markdown") == 0)
        opt->help_markdown = 1;
    else if (strcmp(arg, "--quiet") == 0 || strcmp(arg, "-q") == 0)
        opt->quiet = 1;
    else if (strcmp(arg, "--no-files") == 0)
        opt->no_files = 1; /* accepted everywhere, so that scripts can always pass it */
    else if ((m = flag_value(spec->command, "--csv", argc, argv, i, &value)) != 0) {
        if (m < 0)
            return CLI_EXIT_USAGE;
        opt->csv_path = value;
    } else if ((m = flag_value(spec->command, "--svg", argc, argv, i, &value)) != 0 ||
               (m = flag_value(spec->command, "--plot", argc, argv, i, &value)) != 0) {
        if (m < 0)
            return CLI_EXIT_USAGE;
        opt->svg_path = value;
    } else if ((m = flag_value(spec->command, "--checkpoint", argc, argv, i, &value)) != 0 ||
               (m = flag_value(spec->command, "--restart", argc, argv, i, &value)) != 0) {
        if (m < 0)
            return CLI_EXIT_USAGE;
        if (cli_find_extra(spec, "checkpoint_every") == NULL) {
            cli_error(spec->command, "option '%s': the %s command has no checkpoints", arg,
                      spec->command);
            return CLI_EXIT_USAGE;
        }
        if (strncmp(arg, "--checkpoint", 12) == 0)
            opt->checkpoint_path = value;
        else
            opt->restart_path = value;
    } else {
        cli_error(spec->command, "unknown option '%s' (see quasifluid %s --help)", arg,
                  spec->command);
        return CLI_EXIT_USAGE;
    }
    return 0;
}

/* Applies one name=value through the model, or refuses it with the nearest name. */
static int set_parameter(const cli_spec *spec, void *cfg, const char *name, const char *value)
{
    const cli_unused *unused = cli_find_unused(spec, name);
    if (unused != NULL) {
        cli_error(spec->command, "%s is not used by this command: %s", name, unused->reason);
        return CLI_EXIT_USAGE;
    }
    qf_status status = spec->model->config_set_string(cfg, name, value);
    if (status == QF_OK)
        return 0;
    const char *msg = spec->model->config_last_error(cfg);
    const char *nearest =
        status == QF_ERR_UNKNOWN_PARAMETER ? cli_nearest_name(spec, name) : NULL;
    if (nearest != NULL)
        cli_error(spec->command, "unknown parameter '%s': did you mean '%s'? (see quasifluid "
                  "%s --help)", name, nearest, spec->command);
    else
        cli_error(spec->command, "%s", msg && msg[0] ? msg : qf_status_string(status));
    return CLI_EXIT_USAGE;
}

int cli_parse(const cli_spec *spec, void *cfg, int argc, char **argv, cli_options *opt)
{
    memset(opt, 0, sizeof *opt);
    /* Help wins over everything else on the line, even over bad arguments. */
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0)
            opt->help = 1;
        else if (strcmp(argv[i], "--help-markdown") == 0)
            opt->help_markdown = 1;
    }
    if (opt->help || opt->help_markdown)
        return 0;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (arg[0] == '-') {
            int r = parse_flag(spec, argc, argv, &i, opt);
            if (r != 0)
                return r;
            continue;
        }
        const char *eq = strchr(arg, '=');
        if (eq == NULL || eq == arg) {
            cli_error(spec->command, "argument '%s' is not name=value (see quasifluid %s --help)",
                      arg, spec->command);
            return CLI_EXIT_USAGE;
        }
        char name[128];
        size_t len = (size_t)(eq - arg);
        if (len >= sizeof name) {
            cli_error(spec->command, "parameter name '%.*s...' is too long", 40, arg);
            return CLI_EXIT_USAGE;
        }
        memcpy(name, arg, len);
        name[len] = '\0';
        cli_extra *extra = cli_find_extra(spec, name);
        if (extra != NULL) {
            extra->value = eq + 1;
            continue;
        }
        opt->parameters_given++;
        int r = set_parameter(spec, cfg, name, eq + 1);
        if (r != 0)
            return r;
    }
    /* A command with checkpoints saves every checkpoint_every steps only where it saves. */
    const cli_extra *checkpoint_every = cli_find_extra(spec, "checkpoint_every");
    if (checkpoint_every && checkpoint_every->value && opt->checkpoint_path == NULL) {
        cli_error(spec->command, "checkpoint_every = %s needs --checkpoint=PATH",
                  checkpoint_every->value);
        return CLI_EXIT_USAGE;
    }
    return 0;
}

static void format_number(double v, char *buffer, size_t size)
{
    if (isinf(v))
        snprintf(buffer, size, v > 0 ? "inf" : "-inf");
    else
        snprintf(buffer, size, "%.6g", v);
}

/* The n-th name of a "a|b|c" list. */
static void choice_name(const char *choices, long n, char *buffer, size_t size)
{
    const char *p = choices ? choices : "";
    for (long k = 0; k < n && p; k++) {
        p = strchr(p, '|');
        if (p)
            p++;
    }
    if (p == NULL) {
        snprintf(buffer, size, "?");
        return;
    }
    size_t len = strcspn(p, "|");
    snprintf(buffer, size, "%.*s", (int)len, p);
}

void cli_format_bounds(const qf_param_info *info, char *buffer, size_t size)
{
    if (info->kind == QF_PARAM_CHOICE) {
        snprintf(buffer, size, "%s", info->choices ? info->choices : "");
        return;
    }
    char lo[32], hi[32];
    format_number(info->lower, lo, sizeof lo);
    format_number(info->upper, hi, sizeof hi);
    snprintf(buffer, size, "%c%s, %s%c", (info->flags & QF_PARAM_LOWER_INCLUSIVE) ? '[' : '(',
             lo, hi, (info->flags & QF_PARAM_UPPER_INCLUSIVE) ? ']' : ')');
}

void cli_format_default(const qf_param_info *info, char *buffer, size_t size)
{
    if (info->kind == QF_PARAM_CHOICE)
        choice_name(info->choices, (long)info->default_value, buffer, size);
    else if (isnan(info->default_value))
        snprintf(buffer, size, "auto");
    else if (info->kind == QF_PARAM_INTEGER)
        snprintf(buffer, size, "%.0f", info->default_value);
    else
        format_number(info->default_value, buffer, size);
}

/* Width of the name column: the longest name, so that every row lines up. */
static int name_width(const cli_spec *spec)
{
    size_t width = 4;
    size_t n = spec->model->param_count();
    for (size_t i = 0; i < n; i++) {
        qf_param_info info;
        if (used_row(spec, i, &info) && strlen(info.name) > width)
            width = strlen(info.name);
    }
    for (size_t i = 0; i < spec->extra_count; i++)
        if (strlen(spec->extras[i].name) > width)
            width = strlen(spec->extras[i].name);
    return (int)width;
}

void cli_print_help(const cli_spec *spec, FILE *out)
{
    fprintf(out, "usage: quasifluid %s [name=value ...] [--json] [--csv=PATH] [--svg=PATH]\n"
                 "       [--no-files] [--quiet] [--help] [--help-markdown]\n\n",
            spec->command);
    if (spec->synopsis)
        fprintf(out, "%s\n\n", spec->synopsis);
    fprintf(out, "options:\n"
                 "  --json           print the final summary as one JSON object on stdout\n"
                 "  --csv=PATH       write the observations as CSV to PATH\n"
                 "  --svg=PATH       write the plot as SVG to PATH (alias --plot=PATH)\n"
                 "  --quiet, -q      no human-readable summary\n"
                 "  --help, -h       this text; --help-markdown: the parameters as markdown\n");
    if (cli_find_extra(spec, "checkpoint_every") != NULL)
        fprintf(out, "  --checkpoint=PATH  save the run's state to PATH (atomically) at its end\n"
                     "                   and every checkpoint_every steps\n"
                     "  --restart=PATH   go on from the checkpoint in PATH (its config; no\n"
                     "                   name=value of the model)\n");
    if (spec->default_files != NULL)
        fprintf(out, "  --no-files       write none of the default files (%s)\n",
                spec->default_files);
    else
        fprintf(out, "  --no-files       accepted; this command writes no file unless asked\n");
    fprintf(out, "\n");
    int w = name_width(spec);
    fprintf(out, "parameters of the %s model (name=value; SI units):\n", spec->model->name);
    fprintf(out, "  %-*s %-8s %-10s %-24s %s\n", w, "name", "unit", "default", "bounds", "doc");
    size_t n = spec->model->param_count();
    for (size_t i = 0; i < n; i++) {
        qf_param_info info;
        if (!used_row(spec, i, &info))
            continue;
        char def[64], bounds[96];
        cli_format_default(&info, def, sizeof def);
        cli_format_bounds(&info, bounds, sizeof bounds);
        fprintf(out, "  %-*s %-8s %-10s %-24s %s\n", w, info.name,
                info.unit[0] ? info.unit : "-", def, bounds, info.doc);
    }
    if (spec->extra_count > 0) {
        fprintf(out, "\nparameters of the command:\n");
        for (size_t i = 0; i < spec->extra_count; i++) {
            const cli_extra *e = &spec->extras[i];
            fprintf(out, "  %-*s %-8s %-10s %-24s %s\n", w, e->name, e->unit[0] ? e->unit : "-",
                    e->default_text, "", e->doc);
        }
    }
    if (spec->unused_count > 0) {
        fprintf(out, "\nnot used by this command (refused):\n");
        for (size_t i = 0; i < spec->unused_count; i++)
            fprintf(out, "  %-*s %s\n", w, spec->unused[i].name, spec->unused[i].reason);
    }
}

/* Writes text with '|' escaped, for a markdown table cell. */
static void md_cell(FILE *out, const char *text)
{
    for (const char *p = text; *p; p++) {
        if (*p == '|')
            fputc('\\', out);
        fputc(*p, out);
    }
}

void cli_print_markdown(const cli_spec *spec, FILE *out)
{
    fprintf(out, "| name | unit | default | bounds | description |\n"
                 "|------|------|---------|--------|-------------|\n");
    size_t n = spec->model->param_count();
    for (size_t i = 0; i < n; i++) {
        qf_param_info info;
        if (!row(spec, i, &info))
            continue;
        char def[64], bounds[96];
        cli_format_default(&info, def, sizeof def);
        cli_format_bounds(&info, bounds, sizeof bounds);
        fprintf(out, "| `%s` | %s | %s | ", info.name, info.unit[0] ? info.unit : "-", def);
        md_cell(out, bounds);
        fputs(" | ", out);
        md_cell(out, info.doc);
        fputs(" |\n", out);
    }
    if (spec->extra_count > 0) {
        fprintf(out, "\nCommand-line only (not in the library's table):\n\n"
                     "| name | unit | default | description |\n"
                     "|------|------|---------|-------------|\n");
        for (size_t i = 0; i < spec->extra_count; i++) {
            const cli_extra *e = &spec->extras[i];
            fprintf(out, "| `%s` | %s | %s | ", e->name, e->unit[0] ? e->unit : "-",
                    e->default_text);
            md_cell(out, e->doc);
            fputs(" |\n", out);
        }
    }
}

int cli_parse_uint(const char *command, const cli_extra *extra, uint64_t lower, uint64_t upper,
                   uint64_t *value)
{
    if (extra == NULL || extra->value == NULL)
        return 0;
    const char *text = extra->value;
    char *end = NULL;
    errno = 0;
    unsigned long long v = strtoull(text, &end, 10);
    if (text[0] == '\0' || text[0] == '-' || *end != '\0' || errno != 0) {
        cli_error(command, "%s = '%s': not an unsigned integer", extra->name, text);
        return CLI_EXIT_USAGE;
    }
    if (v < lower || v > upper) {
        cli_error(command, "%s = %llu: must be in [%llu, %llu]", extra->name, v,
                  (unsigned long long)lower, (unsigned long long)upper);
        return CLI_EXIT_USAGE;
    }
    *value = (uint64_t)v;
    return 0;
}

int cli_parse_real(const char *command, const cli_extra *extra, double lower, double upper,
                   double *value)
{
    if (extra == NULL || extra->value == NULL)
        return 0;
    const char *text = extra->value;
    char *end = NULL;
    errno = 0;
    double v = strtod(text, &end);
    if (text[0] == '\0' || *end != '\0' || errno == ERANGE || !isfinite(v)) {
        cli_error(command, "%s = '%s': not a finite number", extra->name, text);
        return CLI_EXIT_USAGE;
    }
    if (v < lower || v > upper) {
        cli_error(command, "%s = %g: must be in [%g, %g]", extra->name, v, lower, upper);
        return CLI_EXIT_USAGE;
    }
    *value = v;
    return 0;
}

int cli_handle_help(const cli_spec *spec, const cli_options *opt)
{
    if (opt->help)
        cli_print_help(spec, stdout);
    else if (opt->help_markdown)
        cli_print_markdown(spec, stdout);
    return opt->help || opt->help_markdown;
}
