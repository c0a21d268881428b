/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Run-time version and the sizes of the shared public structs (for bindings' mirrors). */
#include "quasifluid/qf_common.h"

const char *qf_version_string(void) { return QF_VERSION_STRING; }

int qf_version_number(void) { return QF_VERSION_NUMBER; }

int qf_abi_version(void) { return QF_ABI_VERSION; }

size_t qf_observation_size(void) { return sizeof(qf_observation); }

size_t qf_drive_size(void) { return sizeof(qf_drive); }

size_t qf_param_info_size(void) { return sizeof(qf_param_info); }
