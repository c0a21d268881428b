/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The checkpoint format shared by every model (docs/checkpoint.md): a header (magic, format
 * version, total size), then named, typed, length-prefixed records (the library version, the
 * model, the config as `name = value` lines from the model's parameter table, then each state
 * array), then a CRC-32 of everything before it. Little-endian throughout.
 *
 * A model describes its state once, as a table of fields (name, type, where the values live
 * in the handle); qf_ckpt_save writes the table, qf_ckpt_open checks a file and reads its
 * config, qf_ckpt_restore fills a handle created from that config. Adding a state array to a
 * model is adding a row.
 */
#ifndef QF_CORE_CHECKPOINT_H
#define QF_CORE_CHECKPOINT_H

#include <stddef.h>
#include <stdint.h>

#include "core/handle.h"
#include "core/message.h"
#include "core/params.h"
#include "quasifluid/qf_common.h"

/* The format version this library writes and the newest it reads. */
#define QF_CKPT_FORMAT_VERSION 1u

/* Element types of a state record: how it is stored in the file (8-byte little-endian numbers
 * or raw bytes) and, for SIZE and I32, what it is in memory. */
typedef enum qf_ckpt_type {
    QF_CKPT_TEXT = 1, /* UTF-8 text (library, model, config) */
    QF_CKPT_F64 = 2,  /* double: IEEE 754 binary64 */
    QF_CKPT_U64 = 3,  /* uint64_t */
    QF_CKPT_SIZE = 4, /* size_t in memory, uint64 in the file */
    QF_CKPT_I32 = 5,  /* int in memory (flags, choices), int64 in the file */
    QF_CKPT_BYTES = 6 /* opaque bytes in the layout of the library that wrote them */
} qf_ckpt_type;

/* Where a field's values are: `count` elements at `data`. */
typedef struct qf_ckpt_span {
    void *data;
    size_t count;
} qf_ckpt_span;

typedef qf_ckpt_span (*qf_ckpt_locate_fn)(void *handle);

static inline qf_ckpt_span qf_ckpt_span_of(void *data, size_t count)
{
    qf_ckpt_span s = {data, count};
    return s;
}

/* Defines `static qf_ckpt_span fn(void *h)`, a locate function: with `type *var` the handle h
 * points at, the array `data` of `count` elements (expressions that may use var). */
#define QF_CKPT_SPAN_FN(fn, type, var, data, count)                                           \
    static qf_ckpt_span fn(void *h)                                                            \
    {                                                                                          \
        type *var = h;                                                                         \
        return qf_ckpt_span_of((data), (count));                                               \
    }

/* One state field. With `locate` NULL the field is `count` elements stored in the handle
 * struct at `offset` (a scalar or a fixed array member); otherwise `locate` gives them (an
 * allocated array). The count in a file must match, unless the field has `resize`: an array
 * whose length is state (the last run's results), which the load sets first (QF_OK, or
 * QF_ERR_FORMAT when the handle cannot hold that many). */
typedef struct qf_ckpt_field {
    const char *name;
    qf_ckpt_type type;
    size_t offset;
    size_t count;
    qf_ckpt_locate_fn locate;
    qf_status (*resize)(void *handle, size_t count);
} qf_ckpt_field;

/* A member of the handle struct `type`, and `count` consecutive ones from `member`. */
#define QF_CKPT_MEMBER(name, ckpt_type, type, member)                                         \
    {name, ckpt_type, offsetof(type, member), 1, NULL, NULL}
#define QF_CKPT_MEMBERS(name, ckpt_type, type, member, count)                                 \
    {name, ckpt_type, offsetof(type, member), count, NULL, NULL}
/* An array the handle keeps elsewhere, found by `fn`; one whose length `resize` sets. */
#define QF_CKPT_ARRAY(name, ckpt_type, fn) {name, ckpt_type, 0, 0, fn, NULL}
#define QF_CKPT_RESIZABLE(name, ckpt_type, fn, resize) {name, ckpt_type, 0, 0, fn, resize}

/* A model's checkpoint: its name, its parameter table, its state fields and how a handle
 * is made from a config (create, destroy) and completed after its fields are filled
 * (`restored`, NULL when nothing is derived from them). `state_bytes` gives the least
 * number of bytes the state of a config takes in a file: a checkpoint smaller than that is
 * refused before the handle is created, so that a short file cannot make the loader allocate
 * a large model. */
typedef struct qf_ckpt_model {
    const char *model;
    const qf_param_table *params;
    const qf_ckpt_field *fields;
    size_t count;
    qf_status (*create)(const void *cfg, void **handle, char *msg, size_t msg_size);
    void (*destroy)(void *handle);
    qf_status (*restored)(void *handle, char *msg, size_t msg_size);
    double (*state_bytes)(const void *cfg);
    /* After a checkpoint of the handle was written (into a buffer or a file, or for a clone):
     * what the handle drops so that it goes on as a copy loaded from it will (state a loaded
     * copy cannot have, such as GSL's multistep history); NULL for none. */
    void (*saved)(void *handle);
} qf_ckpt_model;

/* Writes the checkpoint of `handle` (config `cfg`, a full-size config of m->params) into
 * buffer (capacity bytes); *size is the size it needs. buffer NULL: only *size.
 * QF_ERR_BUFFER_TOO_SMALL (message) when capacity < *size. */
qf_status qf_ckpt_save(const qf_ckpt_model *m, const void *cfg, void *handle, void *buffer,
                       size_t capacity, size_t *size, char *msg, size_t msg_size);

/* The records of a checked checkpoint (pointers into the caller's data). */
#define QF_CKPT_MAX_RECORDS 256
typedef struct qf_ckpt_record {
    const unsigned char *name;
    size_t name_length;
    qf_ckpt_type type;
    uint64_t count;
    const unsigned char *payload;
} qf_ckpt_record;

typedef struct qf_ckpt_reader {
    const qf_ckpt_model *m;
    qf_ckpt_record records[QF_CKPT_MAX_RECORDS];
    size_t count;
} qf_ckpt_reader;

/* Checks `size` bytes at data as a checkpoint of model m (magic, version, size, checksum,
 * record structure, model) and reads its config into cfg (a full-size config of m->params,
 * initialised here). QF_ERR_FORMAT with a message saying what is wrong. */
qf_status qf_ckpt_open(qf_ckpt_reader *r, const qf_ckpt_model *m, const void *data,
                       size_t size, void *cfg, char *msg, size_t msg_size);

/* Fills the fields of `handle` (created from the config qf_ckpt_open read) from the records:
 * QF_ERR_FORMAT when a field is missing, of another type or length, or a record is not one
 * of the model's fields. */
qf_status qf_ckpt_restore(const qf_ckpt_reader *r, void *handle, char *msg, size_t msg_size);

/* 1 when the n values at p are all finite: the check of a restored state (a file that passed
 * the checksum may still hold a state no run can go on from). */
int qf_ckpt_all_finite(const double *p, size_t n);

/* A new handle from a checkpoint in memory: qf_ckpt_open, m->create, qf_ckpt_restore,
 * m->restored. Nothing is created on failure. */
qf_status qf_ckpt_load(const qf_ckpt_model *m, const void *data, size_t size, void **handle,
                       char *msg, size_t msg_size);

/* A new handle with the state of `handle` (config cfg): its checkpoint, loaded. */
qf_status qf_ckpt_clone(const qf_ckpt_model *m, const void *cfg, void *handle, void **clone,
                        char *msg, size_t msg_size);

/* The checkpoint of `handle` written to path (qf_ckpt_write_file), and a new handle from a
 * checkpoint file. */
qf_status qf_ckpt_save_file(const qf_ckpt_model *m, const void *cfg, void *handle,
                            const char *path, char *msg, size_t msg_size);
qf_status qf_ckpt_load_file(const qf_ckpt_model *m, const char *path, void **handle,
                            char *msg, size_t msg_size);

/* Writes size bytes to path atomically: a temporary file in the same directory, flushed to
 * disk, renamed over path, the directory flushed. QF_ERR_IO (message naming the path and the
 * system's reason); path is untouched on failure. */
qf_status qf_ckpt_write_file(const char *path, const void *data, size_t size, char *msg,
                             size_t msg_size);

/* Reads a whole file into a new buffer (free() it): QF_ERR_IO or QF_ERR_OUT_OF_MEMORY. */
qf_status qf_ckpt_read_file(const char *path, void **data, size_t *size, char *msg,
                            size_t msg_size);

/* Defines qf_<model>_ckpt_create and _destroy, the model's create and destroy over void *
 * handles, for its qf_ckpt_model. */
#define QF_DEFINE_CHECKPOINT_HANDLE_OPS(model)                                                 \
    static qf_status qf_##model##_ckpt_create(const void *cfg, void **handle, char *msg,      \
                                              size_t msg_size)                                 \
    {                                                                                          \
        qf_##model *h = NULL;                                                                  \
        qf_status status = qf_##model##_create(cfg, &h, msg, msg_size);                        \
        *handle = h;                                                                           \
        return status;                                                                         \
    }                                                                                          \
    static void qf_##model##_ckpt_destroy(void *handle) { qf_##model##_destroy(handle); }

/*
 * Defines a model's public checkpoint functions over its qf_ckpt_model `ckpt`: save (size
 * query, buffer), save_file, load, load_file and clone. The handle struct has the effective
 * config in `cfg` and the handle core in `core`.
 */
#define QF_DEFINE_CHECKPOINT_FUNCTIONS(model, ckpt)                                            \
    qf_status qf_##model##_save(qf_##model *h, void *buffer, size_t capacity, size_t *size)   \
    {                                                                                          \
        if (h == NULL || size == NULL)                                                         \
            return QF_ERR_NULL_ARGUMENT;                                                       \
        qf_status status = qf_handle_idle(&h->core, "qf_" #model "_save");                     \
        if (status == QF_OK)                                                                   \
            status = qf_ckpt_save(&(ckpt), &h->cfg, h, buffer, capacity, size,                 \
                                  h->core.last_error, sizeof h->core.last_error);              \
        if (status == QF_OK && buffer != NULL && (ckpt).saved)                                 \
            (ckpt).saved(h);                                                                   \
        return status;                                                                         \
    }                                                                                          \
    qf_status qf_##model##_save_file(qf_##model *h, const char *path)                         \
    {                                                                                          \
        if (h == NULL || path == NULL)                                                         \
            return QF_ERR_NULL_ARGUMENT;                                                       \
        qf_status status = qf_handle_idle(&h->core, "qf_" #model "_save_file");                \
        if (status == QF_OK)                                                                   \
            status = qf_ckpt_save_file(&(ckpt), &h->cfg, h, path, h->core.last_error,          \
                                       sizeof h->core.last_error);                             \
        if (status == QF_OK && (ckpt).saved)                                                   \
            (ckpt).saved(h);                                                                   \
        return status;                                                                         \
    }                                                                                          \
    qf_status qf_##model##_load(const void *data, size_t size, qf_##model **out, char *msg,   \
                                size_t msg_size)                                               \
    {                                                                                          \
        if (out == NULL)                                                                       \
            return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,                         \
                                  "qf_" #model "_load: the handle pointer is NULL");           \
        void *h = NULL;                                                                        \
        qf_status status = qf_ckpt_load(&(ckpt), data, size, &h, msg, msg_size);               \
        *out = h;                                                                              \
        return status;                                                                         \
    }                                                                                          \
    qf_status qf_##model##_load_file(const char *path, qf_##model **out, char *msg,           \
                                     size_t msg_size)                                          \
    {                                                                                          \
        if (out == NULL || path == NULL)                                                       \
            return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,                         \
                                  "qf_" #model "_load_file: the handle pointer or path is "    \
                                  "NULL");                                                     \
        void *h = NULL;                                                                        \
        qf_status status = qf_ckpt_load_file(&(ckpt), path, &h, msg, msg_size);                \
        *out = h;                                                                              \
        return status;                                                                         \
    }                                                                                          \
    qf_status qf_##model##_clone(qf_##model *h, qf_##model **out, char *msg, size_t msg_size) \
    {                                                                                          \
        if (h == NULL || out == NULL)                                                          \
            return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,                         \
                                  "qf_" #model "_clone: the handle or the clone pointer is "   \
                                  "NULL");                                                     \
        *out = NULL;                                                                           \
        qf_status status = qf_handle_idle(&h->core, "qf_" #model "_clone");                    \
        if (status != QF_OK) {                                                                 \
            qf_message_copy(msg, msg_size, h->core.last_error);                                \
            return status;                                                                     \
        }                                                                                      \
        void *copy = NULL;                                                                     \
        status = qf_ckpt_clone(&(ckpt), &h->cfg, h, &copy, msg, msg_size);                     \
        if (status == QF_OK && (ckpt).saved)                                                   \
            (ckpt).saved(h);                                                                   \
        *out = copy;                                                                           \
        return status;                                                                         \
    }

#endif
