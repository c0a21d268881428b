/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer entry for the checkpoint loader (qf_chain_load, the core format under it). Each
 * input is loaded twice: as it is, and with its size field and checksum made right, so that
 * the fuzzer reaches the record, config and state checks behind the checksum. Every input is
 * either loaded (and then steps and saves again) or refused with QF_ERR_FORMAT and a message.
 * Built as a libFuzzer target when the compiler supports -fsanitize=fuzzer (QF_LIBFUZZER);
 * otherwise main() replays a seeded, bounded set of mutations of a real checkpoint so that
 * `meson test` exercises it.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <zlib.h>

#include "quasifluid/quasifluid.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int loaded;

static void try_load(const uint8_t *data, size_t size)
{
    qf_chain *c = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_status st = qf_chain_load(data, size, &c, msg, sizeof msg);
    if (st == QF_OK) {
        loaded++;
        size_t n = 0;
        /* a loaded chain is a working one (a step may still find its state unstable). Only
         * the fixed-step schemes are stepped: an adaptive one given a finite but absurd state
         * (a sheet at 1e119 m) may spend its whole budget of internal steps on one interval,
         * as it would from such a state set by a host; that is the solver's cost, not the
         * loader's. */
        qf_chain_config cfg;
        cfg.struct_size = sizeof cfg;
        if (qf_chain_get_config(c, &cfg) != QF_OK)
            abort();
        qf_status step = cfg.integrator <= QF_CHAIN_RK4 ? qf_chain_step(c, 1) : QF_OK;
        if (step != QF_OK && step != QF_ERR_UNSTABLE && step != QF_ERR_SOLVER &&
            step != QF_ERR_OUT_OF_RANGE)
            abort();
        if (qf_chain_save(c, NULL, 0, &n) != QF_OK || n == 0)
            abort();
        qf_chain_destroy(c);
        return;
    }
    if ((st != QF_ERR_FORMAT && st != QF_ERR_OUT_OF_MEMORY) || c != NULL || msg[0] == '\0')
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    try_load(data, size);
    if (size < 28 || size > (1u << 20))
        return 0;
    uint8_t *fixed = malloc(size);
    if (fixed == NULL)
        return 0;
    memcpy(fixed, data, size);
    for (int i = 0; i < 8; i++)
        fixed[16 + i] = (uint8_t)((uint64_t)size >> (8 * i));
    uLong crc = crc32(crc32(0L, Z_NULL, 0), fixed, (uInt)(size - 4));
    for (int i = 0; i < 4; i++)
        fixed[size - 4 + i] = (uint8_t)(crc >> (8 * i));
    try_load(fixed, size);
    free(fixed);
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

/* A real checkpoint to mutate: a small noisy chain after a few steps. */
static uint8_t *seed_checkpoint(const char *integrator, size_t *size)
{
    qf_chain_config cfg;
    qf_chain_config_init(&cfg);
    qf_chain_config_set_string(&cfg, "units", "reduced");
    qf_chain_config_set(&cfg, "layers", 3);
    qf_chain_config_set(&cfg, "initial_noise", 0.2);
    qf_chain_config_set_string(&cfg, "integrator", integrator);
    qf_chain *c = NULL;
    if (qf_chain_create(&cfg, &c, NULL, 0) != QF_OK || qf_chain_step(c, 3) != QF_OK)
        abort();
    qf_chain_save(c, NULL, 0, size);
    uint8_t *buf = malloc(*size);
    if (buf == NULL || qf_chain_save(c, buf, *size, size) != QF_OK)
        abort();
    qf_chain_destroy(c);
    return buf;
}

int main(void)
{
    uint64_t x = 0x2545f4914f6cdd1du;
    size_t seed_size[2];
    uint8_t *seeds[2] = {seed_checkpoint("verlet", &seed_size[0]),
                         seed_checkpoint("rkf45", &seed_size[1])};
    const int iterations = 40000;
    uint8_t *buf = malloc(seed_size[0] + seed_size[1] + 64);
    for (int iter = 0; iter < iterations; iter++) {
        int s = iter % 2;
        size_t len = seed_size[s];
        memcpy(buf, seeds[s], len);
        int kind = (int)(next(&x) % 4);
        int changes = 1 + (int)(next(&x) % 4);
        for (int k = 0; k < changes && len > 0; k++) {
            size_t at = (size_t)(next(&x) % len);
            if (kind == 0) /* a byte set anywhere */
                buf[at] = (uint8_t)next(&x);
            else if (kind == 1) /* a bit flipped */
                buf[at] ^= (uint8_t)(1u << (next(&x) % 8));
            else if (kind == 2) /* cut short */
                len = at;
            else /* a digit or a separator in the config text */
                buf[at] = (uint8_t)"0123456789.e-+ =\n_auto"[next(&x) % 23];
        }
        LLVMFuzzerTestOneInput(buf, len);
    }
    LLVMFuzzerTestOneInput(seeds[0], seed_size[0]);
    free(buf);
    free(seeds[0]);
    free(seeds[1]);
    printf("1..1\nok 1 - %d seeded mutations of two checkpoints loaded or refused cleanly "
           "(%d loaded)\n", iterations, loaded);
    return loaded > 0 ? 0 : 1;
}
#endif
