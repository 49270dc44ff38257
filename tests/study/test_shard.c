/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shards of a sweep: the partition covers every point once, and the shards' outputs merge
 * into exactly the bytes of the unsharded output (CSV and JSON), whatever their order. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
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
    /* a cut file */
    fr_error e5 = {0};
    size_t cut = lens[0] - 2;
    const char *cut_in[1] = {parts[0]};
    assert_int_equal(fr_sweep_merge(cut_in, &cut, names, 1, &sb, &e5), FR_ERR_INPUT);
    fr_strbuf_free(&sb);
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

/* ---- a study's header: shards of different studies never merge ---- */

typedef struct study {
    const char *vehicle;
    const char *axes[2];
    const char *metrics;
    const char *set;
} study;

/* The output of shard k of n of a study, or of all its points (k = n = 1). */
static char *study_output(const study *st, fr_sweep_format f, unsigned k, unsigned n, size_t *len)
{
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin(st->vehicle, &err);
    assert_non_null(v);
    if (st->set)
        assert_int_equal(fr_vehicle_set(v, st->set, &err), FR_OK);
    fr_sweep *s = fr_sweep_create(v, &err);
    fr_vehicle_destroy(v);
    if (st->set)
        assert_int_equal(fr_sweep_set_overrides(s, &st->set, 1, &err), FR_OK);
    for (int a = 0; a < 2 && st->axes[a]; a++)
        assert_int_equal(fr_sweep_add_axis(s, st->axes[a], &err), FR_OK);
    char metrics[256];
    snprintf(metrics, sizeof metrics, "%s", st->metrics);
    for (char *save = NULL, *m = strtok_r(metrics, ",", &save); m; m = strtok_r(NULL, ",", &save))
        assert_int_equal(fr_sweep_add_metric(s, m, &err), FR_OK);
    size_t b, e;
    fr_sweep_shard_range(fr_sweep_point_count(s), k, n, &b, &e);
    assert_int_equal(fr_sweep_run(s, b, e, &err), FR_OK);
    fr_strbuf sb = {0};
    assert_int_equal(fr_sweep_write(s, f, b, e, &sb, &err), FR_OK);
    fr_sweep_destroy(s);
    *len = sb.len;
    return fr_strbuf_take(&sb);
}

/* Shard 1 of 2 of `a` with shard 2 of 2 of `b`: refused, naming `field`, in one line. */
static void refuses_mix(const study *a, const study *b, const char *field)
{
    for (int f = 0; f < 2; f++) {
        fr_sweep_format fmt = f ? FR_SWEEP_JSON : FR_SWEEP_CSV;
        size_t len[2];
        char *part[2] = {study_output(a, fmt, 1, 2, &len[0]), study_output(b, fmt, 2, 2, &len[1])};
        const char *names[2] = {"one.out", "two.out"};
        fr_strbuf sb = {0};
        fr_error err = {0};
        assert_int_equal(fr_sweep_merge((const char *const *)part, len, names, 2, &sb, &err),
                         FR_ERR_INPUT);
        char want[128];
        snprintf(want, sizeof want, "two.out:1: not the same study as one.out: %s differs", field);
        if (!strstr(err.message, want))
            fail_msg("expected '%s', got '%s'", want, err.message);
        assert_null(strchr(err.message, '\n'));
        assert_int_equal(sb.len, 0); /* nothing written */
        free(part[0]);
        free(part[1]);
    }
}

static void test_merge_refuses_other_studies(void **state)
{
    (void)state;
    const study base = {"jaguar", {"front.ride_rate=20..40kN/m:6", NULL}, "pitch_freq_hz", NULL};
    study other = base;
    other.axes[0] = "front.ride_rate=20..50kN/m:6";
    refuses_mix(&base, &other, "keys[0].last");
    other.axes[0] = "front.ride_rate=20..40kN/m:7";
    refuses_mix(&base, &other, "n_points");
    other.axes[0] = "front.ride_rate=20,22,28,32,36,40kN/m"; /* the same ends, other values */
    refuses_mix(&base, &other, "keys[0].values_sha256");
    other.axes[0] = "rear.ride_rate=20..40kN/m:6";
    refuses_mix(&base, &other, "keys[0].key");
    other = base;
    other.vehicle = "mustang";
    refuses_mix(&base, &other, "vehicle");
    other = base;
    other.set = "front.damping_ratio=0.4";
    refuses_mix(&base, &other, "set");
    other = base;
    other.metrics = "bounce_freq_hz";
    refuses_mix(&base, &other, "metrics[0].name");
    other = base;
    other.axes[1] = "rear.ride_rate=30,40kN/m";
    refuses_mix(&base, &other, "n_points");
    /* the same study written another way merges: a range in N/m instead of kN/m */
    other = base;
    other.axes[0] = "front.ride_rate=20000..40000N/m:6";
    size_t len[2];
    char *part[2] = {study_output(&base, FR_SWEEP_CSV, 1, 2, &len[0]),
                     study_output(&other, FR_SWEEP_CSV, 2, 2, &len[1])};
    const char *names[2] = {"one", "two"};
    fr_strbuf sb = {0};
    fr_error err = {0};
    assert_int_equal(fr_sweep_merge((const char *const *)part, len, names, 2, &sb, &err), FR_OK);
    fr_strbuf_free(&sb);
    free(part[0]);
    free(part[1]);
    /* a CSV shard and a JSON shard of one study */
    part[0] = study_output(&base, FR_SWEEP_CSV, 1, 2, &len[0]);
    part[1] = study_output(&base, FR_SWEEP_JSON, 2, 2, &len[1]);
    fr_error e2 = {0};
    assert_int_equal(fr_sweep_merge((const char *const *)part, len, names, 2, &sb, &e2),
                     FR_ERR_INPUT);
    assert_non_null(strstr(e2.message, "two:1: JSON output, one is CSV"));
    free(part[0]);
    free(part[1]);
}

/* ---- round trip: whatever sweep writes, merge reads back into the same bytes ---- */

static const study roundtrip_studies[] = {
    {"jaguar", {"front.ride_rate=20..40kN/m:9", NULL}, "pitch_freq_hz,bounce_freq_hz", NULL},
    /* gaps with notes, a grid, two items */
    {"jaguar", {"body.cg_to_front=-1..5ft:7", "rear.ride_rate=30,40,50kN/m"},
     "pitch_freq_hz,node_bounce_m,frequencies.sprung_freq_exact_hz", "speed=40mph"},
    {"course", {"quarter.damping_ratio=0.1..0.5:5", NULL}, "sprung_freq_exact_hz", NULL},
    /* one point only */
    {"jaguar", {"front.ride_rate=30kN/m", NULL}, "pitch_freq_hz", NULL},
};

static void merge_ok(char **parts, const size_t *lens, size_t n, const char *whole,
                     size_t whole_len)
{
    const char **names = malloc(n * sizeof *names);
    for (size_t i = 0; i < n; i++)
        names[i] = "shard";
    fr_strbuf sb = {0};
    fr_error err = {0};
    if (fr_sweep_merge((const char *const *)parts, lens, names, n, &sb, &err) != FR_OK)
        fail_msg("merge of %zu inputs: %s", n, err.message);
    assert_int_equal(sb.len, whole_len);
    assert_memory_equal(sb.data, whole, whole_len);
    fr_strbuf_free(&sb);
    free(names);
}

static void test_merge_roundtrip(void **state)
{
    (void)state;
    static const unsigned shard_counts[] = {1, 2, 3, 5, 16};
    for (size_t i = 0; i < sizeof roundtrip_studies / sizeof roundtrip_studies[0]; i++)
        for (int f = 0; f < 2; f++) {
            fr_sweep_format fmt = f ? FR_SWEEP_JSON : FR_SWEEP_CSV;
            const study *st = &roundtrip_studies[i];
            size_t whole_len;
            char *whole = study_output(st, fmt, 1, 1, &whole_len);
            /* the output read back alone, and the merged output read back again */
            merge_ok(&whole, &whole_len, 1, whole, whole_len);
            for (size_t c = 0; c < sizeof shard_counts / sizeof shard_counts[0]; c++) {
                unsigned n = shard_counts[c]; /* 16 shards of fewer points: some are empty */
                char **parts = calloc(n, sizeof *parts);
                size_t *lens = calloc(n, sizeof *lens);
                for (unsigned k = 1; k <= n; k++) /* in a shuffled order */
                    parts[(k * 7) % n] = study_output(st, fmt, k, n, &lens[(k * 7) % n]);
                if (n % 7 == 0) /* 7 k mod n is no permutation then */
                    fail_msg("pick shard counts prime to 7");
                merge_ok(parts, lens, n, whole, whole_len);
                for (unsigned k = 0; k < n; k++)
                    free(parts[k]);
                free(parts);
                free(lens);
            }
            free(whole);
        }
}

/* An empty shard merged alone (shard 1 of 3 of a 2-point sweep) is a clear error, and the
 * shards together merge (the empty one contributing nothing). */
static void test_merge_empty_shards(void **state)
{
    (void)state;
    const study st = {"jaguar", {"front.ride_rate=20..40kN/m:2", NULL}, "pitch_freq_hz", NULL};
    for (int f = 0; f < 2; f++) {
        fr_sweep_format fmt = f ? FR_SWEEP_JSON : FR_SWEEP_CSV;
        size_t len[3], whole_len;
        char *part[3];
        for (unsigned k = 1; k <= 3; k++)
            part[k - 1] = study_output(&st, fmt, k, 3, &len[k - 1]);
        char *whole = study_output(&st, fmt, 1, 1, &whole_len);
        const char *names[3] = {"p1", "p2", "p3"};
        fr_strbuf sb = {0};
        fr_error err = {0};
        assert_int_equal(fr_sweep_merge((const char *const *)part, len, names, 1, &sb, &err),
                         FR_ERR_INPUT);
        assert_non_null(strstr(err.message, "points 0..1 of 2 are in no input (every input is "
                                            "an empty shard)"));
        assert_int_equal(sb.len, 0);
        merge_ok(part, len, 3, whole, whole_len);
        for (int k = 0; k < 3; k++)
            free(part[k]);
        free(whole);
    }
}

/* Line `line` (1-based) of text replaced by `with`; the rest as it was. */
static char *replace_line(const char *text, int line, const char *with, size_t *len)
{
    fr_strbuf sb = {0};
    int at = 1;
    for (const char *p = text; *p; at++) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) + 1 : strlen(p);
        if (at == line) {
            fr_strbuf_append(&sb, with);
            fr_strbuf_append_char(&sb, '\n');
        } else {
            fr_strbuf_append_n(&sb, p, n);
        }
        p += n;
    }
    *len = sb.len;
    return fr_strbuf_take(&sb);
}

static void refused_line(const char *text, int line, const char *with, const char *want)
{
    size_t len;
    char *bad = replace_line(text, line, with, &len);
    const char *names[1] = {"in"};
    fr_strbuf sb = {0};
    fr_error err = {0};
    fr_status st = fr_sweep_merge((const char *const *)&bad, &len, names, 1, &sb, &err);
    if (st != FR_ERR_INPUT || !strstr(err.message, want))
        fail_msg("line %d = '%s': expected '%s', got %d '%s'", line, with, want, st,
                 err.message);
    assert_int_equal(sb.len, 0);
    free(bad);
}

/* A reader refuses what its writer could not have written. */
static void test_merge_refuses_unwritten_lines(void **state)
{
    (void)state;
    const study st = {"jaguar", {"body.cg_to_front=-1..5ft:4", NULL}, "pitch_freq_hz,dynamic_index",
                      NULL};
    size_t len;
    char *json = study_output(&st, FR_SWEEP_JSON, 1, 1, &len);
    char *csv = study_output(&st, FR_SWEEP_CSV, 1, 1, &len);
    /* JSON: line 1 is the header, points 0..3 on lines 2..5, "]}" on line 6 */
    const char *not_point = "not a sweep point as flatride writes it";
    refused_line(json, 3, "{\"point\": 1,", not_point);
    refused_line(json, 3, "{\"point\": 1, \"x\": [0.1524], \"metrics\": [1.5, 0.6], \"note\": null}"
                          " ,", not_point);
    refused_line(json, 3, "{\"point\": 01, \"x\": [0.1524], \"metrics\": [1, 2], \"note\": null},",
                 not_point);
    refused_line(json, 3, "{\"point\": 1, \"x\": [0.1524], \"metrics\": [1, 2, 3], \"note\": null},",
                 not_point);
    refused_line(json, 3, "{\"point\": 1, \"x\": [0.1524], \"metrics\": [1.0, 2], \"note\": null},",
                 not_point);
    refused_line(json, 3, "{\"point\": 1, \"x\": [0.1524], \"metrics\": [NaN, 2], \"note\": null},",
                 not_point);
    refused_line(json, 3, "{\"point\": 1, \"x\": [0.1524], \"metrics\": [1, 2], \"note\": \"\"},",
                 not_point);
    refused_line(json, 3, "{\"point\": 1, \"x\": [0.1524], \"metrics\": [1, 2], \"note\": \"a\\u0041\"},",
                 not_point);
    refused_line(json, 3, "{\"point\": 1, \"x\": [null], \"metrics\": [1, 2], \"note\": null},",
                 not_point);
    refused_line(json, 3, "{\"point\": 2, \"x\": [0.1524], \"metrics\": [1, 2], \"note\": null},",
                 "a shard holds consecutive points");
    refused_line(json, 3, "{\"point\": 9, \"x\": [0.1524], \"metrics\": [1, 2], \"note\": null},",
                 "point 9 of a sweep of 4 points");
    refused_line(json, 5, "{\"point\": 3, \"x\": [1.524], \"metrics\": [1, 2], \"note\": null},",
                 "a comma after the last point");
    refused_line(json, 3, "{\"point\": 1, \"x\": [0.1524], \"metrics\": [1, 2], \"note\": null}",
                 "no comma after the point");
    refused_line(json, 1, "{\"sweep\": {\"n_points\": 4}, \"points\": [",
                 "in:1: not a sweep header as flatride writes it");
    refused_line(json, 6, "]}\nx", "in:7: text after the end");
    refused_line(json, 5, "{\"point\": 3, \"x\": [1.524], \"metrics\": [1, 2], \"note\": null} ",
                 not_point);
    /* CSV: line 1 the study, line 2 the columns, points 0..3 on lines 3..6 */
    refused_line(csv, 4, "1,", not_point);
    refused_line(csv, 4, "1,0.1524,1,2", not_point);
    refused_line(csv, 4, "1,0.1524,1,2,,", not_point);
    refused_line(csv, 4, "1,0.1524,1,2,a,b", not_point);
    refused_line(csv, 4, "1,0.1524,1,2,\"ab\"", not_point);
    refused_line(csv, 4, "1,0.1524,1,2,\"a\"b\"", not_point);
    refused_line(csv, 4, "1,0.1524,1, 2,", not_point);
    refused_line(csv, 4, "1,0.1524,1,2e0,", not_point);
    refused_line(csv, 4, "1,0.1524,1,inf,", not_point);
    refused_line(csv, 2, "point [of 4],body.cg_to_front [m],pitch_freq_hz [Hz],note",
                 "in:2: not the column names of the study on line 1");
    refused_line(csv, 1, "point [of 4],body.cg_to_front [m],pitch_freq_hz [Hz],dynamic_index,note",
                 "in:1: not a flatride sweep output");
    /* what the writer writes is accepted: a gap (empty metric, quoted note) */
    size_t ok_len;
    char *ok = replace_line(csv, 4, "1,0.1524,,,\"why, \"\"then\"\"\"", &ok_len);
    merge_ok(&ok, &ok_len, 1, ok, ok_len);
    free(ok);
    free(json);
    free(csv);
}

/* More inputs than a command line holds: 1500 shards (most empty) of a 40-point sweep. */
static void test_merge_many_inputs(void **state)
{
    (void)state;
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &err);
    fr_sweep *s = fr_sweep_create(v, &err);
    fr_vehicle_destroy(v);
    assert_int_equal(fr_sweep_add_axis(s, "front.ride_rate=20..40kN/m:40", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_run(s, 0, 40, &err), FR_OK);
    enum { N = 1500 };
    char **parts = calloc(N, sizeof *parts);
    size_t *lens = calloc(N, sizeof *lens);
    for (unsigned k = 1; k <= N; k++) {
        size_t b, e;
        fr_sweep_shard_range(40, k, N, &b, &e);
        fr_strbuf sb = {0};
        assert_int_equal(fr_sweep_write(s, FR_SWEEP_JSON, b, e, &sb, &err), FR_OK);
        lens[N - k] = sb.len;
        parts[N - k] = fr_strbuf_take(&sb);
    }
    fr_strbuf whole = {0};
    assert_int_equal(fr_sweep_write(s, FR_SWEEP_JSON, 0, 40, &whole, &err), FR_OK);
    merge_ok(parts, lens, N, whole.data, whole.len);
    /* a shard's memory is its own block: points outside it were not computed */
    assert_int_equal(fr_sweep_run(s, 10, 12, &err), FR_OK);
    assert_true(isnan(fr_sweep_value(s, 9, 0)) && isnan(fr_sweep_value(s, 12, 0)));
    assert_false(isnan(fr_sweep_value(s, 11, 0)));
    fr_strbuf sb = {0};
    assert_int_equal(fr_sweep_write(s, FR_SWEEP_CSV, 0, 40, &sb, &err), FR_ERR_USAGE);
    fr_strbuf_free(&sb);
    fr_strbuf_free(&whole);
    for (int k = 0; k < N; k++)
        free(parts[k]);
    free(parts);
    free(lens);
    fr_sweep_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_partition),
        cmocka_unit_test(test_merge_csv),
        cmocka_unit_test(test_merge_json),
        cmocka_unit_test(test_merge_refuses_other_studies),
        cmocka_unit_test(test_merge_roundtrip),
        cmocka_unit_test(test_merge_empty_shards),
        cmocka_unit_test(test_merge_refuses_unwritten_lines),
        cmocka_unit_test(test_merge_many_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
