/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bounded messages: always NUL-terminated within the caller's size, never written through a
 * NULL buffer or a zero size, and the status passes through unchanged. */
#include <string.h>

#include "core/message.h"
#include "qf_test.h"

static void test_message_set(void **state)
{
    (void)state;
    char buf[8];
    memset(buf, 'x', sizeof buf);
    assert_int_equal(qf_message_set(buf, sizeof buf, QF_ERR_OUT_OF_RANGE, "%s = %d", "abc", 42),
                     QF_ERR_OUT_OF_RANGE);
    assert_string_equal(buf, "abc = 4"); /* truncated to 7 characters + NUL */
    memset(buf, 'x', sizeof buf);
    assert_int_equal(qf_message_set(buf, 0, QF_ERR_IO, "ignored"), QF_ERR_IO);
    assert_int_equal(buf[0], 'x');
    assert_int_equal(qf_message_set(NULL, 100, QF_OK, "ignored %d", 1), QF_OK);
    assert_int_equal(qf_message_set(buf, 1, QF_STOPPED, "abc"), QF_STOPPED);
    assert_int_equal(buf[0], '\0');
    assert_int_equal(buf[1], 'x');
    char big[QF_ERROR_MESSAGE_SIZE];
    char long_text[2 * QF_ERROR_MESSAGE_SIZE];
    memset(long_text, 'y', sizeof long_text - 1);
    long_text[sizeof long_text - 1] = '\0';
    qf_message_set(big, sizeof big, QF_ERR_FORMAT, "%s", long_text);
    assert_int_equal(strlen(big), QF_ERROR_MESSAGE_SIZE - 1);
}

static void test_message_copy(void **state)
{
    (void)state;
    char buf[6];
    memset(buf, 'x', sizeof buf);
    qf_message_copy(buf, sizeof buf, "hello world");
    assert_string_equal(buf, "hello");
    qf_message_copy(buf, sizeof buf, NULL);
    assert_string_equal(buf, "");
    memset(buf, 'x', sizeof buf);
    qf_message_copy(buf, 0, "abc");
    assert_int_equal(buf[0], 'x');
    qf_message_copy(NULL, 10, "abc"); /* ignored */
    qf_message_copy(buf, sizeof buf, "hi");
    assert_string_equal(buf, "hi");
    assert_int_equal(buf[3], 'x'); /* nothing written past the terminator */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_message_set),
        cmocka_unit_test(test_message_copy),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
