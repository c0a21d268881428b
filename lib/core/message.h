/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writing per-handle error messages: bounded, never printed. */
#ifndef QF_CORE_MESSAGE_H
#define QF_CORE_MESSAGE_H

#include <stddef.h>

#include "quasifluid/qf_common.h"

#if defined(__GNUC__)
#define QF_PRINTF_LIKE(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define QF_PRINTF_LIKE(fmt, args)
#endif

/** Formats a message into `buffer` (may be NULL) of `size` bytes and returns `status`. */
qf_status qf_message_set(char *buffer, size_t size, qf_status status, const char *format, ...)
    QF_PRINTF_LIKE(4, 5);

/** Copies `source` into `buffer` of `size` bytes, truncating; NULL buffer is ignored. */
void qf_message_copy(char *buffer, size_t size, const char *source);

#endif
