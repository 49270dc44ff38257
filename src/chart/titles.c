/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figure and panel titles: one line, or two balanced lines, shrunk to a floor to fit a width,
 * then cut short with an ellipsis: never wider than the room they are given. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "layout.h"

static const char k_ellipsis[] = "\xe2\x80\xa6"; /* U+2026 */

enum { TITLE_LINE_MAX = 1024 };

/* Line i of a fitted title as a string (with its ellipsis). */
static void line_text(const char *text, const title_fit *f, int i, char *out, size_t cap)
{
    size_t n = f->len[i] < cap - sizeof k_ellipsis ? f->len[i] : cap - sizeof k_ellipsis;
    memcpy(out, text + f->start[i], n);
    out[n] = '\0';
    if (f->ellipsis[i])
        memcpy(out + n, k_ellipsis, sizeof k_ellipsis);
}

static float line_width(emit_ctx *ctx, const char *text, const title_fit *f, int i, float size)
{
    char buf[TITLE_LINE_MAX];
    line_text(text, f, i, buf, sizeof buf);
    return ctx_measure(ctx, FR_FONT_BOLD, size, buf).width_px;
}

static float widest(emit_ctx *ctx, const char *text, const title_fit *f, float size)
{
    float w = 0;
    for (int i = 0; i < f->lines; i++)
        w = fmaxf(w, line_width(ctx, text, f, i, size));
    return w;
}

/* The largest size (in quarter pixels, down to floor) at which every line fits. */
static float fit_size(emit_ctx *ctx, const char *text, const title_fit *f, float size,
                      float floor_px, double max_w_px)
{
    float w = widest(ctx, text, f, size);
    if (w <= max_w_px || !(w > 0))
        return size;
    float s = fmaxf(floor_px, floorf(size * (float)(max_w_px / w) * 4) / 4);
    while (s > floor_px && widest(ctx, text, f, s) > max_w_px)
        s = fmaxf(floor_px, s - 0.25f);
    return s;
}

/* Back a line off, at a UTF-8 boundary and preferably a space, until it fits with "…". */
static void ellipsise(emit_ctx *ctx, const char *text, title_fit *f, int i, double max_w_px)
{
    while (f->len[i] > 1 && line_width(ctx, text, f, i, f->size_px) > max_w_px) {
        size_t n = f->len[i] - 1;
        while (n > 1 && ((unsigned char)text[f->start[i] + n] & 0xC0) == 0x80)
            n--; /* not in the middle of a character */
        while (n > 1 && text[f->start[i] + n - 1] == ' ')
            n--; /* no space before the ellipsis */
        f->len[i] = n;
        f->ellipsis[i] = true;
    }
}

/* One line at full size if it fits; one line somewhat smaller if that fits; otherwise two
 * lines broken at the space that balances them, shrunk (to at most 0.6) to fit; lines still
 * too wide end in an ellipsis. */
title_fit title_fit_text(emit_ctx *ctx, fr_font_style font, float size_px, const char *text,
                         double max_w_px)
{
    (void)font; /* titles are bold */
    title_fit f = {.size_px = size_px, .lines = 0};
    if (!text || !*text)
        return f;
    size_t len = strlen(text);
    if (len > TITLE_LINE_MAX - 8)
        len = TITLE_LINE_MAX - 8;
    f.lines = 1;
    f.len[0] = len;
    float w = widest(ctx, text, &f, size_px);
    if (w > max_w_px && w * 0.85 <= max_w_px) {
        f.size_px = fit_size(ctx, text, &f, size_px, size_px * 0.85f, max_w_px);
        /* widths do not scale exactly with the size (hinting): when the floor is still a
         * little too wide, two lines, not an ellipsis */
        if (widest(ctx, text, &f, f.size_px) > max_w_px)
            f.size_px = size_px;
        else
            w = max_w_px;
    }
    if (w > max_w_px) {
        float best = INFINITY;
        size_t split = 0;
        for (size_t i = 1; i + 1 < len; i++) {
            if (text[i] != ' ')
                continue;
            float a = text_width_n(ctx, FR_FONT_BOLD, size_px, text, i);
            float b = text_width_n(ctx, FR_FONT_BOLD, size_px, text + i + 1, len - i - 1);
            if (fmaxf(a, b) < best) {
                best = fmaxf(a, b);
                split = i;
            }
        }
        if (split > 0) {
            f.lines = 2;
            f.len[0] = split;
            f.start[1] = split + 1;
            f.len[1] = len - split - 1;
        }
        f.size_px = fit_size(ctx, text, &f, size_px, size_px * 0.6f, max_w_px);
    }
    if (f.lines == 2 && widest(ctx, text, &f, f.size_px) > max_w_px) {
        /* Too long even at the floor: a third line, each line as many words as fit, the
         * last one taking the rest (and the ellipsis only if even that is not enough). */
        size_t from = 0;
        f.lines = 0;
        while (f.lines < 3 && from < len) {
            int l = f.lines++;
            f.start[l] = from;
            f.len[l] = len - from;
            if (l == 2)
                break;
            size_t split = 0;
            for (size_t i = from + 1; i + 1 < len; i++)
                if (text[i] == ' ' &&
                    text_width_n(ctx, FR_FONT_BOLD, f.size_px, text + from, i - from) <= max_w_px)
                    split = i;
            if (split == 0 || text_width_n(ctx, FR_FONT_BOLD, f.size_px, text + from,
                                           len - from) <= max_w_px)
                break;
            f.len[l] = split - from;
            from = split + 1;
        }
    }
    for (int i = 0; i < f.lines; i++)
        ellipsise(ctx, text, &f, i, max_w_px);
    fr_text_metrics m = ctx_measure(ctx, FR_FONT_BOLD, f.size_px, "Hg");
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
    double y0 = top ? y : y - (f->lines - 1) * f->line_h_px;
    for (int i = 0; i < f->lines; i++) {
        char buf[TITLE_LINE_MAX];
        line_text(text, f, i, buf, sizeof buf);
        emit_text(ctx, buf, cx, y0 + i * f->line_h_px, f->size_px, FR_FONT_BOLD, anchor, 0,
                  THEME_TEXT_COLOR);
    }
}

float title_fit_width(emit_ctx *ctx, const char *text, const title_fit *f)
{
    return widest(ctx, text, f, f->size_px);
}
