/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/text.h - fonts through FreeType: loading, measuring, shaping (kerning), glyph
 * bitmaps. The chart layer measures with it; the renderer draws with it. No GL here.
 *
 * A fontset is loaded once per process from a fonts directory holding fonts.manifest
 * ("role file sha256" lines, staged by the build) and is then read-only.
 */
#ifndef FLATRIDE_TEXT_H
#define FLATRIDE_TEXT_H

#include <stddef.h>
#include <stdint.h>

#include "flatride/draw.h"
#include "flatride/status.h"

typedef struct fr_fontset fr_fontset;

/* Load the faces named in fonts_dir/fonts.manifest, verifying each file's sha256. */
fr_fontset *fr_fontset_load(const char *fonts_dir, fr_error *err);
void fr_fontset_destroy(fr_fontset *fs); /* NULL is a no-op */

/* "DejaVuSans.ttf:<sha256>;DejaVuSans-Bold.ttf:<sha256>" - part of the renderer fingerprint. */
const char *fr_fontset_fingerprint(const fr_fontset *fs);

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

#endif
