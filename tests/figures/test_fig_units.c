/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figure texts take their units from the display-units table: the same figure of the same car
 * speaks imperial when the car is imperial and SI when it is SI (random-road title speed, the
 * kerb/laden labels of `lmv`, the unsprung family's legend of `gain-unsprung`). */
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

/* The title and every text of figure `name` for builtin `car` in `units`, one a line. */
static void figure_text(const char *name, const char *car, const char *units, char *out,
                        size_t cap)
{
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin(car, &err);
    assert_non_null(v);
    char set[64];
    snprintf(set, sizeof set, "vehicle.units=%s", units);
    assert_int_equal(fr_vehicle_set(v, set, &err), FR_OK);
    const fr_figure_def *def = fr_catalogue_find(name);
    assert_non_null(def);
    fr_dataset *data = fr_dataset_create(name, car);
    fr_figure_request req = {.vehicle = v, .width_lpx = 1600, .height_lpx = 1000, .scale = 1};
    fr_chart *c = NULL;
    if (def->build(&req, &c, data, &err) != FR_OK)
        fail_msg("%s -v %s: %s", name, car, err.message);
    fr_fontset *fs = test_fonts();
    fr_drawlist *dl = test_emit(c, fs);
    /* the whole title (the drawn one may be cut short with "...") and every drawn text */
    size_t len = (size_t)snprintf(out, cap, "%s\n", fr_chart_title(c));
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        const char *t = fr_drawlist_get(dl, i).text;
        if (t && len + strlen(t) + 2 < cap)
            len += (size_t)snprintf(out + len, cap - len, "%s\n", t);
    }
    fr_drawlist_destroy(dl);
    fr_fontset_destroy(fs);
    fr_chart_destroy(c);
    fr_dataset_destroy(data);
    fr_vehicle_destroy(v);
}

static void has(const char *text, const char *want, const char *what)
{
    if (!strstr(text, want))
        fail_msg("%s: no \"%s\" in\n%s", what, want, text);
}

static void lacks(const char *text, const char *unwanted, const char *what)
{
    if (strstr(text, unwanted))
        fail_msg("%s: \"%s\" in\n%s", what, unwanted, text);
}

static char text[1 << 16];

static void random_road_title_speed(void **state)
{
    (void)state;
    figure_text("random-response", "sedan", "imperial", text, sizeof text);
    has(text, " mph (seed", "imperial title");
    lacks(text, "m/s (seed", "imperial title");
    figure_text("random-response", "sedan", "si", text, sizeof text);
    has(text, " km/h (seed", "SI title");
}

static void lmv_labels(void **state)
{
    (void)state;
    figure_text("lmv", "lmv", "imperial", text, sizeof text);
    has(text, "kerb ", "imperial");
    lacks(text, " kg:", "imperial mass");
    lacks(text, " mm\n", "imperial deflection");
    has(text, " lb:", "imperial mass");
    has(text, " in\n", "imperial deflection");
    figure_text("lmv", "lmv", "si", text, sizeof text);
    has(text, " kg:", "SI mass");
    has(text, " mm\n", "SI deflection");
}

static void unsprung_family_legend(void **state)
{
    (void)state;
    figure_text("gain-unsprung", "course", "imperial", text, sizeof text);
    has(text, "Wus = ", "imperial");
    lacks(text, " kg", "imperial");
    figure_text("gain-unsprung", "course", "si", text, sizeof text);
    has(text, "mus = ", "SI");
    lacks(text, "Wus = ", "SI");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_road_title_speed),
        cmocka_unit_test(lmv_labels),
        cmocka_unit_test(unsprung_family_legend),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
