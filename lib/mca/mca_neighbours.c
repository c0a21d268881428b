/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Contact candidates in O(N): cell lists of side >= r0 + skin over the (wrapped) domain,
 * minimum image in the periodic directions. A pair is a candidate when it is within r0 + skin,
 * not a pair of the linked list and not both rigid; the list stays valid until some automaton
 * has moved by more than skin/2 (then no pair can have closed the gap unseen). With pair
 * switching a candidate can weld (mca_switch.h); the candidates that were ever linked keep
 * their history through the rebuilds, merged by their ends, and stay in the list even apart
 * beyond the cut-off.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/hash.h"
#include "mca_kernels.h"
#include "mca_neighbours.h"

double qf_mca_min_image(double d, double l) { return d - l * nearbyint(d / l); }

/* 1 when i and j are the ends of a linked pair (from i's incidence list). */
static int linked(const qf_mca *m, size_t i, size_t j)
{
    const mca_bonds *bd = &m->bond;
    const int32_t *s = bd->inc + i * QF_MCA_MAX_BONDS;
    for (int k = 0; k < bd->nlinks[i]; k++) {
        size_t b = (size_t)s[k] >> 1;
        if ((size_t)(s[k] & 1 ? bd->i[b] : bd->j[b]) == j)
            return 1;
    }
    return 0;
}

qf_status qf_mca_reserve_contacts(qf_mca *m, size_t cap)
{
    mca_contacts *c = &m->contacts;
    int with_history = m->coeffs.switching != 0;
    if (cap < c->cap)
        cap = c->cap;
    if (cap == c->cap && (!with_history || c->history || cap == 0))
        return QF_OK;
    mca_contact *list = realloc(c->list, cap * sizeof *list);
    if (list)
        c->list = list;
    mca_contact *backup = realloc(c->backup, cap * sizeof *backup);
    if (backup)
        c->backup = backup;
    if (!list || !backup)
        return QF_ERR_OUT_OF_MEMORY;
    if (with_history) {
        mca_pair_history *h = realloc(c->history, cap * sizeof *h);
        if (h)
            c->history = h;
        mca_pair_history *hb = realloc(c->history_backup, cap * sizeof *hb);
        if (hb)
            c->history_backup = hb;
        if (!h || !hb)
            return QF_ERR_OUT_OF_MEMORY;
    }
    c->cap = cap;
    return QF_OK;
}

/* A new candidate between i and j at the end of the list (no history); NULL out of memory. */
static mca_contact *push_contact(qf_mca *m, size_t i, size_t j)
{
    mca_contacts *c = &m->contacts;
    if (c->count == c->cap && qf_mca_reserve_contacts(m, c->cap ? 2 * c->cap : 64) != QF_OK)
        return NULL;
    if (c->history)
        memset(&c->history[c->count], 0, sizeof *c->history);
    mca_contact *p = &c->list[c->count++];
    memset(p, 0, sizeof *p);
    p->i = (int32_t)i;
    p->j = (int32_t)j;
    p->r0 = m->coeffs.d;
    return p;
}

void qf_mca_save_contacts(qf_mca *m)
{
    mca_contacts *c = &m->contacts;
    if (c->count)
        memcpy(c->backup, c->list, c->count * sizeof *c->list);
    if (c->count && c->history)
        memcpy(c->history_backup, c->history, c->count * sizeof *c->history);
    c->backup_count = c->count;
}

void qf_mca_restore_contacts(qf_mca *m)
{
    mca_contacts *c = &m->contacts;
    if (c->backup_count)
        memcpy(c->list, c->backup, c->backup_count * sizeof *c->list);
    if (c->backup_count && c->history)
        memcpy(c->history, c->history_backup, c->backup_count * sizeof *c->history);
    c->count = c->backup_count;
}

/* A candidate that was ever linked, kept over a rebuild of the list: its ends, the geometry
 * its next rotation step starts from, its history, and whether the new list has it. */
typedef struct carried_pair {
    int32_t i, j;
    double r0, nx, ny;
    mca_pair_history history;
    int found;
} carried_pair;

static int by_ends(const void *a, const void *b)
{
    const carried_pair *p = a, *q = b;
    if (p->i != q->i)
        return p->i < q->i ? -1 : 1;
    return (p->j > q->j) - (p->j < q->j);
}

/* The candidates of the list that were ever linked, in increasing (i, j); *count of them
 * (NULL with none, or out of memory: *count then SIZE_MAX). */
static carried_pair *carry_history(const qf_mca *m, size_t *count)
{
    const mca_contacts *c = &m->contacts;
    size_t kept = 0;
    for (size_t k = 0; c->history && k < c->count; k++)
        kept += c->history[k].ever_linked;
    *count = kept;
    if (!kept)
        return NULL;
    carried_pair *carried = malloc(kept * sizeof *carried);
    if (!carried) {
        *count = SIZE_MAX;
        return NULL;
    }
    for (size_t k = 0, at = 0; k < c->count; k++) {
        if (!c->history[k].ever_linked)
            continue;
        const mca_contact *p = &c->list[k];
        carried[at++] = (carried_pair){.i = p->i, .j = p->j, .r0 = p->r0, .nx = p->nx,
                                       .ny = p->ny, .history = c->history[k]};
    }
    qsort(carried, kept, sizeof *carried, by_ends);
    return carried;
}

static void give_history(mca_contacts *c, size_t k, carried_pair *from)
{
    c->list[k].r0 = from->r0;
    c->list[k].nx = from->nx;
    c->list[k].ny = from->ny;
    c->history[k] = from->history;
    from->found = 1;
}

/* The carried pairs' histories into the new list: to the candidates with their ends, and the
 * pairs the search no longer found (apart beyond the cut-off) appended in (i, j) order. */
static qf_status merge_history(qf_mca *m, carried_pair *carried, size_t kept)
{
    mca_contacts *c = &m->contacts;
    for (size_t k = 0; k < c->count; k++) {
        carried_pair key = {.i = c->list[k].i, .j = c->list[k].j};
        carried_pair *from = bsearch(&key, carried, kept, sizeof *carried, by_ends);
        if (from)
            give_history(c, k, from);
    }
    for (size_t q = 0; q < kept; q++) {
        if (carried[q].found)
            continue;
        if (!push_contact(m, (size_t)carried[q].i, (size_t)carried[q].j))
            return QF_ERR_OUT_OF_MEMORY;
        give_history(c, c->count - 1, &carried[q]);
    }
    return QF_OK;
}

/* The contacts of each automaton in list order (the incidence lists of the sweep) and the
 * reach of all pairs. */
qf_status qf_mca_index_contacts(qf_mca *m)
{
    size_t n = m->n;
    if (2 * m->contacts.count > m->contacts.inc_cap) {
        size_t cap = 2 * m->contacts.cap;
        int32_t *c = realloc(m->contacts.inc, cap * sizeof *c);
        if (!c)
            return QF_ERR_OUT_OF_MEMORY;
        m->contacts.inc = c;
        m->contacts.inc_cap = cap;
    }
    memset(m->contacts.start, 0, (n + 1) * sizeof *m->contacts.start);
    size_t reach = m->bond_reach;
    for (size_t c = 0; c < m->contacts.count; c++) {
        size_t i = (size_t)m->contacts.list[c].i, j = (size_t)m->contacts.list[c].j;
        m->contacts.start[i + 1]++;
        m->contacts.start[j + 1]++;
        size_t dist = i > j ? i - j : j - i;
        reach = dist > reach ? dist : reach;
    }
    for (size_t k = 0; k < n; k++)
        m->contacts.start[k + 1] += m->contacts.start[k];
    /* Filled in list order with cstart[k] as the cursor of list k, which leaves it at the
     * start of list k + 1: shifted back by one afterwards. */
    for (size_t c = 0; c < m->contacts.count; c++) {
        m->contacts.inc[m->contacts.start[m->contacts.list[c].i]++] = (int32_t)(2 * c);
        m->contacts.inc[m->contacts.start[m->contacts.list[c].j]++] = (int32_t)(2 * c + 1);
    }
    for (size_t k = n; k > 0; k--)
        m->contacts.start[k] = m->contacts.start[k - 1];
    m->contacts.start[0] = 0;
    m->reach = reach > m->min_reach ? reach : m->min_reach;
    return QF_OK;
}

static double wrap(double v, double l) { return v - l * floor(v / l); }

qf_status qf_mca_rebuild_contacts(qf_mca *m)
{
    const mca_coeffs *coeffs = &m->coeffs;
    double lx = m->scalars.lx, ly = m->scalars.ly, rc = coeffs->rc;
    double ymin = 0, ymax = ly;
    if (!coeffs->periodic_y) {
        ymin = HUGE_VAL;
        ymax = -HUGE_VAL;
        for (size_t i = 0; i < m->n; i++) {
            ymin = fmin(ymin, m->y[i]);
            ymax = fmax(ymax, m->y[i]);
        }
    }
    /* Fewer than 3 cells across a periodic direction would make the stencil see one cell
     * twice; one cell then covers the whole period. */
    size_t ncx = (size_t)floor(lx / rc);
    if (ncx < 3)
        ncx = 1;
    size_t ncy;
    if (coeffs->periodic_y) {
        ncy = (size_t)floor(ly / rc);
        if (ncy < 3)
            ncy = 1;
    } else {
        ncy = (size_t)floor((ymax - ymin) / rc) + 1;
    }
    double wx = lx / (double)ncx, wy = coeffs->periodic_y ? ly / (double)ncy : rc;
    size_t ncell = ncx * ncy;
    if (ncell > m->cells.cap) {
        int32_t *h = realloc(m->cells.head, ncell * sizeof *h);
        if (!h)
            return QF_ERR_OUT_OF_MEMORY;
        m->cells.head = h;
        m->cells.cap = ncell;
    }
    if (!m->cells.next) {
        m->cells.next = malloc(m->n * sizeof *m->cells.next);
        if (!m->cells.next)
            return QF_ERR_OUT_OF_MEMORY;
    }
    for (size_t c = 0; c < ncell; c++)
        m->cells.head[c] = -1;
    /* Insert in decreasing index so that each cell lists its automata in increasing order
     * (a deterministic pair order, independent of history). */
    for (size_t k = m->n; k-- > 0;) {
        size_t cx = (size_t)(wrap(m->x[k], lx) / wx);
        if (cx >= ncx)
            cx = ncx - 1;
        double yy = coeffs->periodic_y ? wrap(m->y[k], ly) : m->y[k] - ymin;
        size_t cy = (size_t)(yy / wy);
        if (cy >= ncy)
            cy = ncy - 1;
        size_t c = cy * ncx + cx;
        m->cells.next[k] = m->cells.head[c];
        m->cells.head[c] = (int32_t)k;
    }
    /* With pair switching the pairs that were ever linked keep their history (the merge by
     * their ends below). */
    size_t kept;
    carried_pair *carried = carry_history(m, &kept);
    if (kept == SIZE_MAX)
        return QF_ERR_OUT_OF_MEMORY;
    m->contacts.count = 0;
    double rc2 = rc * rc;
    qf_status status = QF_OK;
    for (size_t cy = 0; cy < ncy; cy++) {
        for (size_t cx = 0; cx < ncx; cx++) {
            /* Distinct stencil cells around (cx, cy). */
            size_t st[9], ns = 0;
            for (int oy = -1; oy <= 1; oy++) {
                long yy = (long)cy + oy;
                if (coeffs->periodic_y)
                    yy = (yy + (long)ncy) % (long)ncy;
                else if (yy < 0 || yy >= (long)ncy)
                    continue;
                for (int ox = -1; ox <= 1; ox++) {
                    long xx = ((long)cx + ox + (long)ncx) % (long)ncx;
                    size_t c = (size_t)yy * ncx + (size_t)xx;
                    int seen = 0;
                    for (size_t q = 0; q < ns; q++)
                        seen |= st[q] == c;
                    if (!seen)
                        st[ns++] = c;
                }
            }
            for (int32_t i = m->cells.head[cy * ncx + cx]; i >= 0; i = m->cells.next[i]) {
                for (size_t q = 0; q < ns; q++) {
                    for (int32_t j = m->cells.head[st[q]]; j >= 0; j = m->cells.next[j]) {
                        if (j <= i)
                            continue;
                        if (m->kind[i] != MCA_FREE && m->kind[j] != MCA_FREE)
                            continue;
                        double dx = qf_mca_min_image(m->x[j] - m->x[i], lx);
                        double dy = m->y[j] - m->y[i];
                        if (coeffs->periodic_y)
                            dy = qf_mca_min_image(dy, ly);
                        if (dx * dx + dy * dy > rc2 || linked(m, (size_t)i, (size_t)j))
                            continue;
                        if (status == QF_OK && !push_contact(m, (size_t)i, (size_t)j))
                            status = QF_ERR_OUT_OF_MEMORY;
                    }
                }
            }
        }
    }
    if (status == QF_OK && kept)
        status = merge_history(m, carried, kept);
    free(carried);
    if (status == QF_OK)
        status = qf_mca_index_contacts(m);
    if (status != QF_OK)
        return status;
    memcpy(m->xref, m->x, m->n * sizeof *m->x);
    memcpy(m->yref, m->y, m->n * sizeof *m->y);
    m->stats.neighbour_rebuilds++;
    m->stats.candidate_pairs = m->contacts.count;
    return QF_OK;
}

size_t qf_mca_linked_candidates(const qf_mca *m)
{
    size_t linked = 0;
    for (size_t k = 0; m->contacts.history && k < m->contacts.count; k++)
        linked += m->contacts.history[k].linked;
    return linked;
}

uint64_t qf_mca_hash_pair_history(const qf_mca *m, uint64_t hash)
{
    const mca_contacts *c = &m->contacts;
    uint64_t sum = 0; /* a sum of the pairs' own hashes: the same in any order */
    for (size_t k = 0; c->history && k < c->count; k++) {
        const mca_pair_history *h = &c->history[k];
        if (!h->ever_linked)
            continue;
        const mca_contact *p = &c->list[k];
        double values[] = {p->nx, p->ny, h->th0, h->phi, h->ut, h->eps_p, h->u_p, h->kappa};
        uint64_t one = qf_hash_bytes(QF_HASH_INIT, &p->i, sizeof p->i);
        one = qf_hash_bytes(one, &p->j, sizeof p->j);
        one = qf_hash_bytes(one, values, sizeof values);
        one = qf_hash_bytes(one, &h->linked, sizeof h->linked);
        sum += one;
    }
    return qf_hash_bytes(hash, &sum, sizeof sum);
}

/* Branch-free (vectorised) test of the displacements of [lo, hi) since the rebuild. */
QF_MCA_MULTIVERSIONED
static int moved_beyond(size_t lo, size_t hi, const double *restrict x, const double *restrict y,
                        const double *restrict xr, const double *restrict yr, double lim2)
{
    int any = 0;
    for (size_t i = lo; i < hi; i++) {
        double dx = x[i] - xr[i], dy = y[i] - yr[i];
        any |= dx * dx + dy * dy > lim2;
    }
    return any;
}

double qf_mca_skin_limit2(const qf_mca *m)
{
    double lim2 = 0.25 * m->cfg.skin * m->cfg.skin;
    if (m->cfg.skin == 0)
        lim2 = 0.25 * 0.01 * m->coeffs.d * m->coeffs.d;
    return lim2;
}

int qf_mca_moved_beyond(const qf_mca *m, const double *x, const double *y, size_t lo, size_t hi)
{
    return moved_beyond(lo, hi, x, y, m->xref, m->yref, qf_mca_skin_limit2(m));
}

int qf_mca_needs_rebuild(const qf_mca *m) { return qf_mca_moved_beyond(m, m->x, m->y, 0, m->n); }
