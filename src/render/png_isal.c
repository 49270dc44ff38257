/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The PNG writer figures use: our own row filter and chunks around ISA-L's igzip, which
 * deflates the flat colours of a chart about six times faster than zlib's fastest setting
 * (level 1, Z_RLE) and a little smaller (numbers in png.c). libpng still reads PNGs and
 * writes with zlib when asked (bench_render's table). The file is a plain PNG: signature,
 * IHDR, one IDAT holding one zlib stream, IEND.
 */
#include <isa-l/crc.h>
#include <isa-l/igzip_lib.h>
#include <png.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "png_internal.h"

enum {
    STRIPE_ROWS = 16,      /* rows filtered and handed to igzip at a time (~77 kB at 1600 px) */
    HEADER_BYTES = 8 + 25 + 8, /* signature, IHDR chunk, IDAT length and type */
    TRAILER_BYTES = 4 + 12,    /* IDAT CRC, IEND chunk */
};

typedef struct outbuf {
    uint8_t *data;
    size_t len, cap;
} outbuf;

static int outbuf_reserve(outbuf *o, size_t more)
{
    if (o->len + more <= o->cap)
        return 1;
    size_t c = o->cap ? o->cap : 65536;
    while (c < o->len + more)
        c *= 2;
    uint8_t *p = realloc(o->data, c);
    if (!p)
        return 0;
    o->data = p;
    o->cap = c;
    return 1;
}

static void put_be32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

/* A PNG chunk's CRC covers its type and data: the CRC-32 of gzip, which ISA-L has. */
static uint32_t chunk_crc(const uint8_t *type_and_data, size_t n)
{
    return crc32_gzip_refl(0, type_and_data, n);
}

/* out = row - prev (mod 256) byte by byte, eight at a time: the high bit of each byte is
 * handled apart so that no borrow crosses into the next byte. */
static void filter_up(uint8_t *restrict out, const uint8_t *restrict row,
                      const uint8_t *restrict prev, size_t n)
{
    const uint64_t high = 0x8080808080808080u;
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        uint64_t a, b;
        memcpy(&a, row + i, 8);
        memcpy(&b, prev + i, 8);
        uint64_t d = ((a | high) - (b & ~high)) ^ ((a ^ ~b) & high);
        memcpy(out + i, &d, 8);
    }
    for (; i < n; i++)
        out[i] = (uint8_t)(row[i] - prev[i]);
}

/* Filters rows [y0, y1) of img into buf (filter byte + row each). */
static size_t filter_stripe(const fr_image *img, int filter, int y0, int y1, uint8_t *buf)
{
    size_t row_bytes = 3 * (size_t)img->width_px;
    uint8_t *o = buf;
    for (int y = y0; y < y1; y++) {
        const uint8_t *row = img->pixels + (size_t)y * img->stride_bytes;
        /* Up on the first row subtracts a row of zeros: the raw row, said as None. */
        if (filter == PNG_FILTER_UP && y > 0) {
            *o++ = 2;
            filter_up(o, row, row - img->stride_bytes, row_bytes);
        } else {
            *o++ = 0;
            memcpy(o, row, row_bytes);
        }
        o += row_bytes;
    }
    return (size_t)(o - buf);
}

fr_status fr_png_encode_isal(const fr_image *img, const fr_png_settings *s, uint8_t **out_png,
                             size_t *out_len, fr_error *err)
{
    if (s->zlib_level < 0 || s->zlib_level > 2)
        return fr_error_set(err, FR_ERR_USAGE, "PNG: ISA-L level %d is not 0..2", s->zlib_level);
    if (s->filters != PNG_FILTER_UP && s->filters != PNG_FILTER_NONE)
        return fr_error_set(err, FR_ERR_USAGE, "PNG: ISA-L path filters rows by Up or None only");
    size_t row_bytes = 3 * (size_t)img->width_px;
    size_t stripe_cap = STRIPE_ROWS * (row_bytes + 1);
    size_t level_buf_size = s->zlib_level == 0 ? 0
                            : s->zlib_level == 1 ? ISAL_DEF_LVL1_DEFAULT
                                                 : ISAL_DEF_LVL2_DEFAULT;
    /* Zeroed: igzip looks match candidates up in hash tables kept in level_buf and checks
     * each one, so garbage there still gives a valid stream, but not always the same one
     * (a match may point to another copy of the same bytes). Zeroed, the bytes are the same
     * run after run. */
    struct isal_zstream *z = calloc(1, sizeof *z);
    uint8_t *stripe = malloc(stripe_cap);
    uint8_t *level_buf = level_buf_size ? calloc(1, level_buf_size) : NULL;
    /* The compressed image is usually 2-4% of the raw one. */
    outbuf o = {0};
    int ok = z && stripe && (level_buf || !level_buf_size) &&
             outbuf_reserve(&o, HEADER_BYTES + (row_bytes + 1) * (size_t)img->height_px / 16);
    int zst = COMP_OK;
    if (ok) {
        static const uint8_t signature[8] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};
        memcpy(o.data, signature, 8);
        uint8_t *ihdr = o.data + 8;
        put_be32(ihdr, 13);
        memcpy(ihdr + 4, "IHDR", 4);
        put_be32(ihdr + 8, (uint32_t)img->width_px);
        put_be32(ihdr + 12, (uint32_t)img->height_px);
        ihdr[16] = 8; /* bits per sample */
        ihdr[17] = 2; /* RGB */
        ihdr[18] = ihdr[19] = ihdr[20] = 0; /* deflate, adaptive filtering, no interlace */
        put_be32(ihdr + 21, chunk_crc(ihdr + 4, 17));
        memcpy(o.data + 8 + 25 + 4, "IDAT", 4);
        o.len = HEADER_BYTES;

        isal_deflate_init(z);
        z->gzip_flag = IGZIP_ZLIB;
        z->level = (uint32_t)s->zlib_level;
        z->level_buf = level_buf;
        z->level_buf_size = (uint32_t)level_buf_size;
        z->flush = NO_FLUSH;
        for (int y0 = 0; ok && y0 < img->height_px; y0 += STRIPE_ROWS) {
            int y1 = y0 + STRIPE_ROWS < img->height_px ? y0 + STRIPE_ROWS : img->height_px;
            z->next_in = stripe;
            z->avail_in = (uint32_t)filter_stripe(img, s->filters, y0, y1, stripe);
            z->end_of_stream = y1 == img->height_px;
            do {
                if (!outbuf_reserve(&o, 65536)) {
                    ok = 0;
                    break;
                }
                z->next_out = o.data + o.len;
                z->avail_out = (uint32_t)(o.cap - o.len);
                zst = isal_deflate(z);
                o.len = o.cap - z->avail_out;
                if (zst != COMP_OK)
                    ok = 0;
            } while (ok && (z->avail_in > 0 ||
                            (z->end_of_stream && z->internal_state.state != ZSTATE_END)));
        }
    }
    if (ok && o.len - HEADER_BYTES > 0x7fffffffu)
        ok = 0; /* a PNG chunk holds at most 2^31 - 1 bytes (not reachable at 16384 px) */
    if (ok && outbuf_reserve(&o, TRAILER_BYTES)) {
        size_t idat_len = o.len - HEADER_BYTES;
        put_be32(o.data + 8 + 25, (uint32_t)idat_len);
        put_be32(o.data + o.len, chunk_crc(o.data + 8 + 25 + 4, 4 + idat_len));
        static const uint8_t iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
        memcpy(o.data + o.len + 4, iend, 12);
        o.len += TRAILER_BYTES;
    } else {
        ok = 0;
    }
    free(level_buf);
    free(stripe);
    free(z);
    if (!ok) {
        free(o.data);
        if (zst != COMP_OK)
            return fr_error_set(err, FR_ERR_IO, "PNG encoding failed: igzip error %d", zst);
        return fr_error_set(err, FR_ERR_NOMEM, "PNG: out of memory");
    }
    *out_png = o.data;
    *out_len = o.len;
    return FR_OK;
}
