/* SPDX-License-Identifier: GPL-3.0-or-later */
/* XML escaping lives beside the HTML escaper (flatride/strbuf.h): the five markup characters,
 * a line end an attribute keeps, and the control characters XML 1.0 cannot carry dropped. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "flatride/strbuf.h"

static void test_xml_escaping(void **state)
{
    (void)state;
    fr_strbuf sb = {0};
    fr_strbuf_append_xml(&sb, "a<b>&\"c\" 'd'\n\te\x01\x1f" "f\xc3\xa9");
    assert_string_equal(fr_strbuf_cstr(&sb),
                        "a&lt;b&gt;&amp;&quot;c&quot; &apos;d&apos;&#10;\tef\xc3\xa9");
    fr_strbuf_reset(&sb);
    fr_strbuf_append_xml(&sb, NULL);
    assert_string_equal(fr_strbuf_cstr(&sb), "");
    fr_strbuf_free(&sb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_xml_escaping)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
