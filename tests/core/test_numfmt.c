/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>

#include "flatride/numfmt.h"

static void sig_digits(void **state)
{
    (void)state;
    char b[64];
    fr_fmt_sig(0.1 + 0.2, 6, b, sizeof b);
    assert_string_equal(b, "0.3");
    fr_fmt_sig(1.457123, 4, b, sizeof b);
    assert_string_equal(b, "1.457");
    fr_fmt_sig(-0.0, 3, b, sizeof b);
    assert_string_equal(b, "0");
    fr_fmt_sig(1.25e-6, 3, b, sizeof b);
    assert_string_equal(b, "1.25e-06");
    fr_fmt_sig(99999.6, 5, b, sizeof b);
    assert_string_equal(b, "100000");
    fr_fmt_sig(-0.00001, 2, b, sizeof b);
    assert_string_equal(b, "-1e-05");
    fr_fmt_sig(NAN, 3, b, sizeof b);
    assert_string_equal(b, "nan");
}

static void fixed_digits(void **state)
{
    (void)state;
    char b[64];
    fr_fmt_fixed(2.5, 2, b, sizeof b);
    assert_string_equal(b, "2.50");
    fr_fmt_fixed(-0.001, 2, b, sizeof b);
    assert_string_equal(b, "0.00");
}

/* The shortest form: no precision below the printed one reads back exactly. */
static void roundtrip_shortest(void **state)
{
    (void)state;
    char b[64], shorter[400];
    unsigned long long x = 88172645463325252ULL; /* xorshift: a fixed spread of doubles */
    for (int i = 0; i < 20000; i++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        double v = (double)(x >> 11) * 0x1p-53 * pow(10.0, (double)(i % 40) - 20.0);
        if (i % 3 == 0)
            v = -v;
        fr_fmt_roundtrip(v, b, sizeof b);
        assert_true(strtod(b, NULL) == v);
        int digits = 0;
        for (const char *c = b; *c && *c != 'e'; c++)
            digits += (*c >= '0' && *c <= '9');
        if (digits > 1 && strchr(b, 'e')) {
            snprintf(shorter, sizeof shorter, "%.*g", digits - 1, v);
            assert_false(strtod(shorter, NULL) == v);
        }
    }
}

static void roundtrip_exact(void **state)
{
    (void)state;
    char b[64];
    const double vals[] = {0.1, 1.0 / 3.0, 1e308, 5e-324, 2364.0, -17.25};
    for (size_t i = 0; i < sizeof vals / sizeof vals[0]; i++) {
        fr_fmt_roundtrip(vals[i], b, sizeof b);
        assert_true(strtod(b, NULL) == vals[i]);
    }
    fr_fmt_roundtrip(0.1, b, sizeof b);
    assert_string_equal(b, "0.1");
    fr_fmt_roundtrip(-50.0, b, sizeof b);
    assert_string_equal(b, "-50");
    fr_fmt_roundtrip(20.0, b, sizeof b);
    assert_string_equal(b, "20");
    fr_fmt_roundtrip(0.00012, b, sizeof b);
    assert_string_equal(b, "0.00012");
    fr_fmt_roundtrip(1e300, b, sizeof b);
    assert_string_equal(b, "1e+300");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sig_digits),
        cmocka_unit_test(fixed_digits),
        cmocka_unit_test(roundtrip_exact),
        cmocka_unit_test(roundtrip_shortest),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
