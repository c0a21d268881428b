/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * `quasifluid snapshot CHECKPOINT [--xyz=PATH] [--vtk=PATH] [--png=PATH] [--svg=PATH]
 * [--profile-svg=PATH] [--quiet]`: loads an MCA checkpoint and writes the files asked for:
 * the snapshots for OVITO and ParaView (mca_snapshot.h) and the pictures (mca_picture.h).
 */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "mca_picture.h"
#include "mca_snapshot.h"
#include "quasifluid/qf_mca.h"

typedef int (*writer_fn)(const qf_mca *mca, const char *path, char *message, size_t size);

typedef struct output {
    const char *flag;  /**< as typed, without "=PATH" */
    const char *what;  /**< for the summary line */
    writer_fn write;
    const char *path;  /**< set by the command line */
} output;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: quasifluid snapshot CHECKPOINT [--xyz=PATH] [--vtk=PATH] [--png=PATH]\n"
            "                           [--svg=PATH] [--profile-svg=PATH] [--quiet]\n\n"
            "Loads a checkpoint of an MCA domain (written by qf_mca_save_file, or by\n"
            "MCADomain.save in Python) and writes its state at that instant:\n"
            "  --xyz=PATH          extended XYZ for OVITO: a row per automaton with its body of\n"
            "                      origin as species, position, velocity, radius, angle, row of\n"
            "                      origin, plastic strain, pair breaks and welds, periodic image\n"
            "  --vtk=PATH          legacy VTK polydata for ParaView: the automata as points with\n"
            "                      the same data, the linked pairs as lines with their normal\n"
            "                      and shear stress\n"
            "  --png=PATH          the domain as a picture: discs coloured by body of origin,\n"
            "                      darker with plastic strain, a black rim where a pair broke%s\n"
            "  --svg=PATH          the same picture as SVG\n"
            "  --profile-svg=PATH  the x-averaged velocity against depth below the initial\n"
            "                      interface, with the layer of eq. (1), h = eta V0/sigma_0\n"
            "                      (friction boundary only)\n"
            "  --quiet             no summary lines\n"
            "At least one file must be asked for. Each file is written beside its path and\n"
            "renamed into place when complete, so a file at PATH is never half written.\n",
            mca_picture_have_png ? "" : "\n                      (not in this build: it lacks cairo; use --svg)");
}

static int usage_error(const char *text, const char *arg)
{
    fprintf(stderr, "quasifluid snapshot: %s '%s' (see quasifluid snapshot --help)\n", text, arg);
    return CLI_EXIT_USAGE;
}

int cmd_snapshot(int argc, char **argv)
{
    output outputs[] = {
        {"--xyz", "extended XYZ", mca_snapshot_save_xyz, NULL},
        {"--vtk", "legacy VTK polydata", mca_snapshot_save_vtk, NULL},
        {"--png", "picture of the domain", mca_picture_png, NULL},
        {"--svg", "picture of the domain", mca_picture_svg, NULL},
        {"--profile-svg", "velocity against depth", mca_picture_profile_svg, NULL},
    };
    const size_t count = sizeof outputs / sizeof *outputs;
    const char *checkpoint = NULL;
    int quiet = 0, wanted = 0;
    for (int a = 1; a < argc; a++) {
        const char *arg = argv[a];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            usage(stdout);
            return CLI_EXIT_OK;
        }
    }
    for (int a = 1; a < argc; a++) {
        const char *arg = argv[a];
        if (strcmp(arg, "--quiet") == 0) {
            quiet = 1;
            continue;
        }
        if (strncmp(arg, "--", 2) != 0) {
            if (checkpoint != NULL)
                return usage_error("a second checkpoint", arg);
            checkpoint = arg;
            continue;
        }
        size_t k = 0, len = strcspn(arg, "=");
        while (k < count && (strlen(outputs[k].flag) != len || strncmp(arg, outputs[k].flag, len)))
            k++;
        if (k == count)
            return usage_error("unknown option", arg);
        if (arg[len] != '=' || arg[len + 1] == '\0') {
            fprintf(stderr, "quasifluid snapshot: '%s' needs a PATH (%s=PATH)\n", outputs[k].flag,
                    outputs[k].flag);
            return CLI_EXIT_USAGE;
        }
        if (outputs[k].write == mca_picture_png && !mca_picture_have_png) {
            fprintf(stderr,
                    "quasifluid snapshot: --png: this quasifluid was built without cairo and "
                    "writes no PNG; --svg=PATH writes the same picture as SVG\n");
            return CLI_EXIT_USAGE;
        }
        outputs[k].path = arg + len + 1;
        wanted = 1;
    }
    if (checkpoint == NULL) {
        fprintf(stderr, "quasifluid snapshot: no CHECKPOINT given (see quasifluid snapshot "
                        "--help)\n");
        return CLI_EXIT_USAGE;
    }
    if (!wanted) {
        fprintf(stderr, "quasifluid snapshot: nothing to write: give at least one of --xyz, "
                        "--vtk, --png, --svg, --profile-svg with =PATH\n");
        return CLI_EXIT_USAGE;
    }
    qf_mca *mca = NULL;
    char message[QF_ERROR_MESSAGE_SIZE + 4096] = "";
    if (qf_mca_load_file(checkpoint, &mca, message, sizeof message) != QF_OK) {
        fprintf(stderr, "quasifluid snapshot: cannot load '%s': %s\n", checkpoint, message);
        return CLI_EXIT_RUNTIME;
    }
    int status = CLI_EXIT_OK;
    for (size_t k = 0; k < count && status == CLI_EXIT_OK; k++) {
        if (outputs[k].path == NULL)
            continue;
        if (outputs[k].write(mca, outputs[k].path, message, sizeof message) != 0) {
            /* the message names the file, or is about the domain: then the file is named here */
            if (strstr(message, outputs[k].path) != NULL)
                fprintf(stderr, "quasifluid snapshot: %s\n", message);
            else
                fprintf(stderr, "quasifluid snapshot: cannot write '%s' from '%s': %s\n",
                        outputs[k].path, checkpoint, message);
            status = CLI_EXIT_RUNTIME;
        } else if (!quiet) {
            printf("wrote %s (%s)\n", outputs[k].path, outputs[k].what);
        }
    }
    qf_mca_destroy(mca);
    return status;
}
