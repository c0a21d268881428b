/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer entry for the surface text parser (profiles and maps). Built as a libFuzzer
 * target when the compiler supports -fsanitize=fuzzer (QF_LIBFUZZER); otherwise main()
 * replays a seeded, bounded set of random inputs so that `meson test` exercises it.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "quasifluid/quasifluid.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    for (int dim = 1; dim <= 2; dim++) {
        qf_surface_data d = {.struct_size = sizeof d};
        char msg[QF_ERROR_MESSAGE_SIZE];
        qf_status st = qf_surface_parse_text((const char *)data, size, dim, &d, msg, sizeof msg);
        if (st != QF_OK && st != QF_ERR_FORMAT)
            abort();
        if (st == QF_OK && d.heights == NULL)
            abort();
        if (st != QF_OK && d.heights != NULL)
            abort();
        qf_surface_data_free(&d);
    }
    return 0;
}

#ifndef QF_LIBFUZZER
int main(void)
{
    uint64_t x = 0x243f6a8885a308d3u;
    uint8_t buf[1024];
    for (int iter = 0; iter < 5000; iter++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        size_t len = (size_t)(x % sizeof buf);
        for (size_t i = 0; i < len; i++) {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            /* half the inputs from a number-like alphabet, half raw bytes */
            buf[i] = (iter & 1) ? (uint8_t)"0123456789 .-e\n#"[x % 16] : (uint8_t)x;
        }
        LLVMFuzzerTestOneInput(buf, len);
    }
    printf("1..1\nok 1 - 5000 seeded inputs parsed or refused cleanly\n");
    return 0;
}
#endif
