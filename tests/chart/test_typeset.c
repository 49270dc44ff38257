/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A chart set for print (fr_chart_set_typeset): a one-column figure (3.5 x 2.5 in at 300 dpi)
 * keeps enough ticks on a short axis, its text at the size asked, titles left out on request
 * and the legend where it is asked to be. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "chart_test_util.h"

enum { COLUMN_W_LPX = 336, COLUMN_H_LPX = 240 }; /* 3.5 x 2.5 in at 96 lpx per inch */
#define DPI_300_SCALE (300.0 / 96.0)
#define FONT_8PT_LPX (8.0f * 96.0f / 72.0f)

static fr_fontset *fonts;

static int setup(void **state)
{
    (void)state;
    fonts = test_fonts();
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    fr_fontset_destroy(fonts);
    return 0;
}

/* A gain-like figure: a taller panel over a shorter one, three curves with a legend. */
static fr_chart *column_chart(const fr_chart_typeset *ts)
{
    fr_error err = {0};
    fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = COLUMN_W_LPX,
                                                     .height_lpx = COLUMN_H_LPX,
                                                     .scale = DPI_300_SCALE,
                                                     .title = "Figure title"},
                                  &err);
    assert_non_null(c);
    fr_panel *top = fr_chart_add_panel(c, &(fr_panel_spec){
        .height_weight = 2, .x = {.label = "Frequency (Hz)", .min = 100, .max = 200},
        .y = {.label = "Gain (-)"}});
    fr_panel *bottom = fr_chart_add_panel(c, &(fr_panel_spec){
        .x = {.label = "Frequency (Hz)", .min = 100, .max = 200}, .y = {.label = "Phase"}});
    double x[50], y[3][50];
    for (int i = 0; i < 50; i++) {
        x[i] = 100 + 2 * i;
        y[0][i] = 1 + 1.2 * exp(-pow((x[i] - 150) / 10, 2));
        y[1][i] = 0.1 + 0.9 * exp(-pow((x[i] - 185) / 8, 2));
        y[2][i] = 0.05 + 1.8 * (x[i] > 150);
    }
    const char *names[3] = {"road gain", "axle gain", "body gain"};
    for (int k = 0; k < 3; k++) {
        assert_int_equal(fr_panel_add_line(top, names[k], x, y[k], 50, NULL), FR_OK);
        assert_int_equal(fr_panel_add_line(bottom, NULL, x, y[k], 50, NULL), FR_OK);
    }
    fr_chart_set_typeset(c, ts);
    return c;
}

/* The labelled y ticks of the top panel: numbers above its x axis's label. */
static int gain_tick_labels(const fr_drawlist *dl)
{
    float axis_label_y = INFINITY;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && strcmp(c.text, "Frequency (Hz)") == 0)
            axis_label_y = fminf(axis_label_y, c.xy_px[1]);
    }
    int n = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && (c.text_style.anchor & FR_ANCHOR_RIGHT) &&
            c.xy_px[1] < axis_label_y && strspn(c.text, "0123456789.") == strlen(c.text))
            n++;
    }
    return n;
}

static float text_size_px(const fr_drawlist *dl, const char *s, float *y_px)
{
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && strcmp(c.text, s) == 0) {
            if (y_px)
                *y_px = c.xy_px[1];
            return c.text_style.size_px;
        }
    }
    fail_msg("no text '%s'", s);
    return 0;
}

static void one_column_keeps_ticks(void **state)
{
    (void)state;
    fr_chart_typeset ts = {.font_lpx = FONT_8PT_LPX};
    fr_chart *c = column_chart(&ts);
    fr_drawlist *dl = test_emit(c, fonts);
    /* 0, 1, 2 at least on an axis 0.6 in tall (two were kept before, text sized for slides) */
    assert_true(gain_tick_labels(dl) >= 3);
    /* tick labels at 8 pt: 8/72 in at 300 dpi */
    assert_float_equal(text_size_px(dl, "140", NULL), 8.0 / 72.0 * 300.0, 0.01);
    test_layout_faults f = test_layout_check(fonts, dl, 1.0f, "one column");
    assert_int_equal(f.text_text, 0);
    assert_int_equal(f.outside, 0);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
}

static void no_title(void **state)
{
    (void)state;
    fr_chart *c = column_chart(&(fr_chart_typeset){.font_lpx = FONT_8PT_LPX});
    fr_drawlist *dl = test_emit(c, fonts);
    assert_true(test_has_text(dl, "Figure title"));
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    c = column_chart(&(fr_chart_typeset){.font_lpx = FONT_8PT_LPX, .no_title = true});
    dl = test_emit(c, fonts);
    assert_false(test_has_text(dl, "Figure title"));
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
}

static size_t text_index(const fr_drawlist *dl, const char *s)
{
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && strcmp(c.text, s) == 0)
            return i;
    }
    fail_msg("no text '%s'", s);
    return 0;
}

static void legend_where_asked(void **state)
{
    (void)state;
    static const fr_legend_mode modes[] = {FR_LEGEND_MODE_INSIDE, FR_LEGEND_MODE_OUTSIDE};
    for (size_t m = 0; m < 2; m++) {
        fr_chart *c = column_chart(&(fr_chart_typeset){.font_lpx = FONT_8PT_LPX,
                                                       .legend = modes[m]});
        fr_drawlist *dl = test_emit(c, fonts);
        bool inside = test_text_in_plot(fonts, dl, text_index(dl, "road gain"));
        assert_int_equal(inside, modes[m] == FR_LEGEND_MODE_INSIDE);
        fr_drawlist_destroy(dl);
        fr_chart_destroy(c);
    }
    fr_chart *c = column_chart(&(fr_chart_typeset){.legend = FR_LEGEND_MODE_NONE});
    fr_drawlist *dl = test_emit(c, fonts);
    assert_false(test_has_text(dl, "road gain"));
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(one_column_keeps_ticks),
        cmocka_unit_test(no_title),
        cmocka_unit_test(legend_where_asked),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
