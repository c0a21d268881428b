/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The wear estimator's accumulators read and set by the host: time, step and worn depth. They
 * are the whole of what an update adds to; the inputs and their rate come from the updates
 * (qf_wear_update, qf_wear_update_inputs, the drive), and the rest of the state (the
 * generator, the Monte Carlo and engine results, the pressure table) only through a
 * checkpoint. Setting them is qf_wear_reset to any state an accumulation could have reached.
 */
#include <math.h>
#include <stddef.h>

#include "core/sized.h"
#include "wear_internal.h"

size_t qf_wear_accumulators_size(void) { return sizeof(qf_wear_accumulators); }

qf_status qf_wear_accumulators_get(const qf_wear *w, qf_wear_accumulators *acc)
{
    if (w == NULL || acc == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_wear_accumulators full = {.struct_size = sizeof full,
                                 .time = w->st.time,
                                 .step = w->st.step,
                                 .worn_depth = w->st.worn_depth};
    return qf_sized_copy_out(acc, &full, sizeof full);
}

qf_status qf_wear_accumulators_set(qf_wear *w, const qf_wear_accumulators *acc)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&w->core, "qf_wear_accumulators_set");
    if (status != QF_OK)
        return status;
    if (acc == NULL)
        return qf_handle_fail(&w->core, QF_ERR_NULL_ARGUMENT,
                              "qf_wear_accumulators_set: accumulators is NULL");
    /* The first release's fields are needed; fields appended later and missing from an older
     * caller's struct would keep their values. */
    size_t first = offsetof(qf_wear_accumulators, worn_depth) + sizeof acc->worn_depth;
    if (acc->struct_size < first || acc->struct_size > sizeof *acc)
        return qf_handle_fail(&w->core, QF_ERR_ABI_MISMATCH,
                              "qf_wear_accumulators_set: struct_size = %zu, must be %zu to %zu "
                              "bytes",
                              acc->struct_size, first, sizeof *acc);
    if (!(isfinite(acc->time) && acc->time >= 0))
        return qf_handle_fail(&w->core, QF_ERR_OUT_OF_RANGE,
                              "qf_wear_accumulators_set: time = %g s: must be finite and >= 0",
                              acc->time);
    if (!(isfinite(acc->worn_depth) && acc->worn_depth >= 0))
        return qf_handle_fail(&w->core, QF_ERR_OUT_OF_RANGE,
                              "qf_wear_accumulators_set: worn_depth = %g m: must be finite and "
                              ">= 0",
                              acc->worn_depth);
    w->st.time = acc->time;
    w->st.step = acc->step;
    w->st.worn_depth = acc->worn_depth;
    return QF_OK;
}
