/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drawing axes: grid lines, axis lines, tick marks, tick labels, axis labels. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "layout.h"

static void snapped_lines(emit_ctx *ctx, const fbuf *b, float width, fr_rgba color)
{
    if (b->n == 0)
        return;
    fr_stroke_style st = {.width_px = width, .color = color, .snap = true};
    fr_drawlist_stroke(ctx->dl, b->v, b->n, &st);
}

void grid_emit(emit_ctx *ctx, panel_layout *pl, fbuf *tmp)
{
    const chart_theme *th = &ctx->th;
    const fr_rect_px *r = &pl->plot;
    const axis_layout *axes[2] = {&pl->x, &pl->y};
    for (int pass = 0; pass < 2; pass++) { /* minor first, major on top */
        bool major = pass == 1;
        for (int a = 0; a < 2; a++) {
            const axis_layout *ax = axes[a];
            fr_grid g = ax->spec->grid;
            if (ax->spec->hidden || g == FR_GRID_NONE)
                continue;
            if (!major && g != FR_GRID_MAJOR_MINOR)
                continue;
            fbuf_clear(tmp);
            for (size_t k = 0; k < ax->ticks.n; k++) {
                const chart_tick *t = &ax->ticks.t[k];
                if (t->major != major)
                    continue;
                double p = axis_to_px(ax, t->value);
                if (a == 0) {
                    if (fabs(p - r->x0) < 0.5)
                        continue; /* under the y axis line */
                    fbuf_push(tmp, p, r->y0);
                    fbuf_push(tmp, p, r->y1);
                } else {
                    if (fabs(p - r->y1) < 0.5)
                        continue;
                    fbuf_push(tmp, r->x0, p);
                    fbuf_push(tmp, r->x1, p);
                }
                fbuf_break(tmp);
            }
            snapped_lines(ctx, tmp, th->grid_width_px,
                          major ? THEME_GRID_COLOR : THEME_MINOR_GRID_COLOR);
        }
    }
}

void axis_emit(emit_ctx *ctx, panel_layout *pl, const axis_layout *ax, axis_side side, const vsizes *vs,
               fbuf *tmp)
{
    const chart_theme *th = &ctx->th;
    const fr_rect_px *r = &pl->plot;
    if (ax->spec->hidden)
        return;
    /* Axis line. */
    fbuf_clear(tmp);
    if (side == SIDE_BOTTOM) {
        fbuf_push(tmp, r->x0, r->y1);
        fbuf_push(tmp, r->x1, r->y1);
    } else {
        double x = side == SIDE_LEFT ? r->x0 : r->x1;
        fbuf_push(tmp, x, r->y0);
        fbuf_push(tmp, x, r->y1);
    }
    snapped_lines(ctx, tmp, th->axis_width_px, THEME_AXIS_COLOR);
    /* Tick marks, outwards. */
    for (int major = 0; major < 2; major++) {
        float len = major ? th->tick_len_px : th->minor_tick_len_px;
        fbuf_clear(tmp);
        for (size_t k = 0; k < ax->ticks.n; k++) {
            const chart_tick *t = &ax->ticks.t[k];
            if (t->major != (major == 1))
                continue;
            if (!major && !ax->log && ax->spec->grid != FR_GRID_MAJOR_MINOR)
                continue; /* linear minors only with a minor grid */
            double p = axis_to_px(ax, t->value);
            if (side == SIDE_BOTTOM) {
                fbuf_push(tmp, p, r->y1);
                fbuf_push(tmp, p, r->y1 + len);
            } else if (side == SIDE_LEFT) {
                fbuf_push(tmp, r->x0, p);
                fbuf_push(tmp, r->x0 - len, p);
            } else {
                fbuf_push(tmp, r->x1, p);
                fbuf_push(tmp, r->x1 + len, p);
            }
            fbuf_break(tmp);
        }
        snapped_lines(ctx, tmp, th->axis_width_px, THEME_AXIS_COLOR);
    }
    /* Tick labels. Beside a y tick, the digits' ink is centred on the tick (the baseline
     * goes half a digit height below it), as the eye expects, rather than the font's
     * ascent-descent box, which would sit the digits high. */
    float half_digit = ctx_measure(ctx, FR_FONT_REGULAR, th->tick_px, "0").ink_top_px / 2;
    for (size_t k = 0; k < ax->ticks.n; k++) {
        const chart_tick *t = &ax->ticks.t[k];
        if (!t->labelled)
            continue;
        double p = axis_to_px(ax, t->value);
        if (side == SIDE_BOTTOM)
            emit_text(ctx, t->label, p, r->y1 + th->tick_len_px + th->gap_px, th->tick_px,
                      FR_FONT_REGULAR, FR_ANCHOR_CENTER | FR_ANCHOR_TOP, 0, THEME_TICK_LABEL_COLOR);
        else if (side == SIDE_LEFT)
            emit_text(ctx, t->label, r->x0 - th->tick_len_px - th->gap_px, p + half_digit,
                      th->tick_px, FR_FONT_REGULAR, FR_ANCHOR_RIGHT | FR_ANCHOR_BASELINE, 0,
                      THEME_TICK_LABEL_COLOR);
        else
            emit_text(ctx, t->label, r->x1 + th->tick_len_px + th->gap_px, p + half_digit,
                      th->tick_px, FR_FONT_REGULAR, FR_ANCHOR_LEFT | FR_ANCHOR_BASELINE, 0,
                      THEME_TICK_LABEL_COLOR);
    }
    /* Axis label, shrunk (to at most 0.6) when longer than the plot's side (a y label:
     * than the room the stack leaves it, label_rooms). */
    if (!ax->show_label)
        return;
    float room = side == SIDE_BOTTOM ? r->x1 - r->x0
                 : side == SIDE_LEFT ? pl->y_label_room_px
                                     : pl->y2_label_room_px;
    float size = text_fit_size(ctx, FR_FONT_REGULAR, th->label_px, ax->spec->label, room);
    if (side == SIDE_BOTTOM) {
        float y = r->y1 + th->tick_len_px + th->gap_px;
        if (ax->show_tick_labels)
            y += vs->tick_h + th->gap_px;
        emit_text(ctx, ax->spec->label, (r->x0 + r->x1) / 2, y, size, FR_FONT_REGULAR,
                  FR_ANCHOR_CENTER | FR_ANCHOR_TOP, 0, THEME_TEXT_COLOR);
    } else if (side == SIDE_LEFT) {
        /* Rotated 90 degrees counter-clockwise: the text's top faces left. All panels'
         * y labels line up at the left margin. */
        emit_text(ctx, ax->spec->label, th->pad_px, (r->y0 + r->y1) / 2, size, FR_FONT_REGULAR,
                  FR_ANCHOR_CENTER | FR_ANCHOR_TOP, 90, THEME_TEXT_COLOR);
    } else {
        emit_text(ctx, ax->spec->label, ctx->chart->cfg.width_px - th->pad_px, (r->y0 + r->y1) / 2,
                  size, FR_FONT_REGULAR, FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM, 90, THEME_TEXT_COLOR);
    }
}
