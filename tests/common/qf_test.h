/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Test helpers shared by every suite. cmocka 1.1.5 has no floating-point assertion, so this
 * is the project's one: |actual - expected| <= abs_tol + rel_tol * |expected|.
 */
#ifndef QF_TEST_H
#define QF_TEST_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <cmocka.h>

/** Fails the test unless actual is within abs_tol + rel_tol*|expected| of expected. */
#define assert_close(actual, expected, abs_tol, rel_tol)                                       \
    qf_test_assert_close((actual), (expected), (abs_tol), (rel_tol), #actual, __FILE__,        \
                         __LINE__)

static inline void qf_test_fail_msg(const char *msg, const char *file, int line)
{
    print_error("%s\n", msg);
    _fail(file, line);
}

static inline void qf_test_assert_close(double actual, double expected, double abs_tol,
                                        double rel_tol, const char *what, const char *file,
                                        int line)
{
    double tol = abs_tol + rel_tol * fabs(expected);
    if (!(fabs(actual - expected) <= tol)) {
        char msg[512];
        snprintf(msg, sizeof msg,
                 "%s = %.17g, expected %.17g within %.3g (abs %.3g + rel %.3g); diff %.3g",
                 what, actual, expected, tol, abs_tol, rel_tol, fabs(actual - expected));
        qf_test_fail_msg(msg, file, line);
    }
}

/** Fails unless status == expected, printing both names and the handle's message. */
#define assert_status(status, expected, message)                                               \
    do {                                                                                       \
        qf_status qf_s_ = (status);                                                            \
        if (qf_s_ != (expected)) {                                                             \
            print_error("status %s (%d), expected %s: %s\n", qf_status_name(qf_s_), (int)qf_s_, \
                        qf_status_name(expected), (message));                                  \
            fail();                                                                            \
        }                                                                                      \
    } while (0)

#endif
