/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Whole-config validation: per-field bounds from the table, the unit system (chain_units.c),
 * the combinations, automatic values (bottom_damping, dt), and the stability limit of the
 * fixed-step schemes (docs/physics-chain.md §6). The limit is computed for the scheme's own amplification matrix on the
 * stiffest, most damped linear mode: omega_max^2 = 4 f0 k/m and damping rate c_max =
 * max(4 alpha, 2 alpha + alpha1)/m (Gershgorin bounds of the stiffness and damping matrices,
 * bottom dashpot included), so a dt at or below it is stable for the linearised chain.
 */
#include <math.h>
#include <stdio.h>

#include "chain_internal.h"
#include "core/message.h"

void qf_chain_coeffs_from(const qf_chain_config *cfg, chain_coeffs *co)
{
    co->n = (size_t)cfg->layers;
    co->velocity_drive = cfg->drive == QF_CHAIN_DRIVE_VELOCITY;
    co->first = co->velocity_drive ? 1 : 0;
    co->bottom_spring = cfg->bottom_interface == QF_CHAIN_BOTTOM_SPRING;
    co->m = cfg->sheet_mass;
    co->inv_m = 1.0 / cfg->sheet_mass;
    co->f0 = cfg->amplitude;
    co->k = 2.0 * QF_PI / cfg->period;
    co->alpha = cfg->damping;
    co->alpha1 = isnan(cfg->bottom_damping) ? sqrt(cfg->sheet_mass * cfg->amplitude * co->k)
                                            : cfg->bottom_damping;
    co->ramp_time = cfg->ramp_time;
}

/* One step of each fixed-step scheme on x'' = -w2 x - c x', as a 2x2 matrix. */
static void amplification(int integrator, double w2, double c, double h, double m[2][2])
{
    for (int col = 0; col < 2; col++) {
        double x = col == 0 ? 1.0 : 0.0, v = col == 0 ? 0.0 : 1.0;
        if (integrator == QF_CHAIN_VERLET) {
            double a = -w2 * x - c * v;
            double vh = v + 0.5 * h * a;
            double x1 = x + h * vh;
            double cc = -w2 * x1;
            double vs = vh + 0.5 * h * (cc - c * vh);
            double v1 = vh + 0.5 * h * (cc - c * vs);
            x = x1;
            v = v1;
        } else { /* rk4 */
            double k1x = v, k1v = -w2 * x - c * v;
            double x2 = x + 0.5 * h * k1x, v2 = v + 0.5 * h * k1v;
            double k2x = v2, k2v = -w2 * x2 - c * v2;
            double x3 = x + 0.5 * h * k2x, v3 = v + 0.5 * h * k2v;
            double k3x = v3, k3v = -w2 * x3 - c * v3;
            double x4 = x + h * k3x, v4 = v + h * k3v;
            double k4x = v4, k4v = -w2 * x4 - c * v4;
            x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
            v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        }
        m[0][col] = x;
        m[1][col] = v;
    }
}

/* Largest |eigenvalue| of a 2x2 matrix. The discriminant is formed from the entries, not as
 * tr^2 - 4 det, which cancels catastrophically for nearly-identity matrices (small steps). */
static double spectral_radius(double m[2][2])
{
    double tr = m[0][0] + m[1][1];
    double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    double diff = m[0][0] - m[1][1];
    double disc = diff * diff + 4.0 * m[0][1] * m[1][0];
    if (disc < 0)
        return sqrt(fabs(det));
    double big = 0.5 * (tr + copysign(sqrt(disc), tr));
    double small = big != 0.0 ? det / big : 0.0;
    return fmax(fabs(big), fabs(small));
}

static int stable(int integrator, double w2, double c, double h)
{
    double m[2][2];
    amplification(integrator, w2, c, h, m);
    return spectral_radius(m) <= 1.0 + 1e-12;
}

/* omega^2 and the damping rate of the stiffest, most damped linear mode (Gershgorin). */
static void stiffest_mode(const chain_coeffs *co, double *w2, double *c)
{
    double kappa = co->f0 * co->k;
    if (co->n == 0) { /* a single free sheet on the base */
        *w2 = kappa * co->inv_m;
        *c = co->alpha1 * co->inv_m;
    } else {
        *w2 = 4.0 * kappa * co->inv_m;
        *c = fmax(4.0 * co->alpha, 2.0 * co->alpha + co->alpha1) * co->inv_m;
    }
}

double qf_chain_stable_dt_of(const qf_chain_config *cfg)
{
    if (cfg->integrator != QF_CHAIN_VERLET && cfg->integrator != QF_CHAIN_RK4)
        return HUGE_VAL;
    chain_coeffs co;
    qf_chain_coeffs_from(cfg, &co);
    double w2, c;
    stiffest_mode(&co, &w2, &c);
    double lo = 1e-6 / (sqrt(w2) + c), hi = lo;
    while (stable((int)cfg->integrator, w2, c, hi)) {
        lo = hi;
        hi *= 2.0;
        if (hi > 1e300)
            return HUGE_VAL;
    }
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
        double mid = 0.5 * (lo + hi);
        if (stable((int)cfg->integrator, w2, c, mid))
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* The fastest of: the sheet oscillation (0.02 rad per step at omega0), the top dragged
 * across the washboard (0.25 rad of k*V*dt per step) and the stability limit (half of it);
 * *which tells the one that set dt. */
static double auto_dt_of(const chain_coeffs *co, double limit, double velocity,
                         chain_dt_limit *which)
{
    double dt = 0.02 / sqrt(co->f0 * co->k * co->inv_m);
    *which = CHAIN_DT_OSCILLATION;
    if (co->velocity_drive && velocity != 0.0 && 0.25 / (co->k * fabs(velocity)) < dt) {
        dt = 0.25 / (co->k * fabs(velocity));
        *which = CHAIN_DT_WASHBOARD;
    }
    if (isfinite(limit) && 0.5 * limit < dt) {
        dt = 0.5 * limit;
        *which = CHAIN_DT_STABILITY;
    }
    return dt;
}

double qf_chain_auto_dt(const chain_coeffs *co, double limit, double velocity)
{
    chain_dt_limit which;
    return auto_dt_of(co, limit, velocity, &which);
}

int qf_chain_auto_dt_cause(const qf_chain_config *cfg, const chain_coeffs *co, double limit,
                           double velocity, char *buf, size_t size)
{
    chain_dt_limit which;
    double dt = auto_dt_of(co, limit, velocity, &which);
    /* Terse: the cause follows a message of the step budget in a buffer of fixed size. */
    if (which == CHAIN_DT_WASHBOARD)
        return snprintf(buf, size, "automatic dt = %.3g s, 0.25 rad of k |V| from velocity = "
                        "%.3g, period = %.3g", dt, velocity, cfg->period);
    if (which == CHAIN_DT_OSCILLATION)
        return snprintf(buf, size, "automatic dt = %.3g s, 0.02 rad of omega0 from amplitude = "
                        "%.3g, period = %.3g, sheet_mass = %.3g", dt, cfg->amplitude, cfg->period,
                        cfg->sheet_mass);
    /* The stability limit: the larger of the stiffness and the damping rate sets it. */
    double w2, c;
    stiffest_mode(co, &w2, &c);
    if (c > sqrt(w2))
        return snprintf(buf, size, "automatic dt = %.3g s, half the stability limit of damping = "
                        "%.3g, bottom_damping = %.3g, sheet_mass = %.3g", dt, co->alpha,
                        co->alpha1, co->m);
    return snprintf(buf, size, "automatic dt = %.3g s, half the stability limit of amplitude = "
                    "%.3g, period = %.3g, sheet_mass = %.3g", dt, co->f0, cfg->period, co->m);
}

qf_status qf_chain_load_config(const qf_chain_config *cfg, qf_chain_config *full, char *msg,
                        size_t msg_size)
{
    qf_status status = qf_params_load(&qf_chain_param_table, cfg, full, msg, msg_size);
    if (status == QF_OK)
        status = qf_params_check_all(&qf_chain_param_table, full, msg, msg_size);
    if (status == QF_OK)
        status = qf_chain_units_resolve(cfg->struct_size, full, msg, msg_size);
    return status;
}

qf_status qf_chain_resolve(const qf_chain_config *cfg, qf_chain_config *full, char *msg,
                           size_t msg_size)
{
    qf_status status = qf_chain_load_config(cfg, full, msg, msg_size);
    if (status != QF_OK)
        return status;
    if (full->drive == QF_CHAIN_DRIVE_VELOCITY && full->layers < 1)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "chain parameter 'layers' = %lld: the velocity drive needs at "
                              "least one free sheet (layers >= 1)",
                              (long long)full->layers);
    if (full->integrator == QF_CHAIN_MSBDF && full->layers > QF_CHAIN_MSBDF_MAX_LAYERS)
        return qf_message_set(msg, msg_size, QF_ERR_NOT_SUPPORTED,
                              "chain parameter 'layers' = %lld is too large for integrator "
                              "'msbdf' (dense 2N x 2N Jacobian): must be <= %d; use verlet, "
                              "rk4 or rkf45",
                              (long long)full->layers, QF_CHAIN_MSBDF_MAX_LAYERS);
    if (full->integrator == QF_CHAIN_DOP853 && full->rtol < QF_CHAIN_DOP853_MIN_RTOL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_RANGE,
                              "chain parameter 'rtol' = %g is below %g (100 x machine "
                              "epsilon), the finest relative tolerance integrator 'dop853' "
                              "can hold: use rtol >= %g",
                              full->rtol, QF_CHAIN_DOP853_MIN_RTOL, QF_CHAIN_DOP853_MIN_RTOL);
    chain_coeffs co;
    qf_chain_coeffs_from(full, &co);
    full->bottom_damping = co.alpha1;
    double omega0 = sqrt(co.f0 * co.k * co.inv_m);
    double limit = qf_chain_stable_dt_of(full);
    int adaptive = full->integrator != QF_CHAIN_VERLET && full->integrator != QF_CHAIN_RK4;
    if (isnan(full->dt)) {
        /* the adaptive integrators step freely: no dt */
        if (!adaptive)
            full->dt = qf_chain_auto_dt(&co, limit, full->velocity);
    } else if (full->dt > limit) {
        char name[16];
        qf_chain_config_get_string(full, "integrator", name, sizeof name);
        return qf_message_set(msg, msg_size, QF_ERR_STEP_TOO_LARGE,
                              "chain parameter 'dt' = %.17g s exceeds the stability limit %.17g s "
                              "of integrator '%s' (omega_max = %.4g 1/s, damping %.4g 1/s); "
                              "use dt <= %.17g s or integrator 'msbdf'",
                              full->dt, limit, name, 2.0 * omega0,
                              fmax(4.0 * co.alpha, 2.0 * co.alpha + co.alpha1) * co.inv_m,
                              limit);
    }
    return QF_OK;
}

qf_status qf_chain_stable_dt(const qf_chain_config *cfg, double *dt_max)
{
    if (cfg == NULL || dt_max == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_chain_config full;
    qf_status status = qf_chain_load_config(cfg, &full, NULL, 0);
    if (status != QF_OK)
        return status;
    *dt_max = qf_chain_stable_dt_of(&full);
    return QF_OK;
}
