/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The hardening curve sigma_Y(eps_p) from the uniaxial curve of Table 1 (mca_hardening.h). */
#include "mca_hardening.h"

#include <math.h>

#include "core/message.h"

static qf_status check_positive(const char *name, double value, const char *unit, char *message,
                                size_t message_size)
{
    if (isfinite(value) && value > 0)
        return QF_OK;
    return qf_message_set(message, message_size, QF_ERR_OUT_OF_RANGE,
                          "mca parameter '%s' = %g%s: the hardening curve needs a finite "
                          "value > 0",
                          name, value, unit);
}

qf_status qf_mca_hardening_init(mca_hardening *curve, double youngs_modulus,
                                double elastic_limit, double yield_stress, double yield_strain,
                                double ultimate_strength, double breaking_strain, char *message,
                                size_t message_size)
{
    const struct {
        const char *name, *unit;
        double value;
    } inputs[] = {
        {"youngs_modulus", " Pa", youngs_modulus},  {"elastic_limit", " Pa", elastic_limit},
        {"yield_stress", " Pa", yield_stress},      {"yield_strain", "", yield_strain},
        {"ultimate_strength", " Pa", ultimate_strength}, {"breaking_strain", "", breaking_strain},
    };
    for (size_t k = 0; k < sizeof inputs / sizeof inputs[0]; k++) {
        qf_status s = check_positive(inputs[k].name, inputs[k].value, inputs[k].unit, message,
                                     message_size);
        if (s != QF_OK)
            return s;
    }
    double E = youngs_modulus;
    if (!(elastic_limit < yield_stress))
        return qf_message_set(message, message_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'yield_stress' = %g Pa must exceed 'elastic_limit' "
                              "= %g Pa (the hardening modulus on A-B must be > 0)",
                              yield_stress, elastic_limit);
    if (!(yield_stress < ultimate_strength))
        return qf_message_set(message, message_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'ultimate_strength' = %g Pa must exceed "
                              "'yield_stress' = %g Pa (the hardening modulus on B-C must be > 0)",
                              ultimate_strength, yield_stress);
    /* Plastic strain at B and C: the total strain minus the elastic part sigma/E. */
    double eps_b = yield_strain - yield_stress / E;
    double eps_c = breaking_strain - ultimate_strength / E;
    if (!(eps_b > 0))
        return qf_message_set(message, message_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'yield_strain' = %g must exceed 'yield_stress' / "
                              "'youngs_modulus' = %g / %g = %g (the yield point must lie beyond "
                              "the elastic line: its plastic strain would be %g)",
                              yield_strain, yield_stress, E, yield_stress / E, eps_b);
    if (!(eps_c > eps_b))
        return qf_message_set(message, message_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'breaking_strain' = %g must exceed 'yield_strain' + "
                              "('ultimate_strength' - 'yield_stress') / 'youngs_modulus' = %g "
                              "(the curve from yield to ultimate strength must be less steep "
                              "than E: plastic strain %g there, %g at yield)",
                              breaking_strain,
                              yield_strain + (ultimate_strength - yield_stress) / E, eps_c,
                              eps_b);
    curve->plastic_strain[0] = 0;
    curve->plastic_strain[1] = eps_b;
    curve->plastic_strain[2] = eps_c;
    curve->yield_stress[0] = elastic_limit;
    curve->yield_stress[1] = yield_stress;
    curve->yield_stress[2] = ultimate_strength;
    curve->modulus[0] = (yield_stress - elastic_limit) / eps_b;
    curve->modulus[1] = (ultimate_strength - yield_stress) / (eps_c - eps_b);
    curve->modulus[2] = 0;
    return QF_OK;
}

qf_status qf_mca_hardening_from_config(mca_hardening *curve, const qf_mca_config *cfg,
                                       char *message, size_t message_size)
{
    return qf_mca_hardening_init(curve, cfg->youngs_modulus, cfg->elastic_limit,
                                 cfg->yield_stress, cfg->yield_strain, cfg->ultimate_strength,
                                 cfg->breaking_strain, message, message_size);
}

double qf_mca_hardening_increment(const mca_hardening *curve, double eps_p, double trial,
                                  double three_G)
{
    if (isnan(eps_p) || isnan(trial) || isnan(three_G))
        return NAN;
    int k = qf_mca_hardening_segment(curve, eps_p);
    double excess = trial - qf_mca_hardening_stress_on(curve, k, eps_p);
    if (!(excess > 0))
        return 0;
    /* On segment k the equation is linear: excess at its start minus (3G + H_k) times the
     * step. Walk the segments until the root falls inside one (the last is unbounded). */
    double start = eps_p;
    for (;;) {
        double step = excess / (three_G + curve->modulus[k]);
        if (k == MCA_HARDENING_BEYOND_C || start + step < curve->plastic_strain[k + 1])
            return start + step - eps_p;
        start = curve->plastic_strain[k + 1];
        k++;
        /* The excess at the next segment's start, from the equation itself (not by
         * decrements, which would accumulate rounding). */
        excess = trial - three_G * (start - eps_p) - curve->yield_stress[k];
    }
}
