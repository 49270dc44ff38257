/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Ticks: nice steps, clean labels, log decades and minors, degenerate and extreme ranges. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chart/ticks.h"

#define MINUS "\xe2\x88\x92" /* U+2212 */

static void labels_of(const chart_ticks *t, char *out, size_t size)
{
    out[0] = '\0';
    for (size_t i = 0; i < t->n; i++) {
        if (!t->t[i].labelled)
            continue;
        size_t len = strlen(out);
        snprintf(out + len, size - len, "%s%s", len ? " " : "", t->t[i].label);
    }
}

static void nice_steps(void **state)
{
    (void)state;
    assert_float_equal(chart_nice_step(3.0, 6), 0.5, 1e-15);
    assert_float_equal(chart_nice_step(3.0, 10), 0.5, 1e-15);
    assert_float_equal(chart_nice_step(3.0, 15), 0.2, 1e-15);
    assert_float_equal(chart_nice_step(10.0, 5), 2.0, 1e-15);
    assert_float_equal(chart_nice_step(10.0, 10), 1.0, 1e-15);
    assert_float_equal(chart_nice_step(1e-9, 5), 2e-10, 1e-24);
    assert_float_equal(chart_nice_step(7e12, 7), 1e12, 1);
    assert_float_equal(chart_nice_step(1.0, 1), 1.0, 1e-15);
    /* Every step is 1, 2 or 5 times a power of ten. */
    for (double span = 1e-6; span < 1e8; span *= 1.37) {
        for (int n = 1; n <= 12; n++) {
            double s = chart_nice_step(span, n);
            double m = s / pow(10, floor(log10(s) + 1e-9));
            assert_true(fabs(m - 1) < 1e-6 || fabs(m - 2) < 1e-6 || fabs(m - 5) < 1e-6);
            assert_true(span / s <= n * (1 + 1e-9));
            /* ... and the smallest such step: the next smaller nice step breaks the budget. */
            double smaller = fabs(m - 1) < 1e-6 ? s / 2 : fabs(m - 2) < 1e-6 ? s / 2 : s * 0.4;
            assert_true(span / smaller > n * (1 - 1e-9));
        }
    }
    assert_int_equal(chart_step_decimals(0.5), 1);
    assert_int_equal(chart_step_decimals(0.25), 2);
    assert_int_equal(chart_step_decimals(20), 0);
    assert_int_equal(chart_step_decimals(1e-4), 4);
}

static void clean_labels(void **state)
{
    (void)state;
    char b[64];
    /* 0.1 * 3 is 0.30000000000000004 in binary: the label is 0.3. */
    chart_format_linear(0.1 * 3, 0.1, 1, b, sizeof b);
    assert_string_equal(b, "0.3");
    chart_format_linear(3 * 0.1 - 0.3, 0.1, 1, b, sizeof b); /* 5.6e-17 is a tick at zero */
    assert_string_equal(b, "0.0");
    chart_format_linear(-0.0, 0.5, 1, b, sizeof b);
    assert_string_equal(b, "0.0");
    chart_format_linear(-1.5, 0.5, 2, b, sizeof b);
    assert_string_equal(b, MINUS "1.5");
    chart_format_linear(1200, 200, 2000, b, sizeof b);
    assert_string_equal(b, "1200");
    chart_format_linear(0.0002, 0.0001, 0.001, b, sizeof b);
    assert_string_equal(b, "0.0002");
    /* Very large and very small values: a x 10^n with superscripts. */
    chart_format_linear(2.5e6, 5e5, 5e6, b, sizeof b);
    assert_string_equal(b, "2.5\xc3\x97" "10\xe2\x81\xb6");
    chart_format_linear(3e-7, 1e-7, 1e-6, b, sizeof b);
    assert_string_equal(b, "3\xc3\x97" "10\xe2\x81\xbb\xe2\x81\xb7");
    chart_format_linear(1e300, 1e300, 2e300, b, sizeof b);
    assert_string_equal(b, "10\xc2\xb3\xe2\x81\xb0\xe2\x81\xb0");
    /* A narrow range around 1 stays in plain decimals. */
    chart_format_linear(1 + 5e-13, 5e-13, 1 + 2e-12, b, sizeof b);
    assert_string_equal(b, "1.0000000000005");
    /* A whole axis: 0 .. 1 step 0.1 gives one decimal everywhere, nothing longer. */
    chart_ticks t;
    chart_ticks_linear(0, 1, 0.1, &t);
    char all[512];
    labels_of(&t, all, sizeof all);
    assert_string_equal(all, "0.0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1.0");
    chart_ticks_linear(-0.3, 0.3, 0.1, &t);
    labels_of(&t, all, sizeof all);
    assert_string_equal(all, MINUS "0.3 " MINUS "0.2 " MINUS "0.1 0.0 0.1 0.2 0.3");
}

static void linear_ticks_and_minors(void **state)
{
    (void)state;
    chart_ticks t;
    chart_ticks_linear(0, 3, 0.5, &t);
    size_t majors = 0, minors = 0;
    for (size_t i = 0; i < t.n; i++) {
        if (t.t[i].major)
            majors++;
        else
            minors++;
        if (i > 0)
            assert_true(t.t[i].value > t.t[i - 1].value);
    }
    assert_int_equal(majors, 7);
    assert_int_equal(minors, 6 * 4); /* 0.5 steps split in 5 */
    /* A 2 x 10^n step splits in 4. */
    chart_ticks_linear(0, 10, 2, &t);
    assert_int_equal(t.n, 21);
    assert_float_equal(t.t[1].value, 0.5, 1e-12);
    assert_false(t.t[1].major);
    /* Majors carry exact multiples of the step. */
    chart_ticks_linear(0.1, 0.7, 0.1, &t);
    for (size_t i = 0; i < t.n; i++)
        if (t.t[i].major)
            assert_true(t.t[i].labelled);
    assert_string_equal(t.t[0].label, "0.1");
}

static void auto_ranges(void **state)
{
    (void)state;
    double lo, hi, step;
    chart_auto_range_linear(0.03, 2.95, 6, false, &lo, &hi, &step);
    assert_float_equal(lo, 0, 1e-12);
    assert_float_equal(hi, 3, 1e-12);
    assert_float_equal(step, 0.5, 1e-12);
    chart_auto_range_linear(-7.3, 48.2, 6, false, &lo, &hi, &step);
    assert_float_equal(lo, -10, 1e-12);
    assert_float_equal(hi, 50, 1e-12);
    assert_float_equal(step, 10, 1e-12);
    assert_true((hi - lo) / step <= 6 + 1e-9);
    /* include_zero */
    chart_auto_range_linear(5, 9, 5, true, &lo, &hi, &step);
    assert_float_equal(lo, 0, 1e-12);
    assert_true(hi >= 9);
    /* Degenerate: min == max. */
    chart_auto_range_linear(5, 5, 5, false, &lo, &hi, &step);
    assert_true(lo < 5 && hi > 5 && step > 0);
    chart_auto_range_linear(0, 0, 5, false, &lo, &hi, &step);
    assert_true(lo <= -1 && hi >= 1);
    chart_auto_range_linear(-1e-300, -1e-300, 5, false, &lo, &hi, &step);
    assert_true(lo < -1e-300 && hi > -1e-300 && isfinite(step) && step > 0);
    /* Tiny and huge ranges stay finite and nice. */
    chart_auto_range_linear(1.0, 1.0 + 1e-12, 5, false, &lo, &hi, &step);
    assert_true(lo <= 1.0 && hi >= 1.0 + 1e-12 && step > 0 && step < 1e-11);
    chart_auto_range_linear(-1e300, 1e300, 8, false, &lo, &hi, &step);
    assert_true(isfinite(lo) && isfinite(hi) && lo <= -1e300 && hi >= 1e300);
    /* Log: rounded out to integer mantissas. */
    chart_auto_range_log(0.13, 24.0, &lo, &hi);
    assert_float_equal(lo, 0.1, 1e-15);
    assert_float_equal(hi, 30, 1e-12);
    chart_auto_range_log(100, 100, &lo, &hi);
    assert_float_equal(lo, 10, 1e-12);
    assert_float_equal(hi, 1000, 1e-9);
    chart_auto_range_log(3, 3, &lo, &hi);
    assert_float_equal(lo, 1, 1e-12);
    assert_float_equal(hi, 10, 1e-12);
}

/* The data fill at least half of an automatic range, for any data and tick budget, with at
 * least two labelled majors inside and no more than the budget's intervals hold (two
 * intervals at the least: data either side of a tick need them). A +-365 peak on an axis with room for one interval
 * gets +-500, not +-1000. */
static void auto_ranges_filled(void **state)
{
    (void)state;
    double lo, hi, step;
    chart_auto_range_linear(-365, 365, 1, false, &lo, &hi, &step);
    assert_float_equal(lo, -500, 1e-9);
    assert_float_equal(hi, 500, 1e-9);
    chart_auto_range_linear(-661, 300, 2, false, &lo, &hi, &step);
    assert_true(hi < 1000 && lo >= -1000 && (300 - -661) / (hi - lo) >= 0.5);
    size_t cases = 0;
    for (double a = -1000; a <= 1000; a += 37.3) {
        for (double w = 0.9; w < 3000; w *= 1.61) {
            for (int n = 1; n <= 10; n++) {
                for (int z = 0; z < 2; z++) {
                    double dmin = a, dmax = a + w;
                    chart_auto_range_linear(dmin, dmax, n, z, &lo, &hi, &step);
                    if (z)
                        dmin = fmin(dmin, 0), dmax = fmax(dmax, 0);
                    double fill = (dmax - dmin) / (hi - lo);
                    double majors = floor(hi / step + 1e-9) - ceil(lo / step - 1e-9) + 1;
                    if (fill < 0.5 || majors < 2 || majors > (n < 2 ? 2 : n) + 1 ||
                        lo > dmin + 1e-9 * w || hi < dmax - 1e-9 * w)
                        fail_msg("%g..%g in %d: %g..%g step %g (fill %.2f, %g majors)", dmin,
                                 dmax, n, lo, hi, step, fill, majors);
                    cases++;
                }
            }
        }
    }
    assert_true(cases > 10000);
}

static void log_decades(void **state)
{
    (void)state;
    chart_ticks t;
    char all[1024];
    /* The standard chart: 0.1..25 Hz, 2.4 decades: labels at decades only. */
    assert_int_equal(chart_log_first_level(0.1, 25), 2);
    chart_ticks_log(0.1, 25, 2, &t);
    labels_of(&t, all, sizeof all);
    assert_string_equal(all, "0.1 1 10");
    /* Minors 2..9 in each decade: 0.1..1 has 0.2..0.9, 1..10 has 2..9, 10..25 has 20. */
    size_t minors = 0, majors = 0;
    for (size_t i = 0; i < t.n; i++) {
        if (t.t[i].major)
            majors++;
        else
            minors++;
    }
    assert_int_equal(majors, 3);
    assert_int_equal(minors, 8 + 8 + 1);
    assert_float_equal(t.t[1].value, 0.2, 1e-15);
    assert_true(t.t[1].value == 0.2); /* computed as 2/10, exact to the nearest double */
    /* Under about two decades: 1, 2, 5 labelled. */
    assert_int_equal(chart_log_first_level(1, 50), 1);
    chart_ticks_log(1, 50, 1, &t);
    labels_of(&t, all, sizeof all);
    assert_string_equal(all, "1 2 5 10 20 50");
    /* Under a decade: every mantissa. */
    assert_int_equal(chart_log_first_level(2, 9), 0);
    chart_ticks_log(2, 9, 0, &t);
    labels_of(&t, all, sizeof all);
    assert_string_equal(all, "2 3 4 5 6 7 8 9");
    /* Far from 1: powers of ten with superscripts. */
    chart_ticks_log(1e-6, 1e6, 2, &t);
    labels_of(&t, all, sizeof all);
    assert_string_equal(all, "10\xe2\x81\xbb\xe2\x81\xb6 10\xe2\x81\xbb\xe2\x81\xb5 "
                             "10\xe2\x81\xbb\xe2\x81\xb4 10\xe2\x81\xbb\xc2\xb3 "
                             "10\xe2\x81\xbb\xc2\xb2 10\xe2\x81\xbb\xc2\xb9 10\xe2\x81\xb0 "
                             "10\xc2\xb9 10\xc2\xb2 10\xc2\xb3 10\xe2\x81\xb4 10\xe2\x81\xb5 "
                             "10\xe2\x81\xb6");
    /* Within 0.001 .. 10000 plain numbers. */
    chart_ticks_log(0.001, 10000, 2, &t);
    labels_of(&t, all, sizeof all);
    assert_string_equal(all, "0.001 0.01 0.1 1 10 100 1000 10000");
    /* Thinning: every 2nd decade at level 3, every 3rd at level 4. */
    chart_ticks_log(1, 1e6, 3, &t);
    labels_of(&t, all, sizeof all);
    assert_string_equal(all, "10\xe2\x81\xb0 10\xc2\xb2 10\xe2\x81\xb4 10\xe2\x81\xb6");
    /* 600 decades: no overflow of the tick table, no minors, still ascending. */
    chart_ticks_log(1e-300, 1e300, chart_log_last_level(1e-300, 1e300), &t);
    assert_true(t.n > 2 && t.n <= CHART_TICKS_MAX);
    for (size_t i = 1; i < t.n; i++)
        assert_true(t.t[i].value > t.t[i - 1].value);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(nice_steps),  cmocka_unit_test(clean_labels),
        cmocka_unit_test(linear_ticks_and_minors), cmocka_unit_test(auto_ranges),
        cmocka_unit_test(auto_ranges_filled),
        cmocka_unit_test(log_decades),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
