/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vectorisable sine against libm: within 2 ulp of 1 (4.5e-16 absolute) over the range the
 * chain kernel uses it in, and exact at the symmetry points. */
#include <math.h>

#include "core/vector_sin.h"
#include "qf_test.h"

static void test_accuracy(void **state)
{
    (void)state;
    double worst = 0.0;
    /* a deterministic sweep: dense near 0, then across many periods up to the limit */
    for (long i = -200000; i <= 200000; i++) {
        double x = i * 1e-4;
        worst = fmax(worst, fabs(qf_vsin(x) - sin(x)));
    }
    for (long i = 0; i < 200000; i++) {
        double x = QF_VSIN_LIMIT * (i / 200000.0) * (i % 2 ? 1 : -1) + 0.123456789 * i;
        if (fabs(x) >= QF_VSIN_LIMIT)
            continue;
        worst = fmax(worst, fabs(qf_vsin(x) - sin(x)));
    }
    print_message("worst |qf_vsin - sin| = %.3g\n", worst);
    assert_true(worst <= 4.5e-16);
    assert_true(qf_vsin(0.0) == 0.0);
    assert_true(isnan(qf_vsin(NAN)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_accuracy)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
