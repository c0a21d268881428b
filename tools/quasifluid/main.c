/* SPDX-License-Identifier: GPL-3.0-or-later */
/* quasifluid: the command-line program. Dispatches to the subcommands of commands.c. */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "quasifluid/quasifluid.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: quasifluid <command> [name=value ...] [--json] [--csv=PATH] [--svg=PATH]\n"
            "                  [--no-files] [--quiet] [--help]\n"
            "       quasifluid --help | --version\n\ncommands:\n");
    for (size_t i = 0; i < cli_command_count; i++)
        fprintf(out, "  %-10s %s\n", cli_commands[i].name, cli_commands[i].summary);
    fprintf(out, "\non a saved state (`quasifluid <command> --help` shows its options):\n");
    for (size_t i = 0; i < cli_state_command_count; i++)
        fprintf(out, "  %-10s %s\n", cli_state_commands[i].name, cli_state_commands[i].summary);
    fprintf(out, "\n`quasifluid <command> --help` lists the command's parameters (name, unit, "
                 "default, bounds, doc).\nExit status: 0 ok, 1 runtime failure, 2 usage "
                 "error.\n");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return CLI_EXIT_USAGE;
    }
    const char *first = argv[1];
    if (strcmp(first, "--help") == 0 || strcmp(first, "-h") == 0 || strcmp(first, "help") == 0) {
        usage(stdout);
        return CLI_EXIT_OK;
    }
    if (strcmp(first, "--version") == 0) {
        printf("quasifluid %s (libquasifluid %s, ABI %d)\n", QF_VERSION_STRING,
               qf_version_string(), qf_abi_version());
        return CLI_EXIT_OK;
    }
    for (size_t i = 0; i < cli_command_count; i++)
        if (strcmp(first, cli_commands[i].name) == 0)
            return cli_commands[i].run(argc - 1, argv + 1);
    for (size_t i = 0; i < cli_state_command_count; i++)
        if (strcmp(first, cli_state_commands[i].name) == 0)
            return cli_state_commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "quasifluid: unknown command '%s' (see quasifluid --help)\n", first);
    return CLI_EXIT_USAGE;
}
