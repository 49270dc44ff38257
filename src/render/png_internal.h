/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/render (and its benchmark): PNG encoding with explicit zlib settings. */
#ifndef FLATRIDE_PNG_INTERNAL_H
#define FLATRIDE_PNG_INTERNAL_H

#include "flatride/image.h"

/* Who compresses the filtered rows. */
typedef enum fr_png_deflater {
    FR_PNG_ISAL = 0, /* ISA-L's igzip (level 0..2), our own Up filter and chunks: the default */
    FR_PNG_ZLIB,     /* libpng with zlib (any level, strategy and filter set) */
} fr_png_deflater;

typedef struct fr_png_settings {
    fr_png_deflater deflater;
    int zlib_level;    /* 0..9 (zlib), 0..2 (ISA-L) */
    int zlib_strategy; /* Z_DEFAULT_STRATEGY, Z_FILTERED, Z_RLE, ... */
    int filters;       /* PNG_FILTER_NONE / _SUB / _UP / _AVG / _PAETH, or several OR'ed
                        * (zlib); ISA-L: PNG_FILTER_UP or PNG_FILTER_NONE */
} fr_png_settings;

/* The settings fr_png_encode uses. */
fr_png_settings fr_png_default_settings(void);

/* The ISA-L writer (png_isal.c); fr_png_encode_with dispatches to it. */
fr_status fr_png_encode_isal(const fr_image *img, const fr_png_settings *s, uint8_t **out_png,
                             size_t *out_len, fr_error *err);

fr_status fr_png_encode_with(const fr_image *img, const fr_png_settings *s, uint8_t **out_png,
                             size_t *out_len, fr_error *err);

#endif
