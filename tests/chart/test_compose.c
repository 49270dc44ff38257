/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Charts of charts: the overlay gives each chart (vehicle) a colour and each of its curves a
 * line style, keeps the data exactly, widens explicit ranges; charts with line art or other
 * axes do not overlay; the stack keeps every panel. Checked on the stored description. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <string.h>

#include "chart/chart_internal.h"
#include "flatride/chart.h"

static fr_chart *family_chart(double scale_y, double y_max, const char *x_label)
{
    fr_error err = {0};
    fr_chart *c = fr_chart_create(&(fr_chart_config){.title = "Gain: car"}, &err);
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){.x = {.label = x_label}, .y = {.label = "Gain", .min = 0, .max = y_max}});
    static const double x[3] = {1, 2, 3};
    double y1[3] = {scale_y, 2 * scale_y, 3 * scale_y}, y2[3] = {1, 1, 1};
    fr_panel_add_line(p, "zeta 0.2", x, y1, 3, NULL);
    fr_panel_add_line(p, "zeta 0.3", x, y2, 3, NULL);
    fr_panel_add_vline(p, 1.5, "fs", NULL);
    fr_panel_add_hband(p, 0.5, 0.7, "comfort", NULL);
    assert_int_equal(fr_chart_status(c, NULL), FR_OK);
    return c;
}

static void test_overlay(void **state)
{
    (void)state;
    fr_chart *a = family_chart(1, 3, "f (Hz)"), *b = family_chart(2, 6, "f (Hz)");
    const fr_chart *charts[2] = {a, b};
    const char *names[2] = {"Base", "Candidate"};
    assert_true(fr_chart_can_overlay(charts, 2));
    fr_error err = {0};
    fr_chart *o = fr_chart_overlay(charts, names, 2, "Gain: Base vs Candidate", &err);
    assert_non_null(o);
    assert_string_equal(fr_chart_title(o), "Gain: Base vs Candidate");
    assert_int_equal(o->n_panels, 1);
    const fr_panel *p = o->panels[0];
    /* both vehicles' lines and vlines, the band once */
    size_t lines = 0, vlines = 0, bands = 0;
    for (size_t i = 0; i < p->n_items; i++) {
        const chart_item *it = &p->items[i];
        if (it->kind == ITEM_LINE) {
            size_t vehicle = lines / 2, family = lines % 2;
            fr_rgba want = fr_chart_palette(vehicle);
            assert_memory_equal(&it->series.color, &want, sizeof want);
            assert_int_equal(it->series.line, family == 0 ? FR_LINE_SOLID : FR_LINE_DASHED);
            char label[64];
            snprintf(label, sizeof label, "%s: zeta 0.%d", names[vehicle], family ? 3 : 2);
            assert_string_equal(it->label, label);
            /* the data as the vehicle's chart had it */
            assert_true(it->y[2] == (family ? 1.0 : 3.0 * (double)(vehicle + 1)));
            lines++;
        }
        vlines += it->kind == ITEM_VLINE;
        bands += it->kind == ITEM_HBAND;
    }
    assert_int_equal(lines, 4);
    assert_int_equal(vlines, 2);
    assert_int_equal(bands, 1);
    /* the explicit y range holds both: 0..6 */
    assert_true(p->spec.y.min == 0 && p->spec.y.max == 6);
    fr_chart_destroy(o);
    fr_chart_destroy(a);
    fr_chart_destroy(b);
}

static void test_no_overlay(void **state)
{
    (void)state;
    fr_chart *a = family_chart(1, 3, "f (Hz)"), *b = family_chart(1, 3, "f (cpm)");
    const fr_chart *charts[2] = {a, b};
    const char *names[2] = {"A", "B"};
    assert_false(fr_chart_can_overlay(charts, 2)); /* other units on x */
    fr_error err = {0};
    assert_null(fr_chart_overlay(charts, names, 2, NULL, &err));
    assert_int_equal(err.status, FR_ERR_USAGE);
    /* a chart with a polygon (bars, outlines) does not overlay */
    fr_chart *c = family_chart(1, 3, "f (Hz)");
    static const double px[3] = {0, 1, 1}, py[3] = {0, 0, 1};
    fr_panel_add_polygon(c->panels[0], px, py, 3, NULL);
    const fr_chart *with_shape[2] = {a, c};
    assert_false(fr_chart_can_overlay(with_shape, 2));

    /* small multiples: every panel, each vehicle's first titled with its name */
    fr_error e2 = {0};
    fr_chart *s = fr_chart_stack(charts, names, 2, 800, 900, "Gain", &e2);
    assert_non_null(s);
    assert_int_equal(s->n_panels, 2);
    assert_string_equal(s->panels[0]->spec.title, "A");
    assert_string_equal(s->panels[1]->spec.title, "B");
    assert_string_equal(s->panels[1]->spec.x.label, "f (cpm)");
    assert_int_equal(s->panels[1]->n_items, b->panels[0]->n_items);
    assert_int_equal(fr_chart_height_px(s), 900);
    fr_chart_destroy(s);
    fr_chart_destroy(a);
    fr_chart_destroy(b);
    fr_chart_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_overlay),
        cmocka_unit_test(test_no_overlay),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
