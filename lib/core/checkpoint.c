/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The checkpoint format (docs/checkpoint.md): writing a model's table of state fields and
 * reading it back, refusing anything that is not exactly what a writer produced. The
 * checksum is zlib's CRC-32, which detects every change confined to 32 consecutive bits. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <zlib.h>

#include "core/checkpoint.h"
#include "core/message.h"

static const unsigned char magic[8] = {0x89, 'Q', 'F', 'C', 'K', '\r', '\n', 0x1a};

#define HEADER_SIZE 24 /* magic, u32 version, u32 reserved (0), u64 total size */
#define CRC_SIZE 4
#define MAX_NAME 63
#define CONFIG_LINE_MAX 256

/* The leading records every checkpoint has, in this order. */
static const char *const preamble[] = {"library", "model", "config"};
#define PREAMBLE_COUNT 3

static size_t element_size(qf_ckpt_type type)
{
    switch (type) {
    case QF_CKPT_TEXT:
    case QF_CKPT_BYTES:
        return 1;
    case QF_CKPT_F64:
    case QF_CKPT_U64:
    case QF_CKPT_SIZE:
    case QF_CKPT_I32:
        return 8;
    }
    return 0;
}

static void put_le(unsigned char *p, uint64_t v, int bytes)
{
    for (int i = 0; i < bytes; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}

static uint64_t get_le(const unsigned char *p, int bytes)
{
    uint64_t v = 0;
    for (int i = 0; i < bytes; i++)
        v |= (uint64_t)p[i] << (8 * i);
    return v;
}

/* A writer that counts when it has no buffer (the size query) and otherwise writes. */
typedef struct writer {
    unsigned char *out; /* NULL: count only */
    size_t used;
} writer;

static void write_bytes(writer *w, const void *data, size_t size)
{
    if (w->out && size)
        memcpy(w->out + w->used, data, size);
    w->used += size;
}

static void write_le(writer *w, uint64_t v, int bytes)
{
    unsigned char b[8];
    put_le(b, v, bytes);
    write_bytes(w, b, (size_t)bytes);
}

/* One element of `type` from memory to its 8 file bytes. */
static uint64_t element_bits(qf_ckpt_type type, const unsigned char *p)
{
    uint64_t u;
    double d;
    size_t s;
    int i;
    switch (type) {
    case QF_CKPT_F64:
        memcpy(&d, p, sizeof d);
        memcpy(&u, &d, sizeof u);
        return u;
    case QF_CKPT_SIZE:
        memcpy(&s, p, sizeof s);
        return (uint64_t)s;
    case QF_CKPT_I32:
        memcpy(&i, p, sizeof i);
        return (uint64_t)(int64_t)i;
    default:
        memcpy(&u, p, sizeof u);
        return u;
    }
}

static size_t memory_size(qf_ckpt_type type)
{
    switch (type) {
    case QF_CKPT_SIZE:
        return sizeof(size_t);
    case QF_CKPT_I32:
        return sizeof(int);
    case QF_CKPT_F64:
        return sizeof(double);
    case QF_CKPT_U64:
        return sizeof(uint64_t);
    default:
        return 1;
    }
}

static void write_record(writer *w, const char *name, qf_ckpt_type type, const void *data,
                         size_t count)
{
    size_t len = strlen(name);
    write_le(w, (uint64_t)type, 1);
    write_le(w, (uint64_t)len, 1);
    write_bytes(w, name, len);
    write_le(w, (uint64_t)count, 8);
    size_t es = element_size(type);
    if (es == 1) {
        write_bytes(w, data, count);
        return;
    }
    const unsigned char *p = data;
    size_t ms = memory_size(type);
    if (w->out == NULL) {
        w->used += count * es;
        return;
    }
    for (size_t k = 0; k < count; k++, p += ms) {
        put_le(w->out + w->used, element_bits(type, p), 8);
        w->used += 8;
    }
}

static qf_ckpt_span field_span(const qf_ckpt_field *f, void *handle)
{
    if (f->locate)
        return f->locate(handle);
    qf_ckpt_span s = {(char *)handle + f->offset, f->count};
    return s;
}

/* The config as `name = value` lines, in table order. */
static void write_config(writer *w, const qf_param_table *t, const void *cfg)
{
    write_le(w, QF_CKPT_TEXT, 1);
    write_le(w, 6, 1);
    write_bytes(w, "config", 6);
    size_t count_at = w->used;
    write_le(w, 0, 8);
    for (size_t i = 0; i < t->count; i++) {
        char value[64], line[CONFIG_LINE_MAX];
        if (qf_params_get_string(t, cfg, t->defs[i].name, value, sizeof value) != QF_OK)
            snprintf(value, sizeof value, "auto");
        int n = snprintf(line, sizeof line, "%s = %s\n", t->defs[i].name, value);
        write_bytes(w, line, (size_t)n);
    }
    if (w->out)
        put_le(w->out + count_at, (uint64_t)(w->used - count_at - 8), 8);
}

static void write_all(writer *w, const qf_ckpt_model *m, const void *cfg, void *handle)
{
    write_bytes(w, magic, sizeof magic);
    write_le(w, QF_CKPT_FORMAT_VERSION, 4);
    write_le(w, 0, 4);
    write_le(w, 0, 8); /* total size, filled in below */
    const char *version = qf_version_string();
    write_record(w, "library", QF_CKPT_TEXT, version, strlen(version));
    write_record(w, "model", QF_CKPT_TEXT, m->model, strlen(m->model));
    write_config(w, m->params, cfg);
    for (size_t i = 0; i < m->count; i++) {
        qf_ckpt_span s = field_span(&m->fields[i], handle);
        write_record(w, m->fields[i].name, m->fields[i].type, s.data, s.count);
    }
    if (w->out) {
        put_le(w->out + 16, (uint64_t)(w->used + CRC_SIZE), 8);
        uLong crc = crc32(0L, Z_NULL, 0);
        /* zlib takes at most UINT_MAX bytes per call */
        for (size_t done = 0; done < w->used;) {
            size_t part = w->used - done > UINT_MAX ? UINT_MAX : w->used - done;
            crc = crc32(crc, w->out + done, (uInt)part);
            done += part;
        }
        put_le(w->out + w->used, (uint64_t)crc, 4);
    }
    w->used += CRC_SIZE;
}

qf_status qf_ckpt_save(const qf_ckpt_model *m, const void *cfg, void *handle, void *buffer,
                       size_t capacity, size_t *size, char *msg, size_t msg_size)
{
    writer count = {NULL, 0};
    write_all(&count, m, cfg, handle);
    *size = count.used;
    if (buffer == NULL)
        return QF_OK;
    if (capacity < count.used)
        return qf_message_set(msg, msg_size, QF_ERR_BUFFER_TOO_SMALL,
                              "the %s's checkpoint needs %zu bytes, the buffer holds %zu",
                              m->model, count.used, capacity);
    writer w = {buffer, 0};
    write_all(&w, m, cfg, handle);
    return QF_OK;
}

/* ---- reading ---- */

static qf_status bad(char *msg, size_t msg_size, const char *model, const char *what)
{
    return qf_message_set(msg, msg_size, QF_ERR_FORMAT, "%s checkpoint refused: %s", model,
                          what);
}

#define REFUSE(...)                                                                            \
    do {                                                                                       \
        char what_[QF_ERROR_MESSAGE_SIZE];                                                     \
        snprintf(what_, sizeof what_, __VA_ARGS__);                                            \
        return bad(msg, msg_size, m->model, what_);                                            \
    } while (0)

static int name_is(const qf_ckpt_record *r, const char *name)
{
    return strlen(name) == r->name_length && memcmp(r->name, name, r->name_length) == 0;
}

static int valid_name_char(unsigned char c)
{
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

static qf_status check_header(const qf_ckpt_model *m, const unsigned char *p, size_t size,
                              char *msg, size_t msg_size)
{
    if (size < HEADER_SIZE + CRC_SIZE)
        REFUSE("%zu bytes, less than the %d of a header and checksum (truncated, or not a "
               "checkpoint)", size, HEADER_SIZE + CRC_SIZE);
    if (memcmp(p, magic, sizeof magic) != 0)
        REFUSE("not a libquasifluid checkpoint (the first 8 bytes are not its magic)");
    uint64_t version = get_le(p + 8, 4), reserved = get_le(p + 12, 4);
    if (version > QF_CKPT_FORMAT_VERSION)
        REFUSE("format version %llu is newer than this library reads (up to %u)",
               (unsigned long long)version, QF_CKPT_FORMAT_VERSION);
    if (version == 0 || reserved != 0)
        REFUSE("format version %llu with reserved field %llu: only version 1 with 0 exists",
               (unsigned long long)version, (unsigned long long)reserved);
    uint64_t total = get_le(p + 16, 8);
    if (total != size)
        REFUSE("the header says %llu bytes, %zu were given (truncated or extended)",
               (unsigned long long)total, size);
    uLong crc = crc32(0L, Z_NULL, 0);
    size_t body = size - CRC_SIZE;
    for (size_t done = 0; done < body;) {
        size_t part = body - done > UINT_MAX ? UINT_MAX : body - done;
        crc = crc32(crc, p + done, (uInt)part);
        done += part;
    }
    uint64_t stored = get_le(p + body, 4);
    if (stored != (uint64_t)crc)
        REFUSE("checksum mismatch (CRC-32 stored 0x%08llx, computed 0x%08lx): the data is "
               "corrupted", (unsigned long long)stored, (unsigned long)crc);
    return QF_OK;
}

static qf_status parse_records(qf_ckpt_reader *r, const unsigned char *p, size_t size,
                               char *msg, size_t msg_size)
{
    const qf_ckpt_model *m = r->m;
    size_t at = HEADER_SIZE, end = size - CRC_SIZE;
    r->count = 0;
    while (at < end) {
        if (r->count == QF_CKPT_MAX_RECORDS)
            REFUSE("more than %d records", QF_CKPT_MAX_RECORDS);
        size_t index = r->count;
        if (end - at < 2)
            REFUSE("record %zu at byte %zu is cut off in its type and name length", index, at);
        qf_ckpt_record *rec = &r->records[index];
        rec->type = (qf_ckpt_type)p[at];
        rec->name_length = p[at + 1];
        size_t es = element_size(rec->type);
        if (es == 0)
            REFUSE("record %zu at byte %zu has unknown type %u", index, at, p[at]);
        if (rec->name_length == 0 || rec->name_length > MAX_NAME)
            REFUSE("record %zu at byte %zu has a name of %zu bytes (1 to %d)", index, at,
                   rec->name_length, MAX_NAME);
        at += 2;
        if (end - at < rec->name_length + 8)
            REFUSE("record %zu is cut off in its name or length", index);
        rec->name = p + at;
        for (size_t k = 0; k < rec->name_length; k++)
            if (!valid_name_char(rec->name[k]))
                REFUSE("record %zu has a name with byte 0x%02x (only a-z, 0-9, _)", index,
                       rec->name[k]);
        at += rec->name_length;
        rec->count = get_le(p + at, 8);
        at += 8;
        if (rec->count > (end - at) / es)
            REFUSE("record '%.*s' says %llu elements of %zu bytes, %zu bytes are left",
                   (int)rec->name_length, (const char *)rec->name,
                   (unsigned long long)rec->count, es, end - at);
        rec->payload = p + at;
        at += (size_t)rec->count * es;
        for (size_t k = 0; k < index; k++)
            if (r->records[k].name_length == rec->name_length &&
                memcmp(r->records[k].name, rec->name, rec->name_length) == 0)
                REFUSE("record '%.*s' appears twice", (int)rec->name_length,
                       (const char *)rec->name);
        r->count++;
    }
    for (size_t k = 0; k < PREAMBLE_COUNT; k++)
        if (k >= r->count || !name_is(&r->records[k], preamble[k]) ||
            r->records[k].type != QF_CKPT_TEXT)
            REFUSE("record %zu is not the text record '%s'", k, preamble[k]);
    const qf_ckpt_record *model = &r->records[1];
    if (model->count != strlen(m->model) ||
        memcmp(model->payload, m->model, (size_t)model->count) != 0)
        REFUSE("it holds a '%.*s', not a %s", model->count > 32 ? 32 : (int)model->count,
               (const char *)model->payload, m->model);
    return QF_OK;
}

static qf_status read_config(const qf_ckpt_reader *r, void *cfg, char *msg, size_t msg_size)
{
    const qf_ckpt_model *m = r->m;
    const qf_param_table *t = m->params;
    qf_params_init(t, cfg, t->config_size);
    const qf_ckpt_record *rec = &r->records[2];
    const char *text = (const char *)rec->payload;
    size_t n = (size_t)rec->count, at = 0, line_no = 0;
    while (at < n) {
        line_no++;
        const char *nl = memchr(text + at, '\n', n - at);
        if (nl == NULL)
            REFUSE("config line %zu has no end of line", line_no);
        size_t len = (size_t)(nl - (text + at));
        char line[CONFIG_LINE_MAX];
        if (len >= sizeof line || memchr(text + at, '\0', len) != NULL)
            REFUSE("config line %zu is longer than %d bytes or holds a NUL", line_no,
                   CONFIG_LINE_MAX - 1);
        memcpy(line, text + at, len);
        line[len] = '\0';
        at += len + 1;
        char *eq = strstr(line, " = ");
        if (eq == NULL)
            REFUSE("config line %zu '%.60s' is not 'name = value'", line_no, line);
        *eq = '\0';
        if (qf_params_set_string(t, cfg, line, eq + 3) != QF_OK)
            REFUSE("config line %zu: %s", line_no, qf_params_last_error(t, cfg));
    }
    return QF_OK;
}

qf_status qf_ckpt_open(qf_ckpt_reader *r, const qf_ckpt_model *m, const void *data,
                       size_t size, void *cfg, char *msg, size_t msg_size)
{
    r->m = m;
    r->count = 0;
    if (data == NULL)
        REFUSE("no data");
    qf_status status = check_header(m, data, size, msg, msg_size);
    if (status == QF_OK)
        status = parse_records(r, data, size, msg, msg_size);
    if (status == QF_OK)
        status = read_config(r, cfg, msg, msg_size);
    return status;
}

static const qf_ckpt_record *find(const qf_ckpt_reader *r, const char *name)
{
    for (size_t k = PREAMBLE_COUNT; k < r->count; k++)
        if (name_is(&r->records[k], name))
            return &r->records[k];
    return NULL;
}

static int known(const qf_ckpt_model *m, const qf_ckpt_record *rec)
{
    for (size_t i = 0; i < m->count; i++)
        if (name_is(rec, m->fields[i].name))
            return 1;
    return 0;
}

/* Decodes one record into memory; 0 when a value does not fit its memory type. */
static int decode(const qf_ckpt_record *rec, unsigned char *out)
{
    size_t count = (size_t)rec->count;
    if (element_size(rec->type) == 1) {
        if (count)
            memcpy(out, rec->payload, count);
        return 1;
    }
    size_t ms = memory_size(rec->type);
    for (size_t k = 0; k < count; k++, out += ms) {
        uint64_t u = get_le(rec->payload + 8 * k, 8);
        if (rec->type == QF_CKPT_SIZE) {
            if (u > SIZE_MAX)
                return 0;
            size_t s = (size_t)u;
            memcpy(out, &s, sizeof s);
        } else if (rec->type == QF_CKPT_I32) {
            int64_t v = (int64_t)u;
            if (v < INT_MIN || v > INT_MAX)
                return 0;
            int i = (int)v;
            memcpy(out, &i, sizeof i);
        } else {
            memcpy(out, &u, sizeof u);
        }
    }
    return 1;
}

qf_status qf_ckpt_restore(const qf_ckpt_reader *r, void *handle, char *msg, size_t msg_size)
{
    const qf_ckpt_model *m = r->m;
    for (size_t k = PREAMBLE_COUNT; k < r->count; k++)
        if (!known(m, &r->records[k]))
            REFUSE("record '%.*s' is not a state array of the %s (a newer library's?)",
                   (int)r->records[k].name_length, (const char *)r->records[k].name,
                   m->model);
    for (size_t i = 0; i < m->count; i++) {
        const qf_ckpt_field *f = &m->fields[i];
        const qf_ckpt_record *rec = find(r, f->name);
        if (rec == NULL)
            REFUSE("it has no state array '%s'", f->name);
        if (rec->type != f->type)
            REFUSE("state array '%s' has type %d, the %s keeps type %d", f->name,
                   (int)rec->type, m->model, (int)f->type);
        if (f->resize && (rec->count > SIZE_MAX || f->resize(handle, (size_t)rec->count) != QF_OK))
            REFUSE("state array '%s' cannot have %llu elements here", f->name,
                   (unsigned long long)rec->count);
        qf_ckpt_span s = field_span(f, handle);
        if (rec->count != s.count)
            REFUSE("state array '%s' has %llu elements, the config gives %zu", f->name,
                   (unsigned long long)rec->count, s.count);
    }
    for (size_t i = 0; i < m->count; i++) {
        const qf_ckpt_field *f = &m->fields[i];
        qf_ckpt_span s = field_span(f, handle);
        if (!decode(find(r, f->name), s.data))
            REFUSE("state array '%s' holds a value beyond its type's range", f->name);
    }
    return QF_OK;
}

int qf_ckpt_all_finite(const double *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(p[i]))
            return 0;
    return 1;
}
