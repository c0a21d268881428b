/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Steady start and block-averaged mean of a time series (series.h).
 *
 * MSER: K. P. White, Simulation 69 (1997) 323-334; MSER-5, the rule on batch means of 5:
 * K. P. White, M. J. Cobb, S. C. Spratt, Proc. 2000 Winter Simulation Conference, 755-760. It
 * chooses the truncation that minimises the standard error of the mean of what is left, so a
 * transient is cut where removing more data would cost more precision than the bias it
 * removes; it needs no parameter beyond the batch size and is the rule the comparison of
 * K. Hoad, S. Robinson, R. Davies (J. Oper. Res. Soc. 61 (2010) 1389-1403) recommends.
 *
 * Blocking: H. Flyvbjerg, H. G. Petersen, J. Chem. Phys. 91 (1989) 461-466; the level read is
 * chosen by the test of M. Jonsson, Phys. Rev. E 98 (2018) 043304 (series.h).
 */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_cdf.h>

#include "core/message.h"
#include "series.h"

/* QF_OK when x[0..n) is finite, else the refusal naming the first bad sample. */
static qf_status check_finite(const double *x, size_t n, char *msg, size_t msg_size)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                                  "series: sample %zu = %g is not finite", i, x[i]);
    return QF_OK;
}

qf_status qf_series_steady_start(const double *x, size_t n, qf_series_steady *out, char *msg,
                                 size_t msg_size)
{
    if (x == NULL || out == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT, "series: NULL argument");
    size_t m = n / QF_SERIES_MSER_BATCH;
    if (m < 2 * QF_SERIES_MSER_KEEP)
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "series: %zu samples give %zu batches of %d; the steady start "
                              "needs at least %d",
                              n, m, QF_SERIES_MSER_BATCH, 2 * QF_SERIES_MSER_KEEP);
    qf_status status = check_finite(x, m * QF_SERIES_MSER_BATCH, msg, msg_size);
    if (status != QF_OK)
        return status;
    double *z = malloc(m * sizeof *z);
    if (z == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY, "series: out of memory");
    double all = 0.0;
    for (size_t j = 0; j < m; j++) {
        double s = 0.0;
        for (size_t k = 0; k < QF_SERIES_MSER_BATCH; k++)
            s += x[j * QF_SERIES_MSER_BATCH + k];
        z[j] = s / QF_SERIES_MSER_BATCH;
        all += z[j];
    }
    all /= (double)m;
    /* Suffix sums of the batch means about their overall mean (no cancellation against a
     * large mean): the squared deviations about the suffix mean are s2 - s1^2/len. */
    size_t tested = m - QF_SERIES_MSER_KEEP + 1, best = 0;
    double s1 = 0.0, s2 = 0.0, best_value = INFINITY;
    double *value = malloc(tested * sizeof *value);
    if (value == NULL) {
        free(z);
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY, "series: out of memory");
    }
    for (size_t j = m; j-- > 0;) {
        double u = z[j] - all;
        s1 += u;
        s2 += u * u;
        if (j < tested) {
            double len = (double)(m - j), dev = s2 - s1 * s1 / len;
            value[j] = (dev > 0 ? dev : 0.0) / (len * len);
        }
    }
    for (size_t d = 0; d < tested; d++)
        if (value[d] < best_value) { /* ties: the earliest start */
            best_value = value[d];
            best = d;
        }
    free(value);
    free(z);
    out->start = best * QF_SERIES_MSER_BATCH;
    out->tested = tested;
    out->steady = best < m / 2;
    return QF_OK;
}

/* Blocking levels read at most: halving a size_t 64 times leaves one sample. */
#define MAX_LEVELS 64

qf_status qf_series_block_mean(const double *x, size_t n, qf_series_mean *out, char *msg,
                               size_t msg_size)
{
    if (x == NULL || out == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT, "series: NULL argument");
    if (n < 2 * QF_SERIES_MIN_BLOCKS)
        return qf_message_set(msg, msg_size, QF_ERR_INVALID_ARGUMENT,
                              "series: %zu samples; the block-averaged error needs at least %d",
                              n, 2 * QF_SERIES_MIN_BLOCKS);
    qf_status status = check_finite(x, n, msg, msg_size);
    if (status != QF_OK)
        return status;
    double *b = malloc(n * sizeof *b);
    if (b == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_OUT_OF_MEMORY, "series: out of memory");
    double mean = 0.0;
    for (size_t i = 0; i < n; i++)
        mean += x[i];
    mean /= (double)n;
    for (size_t i = 0; i < n; i++)
        b[i] = x[i] - mean;
    /* Level k: its blocks' sample variance s2 (1/(nb - 1)), their lag-1 autocovariance about
     * the series mean (1/nb) and their count; the levels with enough blocks to be read. */
    double s2[MAX_LEVELS], g1[MAX_LEVELS];
    size_t count[MAX_LEVELS], levels = 0;
    for (size_t nb = n; nb >= QF_SERIES_MIN_BLOCKS && levels < MAX_LEVELS; nb /= 2) {
        double mb = 0.0, ss = 0.0, g = 0.0;
        for (size_t i = 0; i < nb; i++)
            mb += b[i];
        mb /= (double)nb;
        for (size_t i = 0; i < nb; i++)
            ss += (b[i] - mb) * (b[i] - mb);
        for (size_t i = 0; i + 1 < nb; i++)
            g += b[i] * b[i + 1];
        s2[levels] = ss / (double)(nb - 1);
        g1[levels] = g / (double)nb;
        count[levels++] = nb;
        for (size_t i = 0; i < nb / 2; i++)
            b[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
    }
    free(b);
    /* M_k = sum over the levels j >= k of nb_j (g1_j/s2_j)^2: for uncorrelated blocks each
     * term is the square of an asymptotically standard normal lag-1 correlation, so M_k is
     * chi-square with (levels - k) degrees of freedom; the first level below its 99 %
     * quantile has uncorrelated blocks. */
    size_t first = levels;
    double tail = 0.0, stat[MAX_LEVELS];
    for (size_t k = levels; k-- > 0;) {
        double rho = s2[k] > 0 ? g1[k] / s2[k] : 0.0;
        tail += (double)count[k] * rho * rho;
        stat[k] = tail;
    }
    for (size_t k = 0; k < levels && first == levels; k++)
        if (stat[k] < gsl_cdf_chisq_Pinv(0.99, (double)(levels - k)))
            first = k;
    /* Blocks that just pass the test still underestimate the variance by a fraction of order
     * (correlation time)/(block): 13-23 % for an AR(1) series of correlation time 19 at the
     * blocks of 32-64 the test passes. The error is read QF_SERIES_READ_AFTER levels later
     * (blocks 4x longer, that fraction 4x smaller). Where that level is beyond the readable
     * ones, or no level passes, the series is too short for its correlation time (the test
     * has little power with few blocks: a random walk often passes at 16 or 32 blocks), and
     * the error is read at the coarsest level, a lower bound. */
    int found = first + QF_SERIES_READ_AFTER < levels;
    size_t pick = found ? first + QF_SERIES_READ_AFTER : levels - 1;
    out->mean = mean;
    out->error = sqrt(s2[pick] / (double)count[pick]);
    out->blocks = count[pick];
    out->block = (size_t)1 << pick;
    out->plateau = found;
    return QF_OK;
}

qf_status qf_series_steady_mean_of(const double *x, size_t n, qf_series_steady_mean *out,
                                   char *msg, size_t msg_size)
{
    if (out == NULL)
        return qf_message_set(msg, msg_size, QF_ERR_NULL_ARGUMENT, "series: NULL argument");
    qf_status status = qf_series_steady_start(x, n, &out->steady, msg, msg_size);
    if (status != QF_OK)
        return status;
    if (!out->steady.steady) {
        out->mean = (qf_series_mean){.mean = NAN, .error = NAN};
        return QF_OK;
    }
    size_t start = out->steady.start;
    return qf_series_block_mean(x + start, n - start, &out->mean, msg, msg_size);
}
