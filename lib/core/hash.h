/* SPDX-License-Identifier: GPL-3.0-or-later */
/* FNV-1a 64-bit hash of byte ranges, for the state hashes that pin reproducible runs. */
#ifndef QF_CORE_HASH_H
#define QF_CORE_HASH_H

#include <stddef.h>
#include <stdint.h>

#define QF_HASH_INIT UINT64_C(0xcbf29ce484222325)

/** Folds `size` bytes at `data` into `hash` and returns the new value. */
uint64_t qf_hash_bytes(uint64_t hash, const void *data, size_t size);

#endif
