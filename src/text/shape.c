/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "text_internal.h"

static size_t slot_of(int32_t size_26_6, uint32_t glyph)
{
    uint32_t h = (uint32_t)size_26_6 * 2654435761u ^ glyph * 40503u;
    return (h ^ (h >> 15)) & (GLYPH_CACHE_SLOTS - 1);
}

/* Hinted advance and ink extent of one glyph, from the cache or FreeType. */
static fr_status glyph_metrics(const fr_fontset *fs, fr_font_style font, int32_t size_26_6,
                               uint32_t glyph, glyph_metric *out, fr_error *err)
{
    face_state *f = &fs->st->faces[font];
    size_t i = slot_of(size_26_6, glyph);
    while (f->cache[i].size_26_6) {
        if (f->cache[i].size_26_6 == size_26_6 && f->cache[i].glyph_index == glyph) {
            *out = f->cache[i];
            return FR_OK;
        }
        i = (i + 1) & (GLYPH_CACHE_SLOTS - 1);
    }
    FT_Face face;
    fr_status st_ = fr_text_face_at_size(fs, font, size_26_6, &face, err);
    if (st_ != FR_OK)
        return st_;
    FT_Error fe = FT_Load_Glyph(face, glyph, FR_TEXT_LOAD_FLAGS);
    if (fe)
        return fr_error_set(err, FR_ERR_RENDER, "FreeType cannot load glyph %u (error %d)",
                            glyph, fe);
    const FT_Glyph_Metrics *m = &face->glyph->metrics;
    glyph_metric g = {
        .size_26_6 = size_26_6,
        .glyph_index = glyph,
        .advance_26_6 = (int32_t)face->glyph->advance.x,
        .top_26_6 = m->height > 0 ? (int32_t)m->horiBearingY : 0,
        .bottom_26_6 = m->height > 0 ? (int32_t)(m->height - m->horiBearingY) : 0,
    };
    /* A full table is simply emptied: measuring stays correct, only slower for a moment. */
    if (f->cache_used >= GLYPH_CACHE_SLOTS * 3 / 4) {
        memset(f->cache, 0, sizeof f->cache);
        f->cache_used = 0;
        i = slot_of(size_26_6, glyph);
    }
    f->cache[i] = g;
    f->cache_used++;
    *out = g;
    return FR_OK;
}

static float px(int32_t v_26_6) { return (float)v_26_6 / 64.0f; }

fr_status fr_text_shape(const fr_fontset *fs, fr_font_style font, float size_px,
                        const char *utf8, fr_glyph_pos *glyphs, size_t *n_glyphs,
                        fr_text_metrics *metrics, fr_error *err)
{
    *n_glyphs = 0;
    if (!utf8)
        return fr_error_set(err, FR_ERR_INPUT, "text: NULL string");
    int32_t size = fr_text_size_26_6(size_px);
    FT_Face face;
    fr_status st_ = fr_text_face_at_size(fs, font, size, &face, err);
    if (st_ != FR_OK)
        return st_;
    const bool kerning = FT_HAS_KERNING(face);
    size_t len = strlen(utf8), n = 0;
    /* pen in 26.6; every glyph origin is rounded to a whole pixel as it will be drawn. */
    int64_t pen = 0;
    int32_t top = 0, bottom = 0;
    uint32_t prev = 0;
    for (size_t at = 0; at < len;) {
        uint32_t cp;
        size_t used = fr_utf8_decode(utf8 + at, len - at, &cp);
        if (!used)
            return fr_error_set(err, FR_ERR_INPUT, "text: invalid UTF-8 at byte %zu of \"%.40s\"",
                                at, utf8);
        at += used;
        uint32_t gi = FT_Get_Char_Index(face, cp);
        if (kerning && prev && gi) {
            FT_Vector k;
            st_ = fr_text_face_at_size(fs, font, size, &face, err);
            if (st_ != FR_OK)
                return st_;
            if (FT_Get_Kerning(face, prev, gi, FT_KERNING_DEFAULT, &k) == 0)
                pen += k.x;
        }
        glyph_metric g = {0};
        st_ = glyph_metrics(fs, font, size, gi, &g, err);
        if (st_ != FR_OK)
            return st_;
        int64_t x = (pen + 32) >> 6;
        glyphs[n].glyph_index = gi;
        glyphs[n].codepoint = cp;
        glyphs[n].x_px = (int)x;
        n++;
        pen = (x << 6) + g.advance_26_6;
        if (g.top_26_6 > top)
            top = g.top_26_6;
        if (g.bottom_26_6 > bottom)
            bottom = g.bottom_26_6;
        prev = gi;
    }
    *n_glyphs = n;
    if (metrics) {
        st_ = fr_text_face_at_size(fs, font, size, &face, err);
        if (st_ != FR_OK)
            return st_;
        metrics->width_px = px((int32_t)((pen + 32) & ~(int64_t)63));
        metrics->ascent_px = px((int32_t)face->size->metrics.ascender);
        metrics->descent_px = px((int32_t)-face->size->metrics.descender);
        metrics->ink_top_px = px(top);
        metrics->ink_bottom_px = px(bottom);
    }
    return FR_OK;
}

fr_status fr_text_measure(const fr_fontset *fs, fr_font_style font, float size_px,
                          const char *utf8, fr_text_metrics *out, fr_error *err)
{
    enum { STACK_GLYPHS = 256 };
    fr_glyph_pos stack[STACK_GLYPHS];
    size_t len = utf8 ? strlen(utf8) : 0, n;
    if (len <= STACK_GLYPHS)
        return fr_text_shape(fs, font, size_px, utf8, stack, &n, out, err);
    fr_glyph_pos *heap = malloc(len * sizeof *heap);
    if (!heap)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory measuring text");
    fr_status st = fr_text_shape(fs, font, size_px, utf8, heap, &n, out, err);
    free(heap);
    return st;
}

fr_status fr_text_glyph_bitmap(const fr_fontset *fs, fr_font_style font, float size_px,
                               uint32_t glyph_index, fr_glyph_bitmap *out, fr_error *err)
{
    FT_Face face;
    fr_status st_ = fr_text_face_at_size(fs, font, fr_text_size_26_6(size_px), &face, err);
    if (st_ != FR_OK)
        return st_;
    FT_Error fe = FT_Load_Glyph(face, glyph_index, FR_TEXT_LOAD_FLAGS);
    if (!fe)
        fe = FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL);
    if (fe)
        return fr_error_set(err, FR_ERR_RENDER, "FreeType cannot render glyph %u (error %d)",
                            glyph_index, fe);
    const FT_Bitmap *b = &face->glyph->bitmap;
    if (b->pixel_mode != FT_PIXEL_MODE_GRAY && b->rows > 0)
        return fr_error_set(err, FR_ERR_RENDER, "FreeType returned a non-grey glyph bitmap");
    out->width_px = (int)b->width;
    out->height_px = (int)b->rows;
    out->pitch_bytes = b->pitch > 0 ? b->pitch : (int)b->width;
    out->left_px = face->glyph->bitmap_left;
    out->top_px = face->glyph->bitmap_top;
    out->pixels = b->buffer;
    return FR_OK;
}

bool fr_text_origin(const fr_text_style *ts, const fr_text_metrics *m, double x_px, double y_px,
                    long *gx_px, long *gy_px)
{
    /* Anchor offset in the text's own frame (x along the baseline, y down). */
    double ox = 0, oy = 0;
    switch (ts->anchor & FR_ANCHOR_HMASK) {
    case FR_ANCHOR_CENTER: ox = -m->width_px / 2; break;
    case FR_ANCHOR_RIGHT: ox = -m->width_px; break;
    default: break;
    }
    switch (ts->anchor & FR_ANCHOR_VMASK) {
    case FR_ANCHOR_TOP: oy = m->ascent_px; break;
    case FR_ANCHOR_MIDDLE: oy = (m->ascent_px - m->descent_px) / 2; break;
    case FR_ANCHOR_BOTTOM: oy = -m->descent_px; break;
    default: break;
    }
    if (ts->rotation_deg != 90) {
        *gx_px = lround(x_px + ox), *gy_px = lround(y_px + oy);
    } else { /* baseline direction (0,-1), "down" of the text (1,0) */
        *gx_px = lround(x_px + oy), *gy_px = lround(y_px - ox);
    }
    return labs(*gx_px) <= 1000000 && labs(*gy_px) <= 1000000;
}
