/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Reference for the Python tests: runs a model through the C API alone and prints its state
 * hash, so that the bindings can be shown to give the very same bits for the same config.
 *
 *   hash_ref chain (--steps N | --advance SECONDS | --run) [name=value ...]
 *   hash_ref wear --steps N --dt SECONDS [name=value ...]
 *   hash_ref surface (--steps N | --advance SECONDS | --run) [name=value ...]
 *   hash_ref mca (--steps N | --advance SECONDS) [--strain EXX EYY] [name=value ...]
 *
 * (mca: the optional strain is applied with qf_mca_apply_strain before the stepping.)
 *
 * Prints the decimal 64-bit state hash and the step count on one line; on error prints the
 * library's message to stderr and exits 1 (2 for usage errors).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <quasifluid/quasifluid.h>

static int usage(void)
{
    fprintf(stderr, "usage: hash_ref chain (--steps N | --advance SECONDS | --run) "
                    "[name=value ...]\n"
                    "       hash_ref wear --steps N --dt SECONDS [name=value ...]\n"
                    "       hash_ref surface (--steps N | --advance SECONDS | --run) "
                    "[name=value ...]\n"
                    "       hash_ref mca (--steps N | --advance SECONDS) [--strain EXX EYY] "
                    "[name=value ...]\n");
    return 2;
}

/* The generic part of both models: a set_string function applied to name=value words. */
typedef qf_status (*set_string_fn)(void *cfg, const char *name, const char *value);

static int apply(int argc, char **argv, int first, void *cfg, set_string_fn set,
                 const char *(*last_error)(const void *))
{
    for (int i = first; i < argc; i++) {
        char name[128];
        const char *eq = strchr(argv[i], '=');
        if (eq == NULL || (size_t)(eq - argv[i]) >= sizeof name)
            return usage();
        memcpy(name, argv[i], (size_t)(eq - argv[i]));
        name[eq - argv[i]] = '\0';
        if (set(cfg, name, eq + 1) != QF_OK) {
            fprintf(stderr, "%s\n", last_error(cfg));
            return 1;
        }
    }
    return 0;
}

static qf_status chain_set(void *cfg, const char *name, const char *value)
{
    return qf_chain_config_set_string(cfg, name, value);
}
static const char *chain_error(const void *cfg) { return qf_chain_config_last_error(cfg); }
static qf_status wear_set(void *cfg, const char *name, const char *value)
{
    return qf_wear_config_set_string(cfg, name, value);
}
static const char *wear_error(const void *cfg) { return qf_wear_config_last_error(cfg); }

static qf_status surface_set(void *cfg, const char *name, const char *value)
{
    return qf_surface_config_set_string(cfg, name, value);
}
static const char *surface_error(const void *cfg) { return qf_surface_config_last_error(cfg); }

static qf_status mca_set(void *cfg, const char *name, const char *value)
{
    return qf_mca_config_set_string(cfg, name, value);
}
static const char *mca_error(const void *cfg) { return qf_mca_config_last_error(cfg); }

static int number(const char *text, double *value)
{
    char *end = NULL;
    *value = strtod(text, &end);
    return end != text && *end == '\0' && *value >= 0;
}

static int report(qf_status status, uint64_t hash, uint64_t step, const char *message)
{
    if (status != QF_OK) {
        fprintf(stderr, "%s: %s\n", qf_status_name(status), message);
        return 1;
    }
    printf("%llu %llu\n", (unsigned long long)hash, (unsigned long long)step);
    return 0;
}

static int run_chain(int argc, char **argv)
{
    if (argc < 3)
        return usage();
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    cfg.units = QF_CHAIN_UNITS_REDUCED;
    const char *mode = argv[2];
    int first = 3;
    double amount = 0;
    if (strcmp(mode, "--steps") == 0 || strcmp(mode, "--advance") == 0) {
        if (argc < 4 || !number(argv[3], &amount))
            return usage();
        first = 4;
    } else if (strcmp(mode, "--run") != 0) {
        return usage();
    }
    int bad = apply(argc, argv, first, &cfg, chain_set, chain_error);
    if (bad)
        return bad;
    char message[QF_ERROR_MESSAGE_SIZE];
    qf_chain *chain = NULL;
    if (qf_chain_create(&cfg, &chain, message, sizeof message) != QF_OK) {
        fprintf(stderr, "%s\n", message);
        return 1;
    }
    qf_status status;
    if (strcmp(mode, "--steps") == 0)
        status = qf_chain_step(chain, (uint64_t)amount);
    else if (strcmp(mode, "--advance") == 0)
        status = qf_chain_advance(chain, amount);
    else
        status = qf_chain_run(chain);
    uint64_t hash = 0;
    qf_observation obs = {.struct_size = sizeof obs};
    if (status == QF_OK)
        status = qf_chain_state_hash(chain, &hash);
    if (status == QF_OK)
        status = qf_chain_observe(chain, &obs);
    int code = report(status, hash, obs.step, qf_chain_last_error(chain));
    qf_chain_destroy(chain);
    return code;
}

static int run_wear(int argc, char **argv)
{
    double steps, dt;
    if (argc < 6 || strcmp(argv[2], "--steps") != 0 || !number(argv[3], &steps) ||
        strcmp(argv[4], "--dt") != 0 || !number(argv[5], &dt))
        return usage();
    qf_wear_config cfg;
    qf_wear_config_init(&cfg);
    int bad = apply(argc, argv, 6, &cfg, wear_set, wear_error);
    if (bad)
        return bad;
    char message[QF_ERROR_MESSAGE_SIZE];
    qf_wear *wear = NULL;
    if (qf_wear_create(&cfg, &wear, message, sizeof message) != QF_OK) {
        fprintf(stderr, "%s\n", message);
        return 1;
    }
    qf_status status = qf_wear_step(wear, (uint64_t)steps, dt);
    uint64_t hash = 0;
    qf_observation obs = {.struct_size = sizeof obs};
    if (status == QF_OK)
        status = qf_wear_state_hash(wear, &hash);
    if (status == QF_OK)
        status = qf_wear_observe(wear, &obs);
    int code = report(status, hash, obs.step, qf_wear_last_error(wear));
    qf_wear_destroy(wear);
    return code;
}

/* --steps N, --advance T or --run at argv[2]; sets *first to the first name=value word. */
static int stepping_mode(int argc, char **argv, double *amount, int *first)
{
    if (argc < 3)
        return -1;
    *first = 3;
    if (strcmp(argv[2], "--steps") == 0 || strcmp(argv[2], "--advance") == 0) {
        if (argc < 4 || !number(argv[3], amount))
            return -1;
        *first = 4;
        return argv[2][2] == 's' ? 0 : 1;
    }
    return strcmp(argv[2], "--run") == 0 ? 2 : -1;
}

static int run_surface(int argc, char **argv)
{
    double amount = 0;
    int first;
    int mode = stepping_mode(argc, argv, &amount, &first);
    if (mode < 0)
        return usage();
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    int bad = apply(argc, argv, first, &cfg, surface_set, surface_error);
    if (bad)
        return bad;
    char message[QF_ERROR_MESSAGE_SIZE];
    qf_surface *surface = NULL;
    if (qf_surface_create(&cfg, &surface, message, sizeof message) != QF_OK) {
        fprintf(stderr, "%s\n", message);
        return 1;
    }
    qf_status status = mode == 0   ? qf_surface_step(surface, (uint64_t)amount)
                       : mode == 1 ? qf_surface_advance(surface, amount)
                                   : qf_surface_run(surface);
    uint64_t hash = 0;
    qf_observation obs = {.struct_size = sizeof obs};
    if (status == QF_OK)
        status = qf_surface_state_hash(surface, &hash);
    if (status == QF_OK)
        status = qf_surface_observe(surface, &obs);
    int code = report(status, hash, obs.step, qf_surface_last_error(surface));
    qf_surface_destroy(surface);
    return code;
}

/* A signed decimal (strains may be negative). */
static int signed_number(const char *text, double *value)
{
    char *end = NULL;
    *value = strtod(text, &end);
    return end != text && *end == '\0';
}

static int run_mca(int argc, char **argv)
{
    double amount = 0;
    int first;
    int mode = stepping_mode(argc, argv, &amount, &first);
    if (mode < 0 || mode == 2) /* no qf_mca_run: the domain has no configured duration */
        return usage();
    int strained = first < argc && strcmp(argv[first], "--strain") == 0;
    double exx = 0, eyy = 0;
    if (strained) {
        if (first + 2 >= argc || !signed_number(argv[first + 1], &exx) ||
            !signed_number(argv[first + 2], &eyy))
            return usage();
        first += 3;
    }
    qf_mca_config cfg;
    qf_mca_config_init(&cfg);
    int bad = apply(argc, argv, first, &cfg, mca_set, mca_error);
    if (bad)
        return bad;
    char message[QF_ERROR_MESSAGE_SIZE];
    qf_mca *mca = NULL;
    if (qf_mca_create(&cfg, &mca, message, sizeof message) != QF_OK) {
        fprintf(stderr, "%s\n", message);
        return 1;
    }
    qf_status status = strained ? qf_mca_apply_strain(mca, exx, eyy) : QF_OK;
    if (status == QF_OK)
        status = mode == 0 ? qf_mca_step(mca, (uint64_t)amount) : qf_mca_advance(mca, amount);
    uint64_t hash = 0;
    qf_observation obs = {.struct_size = sizeof obs};
    if (status == QF_OK)
        status = qf_mca_state_hash(mca, &hash);
    if (status == QF_OK)
        status = qf_mca_observe(mca, &obs);
    int code = report(status, hash, obs.step, qf_mca_last_error(mca));
    qf_mca_destroy(mca);
    return code;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "chain") == 0)
        return run_chain(argc, argv);
    if (argc >= 2 && strcmp(argv[1], "wear") == 0)
        return run_wear(argc, argv);
    if (argc >= 2 && strcmp(argv[1], "surface") == 0)
        return run_surface(argc, argv);
    if (argc >= 2 && strcmp(argv[1], "mca") == 0)
        return run_mca(argc, argv);
    return usage();
}
