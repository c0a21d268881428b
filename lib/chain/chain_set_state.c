/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A host's own state for the chain: positions or velocities of all sheets set at once, e.g.
 * the exact start of another program's run. What the chain derives from them (the verlet
 * scheme's accelerations, the adaptive integrators' history) is made afresh, and the
 * averaging window starts again at the new state; time, step and the ledgers go on.
 */
#include <math.h>
#include <string.h>

#include "chain_internal.h"

qf_status qf_chain_set_array(qf_chain *c, int which, const double *values, size_t count)
{
    if (c == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&c->core, "qf_chain_set_array");
    if (status != QF_OK)
        return status;
    if (values == NULL)
        return qf_handle_fail(&c->core, QF_ERR_NULL_ARGUMENT,
                              "qf_chain_set_array: values is NULL");
    if (which != QF_CHAIN_POSITIONS && which != QF_CHAIN_VELOCITIES)
        return qf_handle_fail(&c->core, QF_ERR_INVALID_ARGUMENT,
                              "qf_chain_set_array: array %d cannot be set (positions %d and "
                              "velocities %d can)",
                              which, QF_CHAIN_POSITIONS, QF_CHAIN_VELOCITIES);
    size_t n1 = c->co.n + 1;
    const char *name = which == QF_CHAIN_POSITIONS ? "positions" : "velocities";
    if (count != n1)
        return qf_handle_fail(&c->core, QF_ERR_INVALID_ARGUMENT,
                              "qf_chain_set_array: %zu %s for a chain of %zu sheets", count,
                              name, n1);
    for (size_t i = 0; i < n1; i++)
        if (!isfinite(values[i]))
            return qf_handle_fail(&c->core, QF_ERR_OUT_OF_RANGE,
                                  "qf_chain_set_array: %s[%zu] = %g: must be finite", name, i,
                                  values[i]);
    /* the velocity drive prescribes the top sheet's velocity */
    if (which == QF_CHAIN_VELOCITIES && c->co.velocity_drive && values[0] != c->v[0])
        return qf_handle_fail(&c->core, QF_ERR_INVALID_ARGUMENT,
                              "qf_chain_set_array: velocities[0] = %g m/s, but the velocity "
                              "drive prescribes the top sheet's %g m/s now",
                              values[0], c->v[0]);
    memcpy(which == QF_CHAIN_POSITIONS ? c->x : c->v, values, n1 * sizeof *values);
    qf_chain_verlet_prepare(c);
    qf_chain_gsl_reset(c);
    qf_chain_ring_reset(c);
    return QF_OK;
}
