/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Time-averaged profiles across the friction layer (mca_profile.c, docs/mca-readouts.md):
 * samples of the automata, taken during a window, are averaged over x and over the samples in
 * bins one row high. Plain arrays in: the accumulator knows nothing of the pair store, so the
 * break and weld counters are an input like the positions.
 */
#ifndef QF_MCA_PROFILE_H
#define QF_MCA_PROFILE_H

#include <stddef.h>
#include <stdint.h>

#include "quasifluid/qf_common.h"

/* Largest body id (the domain's are 0 .. 3). */
#define MCA_PROFILE_MAX_BODY 255

/* What is averaged where. Bin b holds the automata whose current y lies within half a pitch
 * of origin + b pitch; below the first bin counts in the first, above the last in the last
 * (as the domain's instantaneous velocity profile). */
typedef struct mca_profile_layout {
    size_t n;              /* automata */
    size_t bins;           /* bins one row high */
    double origin, pitch;  /* centre of bin 0 and bin height, m */
    double mass, inertia;  /* of one automaton, kg and kg m^2 (the kinetic energy) */
    const double *y0;      /* initial heights, m (the majority body of a bin at t = 0, the
                            * vertical displacement) */
    const int32_t *body;   /* body of origin of each automaton, 0 .. MCA_PROFILE_MAX_BODY */
    const int32_t *row;    /* initial row of each automaton, 0 .. rows - 1 */
    size_t rows;           /* initial rows */
} mca_profile_layout;

/* One sample of the automata. */
typedef struct mca_profile_sample {
    double time;                    /* s, increasing from sample to sample */
    const double *y, *vx, *vy;      /* current heights (m) and velocities (m/s) */
    const double *omega;            /* angular velocities, rad/s; NULL: no rotation */
    const double *plastic_strain;   /* equivalent plastic strain; NULL: elastic (0) */
    const uint64_t *breaks, *welds; /* cumulative count of the pair breaks and welds each
                                     * automaton took part in; NULL: no switching (then in
                                     * every sample of the window) */
} mca_profile_sample;

/* The readouts (qf_mca_profile_get). Per bin unless said; NaN where nothing was counted. */
typedef enum mca_profile_readout {
    MCA_PROFILE_VELOCITY = 0,    /* mean vx of the automata in the bin, m/s */
    MCA_PROFILE_MIXING,          /* share of them whose body of origin differs from the
                                  * majority body of the bin at t = 0, 1 */
    MCA_PROFILE_PLASTIC_STRAIN,  /* mean equivalent plastic strain, 1 */
    MCA_PROFILE_KINETIC_ENERGY,  /* mean kinetic energy m(vx^2 + vy^2)/2 + J omega^2/2 of one
                                  * automaton (mean flow included), J */
    MCA_PROFILE_BREAK_RATE,      /* pair breaks per second in the bin: each event counts half
                                  * in the bin of each of its two automata, so the bins sum to
                                  * the domain's rate */
    MCA_PROFILE_WELD_RATE,       /* pair welds per second, likewise */
    MCA_PROFILE_OCCUPANCY,       /* mean number of automata in the bin */
    MCA_PROFILE_ROW_DISPLACEMENT, /* per initial row (rows values): mean square vertical
                                   * displacement <(y - y0)^2>, m^2 */
    MCA_PROFILE_READOUTS
} mca_profile_readout;

/* The accumulator of a window. */
typedef struct mca_profile {
    mca_profile_layout layout;
    int32_t *majority;    /* body with most automata in the bin at t = 0; -1: empty bin */
    double *sums;         /* per bin: automata, vx, foreign, eps_p, kinetic, breaks, welds;
                           * then per row: (y - y0)^2 */
    uint64_t *last;       /* the break and weld counters of the previous sample (2n) */
    size_t samples;
    double first_time, last_time;
    int switching;        /* counters given (set by the first sample) */
    int continued;        /* the window follows another (qf_mca_profile_continue): its
                           * baseline is that window's last sample */
} mca_profile;

/* Starts a window over `layout` (its arrays are read here and at every sample; they must
 * outlive the window). QF_ERR_INVALID_ARGUMENT names a bad field. */
qf_status qf_mca_profile_init(mca_profile *p, const mca_profile_layout *layout, char *msg,
                              size_t msg_size);
void qf_mca_profile_free(mca_profile *p);
/* Adds a sample. Refused, adding nothing: a non-finite height (naming the automaton), a time
 * not after the previous sample's, counters given in some samples and not others, a counter
 * that decreased. The first sample's counters are the window's baseline. */
qf_status qf_mca_profile_add(mca_profile *p, const mca_profile_sample *s, char *msg,
                             size_t msg_size);
/* Makes the empty window `p` the continuation of `prev` (same layout): its first sample then
 * counts the events and the time since prev's last sample, so that windows laid end to end
 * and merged (qf_mca_profile_merge) give the rates of one window over their whole span. */
void qf_mca_profile_continue(mca_profile *p, const mca_profile *prev);
/* Adds the window `later` (same layout, following `into`: empty, or continued from it) to
 * `into`, which then holds the sums over both; an empty `into` takes later's start. */
void qf_mca_profile_merge(mca_profile *into, const mca_profile *later);
/* Copies a readout into out[0..capacity): `*count` is set to its length (bins or rows); with
 * `out` NULL only that. QF_ERR_BUFFER_TOO_SMALL, QF_ERR_INVALID_ARGUMENT for an unknown
 * readout. Rates need two samples and the counters, else they are NaN. */
qf_status qf_mca_profile_get(const mca_profile *p, int which, double *out, size_t capacity,
                             size_t *count);

#endif
