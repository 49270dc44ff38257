/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The display-list hash: what a figure asks the renderer to draw, hashed at a resolution
 * that does not depend on the CPU, compiler or renderer, so that it can be compared on any
 * machine (the pixel hash only where the renderer fingerprint matches).
 *
 * Message: "flatride-dl 1\n", then little-endian 32-bit integers: width, height, background
 * colour, and per command its kind, clip (flag and rectangle), and
 *   stroke: width, colour, dash count and lengths, snap, closed, n, points;
 *   fill:   colour, n, points;
 *   text:   size, colour, font, anchor, rotation, position, byte length, then the UTF-8 bytes.
 * Lengths and coordinates are in 1/256 px (rounded to nearest, ties away from zero, clamped
 * to +-2^31 - 1; a NaN break in a polyline is INT32_MIN), colours as 0xRRGGBBAA. Cost: about
 * 8 bytes hashed per point (well under a millisecond for a figure's display list).
 */
#include <math.h>
#include <string.h>

#include "check_private.h"
#include "flatride/draw.h"

typedef struct hbuf {
    fr_sha256 h;
    uint8_t buf[4096];
    size_t n;
} hbuf;

static void flush(hbuf *b)
{
    fr_sha256_update(&b->h, b->buf, b->n);
    b->n = 0;
}

static void put_i32(hbuf *b, int32_t v)
{
    if (b->n + 4 > sizeof b->buf)
        flush(b);
    uint32_t u = (uint32_t)v;
    uint8_t *p = b->buf + b->n;
    p[0] = (uint8_t)u, p[1] = (uint8_t)(u >> 8), p[2] = (uint8_t)(u >> 16), p[3] = (uint8_t)(u >> 24);
    b->n += 4;
}

static void put_i64(hbuf *b, int64_t v)
{
    put_i32(b, (int32_t)(v > INT32_MAX ? INT32_MAX : v < INT32_MIN + 1 ? INT32_MIN + 1 : v));
}

/* 1/256 px; values beyond +-8 million px (never in a figure) saturate. */
static void put_px(hbuf *b, float v)
{
    if (isnan(v)) {
        put_i32(b, INT32_MIN);
        return;
    }
    double s = (double)v * 256.0;
    const double lim = (double)INT32_MAX;
    s = s > lim ? lim : s < -lim ? -lim : s;
    put_i32(b, (int32_t)round(s));
}

static void put_rgba(hbuf *b, fr_rgba c)
{
    put_i32(b, (int32_t)(((uint32_t)c.r << 24) | ((uint32_t)c.g << 16) | ((uint32_t)c.b << 8) |
                         c.a));
}

static void put_bytes(hbuf *b, const char *s, size_t n)
{
    put_i64(b, (int64_t)n);
    flush(b);
    fr_sha256_update(&b->h, s, n);
}

static void put_points(hbuf *b, const float *xy, size_t n)
{
    put_i64(b, (int64_t)n);
    for (size_t i = 0; i < 2 * n; i++)
        put_px(b, xy[i]);
}

fr_status fr_check_drawlist_sha256(const fr_drawlist *dl, char hex[FR_SHA256_HEX],
                                   fr_error *err)
{
    if (!dl)
        return fr_error_set(err, FR_ERR_INPUT, "display-list hash: no display list");
    if (fr_drawlist_status(dl, err) != FR_OK)
        return err ? err->status : FR_ERR_INPUT;
    hbuf b;
    fr_sha256_init(&b.h);
    fr_sha256_update(&b.h, "flatride-dl 1\n", 14);
    b.n = 0;
    put_i64(&b, fr_drawlist_width(dl));
    put_i64(&b, fr_drawlist_height(dl));
    put_rgba(&b, fr_drawlist_background(dl));
    for (size_t i = 0, n = fr_drawlist_count(dl); i < n; i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        put_i64(&b, (int64_t)c.kind);
        put_i64(&b, c.clipped);
        if (c.clipped) {
            put_px(&b, c.clip.x0);
            put_px(&b, c.clip.y0);
            put_px(&b, c.clip.x1);
            put_px(&b, c.clip.y1);
        }
        switch (c.kind) {
        case FR_DRAW_STROKE:
            put_px(&b, c.stroke.width_px);
            put_rgba(&b, c.stroke.color);
            put_i64(&b, c.stroke.n_dash);
            for (int k = 0; k < c.stroke.n_dash && k < FR_DASH_MAX; k++)
                put_px(&b, c.stroke.dash_px[k]);
            put_i64(&b, c.stroke.snap);
            put_i64(&b, c.stroke.closed);
            put_points(&b, c.xy_px, c.n_points);
            break;
        case FR_DRAW_FILL:
            put_rgba(&b, c.fill);
            put_points(&b, c.xy_px, c.n_points);
            break;
        case FR_DRAW_TEXT:
            put_px(&b, c.text_style.size_px);
            put_rgba(&b, c.text_style.color);
            put_i64(&b, (int64_t)c.text_style.font);
            put_i64(&b, c.text_style.anchor);
            put_i64(&b, c.text_style.rotation_deg);
            put_px(&b, c.xy_px[0]);
            put_px(&b, c.xy_px[1]);
            put_bytes(&b, c.text ? c.text : "", c.text ? strlen(c.text) : 0);
            break;
        }
    }
    flush(&b);
    fr_sha256_final_hex(&b.h, hex);
    return FR_OK;
}
