/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The named friction scenes (qf_mca_config_set_preset; docs/mca-scene.md): one table of
 * parameter names and values per scene, set through the parameter table as a user would set
 * them, so that every value passes the table's bounds.
 *
 * fig2: the case of the paper's Fig. 2, the 480 MPa grade of Table 1 (sigma_0 = 552 MPa) at
 * P = 382.5 MPa, V0 = 5 m/s, d = 2.5 nm; eq. (1) gives eta V0/sigma_0 = 3.7 nm = 1.5 d, so 48
 * rows (23 per body, 104 nm) leave the layer far from the base and the top.
 * soft: the 80 MPa grade (sigma_0 = 92 MPa) at V0 = 10 m/s, d = 10 nm; eq. (1) gives 44.6 nm
 * = 4.5 d, and 40 rows (19 per body) hold several layer thicknesses. Its pressure, 60 MPa
 * (3/4 of the grade's yield stress, the paper's upper end), is our choice: the paper gives
 * none for this grade.
 * Both: roughness 0.8 d (H = 0.8), a 1 ns velocity ramp, plasticity on, an absorbing band of
 * 4 rows. Pair switching is not set: it is a separate option.
 */
#include <string.h>

#include "core/message.h"
#include "mca_config.h"

typedef struct preset_value {
    const char *name, *value;
} preset_value;

typedef struct preset {
    const char *name;
    const preset_value *values;
    size_t count;
} preset;

static const preset_value fig2[] = {
    {"elastic_limit", "306e6"}, {"yield_stress", "480e6"}, {"ultimate_strength", "552e6"},
    {"pressure", "382.5e6"},    {"velocity", "5"},         {"diameter", "2.5e-9"},
    {"columns", "64"},          {"rows", "48"},            {"roughness", "0.8"},
    {"roughness_hurst", "0.8"}, {"ramp_time", "1e-9"},     {"plasticity", "radial_return"},
    {"absorbing_rows", "4"},
};

static const preset_value soft[] = {
    {"elastic_limit", "51e6"},  {"yield_stress", "80e6"}, {"ultimate_strength", "92e6"},
    {"pressure", "60e6"},       {"velocity", "10"},       {"diameter", "10e-9"},
    {"columns", "32"},          {"rows", "40"},           {"roughness", "0.8"},
    {"roughness_hurst", "0.8"}, {"ramp_time", "1e-9"},    {"plasticity", "radial_return"},
    {"absorbing_rows", "4"},
};

static const preset presets[] = {
    {"fig2", fig2, sizeof fig2 / sizeof fig2[0]},
    {"soft", soft, sizeof soft / sizeof soft[0]},
};

qf_status qf_mca_config_set_preset(qf_mca_config *cfg, const char *name)
{
    if (cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    char *buffer = qf_params_error_buffer(&qf_mca_param_table, cfg);
    if (buffer == NULL)
        return QF_ERR_ABI_MISMATCH;
    for (size_t p = 0; name != NULL && p < sizeof presets / sizeof presets[0]; p++) {
        if (strcmp(name, presets[p].name) != 0)
            continue;
        /* The presets set appended fields: a config struct from before them cannot hold them. */
        if (cfg->struct_size < sizeof(qf_mca_config))
            return qf_message_set(buffer, QF_ERROR_MESSAGE_SIZE, QF_ERR_ABI_MISMATCH,
                                  "mca preset '%s': the config struct (%zu bytes) lacks fields "
                                  "the preset sets (%zu bytes)",
                                  name, cfg->struct_size, sizeof(qf_mca_config));
        /* Set on a copy, so that a refusal changes nothing. */
        qf_mca_config work;
        qf_status status = qf_params_load(&qf_mca_param_table, cfg, &work, buffer,
                                          QF_ERROR_MESSAGE_SIZE);
        for (size_t k = 0; status == QF_OK && k < presets[p].count; k++) {
            status = qf_mca_config_set_string(&work, presets[p].values[k].name,
                                              presets[p].values[k].value);
            if (status != QF_OK)
                qf_message_copy(buffer, QF_ERROR_MESSAGE_SIZE, qf_mca_config_last_error(&work));
        }
        if (status != QF_OK)
            return status;
        return qf_params_copy_out(&qf_mca_param_table, &work, cfg);
    }
    return qf_message_set(buffer, QF_ERROR_MESSAGE_SIZE, QF_ERR_INVALID_ARGUMENT,
                          "mca preset '%s': unknown; the presets are fig2 and soft",
                          name ? name : "(null)");
}
