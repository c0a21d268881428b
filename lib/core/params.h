/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The parameter-table machinery shared by every model: one table per model (name, SI unit,
 * default, bounds, one-line doc, where the field lives in the config struct) drives defaults,
 * validation, set/get by name, text parsing and introspection.
 *
 * Config structs start with `size_t struct_size` (the caller's sizeof) and keep their message
 * buffer (`char last_error[QF_ERROR_MESSAGE_SIZE]`) at a fixed offset; parameter fields are
 * 8 bytes (double for REAL, int64_t for INTEGER and CHOICE).
 */
#ifndef QF_CORE_PARAMS_H
#define QF_CORE_PARAMS_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "quasifluid/qf_common.h"

/** One parameter: the public row plus where the value is stored. */
typedef struct qf_param_def {
    const char *name;
    const char *unit;
    const char *doc;
    int kind;  /* qf_param_kind */
    int flags; /* qf_param_flags */
    double default_value;
    double lower;
    double upper;
    const char *choices; /* "a|b|c" for QF_PARAM_CHOICE */
    size_t offset;       /* of the 8-byte field in the config struct */
} qf_param_def;

/** A model's table and the shape of its config struct. */
typedef struct qf_param_table {
    const char *model; /* "chain", used in messages */
    const qf_param_def *defs;
    size_t count;
    size_t config_size;  /* sizeof the library's config struct */
    size_t min_size;     /* smallest struct_size accepted (the first release's struct) */
    size_t error_offset; /* offset of last_error */
} qf_param_table;

/** pi (M_PI is not ISO C). */
#define QF_PI 3.14159265358979323846

/** Bounds shorthand for table rows. */
#define QF_INF HUGE_VAL
#define QF_GE (QF_PARAM_LOWER_INCLUSIVE)
#define QF_GT 0
#define QF_GE_LE (QF_PARAM_LOWER_INCLUSIVE | QF_PARAM_UPPER_INCLUSIVE)

qf_status qf_params_init(const qf_param_table *t, void *cfg, size_t size);
/** Copies a caller's (possibly older, smaller) config into a full-size one with defaults. */
qf_status qf_params_load(const qf_param_table *t, const void *cfg, void *full, char *msg,
                         size_t msg_size);
qf_status qf_params_info(const qf_param_table *t, size_t index, qf_param_info *info);
qf_status qf_params_find(const qf_param_table *t, const char *name, size_t *index);
qf_status qf_params_set(const qf_param_table *t, void *cfg, const char *name, double value);
qf_status qf_params_get(const qf_param_table *t, const void *cfg, const char *name,
                        double *value);
qf_status qf_params_set_string(const qf_param_table *t, void *cfg, const char *name,
                               const char *value);
qf_status qf_params_get_string(const qf_param_table *t, const void *cfg, const char *name,
                               char *buffer, size_t size);
/** Checks every field of a full-size config; the message goes to msg. */
qf_status qf_params_check_all(const qf_param_table *t, const void *cfg, char *msg,
                              size_t msg_size);
/** The config's message buffer (NULL if the struct is too small to hold one). */
char *qf_params_error_buffer(const qf_param_table *t, void *cfg);
const char *qf_params_last_error(const qf_param_table *t, const void *cfg);

/**
 * Copies a handle's full-size effective config into a caller's (possibly older, smaller) one,
 * keeping the caller's struct_size and clearing its message buffer.
 */
qf_status qf_params_copy_out(const qf_param_table *t, const void *full, void *cfg);

/** Reads the field of row `d` as a double. */
double qf_params_read(const qf_param_def *d, const void *cfg);

/*
 * Defines a model's public config functions as thin wrappers over its table `table`:
 * config_init_sized, config_size, param_count, param_info, param_find, config_set/get,
 * config_set_string/get_string and config_last_error. config_validate stays with the model,
 * which knows its combinations.
 */
#define QF_DEFINE_CONFIG_FUNCTIONS(model, table)                                               \
    qf_status qf_##model##_config_init_sized(qf_##model##_config *cfg, size_t size)           \
    {                                                                                          \
        return qf_params_init(&(table), cfg, size);                                            \
    }                                                                                          \
    size_t qf_##model##_config_size(void) { return sizeof(qf_##model##_config); }             \
    size_t qf_##model##_param_count(void) { return (table).count; }                            \
    qf_status qf_##model##_param_info(size_t index, qf_param_info *info)                      \
    {                                                                                          \
        return qf_params_info(&(table), index, info);                                          \
    }                                                                                          \
    qf_status qf_##model##_param_find(const char *name, size_t *index)                        \
    {                                                                                          \
        return qf_params_find(&(table), name, index);                                          \
    }                                                                                          \
    qf_status qf_##model##_config_set(qf_##model##_config *cfg, const char *name, double value) \
    {                                                                                          \
        return qf_params_set(&(table), cfg, name, value);                                      \
    }                                                                                          \
    qf_status qf_##model##_config_get(const qf_##model##_config *cfg, const char *name,       \
                                      double *value)                                           \
    {                                                                                          \
        return qf_params_get(&(table), cfg, name, value);                                      \
    }                                                                                          \
    qf_status qf_##model##_config_set_string(qf_##model##_config *cfg, const char *name,      \
                                             const char *value)                                \
    {                                                                                          \
        return qf_params_set_string(&(table), cfg, name, value);                               \
    }                                                                                          \
    qf_status qf_##model##_config_get_string(const qf_##model##_config *cfg, const char *name, \
                                             char *buffer, size_t size)                        \
    {                                                                                          \
        return qf_params_get_string(&(table), cfg, name, buffer, size);                        \
    }                                                                                          \
    const char *qf_##model##_config_last_error(const qf_##model##_config *cfg)                \
    {                                                                                          \
        return cfg ? qf_params_last_error(&(table), cfg) : "";                                 \
    }

#endif
