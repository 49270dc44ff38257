/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Line art for drawing panels: polygons, circles, arcs and dimension lines (their labels
 * submitted for placement). */
#include <math.h>

#include "paint.h"

/* Fill and outline a closed shape given in pixels. */
static void draw_closed(emit_ctx *ctx, panel_layout *pl, const fr_shape_style *st, double *x,
                        double *y, size_t n, fbuf *out)
{
    float w = scaled_px(ctx, st->width_lpx, ctx->th.shape_width_px);
    clip_rect cr = plot_grown(&pl->plot, w + 1);
    if (st->fill.a > 0) {
        clip_polygon(&cr, x, y, n, out);
        if (out->n >= 3)
            fr_drawlist_fill(ctx->dl, out->v, out->n, st->fill);
    }
    if (st->line != FR_LINE_NONE) {
        /* Close the ring explicitly so clipping can cut the closing edge too. */
        x[n] = x[0];
        y[n] = y[0];
        fbuf_clear(out);
        clip_polyline(&cr, x, y, n + 1, out);
        fr_stroke_style ss = line_stroke(st->line, w, st->stroke);
        emit_stroke(ctx, out, &ss);
        obstacle_add(ctx, pl, out); /* labels prefer spots off the outline */
    }
}

static size_t circle_segments(double r_px)
{
    size_t n = (size_t)fmin(360, fmax(24, r_px * 0.8));
    return n;
}

void shape_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, scratch *s, fbuf *out)
{
    const axis_layout *ya = &pl->y;
    if (it->kind == ITEM_POLYGON) {
        if (!scratch_fit(s, it->n + 1))
            return;
        for (size_t i = 0; i < it->n; i++) {
            s->x[i] = axis_to_px(&pl->x, it->x[i]);
            s->y[i] = axis_to_px(ya, it->y[i]);
        }
        draw_closed(ctx, pl, &it->shape, s->x, s->y, it->n, out);
        return;
    }
    double cx = it->v[0], cy = it->v[1], r = it->v[2];
    double rx = fabs(axis_to_px(&pl->x, cx + r) - axis_to_px(&pl->x, cx));
    double ry = fabs(axis_to_px(ya, cy + r) - axis_to_px(ya, cy));
    size_t n = circle_segments(fmax(rx, ry));
    if (!scratch_fit(s, n + 2))
        return;
    if (it->kind == ITEM_CIRCLE) {
        for (size_t i = 0; i < n; i++) {
            double a = 2 * M_PI * (double)i / (double)n;
            s->x[i] = axis_to_px(&pl->x, cx + r * cos(a));
            s->y[i] = axis_to_px(ya, cy + r * sin(a));
        }
        draw_closed(ctx, pl, &it->shape, s->x, s->y, n, out);
        /* A small circle is a symbol (a hub, the c.g.): no text over it. */
        double rpx = fmax(rx, ry), px = axis_to_px(&pl->x, cx), py = axis_to_px(ya, cy);
        if (rpx <= 2 * ctx->th.marker_px)
            marker_add(ctx, pl, px - rpx, py - rpx, px + rpx, py + rpx);
        return;
    }
    /* ARC */
    double a0 = it->v[3] * M_PI / 180, a1 = it->v[4] * M_PI / 180;
    for (size_t i = 0; i <= n; i++) {
        double a = a0 + (a1 - a0) * (double)i / (double)n;
        s->x[i] = axis_to_px(&pl->x, cx + r * cos(a));
        s->y[i] = axis_to_px(ya, cy + r * sin(a));
    }
    if (it->shape.line == FR_LINE_NONE)
        return;
    float w = scaled_px(ctx, it->shape.width_lpx, ctx->th.shape_width_px);
    clip_rect cr = plot_grown(&pl->plot, w + 1);
    fbuf_clear(out);
    clip_polyline(&cr, s->x, s->y, n + 1, out);
    fr_stroke_style ss = line_stroke(it->shape.line, w, it->shape.stroke);
    emit_stroke(ctx, out, &ss);
}

void dimension_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, size_t order)
{
    const axis_layout *xa = &pl->x, *ya = &pl->y;
    double x0 = it->v[0], y0 = it->v[1], x1 = it->v[2], y1 = it->v[3], off = it->v[4];
    double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
    double nx = -dy / len * off, ny = dx / len * off;
    /* Pixels */
    double p0x = axis_to_px(xa, x0), p0y = axis_to_px(ya, y0);
    double p1x = axis_to_px(xa, x1), p1y = axis_to_px(ya, y1);
    double d0x = axis_to_px(xa, x0 + nx), d0y = axis_to_px(ya, y0 + ny);
    double d1x = axis_to_px(xa, x1 + nx), d1y = axis_to_px(ya, y1 + ny);
    if (isnan(p0x + p0y + p1x + p1y + d0x + d0y + d1x + d1y))
        return;
    const fr_shape_style *st = &it->shape;
    float w = scaled_px(ctx, st->width_lpx, ctx->th.shape_width_px) * 0.6f;
    if (w < 1)
        w = 1;
    /* Extension lines: from a small gap off the object to a little beyond the dimension
     * line. */
    double enx = d0x - p0x, eny = d0y - p0y, el = hypot(enx, eny);
    if (el > 1) {
        enx /= el;
        eny /= el;
        double gap = fmin(ctx->th.gap_px * 0.6, el * 0.3), over = ctx->th.gap_px;
        double ex[5] = {p0x + enx * gap, d0x + enx * over, NAN, p1x + enx * gap, d1x + enx * over};
        double ey[5] = {p0y + eny * gap, d0y + eny * over, NAN, p1y + eny * gap, d1y + eny * over};
        fbuf b = {0};
        clip_rect cr = plot_grown(&pl->plot, w + 1);
        clip_polyline(&cr, ex, ey, 5, &b);
        fr_stroke_style ss = {.width_px = w, .color = st->stroke};
        emit_stroke(ctx, &b, &ss);
        if (b.failed)
            ctx_fail(ctx, FR_ERR_NOMEM, "out of memory drawing a dimension");
        fbuf_free(&b);
    } else {
        enx = 0;
        eny = -1;
    }
    arrow_emit(ctx, pl, d0x, d0y, d1x, d1y, w, st->stroke, true);
    /* Its arrowheads are marks no text may cover; the lines are data for label placement. */
    double hh = fmax(4 * w, 10 * ctx->th.k);
    marker_add(ctx, pl, d0x - hh, d0y - hh, d0x + hh, d0y + hh);
    marker_add(ctx, pl, d1x - hh, d1y - hh, d1x + hh, d1y + hh);
    fbuf ob = {0};
    const double ox[8] = {d0x, d1x, NAN, p0x, d0x, NAN, p1x, d1x};
    const double oy[8] = {d0y, d1y, NAN, p0y, d0y, NAN, p1y, d1y};
    clip_polyline(&(clip_rect){pl->plot.x0, pl->plot.y0, pl->plot.x1, pl->plot.y1}, ox, oy, 8, &ob);
    obstacle_add(ctx, pl, &ob);
    if (ob.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory drawing a dimension");
    fbuf_free(&ob);
    if (!it->label)
        return;
    /* The label sits on the outer side of the dimension line, centred; else on the inner
     * side, or moved along the line towards either end. */
    label_req q = {.text = it->label,
                   .short_text = it->short_label,
                   .font = FR_FONT_REGULAR,
                   .size_px = ctx->th.annot_px,
                   .color = THEME_TEXT_COLOR,
                   .priority = it->priority,
                   .placement = it->placement,
                   .group = it->group,
                   .order = order};
    double gp = ctx->th.gap_px * 0.5;
    const double along[5] = {0.5, 0.3, 0.7, 0.15, 0.85};
    for (int side = 0; side < 2; side++) {
        double sx = side == 0 ? enx : -enx, sy = side == 0 ? eny : -eny;
        int anchor;
        if (fabs(sy) >= fabs(sx))
            anchor = FR_ANCHOR_CENTER | (sy > 0 ? FR_ANCHOR_TOP : FR_ANCHOR_BOTTOM);
        else
            anchor = FR_ANCHOR_MIDDLE | (sx > 0 ? FR_ANCHOR_LEFT : FR_ANCHOR_RIGHT);
        for (int k = 0; k < 5; k++) {
            double mx = d0x + (d1x - d0x) * along[k] + sx * gp;
            double my = d0y + (d1y - d0y) * along[k] + sy * gp;
            q.spot[q.n_spots++] = (label_spot){mx, my, anchor};
        }
    }
    /* A dimension too short for its text has it beyond an end, level with the line (as a
     * drawing office does), so the full text with its unit can still be read. */
    double ux = d1x - d0x, uy = d1y - d0y, ul = hypot(ux, uy);
    if (ul > 0 && fabs(uy) < 0.5 * ul) {
        double hd = hh + gp;
        bool right = ux > 0;
        q.spot[q.n_spots++] = (label_spot){right ? d1x + hd : d1x - hd, d1y,
                                           FR_ANCHOR_MIDDLE | (right ? FR_ANCHOR_LEFT : FR_ANCHOR_RIGHT)};
        q.spot[q.n_spots++] = (label_spot){right ? d0x - hd : d0x + hd, d0y,
                                           FR_ANCHOR_MIDDLE | (right ? FR_ANCHOR_RIGHT : FR_ANCHOR_LEFT)};
    }
    place_submit(ctx, pl, &q);
}
