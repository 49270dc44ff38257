/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Legend placement: automatic placement avoids the data; named corners; swatches. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chart/geom.h"
#include "chart_test_util.h"

/* The legend box: the opaque white rectangle (inside the plot, or in a strip above it). */
static fr_rect_px legend_box(const fr_drawlist *dl)
{
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_FILL && c.n_points == 4 && c.fill.r == 255 &&
            c.fill.g == 255 && c.fill.b == 255 && c.fill.a == 255) {
            fr_rect_px r = {c.xy_px[0], c.xy_px[1], c.xy_px[0], c.xy_px[1]};
            for (size_t k = 1; k < 4; k++) {
                r.x0 = fminf(r.x0, c.xy_px[2 * k]);
                r.x1 = fmaxf(r.x1, c.xy_px[2 * k]);
                r.y0 = fminf(r.y0, c.xy_px[2 * k + 1]);
                r.y1 = fmaxf(r.y1, c.xy_px[2 * k + 1]);
            }
            return r;
        }
    }
    fail_msg("no legend box");
    return (fr_rect_px){0};
}

/* Length of data strokes (clipped, more than 2 points: not swatches) inside the box. */
static double data_under(const fr_drawlist *dl, fr_rect_px box)
{
    clip_rect r = {box.x0, box.y0, box.x1, box.y1};
    double total = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_STROKE && c.clipped && c.n_points > 2 && !c.stroke.closed)
            total += covered_length(&r, c.xy_px, c.n_points);
    }
    return total;
}

static fr_chart *chart_with(double (*fn)(double), fr_legend_pos pos)
{
    fr_error err = {0};
    fr_chart *c = fr_chart_create(NULL, &err);
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){.legend = pos, .x = {.min = 0, .max = 1},
                                                         .y = {.min = 0, .max = 1}});
    double x[101], y[101], y2[101];
    for (int i = 0; i <= 100; i++) {
        x[i] = i / 100.0;
        y[i] = fn(x[i]);
        y2[i] = fn(x[i]) * 0.9;
    }
    fr_panel_add_line(p, "first curve", x, y, 101, NULL);
    fr_panel_add_line(p, "second curve", x, y2, 101,
                      &(fr_series_style){.line = FR_LINE_DASHED, .marker = FR_MARKER_CIRCLE,
                                         .marker_every = 10});
    return c;
}

static double rising_right(double x)
{
    return pow(x, 6); /* low on the left, up in the top-right corner */
}

static double falling(double x)
{
    return 1 - x; /* top-left to bottom-right diagonal */
}

static double hump(double x)
{
    return 0.95 * exp(-pow((x - 0.5) / 0.15, 2)) + 0.02; /* a central peak */
}

static void auto_avoids_data(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    double (*fns[3])(double) = {rising_right, falling, hump};
    for (int k = 0; k < 3; k++) {
        fr_chart *c = chart_with(fns[k], FR_LEGEND_AUTO);
        fr_drawlist *dl = test_emit(c, fs);
        fr_rect_px box = legend_box(dl);
        assert_true(box.x1 - box.x0 > 100 && box.y1 - box.y0 > 30);
        assert_float_equal(data_under(dl, box), 0, 1e-6);
        /* Data going up on the right puts the legend top left; a falling diagonal leaves
         * the top right free. */
        if (k == 0)
            assert_true(box.x0 < 400 && box.y0 < 200);
        if (k == 1)
            assert_true(box.x0 > 1000 && box.y0 < 200);
        fr_drawlist_destroy(dl);
        fr_chart_destroy(c);
    }
    fr_fontset_destroy(fs);
}

static void named_corners(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_chart *c = chart_with(falling, FR_LEGEND_BOTTOM_LEFT);
    fr_drawlist *dl = test_emit(c, fs);
    fr_rect_px box = legend_box(dl);
    assert_true(box.x0 < 400 && box.y1 > 700);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    /* No legend at all. */
    c = chart_with(falling, FR_LEGEND_NONE);
    dl = test_emit(c, fs);
    assert_false(test_has_text(dl, "first curve"));
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* Entries are the labelled series, in order, each with its label text and a swatch in the
 * series' style (dash pattern, marker). */
static void entries_and_swatches(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_chart *c = chart_with(falling, FR_LEGEND_TOP_RIGHT);
    fr_drawlist *dl = test_emit(c, fs);
    fr_rect_px box = legend_box(dl);
    float y_first = -1, y_second = -1;
    size_t dashed_swatch = 0, solid_swatch = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind == FR_DRAW_TEXT && strcmp(cmd.text, "first curve") == 0)
            y_first = cmd.xy_px[1];
        if (cmd.kind == FR_DRAW_TEXT && strcmp(cmd.text, "second curve") == 0)
            y_second = cmd.xy_px[1];
        if (cmd.kind == FR_DRAW_STROKE && cmd.n_points == 2 && cmd.xy_px[0] > box.x0 &&
            cmd.xy_px[2] < box.x1 && cmd.xy_px[1] > box.y0 && cmd.xy_px[1] < box.y1)
            *(cmd.stroke.n_dash ? &dashed_swatch : &solid_swatch) += 1;
    }
    assert_true(y_first > box.y0 && y_first < y_second && y_second < box.y1);
    assert_int_equal(dashed_swatch, 1);
    assert_int_equal(solid_swatch, 1);
    assert_int_equal(test_text_overlaps(fs, dl, 0.5f), 0);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* Many entries in a wide, short plot: columns (and a smaller font if needed) keep the box
 * inside the plot, with no overlapping text. */
static void many_entries_fit(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_error err = {0};
    fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = 1600, .height_lpx = 500}, &err);
    fr_panel *p = fr_chart_add_panel(c, NULL);
    double x[2] = {0, 1};
    for (int k = 0; k < 12; k++) {
        char label[32];
        snprintf(label, sizeof label, "series %d", k + 1);
        double y[2] = {k, k + 0.5};
        fr_panel_add_line(p, label, x, y, 2, NULL);
    }
    fr_drawlist *dl = test_emit(c, fs);
    fr_rect_px box = legend_box(dl);
    /* Twelve lines across the whole plot leave no clear place inside it: the legend moves to
     * a strip above the plot, within the plot's width. */
    fr_draw_cmd any = {0};
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        any = fr_drawlist_get(dl, i);
        if (any.clipped)
            break;
    }
    assert_true(box.x0 >= any.clip.x0 && box.x1 <= any.clip.x1);
    assert_true(box.y0 >= 0 && box.y1 <= any.clip.y0);
    /* More than one column: entries 1 and 12 are side by side, not stacked. */
    float x1 = 0, x12 = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind == FR_DRAW_TEXT && strcmp(cmd.text, "series 1") == 0)
            x1 = cmd.xy_px[0];
        if (cmd.kind == FR_DRAW_TEXT && strcmp(cmd.text, "series 12") == 0)
            x12 = cmd.xy_px[0];
    }
    assert_true(x12 > x1 + 50);
    assert_int_equal(test_text_overlaps(fs, dl, 0.5f), 0);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(auto_avoids_data),
        cmocka_unit_test(named_corners),
        cmocka_unit_test(entries_and_swatches),
        cmocka_unit_test(many_entries_fit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
