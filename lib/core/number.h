/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Strict parsing of one number token of a text file, shared by the readers of every model. */
#ifndef QF_CORE_NUMBER_H
#define QF_CORE_NUMBER_H

#include <stddef.h>

/* Longest token accepted (characters); longer ones are refused, not cut. */
#define QF_NUMBER_TOKEN_MAX 63

typedef enum qf_number_result {
    QF_NUMBER_OK = 0,
    QF_NUMBER_SYNTAX,     /* not a whole decimal (or hexadecimal) number */
    QF_NUMBER_NOT_FINITE, /* inf or nan written out */
    QF_NUMBER_OVERFLOW,   /* magnitude above the largest double */
    QF_NUMBER_UNDERFLOW,  /* non-zero, but below the smallest subnormal: it would read as 0 */
    QF_NUMBER_TOO_LONG
} qf_number_result;

/* Parses the whole token p[0..len) as a finite double (subnormals included). */
qf_number_result qf_number_parse(const char *p, size_t len, double *out);

/* What is wrong with a token, as the end of a sentence ("is not a number"). */
const char *qf_number_problem(qf_number_result r);

#endif
