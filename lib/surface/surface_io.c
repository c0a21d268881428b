/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Plain-text profiles ("x z" lines) and maps (a matrix of heights, optional header
 * "# length_x=<m> length_y=<m>"). Strict: every token must be a whole finite number, every
 * row of a map the same width, x uniformly spaced; errors name the line. Bounded: no token
 * longer than 63 characters, no more points than the FFT limits, no NUL bytes.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/message.h"
#include "surface_internal.h"

#define TOKEN_MAX 64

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

/* Parses one whole token as a finite double; 0 if it is not one. */
static int parse_token(const char *p, size_t len, double *out)
{
    if (len == 0 || len >= TOKEN_MAX)
        return 0;
    char buf[TOKEN_MAX];
    memcpy(buf, p, len);
    buf[len] = '\0';
    char *end;
    errno = 0;
    double v = strtod(buf, &end);
    if (end != buf + len || !isfinite(v) || errno == ERANGE)
        return 0;
    *out = v;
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
    if (!parse_token(a, (size_t)(b - a), lx) || (size_t)(end - c) < sizeof ky - 1 ||
        memcmp(c, ky, sizeof ky - 1) != 0 || !parse_token(d, (size_t)(e - d), ly) || f != end ||
        !(*lx > 0) || !(*ly > 0))
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "surface text line %zu: malformed header: expected "
                              "'# length_x=<m> length_y=<m>' with positive lengths",
                              line);
    return QF_OK;
}

qf_status qf_surface_parse_text(const char *text, size_t size, int dimension,
                                qf_surface_data *data, char *msg, size_t msg_size)
{
    if (data == NULL || (text == NULL && size > 0))
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "qf_surface_parse_text: text and data must not be NULL");
    if (data->struct_size < sizeof(size_t) || data->struct_size > sizeof *data)
        return qf_message_set(msg, msg_size, QF_ERR_ABI_MISMATCH,
                              "qf_surface_parse_text: data->struct_size = %zu: set it to "
                              "sizeof(qf_surface_data) = %zu",
                              data->struct_size, sizeof *data);
    if (dimension != 1 && dimension != 2)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "qf_surface_parse_text: dimension = %d: must be 1 or 2",
                              dimension);
    size_t limit = dimension == 1 ? QF_SURFACE_MAX_POINTS_1D
                                  : (size_t)QF_SURFACE_MAX_POINTS_2D * QF_SURFACE_MAX_POINTS_2D;
    growable xs = {0}, zs = {0};
    size_t line = 0, rows = 0, width = 0, data_lines = 0;
    double lx = NAN, ly = NAN;
    qf_status status = QF_OK;
    const char *p = text, *stop = text + size;
    while (status == QF_OK && p < stop) {
        const char *eol = memchr(p, '\n', (size_t)(stop - p));
        const char *end = eol ? eol : stop;
        line++;
        if (memchr(p, '\0', (size_t)(end - p)) != NULL) {
            status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                    "surface text line %zu: contains a NUL byte", line);
            break;
        }
        const char *s = p;
        while (s < end && is_space(*s))
            s++;
        if (s < end && *s == '#') {
            if (dimension == 2 && data_lines == 0)
                status = parse_header(s, end, line, &lx, &ly, msg, msg_size);
        } else if (s < end) {
            size_t tokens = 0;
            while (status == QF_OK && s < end) {
                const char *t = s;
                while (s < end && !is_space(*s))
                    s++;
                double v;
                if (!parse_token(t, (size_t)(s - t), &v)) {
                    status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                            "surface text line %zu, field %zu: '%.*s' is not a "
                                            "finite number",
                                            line, tokens + 1, (int)((s - t) > 40 ? 40 : (s - t)),
                                            t);
                    break;
                }
                int r = (dimension == 1 && tokens == 0) ? push(&xs, v, limit)
                                                        : push(&zs, v, limit);
                if (dimension == 1 && tokens >= 2)
                    r = 2;
                if (r == 1 && dimension == 2 && rows == 0 && zs.n > QF_SURFACE_MAX_POINTS_2D)
                    r = 0;
                if (r != 1) {
                    status = r < 0 ? qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                                                    "surface text line %zu: out of memory",
                                                    line)
                           : r == 2 ? qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                                     "surface text line %zu: a profile line "
                                                     "has two fields 'x z', found more",
                                                     line)
                                    : qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                                     "surface text line %zu: too many values "
                                                     "(limit %zu points, %u per row)",
                                                     line, limit, QF_SURFACE_MAX_POINTS_2D);
                    break;
                }
                tokens++;
                while (s < end && is_space(*s))
                    s++;
            }
            if (status != QF_OK)
                break;
            data_lines++;
            if (dimension == 1 && tokens != 2) {
                status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                        "surface text line %zu: a profile line has two fields "
                                        "'x z', found %zu",
                                        line, tokens);
            } else if (dimension == 2) {
                if (rows == 0)
                    width = tokens;
                else if (tokens != width)
                    status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                            "surface text line %zu: row has %zu heights, the "
                                            "first row has %zu",
                                            line, tokens, width);
                rows++;
                if (status == QF_OK && rows > QF_SURFACE_MAX_POINTS_2D)
                    status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                            "surface text line %zu: more than %u rows", line,
                                            QF_SURFACE_MAX_POINTS_2D);
            }
        }
        p = eol ? eol + 1 : stop;
    }
    size_t n = zs.n;
    if (status == QF_OK && n < 2)
        status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                "surface text: %zu data points after %zu lines: need at least 2",
                                n, line);
    if (status == QF_OK && dimension == 1) {
        double dx = (xs.v[n - 1] - xs.v[0]) / (double)(n - 1);
        if (!(dx > 0) || !isfinite(dx))
            status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                    "surface text: x must increase (x first = %g, last = %g m)",
                                    xs.v[0], xs.v[n - 1]);
        for (size_t i = 1; status == QF_OK && i < n; i++)
            if (!(fabs(xs.v[i] - xs.v[i - 1] - dx) <= 1e-6 * dx))
                status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                        "surface text: data point %zu: x = %.9g m breaks the "
                                        "uniform spacing %.9g m (relative tolerance 1e-6)",
                                        i + 1, xs.v[i], dx);
        lx = dx * (double)n;
        ly = NAN;
        width = n;
        rows = 1;
    }
    free(xs.v);
    if (status != QF_OK) {
        free(zs.v);
        return status;
    }
    qf_surface_data out;
    memset(&out, 0, sizeof out);
    out.nx = width;
    out.ny = rows;
    out.length_x = lx;
    out.length_y = ly;
    out.heights = zs.v;
    size_t sz = data->struct_size;
    out.struct_size = sz;
    memcpy(data, &out, sz);
    if (sz < offsetof(qf_surface_data, heights) + sizeof out.heights)
        free(zs.v); /* an old struct without the heights field (not yet possible) */
    return QF_OK;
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
    if (path == NULL || data == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "qf_surface_read_file: path and data must not be NULL");
    FILE *fp = fopen(path, "rb");
    if (fp == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_IO, "cannot open '%s' for reading: %s",
                              path, strerror(errno));
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    qf_status status = buf ? QF_OK : QF_ERR_OUT_OF_MEMORY;
    while (status == QF_OK) {
        if (len == cap) {
            if (cap > ((size_t)1 << 32)) {
                status = qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                        "'%s' is larger than 4 GiB", path);
                break;
            }
            char *b = realloc(buf, 2 * cap);
            if (b == NULL) {
                status = QF_ERR_OUT_OF_MEMORY;
                break;
            }
            buf = b;
            cap *= 2;
        }
        size_t got = fread(buf + len, 1, cap - len, fp);
        len += got;
        if (got == 0) {
            if (ferror(fp))
                status = qf_message_set(msg, msg_size, QF_ERR_IO, "error reading '%s'", path);
            break;
        }
    }
    fclose(fp);
    if (status == QF_ERR_OUT_OF_MEMORY)
        qf_message_set(msg, msg_size, status, "out of memory reading '%s'", path);
    if (status == QF_OK)
        status = qf_surface_parse_text(buf, len, dimension, data, msg, msg_size);
    free(buf);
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
