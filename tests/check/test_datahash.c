/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The data hash: exact to 6 significant digits (series: of their scale), blind below them
 * (what a build with fused multiply-adds changes), and covering every part. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "flatride/check.h"
#include "flatride/dataset.h"

static void hash_of(const fr_dataset *ds, char hex[FR_SHA256_HEX])
{
    fr_error err;
    fr_error_clear(&err);
    if (fr_check_data_sha256(ds, hex, &err) != FR_OK)
        fail_msg("%s", err.message);
}

static fr_dataset *sample(double scalar, double y1, const char *label, double cell)
{
    fr_dataset *ds = fr_dataset_create("gain", "course");
    assert_non_null(ds);
    fr_dataset_add_scalar(ds, &FR_Q_sprung_freq_hz, scalar, "sprung mass frequency");
    fr_dataset_add_note(ds, "comfort_band", "a little uncomfortable");
    const double x[3] = {0.1, 1.0, 10.0}, y[3] = {1.0, y1, 0.05};
    fr_dataset_add_series(ds, label, &FR_Q_frequency_hz, x, &FR_Q_road_gain, y, 3);
    const char *const headers[2] = {"f", "mode"};
    const char *const units[2] = {"Hz", ""};
    size_t t = 0;
    fr_dataset_add_table(ds, "frequencies", "Natural frequencies", 2, headers, units, &t);
    fr_dataset_table_number(ds, t, cell, 2);
    fr_dataset_table_text(ds, t, "sprung");
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    return ds;
}

static void known_value_of_documented_message(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("gain", "course");
    fr_dataset_add_scalar(ds, &FR_Q_pitch_freq_hz, 1.18, "ignored description");
    char got[FR_SHA256_HEX], want[FR_SHA256_HEX];
    hash_of(ds, got);
    /* The message as check.h / datahash.c document it, built by hand. */
    static const char msg[] = "flatride-data 2\nF\n4:gain6:courseS\n13:pitch_freq_hz2:Hz4:1.18";
    fr_sha256_hex(msg, sizeof msg - 1, want);
    assert_string_equal(got, want);
    fr_dataset_destroy(ds);
}

/* Series values relative to their scale: x {0.1, 1, 10} has e = 1, so units of 1e-4; y
 * {-0.5, 0.000012, 2.5} has e = 0, units of 1e-5 (the tiny value keeps one unit, no more). */
static void known_value_of_a_series(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("g", "v");
    const double x[3] = {0.1, 1.0, 10.0}, y[3] = {-0.5, 0.000012, 2.5};
    fr_dataset_add_series(ds, "s", &FR_Q_frequency_hz, x, &FR_Q_road_gain, y, 3);
    char got[FR_SHA256_HEX], want[FR_SHA256_HEX];
    hash_of(ds, got);
    static const char msg[] = "flatride-data 2\nF\n1:g1:vR\n1:s9:frequency2:Hz9:road_gain1:11:3"
                              "2:e14:10005:100006:1000002:e06:-500001:16:250000";
    fr_sha256_hex(msg, sizeof msg - 1, want);
    assert_string_equal(got, want);
    fr_dataset_destroy(ds);
}

static void same_data_same_hash(void **state)
{
    (void)state;
    fr_dataset *a = sample(1.18, 2.5, "road gain", 1.18), *b = sample(1.18, 2.5, "road gain", 1.18);
    char ha[FR_SHA256_HEX], hb[FR_SHA256_HEX];
    hash_of(a, ha);
    hash_of(b, hb);
    assert_string_equal(ha, hb);
    fr_dataset_destroy(a);
    fr_dataset_destroy(b);
}

static void blind_below_six_digits_exact_above(void **state)
{
    (void)state;
    char base[FR_SHA256_HEX], h[FR_SHA256_HEX];
    fr_dataset *a = sample(1.18, 2.5, "road gain", 1.18);
    hash_of(a, base);
    /* Last-bits noise (another libm) and solver noise at 1e-9 relative (a build with fused
     * multiply-adds: 0.80495535 against 0.80495533): same hash. */
    fr_dataset *b = sample(1.18 * (1 + 4e-15), nextafter(2.5, 3), "road gain", 1.18 + 1e-13);
    hash_of(b, h);
    assert_string_equal(base, h);
    fr_dataset *b2 = sample(1.18 * (1 + 1e-9), 2.5 * (1 - 1e-9), "road gain", 1.18 * (1 + 3e-9));
    hash_of(b2, h);
    assert_string_equal(base, h);
    fr_dataset_destroy(b2);
    /* A change in the 6th significant digit of one value: another hash. */
    fr_dataset *c = sample(1.18001, 2.5, "road gain", 1.18);
    hash_of(c, h);
    assert_string_not_equal(base, h);
    fr_dataset *d = sample(1.18, 2.50003, "road gain", 1.18);
    hash_of(d, h);
    assert_string_not_equal(base, h);
    fr_dataset *e = sample(1.18, 2.5, "road gain", 1.18001);
    hash_of(e, h);
    assert_string_not_equal(base, h);
    fr_dataset_destroy(a);
    fr_dataset_destroy(b);
    fr_dataset_destroy(c);
    fr_dataset_destroy(d);
    fr_dataset_destroy(e);
}

static void negative_zero_is_zero_nan_is_stable(void **state)
{
    (void)state;
    char h1[FR_SHA256_HEX], h2[FR_SHA256_HEX];
    fr_dataset *a = sample(0.0, NAN, "road gain", 1), *b = sample(-0.0, NAN, "road gain", 1);
    hash_of(a, h1);
    hash_of(b, h2);
    assert_string_equal(h1, h2);
    fr_dataset_destroy(a);
    fr_dataset_destroy(b);
}

static void names_labels_and_kinds_count(void **state)
{
    (void)state;
    char base[FR_SHA256_HEX], h[FR_SHA256_HEX];
    fr_dataset *a = sample(1.18, 2.5, "road gain", 1.18);
    hash_of(a, base);
    fr_dataset *b = sample(1.18, 2.5, "axle gain", 1.18);
    hash_of(b, h);
    assert_string_not_equal(base, h);
    /* Another vehicle name: another hash. */
    fr_dataset *c = fr_dataset_create("gain", "jaguar"), *d = fr_dataset_create("gain", "course");
    hash_of(c, h);
    hash_of(d, base);
    assert_string_not_equal(base, h);
    /* The text "1.5" and the number 1.5 in a table cell differ. */
    const char *const hd[1] = {"v"};
    size_t t1 = 0, t2 = 0;
    fr_dataset *e = fr_dataset_create("t", "v"), *f = fr_dataset_create("t", "v");
    fr_dataset_add_table(e, "tab", "Tab", 1, hd, NULL, &t1);
    fr_dataset_add_table(f, "tab", "Tab", 1, hd, NULL, &t2);
    fr_dataset_table_number(e, t1, 1.5, 1);
    fr_dataset_table_text(f, t2, "1.5");
    hash_of(e, base);
    hash_of(f, h);
    assert_string_not_equal(base, h);
    fr_dataset_destroy(a);
    fr_dataset_destroy(b);
    fr_dataset_destroy(c);
    fr_dataset_destroy(d);
    fr_dataset_destroy(e);
    fr_dataset_destroy(f);
}

static void failed_dataset_is_refused(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("gain", "course");
    fr_dataset_add_scalar_id(ds, "Bad Key!", 1, NULL); /* no such quantity: sticky error */
    assert_int_not_equal(fr_dataset_error(ds)->status, FR_OK);
    char h[FR_SHA256_HEX];
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_check_data_sha256(ds, h, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "gain"));
    assert_int_equal(fr_check_data_sha256(NULL, h, NULL), FR_ERR_INPUT);
    fr_dataset_destroy(ds);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(known_value_of_documented_message),
        cmocka_unit_test(same_data_same_hash),
        cmocka_unit_test(known_value_of_a_series),
        cmocka_unit_test(blind_below_six_digits_exact_above),
        cmocka_unit_test(negative_zero_is_zero_nan_is_stable),
        cmocka_unit_test(names_labels_and_kinds_count),
        cmocka_unit_test(failed_dataset_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
