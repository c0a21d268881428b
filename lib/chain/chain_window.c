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
    r->undo_x = malloc(r->slots * n1 * sizeof *r->undo_x);
    r->undo_t = malloc(r->slots * sizeof *r->undo_t);
    r->undo_tau = malloc(r->slots * sizeof *r->undo_tau);
    if (!r->x || !r->t || !r->tau || !r->undo_x || !r->undo_t || !r->undo_tau)
        return QF_ERR_OUT_OF_MEMORY;
    qf_chain_ring_reset(c);
    return QF_OK;
}

void qf_chain_ring_free(qf_chain *c)
{
    free(c->ring.x);
    free(c->ring.t);
    free(c->ring.tau);
    free(c->ring.undo_x);
    free(c->ring.undo_t);
    free(c->ring.undo_tau);
}

static void push(qf_chain *c)
{
    chain_ring *r = &c->ring;
    size_t n1 = c->co.n + 1;
    if (r->count == r->slots && r->undo_saved < r->slots) {
        /* about to overwrite the oldest snapshot: keep it for a rollback. Heads advance one
         * slot per push, so the saved slots are consecutive from undo_first. */
        if (r->undo_saved == 0)
            r->undo_first = r->head;
        size_t j = r->undo_saved++;
        memcpy(r->undo_x + j * n1, r->x + r->head * n1, n1 * sizeof *r->x);
        r->undo_t[j] = r->t[r->head];
        r->undo_tau[j] = r->tau[r->head];
    }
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
    c->ring.undo_saved = 0;
    push(c);
    qf_chain_ring_mark(c);
}

void qf_chain_ring_mark(qf_chain *c)
{
    chain_ring *r = &c->ring;
    r->mark_head = r->head;
    r->mark_count = r->count;
    r->undo_saved = 0;
}

void qf_chain_ring_rollback(qf_chain *c)
{
    chain_ring *r = &c->ring;
    size_t n1 = c->co.n + 1;
    for (size_t j = 0; j < r->undo_saved; j++) {
        size_t slot = (r->undo_first + j) % r->slots;
        memcpy(r->x + slot * n1, r->undo_x + j * n1, n1 * sizeof *r->x);
        r->t[slot] = r->undo_t[j];
        r->tau[slot] = r->undo_tau[j];
    }
    /* snapshots pushed into slots that were empty at the mark are dropped by the count */
    r->head = r->mark_head;
    r->count = r->mark_count;
    r->undo_saved = 0;
}

static size_t newest(const chain_ring *r) { return (r->head + r->slots - 1) % r->slots; }

void qf_chain_ring_update(qf_chain *c)
{
    chain_ring *r = &c->ring;
    if (c->st.time >= r->t[newest(r)] + r->interval)
        push(c);
}

size_t qf_chain_ring_oldest(const qf_chain *c)
{
    const chain_ring *r = &c->ring;
    return r->count < r->slots ? (r->head + r->slots - r->count) % r->slots : r->head;
}
