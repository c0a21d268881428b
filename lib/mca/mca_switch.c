/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pair switching: the pairs of the linked list and the contact candidates by their state, their
 * breaks and welds (mca_switch.h) and the energy the breaks release (mca_released_energy.h). */
#include "mca_switch.h"

#include <math.h>

#include "mca_kernels.h"
#include "mca_law.h"
#include "mca_pair_plastic.h"
#include "mca_released_energy.h"
#include "mca_unlinked_law.h"

QF_MCA_MULTIVERSIONED
void qf_mca_switch_strain_sums(size_t lo, size_t hi, const int32_t *restrict inc,
                               const int32_t *restrict value_inc, const int32_t *restrict nl,
                               const double *restrict eps, const double *restrict unlinked,
                               double *restrict esum, int32_t *restrict ncount)
{
    for (size_t k = lo; k < hi; k++) {
        const int32_t *s = inc + QF_MCA_MAX_BONDS * k, *v = value_inc + QF_MCA_MAX_BONDS * k;
        double acc = 0.0;
        int32_t count = 0;
        for (int q = 0; q < QF_MCA_MAX_BONDS; q++) {
            double e = eps[v[q] >> 1];
            int counts = (q < nl[k]) & ((unlinked[s[q] >> 1] == 0) | (e < 0));
            acc += keep_if(e, counts); /* +0 for the padding slots, as their strain */
            count += counts;
        }
        esum[k - lo] = acc;
        ncount[k] = count;
    }
}

/* 1 when linked pair b between i and j breaks at strain e and stresses sn, tau. */
static int breaks(const qf_mca *m, size_t i, size_t j, double e, double sn, double tau)
{
    const mca_coeffs *coeffs = &m->coeffs;
    if (e > coeffs->breaking_strain)
        return 1;
    if (!m->plastic_strain)
        return 0;
    double at_c = m->curve.plastic_strain[MCA_HARDENING_BEYOND_C];
    return (m->plastic_strain[i] >= at_c || m->plastic_strain[j] >= at_c) &&
           sqrt(sn * sn + 3.0 * tau * tau) >= coeffs->ultimate_strength;
}

/* The normal strain offset an unlinked pair of strain e, volumetric term hl (theta_i +
 * theta_j) and offset *offset keeps (the plastic offset its bond had, kept at the break so that
 * its force goes on): while the offset law pushes it stays; once that law gives no compression
 * it moves towards 0 (the geometric overlap), as far as it can without a force, so that the
 * contact repels by its geometric overlap as soon as it has been unloaded once. The change of
 * the pair's stored normal energy goes to the energy released by breaking. */
static void relax_contact_offset(const mca_coeffs *coeffs, double e, double volumetric,
                                 double *offset, double *released)
{
    double G2 = 2.0 * coeffs->G, c = *offset;
    double free_at = e + volumetric / G2; /* touching, sigma_n = G2 (free_at - c) */
    if ((!(e >= 0) && !(free_at >= c)) || c == 0.0)
        return; /* pushing (or NaN: left to the blow-up screen), or geometric already */
    double relaxed = e < 0 && free_at < 0 ? free_at : 0.0, sr0 = coeffs->S * coeffs->d;
    if (e < 0) /* the stored normal term of a touching contact (qf_mca_elastic_energy) */
        *released += mca_law_pair_energy(coeffs->G, sr0, e - c) -
                     mca_law_pair_energy(coeffs->G, sr0, e - relaxed);
    *offset = relaxed;
}

/* u_t of pair b and its plastic offset to 0: phi = spin/2, so that r0 (phi - spin/2) is 0
 * exactly at the angles of this step (mca_law_shear_displacement). */
static void zero_shear(qf_mca *m, size_t b, size_t i, size_t j)
{
    mca_bonds *bd = &m->bond;
    double spin = m->coeffs.rotation ? m->angle[i] + m->angle[j] - bd->th0[b] : 0.0;
    bd->phi[b] = 0.5 * spin;
    if (bd->u_p)
        bd->u_p[b] = 0.0;
}

/* The stored energy the break of a pair of strain e (elastic part e_el), elastic shear
 * displacement u_el and reference distance r0 takes away: its shear term and, out of contact,
 * its normal term (in contact the pair keeps its normal stress). */
static double released_by_break(const mca_coeffs *coeffs, double e, double e_el, double u_el,
                                double r0)
{
    double w = mca_law_shear_energy(coeffs->G, coeffs->S, u_el, r0);
    if (!(e < 0))
        w += mca_law_pair_energy(coeffs->G, coeffs->S * coeffs->d, e_el);
    return w;
}

/* The same for pair b of the linked list at strain e and u_t u. */
static double break_energy(const qf_mca *m, size_t b, double e, double u)
{
    const mca_bonds *bd = &m->bond;
    double e_el = bd->eps_p ? e - bd->eps_p[b] : e, u_el = bd->u_p ? u - bd->u_p[b] : u;
    return released_by_break(&m->coeffs, e, e_el, u_el, bd->r0[b]);
}

/* A switch of the pair between automata i and j into the counters. */
static void count_event(qf_mca *m, size_t i, size_t j, int weld, mca_tally *tally)
{
    double *counter = weld ? m->pair_welds : m->pair_breaks;
    counter[i] += 1.0;
    counter[j] += 1.0;
    if (weld)
        tally->welds++;
    else
        tally->breaks++;
}

/* 1 when an unlinked pair between i and j of strain e and (clipped) normal stress contact
 * welds. With the automata's plastic strains (radial_return) only automata short of point C
 * weld: beyond it the material is broken, and a bond between such automata would be born at
 * its breaking criterion (breaks) and break again within a few steps. */
static int welds(const qf_mca *m, size_t i, size_t j, double e, double contact)
{
    const mca_coeffs *coeffs = &m->coeffs;
    if (!(e <= coeffs->weld_strain && -contact >= coeffs->weld_stress))
        return 0;
    if (!m->plastic_strain)
        return 1;
    double at_c = m->curve.plastic_strain[MCA_HARDENING_BEYOND_C];
    return m->plastic_strain[i] < at_c && m->plastic_strain[j] < at_c;
}

/* 1 when some pair of [0, count) is unlinked or strained beyond `strain` (the breaking
 * strain, or +Inf without decisions); *beyond |= a linked pair beyond the blow-up strain. */
QF_MCA_MULTIVERSIONED
static int any_to_switch(size_t count, const double *restrict eps, const double *restrict unlinked,
                         double strain, int *beyond)
{
    int any = 0, far = 0;
    for (size_t k = 0; k < count; k++) {
        int linked = unlinked[k] == 0;
        any |= !linked | (eps[k] > strain);
        far |= linked & !(fabs(eps[k]) <= QF_MCA_BLOWUP_STRAIN);
    }
    *beyond |= far;
    return any;
}

/* 1 when some pair of [0, count) has an end at or beyond point C of the hardening curve: only
 * such a pair can break by the stress criterion (breaks). */
QF_MCA_MULTIVERSIONED
static int any_end_beyond_c(size_t count, const int32_t *restrict i, const int32_t *restrict j,
                            const double *restrict plastic_strain, double at_c)
{
    int any = 0;
    for (size_t k = 0; k < count; k++)
        any |= (plastic_strain[i[k]] >= at_c) | (plastic_strain[j[k]] >= at_c);
    return any;
}

/* Pair b (k in the block) by its state, and its switch with decide. */
static void switch_pair(qf_mca *m, size_t b, double e, double u, double r, int decide,
                        mca_tally *tally, double *fx, double *fy, double *torque)
{
    const mca_coeffs *coeffs = &m->coeffs;
    mca_bonds *bd = &m->bond;
    double G2 = 2.0 * coeffs->G, hl = 0.5 * coeffs->lambda, S = coeffs->S;
    size_t i = (size_t)bd->i[b], j = (size_t)bd->j[b];
    double nx = bd->nx[b], ny = bd->ny[b];
    double sn = bd->eps_p ? mca_law_plastic_normal_stress(G2, hl, e, bd->eps_p[b], m->theta[i],
                                                          m->theta[j])
                          : mca_law_normal_stress(G2, hl, e, m->theta[i], m->theta[j]);
    double f_x, f_y, moment;
    if (bd->unlinked[b] == 0) {
        double tau = bd->u_p ? mca_law_plastic_shear_stress(G2, u, bd->u_p[b], bd->r0[b])
                             : mca_law_shear_stress(G2, u, bd->r0[b]);
        mca_law_bond_force(S, sn, tau, bd->r0[b], r, nx, ny, &f_x, &f_y, &moment);
        if (decide && breaks(m, i, j, e, sn, tau)) {
            tally->released += break_energy(m, b, e, u);
            bd->unlinked[b] = 1.0;
            zero_shear(m, b, i, j);
            count_event(m, i, j, 0, tally);
            m->scalars.unlinked_pairs++;
        }
    } else {
        double contact = e < 0 ? mca_law_contact_stress(sn) : 0.0, traction;
        f_x = f_y = moment = 0.0;
        if (e < 0) {
            /* The ledger books a contact's viscous force at both half kicks it acts in; a
             * broken pair's force lives in the ring only, so its power at this kick stands for
             * the whole step (first order in dt: docs/physics-mca.md, "Energy ledger"). */
            double power = 0.0;
            mca_unlinked_force(coeffs, m->vx, m->vy, m->omega, i, j, contact, r, nx, ny, &f_x,
                               &f_y, &moment, &traction, &power);
            tally->broken_viscous_power += power;
        }
        if (decide && bd->eps_p)
            relax_contact_offset(coeffs, e, hl * (m->theta[i] + m->theta[j]), &bd->eps_p[b],
                                 &tally->released);
        if (decide && welds(m, i, j, e, contact)) {
            bd->unlinked[b] = 0.0;
            zero_shear(m, b, i, j);
            count_event(m, i, j, 1, tally);
            m->scalars.unlinked_pairs--;
        }
    }
    fx[0] = f_x;
    fx[1] = -f_x;
    fy[0] = f_y;
    fy[1] = -f_y;
    *torque = moment;
}

/* The forces of every pair as linked by the kernels of switching off (their bits), then the
 * few pairs that are unlinked or may switch again one by one. Without plasticity a linked
 * pair can only break beyond the breaking strain; with the automata's plastic strains
 * (radial_return) also by the stress criterion, which is looked at one by one for the pairs
 * with an end at or beyond point C (a linked pair that stays so keeps the kernel's force,
 * which switch_pair would form again with the same bits). */
void qf_mca_switch_forces(qf_mca *m, size_t b0, size_t count, size_t slot, int stored, int decide,
                          mca_tally *tally)
{
    const mca_coeffs *coeffs = &m->coeffs;
    mca_bonds *bd = &m->bond;
    double G2 = 2.0 * coeffs->G, hl = 0.5 * coeffs->lambda, S = coeffs->S;
    const double *eps = stored ? bd->eps + b0 : bd->ring_eps + slot;
    const double *ut = stored ? bd->ut + b0 : bd->ring_ut + slot;
    const double *dist = stored ? bd->r + b0 : bd->ring_r + slot;
    double *fx = bd->ring_fx + 2 * slot, *fy = bd->ring_fy + 2 * slot;
    double *torque = bd->ring_torque + slot;
    int plastic = bd->eps_p != NULL;
    if (plastic)
        qf_mca_bond_plastic_forces(count, bd->i + b0, bd->j + b0, m->theta, bd->r0 + b0, eps, ut,
                                   bd->eps_p + b0, bd->u_p + b0, dist, bd->nx + b0, bd->ny + b0,
                                   fx, fy, torque, G2, hl, S);
    else
        qf_mca_bond_forces(count, bd->i + b0, bd->j + b0, m->theta, bd->r0 + b0, eps, ut, dist,
                           bd->nx + b0, bd->ny + b0, fx, fy, torque, G2, hl, S);
    double strain = decide ? coeffs->breaking_strain : HUGE_VAL;
    const double *ps = decide ? m->plastic_strain : NULL;
    double at_c = ps ? m->curve.plastic_strain[MCA_HARDENING_BEYOND_C] : HUGE_VAL;
    int stress_test = ps && any_end_beyond_c(count, bd->i + b0, bd->j + b0, ps, at_c);
    if (!any_to_switch(count, eps, bd->unlinked + b0, strain, &tally->beyond) && !stress_test)
        return;
    for (size_t k = 0; k < count; k++) {
        size_t b = b0 + k;
        int may_break = stress_test && (ps[bd->i[b]] >= at_c || ps[bd->j[b]] >= at_c);
        if (bd->unlinked[b] == 0 && !(eps[k] > strain) && !may_break)
            continue; /* linked and staying so: the kernel's force */
        switch_pair(m, b, eps[k], ut[k], dist[k], decide, tally, fx + 2 * k, fy + 2 * k,
                    torque + k);
    }
}

void qf_mca_candidate_turn(qf_mca *m, size_t c, double old_nx, double old_ny)
{
    mca_contact *p = &m->contacts.list[c];
    mca_pair_history *h = &m->contacts.history[c];
    /* The rotation of the normal since the last evaluation, as the linked list's pairs turn
     * beyond their series (mca_sweep.c); a few candidates weld, so always with atan2. */
    double cross = old_nx * p->ny - old_ny * p->nx, dot = old_nx * p->nx + old_ny * p->ny;
    h->phi += atan2(cross, dot);
    size_t i = (size_t)p->i, j = (size_t)p->j;
    double spin = m->coeffs.rotation ? m->angle[i] + m->angle[j] - h->th0 : 0.0;
    h->ut = mca_law_shear_displacement(p->r0, h->phi, spin);
    p->active = 1; /* a linked pair counts in the volumetric strains, apart or not */
}

void qf_mca_candidate_forces(qf_mca *m, size_t c, int pair_return, int decide, mca_tally *tally)
{
    const mca_coeffs *coeffs = &m->coeffs;
    mca_contact *p = &m->contacts.list[c];
    mca_pair_history *h = &m->contacts.history[c];
    double G2 = 2.0 * coeffs->G, hl = 0.5 * coeffs->lambda, S = coeffs->S;
    size_t i = (size_t)p->i, j = (size_t)p->j;
    h->linked_force = h->linked;
    tally->active += (size_t)p->active;
    if (h->linked) {
        if (pair_return)
            qf_mca_pair_plastic_update(&m->curve, m->cfg.youngs_modulus, coeffs->G, S, 1,
                                       &p->eps, &p->r0, NULL, &h->eps_p, &h->kappa,
                                       &tally->pair_plastic_work);
        double sn = mca_law_plastic_normal_stress(G2, hl, p->eps, h->eps_p, m->theta[i],
                                                  m->theta[j]);
        double tau = mca_law_plastic_shear_stress(G2, h->ut, h->u_p, p->r0);
        mca_law_bond_force(S, sn, tau, p->r0, p->r, p->nx, p->ny, &p->fx, &p->fy, &p->torque);
        p->sn = sn;
        p->tau = tau;
        if (decide && breaks(m, i, j, p->eps, sn, tau)) {
            tally->released +=
                released_by_break(coeffs, p->eps, p->eps - h->eps_p, h->ut - h->u_p, p->r0);
            h->linked = 0;
            h->phi = h->ut = h->u_p = 0.0;
            count_event(m, i, j, 0, tally);
        }
        return;
    }
    /* Unlinked: the law of the contacts, from the normal strain offset a weld left. */
    p->fx = p->fy = p->torque = 0.0;
    p->sn = p->tau = 0.0;
    if (!p->active)
        return;
    double sn =
        mca_law_plastic_normal_stress(G2, hl, p->eps, h->eps_p, m->theta[i], m->theta[j]);
    p->sn = mca_law_contact_stress(sn);
    mca_unlinked_force(coeffs, m->vx, m->vy, m->omega, i, j, p->sn, p->r, p->nx, p->ny, &p->fx,
                       &p->fy, &p->torque, &p->tau, &tally->viscous_power);
    if (decide)
        relax_contact_offset(coeffs, p->eps, hl * (m->theta[i] + m->theta[j]), &h->eps_p,
                             &tally->released);
    if (decide && welds(m, i, j, p->eps, p->sn)) {
        /* u_t = 0 from the angles of this step on: tau starts at 0, sigma_n goes on */
        h->linked = h->ever_linked = 1;
        h->th0 = coeffs->rotation ? m->angle[i] + m->angle[j] : 0.0;
        h->phi = h->ut = h->u_p = 0.0;
        count_event(m, i, j, 1, tally);
    }
}

void qf_mca_switch_commit(qf_mca *m, const mca_tally *tally)
{
    m->scalars.breaks += tally->breaks;
    m->scalars.welds += tally->welds;
    m->scalars.released_energy += tally->released;
}

double qf_mca_released_energy(const qf_mca *m) { return m->scalars.released_energy; }
