/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Copy-out of the size-prefixed public structs (observations, statistics, results): every
 * such struct starts with its size_t struct_size, which the caller sets to the size it was
 * compiled with, so that an older, smaller struct keeps working. */
#ifndef QF_CORE_SIZED_H
#define QF_CORE_SIZED_H

#include <stddef.h>

#include "quasifluid/qf_common.h"

/* Copies the first dst->struct_size bytes of `full` (a struct of full_size bytes) into dst,
 * keeping dst's struct_size; QF_ERR_ABI_MISMATCH (dst unchanged) when that size is smaller
 * than the size field or larger than full_size. */
qf_status qf_sized_copy_out(void *dst, const void *full, size_t full_size);

#endif
