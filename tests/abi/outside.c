/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A program from outside the tree: built against the installed library with only
 * `cc outside.c $(pkg-config --cflags --libs libquasifluid)`, it checks that the headers
 * and the library it runs with agree (version, ABI version, struct sizes), then creates a
 * chain, steps it and reads an observation through the public API only.
 * Exit 0 on success; on failure it names what disagreed.
 */
#include <quasifluid/quasifluid.h>

#include <stdio.h>
#include <string.h>

static int failures = 0;

static void check(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "outside: FAILED: %s\n", what);
        failures++;
    }
}

int main(void)
{
    printf("libquasifluid %s (abi %d), built against headers %s (abi %d)\n",
           qf_version_string(), qf_abi_version(), QF_VERSION_STRING, QF_ABI_VERSION);
    check(qf_abi_version() == QF_ABI_VERSION, "qf_abi_version() == QF_ABI_VERSION");
    check(qf_version_number() == QF_VERSION_NUMBER, "qf_version_number() == QF_VERSION_NUMBER");
    check(strcmp(qf_version_string(), QF_VERSION_STRING) == 0,
          "qf_version_string() == QF_VERSION_STRING");
    check(qf_chain_config_size() == sizeof(qf_chain_config), "sizeof(qf_chain_config)");
    check(qf_observation_size() == sizeof(qf_observation), "sizeof(qf_observation)");
    check(qf_drive_size() == sizeof(qf_drive), "sizeof(qf_drive)");
    check(qf_param_info_size() == sizeof(qf_param_info), "sizeof(qf_param_info)");
    check(qf_chain_stats_size() == sizeof(qf_chain_stats), "sizeof(qf_chain_stats)");

    qf_chain_config cfg;
    check(qf_chain_config_init(&cfg) == QF_OK, "qf_chain_config_init");
    check(qf_chain_config_set(&cfg, "layers", 8) == QF_OK, "set layers = 8");
    check(qf_chain_config_set(&cfg, "layers", -1) == QF_ERR_OUT_OF_RANGE,
          "layers = -1 is refused as out of range");
    check(strstr(qf_chain_config_last_error(&cfg), "layers") != NULL,
          "the message names the parameter");

    char message[QF_ERROR_MESSAGE_SIZE] = "";
    qf_chain *chain = NULL;
    qf_status status = qf_chain_create(&cfg, &chain, message, sizeof message);
    if (status != QF_OK || chain == NULL) {
        fprintf(stderr, "outside: qf_chain_create: %s: %s\n", qf_status_string(status), message);
        return 1;
    }
    const uint64_t steps = 100;
    status = qf_chain_step(chain, steps);
    check(status == QF_OK, "qf_chain_step(chain, 100)");
    if (status != QF_OK)
        fprintf(stderr, "outside: %s\n", qf_chain_last_error(chain));

    qf_observation obs;
    obs.struct_size = sizeof obs;
    check(qf_chain_observe(chain, &obs) == QF_OK, "qf_chain_observe");
    check(obs.step == steps, "observation.step == 100");
    check(obs.time > 0.0, "observation.time > 0 after stepping");
    uint64_t hash = 0;
    check(qf_chain_state_hash(chain, &hash) == QF_OK, "qf_chain_state_hash");
    printf("after %llu steps: t = %g s, shear stress = %g Pa, state hash %016llx\n",
           (unsigned long long)obs.step, obs.time, obs.shear_stress, (unsigned long long)hash);
    qf_chain_destroy(chain);

    if (failures)
        fprintf(stderr, "outside: %d check(s) failed\n", failures);
    return failures ? 1 : 0;
}
