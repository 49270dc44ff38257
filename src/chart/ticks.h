/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tick positions and labels for linear and log10 axes (private to the chart area). */
#ifndef FLATRIDE_CHART_TICKS_H
#define FLATRIDE_CHART_TICKS_H

#include <stdbool.h>
#include <stddef.h>

enum { CHART_TICKS_MAX = 512, CHART_TICK_LABEL_MAX = 48 };

typedef struct chart_tick {
    double value;                      /* data units */
    bool major;                        /* longer tick mark, major grid line */
    bool labelled;
    char label[CHART_TICK_LABEL_MAX];  /* UTF-8, "" when not labelled */
} chart_tick;

typedef struct chart_ticks {
    size_t n;
    chart_tick t[CHART_TICKS_MAX];     /* ascending values */
} chart_ticks;

/* The smallest step 1, 2 or 5 x 10^n with span / step <= max_intervals (max_intervals >= 1,
 * span > 0 and finite). */
double chart_nice_step(double span, int max_intervals);

/* Number of decimals a label needs for multiples of step (0..15). */
int chart_step_decimals(double step);

/* Automatic linear range: the data range [dmin, dmax] widened to multiples of a nice step
 * giving at most max_intervals intervals; a degenerate range (dmin == dmax) is widened
 * around its value first. When that leaves the data less than half of the range, a step
 * whose range they fill at least half of (ends on majors or on minor ticks, two labelled
 * majors at the least, two intervals' worth when max_intervals is 1). Writes the range and
 * the step. */
void chart_auto_range_linear(double dmin, double dmax, int max_intervals, bool include_zero,
                             double *lo, double *hi, double *step);

/* Automatic log10 range: [dmin, dmax] (both > 0) rounded out to integer mantissas m x 10^n;
 * a degenerate range becomes the surrounding decade (or one decade either side). */
void chart_auto_range_log(double dmin, double dmax, double *lo, double *hi);

/* Linear ticks: majors at multiples of step inside [lo, hi] (labelled), minors between
 * them (step/5, or step/4 for a 2 x 10^n step). */
void chart_ticks_linear(double lo, double hi, double step, chart_ticks *out);

/* Log10 ticks on [lo, hi] (0 < lo < hi). level chooses which ticks carry labels:
 * 0 = every mantissa 1..9, 1 = mantissas 1, 2, 5, 2 = decades, 3.. = every 2nd, 3rd, 5th,
 * 10th ... decade. chart_log_first_level() is the densest level the house style allows for a
 * range (1..9 under one decade, 1-2-5 under about two, decades otherwise). Majors are the
 * decades, minors the mantissas 2..9 (left out over more than 40 decades). */
void chart_ticks_log(double lo, double hi, int level, chart_ticks *out);
int chart_log_first_level(double lo, double hi);
int chart_log_last_level(double lo, double hi); /* beyond it nothing changes */

/* Label of a linear tick value that is a multiple of step: fixed decimals, or a x 10^n for
 * very large or small values; U+2212 for minus; never "-0". */
void chart_format_linear(double value, double step, double max_abs, char *buf, size_t size);

/* Label of a log tick m x 10^d: a plain number ("0.02") or, when plain is false, a power of
 * ten ("2x10^-5" with superscripts). */
void chart_format_log(int mantissa, int decade, bool plain, char *buf, size_t size);

#endif
