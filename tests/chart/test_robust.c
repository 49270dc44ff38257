/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Robustness: many charts from seeded pseudo-random specs and data (NaN, inf, huge, tiny,
 * negative values on log axes, odd sizes). Each either emits a display list with finite,
 * bounded coordinates, or fails with a message - never crashes. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "chart_test_util.h"

/* A fixed LCG: the same cases on every run and machine. */
static uint64_t next(uint64_t *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return *s >> 33;
}

static double uniform(uint64_t *s)
{
    return (double)next(s) / 2147483648.0;
}

static double value(uint64_t *s)
{
    switch (next(s) % 16) {
    case 0: return NAN;
    case 1: return INFINITY;
    case 2: return -1e300;
    case 3: return 1e300;
    case 4: return 0;
    case 5: return -uniform(s) * 10;
    case 6: return 1e-300 * uniform(s);
    default: return uniform(s) * 100;
    }
}

static void random_charts(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    uint64_t seed = 12345;
    size_t emitted = 0, failed = 0;
    for (int k = 0; k < 150; k++) {
        fr_error err = {0};
        int w = 200 + (int)(next(&seed) % 1400), h = 150 + (int)(next(&seed) % 900);
        fr_chart *c = fr_chart_create(&(fr_chart_config){.width_lpx = w, .height_lpx = h,
                                                         .scale = 0.5 + uniform(&seed) * 1.5,
                                                         .title = k % 3 ? "Random chart" : NULL},
                                      &err);
        assert_non_null(c);
        int panels = 1 + (int)(next(&seed) % 3);
        for (int p = 0; p < panels; p++) {
            fr_panel_spec spec = {
                .title = next(&seed) % 2 ? "panel" : NULL,
                .share_x = next(&seed) % 2,
                .drawing = next(&seed) % 5 == 0,
                .x = {.label = "x (unit)", .scale = next(&seed) % 3 == 0 ? FR_SCALE_LOG10 : 0},
                .y = {.label = "y (unit)", .scale = next(&seed) % 3 == 0 ? FR_SCALE_LOG10 : 0,
                      .grid = (fr_grid)(next(&seed) % 4)},
                .y2 = {.label = "y2"},
                .legend = (fr_legend_pos)(next(&seed) % 6),
            };
            if (next(&seed) % 3 == 0) {
                spec.y.min = uniform(&seed) * 10;
                spec.y.max = spec.y.min + uniform(&seed) * 1000;
            }
            fr_panel *pn = fr_chart_add_panel(c, &spec);
            if (!pn)
                continue;
            double x[40], y[40], y2[40];
            size_t n = 1 + next(&seed) % 40;
            for (size_t i = 0; i < n; i++) {
                x[i] = next(&seed) % 4 ? (double)i + 1 : value(&seed);
                y[i] = value(&seed);
                y2[i] = value(&seed);
            }
            fr_panel_add_line(pn, "a", x, y, n,
                              &(fr_series_style){.line = (fr_line_style)(next(&seed) % 5),
                                                 .marker = (fr_marker)(next(&seed) % 5),
                                                 .on_y2 = next(&seed) % 4 == 0});
            fr_panel_add_band(pn, "band", x, y, y2, n, NULL);
            fr_panel_add_hband(pn, value(&seed), value(&seed), "zone", NULL);
            fr_panel_add_vline(pn, value(&seed), "v", NULL);
            fr_panel_add_point(pn, value(&seed), value(&seed), "pt", NULL);
            fr_panel_add_text(pn, &(fr_annotation){.text = "note", .x = value(&seed),
                                                   .y = value(&seed), .arrow = true,
                                                   .arrow_x = value(&seed), .arrow_y = value(&seed)});
            if (spec.drawing) {
                fr_panel_add_circle(pn, value(&seed), value(&seed), fabs(value(&seed)), NULL);
                fr_panel_add_dimension(pn, 0, 0, value(&seed), value(&seed), value(&seed), "d",
                                       NULL);
            }
        }
        fr_drawlist *dl = NULL;
        fr_error e = {0};
        if (fr_chart_emit(c, fs, &dl, &e) != FR_OK) {
            assert_null(dl);
            assert_true(strlen(e.message) > 0);
            failed++;
        } else {
            emitted++;
            for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
                fr_draw_cmd cmd = fr_drawlist_get(dl, i);
                for (size_t q = 0; q < cmd.n_points; q++) {
                    float px = cmd.xy_px[2 * q], py = cmd.xy_px[2 * q + 1];
                    assert_false(isinf(px) || isinf(py));
                    if (!isnan(px))
                        assert_true(fabsf(px) < 1e6f && fabsf(py) < 1e6f);
                }
            }
            fr_drawlist_destroy(dl);
        }
        fr_chart_destroy(c);
    }
    /* Both outcomes occur: the generator is not trivially all-good or all-bad. */
    assert_true(emitted > 20);
    assert_true(failed > 5);
    fr_fontset_destroy(fs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_charts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
