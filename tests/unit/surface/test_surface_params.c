/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The surface's parameter contract: every parameter refuses NaN, +-Inf and out-of-range
 * values with a message naming it, the config is unchanged after a refused set, whole-config
 * combinations are checked, FFT-unusable sizes are refused before GSL sees them.
 */
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static void test_table(void **state)
{
    (void)state;
    const char *required[] = {"dimension", "points", "length", "hurst", "rms_height",
                              "rolloff_wavelength", "short_cutoff_wavelength",
                              "long_cutoff_wavelength", "amplitude_distribution", "seed",
                              "window", "smoothing_order", "transport_coefficient",
                              "noise_strength", "dt"};
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++) {
        size_t index;
        assert_status(qf_surface_param_find(required[i], &index), QF_OK, required[i]);
    }
    qf_param_info info = {.struct_size = sizeof info};
    for (size_t i = 0; i < qf_surface_param_count(); i++) {
        assert_status(qf_surface_param_info(i, &info), QF_OK, "info");
        assert_non_null(info.doc);
        assert_true(strlen(info.doc) > 10);
    }
    qf_surface_config cfg;
    assert_status(qf_surface_config_init(&cfg), QF_OK, "init");
    assert_status(qf_surface_config_validate(&cfg), QF_OK, qf_surface_config_last_error(&cfg));
    assert_int_equal(qf_surface_config_size(), sizeof cfg);
}

/* Every real or integer parameter: NaN (unless auto), +-Inf, and the bound violations. */
static void test_every_parameter_bad_values(void **state)
{
    (void)state;
    qf_param_info info = {.struct_size = sizeof info};
    for (size_t i = 0; i < qf_surface_param_count(); i++) {
        qf_surface_param_info(i, &info);
        qf_surface_config cfg, before;
        qf_surface_config_init(&cfg);
        double bad[10];
        int nb = 0;
        if (!(info.flags & QF_PARAM_NAN_IS_AUTO))
            bad[nb++] = NAN;
        bad[nb++] = HUGE_VAL;
        bad[nb++] = -HUGE_VAL;
        if (info.kind == QF_PARAM_CHOICE) {
            bad[nb++] = -1;
            bad[nb++] = info.upper + 1; /* one past the last choice */
            bad[nb++] = 0.5;
        } else if (isfinite(info.lower)) {
            /* the bound itself when exclusive (zero for the positive ones), and below it */
            if (!(info.flags & QF_PARAM_LOWER_INCLUSIVE))
                bad[nb++] = info.lower;
            bad[nb++] = info.lower - fmax(1, fabs(info.lower));
        }
        if (info.kind != QF_PARAM_CHOICE && isfinite(info.upper))
            bad[nb++] = (info.flags & QF_PARAM_UPPER_INCLUSIVE)
                            ? info.upper + fmax(1, info.upper) /* 2^53 + 1 is 2^53 */
                            : info.upper;
        if (info.kind == QF_PARAM_INTEGER)
            bad[nb++] = 2.5;
        for (int j = 0; j < nb; j++) {
            memcpy(&before, &cfg, sizeof cfg);
            qf_status st = qf_surface_config_set(&cfg, info.name, bad[j]);
            assert_status(st, QF_ERR_OUT_OF_RANGE, info.name);
            assert_memory_equal(&before, &cfg, offsetof(qf_surface_config, last_error));
            /* and from text, as the command line sets it */
            char text[64];
            snprintf(text, sizeof text, "%.17g", bad[j]);
            st = qf_surface_config_set_string(&cfg, info.name, text);
            assert_true(st == QF_ERR_OUT_OF_RANGE || st == QF_ERR_WRONG_TYPE);
            assert_non_null(strstr(qf_surface_config_last_error(&cfg), info.name));
            assert_memory_equal(&before, &cfg, offsetof(qf_surface_config, last_error));
        }
    }
}

static qf_status create_with(const char *name, double value, char *msg, size_t size)
{
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_status st = qf_surface_config_set(&cfg, name, value);
    if (st != QF_OK) {
        snprintf(msg, size, "%s", qf_surface_config_last_error(&cfg));
        return st;
    }
    qf_surface *s = NULL;
    st = qf_surface_create(&cfg, &s, msg, size);
    if (st == QF_OK)
        qf_surface_destroy(s);
    else
        assert_null(s);
    return st;
}

static void test_fft_sizes(void **state)
{
    (void)state;
    char msg[QF_ERROR_MESSAGE_SIZE];
    const double bad[] = {0, 1, 2, 3, 5, 1023, 1022 /* 2*7*73 */, 22 /* 2*11 */, 2 * 8191};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        qf_status st = create_with("points", bad[i], msg, sizeof msg);
        assert_status(st, QF_ERR_OUT_OF_RANGE, msg);
        assert_non_null(strstr(msg, "points"));
    }
    const double good[] = {4, 6, 8, 10, 12, 14, 1000, 1024, 2 * 3 * 5 * 7 * 4};
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++)
        assert_status(create_with("points", good[i], msg, sizeof msg), QF_OK, msg);
    /* maps: the side is limited to 8192 */
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "dimension", 2);
    qf_surface_config_set(&cfg, "points", 16384);
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_OUT_OF_RANGE, "2-D side");
    assert_non_null(strstr(qf_surface_config_last_error(&cfg), "points"));
    /* the analysis refuses the same sizes, with a message */
    double z[22] = {0}, q[16], c[16];
    size_t count;
    assert_status(qf_surface_analyse_psd(z, 22, 1, 1, 0, 0, 0, q, c, NULL, 16, &count, msg,
                                         sizeof msg),
                  QF_ERR_OUT_OF_RANGE, msg);
    assert_status(qf_surface_analyse_psd(z, 3, 1, 1, 0, 0, 0, q, c, NULL, 16, &count, msg,
                                         sizeof msg),
                  QF_ERR_OUT_OF_RANGE, msg);
    assert_status(qf_surface_analyse_psd(z, 4, 5, 1, 1, 0, 0, q, c, NULL, 16, &count, msg,
                                         sizeof msg),
                  QF_ERR_OUT_OF_RANGE, msg);
}

static void test_combinations(void **state)
{
    (void)state;
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "smoothing_order", 3);
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_OUT_OF_RANGE, "order 3");
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "rolloff_wavelength", 2e-6); /* > L = long cut-off */
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_OUT_OF_RANGE, "rolloff > long");
    assert_non_null(strstr(qf_surface_config_last_error(&cfg), "rolloff_wavelength"));
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "short_cutoff_wavelength", 1e-6 / 1024); /* < 2 dx */
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_OUT_OF_RANGE, "short < nyquist");
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "rolloff_wavelength", 1e-7);
    qf_surface_config_set(&cfg, "short_cutoff_wavelength", 2e-7); /* > rolloff */
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_OUT_OF_RANGE, "short > rolloff");
    qf_surface_config_init(&cfg);
    qf_surface_config_init(&cfg);
    qf_surface_config_set(&cfg, "long_cutoff_wavelength", 0.3e-6);
    qf_surface_config_set(&cfg, "rolloff_wavelength", 0.3e-6);
    qf_surface_config_set(&cfg, "short_cutoff_wavelength", 0.26e-6); /* no k in (3.33, 3.85) */
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_OUT_OF_RANGE, "empty band");
    assert_non_null(strstr(qf_surface_config_last_error(&cfg), "no grid mode"));
    qf_surface_config_init(&cfg);
    qf_surface_config_set_string(&cfg, "transport", "layer");
    qf_surface_config_set(&cfg, "smoothing_order", 4);
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_NOT_SUPPORTED, "layer order 4");
    qf_surface_config_init(&cfg);
    assert_status(qf_surface_config_set_string(&cfg, "window", "hamming"),
                  QF_ERR_OUT_OF_RANGE, "unknown choice");
    assert_status(qf_surface_config_set_string(&cfg, "points", "1024x"), QF_ERR_WRONG_TYPE,
                  qf_surface_config_last_error(&cfg));
    assert_status(qf_surface_config_set(&cfg, "no_such", 1), QF_ERR_UNKNOWN_PARAMETER, "name");
    /* size-prefixed: a wrong struct_size is refused */
    cfg.struct_size = 12;
    qf_surface *s = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_create(&cfg, &s, msg, sizeof msg), QF_ERR_ABI_MISMATCH, msg);
    assert_null(s);
}

/* The wavelengths order short <= rolloff <= long, each automatic one following another: a
 * refusal opens with the one the user set and says where the automatic one came from. */
static void expect_opening(const char *const *set, const double *values, const char *opening,
                           const char *origin)
{
    qf_surface_config cfg;
    qf_surface_config_init(&cfg);
    for (size_t i = 0; set[i] != NULL; i++)
        assert_int_equal(qf_surface_config_set(&cfg, set[i], values[i]), QF_OK);
    assert_status(qf_surface_config_validate(&cfg), QF_ERR_OUT_OF_RANGE, opening);
    const char *msg = qf_surface_config_last_error(&cfg);
    if (strncmp(msg, opening, strlen(opening)) != 0 || strstr(msg, origin) == NULL) {
        print_error("message: %s\nexpected it to open with: %s\nand to hold: %s\n", msg,
                    opening, origin);
        fail();
    }
}

static void test_wavelength_order_names_what_was_set(void **state)
{
    (void)state;
    /* L = 1 um, N = 1024: the automatic short cut-off is 2 L/N = 1.953125 nm */
    static const char *const lng[] = {"long_cutoff_wavelength", NULL};
    static const char *const roll[] = {"rolloff_wavelength", NULL};
    static const char *const shrt[] = {"short_cutoff_wavelength", NULL};
    static const char *const long_short[] = {"long_cutoff_wavelength",
                                             "short_cutoff_wavelength", NULL};
    static const char *const roll_short[] = {"rolloff_wavelength", "short_cutoff_wavelength",
                                             NULL};
    expect_opening(lng, (double[]){1e-300},
                   "surface parameter 'long_cutoff_wavelength' = 1e-300 m is out of range: "
                   "must be >= short_cutoff_wavelength = 1.95312e-09 m",
                   "(auto: 2 length/points, the grid's Nyquist wavelength); "
                   "rolloff_wavelength (auto) follows it");
    expect_opening(roll, (double[]){1e-9},
                   "surface parameter 'rolloff_wavelength' = 1e-09 m is out of range: must be "
                   ">= short_cutoff_wavelength = 1.95312e-09 m",
                   "(auto: 2 length/points");
    expect_opening(roll, (double[]){2e-6},
                   "surface parameter 'rolloff_wavelength' = 2e-06 m is out of range: must be "
                   "<= long_cutoff_wavelength = 1e-06 m",
                   "(auto: length)");
    expect_opening(shrt, (double[]){2e-6},
                   "surface parameter 'short_cutoff_wavelength' = 2e-06 m is out of range: "
                   "must be <= rolloff_wavelength = 1e-06 m",
                   "(auto: long_cutoff_wavelength = length)");
    expect_opening(long_short, (double[]){1e-7, 2e-7},
                   "surface parameter 'short_cutoff_wavelength' = 2e-07 m is out of range: "
                   "must be <= rolloff_wavelength = 1e-07 m",
                   "(auto: long_cutoff_wavelength)");
    expect_opening(roll_short, (double[]){1e-7, 2e-7},
                   "surface parameter 'short_cutoff_wavelength' = 2e-07 m is out of range: "
                   "must be <= rolloff_wavelength = 1e-07 m",
                   "1e-07 m");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_every_parameter_bad_values),
        cmocka_unit_test(test_fft_sizes),
        cmocka_unit_test(test_combinations),
        cmocka_unit_test(test_wavelength_order_names_what_was_set),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
