/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The strict text check: every boundary of UTF-8 validity and of the control ranges, checked
 * against an independent route (iconv's strict UTF-8 decoder agrees on validity). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <iconv.h>
#include <stdbool.h>
#include <string.h>

#include "flatride/utf8.h"

static size_t fault_at(const char *s, size_t n, fr_text_fault *fault)
{
    uint32_t cp;
    return fr_text_find_fault(s, n, &cp, fault);
}

static void boundaries(void **state)
{
    (void)state;
    static const struct {
        const char *bytes;
        size_t n;
        fr_text_fault want;
    } cases[] = {
        {"plain ascii", 11, FR_TEXT_OK},
        {"tab\tok", 6, FR_TEXT_OK},
        {"\xc2\xa0", 2, FR_TEXT_OK},                  /* U+00A0, first after C1 */
        {"\xdf\xbf", 2, FR_TEXT_OK},                  /* U+07FF */
        {"\xe0\xa0\x80", 3, FR_TEXT_OK},              /* U+0800, smallest 3-byte */
        {"\xed\x9f\xbf", 3, FR_TEXT_OK},              /* U+D7FF, below the surrogates */
        {"\xee\x80\x80", 3, FR_TEXT_OK},              /* U+E000, above them */
        {"\xf0\x90\x80\x80", 4, FR_TEXT_OK},          /* U+10000 */
        {"\xf4\x8f\xbf\xbf", 4, FR_TEXT_OK},          /* U+10FFFF, the last */
        {"\xc0\xaf", 2, FR_TEXT_INVALID_UTF8},        /* overlong '/' */
        {"\xc1\xbf", 2, FR_TEXT_INVALID_UTF8},        /* overlong U+007F */
        {"\xe0\x80\xaf", 3, FR_TEXT_INVALID_UTF8},    /* overlong 3-byte */
        {"\xe0\x9f\xbf", 3, FR_TEXT_INVALID_UTF8},    /* overlong U+07FF */
        {"\xf0\x8f\xbf\xbf", 4, FR_TEXT_INVALID_UTF8},/* overlong U+FFFF */
        {"\xed\xa0\x80", 3, FR_TEXT_INVALID_UTF8},    /* U+D800 */
        {"\xed\xbf\xbf", 3, FR_TEXT_INVALID_UTF8},    /* U+DFFF */
        {"\xf4\x90\x80\x80", 4, FR_TEXT_INVALID_UTF8},/* U+110000 */
        {"\xf5\x80\x80\x80", 4, FR_TEXT_INVALID_UTF8},
        {"\xff", 1, FR_TEXT_INVALID_UTF8},
        {"\x80", 1, FR_TEXT_INVALID_UTF8},            /* stray continuation */
        {"\xe2\x82", 2, FR_TEXT_INVALID_UTF8},        /* truncated */
        {"\x1b[31m", 5, FR_TEXT_CONTROL},
        {"a\nb", 3, FR_TEXT_CONTROL},
        {"\x7f", 1, FR_TEXT_CONTROL},
        {"\xc2\x80", 2, FR_TEXT_CONTROL},             /* U+0080 */
        {"\xc2\x9f", 2, FR_TEXT_CONTROL},             /* U+009F */
        {"a\0b", 3, FR_TEXT_CONTROL},
    };
    iconv_t cd = iconv_open("UTF-32LE", "UTF-8");
    assert_true(cd != (iconv_t)-1);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fr_text_fault fault;
        size_t at = fault_at(cases[i].bytes, cases[i].n, &fault);
        if (fault != cases[i].want)
            fail_msg("case %zu: fault %d, expected %d", i, (int)fault, (int)cases[i].want);
        assert_true(cases[i].want == FR_TEXT_OK ? at == cases[i].n : at < cases[i].n);
        /* Independent route: iconv decodes exactly the valid UTF-8 inputs. */
        char in[16], out[64];
        memcpy(in, cases[i].bytes, cases[i].n);
        char *ip = in, *op = out;
        size_t il = cases[i].n, ol = sizeof out;
        iconv(cd, NULL, NULL, NULL, NULL);
        bool iconv_ok = iconv(cd, &ip, &il, &op, &ol) != (size_t)-1 && il == 0;
        if (iconv_ok != (cases[i].want != FR_TEXT_INVALID_UTF8))
            fail_msg("case %zu: iconv says %s", i, iconv_ok ? "valid" : "invalid");
    }
    iconv_close(cd);
}

static void describe(void **state)
{
    (void)state;
    char buf[64];
    uint32_t cp;
    fr_text_fault fault;
    const char *s = "ok\xe9";
    size_t at = fr_text_find_fault(s, 3, &cp, &fault);
    assert_int_equal(at, 2);
    assert_string_equal(fr_text_fault_describe(s, at, fault, cp, buf, sizeof buf),
                        "invalid UTF-8 (byte 0xe9)");
    s = "x\x1b";
    at = fr_text_find_fault(s, 2, &cp, &fault);
    assert_string_equal(fr_text_fault_describe(s, at, fault, cp, buf, sizeof buf),
                        "control character U+001B");
}

/* Both steps in one: the offset and the description, or false for clean text. */
static void first_fault(void **state)
{
    (void)state;
    char what[64] = "unchanged";
    size_t at = 99;
    assert_false(fr_text_first_fault("fine \xc3\xa9", 7, &at, what, sizeof what));
    assert_int_equal(at, 7);
    assert_string_equal(what, "unchanged");
    assert_true(fr_text_first_fault("ok\xe9", 3, &at, what, sizeof what));
    assert_int_equal(at, 2);
    assert_string_equal(what, "invalid UTF-8 (byte 0xe9)");
    assert_true(fr_text_first_fault("a\x7f", 2, &at, what, sizeof what));
    assert_int_equal(at, 1);
}

static void lines(void **state)
{
    (void)state;
    int line;
    uint32_t cp;
    fr_text_fault fault;
    const char *ok = "a = 1\r\nb\t= 2\n\n";
    assert_int_equal(fr_text_find_fault_in_lines(ok, strlen(ok), &line, &cp, &fault), strlen(ok));
    assert_int_equal(fault, FR_TEXT_OK);
    const char *bad = "one\r\ntwo\nthr\xed\xa0\x80" "ee\n";
    assert_int_equal(fr_text_find_fault_in_lines(bad, strlen(bad), &line, &cp, &fault), 12);
    assert_int_equal(line, 3);
    assert_int_equal(fault, FR_TEXT_INVALID_UTF8);
    const char *esc = "x\n\x1b";
    assert_int_equal(fr_text_find_fault_in_lines(esc, 3, &line, &cp, &fault), 2);
    assert_int_equal(line, 2);
    assert_int_equal(fault, FR_TEXT_CONTROL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(boundaries), cmocka_unit_test(describe),
                                       cmocka_unit_test(first_fault),
                                       cmocka_unit_test(lines)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
