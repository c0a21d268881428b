/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The file names of a series of snapshots: the pattern's run of '#' becomes the step number. */
#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "mca_snapshot.h"

int mca_snapshot_path(const char *pattern, uint64_t step, char *path, size_t path_size,
                      char *message, size_t size)
{
    const char *run = pattern ? strchr(pattern, '#') : NULL;
    if (run == NULL) {
        snprintf(message, size, "the snapshot pattern '%s' has no '#' for the step number",
                 pattern ? pattern : "");
        return 1;
    }
    size_t width = strspn(run, "#");
    if (strchr(run + width, '#') != NULL) {
        snprintf(message, size,
                 "the snapshot pattern '%s' has two runs of '#': give the step number one",
                 pattern);
        return 1;
    }
    int n = snprintf(path, path_size, "%.*s%0*" PRIu64 "%s", (int)(run - pattern), pattern,
                     (int)width, step, run + width);
    if (n < 0 || (size_t)n >= path_size) {
        snprintf(message, size, "the snapshot name from '%s' at step %" PRIu64
                 " is longer than %zu characters", pattern, step, path_size - 1);
        return 1;
    }
    return 0;
}
