/* SPDX-License-Identifier: GPL-3.0-or-later */
/* madvise(MADV_HUGEPAGE) is a Linux extension outside X/Open. */
#define _DEFAULT_SOURCE 1
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "flatride/image.h"

/* Pixel buffers of chart size are megabytes, and a process's first figure touches them for
 * the first time. With 4 KiB pages that is thousands of page faults (measured here: 30-40 ms
 * for a 1600x1000 RGB image); 2 MiB transparent huge pages, where the kernel offers them on
 * request, make it about a millisecond. Small buffers use plain malloc. */
enum { HUGE_PAGE_BYTES = 2 * 1024 * 1024 };

static uint8_t *alloc_pixels(size_t n, size_t *capacity)
{
    if (n >= HUGE_PAGE_BYTES) {
        /* Aligned, so that the whole huge pages of the buffer are huge pages, but not rounded
         * up: a 1600x1000 image (4.8 MB) would hold 6 MB, and the report keeps three. */
        void *p = NULL;
        if (posix_memalign(&p, HUGE_PAGE_BYTES, n) == 0) {
#ifdef MADV_HUGEPAGE
            size_t whole = n / HUGE_PAGE_BYTES * HUGE_PAGE_BYTES;
            (void)madvise(p, whole, MADV_HUGEPAGE); /* advice only: failure is harmless */
#endif
            *capacity = n;
            return p;
        }
    }
    *capacity = n;
    return malloc(n);
}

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
    size_t n = fr_image_bytes(width_px, height_px, 3), cap = 0;
    fr_image *img = calloc(1, sizeof *img);
    uint8_t *px = img ? alloc_pixels(n, &cap) : NULL;
    if (!px) {
        free(img);
        fr_error_set(err, FR_ERR_NOMEM, "out of memory for a %dx%d image", width_px, height_px);
        return NULL;
    }
    img->width_px = width_px;
    img->height_px = height_px;
    img->stride_bytes = 3 * (size_t)width_px;
    memset(px, 0, n);
    img->pixels = px;
    img->capacity_bytes = cap;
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
        size_t cap = 0;
        uint8_t *px = alloc_pixels(n, &cap);
        if (!px)
            return fr_error_set(err, FR_ERR_NOMEM, "out of memory for a %dx%d image", width_px,
                                height_px);
        free(img->pixels);
        img->pixels = px;
        img->capacity_bytes = cap;
    }
    img->width_px = width_px;
    img->height_px = height_px;
    img->stride_bytes = 3 * (size_t)width_px;
    return FR_OK;
}

fr_image *fr_image_clone(const fr_image *img, fr_error *err)
{
    fr_image *copy = fr_image_create(img->width_px, img->height_px, err);
    if (!copy)
        return NULL;
    for (int y = 0; y < img->height_px; y++)
        memcpy(fr_image_at(copy, 0, y), fr_image_at(img, 0, y), 3 * (size_t)img->width_px);
    return copy;
}
