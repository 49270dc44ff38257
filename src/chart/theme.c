/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "theme.h"

#include <math.h>

#include "flatride/chart.h"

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
    float floor_px = (float)(FR_CHART_READ_MIN_PX * scale);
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
    /* Read from afar: ticks well apart. */
    t.tick_space_v_px = t.tick_px * 3.4f;
    t.tick_space_h_px = t.tick_px * 6.5f;
    return t;
}

chart_theme chart_theme_typeset(float font_lpx, double scale)
{
    /* The standard theme's tick labels are 19 px: everything but the text scales from it. */
    float k = (float)(font_lpx / 19.0 * scale);
    float text_px = (float)(font_lpx * scale);
    chart_theme t = chart_theme_make(FR_CHART_STANDARD_WIDTH_PX, FR_CHART_STANDARD_HEIGHT_PX, 1);
    t.k = k;
    t.title_px = 1.2f * text_px;
    t.panel_title_px = text_px;
    t.label_px = text_px;
    t.tick_px = text_px;
    t.legend_px = text_px;
    t.annot_px = text_px;
    t.axis_width_px = crisp(1.6f * k);
    t.grid_width_px = crisp(1.0f * k);
    t.tick_len_px = 9 * k;
    t.minor_tick_len_px = 5 * k;
    t.line_width_px = 3.0f * k;
    t.ref_width_px = 2.0f * k;
    t.shape_width_px = 2.5f * k;
    t.marker_px = 12 * k;
    t.pad_px = 18 * k;
    t.gap_px = 8 * k;
    /* Read in the hand: matplotlib's tick density (2 text heights apart on y, 3 on x). */
    t.tick_space_v_px = 2.0f * text_px;
    t.tick_space_h_px = 3.0f * text_px;
    return t;
}
