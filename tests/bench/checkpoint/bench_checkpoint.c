/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Checkpoint cost: for chains, surfaces and MCA domains of several sizes, the median of 5 saves into a
 * buffer, atomic saves to a file (flushed to disk), and loads from the buffer, with the size
 * per sheet, height point or automaton. Results: docs/performance.md ("Checkpoints").
 *
 *   bench_checkpoint [DIR]     (DIR: where the files are written, default ".")
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "quasifluid/quasifluid.h"

#define REPEATS 5

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v)
{
    qsort(v, REPEATS, sizeof *v, by_value);
    return v[REPEATS / 2];
}

/* One model's save and load calls, as the benchmark uses them. */
typedef struct ops {
    qf_status (*save)(void *h, void *buf, size_t cap, size_t *size);
    qf_status (*save_file)(void *h, const char *path);
    qf_status (*load)(const void *data, size_t size, void **out);
    void (*destroy)(void *h);
} ops;

static qf_status chain_save(void *h, void *b, size_t c, size_t *s) { return qf_chain_save(h, b, c, s); }
static qf_status chain_save_file(void *h, const char *p) { return qf_chain_save_file(h, p); }
static qf_status chain_load(const void *d, size_t s, void **o)
{
    return qf_chain_load(d, s, (qf_chain **)o, NULL, 0);
}
static void chain_destroy(void *h) { qf_chain_destroy(h); }
static qf_status surface_save(void *h, void *b, size_t c, size_t *s) { return qf_surface_save(h, b, c, s); }
static qf_status surface_save_file(void *h, const char *p) { return qf_surface_save_file(h, p); }
static qf_status surface_load(const void *d, size_t s, void **o)
{
    return qf_surface_load(d, s, (qf_surface **)o, NULL, 0);
}
static void surface_destroy(void *h) { qf_surface_destroy(h); }
static qf_status mca_save(void *h, void *b, size_t c, size_t *s) { return qf_mca_save(h, b, c, s); }
static qf_status mca_save_file(void *h, const char *p) { return qf_mca_save_file(h, p); }
static qf_status mca_load(const void *d, size_t s, void **o)
{
    return qf_mca_load(d, s, (qf_mca **)o, NULL, 0);
}
static void mca_destroy(void *h) { qf_mca_destroy(h); }

static int measure(const char *what, double units, const char *unit, void *h, const ops *o,
                   const char *path)
{
    size_t size = 0;
    if (o->save(h, NULL, 0, &size) != QF_OK)
        return 1;
    void *buf = malloc(size);
    if (buf == NULL)
        return 1;
    double t_save[REPEATS], t_file[REPEATS], t_load[REPEATS];
    for (int r = 0; r < REPEATS; r++) {
        double t0 = now();
        if (o->save(h, buf, size, &size) != QF_OK)
            return 1;
        double t1 = now();
        if (o->save_file(h, path) != QF_OK)
            return 1;
        double t2 = now();
        void *loaded = NULL;
        if (o->load(buf, size, &loaded) != QF_OK)
            return 1;
        double t3 = now();
        o->destroy(loaded);
        t_save[r] = t1 - t0;
        t_file[r] = t2 - t1;
        t_load[r] = t3 - t2;
    }
    printf("%-22s %10zu bytes %7.2f bytes/%s  save %8.2f ms  file %8.2f ms  load %8.2f ms\n",
           what, size, (double)size / units, unit, 1e3 * median(t_save), 1e3 * median(t_file),
           1e3 * median(t_load));
    free(buf);
    unlink(path);
    return 0;
}

int main(int argc, char **argv)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/bench_checkpoint.qfck", argc > 1 ? argv[1] : ".");
    const ops chain = {chain_save, chain_save_file, chain_load, chain_destroy};
    const ops surface = {surface_save, surface_save_file, surface_load, surface_destroy};
    const long layers[] = {1000, 10000, 160000};
    for (size_t k = 0; k < sizeof layers / sizeof *layers; k++) {
        qf_chain_config cfg;
        qf_chain_config_init(&cfg);
        qf_chain_config_set(&cfg, "layers", (double)layers[k]);
        qf_chain *c = NULL;
        if (qf_chain_create(&cfg, &c, NULL, 0) != QF_OK || qf_chain_step(c, 10) != QF_OK)
            return 1;
        char what[64];
        snprintf(what, sizeof what, "chain N = %ld", layers[k]);
        if (measure(what, (double)layers[k] + 1, "sheet", c, &chain, path) != 0)
            return 1;
        qf_chain_destroy(c);
    }
    const long sides[] = {256, 1024};
    for (size_t k = 0; k < sizeof sides / sizeof *sides; k++) {
        qf_surface_config cfg;
        qf_surface_config_init(&cfg);
        qf_surface_config_set(&cfg, "dimension", 2);
        qf_surface_config_set(&cfg, "points", (double)sides[k]);
        qf_surface *s = NULL;
        if (qf_surface_create(&cfg, &s, NULL, 0) != QF_OK || qf_surface_step(s, 2) != QF_OK)
            return 1;
        char what[64];
        snprintf(what, sizeof what, "surface %ld x %ld", sides[k], sides[k]);
        if (measure(what, (double)sides[k] * (double)sides[k], "point", s, &surface, path) != 0)
            return 1;
        qf_surface_destroy(s);
    }
    const ops mca = {mca_save, mca_save_file, mca_load, mca_destroy};
    const long sides_mca[] = {100, 400}; /* 10 000 and 160 000 automata */
    for (size_t k = 0; k < sizeof sides_mca / sizeof *sides_mca; k++) {
        qf_mca_config cfg;
        qf_mca_config_init(&cfg);
        qf_mca_config_set(&cfg, "columns", (double)sides_mca[k]);
        qf_mca_config_set(&cfg, "rows", (double)sides_mca[k]);
        qf_mca *m = NULL;
        if (qf_mca_create(&cfg, &m, NULL, 0) != QF_OK || qf_mca_step(m, 2) != QF_OK)
            return 1;
        char what[64];
        snprintf(what, sizeof what, "mca %ld x %ld", sides_mca[k], sides_mca[k]);
        if (measure(what, (double)sides_mca[k] * (double)sides_mca[k], "automaton", m, &mca,
                    path) != 0)
            return 1;
        qf_mca_destroy(m);
    }
    return 0;
}
