/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * qf_surface_fit_psd on exact PSDs (q_k = k 1/m, k = 1 ... 100): a plateau below the band
 * gives the roll-off where the fitted line meets it; with no plateau to meet, or a meeting
 * point outside the wave vectors the two levels are read from, the roll-off is NaN.
 */
#include <math.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

#define COUNT 100

/* C = plateau for q <= 10, C = prefactor q^slope above. */
static void psd(double *q, double *c, double plateau, double prefactor, double slope)
{
    for (int k = 1; k <= COUNT; k++) {
        q[k - 1] = k;
        c[k - 1] = k <= 10 ? plateau : prefactor * pow(k, slope);
    }
}

static qf_surface_fit fit_of(const double *q, const double *c, double q_min)
{
    qf_surface_fit fit = {.struct_size = sizeof fit};
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_surface_fit_psd(q, c, COUNT, q_min, COUNT, 1, &fit, msg, sizeof msg),
                  QF_OK, msg);
    return fit;
}

static void test_plateau_meets_the_line(void **state)
{
    (void)state;
    double q[COUNT], c[COUNT];
    psd(q, c, 1.0, 1e3, -3.0); /* the line 1e3 q^-3 meets C = 1 at q = 10 */
    qf_surface_fit fit = fit_of(q, c, 11);
    assert_close(fit.slope, -3.0, 0, 1e-12);
    assert_close(fit.rolloff_wavevector, 10.0, 0, 1e-9);
    assert_close(fit.rolloff_error, 0.0, 1e-6, 0); /* exact levels: no scatter */
}

static void test_no_plateau_to_meet(void **state)
{
    (void)state;
    double q[COUNT], c[COUNT];
    psd(q, c, 1.0, 1e3, -3.0);
    /* a band from the lowest mode, or with one point below it: no plateau */
    assert_true(isnan(fit_of(q, c, 1).rolloff_wavevector));
    qf_surface_fit one = fit_of(q, c, 2);
    assert_true(isnan(one.rolloff_wavevector) && isnan(one.rolloff_error));
    /* two points below it are a plateau */
    assert_true(isfinite(fit_of(q, c, 3).rolloff_wavevector));
}

static void test_a_crossing_outside_the_data_is_no_rolloff(void **state)
{
    (void)state;
    double q[COUNT], c[COUNT];
    /* nearly flat line 0.5 q^0.01: it reaches the plateau's level at q = 2^100, far above */
    psd(q, c, 1.0, 0.5, 0.01);
    qf_surface_fit above = fit_of(q, c, 11);
    assert_close(above.slope, 0.01, 0, 1e-9); /* the fit itself stands */
    assert_true(isnan(above.rolloff_wavevector) && isnan(above.rolloff_error));
    /* rising line 10 q^0.5: it would meet the plateau at q = 0.01, below its lowest point */
    psd(q, c, 1.0, 10.0, 0.5);
    assert_true(isnan(fit_of(q, c, 11).rolloff_wavevector));
    /* another slope meets the same plateau where the levels cross: 100 q^-2 at q = 10 */
    psd(q, c, 1.0, 100.0, -2.0);
    assert_close(fit_of(q, c, 11).rolloff_wavevector, 10.0, 0, 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plateau_meets_the_line),
        cmocka_unit_test(test_no_plateau_to_meet),
        cmocka_unit_test(test_a_crossing_outside_the_data_is_no_rolloff),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
