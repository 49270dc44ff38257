/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/clock.h - the one clock for timings (--verbose stage times, the render's
 * profile). Monotonic, so a timing never goes negative when the wall clock is set; never
 * part of an output's bytes.
 */
#ifndef FLATRIDE_CLOCK_H
#define FLATRIDE_CLOCK_H

/* Milliseconds on CLOCK_MONOTONIC since an unspecified start: only differences mean
 * anything. */
double fr_clock_ms(void);

#endif
