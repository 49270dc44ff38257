/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The pixel hash: of the decoded picture, independent of stride and PNG encoding. */
#include <stdio.h>

#include "check_private.h"

fr_status fr_check_image_valid(const fr_check_image *img, const char *what, fr_error *err)
{
    if (!img || !img->rgb)
        return fr_error_set(err, FR_ERR_INPUT, "%s: no pixels", what);
    /* 65535 per side keeps width*height*3 far from overflow on any size_t >= 32 bits and is
     * well above the renderer's own limit. */
    if (img->width_px < 1 || img->height_px < 1 || img->width_px > 65535 ||
        img->height_px > 65535)
        return fr_error_set(err, FR_ERR_INPUT, "%s: invalid size %dx%d", what, img->width_px,
                            img->height_px);
    if (img->stride_bytes < (size_t)img->width_px * 3)
        return fr_error_set(err, FR_ERR_INPUT, "%s: stride %zu < 3 * width %d", what,
                            img->stride_bytes, img->width_px);
    return FR_OK;
}

fr_status fr_check_pixel_sha256(const fr_check_image *img, char hex[FR_SHA256_HEX],
                                fr_error *err)
{
    fr_status st = fr_check_image_valid(img, "pixel hash", err);
    if (st != FR_OK)
        return st;
    char header[64];
    int n = snprintf(header, sizeof header, "flatride-rgb8\n%d %d\n", img->width_px,
                     img->height_px);
    fr_sha256 h;
    fr_sha256_init(&h);
    fr_sha256_update(&h, header, (size_t)n);
    size_t row_bytes = (size_t)img->width_px * 3;
    for (int y = 0; y < img->height_px; y++)
        fr_sha256_update(&h, img->rgb + (size_t)y * img->stride_bytes, row_bytes);
    fr_sha256_final_hex(&h, hex);
    return FR_OK;
}
