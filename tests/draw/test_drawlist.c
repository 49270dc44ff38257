/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "flatride/draw.h"

static void sizes_are_checked(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    assert_null(fr_drawlist_create(0, 10, (fr_rgba){255, 255, 255, 255}, &e));
    assert_int_equal(e.status, FR_ERR_LIMIT);
    fr_error_clear(&e);
    assert_null(fr_drawlist_create(16385, 10, (fr_rgba){255, 255, 255, 255}, &e));
    fr_drawlist_destroy(NULL);
}

static void commands_are_copied(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_drawlist *dl = fr_drawlist_create(100, 50, (fr_rgba){1, 2, 3, 0}, &e);
    assert_non_null(dl);
    assert_int_equal(fr_drawlist_background(dl).a, 255);
    float xy[4] = {0, 0, 10, 10};
    fr_stroke_style s = {.width_px = 1, .color = {0, 0, 0, 255}};
    fr_drawlist_clip(dl, (fr_rect_px){1, 2, 3, 4});
    fr_drawlist_stroke(dl, xy, 2, &s);
    xy[0] = 99; /* the list holds its own copy */
    fr_drawlist_clip_none(dl);
    char label[] = "Gain";
    fr_text_style ts = {.size_px = 12, .color = {0, 0, 0, 255}};
    fr_drawlist_text(dl, label, 5, 6, &ts);
    label[0] = 'X';
    for (int i = 0; i < 1000; i++) /* force arena growth */
        fr_drawlist_stroke(dl, xy, 2, &s);
    assert_int_equal(fr_drawlist_count(dl), 1002);
    fr_draw_cmd c0 = fr_drawlist_get(dl, 0);
    assert_true(c0.clipped);
    assert_true(c0.xy_px[0] == 0.0f);
    fr_draw_cmd c1 = fr_drawlist_get(dl, 1);
    assert_false(c1.clipped);
    assert_string_equal(c1.text, "Gain");
    assert_int_equal(fr_drawlist_status(dl, &e), FR_OK);
    fr_text_style bad = ts;
    bad.rotation_deg = 45;
    fr_drawlist_text(dl, "x", 0, 0, &bad);
    assert_int_equal(fr_drawlist_status(dl, &e), FR_ERR_INPUT);
    fr_drawlist_destroy(dl);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sizes_are_checked),
        cmocka_unit_test(commands_are_copied),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
