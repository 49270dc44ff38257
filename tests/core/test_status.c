/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <string.h>

#include "flatride/hash.h"
#include "flatride/status.h"
#include "flatride/strbuf.h"

static void first_error_is_sticky(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_error_set_at(&e, FR_ERR_INPUT, "car.ini", 12, "bad %s", "unit"),
                     FR_ERR_INPUT);
    fr_error_set(&e, FR_ERR_IO, "later");
    assert_int_equal(e.status, FR_ERR_INPUT);
    assert_string_equal(e.message, "car.ini:12: bad unit");
    fr_error_prefix(&e, "vehicle");
    assert_string_equal(e.message, "vehicle: car.ini:12: bad unit");
    assert_string_equal(fr_status_name(FR_ERR_IO), "FR_ERR_IO");
    assert_int_equal(fr_error_set(NULL, FR_ERR_IO, "x"), FR_ERR_IO); /* NULL err is fine */
}

static void messages_are_one_line(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_error_set(&e, FR_ERR_INPUT, "a\nb\rc");
    assert_null(strchr(e.message, '\n'));
    assert_null(strchr(e.message, '\r'));
}

static void strbuf_grows(void **state)
{
    (void)state;
    fr_strbuf sb = {0};
    assert_string_equal(fr_strbuf_cstr(&sb), "");
    for (int i = 0; i < 1000; i++)
        fr_strbuf_appendf(&sb, "%d,", i);
    assert_false(sb.failed);
    assert_int_equal(strncmp(sb.data, "0,1,2,", 6), 0);
    assert_int_equal(sb.len, strlen(sb.data));
    fr_strbuf_free(&sb);
}

static void strbuf_json_string(void **state)
{
    (void)state;
    fr_strbuf sb = {0};
    fr_strbuf_append_json_string(&sb, "a\"b\\c\nd\x01\x7f\xce\xb6");
    assert_string_equal(fr_strbuf_cstr(&sb), "\"a\\\"b\\\\c\\nd\\u0001\\u007f\xce\xb6\"");
    fr_strbuf_free(&sb);
}

static void sha256_known_vector(void **state)
{
    (void)state;
    char hex[FR_SHA256_HEX];
    fr_sha256_hex("abc", 3, hex);
    assert_string_equal(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(first_error_is_sticky),
        cmocka_unit_test(messages_are_one_line),
        cmocka_unit_test(strbuf_grows),
        cmocka_unit_test(strbuf_json_string),
        cmocka_unit_test(sha256_known_vector),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
