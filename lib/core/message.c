/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "message.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

qf_status qf_message_set(char *buffer, size_t size, qf_status status, const char *format, ...)
{
    if (buffer != NULL && size > 0) {
        va_list args;
        va_start(args, format);
        vsnprintf(buffer, size, format, args);
        va_end(args);
    }
    return status;
}

void qf_message_copy(char *buffer, size_t size, const char *source)
{
    if (buffer == NULL || size == 0)
        return;
    if (source == NULL)
        source = "";
    size_t n = strlen(source);
    if (n >= size)
        n = size - 1;
    memcpy(buffer, source, n);
    buffer[n] = '\0';
}
