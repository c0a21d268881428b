/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The closed form of docs/physics-wear.md §1 with every term, the logarithmic sensitivities
 * and the Archard comparison of §3 there. Inputs are checked here so that every entry point (handle,
 * accumulation, engine) names the bad input the same way.
 */
#include <math.h>

#include "core/message.h"
#include "wear_internal.h"

double qf_wear_depth_for(const qf_wear_config *cfg, double speed, double observed)
{
    switch (cfg->layer_depth_source) {
    case QF_WEAR_LAYER_EQ1:
        return cfg->viscosity * speed / cfg->ultimate_strength;
    case QF_WEAR_LAYER_OBSERVED:
        return isnan(observed) ? cfg->layer_depth : observed;
    default:
        return cfg->layer_depth;
    }
}

/* A term that cannot be represented is an error naming it and the inputs, never a result:
 * only the escape and jump times at v = 0 (no sliding) are infinite by definition. */
static qf_status check_finite(const qf_wear_estimate *e, char *msg, size_t n)
{
    int still = !(e->velocity > 0) || !(e->layer_depth > 0);
    const struct {
        const char *name;
        double value;
    } terms[] = {
        {"step_time", still ? 0.0 : e->step_time},
        {"diffusion_coefficient", e->diffusion_coefficient},
        {"escape_time", still ? 0.0 : e->escape_time},
        {"paper_wear_velocity", e->paper_wear_velocity},
        {"wear_velocity", e->wear_velocity},
        {"archard_equivalent_k", isnan(e->archard_equivalent_k) ? 0.0 : e->archard_equivalent_k},
        {"archard_wear_velocity",
         isnan(e->archard_wear_velocity) ? 0.0 : e->archard_wear_velocity},
    };
    for (size_t i = 0; i < sizeof terms / sizeof terms[0]; i++)
        if (!isfinite(terms[i].value))
            return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                                  "wear: %s overflows (not a finite number) at velocity = "
                                  "%.6g m/s, pressure = %.6g Pa, layer_depth = %.6g m, "
                                  "zone_length = %.6g m, prefactor = %.6g",
                                  terms[i].name, e->velocity, e->pressure, e->layer_depth,
                                  e->zone_length, e->prefactor);
    return QF_OK;
}

qf_status qf_wear_closed_form(const qf_wear_config *cfg, double prefactor, double velocity,
                              double pressure, double layer_depth, qf_wear_estimate *e,
                              char *msg, size_t n)
{
    if (!isfinite(velocity))
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "wear input 'velocity' = %g m/s: must be finite", velocity);
    double v = fabs(velocity);
    if (!isfinite(pressure) || pressure < 0 || !(pressure < cfg->yield_stress))
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "wear input 'pressure' = %.9g Pa is out of range: must be finite, "
                              ">= 0 and < yield_stress = %.9g Pa",
                              pressure, cfg->yield_stress);
    double h = layer_depth;
    if (cfg->layer_depth_source == QF_WEAR_LAYER_EQ1 && v > 0)
        h = qf_wear_depth_for(cfg, v, NAN);
    if (cfg->layer_depth_source == QF_WEAR_LAYER_EQ1 && v == 0) {
        h = 0; /* eq. (1): no sliding, no layer */
    } else if (!isfinite(h) || !(h > 0) || !(h < cfg->zone_length)) {
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "wear input 'layer_depth' = %.9g m is out of range: must be "
                              "finite, > 0 and < zone_length = %.9g m",
                              h, cfg->zone_length);
    }
    double L = cfg->zone_length;
    int auto_c = isnan(cfg->contact_fraction);
    double c = auto_c ? pressure / cfg->yield_stress : cfg->contact_fraction;
    double H = isnan(cfg->hardness) ? 3.0 * cfg->yield_stress : cfg->hardness;
    double ratio = h / L;
    double paper = v * c * ratio * ratio;
    int eq1 = cfg->layer_depth_source == QF_WEAR_LAYER_EQ1;

    e->velocity = v;
    e->pressure = pressure;
    e->yield_stress = cfg->yield_stress;
    e->zone_length = L;
    e->layer_depth = h;
    e->contact_fraction = c;
    e->step_time = v > 0 ? h / v : HUGE_VAL;
    e->diffusion_coefficient = 0.5 * h * v;
    e->escape_time = (h > 0 && v > 0) ? (L / h) * (L / v) : HUGE_VAL;
    e->prefactor = prefactor;
    e->paper_wear_velocity = paper;
    e->wear_velocity = prefactor * paper;
    e->hardness = H;
    /* K P v / H = paper  =>  K = paper H / (P v); with c = P/sigma_y: (H/sigma_y)(h/L)^2. */
    e->archard_equivalent_k = auto_c ? (H / cfg->yield_stress) * ratio * ratio
                                     : (pressure * v > 0 ? paper * H / (pressure * v) : NAN);
    e->archard_coefficient =
        isnan(cfg->archard_coefficient) ? e->archard_equivalent_k : cfg->archard_coefficient;
    e->archard_wear_velocity = e->archard_coefficient * pressure * v / H;
    e->sensitivity_velocity = eq1 ? 3.0 : 1.0;
    e->sensitivity_pressure = auto_c ? 1.0 : 0.0;
    e->sensitivity_yield_stress = auto_c ? -1.0 : 0.0;
    e->sensitivity_zone_length = -2.0;
    e->sensitivity_layer_depth = eq1 ? 0.0 : 2.0;
    e->sensitivity_viscosity = eq1 ? 2.0 : 0.0;
    e->sensitivity_ultimate_strength = eq1 ? -2.0 : 0.0;
    e->sensitivity_contact_fraction = auto_c ? 0.0 : 1.0;
    return check_finite(e, msg, n);
}
