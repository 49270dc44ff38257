/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/image.h - an 8-bit RGB image in memory and its PNG encoding.
 *
 * Pixels are RGB8, rows top-down, row r at pixels + r * stride_bytes. The renderer fills
 * images; fr_png_write stores them as deterministic RGB PNGs (no time, text or gamma chunks:
 * the same pixels always give the same bytes); fr_png_read decodes any PNG back to RGB8.
 */
#ifndef FLATRIDE_IMAGE_H
#define FLATRIDE_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#include "flatride/status.h"

/* The largest side of any image flatride makes (display lists, charts, renders and decoded
 * PNGs alike): above 16384 px OSMesa fails silently, so every layer checks this before it
 * allocates. */
enum { FR_IMAGE_MAX_SIDE_PX = 16384 };

typedef struct fr_image {
    int width_px;        /* 1..FR_IMAGE_MAX_SIDE_PX */
    int height_px;       /* 1..FR_IMAGE_MAX_SIDE_PX */
    size_t stride_bytes; /* bytes per row (= 3 * width_px) */
    uint8_t *pixels;     /* RGB8, top row first; owned by the image */
    size_t capacity_bytes; /* allocated size of pixels (>= stride_bytes * height_px) */
} fr_image;

/* A zeroed (black) width x height image. Returns NULL and sets err (FR_ERR_LIMIT) for a side
 * outside 1..FR_IMAGE_MAX_SIDE_PX, before allocating anything; FR_ERR_NOMEM on allocation
 * failure. The caller owns the result (fr_image_destroy). */
fr_image *fr_image_create(int width_px, int height_px, fr_error *err);
void fr_image_destroy(fr_image *img); /* NULL is a no-op */

/* A new image with img's size and pixels (the caller owns it); NULL and err set
 * (FR_ERR_NOMEM) when out of memory. */
fr_image *fr_image_clone(const fr_image *img, fr_error *err);

/* Change the size of img, keeping its buffer when it is large enough (pixel contents are
 * then unspecified). Same limits as fr_image_create; on failure img is unchanged. */
fr_status fr_image_resize(fr_image *img, int width_px, int height_px, fr_error *err);

/* A thread-safe pool of images, for handing a drawn image to a writer thread and drawing
 * the next figure into a recycled one instead of copying the pixels. take returns a kept
 * image (its size and pixels those it had: resize it) or a new 1x1 one; give keeps img for a
 * later take (or frees it when the pool is full); NULL is a no-op. Destroying the pool frees
 * the images it keeps, not those taken out. */
typedef struct fr_image_pool fr_image_pool;
fr_image_pool *fr_image_pool_create(fr_error *err);
fr_image *fr_image_pool_take(fr_image_pool *p, fr_error *err);
void fr_image_pool_give(fr_image_pool *p, fr_image *img);
void fr_image_pool_destroy(fr_image_pool *p); /* NULL is a no-op */

/* Bytes needed for an RGB8 (channels = 3) or RGBA8 (4) image of that size, or 0 when a side
 * is outside 1..FR_IMAGE_MAX_SIDE_PX or the product overflows size_t. */
size_t fr_image_bytes(int width_px, int height_px, int channels);

/* Pixel (x, y) as a pointer to its 3 bytes (no bounds check). */
static inline uint8_t *fr_image_at(const fr_image *img, int x, int y)
{
    return img->pixels + (size_t)y * img->stride_bytes + 3 * (size_t)x;
}

/* Encode img as an RGB PNG into a malloc'ed buffer (*out_png, *out_len; caller frees).
 * Deflate (ISA-L level 1) and row filter (Up) are fixed, chosen by measurement (png.c). */
fr_status fr_png_encode(const fr_image *img, uint8_t **out_png, size_t *out_len, fr_error *err);

/* Write img to path as a PNG, atomically (temporary file + rename, see fileio.h): on any
 * failure the previous file, if any, is untouched and nothing half-written remains. */
fr_status fr_png_write(const char *path, const fr_image *img, fr_error *err);

/* Decode the PNG file at path (any colour type / bit depth) into a new RGB8 image (*out,
 * caller owns). A file that is not a PNG is an FR_ERR_INPUT error "path: not a PNG file". */
fr_status fr_png_read(const char *path, fr_image **out, fr_error *err);
/* The same from memory; name is used in messages. */
fr_status fr_png_decode(const void *png, size_t n_bytes, const char *name, fr_image **out,
                        fr_error *err);

#endif
