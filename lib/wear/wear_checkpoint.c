/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The wear estimator's checkpoint: its state as a table of fields for the core format
 * (docs/checkpoint.md): the accumulators (time, step, worn depth, the last update's rate and
 * inputs), the inputs of the next step, the prefactor, the generator, the last Monte Carlo
 * run (its result and exit times), the liner profile of the last engine run and the
 * gas-pressure table in use. The table is installed again through the same checks as a
 * host's table after a load.
 */
#include <math.h>
#include <stdlib.h>

#include "core/checkpoint.h"
#include "wear_internal.h"

QF_CKPT_SPAN_FN(generator, qf_wear, w, gsl_rng_state(w->rng), gsl_rng_size(w->rng))

QF_CKPT_SPAN_FN(exit_times, qf_wear, w, w->exit_times, w->exit_count)
static qf_status resize_exit_times(void *h, size_t count)
{
    qf_wear *w = h;
    double *p = count ? realloc(w->exit_times, count * sizeof *p) : NULL;
    if (count && p == NULL)
        return QF_ERR_OUT_OF_MEMORY;
    if (!count)
        free(w->exit_times);
    w->exit_times = p;
    w->exit_count = count;
    return QF_OK;
}

QF_CKPT_SPAN_FN(profile_y, qf_wear, w, w->profile_y, w->profile_count)
QF_CKPT_SPAN_FN(profile_rate, qf_wear, w, w->profile_rate, w->profile_count)
/* The profile arrays hold profile_points; an engine run fills that many or none. */
static qf_status resize_profile(void *h, size_t count)
{
    qf_wear *w = h;
    if (count != 0 && count != (size_t)w->cfg.profile_points)
        return QF_ERR_FORMAT;
    w->profile_count = count;
    return QF_OK;
}

QF_CKPT_SPAN_FN(table_angle, qf_wear, w, w->table_angle, w->table_count)
QF_CKPT_SPAN_FN(table_pressure, qf_wear, w, w->table_pressure, w->table_count)
/* The table's arrays take the saved values; the restore installs them through the checks. */
static qf_status resize_table(void *h, size_t count)
{
    qf_wear *w = h;
    if (count < 2 || count > QF_WEAR_TABLE_MAX_ROWS)
        return QF_ERR_FORMAT;
    double *a = realloc(w->table_angle, count * sizeof *a);
    if (a == NULL)
        return QF_ERR_OUT_OF_MEMORY;
    w->table_angle = a;
    double *p = realloc(w->table_pressure, count * sizeof *p);
    if (p == NULL)
        return QF_ERR_OUT_OF_MEMORY;
    w->table_pressure = p;
    w->table_count = count;
    return QF_OK;
}

#define M(name, type, member) QF_CKPT_MEMBER(name, type, qf_wear, member)

static const qf_ckpt_field wear_fields[] = {
    M("time", QF_CKPT_F64, st.time),
    M("step", QF_CKPT_U64, st.step),
    M("worn_depth", QF_CKPT_F64, st.worn_depth),
    M("wear_velocity", QF_CKPT_F64, st.wear_velocity),
    M("last_velocity", QF_CKPT_F64, st.last.velocity),
    M("last_pressure", QF_CKPT_F64, st.last.pressure),
    M("last_layer_depth", QF_CKPT_F64, st.last.layer_depth),
    M("input_velocity", QF_CKPT_F64, in.velocity),
    M("input_pressure", QF_CKPT_F64, in.pressure),
    M("input_layer_depth", QF_CKPT_F64, in.layer_depth),
    M("observed_depth", QF_CKPT_F64, observed_depth),
    M("prefactor", QF_CKPT_F64, prefactor),
    QF_CKPT_ARRAY("generator_mt19937", QF_CKPT_BYTES, generator),
    M("mc_struct_size", QF_CKPT_SIZE, mc_last.struct_size),
    M("mc_particles", QF_CKPT_U64, mc_last.particles),
    M("mc_cells", QF_CKPT_U64, mc_last.cells),
    M("mc_dimension", QF_CKPT_U64, mc_last.dimension),
    M("mc_total_steps", QF_CKPT_U64, mc_last.total_steps),
    /* zone_length .. prefactor_stderr: the result's 13 doubles */
    QF_CKPT_MEMBERS("mc_values", QF_CKPT_F64, qf_wear, mc_last.zone_length, 13),
    QF_CKPT_RESIZABLE("mc_exit_times", QF_CKPT_F64, exit_times, resize_exit_times),
    QF_CKPT_RESIZABLE("profile_y", QF_CKPT_F64, profile_y, resize_profile),
    QF_CKPT_RESIZABLE("profile_rate", QF_CKPT_F64, profile_rate, resize_profile),
    QF_CKPT_RESIZABLE("pressure_table_angle", QF_CKPT_F64, table_angle, resize_table),
    QF_CKPT_RESIZABLE("pressure_table_pressure", QF_CKPT_F64, table_pressure, resize_table),
};

_Static_assert(offsetof(qf_wear_mc_result, prefactor_stderr) -
                       offsetof(qf_wear_mc_result, zone_length) ==
                   12 * sizeof(double),
               "mc_values: the Monte Carlo result's doubles are 13 consecutive fields");

QF_DEFINE_CHECKPOINT_HANDLE_OPS(wear)

static qf_status restored(void *handle, char *msg, size_t msg_size)
{
    qf_wear *w = handle;
    size_t n = w->table_count;
    double *a = malloc(n * sizeof *a), *p = malloc(n * sizeof *p);
    qf_status status = a && p ? QF_OK : QF_ERR_OUT_OF_MEMORY;
    if (status == QF_OK) {
        for (size_t i = 0; i < n; i++) {
            a[i] = w->table_angle[i];
            p[i] = w->table_pressure[i];
        }
        status = qf_wear_set_pressure_table(w, a, p, n);
    }
    free(a);
    free(p);
    if (status != QF_OK)
        return qf_message_set(
            msg, msg_size, status == QF_ERR_OUT_OF_MEMORY ? status : QF_ERR_FORMAT,
            "wear checkpoint refused: its pressure table: %s", qf_wear_last_error(w));
    if (w->mc_last.struct_size != 0 && w->mc_last.struct_size != sizeof w->mc_last)
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "wear checkpoint refused: mc_struct_size = %zu (0 or %zu)",
                              w->mc_last.struct_size, sizeof w->mc_last);
    if (!isfinite(w->st.time) || !isfinite(w->st.worn_depth))
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "wear checkpoint refused: time = %g s, worn_depth = %g m", w->st.time,
                              w->st.worn_depth);
    w->core.last_error[0] = '\0';
    return QF_OK;
}

static const qf_ckpt_model wear_checkpoint = {
    "wear",
    &qf_wear_param_table,
    wear_fields,
    sizeof wear_fields / sizeof wear_fields[0],
    qf_wear_ckpt_create,
    qf_wear_ckpt_destroy,
    restored,
    NULL,
    NULL,
};

QF_DEFINE_CHECKPOINT_FUNCTIONS(wear, wear_checkpoint)
