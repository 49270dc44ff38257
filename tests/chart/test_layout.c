/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Layout: no overlapping text at small and large sizes, margins, y2 axis, stacked panels. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chart_test_util.h"

enum { NPTS = 2000 };

/* |zs/zr| of the 2-DOF quarter car (the benchmark's curves). */
static double gain(double f_hz, double zeta)
{
    const double ms = 1.907, mus = 0.336, ks = 117.6, kt = 2266.5;
    double w = 2 * M_PI * f_hz, cs = 2 * zeta * sqrt(ks * ms);
    double complex b = ks + I * w * cs;
    double complex den = (b - w * w * ms) * (kt + b - w * w * mus) - b * b;
    return cabs(kt * b / den);
}

static fr_chart *gain_chart(int w, int h, double scale)
{
    fr_error err = {0};
    fr_chart *c = fr_chart_create(
        &(fr_chart_config){.width_lpx = w, .height_lpx = h, .scale = scale,
                           .title = "Sprung mass transmissibility"},
        &err);
    assert_non_null(c);
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){
               .x = {.label = "Frequency (Hz)", .scale = FR_SCALE_LOG10, .min = 0.1, .max = 25},
               .y = {.label = "Gain |zs/zr|", .min = 0, .max = 3}});
    static double f[NPTS], g[NPTS];
    const double zetas[3] = {0.2, 0.3, 0.4};
    const char *names[3] = {"\u03b6 = 0.2", "\u03b6 = 0.3", "\u03b6 = 0.4"};
    for (int k = 0; k < 3; k++) {
        for (int i = 0; i < NPTS; i++) {
            f[i] = pow(10, log10(0.1) + (log10(25) - log10(0.1)) * i / (NPTS - 1));
            g[i] = gain(f[i], zetas[k]);
        }
        assert_int_equal(fr_panel_add_line(p, names[k], f, g, NPTS, NULL), FR_OK);
    }
    return c;
}

/* Two stacked panels sharing x, a y2 axis, annotations and reference lines. */
static fr_chart *busy_chart(int w, int h, double scale)
{
    fr_error err = {0};
    fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = w, .height_lpx = h,
                                                     .scale = scale, .title = "Step response"},
                                  &err);
    assert_non_null(c);
    fr_panel *a = fr_chart_add_panel(
        c, &(fr_panel_spec){.title = "Body", .height_weight = 2,
                            .x = {.label = "Time (s)"},
                            .y = {.label = "Displacement (mm)"},
                            .y2 = {.label = "Acceleration (m/s\u00b2)"}});
    fr_panel *b = fr_chart_add_panel(
        c, &(fr_panel_spec){.share_x = true, .x = {.label = "Time (s)"},
                            .y = {.label = "Force (kN)", .scale = FR_SCALE_LOG10}});
    double t[200], y1[200], y2[200], y3[200];
    for (int i = 0; i < 200; i++) {
        t[i] = i * 0.01;
        y1[i] = 50 * (1 - exp(-3 * t[i]) * cos(9 * t[i]));
        y2[i] = 12 * exp(-3 * t[i]) * sin(9 * t[i]);
        y3[i] = 0.2 + 30 * exp(-2 * t[i]);
    }
    fr_panel_add_line(a, "body", t, y1, 200, NULL);
    fr_panel_add_line(a, "acceleration", t, y2, 200,
                      &(fr_series_style){.line = FR_LINE_DASHED, .on_y2 = true});
    fr_panel_add_hline(a, 50, "static", &(fr_series_style){.line = FR_LINE_DOTTED});
    fr_panel_add_text(a, &(fr_annotation){.text = "overshoot", .x = 0.6, .y = 70, .arrow = true,
                                          .arrow_x = 0.3, .arrow_y = 65});
    fr_panel_add_line(b, "tyre force", t, y3, 200, &(fr_series_style){.marker = FR_MARKER_SQUARE,
                                                                      .marker_every = 20});
    assert_int_equal(fr_chart_status(c, &err), FR_OK);
    return c;
}

/* w_lpx x h_lpx logical at scale: an image of (w, h) = logical x scale. */
static void check_no_overlap(fr_chart *(*make)(int, int, double), int w_lpx, int h_lpx,
                             double scale)
{
    fr_fontset *fs = test_fonts();
    fr_chart *c = make(w_lpx, h_lpx, scale);
    fr_drawlist *dl = test_emit(c, fs);
    int w = (int)(w_lpx * scale + 0.5), h = (int)(h_lpx * scale + 0.5);
    assert_int_equal(fr_drawlist_width(dl), w);
    size_t texts = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind != FR_DRAW_TEXT)
            continue;
        texts++;
        /* Every text lies inside the image. */
        fr_rect_px r = test_text_box(fs, &cmd);
        assert_true(r.x0 >= -0.5f && r.y0 >= -0.5f);
        assert_true(r.x1 <= w + 0.5f && r.y1 <= h + 0.5f);
    }
    assert_true(texts >= 8);
    assert_int_equal(test_text_overlaps(fs, dl, 0.5f), 0);
    const char *dump = getenv("FLATRIDE_CHART_DUMP");
    if (dump) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s_%dx%d.txt", dump, make == gain_chart ? "gain" : "busy",
                 w, h);
        FILE *f = fopen(path, "w");
        if (f) {
            test_dump(dl, f);
            fclose(f);
        }
    }
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

static void gain_400x300(void **state)
{
    (void)state;
    check_no_overlap(gain_chart, 400, 300, 1);
}

static void gain_1600x1000(void **state)
{
    (void)state;
    check_no_overlap(gain_chart, 1600, 1000, 1);
}

static void gain_3200x2000(void **state)
{
    (void)state;
    check_no_overlap(gain_chart, 3200, 2000, 1);
    check_no_overlap(gain_chart, 1600, 1000, 2);
}

static void busy_400x300(void **state)
{
    (void)state;
    check_no_overlap(busy_chart, 400, 300, 1);
}

static void busy_3200x2000(void **state)
{
    (void)state;
    check_no_overlap(busy_chart, 1600, 1000, 2);
    check_no_overlap(busy_chart, 1600, 1000, 1);
}

/* The standard chart's labels: decades on the log x axis, 0.5 steps on y. */
static void gain_labels(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_chart *c = gain_chart(1600, 1000, 1);
    fr_drawlist *dl = test_emit(c, fs);
    const char *want[] = {"0.1", "1", "10", "0.0", "0.5", "1.5", "2.5", "3.0", "Frequency (Hz)",
                          "Gain |zs/zr|", "Sprung mass transmissibility", "\u03b6 = 0.3"};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
        assert_true(test_has_text(dl, want[i]));
    assert_false(test_has_text(dl, "100")); /* range ends at 25 */
    assert_false(test_has_text(dl, "0.2")); /* 2.4 decades: decade labels only */
    /* The y label is rotated; the others are not. */
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind == FR_DRAW_TEXT)
            assert_int_equal(cmd.text_style.rotation_deg,
                             strcmp(cmd.text, "Gain |zs/zr|") == 0 ? 90 : 0);
    }
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* Fonts follow the scale: the title at scale 2 is twice as large as at scale 1. */
static void scale_doubles_text(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    float size[2] = {0, 0};
    for (int s = 1; s <= 2; s++) {
        fr_chart *c = gain_chart(1600, 1000, s);
        fr_drawlist *dl = test_emit(c, fs);
        for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
            fr_draw_cmd cmd = fr_drawlist_get(dl, i);
            if (cmd.kind == FR_DRAW_TEXT && strcmp(cmd.text, "Sprung mass transmissibility") == 0)
                size[s - 1] = cmd.text_style.size_px;
        }
        fr_drawlist_destroy(dl);
        fr_chart_destroy(c);
    }
    assert_true(size[0] >= 24 && size[0] <= 34);
    assert_float_equal(size[1], 2 * size[0], 1e-3);
    fr_fontset_destroy(fs);
}

/* The secondary axis: its tick labels are right of the plot, its label is rotated on the
 * right edge, and the primary labels stay on the left. */
static void secondary_axis(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_error err = {0};
    fr_chart *c = fr_chart_create(NULL, &err);
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){.y = {.label = "left"},
                                                         .y2 = {.label = "right"}});
    double x[3] = {0, 1, 2}, y[3] = {0, 1, 2}, y2[3] = {1000, 3000, 2000};
    fr_panel_add_line(p, "a", x, y, 3, NULL);
    fr_panel_add_line(p, "b", x, y2, 3, &(fr_series_style){.on_y2 = true});
    fr_drawlist *dl = test_emit(c, fs);
    float left_x = -1, right_x = -1, t3000 = -1, t2 = -1;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind != FR_DRAW_TEXT)
            continue;
        if (strcmp(cmd.text, "left") == 0)
            left_x = cmd.xy_px[0];
        if (strcmp(cmd.text, "right") == 0) {
            right_x = cmd.xy_px[0];
            assert_int_equal(cmd.text_style.rotation_deg, 90);
        }
        if (strcmp(cmd.text, "3000") == 0)
            t3000 = cmd.xy_px[0];
        if (strcmp(cmd.text, "2.0") == 0)
            t2 = cmd.xy_px[0];
    }
    assert_true(left_x >= 0 && left_x < 100);
    assert_true(right_x > 1500);
    assert_true(t3000 > 1300);
    assert_true(t2 > 0 && t2 < 300);
    assert_int_equal(test_text_overlaps(fs, dl, 0.5f), 0);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* Panels sharing x: the same ticks, tick labels and x label only on the lowest panel, plot
 * areas aligned; the lower panel follows its relative height. */
static void shared_x_panels(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_chart *c = busy_chart(1600, 1000, 1);
    fr_drawlist *dl = test_emit(c, fs);
    size_t n_label = 0, n_tick = 0;
    float spine_x[2] = {-1, -1}, spine_top[2] = {0, 0}, spine_bottom[2] = {0, 0};
    int spines = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind == FR_DRAW_TEXT && strcmp(cmd.text, "Time (s)") == 0)
            n_label++;
        if (cmd.kind == FR_DRAW_TEXT && strcmp(cmd.text, "1.0") == 0 &&
            cmd.text_style.anchor == (FR_ANCHOR_CENTER | FR_ANCHOR_TOP))
            n_tick++;
        /* y axis lines: snapped vertical 2-point strokes in the axis colour. */
        if (cmd.kind == FR_DRAW_STROKE && cmd.stroke.snap && cmd.n_points == 2 &&
            cmd.xy_px[0] == cmd.xy_px[2] && cmd.xy_px[0] < 400 && spines < 2 &&
            cmd.xy_px[3] - cmd.xy_px[1] > 100) {
            spine_x[spines] = cmd.xy_px[0];
            spine_top[spines] = cmd.xy_px[1];
            spine_bottom[spines] = cmd.xy_px[3];
            spines++;
        }
    }
    assert_int_equal(n_label, 1);
    assert_int_equal(n_tick, 1);
    assert_int_equal(spines, 2);
    assert_float_equal(spine_x[0], spine_x[1], 1e-3);
    assert_true(spine_bottom[0] < spine_top[1]);
    /* Heights 2 : 1. */
    float h0 = spine_bottom[0] - spine_top[0], h1 = spine_bottom[1] - spine_top[1];
    assert_float_equal(h0 / h1, 2.0, 0.02);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* Line widths follow the scale as fonts do. */
static void scale_doubles_lines(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    float w[2] = {0, 0};
    for (int s = 1; s <= 2; s++) {
        fr_chart *c = gain_chart(1600, 1000, s);
        fr_drawlist *dl = test_emit(c, fs);
        for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
            fr_draw_cmd cmd = fr_drawlist_get(dl, i);
            if (cmd.kind == FR_DRAW_STROKE && cmd.clipped && cmd.n_points > 100) {
                w[s - 1] = cmd.stroke.width_px;
                break;
            }
        }
        fr_drawlist_destroy(dl);
        fr_chart_destroy(c);
    }
    assert_true(w[0] >= 2 && w[0] <= 4);
    assert_float_equal(w[1], 2 * w[0], 1e-4);
    fr_fontset_destroy(fs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(gain_400x300),   cmocka_unit_test(gain_1600x1000),
        cmocka_unit_test(gain_3200x2000), cmocka_unit_test(busy_400x300),
        cmocka_unit_test(busy_3200x2000), cmocka_unit_test(gain_labels),
        cmocka_unit_test(scale_doubles_text), cmocka_unit_test(secondary_axis),
        cmocka_unit_test(shared_x_panels),    cmocka_unit_test(scale_doubles_lines),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
