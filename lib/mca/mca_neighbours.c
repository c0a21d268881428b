/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Candidate unlinked contacts in O(N): cell lists of side >= r0 + skin over the (wrapped)
 * domain, minimum image in the periodic directions. A pair is a candidate when it is within
 * r0 + skin, not linked and not both rigid; the list stays valid until some automaton has
 * moved by more than skin/2 (then no pair can have closed the gap unseen).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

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

static int push_contact(qf_mca *m, size_t i, size_t j)
{
    if (m->contacts.count == m->contacts.cap) {
        size_t cap = m->contacts.cap ? 2 * m->contacts.cap : 64;
        mca_contact *p = realloc(m->contacts.list, cap * sizeof *p);
        mca_contact *b = realloc(m->contacts.backup, cap * sizeof *b);
        if (p)
            m->contacts.list = p;
        if (b)
            m->contacts.backup = b;
        if (!p || !b)
            return 0;
        m->contacts.cap = cap;
    }
    mca_contact *p = &m->contacts.list[m->contacts.count++];
    memset(p, 0, sizeof *p);
    p->i = (int32_t)i;
    p->j = (int32_t)j;
    p->r0 = m->coeffs.d;
    return 1;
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
    m->contacts.count = 0;
    double rc2 = rc * rc;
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
                        if (!push_contact(m, (size_t)i, (size_t)j))
                            return QF_ERR_OUT_OF_MEMORY;
                    }
                }
            }
        }
    }
    qf_status status = qf_mca_index_contacts(m);
    if (status != QF_OK)
        return status;
    memcpy(m->xref, m->x, m->n * sizeof *m->x);
    memcpy(m->yref, m->y, m->n * sizeof *m->y);
    m->stats.neighbour_rebuilds++;
    m->stats.candidate_pairs = m->contacts.count;
    return QF_OK;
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
