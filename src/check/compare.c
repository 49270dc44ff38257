/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tolerance comparison of two images and the diff picture that shows where they differ. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check_private.h"

fr_check_thresholds fr_check_thresholds_default(void)
{
    fr_check_thresholds t = {.max_rms = 2.0,
                             .min_ssim = 0.99,
                             .min_window_ssim = 0.50,
                             .pixel_tolerance = 16};
    return t;
}

static int channel_diff(const uint8_t *pa, const uint8_t *pb)
{
    int m = 0;
    for (int c = 0; c < 3; c++) {
        int d = abs((int)pa[c] - (int)pb[c]);
        if (d > m)
            m = d;
    }
    return m;
}

static fr_status check_pair(const fr_check_image *a, const fr_check_image *b, fr_error *err)
{
    fr_status st = fr_check_image_valid(a, "baseline image", err);
    if (st == FR_OK)
        st = fr_check_image_valid(b, "new image", err);
    return st;
}

fr_status fr_check_compare(const fr_check_image *baseline, const fr_check_image *new_img,
                           const fr_check_thresholds *limits, fr_check_comparison *out,
                           fr_error *err)
{
    memset(out, 0, sizeof *out);
    fr_status st = check_pair(baseline, new_img, err);
    if (st != FR_OK)
        return st;
    fr_check_thresholds lim = limits ? *limits : fr_check_thresholds_default();
    out->baseline_width_px = baseline->width_px;
    out->baseline_height_px = baseline->height_px;
    out->new_width_px = new_img->width_px;
    out->new_height_px = new_img->height_px;
    if (baseline->width_px != new_img->width_px || baseline->height_px != new_img->height_px)
        return FR_OK; /* same_size = false, passed = false */
    out->same_size = true;

    const int w = baseline->width_px, h = baseline->height_px;
    /* Integer sum of squares: exact, so the RMS does not depend on summation order. */
    uint64_t sum_sq = 0;
    for (int y = 0; y < h; y++) {
        const uint8_t *ra = baseline->rgb + (size_t)y * baseline->stride_bytes;
        const uint8_t *rb = new_img->rgb + (size_t)y * new_img->stride_bytes;
        for (int x = 0; x < w; x++) {
            const uint8_t *pa = ra + 3 * (size_t)x, *pb = rb + 3 * (size_t)x;
            for (int c = 0; c < 3; c++) {
                int d = (int)pa[c] - (int)pb[c];
                sum_sq += (uint64_t)(d * d);
            }
            int m = channel_diff(pa, pb);
            if (m > out->max_abs_diff)
                out->max_abs_diff = m;
            if (m > lim.pixel_tolerance)
                out->changed_px++;
        }
    }
    out->rms = sqrt((double)sum_sq / (3.0 * (double)w * (double)h));
    st = fr_check_ssim_at(baseline, new_img, &out->ssim, &out->min_window_ssim,
                          &out->min_window_x_px, &out->min_window_y_px, err);
    if (st != FR_OK)
        return st;
    out->passed = out->rms <= lim.max_rms && out->ssim >= lim.min_ssim &&
                  out->min_window_ssim >= lim.min_window_ssim;
    return FR_OK;
}

fr_status fr_check_diff_image(const fr_check_image *baseline, const fr_check_image *new_img,
                              int pixel_tolerance, uint8_t *rgb_out, fr_error *err)
{
    fr_status st = check_pair(baseline, new_img, err);
    if (st != FR_OK)
        return st;
    if (baseline->width_px != new_img->width_px || baseline->height_px != new_img->height_px)
        return fr_error_set(err, FR_ERR_INPUT, "diff image: sizes differ (%dx%d vs %dx%d)",
                            baseline->width_px, baseline->height_px, new_img->width_px,
                            new_img->height_px);
    static const uint8_t strong[3] = FR_CHECK_DIFF_STRONG, faint[3] = FR_CHECK_DIFF_FAINT;
    const int w = baseline->width_px, h = baseline->height_px;
    for (int y = 0; y < h; y++) {
        const uint8_t *ra = baseline->rgb + (size_t)y * baseline->stride_bytes;
        const uint8_t *rb = new_img->rgb + (size_t)y * new_img->stride_bytes;
        uint8_t *ro = rgb_out + (size_t)y * (size_t)w * 3;
        for (int x = 0; x < w; x++) {
            const uint8_t *pa = ra + 3 * (size_t)x, *pb = rb + 3 * (size_t)x;
            uint8_t *po = ro + 3 * (size_t)x;
            int m = channel_diff(pa, pb);
            if (m > pixel_tolerance) {
                memcpy(po, strong, 3);
            } else if (m > 0) {
                memcpy(po, faint, 3);
            } else {
                /* Faded grey: a quarter of the baseline's darkness, so the chart stays
                 * recognisable and the marks stand out. */
                double dark = 255.0 - fr_check_luma(pa);
                uint8_t v = (uint8_t)lround(255.0 - dark * 0.25);
                po[0] = po[1] = po[2] = v;
            }
        }
    }
    return FR_OK;
}
