/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The wear estimator's parameter table: the one source of truth for names, SI units,
 * defaults, bounds and docs. The material is the one the MCA domain and eq. (1) default to,
 * the steel grade of the paper's Table 1 (sigma_y = sigma_y2 = 480 MPa, sigma_0 = 552 MPa,
 * eta = 0.41 Pa s), so that an MCA observation at its default pressure (382.5 MPa, the
 * paper's Fig. 2) is a valid input (P < sigma_y); a grey-iron liner is yield_stress = 250 MPa.
 * The rest is the engine input set of docs/physics-wear.md §2 and §6: h = 20 nm, P = 1 MPa,
 * L = 1.5 mm, S = 86 mm, lambda = 0.3, 3000 rpm; ring tension 0.25 MPa, 6 MPa gas peak behind the ring, a 0.4 mm
 * loaded band of the ring face, half the load in boundary contact mid-stroke, the film
 * collapsing below 2 m/s.
 */
#include <math.h>
#include <stddef.h>

#include "core/message.h"
#include "core/params.h"
#include "wear_internal.h"

#define ROW(name_, unit_, kind_, flags_, def_, lo_, hi_, choices_, doc_)                        \
    {                                                                                           \
        #name_, unit_, doc_, kind_, flags_, def_, lo_, hi_, choices_,                           \
            offsetof(qf_wear_config, name_)                                                     \
    }

#define DEG (QF_PI / 180.0)
#define AUTO QF_PARAM_NAN_IS_AUTO

static const qf_param_def wear_params[] = {
    ROW(velocity, "m/s", QF_PARAM_REAL, QF_GT, 10, 0, QF_INF, NULL,
        "sliding velocity v of the two bodies"),
    ROW(pressure, "Pa", QF_PARAM_REAL, QF_GT, 1e6, 0, QF_INF, NULL,
        "nominal normal pressure P (must stay below yield_stress)"),
    ROW(yield_stress, "Pa", QF_PARAM_REAL, QF_GT, 480e6, 0, QF_INF, NULL,
        "yield stress sigma_y of the softer body (default: the MCA's Table 1 steel grade; grey "
        "cast iron: 250 MPa)"),
    ROW(zone_length, "m", QF_PARAM_REAL, QF_GT, 1.5e-3, 0, QF_INF, NULL,
        "size L of the friction zone along the sliding direction (must exceed the layer depth)"),
    ROW(layer_depth, "m", QF_PARAM_REAL, QF_GT, 20e-9, 0, QF_INF, NULL,
        "depth h of the quasi-fluid layer = particle size and jump length (source given)"),
    ROW(layer_depth_source, "", QF_PARAM_CHOICE, QF_GE, 0, 0, 2, "given|eq1|observed",
        "h from: layer_depth, eq. (1) h = viscosity*|v|/ultimate_strength, or observations"),
    ROW(viscosity, "Pa*s", QF_PARAM_REAL, QF_GT, 0.41, 0, QF_INF, NULL,
        "effective viscosity eta of the layer for eq. (1)"),
    ROW(ultimate_strength, "Pa", QF_PARAM_REAL, QF_GT, 552e6, 0, QF_INF, NULL,
        "ultimate strength sigma_0 for eq. (1)"),
    ROW(contact_fraction, "1", QF_PARAM_REAL, QF_PARAM_UPPER_INCLUSIVE | AUTO, NAN, 0, 1, NULL,
        "real-contact fraction c; auto = Bowden-Tabor P/yield_stress, or a host's value"),
    ROW(hardness, "Pa", QF_PARAM_REAL, QF_GT | AUTO, NAN, 0, QF_INF, NULL,
        "hardness H for Archard's law; auto = 3*yield_stress"),
    ROW(archard_coefficient, "1", QF_PARAM_REAL, QF_GT | AUTO, NAN, 0, QF_INF, NULL,
        "Archard coefficient K for the comparison rate K*P*v/H; auto = the equivalent K"),
    ROW(model, "", QF_PARAM_CHOICE, QF_GE, 0, 0, 1, "analytic|montecarlo",
        "wear velocity used: the paper's estimate, or it times the Monte Carlo prefactor"),
    ROW(particles, "1", QF_PARAM_INTEGER, QF_GE_LE, 10000, 1, 1e12, NULL,
        "Monte Carlo particles (walkers) per run"),
    ROW(seed, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 1, 4294967295.0, NULL,
        "seed of the handle's mt19937 generator, 1 to 2^32-1 (all distinct streams)"),
    ROW(dimension, "1", QF_PARAM_INTEGER, QF_GE_LE, 1, 1, 2, NULL,
        "dimension of the Monte Carlo zone: 1 ([0, L]) or 2 ([0, L]^2)"),
    ROW(mc_start, "", QF_PARAM_CHOICE, QF_GE, 0, 0, 1, "uniform|centre",
        "where Monte Carlo particles are seeded: uniformly (renewed layer) or at the centre"),
    ROW(max_particle_steps, "1", QF_PARAM_REAL, QF_GT, 2e9, 0, QF_INF, NULL,
        "budget of expected jumps per Monte Carlo run (particles*M^2/4); larger runs are refused"),
    ROW(stroke, "m", QF_PARAM_REAL, QF_GT, 0.086, 0, QF_INF, NULL,
        "piston stroke S; crank radius r = S/2"),
    ROW(rod_length, "m", QF_PARAM_REAL, QF_GT, 0.043 / 0.3, 0, QF_INF, NULL,
        "connecting-rod length l; lambda = r/l must be < 1 (default lambda = 0.3)"),
    ROW(rpm, "1/min", QF_PARAM_REAL, QF_GT, 3000, 0, QF_INF, NULL,
        "crank speed n in revolutions per minute"),
    ROW(cycle, "", QF_PARAM_CHOICE, QF_GE, 0, 0, 1, "four_stroke|two_stroke",
        "engine cycle: gas-pressure trace period 4*pi or 2*pi, firing TDC at crank angle 0"),
    ROW(ring_pressure, "Pa", QF_PARAM_REAL, QF_GT, 0.25e6, 0, QF_INF, NULL,
        "ring-liner contact pressure from the ring's own tension (0.12-0.25 MPa)"),
    ROW(ring_width, "m", QF_PARAM_REAL, QF_GT, 0.4e-3, 0, QF_INF, NULL,
        "loaded contact band b of the ring face = friction-zone length L (engine), m"),
    ROW(gas_pressure_peak, "Pa", QF_PARAM_REAL, QF_GE, 6e6, 0, QF_INF, NULL,
        "peak of the built-in gas pressure behind the ring (0 = motored, no gas load)"),
    ROW(gas_peak_angle, "rad", QF_PARAM_REAL, QF_GT, 15 * DEG, -QF_INF, QF_INF, NULL,
        "crank angle of the built-in gas-pressure peak after firing TDC"),
    ROW(gas_peak_width, "rad", QF_PARAM_REAL, QF_GT, 25 * DEG, 0, 2 * QF_PI, NULL,
        "standard deviation (crank angle) of the built-in gaussian gas-pressure peak"),
    ROW(boundary_fraction, "1", QF_PARAM_REAL, QF_GE_LE, 0.5, 0, 1, NULL,
        "share of the ring load in solid (boundary) contact at speeds >> film_velocity"),
    ROW(film_velocity, "m/s", QF_PARAM_REAL, QF_GE, 2.0, 0, QF_INF, NULL,
        "speed below which the oil film collapses to full boundary contact (0 = never)"),
    ROW(crank_steps, "1", QF_PARAM_INTEGER, QF_GE_LE, 3600, 36, 1e7, NULL,
        "crank-angle steps per revolution in the engine cycle integral"),
    ROW(profile_points, "1", QF_PARAM_INTEGER, QF_GE_LE, 401, 3, 1e6, NULL,
        "points of the liner wear profile from -b/2 to S + b/2"),
    ROW(prefactor, "1", QF_PARAM_REAL, QF_GT | AUTO, NAN, 0, QF_INF, NULL,
        "O(1) factor on the paper's estimate; auto = 1 (analytic) or the Monte Carlo's "
        "(montecarlo); a value (e.g. measured on a small zone) is applied as given"),
};

const qf_param_table qf_wear_param_table = {
    "wear",
    wear_params,
    sizeof wear_params / sizeof wear_params[0],
    sizeof(qf_wear_config),
    offsetof(qf_wear_config, prefactor), /* the first fields, up to last_error */
    offsetof(qf_wear_config, last_error),
};

QF_DEFINE_CONFIG_FUNCTIONS(wear, qf_wear_param_table)

/* The combinations the per-field bounds cannot express. */
static qf_status check_combinations(const qf_wear_config *c, char *msg, size_t n)
{
    if (c->pressure >= c->yield_stress)
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "wear parameter 'pressure' = %.9g Pa is out of range: must be < "
                              "yield_stress = %.9g Pa (the contact would be fully plastic)",
                              c->pressure, c->yield_stress);
    /* ring_width first: the engine sets zone_length = ring_width, and names the one the
     * user gave */
    if (c->layer_depth_source != QF_WEAR_LAYER_EQ1 && !(c->ring_width > c->layer_depth))
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "wear parameter 'ring_width' = %.9g m is out of range: must be > "
                              "layer_depth = %.9g m",
                              c->ring_width, c->layer_depth);
    if (c->layer_depth_source == QF_WEAR_LAYER_EQ1) {
        double h = c->viscosity * c->velocity / c->ultimate_strength;
        if (!(h < c->zone_length) || !(h > 0) || !isfinite(h))
            return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                                  "wear: eq. (1) layer depth viscosity*velocity/"
                                  "ultimate_strength = %.9g m is out of range: must be > 0 and "
                                  "< zone_length = %.9g m",
                                  h, c->zone_length);
    } else if (!(c->zone_length > c->layer_depth)) {
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "wear parameter 'zone_length' = %.9g m is out of range: must be "
                              "> layer_depth = %.9g m (the zone must hold more than one "
                              "particle)",
                              c->zone_length, c->layer_depth);
    }
    if (!(c->rod_length > 0.5 * c->stroke))
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "wear parameter 'rod_length' = %.9g m is out of range: must be > "
                              "stroke/2 = %.9g m (lambda = r/l < 1)",
                              c->rod_length, 0.5 * c->stroke);
    if (!(c->ring_pressure + c->gas_pressure_peak < c->yield_stress))
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "wear parameter 'gas_pressure_peak' = %.9g Pa is out of range: "
                              "ring_pressure + gas_pressure_peak must be < yield_stress = %.9g "
                              "Pa",
                              c->gas_pressure_peak, c->yield_stress);
    if (c->model == QF_WEAR_MONTECARLO && !isnan(c->prefactor))
        return qf_message_set(msg, n, QF_ERR_NOT_SUPPORTED,
                              "wear parameter 'prefactor' = %.9g with model = montecarlo: the "
                              "Monte Carlo measures the prefactor; give it with model = "
                              "analytic, or leave it auto",
                              c->prefactor);
    return QF_OK;
}

qf_status qf_wear_resolve(const qf_wear_config *cfg, qf_wear_config *full, char *msg,
                          size_t msg_size)
{
    qf_status status = qf_params_load(&qf_wear_param_table, cfg, full, msg, msg_size);
    if (status == QF_OK)
        status = qf_params_check_all(&qf_wear_param_table, full, msg, msg_size);
    if (status == QF_OK)
        status = check_combinations(full, msg, msg_size);
    return status;
}

qf_status qf_wear_config_validate(qf_wear_config *cfg)
{
    if (cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_wear_config full;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_status status = qf_wear_resolve(cfg, &full, msg, sizeof msg);
    if (status != QF_OK)
        qf_message_copy(qf_params_error_buffer(&qf_wear_param_table, cfg),
                        QF_ERROR_MESSAGE_SIZE, msg);
    return status;
}
