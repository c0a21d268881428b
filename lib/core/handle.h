/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What every model's handle keeps alike: the host's callbacks, the busy flag of a call in
 * progress and the last error message; and the calls that set and check them. */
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
    char last_error[QF_ERROR_MESSAGE_SIZE];
} qf_handle;

/* No callbacks, an observer every step when one is set, not busy, no message. */
void qf_handle_init(qf_handle *h, const char *noun);

/* Formats the handle's last error and returns status. */
qf_status qf_handle_fail(qf_handle *h, qf_status status, const char *format, ...)
    QF_PRINTF_LIKE(3, 4);

/* QF_OK, or QF_ERR_BUSY ("<what>: the <noun> is busy ...") while a stepping call runs. */
qf_status qf_handle_idle(qf_handle *h, const char *what);

/* The setters of the public API, refused while busy (what names the public function). */
qf_status qf_handle_set_drive(qf_handle *h, qf_drive_fn fn, void *user, const char *what);
qf_status qf_handle_set_observer(qf_handle *h, qf_observe_fn fn, void *user, uint64_t every_n_steps,
                                 const char *what);

/* QF_OK for a finite duration >= 0 s, else QF_ERR_OUT_OF_RANGE ("<what>: duration = <d> s: must
 * be finite and >= 0"): the argument of every model's advance. */
qf_status qf_handle_check_duration(qf_handle *h, const char *what, double duration);

/* 1 when an observer is set and due after step `step` (a multiple of its period). */
int qf_handle_observer_due(const qf_handle *h, uint64_t step);

/* Hands obs to the observer after `unit` (a "step", an "update") number `step`: QF_OK when it
 * returns 0, QF_STOPPED when it returns > 0, QF_ERR_ABORTED with the message "observe
 * callback returned <r> after <unit> <step>" when it returns < 0. */
qf_status qf_handle_observe(qf_handle *h, const qf_observation *obs, const char *unit,
                            uint64_t step);

#endif
