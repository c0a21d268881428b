/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoints as files and as new handles: the atomic write (a crash leaves the old file or
 * the new one, never part of one), reading a file whole, and load and clone over a model's
 * create, restore and completion. */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/checkpoint.h"
#include "core/message.h"

static qf_status io_error(char *msg, size_t msg_size, const char *what, const char *path,
                          int err)
{
    return qf_message_set(msg, msg_size, QF_ERR_IO, "checkpoint file '%.200s': %s: %s", path,
                          what, strerror(err));
}

static int write_whole(int fd, const unsigned char *p, size_t size)
{
    while (size > 0) {
        ssize_t n = write(fd, p, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return -1;
        p += n;
        size -= (size_t)n;
    }
    return 0;
}

/* The directory of path ("." when it has none), for its fsync after the rename. */
static void directory_of(const char *path, char *dir, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (slash == NULL)
        snprintf(dir, size, ".");
    else if (slash == path)
        snprintf(dir, size, "/");
    else
        snprintf(dir, size, "%.*s", (int)(slash - path), path);
}

qf_status qf_ckpt_write_file(const char *path, const void *data, size_t size, char *msg,
                             size_t msg_size)
{
    size_t len = strlen(path);
    char *tmp = malloc(len + 8);
    if (tmp == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for a file name");
    /* same directory, so that the rename cannot cross file systems */
    snprintf(tmp, len + 8, "%s.XXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        qf_status st = io_error(msg, msg_size, "cannot create a temporary file beside it", path,
                                errno);
        free(tmp);
        return st;
    }
    const char *failed = NULL;
    if (fchmod(fd, S_IRUSR | S_IWUSR | S_IRGRP | S_IROTH) != 0)
        failed = "cannot set the temporary file's mode";
    else if (write_whole(fd, data, size) != 0)
        failed = "cannot write the temporary file";
    else if (fsync(fd) != 0)
        failed = "cannot flush the temporary file to disk";
    int err = errno;
    if (close(fd) != 0 && failed == NULL) {
        failed = "cannot close the temporary file";
        err = errno;
    }
    if (failed == NULL && rename(tmp, path) != 0) {
        failed = "cannot rename the temporary file over it";
        err = errno;
    }
    if (failed != NULL) {
        unlink(tmp);
        free(tmp);
        return io_error(msg, msg_size, failed, path, err);
    }
    free(tmp);
    /* the rename is durable once the directory is on disk */
    char dir[4096];
    directory_of(path, dir, sizeof dir);
    int dfd = open(dir, O_RDONLY);
    if (dfd >= 0) {
        int synced = fsync(dfd);
        err = errno;
        close(dfd);
        if (synced != 0 && err != EINVAL)
            return io_error(msg, msg_size, "cannot flush its directory to disk", path, err);
    }
    return QF_OK;
}

qf_status qf_ckpt_read_file(const char *path, void **data, size_t *size, char *msg,
                            size_t msg_size)
{
    *data = NULL;
    *size = 0;
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return io_error(msg, msg_size, "cannot open it", path, errno);
    struct stat sb;
    if (fstat(fileno(f), &sb) != 0 || !S_ISREG(sb.st_mode)) {
        int err = fstat(fileno(f), &sb) != 0 ? errno : EINVAL;
        fclose(f);
        return io_error(msg, msg_size, "not a regular file", path, err);
    }
    size_t n = (size_t)sb.st_size;
    unsigned char *buf = malloc(n ? n : 1);
    if (buf == NULL) {
        fclose(f);
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for checkpoint file '%.200s' (%zu bytes)", path, n);
    }
    size_t got = fread(buf, 1, n, f);
    int err = errno;
    int failed = ferror(f);
    fclose(f);
    if (failed || got != n) {
        free(buf);
        return io_error(msg, msg_size, "cannot read it whole", path, failed ? err : EIO);
    }
    *data = buf;
    *size = n;
    return QF_OK;
}

qf_status qf_ckpt_load(const qf_ckpt_model *m, const void *data, size_t size, void **handle,
                       char *msg, size_t msg_size)
{
    *handle = NULL;
    qf_ckpt_reader *r = malloc(sizeof *r);
    void *cfg = malloc(m->params->config_size);
    void *h = NULL;
    qf_status status = r && cfg ? QF_OK
                                : qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                                                 "out of memory for reading a %s checkpoint",
                                                 m->model);
    if (status == QF_OK)
        status = qf_ckpt_open(r, m, data, size, cfg, msg, msg_size);
    if (status == QF_OK && m->state_bytes && m->state_bytes(cfg) > (double)size)
        status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                "%s checkpoint refused: its config's state takes at least %.0f "
                                "bytes, the checkpoint has %zu",
                                m->model, m->state_bytes(cfg), size);
    if (status == QF_OK) {
        char why[QF_ERROR_MESSAGE_SIZE] = "";
        status = m->create(cfg, &h, why, sizeof why);
        /* a config that passed the checksum but that the model refuses */
        if (status == QF_ERR_OUT_OF_MEMORY)
            qf_message_copy(msg, msg_size, why);
        else if (status != QF_OK)
            status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                    "%s checkpoint refused: its config: %s", m->model, why);
    }
    if (status == QF_OK)
        status = qf_ckpt_restore(r, h, msg, msg_size);
    if (status == QF_OK && m->restored)
        status = m->restored(h, msg, msg_size);
    if (status != QF_OK && h != NULL)
        m->destroy(h);
    else
        *handle = h;
    free(r);
    free(cfg);
    return status;
}

/* The checkpoint of handle in a new buffer (free() it). */
static qf_status save_new(const qf_ckpt_model *m, const void *cfg, void *handle, void **buf,
                          size_t *size, char *msg, size_t msg_size)
{
    qf_ckpt_save(m, cfg, handle, NULL, 0, size, msg, msg_size);
    *buf = malloc(*size);
    if (*buf == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for a %s checkpoint (%zu bytes)", m->model, *size);
    return qf_ckpt_save(m, cfg, handle, *buf, *size, size, msg, msg_size);
}

qf_status qf_ckpt_clone(const qf_ckpt_model *m, const void *cfg, void *handle, void **clone,
                        char *msg, size_t msg_size)
{
    *clone = NULL;
    void *buf = NULL;
    size_t size = 0;
    qf_status status = save_new(m, cfg, handle, &buf, &size, msg, msg_size);
    if (status == QF_OK)
        status = qf_ckpt_load(m, buf, size, clone, msg, msg_size);
    free(buf);
    return status;
}

qf_status qf_ckpt_save_file(const qf_ckpt_model *m, const void *cfg, void *handle,
                            const char *path, char *msg, size_t msg_size)
{
    void *buf = NULL;
    size_t size = 0;
    qf_status status = save_new(m, cfg, handle, &buf, &size, msg, msg_size);
    if (status == QF_OK)
        status = qf_ckpt_write_file(path, buf, size, msg, msg_size);
    free(buf);
    return status;
}

qf_status qf_ckpt_load_file(const qf_ckpt_model *m, const char *path, void **handle,
                            char *msg, size_t msg_size)
{
    void *data;
    size_t size;
    *handle = NULL;
    qf_status status = qf_ckpt_read_file(path, &data, &size, msg, msg_size);
    if (status != QF_OK)
        return status;
    status = qf_ckpt_load(m, data, size, handle, msg, msg_size);
    free(data);
    return status;
}
