/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quasi-static loading of a periodic block (qf_mca_load_increment, qf_mca_load_state_get):
 * the two paths against plane-strain elasticity, the state against the stress readout, bad
 * input refused with the handle untouched. Defaults: E = 206 GPa, nu = 0.3. */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static qf_mca *make(const char *boundary, int size)
{
    qf_mca_config c;
    qf_mca_config_init(&c);
    qf_mca_config_set_string(&c, "boundary", boundary);
    c.columns = c.rows = size;
    qf_mca *m = NULL;
    char msg[QF_ERROR_MESSAGE_SIZE];
    assert_status(qf_mca_create(&c, &m, msg, sizeof msg), QF_OK, msg);
    return m;
}

static qf_mca_load_state state_of(const qf_mca *m)
{
    qf_mca_load_state st = {.struct_size = sizeof st};
    assert_status(qf_mca_load_state_get(m, &st), QF_OK, "state");
    return st;
}

#define E 206e9
#define NU 0.3
#define G (E / (2 * (1 + NU)))
#define LAMBDA_2G (E * (1 - NU) / ((1 + NU) * (1 - 2 * NU)))

/* Uniaxial stress: sigma_yy relaxed within its tolerance, the M2 constants (E/(1 - nu^2)
 * and nu/(1 - nu)), sigma_zz = nu sigma_xx (plane strain), and the state's stress is the
 * readout's over the enclosed volume; unloading by the same increment comes back. */
static void test_uniaxial_elastic(void **state)
{
    (void)state;
    qf_mca *m = make("periodic", 8);
    double e = 1e-4;
    assert_status(qf_mca_load_increment(m, QF_MCA_LOAD_UNIAXIAL, e), QF_OK,
                  qf_mca_last_error(m));
    qf_mca_load_state st = state_of(m);
    print_message("# uniaxial 1e-4: sigma_xx %.6g, sigma_yy %.3g, -eyy/exx %.6f\n",
                  st.stress_xx, st.stress_yy, -st.strain_yy / st.strain_xx);
    assert_close(st.strain_xx, e, 1e-15, 0); /* L/L0 - 1: round-off of 1 */
    assert_true(fabs(st.stress_yy) <= 1e-7 * st.stress_xx + 1e-12 * LAMBDA_2G);
    assert_close(st.stress_xx / e, E / (1 - NU * NU), 0, 0.01);
    assert_close(-st.strain_yy / e, NU / (1 - NU), 0, 0.01);
    assert_close(st.stress_zz, NU * (st.stress_xx + st.stress_yy), 0, 1e-3);
    assert_true(st.equivalent_plastic_strain == 0.0);
    double s[3];
    assert_status(qf_mca_mean_stress(m, s), QF_OK, "readout");
    double x = 1 + st.strain_xx, y = 1 + st.strain_yy;
    double ratio = (x + 2 * sqrt(0.25 * x * x + 0.75 * y * y)) / 3;
    assert_close(st.stress_xx, s[0] / ratio, 0, 1e-12);
    assert_status(qf_mca_load_increment(m, QF_MCA_LOAD_UNIAXIAL, 1 / (1 + e) - 1), QF_OK,
                  qf_mca_last_error(m));
    st = state_of(m);
    assert_close(st.strain_xx, 0, 1e-15, 0);
    assert_close(st.stress_xx, 0, 1e-12 * LAMBDA_2G, 0); /* the lateral floor */
    qf_mca_destroy(m);
}

/* Pure shear: the area is kept, sigma_xx = -sigma_yy = 2G e to first order, sigma_zz = 0 to
 * first order and the von Mises stress is sqrt(3) sigma_xx. */
static void test_pure_shear_elastic(void **state)
{
    (void)state;
    qf_mca *m = make("periodic", 8);
    double e = 1e-4;
    for (int k = 0; k < 2; k++)
        assert_status(qf_mca_load_increment(m, QF_MCA_LOAD_PURE_SHEAR, e), QF_OK,
                      qf_mca_last_error(m));
    qf_mca_load_state st = state_of(m);
    print_message("# pure shear: sigma_xx %.6g, sigma_yy %.6g, sigma_zz %.3g, vM %.6g\n",
                  st.stress_xx, st.stress_yy, st.stress_zz, st.von_mises_stress);
    assert_close((1 + st.strain_xx) * (1 + st.strain_yy), 1, 1e-15, 0);
    double exx = st.strain_xx;
    assert_close(exx, (1 + e) * (1 + e) - 1, 1e-15, 0);
    assert_close(st.stress_xx, 2 * G * exx, 0, 2e-3);
    assert_close(st.stress_yy, -st.stress_xx, 0, 2e-3);
    assert_true(fabs(st.stress_zz) < 2e-3 * st.stress_xx);
    assert_close(st.von_mises_stress, sqrt(3) * st.stress_xx, 0, 2e-3);
    qf_mca_destroy(m);
}

/* Bad input: each refused naming what is wrong; the block is unchanged. */
static void test_refused(void **state)
{
    (void)state;
    qf_mca *m = make("periodic", 6);
    uint64_t before, after;
    assert_status(qf_mca_state_hash(m, &before), QF_OK, "hash");
    double bad[] = {NAN, INFINITY, -INFINITY, 0.2, -0.2, 1e300};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        assert_int_equal(qf_mca_load_increment(m, QF_MCA_LOAD_UNIAXIAL, bad[k]),
                         QF_ERR_OUT_OF_RANGE);
        assert_non_null(strstr(qf_mca_last_error(m), "strain = "));
    }
    /* pure shear: the lateral part -e/(1 + e) is bounded too */
    assert_int_equal(qf_mca_load_increment(m, QF_MCA_LOAD_PURE_SHEAR, -0.095),
                     QF_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(qf_mca_last_error(m), "lateral part"));
    assert_int_equal(qf_mca_load_increment(m, 2, 1e-4), QF_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(qf_mca_last_error(m), "path = 2"));
    assert_int_equal(qf_mca_load_increment(m, -1, 1e-4), QF_ERR_INVALID_ARGUMENT);
    assert_status(qf_mca_state_hash(m, &after), QF_OK, "hash");
    assert_true(before == after);
    assert_int_equal(qf_mca_load_increment(NULL, 0, 1e-4), QF_ERR_NULL_ARGUMENT);
    assert_int_equal(qf_mca_load_state_get(m, NULL), QF_ERR_NULL_ARGUMENT);
    qf_mca_load_state small = {.struct_size = 4};
    assert_int_equal(qf_mca_load_state_get(m, &small), QF_ERR_ABI_MISMATCH);
    assert_int_equal(qf_mca_load_state_size(), sizeof(qf_mca_load_state));
    /* an older, shorter struct gets its fields */
    qf_mca_load_state part = {.struct_size = offsetof(qf_mca_load_state, stress_yy)};
    part.stress_yy = -1;
    assert_status(qf_mca_load_state_get(m, &part), QF_OK, "short struct");
    assert_true(part.stress_yy == -1 && part.stress_xx == state_of(m).stress_xx);
    qf_mca_destroy(m);
    m = make("friction", 6);
    assert_int_equal(qf_mca_load_increment(m, QF_MCA_LOAD_UNIAXIAL, 1e-4),
                     QF_ERR_NOT_SUPPORTED);
    assert_non_null(strstr(qf_mca_last_error(m), "periodic"));
    qf_mca_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_uniaxial_elastic),
        cmocka_unit_test(test_pure_shear_elastic),
        cmocka_unit_test(test_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
