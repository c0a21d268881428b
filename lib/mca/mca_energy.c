/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The energy ledger's readout and the work of an applied strain (mca_energy.h). */
#include "mca_energy.h"

#include "mca_law.h"
#include "mca_released_energy.h"
#include "mca_stress.h"

void qf_mca_ledger_read(const qf_mca *m, qf_mca_energy *e)
{
    const mca_ledger *l = &m->scalars.ledger;
    e->kinetic = qf_mca_kinetic_energy(m);
    e->elastic = qf_mca_elastic_energy(m);
    e->drive_work = l->drive_work;
    e->normal_work = l->normal_work;
    e->strain_work = l->strain_work;
    e->input_work = l->drive_work + l->normal_work + l->strain_work;
    e->viscous_dissipation = l->viscous;
    e->plastic_work = l->plastic;
    e->released_energy = qf_mca_released_energy(m); /* 0 without pair switching */
    e->dissipated_energy = l->viscous + l->plastic + e->released_energy + l->absorbed;
    e->absorbed_energy = l->absorbed;
    e->start_energy = l->start_kinetic + l->start_elastic;
    e->residual =
        e->input_work - (e->kinetic + e->elastic - e->start_energy) - e->dissipated_energy;
}

void qf_mca_virial(const qf_mca *m, double virial[2])
{
    const mca_bonds *bd = &m->bond;
    double S = m->coeffs.S, vxx = 0.0, vyy = 0.0;
    for (size_t b = 0; b < m->nbonds; b++) {
        double fx, fy, torque;
        mca_law_bond_force(S, qf_mca_bond_sn(m, b), qf_mca_bond_tau(m, b), bd->r0[b], bd->r[b],
                           bd->nx[b], bd->ny[b], &fx, &fy, &torque);
        vxx += fx * bd->r[b] * bd->nx[b];
        vyy += fy * bd->r[b] * bd->ny[b];
    }
    for (size_t c = 0; c < m->contacts.count; c++) {
        const mca_contact *p = &m->contacts.list[c];
        if (!p->active)
            continue;
        if (m->contacts.history && m->contacts.history[c].linked_force) {
            vxx += p->fx * p->r * p->nx; /* welded: the linked law, as the pairs above */
            vyy += p->fy * p->r * p->ny;
            continue;
        }
        /* The elastic normal force only: the viscous one is no gradient of the stored energy. */
        vxx += S * p->sn * p->nx * p->r * p->nx;
        vyy += S * p->sn * p->ny * p->r * p->ny;
    }
    virial[0] = vxx;
    virial[1] = vyy;
}

double qf_mca_stretch_work(double exx, double eyy, const double before[2], const double after[2])
{
    /* Along x(s) = x(0) (1 + s e), s in [0, 1], each pair separation moves by r_ij(0) e per
     * unit s, so the pairs' power is sum f_i . r_ij(0) e = e_xx V_xx(s)/(1 + s e_xx) + (yy). */
    double start = exx * before[0] + eyy * before[1];
    double end = exx / (1.0 + exx) * after[0] + eyy / (1.0 + eyy) * after[1];
    return 0.5 * (start + end);
}
