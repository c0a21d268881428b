/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Where the prefactor on the wear estimate came from, as the wear and engine commands say. */
#ifndef QF_CLI_PREFACTOR_H
#define QF_CLI_PREFACTOR_H

#include <math.h>

#include "quasifluid/qf_wear.h"

/* "given" (the parameter prefactor), "montecarlo" (measured at creation) or "analytic" (1). */
static inline const char *cli_prefactor_source(const qf_wear_config *cfg)
{
    if (!isnan(cfg->prefactor))
        return "given";
    return cfg->model == QF_WEAR_MONTECARLO ? "montecarlo" : "analytic";
}

#endif
