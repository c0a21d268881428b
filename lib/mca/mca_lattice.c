/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The hexagonal packing of docs/physics-mca.md §2 and §5: rows parallel to x at pitch d*sqrt(3)/2,
 * odd rows shifted by d/2. The scene (mca_scene.c) says which site holds an automaton of which
 * body; the automata are numbered in site order (row by row), so the base comes first and the
 * rigid top last. Without roughness every site is filled and automaton k = row*columns +
 * column: row 0 the fixed base, the last row the rigid top, rows 1 .. rows/2-1 the lower body
 * and the rest the upper body. All nearest neighbours are linked except across the
 * lower/upper interface (those pairs are unlinked contacts) and between two rigid automata
 * (no dynamics).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mca_lattice.h"
#include "mca_neighbours.h"
#include "mca_scene.h"

void qf_mca_free_arrays(qf_mca *m)
{
    double *d[] = {m->x,      m->y,  m->vx, m->vy,   m->angle, m->omega, m->fx,          m->fy,
                   m->torque, m->x0, m->y0, m->xref, m->yref,  m->theta, m->saved.arrays,
                   m->plastic_strain, m->zz_plastic_strain, m->return_scale, m->return_mean,
                   m->pair_breaks, m->pair_welds};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        free(d[i]);
    free(m->ncount);
    free(m->kind);
    free(m->body);
    free(m->row);
    free(m->bond.i);
    free(m->bond.j);
    free(m->bond.r0);
    free(m->bond.th0);
    free(m->bond.state);
    free(m->bond.backup);
    free(m->bond.backup_i);
    free(m->bond.backup_j);
    free(m->bond.backup_r0);
    free(m->bond.backup_th0);
    /* One block with ring_fy, ring_torque, ring_eps, ring_ut and ring_r (qf_mca_size_ring). */
    free(m->bond.ring_fx);
    free(m->bond.inc);
    free(m->bond.ring_inc);
    free(m->bond.nlinks);
    free(m->bond.start);
    free(m->contacts.list);
    free(m->contacts.start);
    free(m->contacts.inc);
    free(m->contacts.backup);
    free(m->contacts.history);
    free(m->contacts.history_backup);
    free(m->cells.head);
    free(m->cells.next);
}

static double *dalloc(size_t n, int *ok)
{
    double *p = calloc(n ? n : 1, sizeof *p);
    *ok = *ok && p != NULL;
    return p;
}

static int linkable(const qf_mca *m, size_t i, size_t j)
{
    if (m->kind[i] != MCA_FREE && m->kind[j] != MCA_FREE)
        return 0;
    int bi = m->body[i], bj = m->body[j];
    return !((bi == QF_MCA_BODY_LOWER && bj == QF_MCA_BODY_UPPER) ||
             (bi == QF_MCA_BODY_UPPER && bj == QF_MCA_BODY_LOWER));
}

static void add_bond(qf_mca *m, size_t i, size_t j)
{
    mca_bonds *bd = &m->bond;
    size_t b = m->nbonds;
    bd->i[b] = (int32_t)i;
    bd->j[b] = (int32_t)j;
    bd->r0[b] = m->coeffs.d;
    bd->r[b] = m->coeffs.d;
    bd->th0[b] = 0.0;
    bd->phi[b] = bd->ut[b] = bd->eps[b] = 0.0;
    /* The reference normal of the packing: the first evaluation measures phi from it. */
    double dx = qf_mca_min_image(m->x[j] - m->x[i], m->scalars.lx), dy = m->y[j] - m->y[i];
    if (m->coeffs.periodic_y)
        dy = qf_mca_min_image(dy, m->scalars.ly);
    double r = sqrt(dx * dx + dy * dy);
    bd->nx[b] = dx / r;
    bd->ny[b] = dy / r;
    m->nbonds++;
}

qf_status qf_mca_build(qf_mca *m)
{
    size_t nc = (size_t)m->cfg.columns, nr = (size_t)m->cfg.rows;
    mca_sites sites; /* the config was checked (qf_mca_scene_check): only memory can fail */
    qf_status scene = qf_mca_scene_sites(&m->cfg, &sites, NULL, 0);
    if (scene != QF_OK)
        return scene;
    size_t n = sites.kept;
    m->n = n;
    int ok = 1;
    m->x = dalloc(n, &ok);
    m->y = dalloc(n, &ok);
    m->vx = dalloc(n, &ok);
    m->vy = dalloc(n, &ok);
    m->angle = dalloc(n, &ok);
    m->omega = dalloc(n, &ok);
    m->fx = dalloc(n, &ok);
    m->fy = dalloc(n, &ok);
    m->torque = dalloc(n, &ok);
    m->x0 = dalloc(n, &ok);
    m->y0 = dalloc(n, &ok);
    m->xref = dalloc(n, &ok);
    m->yref = dalloc(n, &ok);
    m->theta = dalloc(n, &ok);
    int plastic = m->coeffs.plastic != 0, switching = m->coeffs.switching != 0;
    m->saved.arrays = dalloc((MCA_BACKUP_ARRAYS + (size_t)plastic * MCA_BACKUP_PLASTIC_ARRAYS +
                              (size_t)switching * MCA_BACKUP_SWITCH_ARRAYS) *
                                 n,
                             &ok);
    if (switching) {
        m->pair_breaks = dalloc(n, &ok);
        m->pair_welds = dalloc(n, &ok);
    }
    if (plastic) {
        m->plastic_strain = dalloc(n, &ok);
        m->zz_plastic_strain = dalloc(n, &ok);
        m->return_scale = dalloc(n, &ok);
        m->return_mean = dalloc(n, &ok);
    }
    m->ncount = calloc(n, sizeof *m->ncount);
    m->kind = calloc(n, 1);
    m->body = calloc(n, sizeof *m->body);
    m->row = calloc(n, sizeof *m->row);
    mca_bonds *bd = &m->bond;
    size_t cap = 3 * n + 1; /* 3 pairs per automaton at most, and the padding pair */
    bd->cap = cap;
    bd->i = malloc(cap * sizeof *bd->i);
    bd->j = malloc(cap * sizeof *bd->j);
    bd->r0 = dalloc(cap, &ok);
    bd->th0 = dalloc(cap, &ok);
    /* Both plasticities offset the pair law; the pairs' own also keep their kappa. */
    int pair_plastic = m->coeffs.pair_plastic != 0, offsets = plastic || pair_plastic;
    bd->fields = MCA_BOND_FIELDS + (size_t)offsets * MCA_BOND_PLASTIC_FIELDS +
                 (size_t)pair_plastic * MCA_BOND_PAIR_PLASTIC_FIELDS +
                 (size_t)switching * MCA_BOND_SWITCH_FIELDS;
    bd->state = dalloc(bd->fields * cap, &ok);
    bd->backup = dalloc(bd->fields * cap, &ok);
    bd->start = malloc((n + 1) * sizeof *bd->start);
    m->contacts.start = calloc(n + 1, sizeof *m->contacts.start);
    /* The automaton of each site (-1: empty). */
    int32_t *at = malloc((sites.count ? sites.count : 1) * sizeof *at);
    if (!ok || !m->ncount || !m->kind || !m->body || !m->row || !bd->i || !bd->j || !bd->start ||
        !m->contacts.start || !at) {
        free(at);
        qf_mca_scene_sites_free(&sites);
        return QF_ERR_OUT_OF_MEMORY;
    }
    double **view[MCA_BOND_FIELDS] = {&bd->phi, &bd->ut, &bd->nx, &bd->ny, &bd->r, &bd->eps};
    for (size_t f = 0; f < MCA_BOND_FIELDS; f++)
        *view[f] = bd->state + f * cap;
    if (offsets) {
        bd->eps_p = bd->state + MCA_BOND_FIELDS * cap;
        bd->u_p = bd->eps_p + cap;
    }
    if (pair_plastic)
        bd->kappa = bd->u_p + cap;
    if (switching) /* all linked (0), the padding pair too */
        bd->unlinked = bd->state + (bd->fields - MCA_BOND_SWITCH_FIELDS) * cap;
    double d = m->coeffs.d, pitch = d * sqrt(3.0) / 2.0;
    for (size_t r = 0, k = 0; r < nr; r++) {
        for (size_t c = 0; c < nc; c++) {
            int32_t body = sites.body[r * nc + c];
            at[r * nc + c] = body < 0 ? -1 : (int32_t)k;
            if (body < 0)
                continue;
            m->x[k] = m->x0[k] = ((double)c + 0.5 * (double)(r % 2)) * d;
            m->y[k] = m->y0[k] = (double)r * pitch;
            m->row[k] = (int32_t)r;
            m->body[k] = body;
            m->kind[k] = body == QF_MCA_BODY_BASE  ? MCA_FIXED
                         : body == QF_MCA_BODY_TOP ? MCA_TOP
                                                   : MCA_FREE;
            k++;
        }
    }
    qf_mca_scene_sites_free(&sites);
    m->scalars.lx = m->coeffs.lx;
    m->scalars.ly = m->coeffs.ly;
    m->nbonds = 0;
    for (size_t r = 0; r < nr; r++) {
        for (size_t c = 0; c < nc; c++) {
            if (at[r * nc + c] < 0)
                continue;
            size_t i = (size_t)at[r * nc + c];
            /* Neighbours ahead of site i: same row c+1; the row above at the two columns that
             * straddle x_i (c-1, c for even rows; c, c+1 for odd rows). Each pair once. */
            size_t nb[3];
            size_t cnt = 0;
            nb[cnt++] = r * nc + (c + 1) % nc;
            if (r + 1 < nr || m->coeffs.periodic_y) {
                size_t ru = (r + 1) % nr;
                size_t ca = r % 2 == 0 ? (c + nc - 1) % nc : c;
                size_t cb = r % 2 == 0 ? c : (c + 1) % nc;
                nb[cnt++] = ru * nc + ca;
                nb[cnt++] = ru * nc + cb;
            }
            for (size_t q = 0; q < cnt; q++)
                if (at[nb[q]] >= 0 && linkable(m, i, (size_t)at[nb[q]]))
                    add_bond(m, i, (size_t)at[nb[q]]);
        }
    }
    free(at);
    m->scalars.lx = m->coeffs.lx;
    m->scalars.ly = m->coeffs.ly;
    m->ntop = m->coeffs.friction ? nc : 0;
    m->top_mass = m->cfg.top_mass_factor * (double)nc * m->coeffs.m;
    /* The free automata form one index range (all rows but the rigid ones at the ends):
     * the integrator's loops then run without a test per automaton. */
    size_t lo = 0, hi = n;
    while (lo < n && m->kind[lo] != MCA_FREE)
        lo++;
    while (hi > lo && m->kind[hi - 1] != MCA_FREE)
        hi--;
    m->free_lo = lo;
    m->free_hi = hi;
    m->free_range = 1;
    for (size_t k = lo; k < hi; k++)
        m->free_range &= m->kind[k] == MCA_FREE;
    qf_status status = qf_mca_index_bonds(m);
    return status != QF_OK ? status : qf_mca_rebuild_contacts(m);
}

qf_status qf_mca_index_bonds(qf_mca *m)
{
    mca_bonds *bd = &m->bond;
    size_t n = m->n, pad = m->nbonds;
    qf_status status = qf_mca_bonds_will_change(m);
    if (status != QF_OK)
        return status;
    if (!bd->inc) { /* sized by n: allocated once, so that a rollback cannot fail */
        bd->inc = malloc((n ? n : 1) * QF_MCA_MAX_BONDS * sizeof *bd->inc);
        bd->ring_inc = malloc((n ? n : 1) * QF_MCA_MAX_BONDS * sizeof *bd->ring_inc);
        bd->nlinks = malloc((n ? n : 1) * sizeof *bd->nlinks);
        if (!bd->inc || !bd->ring_inc || !bd->nlinks)
            return QF_ERR_OUT_OF_MEMORY;
    }
    memset(bd->nlinks, 0, n * sizeof *bd->nlinks);
    for (size_t k = 0; k < n * QF_MCA_MAX_BONDS; k++)
        bd->inc[k] = (int32_t)(2 * pad);
    /* Filling in increasing pair index keeps each automaton's slots in that order. */
    size_t reach = 0, k = 0;
    for (size_t b = 0; b < m->nbonds; b++) {
        size_t i = (size_t)bd->i[b], j = (size_t)bd->j[b];
        if (b > 0 && i < (size_t)bd->i[b - 1])
            return QF_ERR_INVALID_ARGUMENT; /* the sweep walks the pairs in i order */
        if (bd->nlinks[i] >= QF_MCA_MAX_BONDS || bd->nlinks[j] >= QF_MCA_MAX_BONDS)
            return QF_ERR_INVALID_ARGUMENT; /* not a hexagonal packing */
        bd->inc[i * QF_MCA_MAX_BONDS + (size_t)bd->nlinks[i]++] = (int32_t)(2 * b);
        bd->inc[j * QF_MCA_MAX_BONDS + (size_t)bd->nlinks[j]++] = (int32_t)(2 * b + 1);
        size_t dist = i > j ? i - j : j - i;
        reach = dist > reach ? dist : reach;
        while (k <= i)
            bd->start[k++] = (int32_t)b;
    }
    while (k <= n)
        bd->start[k++] = (int32_t)m->nbonds;
    m->bond_reach = reach;
    m->reach = reach > m->reach ? reach : m->reach;
    /* The padding pair: contributes +0 strain (the gather masks its force). */
    bd->eps[pad] = 0.0;
    return QF_OK;
}

qf_status qf_mca_bond_copy(qf_mca *m, size_t to, size_t from)
{
    mca_bonds *bd = &m->bond;
    qf_status status = qf_mca_bonds_will_change(m);
    if (status != QF_OK)
        return status;
    bd->i[to] = bd->i[from];
    bd->j[to] = bd->j[from];
    bd->r0[to] = bd->r0[from];
    bd->th0[to] = bd->th0[from];
    for (size_t f = 0; f < bd->fields; f++)
        bd->state[f * bd->cap + to] = bd->state[f * bd->cap + from];
    return QF_OK;
}

void qf_mca_bonds_save(qf_mca *m)
{
    mca_bonds *bd = &m->bond;
    memcpy(bd->backup, bd->state, bd->fields * bd->cap * sizeof *bd->state);
    bd->backup_count = m->nbonds;
    bd->saved = 1;
    bd->list_saved = 0;
}

qf_status qf_mca_bonds_will_change(qf_mca *m)
{
    mca_bonds *bd = &m->bond;
    if (!bd->saved || bd->list_saved) /* nothing to roll back to, or the list is held */
        return QF_OK;
    if (!bd->backup_i) { /* the first edit: the arrays of the saved list */
        bd->backup_i = malloc(bd->cap * sizeof *bd->backup_i);
        bd->backup_j = malloc(bd->cap * sizeof *bd->backup_j);
        bd->backup_r0 = malloc(bd->cap * sizeof *bd->backup_r0);
        bd->backup_th0 = malloc(bd->cap * sizeof *bd->backup_th0);
        if (!bd->backup_i || !bd->backup_j || !bd->backup_r0 || !bd->backup_th0)
            return QF_ERR_OUT_OF_MEMORY;
    }
    /* The entries [0, backup_count) are as at the save: only qf_mca_bond_copy writes them,
     * and it calls this first. */
    size_t count = bd->backup_count;
    memcpy(bd->backup_i, bd->i, count * sizeof *bd->i);
    memcpy(bd->backup_j, bd->j, count * sizeof *bd->j);
    memcpy(bd->backup_r0, bd->r0, count * sizeof *bd->r0);
    memcpy(bd->backup_th0, bd->th0, count * sizeof *bd->th0);
    bd->list_saved = 1;
    return QF_OK;
}

void qf_mca_bonds_restore(qf_mca *m)
{
    mca_bonds *bd = &m->bond;
    if (bd->list_saved) {
        size_t count = bd->backup_count;
        memcpy(bd->i, bd->backup_i, count * sizeof *bd->i);
        memcpy(bd->j, bd->backup_j, count * sizeof *bd->j);
        memcpy(bd->r0, bd->backup_r0, count * sizeof *bd->r0);
        memcpy(bd->th0, bd->backup_th0, count * sizeof *bd->th0);
        m->nbonds = count;
        qf_mca_index_bonds(m); /* cannot fail: a list it has indexed, its arrays in place */
        bd->list_saved = 0;
    }
    memcpy(bd->state, bd->backup, bd->fields * bd->cap * sizeof *bd->state);
}
