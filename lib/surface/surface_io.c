/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Plain-text profiles ("x z" lines) and maps (a matrix of heights, optional header
 * "# length_x=<m> length_y=<m>"). Strict: every token must be a whole finite number, every
 * row of a map the same width, x uniformly spaced; errors name the line. Bounded: no token
 * longer than 63 characters, no more points than the FFT limits, no NUL bytes.
 */
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/message.h"
#include "core/number.h"
#include "surface_internal.h"

/* Longest line accepted (bytes, comments included): a 2-D row of the largest width with
 * 17-digit heights takes about 200 KiB. */
#define LINE_MAX_BYTES (4u << 20)
/* Largest input read from a file (streamed, never held whole). */
#define FILE_MAX_BYTES ((uint64_t)4 << 30)

typedef struct growable {
    double *v;
    size_t n, cap;
} growable;

static int push(growable *g, double x, size_t limit)
{
    if (g->n >= limit)
        return 0;
    if (g->n == g->cap) {
        size_t cap = g->cap ? 2 * g->cap : 256;
        if (cap > limit)
            cap = limit;
        double *v = realloc(g->v, cap * sizeof *v);
        if (v == NULL)
            return -1;
        g->v = v;
        g->cap = cap;
    }
    g->v[g->n++] = x;
    return 1;
}

static int is_space(char ch) { return ch == ' ' || ch == '\t' || ch == '\r'; }

static qf_status parse_header(const char *p, const char *end, size_t line, double *lx,
                              double *ly, char *msg, size_t msg_size)
{
    static const char kx[] = "# length_x=", ky[] = "length_y=";
    size_t len = (size_t)(end - p);
    if (len < sizeof kx - 1 || memcmp(p, kx, sizeof kx - 1) != 0)
        return QF_OK; /* an ordinary comment */
    const char *a = p + sizeof kx - 1, *b = a;
    while (b < end && !is_space(*b))
        b++;
    const char *c = b;
    while (c < end && is_space(*c))
        c++;
    const char *d = c + sizeof ky - 1;
    const char *e = d;
    while (e < end && !is_space(*e))
        e++;
    const char *f = e;
    while (f < end && is_space(*f))
        f++;
    if (qf_number_parse(a, (size_t)(b - a), lx) != QF_NUMBER_OK ||
        (size_t)(end - c) < sizeof ky - 1 || memcmp(c, ky, sizeof ky - 1) != 0 ||
        qf_number_parse(d, (size_t)(e - d), ly) != QF_NUMBER_OK || f != end ||
        !(*lx > 0) || !(*ly > 0))
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "surface text line %zu: malformed header: expected "
                              "'# length_x=<m> length_y=<m>' with positive lengths",
                              line);
    return QF_OK;
}

/* The reader's state between lines, so that a file is parsed as it streams in. */
typedef struct text_parser {
    int dimension;
    size_t limit; /* points */
    growable xs, zs;
    size_t line, rows, width, data_lines;
    double lx, ly;
    char *msg;
    size_t msg_size;
} text_parser;

static void parser_init(text_parser *t, int dimension, char *msg, size_t msg_size)
{
    memset(t, 0, sizeof *t);
    t->dimension = dimension;
    t->limit = dimension == 1 ? QF_SURFACE_MAX_POINTS_1D
                              : (size_t)QF_SURFACE_MAX_POINTS_2D * QF_SURFACE_MAX_POINTS_2D;
    t->lx = t->ly = NAN;
    t->msg = msg;
    t->msg_size = msg_size;
}

static void parser_free(text_parser *t)
{
    free(t->xs.v);
    free(t->zs.v);
    t->xs.v = t->zs.v = NULL;
}

/* One line p[0..end) without its newline. */
static qf_status parse_line(text_parser *t, const char *p, const char *end)
{
    char *msg = t->msg;
    size_t msg_size = t->msg_size, line = ++t->line;
    int dimension = t->dimension;
    if ((size_t)(end - p) > LINE_MAX_BYTES)
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "surface text line %zu: longer than %u MiB", line,
                              LINE_MAX_BYTES >> 20);
    if (memchr(p, '\0', (size_t)(end - p)) != NULL)
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "surface text line %zu: contains a NUL byte", line);
    const char *s = p;
    while (s < end && is_space(*s))
        s++;
    if (s < end && *s == '#')
        return dimension == 2 && t->data_lines == 0
                   ? parse_header(s, end, line, &t->lx, &t->ly, msg, msg_size)
                   : QF_OK;
    if (s == end)
        return QF_OK;
    size_t tokens = 0;
    while (s < end) {
        const char *b = s;
        while (s < end && !is_space(*s))
            s++;
        double v;
        qf_number_result nr = qf_number_parse(b, (size_t)(s - b), &v);
        if (nr != QF_NUMBER_OK)
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "surface text line %zu, field %zu: '%.*s' %s", line,
                                  tokens + 1, (int)((s - b) > 40 ? 40 : (s - b)), b,
                                  qf_number_problem(nr));
        if (dimension == 1 && tokens >= 2)
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "surface text line %zu: a profile line has two fields 'x z', "
                                  "found more",
                                  line);
        int r = (dimension == 1 && tokens == 0) ? push(&t->xs, v, t->limit)
                                                : push(&t->zs, v, t->limit);
        if (r == 1 && dimension == 2 && t->rows == 0 && t->zs.n > QF_SURFACE_MAX_POINTS_2D)
            r = 0;
        if (r < 0)
            return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                                  "surface text line %zu: out of memory", line);
        if (r == 0)
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "surface text line %zu: too many values (limit %zu points, "
                                  "%u per row)",
                                  line, t->limit, QF_SURFACE_MAX_POINTS_2D);
        tokens++;
        while (s < end && is_space(*s))
            s++;
    }
    t->data_lines++;
    if (dimension == 1 && tokens != 2)
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "surface text line %zu: a profile line has two fields 'x z', "
                              "found %zu",
                              line, tokens);
    if (dimension == 2) {
        if (t->rows == 0)
            t->width = tokens;
        else if (tokens != t->width)
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "surface text line %zu: row has %zu heights, the first row "
                                  "has %zu",
                                  line, tokens, t->width);
        t->rows++;
        if (t->rows > QF_SURFACE_MAX_POINTS_2D)
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "surface text line %zu: more than %u rows", line,
                                  QF_SURFACE_MAX_POINTS_2D);
    }
    return QF_OK;
}

/* After the last line: the checks on the whole, then the heights go to `data`. */
static qf_status parser_finish(text_parser *t, qf_surface_data *data)
{
    char *msg = t->msg;
    size_t msg_size = t->msg_size, n = t->zs.n;
    if (n < 2)
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "surface text: %zu data points after %zu lines: need at least 2",
                              n, t->line);
    if (t->dimension == 1) {
        const double *x = t->xs.v;
        /* the spacing from the two ends divided first: no overflow for |x| up to DBL_MAX */
        double dx = x[n - 1] / (double)(n - 1) - x[0] / (double)(n - 1);
        if (!(dx > 0))
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "surface text: x must increase (x first = %g, last = %g m)",
                                  x[0], x[n - 1]);
        t->lx = dx * (double)n; /* periodic: n spacings */
        if (!isfinite(t->lx))
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "surface text: the profile's length %zu x spacing %.9g m "
                                  "overflows (x from %g to %g m)",
                                  n, dx, x[0], x[n - 1]);
        for (size_t i = 1; i < n; i++)
            if (!(fabs((x[i] - x[i - 1]) - dx) <= 1e-6 * dx))
                return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                      "surface text: data point %zu: x = %.9g m breaks the "
                                      "uniform spacing %.9g m (relative tolerance 1e-6)",
                                      i + 1, x[i], dx);
        t->ly = NAN;
        t->width = n;
        t->rows = 1;
    }
    qf_surface_data out;
    memset(&out, 0, sizeof out);
    out.nx = t->width;
    out.ny = t->rows;
    out.length_x = t->lx;
    out.length_y = t->ly;
    out.heights = t->zs.v;
    t->zs.v = NULL; /* now the caller's */
    size_t sz = data->struct_size;
    out.struct_size = sz;
    memcpy(data, &out, sz);
    if (sz < offsetof(qf_surface_data, heights) + sizeof out.heights)
        free(out.heights); /* an old struct without the heights field (not yet possible) */
    return QF_OK;
}

static qf_status check_arguments(const void *source, int dimension, qf_surface_data *data,
                                 const char *fn, char *msg, size_t msg_size)
{
    if (data == NULL || source == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "%s: the input and data must not be NULL", fn);
    if (data->struct_size < sizeof(size_t) || data->struct_size > sizeof *data)
        return qf_message_set(msg, msg_size, QF_ERR_ABI_MISMATCH,
                              "%s: data->struct_size = %zu: set it to sizeof(qf_surface_data) "
                              "= %zu",
                              fn, data->struct_size, sizeof *data);
    if (dimension != 1 && dimension != 2)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "%s: dimension = %d: must be 1 or 2", fn, dimension);
    return QF_OK;
}

qf_status qf_surface_parse_text(const char *text, size_t size, int dimension,
                                qf_surface_data *data, char *msg, size_t msg_size)
{
    qf_status status = check_arguments(text || size == 0 ? (const void *)data : NULL,
                                       dimension, data, "qf_surface_parse_text", msg,
                                       msg_size);
    if (status != QF_OK)
        return status;
    text_parser t;
    parser_init(&t, dimension, msg, msg_size);
    const char *p = text ? text : "", *stop = p + size;
    while (status == QF_OK && p < stop) {
        const char *eol = memchr(p, '\n', (size_t)(stop - p));
        status = parse_line(&t, p, eol ? eol : stop);
        p = eol ? eol + 1 : stop;
    }
    if (status == QF_OK)
        status = parser_finish(&t, data);
    parser_free(&t);
    return status;
}

void qf_surface_data_free(qf_surface_data *data)
{
    if (data == NULL)
        return;
    free(data->heights);
    size_t sz = data->struct_size;
    memset(data, 0, sizeof *data);
    data->struct_size = sz;
}

qf_status qf_surface_read_file(const char *path, int dimension, qf_surface_data *data,
                               char *msg, size_t msg_size)
{
    qf_status status =
        check_arguments(path, dimension, data, "qf_surface_read_file", msg, msg_size);
    if (status != QF_OK)
        return status;
    FILE *fp = fopen(path, "rb");
    if (fp == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_IO, "cannot open '%s' for reading: %s",
                              path, strerror(errno));
    /* Streamed line by line: memory holds the heights and one line, and an input that
     * breaks a rule (a NUL byte, too many values, a line or a file too long) is refused when
     * the rule breaks, not after it has been read whole. */
    text_parser t;
    parser_init(&t, dimension, msg, msg_size);
    size_t cap = 1 << 16, len = 0; /* bytes of the unfinished line at the front of buf */
    char *buf = malloc(cap);
    uint64_t total = 0;
    if (buf == NULL)
        status = qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                                "out of memory reading '%s'", path);
    while (status == QF_OK) {
        if (len == cap) { /* one line fills the buffer: grow it up to the line limit */
            if (cap > LINE_MAX_BYTES) {
                status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                        "'%s' line %zu: longer than %u MiB", path, t.line + 1,
                                        LINE_MAX_BYTES >> 20);
                break;
            }
            char *b = realloc(buf, 2 * cap);
            if (b == NULL) {
                status = qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                                        "out of memory reading '%s'", path);
                break;
            }
            buf = b;
            cap *= 2;
        }
        size_t got = fread(buf + len, 1, cap - len, fp);
        if (got == 0) {
            if (ferror(fp))
                status = qf_message_set(msg, msg_size, QF_ERR_IO, "error reading '%s'", path);
            else if (len > 0)
                status = parse_line(&t, buf, buf + len); /* the last line, no newline */
            break;
        }
        total += got;
        if (total > FILE_MAX_BYTES) {
            status = qf_message_set(msg, msg_size, QF_ERR_FORMAT, "'%s' is larger than 4 GiB",
                                    path);
            break;
        }
        size_t scan = len;
        len += got;
        const char *p = buf;
        const char *eol;
        while (status == QF_OK &&
               (eol = memchr(buf + scan, '\n', len - scan)) != NULL) {
            status = parse_line(&t, p, eol);
            p = eol + 1;
            scan = (size_t)(p - buf);
        }
        if (status == QF_OK && memchr(p, '\0', (size_t)(buf + len - p)) != NULL)
            status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                    "surface text line %zu: contains a NUL byte", t.line + 1);
        len = (size_t)(buf + len - p);
        memmove(buf, p, len);
    }
    fclose(fp);
    free(buf);
    if (status == QF_OK)
        status = parser_finish(&t, data);
    parser_free(&t);
    return status;
}

qf_status qf_surface_write_file(const qf_surface *s, const char *path)
{
    if (s == NULL || path == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_surface *m = (qf_surface *)s; /* the lazy heights cache; logically const */
    FILE *fp = fopen(path, "w");
    if (fp == NULL)
        return qf_handle_fail(&m->core, QF_ERR_IO, "cannot open '%s' for writing: %s", path,
                              strerror(errno));
    qf_surface_sync_heights(m);
    const surface_fft *f = &s->fft;
    int ok = 1;
    if (f->dim == 1) {
        ok = fprintf(fp, "# qf_surface profile: x z (m), periodic, length %.17g m\n", f->lx) > 0;
        for (size_t i = 0; ok && i < f->n; i++)
            ok = fprintf(fp, "%.17g %.17g\n", f->dx * (double)i, s->z[i]) > 0;
    } else {
        ok = fprintf(fp, "# length_x=%.17g length_y=%.17g\n", f->lx, f->ly) > 0;
        for (size_t iy = 0; ok && iy < f->ny; iy++)
            for (size_t ix = 0; ok && ix < f->nx; ix++)
                ok = fprintf(fp, "%.17g%c", s->z[iy * f->nx + ix],
                             ix + 1 == f->nx ? '\n' : ' ') > 0;
    }
    if (fclose(fp) != 0)
        ok = 0;
    if (!ok)
        return qf_handle_fail(&m->core, QF_ERR_IO, "error writing '%s'", path);
    return QF_OK;
}
