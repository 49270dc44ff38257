/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/numfmt.h"

#include <math.h>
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

void fr_fmt_sig(double v, int sig, char *buf, size_t n)
{
    if (nonfinite(v, buf, n))
        return;
    if (sig < 1)
        sig = 1;
    if (sig > 17)
        sig = 17;
    char tmp[64];
    if (v == 0.0) {
        snprintf(buf, n, "0");
        return;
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
}

void fr_fmt_fixed(double v, int decimals, char *buf, size_t n)
{
    if (nonfinite(v, buf, n))
        return;
    if (decimals < 0)
        decimals = 0;
    if (decimals > 17)
        decimals = 17;
    char tmp[512];
    snprintf(tmp, sizeof tmp, "%.*f", decimals, v);
    fix_negative_zero(tmp);
    snprintf(buf, n, "%s", tmp);
}

void fr_fmt_roundtrip(double v, char *buf, size_t n)
{
    if (nonfinite(v, buf, n))
        return;
    /* Reading back is monotonic in the precision (more correctly rounded digits never move
     * further away), so the shortest exact precision can be found by bisection; 17 always
     * works. Computed values (most of an export) need 16 or 17 digits, so 15 is tried first:
     * when it fails, 16 settles the answer with one more try. */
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
    snprintf(buf, n, "%s", tmp);
}
