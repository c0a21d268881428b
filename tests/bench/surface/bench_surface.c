/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Throughput of the surface generator and of the PSD analysis: 1-D profiles N = 2^10 .. 2^20
 * and 2-D maps 128^2 .. 2048^2 (pass a smaller largest side as argv[1] on small machines).
 * Each size is repeated until 0.3 s have passed; the cost per N log2 N shows the FFT scaling.
 * One evolution step is timed too (white noise + one FFT + the per-mode OU update).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "quasifluid/quasifluid.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int bench(int dim, size_t side)
{
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "dimension", dim);
    qf_surface_config_set(&cfg, "points", (double)side);
    qf_surface *s = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    if (qf_surface_create(&cfg, &s, msg, sizeof msg) != QF_OK) {
        fprintf(stderr, "create: %s\n", msg);
        return 1;
    }
    size_t n = dim == 1 ? side : side * side, count;
    double *z = malloc(n * sizeof *z), *q = malloc(side * sizeof *q), *c = malloc(side * sizeof *c);
    if (z == NULL || q == NULL || c == NULL) {
        fprintf(stderr, "out of memory at %zu points\n", n);
        return 1;
    }
    double t0 = now(), t;
    int gen = 0;
    do {
        qf_surface_generate(s);
        qf_surface_copy_heights(s, z, n, &count); /* inverse FFT: part of generation */
        gen++;
    } while ((t = now()) - t0 < 0.3);
    double t_gen = (t - t0) / gen;
    t0 = now();
    int psd = 0;
    do {
        qf_surface_analyse_psd(z, side, dim == 1 ? 1 : side, 1e-6, 1e-6, 0, 0, q, c, NULL, side,
                               &count, msg, sizeof msg);
        psd++;
    } while ((t = now()) - t0 < 0.3);
    double t_psd = (t - t0) / psd;
    t0 = now();
    int steps = 0;
    do {
        qf_surface_step(s, 1);
        steps++;
    } while ((t = now()) - t0 < 0.3);
    double t_step = (t - t0) / steps;
    double nlogn = (double)n * log2((double)n);
    printf("%d  %9zu  %10.3f  %8.2f  %10.3f  %8.2f  %10.3f  %8.2f\n", dim, n, 1e3 * t_gen,
           1e9 * t_gen / nlogn, 1e3 * t_psd, 1e9 * t_psd / nlogn, 1e3 * t_step,
           1e9 * t_step / nlogn);
    fflush(stdout);
    free(z);
    free(q);
    free(c);
    qf_surface_destroy(s);
    return 0;
}

int main(int argc, char **argv)
{
    size_t max2d = argc > 1 ? (size_t)strtoul(argv[1], NULL, 10) : 2048;
    printf("# dim  points  generate_ms  ns/(N log2 N)  psd_ms  ns/(N log2 N)  step_ms  "
           "ns/(N log2 N)\n");
    for (size_t side = 1 << 10; side <= 1 << 20; side <<= 1)
        if (bench(1, side))
            return 1;
    for (size_t side = 128; side <= max2d; side <<= 1)
        if (bench(2, side))
            return 1;
    return 0;
}
