/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Image comparison: pixel hash, RMS, SSIM and the diff image on synthetic charts. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check/synth.h"
#include "flatride/check.h"

/* cmocka 1.1 has no double comparison; print both values when it fails. */
#define assert_double_equal(a, b, eps) assert_near_impl((a), (b), (eps), #a, __FILE__, __LINE__)
static void assert_near_impl(double a, double b, double eps, const char *what, const char *file,
                             int line)
{
    if (!(fabs(a - b) <= eps)) {
        print_error("%s = %.12g, expected %.12g (+- %g)\n", what, a, b, eps);
        _fail(file, line);
    }
}

/* ---------------------------------------------------------------- pixel hash */

static void pixel_hash_known_value(void **state)
{
    (void)state;
    /* Two pixels, red then blue, padded rows: the digest of the documented message
     * "flatride-rgb8\n2 1\n" + ff0000 0000ff (computed independently with Python hashlib). */
    synth_image s = synth_new(2, 1, 7, 0x55);
    uint8_t *p = synth_at(&s, 0, 0);
    p[0] = 255, p[1] = 0, p[2] = 0, p[3] = 0, p[4] = 0, p[5] = 255;
    fr_check_image v = synth_view(&s);
    char hex[FR_SHA256_HEX];
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_check_pixel_sha256(&v, hex, &e), FR_OK);
    assert_string_equal(hex, "28aecd8c445bfc2b373fc058bcd5b0d17817bf8d8d3bd18bfa3fabf8c19bddfa");
    synth_free(&s);
}

static void pixel_hash_ignores_stride_sees_one_level(void **state)
{
    (void)state;
    synth_image a = synth_chart(120, 90, 0);
    /* The same picture with other row padding. */
    synth_image b = synth_new(120, 90, 0, 0);
    for (int y = 0; y < 90; y++)
        memcpy(synth_at(&b, 0, y), synth_at(&a, 0, y), 120 * 3);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    char ha[FR_SHA256_HEX], hb[FR_SHA256_HEX];
    assert_int_equal(fr_check_pixel_sha256(&va, ha, NULL), FR_OK);
    assert_int_equal(fr_check_pixel_sha256(&vb, hb, NULL), FR_OK);
    assert_string_equal(ha, hb);
    synth_at(&b, 60, 45)[1] ^= 1;
    assert_int_equal(fr_check_pixel_sha256(&vb, hb, NULL), FR_OK);
    assert_string_not_equal(ha, hb);
    /* Same bytes, other shape: 90x120 is not 120x90. */
    synth_image c = synth_new(90, 120, 0, 255);
    synth_image d = synth_new(120, 90, 0, 255);
    fr_check_image vc = synth_view(&c), vd = synth_view(&d);
    assert_int_equal(fr_check_pixel_sha256(&vc, ha, NULL), FR_OK);
    assert_int_equal(fr_check_pixel_sha256(&vd, hb, NULL), FR_OK);
    assert_string_not_equal(ha, hb);
    synth_free(&a);
    synth_free(&b);
    synth_free(&c);
    synth_free(&d);
}

static void invalid_views_are_errors(void **state)
{
    (void)state;
    uint8_t px[12] = {0};
    char hex[FR_SHA256_HEX];
    fr_error e;
    fr_check_image bad[] = {
        {0, 1, 3, px}, {1, 0, 3, px}, {2, 2, 5, px}, {1, 1, 3, NULL}, {-4, 1, 3, px},
        {70000, 1, 210000, px}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        fr_error_clear(&e);
        assert_int_equal(fr_check_pixel_sha256(&bad[i], hex, &e), FR_ERR_INPUT);
        assert_true(strlen(e.message) > 0);
        fr_check_comparison c;
        fr_error_clear(&e);
        assert_int_equal(fr_check_compare(&bad[i], &bad[i], NULL, &c, &e), FR_ERR_INPUT);
    }
}

/* ---------------------------------------------------------------- SSIM */

/* The textbook definition, window by window with a 2-D Gaussian: an independent route to
 * the separable, streamed implementation. */
static double ssim_reference(const fr_check_image *a, const fr_check_image *b)
{
    double wts[11][11], sum = 0;
    for (int i = 0; i < 11; i++)
        for (int j = 0; j < 11; j++) {
            double di = i - 5, dj = j - 5;
            wts[i][j] = exp(-(di * di + dj * dj) / (2 * 1.5 * 1.5));
            sum += wts[i][j];
        }
    const double c1 = pow(0.01 * 255, 2), c2 = pow(0.03 * 255, 2);
    double total = 0;
    int n = 0;
    for (int y0 = 0; y0 + 11 <= a->height_px; y0++)
        for (int x0 = 0; x0 + 11 <= a->width_px; x0++) {
            double ma = 0, mb = 0, saa = 0, sbb = 0, sab = 0;
            for (int i = 0; i < 11; i++)
                for (int j = 0; j < 11; j++) {
                    const uint8_t *pa = a->rgb + (size_t)(y0 + i) * a->stride_bytes + 3 * (size_t)(x0 + j);
                    const uint8_t *pb = b->rgb + (size_t)(y0 + i) * b->stride_bytes + 3 * (size_t)(x0 + j);
                    double la = 0.299 * pa[0] + 0.587 * pa[1] + 0.114 * pa[2];
                    double lb = 0.299 * pb[0] + 0.587 * pb[1] + 0.114 * pb[2];
                    double wt = wts[i][j] / sum;
                    ma += wt * la;
                    mb += wt * lb;
                    saa += wt * la * la;
                    sbb += wt * lb * lb;
                    sab += wt * la * lb;
                }
            double va = saa - ma * ma, vb = sbb - mb * mb, cov = sab - ma * mb;
            total += ((2 * ma * mb + c1) * (2 * cov + c2)) /
                     ((ma * ma + mb * mb + c1) * (va + vb + c2));
            n++;
        }
    return total / n;
}

static void ssim_matches_direct_definition(void **state)
{
    (void)state;
    synth_image a = synth_chart(64, 40, 0);
    synth_image b = synth_chart(64, 40, 1.3);
    synth_wobble(&b, 6, 255, 1);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    double mean = 0, worst = 0;
    assert_int_equal(fr_check_ssim(&va, &vb, &mean, &worst, NULL), FR_OK);
    double ref = ssim_reference(&va, &vb);
    assert_double_equal(mean, ref, 1e-9);
    assert_true(worst <= mean);
    assert_true(mean < 0.999); /* the pair really differs */
    synth_free(&a);
    synth_free(&b);
}

static void ssim_identical_is_one(void **state)
{
    (void)state;
    synth_image a = synth_chart(200, 150, 0);
    fr_check_image va = synth_view(&a);
    double mean = 0, worst = 0;
    assert_int_equal(fr_check_ssim(&va, &va, &mean, &worst, NULL), FR_OK);
    assert_double_equal(mean, 1.0, 1e-12);
    assert_double_equal(worst, 1.0, 1e-12);
    synth_free(&a);
}

static void ssim_flat_brightness_shift_is_luminance_term(void **state)
{
    (void)state;
    /* Flat images: no variance, so SSIM is the luminance term alone,
     * (2 mu_a mu_b + C1) / (mu_a^2 + mu_b^2 + C1). Also for the whole-image window of an
     * image smaller than 11x11. */
    const double c1 = 6.5025, expect = (2 * 100.0 * 110 + c1) / (100.0 * 100 + 110.0 * 110 + c1);
    int sizes[][2] = {{40, 30}, {5, 4}};
    for (size_t i = 0; i < 2; i++) {
        synth_image a = synth_new(sizes[i][0], sizes[i][1], 0, 100);
        synth_image b = synth_new(sizes[i][0], sizes[i][1], 3, 110);
        fr_check_image va = synth_view(&a), vb = synth_view(&b);
        double mean = 0;
        assert_int_equal(fr_check_ssim(&va, &vb, &mean, NULL, NULL), FR_OK);
        assert_double_equal(mean, expect, 1e-9);
        synth_free(&a);
        synth_free(&b);
    }
}

static void ssim_small_noise_close_to_one(void **state)
{
    (void)state;
    synth_image a = synth_chart(200, 150, 0);
    synth_image b = synth_copy(&a);
    synth_wobble(&b, 2, 255, 0); /* +-2 levels on ink and edges */
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    double mean = 0, worst = 0;
    assert_int_equal(fr_check_ssim(&va, &vb, &mean, &worst, NULL), FR_OK);
    print_message("noise +-2: ssim %.5f worst window %.4f\n", mean, worst);
    assert_true(mean > 0.995);
    assert_true(worst > 0.8);
    assert_true(mean < 1.0);
    synth_free(&a);
    synth_free(&b);
}

static void ssim_shifted_structure_much_lower(void **state)
{
    (void)state;
    /* A fine texture moved by 2 px: the structure term collapses. */
    synth_image a = synth_new(80, 60, 0, 0), b = synth_new(80, 60, 0, 0);
    for (int y = 0; y < 60; y++)
        for (int x = 0; x < 80; x++) {
            uint8_t va = (uint8_t)(127 + 120 * sin(x * 0.8) * cos(y * 0.7));
            uint8_t vb = (uint8_t)(127 + 120 * sin((x + 2) * 0.8) * cos(y * 0.7));
            memset(synth_at(&a, x, y), va, 3);
            memset(synth_at(&b, x, y), vb, 3);
        }
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    double mean = 1;
    assert_int_equal(fr_check_ssim(&va, &vb, &mean, NULL, NULL), FR_OK);
    assert_true(mean < 0.3);
    synth_free(&a);
    synth_free(&b);
}

static void ssim_and_compare_are_symmetric(void **state)
{
    (void)state;
    synth_image a = synth_chart(150, 100, 0);
    synth_image b = synth_chart(150, 100, 2.5);
    synth_wobble(&b, 3, 255, 0);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    fr_check_comparison ab, ba;
    assert_int_equal(fr_check_compare(&va, &vb, NULL, &ab, NULL), FR_OK);
    assert_int_equal(fr_check_compare(&vb, &va, NULL, &ba, NULL), FR_OK);
    /* Exactly equal, not just close. */
    assert_true(ab.ssim == ba.ssim);
    assert_true(ab.min_window_ssim == ba.min_window_ssim);
    assert_true(ab.rms == ba.rms);
    assert_int_equal(ab.changed_px, ba.changed_px);
    assert_int_equal(ab.max_abs_diff, ba.max_abs_diff);
    synth_free(&a);
    synth_free(&b);
}

static void ssim_size_mismatch_is_error(void **state)
{
    (void)state;
    synth_image a = synth_new(20, 20, 0, 255), b = synth_new(20, 21, 0, 255);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    double mean;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_check_ssim(&va, &vb, &mean, NULL, &e), FR_ERR_INPUT);
    assert_non_null(strstr(e.message, "sizes differ"));
    synth_free(&a);
    synth_free(&b);
}

/* ---------------------------------------------------------------- tolerance verdicts */

static void identical_passes_with_zero_difference(void **state)
{
    (void)state;
    synth_image a = synth_chart(200, 150, 0);
    synth_image b = synth_copy(&a);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    fr_check_comparison c;
    assert_int_equal(fr_check_compare(&va, &vb, NULL, &c, NULL), FR_OK);
    assert_true(c.same_size);
    assert_true(c.passed);
    assert_true(c.rms == 0.0);
    assert_int_equal(c.max_abs_diff, 0);
    assert_int_equal(c.changed_px, 0);
    synth_free(&a);
    synth_free(&b);
}

static void antialiasing_wobble_passes(void **state)
{
    (void)state;
    synth_image a = synth_chart(400, 300, 0);
    synth_image b = synth_copy(&a);
    synth_wobble(&b, 2, 255, 0);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    fr_check_comparison c;
    assert_int_equal(fr_check_compare(&va, &vb, NULL, &c, NULL), FR_OK);
    print_message("wobble +-2: rms %.3f ssim %.5f min window %.4f max diff %d changed %zu\n",
                  c.rms, c.ssim, c.min_window_ssim, c.max_abs_diff, c.changed_px);
    assert_true(c.passed);
    assert_int_equal(c.max_abs_diff, 2);
    assert_int_equal(c.changed_px, 0);
    assert_true(c.rms > 0);
    synth_free(&a);
    synth_free(&b);
}

static void moved_line_fails(void **state)
{
    (void)state;
    /* The same chart with the blue curve 3 px lower: a real change of a few hundred pixels in
     * 120000, which the mean SSIM alone would barely notice. */
    synth_image a = synth_chart(400, 300, 0);
    synth_image b = synth_chart(400, 300, 3);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    fr_check_comparison c;
    assert_int_equal(fr_check_compare(&va, &vb, NULL, &c, NULL), FR_OK);
    print_message("moved line: rms %.3f ssim %.5f min window %.4f at (%d,%d) changed %zu\n",
                  c.rms, c.ssim, c.min_window_ssim, c.min_window_x_px, c.min_window_y_px,
                  c.changed_px);
    assert_false(c.passed);
    assert_true(c.min_window_ssim < 0.5);
    assert_true(c.changed_px > 100);
    /* The worst window is on the curve: x within the plot, y near the curve's band. */
    assert_true(c.min_window_x_px > 20 && c.min_window_x_px < 380);
    synth_free(&a);
    synth_free(&b);
}

static void small_moved_mark_fails_on_worst_window(void **state)
{
    (void)state;
    /* A short grey tick moved by 3 px on a large white image: too small for the RMS and the
     * mean SSIM thresholds, caught by the worst window. */
    static const uint8_t grey[3] = {128, 128, 128};
    synth_image a = synth_new(400, 300, 0, 255), b = synth_new(400, 300, 0, 255);
    synth_rect(&a, 100, 150, 101, 155, grey);
    synth_rect(&b, 103, 150, 104, 155, grey);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    fr_check_comparison c;
    fr_check_thresholds t = fr_check_thresholds_default();
    assert_int_equal(fr_check_compare(&va, &vb, &t, &c, NULL), FR_OK);
    print_message("moved tick: rms %.3f ssim %.5f min window %.4f at (%d,%d)\n", c.rms, c.ssim,
                  c.min_window_ssim, c.min_window_x_px, c.min_window_y_px);
    assert_true(c.rms <= t.max_rms);
    assert_true(c.ssim >= t.min_ssim);
    assert_true(c.min_window_ssim < t.min_window_ssim);
    assert_false(c.passed);
    assert_in_range(c.min_window_x_px, 95, 110);
    assert_in_range(c.min_window_y_px, 145, 160);
    synth_free(&a);
    synth_free(&b);
}

static void removed_legend_block_fails(void **state)
{
    (void)state;
    static const uint8_t white[3] = {255, 255, 255};
    synth_image a = synth_chart(400, 300, 0);
    synth_image b = synth_copy(&a);
    synth_rect(&b, 400 - 60, 14, 400 - 26, 26, white);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    fr_check_comparison c;
    assert_int_equal(fr_check_compare(&va, &vb, NULL, &c, NULL), FR_OK);
    assert_false(c.passed);
    assert_int_equal(c.max_abs_diff, 255);
    synth_free(&a);
    synth_free(&b);
}

static void thresholds_are_honoured(void **state)
{
    (void)state;
    synth_image a = synth_chart(200, 150, 0);
    synth_image b = synth_chart(200, 150, 3);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    fr_check_thresholds loose = {.max_rms = 255, .min_ssim = -1, .min_window_ssim = -1,
                                 .pixel_tolerance = 255};
    fr_check_comparison c;
    assert_int_equal(fr_check_compare(&va, &vb, &loose, &c, NULL), FR_OK);
    assert_true(c.passed);
    assert_int_equal(c.changed_px, 0);
    fr_check_thresholds strict = fr_check_thresholds_default();
    strict.max_rms = 0;
    synth_image d = synth_copy(&a);
    synth_at(&d, 5, 5)[0] = 254;
    fr_check_image vd = synth_view(&d);
    assert_int_equal(fr_check_compare(&va, &vd, &strict, &c, NULL), FR_OK);
    assert_false(c.passed);
    synth_free(&a);
    synth_free(&b);
    synth_free(&d);
}

static void defaults_are_documented_values(void **state)
{
    (void)state;
    fr_check_thresholds t = fr_check_thresholds_default();
    assert_double_equal(t.max_rms, 2.0, 0);
    assert_double_equal(t.min_ssim, 0.99, 0);
    assert_double_equal(t.min_window_ssim, 0.50, 0);
    assert_int_equal(t.pixel_tolerance, 16);
}

static void size_mismatch_fails_without_error(void **state)
{
    (void)state;
    synth_image a = synth_new(30, 20, 0, 255), b = synth_new(31, 20, 0, 255);
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    fr_check_comparison c;
    assert_int_equal(fr_check_compare(&va, &vb, NULL, &c, NULL), FR_OK);
    assert_false(c.same_size);
    assert_false(c.passed);
    synth_free(&a);
    synth_free(&b);
}

/* ---------------------------------------------------------------- diff image */

static void diff_image_marks_changes(void **state)
{
    (void)state;
    synth_image a = synth_new(40, 30, 2, 255);
    static const uint8_t black[3] = {0, 0, 0};
    synth_rect(&a, 10, 10, 20, 20, black);
    synth_image b = synth_copy(&a);
    uint8_t *p = synth_at(&b, 15, 15); /* inside the black square: big change */
    p[0] = 200;
    p = synth_at(&b, 2, 2); /* background: small wobble */
    p[2] = 253;
    fr_check_image va = synth_view(&a), vb = synth_view(&b);
    uint8_t *out = malloc(40 * 30 * 3);
    assert_int_equal(fr_check_diff_image(&va, &vb, 16, out, NULL), FR_OK);
    static const uint8_t strong[3] = FR_CHECK_DIFF_STRONG, faint[3] = FR_CHECK_DIFF_FAINT;
    assert_memory_equal(out + (15 * 40 + 15) * 3, strong, 3);
    assert_memory_equal(out + (2 * 40 + 2) * 3, faint, 3);
    /* Unchanged: grey, the black square faded to a light grey, the background white. */
    const uint8_t *q = out + (12 * 40 + 12) * 3;
    assert_int_equal(q[0], q[1]);
    assert_int_equal(q[1], q[2]);
    assert_in_range(q[0], 180, 200);
    q = out + (25 * 40 + 30) * 3;
    assert_int_equal(q[0], 255);
    /* Different sizes: an error, not a picture. */
    synth_image c = synth_new(41, 30, 0, 255);
    fr_check_image vc = synth_view(&c);
    assert_int_equal(fr_check_diff_image(&va, &vc, 16, out, NULL), FR_ERR_INPUT);
    free(out);
    synth_free(&a);
    synth_free(&b);
    synth_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(pixel_hash_known_value),
        cmocka_unit_test(pixel_hash_ignores_stride_sees_one_level),
        cmocka_unit_test(invalid_views_are_errors),
        cmocka_unit_test(ssim_matches_direct_definition),
        cmocka_unit_test(ssim_identical_is_one),
        cmocka_unit_test(ssim_flat_brightness_shift_is_luminance_term),
        cmocka_unit_test(ssim_small_noise_close_to_one),
        cmocka_unit_test(ssim_shifted_structure_much_lower),
        cmocka_unit_test(ssim_and_compare_are_symmetric),
        cmocka_unit_test(ssim_size_mismatch_is_error),
        cmocka_unit_test(identical_passes_with_zero_difference),
        cmocka_unit_test(antialiasing_wobble_passes),
        cmocka_unit_test(moved_line_fails),
        cmocka_unit_test(small_moved_mark_fails_on_worst_window),
        cmocka_unit_test(removed_legend_block_fails),
        cmocka_unit_test(thresholds_are_honoured),
        cmocka_unit_test(defaults_are_documented_values),
        cmocka_unit_test(size_mismatch_fails_without_error),
        cmocka_unit_test(diff_image_marks_changes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
