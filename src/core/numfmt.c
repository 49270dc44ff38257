/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/numfmt.h"

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int nonfinite(double v, char *buf, size_t n)
{
    if (isnan(v)) {
        snprintf(buf, n, "nan");
        return 1;
    }
    if (isinf(v)) {
        snprintf(buf, n, v < 0 ? "-inf" : "inf");
        return 1;
    }
    return 0;
}

/* Remove trailing zeros of the fraction (and the point) in place; keeps exponent suffixes. */
static void trim_zeros(char *s)
{
    char *e = strpbrk(s, "eE");
    char exp[16] = "";
    if (e) {
        snprintf(exp, sizeof exp, "%s", e);
        *e = '\0';
    }
    char *dot = strchr(s, '.');
    if (dot) {
        char *end = s + strlen(s) - 1;
        while (end > dot && *end == '0')
            *end-- = '\0';
        if (end == dot)
            *end = '\0';
    }
    strcat(s, exp);
}

static void fix_negative_zero(char *s)
{
    if (s[0] != '-')
        return;
    for (const char *p = s + 1; *p; p++)
        if (*p != '0' && *p != '.')
            return;
    memmove(s, s + 1, strlen(s));
}

const char *fr_fmt_sig(double v, int sig, char *buf, size_t n)
{
    if (nonfinite(v, buf, n))
        return buf;
    if (sig < 1)
        sig = 1;
    if (sig > 17)
        sig = 17;
    char tmp[64];
    if (v == 0.0) {
        snprintf(buf, n, "0");
        return buf;
    }
    /* Round first, then choose the notation from the rounded magnitude. */
    snprintf(tmp, sizeof tmp, "%.*e", sig - 1, v);
    double r = strtod(tmp, NULL);
    double a = fabs(r);
    if (a >= 1e-4 && a < 1e7) {
        int exp10 = (int)floor(log10(a));
        int decimals = sig - 1 - exp10;
        if (decimals < 0)
            decimals = 0;
        snprintf(tmp, sizeof tmp, "%.*f", decimals, r);
        trim_zeros(tmp);
    } else {
        snprintf(tmp, sizeof tmp, "%.*e", sig - 1, r);
        /* "1.50e-06" -> "1.5e-06" */
        trim_zeros(tmp);
    }
    fix_negative_zero(tmp);
    snprintf(buf, n, "%s", tmp);
    return buf;
}

const char *fr_fmt_fixed(double v, int decimals, char *buf, size_t n)
{
    if (nonfinite(v, buf, n))
        return buf;
    if (decimals < 0)
        decimals = 0;
    if (decimals > 17)
        decimals = 17;
    char tmp[512];
    snprintf(tmp, sizeof tmp, "%.*f", decimals, v);
    fix_negative_zero(tmp);
    snprintf(buf, n, "%s", tmp);
    return buf;
}

/*
 * Shortest round-trip digits, fast.
 *
 * What it prints is defined by the simple method it replaces (kept in the tests as the
 * reference): p = the smallest precision, found by the bisection below, for which "%.*g"
 * (correctly rounded to p significant digits) reads back to v; then "%.*g" with p, or plain
 * digits where %g would use an exponent for a round number. The old method paid one
 * snprintf and one strtod per precision tried (0.86 us a number). Here, in the manner of
 * Grisu3 (a fast path that knows when it cannot decide), one snprintf gives 20 correctly
 * rounded digits of v; every candidate precision is rounded from them and judged against
 * v's rounding interval by integer and double arithmetic with a safety margin, and only a
 * candidate too close to call (about 1 in 10^3) goes through snprintf/strtod as before. So
 * the output is the reference's by construction; the tests compare the two on random
 * doubles (10^7 in the benchmark run).
 */
enum { WIDE_DIGITS = 20 };

typedef struct decimal {
    char digits[WIDE_DIGITS + 1]; /* ASCII, no point: d0.d1d2... */
    int n;                        /* number of digits */
    int exp10;                    /* value = d0.d1d2... x 10^exp10 */
    bool negative;
} decimal;

/* Parses snprintf's "%.*e" output ("-1.2345e-07") with n digits. */
static void parse_e(const char *s, decimal *d)
{
    d->negative = *s == '-';
    if (d->negative)
        s++;
    d->n = 0;
    for (; *s && *s != 'e'; s++)
        if (*s != '.')
            d->digits[d->n++] = *s;
    d->digits[d->n] = '\0';
    d->exp10 = *s == 'e' ? atoi(s + 1) : 0;
}

static void exact_e(double v, int p, decimal *d)
{
    char tmp[64];
    snprintf(tmp, sizeof tmp, "%.*e", p - 1, v);
    parse_e(tmp, d);
}

#if defined(__SIZEOF_INT128__)
/* v to WIDE_DIGITS correctly rounded digits (ties to even, as printf) with integer arithmetic,
 * for 1e-5 <= |v| < 1e16, where export values mostly are: v = m 2^q with m < 2^53, and
 * v 10^k = m 5^k 2^(q+k) with 5^k < 2^56 here, so m 5^k fits in 128 bits and one shift
 * gives the digits with the exact remainder. Returns false outside that range. */
/* 5^k for k = 0..27 (5^27 < 2^64). */
static const uint64_t POW5[] = {
    1u, 5u, 25u, 125u, 625u, 3125u, 15625u, 78125u, 390625u, 1953125u, 9765625u, 48828125u,
    244140625u, 1220703125u, 6103515625u, 30517578125u, 152587890625u, 762939453125u,
    3814697265625u, 19073486328125u, 95367431640625u, 476837158203125u, 2384185791015625u,
    11920928955078125u, 59604644775390625u, 298023223876953125u, 1490116119384765625u,
    7450580596923828125u};

static bool wide_digits_int(double v, decimal *d)
{
    double a = fabs(v);
    if (!(a >= 1e-5 && a < 1e16))
        return false;
    int e2;
    double f = frexp(a, &e2);
    uint64_t m = (uint64_t)ldexp(f, 53); /* exact: f has 53 bits */
    int q = e2 - 53;
    int e10 = (int)floor(log10(a));
    for (int attempt = 0; attempt < 3; attempt++) {
        int k = WIDE_DIGITS - 1 - e10; /* 4 <= k <= 25 */
        if (k < 0 || k >= (int)(sizeof POW5 / sizeof POW5[0]))
            return false;
        unsigned __int128 n = (unsigned __int128)m * POW5[k]; /* one multiply, not k */
        int s = q + k;
        if (s >= 0) {
            n <<= s;
        } else {
            int r = -s;
            if (r >= 128)
                return false;
            unsigned __int128 rem = n & ((((unsigned __int128)1) << r) - 1);
            unsigned __int128 half = ((unsigned __int128)1) << (r - 1);
            n >>= r;
            if (rem > half || (rem == half && (n & 1)))
                n++;
        }
        const unsigned __int128 lo = (unsigned __int128)10000000000000000000u; /* 10^19 */
        if (n < lo) {
            e10--;
            continue;
        }
        if (n >= lo * 10) {
            e10++;
            continue;
        }
        uint64_t hi_part = (uint64_t)(n / 10000000000u), lo_part = (uint64_t)(n % 10000000000u);
        for (int i = 9; i >= 0; i--) {
            d->digits[10 + i] = (char)('0' + lo_part % 10);
            lo_part /= 10;
            d->digits[i] = (char)('0' + hi_part % 10);
            hi_part /= 10;
        }
        d->digits[WIDE_DIGITS] = '\0';
        d->n = WIDE_DIGITS;
        d->exp10 = e10;
        d->negative = v < 0;
        return true;
    }
    return false;
}
#else
static bool wide_digits_int(double v, decimal *d)
{
    (void)v;
    (void)d;
    return false;
}
#endif

/* The decimal of w's first p digits rounded half-up at digit p. Sets *tie when the
 * dropped digits are exactly 5000...: only then can w's rounding differ from v's (w is v
 * rounded to WIDE_DIGITS). *dist_units and *up give |result - w| in units of w's last digit
 * and its direction. */
static void round_wide(const decimal *w, int p, decimal *out, bool *tie, uint64_t *dist_units,
                       bool *up)
{
    uint64_t tail = 0, half = 5, scale = 1;
    for (int i = p; i < w->n; i++) {
        tail = tail * 10 + (uint64_t)(w->digits[i] - '0');
        scale *= 10;
    }
    for (int i = p + 1; i < w->n; i++)
        half *= 10;
    *tie = p < w->n && tail == half;
    *up = p < w->n && tail >= half;
    memcpy(out->digits, w->digits, (size_t)p);
    out->digits[p] = '\0';
    out->n = p;
    out->exp10 = w->exp10;
    out->negative = w->negative;
    *dist_units = *up ? scale - tail : tail;
    if (*up) {
        int i = p - 1;
        while (i >= 0 && out->digits[i] == '9')
            out->digits[i--] = '0';
        if (i >= 0) {
            out->digits[i]++;
        } else { /* 999 -> 1000: one more power of ten */
            out->digits[0] = '1';
            for (int k = 1; k < p; k++)
                out->digits[k] = '0';
            out->exp10++;
        }
    }
}

/* What "%.*g" prints for d rounded to p = d->n digits (C11 7.21.6.1: exponent form when the
 * exponent is below -4 or at least p; trailing zeros of the fraction removed). */
static void format_g(const decimal *d, char *out)
{
    int p = d->n, last = p - 1;
    while (last > 0 && d->digits[last] == '0')
        last--;
    char *o = out;
    if (d->negative)
        *o++ = '-';
    int x = d->exp10;
    if (x < -4 || x >= p) {
        *o++ = d->digits[0];
        if (last > 0) {
            *o++ = '.';
            memcpy(o, d->digits + 1, (size_t)last);
            o += last;
        }
        sprintf(o, "e%c%02d", x < 0 ? '-' : '+', x < 0 ? -x : x);
        return;
    }
    if (x >= 0) {
        memcpy(o, d->digits, (size_t)x + 1);
        o += x + 1;
        if (last > x) {
            *o++ = '.';
            memcpy(o, d->digits + x + 1, (size_t)(last - x));
            o += last - x;
        }
    } else {
        *o++ = '0';
        *o++ = '.';
        for (int k = 0; k < -x - 1; k++)
            *o++ = '0';
        memcpy(o, d->digits, (size_t)last + 1);
        o += last + 1;
    }
    *o = '\0';
}

typedef struct roundtrip_ctx {
    double v;
    decimal wide;     /* v to WIDE_DIGITS digits */
    double half_gap;  /* half the gap between v and its neighbours, in units of wide's last
                         digit; 0 when the fast test does not apply (powers of two,
                         subnormals) */
} roundtrip_ctx;

static void roundtrip_init(roundtrip_ctx *c, double v)
{
    c->v = v;
    if (!wide_digits_int(v, &c->wide))
        exact_e(v, WIDE_DIGITS, &c->wide);
    c->half_gap = 0;
    int e2;
    double f = frexp(fabs(v), &e2); /* |v| = f 2^e2, f in [0.5, 1) */
    if (f == 0.5 || e2 < DBL_MIN_EXP)
        return; /* the lower gap is half the upper one, or the spacing is not 2^(e2-53) */
    /* wide's last digit is |v| / W with W the digit string as an integer (relative error
     * 1e-16 at most), and half the spacing of doubles near v is 2^(e2-54), so the half gap
     * is W 2^(e2-54) / |v| = W 2^-54 / f units. */
    double w = 0;
    for (int i = 0; i < c->wide.n; i++)
        w = w * 10 + (c->wide.digits[i] - '0');
    c->half_gap = ldexp(w, -54) / f;
}

/* Does v rounded to p digits read back to v? Fills d with those digits either way. */
static bool roundtrips(const roundtrip_ctx *c, int p, decimal *d)
{
    bool tie, up;
    uint64_t dist;
    round_wide(&c->wide, p, d, &tie, &dist, &up);
    if (tie)
        exact_e(c->v, p, d); /* the wide digits cannot tell which way v rounds */
    else if (c->half_gap > 0) {
        /* |d - v| is within half a unit of dist (wide is v correctly rounded): decide when
         * that range is clearly inside or outside the half gap. */
        const double margin = 0.5 + 1e-6 * c->half_gap;
        double dd = (double)dist;
        if (dd + margin < c->half_gap)
            return true;
        if (dd - margin > c->half_gap)
            return false;
    }
    char tmp[64];
    format_g(d, tmp);
    return strtod(tmp, NULL) == c->v;
}

void fr_fmt_roundtrip(double v, char *buf, size_t n)
{
    if (nonfinite(v, buf, n))
        return;
    if (v == 0.0) { /* "%.1g" of either zero, without the minus sign */
        snprintf(buf, n, "0");
        return;
    }
    roundtrip_ctx c;
    roundtrip_init(&c, v);
    /* Reading back is monotonic in the precision (more correctly rounded digits never move
     * further away), so the shortest exact precision can be found by bisection; 17 always
     * works. Computed values (most of an export) need 16 or 17 digits, so 15 is tried first:
     * when it fails, 16 settles the answer with one more try. The sequence of precisions
     * tried is the reference's, so the result is too. */
    decimal d, best;
    int lo = 1, hi = 17;
    if (roundtrips(&c, 15, &d)) {
        hi = 15;
        best = d;
    } else if (roundtrips(&c, 16, &d)) {
        lo = hi = 16;
        best = d;
    } else {
        lo = hi = 17;
        bool tie, up;
        uint64_t dist;
        round_wide(&c.wide, 17, &best, &tie, &dist, &up);
        if (tie)
            exact_e(v, 17, &best);
    }
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (roundtrips(&c, mid, &d)) {
            hi = mid;
            best = d;
        } else {
            lo = mid + 1;
        }
    }
    if (best.n != lo) { /* the bisection ended on a precision it had rejected once: redo */
        bool tie, up;
        uint64_t dist;
        round_wide(&c.wide, lo, &best, &tie, &dist, &up);
        if (tie)
            exact_e(v, lo, &best);
    }
    int p = lo;
    char tmp[64];
    format_g(&best, tmp);
    /* %g switches to exponents for round numbers ("-5e+01"); plain digits read better in
     * CSV cells, so use them wherever they are exact and not absurdly long. */
    double a = fabs(v);
    if (strchr(tmp, 'e') && a >= 1e-5 && a < 1e16) {
        int decimals = p - 1 - (int)floor(log10(a));
        char plain[64];
        snprintf(plain, sizeof plain, "%.*f", decimals > 0 ? decimals : 0, v);
        if (strtod(plain, NULL) == v)
            memcpy(tmp, plain, sizeof tmp);
    }
    fix_negative_zero(tmp);
    if (n) { /* snprintf(buf, n, "%s", tmp) without the cost of a format */
        size_t len = strlen(tmp);
        if (len > n - 1)
            len = n - 1;
        memcpy(buf, tmp, len);
        buf[len] = '\0';
    }
}
