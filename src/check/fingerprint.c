/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The check's renderer fingerprint: the renderer's own line (what it is) plus the hash of a
 * small probe render (what it draws). The probe has one of every kind of primitive the
 * renderer has a code path for - a snapped 1-px line, a thick anti-aliased curve with round
 * and butt ends, a dashed line, a small and a large rectangle, a convex polygon (fringe), a
 * concave one (stencil), regular, bold and rotated text - so a rasteriser that draws
 * differently is detected by its pixels even when its version strings are unchanged. Costs
 * one 200x120 render per check run (a few ms); other commands never draw it.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_private.h"
#include "flatride/draw.h"
#include "flatride/image.h"
#include "flatride/render.h"

static fr_drawlist *probe_scene(fr_error *err)
{
    const fr_rgba white = {255, 255, 255, 255}, ink = {20, 30, 40, 255};
    const fr_rgba blue = {31, 119, 180, 200}, orange = {255, 127, 14, 255};
    fr_drawlist *dl = fr_drawlist_create(200, 120, white, err);
    if (!dl)
        return NULL;
    /* a large and a small rectangle */
    fr_drawlist_rect(dl, (fr_rect_px){8.0f, 2.0f, 196.0f, 118.0f}, (fr_rgba){240, 244, 248, 255});
    fr_drawlist_rect(dl, (fr_rect_px){10.3f, 10.6f, 30.7f, 20.2f}, orange);
    /* snapped axis */
    fr_stroke_style axis = {.width_px = 1, .color = ink, .snap = true};
    const float ax[6] = {40, 10, 40, 100, 190, 100};
    fr_drawlist_stroke(dl, ax, 3, &axis);
    /* thick curve, clipped */
    float c[2 * 40];
    for (int i = 0; i < 40; i++) {
        c[2 * i] = 42.0f + 3.7f * (float)i;
        c[2 * i + 1] = 60.0f - 35.0f * sinf(0.17f * (float)i);
    }
    fr_stroke_style thick = {.width_px = 2.5f, .color = blue};
    fr_drawlist_clip(dl, (fr_rect_px){41, 11, 189, 99});
    fr_drawlist_stroke(dl, c, 40, &thick);
    fr_drawlist_clip_none(dl);
    /* dashed */
    fr_stroke_style dash = {.width_px = 1.5f, .color = orange, .n_dash = 2, .dash_px = {6, 3}};
    const float d[4] = {45, 90.3f, 185, 70.8f};
    fr_drawlist_stroke(dl, d, 2, &dash);
    /* convex polygon (fringe path) and concave one (stencil path) */
    const float tri[6] = {150.2f, 15.1f, 170.6f, 40.4f, 135.3f, 38.9f};
    fr_drawlist_fill(dl, tri, 3, (fr_rgba){44, 160, 44, 255});
    const float star[10] = {100, 12, 106, 40, 80, 22, 120, 22, 94, 40};
    fr_drawlist_fill(dl, star, 5, (fr_rgba){214, 39, 40, 180});
    /* text: regular, bold, rotated */
    fr_text_style ts = {.size_px = 12, .color = ink};
    fr_drawlist_text(dl, "Gain |zs/zr| 0.5 Hz", 45, 114, &ts);
    ts.font = FR_FONT_BOLD;
    ts.size_px = 10.5f;
    fr_drawlist_text(dl, "AVWa", 150, 60, &ts);
    ts.font = FR_FONT_REGULAR;
    ts.rotation_deg = 90;
    ts.anchor = FR_ANCHOR_CENTER;
    fr_drawlist_text(dl, "y (in)", 20, 60, &ts);
    if (fr_drawlist_status(dl, err) != FR_OK) {
        fr_drawlist_destroy(dl);
        return NULL;
    }
    return dl;
}

fr_status fr_check_fingerprint(fr_renderer *r, char *out, size_t cap, fr_error *err)
{
    fr_drawlist *dl = probe_scene(err);
    if (!dl)
        return err ? err->status : FR_ERR_NOMEM;
    fr_image *img = fr_image_create(1, 1, err);
    fr_status st = img ? fr_renderer_draw(r, dl, img, err) : FR_ERR_NOMEM;
    char hex[FR_SHA256_HEX] = "";
    if (st == FR_OK) {
        fr_check_image v = {img->width_px, img->height_px, img->stride_bytes, img->pixels};
        st = fr_check_pixel_sha256(&v, hex, err);
    }
    fr_image_destroy(img);
    fr_drawlist_destroy(dl);
    if (st != FR_OK)
        return st;
    int n = snprintf(out, cap, "%s; probe %.16s", fr_renderer_fingerprint(r), hex);
    if (n < 0 || (size_t)n >= cap)
        return fr_error_set(err, FR_ERR_LIMIT, "renderer fingerprint too long");
    return FR_OK;
}
