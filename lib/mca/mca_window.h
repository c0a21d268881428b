/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A domain seen by the profile window (mca_window.c): its layout and its current sample. */
#ifndef QF_MCA_WINDOW_H
#define QF_MCA_WINDOW_H

#include "mca_domain.h"
#include "mca_profile.h"

/* Bins one row high centred on the rows of the packing (as QF_MCA_VELOCITY_PROFILE), the
 * automata's initial heights, bodies and rows. QF_ERR_NOT_SUPPORTED for the periodic
 * boundary (no sliding interface; its heights wrap). */
qf_status qf_mca_window_layout(const qf_mca *m, mca_profile_layout *layout, char *msg,
                               size_t msg_size);
/* The domain now; without pair switching no break or weld counters. */
void qf_mca_window_sample(const qf_mca *m, mca_profile_sample *sample);

#endif
