/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/image.h"

size_t fr_image_bytes(int width_px, int height_px, int channels)
{
    if (width_px < 1 || height_px < 1 || width_px > FR_IMAGE_MAX_SIDE_PX ||
        height_px > FR_IMAGE_MAX_SIDE_PX || channels < 1 || channels > 4)
        return 0;
    size_t w = (size_t)width_px, h = (size_t)height_px, c = (size_t)channels;
    if (w > SIZE_MAX / c || w * c > SIZE_MAX / h)
        return 0;
    return w * c * h;
}

static fr_status check_size(int width_px, int height_px, fr_error *err)
{
    if (!fr_image_bytes(width_px, height_px, 4))
        return fr_error_set(err, FR_ERR_LIMIT, "image size %dx%d px is outside 1..%d per side",
                            width_px, height_px, FR_IMAGE_MAX_SIDE_PX);
    return FR_OK;
}

fr_image *fr_image_create(int width_px, int height_px, fr_error *err)
{
    if (check_size(width_px, height_px, err) != FR_OK)
        return NULL;
    size_t n = fr_image_bytes(width_px, height_px, 3);
    fr_image *img = calloc(1, sizeof *img);
    uint8_t *px = img ? calloc(n, 1) : NULL;
    if (!px) {
        free(img);
        fr_error_set(err, FR_ERR_NOMEM, "out of memory for a %dx%d image", width_px, height_px);
        return NULL;
    }
    img->width_px = width_px;
    img->height_px = height_px;
    img->stride_bytes = 3 * (size_t)width_px;
    img->pixels = px;
    img->capacity_bytes = n;
    return img;
}

void fr_image_destroy(fr_image *img)
{
    if (!img)
        return;
    free(img->pixels);
    free(img);
}

fr_status fr_image_resize(fr_image *img, int width_px, int height_px, fr_error *err)
{
    fr_status st = check_size(width_px, height_px, err);
    if (st != FR_OK)
        return st;
    size_t n = fr_image_bytes(width_px, height_px, 3);
    if (n > img->capacity_bytes) {
        uint8_t *px = malloc(n);
        if (!px)
            return fr_error_set(err, FR_ERR_NOMEM, "out of memory for a %dx%d image", width_px,
                                height_px);
        free(img->pixels);
        img->pixels = px;
        img->capacity_bytes = n;
    }
    img->width_px = width_px;
    img->height_px = height_px;
    img->stride_bytes = 3 * (size_t)width_px;
    return FR_OK;
}
