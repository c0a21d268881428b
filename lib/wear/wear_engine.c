/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The engine duty cycle (docs/physics-wear.md §5-§7). Slider-crank kinematics with crank radius
 * r = S/2, rod length l, lambda = r/l, omega = 2 pi n, crank angle A from firing TDC:
 *
 *     x(A) = r (1 - cos A) + l (1 - sqrt(1 - lambda^2 sin^2 A))     (0 at TDC, S at BDC)
 *     v(A) = omega r (sin A + lambda sin A cos A / sqrt(1 - lambda^2 sin^2 A))
 *
 * Ring-liner pressure P(A) = ring_pressure + p_gas(A), p_gas from a table over one cycle
 * (built-in gaussian peak after firing TDC, or the host's), interpolated linearly with
 * gsl_interp after the table has been checked. The ring face (zone length L = b) wears at
 *
 *     v_ring(A) = prefactor |v| phi(|v|) c(P) (h/b)^2,
 *     phi(|v|) = boundary_fraction + (1 - boundary_fraction) exp(-|v| / film_velocity),
 *
 * and a point y of the liner wears at v_ring while the ring face [x - b/2, x + b/2] covers
 * it. Integrated over a cycle this gives per pass phi c h^2 / b (independent of the speed),
 * two passes per revolution. At v = 0 the ring wears nothing (no sliding, no transport): the
 * liner near a reversal is covered only by the ring's path within b/2 of it, so with
 * constant phi, P and h the reversal bands wear *less* than mid-stroke; they become the hot
 * spots only through the film collapse (phi -> 1 at low speed) and the gas pressure behind
 * the ring near firing TDC. With eq. (1) h ~ |v| and the reversals wear least.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "wear_internal.h"

static double cycle_length(const qf_wear_config *cfg)
{
    return cfg->cycle == QF_WEAR_FOUR_STROKE ? 4.0 * QF_PI : 2.0 * QF_PI;
}

static double omega_of(const qf_wear_config *cfg) { return 2.0 * QF_PI * cfg->rpm / 60.0; }

static void kinematics(const qf_wear_config *cfg, double a, double *x, double *v)
{
    double r = 0.5 * cfg->stroke, l = cfg->rod_length, lam = r / l;
    double s = sin(a), co = cos(a);
    double root = sqrt(1.0 - lam * lam * s * s);
    *x = r * (1.0 - co) + l * (1.0 - root);
    *v = omega_of(cfg) * r * (s + lam * s * co / root);
}

static double builtin_gas(const qf_wear_config *cfg, double a)
{
    double period = cycle_length(cfg);
    double d = fmod(a - cfg->gas_peak_angle, period);
    if (d > 0.5 * period)
        d -= period;
    else if (d < -0.5 * period)
        d += period;
    double z = d / cfg->gas_peak_width;
    return cfg->gas_pressure_peak * exp(-0.5 * z * z);
}

static void free_table(qf_wear *w)
{
    if (w->interp)
        gsl_interp_free(w->interp);
    if (w->accel)
        gsl_interp_accel_free(w->accel);
    free(w->table_angle);
    free(w->table_pressure);
    w->interp = NULL;
    w->accel = NULL;
    w->table_angle = w->table_pressure = NULL;
    w->table_count = 0;
}

/* Installs a checked table (ownership of the arrays passes to the handle). */
static qf_status install_table(qf_wear *w, double *angle, double *pressure, size_t count)
{
    gsl_interp *interp = gsl_interp_alloc(gsl_interp_linear, count);
    gsl_interp_accel *accel = gsl_interp_accel_alloc();
    if (interp == NULL || accel == NULL) {
        if (interp)
            gsl_interp_free(interp);
        if (accel)
            gsl_interp_accel_free(accel);
        free(angle);
        free(pressure);
        return QF_ERR_OUT_OF_MEMORY;
    }
    /* The arguments were checked (count >= 2, angles strictly increasing): GSL cannot fail. */
    gsl_interp_init(interp, angle, pressure, count);
    free_table(w);
    w->table_angle = angle;
    w->table_pressure = pressure;
    w->table_count = count;
    w->interp = interp;
    w->accel = accel;
    return QF_OK;
}

static qf_status builtin_table(qf_wear *w)
{
    size_t count = QF_WEAR_BUILTIN_TABLE_POINTS;
    double *a = malloc(count * sizeof *a), *p = malloc(count * sizeof *p);
    if (a == NULL || p == NULL) {
        free(a);
        free(p);
        return QF_ERR_OUT_OF_MEMORY;
    }
    double period = cycle_length(&w->cfg);
    for (size_t i = 0; i < count; i++) {
        a[i] = period * (double)i / (double)(count - 1);
        p[i] = builtin_gas(&w->cfg, a[i]);
    }
    a[count - 1] = period;
    return install_table(w, a, p, count);
}

qf_status qf_wear_engine_init(qf_wear *w)
{
    size_t n = (size_t)w->cfg.profile_points;
    w->profile_y = calloc(n, sizeof *w->profile_y);
    w->profile_rate = calloc(n, sizeof *w->profile_rate);
    if (w->profile_y == NULL || w->profile_rate == NULL)
        return QF_ERR_OUT_OF_MEMORY;
    return builtin_table(w);
}

void qf_wear_engine_free(qf_wear *w)
{
    free_table(w);
    free(w->profile_y);
    free(w->profile_rate);
    w->profile_y = w->profile_rate = NULL;
}

qf_status qf_wear_set_pressure_table(qf_wear *w, const double *angle, const double *pressure,
                                     size_t count)
{
    if (w == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status idle = qf_handle_idle(&w->core, "qf_wear_set_pressure_table");
    if (idle != QF_OK)
        return idle;
    if (count == 0 && angle == NULL && pressure == NULL) {
        qf_status status = builtin_table(w);
        return status == QF_OK
                   ? status
                   : qf_handle_fail(&w->core, status, "out of memory for the gas table");
    }
    if (angle == NULL || pressure == NULL)
        return qf_handle_fail(&w->core, QF_ERR_NULL_ARGUMENT,
                              "qf_wear_set_pressure_table: crank_angle or gas_pressure is NULL");
    if (count < 2)
        return qf_handle_fail(&w->core, QF_ERR_INVALID_ARGUMENT,
                              "gas pressure table: %zu points: needs at least 2", count);
    double period = cycle_length(&w->cfg);
    const char *cycle = w->cfg.cycle == QF_WEAR_FOUR_STROKE ? "four_stroke" : "two_stroke";
    for (size_t i = 0; i < count; i++) {
        if (!isfinite(angle[i]))
            return qf_handle_fail(&w->core, QF_ERR_FORMAT,
                                  "gas pressure table: crank_angle[%zu] = %g rad: must be finite",
                                  i, angle[i]);
        if (i > 0 && !(angle[i] > angle[i - 1]))
            return qf_handle_fail(&w->core, QF_ERR_FORMAT,
                                  "gas pressure table: crank_angle[%zu] = %.9g rad is not above "
                                  "crank_angle[%zu] = %.9g rad: angles must be strictly "
                                  "increasing",
                                  i, angle[i], i - 1, angle[i - 1]);
        if (!isfinite(pressure[i]) || pressure[i] < 0)
            return qf_handle_fail(&w->core, QF_ERR_FORMAT,
                                  "gas pressure table: gas_pressure[%zu] = %g Pa: must be finite "
                                  "and >= 0",
                                  i, pressure[i]);
        if (!(w->cfg.ring_pressure + pressure[i] < w->cfg.yield_stress))
            return qf_handle_fail(&w->core, QF_ERR_OUT_OF_RANGE,
                                  "gas pressure table: gas_pressure[%zu] = %.9g Pa: "
                                  "ring_pressure + gas_pressure must be < yield_stress = %.9g Pa",
                                  i, pressure[i], w->cfg.yield_stress);
    }
    double tol = 1e-9 * period;
    if (fabs(angle[0]) > tol || fabs(angle[count - 1] - period) > tol)
        return qf_handle_fail(&w->core, QF_ERR_FORMAT,
                              "gas pressure table: crank angles span %.9g to %.9g rad: must span "
                              "exactly one %s cycle, 0 to %.9g rad",
                              angle[0], angle[count - 1], cycle, period);
    double *a = malloc(count * sizeof *a), *p = malloc(count * sizeof *p);
    if (a == NULL || p == NULL) {
        free(a);
        free(p);
        return qf_handle_fail(&w->core, QF_ERR_OUT_OF_MEMORY, "out of memory for the gas table");
    }
    memcpy(a, angle, count * sizeof *a);
    memcpy(p, pressure, count * sizeof *p);
    a[0] = 0.0; /* within tol: pin the ends so that every wrapped angle is inside */
    a[count - 1] = period;
    qf_status status = install_table(w, a, p, count);
    return status == QF_OK ? status
                           : qf_handle_fail(&w->core, status, "out of memory for the gas table");
}

static double gas_at(const qf_wear *w, double a)
{
    double period = cycle_length(&w->cfg);
    double x = fmod(a, period);
    if (x < 0)
        x += period;
    if (x > period) /* rounding */
        x = period;
    return gsl_interp_eval(w->interp, w->table_angle, w->table_pressure, x, w->accel);
}

static double boundary_share(const qf_wear_config *cfg, double speed)
{
    if (!(cfg->film_velocity > 0))
        return cfg->boundary_fraction;
    return cfg->boundary_fraction +
           (1.0 - cfg->boundary_fraction) * exp(-speed / cfg->film_velocity);
}

/* The ring at angle a; fails only when h leaves (0, b). */
static qf_status point_at(qf_wear *w, double a, qf_wear_engine_point *pt)
{
    const qf_wear_config *cfg = &w->cfg;
    double x, v;
    kinematics(cfg, a, &x, &v);
    double speed = fabs(v);
    double gas = gas_at(w, a);
    double p = cfg->ring_pressure + gas;
    double h = qf_wear_depth_for(cfg, speed, w->observed_depth);
    if (!(h < cfg->ring_width) || !(h >= 0))
        return qf_handle_fail(&w->core, QF_ERR_OUT_OF_RANGE,
                              "wear engine: layer depth %.9g m at crank angle %.6g rad is out of "
                              "range: must be < ring_width = %.9g m",
                              h, a, cfg->ring_width);
    double c = isnan(cfg->contact_fraction) ? p / cfg->yield_stress : cfg->contact_fraction;
    double phi = boundary_share(cfg, speed);
    double ratio = h / cfg->ring_width;
    pt->crank_angle = a;
    pt->position = x;
    pt->velocity = v;
    pt->gas_pressure = gas;
    pt->pressure = p;
    pt->contact_fraction = c;
    pt->boundary_fraction = phi;
    pt->layer_depth = h;
    pt->ring_wear_velocity = w->prefactor * speed * phi * c * ratio * ratio;
    return QF_OK;
}

qf_status qf_wear_engine_at(qf_wear *w, double a, qf_wear_engine_point *point)
{
    if (w == NULL || point == NULL)
        return QF_ERR_NULL_ARGUMENT;
    if (!isfinite(a))
        return qf_handle_fail(&w->core, QF_ERR_OUT_OF_RANGE,
                              "qf_wear_engine_at: crank_angle = %g rad: must be finite", a);
    size_t size = point->struct_size;
    if (size < sizeof(size_t) || size > sizeof(qf_wear_engine_point))
        return qf_handle_fail(&w->core, QF_ERR_ABI_MISMATCH,
                              "qf_wear_engine_point struct_size = %zu not supported", size);
    qf_wear_engine_point full;
    qf_status status = point_at(w, a, &full);
    if (status != QF_OK)
        return status;
    memcpy((char *)point + sizeof size, (const char *)&full + sizeof size, size - sizeof size);
    return QF_OK;
}

/* Adds `dz` to the liner points covered by the ring face while its centre moves from xa to
 * xb, each in proportion to the share of the move during which it is covered. */
static void deposit(qf_wear *w, double xa, double xb, double dz, double half_b, double y0,
                    double dy)
{
    double lo = fmin(xa, xb), hi = fmax(xa, xb), len = hi - lo;
    size_t n = w->profile_count;
    double first = ceil((lo - half_b - y0) / dy), last = floor((hi + half_b - y0) / dy);
    if (first < 0)
        first = 0;
    if (last > (double)(n - 1))
        last = (double)(n - 1);
    for (size_t i = (size_t)first; (double)i <= last; i++) {
        double y = y0 + dy * (double)i;
        double share;
        if (len > 0) {
            double a = fmax(lo, y - half_b), b = fmin(hi, y + half_b);
            share = b > a ? (b - a) / len : 0.0;
        } else {
            share = fabs(y - lo) < half_b ? 1.0 : 0.0;
        }
        w->profile_rate[i] += dz * share;
    }
}

qf_status qf_wear_engine(qf_wear *w, qf_wear_engine_result *result)
{
    if (w == NULL || result == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status idle = qf_handle_idle(&w->core, "qf_wear_engine");
    if (idle != QF_OK)
        return idle;
    size_t size = result->struct_size;
    if (size < sizeof(size_t) || size > sizeof(qf_wear_engine_result))
        return qf_handle_fail(&w->core, QF_ERR_ABI_MISMATCH,
                              "qf_wear_engine_result struct_size = %zu not supported", size);
    const qf_wear_config *cfg = &w->cfg;
    double period = cycle_length(cfg);
    double omega = omega_of(cfg);
    double revs = period / (2.0 * QF_PI);
    size_t steps = (size_t)cfg->crank_steps * (size_t)revs;
    double da = period / (double)steps, dt = da / omega, t_cycle = period / omega;
    double b = cfg->ring_width, half_b = 0.5 * b, S = cfg->stroke;
    size_t n = (size_t)cfg->profile_points;
    double y0 = -half_b, dy = (S + b) / (double)(n - 1);
    w->profile_count = n;
    for (size_t i = 0; i < n; i++) {
        w->profile_y[i] = y0 + dy * (double)i;
        w->profile_rate[i] = 0.0;
    }
    qf_wear_engine_result r;
    memset(&r, 0, sizeof r);
    double sum_p = 0, sum_ring = 0;
    double xa, va;
    kinematics(cfg, 0.0, &xa, &va);
    for (size_t j = 0; j < steps; j++) {
        double a_mid = ((double)j + 0.5) * da;
        double xb, vb;
        kinematics(cfg, (double)(j + 1) * da, &xb, &vb);
        qf_wear_engine_point pt;
        qf_status status = point_at(w, a_mid, &pt);
        if (status != QF_OK) {
            w->profile_count = 0;
            return status;
        }
        double dz = pt.ring_wear_velocity * dt;
        sum_p += pt.pressure * dt;
        sum_ring += dz;
        deposit(w, xa, xb, dz, half_b, y0, dy);
        if (a_mid < QF_PI && fabs(pt.velocity) > r.max_piston_speed) {
            r.max_piston_speed = fabs(pt.velocity);
            r.max_speed_angle = a_mid;
        }
        xa = xb;
    }
    double sum = 0, vmax = -1, tdc = 0, bdc = 0;
    for (size_t i = 0; i < n; i++) {
        double rate = w->profile_rate[i] / t_cycle;
        w->profile_rate[i] = rate;
        sum += (i == 0 || i == n - 1) ? 0.5 * rate : rate;
        if (rate > vmax) {
            vmax = rate;
            r.max_wear_position = w->profile_y[i];
        }
        if (w->profile_y[i] <= b && rate > tdc)
            tdc = rate;
        if (w->profile_y[i] >= S - b && rate > bdc)
            bdc = rate;
    }
    double nrev = cfg->rpm / 60.0;
    /* Mid stroke: interpolate between the grid points around S/2. */
    double u = (0.5 * S - y0) / dy;
    size_t k = (size_t)floor(u);
    if (k >= n - 1)
        k = n - 2;
    double f = u - (double)k;
    double mid = (1.0 - f) * w->profile_rate[k] + f * w->profile_rate[k + 1];
    r.struct_size = sizeof r;
    r.crank_radius = 0.5 * S;
    r.rod_ratio = 0.5 * S / cfg->rod_length;
    r.revolutions_per_second = nrev;
    r.mean_piston_speed = 2.0 * S * nrev;
    r.mean_pressure = sum_p / t_cycle;
    r.mean_ring_wear_velocity = sum_ring / t_cycle;
    r.mid_stroke_wear_velocity = mid;
    r.mid_stroke_wear_per_pass = mid / (2.0 * nrev);
    r.mean_liner_wear_velocity = sum / (double)(n - 1);
    r.mean_liner_wear_nm_per_hour = r.mean_liner_wear_velocity * 1e9 * 3600.0;
    r.max_liner_wear_velocity = vmax;
    r.reversal_wear_velocity_tdc = tdc;
    r.reversal_wear_velocity_bdc = bdc;
    r.profile_points = (uint64_t)n;
    memcpy((char *)result + sizeof size, (const char *)&r + sizeof size, size - sizeof size);
    return QF_OK;
}

qf_status qf_wear_engine_profile(const qf_wear *w, double *position, double *wear_velocity,
                                 size_t capacity, size_t *count)
{
    if (w == NULL || count == NULL)
        return QF_ERR_NULL_ARGUMENT;
    *count = w->profile_count;
    if (position == NULL && wear_velocity == NULL)
        return QF_OK;
    if (capacity < w->profile_count)
        return QF_ERR_BUFFER_TOO_SMALL;
    for (size_t i = 0; i < w->profile_count; i++) {
        if (position)
            position[i] = w->profile_y[i];
        if (wear_velocity)
            wear_velocity[i] = w->profile_rate[i];
    }
    return QF_OK;
}
