/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * An output file that is either complete or not there: the text goes to a temporary file
 * beside the target (PATH.part), every write is checked, and only a file whose every write,
 * flush and close succeeded is renamed over PATH. On any failure the temporary file is
 * removed and the message names the path and the reason. Used by the MCA snapshot writers and
 * pictures, so that a viewer watching a directory never reads half a snapshot.
 */
#ifndef QF_CLI_MCA_SNAPSHOT_FILE_H
#define QF_CLI_MCA_SNAPSHOT_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct mca_out {
    FILE *f;            /**< where the text goes (the temporary file, or the caller's FILE) */
    const char *name;   /**< the path (or the caller's name for its FILE), for messages */
    char part[4096];    /**< the temporary file's path ("" when writing to a caller's FILE) */
    int error;          /**< errno of the first failed write (0: none so far) */
    int failed;         /**< a write failed */
} mca_out;

/** Starts `out` on the temporary file beside `path`. 0, or 1 with the reason in `message`. */
int mca_out_open(mca_out *out, const char *path, char *message, size_t size);
/** Starts `out` on a stream the caller owns (not closed here); `name` is for messages. */
void mca_out_attach(mca_out *out, FILE *f, const char *name);
/** printf to the output; a failure is remembered and reported by mca_out_finish. */
void mca_out_printf(mca_out *out, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/**
 * Ends the output: flushes (and for a path closes and renames over the target) when every
 * write succeeded, else removes the temporary file. 0, or 1 with "writing 'PATH' failed: ..."
 * in `message`.
 */
int mca_out_finish(mca_out *out, char *message, size_t size);

/** For files another writer makes (cairo's PNG, the SVG plot): PATH.part into `part`.
 *  0, or 1 with "the path is too long" in `message`. */
int mca_part_path(const char *path, char *part, size_t part_size, char *message, size_t size);
/** Renames the complete `part` over `path`: 0, or 1 with the reason (`part` removed). */
int mca_part_commit(const char *part, const char *path, char *message, size_t size);

#endif
