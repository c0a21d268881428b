/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Trailing time averages without per-step cost: every average the chain reports is a
 * difference of cumulative quantities (positions integrate velocities; tau_int integrates the
 * top stress) between now and a snapshot. Snapshots are taken every average_time/16, and the
 * oldest of the 17 kept opens the window, so once warmed up the window spans between
 * average_time and 17/16 of it; before that it starts at t = 0.
 */
#include <stdlib.h>
#include <string.h>

#include "chain_internal.h"

qf_status qf_chain_ring_init(qf_chain *c)
{
    chain_ring *r = &c->ring;
    size_t n1 = c->co.n + 1;
    r->slots = QF_CHAIN_RING_SLOTS + 1;
    r->interval = c->cfg.average_time / QF_CHAIN_RING_SLOTS;
    r->x = malloc(r->slots * n1 * sizeof *r->x);
    r->t = malloc(r->slots * sizeof *r->t);
    r->tau = malloc(r->slots * sizeof *r->tau);
    if (!r->x || !r->t || !r->tau)
        return QF_ERR_OUT_OF_MEMORY;
    qf_chain_ring_reset(c);
    return QF_OK;
}

void qf_chain_ring_free(qf_chain *c)
{
    free(c->ring.x);
    free(c->ring.t);
    free(c->ring.tau);
}

static void push(qf_chain *c)
{
    chain_ring *r = &c->ring;
    size_t n1 = c->co.n + 1;
    memcpy(r->x + r->head * n1, c->x, n1 * sizeof *c->x);
    r->t[r->head] = c->st.time;
    r->tau[r->head] = c->st.tau_int;
    r->head = (r->head + 1) % r->slots;
    if (r->count < r->slots)
        r->count++;
}

void qf_chain_ring_reset(qf_chain *c)
{
    c->ring.count = 0;
    c->ring.head = 0;
    push(c);
}

static size_t newest(const chain_ring *r) { return (r->head + r->slots - 1) % r->slots; }

void qf_chain_ring_update(qf_chain *c)
{
    chain_ring *r = &c->ring;
    if (c->st.time >= r->t[newest(r)] + r->interval)
        push(c);
}

void qf_chain_ring_trim(qf_chain *c)
{
    chain_ring *r = &c->ring;
    while (r->count > 1 && r->t[newest(r)] > c->st.time) {
        r->head = newest(r);
        r->count--;
    }
    if (r->t[newest(r)] > c->st.time)
        qf_chain_ring_reset(c);
}

size_t qf_chain_ring_oldest(const qf_chain *c)
{
    const chain_ring *r = &c->ring;
    return r->count < r->slots ? (r->head + r->slots - r->count) % r->slots : r->head;
}
