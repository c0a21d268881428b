/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The chain's parameter table: the one source of truth for names, SI units, defaults, bounds
 * and docs. The rows that depend on the unit system are `auto` (NaN) here and resolved in
 * chain_units.c: with units = material (default) from the material rows, a grade of the
 * paper's Table 1 steel on 40 nm sheets; with units = reduced the reference case of
 * docs/physics-chain.md §4 (m = f0 = k = a = 1, period 2*pi, gamma = 0.1, v = 50, N = 60).
 * The material rows carry the names the MCA table gives the same quantities.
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
    ROW(sheet_mass, "kg/m^2", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "mass m of one sheet per unit area; auto = density x diameter (material), 1 (reduced)"),
    ROW(amplitude, "Pa", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "amplitude f0 of the periodic interaction stress between neighbouring sheets; auto = "
        "ultimate_strength (material), 1 (reduced)"),
    ROW(period, "m", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "period 2*pi/k of the interaction in the sliding direction; auto = 2*pi with f0*k = "
        "G/diameter, G = E/(2(1+nu)) (material), 2*pi (reduced)"),
    ROW(spacing, "m", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "distance a between sheets; layer_depth = spacing x sliding interfaces; auto = "
        "diameter (material), 1 (reduced)"),
    ROW(damping, "Pa*s/m", QF_PARAM_REAL, QF_GE | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "damping alpha on the relative velocity of neighbouring sheets (eta = alpha*a); auto = "
        "viscosity/diameter (material), 0.1 (reduced)"),
    ROW(bottom_damping, "Pa*s/m", QF_PARAM_REAL, QF_GE | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF,
        NULL, "dashpot alpha1 from the last sheet to the base; auto = sqrt(m*f0*k), matched"),
    ROW(bottom_interface, "", QF_PARAM_CHOICE, QF_GE_LE, 0, 0, 1, "spring|sinusoid",
        "interface to the base: unbreakable spring f0*k*x or the same sinusoid"),
    ROW(pressure, "Pa", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "normal pressure P; friction_coefficient = shear_stress / P; auto = 60e6 (material: 3/4 "
        "of the grade's yield stress 80 MPa), 1 (reduced)"),
    ROW(drive, "", QF_PARAM_CHOICE, QF_GE_LE, 0, 0, 1, "velocity|stress",
        "drive of the top sheet: prescribed velocity or applied shear stress"),
    ROW(velocity, "m/s", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, -QF_INF, QF_INF, NULL,
        "sliding velocity V0 of the top sheet (velocity drive); auto = 30 (material), 50 "
        "(reduced)"),
    ROW(ramp_time, "s", QF_PARAM_REAL, QF_GE | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "time over which the drive rises linearly from 0 (0 = abrupt start); auto = 3000/omega0"),
    ROW(shear_stress, "Pa", QF_PARAM_REAL, QF_GT, 0, -QF_INF, QF_INF, NULL,
        "shear stress applied to the free top sheet (stress drive)"),
    ROW(integrator, "", QF_PARAM_CHOICE, QF_GE_LE, 0, 0, 5,
        "verlet|rk4|rkf45|rk8pd|msbdf|dop853",
        "time integrator: verlet, rk4 (fixed step), rkf45, rk8pd (GSL, adaptive), msbdf (GSL, "
        "implicit), dop853 (adaptive 8th order, vectorised)"),
    ROW(dt, "s", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "step (verlet, rk4) or output interval (adaptive); auto = min(0.5 stable limit, "
        "0.02/omega0, 0.25/(k*|V0|)) for verlet and rk4, none for the adaptive integrators "
        "(a step is one of their own accepted steps)"),
    ROW(rtol, "1", QF_PARAM_REAL, QF_GT | QF_PARAM_UPPER_INCLUSIVE, 1e-8, 0, 1, NULL,
        "relative tolerance of the adaptive and implicit integrators"),
    ROW(atol, "m", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "absolute tolerance of the adaptive and implicit integrators (m and m/s); auto = 1e-10/k"),
    ROW(duration, "s", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "time span integrated by qf_chain_run (and the command-line program); auto = "
        "12000/omega0"),
    ROW(average_time, "s", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "trailing window of the time averages (slip rates, profile, shear stress); auto = "
        "3000/omega0"),
    ROW(initial_noise, "m", QF_PARAM_REAL, QF_GE, 0, 0, QF_INF, NULL,
        "amplitude of uniform random initial displacements of the free sheets"),
    ROW(seed, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 1, 4294967295.0, NULL,
        "seed of the handle's mt19937 generator, 1 to 2^32-1 (all distinct streams)"),
    ROW(units, "", QF_PARAM_CHOICE, QF_GE_LE, 0, 0, 1, "material|reduced",
        "material: the mechanical rows derived from the material rows below (SI); reduced: "
        "given directly, defaults m = f0 = k = a = 1"),
    /* The material rows are bounded to the range of real solids on the scale the mapping is
     * for (an atomic layer to a micrometre): outside it the derived chain has no finite rate
     * or needs more steps than a call may take, and the error would name a derived row. */
    ROW(diameter, "m", QF_PARAM_REAL, QF_GE_LE | QF_PARAM_NAN_IS_AUTO, NAN, 1e-10, 1e-6, NULL,
        "size d of the automata one sheet stands for (units=material); auto = 40e-9"),
    ROW(density, "kg/m^3", QF_PARAM_REAL, QF_GE_LE | QF_PARAM_NAN_IS_AUTO, NAN, 100, 1e5, NULL,
        "mass density rho (units=material); auto = 7800"),
    ROW(youngs_modulus, "Pa", QF_PARAM_REAL, QF_GE_LE | QF_PARAM_NAN_IS_AUTO, NAN, 1e6, 1e13,
        NULL,
        "Young's modulus E (units=material); auto = 206e9"),
    ROW(poisson_ratio, "1", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, -1, 0.5, NULL,
        "Poisson's ratio nu (units=material); auto = 0.3"),
    ROW(ultimate_strength, "Pa", QF_PARAM_REAL, QF_GE_LE | QF_PARAM_NAN_IS_AUTO, NAN, 1e6, 1e11,
        NULL, "ultimate strength sigma0, the interfaces' limiting shear stress (units=material); "
        "auto = 92e6"),
    ROW(viscosity, "Pa*s", QF_PARAM_REAL, QF_GE_LE | QF_PARAM_NAN_IS_AUTO, NAN, 0, 100, NULL,
        "effective viscosity eta between sheets (units=material); auto = 0.41"),
};

const qf_param_table qf_chain_param_table = {
    "chain",
    chain_params,
    sizeof chain_params / sizeof chain_params[0],
    sizeof(qf_chain_config),
    offsetof(qf_chain_config, units), /* the first struct: before units and the material */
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
