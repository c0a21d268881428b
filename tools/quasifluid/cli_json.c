/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The JSON writer: pretty-printed, two-space indent, one value per line. */
#include "cli_json.h"

#include <inttypes.h>
#include <math.h>

void cli_json_init(cli_json *j, FILE *out)
{
    j->out = out;
    j->depth = 0;
    for (int i = 0; i < CLI_JSON_MAX_DEPTH; i++)
        j->count[i] = 0;
}

static void write_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        switch (*p) {
        case '"': fputs("\\\"", out); break;
        case '\\': fputs("\\\\", out); break;
        case '\n': fputs("\\n", out); break;
        case '\r': fputs("\\r", out); break;
        case '\t': fputs("\\t", out); break;
        case '\b': fputs("\\b", out); break;
        case '\f': fputs("\\f", out); break;
        default:
            if (*p < 0x20)
                fprintf(out, "\\u%04x", *p);
            else
                fputc(*p, out);
        }
    }
    fputc('"', out);
}

/* Comma, newline, indent and key before a value. */
static void prefix(cli_json *j, const char *key)
{
    if (j->depth > 0) {
        if (j->count[j->depth] > 0)
            fputc(',', j->out);
        fputc('\n', j->out);
        for (int i = 0; i < j->depth; i++)
            fputs("  ", j->out);
        j->count[j->depth]++;
    }
    if (key != NULL) {
        write_string(j->out, key);
        fputs(": ", j->out);
    }
}

static void json_open(cli_json *j, const char *key, char bracket)
{
    prefix(j, key);
    fputc(bracket, j->out);
    if (j->depth + 1 < CLI_JSON_MAX_DEPTH)
        j->depth++;
    j->count[j->depth] = 0;
}

static void json_close(cli_json *j, char bracket)
{
    int had = j->count[j->depth] > 0;
    if (j->depth > 0)
        j->depth--;
    if (had) {
        fputc('\n', j->out);
        for (int i = 0; i < j->depth; i++)
            fputs("  ", j->out);
    }
    fputc(bracket, j->out);
    if (j->depth == 0)
        fputc('\n', j->out);
}

void cli_json_begin_object(cli_json *j, const char *key) { json_open(j, key, '{'); }
void cli_json_end_object(cli_json *j) { json_close(j, '}'); }
void cli_json_begin_array(cli_json *j, const char *key) { json_open(j, key, '['); }
void cli_json_end_array(cli_json *j) { json_close(j, ']'); }

void cli_json_number(cli_json *j, const char *key, double value)
{
    prefix(j, key);
    if (isfinite(value))
        fprintf(j->out, "%.17g", value);
    else
        fputs("null", j->out);
}

void cli_json_uint(cli_json *j, const char *key, uint64_t value)
{
    prefix(j, key);
    fprintf(j->out, "%" PRIu64, value);
}

void cli_json_int(cli_json *j, const char *key, int64_t value)
{
    prefix(j, key);
    fprintf(j->out, "%" PRId64, value);
}

void cli_json_string(cli_json *j, const char *key, const char *value)
{
    prefix(j, key);
    if (value)
        write_string(j->out, value);
    else
        fputs("null", j->out);
}

void cli_json_bool(cli_json *j, const char *key, int value)
{
    prefix(j, key);
    fputs(value ? "true" : "false", j->out);
}

void cli_json_null(cli_json *j, const char *key)
{
    prefix(j, key);
    fputs("null", j->out);
}
