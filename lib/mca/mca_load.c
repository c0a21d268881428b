/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Quasi-static loading of a periodic block: the increments of the material tests (uniaxial
 * stress with the lateral strain relaxed, pure shear) built from qf_mca_apply_strain, and the
 * block's homogenised state as the radial return sees it (docs/mca-plasticity.md). Above
 * mca.c: it loads through the public call and reads the stress and plastic state only.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "core/sized.h"
#include "mca_domain.h"
#include "mca_plastic.h"
#include "mca_stress.h"

/* The lateral corrections of a uniaxial increment: |sigma_yy| <= RELATIVE of the largest
 * stress component plus ABSOLUTE (lambda + 2G), the stress of the round-off of positions many
 * diameters from the origin; a secant iteration meets it in 2-4 corrections. */
#define LATERAL_RELATIVE 1e-7
#define LATERAL_ABSOLUTE 1e-12
#define LATERAL_CORRECTIONS 40

static double von_mises(double sxx, double syy, double szz, double sxy)
{
    double a = sxx - syy, b = syy - szz, c = szz - sxx;
    return sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * sxy * sxy);
}

/* The homogenised state: the automata's Love-Weber sums (the readout's stress times the
 * cell's volume V0 it divides by) over the sum of the volumes their contact faces enclose;
 * sigma_zz and eps_p weighted by the same volumes. */
static qf_status block_state(const qf_mca *m, qf_mca_load_state *st)
{
    double *s = malloc(3 * m->n * sizeof *s);
    if (s == NULL)
        return QF_ERR_OUT_OF_MEMORY;
    qf_mca_all_stresses(m, s);
    double cell = (sqrt(3.0) / 2.0) * m->coeffs.d * m->coeffs.d * m->coeffs.tz;
    double sum[3] = {0, 0, 0}, zz = 0, ep = 0, volume = 0;
    for (size_t k = 0; k < m->n; k++) {
        if (m->kind[k] != MCA_FREE)
            continue;
        double v = m->bond.nlinks[k] > 0 ? qf_mca_automaton_volume(m, m->bond.r, SIZE_MAX, k)
                                         : cell;
        for (int c = 0; c < 3; c++)
            sum[c] += s[3 * k + (size_t)c] * cell;
        zz += qf_mca_zz_stress(m, k) * v;
        ep += (m->plastic_strain ? m->plastic_strain[k] : 0.0) * v;
        volume += v;
    }
    free(s);
    st->strain_xx = m->scalars.lx / m->coeffs.lx - 1.0;
    st->strain_yy = m->scalars.ly / m->coeffs.ly - 1.0;
    st->stress_xx = sum[0] / volume;
    st->stress_yy = sum[1] / volume;
    st->stress_xy = sum[2] / volume;
    st->stress_zz = zz / volume;
    st->von_mises_stress = von_mises(st->stress_xx, st->stress_yy, st->stress_zz, st->stress_xy);
    st->equivalent_plastic_strain = ep / volume;
    return QF_OK;
}

size_t qf_mca_load_state_size(void) { return sizeof(qf_mca_load_state); }

qf_status qf_mca_load_state_get(const qf_mca *m, qf_mca_load_state *state)
{
    if (m == NULL || state == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_mca_load_state full = {.struct_size = sizeof full};
    qf_status status = block_state(m, &full);
    return status != QF_OK ? status : qf_sized_copy_out(state, &full, sizeof full);
}

/* Relaxes sigma_yy of the block to zero by affine increments in y: each correction is
 * -c sigma_yy with the compliance c of the last correction (secant), 1/(lambda + 2G) at first,
 * which is exact for the elastic block under small strain. */
static qf_status relax_lateral(qf_mca *m)
{
    qf_mca_load_state st;
    qf_status status = block_state(m, &st);
    double c = 1.0 / (m->coeffs.lambda + 2.0 * m->coeffs.G);
    double floor = LATERAL_ABSOLUTE * (m->coeffs.lambda + 2.0 * m->coeffs.G);
    for (int k = 0; status == QF_OK; k++) {
        double scale = fmax(fabs(st.stress_xx), fmax(fabs(st.stress_xy), fabs(st.stress_zz)));
        double tolerance = LATERAL_RELATIVE * scale + floor;
        if (fabs(st.stress_yy) <= tolerance)
            return QF_OK;
        if (k == LATERAL_CORRECTIONS || !isfinite(st.stress_yy))
            return qf_handle_fail(&m->core, QF_ERR_SOLVER,
                                  "qf_mca_load_increment: sigma_yy = %g Pa after %d lateral "
                                  "corrections (tolerance %g Pa at sigma_xx = %g Pa): the "
                                  "uniaxial state was not reached",
                                  st.stress_yy, k, tolerance, st.stress_xx);
        double before = st.stress_yy, d = -c * st.stress_yy;
        status = qf_mca_apply_strain(m, 0.0, d);
        if (status == QF_OK)
            status = block_state(m, &st);
        if (status == QF_OK && st.stress_yy != before)
            c = fabs(d / (st.stress_yy - before));
    }
    if (status == QF_ERR_OUT_OF_MEMORY)
        qf_handle_fail(&m->core, status, "qf_mca_load_increment: out of memory");
    return status;
}

qf_status qf_mca_load_increment(qf_mca *m, int path, double strain)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, "qf_mca_load_increment");
    if (status != QF_OK)
        return status;
    if (!m->coeffs.periodic_y)
        return qf_handle_fail(&m->core, QF_ERR_NOT_SUPPORTED,
                              "qf_mca_load_increment: needs boundary 'periodic'");
    if (path != QF_MCA_LOAD_UNIAXIAL && path != QF_MCA_LOAD_PURE_SHEAR)
        return qf_handle_fail(&m->core, QF_ERR_INVALID_ARGUMENT,
                              "qf_mca_load_increment: path = %d: must be %d (uniaxial) or %d "
                              "(pure shear)",
                              path, QF_MCA_LOAD_UNIAXIAL, QF_MCA_LOAD_PURE_SHEAR);
    /* pure shear: y shrinks by 1/(1 + strain), so that the area is kept */
    double lateral = path == QF_MCA_LOAD_PURE_SHEAR ? -strain / (1.0 + strain) : 0.0;
    if (!isfinite(strain) || fabs(strain) > 0.1 || fabs(lateral) > 0.1)
        return qf_handle_fail(&m->core, QF_ERR_OUT_OF_RANGE,
                              "qf_mca_load_increment: strain = %g: must be finite with "
                              "magnitude <= 0.1 (pure shear: and its lateral part %g too)",
                              strain, lateral);
    status = qf_mca_apply_strain(m, strain, lateral);
    if (path == QF_MCA_LOAD_PURE_SHEAR)
        return status;
    return status != QF_OK ? status : relax_lateral(m);
}
