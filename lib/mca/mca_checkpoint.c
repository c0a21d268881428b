/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The MCA domain's checkpoint: its state as a table of fields for the core format
 * (docs/checkpoint.md). One row per array, so that a new state array (a pair column, a
 * plastic or ledger field) is one more row:
 *
 * - the clock, the rigid top (offsets, vertical velocity, the pair forces on its row) and the
 *   box lengths (qf_mca_apply_strain changes them);
 * - per automaton: positions, velocities, angles, spins, the forces and torques of the last
 *   evaluation (velocity Verlet's next kick uses them), the positions at the last neighbour
 *   rebuild (the skin test), the volumetric strain and the contact counts of the pair law,
 *   and with plasticity the two plastic strains and the last return's scale and mean stress;
 * - the energy ledger's sums; with pair switching the event totals, the pairs unlinked now,
 *   the released energy and the break and weld counters per automaton;
 * - the linked pairs' state block (rotation, u_t, normal, distance, strain, with plasticity
 *   the plastic offsets, with plasticity = pair the accumulated plastic strains, with pair
 *   switching the state column) and their count, the contact candidates with their count and,
 *   with pair switching, their histories;
 * - the next step's rebuild prediction, the drive's current values, dt and the counters.
 *
 * The lattice (kinds, bodies, rows, the linked pairs' ends and reference geometry) follows
 * from the config and is built again by the load; the contacts' incidence lists and the
 * sweep's ring are derived from the list after it. The domain draws random numbers only at
 * creation (velocity_noise), so its generator is no part of its state.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/checkpoint.h"
#include "mca_domain.h"
#include "mca_neighbours.h"
#include "mca_sweep.h"

/* A per-automaton array, absent (NULL, no elements) when its feature is off. */
#define AUTOMATON_ARRAY(fn, member)                                                            \
    QF_CKPT_SPAN_FN(fn, qf_mca, m, m->member, m->member ? m->n : 0)
AUTOMATON_ARRAY(positions_x, x)
AUTOMATON_ARRAY(positions_y, y)
AUTOMATON_ARRAY(velocities_x, vx)
AUTOMATON_ARRAY(velocities_y, vy)
AUTOMATON_ARRAY(angles, angle)
AUTOMATON_ARRAY(spins, omega)
AUTOMATON_ARRAY(forces_x, fx)
AUTOMATON_ARRAY(forces_y, fy)
AUTOMATON_ARRAY(torques, torque)
AUTOMATON_ARRAY(rebuild_x, xref)
AUTOMATON_ARRAY(rebuild_y, yref)
AUTOMATON_ARRAY(volumetric_strain, theta)
AUTOMATON_ARRAY(plastic_strain, plastic_strain)
AUTOMATON_ARRAY(zz_plastic_strain, zz_plastic_strain)
AUTOMATON_ARRAY(return_scale, return_scale)
AUTOMATON_ARRAY(return_mean, return_mean)
AUTOMATON_ARRAY(pair_breaks, pair_breaks)
AUTOMATON_ARRAY(pair_welds, pair_welds)

static qf_ckpt_span contact_counts(void *h)
{
    qf_mca *m = h;
    _Static_assert(sizeof(int) == sizeof(int32_t), "contact counts are kept as int32");
    return qf_ckpt_span_of(m->ncount, m->n);
}

QF_CKPT_SPAN_FN(pair_state, qf_mca, m, m->bond.state, m->bond.fields * m->bond.cap)

/* The contact list as records of the writer's layout (bytes). */
static qf_ckpt_span contacts(void *h)
{
    qf_mca *m = h;
    return qf_ckpt_span_of(m->contacts.list, m->contacts.count * sizeof *m->contacts.list);
}

static qf_status resize_contacts(void *h, size_t bytes)
{
    qf_mca *m = h;
    mca_contacts *c = &m->contacts;
    size_t count = bytes / sizeof *c->list;
    if (count * sizeof *c->list != bytes)
        return QF_ERR_FORMAT;
    qf_status status = qf_mca_reserve_contacts(m, count);
    if (status != QF_OK)
        return status;
    c->count = count;
    return QF_OK;
}

/* With pair switching, the candidates' histories (records of the writer's layout, one per
 * candidate of the list read before them); nothing without. */
static qf_ckpt_span contact_history(void *h)
{
    qf_mca *m = h;
    mca_contacts *c = &m->contacts;
    return qf_ckpt_span_of(c->history, c->history ? c->count * sizeof *c->history : 0);
}

static qf_status resize_contact_history(void *h, size_t bytes)
{
    qf_mca *m = h;
    mca_contacts *c = &m->contacts;
    size_t count = c->history ? c->count : 0;
    return bytes == count * sizeof *c->history ? QF_OK : QF_ERR_FORMAT;
}

#define M(name, type, member) QF_CKPT_MEMBER(name, type, qf_mca, member)
#define A(name, type, fn) QF_CKPT_ARRAY(name, type, fn)

static const qf_ckpt_field mca_fields[] = {
    M("time", QF_CKPT_F64, scalars.time),
    M("step", QF_CKPT_U64, scalars.step),
    M("top_x", QF_CKPT_F64, scalars.top_x),
    M("top_y", QF_CKPT_F64, scalars.top_y),
    M("top_vy", QF_CKPT_F64, scalars.top_vy),
    M("top_fx", QF_CKPT_F64, scalars.top_fx),
    M("top_fy", QF_CKPT_F64, scalars.top_fy),
    M("box_x", QF_CKPT_F64, scalars.lx),
    M("box_y", QF_CKPT_F64, scalars.ly),
    M("ledger_drive_work", QF_CKPT_F64, scalars.ledger.drive_work),
    M("ledger_normal_work", QF_CKPT_F64, scalars.ledger.normal_work),
    M("ledger_strain_work", QF_CKPT_F64, scalars.ledger.strain_work),
    M("ledger_viscous", QF_CKPT_F64, scalars.ledger.viscous),
    M("ledger_plastic", QF_CKPT_F64, scalars.ledger.plastic),
    M("ledger_absorbed", QF_CKPT_F64, scalars.ledger.absorbed),
    M("ledger_start_kinetic", QF_CKPT_F64, scalars.ledger.start_kinetic),
    M("ledger_start_elastic", QF_CKPT_F64, scalars.ledger.start_elastic),
    M("ledger_top_shift", QF_CKPT_F64, scalars.ledger.top_shift),
    M("ledger_viscous_power", QF_CKPT_F64, scalars.ledger.viscous_power),
    M("pair_breaks_total", QF_CKPT_U64, scalars.breaks),
    M("pair_welds_total", QF_CKPT_U64, scalars.welds),
    M("unlinked_pairs", QF_CKPT_U64, scalars.unlinked_pairs),
    M("released_energy", QF_CKPT_F64, scalars.released_energy),
    A("positions_x", QF_CKPT_F64, positions_x),
    A("positions_y", QF_CKPT_F64, positions_y),
    A("velocities_x", QF_CKPT_F64, velocities_x),
    A("velocities_y", QF_CKPT_F64, velocities_y),
    A("angles", QF_CKPT_F64, angles),
    A("spins", QF_CKPT_F64, spins),
    A("forces_x", QF_CKPT_F64, forces_x),
    A("forces_y", QF_CKPT_F64, forces_y),
    A("torques", QF_CKPT_F64, torques),
    A("rebuild_x", QF_CKPT_F64, rebuild_x),
    A("rebuild_y", QF_CKPT_F64, rebuild_y),
    A("volumetric_strain", QF_CKPT_F64, volumetric_strain),
    A("contact_counts", QF_CKPT_I32, contact_counts),
    A("plastic_strain", QF_CKPT_F64, plastic_strain),
    A("zz_plastic_strain", QF_CKPT_F64, zz_plastic_strain),
    A("return_scale", QF_CKPT_F64, return_scale),
    A("return_mean", QF_CKPT_F64, return_mean),
    A("pair_breaks", QF_CKPT_F64, pair_breaks),
    A("pair_welds", QF_CKPT_F64, pair_welds),
    M("linked_pairs", QF_CKPT_SIZE, nbonds),
    A("pair_state", QF_CKPT_F64, pair_state),
    QF_CKPT_RESIZABLE("contacts", QF_CKPT_BYTES, contacts, resize_contacts),
    QF_CKPT_RESIZABLE("contact_history", QF_CKPT_BYTES, contact_history,
                      resize_contact_history),
    M("contacts_active", QF_CKPT_SIZE, contacts.active),
    M("next_valid", QF_CKPT_I32, next.valid),
    M("next_h", QF_CKPT_F64, next.h),
    M("next_moved2", QF_CKPT_F64, next.moved2),
    M("next_stride2", QF_CKPT_F64, next.stride2),
    M("drive_velocity", QF_CKPT_F64, drive.velocity),
    M("drive_pressure", QF_CKPT_F64, drive.pressure),
    M("drive_shear_stress", QF_CKPT_F64, drive.shear_stress),
    M("drive_layer_depth", QF_CKPT_F64, drive.layer_depth),
    M("dt", QF_CKPT_F64, dt),
    M("stats_steps", QF_CKPT_U64, stats.steps),
    M("stats_neighbour_rebuilds", QF_CKPT_U64, stats.neighbour_rebuilds),
    M("stats_candidate_pairs", QF_CKPT_U64, stats.candidate_pairs),
    M("stats_contacts", QF_CKPT_U64, stats.contacts),
};

QF_DEFINE_CHECKPOINT_HANDLE_OPS(mca)

/* What the fields must satisfy for the domain to step on, then what is derived from them. */
static qf_status restored(void *handle, char *msg, size_t msg_size)
{
    qf_mca *m = handle;
    size_t built = m->stats.linked_pairs;
    if (m->nbonds != built)
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "mca checkpoint refused: linked_pairs = %zu, the config builds %zu",
                              m->nbonds, built);
    for (size_t c = 0; c < m->contacts.count; c++) {
        const mca_contact *p = &m->contacts.list[c];
        if (p->i < 0 || p->j < 0 || (size_t)p->i >= m->n || (size_t)p->j >= m->n ||
            p->i == p->j)
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "mca checkpoint refused: contact %zu joins automata %d and %d "
                                  "of %zu",
                                  c, (int)p->i, (int)p->j, m->n);
    }
    for (size_t c = 0; m->contacts.history && c < m->contacts.count; c++) {
        const mca_pair_history *p = &m->contacts.history[c];
        double values[] = {p->th0, p->phi, p->ut, p->eps_p, p->u_p, p->kappa};
        int finite = qf_ckpt_all_finite(values, sizeof values / sizeof *values);
        if (!finite || p->linked > 1 || p->ever_linked > 1 ||
            p->linked_force > 1 || (p->linked && !p->ever_linked))
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "mca checkpoint refused: the history of contact %zu has "
                                  "linked = %d, ever_linked = %d, linked_force = %d%s",
                                  c, (int)p->linked, (int)p->ever_linked, (int)p->linked_force,
                                  finite ? "" : " and a non-finite value");
    }
    if (m->contacts.active > m->contacts.count || !(m->next.valid == 0 || m->next.valid == 1) ||
        !(m->dt > 0 && isfinite(m->dt)))
        return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                              "mca checkpoint refused: contacts_active = %zu of %zu, next_valid "
                              "= %d, dt = %g s",
                              m->contacts.active, m->contacts.count, m->next.valid, m->dt);
    const double *arrays[] = {m->x, m->y, m->vx, m->vy, m->angle, m->omega};
    for (size_t k = 0; k < sizeof arrays / sizeof *arrays; k++)
        if (!qf_ckpt_all_finite(arrays[k], m->n))
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "mca checkpoint refused: a non-finite position, velocity, "
                                  "angle or spin");
    if (m->bond.unlinked) { /* the state column holds 0 or 1, and as many 1s as it says */
        uint64_t unlinked = 0;
        for (size_t b = 0; b < m->nbonds; b++) {
            double u = m->bond.unlinked[b];
            if (!(u == 0.0 || u == 1.0))
                return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                      "mca checkpoint refused: the state of pair %zu is %g "
                                      "(0 linked, 1 unlinked)",
                                      b, u);
            unlinked += u == 1.0;
        }
        if (unlinked != m->scalars.unlinked_pairs)
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "mca checkpoint refused: unlinked_pairs = %llu, the pair "
                                  "states hold %llu",
                                  (unsigned long long)m->scalars.unlinked_pairs,
                                  (unsigned long long)unlinked);
    }
    for (size_t k = 0; k < m->n; k++)
        if (m->ncount[k] < 0)
            return qf_message_set(msg, msg_size, QF_ERR_FORMAT,
                                  "mca checkpoint refused: contact_counts[%zu] = %d", k,
                                  (int)m->ncount[k]);
    qf_status status = qf_mca_index_contacts(m);
    if (status == QF_OK)
        status = qf_mca_size_ring(m);
    if (status != QF_OK)
        return qf_message_set(msg, msg_size, status, "out of memory for a loaded mca domain");
    m->stats.dt = m->dt;
    return QF_OK;
}

/* positions, velocities, angles and spins: 8 bytes a value */
static double state_bytes(const void *cfg)
{
    const qf_mca_config *c = cfg;
    return 8.0 * 6.0 * (double)c->columns * (double)c->rows;
}

static const qf_ckpt_model mca_checkpoint = {
    "mca",         &qf_mca_param_table, mca_fields, sizeof mca_fields / sizeof mca_fields[0],
    qf_mca_ckpt_create, qf_mca_ckpt_destroy, restored, state_bytes, NULL,
};

QF_DEFINE_CHECKPOINT_FUNCTIONS(mca, mca_checkpoint)
