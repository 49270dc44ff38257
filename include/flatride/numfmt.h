/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/numfmt.h - locale-independent number formatting for labels, tables and exports.
 * Output never depends on the process locale (flatride never calls setlocale), uses '-' for
 * minus (callers may substitute U+2212 for display) and never prints "-0".
 */
#ifndef FLATRIDE_NUMFMT_H
#define FLATRIDE_NUMFMT_H

#include <stddef.h>

/* value rounded to `sig` significant digits, trailing zeros trimmed, plain notation for
 * 1e-4 <= |v| < 1e7 and d.ddde+N otherwise ("1.5e-06"). NaN -> "nan", inf -> "inf".
 * Returns buf, so that a call can be an argument of a printf. */
const char *fr_fmt_sig(double value, int sig, char *buf, size_t buf_size);

/* value with exactly `decimals` digits after the point ("2.50"); -0 printed as "0".
 * Returns buf. */
const char *fr_fmt_fixed(double value, int decimals, char *buf, size_t buf_size);

/* Shortest representation that reads back to the same double (for data exports). */
void fr_fmt_roundtrip(double value, char *buf, size_t buf_size);

#endif
