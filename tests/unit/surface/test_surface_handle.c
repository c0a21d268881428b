/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The surface handle's contract: reproducible from the seed, heights in and out, the drive
 * and observe callbacks (D = h v / 2 from the drive, NaN for what a surface cannot know, the
 * PSD readable during the run, mutation refused while busy), bad input leaves it unchanged.
 */
#include <stdlib.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_surface *make(const char *key, const char *value)
{
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "points", 256);
    if (key)
        assert_status(qf_surface_config_set_string(&cfg, key, value), QF_OK,
                      qf_surface_config_last_error(&cfg));
    qf_surface *s = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_create(&cfg, &s, msg, sizeof msg), QF_OK, msg);
    return s;
}

static void test_reproducible(void **state)
{
    (void)state;
    {
        qf_surface_config bad;
        qf_surface_config_init(&bad);
        qf_surface_config_set(&bad, "seed", 5);
        qf_surface *h = NULL;
        assert_status(qf_surface_create(&bad, &h, NULL, 0), QF_OK, "create");
        qf_surface_config_set(&bad, "seed", 0); /* refused: leaves a message in `bad` */
        qf_surface_config eff = {.struct_size = sizeof eff};
        strcpy(eff.last_error, "stale");
        qf_surface_get_config(h, &eff);
        assert_string_equal(eff.last_error, "");
        assert_close((double)eff.seed, 5, 0, 0);
        qf_surface_destroy(h);
    }
    qf_surface *a = make(NULL, NULL), *b = make(NULL, NULL), *c = make("seed", "2");
    uint64_t ha, hb, hc;
    qf_surface_state_hash(a, &ha);
    qf_surface_state_hash(b, &hb);
    qf_surface_state_hash(c, &hc);
    assert_true(ha == hb);
    assert_true(ha != hc);
    qf_surface_step(a, 3);
    qf_surface_step(b, 3);
    qf_surface_state_hash(a, &ha);
    qf_surface_state_hash(b, &hb);
    assert_true(ha == hb);
    /* the handle's own statistics agree with the analysis of its heights */
    double z[256];
    size_t count;
    qf_surface_copy_heights(c, z, 256, &count);
    qf_surface_stats s1 = {.struct_size = sizeof s1}, s2 = {.struct_size = sizeof s2};
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_surface_stats_get(c, &s1);
    assert_status(qf_surface_analyse_stats(z, 256, 1, 1e-6, 0, &s2, msg, sizeof msg), QF_OK, msg);
    assert_close(s1.rms_height, s2.rms_height, 0, 1e-12);
    assert_close(s1.rms_slope, s2.rms_slope, 0, 1e-12);
    assert_close(s1.rms_curvature, s2.rms_curvature, 0, 1e-12);
    assert_true(s1.rms_slope > 0 && s1.rms_curvature > 0);
    qf_surface_destroy(a);
    qf_surface_destroy(b);
    qf_surface_destroy(c);
}

/* A sine z = a sin(2 pi m x / L): h_rms = a/sqrt 2, slope a k/sqrt 2, curvature a k^2/sqrt 2,
 * PSD only at mode m with C = |zhat|^2/L = (a L/2)^2 / L; with the Hann window the peak
 * keeps its power (sum of C over the leaked modes is the same). */
static void test_analysis_of_a_sine(void **state)
{
    (void)state;
    enum { N = 128, MODE = 5 };
    const double L = 2e-6, a = 3e-9, k = 2 * 3.14159265358979323846 * MODE / L;
    double z[N], q[N / 2], c[N / 2];
    for (int j = 0; j < N; j++)
        z[j] = 1e-9 + a * sin(k * L * j / N);
    qf_surface_stats st = {.struct_size = sizeof st};
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_analyse_stats(z, N, 1, L, 0, &st, msg, sizeof msg), QF_OK, msg);
    assert_close(st.mean_height, 1e-9, 1e-24, 0);
    assert_close(st.rms_height, a / sqrt(2), 0, 1e-12);
    assert_close(st.rms_slope, a * k / sqrt(2), 0, 1e-12);
    assert_close(st.rms_curvature, a * k * k / sqrt(2), 0, 1e-12);
    size_t count;
    for (int w = 0; w < 2; w++) {
        assert_status(qf_surface_analyse_psd(z, N, 1, L, 0, w, 0, q, c, NULL, N / 2, &count,
                                             msg, sizeof msg),
                      QF_OK, msg);
        assert_int_equal(count, N / 2);
        double total = 0;
        for (int m = 0; m < N / 2; m++)
            total += 2 * c[m] / L;
        assert_close(total, a * a / 2, 0, w ? 1e-3 : 1e-12);
        if (!w)
            assert_close(c[MODE - 1], a * a * L / 4, 0, 1e-12);
        assert_close(q[MODE - 1], k, 0, 1e-12);
    }
    /* log bins: fewer points, counts add up to all modes */
    double qb[10], cb[10], nb[10];
    assert_status(qf_surface_analyse_psd(z, N, 1, L, 0, 0, 10, qb, cb, nb, 10, &count, msg,
                                         sizeof msg),
                  QF_OK, msg);
    double modes = 0;
    for (size_t i = 0; i < count; i++)
        modes += nb[i];
    assert_close(modes, N / 2, 0, 0);
    /* too small a buffer */
    assert_status(qf_surface_analyse_psd(z, N, 1, L, 0, 0, 0, q, c, NULL, 3, &count, msg,
                                         sizeof msg),
                  QF_ERR_BUFFER_TOO_SMALL, msg);
    /* a non-finite height is named */
    z[7] = NAN;
    assert_status(qf_surface_analyse_psd(z, N, 1, L, 0, 0, 0, q, c, NULL, N / 2, &count, msg,
                                         sizeof msg),
                  QF_ERR_INVALID_ARGUMENT, msg);
    assert_non_null(strstr(msg, "height 7"));
    z[7] = 0;
    const double bad_l[] = {0, -1, NAN, HUGE_VAL};
    for (int i = 0; i < 4; i++)
        assert_status(qf_surface_analyse_psd(z, N, 1, bad_l[i], 0, 0, 0, q, c, NULL, N / 2,
                                             &count, msg, sizeof msg),
                      QF_ERR_OUT_OF_RANGE, msg);
    assert_status(qf_surface_analyse_psd(z, N, 1, L, 0, 7, 0, q, c, NULL, N / 2, &count, msg,
                                         sizeof msg),
                  QF_ERR_OUT_OF_RANGE, msg);
}

/* A product of sines on square and non-square maps (the transposed and the strided column
 * pass): z = a sin(kx x) sin(ky y) has h_rms = a/2, rms |grad z| = (a/2) sqrt(kx^2 + ky^2). */
static void test_map_analysis(void **state)
{
    (void)state;
    const size_t shapes[3][2] = {{16, 16}, {32, 8}, {8, 24}};
    for (int s = 0; s < 3; s++) {
        size_t nx = shapes[s][0], ny = shapes[s][1];
        double lx = 1e-6 * (double)nx, ly = 1e-6 * (double)ny, a = 2e-9;
        double kx = 2 * 3.14159265358979323846 * 3 / lx, ky = 2 * 3.14159265358979323846 * 2 / ly;
        double *z = malloc(nx * ny * sizeof *z);
        for (size_t iy = 0; iy < ny; iy++)
            for (size_t ix = 0; ix < nx; ix++)
                z[iy * nx + ix] =
                    a * sin(kx * lx * (double)ix / (double)nx) * sin(ky * ly * (double)iy / (double)ny);
        qf_surface_stats st = {.struct_size = sizeof st};
        char msg[QF_ERROR_MESSAGE_SIZE];
        assert_status(qf_surface_analyse_stats(z, nx, ny, lx, ly, &st, msg, sizeof msg), QF_OK,
                      msg);
        assert_close(st.rms_height, a / 2, 0, 1e-12);
        assert_close(st.rms_slope, a / 2 * sqrt(kx * kx + ky * ky), 0, 1e-12);
        assert_close(st.rms_curvature, 0.5 * a / 2 * (kx * kx + ky * ky), 0, 1e-12);
        free(z);
    }
}

static void test_fit_bad_input(void **state)
{
    (void)state;
    double q[5] = {1, 2, 3, 4, 5}, c[5] = {1, 0.25, 1.0 / 9, 1.0 / 16, 0.04};
    qf_surface_fit fit = {.struct_size = sizeof fit};
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_fit_psd(q, c, 5, 1, 5, 1, &fit, msg, sizeof msg), QF_OK, msg);
    assert_close(fit.slope, -2, 0, 1e-12);
    assert_close(fit.hurst, 0.5, 0, 1e-12);
    assert_status(qf_surface_fit_psd(q, c, 5, 1, 2, 1, &fit, msg, sizeof msg),
                  QF_ERR_INVALID_ARGUMENT, msg); /* 2 points */
    assert_status(qf_surface_fit_psd(q, c, 5, 3, 1, 1, &fit, msg, sizeof msg),
                  QF_ERR_OUT_OF_RANGE, msg);
    assert_status(qf_surface_fit_psd(q, c, 5, NAN, 5, 1, &fit, msg, sizeof msg),
                  QF_ERR_OUT_OF_RANGE, msg);
    assert_status(qf_surface_fit_psd(q, c, 5, 1, 5, 3, &fit, msg, sizeof msg),
                  QF_ERR_OUT_OF_RANGE, msg);
    assert_status(qf_surface_fit_psd(NULL, c, 5, 1, 5, 1, &fit, msg, sizeof msg),
                  QF_ERR_NULL_ARGUMENT, msg);
    double qq[3] = {2, 2, 2};
    assert_status(qf_surface_fit_psd(qq, c, 3, 1, 5, 1, &fit, msg, sizeof msg),
                  QF_ERR_INVALID_ARGUMENT, msg); /* no spread in q */
}

typedef struct run_log {
    qf_surface *s;
    int drives, observations, psd_points, busy_refused, nan_fields;
    double last_d;
} run_log;

static int drive(qf_drive *d, void *user)
{
    run_log *log = user;
    log->drives++;
    d->velocity = 2.0;
    d->layer_depth = 1e-8 * (double)(d->step + 1);
    return 0;
}

static int observe(const qf_observation *o, void *user)
{
    run_log *log = user;
    log->observations++;
    size_t count;
    if (qf_surface_copy_psd(log->s, NULL, NULL, NULL, 0, &count) == QF_OK)
        log->psd_points = (int)count;
    if (qf_surface_step(log->s, 1) == QF_ERR_BUSY && qf_surface_generate(log->s) == QF_ERR_BUSY)
        log->busy_refused++;
    log->nan_fields += isnan(o->friction_coefficient) && isnan(o->shear_stress) &&
                       isnan(o->wear_velocity) && isnan(o->kinetic_energy);
    qf_surface_transport_coefficient(log->s, &log->last_d);
    return o->step >= 6 ? 1 : 0;
}

static void test_callbacks(void **state)
{
    (void)state;
    qf_surface *s = make("transport", "layer");
    run_log log = {.s = s};
    double d;
    qf_surface_transport_coefficient(s, &d);
    assert_close(d, 0.5 * 1e-8 * 1.0, 0, 1e-15); /* config layer_depth x velocity / 2 */
    assert_status(qf_surface_set_drive(s, drive, &log), QF_OK, "drive");
    assert_status(qf_surface_set_observer(s, observe, &log, 2), QF_OK, "observer");
    assert_status(qf_surface_set_observer(s, observe, &log, 0), QF_ERR_OUT_OF_RANGE, "every 0");
    assert_status(qf_surface_step(s, 100), QF_STOPPED, qf_surface_last_error(s));
    assert_int_equal(log.drives, 6);
    assert_int_equal(log.observations, 3);
    assert_int_equal(log.busy_refused, 3);
    assert_int_equal(log.nan_fields, 3);
    assert_int_equal(log.psd_points, 128);
    assert_close(log.last_d, 0.5 * 6e-8 * 2.0, 0, 1e-12);
    qf_observation o = {.struct_size = sizeof o};
    qf_surface_observe(s, &o);
    assert_int_equal(o.step, 6);
    assert_close(o.layer_depth, 6e-8, 0, 1e-12);
    assert_close(o.sliding_velocity, 2.0, 0, 0);
    assert_true(isnan(o.normal_stress));
    qf_surface_destroy(s);
}

static int bad_drive(qf_drive *d, void *user)
{
    (void)user;
    d->layer_depth = d->step == 1 ? -1.0 : 1e-8;
    return 0;
}

static int abort_drive(qf_drive *d, void *user)
{
    (void)d;
    (void)user;
    return -3;
}

static int huge_drive(qf_drive *d, void *user)
{
    (void)user;
    d->velocity = 1e300;
    d->layer_depth = 1e300; /* D = h v / 2 overflows */
    return 0;
}

/* Non-finite D from the drive, or a noise amplitude that overflows: refused, state kept. */
static void test_overflow_refused(void **state)
{
    (void)state;
    qf_surface *s = make("transport", "layer");
    uint64_t before, after;
    qf_surface_state_hash(s, &before);
    qf_surface_set_drive(s, huge_drive, NULL);
    assert_status(qf_surface_step(s, 1), QF_ERR_INVALID_ARGUMENT, "D = inf");
    assert_non_null(strstr(qf_surface_last_error(s), "velocity"));
    qf_surface_state_hash(s, &after);
    assert_true(before == after);
    qf_surface_destroy(s);
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "points", 64);
    qf_surface_config_set(&cfg, "noise_strength", 1e300);
    qf_surface_config_set(&cfg, "dt", 1e300);
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_OUT_OF_RANGE, "noise overflow");
    assert_non_null(strstr(qf_surface_config_last_error(&cfg), "noise_strength"));
    qf_surface_config_init(&cfg);
    qf_surface_config_set_string(&cfg, "transport", "layer");
    qf_surface_config_set(&cfg, "layer_depth", 1e300);
    qf_surface_config_set(&cfg, "velocity", 1e300);
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_OUT_OF_RANGE, "D = inf in config");
}

static void test_bad_use(void **state)
{
    (void)state;
    qf_surface *s = make("transport", "layer");
    qf_surface_set_drive(s, bad_drive, NULL);
    assert_status(qf_surface_step(s, 5), QF_ERR_INVALID_ARGUMENT, "negative depth");
    assert_non_null(strstr(qf_surface_last_error(s), "layer_depth"));
    qf_observation o = {.struct_size = sizeof o};
    qf_surface_observe(s, &o);
    assert_int_equal(o.step, 1); /* stopped before the bad step */
    qf_surface_set_drive(s, abort_drive, NULL);
    assert_status(qf_surface_step(s, 1), QF_ERR_ABORTED, "abort");
    qf_surface_set_drive(s, NULL, NULL);
    const double bad_durations[] = {-1, NAN, HUGE_VAL};
    for (int i = 0; i < 3; i++)
        assert_status(qf_surface_advance(s, bad_durations[i]), QF_ERR_OUT_OF_RANGE, "duration");
    uint64_t before, after;
    qf_surface_state_hash(s, &before);
    double z[256] = {0};
    z[3] = NAN;
    assert_status(qf_surface_set_heights(s, z, 256), QF_ERR_INVALID_ARGUMENT, "NaN height");
    assert_status(qf_surface_set_heights(s, z, 255), QF_ERR_INVALID_ARGUMENT, "count");
    assert_status(qf_surface_set_heights(s, NULL, 256), QF_ERR_NULL_ARGUMENT, "NULL");
    double small[4];
    size_t count;
    assert_status(qf_surface_copy_heights(s, small, 4, &count), QF_ERR_BUFFER_TOO_SMALL, "cap");
    qf_surface_state_hash(s, &after);
    assert_true(before == after);
    z[3] = 1e-9;
    assert_status(qf_surface_set_heights(s, z, 256), QF_OK, "set");
    double back[256];
    qf_surface_copy_heights(s, back, 256, &count);
    assert_memory_equal(z, back, sizeof z);
    assert_status(qf_surface_run(s), QF_OK, qf_surface_last_error(s)); /* duration 1 s */
    assert_status(qf_surface_observe(s, &o), QF_OK, "observe");
    assert_close(o.time, 1.0, 0, 1e-12);
    qf_surface *other = s;
    assert_status(qf_surface_create(NULL, &other, NULL, 0), QF_ERR_NULL_ARGUMENT, "NULL cfg");
    assert_null(other);
    qf_surface_destroy(NULL);
    qf_surface_destroy(s);
}

/* A 2-D map: heights and PSD by rings; the Hann window on a generated map keeps h_rms. */
static void test_map(void **state)
{
    (void)state;
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "dimension", 2);
    qf_surface_config_set(&cfg, "points", 64);
    qf_surface *s = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_create(&cfg, &s, msg, sizeof msg), QF_OK, msg);
    size_t nx, ny, count;
    qf_surface_shape(s, &nx, &ny);
    assert_int_equal(nx, 64);
    assert_int_equal(ny, 64);
    qf_surface_copy_psd(s, NULL, NULL, NULL, 0, &count);
    assert_int_equal(count, 32); /* rings 1 .. N/2 */
    qf_surface_step(s, 2);
    qf_surface_stats st = {.struct_size = sizeof st};
    qf_surface_stats_get(s, &st);
    assert_true(st.rms_height > 0 && isfinite(st.rms_curvature));
    qf_surface_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reproducible), cmocka_unit_test(test_analysis_of_a_sine),
        cmocka_unit_test(test_fit_bad_input), cmocka_unit_test(test_callbacks),
        cmocka_unit_test(test_bad_use),       cmocka_unit_test(test_map),
        cmocka_unit_test(test_overflow_refused), cmocka_unit_test(test_map_analysis),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
