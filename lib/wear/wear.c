/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The wear handle: creation, the closed form at the handle's inputs, host-driven
 * accumulation of the worn depth with drive and observe callbacks, and the busy lock. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/hash.h"
#include "core/sized.h"
#include "wear_internal.h"

size_t qf_wear_estimate_size(void) { return sizeof(qf_wear_estimate); }
size_t qf_wear_mc_result_size(void) { return sizeof(qf_wear_mc_result); }
size_t qf_wear_engine_point_size(void) { return sizeof(qf_wear_engine_point); }
size_t qf_wear_engine_result_size(void) { return sizeof(qf_wear_engine_result); }

/*
 * The closed form at one set of inputs, as every entry point uses it: h NaN = per
 * layer_depth_source; `zero_ok`: an observed depth of 0 (no sliding layer) wears nothing.
 */
static qf_status rate_at(const qf_wear *w, double v, double p, double h, int zero_ok,
                         qf_wear_estimate *e, char *msg, size_t msg_size)
{
    double depth = isnan(h) ? qf_wear_depth_for(&w->cfg, fabs(v), w->observed_depth) : h;
    if (!(zero_ok && depth == 0))
        return qf_wear_closed_form(&w->cfg, w->prefactor, v, p, depth, e, msg, msg_size);
    qf_status status =
        qf_wear_closed_form(&w->cfg, w->prefactor, v, p, w->cfg.layer_depth, e, msg, msg_size);
    e->layer_depth = 0;
    e->wear_velocity = 0;
    e->paper_wear_velocity = 0;
    return status;
}

/* The rate and inputs of the state at the handle's current inputs (creation, reset). */
static qf_status current_rate(qf_wear *w, char *msg, size_t msg_size)
{
    qf_wear_estimate e;
    qf_status status = rate_at(w, w->in.velocity, w->in.pressure, w->in.layer_depth,
                               w->in.layer_depth == 0, &e, msg, msg_size);
    if (status != QF_OK)
        return status;
    w->st.wear_velocity = e.wear_velocity;
    w->st.last.velocity = w->in.velocity;
    w->st.last.pressure = w->in.pressure;
    w->st.last.layer_depth = e.layer_depth;
    return QF_OK;
}

void qf_wear_destroy(qf_wear *w)
{
    if (w == NULL || w->core.busy)
        return;
    qf_wear_engine_free(w);
    if (w->rng)
        gsl_rng_free(w->rng);
    free(w->exit_times);
    free(w);
}

qf_status qf_wear_create(const qf_wear_config *cfg, qf_wear **out, char *msg, size_t msg_size)
{
    if (out == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "qf_wear_create: the handle pointer is NULL");
    *out = NULL;
    qf_wear_config full;
    qf_status status = qf_wear_resolve(cfg, &full, msg, msg_size);
    if (status != QF_OK)
        return status;
    qf_wear *w = calloc(1, sizeof *w);
    if (w == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for a wear estimator");
    w->cfg = full;
    w->in.velocity = full.velocity;
    w->in.pressure = full.pressure;
    w->in.layer_depth = NAN;
    w->observed_depth = NAN;
    w->prefactor = isnan(full.prefactor) ? 1.0 : full.prefactor;
    qf_handle_init(&w->core, "wear estimator");
    w->rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (w->rng == NULL || qf_wear_engine_init(w) != QF_OK) {
        qf_wear_destroy(w);
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for a wear estimator");
    }
    gsl_rng_set(w->rng, (unsigned long)full.seed);
    if (full.model == QF_WEAR_MONTECARLO) {
        qf_wear_mc_result res;
        res.struct_size = sizeof res;
        /* the run is what model = montecarlo asks for: a refusal names that choice */
        status = qf_wear_mc_run(w, &res, "model = montecarlo", msg, msg_size);
        if (status != QF_OK) {
            qf_wear_destroy(w);
            return status;
        }
        w->prefactor = res.prefactor;
    }
    /* The rate at the starting inputs is known before any update: observe() reports it. */
    status = current_rate(w, msg, msg_size);
    if (status != QF_OK) {
        qf_wear_destroy(w);
        return status;
    }
    *out = w;
    return QF_OK;
}

const char *qf_wear_last_error(const qf_wear *w) { return w ? w->core.last_error : ""; }

qf_status qf_wear_get_config(const qf_wear *w, qf_wear_config *cfg)
{
    if (w == NULL || cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_params_copy_out(&qf_wear_param_table, &w->cfg, cfg);
}

qf_status qf_wear_evaluate(qf_wear *w, double velocity, double pressure, double layer_depth,
                           qf_wear_estimate *est)
{
    if (w == NULL || est == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_wear_estimate full;
    full.struct_size = sizeof full;
    char msg[QF_ERROR_MESSAGE_SIZE];
    int zero_ok = w->cfg.layer_depth_source == QF_WEAR_LAYER_OBSERVED && layer_depth == 0;
    qf_status status =
        rate_at(w, velocity, pressure, layer_depth, zero_ok, &full, msg, sizeof msg);
    if (status != QF_OK)
        return qf_handle_fail(&w->core, status, "%s", msg);
    status = qf_sized_copy_out(est, &full, sizeof full);
    if (status != QF_OK)
        return qf_handle_fail(&w->core, status, "qf_wear_estimate struct_size not supported");
    return QF_OK;
}

qf_status qf_wear_estimate_get(qf_wear *w, qf_wear_estimate *est)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    /* the inputs of the last update (the config's before any): the rate observe() reports */
    return qf_wear_evaluate(w, w->in.velocity, w->in.pressure, w->in.layer_depth, est);
}

static void fill(const qf_wear *w, qf_observation *o)
{
    qf_handle_blank_observation(o); /* NaN for the stresses and energies */
    o->step = w->st.step;
    o->time = w->st.time;
    o->sliding_velocity = w->st.last.velocity;
    o->normal_stress = w->st.last.pressure;
    o->layer_depth = w->st.last.layer_depth;
    o->wear_velocity = w->st.wear_velocity;
    o->worn_depth = w->st.worn_depth;
}

qf_status qf_wear_observe(const qf_wear *w, qf_observation *obs)
{
    if (w == NULL || obs == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_observation full;
    fill(w, &full);
    return qf_sized_copy_out(obs, &full, sizeof full);
}

/* One update: checks everything first, then commits and calls the observer. */
static qf_status update_once(qf_wear *w, double v, double p, double h, double dt, int zero_ok)
{
    if (!isfinite(dt) || dt < 0)
        return qf_handle_fail(&w->core, QF_ERR_OUT_OF_RANGE,
                              "wear input 'dt' = %g s is out of range: must be finite and >= 0",
                              dt);
    qf_status status = qf_handle_check_steps(&w->core, "qf_wear_update", w->st.time, 1, dt);
    if (status != QF_OK)
        return status;
    int observed = w->cfg.layer_depth_source == QF_WEAR_LAYER_OBSERVED;
    qf_wear_estimate e;
    char msg[QF_ERROR_MESSAGE_SIZE];
    status = rate_at(w, v, p, h, zero_ok, &e, msg, sizeof msg);
    if (status != QF_OK)
        return qf_handle_fail(&w->core, status, "qf_wear_update at step %llu: %s",
                              (unsigned long long)w->st.step, msg);
    double worn = w->st.worn_depth + e.wear_velocity * dt, time = w->st.time + dt;
    if (!isfinite(worn) || !isfinite(time))
        return qf_handle_fail(&w->core, QF_ERR_OUT_OF_RANGE,
                              "qf_wear_update at step %llu: the worn depth overflows: %.6g m + "
                              "wear_velocity %.6g m/s * dt %.6g s (time %.6g s) is not a finite "
                              "number",
                              (unsigned long long)w->st.step, w->st.worn_depth, e.wear_velocity,
                              dt, w->st.time);
    if (observed && h > 0)
        w->observed_depth = h;
    w->in.velocity = v; /* one set of inputs: estimate() and later steps use these */
    w->in.pressure = p;
    w->in.layer_depth = h;
    w->st.worn_depth = worn;
    w->st.time = time;
    w->st.step++;
    w->st.wear_velocity = e.wear_velocity;
    w->st.last.velocity = v;
    w->st.last.pressure = p;
    w->st.last.layer_depth = e.layer_depth;
    if (!qf_handle_observer_due(&w->core, w->st.step))
        return QF_OK;
    qf_observation obs;
    fill(w, &obs);
    w->core.busy = 1; /* an update is not a stepping call: busy only while observed */
    status = qf_handle_observe(&w->core, &obs, "update", w->st.step);
    w->core.busy = 0;
    return status;
}

qf_status qf_wear_update_inputs(qf_wear *w, double velocity, double pressure,
                                double layer_depth, double dt)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&w->core, "qf_wear_update");
    if (status != QF_OK)
        return status;
    return update_once(w, velocity, pressure, layer_depth, dt, 0);
}

qf_status qf_wear_update(qf_wear *w, const qf_observation *obs, double dt)
{
    if (w == NULL || obs == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&w->core, "qf_wear_update");
    if (status != QF_OK)
        return status;
    /* Only the leading fields are read: an old, short record is fine. */
    if (obs->struct_size < offsetof(qf_observation, layer_depth) + sizeof(double))
        return qf_handle_fail(&w->core, QF_ERR_ABI_MISMATCH,
                              "qf_wear_update: observation struct_size = %zu is too small",
                              obs->struct_size);
    double v = isnan(obs->sliding_velocity) ? w->cfg.velocity : obs->sliding_velocity;
    double p = isnan(obs->normal_stress) ? w->cfg.pressure : obs->normal_stress;
    double h = NAN;
    if (w->cfg.layer_depth_source == QF_WEAR_LAYER_OBSERVED) {
        h = obs->layer_depth;
        if (isnan(h)) /* the one input this source exists for: no silent fallback */
            return qf_handle_fail(&w->core, QF_ERR_INVALID_ARGUMENT,
                                  "qf_wear_update at step %llu: the observation's layer_depth "
                                  "is NaN (not measured), but layer_depth_source = observed "
                                  "needs it; pass layer_depth_source = given or eq1 to use "
                                  "another depth",
                                  (unsigned long long)w->st.step);
    }
    return update_once(w, v, p, h, dt, h == 0);
}

qf_status qf_wear_set_drive(qf_wear *w, qf_drive_fn fn, void *user)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_handle_set_drive(&w->core, fn, user, "qf_wear_set_drive");
}

qf_status qf_wear_set_observer(qf_wear *w, qf_observe_fn fn, void *user, uint64_t every_n_steps)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_handle_set_observer(&w->core, fn, user, every_n_steps, "qf_wear_set_observer");
}

qf_status qf_wear_step(qf_wear *w, uint64_t n, double dt)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&w->core, "qf_wear_step");
    if (status == QF_OK && isfinite(dt) && dt >= 0) /* a bad dt: the update names it */
        status = qf_handle_check_steps(&w->core, "qf_wear_step", w->st.time, n, dt);
    if (status != QF_OK)
        return status;
    for (uint64_t i = 0; i < n && status == QF_OK; i++) {
        if (w->core.drive_fn) {
            /* The update is quasi-static, the closed form at the inputs of each update: no
             * step to keep valid. */
            qf_drive d = {.velocity = w->in.velocity,
                          .pressure = w->in.pressure,
                          .shear_stress = NAN,
                          .layer_depth = NAN};
            status = qf_handle_drive(&w->core, &d, "update", w->st.step, w->st.time);
            if (status != QF_OK)
                return status;
            /* Checked by the update, which takes them as the inputs only when it succeeds. */
            status = update_once(w, d.velocity, d.pressure, w->in.layer_depth, dt,
                                 w->in.layer_depth == 0);
        } else {
            status = update_once(w, w->in.velocity, w->in.pressure, w->in.layer_depth, dt,
                                 w->in.layer_depth == 0);
        }
    }
    return status;
}

qf_status qf_wear_reset(qf_wear *w)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&w->core, "qf_wear_reset");
    if (status != QF_OK)
        return status;
    w->st.time = 0;
    w->st.step = 0;
    w->st.worn_depth = 0; /* the inputs stay, and with them the rate observe() reports */
    return QF_OK;
}

qf_status qf_wear_state_hash(const qf_wear *w, uint64_t *hash)
{
    if (w == NULL || hash == NULL)
        return QF_ERR_NULL_ARGUMENT;
    uint64_t h = QF_HASH_INIT;
    h = qf_hash_bytes(h, &w->st.time, sizeof w->st.time);
    h = qf_hash_bytes(h, &w->st.step, sizeof w->st.step);
    h = qf_hash_bytes(h, &w->st.worn_depth, sizeof w->st.worn_depth);
    h = qf_hash_bytes(h, &w->st.wear_velocity, sizeof w->st.wear_velocity);
    h = qf_hash_bytes(h, &w->st.last, sizeof w->st.last);
    h = qf_hash_bytes(h, &w->in, sizeof w->in);
    h = qf_hash_bytes(h, &w->observed_depth, sizeof w->observed_depth);
    h = qf_hash_bytes(h, &w->prefactor, sizeof w->prefactor);
    if (w->exit_count)
        h = qf_hash_bytes(h, w->exit_times, w->exit_count * sizeof *w->exit_times);
    if (w->profile_count)
        h = qf_hash_bytes(h, w->profile_rate, w->profile_count * sizeof *w->profile_rate);
    *hash = h;
    return QF_OK;
}
