/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quarter-car figures through the whole pipeline (build, layout, render) for the built-in
 * vehicles they apply to: each renders at the standard size without chart warnings, is not a
 * blank image, and renders to the same pixels twice. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <string.h>

#include "figures/fig_quarter.h"
#include "flatride/dataset.h"
#include "flatride/image.h"
#include "flatride/pipeline.h"
#include "flatride/render.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"

static int n_warnings;

static void on_warning(void *ctx, const char *line)
{
    (void)ctx;
    print_message("warning: %s\n", line);
    n_warnings++;
}

static int distinct_colours(const fr_image *img)
{
    /* a blank or single-colour image has 1; a chart has many */
    int n = 0;
    uint32_t seen[64];
    for (int y = 0; y < img->height_px && n < 64; y += 7)
        for (int x = 0; x < img->width_px && n < 64; x += 5) {
            const uint8_t *p = fr_image_at(img, x, y);
            uint32_t c = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
            int known = 0;
            for (int i = 0; i < n; i++)
                known |= seen[i] == c;
            if (!known)
                seen[n++] = c;
        }
    return n;
}

static void render_all(void **state)
{
    (void)state;
    fr_error err;
    fr_error_clear(&err);
    fr_renderer_options o = {.fonts_dir = FLATRIDE_STAGE_DATA_DIR "/fonts"};
    fr_renderer *r = fr_renderer_create(&o, &err);
    if (!r) {
        print_message("no renderer (%s): skipped\n", err.message);
        skip();
    }
    fr_image *img = fr_image_create(16, 16, &err), *again = fr_image_create(16, 16, &err);
    assert_non_null(img);
    static const char *const vehicles[] = {"course", "slide28", "clio"};
    size_t n = 0;
    const fr_figure_def *defs = fr_figures_part_quarter(&n);
    int rendered = 0;
    for (size_t vi = 0; vi < sizeof vehicles / sizeof vehicles[0]; vi++) {
        fr_vehicle *v = fr_vehicle_load_builtin(vehicles[vi], &err);
        assert_non_null(v);
        for (size_t i = 0; i < n; i++) {
            const fr_figure_def *d = &defs[i];
            if (d->kind != FR_ITEM_FIGURE)
                continue;
            if (d->applies && d->applies(v, NULL) != FR_OK)
                continue;
            fr_item_request rq = {.def = d, .vehicle = v};
            fr_dataset *ds = NULL;
            n_warnings = 0;
            fr_error_clear(&err);
            if (fr_item_produce(r, &rq, img, &ds, on_warning, NULL, NULL, &err) != FR_OK) {
                print_error("%s / %s: %s\n", d->name, vehicles[vi], err.message);
                fail();
            }
            assert_int_equal(n_warnings, 0);
            assert_int_equal(img->width_px, d->width_lpx);
            assert_int_equal(img->height_px, d->height_lpx); /* at scale 1 */
            assert_true(distinct_colours(img) > 8);
            fr_dataset_destroy(ds);
            ds = NULL;
            assert_int_equal(fr_item_produce(r, &rq, again, &ds, NULL, NULL, NULL, &err), FR_OK);
            assert_memory_equal(img->pixels, again->pixels,
                                img->stride_bytes * (size_t)img->height_px);
            fr_dataset_destroy(ds);
            rendered++;
        }
        fr_vehicle_destroy(v);
    }
    print_message("%d quarter-car figures rendered\n", rendered);
    assert_true(rendered >= 13 + 13 + 3);
    fr_image_destroy(img);
    fr_image_destroy(again);
    fr_renderer_destroy(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(render_all),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
