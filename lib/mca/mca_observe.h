/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What an MCA domain reports (mca_observe.c). */
#ifndef QF_MCA_OBSERVE_H
#define QF_MCA_OBSERVE_H

#include "mca_domain.h"

/* The observation of the domain as it is. */
void qf_mca_fill_observation(const qf_mca *m, qf_observation *o);

#endif
