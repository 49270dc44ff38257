/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "atlas.h"

#include <stdlib.h>
#include <string.h>

enum { INITIAL_HEIGHT_PX = 256, INITIAL_SLOTS = 1024, PAD_PX = 1 };

fr_status fr_atlas_init(fr_atlas *a, fr_error *err)
{
    memset(a, 0, sizeof *a);
    a->width_px = FR_ATLAS_WIDTH_PX;
    a->height_px = INITIAL_HEIGHT_PX;
    a->pixels = calloc((size_t)a->width_px * (size_t)a->height_px, 1);
    a->n_slots = INITIAL_SLOTS;
    a->slots = calloc(a->n_slots, sizeof *a->slots);
    if (!a->pixels || !a->slots) {
        fr_atlas_free(a);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory for the glyph atlas");
    }
    a->resized = true;
    return FR_OK;
}

void fr_atlas_free(fr_atlas *a)
{
    free(a->pixels);
    free(a->slots);
    memset(a, 0, sizeof *a);
}

void fr_atlas_clear(fr_atlas *a)
{
    memset(a->slots, 0, a->n_slots * sizeof *a->slots);
    memset(a->pixels, 0, (size_t)a->width_px * (size_t)a->height_px);
    a->n_used = 0;
    a->shelf_x = a->shelf_y = a->shelf_h = 0;
    a->resized = true;
}

static size_t hash_of(uint32_t key, uint32_t glyph)
{
    uint32_t h = key * 2654435761u ^ (glyph + 0x9e3779b9u) * 2246822519u;
    return h ^ (h >> 13);
}

static fr_atlas_slot *find(fr_atlas_slot *slots, size_t n, uint32_t key, uint32_t glyph)
{
    for (size_t i = hash_of(key, glyph) & (n - 1);; i = (i + 1) & (n - 1))
        if (slots[i].key_font_size == 0 ||
            (slots[i].key_font_size == key && slots[i].glyph_index == glyph))
            return &slots[i];
}

static fr_status grow_slots(fr_atlas *a, fr_error *err)
{
    size_t n = a->n_slots * 2;
    fr_atlas_slot *s = calloc(n, sizeof *s);
    if (!s)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory for the glyph atlas");
    for (size_t i = 0; i < a->n_slots; i++)
        if (a->slots[i].key_font_size)
            *find(s, n, a->slots[i].key_font_size, a->slots[i].glyph_index) = a->slots[i];
    free(a->slots);
    a->slots = s;
    a->n_slots = n;
    return FR_OK;
}

/* Reserve a w x h rectangle; grows the image height up to the maximum. */
static bool place(fr_atlas *a, int w, int h, int *x, int *y)
{
    if (w + PAD_PX > a->width_px)
        return false;
    if (a->shelf_x + w + PAD_PX > a->width_px) {
        a->shelf_y += a->shelf_h;
        a->shelf_x = 0;
        a->shelf_h = 0;
    }
    while (a->shelf_y + h + PAD_PX > a->height_px) {
        if (a->height_px >= FR_ATLAS_MAX_HEIGHT_PX)
            return false;
        int nh = a->height_px * 2;
        uint8_t *p = realloc(a->pixels, (size_t)a->width_px * (size_t)nh);
        if (!p)
            return false;
        memset(p + (size_t)a->width_px * (size_t)a->height_px, 0,
               (size_t)a->width_px * (size_t)(nh - a->height_px));
        a->pixels = p;
        a->height_px = nh;
        a->resized = true;
    }
    *x = a->shelf_x;
    *y = a->shelf_y;
    a->shelf_x += w + PAD_PX;
    if (h + PAD_PX > a->shelf_h)
        a->shelf_h = h + PAD_PX;
    return true;
}

fr_status fr_atlas_get(fr_atlas *a, const fr_fontset *fs, fr_font_style font, float size_px,
                       uint32_t glyph_index, fr_atlas_glyph *out, fr_error *err)
{
    uint32_t key = ((uint32_t)font << 24) | (uint32_t)fr_text_size_26_6(size_px);
    fr_atlas_slot *s = find(a->slots, a->n_slots, key, glyph_index);
    if (s->key_font_size) {
        *out = s->g;
        return FR_OK;
    }
    fr_glyph_bitmap bm;
    fr_status st = fr_text_glyph_bitmap(fs, font, size_px, glyph_index, &bm, err);
    if (st != FR_OK)
        return st;
    fr_atlas_glyph g = {0, 0, bm.width_px, bm.height_px, bm.left_px, bm.top_px};
    if (g.w > 0 && g.h > 0) {
        if (!place(a, g.w, g.h, &g.x, &g.y))
            return FR_ERR_LIMIT; /* caller clears the atlas and retries */
        for (int r = 0; r < g.h; r++)
            memcpy(a->pixels + (size_t)(g.y + r) * (size_t)a->width_px + (size_t)g.x,
                   bm.pixels + (size_t)r * (size_t)bm.pitch_bytes, (size_t)g.w);
        if (a->dirty_y0 >= a->dirty_y1) {
            a->dirty_y0 = g.y;
            a->dirty_y1 = g.y + g.h;
        } else {
            if (g.y < a->dirty_y0)
                a->dirty_y0 = g.y;
            if (g.y + g.h > a->dirty_y1)
                a->dirty_y1 = g.y + g.h;
        }
    }
    if (2 * (a->n_used + 1) > a->n_slots) {
        st = grow_slots(a, err);
        if (st != FR_OK)
            return st;
        s = find(a->slots, a->n_slots, key, glyph_index);
    }
    s->key_font_size = key;
    s->glyph_index = glyph_index;
    s->g = g;
    a->n_used++;
    *out = g;
    return FR_OK;
}
