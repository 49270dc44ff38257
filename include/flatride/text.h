/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/text.h - fonts through FreeType: loading, measuring, shaping (kerning), glyph
 * bitmaps. The chart layer measures with it; the renderer draws with it. No GL here.
 *
 * A fontset is loaded once per process from a fonts directory holding fonts.manifest
 * ("role file sha256" lines, staged by the build) and is then read-only for its users (it
 * keeps an internal cache of glyph metrics, so it must not be used from two threads at once).
 *
 * Sizes are em sizes in pixels, used at 1/64 px precision. Glyphs are hinted and placed at
 * integer pixel positions: what fr_text_measure reports is exactly what the renderer draws.
 */
#ifndef FLATRIDE_TEXT_H
#define FLATRIDE_TEXT_H

#include <stddef.h>
#include <stdint.h>

#include "flatride/draw.h"
#include "flatride/status.h"
#include "flatride/utf8.h" /* fr_utf8_decode */

typedef struct fr_fontset fr_fontset;

/* Load the faces named in fonts_dir/fonts.manifest, verifying each file's sha256. The roles
 * "regular" and "bold" are required. Returns NULL and sets err ("manifest:line: problem") on
 * a missing file, a sha256 mismatch, an unknown role or a face FreeType cannot open.
 * The caller owns the result (fr_fontset_destroy). */
fr_fontset *fr_fontset_load(const char *fonts_dir, fr_error *err);
void fr_fontset_destroy(fr_fontset *fs); /* NULL is a no-op */

/* "DejaVuSans.ttf:<sha256>;DejaVuSans-Bold.ttf:<sha256>" - part of the renderer fingerprint.
 * Owned by fs. */
const char *fr_fontset_fingerprint(const fr_fontset *fs);
/* "FreeType 2.12.1" (the library actually loaded). Owned by fs. */
const char *fr_fontset_freetype_version(const fr_fontset *fs);
/* Path of the (sha256-verified) font file of one style, for backends that load the same face
 * themselves (the vector backend embeds it in PDF and SVG). NULL for an unknown style. Owned
 * by fs. */
const char *fr_fontset_file(const fr_fontset *fs, fr_font_style font);

typedef struct fr_text_metrics {
    float width_px;      /* advance width of the whole string, kerning included */
    float ascent_px;     /* font ascent above the baseline at this size (> 0) */
    float descent_px;    /* font descent below the baseline at this size (> 0) */
    float ink_top_px;    /* highest ink above the baseline for this string */
    float ink_bottom_px; /* lowest ink below the baseline for this string (>= 0) */
} fr_text_metrics;

/* Metrics of a UTF-8 string as fr_drawlist_text would draw it (unrotated). Invalid UTF-8 is
 * an FR_ERR_INPUT error. */
fr_status fr_text_measure(const fr_fontset *fs, fr_font_style font, float size_px,
                          const char *utf8, fr_text_metrics *out, fr_error *err);

/* One positioned glyph of a shaped string. */
typedef struct fr_glyph_pos {
    uint32_t glyph_index; /* FreeType glyph index in the style's face; 0 = .notdef (missing) */
    uint32_t codepoint;   /* the Unicode scalar value it came from */
    int x_px;             /* pen position of the glyph origin, integer px from the string origin */
} fr_glyph_pos;

/* Shape a UTF-8 string: decode (validated), map to glyphs, apply hinted advances and kerning,
 * place each origin at an integer pixel. glyphs must have room for strlen(utf8) entries (a
 * string never has more glyphs than bytes); *n_glyphs receives the count. metrics may be NULL.
 * Invalid UTF-8 is an FR_ERR_INPUT error. */
fr_status fr_text_shape(const fr_fontset *fs, fr_font_style font, float size_px,
                        const char *utf8, fr_glyph_pos *glyphs, size_t *n_glyphs,
                        fr_text_metrics *metrics, fr_error *err);

/* The whole-pixel origin (*gx_px, *gy_px) of a shaped string drawn at (x_px, y_px) with the
 * anchor and rotation of ts, metrics m: integer positions keep hinted glyphs sharp. Every
 * backend places text with this, so PNG, SVG and PDF agree. Returns false when the origin is
 * more than a million pixels away (nothing to draw). */
bool fr_text_origin(const fr_text_style *ts, const fr_text_metrics *m, double x_px, double y_px,
                    long *gx_px, long *gy_px);

/* A rendered glyph: 8-bit coverage, rows top-down. */
typedef struct fr_glyph_bitmap {
    int width_px, height_px; /* may be 0 (space) */
    int pitch_bytes;         /* bytes from one row to the next (> 0) */
    int left_px;             /* x of the bitmap's left column relative to the glyph origin */
    int top_px;              /* rows of the bitmap above the baseline (y up) */
    const uint8_t *pixels;   /* valid until the next call on this fontset */
} fr_glyph_bitmap;

/* Render one hinted, anti-aliased glyph (as used by fr_text_shape) at size_px. */
fr_status fr_text_glyph_bitmap(const fr_fontset *fs, fr_font_style font, float size_px,
                               uint32_t glyph_index, fr_glyph_bitmap *out, fr_error *err);

/* Size in 1/64 px exactly as the text layer uses it (cache keys for glyph atlases). */
int32_t fr_text_size_26_6(float size_px);

#endif
