/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The MCA parameter table: names, SI units, defaults, bounds and docs. Defaults are the
 * paper's Table 1 steel and its Fig. 2 case (sigma_0 = 552 MPa, P = 382.5 MPa, V0 = 5 m/s,
 * d = 2.5 nm); the names of the material rows are shared with the wear estimator.
 */
#include <math.h>
#include <stddef.h>

#include "core/message.h"
#include "core/params.h"
#include "mca_config.h"

/* The magnitudes that set the derived constants (c_s, omega_max, the pair stiffness, the
 * automaton's mass m and moment of inertia J = m d^2/8, proportional to rho d^4 t_z) lie
 * within 1e-24 to 1e24 of their SI unit: their products, J^2 in the stability limit among
 * them, then stay finite and normal in double precision (1e-25 is the last decade that
 * does; any physical or reduced-unit material is far inside). */
#define MAG_LO 1e-24
#define MAG_HI 1e24

#define ROW(name_, unit_, kind_, flags_, def_, lo_, hi_, choices_, doc_)                        \
    {                                                                                           \
        #name_, unit_, doc_, kind_, flags_, def_, lo_, hi_, choices_,                           \
            offsetof(qf_mca_config, name_)                                                      \
    }

static const qf_param_def mca_params[] = {
    ROW(youngs_modulus, "Pa", QF_PARAM_REAL, QF_GE_LE, 206e9, MAG_LO, MAG_HI, NULL,
        "Young's modulus E of the automata's material"),
    ROW(poisson_ratio, "1", QF_PARAM_REAL, QF_GT, 0.3, -1, 0.5, NULL,
        "Poisson's ratio nu (3-D; the 2-D domain is in plane strain)"),
    ROW(density, "kg/m^3", QF_PARAM_REAL, QF_GE_LE, 7800, MAG_LO, MAG_HI, NULL,
        "mass density rho"),
    ROW(elastic_limit, "Pa", QF_PARAM_REAL, QF_GT, 306e6, 0, QF_INF, NULL,
        "elastic limit sigma_y1 (plasticity)"),
    ROW(yield_stress, "Pa", QF_PARAM_REAL, QF_GT, 480e6, 0, QF_INF, NULL,
        "yield stress sigma_y2 (plasticity)"),
    ROW(yield_strain, "1", QF_PARAM_REAL, QF_GT, 0.015, 0, 1, NULL,
        "strain eps_y2 at the yield stress (plasticity)"),
    ROW(ultimate_strength, "Pa", QF_PARAM_REAL, QF_GT, 552e6, 0, QF_INF, NULL,
        "ultimate strength sigma_0 (plasticity; fracture with pair_switching)"),
    ROW(breaking_strain, "1", QF_PARAM_REAL, QF_GT, 0.04, 0, 1, NULL,
        "breaking strain eps_c (plasticity; fracture with pair_switching)"),
    ROW(viscosity, "Pa*s", QF_PARAM_REAL, QF_GE, 0.41, 0, QF_INF, NULL,
        "effective viscosity eta of the viscous force between unlinked contacting automata"),
    ROW(diameter, "m", QF_PARAM_REAL, QF_GE_LE, 2.5e-9, MAG_LO, MAG_HI, NULL,
        "diameter d of the (monodisperse) automata"),
    ROW(columns, "1", QF_PARAM_INTEGER, QF_GE_LE, 40, 3, 1e7, NULL,
        "automata per row (periodic in x: at least 3; columns x rows <= 2^24)"),
    ROW(rows, "1", QF_PARAM_INTEGER, QF_GE_LE, 40, 4, 1e7, NULL,
        "rows of automata (periodic boundary: even; columns x rows <= 2^24)"),
    ROW(thickness, "m", QF_PARAM_REAL, QF_GE_LE | QF_PARAM_NAN_IS_AUTO, NAN, MAG_LO, MAG_HI,
        NULL,
        "out-of-plane thickness t_z; auto = diameter"),
    ROW(velocity, "m/s", QF_PARAM_REAL, QF_GT, 5, -QF_INF, QF_INF, NULL,
        "sliding velocity V0 of the rigid top row (friction boundary), |V0| <= 0.1 c_s"),
    ROW(ramp_time, "s", QF_PARAM_REAL, QF_GE, 1e-9, 0, QF_INF, NULL,
        "time over which the top velocity rises linearly from 0 (0 = abrupt start)"),
    ROW(pressure, "Pa", QF_PARAM_REAL, QF_GT, 382.5e6, 0, QF_INF, NULL,
        "normal pressure P on the top row: constant force P*L_x*t_z"),
    ROW(dt, "s", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "time step; auto = 0.5 x min(elastic, viscous) stability limit"),
    ROW(boundary, "", QF_PARAM_CHOICE, QF_GE, 0, 0, 1, "friction|periodic",
        "friction: fixed bottom row, driven rigid top row, periodic x; periodic: x and y"),
    ROW(viscous_forces, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 0, 1, NULL,
        "1: viscous forces between unlinked contacting automata; 0: none (no cost)"),
    ROW(rotation, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 0, 1, NULL,
        "1: rotational degrees of freedom and torques; 0: automata do not rotate"),
    ROW(pair_switching, "1", QF_PARAM_INTEGER, QF_GE_LE, 0, 0, 1, NULL,
        "1: linked pairs break (breaking_strain; with plasticity also ultimate_strength) and "
        "unlinked pairs weld (weld_overlap, weld_stress); 0: fixed pairs (no cost)"),
    ROW(top_mass_factor, "1", QF_PARAM_REAL, QF_GT, 10, 0, QF_INF, NULL,
        "mass of the rigid top row in y as a multiple of one row's mass"),
    ROW(seed, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 1, 4294967295.0, NULL,
        "seed of the handle's mt19937 generator, 1 to 2^32-1 (all distinct streams)"),
    ROW(skin, "m", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "Verlet skin of the contact lists (< d/2); auto = 0.1 d"),
    ROW(velocity_noise, "m/s", QF_PARAM_REAL, QF_GE, 0, 0, QF_INF, NULL,
        "amplitude of uniform random initial velocities of the free automata (<= 0.1 c_s)"),
    ROW(length, "m", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "domain length L_x; given, it sets columns = round(L_x/d); auto = columns x d"),
    ROW(height, "m", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "domain height L_y; given, it sets rows = round(L_y/(d sqrt(3)/2)) (even if periodic)"),
    ROW(plasticity, "", QF_PARAM_CHOICE, QF_GE_LE, 0, 0, 2, "none|radial_return|pair",
        "none: elastic automata (no cost); radial_return: von Mises plasticity of each "
        "automaton with the hardening curve of elastic_limit ... breaking_strain; pair: each "
        "linked pair a bar of the material on the same uniaxial curve (shear elastic)"),
    ROW(weld_overlap, "1", QF_PARAM_REAL, QF_GT, 0.005, 0, 0.5, NULL,
        "pair_switching: an unlinked pair welds when its overlap r0 - r is at least this "
        "fraction h_w/r0 of r0 (and weld_stress holds)"),
    ROW(weld_stress, "Pa", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF, NULL,
        "pair_switching: an unlinked pair welds when its compressive normal stress is at least "
        "sigma_w (and weld_overlap holds); auto = elastic_limit"),
    /* The rough interface (mca_scene.c, docs/mca-scene.md). */
    ROW(roughness, "1", QF_PARAM_REAL, QF_GE_LE, 0, 0, 10, NULL,
        "rms height of each of the two facing surfaces in units of the diameter (friction "
        "boundary): automata above the lower body's and below the upper body's self-affine "
        "profile are removed; 0: flat interface"),
    ROW(roughness_hurst, "1", QF_PARAM_REAL, QF_PARAM_UPPER_INCLUSIVE, 0.8, 0, 1, NULL,
        "Hurst exponent H of the two surfaces (power spectrum q^(-1-2H) between the roll-off "
        "at length/4 and the shortest wavelength 4 diameters)"),
    ROW(roughness_seed, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 1, 4294967295.0, NULL,
        "seed of the generator of the two surfaces, 1 to 2^32-1 (independent of seed)"),
    /* The absorbing band (mca_band.c, docs/mca-scene.md). */
    ROW(absorbing_rows, "1", QF_PARAM_INTEGER, QF_GE_LE, 0, 0, 1e7, NULL,
        "rows above the base whose automata are damped, in the lower body's bulk (friction "
        "boundary); 0: no band (no cost)"),
    ROW(absorbing_rate, "1/s", QF_PARAM_REAL, QF_GT | QF_PARAM_NAN_IS_AUTO, NAN, 0, QF_INF,
        NULL,
        "damping rate of the band at the base, falling linearly to 0 at its top; auto = 2 c_p "
        "/ (absorbing_rows x row pitch)"),
};

const qf_param_table qf_mca_param_table = {
    "mca",
    mca_params,
    sizeof mca_params / sizeof mca_params[0],
    sizeof(qf_mca_config),
    offsetof(qf_mca_config, plasticity), /* the first release's struct: up to last_error */
    offsetof(qf_mca_config, last_error),
};

QF_DEFINE_CONFIG_FUNCTIONS(mca, qf_mca_param_table)

qf_status qf_mca_config_validate(qf_mca_config *cfg)
{
    if (cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_mca_config full;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_status status = qf_mca_resolve(cfg, &full, msg, sizeof msg);
    if (status != QF_OK)
        qf_message_copy(qf_params_error_buffer(&qf_mca_param_table, cfg),
                        QF_ERROR_MESSAGE_SIZE, msg);
    return status;
}

qf_status qf_mca_config_set_strength_grade(qf_mca_config *cfg, double sigma_y2)
{
    if (cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    char *buffer = qf_params_error_buffer(&qf_mca_param_table, cfg);
    if (buffer == NULL)
        return QF_ERR_ABI_MISMATCH;
    if (!isfinite(sigma_y2) || !(sigma_y2 > 0))
        return qf_message_set(buffer, QF_ERROR_MESSAGE_SIZE, QF_ERR_OUT_OF_RANGE,
                              "mca strength grade sigma_y2 = %g Pa: must be finite and > 0 "
                              "(Table 1 grades: 80e6, 160e6, ..., 480e6 Pa)",
                              sigma_y2);
    cfg->yield_stress = sigma_y2;
    cfg->elastic_limit = 0.6375 * sigma_y2;
    cfg->ultimate_strength = 1.15 * sigma_y2;
    return QF_OK;
}
