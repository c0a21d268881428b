/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The MCA handle: creation, velocity-Verlet stepping with drive and observe callbacks, the
 * lock against mutation from callbacks, blow-up and lost-automaton detection with rollback. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/message.h"
#include "mca_energy.h"
#include "mca_band.h"
#include "mca_lattice.h"
#include "mca_neighbours.h"
#include "mca_observe.h"
#include "mca_readouts.h"
#include "mca_stress.h"
#include "mca_sweep.h"
#include "mca_top.h"

void qf_mca_destroy(qf_mca *m)
{
    if (m == NULL || m->core.busy)
        return;
    if (m->rng)
        gsl_rng_free(m->rng);
    qf_mca_readouts_close(m);
    qf_mca_free_arrays(m);
    free(m->band_rate);
    free(m);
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
    m->fusion.max_steps = QF_MCA_FUSE_DEFAULT;
    m->fusion.margin = QF_MCA_FUSE_MARGIN;
    qf_mca_coeffs_from(&m->cfg, &m->coeffs);
    if (m->coeffs.plastic || m->coeffs.pair_plastic) {
        status = qf_mca_hardening_from_config(&m->curve, &m->cfg, msg, msg_size);
        if (status != QF_OK) {
            free(m);
            return status;
        }
    }
    status = qf_mca_build(m);
    if (status == QF_OK)
        status = qf_mca_band_build(m);
    if (status == QF_OK)
        status = qf_mca_size_ring(m);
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
        if (m->coeffs.periodic_y) /* a free block: no drift of the centre of mass */
            for (size_t i = 0; i < m->n; i++) {
                m->vx[i] -= px / (double)nfree;
                m->vy[i] -= py / (double)nfree;
            }
    }
    m->drive.struct_size = sizeof m->drive;
    m->drive.velocity = m->cfg.velocity;
    m->drive.pressure = m->cfg.pressure;
    m->drive.shear_stress = NAN;
    if (m->coeffs.friction)
        qf_mca_top_place(m, m->drive.velocity * qf_mca_ramp(m, 0.0));
    qf_mca_forces(m);
    qf_mca_top_sum_forces(m);
    m->dt = m->cfg.dt;
    double elastic = qf_mca_elastic_dt(&m->cfg);
    m->stable_dt = fmin(elastic, qf_mca_viscous_dt(&m->cfg));
    qf_handle_init(&m->core, "mca");
    m->stats.struct_size = sizeof m->stats;
    m->stats.automata = m->n;
    m->stats.linked_pairs = m->nbonds;
    m->stats.dt = m->dt;
    m->stats.stable_dt = m->stable_dt;
    m->stats.contacts = m->contacts.active;
    m->scalars.ledger.start_kinetic = qf_mca_kinetic_energy(m);
    m->scalars.ledger.start_elastic = qf_mca_elastic_energy(m);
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
    qf_status status = qf_handle_drive(&m->core, &d, "step", m->scalars.step, m->scalars.time);
    if (status != QF_OK)
        return status;
    /* The step depends on neither (the stability limits are the material's), so a drive
     * within these bounds keeps it valid. */
    double cs = sqrt(m->coeffs.G / m->cfg.density);
    if (!isfinite(d.velocity) || fabs(d.velocity) > 0.1 * cs)
        return qf_handle_drive_refuse(&m->core, &d, "velocity", d.velocity, "m/s",
                                      "must be finite with |velocity| <= 0.1 c_s = %g m/s",
                                      0.1 * cs);
    if (!(d.pressure > 0) || !isfinite(d.pressure))
        return qf_handle_drive_refuse(&m->core, &d, "pressure", d.pressure, "Pa",
                                      "must be finite and > 0");
    m->drive.velocity = d.velocity;
    m->drive.pressure = d.pressure;
    return QF_OK;
}

/* The bounds of the state screen for a step h (the top's y offset as at the screen). */
static void screen_bounds(const qf_mca *m, double h, mca_sweep *how)
{
    qf_mca_lost_bounds(m, &how->ylo, &how->yhi);
    how->vmax = 0.5 * m->coeffs.d / h;
    how->wmax = 1.0 / h;
}

/* Blow-up and lost-automaton sweep; returns the offending automaton or -1 and says why.
 * A blow-up is a non-finite state, an automaton moving more than d/2 (or turning more than
 * 1 rad) in one step, or a linked pair strained beyond QF_MCA_BLOWUP_STRAIN: in a periodic
 * box the minimum image keeps an exploded lattice finite, so finiteness alone is not enough.
 * suspect is the sweep's verdict: without it only the strain is looked at. */
static long check_state(const qf_mca *m, const mca_sweep *how, int suspect, int *lost,
                        const char **why)
{
    double ylo = how->ylo, yhi = how->yhi, vmax = how->vmax, wmax = how->wmax;
    *lost = 0;
    for (size_t i = 0; suspect && i < m->n; i++) {
        double s = m->x[i] + m->y[i] + m->vx[i] + m->vy[i] + m->angle[i] + m->omega[i];
        if (!isfinite(s)) {
            *why = "non-finite state";
            return (long)i;
        }
        if (!(fabs(m->vx[i]) <= vmax && fabs(m->vy[i]) <= vmax && fabs(m->omega[i]) <= wmax)) {
            *why = "an automaton moving more than d/2 or turning more than 1 rad per step";
            return (long)i;
        }
        if (m->coeffs.friction && (m->y[i] < ylo || m->y[i] > yhi)) {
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
        if (m->coeffs.rotation) {
            m->omega[i] += hj * m->torque[i];
            m->angle[i] += h * m->omega[i];
        }
    }
}

/* A completed step h. */
static void count_step(qf_mca *m, double h)
{
    m->scalars.time = m->scalars.time + h;
    m->scalars.step++;
    m->stats.steps = m->scalars.step;
    m->stats.contacts = m->contacts.active;
    m->scalars.ledger.viscous += 0.5 * h * m->scalars.ledger.viscous_power;
}

/* The readout window's sample and the observer after a step that is due them and has not
 * had them (a call that runs steps again after a failed fused block passes steps they have
 * seen). The sample comes first, so that the observer sees it. */
static qf_status observe(qf_mca *m)
{
    if (qf_mca_readouts_due(m, m->scalars.step)) {
        qf_status status = qf_mca_readouts_sample(m);
        if (status != QF_OK)
            return status;
    }
    if (!qf_handle_observer_due(&m->core, m->scalars.step) || m->scalars.step <= m->observed)
        return QF_OK;
    m->observed = m->scalars.step;
    qf_mca_measure_pairs(m);
    qf_observation obs;
    qf_mca_fill_observation(m, &obs);
    return qf_handle_observe(&m->core, &obs, "step", m->scalars.step);
}

/* 1 when the last sweep predicted that the next step's drift needs a rebuild. */
static int rebuild_predicted(const qf_mca *m) { return m->next.moved2 > qf_mca_skin_limit2(m); }

/* The contacts rebuilt from the positions and the sweep's ring sized for them. */
static qf_status rebuild_contacts(qf_mca *m)
{
    qf_status status = qf_mca_rebuild_contacts(m);
    return status != QF_OK ? status : qf_mca_size_ring(m);
}

/* Before a rebuild of the contacts, which forgets their forces: the energy the last forces
 * dissipate at the opening half kick of a step h (the sweep counts it otherwise). */
static void viscous_opening(qf_mca *m, double h)
{
    double power = 0.0;
    for (size_t c = 0; m->coeffs.viscous && c < m->contacts.count; c++)
        power += qf_mca_viscous_opening_power(m, &m->contacts.list[c]);
    m->scalars.ledger.viscous += 0.5 * h * power;
}

/* The opening half of a step h: the top's update and, unless the previous sweep predicted
 * that the drift moves no free automaton beyond the skin test (then it joins the sweep,
 * how->drift) and the rigid ones have not moved beyond it either, the drift and the
 * rebuild of the contacts if the test says so. */
static qf_status open_step(qf_mca *m, double h, mca_sweep *how)
{
    const mca_coeffs *coeffs = &m->coeffs;
    *how = (mca_sweep){.kinematics = 1,
                       .kick = 1,
                       .plastic_return = coeffs->plastic,
                       .pair_return = coeffs->pair_plastic,
                       .decide = coeffs->switching,
                       .h = h,
                       .hm = 0.5 * h / coeffs->m,
                       .hj = 0.5 * h / coeffs->J,
                       .steps = 1};
    if (coeffs->friction)
        qf_mca_top_open(m, h);
    how->drift = m->next.valid && m->next.h == h && !rebuild_predicted(m) &&
                 !qf_mca_moved_beyond(m, m->x, m->y, 0, m->free_lo) &&
                 !qf_mca_moved_beyond(m, m->x, m->y, m->free_hi, m->n);
    if (!how->drift) {
        drift_all(m, how->hm, how->hj, h);
        if (qf_mca_needs_rebuild(m)) {
            viscous_opening(m, h);
            qf_status status = rebuild_contacts(m);
            if (status != QF_OK)
                return qf_handle_fail(&m->core, status,
                                      "out of memory for the contact list in step %llu",
                                      (unsigned long long)m->scalars.step);
        }
    }
    if (m->ring_too_small && qf_mca_size_ring(m) != QF_OK)
        return qf_handle_fail(&m->core, QF_ERR_OUT_OF_MEMORY,
                              "out of memory for the pair values of the sweep in step %llu",
                              (unsigned long long)m->scalars.step);
    screen_bounds(m, h, how);
    return QF_OK;
}

static qf_status step_once(qf_mca *m, double h)
{
    if (m->core.drive_fn) {
        qf_mca_measure_pairs(m); /* the callback may observe the domain */
        qf_status status = apply_drive(m);
        if (status != QF_OK)
            return status;
    }
    double t0 = m->scalars.time;
    mca_sweep how;
    qf_status status = open_step(m, h, &how);
    if (status != QF_OK)
        return status;
    /* The forces at the new positions, the closing half kick and the state screen in one
     * sweep; the top's state changes after it, so its row is screened again. */
    int suspect = qf_mca_sweep(m, &how);
    if (m->coeffs.friction) {
        qf_mca_top_close(m, h);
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
                bad, m->row[bad], (unsigned long long)m->scalars.step, t0, m->y[bad]);
        return qf_handle_fail(
            &m->core, QF_ERR_UNSTABLE,
            "mca step %llu (t = %.6g s) blew up at automaton %ld (row %d): %s; dt = "
            "%.6g s (stable limit %.6g s); the state of the start of the call is "
            "restored",
            (unsigned long long)m->scalars.step, t0, bad, m->row[bad], why, h, m->stable_dt);
    }
    count_step(m, h);
    return observe(m);
}

/* Between the steps of a fused block (the sweep's between_steps). */
static int between_steps(void *context, const mca_sweep *how, const mca_tally *tally,
                         int opens_next)
{
    qf_mca *m = context;
    int again = 0;
    if (m->coeffs.friction) {
        qf_mca_top_close(m, how->h);
        again |= qf_mca_state_suspect(m, m->n - m->ntop, m->n, how);
        /* The lost test of check_state, with the top's offset of this step. */
        again |= !(tally->ymax <= m->coeffs.ly + m->scalars.top_y + 2.0 * m->coeffs.d);
    }
    m->contacts.active = tally->active;
    m->scalars.ledger.viscous_power = tally->viscous_power;
    count_step(m, how->h);
    if (opens_next) {
        /* Step t + 1 keeps the contacts of the block: the block stops when it would not. */
        again |= tally->moved2 > qf_mca_skin_limit2(m);
        if (m->coeffs.friction) {
            qf_mca_top_open(m, how->h);
            again |= qf_mca_moved_beyond(m, m->x, m->y, m->free_hi, m->n);
        }
    }
    return again;
}

/*
 * The steps of the next block (at most `left`): several only when nothing between them
 * needs the host (no drive callback; an observer only after the block's last step), the
 * free automata are one range and the last sweep's prediction is at hand; then as many as
 * keep the skin test passed with a margin of two (fusion.margin): D + 2 (T - 1) s < skin/2, D
 * the largest displacement since the rebuild after the block's first drift (0 when it
 * rebuilds), s the largest displacement of one step. A block that still fails the test is
 * run again step by step (qf_mca_sweep_steps), so the margin only saves that work.
 */
static int plan_block(const qf_mca *m, double h, uint64_t left)
{
    if (m->fusion.max_steps <= 1 ||
        m->scalars.step < m->fusion.single_steps_until ||
        m->core.drive_fn || !m->free_range || !m->next.valid || m->next.h != h || left < 2)
        return 1;
    uint64_t steps = left < (uint64_t)m->fusion.max_steps ? left : (uint64_t)m->fusion.max_steps;
    if (m->core.observe_fn) {
        uint64_t due = m->core.observe_every - m->scalars.step % m->core.observe_every;
        steps = due < steps ? due : steps;
    }
    if (m->readouts) { /* a block ends where the readout window samples */
        uint64_t due = m->readouts->every - m->scalars.step % m->readouts->every;
        steps = due < steps ? due : steps;
    }
    double top2, top_stride2, lim = sqrt(qf_mca_skin_limit2(m));
    qf_mca_top_ahead(m, h, &top2, &top_stride2);
    double moved = sqrt(fmax(m->next.moved2, top2));
    double stride = sqrt(fmax(m->next.stride2, top_stride2));
    if (rebuild_predicted(m) || moved > lim)
        moved = 0.0; /* the block's first drift rebuilds the contacts */
    if (stride > 0 && m->fusion.margin > 0) {
        double room = floor((lim - moved) / (m->fusion.margin * stride));
        if (!(room + 1.0 >= (double)steps))
            steps = room > 0 ? (uint64_t)room + 1 : 1;
    }
    return (int)steps;
}

/* A fused block of `steps` steps h (plan_block); 1 when it failed and the call must run
 * again from its start (run_steps). */
static int run_block(qf_mca *m, double h, int steps, qf_status *status)
{
    mca_sweep how;
    *status = open_step(m, h, &how);
    if (*status != QF_OK)
        return 0;
    how.fused = 1;
    how.steps = steps;
    how.yhi = HUGE_VAL; /* the lost test runs at the end of each step (between_steps) */
    how.between_steps = between_steps;
    how.context = m;
    mca_tally tally[QF_MCA_FUSE_MAX];
    if (qf_mca_sweep_steps(m, &how, tally) < 0)
        return 1;
    m->fusion.fused_steps += (uint64_t)steps;
    *status = observe(m);
    return 0;
}

/* The arrays of n a call saves, into a; returns how many (with plasticity the automata's
 * plastic strains too, with pair switching their event counters). */
#define MCA_BACKUP_MOST (MCA_BACKUP_ARRAYS + MCA_BACKUP_PLASTIC_ARRAYS + MCA_BACKUP_SWITCH_ARRAYS)
static size_t dynamic_arrays(qf_mca *m, double **a)
{
    a[0] = m->x, a[1] = m->y, a[2] = m->vx, a[3] = m->vy, a[4] = m->angle;
    a[5] = m->omega, a[6] = m->fx, a[7] = m->fy, a[8] = m->torque;
    a[9] = m->xref, a[10] = m->yref;
    size_t count = MCA_BACKUP_ARRAYS;
    if (m->coeffs.plastic) {
        a[count++] = m->plastic_strain;
        a[count++] = m->zz_plastic_strain;
    }
    if (m->coeffs.switching) {
        a[count++] = m->pair_breaks;
        a[count++] = m->pair_welds;
    }
    return count;
}

/* The state at the start of a call, with what a rerun needs to take the same path (the
 * contact list as it is, the positions of its rebuild, the prediction, the statistics). */
static void save(qf_mca *m, qf_drive *drive)
{
    double *a[MCA_BACKUP_MOST];
    size_t arrays = dynamic_arrays(m, a);
    for (size_t k = 0; k < arrays; k++)
        memcpy(m->saved.arrays + k * m->n, a[k], m->n * sizeof(double));
    qf_mca_bonds_save(m);
    qf_mca_save_contacts(m);
    m->saved.scalars = m->scalars;
    m->saved.stats = m->stats;
    m->saved.next = m->next;
    *drive = m->drive;
}

static void restore_arrays(qf_mca *m, const qf_drive *drive)
{
    double *a[MCA_BACKUP_MOST];
    size_t arrays = dynamic_arrays(m, a);
    for (size_t k = 0; k < arrays; k++)
        memcpy(a[k], m->saved.arrays + k * m->n, m->n * sizeof(double));
    qf_mca_bonds_restore(m);
    m->scalars = m->saved.scalars;
    m->drive = *drive;
}

/* After an error: the state of the start of the call. The candidate list is rebuilt from the
 * restored positions: it only lists pairs, and a pair beyond contact contributes nothing; the
 * list of the start of the call first, for the histories the rebuild carries over. */
static void restore(qf_mca *m, const qf_drive *drive)
{
    restore_arrays(m, drive);
    qf_mca_restore_contacts(m);
    rebuild_contacts(m);
    qf_mca_forces(m);
    double *a[MCA_BACKUP_MOST];
    dynamic_arrays(m, a);
    for (size_t k = 6; k < 9; k++) /* the forces exactly as they were */
        memcpy(a[k], m->saved.arrays + k * m->n, m->n * sizeof(double));
    m->stats.steps = m->scalars.step;
}

/* Before a rerun: the start of the call exactly, the contact list and the prediction
 * included, so that the rerun takes the path the call would have taken step by step. Every
 * value a step reads is restored or recomputed by it before it reads it (the pairs' r, eps,
 * theta and the contacts' geometry come from the positions). */
static qf_status restore_exactly(qf_mca *m, const qf_drive *drive)
{
    restore_arrays(m, drive);
    qf_mca_restore_contacts(m);
    m->stats = m->saved.stats;
    m->next = m->saved.next;
    qf_status status = qf_mca_index_contacts(m);
    return status != QF_OK ? status : qf_mca_size_ring(m);
}

/* The full steps of dt left before t_end that certainly precede the last step (which may be
 * shorter): the steps a block may take. */
static uint64_t full_steps_before(const qf_mca *m, double dt, double t_end)
{
    double k = floor((t_end - m->scalars.time) / dt) - 1.0;
    return k >= 1.0 ? (k < 1e18 ? (uint64_t)k : UINT64_MAX) : 0;
}

/* 1 while the call has steps to take (count of them, or until t_end when count is NaN). */
static int steps_left(const qf_mca *m, uint64_t first, uint64_t count, double t_end)
{
    return isnan(t_end) ? m->scalars.step - first < count : m->scalars.time < t_end;
}

/* Steps the call: fused blocks where plan_block allows them, single steps elsewhere. A block
 * that fails restores the start of the call, which runs again, step by step up to the end of
 * that block and fused after it (observers are not called again for the steps they have
 * seen); after a second failure the rest of the call runs step by step. */
static qf_status run_steps(qf_mca *m, uint64_t count, double t_end, const char *what)
{
    /* The step budget: the loop below adds steps of dt until t_end, which the clock check
     * keeps to the count (to 1/1024 of a step each), so it ends within the budget. */
    uint64_t planned;
    qf_status checked =
        isnan(t_end) ? qf_handle_check_steps(&m->core, what, m->scalars.time, count, m->dt)
                     : qf_handle_count_steps(&m->core, what, m->scalars.time, t_end, m->dt, &planned);
    if (checked != QF_OK)
        return checked;
    qf_drive drive;
    save(m, &drive);
    m->core.busy = 1;
    m->fusion.single_steps_until = 0;
    m->observed = m->scalars.step;
    uint64_t first = m->scalars.step;
    qf_status status = QF_OK;
    double dt = m->dt;
    for (int failures = 0;;) {
        uint64_t failed_end = 0; /* the last step + 1 of a failed block */
        while (status == QF_OK && steps_left(m, first, count, t_end)) {
            uint64_t left =
                isnan(t_end) ? count - (m->scalars.step - first) : full_steps_before(m, dt, t_end);
            int steps = plan_block(m, dt, left);
            if (steps > 1) {
                uint64_t start = m->scalars.step;
                if (run_block(m, dt, steps, &status)) {
                    failed_end = start + (uint64_t)steps;
                    break;
                }
            } else if (isnan(t_end)) {
                status = step_once(m, dt);
            } else {
                double rest = t_end - m->scalars.time;
                double h = rest <= dt * (1.0 + 1e-9) ? rest : dt;
                status = step_once(m, h);
                if (h == rest && status == QF_OK)
                    m->scalars.time = t_end;
            }
        }
        if (!failed_end)
            break;
        m->fusion.reruns++;
        status = restore_exactly(m, &drive);
        if (status != QF_OK)
            break;
        m->fusion.single_steps_until = ++failures > 1 ? UINT64_MAX : failed_end;
    }
    m->fusion.single_steps_until = 0;
    m->core.busy = 0;
    qf_mca_measure_pairs(m);
    if (status == QF_ERR_UNSTABLE || status == QF_ERR_LOST || status == QF_ERR_OUT_OF_MEMORY) {
        restore(m, &drive);
        qf_mca_readouts_discard(m);
    }
    return status;
}

qf_status qf_mca_step(qf_mca *m, uint64_t n)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, "qf_mca_step");
    return status != QF_OK ? status : run_steps(m, n, NAN, "qf_mca_step");
}

qf_status qf_mca_advance(qf_mca *m, double duration)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, "qf_mca_advance");
    if (status != QF_OK)
        return status;
    status = qf_handle_check_duration(&m->core, "qf_mca_advance", duration);
    if (status != QF_OK)
        return status;
    return run_steps(m, 0, m->scalars.time + duration, "qf_mca_advance");
}

qf_status qf_mca_apply_strain(qf_mca *m, double exx, double eyy)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, "qf_mca_apply_strain");
    if (status != QF_OK)
        return status;
    if (!m->coeffs.periodic_y)
        return qf_handle_fail(
            &m->core, QF_ERR_NOT_SUPPORTED,
            "qf_mca_apply_strain: needs boundary 'periodic' (the friction set-up is "
            "loaded through its top row)");
    if (!isfinite(exx) || !isfinite(eyy) || fabs(exx) > 0.1 || fabs(eyy) > 0.1)
        return qf_handle_fail(&m->core, QF_ERR_OUT_OF_RANGE,
                              "qf_mca_apply_strain: exx = %g, eyy = %g: each must be finite with "
                              "magnitude <= 0.1",
                              exx, eyy);
    /* The ledger's strain work: the pairs' virial at both ends of the affine path, the end
     * with the trial (elastic) stresses, before any return. */
    double before[2], after[2];
    qf_mca_virial(m, before);
    /* The pairs' rotations (hence u_t) follow from the new positions in qf_mca_forces. */
    for (size_t i = 0; i < m->n; i++) {
        m->x[i] *= 1.0 + exx;
        m->y[i] *= 1.0 + eyy;
    }
    m->scalars.lx *= 1.0 + exx;
    m->scalars.ly *= 1.0 + eyy;
    status = rebuild_contacts(m);
    if (status != QF_OK)
        return qf_handle_fail(&m->core, status,
                              "qf_mca_apply_strain: out of memory for the contact list");
    /* A loading increment: with plasticity the automata return to their yield surfaces
     * before the forces, as in a step (the trial stresses first, for the strain work; the
     * return from the stored pair values gives the bits of the return in the sweep). */
    qf_mca_forces(m);
    qf_mca_virial(m, after);
    m->scalars.ledger.strain_work += qf_mca_stretch_work(exx, eyy, before, after);
    if (m->coeffs.plastic || m->coeffs.pair_plastic || m->coeffs.switching)
        qf_mca_pair_stresses_returned(m);
    return QF_OK;
}
