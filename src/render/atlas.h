/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Private to src/render: the glyph atlas on the CPU side, an R8 image of hinted glyph
 * bitmaps packed in shelves, keyed by (style, size in 1/64 px, glyph index). The renderer
 * mirrors it into a GL texture (rows dirty_y0..dirty_y1 need uploading).
 */
#ifndef FLATRIDE_RENDER_ATLAS_H
#define FLATRIDE_RENDER_ATLAS_H

#include <stdbool.h>
#include <stdint.h>

#include "flatride/text.h"

enum { FR_ATLAS_WIDTH_PX = 2048, FR_ATLAS_MAX_HEIGHT_PX = 4096 };

typedef struct fr_atlas_glyph {
    int x, y, w, h;   /* rectangle in the atlas (w or h may be 0) */
    int left, top;    /* bitmap offset from the glyph origin (top = rows above baseline) */
} fr_atlas_glyph;

typedef struct fr_atlas_slot {
    uint32_t key_font_size; /* font << 24 | size_26_6, 0 = empty */
    uint32_t glyph_index;
    fr_atlas_glyph g;
} fr_atlas_slot;

typedef struct fr_atlas {
    int width_px, height_px; /* current CPU image size (height grows by doubling) */
    uint8_t *pixels;
    int shelf_x, shelf_y, shelf_h;
    int dirty_y0, dirty_y1; /* rows changed since the last upload; y0 >= y1 = none */
    bool resized;           /* the image was reallocated since the last upload */
    fr_atlas_slot *slots;
    size_t n_slots, n_used;
} fr_atlas;

fr_status fr_atlas_init(fr_atlas *a, fr_error *err);
void fr_atlas_free(fr_atlas *a);
/* Forget every glyph (used when the atlas is full). */
void fr_atlas_clear(fr_atlas *a);

/* Find or add a glyph. Returns FR_ERR_LIMIT when the atlas cannot take it (full). */
fr_status fr_atlas_get(fr_atlas *a, const fr_fontset *fs, fr_font_style font, float size_px,
                       uint32_t glyph_index, fr_atlas_glyph *out, fr_error *err);

#endif
