/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/draw.h - the display list between the chart layer and the renderer.
 *
 * The chart layer lays a figure out in pixels and appends primitives here; a renderer backend
 * (OSMesa today) draws them in order. Nothing here knows about GL or about charts.
 *
 * Coordinates are float pixels, origin at the top-left corner of the image, y down; a pixel's
 * centre is at (i + 0.5, j + 0.5). A stroke with `snap` set is moved so that 1-px (or odd
 * width) horizontal/vertical segments fall on pixel centres (crisp axes, grid, ticks).
 * NaN coordinates in a stroke break the polyline into separate pieces.
 *
 * Ownership: every append copies its points and strings; the caller keeps its buffers.
 * Errors are sticky: after a failed append (allocation, bad argument) every later append is
 * ignored and fr_drawlist_status() reports the first problem.
 */
#ifndef FLATRIDE_DRAW_H
#define FLATRIDE_DRAW_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "flatride/image.h" /* FR_IMAGE_MAX_SIDE_PX, checked before allocating */
#include "flatride/status.h"

typedef struct fr_rgba {
    uint8_t r, g, b, a; /* straight (not premultiplied) alpha, sRGB values */
} fr_rgba;

typedef enum fr_font_style { FR_FONT_REGULAR = 0, FR_FONT_BOLD = 1, FR_FONT_STYLE_COUNT } fr_font_style;

/* Text anchor: one horizontal flag | one vertical flag. */
enum {
    FR_ANCHOR_LEFT = 0x0,
    FR_ANCHOR_CENTER = 0x1,
    FR_ANCHOR_RIGHT = 0x2,
    FR_ANCHOR_BASELINE = 0x0,
    FR_ANCHOR_TOP = 0x4,    /* top of the font's ascent */
    FR_ANCHOR_MIDDLE = 0x8, /* middle between ascent and descent */
    FR_ANCHOR_BOTTOM = 0xC, /* bottom of the font's descent */
    FR_ANCHOR_HMASK = 0x3,
    FR_ANCHOR_VMASK = 0xC
};

typedef struct fr_rect_px {
    float x0, y0, x1, y1; /* x0 < x1, y0 < y1 */
} fr_rect_px;

typedef enum fr_draw_kind { FR_DRAW_STROKE, FR_DRAW_FILL, FR_DRAW_TEXT } fr_draw_kind;

enum { FR_DASH_MAX = 4 };

typedef struct fr_stroke_style {
    float width_px;               /* > 0 */
    fr_rgba color;
    float dash_px[FR_DASH_MAX];   /* on, off, on, off lengths; n_dash = 0 for solid */
    int n_dash;                   /* 0, 2 or 4 */
    bool snap;                    /* pixel-snap (axes, grid, ticks) */
    bool closed;                  /* join the last point back to the first */
} fr_stroke_style;

typedef struct fr_text_style {
    float size_px;                /* em size in pixels, > 0 */
    fr_rgba color;
    fr_font_style font;
    int anchor;                   /* FR_ANCHOR_* flags */
    int rotation_deg;             /* 0 or 90 (counter-clockwise, reading bottom to top) */
} fr_text_style;

/* One command as the renderer sees it; pointers are valid until the list changes. */
typedef struct fr_draw_cmd {
    fr_draw_kind kind;
    bool clipped;                 /* draw only inside clip */
    fr_rect_px clip;
    const float *xy_px;           /* STROKE, FILL: n_points (x, y) pairs */
    size_t n_points;
    fr_stroke_style stroke;       /* STROKE */
    fr_rgba fill;                 /* FILL: a simple polygon, even-odd rule, anti-aliased edge */
    const char *text;             /* TEXT: UTF-8, drawn at (x_px, y_px) = xy_px[0..1] */
    fr_text_style text_style;     /* TEXT */
} fr_draw_cmd;

typedef struct fr_drawlist fr_drawlist;

/* A list for a width x height image cleared to an opaque background. Returns NULL and sets
 * err for a size outside 1..FR_IMAGE_MAX_SIDE_PX or an allocation failure. */
fr_drawlist *fr_drawlist_create(int width_px, int height_px, fr_rgba background, fr_error *err);
void fr_drawlist_destroy(fr_drawlist *dl); /* NULL is a no-op */

/* Later commands are clipped to rect until fr_drawlist_clip_none(). */
void fr_drawlist_clip(fr_drawlist *dl, fr_rect_px rect);
void fr_drawlist_clip_none(fr_drawlist *dl);

void fr_drawlist_stroke(fr_drawlist *dl, const float *xy_px, size_t n_points,
                        const fr_stroke_style *style);
void fr_drawlist_fill(fr_drawlist *dl, const float *xy_px, size_t n_points, fr_rgba color);
void fr_drawlist_rect(fr_drawlist *dl, fr_rect_px rect, fr_rgba color);
void fr_drawlist_text(fr_drawlist *dl, const char *utf8, float x_px, float y_px,
                      const fr_text_style *style);

fr_status fr_drawlist_status(const fr_drawlist *dl, fr_error *err);
int fr_drawlist_width(const fr_drawlist *dl);
int fr_drawlist_height(const fr_drawlist *dl);
fr_rgba fr_drawlist_background(const fr_drawlist *dl);
size_t fr_drawlist_count(const fr_drawlist *dl);
/* Command i (0 <= i < count). */
fr_draw_cmd fr_drawlist_get(const fr_drawlist *dl, size_t i);

#endif
