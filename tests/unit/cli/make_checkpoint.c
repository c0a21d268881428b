/* SPDX-License-Identifier: GPL-3.0-or-later */
/* make_checkpoint PATH STEPS name=value...: a chain from the arguments, stepped STEPS steps
 * and saved to PATH: the state a killed checkpointing run leaves, for `--restart` tests. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "quasifluid/quasifluid.h"

int main(int argc, char **argv)
{
    if (argc < 3)
        return 2;
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    for (int i = 3; i < argc; i++) {
        char *eq = strchr(argv[i], '=');
        if (eq == NULL)
            return 2;
        *eq = '\0';
        if (qf_chain_config_set_string(&cfg, argv[i], eq + 1) != QF_OK)
            return 2;
    }
    qf_chain *c = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    if (qf_chain_create(&cfg, &c, msg, sizeof msg) != QF_OK ||
        qf_chain_step(c, strtoull(argv[2], NULL, 10)) != QF_OK ||
        qf_chain_save_file(c, argv[1]) != QF_OK) {
        fprintf(stderr, "make_checkpoint: %s%s\n", msg, c ? qf_chain_last_error(c) : "");
        return 1;
    }
    qf_chain_destroy(c);
    return 0;
}
