/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <png.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "flatride/fileio.h"
#include "png_internal.h"

/* Chosen by measurement: `bench_render --png` on the standard 1600x1000 chart, this machine
 * (Debian 12, zlib 1.2.13, libpng 1.6.39, 2 shared cores, median of 5; absolute times drift
 * with load, the ratios hold):
 *   level 1 default  up        13.5 ms   99.0 kB
 *   level 1 rle      up        13.1 ms   86.1 kB   <- used
 *   level 1 rle      none      11.6 ms   80.1 kB   (white charts only: flat colours other
 *                                                   than greys do not compress without Up)
 *   level 1 default  adaptive  44.9 ms   89.2 kB   (libpng's default filter choice)
 *   level 6 default  up        32.7 ms   81.0 kB   (zlib's default level)
 * Z_RLE only looks for runs, which is what a chart with a row filter consists of; it is as
 * fast as level 1 and smaller. The Up filter turns flat areas of any colour into zero runs. */
fr_png_settings fr_png_default_settings(void)
{
    fr_png_settings s = {.zlib_level = 1, .zlib_strategy = Z_RLE, .filters = PNG_FILTER_UP};
    return s;
}

typedef struct membuf {
    uint8_t *data;
    size_t len, cap;
    int failed;
} membuf;

static void mem_write(png_structp png, png_bytep data, png_size_t n)
{
    membuf *m = png_get_io_ptr(png);
    if (m->failed)
        return;
    if (m->len + n > m->cap) {
        size_t c = m->cap ? m->cap : 65536;
        while (c < m->len + n)
            c *= 2;
        uint8_t *p = realloc(m->data, c);
        if (!p) {
            m->failed = 1;
            png_error(png, "out of memory");
        }
        m->data = p;
        m->cap = c;
    }
    memcpy(m->data + m->len, data, n);
    m->len += n;
}

static void mem_flush(png_structp png) { (void)png; }

/* libpng reports errors by longjmp; keep the message for fr_error. */
typedef struct png_errctx {
    char message[256];
} png_errctx;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_errctx *e = png_get_error_ptr(png);
    snprintf(e->message, sizeof e->message, "%s", msg);
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg; /* warnings do not change the output; stay quiet */
}

fr_status fr_png_encode_with(const fr_image *img, const fr_png_settings *s, uint8_t **out_png,
                             size_t *out_len, fr_error *err)
{
    *out_png = NULL;
    *out_len = 0;
    if (!img || !img->pixels || !fr_image_bytes(img->width_px, img->height_px, 3))
        return fr_error_set(err, FR_ERR_USAGE, "PNG: no image or bad image size");
    png_errctx ectx = {{0}};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ectx, on_png_error,
                                              on_png_warning);
    if (!png)
        return fr_error_set(err, FR_ERR_NOMEM, "PNG: out of memory");
    png_infop info = png_create_info_struct(png);
    /* volatile: modified between setjmp and a possible longjmp */
    membuf *volatile mb = calloc(1, sizeof(membuf));
    png_bytep *volatile rows = malloc((size_t)img->height_px * sizeof(png_bytep));
    if (!info || !mb || !rows) {
        png_destroy_write_struct(&png, info ? &info : NULL);
        free(mb);
        free(rows);
        return fr_error_set(err, FR_ERR_NOMEM, "PNG: out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        free(mb->data);
        free(mb);
        free(rows);
        return fr_error_set(err, FR_ERR_IO, "PNG encoding failed: %s", ectx.message);
    }
    png_set_write_fn(png, mb, mem_write, mem_flush);
    png_set_IHDR(png, info, (png_uint_32)img->width_px, (png_uint_32)img->height_px, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, s->zlib_level);
    png_set_compression_strategy(png, s->zlib_strategy);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, s->filters);
    for (int y = 0; y < img->height_px; y++)
        rows[y] = img->pixels + (size_t)y * img->stride_bytes;
    png_set_rows(png, info, rows);
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, NULL);
    png_destroy_write_struct(&png, &info);
    free(rows);
    *out_png = mb->data;
    *out_len = mb->len;
    free(mb);
    return FR_OK;
}

fr_status fr_png_encode(const fr_image *img, uint8_t **out_png, size_t *out_len, fr_error *err)
{
    fr_png_settings s = fr_png_default_settings();
    return fr_png_encode_with(img, &s, out_png, out_len, err);
}

fr_status fr_png_write(const char *path, const fr_image *img, fr_error *err)
{
    uint8_t *data;
    size_t len;
    fr_status st = fr_png_encode(img, &data, &len, err);
    if (st != FR_OK)
        return st;
    st = fr_file_write_atomic(path, data, len, err);
    free(data);
    return st;
}

enum { PNG_READ_MAX_BYTES = 512u * 1024u * 1024u };

fr_status fr_png_decode(const void *data, size_t n, const char *name, fr_image **out,
                        fr_error *err)
{
    *out = NULL;
    if (n < 8 || png_sig_cmp((png_const_bytep)data, 0, 8) != 0)
        return fr_error_set(err, FR_ERR_INPUT, "%s: not a PNG file", name);
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&pi, data, n))
        return fr_error_set(err, FR_ERR_INPUT, "%s: bad PNG: %s", name, pi.message);
    if (pi.width > FR_IMAGE_MAX_SIDE_PX || pi.height > FR_IMAGE_MAX_SIDE_PX) {
        png_image_free(&pi);
        return fr_error_set(err, FR_ERR_LIMIT, "%s: PNG size %ux%u is above %d per side", name,
                            pi.width, pi.height, FR_IMAGE_MAX_SIDE_PX);
    }
    pi.format = PNG_FORMAT_RGB;
    fr_image *img = fr_image_create((int)pi.width, (int)pi.height, err);
    if (!img) {
        png_image_free(&pi);
        return err ? err->status : FR_ERR_NOMEM;
    }
    if (!png_image_finish_read(&pi, NULL, img->pixels, (png_int_32)img->stride_bytes, NULL)) {
        fr_error_set(err, FR_ERR_INPUT, "%s: bad PNG: %s", name, pi.message);
        png_image_free(&pi);
        fr_image_destroy(img);
        return FR_ERR_INPUT;
    }
    *out = img;
    return FR_OK;
}

fr_status fr_png_read(const char *path, fr_image **out, fr_error *err)
{
    *out = NULL;
    char *data;
    size_t len;
    fr_status st = fr_file_read_regular(path, PNG_READ_MAX_BYTES, &data, &len, err);
    if (st != FR_OK)
        return st;
    st = fr_png_decode(data, len, path, out, err);
    free(data);
    return st;
}
