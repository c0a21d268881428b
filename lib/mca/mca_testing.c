/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The testing seam (mca_testing.h): reads and edits of a domain for the tests, as functions. */
#include <string.h>

#include "core/hash.h"
#include "mca_lattice.h"
#include "mca_neighbours.h"
#include "mca_stress.h"
#include "mca_sweep.h"
#include "mca_testing.h"

mca_testing_info qf_mca_testing_info(const qf_mca *m)
{
    return (mca_testing_info){.automata = m->n,
                              .linked_pairs = m->nbonds,
                              .contacts = m->contacts.count,
                              .reach = m->reach,
                              .step_lag = qf_mca_step_lag(m),
                              .free_lo = m->free_lo,
                              .free_hi = m->free_hi,
                              .fused_steps = m->fusion.fused_steps,
                              .reruns = m->fusion.reruns,
                              .dt = m->dt,
                              .top_y = m->scalars.top_y,
                              .lx = m->scalars.lx};
}

mca_coeffs qf_mca_testing_coeffs(const qf_mca *m) { return m->coeffs; }

double *qf_mca_testing_array(qf_mca *m, int which)
{
    double *a[] = {m->x,  m->y,  m->vx,     m->vy, m->angle, m->omega,
                   m->fx, m->fy, m->torque, m->x0, m->y0,    m->theta};
    return which >= 0 && (size_t)which < sizeof a / sizeof a[0] ? a[which] : NULL;
}

void qf_mca_testing_moved(qf_mca *m) { m->next.valid = 0; }

void qf_mca_testing_predict_no_rebuild(qf_mca *m)
{
    m->next = (mca_prediction){.valid = 1, .h = m->dt};
}

void qf_mca_testing_set_dt(qf_mca *m, double dt) { m->dt = dt; }

uint64_t qf_mca_testing_hash(const qf_mca *m)
{
    uint64_t h;
    qf_mca_state_hash(m, &h);
    const double *a[] = {m->fx, m->fy, m->torque, m->theta};
    for (size_t k = 0; k < sizeof a / sizeof a[0]; k++)
        h = qf_hash_bytes(h, a[k], m->n * sizeof(double));
    return qf_hash_bytes(h, &m->scalars, sizeof m->scalars);
}

void qf_mca_testing_forces(qf_mca *m) { qf_mca_forces(m); }

void qf_mca_testing_pair_stresses(qf_mca *m) { qf_mca_pair_stresses(m); }

void qf_mca_testing_stresses(const qf_mca *m, double *s) { qf_mca_all_stresses(m, s); }

qf_status qf_mca_testing_rebuild(qf_mca *m, size_t min_reach)
{
    m->min_reach = min_reach;
    qf_status status = qf_mca_rebuild_contacts(m);
    if (status == QF_OK)
        status = qf_mca_size_ring(m);
    if (status == QF_OK)
        qf_mca_forces(m);
    return status;
}

int qf_mca_testing_needs_rebuild(const qf_mca *m) { return qf_mca_needs_rebuild(m); }

qf_status qf_mca_testing_set_fusion(qf_mca *m, int max_steps, double margin)
{
    m->fusion.margin = margin;
    return qf_mca_set_fuse_steps(m, max_steps);
}

mca_testing_bonds qf_mca_testing_bonds(qf_mca *m)
{
    mca_bonds *bd = &m->bond;
    return (mca_testing_bonds){.count = m->nbonds,
                               .i = bd->i,
                               .j = bd->j,
                               .r0 = bd->r0,
                               .nx = bd->nx,
                               .ny = bd->ny,
                               .r = bd->r,
                               .eps = bd->eps,
                               .ut = bd->ut};
}

qf_status qf_mca_testing_keep_bonds(qf_mca *m, int (*keep)(size_t i, size_t j, void *context),
                                    void *context)
{
    size_t kept = 0;
    qf_status status = QF_OK;
    for (size_t b = 0; b < m->nbonds && status == QF_OK; b++)
        if (keep((size_t)m->bond.i[b], (size_t)m->bond.j[b], context))
            status = qf_mca_bond_copy(m, kept++, b);
    if (status != QF_OK)
        return status;
    m->nbonds = kept;
    status = qf_mca_index_bonds(m);
    return status != QF_OK ? status : qf_mca_size_ring(m);
}

const mca_contact *qf_mca_testing_contacts(const qf_mca *m, size_t *count)
{
    *count = m->contacts.count;
    return m->contacts.list;
}

const mca_pair_history *qf_mca_testing_contact_history(const qf_mca *m)
{
    return m->contacts.history;
}

void qf_mca_testing_isolate(qf_mca *m, double lx)
{
    m->contacts.count = 0;
    m->scalars.lx = lx;
}

/* The exact allocation sizes of lib/mca: per automaton 14 double arrays and the
 * MCA_BACKUP_ARRAYS-array backup, ncount, kind, body, row, cell_next, nlinks, the two sets of
 * six incidence slots, the pair and contact offsets (with plasticity 4 arrays of n more and 2
 * more backed up); per linked-pair slot i, j, r0, th0, the state block (with plasticity 2
 * fields more, and 2 arrays of trial stresses) and its backup (and the backup of i, j, r0, th0 once the list was edited); the
 * sweep's ring (forces with both signs, torques, r, eps, u_t: one block, 6 x 72 doubles of
 * stagger); the contact list, its backup and incidence; the cells. */
double qf_mca_testing_bytes(const qf_mca *m)
{
    double n = (double)m->n, cap = (double)m->bond.cap;
    double plastic = m->coeffs.plastic ? 1.0 : 0.0;
    double per_automaton =
        (14 + MCA_BACKUP_ARRAYS) * 8 + 4 + 1 + 4 + 4 + 4 + 4 + 2 * QF_MCA_MAX_BONDS * 4 + 4 + 4 +
        plastic * (4 + MCA_BACKUP_PLASTIC_ARRAYS) * 8;
    double per_pair = (m->bond.backup_i ? 2 : 1) * (2 * 4 + 2 * 8) +
                      2 * (double)m->bond.fields * 8 + plastic * 2 * 8;
    double ring = ((double)(m->bond.ring_mask + 2) * (2 + 2 + 1 + 3) + 6 * 72) * 8;
    return sizeof *m + n * per_automaton + cap * per_pair + ring +
           2.0 * (double)m->contacts.cap * sizeof(mca_contact) + (double)m->contacts.inc_cap * 4 +
           (double)m->cells.cap * 4;
}
