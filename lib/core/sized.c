/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "core/sized.h"

#include <string.h>

qf_status qf_sized_copy_out(void *dst, const void *full, size_t full_size)
{
    size_t size;
    memcpy(&size, dst, sizeof size);
    if (size < sizeof(size_t) || size > full_size)
        return QF_ERR_ABI_MISMATCH;
    memcpy((char *)dst + sizeof size, (const char *)full + sizeof size, size - sizeof size);
    return QF_OK;
}
