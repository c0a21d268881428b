/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The quasi-static loading test of `quasifluid mca loading=...`: a periodic block loaded by
 * the library's increments (qf_mca_load_increment) in uniaxial tension, pure shear or a
 * tension cycle, and its curve: strain, stress, von Mises stress, equivalent plastic strain
 * and broken pairs after every increment, with the strain at which the first pair broke and
 * warnings where the curve runs past what the configuration can break.
 */
#ifndef QF_CLI_MCA_LOADING_H
#define QF_CLI_MCA_LOADING_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "cli_json.h"
#include "quasifluid/qf_mca.h"

/** The tests `loading=` names ("none": the elastic measurement alone). */
typedef enum mca_loading_kind {
    MCA_LOADING_NONE = 0,
    MCA_LOADING_TENSION = 1, /* uniaxial stress sigma_yy = 0 up to `strain` */
    MCA_LOADING_SHEAR = 2,   /* area-keeping pure shear up to the stretch `strain` */
    MCA_LOADING_CYCLE = 3    /* tension to `strain`, unloading to sigma_xx = 0, reloading */
} mca_loading_kind;

/** "none|tension|shear|cycle", as listed in the help. */
extern const char mca_loading_choices[];

/** The kind named `text`, or -1 when it names none. */
int mca_loading_parse(const char *text);
/** The name of a kind. */
const char *mca_loading_name(mca_loading_kind kind);

/** One point of the curve, after a load increment. */
typedef struct mca_curve_point {
    double strain;           /* L_x/L_x0 - 1 */
    double stress_xx;        /* Pa */
    double von_mises_stress; /* Pa */
    double equivalent_plastic_strain;
    uint64_t broken_pairs;   /* pairs linked at the start and no longer linked */
} mca_curve_point;

#define MCA_LOADING_MAX_WARNINGS 2

typedef struct mca_loading_run {
    mca_loading_kind kind;
    double strain;       /* the final strain (the peak of a cycle) */
    uint64_t increments; /* increments of the loading (of each loading leg of a cycle) */
    mca_curve_point *points;
    size_t count, capacity;
    double breaking_strain_measured; /* strain of the first point with a broken pair; NaN: none */
    double residual_strain;          /* cycle: the strain at sigma_xx = 0; NaN otherwise */
    char warnings[MCA_LOADING_MAX_WARNINGS][256];
    size_t warning_count;
} mca_loading_run;

/**
 * Runs the test on a block created from `cfg` (periodic, validated). `elastic_modulus`, the
 * block's uniaxial modulus, predicts where the unloading of a cycle reaches zero stress.
 * On failure the library's message goes to `msg`; free the run with mca_loading_free either way.
 */
qf_status mca_loading_run_test(const qf_mca_config *cfg, mca_loading_run *run,
                               double elastic_modulus, char *msg, size_t size);
void mca_loading_free(mca_loading_run *run);

/** The loading's --json keys (loading, increments, curve, breaking_strain_measured, ...). */
void mca_loading_json(cli_json *j, const mca_loading_run *run);
/** The human summary: a table of the curve and the breaking strain, warnings. */
void mca_loading_print(FILE *out, const mca_loading_run *run, int pair_switching);
/** Writes the curve as CSV to `path`; 0 on success, else prints why and returns 1. */
int mca_loading_csv(const char *command, const char *path, const mca_loading_run *run);

#endif
