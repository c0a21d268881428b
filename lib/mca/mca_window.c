/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The domain's arrays handed to the profile window (mca_window.h). */
#include <math.h>

#include "core/message.h"
#include "mca_window.h"

qf_status qf_mca_window_layout(const qf_mca *m, mca_profile_layout *l, char *msg,
                               size_t msg_size)
{
    if (!m->coeffs.friction)
        return qf_message_set(msg, msg_size, QF_ERR_NOT_SUPPORTED,
                              "mca profiles: boundary = periodic has no sliding interface; "
                              "they need boundary = friction");
    *l = (mca_profile_layout){.n = m->n,
                              .bins = (size_t)m->cfg.rows,
                              .origin = 0.0,
                              .pitch = m->coeffs.d * sqrt(3.0) / 2.0,
                              .mass = m->coeffs.m,
                              .inertia = m->coeffs.rotation ? m->coeffs.J : 0.0,
                              .y0 = m->y0,
                              .body = m->body,
                              .row = m->row,
                              .rows = (size_t)m->cfg.rows};
    return QF_OK;
}

void qf_mca_window_sample(const qf_mca *m, mca_profile_sample *s)
{
    *s = (mca_profile_sample){.time = m->scalars.time,
                              .y = m->y,
                              .vx = m->vx,
                              .vy = m->vy,
                              .omega = m->coeffs.rotation ? m->omega : NULL,
                              .plastic_strain = m->plastic_strain};
}
