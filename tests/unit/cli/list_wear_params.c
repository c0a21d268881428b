/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Prints the names of the wear parameter table, one a line, straight from the library, so
 * that test_cli_wear.py checks `quasifluid wear --help` against the table, not a copy. */
#include <stdio.h>

#include "quasifluid/quasifluid.h"

int main(void)
{
    size_t n = qf_wear_param_count();
    for (size_t i = 0; i < n; i++) {
        qf_param_info info = {0};
        info.struct_size = sizeof info;
        if (qf_wear_param_info(i, &info) != QF_OK)
            return 1;
        printf("%s\n", info.name);
    }
    return 0;
}
