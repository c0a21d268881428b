/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Helpers of the chain's contract tests: the bounds oracle (what the table's row says a value
 * must satisfy, restated independently of lib/core/params.c), a check that a message states
 * a number exactly, and a small fast configuration.
 */
#ifndef QF_TEST_CHAIN_CONTRACT_H
#define QF_TEST_CHAIN_CONTRACT_H

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chain/chain_internal.h"
#include "qf_test.h"
#include "qf_test_state.h"
#include "quasifluid/quasifluid.h"

static inline const qf_param_def *row_at(size_t i) { return &qf_chain_param_table.defs[i]; }

static inline size_t choice_total(const char *choices)
{
    size_t n = 1;
    for (const char *p = choices; *p; p++)
        n += *p == '|';
    return n;
}

/* What the row says about `v`: 1 = must be accepted, 0 = must be refused. */
static inline int row_accepts(const qf_param_def *d, double v)
{
    if (isnan(v))
        return (d->flags & QF_PARAM_NAN_IS_AUTO) != 0;
    if (!isfinite(v))
        return 0;
    if (d->kind == QF_PARAM_CHOICE)
        return v == floor(v) && v >= 0 && v < (double)choice_total(d->choices);
    if (d->kind == QF_PARAM_INTEGER && v != floor(v))
        return 0;
    int lo = (d->flags & QF_PARAM_LOWER_INCLUSIVE) ? v >= d->lower : v > d->lower;
    int hi = (d->flags & QF_PARAM_UPPER_INCLUSIVE) ? v <= d->upper : v < d->upper;
    return lo && hi;
}

/* Nonzero when `msg` contains a number token that parses back to exactly `v` (rel_tol 0) or
 * within rel_tol of it. A token starts at a digit, or a sign or point followed by a digit,
 * that does not continue a word or another number. */
static inline int message_states(const char *msg, double v, double rel_tol)
{
    for (const char *p = msg; *p; p++) {
        int starts = isdigit((unsigned char)*p) ||
                     ((*p == '-' || *p == '+' || *p == '.') && isdigit((unsigned char)p[1]));
        if (!starts)
            continue;
        if (p > msg && (isalnum((unsigned char)p[-1]) || p[-1] == '.' || p[-1] == '_'))
            continue;
        char *end = NULL;
        double x = strtod(p, &end);
        if (end == p)
            continue;
        if (rel_tol == 0 ? x == v : fabs(x - v) <= rel_tol * fabs(v))
            return 1;
        p = end - 1;
    }
    return 0;
}

/* Fails with the message shown unless `needle` occurs in `msg`. */
static inline void qf_test_mentions(const char *msg, const char *needle, const char *file,
                                    int line)
{
    if (msg == NULL || needle == NULL || strstr(msg, needle) == NULL) {
        print_error("message \"%s\" does not mention \"%s\"\n", msg ? msg : "(null)",
                    needle ? needle : "(null)");
        _fail(file, line);
    }
}
#define assert_mentions(msg, needle) qf_test_mentions((msg), (needle), __FILE__, __LINE__)

/* A small chain that runs in microseconds per step: N sheets, abrupt start. */
static inline void small_config(qf_chain_config *cfg, long layers)
{
    assert_int_equal(qf_chain_config_init(cfg), QF_OK);
    cfg->units = QF_CHAIN_UNITS_REDUCED; /* the reduced reference set, m = f0 = k = a = 1 */
    assert_int_equal(qf_chain_config_set(cfg, "layers", (double)layers), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "ramp_time", 0), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "average_time", 5), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "duration", 2), QF_OK);
}

static inline qf_chain *make_chain(const qf_chain_config *cfg)
{
    qf_chain *c = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_chain_create(cfg, &c, msg, sizeof msg), QF_OK, msg);
    assert_non_null(c);
    return c;
}

QF_TEST_DEFINE_HASH_OF(chain)

static inline qf_observation observe(const qf_chain *c)
{
    qf_observation o;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    assert_int_equal(qf_chain_observe(c, &o), QF_OK);
    return o;
}

#endif
