/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Degenerate but legitimate cars in the drawn figures: an uncoupled car (kf lf = kr lr, the
 * bounce node and J at infinity, H at the c.g.), a dynamic-index-1 car (nodes on the axles)
 * and both at once (one repeated frequency). Every pitch-plane figure lays out, says "at
 * infinity" in words, draws the far points as arrows and never shows nan, inf or a
 * rounding-noise distance. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "chart/chart_test_util.h"
#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/vehicle.h"

static fr_vehicle *load(const char *file, const char *const *sets)
{
    const char *src = getenv("FLATRIDE_SOURCE_DIR");
    assert_non_null(src);
    char path[4096];
    snprintf(path, sizeof path, "%s/tests/vehicles/%s", src, file);
    fr_error err = { 0 };
    fr_vehicle *v = fr_vehicle_load_file(path, &err);
    if (!v)
        fail_msg("%s", err.message);
    for (; sets && *sets; sets++)
        if (fr_vehicle_set(v, *sets, &err) != FR_OK)
            fail_msg("%s", err.message);
    return v;
}

/* A text that shows a non-finite value or a run of 9+ digits (a distance of rounding noise,
 * such as the 8695401264301538.00 ft J of an uncoupled car). */
static bool bad_text(const char *s)
{
    int digits = 0;
    for (const char *p = s; *p; p++) {
        digits = isdigit((unsigned char)*p) ? digits + 1 : 0;
        if (digits >= 9)
            return true;
        if ((strncasecmp(p, "nan", 3) == 0 || strncasecmp(p, "inf", 3) == 0) &&
            (p == s || !isalnum((unsigned char)p[-1])) && !isalnum((unsigned char)p[3]))
            return true;
    }
    return false;
}

static bool has_text_containing(const fr_drawlist *dl, const char *part)
{
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && strstr(c.text, part))
            return true;
    }
    return false;
}

/* Build and lay out one figure; returns its display list (caller destroys) and the data. */
static fr_drawlist *draw(fr_fontset *fs, const char *item, const fr_vehicle *v, int w, int h,
                         fr_dataset **data_out)
{
    const fr_figure_def *def = fr_catalogue_find(item);
    assert_non_null(def);
    fr_error err = { 0 };
    if (def->applies && def->applies(v, &err) != FR_OK)
        fail_msg("%s does not apply: %s", item, err.message);
    fr_dataset *data = fr_dataset_create(item, "test");
    fr_figure_request req = { .vehicle = v, .width_lpx = w, .height_lpx = h, .scale = 1.0 };
    fr_chart *c = NULL;
    if (def->build(&req, &c, data, &err) != FR_OK)
        fail_msg("%s: %s", item, err.message);
    fr_drawlist *dl = test_emit(c, fs);
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind == FR_DRAW_TEXT && bad_text(cmd.text))
            fail_msg("%s at %dx%d: text '%s'", item, w, h, cmd.text);
    }
    fr_chart_destroy(c);
    if (data_out)
        *data_out = data;
    else
        fr_dataset_destroy(data);
    return dl;
}

static const char *const k_pitch_items[] = { "elevation", "pitch-node", "flat-ride",
                                             "flat-ride-speed", "modes", "step-half" };
static const int k_sizes[][2] = { { 1600, 1000 }, { 640, 480 } };

/* The pitch-plane figures must apply to these cars; every other figure that applies is laid
 * out and checked too. */
static void every_pitch_figure(const char *file, const char *const *sets)
{
    fr_fontset *fs = test_fonts();
    fr_vehicle *v = load(file, sets);
    for (size_t i = 0; i < sizeof k_pitch_items / sizeof k_pitch_items[0]; i++)
        for (size_t s = 0; s < sizeof k_sizes / sizeof k_sizes[0]; s++)
            fr_drawlist_destroy(draw(fs, k_pitch_items[i], v, k_sizes[s][0], k_sizes[s][1], NULL));
    for (size_t i = 0; i < fr_catalogue_count(); i++) {
        const fr_figure_def *d = fr_catalogue_at(i);
        fr_error err = { 0 };
        if (d->kind != FR_ITEM_FIGURE || (d->applies && d->applies(v, &err) != FR_OK))
            continue;
        fr_drawlist_destroy(draw(fs, d->name, v, d->width_lpx, d->height_lpx, NULL));
    }
    fr_vehicle_destroy(v);
    fr_fontset_destroy(fs);
}

static void uncoupled_car(void **state)
{
    (void)state;
    every_pitch_figure("uncoupled.ini", NULL);
    fr_fontset *fs = test_fonts();
    fr_vehicle *v = load("uncoupled.ini", NULL);
    fr_drawlist *dl = draw(fs, "elevation", v, 1600, 1000, NULL);
    assert_true(has_text_containing(dl, "bounce node at infinity"));
    assert_true(has_text_containing(dl, "J at infinity"));
    assert_true(has_text_containing(dl, "H is the c.g."));
    fr_drawlist_destroy(dl);
    fr_vehicle_destroy(v);
    fr_fontset_destroy(fs);
}

/* lf = lr and kf = kr: the coupling is exactly 0 in floating point too (the old drawing failed
 * here with a dimension of zero length). */
static void symmetric_uncoupled_car(void **state)
{
    (void)state;
    static const char *const sets[] = { "cg_to_front=4.25 ft", "cg_to_rear=4.25 ft",
                                        "front.ride_rate=2500 lb/ft", "rear.ride_rate=2500 lb/ft",
                                        NULL };
    every_pitch_figure("uncoupled.ini", sets);
}

static void dynamic_index_one(void **state)
{
    (void)state;
    every_pitch_figure("di_one.ini", NULL);
    fr_fontset *fs = test_fonts();
    fr_vehicle *v = load("di_one.ini", NULL);
    fr_drawlist *dl = draw(fs, "elevation", v, 1600, 1000, NULL);
    assert_true(has_text_containing(dl, "node on the front axle"));
    assert_true(has_text_containing(dl, "node on the rear axle"));
    fr_drawlist_destroy(dl);
    fr_vehicle_destroy(v);
    fr_fontset_destroy(fs);
}

/* Uncoupled at DI = 1: one repeated frequency. pitch-node shows one pitch about the c.g. and
 * one pure bounce (a flat line), not two pitches about the c.g. */
static void degenerate_modes(void **state)
{
    (void)state;
    static const char *const sets[] = { "dynamic_index=1", NULL };
    every_pitch_figure("uncoupled.ini", sets);
    fr_fontset *fs = test_fonts();
    fr_vehicle *v = load("uncoupled.ini", sets);
    fr_dataset *data = NULL;
    fr_drawlist *dl = draw(fs, "pitch-node", v, 1600, 1000, &data);
    assert_true(has_text_containing(dl, "repeated frequency"));
    assert_int_equal(fr_dataset_series_count(data), 2);
    int flat = 0, through_zero = 0;
    for (size_t s = 0; s < 2; s++) {
        fr_series_view sv = fr_dataset_series_at(data, s);
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < sv.n; i++) {
            lo = fmin(lo, sv.y[i]);
            hi = fmax(hi, sv.y[i]);
        }
        flat += hi - lo < 1e-12;
        through_zero += lo < 0.01;
    }
    assert_int_equal(flat, 1);
    assert_int_equal(through_zero, 1);
    fr_drawlist_destroy(dl);
    fr_dataset_destroy(data);
    fr_vehicle_destroy(v);
    fr_fontset_destroy(fs);
}

/* The same text check for every figure of every built-in vehicle. */
static void builtin_figures(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    for (size_t b = 0; b < fr_builtin_count(); b++) {
        fr_error err = { 0 };
        fr_vehicle *v = fr_vehicle_load_builtin(fr_builtin_at(b)->name, &err);
        assert_non_null(v);
        for (size_t i = 0; i < fr_catalogue_count(); i++) {
            const fr_figure_def *d = fr_catalogue_at(i);
            if (d->kind != FR_ITEM_FIGURE || (d->applies && d->applies(v, &err) != FR_OK))
                continue;
            fr_drawlist_destroy(draw(fs, d->name, v, d->width_lpx, d->height_lpx, NULL));
        }
        fr_vehicle_destroy(v);
    }
    fr_fontset_destroy(fs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(uncoupled_car),
        cmocka_unit_test(symmetric_uncoupled_car),
        cmocka_unit_test(dynamic_index_one),
        cmocka_unit_test(degenerate_modes),
        cmocka_unit_test(builtin_figures),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
