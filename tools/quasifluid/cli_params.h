/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Generic command-line parsing against any model's parameter table: `name=value` arguments go
 * to the model's config_set_string (the library validates them and writes the message), the
 * flags --json, --help, --help-markdown, --csv=PATH, --svg=PATH (alias --plot=PATH), --quiet
 * are common to every subcommand, and a subcommand may register extra names of its own
 * (e.g. `observe_every`) which are stored as text for it to parse with cli_parse_* helpers.
 *
 * Help text and the markdown table come from the library's qf_<model>_param_info, never from a
 * copy here.
 */
#ifndef QF_CLI_PARAMS_H
#define QF_CLI_PARAMS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "quasifluid/qf_common.h"

/** A model's parameter table and setter, as function pointers over an opaque config. */
typedef struct cli_model {
    const char *name; /**< "chain": used in messages and help */
    size_t (*param_count)(void);
    qf_status (*param_info)(size_t index, qf_param_info *info);
    qf_status (*config_set_string)(void *cfg, const char *name, const char *value);
    const char *(*config_last_error)(const void *cfg);
} cli_model;

/**
 * Defines `static const cli_model VAR` for the model whose functions are qf_MODEL_*, with the
 * small wrappers that turn the typed config pointer into void * (calling through a cast
 * function pointer would be undefined behaviour).
 */
#define CLI_MODEL_DEFINE(VAR, MODEL)                                                           \
    static qf_status VAR##_set_string_(void *cfg, const char *name, const char *value)        \
    {                                                                                          \
        return qf_##MODEL##_config_set_string(cfg, name, value);                              \
    }                                                                                          \
    static const char *VAR##_last_error_(const void *cfg)                                     \
    {                                                                                          \
        return qf_##MODEL##_config_last_error(cfg);                                           \
    }                                                                                          \
    static const cli_model VAR = {#MODEL, qf_##MODEL##_param_count, qf_##MODEL##_param_info,  \
                                  VAR##_set_string_, VAR##_last_error_}

/** A subcommand-specific name (not in the model's table); value is NULL until given. */
typedef struct cli_extra {
    const char *name;          /**< as typed: name=value */
    const char *unit;          /**< SI unit, "1" or "" */
    const char *default_text;  /**< shown in the help */
    const char *doc;           /**< one line */
    const char *value;         /**< set by cli_parse (points into argv) */
} cli_extra;

/** The common flags. */
typedef struct cli_options {
    int json;              /**< --json: one JSON object on stdout instead of the summary */
    int help;              /**< --help / -h */
    int help_markdown;     /**< --help-markdown: the parameter table as markdown */
    int quiet;             /**< --quiet / -q: no human summary */
    const char *csv_path;  /**< --csv=PATH or NULL */
    const char *svg_path;  /**< --svg=PATH / --plot=PATH or NULL */
    int no_files;          /**< --no-files: none of the command's default files */
    /* --checkpoint=PATH, --restart=PATH or NULL: only for a command with the extra
     * `checkpoint_every` (one whose model has checkpoints); refused by the others */
    const char *checkpoint_path;
    const char *restart_path;
    size_t parameters_given;     /**< name=value arguments of the model's table */
} cli_options;

/** A name of the model's table that a command does not use: refused with `reason` and left
 * out of its help, so that a value given to it cannot be silently ignored. */
typedef struct cli_unused {
    const char *name;   /**< the table's name */
    const char *reason; /**< why, and what to set instead */
} cli_unused;

/** Describes a subcommand for the help text. */
typedef struct cli_spec {
    const char *command;     /**< "chain" */
    const char *synopsis;    /**< a paragraph for --help (may be NULL) */
    const cli_model *model;  /**< the parameter table */
    cli_extra *extras;       /**< subcommand names, or NULL */
    size_t extra_count;
    const char *default_files; /**< what the command writes by default, or NULL when it
                                    writes nothing unless asked (--no-files is then a no-op) */
    const cli_unused *unused;  /**< names of the table this command refuses, or NULL */
    size_t unused_count;
} cli_spec;

/**
 * Parses argv[1..argc-1] (argv[0] is the subcommand): flags into `opt`, extras into
 * spec->extras, everything else as name=value into `cfg` through the model. Returns 0, or
 * CLI_EXIT_USAGE after printing "quasifluid <command>: <message>" to stderr.
 * Arguments are applied left to right: a later value of the same name wins. With --help or
 * --help-markdown anywhere on the line only those flags are set and 0 is returned. The extra
 * `checkpoint_every` (of a command with checkpoints) is refused without --checkpoint=PATH.
 */
int cli_parse(const cli_spec *spec, void *cfg, int argc, char **argv, cli_options *opt);

/** Prints the usage line, the synopsis, the common flags and the parameter table. */
void cli_print_help(const cli_spec *spec, FILE *out);
/** Prints the model's whole parameter table (and the extras) as a markdown table: the
 * reference of the model, including names this command does not use. */
void cli_print_markdown(const cli_spec *spec, FILE *out);

/** Prints --help or --help-markdown to stdout when asked; returns 1 if it did (the command
 * then exits with CLI_EXIT_OK), 0 otherwise. */
int cli_handle_help(const cli_spec *spec, const cli_options *opt);

/** Formats a parameter's bounds as "(0, inf)", "[0, 1]", or "spring|sinusoid" for choices. */
void cli_format_bounds(const qf_param_info *info, char *buffer, size_t size);
/** Formats a parameter's default as text ("auto" for NaN-is-auto, the choice's name). */
void cli_format_default(const qf_param_info *info, char *buffer, size_t size);

/**
 * Parses an extra's text as an unsigned integer in [lower, upper]; on error prints
 * "quasifluid <command>: <name> = <text>: ..." and returns CLI_EXIT_USAGE, else 0.
 * A NULL text leaves *value unchanged.
 */
int cli_parse_uint(const char *command, const cli_extra *extra, uint64_t lower, uint64_t upper,
                   uint64_t *value);
/** As cli_parse_uint for a finite real in [lower, upper]. */
int cli_parse_real(const char *command, const cli_extra *extra, double lower, double upper,
                   double *value);
/** Finds an unused name (NULL if the command uses it). */
const cli_unused *cli_find_unused(const cli_spec *spec, const char *name);
/** Finds an extra by name (NULL if none). */
cli_extra *cli_find_extra(const cli_spec *spec, const char *name);

/**
 * The name of the command's parameters (the model's table without its unused names, and the
 * extras) nearest to the unknown `name` by edit distance, or NULL when none is near enough to
 * be a typo of it.
 */
const char *cli_nearest_name(const cli_spec *spec, const char *name);

/** "s" unless count is 1: "1 sliding interface", "2 sliding interfaces". */
const char *cli_plural(uint64_t count);

/** Prints "quasifluid <command>: <message>" to stderr. */
void cli_error(const char *command, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
