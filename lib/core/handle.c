/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "core/handle.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void qf_handle_init(qf_handle *h, const char *noun)
{
    memset(h, 0, sizeof *h);
    h->observe_every = 1;
    h->noun = noun;
}

qf_status qf_handle_fail(qf_handle *h, qf_status status, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(h->last_error, sizeof h->last_error, format, args);
    va_end(args);
    return status;
}

qf_status qf_handle_idle(qf_handle *h, const char *what)
{
    if (h->busy)
        return qf_handle_fail(h, QF_ERR_BUSY,
                              "%s: the %s is busy (called from a callback during a step)", what,
                              h->noun);
    return QF_OK;
}

qf_status qf_handle_set_drive(qf_handle *h, qf_drive_fn fn, void *user, const char *what)
{
    qf_status status = qf_handle_idle(h, what);
    if (status != QF_OK)
        return status;
    h->drive_fn = fn;
    h->drive_user = user;
    return QF_OK;
}

qf_status qf_handle_set_observer(qf_handle *h, qf_observe_fn fn, void *user, uint64_t every_n_steps,
                                 const char *what)
{
    qf_status status = qf_handle_idle(h, what);
    if (status != QF_OK)
        return status;
    if (every_n_steps == 0)
        return qf_handle_fail(h, QF_ERR_OUT_OF_RANGE, "%s: every_n_steps = 0: must be >= 1", what);
    h->observe_fn = fn;
    h->observe_user = user;
    h->observe_every = every_n_steps;
    return QF_OK;
}

int qf_handle_observer_due(const qf_handle *h, uint64_t step)
{
    return h->observe_fn != NULL && step % h->observe_every == 0;
}

qf_status qf_handle_observe(qf_handle *h, const qf_observation *obs, const char *unit,
                            uint64_t step)
{
    int r = h->observe_fn(obs, h->observe_user);
    if (r > 0)
        return QF_STOPPED;
    if (r < 0)
        return qf_handle_fail(h, QF_ERR_ABORTED, "observe callback returned %d after %s %llu", r,
                              unit, (unsigned long long)step);
    return QF_OK;
}

qf_status qf_handle_check_duration(qf_handle *h, const char *what, double duration)
{
    if (!isfinite(duration) || duration < 0)
        return qf_handle_fail(h, QF_ERR_OUT_OF_RANGE,
                              "%s: duration = %g s: must be finite and >= 0", what, duration);
    return QF_OK;
}
