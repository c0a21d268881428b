/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The text form of a gas-pressure table (crank angle in degrees, gas pressure in Pa), read
 * into the handle with qf_wear_set_pressure_table. The format (docs/wear.md):
 *
 *  - text: no NUL or other control bytes but tab and CR (a CR before the LF is dropped);
 *  - blank lines and lines whose first non-blank character is '#' are skipped, at any length;
 *  - every other line has exactly two fields, separated by one ',' or one ';' (blanks around
 *    it allowed) or by blanks alone; each field a whole finite number;
 *  - the first such line may instead be a header of two fields whose first is not a number;
 *  - at least 2 rows, at most QF_WEAR_TABLE_MAX_ROWS; the angles strictly increasing.
 *
 * Anything else is refused with the line and field it was found on: a table that says
 * nothing (empty, comments or a header only, binary) never falls back to the built-in trace.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/number.h"
#include "wear_internal.h"

#define DEG (QF_PI / 180.0)

typedef struct table_text {
    double *angle, *pressure;
    size_t count, cap;
    size_t header_line; /* 0: none */
    size_t last_line;   /* line of the last row */
} table_text;

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
static int is_separator(char c) { return c == ',' || c == ';'; }

/* Splits a line into at most 3 fields; returns the number found (3 = more than 2) or -1 for
 * an empty field (a separator at the start, at the end or after another). */
static int split(const char *s, const char *end, const char **field, size_t *len)
{
    int n = 0;
    while (s < end && is_blank(*s))
        s++;
    while (s < end) {
        if (n == 3)
            return 3;
        const char *t = s;
        while (s < end && !is_blank(*s) && !is_separator(*s))
            s++;
        if (s == t)
            return -1;
        field[n] = t;
        len[n] = (size_t)(s - t);
        n++;
        while (s < end && is_blank(*s))
            s++;
        if (s < end && is_separator(*s)) {
            s++;
            while (s < end && is_blank(*s))
                s++;
            if (s == end)
                return -1;
        }
    }
    return n;
}

static qf_status push_row(table_text *t, double a, double p)
{
    if (t->count == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 256;
        double *na = realloc(t->angle, cap * sizeof *na);
        if (na == NULL)
            return QF_ERR_OUT_OF_MEMORY;
        t->angle = na;
        double *np = realloc(t->pressure, cap * sizeof *np);
        if (np == NULL)
            return QF_ERR_OUT_OF_MEMORY;
        t->pressure = np;
        t->cap = cap;
    }
    t->angle[t->count] = a;
    t->pressure[t->count] = p;
    t->count++;
    return QF_OK;
}

static qf_status parse_line(table_text *t, const char *s, const char *end, size_t line,
                            char *msg, size_t n)
{
    for (const char *c = s; c < end; c++) {
        unsigned char b = (unsigned char)*c;
        if ((b < 0x20 && b != '\t' && b != '\r') || b == 0x7f)
            return qf_message_set(msg, n, QF_ERR_FORMAT,
                                  "line %zu, column %zu: byte 0x%02x: a pressure table is text",
                                  line, (size_t)(c - s) + 1, b);
    }
    while (s < end && is_blank(*s))
        s++;
    if (s == end || *s == '#')
        return QF_OK;
    const char *field[3];
    size_t len[3];
    int fields = split(s, end, field, len);
    if (fields == -1)
        return qf_message_set(msg, n, QF_ERR_FORMAT,
                              "line %zu: an empty field (a ',' or ';' with nothing on one side)",
                              line);
    if (fields != 2)
        return qf_message_set(msg, n, QF_ERR_FORMAT,
                              "line %zu: %s%d field%s, expected 2: crank angle (deg) and gas "
                              "pressure (Pa)",
                              line, fields > 2 ? "more than " : "", fields > 2 ? 2 : fields,
                              fields == 1 ? "" : "s");
    double v[2];
    qf_number_result r[2];
    for (int i = 0; i < 2; i++)
        r[i] = qf_number_parse(field[i], len[i], &v[i]);
    if (r[0] == QF_NUMBER_SYNTAX && t->count == 0 && t->header_line == 0) {
        t->header_line = line; /* the one header a table may have */
        return QF_OK;
    }
    static const char *const names[2] = {"crank angle", "gas pressure"};
    for (int i = 0; i < 2; i++)
        if (r[i] != QF_NUMBER_OK)
            return qf_message_set(msg, n, QF_ERR_FORMAT, "line %zu, field %d (%s): '%.*s' %s",
                                  line, i + 1, names[i], (int)(len[i] > 40 ? 40 : len[i]),
                                  field[i], qf_number_problem(r[i]));
    if (t->count > 0 && !(v[0] * DEG > t->angle[t->count - 1]))
        return qf_message_set(msg, n, QF_ERR_FORMAT,
                              "line %zu: crank angle %.9g deg is not above %.9g deg on line "
                              "%zu: angles must be strictly increasing",
                              line, v[0], t->angle[t->count - 1] / DEG, t->last_line);
    if (t->count == QF_WEAR_TABLE_MAX_ROWS)
        return qf_message_set(msg, n, QF_ERR_FORMAT, "line %zu: more than %d rows", line,
                              QF_WEAR_TABLE_MAX_ROWS);
    if (push_row(t, v[0] * DEG, v[1]) != QF_OK)
        return qf_message_set(msg, n, QF_ERR_OUT_OF_MEMORY, "line %zu: out of memory", line);
    t->last_line = line;
    return QF_OK;
}

static qf_status parse(table_text *t, const char *text, size_t size, char *msg, size_t n)
{
    const char *p = text, *stop = text + size;
    size_t line = 0;
    while (p < stop) {
        const char *eol = memchr(p, '\n', (size_t)(stop - p));
        const char *end = eol ? eol : stop;
        qf_status status = parse_line(t, p, end, ++line, msg, n);
        if (status != QF_OK)
            return status;
        p = eol ? eol + 1 : stop;
    }
    if (t->count < 2)
        return qf_message_set(msg, n, QF_ERR_FORMAT,
                              "%zu data row%s in %zu line%s%s: a table needs at least 2 (crank "
                              "angle in deg, gas pressure in Pa)",
                              t->count, t->count == 1 ? "" : "s", line, line == 1 ? "" : "s",
                              t->header_line ? " (a header and comments only)" : "");
    return QF_OK;
}

static qf_status install(qf_wear *w, const char *text, size_t size, const char *what)
{
    table_text t;
    memset(&t, 0, sizeof t);
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_status status = parse(&t, text ? text : "", size, msg, sizeof msg);
    if (status == QF_OK) {
        status = qf_wear_set_pressure_table(w, t.angle, t.pressure, t.count);
        if (status != QF_OK) /* the handle's message names the row: prefix the source */
            qf_message_copy(msg, sizeof msg, qf_wear_last_error(w));
    }
    free(t.angle);
    free(t.pressure);
    if (status != QF_OK)
        return qf_handle_fail(&w->core, status, "pressure table %s: %s", what, msg);
    return QF_OK;
}

qf_status qf_wear_parse_pressure_table(qf_wear *w, const char *text, size_t size)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status idle = qf_handle_idle(&w->core, "qf_wear_parse_pressure_table");
    if (idle != QF_OK)
        return idle;
    if (text == NULL && size > 0)
        return qf_handle_fail(&w->core, QF_ERR_NULL_ARGUMENT,
                              "qf_wear_parse_pressure_table: text is NULL");
    return install(w, text, size, "(text)");
}

qf_status qf_wear_read_pressure_table(qf_wear *w, const char *path)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status idle = qf_handle_idle(&w->core, "qf_wear_read_pressure_table");
    if (idle != QF_OK)
        return idle;
    if (path == NULL)
        return qf_handle_fail(&w->core, QF_ERR_NULL_ARGUMENT,
                              "qf_wear_read_pressure_table: path is NULL");
    FILE *fp = fopen(path, "rb");
    if (fp == NULL)
        return qf_handle_fail(&w->core, QF_ERR_IO, "pressure table '%s': cannot open: %s", path,
                              strerror(errno));
    /* Read whole up to the limit, refusing a larger (or endless) input as soon as it passes
     * the limit, and a binary one at its first NUL byte. */
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    qf_status status = buf ? QF_OK : QF_ERR_OUT_OF_MEMORY;
    while (status == QF_OK) {
        if (len == cap) {
            if (cap > QF_WEAR_TABLE_MAX_BYTES) { /* one byte past the limit was read */
                status = qf_handle_fail(&w->core, QF_ERR_FORMAT,
                                        "pressure table '%s': larger than %d MiB", path,
                                        QF_WEAR_TABLE_MAX_BYTES >> 20);
                break;
            }
            size_t grown = 2 * cap > QF_WEAR_TABLE_MAX_BYTES ? QF_WEAR_TABLE_MAX_BYTES + 1
                                                             : 2 * cap;
            char *b = realloc(buf, grown);
            if (b == NULL) {
                status = QF_ERR_OUT_OF_MEMORY;
                break;
            }
            buf = b;
            cap = grown;
        }
        size_t got = fread(buf + len, 1, cap - len, fp);
        if (got > 0 && memchr(buf + len, '\0', got) != NULL) {
            status = qf_handle_fail(&w->core, QF_ERR_FORMAT,
                                    "pressure table '%s': contains a NUL byte: not a text "
                                    "table",
                                    path);
            break;
        }
        len += got;
        if (got == 0) {
            if (ferror(fp))
                status = qf_handle_fail(&w->core, QF_ERR_IO, "pressure table '%s': read error",
                                        path);
            break;
        }
    }
    fclose(fp);
    if (status == QF_ERR_OUT_OF_MEMORY)
        qf_handle_fail(&w->core, status, "pressure table '%s': out of memory", path);
    if (status == QF_OK) {
        char what[QF_ERROR_MESSAGE_SIZE / 2];
        snprintf(what, sizeof what, "'%s'", path);
        status = install(w, buf, len, what);
    }
    free(buf);
    return status;
}
