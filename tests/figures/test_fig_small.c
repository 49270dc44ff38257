/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every catalogue figure for every built-in vehicle and three test cars (dynamic index > 1,
 * uncoupled, a 179-character title) lays out at 640 x 400, 800 x 500, 1600 x 1000 and
 * 3200 x 2000 (and 1600 x 1000 at scale 2) with no text box over another text box or over a
 * marker, none leaving the image (or its clip rect), and none in a plot lying on its lines
 * (data curves, shape outlines, dimension and reference lines, arrows). Layout only: display
 * lists, no rasterising. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "chart/chart_test_util.h"
#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"

static const char *const test_cars[] = {"di_big", "uncoupled", "long_title"};

typedef struct size_case {
    int w, h;
    double scale;
} size_case;

static const size_case sizes[] = {{640, 400, 1}, {800, 500, 1}, {1600, 1000, 1},
                                  {3200, 2000, 1}, {1600, 1000, 2}};
enum { N_SIZES = sizeof sizes / sizeof sizes[0] };

typedef struct tally {
    size_t cases, failed_cases;
    test_layout_faults f;
    size_t crossed;
    double worst_crossing;
} tally;

/* Line ink inside a label's box, as a fraction of its width, above which the label reads as
 * lying on a line: a line along a quarter of the text, or one crossing a short label ("0.01")
 * upright from top to bottom (height/width is about 0.5 there). A curve clipping a corner of
 * the box, or an upright crossing of a longer label, stays below. The placer's first pass
 * keeps 0.2, a margin for its obstacles being the undashed lines. */
#define CROSSING_MAX 0.25

static fr_vehicle *load_vehicle(size_t i, char *name, size_t cap)
{
    fr_error err = {0};
    fr_vehicle *v;
    if (i < fr_builtin_count()) {
        snprintf(name, cap, "%s", fr_builtin_at(i)->name);
        v = fr_vehicle_load_builtin(name, &err);
    } else {
        char path[512];
        snprintf(name, cap, "%s", test_cars[i - fr_builtin_count()]);
        snprintf(path, sizeof path, "%s/tests/vehicles/%s.ini", FLATRIDE_SOURCE_DIR, name);
        v = fr_vehicle_load_file(path, &err);
    }
    if (!v)
        fail_msg("vehicle %s: %s", name, err.message);
    return v;
}

static void check_case(const fr_fontset *fs, const fr_figure_def *def, const fr_vehicle *v,
                       const char *vname, const size_case *sz, tally *t)
{
    fr_error err = {0};
    fr_dataset *data = fr_dataset_create(def->name, vname);
    assert_non_null(data);
    /* the request carries the logical size and the scale; the chart makes the pixels */
    fr_figure_request req = {.vehicle = v, .width_lpx = sz->w, .height_lpx = sz->h, .scale = sz->scale};
    fr_chart *c = NULL;
    if (def->build(&req, &c, data, &err) != FR_OK)
        fail_msg("%s -v %s: %s", def->name, vname, err.message);
    fr_drawlist *dl = test_emit(c, fs);
    assert_int_equal(fr_drawlist_width(dl), (int)(sz->w * sz->scale + 0.5));
    char what[160];
    snprintf(what, sizeof what, "%s -v %s %dx%d@%g", def->name, vname, sz->w, sz->h, sz->scale);
    test_layout_faults f = test_layout_check(fs, dl, 0.5f, what);
    t->cases++;
    if (f.text_text + f.text_marker + f.outside > 0)
        t->failed_cases++;
    t->f.text_text += f.text_text;
    t->f.text_marker += f.text_marker;
    t->f.outside += f.outside;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        if (!test_text_in_plot(fs, dl, i))
            continue;
        double x = test_text_crossing(fs, dl, i);
        if (x > t->worst_crossing)
            t->worst_crossing = x;
        if (x > CROSSING_MAX) {
            fprintf(stderr, "%s: \"%s\" lies on lines (%.2f of its width)\n", what,
                    fr_drawlist_get(dl, i).text, x);
            t->crossed++;
        }
    }
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_dataset_destroy(data);
}

static void every_figure_every_vehicle(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    tally t = {0};
    size_t n_vehicles = fr_builtin_count() + sizeof test_cars / sizeof test_cars[0];
    for (size_t vi = 0; vi < n_vehicles; vi++) {
        char vname[64];
        fr_vehicle *v = load_vehicle(vi, vname, sizeof vname);
        for (size_t i = 0; i < fr_catalogue_count(); i++) {
            const fr_figure_def *def = fr_catalogue_at(i);
            fr_error err = {0};
            if (def->kind != FR_ITEM_FIGURE || (def->applies && def->applies(v, &err) != FR_OK))
                continue;
            for (size_t s = 0; s < N_SIZES; s++)
                check_case(fs, def, v, vname, &sizes[s], &t);
        }
        fr_vehicle_destroy(v);
    }
    fr_fontset_destroy(fs);
    fprintf(stderr,
            "%zu layouts, %zu with faults: %zu text/text overlaps, %zu text over markers, "
            "%zu text leaving the image, %zu labels on lines (worst %.2f of a width)\n",
            t.cases, t.failed_cases, t.f.text_text, t.f.text_marker, t.f.outside, t.crossed,
            t.worst_crossing);
    assert_true(t.cases > 400);
    assert_int_equal(t.failed_cases, 0);
    assert_int_equal(t.crossed, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_figure_every_vehicle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
