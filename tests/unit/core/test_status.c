/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Status codes: every code of the X-macro list has a name, a description, the documented sign,
 * and the version functions agree with the macros. */
#include <string.h>

#include "qf_test.h"
#include "quasifluid/quasifluid.h"

static void test_every_status_named(void **state)
{
    (void)state;
    int seen = 0;
#define CHECK_(name, value, text)                                                              \
    assert_int_equal((int)name, value);                                                        \
    assert_string_equal(qf_status_name(name), #name);                                          \
    assert_string_equal(qf_status_string(name), text);                                         \
    seen++;
    QF_STATUS_LIST(CHECK_)
#undef CHECK_
    assert_true(seen >= 19);
    assert_null(qf_status_name((qf_status)12345));
    assert_string_equal(qf_status_string((qf_status)12345), "unknown status code");
    assert_true(QF_OK == 0 && QF_STOPPED > 0 && QF_ERR_INVALID_ARGUMENT < 0);
}

static void test_version(void **state)
{
    (void)state;
    assert_string_equal(qf_version_string(), QF_VERSION_STRING);
    assert_int_equal(qf_version_number(), QF_VERSION_NUMBER);
    assert_int_equal(qf_abi_version(), QF_ABI_VERSION);
    assert_int_equal(qf_observation_size(), sizeof(qf_observation));
    assert_int_equal(qf_drive_size(), sizeof(qf_drive));
    assert_int_equal(qf_param_info_size(), sizeof(qf_param_info));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_status_named),
        cmocka_unit_test(test_version),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
