/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The sweep of the MCA step: one pass over the automata in index order in which stages a
 * reach apart drift the automata, advance the pair kinematics, form the volumetric strains,
 * evaluate the pair forces and gather them with the closing kick (the pair law: see
 * mca_law.h). The per-pair values between the stages live in a ring that stays in cache,
 * so that a step streams the persistent state about once.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mca_band.h"
#include "mca_kernels.h"
#include "mca_law.h"
#include "mca_pair_plastic.h"
#include "mca_plastic.h"
#include "mca_switch.h"
#include "mca_sweep.h"
#include "mca_unlinked_law.h"

/* Geometry of contact p at the current positions. */
static inline void geometry(const qf_mca *m, mca_contact *p)
{
    double dx = min_image(m->x[p->j] - m->x[p->i], m->scalars.lx);
    double dy = m->y[p->j] - m->y[p->i];
    if (m->coeffs.periodic_y)
        dy = min_image(dy, m->scalars.ly);
    double r = sqrt(dx * dx + dy * dy);
    p->r = r;
    p->nx = dx / r;
    p->ny = dy / r;
    p->eps = mca_law_strain(r, p->r0);
}

/* Linked pairs per block of the kinematics pass: the old normals of a block are kept (in
 * L1) for the rare pairs that need atan2. */
#define BOND_BLOCK 256

/* The pairs of a block that turned too far for the series: phi advanced with atan2. */
static void bond_turn_fixup(qf_mca *m, size_t b0, size_t count, const double *ox, const double *oy,
                            double *ut)
{
    mca_bonds *bd = &m->bond;
    for (size_t k = 0; k < count; k++) {
        size_t b = b0 + k;
        double cross = ox[k] * bd->ny[b] - oy[k] * bd->nx[b];
        double dot = ox[k] * bd->nx[b] + oy[k] * bd->ny[b];
        if (dot > 0 && fabs(cross) < 1e-3 * dot)
            continue;
        bd->phi[b] += atan2(cross, dot);
        size_t i = (size_t)bd->i[b], j = (size_t)bd->j[b];
        double spin = m->coeffs.rotation ? m->angle[i] + m->angle[j] - bd->th0[b] : 0.0;
        ut[k] = mca_law_shear_displacement(bd->r0[b], bd->phi[b], spin);
    }
}

/* The bits of the sweep's ring values: qf_mca_bond_measure repeats the expressions of
 * qf_mca_bond_kinematics (and of the atan2 fixup's u_t) on the positions and rotations the
 * sweep left. */
/* The automata as the kinematics kernels read them. */
static mca_frame frame_of(const qf_mca *m)
{
    return (mca_frame){.x = m->x,
                       .y = m->y,
                       .angle = m->angle,
                       .lx = m->scalars.lx,
                       .ly = m->coeffs.periodic_y ? m->scalars.ly : DBL_MAX,
                       .rotation = m->coeffs.rotation != 0};
}

void qf_mca_measure_pairs(qf_mca *m)
{
    mca_bonds *bd = &m->bond;
    mca_frame frame = frame_of(m);
    mca_bond_block all = {.count = m->nbonds,
                          .i = bd->i,
                          .j = bd->j,
                          .r0 = bd->r0,
                          .th0 = bd->th0,
                          .phi = bd->phi,
                          .r = bd->r,
                          .eps = bd->eps,
                          .ut = bd->ut};
    qf_mca_bond_measure(&all, &frame);
}

int qf_mca_state_suspect(const qf_mca *m, size_t lo, size_t hi, const mca_sweep *how)
{
    return qf_mca_screen(lo, hi, m->x, m->y, m->vx, m->vy, m->angle, m->omega, how->vmax, how->wmax,
                         how->ylo, how->yhi, m->coeffs.friction != 0);
}

/* Automata per chunk of the sweep. */
#define SWEEP_CHUNK 1024

/* The free automata of [lo, hi) as [*a, *z). */
static int free_part(const qf_mca *m, size_t lo, size_t hi, size_t *a, size_t *z)
{
    *a = lo > m->free_lo ? lo : m->free_lo;
    *z = hi < m->free_hi ? hi : m->free_hi;
    return *a < *z;
}

/* Stage 0: the opening half kick and drift of the free automata of [lo, hi). */
static void stage_drift(qf_mca *m, size_t lo, size_t hi, const mca_sweep *how)
{
    size_t a, z;
    if (!free_part(m, lo, hi, &a, &z))
        return;
    qf_mca_kick_drift(a, z, m->x, m->vx, m->fx, how->hm, how->h);
    qf_mca_kick_drift(a, z, m->y, m->vy, m->fy, how->hm, how->h);
    if (m->coeffs.rotation)
        qf_mca_kick_drift(a, z, m->angle, m->omega, m->torque, how->hj, how->h);
}

/* The opening power of contact p whose last force was the contacts' law. */
static inline double unlinked_opening_power(const qf_mca *m, const mca_contact *p)
{
    if (!p->active)
        return 0.0;
    const mca_coeffs *coeffs = &m->coeffs;
    size_t i = (size_t)p->i, j = (size_t)p->j;
    /* The viscous part of the force on the i end (the rest is the normal stress's). */
    double vfx = p->fx - coeffs->S * p->sn * p->nx, vfy = p->fy - coeffs->S * p->sn * p->ny;
    double power = vfx * (m->vx[j] - m->vx[i]) + vfy * (m->vy[j] - m->vy[i]);
    if (coeffs->rotation)
        power -= p->torque * (m->omega[i] + m->omega[j]);
    return power;
}

/* 1 when the last force of contact c was the linked law (a welded candidate: no viscous
 * part). */
static inline int linked_force(const qf_mca *m, size_t c)
{
    return m->contacts.history && m->contacts.history[c].linked_force;
}

double qf_mca_viscous_opening_power(const qf_mca *m, const mca_contact *p)
{
    return linked_force(m, (size_t)(p - m->contacts.list)) ? 0.0 : unlinked_opening_power(m, p);
}

/* The geometry of the contacts whose i end is in [lo, hi), and with viscous_power the opening
 * power of their last forces (before it). */
static void contact_kinematics(qf_mca *m, size_t lo, size_t hi, double *viscous_power)
{
    for (int32_t q = m->contacts.start[lo]; m->contacts.count && q < m->contacts.start[hi]; q++) {
        if (m->contacts.inc[q] & 1)
            continue;
        mca_contact *p = &m->contacts.list[m->contacts.inc[q] >> 1];
        if (viscous_power)
            *viscous_power += unlinked_opening_power(m, p);
        geometry(m, p);
        p->active = p->r < p->r0;
    }
}

/* The same with pair switching: a welded candidate's force has no viscous part, and its
 * rotation since the weld advances with its normal (mca_switch.h). */
static void candidate_kinematics(qf_mca *m, size_t lo, size_t hi, double *viscous_power)
{
    const mca_pair_history *history = m->contacts.history;
    for (int32_t q = m->contacts.start[lo]; m->contacts.count && q < m->contacts.start[hi]; q++) {
        if (m->contacts.inc[q] & 1)
            continue;
        size_t c = (size_t)m->contacts.inc[q] >> 1;
        mca_contact *p = &m->contacts.list[c];
        if (viscous_power && !history[c].linked_force)
            *viscous_power += unlinked_opening_power(m, p);
        double old_nx = p->nx, old_ny = p->ny;
        geometry(m, p);
        if (history[c].linked)
            qf_mca_candidate_turn(m, c, old_nx, old_ny);
        else
            p->active = p->r < p->r0;
    }
}

/* Stage 1: kinematics of the linked pairs and contacts whose i end is in [lo, hi) (a welded
 * candidate's rotation too, mca_switch.h); in a step
 * with viscous forces (viscous_power not NULL), the power of the contacts' forces of the last
 * evaluation at the velocities of the step's opening half kick, before the new geometry. */
static void stage_kinematics(qf_mca *m, size_t lo, size_t hi, double *viscous_power)
{
    mca_bonds *bd = &m->bond;
    if (m->contacts.history)
        candidate_kinematics(m, lo, hi, viscous_power);
    else
        contact_kinematics(m, lo, hi, viscous_power);
    double ox[BOND_BLOCK], oy[BOND_BLOCK];
    mca_frame frame = frame_of(m);
    size_t end = (size_t)bd->start[hi];
    for (size_t b0 = (size_t)bd->start[lo]; b0 < end;) {
        /* Blocks that do not wrap around the ring, which takes r, eps and u_t. */
        size_t slot = b0 & bd->ring_mask, cnt = bd->ring_mask + 1 - slot;
        cnt = cnt < BOND_BLOCK ? cnt : BOND_BLOCK;
        cnt = cnt < end - b0 ? cnt : end - b0;
        memcpy(ox, bd->nx + b0, cnt * sizeof *ox);
        memcpy(oy, bd->ny + b0, cnt * sizeof *oy);
        mca_bond_block block = {.count = cnt,
                                .i = bd->i + b0,
                                .j = bd->j + b0,
                                .r0 = bd->r0 + b0,
                                .th0 = bd->th0 + b0,
                                .phi = bd->phi + b0,
                                .nx = bd->nx + b0,
                                .ny = bd->ny + b0,
                                .old_nx = ox,
                                .old_ny = oy,
                                .r = bd->ring_r + slot,
                                .eps = bd->ring_eps + slot,
                                .ut = bd->ring_ut + slot};
        size_t slow = qf_mca_bond_kinematics(&block, &frame);
        if (slow)
            bond_turn_fixup(m, b0, cnt, ox, oy, bd->ring_ut + slot);
        b0 += cnt;
    }
}

/* Automata per block of the volumetric strains' screen for broken pairs (linked_strain_sums):
 * small enough that the few blocks near a broken pair take the per-pair state checks and the
 * rest do not, large enough that the screen (the block's pairs and a reach either side) costs
 * little beside the sums. */
#define STRAIN_BLOCK 128

/* The strains of the linked pairs of the automata [lo, hi) summed into esum (strains from the
 * ring, or with stored from the pair arrays). Pair switching: broken pairs count only while
 * they touch, a per-pair state check that a block needs only if some pair with an end in it
 * is unlinked. Those pairs have their i end within the bond reach of the block, so a screen of
 * the state column over that run of pairs decides; it reads the column at the same point of
 * the sweep as the checks would (a pair this step's strains read has its state of this step),
 * and with none unlinked the kernel of switching off gives the same bits. */
static void linked_strain_sums(qf_mca *m, size_t lo, size_t hi, int stored, double *esum)
{
    mca_bonds *bd = &m->bond;
    const int32_t *value_inc = stored ? bd->inc : bd->ring_inc;
    const double *eps = stored ? bd->eps : bd->ring_eps;
    if (!bd->unlinked || !m->scalars.unlinked_pairs) {
        qf_mca_bond_strain_sums(lo, hi, value_inc, bd->nlinks, eps, esum, m->ncount);
        return;
    }
    size_t reach = m->bond_reach;
    for (size_t a = lo; a < hi; a += STRAIN_BLOCK) {
        size_t z = hi - a < STRAIN_BLOCK ? hi : a + STRAIN_BLOCK;
        size_t first = (size_t)bd->start[a > reach ? a - reach : 0];
        size_t last = (size_t)bd->start[m->n - z > reach ? z + reach : m->n];
        if (qf_mca_any_unlinked(last - first, bd->unlinked + first))
            qf_mca_switch_strain_sums(a, z, bd->inc, value_inc, bd->nlinks, eps, bd->unlinked,
                                      esum + (a - lo), m->ncount);
        else
            qf_mca_bond_strain_sums(a, z, value_inc, bd->nlinks, eps, esum + (a - lo),
                                    m->ncount);
    }
}

/* Stage 2: volumetric strains of the automata [lo, hi): their linked pairs
 * (linked_strain_sums), then their touching contacts in list order (the order of the original
 * scatter over the pairs). */
static void stage_strains(qf_mca *m, size_t lo, size_t hi, int stored)
{
    double esum[SWEEP_CHUNK];
    linked_strain_sums(m, lo, hi, stored, esum);
    for (int32_t q = m->contacts.start[lo]; m->contacts.count && q < m->contacts.start[hi]; q++) {
        const mca_contact *p = &m->contacts.list[m->contacts.inc[q] >> 1];
        size_t k = (size_t)(m->contacts.inc[q] & 1 ? p->j : p->i);
        if (p->active) {
            esum[k - lo] += p->eps;
            m->ncount[k]++;
        }
    }
    qf_mca_volumetric_strains(lo, hi, esum, m->ncount, m->theta);
}

/* Stress, force and torque of contact p: the pair law's normal stress clipped to compression
 * (mca_law.h) and with viscous_forces the viscous force (mca_unlinked_law.h), whose power
 * goes to viscous_power (the energy ledger's viscous term). */
static void contact_force(const qf_mca *m, mca_contact *p, double *viscous_power)
{
    const mca_coeffs *coeffs = &m->coeffs;
    p->fx = p->fy = p->torque = 0.0;
    p->sn = p->tau = 0.0;
    if (!p->active)
        return;
    double G2 = 2.0 * coeffs->G, hl = 0.5 * coeffs->lambda;
    double sn = mca_law_normal_stress(G2, hl, p->eps, m->theta[p->i], m->theta[p->j]);
    p->sn = mca_law_contact_stress(sn);
    mca_unlinked_force(coeffs, m->vx, m->vy, m->omega, (size_t)p->i, (size_t)p->j, p->sn, p->r,
                       p->nx, p->ny, &p->fx, &p->fy, &p->torque, &p->tau, viscous_power);
}

/* With pair switching, the forces of the candidates whose i end is in [lo, hi) by their states,
 * and with decide their switches (mca_switch.h). */
static void candidate_forces(qf_mca *m, size_t lo, size_t hi, int pair_return, int decide,
                             mca_tally *tally)
{
    for (int32_t q = m->contacts.start[lo]; m->contacts.count && q < m->contacts.start[hi]; q++)
        if (!(m->contacts.inc[q] & 1)) /* the j end: the contact belongs to its i end's chunk */
            qf_mca_candidate_forces(m, (size_t)m->contacts.inc[q] >> 1, pair_return, decide,
                                    tally);
}

/* Stage 3: forces of the linked pairs and contacts whose i end is in [lo, hi), the former
 * into the ring (in pieces that do not wrap); the blow-up strain screen over those pairs; with
 * pair_return the pairs' plastic update before their forces; with pair switching the pairs of
 * the linked list and the candidates by their state, and with decide the switches of those
 * pairs (mca_switch.h). */
static void stage_forces(qf_mca *m, size_t lo, size_t hi, int stored, int pair_return, int decide,
                         mca_tally *tally)
{
    const mca_coeffs *coeffs = &m->coeffs;
    mca_bonds *bd = &m->bond;
    double G2 = 2.0 * coeffs->G, hl = 0.5 * coeffs->lambda, S = coeffs->S;
    size_t b = (size_t)bd->start[lo], end = (size_t)bd->start[hi];
    while (b < end) {
        size_t slot = b & bd->ring_mask, cnt = bd->ring_mask + 1 - slot;
        if (cnt > end - b)
            cnt = end - b;
        const double *eps = stored ? bd->eps + b : bd->ring_eps + slot;
        const double *ut = stored ? bd->ut + b : bd->ring_ut + slot;
        const double *dist = stored ? bd->r + b : bd->ring_r + slot;
        if (pair_return) /* its work pair by pair: the same sum whatever the ring's pieces */
            qf_mca_pair_plastic_update(&m->curve, m->cfg.youngs_modulus, coeffs->G, S, cnt, eps,
                                       bd->r0 + b, bd->unlinked ? bd->unlinked + b : NULL,
                                       bd->eps_p + b, bd->kappa + b, &tally->pair_plastic_work);
        if (bd->unlinked) {
            qf_mca_switch_forces(m, b, cnt, slot, stored, decide, tally);
            b += cnt;
            continue;
        }
        tally->beyond |= qf_mca_strain_beyond(cnt, eps, QF_MCA_BLOWUP_STRAIN);
        if (bd->eps_p)
            qf_mca_bond_plastic_forces(cnt, bd->i + b, bd->j + b, m->theta, bd->r0 + b, eps, ut,
                                       bd->eps_p + b, bd->u_p + b, dist, bd->nx + b, bd->ny + b,
                                       bd->ring_fx + 2 * slot, bd->ring_fy + 2 * slot,
                                       bd->ring_torque + slot, G2, hl, S);
        else
            qf_mca_bond_forces(cnt, bd->i + b, bd->j + b, m->theta, bd->r0 + b, eps, ut, dist,
                               bd->nx + b, bd->ny + b, bd->ring_fx + 2 * slot,
                               bd->ring_fy + 2 * slot, bd->ring_torque + slot, G2, hl, S);
        b += cnt;
    }
    if (m->contacts.history) {
        candidate_forces(m, lo, hi, pair_return, decide, tally);
        return;
    }
    for (int32_t q = m->contacts.start[lo]; m->contacts.count && q < m->contacts.start[hi]; q++) {
        if (m->contacts.inc[q] & 1)
            continue; /* the j end: the contact belongs to its i end's chunk */
        mca_contact *p = &m->contacts.list[m->contacts.inc[q] >> 1];
        contact_force(m, p, &tally->viscous_power);
        tally->active += (size_t)p->active;
    }
}

/* Stage 4: forces and torques of the automata [lo, hi): linked pairs from the ring, then the
 * touching contacts in list order; with how->kick the closing half kick of the free ones
 * and the state screen. Returns the screen's verdict (0 without kick). */
static int stage_gather(qf_mca *m, size_t lo, size_t hi, const mca_sweep *how, mca_tally *tally)
{
    mca_bonds *bd = &m->bond;
    int rot = m->coeffs.rotation != 0;
    qf_mca_bond_gather_forces(lo, hi, bd->ring_inc, bd->ring_fx, bd->ring_fy, bd->ring_torque,
                              m->fx, m->fy, m->torque, rot);
    for (int32_t q = m->contacts.start[lo]; m->contacts.count && q < m->contacts.start[hi]; q++) {
        const mca_contact *p = &m->contacts.list[m->contacts.inc[q] >> 1];
        if (!p->active)
            continue;
        if (m->contacts.inc[q] & 1) {
            m->fx[p->j] -= p->fx;
            m->fy[p->j] -= p->fy;
        } else {
            m->fx[p->i] += p->fx;
            m->fy[p->i] += p->fy;
        }
        if (rot)
            m->torque[m->contacts.inc[q] & 1 ? p->j : p->i] += p->torque;
    }
    if (!how->kick)
        return 0;
    size_t a, z;
    if (m->free_range && free_part(m, lo, hi, &a, &z)) {
        qf_mca_kick(a, z, m->vx, m->fx, how->hm);
        qf_mca_kick(a, z, m->vy, m->fy, how->hm);
        if (rot)
            qf_mca_kick(a, z, m->omega, m->torque, how->hj);
        if (m->band_hi > a)
            tally->absorbed += qf_mca_band_damp(m, a, z, how->h);
        /* The next step's rebuild test, at the positions its drift will give. */
        qf_mca_drift_extent(a, z, m->x, m->y, m->vx, m->vy, m->fx, m->fy, how->hm, how->h, m->xref,
                            m->yref, &tally->moved2, &tally->stride2);
    } else if (!m->free_range) {
        for (size_t i = lo; i < hi; i++) {
            if (m->kind[i] != MCA_FREE)
                continue;
            m->vx[i] += how->hm * m->fx[i];
            m->vy[i] += how->hm * m->fy[i];
            if (rot)
                m->omega[i] += how->hj * m->torque[i];
        }
        if (m->band_hi > lo)
            tally->absorbed += qf_mca_band_damp(m, lo, hi, how->h);
    }
    if (how->fused && m->coeffs.friction)
        tally->ymax = fmax(tally->ymax, qf_mca_max(lo, hi, m->y));
    return qf_mca_state_suspect(m, lo, hi, how);
}

/* [p, p + B) clipped to [0, n). */
static void clip(int64_t p, int64_t n, size_t *lo, size_t *hi)
{
    int64_t a = p < 0 ? 0 : p, z = p + SWEEP_CHUNK;
    if (z > n)
        z = n;
    if (a > z)
        a = z;
    *lo = (size_t)a;
    *hi = (size_t)z;
}

/* The stages of a step, a reach apart: drift, kinematics, strains, forces and gather; with
 * the radial return, trial stresses, return and correction with the forces in place of the
 * forces (plastic_stages). */
#define ELASTIC_STAGES 4
#define PLASTIC_STAGES 6

static int64_t stages_of(int plastic) { return plastic ? PLASTIC_STAGES : ELASTIC_STAGES; }

/* Stages 3 to 5 of a plastic step at chunk position q (mca_plastic.h): stage 3 the trial
 * stresses of the pairs whose i end is in its chunk (the theta of both ends are known 2R
 * behind the strains), stage 4 the return of the automata of its chunk (every pair of an
 * automaton has its i end at most R ahead), stage 5 the corrections of the pairs of its chunk
 * (both ends returned) and their forces from the corrected offsets. */
static void plastic_stages(qf_mca *m, int64_t q, int64_t R, const mca_sweep *how, mca_tally *k)
{
    int64_t n = (int64_t)m->n;
    int stored = !how->kinematics;
    size_t lo, hi;
    clip(q - 3 * R, n, &lo, &hi);
    if (lo < hi)
        qf_mca_plastic_trial(m, lo, hi, stored);
    clip(q - 4 * R, n, &lo, &hi);
    if (lo < hi) {
        int64_t last = qf_mca_plastic_return_automata(m, lo, hi, &k->return_work);
        k->last_return = last > k->last_return ? last : k->last_return;
    }
    clip(q - 5 * R, n, &lo, &hi);
    if (lo < hi) {
        /* The pairs of [lo, hi) have their ends in [lo, hi + R), which the returns have
         * passed: none of them returned when the last one that did is before lo. */
        if (k->last_return >= (int64_t)lo)
            qf_mca_plastic_correct(m, lo, hi, k->correction_work);
        stage_forces(m, lo, hi, stored, how->pair_return, how->decide, k);
    }
}

/*
 * The automata-index distance between the same stage of two consecutive steps of a fused
 * sweep (stage s of step t works on the chunk at p - t lag - s R): step t + 1 drifts an
 * automaton in the chunk step t's gather (4R behind the drift, 6R with plasticity) has just
 * finished; it
 * advances a pair after step t's gather has read the pair's values at its later end (within R
 * of the earlier one, one chunk of rounding); its kinematics reach the pairs of the rigid
 * top row only after step t has ended, so after the top's opening update for step t + 1.
 */
int64_t qf_mca_step_lag(const qf_mca *m)
{
    int64_t top = m->coeffs.friction ? (int64_t)m->ntop : 0;
    return stages_of(m->coeffs.plastic) * (int64_t)m->reach + SWEEP_CHUNK + top;
}

/* Ends step t of a fused sweep (the caller's between_steps: the top's closing update, the
 * lost test, the step's bookkeeping and, unless it is the last one, the opening of step
 * t + 1). Returns 1 when the block must be run again step by step. */
static int end_step(const mca_sweep *how, const mca_tally *tally, int t)
{
    int again = tally->beyond | tally->suspect;
    return how->between_steps(how->context, how, tally, t + 1 < how->steps) | again;
}

/*
 * The stages run a reach R apart (the largest |i - j| of a pair): stage 1 sees pairs whose
 * ends stage 0 has moved; when stage 2 reaches automaton k, stage 1 has seen every pair with
 * an end within R of k; stage 3 needs the theta of both ends of a pair, stage 4 the forces of
 * every pair of its automaton, and the contacts' viscous forces the velocities between the
 * two kicks. With plasticity the forces are preceded by the trial stresses, the return and
 * the corrections (plastic_stages), and the gather runs 6R behind the drift. Each automaton
 * and pair passes each stage once, with the same operands in the same order as in separate
 * passes over the whole domain (test_mca_sweep.c and test_mca_fused.c check the bits).
 * With kinematics the pairs' r, eps and u_t stay in the ring, and are stored for the
 * observers only when the sweep ends a call of its own (forces without a kick) or has found
 * a strain beyond the blow-up limit; the stepping code stores them when a call or a callback
 * needs them (qf_mca_measure_pairs). Without kinematics the stored values are used.
 *
 * A fused sweep (how->fused) runs how->steps steps in the same pass, each step_lag behind
 * the one before: the automata between the first step's drift and the last step's gather
 * ((steps - 1) lags and four reaches, or six: about 43 rows of a 400-wide block at four steps, some
 * 12 MB) stay in the last-level cache for every step of the block but the first, so that the
 * block streams the domain from memory once instead of once per step. Every automaton and pair
 * still sees the same operations in the same order as in one sweep per step. The sweep stops as
 * soon as a step needs what a block cannot give it (a contact rebuild, a blow-up, a lost automaton)
 * and returns -1: the caller then restores and runs those steps one by one.
 */
/* The end of a step of the sweep: the sums its stages kept in its tally, added to the
 * domain's in step order (so that fused and single steps give the same bits): the energy
 * ledger's plastic work, the broken pairs' viscous dissipation and what the absorbing band
 * took out, and with decisions the step's switches. */
static void close_step(qf_mca *m, const mca_sweep *how, const mca_tally *k)
{
    mca_ledger *ledger = &m->scalars.ledger;
    _Static_assert(MCA_WORK_LANES == 4, "the lanes summed below");
    const double *lane = k->correction_work;
    ledger->plastic += k->pair_plastic_work;
    ledger->plastic += k->return_work + ((lane[0] + lane[1]) + (lane[2] + lane[3]));
    ledger->viscous += how->h * k->broken_viscous_power;
    ledger->absorbed += k->absorbed;
    if (how->decide)
        qf_mca_switch_commit(m, k);
}

int qf_mca_sweep_steps(qf_mca *m, const mca_sweep *how, mca_tally *tally)
{
    int64_t n = (int64_t)m->n, R = (int64_t)m->reach, lag = how->fused ? qf_mca_step_lag(m) : 0;
    int steps = how->fused ? how->steps : 1;
    size_t lo, hi;
    if (m->ring_too_small) { /* stepping refuses to run (open_step); nothing is computed */
        m->next.valid = 0;
        return how->fused ? -1 : 0;
    }
    for (int t = 0; t < steps; t++)
        tally[t] = (mca_tally){.ymax = -HUGE_VAL, .last_return = -1};
    int64_t last = stages_of(how->plastic_return) * R; /* the gather's distance */
    for (int64_t p = 0; p - lag * (steps - 1) - last < n; p += SWEEP_CHUNK) {
        for (int t = 0; t < steps; t++) {
            int64_t q = p - lag * t;
            if (q + SWEEP_CHUNK <= 0)
                break; /* this step and the later ones have not started */
            if (q - last >= n)
                continue; /* done */
            mca_tally *k = &tally[t];
            clip(q, n, &lo, &hi);
            if ((how->drift || t > 0) && lo < hi)
                stage_drift(m, lo, hi, how);
            clip(q - R, n, &lo, &hi);
            if (how->kinematics && lo < hi)
                stage_kinematics(m, lo, hi,
                                 how->kick && m->coeffs.viscous ? &k->viscous_power : NULL);
            clip(q - 2 * R, n, &lo, &hi);
            if (lo < hi)
                stage_strains(m, lo, hi, !how->kinematics);
            if (how->plastic_return) {
                plastic_stages(m, q, R, how, k);
            } else {
                clip(q - 3 * R, n, &lo, &hi);
                if (lo < hi)
                    stage_forces(m, lo, hi, !how->kinematics, how->pair_return, how->decide, k);
            }
            clip(q - last, n, &lo, &hi);
            if (lo < hi)
                k->suspect |= stage_gather(m, lo, hi, how, k);
            if (hi == (size_t)n && lo < hi)
                close_step(m, how, k);
            if (how->fused && hi == (size_t)n && lo < hi && end_step(how, k, t))
                return -1;
        }
    }
    int suspect = tally[steps - 1].suspect, beyond = tally[steps - 1].beyond;
    size_t active = tally[steps - 1].active;
    m->next = (mca_prediction){.valid = how->kick && m->free_range,
                               .h = how->h,
                               .moved2 = tally[steps - 1].moved2,
                               .stride2 = tally[steps - 1].stride2};
    m->contacts.active = active;
    if (how->kick) /* a step: its closing power, which the caller books (a sweep of forces
                    * alone, as after a rollback, leaves the ledger as it was) */
        m->scalars.ledger.viscous_power = tally[steps - 1].viscous_power;
    if (how->kinematics && (beyond || !how->kick))
        qf_mca_measure_pairs(m);
    /* The largest strain and its pair only matter beyond the blow-up strain: the screen
     * first, the ordered search (first pair of the largest |eps|, NaN counting as largest)
     * only then. */
    double worst = 0.0;
    int32_t worst_i = -1;
    mca_bonds *bd = &m->bond;
    for (size_t b = 0; beyond && b < m->nbonds; b++) {
        if (bd->unlinked && bd->unlinked[b] != 0)
            continue; /* a broken pair may be far apart */
        if (!(fabs(bd->eps[b]) <= worst)) { /* NaN counts as worst */
            worst = fabs(bd->eps[b]);
            worst_i = bd->i[b];
        }
    }
    m->worst_strain = worst;
    m->worst_pair_i = worst_i;
    return suspect;
}

int qf_mca_sweep(qf_mca *m, const mca_sweep *how)
{
    mca_sweep one = *how;
    mca_tally tally;
    one.fused = 0;
    one.steps = 1;
    return qf_mca_sweep_steps(m, &one, &tally);
}

void qf_mca_forces(qf_mca *m)
{
    mca_sweep how = {.kinematics = 1};
    qf_mca_sweep(m, &how);
}

void qf_mca_pair_stresses_returned(qf_mca *m)
{
    mca_sweep how = {.kinematics = 0,
                     .plastic_return = m->coeffs.plastic,
                     .pair_return = m->coeffs.pair_plastic,
                     .decide = m->coeffs.switching};
    qf_mca_sweep(m, &how);
}

void qf_mca_pair_stresses(qf_mca *m)
{
    mca_sweep how = {.kinematics = 0};
    qf_mca_sweep(m, &how);
}

/* The shift between the ring's arrays, doubles (see qf_mca_size_ring): 72 doubles = 9 cache
 * lines, so that the arrays (six, nine with plasticity) start at different offsets in a page. */
#define RING_STAGGER 72

/* Smallest power of two >= v. */
static size_t pow2_at_least(size_t v)
{
    size_t p = 1;
    while (p < v)
        p <<= 1;
    return p;
}

qf_status qf_mca_set_fuse_steps(qf_mca *m, int steps)
{
    if (steps < 1 || steps > QF_MCA_FUSE_MAX)
        return QF_ERR_INVALID_ARGUMENT;
    m->fusion.max_steps = steps;
    return qf_mca_size_ring(m);
}

qf_status qf_mca_size_ring(qf_mca *m)
{
    mca_bonds *bd = &m->bond;
    size_t steps = m->fusion.max_steps > 1 ? (size_t)m->fusion.max_steps : 1;
    int plastic = m->coeffs.plastic != 0;
    size_t forces_stage = (size_t)stages_of(plastic) - 1;
    size_t n = m->n, w = (forces_stage - 1) * m->reach + 2 * SWEEP_CHUNK +
                         (steps - 1) * (size_t)qf_mca_step_lag(m);
    size_t need = 1;
    /* A pair's r, eps and u_t are in the ring from stage 1 (at its i end) to the forces (stage
     * 3, with plasticity 5, at its i end; the stages between read them at its later end), its
     * forces from there to the gather at its later end, its trial stresses (plasticity) from
     * stage 3 to the correction at stage 5: pairs whose i ends are less than (forces - 1) R + B
     * apart (B the chunk) are in flight together and must not share a slot; in a fused sweep,
     * those of the steps (steps - 1) lags behind as well. */
    for (size_t k = 0; k < n; k++) {
        size_t z = k + w < n ? k + w : n;
        size_t c = (size_t)(bd->start[z] - bd->start[k]);
        need = c > need ? c : need;
        if (z == n)
            break;
    }
    size_t ring = pow2_at_least(need);
    if (ring > bd->ring_mask + 1 || !bd->ring_fx) {
        /* One block for the arrays, each RING_STAGGER doubles further into a page than
         * the one before: arrays of a power-of-two size would otherwise start at the same
         * offset in a page, and the sweep's stores to one and loads from another would
         * collide in the processor's 4 KiB address check. Slot ring (entries 2 ring,
         * 2 ring + 1 of the forces) stays +0: the padding slots' entry. */
        double **to[] = {&bd->ring_fx, &bd->ring_fy, &bd->ring_torque, &bd->ring_eps,
                         &bd->ring_ut, &bd->ring_r,  &bd->ring_sn,     &bd->ring_tau,
                         &bd->ring_terms};
        /* Entries per slot: the forces on both ends, the return's terms (mca_pairs.h). Six
         * arrays for the elastic step; the trial stresses and the terms with plasticity. */
        const size_t per_slot[] = {2, 2, 1, 1, 1, 1, 1, 1, MCA_RING_TERMS};
        size_t arrays = plastic ? sizeof to / sizeof to[0] : 6, total = 0;
        for (size_t k = 0; k < arrays; k++)
            total += per_slot[k] * (ring + 1) + RING_STAGGER;
        double *block = calloc(total, sizeof(double));
        if (!block) {
            m->ring_too_small = 1; /* the old ring is too small for the reach: no sweep runs */
            return QF_ERR_OUT_OF_MEMORY;
        }
        free(bd->ring_fx); /* the block of the previous ring */
        double *at = block;
        for (size_t k = 0; k < arrays; k++) {
            *to[k] = at;
            at += per_slot[k] * (ring + 1) + RING_STAGGER;
        }
        bd->ring_mask = ring - 1;
    }
    /* The ring entries of the incidence slots (the padding pair to the +0 slot). */
    size_t mask = bd->ring_mask;
    for (size_t q = 0; q < n * QF_MCA_MAX_BONDS; q++) {
        size_t e = (size_t)bd->inc[q], b = e >> 1;
        size_t slot = b == m->nbonds ? mask + 1 : b & mask;
        bd->ring_inc[q] = (int32_t)(2 * slot + (e & 1));
    }
    m->ring_too_small = 0;
    return QF_OK;
}
