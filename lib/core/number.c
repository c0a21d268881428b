/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * One number token, parsed with strtod and checked whole. strtod reports ERANGE both for a
 * result that underflowed to zero and for an exact subnormal such as 4e-320, which is a
 * valid double: only the first is refused (it would silently read as 0).
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "number.h"

qf_number_result qf_number_parse(const char *p, size_t len, double *out)
{
    if (len == 0)
        return QF_NUMBER_SYNTAX;
    if (len > QF_NUMBER_TOKEN_MAX)
        return QF_NUMBER_TOO_LONG;
    char buf[QF_NUMBER_TOKEN_MAX + 1];
    memcpy(buf, p, len);
    buf[len] = '\0';
    char *end;
    errno = 0;
    double v = strtod(buf, &end);
    int range = errno == ERANGE;
    if (end != buf + len)
        return QF_NUMBER_SYNTAX;
    if (isnan(v) || (isinf(v) && !range))
        return QF_NUMBER_NOT_FINITE;
    if (isinf(v))
        return QF_NUMBER_OVERFLOW;
    if (range && v == 0)
        return QF_NUMBER_UNDERFLOW;
    *out = v;
    return QF_NUMBER_OK;
}

const char *qf_number_problem(qf_number_result r)
{
    switch (r) {
    case QF_NUMBER_OK:
        return "is a number";
    case QF_NUMBER_NOT_FINITE:
        return "is not a finite number";
    case QF_NUMBER_OVERFLOW:
        return "overflows: its magnitude is above the largest double, 1.8e308";
    case QF_NUMBER_UNDERFLOW:
        return "underflows: it is not zero but below the smallest double, 4.9e-324";
    case QF_NUMBER_TOO_LONG:
        return "is longer than 63 characters";
    default:
        return "is not a number";
    }
}
