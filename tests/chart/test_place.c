/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Label placement by the chart (place.c): candidate spots, priorities, short forms, groups,
 * markers and the legend kept clear, titles that never leave the image. */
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

static fr_chart *small_chart(int w, int h, fr_panel **p, fr_legend_pos legend)
{
    fr_error err = {0};
    fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = w, .height_lpx = h}, &err);
    assert_non_null(c);
    *p = fr_chart_add_panel(c, &(fr_panel_spec){.x = {.min = 0, .max = 1},
                                                .y = {.min = 0, .max = 1},
                                                .legend = legend});
    assert_non_null(*p);
    return c;
}

static size_t count_text(const fr_drawlist *dl, const char *s)
{
    size_t n = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && strcmp(c.text, s) == 0)
            n++;
    }
    return n;
}

static fr_draw_cmd find_text(const fr_drawlist *dl, const char *s)
{
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && strcmp(c.text, s) == 0)
            return c;
    }
    fail_msg("no text \"%s\"", s);
    return (fr_draw_cmd){0};
}

static void assert_clean(const fr_fontset *fs, const fr_drawlist *dl)
{
    test_layout_faults f = test_layout_check(fs, dl, 0.5f, "place");
    assert_int_equal(f.text_text, 0);
    assert_int_equal(f.text_marker, 0);
    assert_int_equal(f.outside, 0);
}

/* Two annotations asked for at the same point both show, side by side. */
static void same_spot_moves_apart(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = small_chart(800, 500, &p, FR_LEGEND_NONE);
    fr_panel_add_text(p, &(fr_annotation){.text = "first label", .x = 0.5, .y = 0.5});
    fr_panel_add_text(p, &(fr_annotation){.text = "second label", .x = 0.5, .y = 0.5});
    fr_drawlist *dl = test_emit(c, fs);
    assert_int_equal(count_text(dl, "first label"), 1);
    assert_int_equal(count_text(dl, "second label"), 1);
    assert_clean(fs, dl);
    /* the first added keeps its spot (equal priority: the order added) */
    fr_draw_cmd a = find_text(dl, "first label");
    assert_int_equal(a.text_style.anchor, 0);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* Priority decides who gets the spot: placed first, at the given anchor. */
static void priority_first(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = small_chart(800, 500, &p, FR_LEGEND_NONE);
    fr_panel_add_text(p, &(fr_annotation){.text = "low", .x = 0.5, .y = 0.5,
                                          .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_MIDDLE});
    fr_panel_add_text(p, &(fr_annotation){.text = "high", .x = 0.5, .y = 0.5,
                                          .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_MIDDLE,
                                          .priority = FR_PRIORITY_HIGH});
    fr_drawlist *dl = test_emit(c, fs);
    fr_draw_cmd hi = find_text(dl, "high"), lo = find_text(dl, "low");
    assert_int_equal(hi.text_style.anchor, FR_ANCHOR_CENTER | FR_ANCHOR_MIDDLE);
    assert_int_not_equal(lo.text_style.anchor, FR_ANCHOR_CENTER | FR_ANCHOR_MIDDLE);
    assert_clean(fs, dl);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* A text too wide for the plot shows its short form; without one it is left out, unless it
 * must stay. */
static void short_form_drop_keep(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = small_chart(400, 300, &p, FR_LEGEND_NONE);
    const char *wide = "a label far too wide for the plot area of this small chart, by design";
    fr_panel_add_text(p, &(fr_annotation){.text = wide, .short_text = "short", .x = 0.5, .y = 0.5});
    fr_panel_add_text(p, &(fr_annotation){.text = "dropped: a label far too wide for the plot area of a chart this small",
                                          .x = 0.5, .y = 0.2});
    fr_panel_add_text(p, &(fr_annotation){.text = "kept: far too wide for a chart this small",
                                          .x = 0.5, .y = 0.8, .placement = FR_PLACE_KEEP});
    fr_drawlist *dl = test_emit(c, fs);
    assert_int_equal(count_text(dl, wide), 0);
    assert_int_equal(count_text(dl, "short"), 1);
    assert_int_equal(count_text(dl, "dropped: a label far too wide for the plot area of a chart this small"), 0);
    assert_int_equal(count_text(dl, "kept: far too wide for a chart this small"), 1);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* FR_PLACE_FIXED: exactly where given, even over other text; others avoid it. */
static void fixed_stays(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = small_chart(800, 500, &p, FR_LEGEND_NONE);
    fr_panel_add_text(p, &(fr_annotation){.text = "mover", .x = 0.3, .y = 0.5,
                                          .priority = FR_PRIORITY_HIGH});
    fr_panel_add_text(p, &(fr_annotation){.text = "fixed", .x = 0.3, .y = 0.5,
                                          .placement = FR_PLACE_FIXED});
    fr_drawlist *dl = test_emit(c, fs);
    fr_draw_cmd f = find_text(dl, "fixed"), m = find_text(dl, "mover");
    assert_int_equal(f.text_style.anchor, 0);
    assert_true(m.xy_px[0] != f.xy_px[0] || m.xy_px[1] != f.xy_px[1]);
    assert_clean(fs, dl);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* A point's label goes round its neighbours' markers; reference-line labels keep clear of
 * markers and each other. */
static void markers_kept_clear(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = small_chart(640, 400, &p, FR_LEGEND_NONE);
    for (int i = 0; i < 6; i++)
        fr_panel_add_point(p, 0.3 + 0.03 * i, 0.5, i == 0 ? "the first point" : NULL, NULL);
    fr_panel_add_hline(p, 0.52, "a reference line", NULL);
    fr_panel_add_vline(p, 0.3, "vertical", NULL);
    fr_drawlist *dl = test_emit(c, fs);
    assert_int_equal(count_text(dl, "the first point"), 1);
    assert_int_equal(count_text(dl, "a reference line"), 1);
    assert_int_equal(count_text(dl, "vertical"), 1);
    assert_clean(fs, dl);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* A group takes its short forms together. */
static void group_short_together(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = small_chart(640, 400, &p, FR_LEGEND_NONE);
    /* the first fits in full, the second does not (it would run into the first) */
    fr_panel_add_text(p, &(fr_annotation){.text = "left long label", .short_text = "L",
                                          .x = 0.3, .y = 0.5, .group = 1,
                                          .anchor = FR_ANCHOR_CENTER, .placement = FR_PLACE_STILL});
    fr_panel_add_text(p, &(fr_annotation){.text = "right long label", .short_text = "R",
                                          .x = 0.45, .y = 0.5, .group = 1,
                                          .anchor = FR_ANCHOR_CENTER, .placement = FR_PLACE_STILL});
    fr_drawlist *dl = test_emit(c, fs);
    assert_int_equal(count_text(dl, "L"), 1);
    assert_int_equal(count_text(dl, "R"), 1);
    assert_int_equal(count_text(dl, "left long label"), 0);
    assert_clean(fs, dl);
    fr_drawlist_destroy(dl);
    /* without the group, only the one that needs it is short */
    fr_chart_destroy(c);
    c = small_chart(640, 400, &p, FR_LEGEND_NONE);
    fr_panel_add_text(p, &(fr_annotation){.text = "left long label", .short_text = "L",
                                          .x = 0.3, .y = 0.5, .anchor = FR_ANCHOR_CENTER,
                                          .placement = FR_PLACE_STILL});
    fr_panel_add_text(p, &(fr_annotation){.text = "right long label", .short_text = "R",
                                          .x = 0.45, .y = 0.5, .anchor = FR_ANCHOR_CENTER,
                                          .placement = FR_PLACE_STILL});
    dl = test_emit(c, fs);
    assert_int_equal(count_text(dl, "left long label"), 1);
    assert_int_equal(count_text(dl, "R"), 1);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* The automatic legend does not sit on markers, even where the data are sparse. */
static void legend_avoids_markers(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = small_chart(640, 400, &p, FR_LEGEND_AUTO);
    double x[2] = {0, 1}, y[2] = {0.05, 0.05};
    fr_panel_add_line(p, "a line along the bottom", x, y, 2, NULL);
    /* markers in the top right corner, where the legend would go first */
    for (int i = 0; i < 3; i++)
        fr_panel_add_point(p, 0.85 + 0.05 * i, 0.9, NULL, NULL);
    fr_drawlist *dl = test_emit(c, fs);
    assert_clean(fs, dl);
    fr_draw_cmd t = find_text(dl, "a line along the bottom");
    assert_true(t.xy_px[0] < 320); /* moved left of the markers */
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* A very long title wraps, shrinks, then ends in an ellipsis: never outside the image. */
static void long_title_ellipsis(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    char title[600] = "";
    for (int i = 0; i < 30; i++)
        strcat(title, "a long title word ");
    fr_error err = {0};
    fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = 640, .height_lpx = 400,
                                                     .title = title},
                                  &err);
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){.title = title, .x = {.min = 0, .max = 1},
                                                         .y = {.min = 0, .max = 1}});
    double x[2] = {0, 1}, y[2] = {0, 1};
    fr_panel_add_line(p, NULL, x, y, 2, NULL);
    fr_drawlist *dl = test_emit(c, fs);
    assert_clean(fs, dl);
    size_t ellipses = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd t = fr_drawlist_get(dl, i);
        size_t n = t.kind == FR_DRAW_TEXT ? strlen(t.text) : 0;
        if (n >= 3 && strcmp(t.text + n - 3, "\xe2\x80\xa6") == 0)
            ellipses++;
    }
    assert_int_equal(ellipses, 2); /* the second lines of the figure and the panel titles */
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* The same chart gives the same display list. */
static void deterministic(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    char *out[2] = {NULL, NULL};
    size_t len[2];
    for (int k = 0; k < 2; k++) {
        fr_panel *p;
        fr_chart *c = small_chart(640, 400, &p, FR_LEGEND_AUTO);
        double x[50], y[50];
        for (int i = 0; i < 50; i++)
            x[i] = i / 49.0, y[i] = 0.5 + 0.4 * sin(6 * x[i]);
        fr_panel_add_line(p, "wave", x, y, 50, &(fr_series_style){.marker = FR_MARKER_CIRCLE});
        for (int i = 0; i < 8; i++)
            fr_panel_add_text(p, &(fr_annotation){.text = "crowded", .x = 0.5, .y = 0.5});
        fr_drawlist *dl = test_emit(c, fs);
        FILE *f = open_memstream(&out[k], &len[k]);
        test_dump(dl, f);
        fclose(f);
        assert_clean(fs, dl);
        fr_drawlist_destroy(dl);
        fr_chart_destroy(c);
    }
    assert_int_equal(len[0], len[1]);
    assert_memory_equal(out[0], out[1], len[0]);
    free(out[0]);
    free(out[1]);
    fr_fontset_destroy(fs);
}

/* Label options apply to the item added last, and need a label. */
static void label_opts_usage(void **state)
{
    (void)state;
    fr_panel *p;
    fr_chart *c = small_chart(640, 400, &p, FR_LEGEND_NONE);
    fr_panel_add_hline(p, 0.5, NULL, NULL);
    assert_int_equal(fr_panel_set_label_opts(p, &(fr_label_opts){.priority = 1}), FR_ERR_USAGE);
    fr_chart_destroy(c);
    c = small_chart(640, 400, &p, FR_LEGEND_NONE);
    fr_panel_add_hline(p, 0.5, "line", NULL);
    assert_int_equal(fr_panel_set_label_opts(p, &(fr_label_opts){.short_text = "l"}), FR_OK);
    assert_int_equal(fr_chart_status(c, NULL), FR_OK);
    fr_chart_destroy(c);
}

/* A short form may drop words, never the unit of a number it keeps; it is refused naming
 * the number. */
static void short_form_keeps_units(void **state)
{
    (void)state;
    static const struct {
        const char *full, *brief;
        fr_status want;
    } cases[] = {
        {"\xce\xb1 = 1.24 m", "\xce\xb1 = 1.24", FR_ERR_INPUT},
        {"\xce\xb1 = 1.24 m", "\xce\xb1=1.24 m", FR_OK},
        {"r = 6.80 m (H beyond the drawing)", "r = 6.80 (H beyond)", FR_ERR_INPUT},
        {"nominal 766.7 lb (kerb)", "766.7 lb", FR_OK},
        {"pitch node X = 0.53 m behind (0.906 Hz)", "pitch node (0.906 Hz)", FR_OK},
        {"pitch node X = 0.53 m behind (0.906 Hz)", "node 0.53, 0.906 Hz", FR_ERR_INPUT},
        {"optimum 0.805 at the design speed", "optimum 0.805", FR_OK},
        {"Olley: 40 mph softer front", "40 mph", FR_OK},
        {"Olley: 40 mph softer front", "Olley 40", FR_ERR_INPUT},
        {"wheel J2 at 3 Hz", "J2", FR_OK},
        {"5% overshoot", "5 %", FR_OK},
        {"5% overshoot", "5 over", FR_ERR_INPUT},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fr_panel *p;
        fr_chart *c = small_chart(640, 400, &p, FR_LEGEND_NONE);
        fr_panel_add_hline(p, 0.5, cases[i].full, NULL);
        fr_status st = fr_panel_set_label_opts(p, &(fr_label_opts){.short_text = cases[i].brief});
        if (st != cases[i].want)
            fail_msg("'%s' for '%s': status %d, want %d", cases[i].brief, cases[i].full, (int)st,
                     (int)cases[i].want);
        fr_chart_destroy(c);
        c = small_chart(640, 400, &p, FR_LEGEND_NONE);
        st = fr_panel_add_text(p, &(fr_annotation){.text = cases[i].full, .short_text = cases[i].brief,
                                                    .x = 0.5, .y = 0.5});
        assert_int_equal(st, cases[i].want);
        fr_chart_destroy(c);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_spot_moves_apart), cmocka_unit_test(priority_first),
        cmocka_unit_test(short_form_drop_keep),  cmocka_unit_test(fixed_stays),
        cmocka_unit_test(markers_kept_clear),    cmocka_unit_test(group_short_together),
        cmocka_unit_test(legend_avoids_markers), cmocka_unit_test(long_title_ellipsis),
        cmocka_unit_test(deterministic),         cmocka_unit_test(label_opts_usage),
        cmocka_unit_test(short_form_keeps_units),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
