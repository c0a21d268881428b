/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A host's own state for the MCA domain (qf_mca_set_array): the positions, velocities, angles
 * or spins of all automata at once, in the layout qf_mca_copy_array gives them. What follows
 * from them is made again as after a step:
 *
 * - the contact candidates are rebuilt when the skin test against the positions of the last
 *   rebuild says the list may miss a pair (the rule a step follows), so positions that pass
 *   it keep the list and its order;
 * - the forces and torques, the pairs' strains and the contact counts are evaluated at the
 *   set state (the linked pairs' rotations turn by the smallest angle from their old normals
 *   to the new ones, as in a step, so u_t follows the new positions and angles), and the
 *   rigid top's pair forces are summed again;
 * - the next step's rebuild prediction is dropped (the next step tests afresh);
 * - the energy ledger's start energy moves by the change of kinetic and stored elastic
 *   energy the set made: a set state is neither work put in nor energy dissipated, so the
 *   ledger's residual is the same before and after.
 *
 * The rigid rows (the driven top row and the fixed base row of the friction set-up) are no
 * degrees of freedom: their entries must hold the values the domain has for them now, as a
 * copy gives them. Everything else (time, step, the pairs' history, the plastic strains, the
 * counters) goes on as it was; that history is set only through a checkpoint.
 */
#include <math.h>
#include <string.h>

#include "mca_domain.h"
#include "mca_neighbours.h"
#include "mca_stress.h"
#include "mca_sweep.h"
#include "mca_top.h"

#define WHAT "qf_mca_set_array"

/* The settable arrays: their names, values per automaton and units. */
typedef struct settable {
    const char *name, *unit;
    size_t width;
} settable;

static const settable settables[] = {
    [QF_MCA_POSITIONS] = {"positions", "m", 2},
    [QF_MCA_VELOCITIES] = {"velocities", "m/s", 2},
    [QF_MCA_ANGLES] = {"angles", "rad", 1},
    [QF_MCA_OMEGAS] = {"omegas", "rad/s", 1},
};

/* The domain's arrays behind `which`: a (and b for the two-component ones). */
static void arrays_of(qf_mca *m, int which, double **a, double **b)
{
    *b = NULL;
    switch (which) {
    case QF_MCA_POSITIONS:
        *a = m->x, *b = m->y;
        break;
    case QF_MCA_VELOCITIES:
        *a = m->vx, *b = m->vy;
        break;
    case QF_MCA_ANGLES:
        *a = m->angle;
        break;
    default:
        *a = m->omega;
        break;
    }
}

static const char *rigid_name(const qf_mca *m, size_t k)
{
    return m->kind[k] == MCA_TOP ? "the driven top row" : "the fixed base row";
}

/* Entry e (automaton e / width) of the values against what the domain can take. */
static qf_status check_entry(qf_mca *m, int which, const double *values, size_t e,
                             const double *now)
{
    const settable *s = &settables[which];
    size_t k = e / s->width;
    double v = values[e];
    if (!isfinite(v))
        return qf_handle_fail(&m->core, QF_ERR_OUT_OF_RANGE, WHAT ": %s[%zu] = %g: must be finite",
                              s->name, e, v);
    if (m->kind[k] != MCA_FREE && v != now[e % s->width])
        return qf_handle_fail(&m->core, QF_ERR_INVALID_ARGUMENT,
                              WHAT ": %s[%zu] = %.17g %s: automaton %zu belongs to %s, which "
                              "is no degree of freedom; it must keep its %.17g %s",
                              s->name, e, v, s->unit, k, rigid_name(m, k),
                              now[e % s->width], s->unit);
    if (m->kind[k] != MCA_FREE)
        return QF_OK;
    /* The bounds of the step's state screen (a step from beyond them would be refused) */
    double dt = m->dt, d = m->coeffs.d;
    if (which == QF_MCA_VELOCITIES && !(fabs(v) <= 0.5 * d / dt))
        return qf_handle_fail(&m->core, QF_ERR_OUT_OF_RANGE,
                              WHAT ": velocities[%zu] = %g m/s: beyond d/(2 dt) = %g m/s, the "
                              "speed that crosses half a diameter in a step",
                              e, v, 0.5 * d / dt);
    if (which == QF_MCA_OMEGAS && !(fabs(v) <= 1.0 / dt))
        return qf_handle_fail(&m->core, QF_ERR_OUT_OF_RANGE,
                              WHAT ": omegas[%zu] = %g rad/s: beyond 1/dt = %g rad/s, a turn "
                              "of a radian in a step",
                              e, v, 1.0 / dt);
    if (which == QF_MCA_POSITIONS && e % 2 == 1 && m->coeffs.friction) {
        double ylo, yhi;
        qf_mca_lost_bounds(m, &ylo, &yhi);
        if (!(v >= ylo && v <= yhi))
            return qf_handle_fail(&m->core, QF_ERR_OUT_OF_RANGE,
                                  WHAT ": positions[%zu] = %g m: y of automaton %zu outside "
                                  "[%g, %g] m, two diameters beyond the base and the top",
                                  e, v, k, ylo, yhi);
    }
    if ((which == QF_MCA_ANGLES || which == QF_MCA_OMEGAS) && !m->coeffs.rotation && v != 0.0)
        return qf_handle_fail(&m->core, QF_ERR_INVALID_ARGUMENT,
                              WHAT ": %s[%zu] = %g %s: the domain has rotation = 0, in which "
                              "the automata do not turn (0 only)",
                              s->name, e, v, s->unit);
    return QF_OK;
}

/* The linked pairs at the positions xy (x0, y0, x1, y1, ...): none strained beyond the
 * step's blow-up limit. */
static qf_status check_strains(qf_mca *m, const double *xy)
{
    const mca_bonds *bd = &m->bond;
    for (size_t b = 0; b < m->nbonds; b++) {
        if (bd->unlinked && bd->unlinked[b] != 0.0)
            continue;
        size_t i = (size_t)bd->i[b], j = (size_t)bd->j[b];
        double dx = qf_mca_min_image(xy[2 * j] - xy[2 * i], m->scalars.lx);
        double dy = xy[2 * j + 1] - xy[2 * i + 1];
        if (m->coeffs.periodic_y)
            dy = qf_mca_min_image(dy, m->scalars.ly);
        double eps = (sqrt(dx * dx + dy * dy) - bd->r0[b]) / bd->r0[b];
        if (!(fabs(eps) <= QF_MCA_BLOWUP_STRAIN))
            return qf_handle_fail(&m->core, QF_ERR_OUT_OF_RANGE,
                                  WHAT ": positions strain the linked pair %zu (automata %zu "
                                  "and %zu) by %g, beyond %g",
                                  b, i, j, eps, QF_MCA_BLOWUP_STRAIN);
    }
    return QF_OK;
}

/* Every check on the values, before anything changes. */
static qf_status check(qf_mca *m, int which, const double *values, size_t count)
{
    if (which < QF_MCA_POSITIONS || which > QF_MCA_OMEGAS)
        return qf_handle_fail(&m->core, QF_ERR_INVALID_ARGUMENT,
                              WHAT ": array %d cannot be set (positions %d, velocities %d, "
                              "angles %d and omegas %d can)",
                              which, QF_MCA_POSITIONS, QF_MCA_VELOCITIES, QF_MCA_ANGLES,
                              QF_MCA_OMEGAS);
    const settable *s = &settables[which];
    if (count != s->width * m->n)
        return qf_handle_fail(&m->core, QF_ERR_INVALID_ARGUMENT,
                              WHAT ": %zu %s for a domain of %zu automata (%zu each: %zu)",
                              count, s->name, m->n, s->width, s->width * m->n);
    double *a, *b;
    arrays_of(m, which, &a, &b);
    for (size_t e = 0; e < count; e++) {
        size_t k = e / s->width;
        double now[2] = {a[k], b ? b[k] : 0.0};
        qf_status status = check_entry(m, which, values, e, now);
        if (status != QF_OK)
            return status;
    }
    return which == QF_MCA_POSITIONS ? check_strains(m, values) : QF_OK;
}

/* 1 when the values are those the domain holds, bit for bit. */
static int holds(qf_mca *m, int which, const double *values)
{
    double *a, *b;
    arrays_of(m, which, &a, &b);
    size_t width = b ? 2 : 1;
    for (size_t e = 0; e < width * m->n; e++) {
        double now = b && e % 2 ? b[e / 2] : a[e / width];
        if (memcmp(&now, &values[e], sizeof now) != 0)
            return 0;
    }
    return 1;
}

static void put(qf_mca *m, int which, const double *values)
{
    double *a, *b;
    arrays_of(m, which, &a, &b);
    if (b == NULL) {
        memcpy(a, values, m->n * sizeof *a);
        return;
    }
    for (size_t k = 0; k < m->n; k++) {
        a[k] = values[2 * k];
        b[k] = values[2 * k + 1];
    }
}

qf_status qf_mca_set_array(qf_mca *m, int which, const double *values, size_t count)
{
    if (m == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status status = qf_handle_idle(&m->core, WHAT);
    if (status != QF_OK)
        return status;
    if (values == NULL)
        return qf_handle_fail(&m->core, QF_ERR_NULL_ARGUMENT, WHAT ": values is NULL");
    status = check(m, which, values, count);
    if (status != QF_OK)
        return status;
    /* The values the domain holds: its forces are the step's, which one evaluated at the set
     * state could only approximate (the viscous forces are formed from the velocities of the
     * step's closing kick). */
    if (holds(m, which, values))
        return QF_OK;
    double kinetic = qf_mca_kinetic_energy(m), elastic = qf_mca_elastic_energy(m);
    put(m, which, values);
    if (which == QF_MCA_POSITIONS && qf_mca_needs_rebuild(m)) {
        status = qf_mca_rebuild_contacts(m);
        if (status == QF_OK)
            status = qf_mca_size_ring(m);
        if (status != QF_OK)
            return qf_handle_fail(&m->core, status,
                                  WHAT ": out of memory for the contact list (the positions "
                                  "are set, the contacts incomplete: set them again)");
    }
    m->next.valid = 0;
    qf_mca_forces(m);
    if (m->coeffs.friction)
        qf_mca_top_sum_forces(m);
    qf_mca_measure_pairs(m);
    m->stats.contacts = m->contacts.active;
    m->scalars.ledger.start_kinetic += qf_mca_kinetic_energy(m) - kinetic;
    m->scalars.ledger.start_elastic += qf_mca_elastic_energy(m) - elastic;
    return QF_OK;
}
