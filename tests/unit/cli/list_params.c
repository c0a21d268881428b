/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Prints the names of the chain's parameter table, one a line, straight from the library, so
 * that test_cli.py checks `quasifluid chain --help` against the table and not against a copy. */
#include <stdio.h>

#include "quasifluid/quasifluid.h"

int main(void)
{
    size_t n = qf_chain_param_count();
    for (size_t i = 0; i < n; i++) {
        qf_param_info info = {0};
        info.struct_size = sizeof info;
        if (qf_chain_param_info(i, &info) != QF_OK)
            return 1;
        printf("%s\n", info.name);
    }
    return 0;
}
