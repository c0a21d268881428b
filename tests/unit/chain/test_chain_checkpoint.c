/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Checkpoints of the chain: a run saved after N steps and loaded goes on bit for bit as the
 * uninterrupted run (each integrator, both drives, a wrapped averaging window, an automatic dt
 * a drive has changed); a clone is independent; every single-byte change and every truncation
 * of a small checkpoint is refused with QF_ERR_FORMAT; the size query and a short buffer; a
 * host's positions and velocities set.
 */
#include <stdio.h>

#include "chain_contract.h"

static const char *const integrators[] = {"verlet", "rk4", "rkf45", "rk8pd", "msbdf"};
#define N_INTEGRATORS (sizeof integrators / sizeof *integrators)

static void run_config(qf_chain_config *cfg, const char *integrator, int stress_drive)
{
    small_config(cfg, 12);
    assert_int_equal(qf_chain_config_set_string(cfg, "integrator", integrator), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "initial_noise", 0.3), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "seed", 99), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "dt", 0.05), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "rtol", 1e-6), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "atol", 1e-8), QF_OK);
    assert_int_equal(qf_chain_config_set(cfg, "average_time", 2), QF_OK);
    if (stress_drive) {
        assert_int_equal(qf_chain_config_set_string(cfg, "drive", "stress"), QF_OK);
        assert_int_equal(qf_chain_config_set(cfg, "shear_stress", 0.5), QF_OK);
    }
}

static unsigned char *save(qf_chain *c, size_t *size)
{
    assert_status(qf_chain_save(c, NULL, 0, size), QF_OK, qf_chain_last_error(c));
    unsigned char *buf = malloc(*size);
    assert_non_null(buf);
    size_t written = 0;
    assert_status(qf_chain_save(c, buf, *size, &written), QF_OK, qf_chain_last_error(c));
    assert_true(written == *size);
    return buf;
}

static qf_chain *load(const unsigned char *buf, size_t size)
{
    qf_chain *c = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_status(qf_chain_load(buf, size, &c, msg, sizeof msg), QF_OK, msg);
    assert_non_null(c);
    return c;
}

/* The same state, observation and work counters; but the first output interval of a loaded
 * rkf45 or rk8pd chain evaluates the derivative at its start once more, which GSL's driver
 * had kept from the step before the save (the same bits: the same function at the same
 * point), so `adaptive` allows the loaded run one more evaluation. */
static void assert_same_run(qf_chain *a, qf_chain *b, int adaptive, const char *what)
{
    qf_observation oa = observe(a), ob = observe(b);
    qf_chain_stats sa, sb;
    sa.struct_size = sb.struct_size = sizeof sa;
    assert_int_equal(qf_chain_stats_get(a, &sa), QF_OK);
    assert_int_equal(qf_chain_stats_get(b, &sb), QF_OK);
    if (adaptive && sb.rhs_evaluations == sa.rhs_evaluations + 1)
        sb.rhs_evaluations--;
    if (hash_of(a) != hash_of(b) || memcmp(&oa, &ob, sizeof oa) != 0 ||
        memcmp(&sa, &sb, sizeof sa) != 0) {
        print_error("%s: the restarted run left the uninterrupted one\n", what);
        fail();
    }
}

/* 30 steps, saved, 50 more: the window (2 s, 40 steps) wraps on both sides of the save. Every
 * integrator, msbdf included: the save restarts its multistep history in the saved chain as
 * the load starts without it, so both go on alike, work counters included. */
static void test_restart_is_bit_identical(void **state)
{
    (void)state;
    for (int stress = 0; stress <= 1; stress++)
        for (size_t k = 0; k < N_INTEGRATORS; k++) {
            qf_chain_config cfg;
            run_config(&cfg, integrators[k], stress);
            qf_chain *a = make_chain(&cfg);
            assert_int_equal(qf_chain_step(a, 30), QF_OK);
            size_t size;
            unsigned char *buf = save(a, &size);
            qf_chain *b = load(buf, size);
            free(buf);
            char what[64];
            snprintf(what, sizeof what, "%s, %s drive, at the load", integrators[k],
                     stress ? "stress" : "velocity");
            assert_same_run(a, b, 0, what);
            assert_int_equal(qf_chain_step(a, 50), QF_OK);
            assert_int_equal(qf_chain_step(b, 50), QF_OK);
            assert_int_equal(qf_chain_advance(a, 0.73), QF_OK);
            assert_int_equal(qf_chain_advance(b, 0.73), QF_OK);
            snprintf(what, sizeof what, "%s, %s drive, 50 steps on", integrators[k],
                     stress ? "stress" : "velocity");
            assert_same_run(a, b, k == 2 || k == 3, what);
            qf_chain_destroy(a);
            qf_chain_destroy(b);
        }
}

/* What a save costs an msbdf run: its multistep history (which GSL keeps private) starts
 * afresh at the save, so a run that saves part-way differs from one that never does. The two
 * are fresh and continued histories of the same integrator from the same state, so they agree
 * to its error: against a run at rtol 1e-12, each is off by about as much as they differ. */
static void test_msbdf_save_restarts_the_history(void **state)
{
    (void)state;
    qf_chain_config cfg;
    run_config(&cfg, "msbdf", 0);
    qf_chain *a = make_chain(&cfg), *s = make_chain(&cfg);
    assert_int_equal(qf_chain_step(a, 30), QF_OK);
    assert_int_equal(qf_chain_step(s, 30), QF_OK);
    size_t size;
    free(save(s, &size));
    assert_true(hash_of(a) == hash_of(s));
    assert_int_equal(qf_chain_step(a, 50), QF_OK);
    assert_int_equal(qf_chain_step(s, 50), QF_OK);
    assert_true(hash_of(a) != hash_of(s));
    qf_chain_config tight = cfg;
    assert_int_equal(qf_chain_config_set(&tight, "rtol", 1e-12), QF_OK);
    assert_int_equal(qf_chain_config_set(&tight, "atol", 1e-14), QF_OK);
    qf_chain *t = make_chain(&tight);
    assert_int_equal(qf_chain_step(t, 80), QF_OK);
    double xa[13], xs[13], xt[13];
    size_t n;
    assert_int_equal(qf_chain_copy_array(a, QF_CHAIN_POSITIONS, xa, 13, &n), QF_OK);
    assert_int_equal(qf_chain_copy_array(s, QF_CHAIN_POSITIONS, xs, 13, &n), QF_OK);
    assert_int_equal(qf_chain_copy_array(t, QF_CHAIN_POSITIONS, xt, 13, &n), QF_OK);
    double apart = 0, error_a = 0, error_s = 0, scale = 0;
    for (size_t i = 0; i < 13; i++) {
        apart = fmax(apart, fabs(xs[i] - xa[i]));
        error_a = fmax(error_a, fabs(xa[i] - xt[i]));
        error_s = fmax(error_s, fabs(xs[i] - xt[i]));
        scale = fmax(scale, fabs(xt[i]));
    }
    print_message("# msbdf, saved after 30 of 80 intervals: %.3g apart (of %.3g); off the rtol "
                  "1e-12 run by %.3g without the save, %.3g with it\n",
                  apart, scale, error_a, error_s);
    /* rtol 1e-6 and atol 1e-8 per internal step, over 50 intervals of a few steps each: the
     * two solutions are within the global error of either, 1e-5 of the displacement */
    for (size_t i = 0; i < 13; i++)
        assert_close(xs[i], xa[i], 1e-6, 1e-5);
    assert_true(apart <= 2.0 * fmax(error_a, error_s));
    qf_chain_destroy(a);
    qf_chain_destroy(s);
    qf_chain_destroy(t);
}

static int faster(qf_drive *d, void *user)
{
    (void)user;
    if (d->step >= 10)
        d->velocity = 80.0;
    return 0;
}

/* The material default (auto dt) with a drive that speeds the top up: the dt the drive made
 * is saved, and the loaded chain has no callback but goes on with it. */
static void test_restart_keeps_the_drives_dt(void **state)
{
    (void)state;
    qf_chain_config cfg;
    assert_int_equal(qf_chain_config_init(&cfg), QF_OK);
    assert_int_equal(qf_chain_config_set(&cfg, "layers", 8), QF_OK);
    qf_chain *a = make_chain(&cfg);
    qf_chain_stats s0 = {.struct_size = sizeof s0}, s1 = {.struct_size = sizeof s1};
    assert_int_equal(qf_chain_stats_get(a, &s0), QF_OK);
    assert_int_equal(qf_chain_set_drive(a, faster, NULL), QF_OK);
    assert_int_equal(qf_chain_step(a, 20), QF_OK);
    assert_int_equal(qf_chain_stats_get(a, &s1), QF_OK);
    assert_true(s1.dt < s0.dt); /* the drive did shrink the automatic dt */
    assert_int_equal(qf_chain_set_drive(a, NULL, NULL), QF_OK);
    size_t size;
    unsigned char *buf = save(a, &size);
    qf_chain *b = load(buf, size);
    free(buf);
    assert_int_equal(qf_chain_step(a, 25), QF_OK);
    assert_int_equal(qf_chain_step(b, 25), QF_OK);
    assert_same_run(a, b, 0, "material units, automatic dt after a drive");
    qf_chain_destroy(a);
    qf_chain_destroy(b);
}

static void test_clone_is_independent(void **state)
{
    (void)state;
    for (size_t k = 0; k < N_INTEGRATORS; k++) {
        qf_chain_config cfg;
        run_config(&cfg, integrators[k], 0);
        qf_chain *a = make_chain(&cfg), *b = NULL;
        assert_int_equal(qf_chain_step(a, 7), QF_OK);
        char msg[QF_ERROR_MESSAGE_SIZE] = "";
        assert_status(qf_chain_clone(a, &b, msg, sizeof msg), QF_OK, msg);
        uint64_t before = hash_of(a);
        assert_true(hash_of(b) == before);
        assert_int_equal(qf_chain_step(b, 9), QF_OK);
        assert_true(hash_of(a) == before); /* stepping the clone left the original */
        assert_true(hash_of(b) != before);
        qf_chain_destroy(b); /* and destroying it too */
        assert_int_equal(qf_chain_step(a, 9), QF_OK);
        qf_chain_destroy(a);
    }
}

static void assert_refused(const unsigned char *buf, size_t size, const char *what, size_t at)
{
    qf_chain *c = (qf_chain *)&c; /* not NULL: the load must set it */
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    qf_status st = qf_chain_load(buf, size, &c, msg, sizeof msg);
    if (st != QF_ERR_FORMAT || c != NULL || msg[0] == '\0') {
        print_error("%s at %zu: status %d, handle %p, message \"%s\"\n", what, at, (int)st,
                    (void *)c, msg);
        fail();
    }
}

static unsigned char *reference(size_t *size)
{
    qf_chain_config cfg;
    small_config(&cfg, 2);
    assert_int_equal(qf_chain_config_set(&cfg, "initial_noise", 0.1), QF_OK);
    qf_chain *c = make_chain(&cfg);
    assert_int_equal(qf_chain_step(c, 3), QF_OK);
    unsigned char *buf = save(c, size);
    qf_chain_destroy(c);
    return buf;
}

static void test_every_byte_change_and_truncation_is_refused(void **state)
{
    (void)state;
    size_t size;
    unsigned char *buf = reference(&size);
    qf_chain *ok = load(buf, size);
    qf_chain_destroy(ok);
    for (size_t at = 0; at < size; at++) {
        unsigned char keep = buf[at];
        for (int v = 0; v < 256; v++) {
            if (v == keep)
                continue;
            buf[at] = (unsigned char)v;
            assert_refused(buf, size, "byte changed", at);
        }
        buf[at] = keep;
    }
    for (size_t n = 0; n < size; n++)
        assert_refused(buf, n, "truncated to", n);
    free(buf);
}

static void test_refusals_say_why(void **state)
{
    (void)state;
    size_t size;
    unsigned char *buf = reference(&size);
    qf_chain *c = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE] = "";
    assert_int_equal(qf_chain_load(buf, size - 1, &c, msg, sizeof msg), QF_ERR_FORMAT);
    assert_mentions(msg, "truncated");
    buf[size / 2] ^= 0x40;
    assert_int_equal(qf_chain_load(buf, size, &c, msg, sizeof msg), QF_ERR_FORMAT);
    assert_mentions(msg, "checksum");
    buf[size / 2] ^= 0x40;
    buf[8] = 2; /* a newer format version (the version precedes the checksum test) */
    assert_int_equal(qf_chain_load(buf, size, &c, msg, sizeof msg), QF_ERR_FORMAT);
    assert_mentions(msg, "newer");
    buf[8] = 1;
    buf[0] = 'X';
    assert_int_equal(qf_chain_load(buf, size, &c, msg, sizeof msg), QF_ERR_FORMAT);
    assert_mentions(msg, "not a libquasifluid checkpoint");
    free(buf);
    /* a short buffer is refused with the size it needs, the handle still usable */
    qf_chain_config cfg;
    small_config(&cfg, 2);
    c = make_chain(&cfg);
    size_t need = 0, got = 0;
    unsigned char small[16];
    assert_int_equal(qf_chain_save(c, NULL, 0, &need), QF_OK);
    assert_int_equal(qf_chain_save(c, small, sizeof small, &got), QF_ERR_BUFFER_TOO_SMALL);
    assert_true(got == need);
    assert_true(message_states(qf_chain_last_error(c), (double)need, 0));
    assert_int_equal(qf_chain_step(c, 1), QF_OK);
    qf_chain_destroy(c);
}

/* A host's state: positions and velocities set from another chain are taken exactly, and with
 * rk4 (no cached accelerations) and an abrupt start the two go on alike to rounding; a bad array is
 * refused with a message and changes nothing. */
static void test_set_state(void **state)
{
    (void)state;
    qf_chain_config cfg;
    run_config(&cfg, "rk4", 0);
    qf_chain *a = make_chain(&cfg), *b = make_chain(&cfg);
    assert_int_equal(qf_chain_step(a, 30), QF_OK);
    double x[13], v[13], xb[13], vb[13];
    size_t n;
    assert_int_equal(qf_chain_copy_array(a, QF_CHAIN_POSITIONS, x, 13, &n), QF_OK);
    assert_int_equal(qf_chain_copy_array(a, QF_CHAIN_VELOCITIES, v, 13, &n), QF_OK);
    uint64_t before = hash_of(b);
    double bad[13];
    memcpy(bad, x, sizeof bad);
    bad[4] = NAN;
    assert_int_equal(qf_chain_set_array(b, QF_CHAIN_POSITIONS, bad, 13), QF_ERR_OUT_OF_RANGE);
    assert_mentions(qf_chain_last_error(b), "positions[4]");
    assert_int_equal(qf_chain_set_array(b, QF_CHAIN_POSITIONS, x, 12), QF_ERR_INVALID_ARGUMENT);
    assert_int_equal(qf_chain_set_array(b, QF_CHAIN_MEAN_VELOCITIES, x, 13),
                     QF_ERR_INVALID_ARGUMENT);
    memcpy(bad, v, sizeof bad);
    bad[0] += 1.0; /* the drive prescribes the top sheet */
    assert_int_equal(qf_chain_set_array(b, QF_CHAIN_VELOCITIES, bad, 13), QF_ERR_INVALID_ARGUMENT);
    assert_mentions(qf_chain_last_error(b), "velocities[0]");
    assert_true(hash_of(b) == before);
    assert_status(qf_chain_set_array(b, QF_CHAIN_POSITIONS, x, 13), QF_OK, qf_chain_last_error(b));
    assert_status(qf_chain_set_array(b, QF_CHAIN_VELOCITIES, v, 13), QF_OK,
                  qf_chain_last_error(b));
    assert_int_equal(qf_chain_copy_array(b, QF_CHAIN_POSITIONS, xb, 13, &n), QF_OK);
    assert_memory_equal(x, xb, sizeof x);
    assert_int_equal(qf_chain_step(a, 20), QF_OK);
    assert_int_equal(qf_chain_step(b, 20), QF_OK);
    assert_int_equal(qf_chain_copy_array(a, QF_CHAIN_POSITIONS, x, 13, &n), QF_OK);
    assert_int_equal(qf_chain_copy_array(b, QF_CHAIN_POSITIONS, xb, 13, &n), QF_OK);
    assert_int_equal(qf_chain_copy_array(a, QF_CHAIN_VELOCITIES, v, 13, &n), QF_OK);
    assert_int_equal(qf_chain_copy_array(b, QF_CHAIN_VELOCITIES, vb, 13, &n), QF_OK);
    /* the same equations from the same state; only the clocks differ (1.5 s and 0), which
     * rounds the top's increments t1 - t0 differently in the last bits */
    for (size_t i = 0; i < 13; i++) {
        assert_close(xb[i], x[i], 1e-9, 1e-12);
        assert_close(vb[i], v[i], 1e-9, 1e-12);
    }
    qf_chain_destroy(a);
    qf_chain_destroy(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_restart_is_bit_identical),
        cmocka_unit_test(test_msbdf_save_restarts_the_history),
        cmocka_unit_test(test_restart_keeps_the_drives_dt),
        cmocka_unit_test(test_clone_is_independent),
        cmocka_unit_test(test_every_byte_change_and_truncation_is_refused),
        cmocka_unit_test(test_refusals_say_why),
        cmocka_unit_test(test_set_state),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
