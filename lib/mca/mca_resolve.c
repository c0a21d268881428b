/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Whole-config validation, automatic values and the stability limits of velocity Verlet
 * (docs/physics-mca.md §6). The elastic limit is 2/omega_max with omega_max the largest
 * eigenfrequency of the linearised many-body pair law on a 6 x 6 periodic hexagonal block
 * (wave vectors at the M and K points of the Brillouin zone are on it), its stiffness built
 * column by column from the library's own force routine. The viscous limit is
 * 0.25 rho d^2/eta = 2/c_max, c_max = 12 eta S/(r0 m) the Gershgorin bound of the damping rate
 * of an automaton with six unlinked contacts.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>

#include "core/message.h"
#include "mca_band.h"
#include "mca_config.h"
#include "mca_hardening.h"
#include "mca_lattice.h"
#include "mca_scene.h"
#include "mca_sweep.h"

void qf_mca_coeffs_from(const qf_mca_config *cfg, mca_coeffs *co)
{
    double E = cfg->youngs_modulus, nu = cfg->poisson_ratio;
    co->G = E / (2.0 * (1.0 + nu));
    co->lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    co->eta = cfg->viscosity;
    co->d = cfg->diameter;
    co->tz = isnan(cfg->thickness) ? cfg->diameter : cfg->thickness;
    co->S = co->tz * co->d / sqrt(3.0);
    co->m = cfg->density * (sqrt(3.0) / 2.0) * co->d * co->d * co->tz;
    co->J = co->m * co->d * co->d / 8.0;
    co->lx = (double)cfg->columns * co->d;
    co->ly = (double)cfg->rows * co->d * sqrt(3.0) / 2.0;
    double skin = isnan(cfg->skin) ? 0.1 * co->d : cfg->skin;
    co->rc = co->d + skin;
    co->periodic_y = cfg->boundary == QF_MCA_BOUNDARY_PERIODIC;
    co->friction = cfg->boundary == QF_MCA_BOUNDARY_FRICTION;
    co->viscous = cfg->viscous_forces != 0 && cfg->viscosity > 0;
    co->rotation = cfg->rotation != 0;
    co->plastic = cfg->plasticity == QF_MCA_PLASTICITY_RADIAL_RETURN;
    co->pair_plastic = cfg->plasticity == QF_MCA_PLASTICITY_PAIR;
    co->switching = cfg->pair_switching != 0;
    co->breaking_strain = cfg->breaking_strain;
    co->ultimate_strength = cfg->ultimate_strength;
    co->weld_strain = -cfg->weld_overlap;
    co->weld_stress = isnan(cfg->weld_stress) ? cfg->elastic_limit : cfg->weld_stress;
}

int qf_mca_bytes_per_automaton(const qf_mca_config *cfg)
{
    int bytes = QF_MCA_BYTES_ELASTIC;
    if (cfg->plasticity == QF_MCA_PLASTICITY_RADIAL_RETURN)
        bytes += QF_MCA_BYTES_RADIAL_RETURN;
    else if (cfg->plasticity == QF_MCA_PLASTICITY_PAIR)
        bytes += QF_MCA_BYTES_PAIR_PLASTIC;
    if (cfg->pair_switching)
        bytes += QF_MCA_BYTES_SWITCHING;
    return bytes;
}

double qf_mca_viscous_dt(const qf_mca_config *cfg)
{
    if (cfg->viscous_forces == 0 || !(cfg->viscosity > 0))
        return HUGE_VAL;
    return 0.25 * cfg->density * cfg->diameter * cfg->diameter / cfg->viscosity;
}

/* Column k of the stiffness: forces after a displacement delta of one degree of freedom
 * (the pair rotations are measured from the reference packing, as after creation). */
static void stiffness_column(qf_mca *m, const double *ref, size_t k, double delta,
                             size_t dof, double *col)
{
    size_t n = m->n, a = k / dof, c = k % dof;
    memcpy(m->x, m->x0, n * sizeof *m->x);
    memcpy(m->y, m->y0, n * sizeof *m->y);
    memset(m->angle, 0, n * sizeof *m->angle);
    memset(m->vx, 0, n * sizeof *m->vx);
    memset(m->vy, 0, n * sizeof *m->vy);
    memset(m->omega, 0, n * sizeof *m->omega);
    memcpy(m->bond.state, ref, MCA_BOND_FIELDS * m->bond.cap * sizeof *ref);
    if (c == 0) {
        m->x[a] += delta;
        m->vx[a] = delta;
    } else if (c == 1) {
        m->y[a] += delta;
        m->vy[a] = delta;
    } else {
        m->angle[a] += delta;
        m->omega[a] = delta;
    }
    qf_mca_forces(m);
    for (size_t i = 0; i < n; i++) {
        col[i * dof] = -m->fx[i] / delta;
        col[i * dof + 1] = -m->fy[i] / delta;
        if (dof == 3)
            col[i * dof + 2] = -m->torque[i] / delta;
    }
}

double qf_mca_elastic_dt(const qf_mca_config *cfg)
{
    qf_mca *m = calloc(1, sizeof *m);
    if (m == NULL)
        return NAN;
    m->cfg = *cfg;
    m->cfg.columns = 6;
    m->cfg.rows = 6;
    m->cfg.boundary = QF_MCA_BOUNDARY_PERIODIC;
    m->cfg.viscous_forces = 0;
    m->cfg.velocity_noise = 0;
    qf_mca_coeffs_from(&m->cfg, &m->coeffs);
    double result = NAN;
    gsl_matrix *k = NULL;
    gsl_vector *eval = NULL;
    gsl_eigen_symm_workspace *w = NULL;
    double *col = NULL;
    double *ref = NULL;
    if (qf_mca_build(m) != QF_OK || qf_mca_size_ring(m) != QF_OK)
        goto done;
    ref = malloc(MCA_BOND_FIELDS * m->bond.cap * sizeof *ref);
    if (!ref)
        goto done;
    memcpy(ref, m->bond.state, MCA_BOND_FIELDS * m->bond.cap * sizeof *ref);
    size_t dof = m->coeffs.rotation ? 3 : 2, dim = m->n * dof;
    k = gsl_matrix_alloc(dim, dim);
    eval = gsl_vector_alloc(dim);
    w = gsl_eigen_symm_alloc(dim);
    col = malloc(dim * sizeof *col);
    if (!k || !eval || !w || !col)
        goto done;
    double delta = 1e-7 * m->coeffs.d;
    for (size_t c = 0; c < dim; c++) {
        double scale = (c % dof == 2) ? delta / m->coeffs.d : delta;
        stiffness_column(m, ref, c, scale, dof, col);
        double mc = (c % dof == 2) ? m->coeffs.J : m->coeffs.m;
        for (size_t r = 0; r < dim; r++) {
            double mr = (r % dof == 2) ? m->coeffs.J : m->coeffs.m;
            gsl_matrix_set(k, r, c, col[r] / sqrt(mr * mc));
        }
    }
    /* Symmetrise away the O(delta) round-off of the finite differences. */
    for (size_t r = 0; r < dim; r++)
        for (size_t c = r + 1; c < dim; c++) {
            double v = 0.5 * (gsl_matrix_get(k, r, c) + gsl_matrix_get(k, c, r));
            gsl_matrix_set(k, r, c, v);
            gsl_matrix_set(k, c, r, v);
        }
    gsl_eigen_symm(k, eval, w);
    double wmax2 = gsl_vector_max(eval);
    result = wmax2 > 0 && isfinite(wmax2) ? 2.0 / sqrt(wmax2) : 0.0;
done:
    free(ref);
    free(col);
    if (w)
        gsl_eigen_symm_free(w);
    if (eval)
        gsl_vector_free(eval);
    if (k)
        gsl_matrix_free(k);
    qf_mca_free_arrays(m);
    free(m);
    return result;
}

/* A speed of the domain stays far below the shear-wave speed c_s: an automaton then moves a
 * small fraction of its diameter per stable step (dt ~ d/c_s) and the strains of a step stay
 * small. The message names the material behind c_s, which may be what is out of place. */
static qf_status check_speed(const qf_mca_config *full, const char *name, double speed,
                             double cs, const char *what, char *msg, size_t msg_size)
{
    if (fabs(speed) <= 0.1 * cs)
        return QF_OK;
    return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                          "mca parameter '%s' = %g m/s: |%s| must be <= 0.1 c_s = %g m/s (%s far "
                          "below the shear-wave speed c_s = sqrt(G/rho) of 'youngs_modulus' = %g "
                          "Pa, 'poisson_ratio' = %g, 'density' = %g kg/m^3)",
                          name, speed, name, 0.1 * cs, what, full->youngs_modulus,
                          full->poisson_ratio, full->density);
}

qf_status qf_mca_resolve(const qf_mca_config *cfg, qf_mca_config *full, char *msg,
                         size_t msg_size)
{
    qf_status status = qf_params_load(&qf_mca_param_table, cfg, full, msg, msg_size);
    if (status == QF_OK)
        status = qf_params_check_all(&qf_mca_param_table, full, msg, msg_size);
    if (status != QF_OK)
        return status;
    if (isnan(full->weld_stress))
        full->weld_stress = full->elastic_limit;
    if (full->plasticity != QF_MCA_PLASTICITY_NONE) {
        /* The hardening curve must harden (docs/mca-plasticity.md); checked only when used. */
        mca_hardening curve;
        status = qf_mca_hardening_from_config(&curve, full, msg, msg_size);
        if (status != QF_OK)
            return status;
    }
    if (!(full->elastic_limit < full->yield_stress &&
          full->yield_stress < full->ultimate_strength))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameters 'elastic_limit' = %g Pa, 'yield_stress' = %g Pa, "
                              "'ultimate_strength' = %g Pa: must increase strictly in this order",
                              full->elastic_limit, full->yield_stress, full->ultimate_strength);
    if (!(full->yield_strain < full->breaking_strain))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'yield_strain' = %g must be < 'breaking_strain' = %g",
                              full->yield_strain, full->breaking_strain);
    /* A domain given by its lengths: the counts follow (the lengths then hold the realised
     * values, which differ from the requested ones by less than half an automaton). */
    double pitch = full->diameter * sqrt(3.0) / 2.0;
    if (!isnan(full->length)) {
        double n = floor(full->length / full->diameter + 0.5);
        if (!(n >= 3 && n <= 1e7))
            return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                                  "mca parameter 'length' = %.9g m gives %.0f columns of "
                                  "diameter %.9g m: must give 3 to 1e7",
                                  full->length, n, full->diameter);
        full->columns = (int64_t)n;
    }
    if (!isnan(full->height)) {
        int periodic = full->boundary == QF_MCA_BOUNDARY_PERIODIC;
        double n = periodic ? 2.0 * floor(full->height / (2.0 * pitch) + 0.5)
                            : floor(full->height / pitch + 0.5);
        if (!(n >= 4 && n <= 1e7))
            return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                                  "mca parameter 'height' = %.9g m gives %.0f rows of pitch "
                                  "%.9g m: must give 4 to 1e7",
                                  full->height, n, pitch);
        full->rows = (int64_t)n;
    }
    full->length = (double)full->columns * full->diameter;
    full->height = (double)full->rows * pitch;
    if (full->columns * full->rows > QF_MCA_MAX_AUTOMATA)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameters 'columns' = %lld x 'rows' = %lld = %lld automata: "
                              "must be <= %lld, the domain budget (about %.0f GB at %d bytes "
                              "per automaton)",
                              (long long)full->columns, (long long)full->rows,
                              (long long)(full->columns * full->rows),
                              (long long)QF_MCA_MAX_AUTOMATA,
                              QF_MCA_MAX_AUTOMATA * (double)qf_mca_bytes_per_automaton(full) /
                                  1e9,
                              qf_mca_bytes_per_automaton(full));
    if (full->boundary == QF_MCA_BOUNDARY_PERIODIC && full->rows % 2 != 0)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'rows' = %lld: the periodic boundary needs an even "
                              "number of rows (hexagonal packing repeats every 2 rows)",
                              (long long)full->rows);
    if (isnan(full->thickness))
        full->thickness = full->diameter;
    if (isnan(full->skin))
        full->skin = 0.1 * full->diameter;
    if (!(full->skin < 0.5 * full->diameter))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameter 'skin' = %g m: must be < diameter/2 = %g m",
                              full->skin, 0.5 * full->diameter);
    status = qf_mca_scene_check(full, msg, msg_size);
    if (status == QF_OK)
        status = qf_mca_band_check(full, msg, msg_size);
    if (status != QF_OK)
        return status;
    mca_coeffs co;
    qf_mca_coeffs_from(full, &co);
    double cs = sqrt(co.G / full->density);
    /* Inside the table's magnitudes only Poisson's ratio at its bounds can overflow these. */
    if (!isfinite(cs) || !isfinite(co.m) || !(co.m > 0) || !isfinite(co.lambda))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameters 'youngs_modulus' = %g Pa, 'poisson_ratio' = %.17g, "
                              "'density' = %g kg/m^3 give G = %g Pa, lambda = %g Pa, c_s = %g "
                              "m/s, automaton mass %g kg: each must be finite",
                              full->youngs_modulus, full->poisson_ratio, full->density, co.G,
                              co.lambda, cs, co.m);
    qf_status speed = check_speed(full, "velocity", full->velocity, cs, "sliding", msg,
                                  msg_size);
    if (speed != QF_OK)
        return speed;
    speed = check_speed(full, "velocity_noise", full->velocity_noise, cs, "random velocities",
                        msg, msg_size);
    if (speed != QF_OK)
        return speed;
    double elastic = qf_mca_elastic_dt(full);
    if (isnan(elastic))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY,
                              "mca: out of memory for the elastic stability limit");
    if (!(elastic > 0) || !isfinite(elastic))
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "mca parameters 'youngs_modulus' = %g Pa, 'poisson_ratio' = %.17g, "
                              "'density' = %g kg/m^3, 'diameter' = %g m give no finite, positive "
                              "stiffness for the elastic stability limit",
                              full->youngs_modulus, full->poisson_ratio, full->density,
                              full->diameter);
    double viscous = qf_mca_viscous_dt(full);
    double limit = fmin(elastic, viscous);
    if (isnan(full->dt)) {
        full->dt = QF_MCA_DT_SAFETY * limit;
    } else if (full->dt > limit) {
        return qf_message_set(msg, msg_size, QF_ERR_STEP_TOO_LARGE,
                              "mca parameter 'dt' = %.6g s exceeds the stability limit %.6g s "
                              "(%s limit; elastic 2/omega_max = %.6g s, viscous 0.25 rho d^2/eta "
                              "= %.6g s); use dt <= %.6g s",
                              full->dt, limit, viscous < elastic ? "viscous" : "elastic",
                              elastic, viscous, limit);
    }
    return QF_OK;
}

qf_status qf_mca_stable_dt(const qf_mca_config *cfg, double *elastic, double *viscous)
{
    if (cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_mca_config full;
    qf_status status = qf_params_load(&qf_mca_param_table, cfg, &full, NULL, 0);
    if (status == QF_OK)
        status = qf_params_check_all(&qf_mca_param_table, &full, NULL, 0);
    if (status != QF_OK)
        return status;
    if (elastic) {
        *elastic = qf_mca_elastic_dt(&full);
        if (isnan(*elastic))
            return QF_ERR_OUT_OF_MEMORY;
        if (!(*elastic > 0) || !isfinite(*elastic))
            return QF_ERR_OUT_OF_RANGE;
    }
    if (viscous)
        *viscous = qf_mca_viscous_dt(&full);
    return QF_OK;
}
