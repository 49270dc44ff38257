/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "ticks.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/numfmt.h"

/* Relative slack when testing whether a tick lies inside a range: ranges are often the
 * rounded result of arithmetic on the data (0.1 * 3). */
#define RANGE_EPS 1e-9

double chart_nice_step(double span, int max_intervals)
{
    if (!(span > 0) || !isfinite(span))
        return 1.0;
    if (max_intervals < 1)
        max_intervals = 1;
    double raw = span / max_intervals;
    double e = floor(log10(raw));
    static const double mant[] = {1.0, 2.0, 5.0, 10.0};
    for (int pass = 0; pass < 2; pass++, e += 1) {
        for (size_t i = 0; i < sizeof mant / sizeof mant[0]; i++) {
            double step = mant[i] * pow(10.0, e);
            if (span / step <= max_intervals * (1 + RANGE_EPS))
                return step;
        }
    }
    return 10.0 * pow(10.0, e);
}

int chart_step_decimals(double step)
{
    step = fabs(step);
    if (!(step > 0) || !isfinite(step))
        return 0;
    for (int d = 0; d < 15; d++) {
        double s = step * pow(10.0, d);
        if (fabs(s - nearbyint(s)) <= 1e-6 * s)
            return d;
    }
    return 15;
}

/* The data range made non-degenerate: a single value v becomes v +- 10% (+-1 around 0). */
static void widen_degenerate(double *dmin, double *dmax)
{
    if (*dmax > *dmin)
        return;
    double v = *dmin;
    double half = fabs(v) * 0.1;
    if (!(half > 0) || !isfinite(half))
        half = 1.0;
    *dmin = v - half;
    *dmax = v + half;
    if (!(*dmax > *dmin)) { /* |v| so large that v +- 10% overflowed */
        *dmin = v > 0 ? v * 0.5 : v * 2.0;
        *dmax = v > 0 ? v * 2.0 : v * 0.5;
    }
}

/* Minor ticks per major step: quarters of a 2 x 10^n step, fifths otherwise. */
static int minor_divisions(double step)
{
    double lead = step / pow(10.0, floor(log10(step) + RANGE_EPS));
    return fabs(lead - 2.0) < 1e-6 ? 4 : 5;
}

/* The share of [lo, hi] the data [dmin, dmax] span. */
static double fill_share(double dmin, double dmax, double lo, double hi)
{
    return (dmax - dmin) / (hi - lo);
}

/* [dmin, dmax] rounded out to multiples of unit (a value within rounding of one stays). */
static void round_out(double dmin, double dmax, double unit, double *lo, double *hi)
{
    double span = dmax - dmin;
    double l = floor(dmin / unit + RANGE_EPS) * unit;
    double h = ceil(dmax / unit - RANGE_EPS) * unit;
    if (l > dmin + RANGE_EPS * span)
        l -= unit;
    if (h < dmax - RANGE_EPS * span)
        h += unit;
    *lo = l;
    *hi = h;
}

/* The range rounded out to multiples of the smallest nice step that keeps it within
 * max_intervals (the house rule: both ends on labelled ticks). false when the arithmetic
 * leaves doubles. */
static bool range_on_majors(double dmin, double dmax, int max_intervals, double *lo, double *hi,
                            double *step)
{
    double span = dmax - dmin; /* the layout rejects data whose span overflows */
    /* Rounding out can add an interval at each end; ask for fewer when that exceeds the
     * budget. */
    int budget = max_intervals < 1 ? 1 : max_intervals;
    for (;;) {
        double s = chart_nice_step(span, budget), l, h;
        round_out(dmin, dmax, s, &l, &h);
        *step = s;
        if (!isfinite(l) || !isfinite(h) || !(h > l))
            return false;
        *lo = l;
        *hi = h;
        if ((h - l) / s <= max_intervals * (1 + RANGE_EPS) || budget == 1)
            return true;
        budget--;
    }
}

/* Rounding to whole steps can leave the data a small share of the axis (+-1000 for a peak of
 * 365 when only one interval fits, 0..400 for data at 99..201). Then: the smallest nice step
 * with the data filling at least half of the range, its ends on majors (at most `limit`
 * intervals) when that suffices, else on minor ticks with two to limit + 1 labelled majors
 * inside (an axis reads by its labels, and no more of them than the budget's). false when
 * no step does. */
static bool range_filled(double dmin, double dmax, int limit, double *lo, double *hi,
                         double *step)
{
    double span = dmax - dmin;
    /* from a step finer than the budget allows (its ends on minors can hold fewer majors)
     * up to ones too coarse for two majors */
    double s = chart_nice_step(span, 2 * limit + 2);
    for (int k = 0; k < 9; k++) {
        double l, h;
        round_out(dmin, dmax, s, &l, &h);
        if (isfinite(l) && isfinite(h) && h > l && (h - l) / s <= limit * (1 + RANGE_EPS) &&
            fill_share(dmin, dmax, l, h) >= 0.5) {
            *lo = l, *hi = h, *step = s;
            return true;
        }
        double m = s / minor_divisions(s);
        round_out(dmin, dmax, m, &l, &h);
        double majors = floor(h / s + RANGE_EPS) - ceil(l / s - RANGE_EPS) + 1;
        if (isfinite(l) && isfinite(h) && h > l && majors >= 2 && majors <= limit + 1 &&
            fill_share(dmin, dmax, l, h) >= 0.5) {
            *lo = l, *hi = h, *step = s;
            return true;
        }
        /* the next nice step: 1 -> 2 -> 5 -> 10 */
        s *= minor_divisions(s) == 4 ? 2.5 : 2.0;
    }
    return false;
}

void chart_auto_range_linear(double dmin, double dmax, int max_intervals, bool include_zero,
                             double *lo, double *hi, double *step)
{
    if (!isfinite(dmin) || !isfinite(dmax)) {
        dmin = 0;
        dmax = 1;
    }
    if (dmin > dmax) {
        double t = dmin;
        dmin = dmax;
        dmax = t;
    }
    if (include_zero) {
        if (dmin > 0)
            dmin = 0;
        if (dmax < 0)
            dmax = 0;
    }
    widen_degenerate(&dmin, &dmax);
    if (!range_on_majors(dmin, dmax, max_intervals, lo, hi, step)) {
        *lo = dmin;
        *hi = dmax;
        return;
    }
    if (fill_share(dmin, dmax, *lo, *hi) >= 0.5)
        return;
    /* One interval cannot hold data on both sides of a tick: two are the least. */
    int limit = max_intervals < 2 ? 2 : max_intervals;
    double l, h, s;
    if (range_filled(dmin, dmax, limit, &l, &h, &s))
        *lo = l, *hi = h, *step = s;
}

/* m x 10^d computed so that decimal values come out as the nearest double (0.1, not
 * 0.1000000000000000055 * 1.0000001). */
static double mantissa_decade(int m, int d)
{
    if (d >= 0)
        return m * pow(10.0, d);
    return m / pow(10.0, -d);
}

void chart_auto_range_log(double dmin, double dmax, double *lo, double *hi)
{
    if (!(dmin > 0) || !isfinite(dmin))
        dmin = 1;
    if (!(dmax > 0) || !isfinite(dmax))
        dmax = dmin * 10;
    if (dmin > dmax) {
        double t = dmin;
        dmin = dmax;
        dmax = t;
    }
    int d0 = (int)floor(log10(dmin) + RANGE_EPS);
    int d1 = (int)floor(log10(dmax) + RANGE_EPS);
    if (dmin == dmax) {
        double dec = mantissa_decade(1, d0);
        if (fabs(dmin - dec) <= dec * RANGE_EPS) { /* exactly a decade: one decade each side */
            *lo = mantissa_decade(1, d0 - 1);
            *hi = mantissa_decade(1, d0 + 1);
        } else {
            *lo = dec;
            *hi = mantissa_decade(1, d0 + 1);
        }
        return;
    }
    /* Round down to m0 x 10^d0 and up to m1 x 10^d1. */
    int m0 = (int)floor(dmin / mantissa_decade(1, d0) + RANGE_EPS);
    if (m0 < 1)
        m0 = 1;
    if (m0 > 9)
        m0 = 9;
    double l = mantissa_decade(m0, d0);
    int m1 = (int)ceil(dmax / mantissa_decade(1, d1) - RANGE_EPS);
    if (m1 < 1)
        m1 = 1;
    double h = m1 >= 10 ? mantissa_decade(1, d1 + 1) : mantissa_decade(m1, d1);
    if (!isfinite(h) || !(l > 0) || !(h > l)) {
        l = dmin;
        h = dmax;
    }
    *lo = l;
    *hi = h;
}

/* "-" -> U+2212 (typographic minus) in a formatted number. */
static void typographic_minus(char *buf, size_t size)
{
    if (buf[0] != '-')
        return;
    size_t len = strlen(buf);
    if (len + 3 > size)
        return;
    memmove(buf + 3, buf + 1, len); /* includes the terminator */
    buf[0] = (char)0xE2;
    buf[1] = (char)0x88;
    buf[2] = (char)0x92;
}

/* "x10^e" with Unicode superscript digits, appended to buf. */
static void append_power_of_ten(int e, char *buf, size_t size)
{
    static const char *const sup[] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                      "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
    char digits[16];
    snprintf(digits, sizeof digits, "%d", e < 0 ? -e : e);
    size_t len = strlen(buf);
    snprintf(buf + len, size - len, "10%s", e < 0 ? "\u207b" : "");
    for (const char *p = digits; *p; p++) {
        len = strlen(buf);
        snprintf(buf + len, size - len, "%s", sup[*p - '0']);
    }
}

void chart_format_linear(double value, double step, double max_abs, char *buf, size_t size)
{
    if (size == 0)
        return;
    step = fabs(step);
    /* Snap to the step so that 0.1 * 3 prints as 0.3 and a tick at 1e-17 prints as 0. */
    if (step > 0 && isfinite(value / step))
        value = nearbyint(value / step) * step;
    int decimals = chart_step_decimals(step);
    /* Powers of ten only for large or small magnitudes: a narrow range around 1 reads
     * better as 1.000000000002 than as 1.000000000002x10^0. */
    bool sci = max_abs >= 1e6 || (max_abs > 0 && max_abs < 1e-4) || decimals >= 15;
    if (!sci) {
        /* All labels of an axis get the same decimals ("0.0 0.5 1.0"). */
        fr_fmt_fixed(value, decimals, buf, size);
        typographic_minus(buf, size);
        return;
    }
    if (value == 0) {
        snprintf(buf, size, "0");
        return;
    }
    /* a x 10^n with as many digits as the step needs; exponent from the largest tick so that
     * all labels of an axis read alike when the values are similar. */
    int e = (int)floor(log10(fabs(value)) + RANGE_EPS);
    int es = step > 0 ? (int)floor(log10(step) + RANGE_EPS) : e;
    int frac = e - es;
    if (frac < 0)
        frac = 0;
    if (frac > 12)
        frac = 12;
    double mant = value / pow(10.0, e);
    char m[40];
    fr_fmt_fixed(mant, frac, m, sizeof m);
    /* Trim trailing zeros of the mantissa ("2.50" -> "2.5"). */
    if (strchr(m, '.')) {
        char *end = m + strlen(m) - 1;
        while (*end == '0')
            *end-- = '\0';
        if (*end == '.')
            *end = '\0';
    }
    if (strcmp(m, "1") == 0 || strcmp(m, "-1") == 0) {
        snprintf(buf, size, "%s", m[0] == '-' ? "-" : "");
    } else {
        snprintf(buf, size, "%s\u00d7", m);
    }
    append_power_of_ten(e, buf, size);
    typographic_minus(buf, size);
}

void chart_format_log(int mantissa, int decade, bool plain, char *buf, size_t size)
{
    if (size == 0)
        return;
    if (plain) {
        fr_fmt_sig(mantissa_decade(mantissa, decade), 3, buf, size);
        return;
    }
    buf[0] = '\0';
    if (mantissa != 1)
        snprintf(buf, size, "%d\u00d7", mantissa);
    append_power_of_ten(decade, buf, size);
}

static void push(chart_ticks *out, double v, bool major)
{
    if (out->n >= CHART_TICKS_MAX)
        return;
    chart_tick *t = &out->t[out->n++];
    t->value = v;
    t->major = major;
    t->labelled = false;
    t->label[0] = '\0';
}

void chart_ticks_linear(double lo, double hi, double step, chart_ticks *out)
{
    out->n = 0;
    if (!(hi > lo) || !isfinite(lo) || !isfinite(hi))
        return;
    double span = hi - lo;
    if (!isfinite(span))
        return;
    if (!(step > 0) || !isfinite(step) || span / step > CHART_TICKS_MAX / 8.0)
        step = chart_nice_step(span, CHART_TICKS_MAX / 8);
    double minor = step / minor_divisions(step);
    double k0 = ceil(lo / minor - RANGE_EPS);
    double k1 = floor(hi / minor + RANGE_EPS);
    double max_abs = fmax(fabs(lo), fabs(hi));
    for (double k = k0; k <= k1 && out->n < CHART_TICKS_MAX; k += 1) {
        double v = k * minor;
        double q = v / step;
        bool major = fabs(q - nearbyint(q)) < 1e-6;
        if (major)
            v = nearbyint(q) * step;
        push(out, v, major);
        if (major) {
            chart_tick *t = &out->t[out->n - 1];
            t->labelled = true;
            chart_format_linear(v, step, max_abs, t->label, sizeof t->label);
        }
    }
}

int chart_log_first_level(double lo, double hi)
{
    double decades = log10(hi) - log10(lo);
    if (decades < 1.0 - RANGE_EPS)
        return 0;
    if (decades < 2.05)
        return 1;
    return 2;
}

/* Label stride in decades for level >= 2: 1, 2, 3, 5, 10, 20, 30, 50, ... */
static int decade_stride(int level)
{
    static const int seq[] = {1, 2, 3, 5};
    if (level < 2)
        return 1;
    int i = level - 2;
    int mult = 1;
    while (i >= 4) {
        i -= 4;
        mult *= 10;
        if (mult > 1000000)
            return 1000000;
    }
    return seq[i] * mult;
}

int chart_log_last_level(double lo, double hi)
{
    double decades = log10(hi) - log10(lo);
    int level = 2;
    while (decade_stride(level) < decades && level < 40)
        level++;
    return level;
}

void chart_ticks_log(double lo, double hi, int level, chart_ticks *out)
{
    out->n = 0;
    if (!(lo > 0) || !(hi > lo) || !isfinite(hi))
        return;
    int d0 = (int)floor(log10(lo) + RANGE_EPS);
    int d1 = (int)floor(log10(hi) + RANGE_EPS);
    int decades = d1 - d0;
    bool minors = decades <= 40;
    int major_stride = decades > CHART_TICKS_MAX / 2 ? decades / (CHART_TICKS_MAX / 2) + 1 : 1;
    int stride = decade_stride(level);
    /* Plain numbers when every decade reads well that way (0.001 .. 10000); otherwise powers
     * of ten throughout, so that one axis never mixes 0.001 and 10^-4. */
    bool plain = d0 >= -3 && d1 <= 4;
    if (stride < major_stride)
        stride = major_stride;
    for (int d = d0; d <= d1; d++) {
        for (int m = 1; m <= 9; m++) {
            if (m > 1 && !minors)
                break;
            if (m == 1 && (d % major_stride) != 0)
                continue;
            double v = mantissa_decade(m, d);
            if (v < lo * (1 - RANGE_EPS) || v > hi * (1 + RANGE_EPS))
                continue;
            bool labelled;
            if (m == 1)
                labelled = level <= 1 || ((d % stride) + stride) % stride == 0;
            else if (level == 0)
                labelled = true;
            else if (level == 1)
                labelled = m == 2 || m == 5;
            else
                labelled = false;
            push(out, v, m == 1);
            if (labelled && out->n > 0) {
                chart_tick *t = &out->t[out->n - 1];
                t->labelled = true;
                chart_format_log(m, d, plain, t->label, sizeof t->label);
            }
        }
    }
}
