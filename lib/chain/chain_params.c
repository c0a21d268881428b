/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The chain's parameter table: the one source of truth for names, SI units, defaults, bounds
 * and docs. The defaults are the reduced-unit reference case of docs/physics-chain.md §4 (m = f0 = k = a = 1 with
 * period 2*pi, gamma = 0.1, v = 50, N = 60), an underdamped chain that forms a layer.
 */
#include <math.h>
#include <stddef.h>

#include "chain_internal.h"
#include "core/message.h"
#include "core/params.h"

#define ROW(name_, unit_, kind_, flags_, def_, lo_, hi_, choices_, doc_)                        \
    {                                                                                           \
        #name_, unit_, doc_, kind_, flags_, def_, lo_, hi_, choices_,                           \
            offsetof(qf_chain_config, name_)                                                    \
    }

static const qf_param_def chain_params[] = {
    ROW(layers, "1", QF_PARAM_INTEGER, QF_GE_LE, 60, 0, 1e9, NULL,
        "number N of sheets between the top sheet and the rigid base"),
    ROW(sheet_mass, "kg/m^2", QF_PARAM_REAL, QF_GT, 1, 0, QF_INF, NULL,
        "mass m of one sheet per unit area"),
    ROW(amplitude, "Pa", QF_PARAM_REAL, QF_GT, 1, 0, QF_INF, NULL,
        "amplitude f0 of the periodic interaction stress between neighbouring sheets"),
    ROW(period, "m", QF_PARAM_REAL, QF_GT, 2 * QF_PI, 0, QF_INF, NULL,
        "period 2*pi/k of the interaction in the sliding direction"),
    ROW(spacing, "m", QF_PARAM_REAL, QF_GT, 1, 0, QF_INF, NULL,
        "distance a between sheets; layer_depth = spacing x sliding interfaces"),
    ROW(damping, "Pa*s/m", QF_PARAM_REAL, QF_GE, 0.1, 0, QF_INF, NULL,
        "damping alpha on the relative velocity of neighbouring sheets (eta = alpha*a)"),
    ROW(bottom_damping, "Pa*s/m", QF_PARAM_REAL, QF_GE | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF,
        NULL, "dashpot alpha1 from the last sheet to the base; auto = sqrt(m*f0*k), matched"),
    ROW(bottom_interface, "", QF_PARAM_CHOICE, QF_GE_LE, 0, 0, 1, "spring|sinusoid",
        "interface to the base: unbreakable spring f0*k*x or the same sinusoid"),
    ROW(pressure, "Pa", QF_PARAM_REAL, QF_GT, 1, 0, QF_INF, NULL,
        "normal pressure P; friction_coefficient = shear_stress / P"),
    ROW(drive, "", QF_PARAM_CHOICE, QF_GE_LE, 0, 0, 1, "velocity|stress",
        "drive of the top sheet: prescribed velocity or applied shear stress"),
    ROW(velocity, "m/s", QF_PARAM_REAL, QF_GT, 50, -QF_INF, QF_INF, NULL,
        "sliding velocity V0 of the top sheet (velocity drive)"),
    ROW(ramp_time, "s", QF_PARAM_REAL, QF_GE, 3000, 0, QF_INF, NULL,
        "time over which the drive rises linearly from 0 (0 = abrupt start)"),
    ROW(shear_stress, "Pa", QF_PARAM_REAL, QF_GT, 0, -QF_INF, QF_INF, NULL,
        "shear stress applied to the free top sheet (stress drive)"),
    ROW(integrator, "", QF_PARAM_CHOICE, QF_GE_LE, 0, 0, 4, "verlet|rk4|rkf45|rk8pd|msbdf",
        "time integrator: verlet, rk4 (fixed step), rkf45, rk8pd (adaptive), msbdf (implicit)"),
    ROW(dt, "s", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "step or output interval; auto = min(0.5 stable limit, 0.02/omega0, 0.25/(k*|V0|))"),
    ROW(rtol, "1", QF_PARAM_REAL, QF_GT | QF_PARAM_UPPER_INCLUSIVE, 1e-8, 0, 1, NULL,
        "relative tolerance of the adaptive and implicit integrators"),
    ROW(atol, "m", QF_PARAM_REAL, QF_GT, 1e-10, 0, QF_INF, NULL,
        "absolute tolerance of the adaptive and implicit integrators (m and m/s)"),
    ROW(duration, "s", QF_PARAM_REAL, QF_GT, 12000, 0, QF_INF, NULL,
        "time span integrated by qf_chain_run (and the command-line program)"),
    ROW(average_time, "s", QF_PARAM_REAL, QF_GT, 3000, 0, QF_INF, NULL,
        "trailing window of the time averages (slip rates, profile, shear stress)"),
    ROW(initial_noise, "m", QF_PARAM_REAL, QF_GE, 0, 0, QF_INF, NULL,
        "amplitude of uniform random initial displacements of the free sheets"),
    ROW(seed, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 1, 4294967295.0, NULL,
        "seed of the handle's mt19937 generator, 1 to 2^32-1 (all distinct streams)"),
};

const qf_param_table qf_chain_param_table = {
    "chain",
    chain_params,
    sizeof chain_params / sizeof chain_params[0],
    sizeof(qf_chain_config),
    sizeof(qf_chain_config), /* the first release's struct: nothing older exists */
    offsetof(qf_chain_config, last_error),
};

QF_DEFINE_CONFIG_FUNCTIONS(chain, qf_chain_param_table)

qf_status qf_chain_config_validate(qf_chain_config *cfg)
{
    if (cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_chain_config full;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_status status = qf_chain_resolve(cfg, &full, msg, sizeof msg);
    if (status != QF_OK) {
        char *buffer = qf_params_error_buffer(&qf_chain_param_table, cfg);
        qf_message_copy(buffer, QF_ERROR_MESSAGE_SIZE, msg);
    }
    return status;
}
