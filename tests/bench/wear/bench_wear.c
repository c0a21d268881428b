/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Benchmark of the wear estimator (meson test -C build --benchmark --suite wear -v), one core:
 *  1. closed-form evaluations per second (qf_wear_evaluate at varying inputs);
 *  2. Monte Carlo particle-steps (jumps) per second, 1D and 2D, uniform seeding
 *     (goal >= 5e7 on one core);
 *  3. Monte Carlo error against sample count: the relative standard error of the prefactor
 *     and the actual error against the exact 1D lattice value 6 M/(M+1), for N = 1e2 ... 1e5
 *     particles: the speed-accuracy trade (error ~ 0.8/sqrt(N) for the uniform start).
 *  4. engine duty-cycle integrals per second at the default resolution.
 * Prints a table; exits non-zero only if the library fails.
 */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "quasifluid/quasifluid.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static qf_wear *make(double cells, long particles, int dim)
{
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    qf_wear_config_set(&cfg, "zone_length", cells * 20e-9);
    qf_wear_config_set(&cfg, "particles", (double)particles);
    qf_wear_config_set(&cfg, "dimension", dim);
    qf_wear *w = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    if (qf_wear_create(&cfg, &w, msg, sizeof msg) != QF_OK) {
        fprintf(stderr, "bench_wear: %s\n", msg);
        return NULL;
    }
    return w;
}

int main(void)
{
    qf_wear *w = make(75000, 1, 1);
    if (w == NULL)
        return 1;
    /* 1. closed form */
    const long evals = 2000000;
    qf_wear_estimate e = {.struct_size = sizeof e};
    double sink = 0, t0 = now();
    for (long i = 0; i < evals; i++) {
        if (qf_wear_evaluate(w, 1.0 + (double)(i & 1023) * 0.01, 1e6, 20e-9, &e) != QF_OK)
            return 1;
        sink += e.wear_velocity;
    }
    double t1 = now();
    printf("closed form: %.3g evaluations/s (%ld in %.3f s; checksum %.3g)\n",
           (double)evals / (t1 - t0), evals, t1 - t0, sink);

    /* 4. engine cycle */
    qf_wear_engine_result er = {.struct_size = sizeof er};
    int cycles = 20;
    t0 = now();
    for (int i = 0; i < cycles; i++)
        if (qf_wear_engine(w, &er) != QF_OK)
            return 1;
    t1 = now();
    printf("engine cycle (7200 crank steps, 401 profile points): %.3g integrals/s, mean liner "
           "wear %.4g nm/h\n",
           cycles / (t1 - t0), er.mean_liner_wear_nm_per_hour);
    qf_wear_destroy(w);

    /* 2. Monte Carlo throughput */
    for (int dim = 1; dim <= 2; dim++) {
        double cells = dim == 1 ? 256 : 128;
        qf_wear *m = make(cells, dim == 1 ? 20000 : 20000, dim);
        if (m == NULL)
            return 1;
        qf_wear_mc_result r = {.struct_size = sizeof r};
        t0 = now();
        if (qf_wear_monte_carlo(m, &r) != QF_OK)
            return 1;
        t1 = now();
        printf("Monte Carlo %dD, M = %.0f, %llu particles: %.3g particle-steps/s (%.3g jumps in "
               "%.3f s), prefactor %.4f +- %.4f\n",
               dim, cells, (unsigned long long)r.particles, (double)r.total_steps / (t1 - t0),
               (double)r.total_steps, t1 - t0, r.prefactor, r.prefactor_stderr);
        qf_wear_destroy(m);
    }

    /* 3. error against sample count (1D, M = 64, exact value 6 M/(M+1)) */
    printf("Monte Carlo error vs particles (1D, M = 64, exact prefactor %.5f):\n",
           6 * 64.0 / 65);
    printf("  %10s %12s %12s %12s %10s\n", "particles", "prefactor", "rel stderr", "rel error",
           "time, s");
    for (long n = 100; n <= 100000; n *= 10) {
        qf_wear *m = make(64, n, 1);
        if (m == NULL)
            return 1;
        qf_wear_mc_result r = {.struct_size = sizeof r};
        t0 = now();
        if (qf_wear_monte_carlo(m, &r) != QF_OK)
            return 1;
        t1 = now();
        double exact = 6 * 64.0 / 65;
        printf("  %10ld %12.5f %12.3g %12.3g %10.4f\n", n, r.prefactor,
               r.prefactor_stderr / r.prefactor, fabs(r.prefactor / exact - 1), t1 - t0);
        qf_wear_destroy(m);
    }
    return 0;
}
