/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Monte Carlo of the transport (docs/physics-wear.md §4): particles of size h on a lattice of
 * spacing h jump by one site every h/v of contact time, inside [0, L] (1D, sites 0..M with
 * M = round(L/h)) or [0, L]^2 (2D), and count as wear when they reach an edge site.
 *
 * Every jump takes one random bit (1D: the sign) or two (2D: axis and sign) from 32-bit
 * mt19937 words. Far from the edges (more than one word of jumps away) a whole word is
 * applied at once by counting its bits; this is the same walk, jump for jump, because no
 * edge can be reached within the word. The real-contact fraction c makes a jump happen in
 * only a fraction c of the jump times: the number of idle jump times before K jumps is
 * negative binomial (a gamma-Poisson mixture), drawn once per particle.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_randist.h>

#include "core/sized.h"
#include "wear_internal.h"

/* Largest mean of the Poisson draw; above it the Poisson noise (relative 1/sqrt(mean) <
 * 3e-5) is dropped and the mean itself is used. */
#define POISSON_MAX 1e9

typedef struct bits {
    gsl_rng *rng;
    uint32_t word;
    int left;
} bits;

static inline uint32_t next_word(bits *b) { return (uint32_t)gsl_rng_get(b->rng); }

static inline unsigned next_bit(bits *b)
{
    if (b->left == 0) {
        b->word = next_word(b);
        b->left = 32;
    }
    unsigned bit = b->word & 1u;
    b->word >>= 1;
    b->left--;
    return bit;
}

static inline int popcount32(uint32_t x)
{
    x = x - ((x >> 1) & 0x55555555u);
    x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
    x = (x + (x >> 4)) & 0x0f0f0f0fu;
    return (int)((x * 0x01010101u) >> 24);
}

/* Jumps of a 1D walker from site x until it reaches 0 or M. */
static uint64_t exit_1d(bits *b, int64_t x, int64_t m)
{
    uint64_t k = 0;
    for (;;) {
        int64_t dist = x < m - x ? x : m - x;
        if (dist == 0)
            return k;
        if (dist > 32 && b->left == 0) {
            x += 2 * popcount32(next_word(b)) - 32;
            k += 32;
            continue;
        }
        x += next_bit(b) ? 1 : -1;
        k++;
    }
}

/* One 2D jump: bit 1 selects the axis, bit 2 the sign. */
static inline void jump_2d(bits *b, int64_t *x, int64_t *y)
{
    unsigned axis = next_bit(b);
    int d = next_bit(b) ? 1 : -1;
    if (axis)
        *y += d;
    else
        *x += d;
}

/* Applies the 16 jumps of one word: even bits are axes, odd bits signs. */
static inline void word_2d(uint32_t w, int64_t *x, int64_t *y)
{
    uint32_t axis_y = w & 0x55555555u;
    uint32_t axis_x = ~w & 0x55555555u;
    uint32_t sign = (w >> 1) & 0x55555555u;
    *x += 2 * popcount32(axis_x & sign) - popcount32(axis_x);
    *y += 2 * popcount32(axis_y & sign) - popcount32(axis_y);
}

static inline int64_t edge_distance(int64_t x, int64_t y, int64_t m)
{
    int64_t d = x;
    if (m - x < d)
        d = m - x;
    if (y < d)
        d = y;
    if (m - y < d)
        d = m - y;
    return d;
}

static uint64_t exit_2d(bits *b, int64_t x, int64_t y, int64_t m)
{
    uint64_t k = 0;
    for (;;) {
        int64_t dist = edge_distance(x, y, m);
        if (dist == 0)
            return k;
        if (dist > 16 && b->left == 0) {
            word_2d(next_word(b), &x, &y);
            k += 16;
            continue;
        }
        jump_2d(b, &x, &y);
        k++;
    }
}

/* Idle jump times before k jumps when each jump time is in contact with probability c. */
static double idle_times(gsl_rng *r, uint64_t k, double c)
{
    if (c >= 1.0 || k == 0)
        return 0.0;
    double lambda = gsl_ran_gamma(r, (double)k, (1.0 - c) / c);
    if (!(lambda > 0))
        return 0.0;
    return lambda > POISSON_MAX ? lambda : (double)gsl_ran_poisson(r, lambda);
}

qf_status qf_wear_mc_run(qf_wear *w, qf_wear_mc_result *res, const char *who, char *msg,
                         size_t n)
{
    const qf_wear_config *cfg = &w->cfg;
    double v = cfg->velocity;
    double h = qf_wear_depth_for(cfg, v, w->observed_depth);
    double c = isnan(cfg->contact_fraction) ? cfg->pressure / cfg->yield_stress
                                            : cfg->contact_fraction;
    double cells = floor(cfg->zone_length / h + 0.5);
    if (!(cells >= 2))
        return qf_message_set(msg, n, QF_ERR_OUT_OF_RANGE,
                              "%s: zone_length/layer_depth = %.6g gives %.0f cells: "
                              "needs at least 2 (zone_length >= 1.5 layer_depth)",
                              who, cfg->zone_length / h, cells);
    if (cells > 1e9) /* the seeding draws sites with gsl_rng_uniform_int (32-bit range) */
        return qf_message_set(msg, n, QF_ERR_NOT_SUPPORTED,
                              "%s: zone_length/layer_depth = %.6g cells: at most 1e9 are "
                              "supported",
                              who, cells);
    double per_particle = cfg->dimension == 1 ? 0.25 * cells * cells : 0.3 * cells * cells;
    double expected = (double)cfg->particles * per_particle;
    if (!(expected <= cfg->max_particle_steps))
        return qf_message_set(msg, n, QF_ERR_NOT_SUPPORTED,
                              "%s: particles = %lld, M = zone_length/layer_depth = %.0f cells: "
                              "about %.3g jumps, above max_particle_steps = %.3g; use fewer "
                              "particles, or measure the prefactor on a smaller zone_length "
                              "(it is independent of M >> 1) and apply it with "
                              "prefactor=<value>",
                              who, (long long)cfg->particles, cells, expected,
                              cfg->max_particle_steps);
    size_t count = (size_t)cfg->particles;
    double *times = malloc(count * sizeof *times);
    if (times == NULL)
        return qf_message_set(msg, n, QF_ERR_OUT_OF_MEMORY,
                              "%s: out of memory for %zu exit times", who, count);
    int64_t m = (int64_t)cells;
    double tau = h / v; /* one jump time */
    bits b = {w->rng, 0, 0};
    uint64_t total = 0;
    double sum_t = 0, sum_t2 = 0, sum_c = 0, sum_c2 = 0;
    int centre = cfg->mc_start == QF_WEAR_START_CENTRE;
    for (size_t i = 0; i < count; i++) {
        uint64_t k;
        if (cfg->dimension == 1) {
            int64_t x = centre ? m / 2 : 1 + (int64_t)gsl_rng_uniform_int(w->rng, (unsigned long)(m - 1));
            k = exit_1d(&b, x, m);
        } else {
            int64_t x = m / 2, y = m / 2;
            if (!centre) {
                x = 1 + (int64_t)gsl_rng_uniform_int(w->rng, (unsigned long)(m - 1));
                y = 1 + (int64_t)gsl_rng_uniform_int(w->rng, (unsigned long)(m - 1));
            }
            k = exit_2d(&b, x, y, m);
        }
        total += k;
        double tc = (double)k * tau;
        double t = ((double)k + idle_times(w->rng, k, c)) * tau;
        times[i] = t;
        sum_t += t;
        sum_t2 += t * t;
        sum_c += tc;
        sum_c2 += tc * tc;
    }
    free(w->exit_times);
    w->exit_times = times;
    w->exit_count = count;

    double N = (double)count;
    double mean = sum_t / N, mean_c = sum_c / N;
    double var = count > 1 ? fmax(0.0, (sum_t2 - N * mean * mean) / (N - 1)) : 0.0;
    double var_c = count > 1 ? fmax(0.0, (sum_c2 - N * mean_c * mean_c) / (N - 1)) : 0.0;
    double L = cells * h;
    qf_wear_mc_result r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    r.particles = (uint64_t)count;
    r.cells = (uint64_t)m;
    r.dimension = cfg->dimension;
    r.total_steps = total;
    r.zone_length = L;
    r.contact_fraction = c;
    r.mean_exit_jumps = mean_c / tau;
    r.mean_contact_exit_time = mean_c;
    r.contact_exit_time_std = sqrt(var_c);
    r.mean_exit_time = mean;
    r.exit_time_std = sqrt(var);
    r.exit_time_stderr = sqrt(var / N);
    r.wear_velocity = h / mean;
    r.wear_velocity_stderr = h * r.exit_time_stderr / (mean * mean);
    r.paper_wear_velocity = v * c * (h / L) * (h / L);
    r.prefactor = r.wear_velocity / r.paper_wear_velocity;
    r.prefactor_stderr = r.wear_velocity_stderr / r.paper_wear_velocity;
    w->mc_last = r;
    size_t size = res->struct_size;
    if (size < sizeof(size_t) || size > sizeof r)
        return qf_message_set(msg, n, QF_ERR_ABI_MISMATCH,
                              "qf_wear_mc_result struct_size = %zu not supported", size);
    memcpy((char *)res + sizeof size, (const char *)&r + sizeof size, size - sizeof size);
    return QF_OK;
}

qf_status qf_wear_monte_carlo(qf_wear *w, qf_wear_mc_result *result)
{
    if (w == NULL || result == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status idle = qf_handle_idle(&w->core, "qf_wear_monte_carlo");
    if (idle != QF_OK)
        return idle;
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_status status = qf_wear_mc_run(w, result, "qf_wear_monte_carlo", msg, sizeof msg);
    return status == QF_OK ? status : qf_handle_fail(&w->core, status, "%s", msg);
}

qf_status qf_wear_mc_result_get(const qf_wear *w, qf_wear_mc_result *result)
{
    if (w == NULL || result == NULL)
        return QF_ERR_NULL_ARGUMENT;
    if (w->mc_last.struct_size == 0)
        return QF_ERR_INVALID_ARGUMENT;
    return qf_sized_copy_out(result, &w->mc_last, sizeof w->mc_last);
}

qf_status qf_wear_mc_exit_times(const qf_wear *w, double *buffer, size_t capacity,
                                size_t *count)
{
    if (w == NULL || count == NULL)
        return QF_ERR_NULL_ARGUMENT;
    *count = w->exit_count;
    if (buffer == NULL)
        return QF_OK;
    if (capacity < w->exit_count)
        return QF_ERR_BUFFER_TOO_SMALL;
    if (w->exit_count)
        memcpy(buffer, w->exit_times, w->exit_count * sizeof *buffer);
    return QF_OK;
}

qf_status qf_wear_mc_msd(qf_wear *w, uint64_t jumps, uint64_t walkers, double *msd,
                         double *msd_stderr)
{
    if (w == NULL || msd == NULL || msd_stderr == NULL)
        return QF_ERR_NULL_ARGUMENT;
    qf_status idle = qf_handle_idle(&w->core, "qf_wear_mc_msd");
    if (idle != QF_OK)
        return idle;
    if (walkers < 2 || jumps == 0)
        return qf_handle_fail(&w->core, QF_ERR_OUT_OF_RANGE,
                              "qf_wear_mc_msd: jumps = %llu, walkers = %llu: need jumps >= 1 and "
                              "walkers >= 2",
                              (unsigned long long)jumps, (unsigned long long)walkers);
    if ((double)jumps * (double)walkers > w->cfg.max_particle_steps)
        return qf_handle_fail(&w->core, QF_ERR_NOT_SUPPORTED,
                              "qf_wear_mc_msd: jumps*walkers = %.3g exceeds max_particle_steps = "
                              "%.3g",
                              (double)jumps * (double)walkers, w->cfg.max_particle_steps);
    double h = qf_wear_depth_for(&w->cfg, w->cfg.velocity, w->observed_depth);
    bits b = {w->rng, 0, 0};
    double sum = 0, sum2 = 0;
    int per_word = w->cfg.dimension == 1 ? 32 : 16;
    for (uint64_t i = 0; i < walkers; i++) {
        int64_t x = 0, y = 0;
        uint64_t k = 0;
        b.left = 0; /* every walker starts on a fresh word: no edges, so whole words apply */
        for (; k + (uint64_t)per_word <= jumps; k += (uint64_t)per_word) {
            if (per_word == 32)
                x += 2 * popcount32(next_word(&b)) - 32;
            else
                word_2d(next_word(&b), &x, &y);
        }
        for (; k < jumps; k++) {
            if (per_word == 32)
                x += next_bit(&b) ? 1 : -1;
            else
                jump_2d(&b, &x, &y);
        }
        double r2 = ((double)x * (double)x + (double)y * (double)y) * h * h;
        sum += r2;
        sum2 += r2 * r2;
    }
    double N = (double)walkers;
    double mean = sum / N;
    double var = fmax(0.0, (sum2 - N * mean * mean) / (N - 1));
    *msd = mean;
    *msd_stderr = sqrt(var / N);
    return QF_OK;
}
