/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The demo figure: builds at several sizes without warnings, shows every feature, and lays
 * out without overlapping text at the standard and HiDPI sizes. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "chart_test_util.h"
#include "figures/fig_demo.h"
#include "flatride/dataset.h"
#include "flatride/vehicle.h"

static fr_drawlist *build(const fr_fontset *fs, int w, int h, double scale, size_t *warnings)
{
    const fr_figure_def *def = fr_demo_figure();
    assert_string_equal(def->name, "demo");
    fr_dataset *data = fr_dataset_create("demo", "none");
    assert_non_null(data);
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin(def->default_vehicle, &err);
    if (!v)
        fail_msg("vehicle: %s", err.message);
    fr_figure_request req = {.vehicle = v, .width_lpx = w, .height_lpx = h, .scale = scale};
    fr_chart *c = NULL;
    if (def->build(&req, &c, data, &err) != FR_OK)
        fail_msg("demo: %s", err.message);
    assert_int_equal(fr_dataset_error(data)->status, FR_OK);
    *warnings = fr_chart_warning_count(c);
    fr_drawlist *dl = test_emit(c, fs);
    fr_chart_destroy(c);
    fr_dataset_destroy(data);
    fr_vehicle_destroy(v);
    return dl;
}

static void every_feature(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    size_t warnings = 99;
    fr_drawlist *dl = build(fs, 1600, 1000, 1, &warnings);
    assert_int_equal(warnings, 0);
    /* Log x axis decades, y2 ticks, legend entries, labels of bands and reference lines,
     * the annotation, the dimension lines. */
    const char *want[] = {"0.1", "1", "10", "\xe2\x88\x92" "90", "\xe2\x88\x92" "180",
                          "\xce\xb6 = 0.15", "\xce\xb6 = 0.3", "\xce\xb6 = 0.6", "test rig",
                          "isolation", "comfort zone |X/Y| < 0.5", "unity gain", "fn",
                          "resonance, \xce\xb6 = 0.15", "wheelbase 2.60 m", "1.34 m", "CG",
                          "Phase (deg)", "Frequency (Hz)"};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
        if (!test_has_text(dl, want[i]))
            fail_msg("demo lacks \"%s\"", want[i]);
    /* Dashed, dotted and dash-dot strokes, and filled shapes (markers, bands, the car). */
    size_t dash2 = 0, dash4 = 0, fills = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_STROKE && c.stroke.n_dash == 2)
            dash2++;
        if (c.kind == FR_DRAW_STROKE && c.stroke.n_dash == 4)
            dash4++;
        if (c.kind == FR_DRAW_FILL)
            fills++;
    }
    assert_true(dash2 >= 4 && dash4 >= 1 && fills > 30);
    assert_int_equal(test_text_overlaps(fs, dl, 0.5f), 0);
    fr_drawlist_destroy(dl);
    fr_fontset_destroy(fs);
}

static void sizes(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    /* logical size and scale: the first is a 3200 x 2000 image */
    const int dims[3][3] = {{1600, 1000, 2}, {800, 500, 1}, {400, 300, 1}};
    for (int k = 0; k < 3; k++) {
        size_t warnings = 99;
        fr_drawlist *dl = build(fs, dims[k][0], dims[k][1], dims[k][2], &warnings);
        assert_int_equal(warnings, 0);
        assert_int_equal(fr_drawlist_width(dl), dims[k][0] * dims[k][2]);
        if (k == 0)
            assert_int_equal(test_text_overlaps(fs, dl, 0.5f), 0);
        fr_drawlist_destroy(dl);
    }
    fr_fontset_destroy(fs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_feature),
        cmocka_unit_test(sizes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
