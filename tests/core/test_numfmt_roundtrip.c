/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * fr_fmt_roundtrip against the reference method it replaced (one snprintf and strtod per
 * precision tried, copied below unchanged): the same bytes for every double tried, and
 * every result reads back exactly.
 *
 *   test_core_numfmt_roundtrip [COUNT]    (default 100000; run_bench.py --numfmt 10000000 for the full count)
 *
 * Prints the time per number of both.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "flatride/numfmt.h"

static long count = 100000;

static void fix_negative_zero(char *s)
{
    if (s[0] != '-')
        return;
    for (const char *p = s + 1; *p; p++)
        if (*p != '0' && *p != '.')
            return;
    memmove(s, s + 1, strlen(s));
}

/* The previous fr_fmt_roundtrip, verbatim but for the name (finite values only). */
static void reference_roundtrip(double v, char *buf, size_t n)
{
    char tmp[64];
    int lo = 1, hi = 17;
    snprintf(tmp, sizeof tmp, "%.15g", v);
    if (strtod(tmp, NULL) == v) {
        hi = 15;
    } else {
        snprintf(tmp, sizeof tmp, "%.16g", v);
        lo = hi = strtod(tmp, NULL) == v ? 16 : 17;
    }
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        snprintf(tmp, sizeof tmp, "%.*g", mid, v);
        if (strtod(tmp, NULL) == v)
            hi = mid;
        else
            lo = mid + 1;
    }
    int p = lo;
    snprintf(tmp, sizeof tmp, "%.*g", p, v);
    double a = fabs(v);
    if (strchr(tmp, 'e') && a >= 1e-5 && a < 1e16) {
        int decimals = p - 1 - (int)floor(log10(a));
        char plain[64];
        snprintf(plain, sizeof plain, "%.*f", decimals > 0 ? decimals : 0, v);
        if (strtod(plain, NULL) == v)
            memcpy(tmp, plain, sizeof tmp);
    }
    fix_negative_zero(tmp);
    snprintf(buf, n, "%s", tmp);
}

static uint64_t next(uint64_t *s) /* splitmix64 */
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* A mix of what exports hold and what is hard: any bit pattern; computed values of
 * moderate size; short decimals and their sums; integers and round numbers; powers of two
 * and their neighbours; subnormals. */
static double sample(uint64_t *s)
{
    uint64_t r = next(s);
    double u = (double)(next(s) >> 11) * 0x1p-53;
    switch (r % 8) {
    case 0:
    case 1: {
        uint64_t bits = next(s);
        double v;
        memcpy(&v, &bits, sizeof v);
        return isfinite(v) ? v : u;
    }
    case 2: return u * pow(10.0, (double)((int)(r >> 8) % 40 - 20));
    case 3: return (double)((int64_t)(r >> 16) % 100000) / 100.0 + 0.1 * (double)((r >> 4) % 7);
    case 4: return (double)((int64_t)(r >> 20) % 2000000) * pow(10.0, (double)((int)(r >> 8) % 12 - 6));
    case 5: {
        double p2 = ldexp(1.0, (int)((r >> 8) % 2098) - 1074);
        int k = (int)((r >> 20) % 3);
        return k == 0 ? p2 : k == 1 ? nextafter(p2, 0) : nextafter(p2, INFINITY);
    }
    case 6: return ldexp(u, -1022 - (int)((r >> 8) % 52)); /* subnormal */
    default: return (r & 256 ? -1 : 1) * u * 1000.0;
    }
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void same_bytes_as_the_reference(void **state)
{
    (void)state;
    enum { CHUNK = 100000 };
    double *v = malloc(CHUNK * sizeof *v);
    assert_non_null(v);
    uint64_t seed = 20261217;
    double t_new = 0, t_ref = 0;
    char a[64], b[64];
    long done = 0, mismatches = 0;
    while (done < count) {
        long n = count - done < CHUNK ? count - done : CHUNK;
        for (long i = 0; i < n; i++)
            v[i] = sample(&seed);
        double t0 = now_s();
        volatile size_t sink = 0;
        for (long i = 0; i < n; i++) {
            fr_fmt_roundtrip(v[i], a, sizeof a);
            sink += (size_t)a[0];
        }
        double t1 = now_s();
        for (long i = 0; i < n; i++) {
            reference_roundtrip(v[i], b, sizeof b);
            sink += (size_t)b[0];
        }
        double t2 = now_s();
        t_new += t1 - t0;
        t_ref += t2 - t1;
        for (long i = 0; i < n; i++) {
            fr_fmt_roundtrip(v[i], a, sizeof a);
            if (v[i] == 0.0)
                snprintf(b, sizeof b, "0");
            else
                reference_roundtrip(v[i], b, sizeof b);
            if (strcmp(a, b) || strtod(a, NULL) != v[i]) {
                if (mismatches++ < 10)
                    print_error("%.17g (%a): got '%s', reference '%s'\n", v[i], v[i], a, b);
            }
        }
        done += n;
    }
    free(v);
    printf("numfmt roundtrip: %ld doubles, %.3f us a number (reference %.3f us, %.2fx)\n", count,
           1e6 * t_new / (double)count, 1e6 * t_ref / (double)count, t_ref / t_new);
    assert_int_equal(mismatches, 0);
}

static void edge_values(void **state)
{
    (void)state;
    const double vals[] = {DBL_MAX, -DBL_MAX, DBL_MIN, DBL_TRUE_MIN, 5e-324, 1.0, 0.1, 0.3,
                           1e23, 9007199254740993.0, 123456789012345678.0, 1e16, 1e15, 1e-5,
                           1e-4, 9.999999999999999e22, 0.5, 2.5, 1e21, 5e-5, 99999.99999999999};
    char a[64], b[64];
    for (size_t i = 0; i < sizeof vals / sizeof vals[0]; i++) {
        fr_fmt_roundtrip(vals[i], a, sizeof a);
        reference_roundtrip(vals[i], b, sizeof b);
        assert_string_equal(a, b);
    }
    fr_fmt_roundtrip(-0.0, a, sizeof a);
    assert_string_equal(a, "0");
}

int main(int argc, char **argv)
{
    if (argc > 1)
        count = strtol(argv[1], NULL, 10);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(edge_values),
        cmocka_unit_test(same_bytes_as_the_reference),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
