/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Benchmarks of the sheet chain (meson benchmark, never part of `meson test`):
 *
 *   throughput  layer-steps per second of each integrator at N = 100 ... 100 000, and the
 *               same arithmetic as a plain C loop (naive, libm sin) measured in the same run;
 *   workprec    error of the final state and of the layer depth against a tight rk8pd
 *               reference versus time, on an overdamped (non-chaotic) case;
 *   hash LEVEL  prints the state hash of a fixed verlet run (compared across builds by
 *               check_bits.py: the kernel's clones must give identical bits);
 *   count WHAT N STEPS  a fixed amount of work (WHAT = integrator or plain) for callgrind.
 *
 * Markdown tables go to stdout, machine-readable rows to the CSV file (--csv FILE). Every
 * throughput timing is the median of REPS repetitions, each at least MIN_REP_S long, in wall
 * and in CPU time. Results: docs/performance.md.
 *
 * Usage: bench_chain [--quick] [--csv FILE] [--wp-damping A] [--wp-velocity V]
 *                    [--wp-horizon T] [throughput|workprec|all]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "quasifluid/qf_chain.h"

#define REPS 5
#define MIN_REP_S 0.2
/* A combination whose single rep would exceed this is skipped (and reported). */
#define MAX_REP_S 6.0

static FILE *csv;
static int quick;
/* Damping of the benchmark case (between sheets and to the base), Pa*s/m. */
static double case_damping = 0.5;
static double case_velocity = 0.5; /* top velocity, m/s */

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU time of the process: unlike wall time it does not count the time the scheduler gives
 * to other programs on a shared machine. */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The reference case of the benchmarks (also the scipy peer's case): reduced units
 * m = f0 = k = 1, damping case_damping (0.5; also to the base), top driven at 0.5 with no ramp, sinusoidal
 * base interface, at rest at t = 0 plus seeded displacements of up to `noise`. */
static qf_chain *make_chain(const char *integrator, long layers, double dt, double rtol,
                            double duration, double noise)
{
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    int bad = 0;
    bad |= qf_chain_config_set(&cfg, "layers", (double)layers) != QF_OK;
    bad |= qf_chain_config_set(&cfg, "damping", case_damping) != QF_OK;
    bad |= qf_chain_config_set(&cfg, "bottom_damping", case_damping) != QF_OK;
    bad |= qf_chain_config_set_string(&cfg, "bottom_interface", "sinusoid") != QF_OK;
    bad |= qf_chain_config_set(&cfg, "velocity", case_velocity) != QF_OK;
    bad |= qf_chain_config_set(&cfg, "ramp_time", 0.0) != QF_OK;
    bad |= qf_chain_config_set_string(&cfg, "integrator", integrator) != QF_OK;
    if (!isnan(dt)) /* NaN: automatic (the adaptive integrators step freely) */
        bad |= qf_chain_config_set(&cfg, "dt", dt) != QF_OK;
    bad |= qf_chain_config_set(&cfg, "duration", duration) != QF_OK;
    bad |= qf_chain_config_set(&cfg, "average_time", duration) != QF_OK;
    bad |= qf_chain_config_set(&cfg, "initial_noise", noise) != QF_OK;
    if (rtol > 0) {
        bad |= qf_chain_config_set(&cfg, "rtol", rtol) != QF_OK;
        bad |= qf_chain_config_set(&cfg, "atol", 1e-3 * rtol) != QF_OK;
    }
    if (bad) {
        fprintf(stderr, "config: %s\n", qf_chain_config_last_error(&cfg));
        return NULL;
    }
    qf_chain *c = NULL;
    char msg[256];
    if (qf_chain_create(&cfg, &c, msg, sizeof msg) != QF_OK) {
        fprintf(stderr, "create %s N=%ld: %s\n", integrator, layers, msg);
        return NULL;
    }
    return c;
}

#define THROUGHPUT_NOISE 1.0

/* The initial positions (sheets 0..N) of the throughput case, from the library's seeded
 * noise, so that the plain loop starts where the chain does. */
static double *initial_positions(long n)
{
    qf_chain *c = make_chain("verlet", n, 0.05, 0, 1e9, THROUGHPUT_NOISE);
    double *x = c ? malloc((size_t)(n + 1) * sizeof *x) : NULL;
    size_t got = 0;
    if (x && qf_chain_copy_array(c, QF_CHAIN_POSITIONS, x, (size_t)n + 1, &got) != QF_OK) {
        free(x);
        x = NULL;
    }
    qf_chain_destroy(c);
    return x;
}

/* The 1-minute load average (how busy the shared machine was), as text. */
static const char *load_average(void)
{
    static char text[32] = "unknown";
    FILE *f = fopen("/proc/loadavg", "r");
    if (f) {
        if (fscanf(f, "%31s", text) != 1)
            strcpy(text, "unknown");
        fclose(f);
    }
    return text;
}

/* ---- the plain C loop: the same eq. (2) forces and the same corrected Verlet update,
 * written the obvious way with libm sin; sheet 0 is the driven top, N the last sheet. ---- */
typedef struct plain {
    size_t n;
    double h, t, *x, *v, *a, *s, *c, *vh, *vs;
} plain;

static double plain_damping(const plain *p, const double *u, size_t i)
{
    double above = 0.5 * (u[i - 1] - u[i]);
    double below = i == p->n ? 0.5 * u[i] : 0.5 * (u[i] - u[i + 1]);
    return above - below;
}

/* One sine per interface (s_i between sheets i and i+1, s_N to the base), as the kernel. */
static void plain_conservative(plain *p)
{
    for (size_t i = 0; i < p->n; i++)
        p->s[i] = sin(p->x[i] - p->x[i + 1]);
    p->s[p->n] = sin(p->x[p->n]);
    for (size_t i = 1; i <= p->n; i++)
        p->c[i] = p->s[i - 1] - p->s[i];
}

static void plain_step(plain *p)
{
    size_t n = p->n;
    double h = p->h;
    for (size_t i = 1; i <= n; i++) {
        p->vh[i] = p->v[i] + 0.5 * h * p->a[i];
        p->x[i] += h * p->vh[i];
    }
    p->t += h;
    p->x[0] = 0.5 * p->t;
    p->vh[0] = p->vs[0] = p->v[0] = 0.5;
    plain_conservative(p);
    for (size_t i = 1; i <= n; i++)
        p->vs[i] = p->vh[i] + 0.5 * h * (p->c[i] + plain_damping(p, p->vh, i));
    for (size_t i = 1; i <= n; i++)
        p->v[i] = p->vh[i] + 0.5 * h * (p->c[i] + plain_damping(p, p->vs, i));
    for (size_t i = 1; i <= n; i++)
        p->a[i] = p->c[i] + plain_damping(p, p->v, i);
}

/* Starts the plain loop from the chain's initial positions (x0: sheets 0..N). */
static int plain_init(plain *p, size_t n, double h, const double *x0)
{
    p->n = n;
    p->h = h;
    p->t = 0;
    double **arr[] = {&p->x, &p->v, &p->a, &p->s, &p->c, &p->vh, &p->vs};
    for (size_t j = 0; j < sizeof arr / sizeof *arr; j++) {
        *arr[j] = calloc(n + 2, sizeof(double));
        if (*arr[j] == NULL)
            return -1;
    }
    memcpy(p->x, x0, (n + 1) * sizeof *x0);
    p->v[0] = 0.5;
    plain_conservative(p);
    for (size_t i = 1; i <= n; i++)
        p->a[i] = p->c[i] + plain_damping(p, p->v, i);
    return 0;
}

static void plain_free(plain *p)
{
    free(p->x);
    free(p->v);
    free(p->a);
    free(p->s);
    free(p->c);
    free(p->vh);
    free(p->vs);
}

/* Largest position difference between the plain loop and the library's verlet after
 * `steps` steps from the same start. */
static double same_arithmetic_gap(long n, unsigned long long steps)
{
    double *x0 = initial_positions(n);
    qf_chain *c = make_chain("verlet", n, 0.05, 0, 1e9, THROUGHPUT_NOISE);
    double *x = malloc((size_t)(n + 1) * sizeof *x), gap = NAN;
    plain p = {0};
    size_t got;
    if (x0 && c && x && plain_init(&p, (size_t)n, 0.05, x0) == 0 &&
        qf_chain_step(c, steps) == QF_OK &&
        qf_chain_copy_array(c, QF_CHAIN_POSITIONS, x, (size_t)n + 1, &got) == QF_OK) {
        for (unsigned long long i = 0; i < steps; i++)
            plain_step(&p);
        gap = 0;
        for (long i = 0; i <= n; i++)
            gap = fmax(gap, fabs(x[i] - p.x[i]));
    }
    plain_free(&p);
    free(x0);
    free(x);
    qf_chain_destroy(c);
    return gap;
}

/* ---- throughput ---- */
typedef struct timing {
    double median_s, min_s, max_s; /* wall time */
    double cpu_median_s;            /* CPU time */
    unsigned long long steps; /* per repetition */
    unsigned long long internal; /* internal steps per repetition */
} timing;

static double last_cpu_s; /* CPU time of the last run_block */

/* Times `steps` steps of the chain (or the plain loop when c is NULL): returns the wall
 * time, leaves the CPU time in last_cpu_s. */
static double run_block(qf_chain *c, plain *p, unsigned long long steps, int *failed)
{
    double c0 = cpu_now(), t0 = now();
    if (c) {
        if (qf_chain_step(c, steps) != QF_OK) {
            fprintf(stderr, "step: %s\n", qf_chain_last_error(c));
            *failed = 1;
        }
    } else {
        for (unsigned long long i = 0; i < steps; i++)
            plain_step(p);
    }
    double wall = now() - t0;
    last_cpu_s = cpu_now() - c0;
    return wall;
}

static uint64_t internal_steps(qf_chain *c)
{
    qf_chain_stats st;
    st.struct_size = sizeof st;
    qf_chain_stats_get(c, &st);
    return st.internal_steps;
}

/* Calibrates the step count so one rep lasts >= MIN_REP_S, then times REPS reps.
 * Returns 0, or 1 when skipped (too slow), -1 on failure. */
static int measure(qf_chain *c, plain *p, timing *t)
{
    int failed = 0;
    unsigned long long steps = 1;
    double el = run_block(c, p, 1, &failed); /* warm-up and first estimate */
    if (failed)
        return -1;
    if (el > MAX_REP_S / 2)
        return 1;
    while (el < MIN_REP_S) {
        double grow = el > 0 ? 1.3 * MIN_REP_S / el : 10.0;
        steps = (unsigned long long)ceil((double)steps * (grow > 10 ? 10 : grow));
        if (steps < 1)
            steps = 1;
        el = run_block(c, p, steps, &failed);
        if (failed)
            return -1;
    }
    if (el > MAX_REP_S)
        return 1;
    double r[REPS], cpu[REPS];
    uint64_t before = 0;
    for (int attempt = 0; attempt < 4; attempt++) {
        before = c ? internal_steps(c) : 0;
        for (int i = 0; i < REPS; i++) {
            r[i] = run_block(c, p, steps, &failed);
            cpu[i] = last_cpu_s;
            if (failed)
                return -1;
        }
        double shortest = r[0];
        for (int i = 1; i < REPS; i++)
            shortest = fmin(shortest, r[i]);
        if (shortest >= MIN_REP_S)
            break;
        /* the calibration included a costly start (adaptive step-size search, first
         * Jacobian): lengthen the reps and time again */
        steps = (unsigned long long)ceil((double)steps * 1.3 * MIN_REP_S /
                                         (shortest > 0 ? shortest : 1e-3 * MIN_REP_S));
    }
    t->steps = steps;
    t->internal = c ? (internal_steps(c) - before) / REPS : steps;
    t->min_s = r[0];
    t->max_s = r[0];
    for (int i = 1; i < REPS; i++) {
        t->min_s = fmin(t->min_s, r[i]);
        t->max_s = fmax(t->max_s, r[i]);
    }
    t->median_s = median(r, REPS);
    t->cpu_median_s = median(cpu, REPS);
    return 0;
}

/* One long-format CSV row: section, integrator, N, dt (or rtol), metric, value. */
static void csv_row(const char *section, const char *integrator, long n, double param,
                    const char *metric, double value)
{
    fprintf(csv, "%s,%s,%ld,%g,%s,%.6g\n", section, integrator, n, param, metric, value);
}

static void csv_timing(const char *integrator, long n, double dt, const timing *t, double ns,
                       double cpu_ns)
{
    csv_row("throughput", integrator, n, dt, "cpu_median_s", t->cpu_median_s);
    csv_row("throughput", integrator, n, dt, "cpu_ns_per_layer_step", cpu_ns);
    csv_row("throughput", integrator, n, dt, "repetitions", REPS);
    csv_row("throughput", integrator, n, dt, "steps_per_rep", (double)t->steps);
    csv_row("throughput", integrator, n, dt, "internal_steps_per_rep", (double)t->internal);
    csv_row("throughput", integrator, n, dt, "median_s", t->median_s);
    csv_row("throughput", integrator, n, dt, "min_s", t->min_s);
    csv_row("throughput", integrator, n, dt, "max_s", t->max_s);
    csv_row("throughput", integrator, n, dt, "ns_per_layer_step", ns);
    csv_row("throughput", integrator, n, dt, "layer_steps_per_s", 1e9 / ns);
}

static const char *const integrators[] = {"verlet", "rk4", "rkf45", "rk8pd", "msbdf", "dop853"};
#define N_INTEGRATORS 6

static void throughput(void)
{
    static const long sizes[] = {100, 1000, 10000, 100000};
    const double dt = 0.05; /* output interval for the adaptive ones */
    /* Displacements of up to THROUGHPUT_NOISE rad: every sine argument is generic (libm's sin
     * has fast paths for tiny arguments, which a chain at rest would hit). */
    printf("## Throughput (case: m=f0=k=1, damping 0.5, V=0.5, dt=%g)\n\n", dt);
    printf("Median of %d repetitions, each >= %.1f s. Layer-steps = N x internal steps.\n\n",
           REPS, MIN_REP_S);
    printf("Wall time is what a user waits; CPU time excludes the time the shared machine gave "
           "to other programs (load average at start: %s).\n\n", load_average());
    printf("| integrator | N | steps/rep | internal/rep | median wall s | ns/layer-step (wall) "
           "| layer-steps/s (wall) | min..max wall s | ns/layer-step (CPU) |\n"
           "|---|---|---|---|---|---|---|---|---|\n");
    double plain_ns[4] = {0}, verlet_ns[4] = {0}, plain_cpu[4] = {0}, verlet_cpu[4] = {0};
    for (int k = 0; k < 4; k++) {
        plain p = {0};
        timing t;
        double *x0 = initial_positions(sizes[k]);
        int ok = x0 && plain_init(&p, (size_t)sizes[k], dt, x0) == 0;
        free(x0);
        if (ok && measure(NULL, &p, &t) == 0) {
            double ns = 1e9 * t.median_s / ((double)t.steps * (double)sizes[k]);
            double cpu_ns = 1e9 * t.cpu_median_s / ((double)t.steps * (double)sizes[k]);
            plain_ns[k] = ns;
            plain_cpu[k] = cpu_ns;
            printf("| plain C loop (libm sin) | %ld | %llu | %llu | %.4f | %.3f | %.4g | "
                   "%.4f..%.4f | %.3f |\n",
                   sizes[k], t.steps, t.steps, t.median_s, ns, 1e9 / ns, t.min_s, t.max_s,
                   cpu_ns);
            csv_timing("plain", sizes[k], dt, &t, ns, cpu_ns);
        }
        plain_free(&p);
    }
    for (int i = 0; i < N_INTEGRATORS; i++) {
        for (int k = 0; k < 4; k++) {
            long n = sizes[k];
            if (strcmp(integrators[i], "msbdf") == 0 && n > 1000) {
                printf("| %s | %ld | skipped: msbdf is limited to <= 1000 layers | | | | | | |\n",
                       integrators[i], n);
                continue;
            }
            if (quick && n > 10000 && i > 0)
                continue;
            qf_chain *c =
                make_chain(integrators[i], n, dt, i >= 2 ? 1e-6 : 0, 1e9, THROUGHPUT_NOISE);
            timing t;
            int r = c ? measure(c, NULL, &t) : -1;
            if (r == 1)
                printf("| %s | %ld | skipped: one step interval takes > %.0f s | | | | | | |\n",
                       integrators[i], n, MAX_REP_S / 2);
            if (r == 0) {
                double ns = 1e9 * t.median_s / ((double)t.internal * (double)n);
                double cpu_ns = 1e9 * t.cpu_median_s / ((double)t.internal * (double)n);
                if (i == 0) {
                    verlet_ns[k] = ns;
                    verlet_cpu[k] = cpu_ns;
                }
                printf("| %s | %ld | %llu | %llu | %.4f | %.3f | %.4g | %.4f..%.4f | %.3f |\n",
                       integrators[i], n, t.steps, t.internal, t.median_s, ns, 1e9 / ns,
                       t.min_s, t.max_s, cpu_ns);
                csv_timing(integrators[i], n, dt, &t, ns, cpu_ns);
            }
            qf_chain_destroy(c);
        }
    }
    /* the plain loop does the same arithmetic: after 200 steps at N = 1000 it must agree with
     * the kernel to rounding (the sines differ by < 2 ulp) */
    double gap = same_arithmetic_gap(1000, 200);
    printf("\nPlain loop against the kernel after 200 steps at N = 1000: max |x_plain - x_verlet|"
           " = %.3g (rounding of the two sines only).\n", gap);
    csv_row("check", "plain_vs_verlet", 1000, dt, "max_abs_x_difference", gap);
    printf("\n## Verlet against the plain C loop (same run)\n\n| N | verlet ns (wall) | plain "
           "ns (wall) | plain/verlet (wall) | verlet ns (CPU) | plain ns (CPU) | plain/verlet "
           "(CPU) |\n|---|---|---|---|---|---|---|\n");
    for (int k = 0; k < 4; k++)
        if (verlet_ns[k] > 0 && plain_ns[k] > 0) {
            printf("| %ld | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f |\n", sizes[k],
                   verlet_ns[k], plain_ns[k], plain_ns[k] / verlet_ns[k], verlet_cpu[k],
                   plain_cpu[k], plain_cpu[k] / verlet_cpu[k]);
            csv_row("ratio", "verlet", sizes[k], dt, "plain_over_verlet_wall",
                    plain_ns[k] / verlet_ns[k]);
            csv_row("ratio", "verlet", sizes[k], dt, "plain_over_verlet_cpu",
                    plain_cpu[k] / verlet_cpu[k]);
        }
    printf("\n");
}

/* ---- work-precision ---- */
typedef struct final_state {
    double *x;
    double depth, wall, cpu;
    size_t n1;
} final_state;

static int run_to_end(const char *integrator, long n, double dt, double rtol, double horizon,
                      final_state *out)
{
    qf_chain *c = make_chain(integrator, n, dt, rtol, horizon, 0.0);
    if (c == NULL)
        return -1;
    double t0 = now(), c0 = cpu_now();
    qf_status s = qf_chain_run(c);
    out->wall = now() - t0;
    out->cpu = cpu_now() - c0;
    if (s != QF_OK) {
        fprintf(stderr, "%s: %s\n", integrator, qf_chain_last_error(c));
        qf_chain_destroy(c);
        return -1;
    }
    qf_chain_copy_array(c, QF_CHAIN_POSITIONS, NULL, 0, &out->n1);
    out->x = malloc(out->n1 * sizeof *out->x);
    qf_observation o;
    o.struct_size = sizeof o;
    qf_chain_observe(c, &o);
    out->depth = o.layer_depth;
    qf_chain_copy_array(c, QF_CHAIN_POSITIONS, out->x, out->n1, &out->n1);
    qf_chain_destroy(c);
    return 0;
}

/* --wp-damping, --wp-velocity, --wp-horizon */
static double wp_damping = 5.0, wp_velocity = 5.0, wp_horizon = 40.0;

static void workprec(void)
{
    /* Default: overdamped (damping 5, no chaos: rk8pd at rtol 1e-11 and 1e-12 agree to
     * 1e-11), so the errors measure the integrators, not the divergence of trajectories;
     * V = 5 over a horizon of 40 shears a layer of 13 interfaces, so that the layer depth
     * is not trivially 0.
     * N = 100 keeps the implicit msbdf (dense 2N x 2N Jacobian) to a fraction of a second. */
    const long n = 100;
    const double horizon = wp_horizon;
    case_damping = wp_damping;
    case_velocity = wp_velocity;
    final_state ref;
    /* The tight reference: rk8pd at rtol 1e-12, stepping freely. */
    if (run_to_end("rk8pd", n, NAN, 1e-12, horizon, &ref) != 0)
        return;
    /* Its own error estimate: against rtol 1e-11 (should be far below every row). */
    final_state chk;
    double ref_err = NAN;
    if (run_to_end("rk8pd", n, NAN, 1e-11, horizon, &chk) == 0) {
        ref_err = 0;
        for (size_t i = 0; i < ref.n1; i++)
            ref_err = fmax(ref_err, fabs(chk.x[i] - ref.x[i]));
        free(chk.x);
    }
    printf("## Work-precision (N = %ld, damping %g, V = %g, horizon %g: the top moved %g)\n\n",
           n, wp_damping, wp_velocity, horizon, wp_velocity * horizon);
    printf("Reference: rk8pd rtol 1e-12 (%.3g s; differs from rtol 1e-11 by %.2g), layer depth "
           "%g (sliding interfaces over the whole run). Error = max over sheets of "
           "|x - x_ref|. Times: median of >= %d runs (more until 0.3 s in all, at most 50; "
           "one run when it alone takes > 1 s).\n\n",
           ref.wall, ref_err, ref.depth, REPS);
    printf("| integrator | dt or rtol | runs | median wall s | median CPU s | max abs x error "
           "| layer depth error |\n|---|---|---|---|---|---|---|\n");
    static const double dts[] = {0.1, 0.05, 0.025, 0.0125, 0.00625};
    static const double rtols[] = {1e-3, 1e-5, 1e-7, 1e-9, 1e-11};
    for (int i = 0; i < N_INTEGRATORS; i++) {
        int adaptive = i >= 2;
        for (int j = 0; j < 5; j++) {
            double dt = adaptive ? NAN : dts[j], rtol = adaptive ? rtols[j] : 0;
            if (quick && j > 2)
                continue;
            double walls[50], cpus[50], total = 0;
            int reps = 0, ok = 1;
            final_state f = {0};
            while (reps < 50) {
                free(f.x);
                f.x = NULL;
                if (run_to_end(integrators[i], n, dt, rtol, horizon, &f) != 0) {
                    ok = 0;
                    break;
                }
                walls[reps] = f.wall;
                cpus[reps++] = f.cpu;
                total += f.wall;
                if (f.wall > 1.0 || (reps >= REPS && total > 0.3))
                    break;
            }
            if (!ok) {
                printf("| %s | %g | failed or refused (see stderr) | | | | |\n",
                       integrators[i], adaptive ? rtol : dt);
                continue;
            }
            double err = 0;
            for (size_t s = 0; s < f.n1; s++)
                err = fmax(err, fabs(f.x[s] - ref.x[s]));
            double wall = median(walls, reps), cpu = median(cpus, reps);
            printf("| %s | %s %g | %d | %.3g | %.3g | %.3e | %g |\n", integrators[i],
                   adaptive ? "rtol" : "dt", adaptive ? rtol : dt, reps, wall, cpu, err,
                   fabs(f.depth - ref.depth));
            double par = adaptive ? rtol : dt;
            csv_row("workprec", integrators[i], n, par, "repetitions", reps);
            csv_row("workprec", integrators[i], n, par, "wall_s", wall);
            csv_row("workprec", integrators[i], n, par, "cpu_s", cpu);
            csv_row("workprec", integrators[i], n, par, "max_abs_x_error", err);
            csv_row("workprec", integrators[i], n, par, "layer_depth_error",
                    fabs(f.depth - ref.depth));
            free(f.x);
        }
    }
    free(ref.x);
    case_damping = 0.5;
    case_velocity = 0.5;
    printf("\n");
}

/* A fixed verlet run whose state hash must not depend on the kernel clone. `level` names
 * the instruction set the kernel of this executable was compiled for: exit 77 (skip) if
 * this CPU lacks it. */
static int hash(const char *level)
{
#if defined(__x86_64__) && defined(__GNUC__)
    __builtin_cpu_init();
    int has_v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                 __builtin_cpu_supports("bmi2");
    int has_v4 = has_v3 && __builtin_cpu_supports("avx512f") &&
                 __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
                 __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512cd");
    if ((strcmp(level, "x86-64-v3") == 0 && !has_v3) ||
        (strcmp(level, "x86-64-v4") == 0 && !has_v4)) {
        printf("unsupported\n");
        return 77;
    }
#else
    (void)level;
#endif
    /* Both drives and both base interfaces, sizes around the kernel's tile edges (512) and
     * its lags; one combined hash. */
    static const long sizes[] = {1, 2, 7, 511, 512, 513, 517, 1001, 1030};
    uint64_t combined = 1469598103934665603ull;
    for (size_t i = 0; i < sizeof sizes / sizeof *sizes; i++)
        for (int mode = 0; mode < 4; mode++) {
            qf_chain_config cfg;
            qf_chain_config_init(&cfg);
            cfg.units = QF_CHAIN_UNITS_REDUCED;
            int bad = qf_chain_config_set(&cfg, "layers", (double)sizes[i]) != QF_OK;
            bad |= qf_chain_config_set_string(&cfg, "drive",
                                              mode & 1 ? "stress" : "velocity") != QF_OK;
            bad |= qf_chain_config_set_string(&cfg, "bottom_interface",
                                              mode & 2 ? "spring" : "sinusoid") != QF_OK;
            bad |= qf_chain_config_set(&cfg, "shear_stress", 0.7) != QF_OK;
            bad |= qf_chain_config_set(&cfg, "velocity", 0.5) != QF_OK;
            bad |= qf_chain_config_set(&cfg, "ramp_time", 3.0) != QF_OK;
            bad |= qf_chain_config_set(&cfg, "initial_noise", THROUGHPUT_NOISE) != QF_OK;
            bad |= qf_chain_config_set(&cfg, "dt", 0.05) != QF_OK;
            qf_chain *c = NULL;
            if (bad || qf_chain_create(&cfg, &c, NULL, 0) != QF_OK ||
                qf_chain_step(c, 300) != QF_OK) {
                fprintf(stderr, "hash run N=%ld mode %d failed\n", sizes[i], mode);
                qf_chain_destroy(c);
                return 1;
            }
            uint64_t h;
            qf_chain_state_hash(c, &h);
            qf_chain_destroy(c);
            combined = (combined ^ h) * 1099511628211ull;
        }
    printf("%016llx\n", (unsigned long long)combined);
    return 0;
}

/* A fixed amount of work for instruction counting under callgrind:
 * `count WHAT N STEPS` with WHAT an integrator name or "plain". */
static int count(const char *what, long n, unsigned long long steps)
{
    if (strcmp(what, "plain") == 0) {
        plain p = {0};
        double *x0 = initial_positions(n);
        int r = x0 ? plain_init(&p, (size_t)n, 0.05, x0) : -1;
        free(x0);
        for (unsigned long long i = 0; r == 0 && i < steps; i++)
            plain_step(&p);
        printf("plain N=%ld steps=%llu x_N=%.17g\n", n, steps, r == 0 ? p.x[n] : NAN);
        plain_free(&p);
        return r != 0;
    }
    qf_chain *c = make_chain(what, n, 0.05, 1e-6, 1e9, THROUGHPUT_NOISE);
    if (c == NULL || qf_chain_step(c, steps) != QF_OK)
        return 1;
    printf("%s N=%ld steps=%llu internal=%llu\n", what, n, steps,
           (unsigned long long)internal_steps(c));
    qf_chain_destroy(c);
    return 0;
}

int main(int argc, char **argv)
{
    setvbuf(stdout, NULL, _IOLBF, 0); /* tables appear as they are measured */
    if (argc == 5 && strcmp(argv[1], "count") == 0)
        return count(argv[2], atol(argv[3]), strtoull(argv[4], NULL, 10));
    const char *mode = "all", *csv_path = "bench_chain.csv", *hash_level = "dispatched";
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0)
            quick = 1;
        else if (strcmp(argv[i], "--wp-damping") == 0 && i + 1 < argc)
            wp_damping = atof(argv[++i]);
        else if (strcmp(argv[i], "--wp-velocity") == 0 && i + 1 < argc)
            wp_velocity = atof(argv[++i]);
        else if (strcmp(argv[i], "--wp-horizon") == 0 && i + 1 < argc)
            wp_horizon = atof(argv[++i]);
        else if (strcmp(argv[i], "--csv") == 0 && i + 1 < argc)
            csv_path = argv[++i];
        else if (strcmp(argv[i], "hash") == 0 && i + 1 < argc)
            mode = argv[i], hash_level = argv[++i];
        else
            mode = argv[i];
    }
    if (strcmp(mode, "hash") == 0)
        return hash(hash_level);
    csv = fopen(csv_path, "w");
    if (csv == NULL) {
        perror(csv_path);
        return 1;
    }
    fprintf(csv, "section,integrator,N,dt_or_rtol,metric,value\n");
    int all = strcmp(mode, "all") == 0;
    if (all || strcmp(mode, "throughput") == 0)
        throughput();
    if (all || strcmp(mode, "workprec") == 0)
        workprec();
    fclose(csv);
    fprintf(stderr, "CSV written to %s\n", csv_path);
    return 0;
}
