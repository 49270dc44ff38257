/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bad and awkward data: empty and all-NaN series, non-positive values on log axes,
 * sticky errors, bad specs. Never a crash; clear messages; warnings the caller can read. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart_test_util.h"

static void empty_series_is_an_error(void **state)
{
    (void)state;
    fr_error err = {0};
    fr_chart *c = fr_chart_create(NULL, &err);
    fr_panel *p = fr_chart_add_panel(c, NULL);
    double x[1] = {1}, y[1] = {1};
    assert_int_equal(fr_panel_add_line(p, "nothing", x, y, 0, NULL), FR_ERR_INPUT);
    /* Sticky: later calls report the first error and change nothing. */
    assert_int_equal(fr_panel_add_line(p, "ok", x, y, 1, NULL), FR_ERR_INPUT);
    assert_int_equal(fr_chart_status(c, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "panel 1: series 'nothing' is empty"));
    fr_fontset *fs = test_fonts();
    fr_drawlist *dl = (fr_drawlist *)1;
    fr_error e2 = {0};
    assert_int_equal(fr_chart_emit(c, fs, &dl, &e2), FR_ERR_INPUT);
    assert_null(dl);
    assert_string_equal(e2.message, err.message);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

static void all_nan_series(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_error err = {0};
    double x[3] = {0, 1, 2}, good[3] = {1, 2, 3}, bad[3] = {NAN, NAN, INFINITY};
    /* Next to a good series: skipped with a warning, not in the legend. */
    fr_chart *c = fr_chart_create(NULL, &err);
    fr_panel *p = fr_chart_add_panel(c, NULL);
    fr_panel_add_line(p, "good", x, good, 3, NULL);
    assert_int_equal(fr_panel_add_line(p, "broken", x, bad, 3, NULL), FR_OK);
    assert_int_equal(fr_chart_warning_count(c), 1);
    assert_non_null(strstr(fr_chart_warning_at(c, 0), "'broken' has no drawable point"));
    assert_null(fr_chart_warning_at(c, 1));
    fr_drawlist *dl = test_emit(c, fs);
    assert_true(test_has_text(dl, "good"));
    assert_false(test_has_text(dl, "broken"));
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    /* Alone: emitting is an error with a clear message. */
    c = fr_chart_create(NULL, &err);
    p = fr_chart_add_panel(c, NULL);
    fr_panel_add_line(p, "broken", x, bad, 3, NULL);
    dl = NULL;
    assert_int_equal(fr_chart_emit(c, fs, &dl, &err), FR_ERR_INPUT);
    assert_null(dl);
    assert_non_null(strstr(err.message, "panel 1: nothing to draw"));
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

static void log_axis_non_positive(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_error err = {0};
    fr_chart *c = fr_chart_create(NULL, &err);
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){.y = {.scale = FR_SCALE_LOG10}});
    double x[6] = {0, 1, 2, 3, 4, 5}, y[6] = {1, 10, 0, -5, 100, 1000};
    fr_rgba col = {9, 99, 199, 255};
    assert_int_equal(fr_panel_add_line(p, "decay", x, y, 6, &(fr_series_style){.color = col}),
                     FR_OK);
    double neg[2] = {-1, 0};
    assert_int_equal(fr_panel_add_line(p, "negative", x, neg, 2, NULL), FR_OK);
    assert_int_equal(fr_chart_warning_count(c), 3);
    assert_non_null(strstr(fr_chart_warning_at(c, 0), "'decay': 2 points with non-positive"));
    assert_non_null(strstr(fr_chart_warning_at(c, 2), "'negative' has no drawable point"));
    fr_drawlist *dl = test_emit(c, fs);
    /* The dropped points break the line: 1-10 and 100-1000. */
    size_t strokes = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind != FR_DRAW_STROKE || !cmd.clipped || memcmp(&cmd.stroke.color, &col, 4) ||
            cmd.n_points == 2) /* the legend swatch */
            continue;
        strokes++;
        size_t nan = 0;
        for (size_t k = 0; k < cmd.n_points; k++)
            nan += isnan(cmd.xy_px[2 * k]);
        assert_int_equal(nan, 1);
        assert_int_equal(cmd.n_points, 5);
    }
    assert_int_equal(strokes, 1);
    /* Decade labels from the auto range 1..1000. */
    assert_true(test_has_text(dl, "1"));
    assert_true(test_has_text(dl, "1000"));
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    /* Only non-positive data on a log axis: a clear error. */
    c = fr_chart_create(NULL, &err);
    p = fr_chart_add_panel(c, &(fr_panel_spec){.x = {.scale = FR_SCALE_LOG10}});
    fr_panel_add_line(p, "bad", neg, x, 2, NULL);
    dl = NULL;
    assert_int_equal(fr_chart_emit(c, fs, &dl, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "not positive on a log axis"));
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* The chart alone makes pixels of a logical size: round(lpx x scale), one scale range, one
 * side limit; a chart's image is that size. */
static void image_size_from_logical(void **state)
{
    (void)state;
    fr_error err = {0};
    int w = 0, h = 0;
    assert_int_equal(fr_chart_image_size(801, 499, 1.5, &w, &h, &err), FR_OK);
    assert_int_equal(w, 1202); /* 1201.5 rounds up */
    assert_int_equal(h, 749);  /* 748.5 */
    assert_int_equal(fr_chart_image_size(1600, 1000, 0, &w, &h, &err), FR_OK);
    assert_int_equal(w, 1600); /* scale 0 = 1 */
    assert_int_equal(fr_chart_image_size(100, 100, FR_CHART_SCALE_MIN, &w, &h, &err), FR_OK);
    assert_int_equal(w, 25);
    assert_int_equal(fr_chart_image_size(100, 100, FR_CHART_SCALE_MIN * 0.99, NULL, NULL, &err),
                     FR_ERR_INPUT);
    assert_int_equal(fr_chart_image_size(100, 100, FR_CHART_SCALE_MAX * 1.01, NULL, NULL, &err),
                     FR_ERR_INPUT);
    assert_int_equal(fr_chart_image_size(8192, 100, 2, NULL, NULL, &err), FR_OK);
    fr_error_clear(&err);
    assert_int_equal(fr_chart_image_size(8193, 100, 2, NULL, NULL, &err), FR_ERR_LIMIT);
    assert_non_null(strstr(err.message, "exceeds"));
    fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = 801, .height_lpx = 499,
                                                     .scale = 1.5},
                                  &err);
    assert_non_null(c);
    assert_int_equal(fr_chart_width_px(c), 1202);
    assert_int_equal(fr_chart_height_px(c), 749);
    fr_chart_destroy(c);
    fr_error_clear(&err);
    assert_null(fr_chart_create(&(fr_chart_config){.scale = 16}, &err)); /* was accepted */
    assert_int_equal(err.status, FR_ERR_INPUT);
}

static void bad_specs(void **state)
{
    (void)state;
    fr_error err = {0};
    assert_null(fr_chart_create(&(fr_chart_config){.width_lpx = 20000}, &err));
    assert_int_equal(err.status, FR_ERR_LIMIT);
    fr_error_clear(&err);
    assert_null(fr_chart_create(&(fr_chart_config){.scale = -1}, &err));
    assert_int_equal(err.status, FR_ERR_INPUT);
    fr_error_clear(&err);
    fr_chart *c = fr_chart_create(NULL, &err);
    assert_null(fr_chart_add_panel(c, &(fr_panel_spec){.x = {.scale = FR_SCALE_LOG10, .min = -1,
                                                             .max = 10}}));
    assert_int_equal(fr_chart_status(c, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "log axis needs a range above 0"));
    /* NULL panels are harmless. */
    assert_int_equal(fr_panel_add_hline(NULL, 1, "x", NULL), FR_ERR_USAGE);
    fr_chart_destroy(c);
    fr_chart_destroy(NULL);
    c = fr_chart_create(NULL, &err);
    fr_panel *p = fr_chart_add_panel(c, NULL);
    double x[2] = {0, 1};
    assert_int_equal(fr_panel_add_polygon(p, x, x, 2, NULL), FR_ERR_INPUT);
    fr_chart_destroy(c);
    c = fr_chart_create(NULL, &err);
    p = fr_chart_add_panel(c, &(fr_panel_spec){.y = {.scale = FR_SCALE_LOG10}});
    assert_int_equal(fr_panel_add_circle(p, 0, 1, 1, NULL), FR_ERR_INPUT);
    fr_chart_destroy(c);
    /* Too small for its text: a clear error, not garbage. */
    fr_fontset *fs = test_fonts();
    c = fr_chart_create(&(fr_chart_config){.width_lpx = 60, .height_lpx = 40, .title = "T"}, &err);
    p = fr_chart_add_panel(c, &(fr_panel_spec){.x = {.label = "x"}, .y = {.label = "y"}});
    fr_panel_add_line(p, "a", x, x, 2, NULL);
    fr_drawlist *dl = NULL;
    fr_error e = {0};
    assert_int_equal(fr_chart_emit(c, fs, &dl, &e), FR_ERR_LIMIT);
    assert_non_null(strstr(e.message, "too small"));
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* Auto ranges from awkward data: one point, constant values, tiny and huge magnitudes, on
 * linear and log axes. Every case lays out with labels that neither overlap nor leave the
 * image, and with finite coordinates only. */
static void awkward_ranges(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    const double cases[][3] = {
        {5, 5, 5}, {0, 0, 0}, {1e-300, 1e-300, 1e-300}, {-1e300, 0, 1e300},
        {1, 1 + 1e-12, 1 + 2e-12}, {-3e-7, 1e-7, 2.5e-7}, {1e6, 3e6, 2e6}, {123456789, 123456790, 1},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        for (int log = 0; log < 2; log++) {
            for (size_t n = 1; n <= 3; n += 2) {
                fr_error err = {0};
                fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = 640,
                                                                 .height_lpx = 400,
                                                                 .title = "awkward"},
                                              &err);
                fr_panel *p = fr_chart_add_panel(
                    c, &(fr_panel_spec){.x = {.label = "x", .scale = log ? FR_SCALE_LOG10 : 0},
                                        .y = {.label = "y", .scale = log ? FR_SCALE_LOG10 : 0}});
                double x[3] = {1, 2, 3};
                fr_panel_add_line(p, "data", x, cases[k], n, NULL);
                if (log && cases[k][0] <= 0 && (n == 1 || cases[k][2] <= 0)) {
                    fr_drawlist *dl = NULL;
                    assert_int_equal(fr_chart_emit(c, fs, &dl, &err), FR_ERR_INPUT);
                    fr_chart_destroy(c);
                    continue;
                }
                fr_drawlist *dl = test_emit(c, fs);
                assert_int_equal(test_text_overlaps(fs, dl, 0.5f), 0);
                for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
                    fr_draw_cmd cmd = fr_drawlist_get(dl, i);
                    for (size_t q = 0; q < cmd.n_points; q++)
                        assert_false(isinf(cmd.xy_px[2 * q]) || isinf(cmd.xy_px[2 * q + 1]));
                    if (cmd.kind == FR_DRAW_TEXT) {
                        fr_rect_px r = test_text_box(fs, &cmd);
                        if (!(r.x0 >= -0.5f && r.x1 <= 640.5f && r.y0 >= -0.5f && r.y1 <= 400.5f))
                            fail_msg("case %zu log %d n %zu: text \"%s\" leaves the image", k,
                                     log, n, cmd.text);
                    }
                }
                fr_drawlist_destroy(dl);
                fr_chart_destroy(c);
            }
        }
    }
    fr_fontset_destroy(fs);
}

/* A very long title shrinks (to a limit) and stays centred inside the image. */
static void long_title_fits(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_error err = {0};
    const char *title = "A rather long figure title that would not fit on one small chart";
    fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = 900, .height_lpx = 500,
                                                     .title = title},
                                  &err);
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){.title = "and a long panel title too"});
    double x[2] = {0, 1};
    fr_panel_add_line(p, NULL, x, x, 2, NULL);
    fr_drawlist *dl = test_emit(c, fs);
    bool found = false;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind != FR_DRAW_TEXT || strcmp(cmd.text, title) != 0)
            continue;
        found = true;
        fr_rect_px r = test_text_box(fs, &cmd);
        assert_true(r.x0 >= 0 && r.x1 <= 900);
        assert_true(cmd.text_style.size_px < 28);
    }
    assert_true(found);
    assert_int_equal(test_text_overlaps(fs, dl, 0.5f), 0);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* The same chart twice gives the same display list. */
static void deterministic(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_error err = {0};
    char *dumps[2];
    size_t sizes[2];
    for (int k = 0; k < 2; k++) {
        fr_chart *c = fr_chart_create(&(fr_chart_config){.title = "same"}, &err);
        fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){.y2 = {.label = "r"}});
        double x[4] = {0, 1, 2, 3}, y[4] = {3, 1, 2, 0};
        fr_panel_add_line(p, "a", x, y, 4, NULL);
        fr_panel_add_line(p, "b", x, x, 4, &(fr_series_style){.on_y2 = true});
        fr_drawlist *dl = test_emit(c, fs);
        FILE *f = open_memstream(&dumps[k], &sizes[k]);
        test_dump(dl, f);
        fclose(f);
        fr_drawlist_destroy(dl);
        fr_chart_destroy(c);
    }
    assert_int_equal(sizes[0], sizes[1]);
    assert_memory_equal(dumps[0], dumps[1], sizes[0]);
    free(dumps[0]);
    free(dumps[1]);
    fr_fontset_destroy(fs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(empty_series_is_an_error), cmocka_unit_test(all_nan_series),
        cmocka_unit_test(log_axis_non_positive),    cmocka_unit_test(bad_specs),
        cmocka_unit_test(image_size_from_logical),
        cmocka_unit_test(deterministic),            cmocka_unit_test(awkward_ranges),
        cmocka_unit_test(long_title_fits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
