/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The emit context: first error, text measuring, text commands, fitting text to a width. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "layout.h"

fr_status ctx_fail(emit_ctx *ctx, fr_status st, const char *fmt, ...)
{
    if (ctx->status != FR_OK)
        return ctx->status;
    char buf[FR_ERROR_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    ctx->status = st;
    fr_error_set(ctx->err, st, "%s", buf);
    return st;
}

fr_text_metrics ctx_measure(emit_ctx *ctx, fr_font_style font, float size_px, const char *text)
{
    fr_text_metrics m = {0};
    if (ctx->status != FR_OK)
        return m;
    fr_error e = {0};
    if (fr_text_measure(ctx->fonts, font, size_px, text, &m, &e) != FR_OK) {
        ctx_fail(ctx, e.status, "measuring \"%s\": %s", text, e.message);
        memset(&m, 0, sizeof m);
    }
    return m;
}

/* A title's size, reduced (to at most 0.6 of it) when the text is wider than max_w_px. */
float text_fit_size(emit_ctx *ctx, fr_font_style font, float size_px, const char *text,
                    double max_w_px)
{
    fr_text_metrics m = ctx_measure(ctx, font, size_px, text);
    if (m.width_px <= max_w_px || !(m.width_px > 0))
        return size_px;
    float k = (float)(max_w_px / m.width_px);
    if (k < 0.6f)
        k = 0.6f;
    return floorf(size_px * k * 4) / 4;
}

float text_width_n(emit_ctx *ctx, fr_font_style font, float size_px, const char *text, size_t len)
{
    char buf[1024];
    if (len >= sizeof buf)
        len = sizeof buf - 1;
    memcpy(buf, text, len);
    buf[len] = '\0';
    return ctx_measure(ctx, font, size_px, buf).width_px;
}

void emit_text(emit_ctx *ctx, const char *s, double x, double y, float size, fr_font_style font,
               int anchor, int rot, fr_rgba color)
{
    fr_text_style ts = {
        .size_px = size, .color = color, .font = font, .anchor = anchor, .rotation_deg = rot};
    fr_drawlist_text(ctx->dl, s, (float)x, (float)y, &ts);
}
