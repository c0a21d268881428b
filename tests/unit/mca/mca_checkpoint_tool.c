/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The checkpoints and reference values of the `quasifluid snapshot` tests, through the public
 * API only:
 *   mca_checkpoint_tool make PATH STEPS [preset=NAME] [name=value ...]
 *       an MCA domain from the arguments, stepped STEPS steps and saved to PATH;
 *   mca_checkpoint_tool dump PATH
 *       the checkpoint's arrays (qf_mca_copy_array) and configuration as one JSON object,
 *       every number with 17 digits (NaN as null), for the test to compare the files with.
 */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "quasifluid/quasifluid.h"

static int make(int argc, char **argv)
{
    qf_mca_config cfg;
    qf_mca_config_init(&cfg);
    for (int i = 4; i < argc; i++) {
        char *eq = strchr(argv[i], '=');
        if (eq == NULL)
            return 2;
        *eq = '\0';
        qf_status st = strcmp(argv[i], "preset") == 0
                           ? qf_mca_config_set_preset(&cfg, eq + 1)
                           : qf_mca_config_set_string(&cfg, argv[i], eq + 1);
        if (st != QF_OK) {
            fprintf(stderr, "mca_checkpoint_tool: %s\n", qf_mca_config_last_error(&cfg));
            return 2;
        }
    }
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    if (qf_mca_create(&cfg, &m, msg, sizeof msg) != QF_OK ||
        qf_mca_step(m, strtoull(argv[3], NULL, 10)) != QF_OK ||
        qf_mca_save_file(m, argv[2]) != QF_OK) {
        fprintf(stderr, "mca_checkpoint_tool: %s%s\n", msg, m ? qf_mca_last_error(m) : "");
        qf_mca_destroy(m);
        return 1;
    }
    qf_mca_destroy(m);
    return 0;
}

static void number(double v) { isfinite(v) ? printf("%.17g", v) : printf("null"); }

static int array(const qf_mca *m, const char *name, int which)
{
    size_t n = 0;
    if (qf_mca_copy_array(m, which, NULL, 0, &n) != QF_OK)
        return 1;
    double *v = malloc((n ? n : 1) * sizeof *v);
    if (v == NULL || (n > 0 && qf_mca_copy_array(m, which, v, n, &n) != QF_OK)) {
        free(v);
        return 1;
    }
    printf(",\n\"%s\": [", name);
    for (size_t i = 0; i < n; i++) {
        if (i)
            putchar(',');
        number(v[i]);
    }
    putchar(']');
    free(v);
    return 0;
}

static int dump(const char *path)
{
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    if (qf_mca_load_file(path, &m, msg, sizeof msg) != QF_OK) {
        fprintf(stderr, "mca_checkpoint_tool: %s\n", msg);
        return 1;
    }
    qf_mca_config cfg;
    qf_mca_config_init(&cfg);
    qf_observation obs = {.struct_size = sizeof obs};
    qf_mca_stats stats = {.struct_size = sizeof stats};
    qf_mca_get_config(m, &cfg);
    qf_mca_observe(m, &obs);
    qf_mca_stats_get(m, &stats);
    printf("{\"steps\": %" PRIu64 ", \"automata\": %" PRIu64 ", \"time\": ", stats.steps,
           stats.automata);
    number(obs.time);
    const char *names[] = {"length", "height", "thickness", "diameter", "velocity",
                           "viscosity", "ultimate_strength", "breaking_strain", "columns",
                           "boundary"};
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        double v = NAN;
        qf_mca_config_get(&cfg, names[k], &v);
        printf(", \"%s\": ", names[k]);
        number(v);
    }
    int bad = array(m, "positions", QF_MCA_POSITIONS) ||
              array(m, "velocities", QF_MCA_VELOCITIES) || array(m, "angles", QF_MCA_ANGLES) ||
              array(m, "body_ids", QF_MCA_BODY_IDS) ||
              array(m, "origin_rows", QF_MCA_ORIGIN_ROWS) ||
              array(m, "plastic_strain", QF_MCA_PLASTIC_STRAIN) ||
              array(m, "pair_breaks", QF_MCA_PAIR_BREAKS) ||
              array(m, "pair_welds", QF_MCA_PAIR_WELDS) || array(m, "pairs", QF_MCA_PAIRS) ||
              array(m, "velocity_profile", QF_MCA_VELOCITY_PROFILE);
    printf("}\n");
    qf_mca_destroy(m);
    return bad;
}

int main(int argc, char **argv)
{
    if (argc >= 4 && strcmp(argv[1], "make") == 0)
        return make(argc, argv);
    if (argc == 3 && strcmp(argv[1], "dump") == 0)
        return dump(argv[2]);
    fprintf(stderr, "usage: mca_checkpoint_tool make PATH STEPS [name=value ...] | dump PATH\n");
    return 2;
}
