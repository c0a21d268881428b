/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The state of an MCA domain as the snapshot writers and the pictures need it, copied out
 * once through the public API (qf_mca_copy_array, qf_mca_get_config, qf_mca_observe,
 * qf_mca_stats_get): per automaton its position, velocity, angle, body and row of origin,
 * plastic strain and pair break and weld counts; per linked pair its ends and stresses; and
 * the periodic cell. Positions are also given wrapped into the cell, with the number of cell
 * lengths taken off (the periodic image), since the library's positions are unwrapped (a
 * sliding body runs many cell lengths away).
 */
#ifndef QF_CLI_MCA_SNAPSHOT_STATE_H
#define QF_CLI_MCA_SNAPSHOT_STATE_H

#include <stddef.h>
#include <stdint.h>

#include "mca_snapshot_file.h"
#include "quasifluid/qf_mca.h"

/** Values per linked pair in QF_MCA_PAIRS: i, j, sigma_n, tau, u_t. */
#define MCA_PAIR_VALUES 5

typedef struct mca_state {
    qf_mca_config cfg;   /**< the effective configuration */
    double time;         /**< model time, s */
    uint64_t step;       /**< steps taken */
    size_t n;            /**< automata */
    size_t pairs;        /**< linked pairs */
    double *position;    /**< 2n, unwrapped, m */
    double *velocity;    /**< 2n, m/s */
    double *angle;       /**< n, rad */
    double *body;        /**< n, a ::qf_mca_body */
    double *origin_row;  /**< n */
    double *plastic_strain; /**< n, 1 */
    double *breaks;      /**< n, break events of the automaton's pairs */
    double *welds;       /**< n, weld events of the automaton's pairs */
    double *pair;        /**< MCA_PAIR_VALUES per linked pair */
    double *wrapped;     /**< 2n, the position wrapped into the cell, m */
    long *image;         /**< 2n, cell lengths taken off: position = wrapped + image * cell */
    double cell[2];      /**< the periodic cell's lengths in x and y (y: the domain's height
                          *   with the friction boundary, where y is not periodic), m */
    int periodic_y;      /**< 1 for the periodic boundary */
} mca_state;

/** Copies the domain's state into `s`. 0, or 1 with the reason in `message` (s is then empty). */
int mca_state_load(mca_state *s, const qf_mca *mca, char *message, size_t size);
/** Frees what mca_state_load allocated (a zeroed or freed state is fine). */
void mca_state_free(mca_state *s);
/** 1 if linked pair k joins automata on the same side of every periodic seam (wrapped ends
 *  less than half a cell apart), so that a straight line between its wrapped ends is the pair. */
int mca_state_pair_is_direct(const mca_state *s, size_t k);
/** The body's name ("top", "upper", "lower", "base"; "unknown" for any other value). */
const char *mca_body_name(double body);

/** A format: writes the state to the output (its failures are remembered by `out`). */
typedef void (*mca_state_writer)(mca_out *out, const mca_state *s);
/** Copies the domain's state and writes it with `writer` to the caller's stream `f` (named
 *  `name` in messages; NULL refused). 0, or 1 with the reason in `message`. */
int mca_state_write(const qf_mca *mca, mca_state_writer writer, FILE *f, const char *name,
                    char *message, size_t size);
/** The same to the file `path`, complete or not at all (mca_snapshot_file.h). */
int mca_state_save(const qf_mca *mca, mca_state_writer writer, const char *path,
                   char *message, size_t size);

#endif
