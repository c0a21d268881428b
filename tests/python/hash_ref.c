/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Reference for the Python tests: runs a chain through the C API alone and prints its state
 * hash, so that the bindings can be shown to give the very same bits for the same config.
 *
 *   hash_ref (--steps N | --advance SECONDS | --run) [name=value ...]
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
    fprintf(stderr, "usage: hash_ref (--steps N | --advance SECONDS | --run) [name=value ...]\n");
    return 2;
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return usage();
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    int first = 2;
    const char *mode = argv[1];
    double amount = 0;
    if (strcmp(mode, "--steps") == 0 || strcmp(mode, "--advance") == 0) {
        if (argc < 3)
            return usage();
        char *end = NULL;
        amount = strtod(argv[2], &end);
        if (end == argv[2] || *end != '\0' || amount < 0)
            return usage();
        first = 3;
    } else if (strcmp(mode, "--run") != 0) {
        return usage();
    }
    for (int i = first; i < argc; i++) {
        char name[128];
        const char *eq = strchr(argv[i], '=');
        if (eq == NULL || (size_t)(eq - argv[i]) >= sizeof name)
            return usage();
        memcpy(name, argv[i], (size_t)(eq - argv[i]));
        name[eq - argv[i]] = '\0';
        if (qf_chain_config_set_string(&cfg, name, eq + 1) != QF_OK) {
            fprintf(stderr, "%s\n", qf_chain_config_last_error(&cfg));
            return 1;
        }
    }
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
    if (status != QF_OK) {
        fprintf(stderr, "%s: %s\n", qf_status_name(status), qf_chain_last_error(chain));
        qf_chain_destroy(chain);
        return 1;
    }
    printf("%llu %llu\n", (unsigned long long)hash, (unsigned long long)obs.step);
    qf_chain_destroy(chain);
    return 0;
}
