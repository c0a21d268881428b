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

/* Matches "--flag=VALUE" or "--flag VALUE" (consuming the next argument). */
static int flag_value(const char *flag, int argc, char **argv, int *i, const char **value)
{
    size_t n = strlen(flag);
    const char *arg = argv[*i];
    if (strncmp(arg, flag, n) != 0)
        return 0;
    if (arg[n] == '=') {
        *value = arg + n + 1;
        return 1;
    }
    if (arg[n] == '\0' && *i + 1 < argc) {
        *value = argv[++*i];
        return 1;
    }
    return 0;
}

static int parse_flag(const cli_spec *spec, int argc, char **argv, int *i, cli_options *opt)
{
    const char *arg = argv[*i];
    const char *value = NULL;
    if (strcmp(arg, "--json") == 0)
        opt->json = 1;
    else if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0)
        opt->help = 1;
    else if (strcmp(arg, "--help-markdown") == 0)
        opt->help_markdown = 1;
    else if (strcmp(arg, "--quiet") == 0 || strcmp(arg, "-q") == 0)
        opt->quiet = 1;
    else if (spec->default_files != NULL && strcmp(arg, "--no-files") == 0)
        opt->no_files = 1;
    else if (flag_value("--csv", argc, argv, i, &value))
        opt->csv_path = value;
    else if (flag_value("--svg", argc, argv, i, &value) ||
             flag_value("--plot", argc, argv, i, &value))
        opt->svg_path = value;
    else {
        cli_error(spec->command, "unknown option '%s' (see quasifluid %s --help)", arg,
                  spec->command);
        return CLI_EXIT_USAGE;
    }
    if (value != NULL && value[0] == '\0') {
        cli_error(spec->command, "option '%s' needs a non-empty PATH", arg);
        return CLI_EXIT_USAGE;
    }
    return 0;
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
        qf_status status = spec->model->config_set_string(cfg, name, eq + 1);
        if (status != QF_OK) {
            const char *msg = spec->model->config_last_error(cfg);
            cli_error(spec->command, "%s", msg && msg[0] ? msg : qf_status_string(status));
            return CLI_EXIT_USAGE;
        }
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

static int row(const cli_spec *spec, size_t i, qf_param_info *info)
{
    memset(info, 0, sizeof *info);
    info->struct_size = sizeof *info;
    return spec->model->param_info(i, info) == QF_OK;
}

void cli_print_help(const cli_spec *spec, FILE *out)
{
    fprintf(out, "usage: quasifluid %s [name=value ...] [--json] [--csv=PATH] [--svg=PATH]\n"
                 "       [--quiet] [--help] [--help-markdown]\n\n",
            spec->command);
    if (spec->synopsis)
        fprintf(out, "%s\n\n", spec->synopsis);
    fprintf(out, "options:\n"
                 "  --json           print the final summary as one JSON object on stdout\n"
                 "  --csv=PATH       write the observations as CSV to PATH\n"
                 "  --svg=PATH       write the plot as SVG to PATH (alias --plot=PATH)\n"
                 "  --quiet, -q      no human-readable summary\n"
                 "  --help, -h       this text; --help-markdown: the parameters as markdown\n");
    if (spec->default_files != NULL)
        fprintf(out, "  --no-files       write none of the default files (%s)\n",
                spec->default_files);
    fprintf(out, "\n");
    fprintf(out, "parameters of the %s model (name=value; SI units):\n", spec->model->name);
    fprintf(out, "  %-18s %-8s %-10s %-24s %s\n", "name", "unit", "default", "bounds", "doc");
    size_t n = spec->model->param_count();
    for (size_t i = 0; i < n; i++) {
        qf_param_info info;
        if (!row(spec, i, &info))
            continue;
        char def[64], bounds[96];
        cli_format_default(&info, def, sizeof def);
        cli_format_bounds(&info, bounds, sizeof bounds);
        fprintf(out, "  %-18s %-8s %-10s %-24s %s\n", info.name,
                info.unit[0] ? info.unit : "-", def, bounds, info.doc);
    }
    if (spec->extra_count > 0) {
        fprintf(out, "\nparameters of the command:\n");
        for (size_t i = 0; i < spec->extra_count; i++) {
            const cli_extra *e = &spec->extras[i];
            fprintf(out, "  %-18s %-8s %-10s %-24s %s\n", e->name, e->unit[0] ? e->unit : "-",
                    e->default_text, "", e->doc);
        }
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
