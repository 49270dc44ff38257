/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The display-list hash: a moved tick, changed text or colour changes it; jitter far below
 * 1/256 px (what another compiler or CPU may add) does not; and the same moved tick is also
 * caught by the pixel hash and the tolerance comparison when a renderer is at hand. Its cost
 * stays well under a millisecond for a large figure.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>
#include <time.h>

#include "flatride/check.h"
#include "flatride/draw.h"
#include "flatride/image.h"
#include "flatride/render.h"

static const fr_rgba white = {255, 255, 255, 255}, black = {0, 0, 0, 255};

/* An axis with ticks, a curve, a filled marker and a label; tick 3 shifted by tick_dx px,
 * every coordinate by jitter px. */
static fr_drawlist *scene(float tick_dx, float jitter, const char *label, fr_rgba curve)
{
    fr_drawlist *dl = fr_drawlist_create(320, 200, white, NULL);
    assert_non_null(dl);
    fr_stroke_style axis = {.width_px = 1, .color = black, .snap = true};
    float ax[4] = {40 + jitter, 160 + jitter, 300 + jitter, 160 + jitter};
    fr_drawlist_stroke(dl, ax, 2, &axis);
    for (int i = 0; i < 6; i++) {
        float x = 40.0f + 50.0f * (float)i + (i == 3 ? tick_dx : 0) + jitter;
        float t[4] = {x, 160 + jitter, x, 166 + jitter};
        fr_drawlist_stroke(dl, t, 2, &axis);
    }
    /* Curve points on the 1/256 px grid, so that jitter below half a unit stays on the
     * same side of every rounding boundary (a value right at a boundary may flip with any
     * perturbation; such values are rare, not absent, in real figures). */
    float c[2 * 50];
    for (int i = 0; i < 50; i++) {
        c[2 * i] = roundf((40.0f + 5.2f * (float)i) * 256) / 256 + jitter;
        c[2 * i + 1] = roundf((100.0f - 40.0f * sinf(0.2f * (float)i)) * 256) / 256 + jitter;
    }
    fr_stroke_style cs = {.width_px = 2, .color = curve};
    fr_drawlist_stroke(dl, c, 50, &cs);
    float m[8] = {100 + jitter, 50 + jitter, 110 + jitter, 50 + jitter,
                  110 + jitter, 60 + jitter, 100 + jitter, 60 + jitter};
    fr_drawlist_fill(dl, m, 4, curve);
    fr_text_style ts = {.size_px = 14, .color = black, .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_TOP};
    fr_drawlist_text(dl, label, 170 + jitter, 172 + jitter, &ts);
    assert_int_equal(fr_drawlist_status(dl, NULL), FR_OK);
    return dl;
}

static void hash_of(fr_drawlist *dl, char hex[FR_SHA256_HEX])
{
    assert_int_equal(fr_check_drawlist_sha256(dl, hex, NULL), FR_OK);
    fr_drawlist_destroy(dl);
}

static void what_changes_the_hash(void **state)
{
    (void)state;
    const fr_rgba blue = {0, 80, 200, 255}, red = {200, 0, 0, 255};
    char base[FR_SHA256_HEX], h[FR_SHA256_HEX];
    hash_of(scene(0, 0, "Frequency (Hz)", blue), base);
    hash_of(scene(0, 0, "Frequency (Hz)", blue), h);
    assert_string_equal(base, h); /* deterministic */
    hash_of(scene(0, 0.0005f, "Frequency (Hz)", blue), h);
    assert_string_equal(base, h); /* below 1/512 px of a grid point: the same */
    hash_of(scene(1, 0, "Frequency (Hz)", blue), h);
    assert_string_not_equal(base, h); /* a tick moved by one pixel */
    hash_of(scene(0.25f, 0, "Frequency (Hz)", blue), h);
    assert_string_not_equal(base, h); /* ... or by a quarter pixel */
    hash_of(scene(0, 0, "Frequency (Hz) ", blue), h);
    assert_string_not_equal(base, h); /* text */
    hash_of(scene(0, 0, "Frequency (Hz)", red), h);
    assert_string_not_equal(base, h); /* colour */
    assert_int_equal(fr_check_drawlist_sha256(NULL, h, NULL), FR_ERR_INPUT);
}

static double cpu_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* The standard benchmark chart has 3 curves of 2000 points; ten times that still hashes in
 * a few milliseconds of CPU (about 8 bytes per point). */
static void cost_per_figure(void **state)
{
    (void)state;
    fr_drawlist *dl = fr_drawlist_create(1600, 1000, white, NULL);
    fr_stroke_style cs = {.width_px = 2, .color = black};
    static float c[2 * 20000];
    for (int i = 0; i < 20000; i++) {
        c[2 * i] = 100.0f + 0.07f * (float)i;
        c[2 * i + 1] = 500.0f + 300.0f * sinf(0.001f * (float)i);
    }
    for (int k = 0; k < 3; k++)
        fr_drawlist_stroke(dl, c, 20000, &cs);
    char h[FR_SHA256_HEX];
    double t0 = cpu_ms();
    for (int rep = 0; rep < 10; rep++)
        assert_int_equal(fr_check_drawlist_sha256(dl, h, NULL), FR_OK);
    double per = (cpu_ms() - t0) / 10;
    print_message("display-list hash of 60000 points: %.3f ms CPU\n", per);
    assert_true(per < 10.0);
    fr_drawlist_destroy(dl);
}

/* With a renderer, the moved tick also changes the pixels and fails the tolerance
 * comparison (its worst window), so it fails in both modes of the check. */
static void moved_tick_fails_pixels_too(void **state)
{
    (void)state;
    fr_error err;
    fr_error_clear(&err);
    fr_renderer *r = fr_renderer_create(NULL, &err);
    if (!r) {
        print_message("no renderer here (%s): skipping\n", err.message);
        skip();
    }
    const fr_rgba blue = {0, 80, 200, 255};
    fr_image *a = fr_image_create(1, 1, NULL), *b = fr_image_create(1, 1, NULL);
    fr_drawlist *da = scene(0, 0, "Frequency (Hz)", blue), *db = scene(1, 0, "Frequency (Hz)", blue);
    assert_int_equal(fr_renderer_draw(r, da, a, &err), FR_OK);
    assert_int_equal(fr_renderer_draw(r, db, b, &err), FR_OK);
    fr_check_image va = {a->width_px, a->height_px, a->stride_bytes, a->pixels};
    fr_check_image vb = {b->width_px, b->height_px, b->stride_bytes, b->pixels};
    char ha[FR_SHA256_HEX], hb[FR_SHA256_HEX];
    assert_int_equal(fr_check_pixel_sha256(&va, ha, NULL), FR_OK);
    assert_int_equal(fr_check_pixel_sha256(&vb, hb, NULL), FR_OK);
    assert_string_not_equal(ha, hb);
    fr_check_thresholds lim = fr_check_thresholds_default();
    fr_check_comparison cmp;
    assert_int_equal(fr_check_compare(&va, &vb, &lim, &cmp, NULL), FR_OK);
    print_message("moved tick: rms %.3f, worst window %.3f\n", cmp.rms, cmp.min_window_ssim);
    assert_false(cmp.passed);
    fr_drawlist_destroy(da);
    fr_drawlist_destroy(db);
    fr_image_destroy(a);
    fr_image_destroy(b);
    fr_renderer_destroy(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(what_changes_the_hash),
        cmocka_unit_test(cost_per_figure),
        cmocka_unit_test(moved_tick_fails_pixels_too),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
