/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Statistics of an equally spaced time series of a simulation (series.c): where its transient
 * ends (MSER-5) and the mean of the rest with its error by block averaging (Flyvbjerg-Petersen
 * blocking). Plain arrays in, no handle: any model's readouts use them.
 */
#ifndef QF_CORE_SERIES_H
#define QF_CORE_SERIES_H

#include <stddef.h>

#include "quasifluid/qf_common.h"

/* Batch size of MSER-5 (White, Cobb & Spratt 2000): the rule is applied to means of 5. */
#define QF_SERIES_MSER_BATCH 5
/* Batches a candidate start leaves at least: closer to the end the statistic rests on too few
 * values to mean anything. */
#define QF_SERIES_MSER_KEEP 5
/* Blocks the level of a block-averaged error must hold for the error to count as settled:
 * fewer and the error of the error (1/sqrt(2(blocks - 1)), relative) exceeds 20 %. */
#define QF_SERIES_MIN_BLOCKS 16
/* Levels between the first with uncorrelated blocks and the one whose error is read. */
#define QF_SERIES_READ_AFTER 2

/* The start of the steady part of a series by MSER-5. */
typedef struct qf_series_steady {
    size_t start;  /* first sample of the steady part (a multiple of the batch size) */
    size_t tested; /* candidate starts searched (in batches) */
    int steady;    /* 1: the start lies in the first half of the series; 0: beyond it (the
                    * series has not settled within its first half, the rule's test that the
                    * run is long enough: no steady part is reported) */
} qf_series_steady;

/* MSER-5 on x[0..n): the truncation d (in batches of QF_SERIES_MSER_BATCH, m batches in all,
 * a partial last batch dropped) that minimises the squared standard error of the mean of the
 * batch means z_j after it, sum_{j>=d} (z_j - zbar_d)^2 / (m - d)^2, over the d that keep at
 * least QF_SERIES_MSER_KEEP batches; ties go to the earliest. QF_ERR_INVALID_ARGUMENT for
 * fewer than 2 QF_SERIES_MSER_KEEP batches or a non-finite sample (the message names it). */
qf_status qf_series_steady_start(const double *x, size_t n, qf_series_steady *out, char *msg,
                                 size_t msg_size);

/* The mean of a series and its standard error by block averaging. */
typedef struct qf_series_mean {
    double mean;
    double error;   /* standard error of the mean, s_k/sqrt(n_k) at the level read */
    size_t block;   /* samples per block at that level */
    size_t blocks;  /* blocks at that level */
    int plateau;    /* 1: a level with uncorrelated blocks was found and the level read
                     * (QF_SERIES_READ_AFTER coarser) holds >= QF_SERIES_MIN_BLOCKS blocks;
                     * 0: not (error is then that of the coarsest such level, a lower bound:
                     * the series is too short for its correlation time) */
} qf_series_mean;

/* The mean of x[0..n) and its standard error by blocking: the series is halved into means of
 * pairs (level k: n_k blocks of 2^k samples, an odd last one dropped), and the error of level
 * k is s_k/sqrt(n_k), s_k the sample standard deviation of its block means; the levels with at
 * least QF_SERIES_MIN_BLOCKS blocks are read. Correlation makes the error rise with k until the
 * blocks are longer than the correlation time. The first level whose blocks, and those of
 * every coarser level, show no lag-1 correlation is found by the test of Jonsson (2018):
 * sum_{j>=k} n_j rho_j^2 (rho_j their lag-1 autocorrelation) below the 99 % quantile of
 * chi-square with as many degrees of freedom as levels summed. Blocks that just pass still
 * underestimate the variance by a fraction of order (correlation time)/(block), so the error
 * is read QF_SERIES_READ_AFTER levels further (blocks 4x longer). It needs a series of some
 * hundred correlation times; shorter ones get plateau = 0. QF_ERR_INVALID_ARGUMENT for
 * n < 2 QF_SERIES_MIN_BLOCKS or a non-finite sample. */
qf_status qf_series_block_mean(const double *x, size_t n, qf_series_mean *out, char *msg,
                               size_t msg_size);

/* The steady part of a series and its mean (for example the steady friction coefficient). */
typedef struct qf_series_steady_mean {
    qf_series_steady steady;
    qf_series_mean mean; /* of x[steady.start .. n); mean and error NaN when not steady */
} qf_series_steady_mean;

/* MSER-5 for the start, then the block-averaged mean of the rest. Errors as for the two
 * functions; a steady part too short for the block mean is that function's error. */
qf_status qf_series_steady_mean_of(const double *x, size_t n, qf_series_steady_mean *out,
                                   char *msg, size_t msg_size);

#endif
