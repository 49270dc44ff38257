/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/render (and its benchmark): PNG encoding with explicit zlib settings. */
#ifndef FLATRIDE_PNG_INTERNAL_H
#define FLATRIDE_PNG_INTERNAL_H

#include "flatride/image.h"

typedef struct fr_png_settings {
    int zlib_level;    /* 0..9 */
    int zlib_strategy; /* Z_DEFAULT_STRATEGY, Z_FILTERED, Z_RLE, ... */
    int filters;       /* PNG_FILTER_NONE / _SUB / _UP / _AVG / _PAETH, or several OR'ed */
} fr_png_settings;

/* The settings fr_png_encode uses. */
fr_png_settings fr_png_default_settings(void);

fr_status fr_png_encode_with(const fr_image *img, const fr_png_settings *s, uint8_t **out_png,
                             size_t *out_len, fr_error *err);

#endif
