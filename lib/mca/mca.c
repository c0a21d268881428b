/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The MCA handle: creation, velocity-Verlet stepping with drive and observe callbacks, the
 * lock against mutation from callbacks, blow-up and lost-automaton detection with rollback. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/message.h"
#include "mca_internal.h"

double qf_mca_ramp(const qf_mca *m, double t)
{
    double tr = m->cfg.ramp_time;
    return (tr > 0 && t < tr) ? t / tr : 1.0;
}

double qf_mca_ramp_integral(const qf_mca *m, double t)
{
    double tr = m->cfg.ramp_time;
    if (tr > 0 && t < tr)
        return 0.5 * t * t / tr;
    return tr > 0 ? t - 0.5 * tr : t;
}

void qf_mca_destroy(qf_mca *m)
{
    if (m == NULL || m->core.busy)
        return;
    if (m->rng)
        gsl_rng_free(m->rng);
    qf_mca_free_arrays(m);
    free(m);
}

/* Places the rigid top row at its prescribed x offset and its rigid-body y state. */
static void place_top(qf_mca *m, double vx)
{
    size_t first = m->n - m->ntop;
    for (size_t k = first; k < m->n; k++) {
        m->x[k] = m->x0[k] + m->sc.top_x;
        m->y[k] = m->y0[k] + m->sc.top_y;
        m->vx[k] = vx;
        m->vy[k] = m->sc.top_vy;
    }
}

static void sum_top_forces(qf_mca *m)
{
    double fx = 0.0, fy = 0.0;
    for (size_t k = m->n - m->ntop; k < m->n; k++) {
        fx += m->fx[k];
        fy += m->fy[k];
    }
    m->sc.top_fx = fx;
    m->sc.top_fy = fy;
}

qf_status qf_mca_create(const qf_mca_config *cfg, qf_mca **out, char *msg, size_t msg_size)
{
    if (out == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT,
                              "qf_mca_create: the handle pointer is NULL");
    *out = NULL;
    qf_mca_config full;
    qf_status status = qf_mca_resolve(cfg, &full, msg, msg_size);
    if (status != QF_OK)
        return status;
    qf_mca *m = calloc(1, sizeof *m);
    if (m == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY, "out of memory for an mca");
    m->cfg = full;
    qf_mca_coeffs_from(&m->cfg, &m->co);
    status = qf_mca_build(m);
    if (status == QF_OK && (m->rng = gsl_rng_alloc(gsl_rng_mt19937)) == NULL)
        status = QF_ERR_OUT_OF_MEMORY;
    if (status != QF_OK) {
        qf_mca_destroy(m);
        return qf_message_set(msg, msg_size, status,
                              "out of memory for an mca domain of %lld x %lld automata",
                              (long long)full.columns, (long long)full.rows);
    }
    gsl_rng_set(m->rng, (unsigned long)m->cfg.seed);
    if (m->cfg.velocity_noise > 0) {
        double a = m->cfg.velocity_noise, px = 0, py = 0;
        size_t nfree = 0;
        for (size_t i = 0; i < m->n; i++) {
            if (m->kind[i] != MCA_FREE)
                continue;
            m->vx[i] = a * (2.0 * gsl_rng_uniform(m->rng) - 1.0);
            m->vy[i] = a * (2.0 * gsl_rng_uniform(m->rng) - 1.0);
            px += m->vx[i];
            py += m->vy[i];
            nfree++;
        }
        if (m->co.periodic_y) /* a free block: no drift of the centre of mass */
            for (size_t i = 0; i < m->n; i++) {
                m->vx[i] -= px / (double)nfree;
                m->vy[i] -= py / (double)nfree;
            }
    }
    m->drive.struct_size = sizeof m->drive;
    m->drive.velocity = m->cfg.velocity;
    m->drive.pressure = m->cfg.pressure;
    m->drive.shear_stress = NAN;
    if (m->co.friction)
        place_top(m, m->drive.velocity * qf_mca_ramp(m, 0.0));
    qf_mca_forces(m);
    sum_top_forces(m);
    m->dt = m->cfg.dt;
    double elastic = qf_mca_elastic_dt(&m->cfg);
    m->stable_dt = fmin(elastic, qf_mca_viscous_dt(&m->cfg));
    qf_handle_init(&m->core, "mca");
    m->stats.struct_size = sizeof m->stats;
    m->stats.automata = m->n;
    m->stats.linked_pairs = m->nbonds;
    m->stats.dt = m->dt;
    m->stats.stable_dt = m->stable_dt;
    m->stats.contacts = m->active_contacts;
    *out = m;
    return QF_OK;
}

const char *qf_mca_last_error(const qf_mca *m) { return m ? m->core.last_error : ""; }

qf_status qf_mca_get_config(const qf_mca *m, qf_mca_config *cfg)
{
    if (m == NULL || cfg == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_params_copy_out(&qf_mca_param_table, &m->cfg, cfg);
}

qf_status qf_mca_set_drive(qf_mca *m, qf_drive_fn fn, void *user)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_handle_set_drive(&m->core, fn, user, "qf_mca_set_drive");
}

qf_status qf_mca_set_observer(qf_mca *m, qf_observe_fn fn, void *user, uint64_t every_n_steps)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    return qf_handle_set_observer(&m->core, fn, user, every_n_steps, "qf_mca_set_observer");
}

static qf_status apply_drive(qf_mca *m)
{
    qf_drive d = m->drive;
    d.struct_size = sizeof d;
    d.step = m->sc.step;
    d.time = m->sc.time;
    int r = m->core.drive_fn(&d, m->core.drive_user);
    if (r > 0)
        return QF_STOPPED;
    if (r < 0)
        return qf_handle_fail(&m->core, QF_ERR_ABORTED,
                              "drive callback returned %d before step %llu", r,
                              (unsigned long long)m->sc.step);
    double cs = sqrt(m->co.G / m->cfg.density);
    if (!isfinite(d.velocity) || fabs(d.velocity) > 0.1 * cs)
        return qf_handle_fail(
            &m->core, QF_ERR_INVALID_ARGUMENT,
            "drive callback set velocity = %g m/s before step %llu: must be finite with "
            "|velocity| <= 0.1 c_s = %g m/s",
            d.velocity, (unsigned long long)m->sc.step, 0.1 * cs);
    if (!(d.pressure > 0) || !isfinite(d.pressure))
        return qf_handle_fail(
            &m->core, QF_ERR_INVALID_ARGUMENT,
            "drive callback set pressure = %g Pa before step %llu: must be finite and > 0",
            d.pressure, (unsigned long long)m->sc.step);
    m->drive.velocity = d.velocity;
    m->drive.pressure = d.pressure;
    return QF_OK;
}

/* Blow-up and lost-automaton sweep; returns the offending automaton or -1 and says why.
 * A blow-up is a non-finite state, an automaton moving more than d/2 (or turning more than
 * 1 rad) in one step, or a linked pair strained beyond QF_MCA_BLOWUP_STRAIN: in a periodic
 * box the minimum image keeps an exploded lattice finite, so finiteness alone is not enough. */
/* The bounds of the state screen for a step h (the top's y offset as at the screen). */
static void screen_bounds(const qf_mca *m, double h, mca_sweep *how)
{
    how->ylo = -2.0 * m->co.d;
    how->yhi = m->co.ly + m->sc.top_y + 2.0 * m->co.d;
    how->vmax = 0.5 * m->co.d / h;
    how->wmax = 1.0 / h;
}

/* The automaton that failed the screen (suspect: the sweep's verdict), or -1. */
static long check_state(const qf_mca *m, const mca_sweep *how, int suspect, int *lost,
                        const char **why)
{
    double ylo = how->ylo, yhi = how->yhi, vmax = how->vmax, wmax = how->wmax;
    *lost = 0;
    for (size_t i = 0; suspect && i < m->n; i++) {
        double s = m->x[i] + m->y[i] + m->vx[i] + m->vy[i] + m->th[i] + m->om[i];
        if (!isfinite(s)) {
            *why = "non-finite state";
            return (long)i;
        }
        if (!(fabs(m->vx[i]) <= vmax && fabs(m->vy[i]) <= vmax && fabs(m->om[i]) <= wmax)) {
            *why = "an automaton moving more than d/2 or turning more than 1 rad per step";
            return (long)i;
        }
        if (m->co.friction && (m->y[i] < ylo || m->y[i] > yhi)) {
            *lost = 1;
            return (long)i;
        }
    }
    if (!(m->worst_strain <= QF_MCA_BLOWUP_STRAIN)) {
        *why = "a linked pair strained beyond 0.5";
        return m->worst_pair_i >= 0 ? (long)m->worst_pair_i : 0;
    }
    return -1;
}

/* The opening half kick and drift of every free automaton (velocity Verlet). */
static void drift_all(qf_mca *m, double hm, double hj, double h)
{
    for (size_t i = 0; i < m->n; i++) {
        if (m->kind[i] != MCA_FREE)
            continue;
        m->vx[i] += hm * m->fx[i];
        m->vy[i] += hm * m->fy[i];
        m->x[i] += h * m->vx[i];
        m->y[i] += h * m->vy[i];
        if (m->co.rotation) {
            m->om[i] += hj * m->tq[i];
            m->th[i] += h * m->om[i];
        }
    }
}

static qf_status step_once(qf_mca *m, double h)
{
    if (m->core.drive_fn) {
        qf_mca_measure_pairs(m); /* the callback may observe the domain */
        qf_status status = apply_drive(m);
        if (status != QF_OK)
            return status;
    }
    const mca_coeffs *co = &m->co;
    double t0 = m->sc.time, t1 = t0 + h;
    double hm = 0.5 * h / co->m, hj = 0.5 * h / co->J;
    double fn = m->drive.pressure * m->sc.lx * co->tz;
    if (co->friction) {
        double v = m->drive.velocity;
        double x1 = m->sc.top_x + v * (qf_mca_ramp_integral(m, t1) - qf_mca_ramp_integral(m, t0));
        double vhalf = (x1 - m->sc.top_x) / h;
        m->sc.top_vy += 0.5 * h * (m->sc.top_fy - fn) / m->top_mass;
        m->sc.top_y += h * m->sc.top_vy;
        m->sc.top_x = x1;
        place_top(m, vhalf);
    }
    /* The drift joins the sweep when the last sweep found that it moves no free automaton
     * beyond the skin test and the rigid ones have not moved beyond it either; otherwise it
     * runs first and the contacts are rebuilt if the test says so. */
    mca_sweep how = {.kinematics = 1, .kick = 1, .h = h, .hm = hm, .hj = hj};
    how.drift = m->next_valid && m->next_h == h && !m->next_moved &&
                !qf_mca_moved_beyond(m, m->x, m->y, 0, m->free_lo) &&
                !qf_mca_moved_beyond(m, m->x, m->y, m->free_hi, m->n);
    if (!how.drift) {
        drift_all(m, hm, hj, h);
        if (qf_mca_needs_rebuild(m)) {
            qf_status status = qf_mca_rebuild_contacts(m);
            if (status != QF_OK)
                return qf_handle_fail(&m->core, status, "out of memory for the contact list in step %llu",
                            (unsigned long long)m->sc.step);
        }
    }
    /* The forces at the new positions, the closing half kick and the state screen in one
     * sweep; the top's state changes after it, so its row is screened again. */
    screen_bounds(m, h, &how);
    int suspect = qf_mca_sweep(m, &how);
    if (co->friction) {
        sum_top_forces(m);
        m->sc.top_vy += 0.5 * h * (m->sc.top_fy - fn) / m->top_mass;
        place_top(m, m->drive.velocity * qf_mca_ramp(m, t1));
        screen_bounds(m, h, &how);
        suspect |= qf_mca_state_suspect(m, m->n - m->ntop, m->n, &how);
    }
    int lost = 0;
    const char *why = "";
    long bad = check_state(m, &how, suspect, &lost, &why);
    if (bad >= 0) {
        if (lost)
            return qf_handle_fail(
                &m->core, QF_ERR_LOST,
                "automaton %ld (row %d) left the domain through a non-periodic side in "
                "step %llu (t = %.6g s, y = %.6g m); the state of the start of the call "
                "is restored",
                bad, m->row[bad], (unsigned long long)m->sc.step, t0, m->y[bad]);
        return qf_handle_fail(
            &m->core, QF_ERR_UNSTABLE,
            "mca step %llu (t = %.6g s) blew up at automaton %ld (row %d): %s; dt = "
            "%.6g s (stable limit %.6g s); the state of the start of the call is "
            "restored",
            (unsigned long long)m->sc.step, t0, bad, m->row[bad], why, h, m->stable_dt);
    }
    m->sc.time = t1;
    m->sc.step++;
    m->stats.steps = m->sc.step;
    m->stats.contacts = m->active_contacts;
    if (m->core.observe_fn && m->sc.step % m->core.observe_every == 0) {
        qf_mca_measure_pairs(m);
        qf_observation obs;
        qf_mca_fill_observation(m, &obs);
        int r = m->core.observe_fn(&obs, m->core.observe_user);
        if (r > 0)
            return QF_STOPPED;
        if (r < 0)
            return qf_handle_fail(&m->core, QF_ERR_ABORTED,
                                  "observe callback returned %d after step %llu", r,
                                  (unsigned long long)m->sc.step);
    }
    return QF_OK;
}

static double **dynamic_arrays(qf_mca *m, double **a)
{
    a[0] = m->x, a[1] = m->y, a[2] = m->vx, a[3] = m->vy, a[4] = m->th;
    a[5] = m->om, a[6] = m->fx, a[7] = m->fy, a[8] = m->tq;
    return a;
}

static void save(qf_mca *m, qf_drive *drive)
{
    double *a[9];
    dynamic_arrays(m, a);
    for (size_t k = 0; k < 9; k++)
        memcpy(m->backup + k * m->n, a[k], m->n * sizeof(double));
    memcpy(m->bond.backup, m->bond.state, MCA_BOND_FIELDS * m->bond.cap * sizeof(double));
    if (m->ncontacts)
        memcpy(m->backup_contacts, m->contacts, m->ncontacts * sizeof *m->contacts);
    m->backup_ncontacts = m->ncontacts;
    m->backup_sc = m->sc;
    *drive = m->drive;
}

static void restore(qf_mca *m, const qf_drive *drive)
{
    double *a[9];
    dynamic_arrays(m, a);
    for (size_t k = 0; k < 9; k++)
        memcpy(a[k], m->backup + k * m->n, m->n * sizeof(double));
    memcpy(m->bond.state, m->bond.backup, MCA_BOND_FIELDS * m->bond.cap * sizeof(double));
    /* The candidate list is rebuilt from the restored positions: it only lists pairs, and
     * a pair beyond contact contributes nothing. */
    m->sc = m->backup_sc;
    m->drive = *drive;
    qf_mca_rebuild_contacts(m);
    qf_mca_forces(m);
    for (size_t k = 6; k < 9; k++) /* the forces exactly as they were */
        memcpy(a[k], m->backup + k * m->n, m->n * sizeof(double));
    m->stats.steps = m->sc.step;
}

static qf_status run_steps(qf_mca *m, uint64_t count, double t_end)
{
    qf_drive drive;
    m->core.last_error[0] = '\0';
    save(m, &drive);
    m->core.busy = 1;
    qf_status status = QF_OK;
    double dt = m->dt;
    if (isnan(t_end)) {
        for (uint64_t i = 0; i < count && status == QF_OK; i++)
            status = step_once(m, dt);
    } else {
        while (status == QF_OK && m->sc.time < t_end) {
            double left = t_end - m->sc.time;
            double h = left <= dt * (1.0 + 1e-9) ? left : dt;
            status = step_once(m, h);
            if (h == left && status == QF_OK)
                m->sc.time = t_end;
        }
    }
    m->core.busy = 0;
    qf_mca_measure_pairs(m);
    if (status == QF_ERR_UNSTABLE || status == QF_ERR_LOST || status == QF_ERR_OUT_OF_MEMORY)
        restore(m, &drive);
    return status;
}

qf_status qf_mca_step(qf_mca *m, uint64_t n)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, "qf_mca_step");
    return status != QF_OK ? status : run_steps(m, n, NAN);
}

qf_status qf_mca_advance(qf_mca *m, double duration)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, "qf_mca_advance");
    if (status != QF_OK)
        return status;
    if (!isfinite(duration) || duration < 0)
        return qf_handle_fail(&m->core, QF_ERR_OUT_OF_RANGE,
                              "qf_mca_advance: duration = %g s: must be finite and >= 0", duration);
    return run_steps(m, 0, m->sc.time + duration);
}

qf_status qf_mca_apply_strain(qf_mca *m, double exx, double eyy)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, "qf_mca_apply_strain");
    if (status != QF_OK)
        return status;
    if (!m->co.periodic_y)
        return qf_handle_fail(
            &m->core, QF_ERR_NOT_SUPPORTED,
            "qf_mca_apply_strain: needs boundary 'periodic' (the friction set-up is "
            "loaded through its top row)");
    if (!isfinite(exx) || !isfinite(eyy) || fabs(exx) > 0.1 || fabs(eyy) > 0.1)
        return qf_handle_fail(&m->core, QF_ERR_OUT_OF_RANGE,
                              "qf_mca_apply_strain: exx = %g, eyy = %g: each must be finite with "
                              "magnitude <= 0.1",
                              exx, eyy);
    /* The pairs' rotations (hence u_t) follow from the new positions in qf_mca_forces. */
    for (size_t i = 0; i < m->n; i++) {
        m->x[i] *= 1.0 + exx;
        m->y[i] *= 1.0 + eyy;
    }
    m->sc.lx *= 1.0 + exx;
    m->sc.ly *= 1.0 + eyy;
    status = qf_mca_rebuild_contacts(m);
    if (status != QF_OK)
        return qf_handle_fail(&m->core, status,
                              "qf_mca_apply_strain: out of memory for the contact list");
    qf_mca_forces(m);
    return QF_OK;
}
