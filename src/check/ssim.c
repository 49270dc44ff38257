/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004) of the luma of two images:
 * Gaussian 11x11 window (sigma 1.5) over every position where it fits, K1 0.01, K2 0.03,
 * L 255, mean over the positions. The window is separable, so each statistic is filtered
 * along the row and then down a ring of the last 11 filtered rows: memory is O(width) and
 * time O(22 * pixels) instead of O(121 * pixels).
 */
#include <math.h>
#include <stdlib.h>

#include "check_private.h"

enum { WIN = 11, STATS = 5 };

static const double K1 = 0.01, K2 = 0.03, L = 255.0;

static void gaussian_weights(double g[WIN])
{
    const double sigma = 1.5;
    double sum = 0;
    for (int i = 0; i < WIN; i++) {
        double d = i - (WIN - 1) / 2;
        g[i] = exp(-d * d / (2 * sigma * sigma));
        sum += g[i];
    }
    for (int i = 0; i < WIN; i++)
        g[i] /= sum;
}

/* SSIM of one window from its weighted moments. Exactly symmetric in a and b: every
 * operation pairs the two images commutatively. */
static double ssim_of(double mu_a, double mu_b, double ex_aa, double ex_bb, double ex_ab)
{
    const double c1 = (K1 * L) * (K1 * L), c2 = (K2 * L) * (K2 * L);
    double var_a = ex_aa - mu_a * mu_a, var_b = ex_bb - mu_b * mu_b;
    double cov = ex_ab - mu_a * mu_b;
    /* Rounding can leave a tiny negative variance on flat areas. */
    if (var_a < 0)
        var_a = 0;
    if (var_b < 0)
        var_b = 0;
    return ((2 * mu_a * mu_b + c1) * (2 * cov + c2)) /
           ((mu_a * mu_a + mu_b * mu_b + c1) * (var_a + var_b + c2));
}

static void luma_row(const fr_check_image *img, int y, double *out)
{
    const uint8_t *p = img->rgb + (size_t)y * img->stride_bytes;
    for (int x = 0; x < img->width_px; x++)
        out[x] = fr_check_luma(p + 3 * (size_t)x);
}

/* Images smaller than a window: one unweighted window over everything. */
static fr_status ssim_global(const fr_check_image *a, const fr_check_image *b, double *mean,
                             double *min_window, fr_error *err)
{
    double *ra = malloc(sizeof(double) * (size_t)a->width_px * 2);
    if (!ra)
        return fr_error_set(err, FR_ERR_NOMEM, "SSIM: out of memory");
    double *rb = ra + a->width_px;
    double s[STATS] = {0};
    for (int y = 0; y < a->height_px; y++) {
        luma_row(a, y, ra);
        luma_row(b, y, rb);
        for (int x = 0; x < a->width_px; x++) {
            s[0] += ra[x];
            s[1] += rb[x];
            s[2] += ra[x] * ra[x];
            s[3] += rb[x] * rb[x];
            s[4] += ra[x] * rb[x];
        }
    }
    free(ra);
    double n = (double)a->width_px * a->height_px;
    double v = ssim_of(s[0] / n, s[1] / n, s[2] / n, s[3] / n, s[4] / n);
    *mean = v;
    if (min_window)
        *min_window = v;
    return FR_OK;
}

typedef struct ssim_work {
    double *luma_a, *luma_b;   /* one row each, width */
    double *ring;              /* WIN rows x STATS x out_w horizontally filtered moments */
} ssim_work;

static fr_status ssim_windows(const fr_check_image *a, const fr_check_image *b,
                              double *mean, double *min_window, int *min_x, int *min_y,
                              fr_error *err)
{
    const int w = a->width_px, h = a->height_px, out_w = w - WIN + 1;
    double g[WIN];
    gaussian_weights(g);
    ssim_work wk;
    wk.luma_a = malloc(sizeof(double) * (size_t)w * 2);
    wk.ring = malloc(sizeof(double) * (size_t)WIN * STATS * (size_t)out_w);
    if (!wk.luma_a || !wk.ring) {
        free(wk.luma_a);
        free(wk.ring);
        return fr_error_set(err, FR_ERR_NOMEM, "SSIM: out of memory");
    }
    wk.luma_b = wk.luma_a + w;

    double sum = 0, worst = INFINITY;
    int worst_x = 0, worst_y = 0;
    for (int y = 0; y < h; y++) {
        luma_row(a, y, wk.luma_a);
        luma_row(b, y, wk.luma_b);
        double *row = wk.ring + (size_t)(y % WIN) * STATS * out_w;
        for (int x = 0; x < out_w; x++) {
            double s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0;
            for (int k = 0; k < WIN; k++) {
                double va = wk.luma_a[x + k], vb = wk.luma_b[x + k];
                s0 += g[k] * va;
                s1 += g[k] * vb;
                s2 += g[k] * va * va;
                s3 += g[k] * vb * vb;
                s4 += g[k] * (va * vb); /* grouped so a<->b is exact */
            }
            row[x] = s0;
            row[out_w + x] = s1;
            row[2 * out_w + x] = s2;
            row[3 * out_w + x] = s3;
            row[4 * out_w + x] = s4;
        }
        if (y < WIN - 1)
            continue;
        int top = y - (WIN - 1);
        for (int x = 0; x < out_w; x++) {
            double m[STATS] = {0};
            for (int k = 0; k < WIN; k++) {
                const double *r = wk.ring + (size_t)((top + k) % WIN) * STATS * out_w;
                for (int s = 0; s < STATS; s++)
                    m[s] += g[k] * r[(size_t)s * out_w + x];
            }
            double v = ssim_of(m[0], m[1], m[2], m[3], m[4]);
            sum += v;
            if (v < worst) {
                worst = v;
                worst_x = x + WIN / 2;
                worst_y = top + WIN / 2;
            }
        }
    }
    free(wk.luma_a);
    free(wk.ring);
    *mean = sum / ((double)out_w * (h - WIN + 1));
    if (min_window)
        *min_window = worst;
    if (min_x)
        *min_x = worst_x;
    if (min_y)
        *min_y = worst_y;
    return FR_OK;
}

fr_status fr_check_ssim_at(const fr_check_image *a, const fr_check_image *b, double *mean,
                           double *min_window, int *min_x, int *min_y, fr_error *err)
{
    fr_status st = fr_check_image_valid(a, "SSIM", err);
    if (st == FR_OK)
        st = fr_check_image_valid(b, "SSIM", err);
    if (st != FR_OK)
        return st;
    if (a->width_px != b->width_px || a->height_px != b->height_px)
        return fr_error_set(err, FR_ERR_INPUT, "SSIM: sizes differ (%dx%d vs %dx%d)",
                            a->width_px, a->height_px, b->width_px, b->height_px);
    if (a->width_px < WIN || a->height_px < WIN) {
        if (min_x)
            *min_x = a->width_px / 2;
        if (min_y)
            *min_y = a->height_px / 2;
        return ssim_global(a, b, mean, min_window, err);
    }
    return ssim_windows(a, b, mean, min_window, min_x, min_y, err);
}

fr_status fr_check_ssim(const fr_check_image *a, const fr_check_image *b, double *mean,
                        double *min_window, fr_error *err)
{
    return fr_check_ssim_at(a, b, mean, min_window, NULL, NULL, err);
}
