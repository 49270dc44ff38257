/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Clipping in double precision, huge values, NaN/inf breaking lines. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "chart/geom.h"
#include "chart_test_util.h"

static void segment_clip(void **state)
{
    (void)state;
    clip_rect r = {0, 0, 10, 10};
    double x0 = -5, y0 = 5, x1 = 15, y1 = 5, t0, t1;
    assert_true(clip_segment(&r, &x0, &y0, &x1, &y1, &t0, &t1));
    assert_float_equal(x0, 0, 1e-12);
    assert_float_equal(x1, 10, 1e-12);
    assert_float_equal(t0, 0.25, 1e-12);
    assert_float_equal(t1, 0.75, 1e-12);
    x0 = -5, y0 = -5, x1 = -1, y1 = 20;
    assert_false(clip_segment(&r, &x0, &y0, &x1, &y1, &t0, &t1));
    /* A segment to a point 1e300 away keeps its direction inside the rect. */
    x0 = 5, y0 = 5, x1 = 5 + 1e300, y1 = 5 + 1e300;
    assert_true(clip_segment(&r, &x0, &y0, &x1, &y1, &t0, &t1));
    assert_float_equal(x1, 10, 1e-9);
    assert_float_equal(y1, 10, 1e-9);
}

static void polyline_breaks(void **state)
{
    (void)state;
    clip_rect r = {0, 0, 10, 10};
    double x[6] = {1, 2, 3, NAN, 5, 6}, y[6] = {1, 2, 3, 4, 5, 6};
    fbuf b = {0};
    clip_polyline(&r, x, y, 6, &b);
    /* 1,2,3 | 5,6 */
    assert_int_equal(b.n, 6);
    assert_true(isnan(b.v[6]));
    assert_float_equal(b.v[8], 5, 1e-6);
    /* Leaving and re-entering the rect breaks the line too. */
    fbuf_clear(&b);
    double xa[3] = {5, 20, 5}, ya[3] = {5, 5, 6};
    clip_polyline(&r, xa, ya, 3, &b);
    assert_int_equal(b.n, 5); /* (5,5)-(10,5) NaN (10,..)-(5,6) */
    assert_true(isnan(b.v[4]));
    for (size_t i = 0; i < b.n; i++)
        if (!isnan(b.v[2 * i]))
            assert_true(b.v[2 * i] >= 0 && b.v[2 * i] <= 10);
    fbuf_free(&b);
}

static void polygon_clip(void **state)
{
    (void)state;
    clip_rect r = {0, 0, 10, 10};
    double x[4] = {-10, 20, 20, -10}, y[4] = {5, 5, 1e300, 1e300};
    fbuf b = {0};
    clip_polygon(&r, x, y, 4, &b);
    assert_int_equal(b.n, 4);
    for (size_t i = 0; i < b.n; i++) {
        assert_true(b.v[2 * i] >= 0 && b.v[2 * i] <= 10);
        assert_true(b.v[2 * i + 1] >= 5 && b.v[2 * i + 1] <= 10);
    }
    double ox[3] = {20, 30, 25}, oy[3] = {0, 0, 5};
    clip_polygon(&r, ox, oy, 3, &b);
    assert_int_equal(b.n, 0);
    fbuf_free(&b);
}

/* Every coordinate of every clipped command lies within its clip rect, give or take the
 * stroke width; nothing anywhere is infinite. */
static void assert_inside_clip(const fr_drawlist *dl)
{
    size_t checked = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT)
            continue;
        /* A line width for strokes (cut ends stay under the clip edge), a marker size for
         * fills (markers at the edge are drawn whole and clipped by the renderer). */
        float slack = c.kind == FR_DRAW_STROKE ? c.stroke.width_px + 1.5f : 14;
        for (size_t k = 0; k < c.n_points; k++) {
            float x = c.xy_px[2 * k], y = c.xy_px[2 * k + 1];
            assert_false(isinf(x) || isinf(y));
            if (isnan(x) || isnan(y))
                continue;
            assert_true(fabsf(x) < 1e5f && fabsf(y) < 1e5f);
            if (!c.clipped)
                continue;
            checked++;
            if (!(x >= c.clip.x0 - slack && x <= c.clip.x1 + slack && y >= c.clip.y0 - slack &&
                  y <= c.clip.y1 + slack))
                fail_msg("command %zu (kind %d) point (%g, %g) outside clip [%g %g %g %g]", i, (int)c.kind, x, y,
                         c.clip.x0, c.clip.y0, c.clip.x1, c.clip.y1);
        }
    }
    assert_true(checked > 0);
}

static void huge_values_clipped(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_error err = {0};
    for (int log = 0; log < 2; log++) {
        fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = 800, .height_lpx = 500}, &err);
        fr_panel *p = fr_chart_add_panel(
            c, &(fr_panel_spec){.x = {.min = 1, .max = 10, .scale = log ? FR_SCALE_LOG10 : 0},
                                .y = {.min = 1, .max = 2, .scale = log ? FR_SCALE_LOG10 : 0}});
        double x[8] = {1, 2, 3, 4, 5, 6, 7, 8};
        double y[8] = {1.5, 1e300, -1e300, 1.7e308, 1.5, 1e-300, 2.5e307, 1.2};
        fr_panel_add_line(p, "huge", x, y, 8, &(fr_series_style){.marker = FR_MARKER_CIRCLE});
        double fx[2] = {-1e300, 1e300}, fy[2] = {1.5, 1.6};
        fr_panel_add_line(p, "wide", fx, fy, 2, NULL);
        double bx[3] = {1, 5, 9}, blo[3] = {-1e300, 1.2, 1.2}, bhi[3] = {1e300, 1.8, 1e308};
        fr_panel_add_band(p, "band", bx, log ? fy : blo, bhi, log ? 2 : 3, NULL);
        fr_panel_add_hband(p, 1.2, 1e300, "zone", NULL);
        fr_panel_add_hline(p, 1e200, "far", NULL);
        fr_panel_add_text(p, &(fr_annotation){.text = "far away", .x = 5, .y = 1.5, .arrow = true,
                                              .arrow_x = 1e300, .arrow_y = 1e300});
        double px[3] = {2, 1e299, 3}, py[3] = {1.1, 1.9, 1e299};
        if (!log)
            fr_panel_add_polygon(p, px, py, 3, &(fr_shape_style){.fill = {10, 20, 30, 255}});
        assert_int_equal(fr_chart_status(c, &err), FR_OK);
        fr_drawlist *dl = test_emit(c, fs);
        assert_inside_clip(dl);
        fr_drawlist_destroy(dl);
        fr_chart_destroy(c);
    }
    fr_fontset_destroy(fs);
}

/* The series' stroke: the first clipped stroke with the given colour. */
static fr_draw_cmd series_stroke(const fr_drawlist *dl, fr_rgba color)
{
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_STROKE && c.clipped && memcmp(&c.stroke.color, &color, 4) == 0)
            return c;
    }
    fail_msg("no stroke with that colour");
    return (fr_draw_cmd){0};
}

static size_t pieces(const fr_draw_cmd *c)
{
    size_t n = 0;
    bool in = false;
    for (size_t k = 0; k < c->n_points; k++) {
        bool nan = isnan(c->xy_px[2 * k]);
        if (!nan && !in)
            n++;
        in = !nan;
    }
    return n;
}

static void nan_and_inf_break_lines(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_error err = {0};
    fr_chart *c = fr_chart_create(NULL, &err);
    fr_panel *p = fr_chart_add_panel(c, NULL);
    double x[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    double y[9] = {0, 1, 2, NAN, 4, 5, INFINITY, 7, 8};
    fr_rgba red = {200, 0, 0, 255};
    fr_panel_add_line(p, "gappy", x, y, 9, &(fr_series_style){.color = red});
    assert_int_equal(fr_chart_warning_count(c), 0);
    fr_drawlist *dl = test_emit(c, fs);
    fr_draw_cmd s = series_stroke(dl, red);
    assert_int_equal(pieces(&s), 3); /* 0-2, 4-5, 7-8 */
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

static void drawing_mode_equal_aspect(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_error err = {0};
    fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = 1200, .height_lpx = 500}, &err);
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){.drawing = true, .x = {.hidden = true},
                                                         .y = {.hidden = true}});
    fr_rgba fill = {1, 2, 3, 255};
    fr_panel_add_circle(p, 0, 0, 1, &(fr_shape_style){.fill = fill});
    fr_panel_add_circle(p, 5, 0, 0.5, NULL);
    assert_int_equal(fr_chart_status(c, &err), FR_OK);
    fr_drawlist *dl = test_emit(c, fs);
    bool found = false;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind != FR_DRAW_FILL || memcmp(&cmd.fill, &fill, 4) != 0)
            continue;
        float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
        for (size_t k = 0; k < cmd.n_points; k++) {
            x0 = fminf(x0, cmd.xy_px[2 * k]);
            x1 = fmaxf(x1, cmd.xy_px[2 * k]);
            y0 = fminf(y0, cmd.xy_px[2 * k + 1]);
            y1 = fmaxf(y1, cmd.xy_px[2 * k + 1]);
        }
        assert_true(x1 - x0 > 50);
        assert_float_equal(x1 - x0, y1 - y0, 0.5); /* round, not an ellipse */
        found = true;
    }
    assert_true(found);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(segment_clip),          cmocka_unit_test(polyline_breaks),
        cmocka_unit_test(polygon_clip),          cmocka_unit_test(huge_values_clipped),
        cmocka_unit_test(nan_and_inf_break_lines), cmocka_unit_test(drawing_mode_equal_aspect),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
