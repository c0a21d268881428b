/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "params.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "message.h"

/* Integers travel as doubles: beyond 2^53 they would not be exact. */
#define QF_MAX_EXACT_INTEGER 9007199254740992.0

static size_t struct_size_of(const void *cfg)
{
    size_t size;
    memcpy(&size, cfg, sizeof size);
    return size;
}

static int field_present(const qf_param_def *d, size_t size)
{
    return d->offset + 8 <= size;
}

double qf_params_read(const qf_param_def *d, const void *cfg)
{
    const char *base = cfg;
    if (d->kind == QF_PARAM_REAL) {
        double v;
        memcpy(&v, base + d->offset, sizeof v);
        return v;
    }
    int64_t i;
    memcpy(&i, base + d->offset, sizeof i);
    return (double)i;
}

static void store(const qf_param_def *d, void *cfg, double value)
{
    char *base = cfg;
    if (d->kind == QF_PARAM_REAL) {
        memcpy(base + d->offset, &value, sizeof value);
    } else {
        int64_t i = (int64_t)value;
        memcpy(base + d->offset, &i, sizeof i);
    }
}

static size_t choice_count(const char *choices)
{
    size_t n = 1;
    for (const char *p = choices; *p; p++)
        n += (*p == '|');
    return n;
}

/* Finds `name` among "a|b|c"; returns its index or -1. */
static long choice_index(const char *choices, const char *name)
{
    size_t len = strlen(name);
    long index = 0;
    const char *p = choices;
    while (*p) {
        const char *end = strchr(p, '|');
        size_t n = end ? (size_t)(end - p) : strlen(p);
        if (n == len && strncmp(p, name, n) == 0)
            return index;
        index++;
        if (!end)
            break;
        p = end + 1;
    }
    return -1;
}

/* Copies choice number `index` of "a|b|c" into buffer; a name that does not fit is an error,
 * as for numbers, rather than a silently truncated (and then unparseable) name. */
static qf_status choice_name(const char *choices, long index, char *buffer, size_t size)
{
    const char *p = choices;
    for (long i = 0; i < index && p; i++) {
        p = strchr(p, '|');
        if (p)
            p++;
    }
    if (!p || index < 0) {
        qf_message_copy(buffer, size, "?");
        return QF_ERR_OUT_OF_RANGE;
    }
    const char *end = strchr(p, '|');
    size_t n = end ? (size_t)(end - p) : strlen(p);
    qf_status status = QF_OK;
    if (n >= size) {
        n = size - 1;
        status = QF_ERR_BUFFER_TOO_SMALL;
    }
    memcpy(buffer, p, n);
    buffer[n] = '\0';
    return status;
}

char *qf_params_error_buffer(const qf_param_table *t, void *cfg)
{
    if (cfg == NULL || struct_size_of(cfg) < t->error_offset + QF_ERROR_MESSAGE_SIZE)
        return NULL;
    return (char *)cfg + t->error_offset;
}

const char *qf_params_last_error(const qf_param_table *t, const void *cfg)
{
    const char *buffer = qf_params_error_buffer(t, (void *)cfg);
    return buffer ? buffer : "";
}

static qf_status fail(const qf_param_table *t, void *cfg, qf_status status, const char *text)
{
    qf_message_copy(qf_params_error_buffer(t, cfg), QF_ERROR_MESSAGE_SIZE, text);
    return status;
}

static qf_status check_size(const qf_param_table *t, const void *cfg, char *msg, size_t n)
{
    size_t size = struct_size_of(cfg);
    if (size < t->min_size || size > t->config_size)
        return qf_message_set(msg, n, QF_ERR_ABI_MISMATCH,
                              "%s config struct_size = %zu is not supported by this library "
                              "(accepts %zu to %zu bytes); was the config initialised with "
                              "qf_%s_config_init()?",
                              t->model, size, t->min_size, t->config_size, t->model);
    return QF_OK;
}

qf_status qf_params_init(const qf_param_table *t, void *cfg, size_t size)
{
    if (cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    if (size < t->min_size || size > t->config_size)
        return QF_ERR_ABI_MISMATCH;
    memset(cfg, 0, size);
    memcpy(cfg, &size, sizeof size);
    for (size_t i = 0; i < t->count; i++)
        if (field_present(&t->defs[i], size))
            store(&t->defs[i], cfg, t->defs[i].default_value);
    return QF_OK;
}

qf_status qf_params_load(const qf_param_table *t, const void *cfg, void *full, char *msg,
                         size_t msg_size)
{
    if (cfg == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT, "%s config is NULL",
                              t->model);
    qf_status status = check_size(t, cfg, msg, msg_size);
    if (status != QF_OK)
        return status;
    qf_params_init(t, full, t->config_size);
    size_t size = struct_size_of(cfg);
    memcpy((char *)full + sizeof size, (const char *)cfg + sizeof size, size - sizeof size);
    return QF_OK;
}

qf_status qf_params_copy_out(const qf_param_table *t, const void *full, void *cfg)
{
    size_t size = struct_size_of(cfg);
    if (size < t->min_size || size > t->config_size)
        return QF_ERR_ABI_MISMATCH;
    memcpy(cfg, full, size);
    memcpy(cfg, &size, sizeof size);
    char *msg = qf_params_error_buffer(t, cfg);
    if (msg)
        msg[0] = '\0'; /* a fresh config: no stale message */
    return QF_OK;
}

qf_status qf_params_info(const qf_param_table *t, size_t index, qf_param_info *info)
{
    if (info == NULL)
        return QF_ERR_NULL_ARGUMENT;
    if (index >= t->count)
        return QF_ERR_OUT_OF_RANGE;
    if (info->struct_size < sizeof(qf_param_info))
        return QF_ERR_ABI_MISMATCH;
    const qf_param_def *d = &t->defs[index];
    info->name = d->name;
    info->unit = d->unit;
    info->doc = d->doc;
    info->kind = d->kind;
    info->flags = d->flags;
    info->default_value = d->default_value;
    info->lower = d->lower;
    info->upper = d->upper;
    info->choices = d->choices;
    return QF_OK;
}

qf_status qf_params_find(const qf_param_table *t, const char *name, size_t *index)
{
    if (name == NULL || index == NULL)
        return QF_ERR_NULL_ARGUMENT;
    for (size_t i = 0; i < t->count; i++)
        if (strcmp(t->defs[i].name, name) == 0) {
            *index = i;
            return QF_OK;
        }
    return QF_ERR_UNKNOWN_PARAMETER;
}

/* Writes `v` so that reading the text back gives exactly `v`, in as few digits as that takes:
 * a message must not say "rtol = 1 is out of range: must be <= 1" for 1 + 2^-52. Integral
 * values of integer rows are written as integers. */
typedef struct number_text {
    char s[40];
} number_text;

static number_text number(const qf_param_def *d, double v)
{
    number_text out;
    if (d->kind != QF_PARAM_REAL && isfinite(v) && v == floor(v) && fabs(v) < 1e18) {
        snprintf(out.s, sizeof out.s, "%.0f", v);
        return out;
    }
    for (int digits = 1; digits <= 17; digits++) {
        snprintf(out.s, sizeof out.s, "%.*g", digits, v);
        if (!isfinite(v) || strtod(out.s, NULL) == v)
            break;
    }
    return out;
}

/* Checks one value against its row; the message names parameter, value and bound. */
static qf_status check_value(const qf_param_table *t, const qf_param_def *d, double v,
                             char *msg, size_t n)
{
    const char *unit = (d->unit && *d->unit && strcmp(d->unit, "1") != 0) ? d->unit : "";
    const char *sep = *unit ? " " : "";
    if (isnan(v) && (d->flags & QF_PARAM_NAN_IS_AUTO))
        return QF_OK;
    if (!isfinite(v))
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "%s parameter '%s' = %g%s%s: must be a finite number%s", t->model,
                              d->name, v, sep, unit,
                              (d->flags & QF_PARAM_NAN_IS_AUTO) ? " (or NaN/auto)" : "");
    if (d->kind == QF_PARAM_CHOICE) {
        size_t count = choice_count(d->choices);
        if (v != floor(v) || v < 0 || v >= (double)count)
            return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                                  "%s parameter '%s' = %s: must be one of %s (or its index 0 "
                                  "to %zu)",
                                  t->model, d->name, number(d, v).s, d->choices, count - 1);
        return QF_OK;
    }
    if (d->kind == QF_PARAM_INTEGER && v != floor(v))
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "%s parameter '%s' = %s: must be an integer", t->model, d->name,
                              number(d, v).s);
    /* The bounds come before the 2^53 limit, so that the message names the row's bound. */
    int lower_ok = (d->flags & QF_PARAM_LOWER_INCLUSIVE) ? v >= d->lower : v > d->lower;
    if (!lower_ok)
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "%s parameter '%s' = %s%s%s is out of range: must be %s %s%s%s",
                              t->model, d->name, number(d, v).s, sep, unit,
                              (d->flags & QF_PARAM_LOWER_INCLUSIVE) ? ">=" : ">",
                              number(d, d->lower).s, sep, unit);
    int upper_ok = (d->flags & QF_PARAM_UPPER_INCLUSIVE) ? v <= d->upper : v < d->upper;
    if (!upper_ok)
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "%s parameter '%s' = %s%s%s is out of range: must be %s %s%s%s",
                              t->model, d->name, number(d, v).s, sep, unit,
                              (d->flags & QF_PARAM_UPPER_INCLUSIVE) ? "<=" : "<",
                              number(d, d->upper).s, sep, unit);
    if (d->kind == QF_PARAM_INTEGER && fabs(v) > QF_MAX_EXACT_INTEGER)
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "%s parameter '%s' = %s: must be an integer of magnitude at most "
                              "2^53 = 9007199254740992",
                              t->model, d->name, number(d, v).s);
    return QF_OK;
}

/* Common entry of set/get: pointer, size and name checks; returns the row or NULL. */
static qf_status lookup(const qf_param_table *t, const void *cfg, const char *name,
                        const qf_param_def **row, char *msg, size_t n)
{
    if (cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = check_size(t, cfg, msg, n);
    if (status != QF_OK)
        return status;
    if (name == NULL)
        return qf_message_set(msg, n, QF_ERR_NULL_ARGUMENT, "%s parameter name is NULL",
                              t->model);
    size_t index;
    if (qf_params_find(t, name, &index) != QF_OK)
        return qf_message_set(msg, n, QF_ERR_UNKNOWN_PARAMETER,
                              "unknown %s parameter '%s' (the table lists %zu names; see "
                              "qf_%s_param_info or `quasifluid %s --help`)",
                              t->model, name, t->count, t->model, t->model);
    if (!field_present(&t->defs[index], struct_size_of(cfg)))
        return qf_message_set(msg, n, QF_ERR_ABI_MISMATCH,
                              "%s parameter '%s' is not in this caller's config struct "
                              "(struct_size = %zu)",
                              t->model, name, struct_size_of(cfg));
    *row = &t->defs[index];
    return QF_OK;
}

qf_status qf_params_set(const qf_param_table *t, void *cfg, const char *name, double value)
{
    char msg[QF_ERROR_MESSAGE_SIZE];
    const qf_param_def *d = NULL;
    qf_status status = lookup(t, cfg, name, &d, msg, sizeof msg);
    if (status == QF_OK)
        status = check_value(t, d, value, msg, sizeof msg);
    if (status != QF_OK)
        return cfg ? fail(t, cfg, status, msg) : status;
    store(d, cfg, value);
    return QF_OK;
}

qf_status qf_params_get(const qf_param_table *t, const void *cfg, const char *name,
                        double *value)
{
    const qf_param_def *d = NULL;
    if (value == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = lookup(t, cfg, name, &d, NULL, 0);
    if (status != QF_OK)
        return status;
    *value = qf_params_read(d, cfg);
    return QF_OK;
}

/* Parses a whole string as a number; "auto" stands for NaN. Returns 0 on failure. */
static int parse_number(const char *text, double *value)
{
    while (*text == ' ' || *text == '\t')
        text++;
    if (strcmp(text, "auto") == 0) {
        *value = NAN;
        return 1;
    }
    if (*text == '\0')
        return 0;
    char *end = NULL;
    errno = 0;
    double v = strtod(text, &end);
    while (end && (*end == ' ' || *end == '\t'))
        end++;
    if (end == text || *end != '\0')
        return 0;
    if (errno == ERANGE && isinf(v))
        return 0;
    *value = v;
    return 1;
}

qf_status qf_params_set_string(const qf_param_table *t, void *cfg, const char *name,
                               const char *value)
{
    char msg[QF_ERROR_MESSAGE_SIZE];
    const qf_param_def *d = NULL;
    qf_status status = lookup(t, cfg, name, &d, msg, sizeof msg);
    if (status != QF_OK)
        return cfg ? fail(t, cfg, status, msg) : status;
    if (value == NULL) {
        qf_message_set(msg, sizeof msg, QF_ERR_NULL_ARGUMENT,
                       "%s parameter '%s': the value text is NULL", t->model, d->name);
        return fail(t, cfg, QF_ERR_NULL_ARGUMENT, msg);
    }
    double v;
    if (d->kind == QF_PARAM_CHOICE) {
        long index = choice_index(d->choices, value);
        if (index < 0) {
            qf_message_set(msg, sizeof msg, QF_ERR_OUT_OF_RANGE,
                           "%s parameter '%s' = '%.60s': must be one of %s", t->model, d->name,
                           value, d->choices);
            return fail(t, cfg, QF_ERR_OUT_OF_RANGE, msg);
        }
        v = (double)index;
    } else if (!parse_number(value, &v)) {
        int dimensionless = strcmp(d->unit, "1") == 0;
        qf_message_set(msg, sizeof msg, QF_ERR_WRONG_TYPE,
                       "%s parameter '%s' = '%.60s': not a number (expected a %s value%s%s)",
                       t->model, d->name, value, dimensionless ? "dimensionless" : "real",
                       dimensionless ? "" : " in ", dimensionless ? "" : d->unit);
        return fail(t, cfg, QF_ERR_WRONG_TYPE, msg);
    }
    return qf_params_set(t, cfg, name, v);
}

qf_status qf_params_get_string(const qf_param_table *t, const void *cfg, const char *name,
                               char *buffer, size_t size)
{
    const qf_param_def *d = NULL;
    if (buffer == NULL || size == 0)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = lookup(t, cfg, name, &d, NULL, 0);
    if (status != QF_OK)
        return status;
    double v = qf_params_read(d, cfg);
    int written;
    if (d->kind == QF_PARAM_CHOICE)
        return choice_name(d->choices, (long)v, buffer, size);
    if (d->kind == QF_PARAM_INTEGER)
        written = snprintf(buffer, size, "%.0f", v);
    else if (isnan(v))
        written = snprintf(buffer, size, "auto");
    else
        written = snprintf(buffer, size, "%.17g", v);
    return (written < 0 || (size_t)written >= size) ? QF_ERR_BUFFER_TOO_SMALL : QF_OK;
}

qf_status qf_params_check_all(const qf_param_table *t, const void *cfg, char *msg,
                              size_t msg_size)
{
    for (size_t i = 0; i < t->count; i++) {
        qf_status status =
            check_value(t, &t->defs[i], qf_params_read(&t->defs[i], cfg), msg, msg_size);
        if (status != QF_OK)
            return status;
    }
    return QF_OK;
}
