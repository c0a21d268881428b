/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Cost of the plasticity of one automaton (lib/mca/mca_return.h), one core, ns per automaton:
 *  - elastic: the homogenised stress of its six pairs, the von Mises stress and the test
 *    against sigma_Y (what every automaton pays each step with plasticity on);
 *  - plastic: the same plus the return (the increment on the hardening curve) and, for its
 *    six pairs, the end a pair takes its correction from, the offsets and the plastic work
 *    (an automaton that yields; in a domain each pair is corrected once, here six times).
 * 4096 automata with different stresses (the pair ends as the sweep would gather them), each
 * figure the median of 7 timed passes of 2e6 calls in CPU time of the thread.
 *
 * meson test -C build --benchmark --suite mca -v bench_mca_return
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mca/mca_hardening.h"
#include "mca/mca_return.h"

#define PI 3.14159265358979323846 /* M_PI is not ISO C */
#define AUTOMATA 512
#define PAIRS 6
#define REPEATS 7

/* CPU time of this thread: on a shared machine the wall time also counts the time the
 * thread waits for a core. */
static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Pair ends of AUTOMATA automata, stresses scattered around `level` (Pa). */
static void fill(mca_pair_end *ends, double *szz, double level, unsigned seed)
{
    srand(seed);
    double w = 1.0 / 3.0;
    for (size_t i = 0; i < AUTOMATA; i++) {
        for (int k = 0; k < PAIRS; k++) {
            double a = PI / 3 * k, u = (double)rand() / RAND_MAX - 0.5;
            double v = (double)rand() / RAND_MAX - 0.5;
            mca_pair_end e = {cos(a), sin(a), w, w, level * (k % 3 == 0 ? 1 : -0.3) + 2e7 * u,
                              0.2 * level * v};
            ends[i * PAIRS + (size_t)k] = e;
        }
        szz[i] = 0.3 * level * ((double)rand() / RAND_MAX);
    }
}

static double run(const mca_hardening *curve, double G, const mca_pair_end *ends,
                  const double *szz, int correct, size_t calls, double *sink)
{
    const double r0 = 2.5e-9, area = r0 * r0 / sqrt(3.0);
    double acc = 0, t0 = now();
    for (size_t c = 0; c < calls; c++) {
        size_t i = c % AUTOMATA;
        const mca_pair_end *e = ends + i * PAIRS;
        mca_return r;
        qf_mca_radial_return(curve, G, 0.004, szz[i], PAIRS, e, &r);
        acc += r.scale;
        if (correct) {
            for (int k = 0; k < PAIRS; k++) {
                double de, du;
                const mca_return *end = qf_mca_pair_yielding_end(&r, &r);
                qf_mca_pair_plastic_offsets(end, G, r0, e[k].sn, e[k].tau, &de, &du);
                acc += de + du + qf_mca_pair_plastic_work(G, area, r0, e[k].sn, e[k].tau, de, du);
            }
            acc += r.zz_plastic_increment;
        }
    }
    double t = now() - t0;
    *sink += acc;
    return 1e9 * t / (double)calls;
}

int main(int argc, char **argv)
{
    /* Calls per pass: `bench_mca_return CALLS` (fewer under valgrind). */
    size_t calls = argc > 1 ? strtoull(argv[1], NULL, 10) : 2000000;
    if (calls == 0)
        calls = 1;
    mca_hardening curve;
    char msg[320];
    if (qf_mca_hardening_init(&curve, 206e9, 306e6, 480e6, 0.015, 552e6, 0.04, msg,
                              sizeof msg) != 0) {
        fprintf(stderr, "%s\n", msg);
        return 1;
    }
    double G = 206e9 / 2.6, sink = 0;
    mca_pair_end *ends = malloc(AUTOMATA * PAIRS * sizeof *ends);
    double *szz = malloc(AUTOMATA * sizeof *szz);
    if (ends == NULL || szz == NULL)
        return 1;
    const struct {
        const char *name;
        double level;
        int correct;
    } cases[] = {{"elastic (below yield)", 50e6, 0}, {"plastic (return and 6 pairs)", 900e6, 1}};
    printf("# CPU ns per automaton (median of %d passes of %zu calls; min - max)\n", REPEATS,
           calls);
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        fill(ends, szz, cases[c].level, 1);
        /* Check that the case is what it says: every automaton elastic, or every one yields. */
        for (size_t i = 0; i < AUTOMATA; i++) {
            mca_return r;
            qf_mca_radial_return(&curve, G, 0.004, szz[i], PAIRS, ends + i * PAIRS, &r);
            if ((r.scale < 1) != (cases[c].correct != 0)) {
                fprintf(stderr, "case %s: automaton %zu has scale %g\n", cases[c].name, i,
                        r.scale);
                return 1;
            }
        }
        double t[REPEATS];
        for (int k = 0; k < REPEATS; k++)
            t[k] = run(&curve, G, ends, szz, cases[c].correct, calls, &sink);
        qsort(t, REPEATS, sizeof t[0], by_value);
        printf("%-30s %7.2f ns  (%.2f - %.2f)\n", cases[c].name, t[REPEATS / 2], t[0],
               t[REPEATS - 1]);
    }
    free(ends);
    free(szz);
    return isfinite(sink) ? 0 : 1;
}
