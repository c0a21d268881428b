/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Multiversioned clones (AVX-512, AVX2, baseline) of the chain's vectorisable loops. ISO C's
 * fixed operation order (no contraction, no reassociation) gives the same bits in every
 * clone. */
#ifndef QF_CHAIN_SIMD_H
#define QF_CHAIN_SIMD_H

#if defined(QF_HAVE_TARGET_CLONES)
#define QF_MULTIVERSIONED __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", \
                                                       "default")))
#else
#define QF_MULTIVERSIONED
#endif

#endif
