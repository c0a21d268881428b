/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The dispatch table: rows for subcommands whose source file is not there yet are compiled
 * out (meson defines QF_CLI_HAVE_<X> when tools/quasifluid/cmd_<x>.c exists). */
#include "commands.h"

const cli_command cli_commands[] = {
    {"chain", "run the multi-layer sheet chain (eq. 2): layer depth, mu, velocity profile",
     cmd_chain},
#ifdef QF_CLI_HAVE_WEAR
    {"wear", "estimate the wear rate from the quasi-fluid layer", cmd_wear},
#endif
#ifdef QF_CLI_HAVE_ENGINE
    {"engine", "engine-component wear study", cmd_engine},
#endif
#ifdef QF_CLI_HAVE_SURFACE
    {"surface", "generate and analyse rough surfaces", cmd_surface},
#endif
#ifdef QF_CLI_HAVE_MCA
    {"mca", "run the movable-cellular-automata domain", cmd_mca},
#endif
#ifdef QF_CLI_HAVE_FRICTION
    {"friction", "run the MCA friction scene: layer thickness, mu, profiles", cmd_friction},
#endif
};

const size_t cli_command_count = sizeof cli_commands / sizeof cli_commands[0];

const cli_command cli_state_commands[] = {
    {"snapshot", "write an MCA checkpoint as XYZ (OVITO), VTK (ParaView), PNG or SVG files",
     cmd_snapshot},
};

const size_t cli_state_command_count = sizeof cli_state_commands / sizeof cli_state_commands[0];
