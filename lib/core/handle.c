/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "core/handle.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

void qf_handle_init(qf_handle *h, const char *noun)
{
    memset(h, 0, sizeof *h);
    h->observe_every = 1;
    h->noun = noun;
    h->drive_unit = "step";
}

qf_status qf_handle_fail(qf_handle *h, qf_status status, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(h->last_error, sizeof h->last_error, format, args);
    va_end(args);
    return status;
}

static qf_status refuse_busy(qf_handle *h, const char *what)
{
    if (h->busy)
        return qf_handle_fail(h, QF_ERR_BUSY,
                              "%s: the %s is busy (called from a callback during a step)", what,
                              h->noun);
    return QF_OK;
}

qf_status qf_handle_idle(qf_handle *h, const char *what)
{
    qf_status status = refuse_busy(h, what);
    if (status == QF_OK)
        h->last_error[0] = '\0';
    return status;
}

qf_status qf_handle_set_drive(qf_handle *h, qf_drive_fn fn, void *user, const char *what)
{
    qf_status status = refuse_busy(h, what);
    if (status != QF_OK)
        return status;
    h->drive_fn = fn;
    h->drive_user = user;
    return QF_OK;
}

qf_status qf_handle_set_observer(qf_handle *h, qf_observe_fn fn, void *user, uint64_t every_n_steps,
                                 const char *what)
{
    qf_status status = refuse_busy(h, what);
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

/* The return contract of both callbacks: 0 continue, > 0 stop, < 0 abort with a message
 * ("<which> callback returned <r> <when> <unit> <step>"). */
static qf_status callback_answer(qf_handle *h, int r, const char *which, const char *when,
                                 const char *unit, uint64_t step)
{
    if (r > 0)
        return QF_STOPPED;
    if (r < 0)
        return qf_handle_fail(h, QF_ERR_ABORTED, "%s callback returned %d %s %s %llu", which, r,
                              when, unit, (unsigned long long)step);
    return QF_OK;
}

qf_status qf_handle_observe(qf_handle *h, const qf_observation *obs, const char *unit,
                            uint64_t step)
{
    return callback_answer(h, h->observe_fn(obs, h->observe_user), "observe", "after", unit,
                           step);
}

qf_status qf_handle_check_duration(qf_handle *h, const char *what, double duration)
{
    if (!isfinite(duration) || duration < 0)
        return qf_handle_fail(h, QF_ERR_OUT_OF_RANGE,
                              "%s: duration = %g s: must be finite and >= 0", what, duration);
    return QF_OK;
}

/* 2^-42 = 1 / QF_MAX_STEPS_PER_CALL: the smallest step, relative to the time it ends at,
 * that the clock (a double) keeps to 1/1024 of the step (its spacing is at most 2^-52 |t|). */
#define CLOCK_RESOLUTION 0x1p-42

static qf_status check_end(qf_handle *h, const char *what, double t0, double t_end, double dt)
{
    if (!isfinite(t_end))
        return qf_handle_fail(h, QF_ERR_OUT_OF_RANGE,
                              "%s: the call would end at t = %g s (from t = %g s in steps of "
                              "dt = %g s): must be finite",
                              what, t_end, t0, dt);
    if (dt > 0 && !(dt >= CLOCK_RESOLUTION * fabs(t_end)))
        return qf_handle_fail(h, QF_ERR_OUT_OF_RANGE,
                              "%s: dt = %g s is below the resolution of the clock at t = %g s: "
                              "must be >= 2^-42 t = %g s",
                              what, dt, t_end, CLOCK_RESOLUTION * fabs(t_end));
    return QF_OK;
}

static qf_status over_budget(qf_handle *h, const char *what, double span, double dt,
                             double count)
{
    return qf_handle_fail(h, QF_ERR_OUT_OF_RANGE,
                          "%s: %g s in steps of dt = %g s is %.15g steps: a call takes at most "
                          "2^42 = %llu steps (advance in shorter spans)",
                          what, span, dt, count, (unsigned long long)QF_MAX_STEPS_PER_CALL);
}

qf_status qf_handle_count_steps(qf_handle *h, const char *what, double t0, double t_end,
                                double dt, uint64_t *steps)
{
    *steps = 0;
    double span = t_end - t0;
    if (!(span > 0))
        return check_end(h, what, t0, t_end, 0.0);
    /* Counted up front: summed step times drift by rounding, and a tolerance on the
     * remainder would add a spurious sliver step. */
    double count = ceil(span / dt - 1e-6);
    if (isfinite(t_end) && !(count <= (double)QF_MAX_STEPS_PER_CALL))
        return over_budget(h, what, span, dt, count);
    qf_status status = check_end(h, what, t0, t_end, dt);
    if (status != QF_OK)
        return status;
    *steps = count >= 1 ? (uint64_t)count : 1;
    return QF_OK;
}

qf_status qf_handle_check_steps(qf_handle *h, const char *what, double t0, uint64_t n,
                                double dt)
{
    if (n > QF_MAX_STEPS_PER_CALL)
        return qf_handle_fail(h, QF_ERR_OUT_OF_RANGE,
                              "%s: n = %llu steps: a call takes at most 2^42 = %llu steps",
                              what, (unsigned long long)n,
                              (unsigned long long)QF_MAX_STEPS_PER_CALL);
    return n == 0 ? QF_OK : check_end(h, what, t0, t0 + (double)n * dt, dt);
}

qf_status qf_handle_drive(qf_handle *h, qf_drive *d, const char *unit, uint64_t step,
                          double time)
{
    d->struct_size = sizeof *d;
    d->step = step;
    d->time = time;
    h->drive_unit = unit;
    int busy = h->busy;
    h->busy = 1;
    int r = h->drive_fn(d, h->drive_user);
    h->busy = busy;
    return callback_answer(h, r, "drive", "before", unit, step);
}

qf_status qf_handle_drive_refuse(qf_handle *h, const qf_drive *d, const char *name,
                                 double value, const char *si, const char *rule, ...)
{
    char why[QF_ERROR_MESSAGE_SIZE];
    va_list args;
    va_start(args, rule);
    vsnprintf(why, sizeof why, rule, args);
    va_end(args);
    return qf_handle_fail(h, QF_ERR_INVALID_ARGUMENT, "drive callback set %s = %g%s%s before %s "
                          "%llu: %s", name, value, *si ? " " : "", si, h->drive_unit,
                          (unsigned long long)d->step, why);
}

void qf_handle_blank_observation(qf_observation *o)
{
    /* Every field after step is a double: fill them all, whatever their number. */
    _Static_assert((sizeof(qf_observation) - offsetof(qf_observation, time)) % sizeof(double) ==
                       0,
                   "the fields of qf_observation after step are doubles");
    const double nan = NAN;
    memset(o, 0, offsetof(qf_observation, time));
    for (size_t at = offsetof(qf_observation, time); at < sizeof *o; at += sizeof nan)
        memcpy((char *)o + at, &nan, sizeof nan);
    o->struct_size = sizeof *o;
}
