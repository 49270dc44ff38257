/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shards of a sweep: the partition covers every point once, and the shards' outputs merge
 * into exactly the bytes of the unsharded output (CSV and JSON), whatever their order. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/sweep.h"
#include "flatride/vehicle.h"

static void test_partition(void **state)
{
    (void)state;
    static const size_t totals[] = {0, 1, 7, 21, 1000, 1000003};
    static const unsigned counts[] = {1, 2, 3, 8, 64};
    for (size_t t = 0; t < sizeof totals / sizeof totals[0]; t++)
        for (size_t c = 0; c < sizeof counts / sizeof counts[0]; c++) {
            unsigned n = counts[c];
            size_t expect = 0, smallest = (size_t)-1, largest = 0;
            for (unsigned k = 1; k <= n; k++) {
                size_t b, e;
                fr_sweep_shard_range(totals[t], k, n, &b, &e);
                assert_int_equal(b, expect); /* contiguous, in order */
                assert_true(e >= b);
                smallest = e - b < smallest ? e - b : smallest;
                largest = e - b > largest ? e - b : largest;
                expect = e;
            }
            assert_int_equal(expect, totals[t]);
            assert_true(largest - smallest <= 1);
        }
    size_t b, e;
    fr_sweep_shard_range(10, 0, 3, &b, &e);
    assert_int_equal(e - b, 0);
    fr_sweep_shard_range(10, 4, 3, &b, &e);
    assert_int_equal(e - b, 0);
}

static fr_sweep *grid(const fr_vehicle *v)
{
    fr_error err = {0};
    fr_sweep *s = fr_sweep_create(v, &err);
    assert_int_equal(fr_sweep_add_axis(s, "body.cg_to_front=-1..5ft:13", &err), FR_OK);
    assert_int_equal(fr_sweep_add_axis(s, "rear.ride_rate=30,40,50kN/m", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "node_bounce_m", &err), FR_OK);
    return s;
}

static char *output(fr_sweep_format f, const fr_vehicle *v, unsigned k, unsigned n, size_t *len)
{
    fr_error err = {0};
    fr_sweep *s = grid(v);
    size_t b, e;
    fr_sweep_shard_range(fr_sweep_point_count(s), k, n, &b, &e);
    assert_int_equal(fr_sweep_run(s, b, e, &err), FR_OK);
    fr_strbuf sb = {0};
    assert_int_equal(fr_sweep_write(s, f, b, e, &sb, &err), FR_OK);
    fr_sweep_destroy(s);
    *len = sb.len;
    return fr_strbuf_take(&sb);
}

static void merge_equals_whole(fr_sweep_format f)
{
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &err);
    size_t whole_len;
    char *whole = output(f, v, 1, 1, &whole_len);
    assert_non_null(strstr(whole, "greater than zero")); /* the gaps travel with their notes */
    enum { N = 5 };
    char *parts[N];
    size_t lens[N];
    const char *names[N] = {"s1", "s2", "s3", "s4", "s5"};
    /* given in reverse order: merge orders by point */
    for (unsigned k = 1; k <= N; k++)
        parts[N - k] = output(f, v, k, N, &lens[N - k]);
    fr_strbuf sb = {0};
    assert_int_equal(fr_sweep_merge((const char *const *)parts, lens, names, N, &sb, &err),
                     FR_OK);
    assert_int_equal(sb.len, whole_len);
    assert_memory_equal(sb.data, whole, whole_len);
    fr_strbuf_free(&sb);

    /* a shard missing, a shard twice, a foreign file, a different sweep */
    fr_error e1 = {0};
    assert_int_equal(fr_sweep_merge((const char *const *)parts, lens, names, N - 1, &sb, &e1),
                     FR_ERR_INPUT);
    assert_non_null(strstr(e1.message, "in no input"));
    const char *twice[2] = {parts[1], parts[1]};
    size_t twice_len[2] = {lens[1], lens[1]};
    fr_error e2 = {0};
    assert_int_equal(fr_sweep_merge(twice, twice_len, names, 2, &sb, &e2), FR_ERR_INPUT);
    const char *foreign[1] = {"a,b\n1,2\n"};
    size_t foreign_len[1] = {8};
    fr_error e3 = {0};
    assert_int_equal(fr_sweep_merge(foreign, foreign_len, names, 1, &sb, &e3), FR_ERR_INPUT);
    assert_non_null(strstr(e3.message, "s1:1: not a flatride sweep output"));
    char *other = output(f, v, 1, 1, &whole_len);
    other[strlen(f == FR_SWEEP_CSV ? "point [of 39],body.cg_to_front [m],pitch_freq_hz [Hz],"
                                   : "{\"sweep\": {\"vehicle\": \"jag")] ^= 1;
    const char *mixed[2] = {parts[0], other};
    size_t mixed_len[2] = {lens[0], whole_len};
    fr_error e4 = {0};
    assert_int_equal(fr_sweep_merge(mixed, mixed_len, names, 2, &sb, &e4), FR_ERR_INPUT);
    assert_non_null(strstr(e4.message, "header differs"));
    /* a cut file */
    fr_error e5 = {0};
    size_t cut = lens[0] - 2;
    const char *cut_in[1] = {parts[0]};
    assert_int_equal(fr_sweep_merge(cut_in, &cut, names, 1, &sb, &e5), FR_ERR_INPUT);
    fr_strbuf_free(&sb);
    free(other);
    for (int k = 0; k < N; k++)
        free(parts[k]);
    free(whole);
    fr_vehicle_destroy(v);
}

static void test_merge_csv(void **state)
{
    (void)state;
    merge_equals_whole(FR_SWEEP_CSV);
}

static void test_merge_json(void **state)
{
    (void)state;
    merge_equals_whole(FR_SWEEP_JSON);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_partition),
        cmocka_unit_test(test_merge_csv),
        cmocka_unit_test(test_merge_json),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
