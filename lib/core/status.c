/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Status names and descriptions, generated from the one X-macro list in qf_common.h. */
#include "quasifluid/qf_common.h"

const char *qf_status_string(qf_status status)
{
    switch (status) {
#define QF_STATUS_TEXT_(name, value, text) \
    case name:                              \
        return text;
        QF_STATUS_LIST(QF_STATUS_TEXT_)
#undef QF_STATUS_TEXT_
    }
    return "unknown status code";
}

const char *qf_status_name(qf_status status)
{
    switch (status) {
#define QF_STATUS_NAME_(name, value, text) \
    case name:                              \
        return #name;
        QF_STATUS_LIST(QF_STATUS_NAME_)
#undef QF_STATUS_NAME_
    }
    return NULL;
}
