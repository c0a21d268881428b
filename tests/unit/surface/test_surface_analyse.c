/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Analysis of host heights at the ends of the double range: heights and lengths scaled by
 * powers of two give exactly the scaled statistics and PSD (no overflow inside the transform,
 * no precision lost), and a statistic or PSD value that is itself beyond the range of a
 * double is an error naming it, never QF_OK with Inf or NaN.
 */
#include <math.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define N 64

static void profile(double *z, double scale)
{
    uint64_t x = 0x9e3779b97f4a7c15u;
    for (size_t i = 0; i < N; i++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        z[i] = scale * ((double)(x >> 11) / 9007199254740992.0 - 0.5);
    }
}

static qf_status stats_of(const double *z, size_t nx, size_t ny, double lx, double ly,
                          qf_surface_stats *st, char *msg)
{
    memset(st, 0, sizeof *st);
    st->struct_size = sizeof *st;
    return qf_surface_analyse_stats(z, nx, ny, lx, ly, st, msg, QF_ERROR_MESSAGE_SIZE);
}

/* Power-of-two scalings: statistics scale exactly (heights 2^kz, lengths 2^kl). */
static void test_scaling_is_exact(void **state)
{
    (void)state;
    double z[N], zs[N];
    char msg[QF_ERROR_MESSAGE_SIZE];
    profile(z, 1e-9);
    qf_surface_stats ref, st;
    assert_status(stats_of(z, N, 1, 1e-6, NAN, &ref, msg), QF_OK, msg);
    const int kz[] = {900, 0, -900, 1000, 300}; /* every statistic stays a normal double */
    const int kl[] = {0, 400, -450, 500, -300};
    for (size_t c = 0; c < 5; c++) {
        for (size_t i = 0; i < N; i++)
            zs[i] = ldexp(z[i], kz[c]);
        assert_status(stats_of(zs, N, 1, ldexp(1e-6, kl[c]), NAN, &st, msg), QF_OK, msg);
        assert_close(st.rms_height, ldexp(ref.rms_height, kz[c]), 0, 1e-15);
        assert_close(st.rms_slope, ldexp(ref.rms_slope, kz[c] - kl[c]), 0, 1e-15);
        assert_close(st.rms_curvature, ldexp(ref.rms_curvature, kz[c] - 2 * kl[c]), 0, 1e-15);
        assert_close(st.mean_height, ldexp(ref.mean_height, kz[c]),
                     1e-15 * ldexp(ref.rms_height, kz[c]), 0);
        /* PSD: C ~ z^2 L, q ~ 1/L */
        double q0[N], c0[N], q1[N], c1[N];
        size_t n0, n1;
        assert_status(qf_surface_analyse_psd(z, N, 1, 1e-6, NAN, 0, 0, q0, c0, NULL, N, &n0,
                                             msg, sizeof msg),
                      QF_OK, msg);
        int e = 2 * kz[c] + kl[c]; /* C_ref ~ 1e-24 m^3: 2^e beyond 2^1700 overflows */
        qf_status s = qf_surface_analyse_psd(zs, N, 1, ldexp(1e-6, kl[c]), NAN, 0, 0, q1, c1,
                                             NULL, N, &n1, msg, sizeof msg);
        if (e >= 1700) {
            assert_status(s, QF_ERR_OUT_OF_RANGE, msg);
            assert_non_null(strstr(msg, "PSD C(q) overflows"));
            continue;
        }
        assert_status(s, QF_OK, msg);
        if (e < -900) /* C underflows to subnormals: nothing exact to compare */
            continue;
        assert_int_equal(n0, n1);
        for (size_t i = 0; i < n0; i++) {
            assert_close(q1[i], ldexp(q0[i], -kl[c]), 0, 1e-15);
            assert_close(c1[i], ldexp(c0[i], 2 * kz[c] + kl[c]), 0, 1e-14);
        }
    }
}

/* Heights of +-1e308: representable statistics are returned, the others are errors. */
static void test_extremes(void **state)
{
    (void)state;
    double z[4] = {1e308, -1e308, 1e308, -1e308}, one[4] = {1, -1, 1, -1};
    char msg[QF_ERROR_MESSAGE_SIZE];
    qf_surface_stats st;
    /* the Nyquist mode: rms_height = 1e308, slope = q h with q = pi/dx */
    assert_status(stats_of(z, 4, 1, 4e10, NAN, &st, msg), QF_OK, msg);
    assert_close(st.rms_height, 1e308, 0, 1e-15);
    assert_close(st.rms_slope, 1e308 * 3.14159265358979323846 / 1e10, 0, 1e-14);
    assert_close(st.mean_height, 0, 0, 0);
    assert_status(stats_of(z, 4, 1, 4.0, NAN, &st, msg), QF_ERR_OUT_OF_RANGE, msg);
    assert_non_null(strstr(msg, "rms_slope overflows"));
    /* lengths of 1e-308: the wave vectors themselves overflow */
    assert_status(stats_of(one, 4, 1, 1e-308, NAN, &st, msg), QF_ERR_OUT_OF_RANGE, msg);
    assert_non_null(strstr(msg, "overflows"));
    double q[4], c[4];
    size_t n;
    assert_status(qf_surface_analyse_psd(one, 4, 1, 1e-308, NAN, 0, 0, q, c, NULL, 4, &n, msg,
                                         sizeof msg),
                  QF_ERR_OUT_OF_RANGE, msg);
    assert_non_null(strstr(msg, "wave vector q overflows"));
    /* lengths of 1e308: q is tiny, C = h^2 L overflows for h = 1e10 */
    assert_status(stats_of(one, 4, 1, 1e308, NAN, &st, msg), QF_OK, msg);
    assert_close(st.rms_height, 1, 0, 1e-15);
    double big[4] = {1e10, -1e10, 1e10, -1e10};
    assert_status(qf_surface_analyse_psd(big, 4, 1, 1e308, NAN, 0, 0, q, c, NULL, 4, &n, msg,
                                         sizeof msg),
                  QF_ERR_OUT_OF_RANGE, msg);
    assert_non_null(strstr(msg, "PSD C(q) overflows"));
    /* a map: heights of 1e308 over 1e-308 x 1e308 is beyond any ratio */
    double map[16];
    for (size_t i = 0; i < 16; i++)
        map[i] = (i % 2 ? -1.0 : 1.0) * 1e308;
    assert_status(stats_of(map, 4, 4, 1e-308, 1e308, &st, msg), QF_ERR_OUT_OF_RANGE, msg);
    assert_status(stats_of(map, 4, 4, 4e10, 4e10, &st, msg), QF_OK, msg);
    assert_true(isfinite(st.rms_height) && isfinite(st.rms_slope) &&
                isfinite(st.rms_curvature));
    /* subnormal heights are heights */
    double tiny[4] = {4e-320, -4e-320, 4e-320, -4e-320};
    assert_status(stats_of(tiny, 4, 1, 4.0, NAN, &st, msg), QF_OK, msg);
    assert_close(st.rms_height, 4e-320, 0, 1e-3); /* a subnormal has few digits */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scaling_is_exact),
        cmocka_unit_test(test_extremes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
