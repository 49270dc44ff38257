/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figure and panel titles: one line, or two balanced lines, shrunk to fit a width. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "layout.h"

/* One line at full size if it fits; one line slightly smaller if that fits; otherwise two
 * lines broken at the space that balances them, shrunk (to at most 0.6) to fit. */
title_fit title_fit_text(emit_ctx *ctx, fr_font_style font, float size_px, const char *text,
                         double max_w_px)
{
    title_fit f = {.size_px = size_px, .lines = 0};
    if (!text || !*text)
        return f;
    f.lines = 1;
    size_t len = strlen(text);
    float w = text_width_n(ctx, font, size_px, text, len);
    if (w > max_w_px && w * 0.85 <= max_w_px) {
        f.size_px = text_fit_size(ctx, font, size_px, text, max_w_px);
    } else if (w > max_w_px) {
        float best = INFINITY;
        for (size_t i = 1; i + 1 < len; i++) {
            if (text[i] != ' ')
                continue;
            float a = text_width_n(ctx, font, size_px, text, i);
            float b = text_width_n(ctx, font, size_px, text + i + 1, len - i - 1);
            if (fmaxf(a, b) < best) {
                best = fmaxf(a, b);
                f.split = i;
            }
        }
        if (f.split > 0) {
            f.lines = 2;
            if (best > max_w_px)
                f.size_px =
                    fmaxf(size_px * 0.6f, floorf(size_px * (float)(max_w_px / best) * 4) / 4);
        } else {
            f.size_px = text_fit_size(ctx, font, size_px, text, max_w_px);
        }
    }
    fr_text_metrics m = ctx_measure(ctx, font, f.size_px, "Hg");
    f.line_h_px = m.ascent_px + m.descent_px;
    return f;
}

float title_fit_height(const title_fit *f)
{
    return (float)f->lines * f->line_h_px;
}

/* A title in its lines, centred on cx; y is the top (top = true) or the bottom of the block. */
void title_emit(emit_ctx *ctx, const char *text, const title_fit *f, double cx, double y, bool top)
{
    int anchor = FR_ANCHOR_CENTER | (top ? FR_ANCHOR_TOP : FR_ANCHOR_BOTTOM);
    if (f->lines == 1) {
        emit_text(ctx, text, cx, y, f->size_px, FR_FONT_BOLD, anchor, 0, THEME_TEXT_COLOR);
        return;
    }
    char first[1024];
    size_t n = f->split < sizeof first ? f->split : sizeof first - 1;
    memcpy(first, text, n);
    first[n] = '\0';
    const char *second = text + f->split + 1;
    double y1 = top ? y : y - f->line_h_px, y2 = top ? y + f->line_h_px : y;
    emit_text(ctx, first, cx, y1, f->size_px, FR_FONT_BOLD, anchor, 0, THEME_TEXT_COLOR);
    emit_text(ctx, second, cx, y2, f->size_px, FR_FONT_BOLD, anchor, 0, THEME_TEXT_COLOR);
}

float title_fit_width(emit_ctx *ctx, const char *text, const title_fit *f)
{
    if (f->lines == 1)
        return ctx_measure(ctx, FR_FONT_BOLD, f->size_px, text).width_px;
    size_t len = strlen(text);
    return fmaxf(
        text_width_n(ctx, FR_FONT_BOLD, f->size_px, text, f->split),
        text_width_n(ctx, FR_FONT_BOLD, f->size_px, text + f->split + 1, len - f->split - 1));
}
