/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The subcommands of the quasifluid program. Each one is a function
 * int cmd_X(int argc, char **argv) with argv[0] the subcommand's name; it returns the exit
 * status (CLI_EXIT_OK, CLI_EXIT_RUNTIME, CLI_EXIT_USAGE).
 *
 * Adding a subcommand X: write tools/quasifluid/cmd_X.c defining cmd_X(). meson.build compiles
 * it and defines QF_CLI_HAVE_X when the file exists; commands.c already holds the guarded row
 * for the planned subcommands (add a row there for any other).
 */
#ifndef QF_CLI_COMMANDS_H
#define QF_CLI_COMMANDS_H

#include <stddef.h>

/** Exit statuses shared by every subcommand. */
enum cli_exit {
    CLI_EXIT_OK = 0,      /**< success */
    CLI_EXIT_RUNTIME = 1, /**< the library failed while running (message on stderr) */
    CLI_EXIT_USAGE = 2    /**< bad command line: unknown name, bad value, bad option */
};

/** One row of the dispatch table. */
typedef struct cli_command {
    const char *name;              /**< subcommand as typed */
    const char *summary;           /**< one line for `quasifluid --help` */
    int (*run)(int argc, char **argv); /**< argv[0] is the subcommand's name */
} cli_command;

/** The dispatch table and its length. */
extern const cli_command cli_commands[];
extern const size_t cli_command_count;

/** The commands that work on a saved state (a checkpoint) rather than run a model: no
 *  name=value parameters, options of their own; listed apart in `quasifluid --help`. */
extern const cli_command cli_state_commands[];
extern const size_t cli_state_command_count;

int cmd_chain(int argc, char **argv);
int cmd_wear(int argc, char **argv);
int cmd_engine(int argc, char **argv);
int cmd_surface(int argc, char **argv);
int cmd_mca(int argc, char **argv);
int cmd_snapshot(int argc, char **argv);
int cmd_friction(int argc, char **argv);

#endif
