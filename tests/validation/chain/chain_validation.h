/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers of the chain validation suite: configs by name, handles, state read-out. Every
 * helper fails the current cmocka test on an unexpected status, with the library's message. */
#ifndef QF_CHAIN_VALIDATION_H
#define QF_CHAIN_VALIDATION_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define CV_PI 3.14159265358979323846

static inline qf_chain_config cv_config(void)
{
    qf_chain_config cfg;
    assert_status(qf_chain_config_init(&cfg), QF_OK, "config_init");
    cfg.units = QF_CHAIN_UNITS_REDUCED; /* the reduced reference set, m = f0 = k = a = 1 */
    return cfg;
}

static inline void cv_set(qf_chain_config *cfg, const char *name, double value)
{
    assert_status(qf_chain_config_set(cfg, name, value), QF_OK, qf_chain_config_last_error(cfg));
}

static inline void cv_set_s(qf_chain_config *cfg, const char *name, const char *value)
{
    assert_status(qf_chain_config_set_string(cfg, name, value), QF_OK,
                  qf_chain_config_last_error(cfg));
}

static inline qf_chain *cv_create(const qf_chain_config *cfg)
{
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_chain *c = NULL;
    assert_status(qf_chain_create(cfg, &c, msg, sizeof msg), QF_OK, msg);
    assert_non_null(c);
    return c;
}

static inline void cv_step(qf_chain *c, uint64_t n)
{
    assert_status(qf_chain_step(c, n), QF_OK, qf_chain_last_error(c));
}

static inline void cv_advance(qf_chain *c, double duration)
{
    assert_status(qf_chain_advance(c, duration), QF_OK, qf_chain_last_error(c));
}

static inline qf_observation cv_observe(const qf_chain *c)
{
    qf_observation obs;
    obs.struct_size = sizeof obs;
    assert_status(qf_chain_observe(c, &obs), QF_OK, "observe");
    return obs;
}

/* Copies array `which` (N+1 values) into a fresh malloc'd buffer. */
static inline double *cv_array(const qf_chain *c, int which, size_t *count)
{
    size_t n = 0;
    assert_status(qf_chain_copy_array(c, which, NULL, 0, &n), QF_OK, "copy_array count");
    double *buf = malloc(n * sizeof *buf);
    assert_non_null(buf);
    assert_status(qf_chain_copy_array(c, which, buf, n, &n), QF_OK, "copy_array");
    if (count)
        *count = n;
    return buf;
}

/* x or v of sheet i (small chains; copies the whole array). */
static inline double cv_value(const qf_chain *c, int which, size_t i)
{
    double buf[8];
    size_t n = 0;
    assert_status(qf_chain_copy_array(c, which, NULL, 0, &n), QF_OK, "copy_array count");
    assert_true(n <= 8 && i < n);
    assert_status(qf_chain_copy_array(c, which, buf, 8, &n), QF_OK, "copy_array");
    return buf[i];
}

static inline uint64_t cv_hash(const qf_chain *c)
{
    uint64_t h = 0;
    assert_status(qf_chain_state_hash(c, &h), QF_OK, "state_hash");
    return h;
}

#endif
