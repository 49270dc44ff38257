/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/text: the fontset record shared by loading, shaping and glyph rendering. */
#ifndef FLATRIDE_TEXT_INTERNAL_H
#define FLATRIDE_TEXT_INTERNAL_H

#include <ft2build.h>
#include FT_FREETYPE_H

#include <stdbool.h>

#include "flatride/text.h"

/* Hinted metrics of one glyph at one size, cached because the chart layer measures the same
 * labels many times and hinting runs the font's bytecode for every load. */
typedef struct glyph_metric {
    int32_t size_26_6;  /* 0 = empty slot */
    uint32_t glyph_index;
    int32_t advance_26_6;
    int32_t top_26_6;    /* ink above the baseline */
    int32_t bottom_26_6; /* ink below the baseline */
} glyph_metric;

enum { GLYPH_CACHE_SLOTS = 2048 /* power of two */ };

typedef struct face_state {
    FT_Face face;
    int32_t current_size_26_6; /* size last set on the face, 0 = none */
    size_t cache_used;
    glyph_metric cache[GLYPH_CACHE_SLOTS];
} face_state;

/* The mutable part lives behind a pointer so that const fr_fontset* users can still fill
 * caches and switch face sizes. */
typedef struct fontset_state {
    FT_Library library;
    face_state faces[FR_FONT_STYLE_COUNT];
} fontset_state;

struct fr_fontset {
    fontset_state *st;
    char fingerprint[512];
    char freetype_version[160]; /* version and the hinting settings pinned in code */
    char file_path[FR_FONT_STYLE_COUNT][4400]; /* the verified font file of each style */
};

/* Select size_px on the face of style font (no-op when already set). */
fr_status fr_text_face_at_size(const fr_fontset *fs, fr_font_style font, int32_t size_26_6,
                               FT_Face *face_out, fr_error *err);

/* FreeType load flags for every glyph: hinted, grey anti-aliasing. */
enum { FR_TEXT_LOAD_FLAGS = FT_LOAD_DEFAULT | FT_LOAD_TARGET_NORMAL };

#endif
