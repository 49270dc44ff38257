/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Text the chart sets from measured boxes: the colour key (fr_panel_add_key: entries an em
 * apart, short forms together, rows when even those do not fit, never left out), stacks of
 * annotations (a column line by line, a less important member giving way to a more important
 * one) and leaders (a dotted line from the text's box to the tip). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chart_test_util.h"

static fr_chart *chart_of(int w, int h, fr_panel **p)
{
    fr_error err = {0};
    fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = w, .height_lpx = h}, &err);
    assert_non_null(c);
    *p = fr_chart_add_panel(c, &(fr_panel_spec){.x = {.min = 0, .max = 1},
                                                .y = {.min = 0, .max = 1},
                                                .legend = FR_LEGEND_NONE});
    assert_non_null(*p);
    return c;
}

/* The box of the TEXT command with exactly this string; false when there is none. */
static bool box_of(const fr_fontset *fs, const fr_drawlist *dl, const char *s, fr_rect_px *out,
                   float *size_px)
{
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && strcmp(c.text, s) == 0) {
            *out = test_text_box(fs, &c);
            if (size_px)
                *size_px = c.text_style.size_px;
            return true;
        }
    }
    return false;
}

static void assert_clean(const fr_fontset *fs, const fr_drawlist *dl)
{
    test_layout_faults f = test_layout_check(fs, dl, 0.5f, "key/stack");
    assert_int_equal(f.text_text, 0);
    assert_int_equal(f.text_marker, 0);
    assert_int_equal(f.outside, 0);
}

static const char *const names[] = {"bounce", "pitch", "roll", "wheel front left",
                                    "wheel front right", "wheel rear left", "wheel rear right"};
static const char *const briefs[] = {NULL, NULL, NULL, "FL", "FR", "RL", "RR"};
enum { N_NAMES = sizeof names / sizeof names[0] };

static void add_key(fr_panel *p)
{
    fr_panel_add_key(p, &(fr_key_entry){.text = "colours:", .part = FR_KEY_CAPTION});
    for (size_t i = 0; i < N_NAMES; i++)
        fr_panel_add_key(p, &(fr_key_entry){.text = names[i], .short_text = briefs[i],
                                            .color = fr_chart_palette(i)});
}

/* Entries in one row, an em apart, left to right in the order added. */
static void key_row_em_apart(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = chart_of(1600, 1000, &p);
    add_key(p);
    fr_drawlist *dl = test_emit(c, fs);
    fr_rect_px prev = {0}, b = {0};
    float em = 0;
    assert_true(box_of(fs, dl, "colours:", &prev, &em));
    for (size_t i = 0; i < N_NAMES; i++) {
        char s[64];
        snprintf(s, sizeof s, "\xe2\x96\xa0 %s", names[i]); /* full forms: they fit */
        assert_true(box_of(fs, dl, s, &b, NULL));
        assert_true(fabsf(b.y0 - prev.y0) < 1);      /* one row */
        assert_true(b.x0 - prev.x1 >= 0.9f * em);   /* an em apart */
        prev = b;
    }
    assert_clean(fs, dl);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* Too narrow for the full row: all short forms; narrower still: the caption goes, then the
 * entries take more rows, none left out. */
static void key_shortens_then_wraps(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    static const int widths[] = {700, 320};
    for (size_t w = 0; w < 2; w++) {
        fr_panel *p;
        fr_chart *c = chart_of(widths[w], 400, &p);
        add_key(p);
        fr_drawlist *dl = test_emit(c, fs);
        fr_rect_px b = {0}, first = {0};
        assert_true(box_of(fs, dl, "\xe2\x96\xa0 bounce", &first, NULL));
        assert_int_equal(box_of(fs, dl, "colours:", &b, NULL), w == 0);
        size_t rows = 1;
        float last_y = first.y0;
        for (size_t i = 0; i < N_NAMES; i++) {
            char s[64];
            snprintf(s, sizeof s, "\xe2\x96\xa0 %s", briefs[i] ? briefs[i] : names[i]);
            if (!box_of(fs, dl, s, &b, NULL))
                fail_msg("%d px: no \"%s\"", widths[w], s);
            if (b.y0 > last_y + 1)
                rows++, last_y = b.y0;
        }
        if (w == 0)
            assert_int_equal(rows, 1);
        else
            assert_true(rows > 1);
        assert_clean(fs, dl);
        fr_drawlist_destroy(dl);
        fr_chart_destroy(c);
    }
    fr_fontset_destroy(fs);
}

/* A stack anchored at its bottom: each member a line above the last, in the order added,
 * whatever y they were given. */
static void stack_column_upwards(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = chart_of(800, 500, &p);
    const char *lines[3] = {"frequency line", "phase line", "name line"};
    for (int i = 0; i < 3; i++)
        fr_panel_add_text(p, &(fr_annotation){.text = lines[i], .x = 0.5, .y = i == 0 ? 0.3 : 0.9,
                                              .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM,
                                              .placement = FR_PLACE_STILL, .stack = 7});
    fr_drawlist *dl = test_emit(c, fs);
    fr_rect_px b[3] = {{0}};
    for (int i = 0; i < 3; i++)
        assert_true(box_of(fs, dl, lines[i], &b[i], NULL));
    for (int i = 1; i < 3; i++) {
        assert_true(b[i].y1 <= b[i - 1].y0);                /* above the last */
        assert_true(b[i - 1].y0 - b[i].y1 < 0.5f * (b[i].y1 - b[i].y0)); /* a line, not more */
    }
    assert_clean(fs, dl);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* A column with room for two of its three lines keeps the important top one: the less
 * important middle one gives way. */
static void stack_member_gives_way(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = chart_of(800, 500, &p);
    /* anchored about two and a half lines below the top of the plot */
    fr_panel_add_text(p, &(fr_annotation){.text = "bottom", .x = 0.5, .y = 0.88,
                                          .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM,
                                          .priority = FR_PRIORITY_HIGH,
                                          .placement = FR_PLACE_STILL, .stack = 1});
    fr_panel_add_text(p, &(fr_annotation){.text = "middle", .x = 0.5, .y = 0.88,
                                          .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM,
                                          .placement = FR_PLACE_STILL, .stack = 1});
    fr_panel_add_text(p, &(fr_annotation){.text = "top", .x = 0.5, .y = 0.88,
                                          .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM,
                                          .bold = true, .priority = FR_PRIORITY_HIGH,
                                          .placement = FR_PLACE_STILL, .stack = 1});
    fr_drawlist *dl = test_emit(c, fs);
    fr_rect_px b0 = {0}, b1 = {0}, b2 = {0};
    assert_true(box_of(fs, dl, "bottom", &b0, NULL));
    /* the plot's top is within three lines of "bottom": the three cannot all stand */
    float line = b0.y1 - b0.y0;
    assert_true(box_of(fs, dl, "top", &b2, NULL));
    assert_false(box_of(fs, dl, "middle", &b1, NULL));
    assert_true(b2.y1 <= b0.y0 && b0.y0 - b2.y1 < 0.5f * line);
    assert_clean(fs, dl);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* A leader: a dotted stroke from the text's box to the tip, no arrow head. */
static void leader_dotted_to_tip(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = chart_of(800, 500, &p);
    fr_panel_add_text(p, &(fr_annotation){.text = "node", .x = 0.3, .y = 0.9,
                                          .anchor = FR_ANCHOR_LEFT | FR_ANCHOR_TOP,
                                          .arrow = true, .leader = true, .arrow_x = 0.3,
                                          .arrow_y = 0.2, .placement = FR_PLACE_STILL});
    fr_drawlist *dl = test_emit(c, fs);
    fr_rect_px b = {0};
    assert_true(box_of(fs, dl, "node", &b, NULL));
    size_t dotted = 0, fills = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind == FR_DRAW_FILL && cmd.clipped)
            fills++; /* an arrow head would be one */
        if (cmd.kind != FR_DRAW_STROKE || cmd.stroke.n_dash == 0 || cmd.n_points != 2)
            continue;
        const float *xy = cmd.xy_px;
        /* straight down from the box's left edge, to below it */
        if (fabsf(xy[0] - xy[2]) < 0.5f && fabsf(xy[0] - b.x0) < 1 && fmaxf(xy[1], xy[3]) > b.y1 + 50)
            dotted++;
    }
    assert_int_equal(dotted, 1);
    assert_int_equal(fills, 0);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* A row of a stack does not lie across the leader of a row above it: a long text that would
 * takes its short form, clear of the leader. */
static void stack_row_clear_of_leader(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_panel *p;
    fr_chart *c = chart_of(800, 500, &p);
    fr_panel_add_text(p, &(fr_annotation){.text = "key line", .x = 0.02, .y = 0.97,
                                          .anchor = FR_ANCHOR_LEFT | FR_ANCHOR_TOP,
                                          .stack = 2});
    fr_panel_add_text(p, &(fr_annotation){.text = "node here", .x = 0.5, .y = 0.97,
                                          .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_TOP,
                                          .arrow = true, .leader = true, .arrow_x = 0.5,
                                          .arrow_y = 0.1, .placement = FR_PLACE_KEEP,
                                          .stack = 2});
    const char *full = "a far point named at length, across the middle of the plot";
    fr_panel_add_text(p, &(fr_annotation){.text = full, .short_text = "far point",
                                          .x = 0.02, .y = 0.97,
                                          .anchor = FR_ANCHOR_LEFT | FR_ANCHOR_TOP,
                                          .arrow = true, .arrow_x = 0.01, .arrow_y = 0.1,
                                          .placement = FR_PLACE_KEEP, .stack = 2});
    fr_drawlist *dl = test_emit(c, fs);
    fr_rect_px node = {0}, far = {0};
    assert_true(box_of(fs, dl, "node here", &node, NULL));
    assert_false(box_of(fs, dl, full, &far, NULL));
    assert_true(box_of(fs, dl, "far point", &far, NULL));
    assert_true(far.y0 >= node.y1);                           /* the row below */
    assert_true(far.x1 < 0.5f * (node.x0 + node.x1));         /* left of the leader */
    assert_clean(fs, dl);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_fontset_destroy(fs);
}

/* A key entry without text is an error of the chart, as for annotations. */
static void key_usage(void **state)
{
    (void)state;
    fr_panel *p;
    fr_chart *c = chart_of(800, 500, &p);
    assert_int_equal(fr_panel_add_key(p, &(fr_key_entry){.text = ""}), FR_ERR_INPUT);
    assert_int_equal(fr_panel_add_key(NULL, &(fr_key_entry){.text = "x"}), FR_ERR_USAGE);
    fr_error err = {0};
    assert_int_equal(fr_chart_status(c, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "key entry without text"));
    fr_chart_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(key_row_em_apart),       cmocka_unit_test(key_shortens_then_wraps),
        cmocka_unit_test(stack_column_upwards),   cmocka_unit_test(stack_member_gives_way),
        cmocka_unit_test(leader_dotted_to_tip),   cmocka_unit_test(stack_row_clear_of_leader),
        cmocka_unit_test(key_usage),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
