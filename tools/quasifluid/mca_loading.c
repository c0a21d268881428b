/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The quasi-static loading test of `quasifluid mca` (mca_loading.h). */
#include "mca_loading.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_csv.h"

const char mca_loading_choices[] = "none|tension|shear|cycle";

static const char *const kind_names[] = {"none", "tension", "shear", "cycle"};

int mca_loading_parse(const char *text)
{
    for (int k = 0; k < 4; k++)
        if (strcmp(text, kind_names[k]) == 0)
            return k;
    return -1;
}

const char *mca_loading_name(mca_loading_kind kind) { return kind_names[kind]; }

/* The zero stress at the end of a cycle's unloading: |sigma_xx| within this share of the
 * peak stress (plus the round-off floor in units of E), found in at most ZERO_SEARCHES
 * increments of a secant search. */
#define ZERO_RELATIVE 1e-7
#define ZERO_FLOOR 1e-12
#define ZERO_SEARCHES 40

typedef struct loader {
    qf_mca *m;
    mca_loading_run *run;
    uint64_t linked_at_start;
    double peak_plastic_strain;
} loader;

/* The pair state: the library's count of linked pairs is its one reading here, so pairs
 * broken = linked at the start - linked now (breaks less welds). */
static uint64_t linked_pairs(const qf_mca *m)
{
    qf_mca_stats stats = {.struct_size = sizeof stats};
    return qf_mca_stats_get(m, &stats) == QF_OK ? stats.linked_pairs : 0;
}

static uint64_t broken_pairs(const loader *l)
{
    uint64_t now = linked_pairs(l->m);
    return l->linked_at_start > now ? l->linked_at_start - now : 0;
}

static qf_status state_of(const loader *l, qf_mca_load_state *st)
{
    st->struct_size = sizeof *st;
    return qf_mca_load_state_get(l->m, st);
}

/* Appends the point of the block's present state. */
static qf_status record(loader *l, qf_mca_load_state *st)
{
    qf_status status = state_of(l, st);
    if (status != QF_OK)
        return status;
    mca_loading_run *run = l->run;
    if (run->count == run->capacity) {
        size_t capacity = run->capacity ? 2 * run->capacity : 64;
        mca_curve_point *grown = realloc(run->points, capacity * sizeof *grown);
        if (grown == NULL)
            return QF_ERR_OUT_OF_MEMORY;
        run->points = grown;
        run->capacity = capacity;
    }
    mca_curve_point *p = &run->points[run->count++];
    p->strain = st->strain_xx;
    p->stress_xx = st->stress_xx;
    p->von_mises_stress = st->von_mises_stress;
    p->equivalent_plastic_strain = st->equivalent_plastic_strain;
    p->broken_pairs = broken_pairs(l);
    if (p->broken_pairs > 0 && isnan(run->breaking_strain_measured))
        run->breaking_strain_measured = p->strain;
    if (p->equivalent_plastic_strain > l->peak_plastic_strain)
        l->peak_plastic_strain = p->equivalent_plastic_strain;
    return QF_OK;
}

/* One increment along `path` that brings the block's strain L_x/L_x0 - 1 to `target`. */
static qf_status load_to(loader *l, int path, double target)
{
    qf_mca_load_state st;
    qf_status status = state_of(l, &st);
    if (status == QF_OK)
        status = qf_mca_load_increment(l->m, path, (1.0 + target) / (1.0 + st.strain_xx) - 1.0);
    return status;
}

/* The increments from the present strain to `target`, each of (target - start)/count, each
 * recorded. */
static qf_status leg(loader *l, int path, double target, uint64_t count)
{
    qf_mca_load_state st;
    qf_status status = state_of(l, &st);
    double start = st.strain_xx;
    for (uint64_t k = 1; status == QF_OK && k <= count; k++) {
        double at = k == count ? target : start + (target - start) * (double)k / (double)count;
        status = load_to(l, path, at);
        if (status == QF_OK)
            status = record(l, &st);
    }
    return status;
}

/* Unloads in uniaxial stress by increments of `step` while sigma_xx stays above zero (the
 * elastic slope `modulus`, then the secant of the last increment, predicts it), then finds
 * sigma_xx = 0 by a secant search: one recorded point per increment, the last at zero. */
static qf_status unload(loader *l, double step, double modulus, double zero_floor, char *msg,
                        size_t size)
{
    qf_mca_load_state st;
    qf_status status = state_of(l, &st);
    double peak = fabs(st.stress_xx), tolerance = ZERO_RELATIVE * peak + zero_floor;
    double slope = modulus;
    /* an unloading never takes more increments than the way up */
    uint64_t limit = l->run->increments + 1;
    for (uint64_t k = 0; status == QF_OK && st.stress_xx - slope * step > tolerance; k++) {
        if (k == limit) {
            snprintf(msg, size, "the unloading did not reach sigma_xx = 0 in %llu increments "
                     "(sigma_xx = %g Pa)", (unsigned long long)limit, st.stress_xx);
            return QF_ERR_SOLVER;
        }
        double before = st.stress_xx, at = st.strain_xx;
        status = load_to(l, QF_MCA_LOAD_UNIAXIAL, at - step);
        if (status == QF_OK)
            status = record(l, &st);
        if (status == QF_OK && st.strain_xx != at && before != st.stress_xx)
            slope = (before - st.stress_xx) / (at - st.strain_xx);
    }
    for (int k = 0; status == QF_OK && fabs(st.stress_xx) > tolerance; k++) {
        if (k == ZERO_SEARCHES || !(slope > 0)) {
            snprintf(msg, size, "the unloading did not find sigma_xx = 0 (%g Pa after %d "
                     "increments, tolerance %g Pa)", st.stress_xx, k, tolerance);
            return QF_ERR_SOLVER;
        }
        double before = st.stress_xx, at = st.strain_xx;
        status = load_to(l, QF_MCA_LOAD_UNIAXIAL, at - st.stress_xx / slope);
        if (status == QF_OK)
            status = state_of(l, &st);
        if (status == QF_OK && st.strain_xx != at && before != st.stress_xx)
            slope = (before - st.stress_xx) / (at - st.strain_xx);
    }
    if (status == QF_OK) {
        status = record(l, &st);
        l->run->residual_strain = st.strain_xx;
    }
    return status;
}

/* The test's legs on the block. */
static qf_status load(loader *l, const qf_mca_config *cfg, double modulus, char *msg,
                      size_t size)
{
    mca_loading_run *run = l->run;
    int path = run->kind == MCA_LOADING_SHEAR ? QF_MCA_LOAD_PURE_SHEAR : QF_MCA_LOAD_UNIAXIAL;
    qf_status status = leg(l, path, run->strain, run->increments);
    if (status != QF_OK || run->kind != MCA_LOADING_CYCLE)
        return status;
    double step = run->strain / (double)run->increments;
    status = unload(l, step, modulus, ZERO_FLOOR * cfg->youngs_modulus, msg, size);
    if (status != QF_OK)
        return status;
    /* reloading: as many increments as the way back needs at most `step` each */
    double back = run->strain - run->residual_strain;
    if (!(back > 0))
        return QF_OK;
    double count = ceil(back / step * (1.0 - 1e-12));
    return leg(l, QF_MCA_LOAD_UNIAXIAL, run->strain, count > 1 ? (uint64_t)count : 1);
}

static void warn(mca_loading_run *run, const char *text)
{
    if (run->warning_count < MCA_LOADING_MAX_WARNINGS)
        snprintf(run->warnings[run->warning_count++], sizeof run->warnings[0], "%s", text);
}

/* Without pair switching no pair can break: a curve past the breaking criteria is that of an
 * unbreakable lattice, which is said rather than left to look like a result. */
static void check_breaking(const loader *l, const qf_mca_config *cfg)
{
    if (cfg->pair_switching)
        return;
    char text[256];
    mca_loading_run *run = l->run;
    /* the pairs along x carry the loading's strain, the largest of any pair */
    if (run->strain > cfg->breaking_strain) {
        snprintf(text, sizeof text, "strain %g exceeds breaking_strain %g with pair_switching "
                 "= 0: no pair can break, the curve beyond it is that of an unbreakable "
                 "lattice", run->strain, cfg->breaking_strain);
        warn(run, text);
    }
    double ultimate = cfg->breaking_strain - cfg->ultimate_strength / cfg->youngs_modulus;
    if (cfg->plasticity != QF_MCA_PLASTICITY_NONE && l->peak_plastic_strain > ultimate) {
        snprintf(text, sizeof text, "equivalent plastic strain %g passed %g, that of the "
                 "ultimate strength, with pair_switching = 0: no pair can break, the hardening "
                 "curve stays at ultimate_strength beyond it", l->peak_plastic_strain, ultimate);
        warn(run, text);
    }
}

qf_status mca_loading_run_test(const qf_mca_config *cfg, mca_loading_run *run,
                               double elastic_modulus, char *msg, size_t size)
{
    run->points = NULL;
    run->count = run->capacity = 0;
    run->breaking_strain_measured = NAN;
    run->residual_strain = NAN;
    run->warning_count = 0;
    loader l = {NULL, run, 0, 0.0};
    qf_status status = qf_mca_create(cfg, &l.m, msg, size);
    if (status != QF_OK)
        return status;
    l.linked_at_start = linked_pairs(l.m);
    msg[0] = '\0';
    status = load(&l, cfg, elastic_modulus, msg, size);
    if (status != QF_OK && msg[0] == '\0')
        snprintf(msg, size, "%s", qf_mca_last_error(l.m)[0] ? qf_mca_last_error(l.m)
                                                            : qf_status_string(status));
    if (status == QF_OK)
        check_breaking(&l, cfg);
    qf_mca_destroy(l.m);
    return status;
}

void mca_loading_free(mca_loading_run *run)
{
    free(run->points);
    run->points = NULL;
    run->count = run->capacity = 0;
}

void mca_loading_json(cli_json *j, const mca_loading_run *run)
{
    cli_json_string(j, "loading", mca_loading_name(run->kind));
    cli_json_uint(j, "increments", run->increments);
    cli_json_begin_array(j, "curve");
    for (size_t k = 0; k < run->count; k++) {
        const mca_curve_point *p = &run->points[k];
        cli_json_begin_object(j, NULL);
        cli_json_number(j, "strain", p->strain);
        cli_json_number(j, "stress_xx", p->stress_xx);
        cli_json_number(j, "von_mises_stress", p->von_mises_stress);
        cli_json_number(j, "equivalent_plastic_strain", p->equivalent_plastic_strain);
        cli_json_uint(j, "broken_pairs", p->broken_pairs);
        cli_json_end_object(j);
    }
    cli_json_end_array(j);
    cli_json_number(j, "breaking_strain_measured", run->breaking_strain_measured);
    cli_json_number(j, "residual_strain", run->residual_strain);
    cli_json_begin_array(j, "warnings");
    for (size_t k = 0; k < run->warning_count; k++)
        cli_json_string(j, NULL, run->warnings[k]);
    cli_json_end_array(j);
}

void mca_loading_print(FILE *out, const mca_loading_run *run, int pair_switching)
{
    fprintf(out, "  curve          %s, %zu point%s (stresses in MPa):\n",
            mca_loading_name(run->kind), run->count, run->count == 1 ? "" : "s");
    fprintf(out, "    %12s %12s %12s %14s %12s\n", "strain", "stress_xx", "von_mises",
            "plastic_strain", "broken_pairs");
    for (size_t k = 0; k < run->count; k++) {
        const mca_curve_point *p = &run->points[k];
        fprintf(out, "    %12.6g %12.6g %12.6g %14.6g %12llu\n", p->strain, p->stress_xx / 1e6,
                p->von_mises_stress / 1e6, p->equivalent_plastic_strain,
                (unsigned long long)p->broken_pairs);
    }
    if (!isnan(run->residual_strain))
        fprintf(out, "  residual       strain %.6g at sigma_xx = 0 after the unloading\n",
                run->residual_strain);
    if (!isnan(run->breaking_strain_measured))
        fprintf(out, "  breaking       first pair broken at strain %.6g\n",
                run->breaking_strain_measured);
    else
        fprintf(out, "  breaking       no pair broke%s\n",
                pair_switching ? "" : " (pair_switching = 0: no pair can break)");
    for (size_t k = 0; k < run->warning_count; k++)
        fprintf(out, "  warning        %s\n", run->warnings[k]);
}

int mca_loading_csv(const char *command, const char *path, const mca_loading_run *run)
{
    static const char *const header[] = {"strain", "stress_xx", "von_mises_stress",
                                         "equivalent_plastic_strain", "broken_pairs"};
    cli_csv csv;
    if (cli_csv_open(&csv, command, path) != 0)
        return 1;
    cli_csv_header(&csv, header, 5);
    for (size_t k = 0; k < run->count; k++) {
        const mca_curve_point *p = &run->points[k];
        double row[5] = {p->strain, p->stress_xx, p->von_mises_stress,
                         p->equivalent_plastic_strain, (double)p->broken_pairs};
        cli_csv_row(&csv, row, 5);
    }
    return cli_csv_close(&csv, command, path);
}
