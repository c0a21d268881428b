/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The MCA handle: packing, masses, body ids, copy-out size query, callbacks, busy lock. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca *make(const char *boundary, int columns, int rows)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", boundary);
    c.columns = columns;
    c.rows = rows;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

static void test_packing(void **state)
{
    (void)state;
    qf_mca *m = make("friction", 5, 6);
    size_t n;
    assert_status(qf_mca_copy_array(m, QF_MCA_POSITIONS, NULL, 0, &n), QF_OK, "size");
    assert_int_equal(n, 2 * 30);
    double *p = malloc(n * sizeof *p), ids[30], rows[30];
    assert_status(qf_mca_copy_array(m, QF_MCA_POSITIONS, p, n - 1, &n), QF_ERR_BUFFER_TOO_SMALL,
                  "small");
    assert_status(qf_mca_copy_array(m, QF_MCA_POSITIONS, p, n, &n), QF_OK, "copy");
    assert_status(qf_mca_copy_array(m, QF_MCA_BODY_IDS, ids, 30, &n), QF_OK, "ids");
    assert_status(qf_mca_copy_array(m, QF_MCA_ORIGIN_ROWS, rows, 30, &n), QF_OK, "rows");
    double d = 2.5e-9, pitch = d * sqrt(3) / 2;
    for (int r = 0; r < 6; r++)
        for (int c = 0; c < 5; c++) {
            int k = r * 5 + c;
            assert_close(p[2 * k], (c + 0.5 * (r % 2)) * d, 1e-25, 1e-15);
            assert_close(p[2 * k + 1], r * pitch, 1e-25, 1e-15);
            assert_close(rows[k], r, 0, 0);
            int body = r == 0 ? QF_MCA_BODY_BASE : r == 5 ? QF_MCA_BODY_TOP
                                                         : r < 3 ? QF_MCA_BODY_LOWER
                                                                 : QF_MCA_BODY_UPPER;
            assert_close(ids[k], body, 0, 0);
        }
    free(p);
    qf_mca_stats st = {.struct_size = sizeof st};
    assert_status(qf_mca_stats_get(m, &st), QF_OK, "stats");
    assert_int_equal(st.automata, 30);
    /* Bonds: 3 per automaton on the periodic-x strip minus the last row's upward pairs (5*2),
     * rigid-rigid pairs within the top and base rows (2*5), and the 10 interface pairs
     * between rows 2 and 3, which are unlinked candidates instead. */
    assert_int_equal(st.linked_pairs, 90 - 10 - 10 - 10);
    assert_int_equal(st.candidate_pairs, 10);
    qf_mca_destroy(m);

    m = make("periodic", 4, 4);
    qf_mca_stats_get(m, &st);
    assert_int_equal(st.linked_pairs, 3 * 16); /* every automaton has six linked neighbours */
    assert_int_equal(st.candidate_pairs, 0);
    size_t np;
    assert_status(qf_mca_copy_array(m, QF_MCA_PAIRS, NULL, 0, &np), QF_OK, "pairs");
    assert_int_equal(np, 5 * 48);
    assert_status(qf_mca_copy_array(m, 99, NULL, 0, &np), QF_ERR_INVALID_ARGUMENT, "which");
    /* Bad strains leave the block as it was; a good one gives every automaton the same
     * homogenised stress (a homogeneous state), equal to the block mean. */
    uint64_t h0, h1;
    qf_mca_state_hash(m, &h0);
    assert_status(qf_mca_apply_strain(m, NAN, 0), QF_ERR_OUT_OF_RANGE, "nan strain");
    assert_status(qf_mca_apply_strain(m, 0, 0.5), QF_ERR_OUT_OF_RANGE, "large strain");
    assert_non_null(strstr(qf_mca_last_error(m), "eyy"));
    qf_mca_state_hash(m, &h1);
    assert_true(h0 == h1);
    assert_status(qf_mca_apply_strain(m, 1e-4, -2e-4), QF_OK, qf_mca_last_error(m));
    double stress[3 * 16], mean[3];
    assert_status(qf_mca_copy_array(m, QF_MCA_STRESS, stress, 48, &np), QF_OK, "stress");
    assert_status(qf_mca_mean_stress(m, mean), QF_OK, "mean");
    for (size_t i = 0; i < 16; i++)
        for (int k = 0; k < 3; k++)
            assert_close(stress[3 * i + (size_t)k], mean[k], 1e-9 * fabs(mean[0]), 1e-9);
    /* Hooke's law to O(strain) (finite-strain geometry): 2G eps + lambda tr(eps). */
    double G = 206e9 / 2.6, lam = 206e9 * 0.3 / (1.3 * 0.4), tr = -1e-4;
    assert_close(mean[0], 2 * G * 1e-4 + lam * tr, 0, 2e-3);
    assert_close(mean[1], 2 * G * -2e-4 + lam * tr, 0, 2e-3);
    assert_close(mean[2], 0, 1e-9 * fabs(mean[1]), 0);
    qf_mca_destroy(m);
}

static int stop_at(const qf_observation *o, void *user)
{
    int *calls = user;
    (*calls)++;
    return o->step >= 30 ? 1 : 0;
}

typedef struct drive_ctx {
    qf_mca *m;
    int busy_seen;
} drive_ctx;

static int drive(qf_drive *d, void *user)
{
    drive_ctx *ctx = user;
    ctx->busy_seen += qf_mca_step(ctx->m, 1) == QF_ERR_BUSY;
    d->velocity = 2.0;
    d->pressure = 1e8;
    return 0;
}

static void test_callbacks(void **state)
{
    (void)state;
    qf_mca *m = make("friction", 6, 6);
    int calls = 0;
    assert_status(qf_mca_set_observer(m, stop_at, &calls, 0), QF_ERR_OUT_OF_RANGE, "every 0");
    assert_status(qf_mca_set_observer(m, stop_at, &calls, 10), QF_OK, "observer");
    drive_ctx ctx = {m, 0};
    assert_status(qf_mca_set_drive(m, drive, &ctx), QF_OK, "drive");
    assert_status(qf_mca_step(m, 100), QF_STOPPED, qf_mca_last_error(m));
    assert_int_equal(calls, 3);
    assert_int_equal(ctx.busy_seen, 30);
    qf_observation o = {.struct_size = sizeof o};
    assert_status(qf_mca_observe(m, &o), QF_OK, "observe");
    assert_int_equal(o.step, 30);
    assert_close(o.normal_stress, 1e8, 0, 0);
    assert_true(isnan(o.layer_depth));
    assert_true(isfinite(o.friction_coefficient) && isfinite(o.kinetic_energy));
    /* The ramp (1 ns) scales the drive velocity. */
    assert_close(o.sliding_velocity, 2.0 * o.time / 1e-9, 0, 1e-12);
    double prof[6];
    size_t np;
    assert_status(qf_mca_copy_array(m, QF_MCA_VELOCITY_PROFILE, NULL, 0, &np), QF_OK, "size");
    assert_int_equal(np, 6);
    assert_status(qf_mca_copy_array(m, QF_MCA_VELOCITY_PROFILE, prof, 6, &np), QF_OK, "profile");
    assert_close(prof[0], 0, 0, 0);                    /* fixed base */
    assert_close(prof[5], o.sliding_velocity, 0, 1e-12); /* rigid top at the drive speed */
    assert_status(qf_mca_advance(m, -1), QF_ERR_OUT_OF_RANGE, "negative duration");
    assert_status(qf_mca_apply_strain(m, 1e-4, 0), QF_ERR_NOT_SUPPORTED, "friction strain");
    qf_mca_destroy(m);
}

static int bad_drive(qf_drive *d, void *user)
{
    (void)user;
    d->pressure = -1;
    return 0;
}

static void test_bad_drive_restores(void **state)
{
    (void)state;
    qf_mca *m = make("friction", 6, 6);
    assert_status(qf_mca_step(m, 5), QF_OK, "step");
    uint64_t h0, h1;
    qf_mca_state_hash(m, &h0);
    qf_mca_set_drive(m, bad_drive, NULL);
    assert_status(qf_mca_step(m, 5), QF_ERR_INVALID_ARGUMENT, "bad pressure");
    assert_non_null(strstr(qf_mca_last_error(m), "pressure"));
    qf_mca_state_hash(m, &h1);
    assert_true(h0 == h1);
    qf_mca_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_packing),
        cmocka_unit_test(test_callbacks),
        cmocka_unit_test(test_bad_drive_restores),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
