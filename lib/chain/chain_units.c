/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The unit system of a chain config (docs/chain.md, "Material units"). The rows that depend
 * on it are `auto` (NaN) in the table; this file gives them their values:
 *
 * - units = material: the material rows (auto = a grade of the paper's Table 1 steel on 40 nm
 *   sheets) give spacing = d, sheet_mass = rho d, amplitude = sigma0, damping = eta / d and
 *   the period such that f0 k = G / d, the shear stiffness of a slab of thickness d. A
 *   mechanical row given as well is an error naming it and the rows it derives from, unless
 *   it equals the derived value (a config read back with qf_chain_get_config).
 * - units = reduced: the mechanical rows as given, auto = the reduced reference set
 *   m = f0 = k = a = 1; a material row given is an error (it would have no effect).
 *
 * In both, the times are auto = the reference run in units of 1/omega0 (ramp 3000, run
 * 12000, window 3000) and atol = 1e-10 / k; with m = f0 = k = 1 these are the literal
 * reduced values, so reduced runs are bit for bit those of the reduced defaults.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "chain_internal.h"
#include "core/message.h"

/* The default material: the 92 MPa grade of Table 1 (sigma_y2 = 80 MPa), d = 40 nm, driven
 * at 30 m/s under 3/4 of the yield stress (the paper's upper pressure). docs/chain.md gives
 * the reasons for d and V0: thinner sheets are near or beyond the bistability edge. */
#define MATERIAL_DIAMETER 40e-9
#define MATERIAL_DENSITY 7800.0
#define MATERIAL_YOUNGS_MODULUS 206e9
#define MATERIAL_POISSON_RATIO 0.3
#define MATERIAL_ULTIMATE_STRENGTH 92e6
#define MATERIAL_VISCOSITY 0.41
#define MATERIAL_VELOCITY 30.0
#define MATERIAL_PRESSURE 60e6

/* The reference run, in units of 1/omega0, and the tolerance in units of 1/k. */
#define REF_RAMP 3000.0
#define REF_DURATION 12000.0
#define REF_WINDOW 3000.0
#define REF_ATOL 1e-10

typedef struct unit_row {
    const char *name;
    size_t offset;
    double reduced;   /* auto with units = reduced */
    double material;  /* auto with units = material (material rows, velocity, pressure) */
    const char *from; /* what a derived row is derived from */
} unit_row;

#define FIELD(f) #f, offsetof(qf_chain_config, f)

static const unit_row material_rows[] = {
    {FIELD(diameter), NAN, MATERIAL_DIAMETER, NULL},
    {FIELD(density), NAN, MATERIAL_DENSITY, NULL},
    {FIELD(youngs_modulus), NAN, MATERIAL_YOUNGS_MODULUS, NULL},
    {FIELD(poisson_ratio), NAN, MATERIAL_POISSON_RATIO, NULL},
    {FIELD(ultimate_strength), NAN, MATERIAL_ULTIMATE_STRENGTH, NULL},
    {FIELD(viscosity), NAN, MATERIAL_VISCOSITY, NULL},
};

static const unit_row derived_rows[] = {
    {FIELD(spacing), 1.0, NAN, "diameter"},
    {FIELD(sheet_mass), 1.0, NAN, "density x diameter"},
    {FIELD(amplitude), 1.0, NAN, "ultimate_strength"},
    {FIELD(period), 2 * QF_PI, NAN,
     "youngs_modulus, poisson_ratio, diameter and ultimate_strength (f0 k = G / d)"},
    {FIELD(damping), 0.1, NAN, "viscosity / diameter"},
};

static const unit_row drive_rows[] = {
    {FIELD(velocity), 50.0, MATERIAL_VELOCITY, NULL},
    {FIELD(pressure), 1.0, MATERIAL_PRESSURE, NULL},
};

#define COUNT(a) (sizeof(a) / sizeof(a)[0])

static double *field(qf_chain_config *cfg, const unit_row *r)
{
    return (double *)((char *)cfg + r->offset);
}

static void fill_auto(qf_chain_config *cfg, const unit_row *rows, size_t n, int material)
{
    for (size_t i = 0; i < n; i++)
        if (isnan(*field(cfg, &rows[i])))
            *field(cfg, &rows[i]) = material ? rows[i].material : rows[i].reduced;
}

static qf_status resolve_reduced(qf_chain_config *cfg, char *msg, size_t n)
{
    for (size_t i = 0; i < COUNT(material_rows); i++)
        if (!isnan(*field(cfg, &material_rows[i])))
            return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                                  "chain parameter '%s' = %g is given with units = reduced, "
                                  "where it has no effect: the mechanical rows are given "
                                  "directly; use units=material or leave '%s' at auto",
                                  material_rows[i].name, *field(cfg, &material_rows[i]),
                                  material_rows[i].name);
    fill_auto(cfg, derived_rows, COUNT(derived_rows), 0);
    fill_auto(cfg, drive_rows, COUNT(drive_rows), 0);
    return QF_OK;
}

static qf_status resolve_material(qf_chain_config *cfg, char *msg, size_t n)
{
    fill_auto(cfg, material_rows, COUNT(material_rows), 1);
    double d = cfg->diameter, g = cfg->youngs_modulus / (2.0 * (1.0 + cfg->poisson_ratio));
    double k = g / (d * cfg->ultimate_strength);
    double derived[COUNT(derived_rows)] = {d, cfg->density * d, cfg->ultimate_strength,
                                           2 * QF_PI / k, cfg->viscosity / d};
    for (size_t i = 0; i < COUNT(derived_rows); i++) {
        const unit_row *r = &derived_rows[i];
        int zero_ok = r->offset == offsetof(qf_chain_config, damping);
        if (!isfinite(derived[i]) || (!zero_ok && !(derived[i] > 0)))
            return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                                  "chain parameter '%s' derived from %s is %g, not a finite "
                                  "positive number (diameter = %g m, density = %g kg/m^3, "
                                  "youngs_modulus = %g Pa, poisson_ratio = %g, "
                                  "ultimate_strength = %g Pa, viscosity = %g Pa*s)",
                                  r->name, r->from, derived[i], d, cfg->density,
                                  cfg->youngs_modulus, cfg->poisson_ratio,
                                  cfg->ultimate_strength, cfg->viscosity);
        double given = *field(cfg, r);
        if (!isnan(given) && given != derived[i])
            return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                                  "chain parameter '%s' = %g is given with units = material, "
                                  "where it is derived from %s (%g): leave '%s' at auto, or "
                                  "use units=reduced to give the mechanical rows directly",
                                  r->name, given, r->from, derived[i], r->name);
        *field(cfg, r) = derived[i];
    }
    fill_auto(cfg, drive_rows, COUNT(drive_rows), 1);
    return QF_OK;
}

qf_status qf_chain_units_resolve(size_t caller_size, qf_chain_config *cfg, char *msg,
                                 size_t msg_size)
{
    if (caller_size < offsetof(qf_chain_config, units) + sizeof cfg->units)
        cfg->units = QF_CHAIN_UNITS_REDUCED; /* a program that knows no unit system */
    qf_status status = cfg->units == QF_CHAIN_UNITS_REDUCED ? resolve_reduced(cfg, msg, msg_size)
                                                             : resolve_material(cfg, msg, msg_size);
    if (status != QF_OK)
        return status;
    double k = 2 * QF_PI / cfg->period;
    double omega0 = sqrt(cfg->amplitude * k / cfg->sheet_mass);
    if (!isfinite(k) || !isfinite(omega0) || !(omega0 > 0))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "chain parameters 'amplitude' = %g Pa, 'period' = %g m and "
                              "'sheet_mass' = %g kg/m^2 give omega0 = sqrt(f0 k / m) = %g 1/s, "
                              "not a finite positive rate",
                              cfg->amplitude, cfg->period, cfg->sheet_mass, omega0);
    /* Division by omega0 = 1 and k = 1 is exact: the reduced times stay the literal values. */
    if (isnan(cfg->ramp_time))
        cfg->ramp_time = REF_RAMP / omega0;
    if (isnan(cfg->duration))
        cfg->duration = REF_DURATION / omega0;
    if (isnan(cfg->average_time))
        cfg->average_time = REF_WINDOW / omega0;
    if (isnan(cfg->atol))
        cfg->atol = REF_ATOL / k;
    if (!isfinite(cfg->ramp_time) || !isfinite(cfg->duration) || !isfinite(cfg->average_time) ||
        !isfinite(cfg->atol) || !(cfg->atol > 0))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "chain automatic times (ramp_time %g s, duration %g s, "
                              "average_time %g s) or atol %g m are not finite: omega0 = %g "
                              "1/s, k = %g 1/m; give them explicitly",
                              cfg->ramp_time, cfg->duration, cfg->average_time, cfg->atol,
                              omega0, k);
    return QF_OK;
}
