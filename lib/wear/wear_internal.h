/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The wear estimator's private state, shared by the files of lib/wear/. */
#ifndef QF_WEAR_INTERNAL_H
#define QF_WEAR_INTERNAL_H

#include <gsl/gsl_interp.h>
#include <gsl/gsl_rng.h>

#include "core/handle.h"
#include "core/message.h"
#include "core/params.h"
#include "quasifluid/qf_wear.h"

extern const qf_param_table qf_wear_param_table;

/* Sampling of the built-in gas-pressure trace (points per cycle, ends included). */
#define QF_WEAR_BUILTIN_TABLE_POINTS 721

/* Limits of a pressure table read from text (wear_table.c): rows and bytes. */
#define QF_WEAR_TABLE_MAX_ROWS 1000000
#define QF_WEAR_TABLE_MAX_BYTES (64 << 20)

/* The current inputs of the accumulation and the estimate (layer_depth NaN = per source). */
typedef struct wear_inputs {
    double velocity, pressure, layer_depth;
} wear_inputs;

typedef struct wear_state {
    double time;
    uint64_t step;
    double worn_depth;
    double wear_velocity; /* of the last update */
    wear_inputs last;     /* inputs of the last update */
} wear_state;

struct qf_wear {
    qf_wear_config cfg;
    wear_inputs in;        /* inputs for qf_wear_step (config, then the drive's) */
    double observed_depth; /* layer depth of the last observation (source observed) */
    double prefactor;      /* 1, or measured by the Monte Carlo (model montecarlo) */
    wear_state st;
    qf_handle core; /* callbacks, busy flag, last error */
    gsl_rng *rng;
    double *exit_times; /* of the last Monte Carlo run */
    size_t exit_count;
    qf_wear_mc_result mc_last; /* struct_size 0 until a run */
    /* gas-pressure trace: angles (rad) and pressures (Pa) over one cycle */
    double *table_angle, *table_pressure;
    size_t table_count;
    gsl_interp *interp;
    gsl_interp_accel *accel;
    double *profile_y, *profile_rate; /* liner profile of the last engine run */
    size_t profile_count;
};

/* wear_params.c: full validation of a config. */
qf_status qf_wear_resolve(const qf_wear_config *cfg, qf_wear_config *full, char *msg,
                          size_t msg_size);

/* wear_estimate.c: the closed form; checks the inputs and names the bad one in msg. */
qf_status qf_wear_closed_form(const qf_wear_config *cfg, double prefactor, double velocity,
                              double pressure, double layer_depth, qf_wear_estimate *est,
                              char *msg, size_t msg_size);
/* Layer depth per source at speed |v| (observed: `observed`). */
double qf_wear_depth_for(const qf_wear_config *cfg, double speed, double observed);

/* wear_mc.c: `who` opens every message: what asked for the run, as its caller would name it
 * (the model choice at creation, or the function called). */
qf_status qf_wear_mc_run(qf_wear *w, qf_wear_mc_result *res, const char *who, char *msg,
                         size_t msg_size);

/* wear_engine.c */
qf_status qf_wear_engine_init(qf_wear *w);
void qf_wear_engine_free(qf_wear *w);

#endif
