/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Copies an MCA domain's state out through the public API and wraps it into the cell. */
#include "mca_snapshot_state.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One array of the domain: its length checked against what the state expects. */
static int copy(const qf_mca *mca, int which, const char *what, size_t expected, double **out,
                char *message, size_t size)
{
    size_t count = 0;
    if (qf_mca_copy_array(mca, which, NULL, 0, &count) != QF_OK) {
        snprintf(message, size, "cannot read the %s: %s", what, qf_mca_last_error(mca));
        return 1;
    }
    if (expected != SIZE_MAX && count != expected) {
        snprintf(message, size, "the %s have %zu values, not %zu", what, count, expected);
        return 1;
    }
    *out = malloc((count ? count : 1) * sizeof **out);
    if (*out == NULL) {
        snprintf(message, size, "out of memory for the %s (%zu values)", what, count);
        return 1;
    }
    if (count > 0 && qf_mca_copy_array(mca, which, *out, count, &count) != QF_OK) {
        snprintf(message, size, "cannot read the %s: %s", what, qf_mca_last_error(mca));
        return 1;
    }
    return 0;
}

/* The cell: L_x and L_y of the configuration, stretched by the strains a periodic block was
 * loaded with (qf_mca_apply_strain changes the box, not the configuration). */
static int cell(mca_state *s, const qf_mca *mca, char *message, size_t size)
{
    s->cell[0] = s->cfg.length;
    s->cell[1] = s->cfg.height;
    s->periodic_y = s->cfg.boundary == QF_MCA_BOUNDARY_PERIODIC;
    if (s->periodic_y) {
        qf_mca_load_state load = {.struct_size = sizeof load};
        if (qf_mca_load_state_get(mca, &load) != QF_OK) {
            snprintf(message, size, "cannot read the block's strain: %s", qf_mca_last_error(mca));
            return 1;
        }
        s->cell[0] *= 1 + load.strain_xx;
        s->cell[1] *= 1 + load.strain_yy;
    }
    if (!(s->cell[0] > 0 && isfinite(s->cell[0]) && s->cell[1] > 0 && isfinite(s->cell[1]))) {
        snprintf(message, size, "the cell %g m x %g m is not a positive finite size", s->cell[0],
                 s->cell[1]);
        return 1;
    }
    return 0;
}

static void wrap(mca_state *s)
{
    for (size_t i = 0; i < 2 * s->n; i++) {
        int axis = (int)(i % 2);
        double p = s->position[i];
        long image = 0;
        if (axis == 0 || s->periodic_y) {
            image = (long)floor(p / s->cell[axis]);
            p -= (double)image * s->cell[axis];
            if (p >= s->cell[axis]) /* round-off of a value just below a multiple */
                p -= s->cell[axis], image++;
        }
        s->wrapped[i] = p;
        s->image[i] = image;
    }
}

int mca_state_load(mca_state *s, const qf_mca *mca, char *message, size_t size)
{
    memset(s, 0, sizeof *s);
    qf_mca_config_init(&s->cfg);
    qf_observation obs = {.struct_size = sizeof obs};
    qf_mca_stats stats = {.struct_size = sizeof stats};
    if (qf_mca_get_config(mca, &s->cfg) != QF_OK || qf_mca_observe(mca, &obs) != QF_OK ||
        qf_mca_stats_get(mca, &stats) != QF_OK) {
        snprintf(message, size, "cannot read the domain: %s", qf_mca_last_error(mca));
        return 1;
    }
    s->time = obs.time;
    s->step = stats.steps;
    s->n = (size_t)stats.automata;
    if (s->n == 0) {
        snprintf(message, size, "the domain has no automata: nothing to write");
        return 1;
    }
    int bad = copy(mca, QF_MCA_POSITIONS, "positions", 2 * s->n, &s->position, message, size) ||
              copy(mca, QF_MCA_VELOCITIES, "velocities", 2 * s->n, &s->velocity, message, size) ||
              copy(mca, QF_MCA_ANGLES, "angles", s->n, &s->angle, message, size) ||
              copy(mca, QF_MCA_BODY_IDS, "bodies", s->n, &s->body, message, size) ||
              copy(mca, QF_MCA_ORIGIN_ROWS, "rows of origin", s->n, &s->origin_row, message,
                   size) ||
              copy(mca, QF_MCA_PLASTIC_STRAIN, "plastic strains", s->n, &s->plastic_strain,
                   message, size) ||
              copy(mca, QF_MCA_PAIR_BREAKS, "break counts", s->n, &s->breaks, message, size) ||
              copy(mca, QF_MCA_PAIR_WELDS, "weld counts", s->n, &s->welds, message, size) ||
              copy(mca, QF_MCA_PAIRS, "linked pairs", SIZE_MAX, &s->pair, message, size);
    if (!bad) {
        size_t values = 0;
        qf_mca_copy_array(mca, QF_MCA_PAIRS, NULL, 0, &values);
        s->pairs = values / MCA_PAIR_VALUES;
        s->wrapped = malloc(2 * s->n * sizeof *s->wrapped);
        s->image = malloc(2 * s->n * sizeof *s->image);
        if (s->wrapped == NULL || s->image == NULL) {
            snprintf(message, size, "out of memory for %zu automata", s->n);
            bad = 1;
        }
    }
    for (size_t k = 0; !bad && k < s->pairs; k++)
        for (int end = 0; end < 2; end++) {
            double v = s->pair[MCA_PAIR_VALUES * k + (size_t)end];
            if (!(v >= 0 && v < (double)s->n && v == floor(v))) {
                snprintf(message, size, "linked pair %zu names automaton %g of %zu", k, v, s->n);
                bad = 1;
                break;
            }
        }
    bad = bad || cell(s, mca, message, size);
    /* a position the cell cannot wrap (not finite, or so far out that its image is no
     * integer a long holds and its wrapped value has no digits left) is no snapshot */
    for (size_t i = 0; !bad && i < 2 * s->n; i++)
        if (!(fabs(s->position[i] / s->cell[i % 2]) < 1e15)) {
            snprintf(message, size,
                     "automaton %zu is at %s = %g m: not finite, or beyond 1e15 cell lengths",
                     i / 2, i % 2 ? "y" : "x", s->position[i]);
            bad = 1;
        }
    if (bad) {
        mca_state_free(s);
        return 1;
    }
    wrap(s);
    return 0;
}

void mca_state_free(mca_state *s)
{
    double **arrays[] = {&s->position, &s->velocity, &s->angle, &s->body, &s->origin_row,
                         &s->plastic_strain, &s->breaks, &s->welds, &s->pair, &s->wrapped};
    for (size_t k = 0; k < sizeof arrays / sizeof *arrays; k++) {
        free(*arrays[k]);
        *arrays[k] = NULL;
    }
    free(s->image);
    s->image = NULL;
    s->n = s->pairs = 0;
}

int mca_state_pair_is_direct(const mca_state *s, size_t k)
{
    size_t i = (size_t)s->pair[MCA_PAIR_VALUES * k], j = (size_t)s->pair[MCA_PAIR_VALUES * k + 1];
    for (int axis = 0; axis < 2; axis++)
        if (fabs(s->wrapped[2 * j + axis] - s->wrapped[2 * i + axis]) > 0.5 * s->cell[axis])
            return 0;
    return 1;
}

const char *mca_body_name(double body)
{
    static const char *const names[] = {"top", "upper", "lower", "base"};
    return body >= 0 && body < 4 && body == floor(body) ? names[(int)body] : "unknown";
}

/* Copies the state and writes it to `f`, or with `f` NULL to the path `name`. */
static int emit(const qf_mca *mca, mca_state_writer writer, FILE *f, const char *name,
                char *message, size_t size)
{
    mca_state s;
    if (mca_state_load(&s, mca, message, size) != 0)
        return 1;
    mca_out out;
    int bad = 0;
    if (f != NULL)
        mca_out_attach(&out, f, name);
    else
        bad = mca_out_open(&out, name, message, size);
    if (!bad) {
        writer(&out, &s);
        bad = mca_out_finish(&out, message, size);
    }
    mca_state_free(&s);
    return bad;
}

int mca_state_write(const qf_mca *mca, mca_state_writer writer, FILE *f, const char *name,
                    char *message, size_t size)
{
    if (f == NULL) {
        snprintf(message, size, "no stream to write the snapshot to");
        return 1;
    }
    return emit(mca, writer, f, name, message, size);
}

int mca_state_save(const qf_mca *mca, mca_state_writer writer, const char *path,
                   char *message, size_t size)
{
    return emit(mca, writer, NULL, path, message, size);
}
