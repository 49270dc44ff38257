/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Display lists shared by the rendering tests, the scene tool and the benchmark. */
#ifndef FLATRIDE_TESTS_RENDER_SCENES_H
#define FLATRIDE_TESTS_RENDER_SCENES_H

#include "flatride/draw.h"
#include "flatride/text.h"

/* Red 'F'-like shape on blue: no symmetry, so flips and channel swaps show. 64 x 48 px:
 * blue (0,0,255) background; red (255,0,0) rectangles: stem x 8..16, y 8..40; top bar
 * x 8..40, y 8..16; middle bar x 8..32, y 20..26. A green (0,255,0) pixel block at
 * x 56..60, y 40..44 (bottom right). */
fr_drawlist *scene_orientation(void);

/* Everything at once (strokes, dashes, fills, text, clipping, NaN, far-away points). */
fr_drawlist *scene_mixed(const fr_fontset *fs);

/* Resembles the standard benchmark chart (1600 x 1000, 3 curves x 2000 points, grid,
 * ~40 labels, legend). curve_shift varies the data so figures differ. */
fr_drawlist *scene_standard_chart(const fr_fontset *fs, double curve_shift);

#endif
