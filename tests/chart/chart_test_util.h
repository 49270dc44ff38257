/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers for the chart tests: fonts, text boxes of a display list, a text dump. */
#ifndef FLATRIDE_TEST_CHART_UTIL_H
#define FLATRIDE_TEST_CHART_UTIL_H

#include <stdbool.h>
#include <stdio.h>

#include "flatride/chart.h"
#include "flatride/draw.h"
#include "flatride/text.h"

/* The staged fonts of the build tree (aborts the test when they cannot be loaded). */
fr_fontset *test_fonts(void);

/* The box a TEXT command covers in image pixels (rotation included), from its metrics. */
fr_rect_px test_text_box(const fr_fontset *fs, const fr_draw_cmd *cmd);

/* Index pairs of TEXT commands whose boxes overlap by more than slack_px; returns the count
 * and prints each to stderr. */
size_t test_text_overlaps(const fr_fontset *fs, const fr_drawlist *dl, float slack_px);

/* What a layout got wrong: text boxes overlapping each other, text over a marker (or an
 * arrowhead), text leaving the image (or, for clipped text, its clip rect, where it would be
 * cut). */
typedef struct test_layout_faults {
    size_t text_text, text_marker, outside;
} test_layout_faults;

/* Counts the faults of a display list, each printed to stderr after `what`. */
test_layout_faults test_layout_check(const fr_fontset *fs, const fr_drawlist *dl, float slack_px,
                                     const char *what);

/* Text over lines: the length of visible line ink (strokes clipped to a plot, not light grey
 * grid lines, not hidden under an opaque box drawn later such as the legend's) inside the box
 * of TEXT command text_index, as a fraction of the box's width. A line running along the text
 * gives about 1, one crossing it upright about height/width. */
double test_text_crossing(const fr_fontset *fs, const fr_drawlist *dl, size_t text_index);
/* Does TEXT command text_index lie inside the clip rect of a plot (where data is drawn)? */
bool test_text_in_plot(const fr_fontset *fs, const fr_drawlist *dl, size_t text_index);

/* Emit a chart, failing the test on error. */
fr_drawlist *test_emit(const fr_chart *c, const fr_fontset *fs);

/* Plain-text dump of a display list ("S w r g b a n x y x y ..."), for looking at layouts. */
void test_dump(const fr_drawlist *dl, FILE *f);

/* Is there a TEXT command with exactly this string? */
bool test_has_text(const fr_drawlist *dl, const char *s);

#endif
