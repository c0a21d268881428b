/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What every model's handle keeps alike: the host's callbacks, the busy flag of a call in
 * progress and the last error message; and the calls that set and check them, the protocol
 * of both callbacks and the step budget of a stepping call. */
#ifndef QF_CORE_HANDLE_H
#define QF_CORE_HANDLE_H

#include <stdarg.h>
#include <stdint.h>

#include "core/message.h"
#include "quasifluid/qf_common.h"

typedef struct qf_handle {
    qf_drive_fn drive_fn;
    void *drive_user;
    qf_observe_fn observe_fn;
    void *observe_user;
    uint64_t observe_every; /* call the observer after every this many steps (>= 1) */
    int busy;               /* a stepping call is running (its callbacks may call back) */
    const char *noun;       /* what the handle is, for messages ("chain", "surface", ...) */
    const char *drive_unit; /* what the last drive call came before ("step", "update") */
    char last_error[QF_ERROR_MESSAGE_SIZE];
} qf_handle;

/* No callbacks, an observer every step when one is set, not busy, no message. */
void qf_handle_init(qf_handle *h, const char *noun);

/* Formats the handle's last error and returns status. */
qf_status qf_handle_fail(qf_handle *h, qf_status status, const char *format, ...)
    QF_PRINTF_LIKE(3, 4);

/* QF_OK, or QF_ERR_BUSY ("<what>: the <noun> is busy ...") while a stepping call runs. Every
 * call that steps or changes a model starts with it, so QF_OK also clears the last error
 * (the callback setters below leave it: a host may swap callbacks around a call and read
 * the call's message after). */
qf_status qf_handle_idle(qf_handle *h, const char *what);

/* The setters of the public API, refused while busy (what names the public function); they
 * keep the last error. */
qf_status qf_handle_set_drive(qf_handle *h, qf_drive_fn fn, void *user, const char *what);
qf_status qf_handle_set_observer(qf_handle *h, qf_observe_fn fn, void *user, uint64_t every_n_steps,
                                 const char *what);

/* QF_OK for a finite duration >= 0 s, else QF_ERR_OUT_OF_RANGE ("<what>: duration = <d> s: must
 * be finite and >= 0"): the argument of every model's advance. */
qf_status qf_handle_check_duration(qf_handle *h, const char *what, double duration);

/* The steps of dt (> 0) that take a call from t0 to t_end, the last one shortened to land on
 * t_end (a span within 1e-6 of a step of a whole number of steps takes that number; any other
 * span > 0 at least one): QF_OK with *steps; QF_ERR_OUT_OF_RANGE naming the numbers when the
 * end is not finite, the count exceeds QF_MAX_STEPS_PER_CALL, or dt is below the clock's
 * resolution at t_end (dt < 2^-42 |t_end|: t + dt would lose more than 1/1024 of the step). */
qf_status qf_handle_count_steps(qf_handle *h, const char *what, double t0, double t_end,
                                double dt, uint64_t *steps);

/* The same checks for n steps of dt (>= 0) from t0, n <= QF_MAX_STEPS_PER_CALL. */
qf_status qf_handle_check_steps(qf_handle *h, const char *what, double t0, uint64_t n,
                                double dt);

/* Hands d (the model's current boundary conditions; struct_size, step and time are set
 * here) to the drive callback before `unit` ("step", "update") number `step`, the handle
 * busy meanwhile: QF_OK when it returns 0 (d then holds what it set, for the model to
 * check), QF_STOPPED when > 0, QF_ERR_ABORTED with the message "drive callback returned <r>
 * before <unit> <step>" when < 0. */
qf_status qf_handle_drive(qf_handle *h, qf_drive *d, const char *unit, uint64_t step,
                          double time);

/* QF_ERR_INVALID_ARGUMENT for a value the drive callback set: "drive callback set <name> =
 * <value> <si> before <unit> <d->step>: " and the rule (a printf format). */
qf_status qf_handle_drive_refuse(qf_handle *h, const qf_drive *d, const char *name,
                                 double value, const char *si, const char *rule, ...)
    QF_PRINTF_LIKE(6, 7);

/* An observation that says nothing yet: struct_size set, step 0, every other field NaN
 * (every field after step is a double, so a field appended later is NaN too until a model
 * knows it). Each model starts its observation from it. */
void qf_handle_blank_observation(qf_observation *o);

/* 1 when an observer is set and due after step `step` (a multiple of its period). */
int qf_handle_observer_due(const qf_handle *h, uint64_t step);

/* Hands obs to the observer after `unit` (a "step", an "update") number `step`: QF_OK when it
 * returns 0, QF_STOPPED when it returns > 0, QF_ERR_ABORTED with the message "observe
 * callback returned <r> after <unit> <step>" when it returns < 0. */
qf_status qf_handle_observe(qf_handle *h, const qf_observation *obs, const char *unit,
                            uint64_t step);

#endif
