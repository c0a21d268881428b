/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file quasifluid.h
 * @brief Umbrella header of libquasifluid: include this one.
 */
#ifndef QUASIFLUID_QUASIFLUID_H
#define QUASIFLUID_QUASIFLUID_H

#include "qf_common.h"
#include "qf_chain.h"
#include "qf_mca.h"
#include "qf_surface.h"
#include "qf_wear.h"

#endif /* QUASIFLUID_QUASIFLUID_H */
