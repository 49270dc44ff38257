/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figures that place their own annotations (point labels, reference-line labels, dimension
 * labels, free text) lay out without overlapping text at small sizes (400 x 300 up to
 * 800 x 500, where they use their compact labels) as well as at the standard 1600 x 1000 and
 * the large 3200 x 2000 (scale 1, and 1600 x 1000 at scale 2) sizes. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>

#include "chart/chart_test_util.h"
#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/vehicle.h"

static const char *const annotated[] = {"modes", "elevation", "pitch-node",
                                        "flat-ride-speed", "lmv", "demo"};

static size_t overlaps_at(const fr_fontset *fs, const char *name, int w, int h, double scale)
{
    const fr_figure_def *def = fr_catalogue_find(name);
    if (!def)
        fail_msg("no catalogue entry \"%s\"", name);
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin(def->default_vehicle, &err);
    if (!v)
        fail_msg("%s: vehicle: %s", name, err.message);
    fr_dataset *data = fr_dataset_create(name, def->default_vehicle);
    assert_non_null(data);
    /* the request carries the logical size and the scale; the chart makes the pixels */
    fr_figure_request req = {.vehicle = v, .width_lpx = w, .height_lpx = h, .scale = scale};
    fr_chart *c = NULL;
    if (def->build(&req, &c, data, &err) != FR_OK)
        fail_msg("%s: %s", name, err.message);
    fr_drawlist *dl = test_emit(c, fs);
    assert_int_equal(fr_drawlist_width(dl), (int)(w * scale + 0.5));
    fprintf(stderr, "%s at %dx%d scale %g:\n", name, w, h, scale);
    size_t n = test_text_overlaps(fs, dl, 0.5f);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_dataset_destroy(data);
    fr_vehicle_destroy(v);
    return n;
}

static void check_size(int w, int h, double scale)
{
    fr_fontset *fs = test_fonts();
    size_t total = 0;
    for (size_t i = 0; i < sizeof annotated / sizeof annotated[0]; i++)
        total += overlaps_at(fs, annotated[i], w, h, scale);
    fr_fontset_destroy(fs);
    assert_int_equal(total, 0);
}

static void small(void **state)
{
    (void)state;
    check_size(400, 300, 1);
    check_size(640, 480, 1);
    check_size(800, 500, 1);
}

static void standard(void **state)
{
    (void)state;
    check_size(1600, 1000, 1);
    check_size(1280, 800, 1);
}

static void large(void **state)
{
    (void)state;
    check_size(3200, 2000, 1);
    check_size(1600, 1000, 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(small),
        cmocka_unit_test(standard),
        cmocka_unit_test(large),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
