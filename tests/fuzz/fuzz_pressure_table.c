/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer entry for the gas-pressure table reader (qf_wear_parse_pressure_table). Built as
 * a libFuzzer target when the compiler supports -fsanitize=fuzzer (QF_LIBFUZZER); otherwise
 * main() replays a seeded, bounded set of random inputs so that `meson test` exercises it.
 * Every input is either installed or refused with a format/range error and a message, and the
 * handle keeps a usable table either way.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "quasifluid/quasifluid.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static qf_wear *handle(void)
{
    static qf_wear *w; /* one handle for the whole run: a refusal must leave it usable */
    if (w == NULL) {
        qf_wear_config cfg;
        qf_wear_config_init(&cfg);
        if (qf_wear_create(&cfg, &w, NULL, 0) != QF_OK)
            abort();
    }
    return w;
}

static qf_status last_status;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    qf_wear *w = handle();
    qf_status st = qf_wear_parse_pressure_table(w, (const char *)data, size);
    last_status = st;
    if (st != QF_OK && st != QF_ERR_FORMAT && st != QF_ERR_OUT_OF_RANGE)
        abort();
    if (st != QF_OK && qf_wear_last_error(w)[0] == '\0')
        abort();
    qf_wear_engine_point pt = {.struct_size = sizeof pt};
    if (qf_wear_engine_at(w, 1.0, &pt) != QF_OK || !isfinite(pt.gas_pressure) ||
        pt.gas_pressure < 0)
        abort();
    return 0;
}

#ifndef QF_LIBFUZZER
static uint64_t next(uint64_t *x)
{
    *x ^= *x << 13;
    *x ^= *x >> 7;
    *x ^= *x << 17;
    return *x;
}

int main(void)
{
    uint64_t x = 0x13198a2e03707344u;
    char buf[1024];
    int accepted = 0;
    for (int iter = 0; iter < 6000; iter++) {
        size_t len = 0;
        int kind = iter % 3;
        if (kind == 2) { /* rows that are nearly valid: increasing angles to 720, noise */
            double angle = 0;
            len = (size_t)snprintf(buf, sizeof buf, "crank_angle_deg,gas_pressure_pa\n");
            while (len < sizeof buf - 64) {
                const char *sep[] = {",", ";", " ", "\t", " , ", ",,"};
                int n = snprintf(buf + len, sizeof buf - len, "%.17g%s%.6g\n", angle,
                                 sep[next(&x) % 6], (double)(next(&x) % 1000) * 1e4);
                len += (size_t)n;
                if (angle >= 720)
                    break;
                angle += (double)(next(&x) % 200);
                if (angle > 720 || next(&x) % 8 == 0)
                    angle = 720;
            }
            if (next(&x) % 4 == 0) /* one byte changed */
                buf[next(&x) % len] = (char)next(&x);
        } else {
            len = (size_t)(next(&x) % sizeof buf);
            for (size_t i = 0; i < len; i++)
                buf[i] = kind ? "0123456789 .-e,;\n#\t"[next(&x) % 20] : (char)next(&x);
        }
        LLVMFuzzerTestOneInput((const uint8_t *)buf, len);
        accepted += last_status == QF_OK;
    }
    qf_wear_destroy(handle());
    printf("1..1\nok 1 - 6000 seeded tables parsed or refused cleanly (%d installed)\n", accepted);
    return 0;
}
#endif
