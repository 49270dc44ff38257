/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "theme.h"

#include <math.h>

static float crisp(float w)
{
    /* Snapped strokes are crisp only with whole-pixel widths. */
    float r = roundf(w);
    return r < 1 ? 1 : r;
}

chart_theme chart_theme_make(int width_lpx, int height_lpx, double scale)
{
    /* Shrink text for small images by their logical size, so that a scale-2 image is the
     * scale-1 layout at twice the resolution. */
    double ratio = fmin(width_lpx / 1600.0, height_lpx / 1000.0);
    double size = ratio >= 1 ? 1 : sqrt(ratio);
    if (size < 0.5)
        size = 0.5;
    float k = (float)(size * scale);
    /* Text read on its own (tick labels, legend, annotations) never goes below matplotlib's
     * default, 10 pt at 100 dpi (13.9 px), at the same image size: small images shrink their
     * margins and lines, not the words. */
    float floor_px = (float)(13.9 * scale);
    chart_theme t = {
        .k = k,
        .title_px = 30 * k,
        .panel_title_px = 23 * k,
        .label_px = 23 * k,
        .tick_px = fmaxf(19 * k, floor_px),
        .legend_px = fmaxf(19 * k, floor_px),
        .annot_px = fmaxf(18 * k, floor_px),
        .axis_width_px = crisp(1.6f * k),
        .grid_width_px = crisp(1.0f * k),
        .tick_len_px = 9 * k,
        .minor_tick_len_px = 5 * k,
        .line_width_px = 3.0f * k,
        .ref_width_px = 2.0f * k,
        .shape_width_px = 2.5f * k,
        .marker_px = 12 * k,
        .pad_px = 18 * k,
        .gap_px = 8 * k,
    };
    return t;
}
