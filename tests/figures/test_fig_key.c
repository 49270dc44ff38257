/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The colour key of `modes` is the chart's (fr_panel_add_key): at every size from 640 x 400 to
 * 1920 x 1080 every coordinate has its entry, each entry stands at least half an em clear of
 * its neighbours in its row ("■ bounce■ pitch" ran together at 800 x 500 when the figure
 * spaced them by an estimate per character, and at 640 x 400 all were left out), none touches
 * another text, and every mode keeps its name above its bar. Display lists only. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart/chart_test_util.h"
#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/vehicle.h"

static const int sizes[][2] = {{640, 400}, {800, 500}, {1600, 1000}, {1920, 1080}};

/* The models' degrees of freedom as the figure's title states them ("(7 DOF)"). */
static size_t dof_of(const char *title)
{
    const char *at = strstr(title, " DOF)");
    assert_non_null(at);
    while (at > title && at[-1] >= '0' && at[-1] <= '9')
        at--;
    return (size_t)strtoul(at, NULL, 10);
}

typedef struct key_box {
    fr_rect_px r;
    float em_px;
    const char *text;
} key_box;

static int by_row_then_x(const void *pa, const void *pb)
{
    const key_box *a = pa, *b = pb;
    if (fabsf(a->r.y0 - b->r.y0) > 1)
        return a->r.y0 < b->r.y0 ? -1 : 1;
    return a->r.x0 < b->r.x0 ? -1 : a->r.x0 > b->r.x0;
}

static void check_modes(const fr_fontset *fs, const char *vehicle, int w, int h)
{
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin(vehicle, &err);
    assert_non_null(v);
    const fr_figure_def *def = fr_catalogue_find("modes");
    assert_non_null(def);
    fr_dataset *data = fr_dataset_create("modes", vehicle);
    fr_figure_request req = {.vehicle = v, .width_lpx = w, .height_lpx = h, .scale = 1};
    fr_chart *c = NULL;
    if (def->build(&req, &c, data, &err) != FR_OK)
        fail_msg("modes -v %s: %s", vehicle, err.message);
    size_t dof = dof_of(fr_chart_title(c));
    fr_drawlist *dl = test_emit(c, fs);
    key_box keys[16];
    size_t n = 0, names = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        if (cmd.kind != FR_DRAW_TEXT)
            continue;
        bool key = strncmp(cmd.text, "\xe2\x96\xa0 ", 4) == 0;
        /* a mode's name: bold in the plot, not a key entry */
        names += !key && cmd.text_style.font == FR_FONT_BOLD && cmd.clipped;
        if (!key)
            continue;
        assert_true(n < sizeof keys / sizeof keys[0]);
        keys[n++] = (key_box){test_text_box(fs, &cmd), cmd.text_style.size_px, cmd.text};
    }
    if (n != dof)
        fail_msg("modes -v %s %dx%d: %zu key entries for %zu coordinates", vehicle, w, h, n, dof);
    /* the key takes no room the names need: every mode keeps its name above its bar */
    if (names != dof)
        fail_msg("modes -v %s %dx%d: %zu mode names for %zu modes", vehicle, w, h, names, dof);
    qsort(keys, n, sizeof *keys, by_row_then_x);
    for (size_t k = 1; k < n; k++) {
        if (fabsf(keys[k].r.y0 - keys[k - 1].r.y0) > 1)
            continue; /* the first of a new row */
        float gap = keys[k].r.x0 - keys[k - 1].r.x1;
        if (gap < 0.5f * keys[k].em_px)
            fail_msg("modes -v %s %dx%d: \"%s\" and \"%s\" %.1f px apart (em %.1f px)", vehicle,
                     w, h, keys[k - 1].text, keys[k].text, (double)gap,
                     (double)keys[k].em_px);
    }
    test_layout_faults f = test_layout_check(fs, dl, 0.5f, vehicle);
    assert_int_equal(f.text_text, 0);
    assert_int_equal(f.outside, 0);
    fr_drawlist_destroy(dl);
    fr_chart_destroy(c);
    fr_dataset_destroy(data);
    fr_vehicle_destroy(v);
}

static void key_entries_stand_apart(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    static const char *const vehicles[] = {"jaguar", "sedan", "lightcar", "clio"};
    for (size_t i = 0; i < sizeof vehicles / sizeof vehicles[0]; i++)
        for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++)
            check_modes(fs, vehicles[i], sizes[s][0], sizes[s][1]);
    fr_fontset_destroy(fs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(key_entries_stand_apart),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
