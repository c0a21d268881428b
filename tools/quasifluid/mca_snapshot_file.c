/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The all-or-nothing output file of the MCA snapshots: PATH.part, checked writes, rename. */
#include "mca_snapshot_file.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int mca_part_path(const char *path, char *part, size_t part_size, char *message, size_t size)
{
    int n = snprintf(part, part_size, "%s.part", path);
    if (n < 0 || (size_t)n >= part_size) {
        snprintf(message, size, "cannot write '%s': the path is too long", path);
        return 1;
    }
    return 0;
}

int mca_part_commit(const char *part, const char *path, char *message, size_t size)
{
    if (rename(part, path) != 0) {
        snprintf(message, size, "writing '%s' failed: %s", path, strerror(errno));
        remove(part);
        return 1;
    }
    return 0;
}

int mca_out_open(mca_out *out, const char *path, char *message, size_t size)
{
    memset(out, 0, sizeof *out);
    out->name = path;
    if (path == NULL || path[0] == '\0') {
        snprintf(message, size, "an empty path");
        return 1;
    }
    if (mca_part_path(path, out->part, sizeof out->part, message, size) != 0)
        return 1;
    out->f = fopen(out->part, "w");
    if (out->f == NULL) {
        snprintf(message, size, "cannot write '%s': %s", path, strerror(errno));
        return 1;
    }
    return 0;
}

void mca_out_attach(mca_out *out, FILE *f, const char *name)
{
    memset(out, 0, sizeof *out);
    out->f = f;
    out->name = name ? name : "the output stream";
}

void mca_out_printf(mca_out *out, const char *format, ...)
{
    if (out->failed)
        return; /* the first failure is the one reported; nothing after it counts */
    va_list ap;
    va_start(ap, format);
    errno = 0;
    int n = vfprintf(out->f, format, ap);
    va_end(ap);
    if (n < 0) {
        out->failed = 1;
        out->error = errno;
    }
}

static void remove_part(mca_out *out)
{
    if (out->part[0] != '\0')
        remove(out->part);
}

int mca_out_finish(mca_out *out, char *message, size_t size)
{
    int failed = out->failed, error = out->error;
    errno = 0;
    if (!failed && (fflush(out->f) != 0 || ferror(out->f))) {
        failed = 1;
        error = errno;
    }
    if (out->part[0] != '\0') {
        errno = 0;
        if (fclose(out->f) != 0 && !failed) {
            failed = 1;
            error = errno;
        }
        out->f = NULL;
        if (failed)
            remove_part(out);
        else if (mca_part_commit(out->part, out->name, message, size) != 0)
            return 1;
    }
    if (failed) {
        snprintf(message, size, "writing '%s' failed: %s", out->name,
                 error ? strerror(error) : "write error");
        return 1;
    }
    return 0;
}
