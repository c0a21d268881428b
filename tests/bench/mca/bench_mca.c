/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Benchmark of the MCA domain (meson test -C build --benchmark --suite mca -v), one core:
 *  1. automaton-steps per second of the friction set-up (rotation and viscosity on) at
 *     N = 2 500, 10 000, 40 000, 160 000 and the fitted exponent of the cost per step in N
 *     (O(N) expected: 1.0 +- 0.1), with the memory per automaton (heap of the handle over N);
 *  2. what each feature costs at N = 10 000: rotation and viscous forces on/off, friction and
 *     periodic boundaries;
 *  3. (also alone: `bench_mca plasticity [SIDE ...]`) plasticity = radial_return and pair,
 *     each without and with pair switching, against the elastic step in the same run.
 * Each figure is the median of 5 timed calls of 2e7 automaton-steps, the set-ups of a table
 * timed round-robin. Prints the tables; exits non-zero only if the library fails.
 *
 * `bench_mca run COLUMNS ROWS STEPS [name=value ...]` runs one friction set-up (5 nm
 * automata, 5 m/s, no ramp, unless overridden) for STEPS steps after a short warm-up and prints
 * `automata=N steps=S wall=T cpu=C ...` (seconds; the breaks and welds counted since creation
 * with pair_switching=1): the measurement compare_lammps.py uses. Of the timed steps alone it
 * also prints the switches per step (events_per_step: breaks + welds), the share of them run
 * in fused blocks (fused_share) and the contact rebuilds (timed_rebuilds); from the
 * per-automaton counters, the automata that switched a pair since creation and the most
 * events of one automaton; and the state hash (a change that must keep the bits keeps it).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mca/mca_testing.h"
#include "quasifluid/quasifluid.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* How the switches since creation are spread over the automata (the public per-automaton
 * counters): the automata with at least one break or weld, and the most events of one. */
typedef struct switch_spread {
    size_t automata;
    double most;
} switch_spread;

static int switch_spread_of(const qf_mca *m, size_t n, switch_spread *out)
{
    double *breaks = malloc(n * sizeof *breaks), *welds = malloc(n * sizeof *welds);
    size_t count = 0;
    int bad = !breaks || !welds ||
              qf_mca_copy_array(m, QF_MCA_PAIR_BREAKS, breaks, n, &count) != QF_OK ||
              qf_mca_copy_array(m, QF_MCA_PAIR_WELDS, welds, n, &count) != QF_OK || count != n;
    *out = (switch_spread){0, 0};
    for (size_t k = 0; k < n && !bad; k++) {
        double e = breaks[k] + welds[k];
        out->automata += e > 0;
        out->most = fmax(out->most, e);
    }
    if (bad)
        fprintf(stderr, "bench_mca: could not copy the per-automaton break and weld counters\n");
    free(breaks);
    free(welds);
    return bad;
}

/* One timed friction run for compare_lammps.py. */
static int run_one(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: bench_mca run COLUMNS ROWS STEPS [name=value ...]\n");
        return 2;
    }
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", "friction");
    c.columns = atoll(argv[2]);
    c.rows = atoll(argv[3]);
    c.diameter = 5e-9;
    c.velocity = 5.0;
    c.ramp_time = 0;
    uint64_t steps = strtoull(argv[4], NULL, 10);
    if (steps < 1) { /* the rates and shares per step need a step */
        fprintf(stderr, "bench_mca: STEPS = %s: must be >= 1\n", argv[4]);
        return 2;
    }
    int fuse = QF_MCA_FUSE_DEFAULT;
    for (int k = 5; k < argc; k++) {
        if (strncmp(argv[k], "fuse=", 5) == 0) { /* steps per fused sweep (1: none) */
            fuse = atoi(argv[k] + 5);
            continue;
        }
        char name[64];
        const char *eq = strchr(argv[k], '=');
        if (!eq || (size_t)(eq - argv[k]) >= sizeof name) {
            fprintf(stderr, "bench_mca: bad argument %s\n", argv[k]);
            return 2;
        }
        memcpy(name, argv[k], (size_t)(eq - argv[k]));
        name[eq - argv[k]] = 0;
        if (qf_mca_config_set_string(&c, name, eq + 1) != QF_OK) {
            fprintf(stderr, "bench_mca: %s\n", qf_mca_config_last_error(&c));
            return 2;
        }
    }
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    if (qf_mca_create(&c, &m, msg, sizeof msg) != QF_OK) {
        fprintf(stderr, "bench_mca: %s\n", msg);
        return 1;
    }
    qf_status s = qf_mca_testing_set_fusion(m, fuse, QF_MCA_FUSE_MARGIN);
    if (s != QF_OK) {
        fprintf(stderr, "bench_mca: fuse=%d is not in 1 ... %d\n", fuse, QF_MCA_FUSE_MAX);
        qf_mca_destroy(m);
        return 2;
    }
    s = qf_mca_step(m, steps / 20 + 1);
    /* The counters before the timed call, so that what is printed about the switches, the
     * fused steps and the rebuilds is that of the timed steps. */
    qf_mca_stats before = {.struct_size = sizeof before};
    qf_mca_stats_get(m, &before);
    mca_testing_info info0 = qf_mca_testing_info(m);
    double w0 = now(), c0 = cpu_now();
    if (s == QF_OK)
        s = qf_mca_step(m, steps);
    double wall = now() - w0, cpu = cpu_now() - c0;
    if (s != QF_OK) {
        fprintf(stderr, "bench_mca: %s\n", qf_mca_last_error(m));
        qf_mca_destroy(m);
        return 1;
    }
    mca_testing_info info = qf_mca_testing_info(m);
    qf_mca_stats st = {.struct_size = sizeof st};
    qf_mca_stats_get(m, &st);
    switch_spread spread;
    if (switch_spread_of(m, info.automata, &spread) != 0) {
        qf_mca_destroy(m);
        return 1;
    }
    uint64_t hash = 0;
    if (qf_mca_state_hash(m, &hash) != QF_OK) {
        fprintf(stderr, "bench_mca: %s\n", qf_mca_last_error(m));
        qf_mca_destroy(m);
        return 1;
    }
    uint64_t events = st.pair_breaks + st.pair_welds - before.pair_breaks - before.pair_welds;
    printf("automata=%zu steps=%llu wall=%.6f cpu=%.6f bytes_per_automaton=%.0f "
           "rebuilds=%llu reruns=%llu fused_steps=%llu breaks=%llu welds=%llu "
           "events_per_step=%.6g fused_share=%.4f timed_rebuilds=%llu "
           "automata_switched=%zu most_events_of_one=%.0f state_hash=%016llx\n",
           info.automata, (unsigned long long)steps, wall, cpu,
           qf_mca_testing_bytes(m) / (double)info.automata,
           (unsigned long long)st.neighbour_rebuilds, (unsigned long long)info.reruns,
           (unsigned long long)info.fused_steps, (unsigned long long)st.pair_breaks,
           (unsigned long long)st.pair_welds, (double)events / (double)steps,
           (double)(info.fused_steps - info0.fused_steps) / (double)steps,
           (unsigned long long)(st.neighbour_rebuilds - before.neighbour_rebuilds),
           spread.automata, spread.most, (unsigned long long)hash);
    qf_mca_destroy(m);
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Timed calls per figure; the figure is their median. */
#define REPEATS 5

/* One benchmark set-up: a handle stepped 2e7 automaton-steps per timed call. */
typedef struct setup {
    qf_mca *m;
    double n;
    uint64_t steps;
    double wall[REPEATS], cpu[REPEATS]; /* automaton-steps per second of each call */
} setup;

static int make_with(setup *u, const char *boundary, int side, int rotation, int viscous,
                     const char *plasticity, int switching)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", boundary);
    qf_mca_config_set_string(&c, "plasticity", plasticity);
    c.pair_switching = switching;
    c.columns = side;
    c.rows = side;
    c.rotation = rotation;
    c.viscous_forces = viscous;
    c.velocity_noise = 1.0;
    c.ramp_time = 0;
    char msg[QF_ERROR_MESSAGE_SIZE];
    u->m = NULL;
    if (qf_mca_create(&c, &u->m, msg, sizeof msg) != QF_OK) {
        fprintf(stderr, "bench_mca: %s\n", msg);
        return 1;
    }
    u->n = (double)side * side;
    u->steps = (uint64_t)fmax(20, 2e7 / u->n);
    if (qf_mca_step(u->m, u->steps / 10) != QF_OK) { /* warm-up */
        fprintf(stderr, "bench_mca: %s\n", qf_mca_last_error(u->m));
        return 1;
    }
    return 0;
}

static int make(setup *u, const char *boundary, int side, int rotation, int viscous)
{
    return make_with(u, boundary, side, rotation, viscous, "none", 0);
}

/* Timed call r of set-up u. */
static int time_call(setup *u, int r)
{
    double t0 = now(), c0 = cpu_now();
    qf_status s = qf_mca_step(u->m, u->steps);
    u->wall[r] = u->n * (double)u->steps / (now() - t0);
    u->cpu[r] = u->n * (double)u->steps / (cpu_now() - c0);
    if (s != QF_OK) {
        fprintf(stderr, "bench_mca: %s\n", qf_mca_last_error(u->m));
        return 1;
    }
    return 0;
}

static double median(double *v)
{
    qsort(v, REPEATS, sizeof v[0], cmp_double);
    return v[REPEATS / 2];
}

/* Times the set-ups round-robin (call r of every set-up before call r + 1 of any), so that a
 * change of the shared machine's load hits them all alike. */
static int time_all(setup *u, int count)
{
    for (int r = 0; r < REPEATS; r++)
        for (int k = 0; k < count; k++)
            if (time_call(&u[k], r))
                return 1;
    return 0;
}

static void destroy_all(setup *u, int count)
{
    for (int k = 0; k < count; k++)
        qf_mca_destroy(u[k].m);
}

/* The slope of log(N / rate) against log(N): the exponent of the cost per step in N. */
static double cost_exponent(const double *n, const double *rate, int count)
{
    double mx = 0, my = 0, sxx = 0, sxy = 0;
    for (int k = 0; k < count; k++) {
        mx += log(n[k]) / count;
        my += log(n[k] / rate[k]) / count;
    }
    for (int k = 0; k < count; k++) {
        double dx = log(n[k]) - mx;
        sxx += dx * dx;
        sxy += dx * (log(n[k] / rate[k]) - my);
    }
    return sxy / sxx;
}

/* The friction set-up at N = 2500 ... 160000 (or the sides given) with plasticity and pair
 * switching off and on (radial_return, pair; each without and with switching), timed
 * round-robin in one run: the ratio of each rate to the elastic one and the exponent of each. */
#define PLASTICITY_KINDS 5
static int plasticity_cost(int argc, char **argv)
{
    enum { MAX_SIZES = 8 };
    static const struct {
        const char *plasticity;
        int switching;
        const char *name;
    } kinds[PLASTICITY_KINDS] = {{"none", 0, "none"},
                                 {"radial_return", 0, "radial_return"},
                                 {"radial_return", 1, "+ switching"},
                                 {"pair", 0, "pair"},
                                 {"pair", 1, "+ switching"}};
    int sides[MAX_SIZES] = {50, 100, 200, 400}, sizes = 4;
    if (argc > 2 + MAX_SIZES) {
        fprintf(stderr, "bench_mca: %d sides: at most %d\n", argc - 2, MAX_SIZES);
        return 2;
    }
    if (argc > 2) { /* bench_mca plasticity SIDE ... */
        sizes = argc - 2;
        for (int k = 0; k < sizes; k++)
            if ((sides[k] = atoi(argv[2 + k])) < 4) {
                fprintf(stderr, "bench_mca: side %s: must be >= 4\n", argv[2 + k]);
                return 2;
            }
    }
    setup u[MAX_SIZES * PLASTICITY_KINDS] = {{0}};
    int bad = 0, count = sizes * PLASTICITY_KINDS;
    for (int k = 0; k < count && !bad; k++)
        bad = make_with(&u[k], "friction", sides[k / PLASTICITY_KINDS], 1, 1,
                        kinds[k % PLASTICITY_KINDS].plasticity,
                        kinds[k % PLASTICITY_KINDS].switching);
    if (bad || time_all(u, count)) {
        destroy_all(u, count);
        return 1;
    }
    printf("plasticity and pair switching, friction set-up (automaton-steps/s, CPU, medians of "
           "%d calls, round-robin):\n",
           REPEATS);
    double n[MAX_SIZES], rate[PLASTICITY_KINDS][MAX_SIZES];
    for (int k = 0; k < sizes; k++) {
        setup *off = &u[PLASTICITY_KINDS * k];
        n[k] = off->n;
        rate[0][k] = median(off->cpu);
        printf("  N = %6.0f: none %.3g (wall %.3g), %.0f bytes/automaton\n", n[k], rate[0][k],
               median(off->wall), qf_mca_testing_bytes(off->m) / n[k]);
        for (int q = 1; q < PLASTICITY_KINDS; q++) {
            setup *on = &u[PLASTICITY_KINDS * k + q];
            qf_mca_stats st = {.struct_size = sizeof st};
            qf_mca_stats_get(on->m, &st);
            rate[q][k] = median(on->cpu);
            printf("    %-13s %.3g (wall %.3g): %.2f x, %.0f bytes/automaton, %.3g switches "
                   "per step\n",
                   kinds[q].name, rate[q][k], median(on->wall), rate[q][k] / rate[0][k],
                   qf_mca_testing_bytes(on->m) / n[k],
                   (double)(st.pair_breaks + st.pair_welds) / (double)st.steps);
        }
    }
    if (sizes > 1) {
        printf("  CPU cost per step ~ N^%.3f (none)", cost_exponent(n, rate[0], sizes));
        for (int q = 1; q < PLASTICITY_KINDS; q++)
            printf(", N^%.3f (%s%s)", cost_exponent(n, rate[q], sizes), kinds[q].plasticity,
                   kinds[q].switching ? " + switching" : "");
        printf("\n");
    }
    destroy_all(u, count);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "run") == 0)
        return run_one(argc, argv);
    if (argc > 1 && strcmp(argv[1], "plasticity") == 0)
        return plasticity_cost(argc, argv);
    int sides[] = {50, 100, 200, 400};
    setup u[8] = {{0}}; /* destroying a NULL handle is a no-op */
    double nk[4], rates[4];
    printf("friction set-up, rotation and viscosity on (medians of %d calls, round-robin over "
           "N; wall and CPU):\n",
           REPEATS);
    int bad = 0;
    for (int k = 0; k < 4 && !bad; k++)
        bad = make(&u[k], "friction", sides[k], 1, 1);
    if (bad || time_all(u, 4)) {
        destroy_all(u, 4);
        return 1;
    }
    for (int k = 0; k < 4; k++) {
        double n = u[k].n, rate = median(u[k].wall), cpu = median(u[k].cpu);
        printf("  N = %6.0f: %.3g automaton-steps/s (CPU %.3g), %.3g s per step, %.0f "
               "bytes/automaton\n",
               n, rate, cpu, n / cpu, qf_mca_testing_bytes(u[k].m) / n);
        nk[k] = n;
        rates[k] = cpu;
    }
    destroy_all(u, 4);
    printf("  CPU cost per step ~ N^%.3f (fit over N = 2500 ... 160000)\n",
           cost_exponent(nk, rates, 4));
    printf("feature cost at N = 10000 (automaton-steps/s, round-robin):\n");
    const char *b[] = {"friction", "periodic"};
    int count = 0;
    for (int bi = 0; bi < 2 && !bad; bi++)
        for (int rot = 1; rot >= 0 && !bad; rot--)
            for (int vis = 1; vis >= 0 && !bad; vis--)
                bad = make(&u[count++], b[bi], 100, rot, vis);
    if (bad || time_all(u, count)) {
        destroy_all(u, count);
        return 1;
    }
    for (int k = 0; k < count; k++)
        printf("  %-8s rotation %d viscous %d: %.3g (CPU %.3g)\n", b[k / 4], 1 - (k / 2) % 2,
               1 - k % 2, median(u[k].wall), median(u[k].cpu));
    destroy_all(u, count);
    return plasticity_cost(0, NULL);
}
