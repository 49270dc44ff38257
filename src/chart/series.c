/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The per-item dispatcher of a panel, layer by layer, and the data items it draws itself:
 * lines, markers, bands and reference lines, in double precision, clipped geometrically
 * (and by the display list's clip rect) before anything becomes a float. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "paint.h"

static void draw_line(emit_ctx *ctx, panel_layout *pl, const chart_item *it, scratch *s, fbuf *out)
{
    const axis_layout *ya = item_yaxis(pl, it);
    if (!scratch_fit(s, it->n))
        return;
    for (size_t i = 0; i < it->n; i++) {
        s->x[i] = axis_to_px(&pl->x, it->x[i]);
        s->y[i] = axis_to_px(ya, it->y[i]);
    }
    const fr_series_style *st = &it->series;
    float w = scaled_px(ctx, st->width_lpx, ctx->th.line_width_px);
    if (st->line != FR_LINE_NONE) {
        fbuf_clear(out);
        clip_rect cr = plot_grown(&pl->plot, w + 1);
        clip_polyline(&cr, s->x, s->y, it->n, out);
        fr_stroke_style ss = line_stroke(st->line, w, st->color);
        emit_stroke(ctx, out, &ss);
        obstacle_add(ctx, pl, out);
    }
    if (st->marker != FR_MARKER_NONE) {
        float ms = scaled_px(ctx, st->marker_size_px, ctx->th.marker_px);
        clip_rect cr = plot_grown(&pl->plot, ms / 2);
        int every = st->marker_every > 1 ? st->marker_every : 1;
        fbuf_clear(out);
        for (size_t i = 0; i < it->n; i += (size_t)every) {
            double x = s->x[i], y = s->y[i];
            if (!(x >= cr.x0 && x <= cr.x1 && y >= cr.y0 && y <= cr.y1))
                continue; /* also drops NaN */
            draw_marker(ctx, st->marker, x, y, ms, st->color);
            marker_add(ctx, pl, x - ms / 2, y - ms / 2, x + ms / 2, y + ms / 2);
            /* A marker is an obstacle the size of its diameter. */
            fbuf_push(out, x - ms / 2, y);
            fbuf_push(out, x + ms / 2, y);
            fbuf_break(out);
        }
        obstacle_add(ctx, pl, out);
    }
}

static void draw_band(emit_ctx *ctx, panel_layout *pl, const chart_item *it, scratch *s, fbuf *out)
{
    const axis_layout *ya = item_yaxis(pl, it);
    if (!scratch_fit(s, 2 * it->n))
        return;
    clip_rect cr = plot_grown(&pl->plot, 1);
    size_t i = 0;
    while (i < it->n) {
        /* One run of drawable points. */
        size_t n = 0;
        for (; i < it->n; i++) {
            double x = axis_to_px(&pl->x, it->x[i]);
            double lo = axis_to_px(ya, it->y[i]), hi = axis_to_px(ya, it->y_hi[i]);
            if (isnan(x) || isnan(lo) || isnan(hi))
                break;
            s->x[n] = x;
            s->y[n] = lo;
            n++;
        }
        size_t run_end = i;
        for (size_t k = 0; k < n; k++) { /* the upper edge backwards */
            size_t src = run_end - 1 - k;
            s->x[n + k] = axis_to_px(&pl->x, it->x[src]);
            s->y[n + k] = axis_to_px(ya, it->y_hi[src]);
        }
        if (n >= 2) {
            clip_polygon(&cr, s->x, s->y, 2 * n, out);
            if (out->n >= 3)
                fr_drawlist_fill(ctx->dl, out->v, out->n, it->fill.color);
            fr_rgba edge = it->fill.color;
            edge.a = 255;
            float w = it->fill.outline_width_px * ctx->th.k;
            for (int e = 0; e < 2; e++) {
                fbuf_clear(out);
                clip_polyline(&cr, s->x + e * n, s->y + e * n, n, out);
                obstacle_add(ctx, pl, out);
                if (w > 0) {
                    fr_stroke_style ss = {.width_px = w, .color = edge};
                    emit_stroke(ctx, out, &ss);
                }
            }
        }
        i++; /* skip the undrawable point */
    }
}

static void draw_span(emit_ctx *ctx, panel_layout *pl, const chart_item *it)
{
    const fr_rect_px *r = &pl->plot;
    double p0, p1;
    if (it->kind == ITEM_HBAND) {
        if (!band_span_px(item_yaxis(pl, it), it->v[0], it->v[1], r->y0, r->y1, &p0, &p1))
            return;
        fr_drawlist_rect(ctx->dl, (fr_rect_px){r->x0, (float)p0, r->x1, (float)p1}, it->fill.color);
    } else {
        if (!band_span_px(&pl->x, it->v[0], it->v[1], r->x0, r->x1, &p0, &p1))
            return;
        fr_drawlist_rect(ctx->dl, (fr_rect_px){(float)p0, r->y0, (float)p1, r->y1}, it->fill.color);
    }
}

static void draw_ref(emit_ctx *ctx, panel_layout *pl, const chart_item *it, fbuf *out)
{
    const fr_rect_px *r = &pl->plot;
    float w = scaled_px(ctx, it->series.width_lpx, ctx->th.ref_width_px);
    fbuf_clear(out);
    if (it->kind == ITEM_HLINE) {
        double p = axis_to_px(item_yaxis(pl, it), it->v[0]);
        if (!(p >= r->y0 - w && p <= r->y1 + w))
            return;
        fbuf_push(out, r->x0, p);
        fbuf_push(out, r->x1, p);
    } else {
        double p = axis_to_px(&pl->x, it->v[0]);
        if (!(p >= r->x0 - w && p <= r->x1 + w))
            return;
        fbuf_push(out, p, r->y0);
        fbuf_push(out, p, r->y1);
    }
    if (it->series.line == FR_LINE_NONE)
        return;
    fr_stroke_style ss = line_stroke(it->series.line, w, it->series.color);
    ss.snap = true;
    emit_stroke(ctx, out, &ss);
    obstacle_add(ctx, pl, out);
}

void series_emit(emit_ctx *ctx, panel_layout *pl, series_layer layer)
{
    const fr_panel *p = pl->panel;
    scratch s = {0};
    fbuf out = {0};
    for (size_t i = 0; i < p->n_items && ctx->status == FR_OK; i++) {
        const chart_item *it = &p->items[i];
        if (it->skipped)
            continue;
        switch (it->kind) {
        case ITEM_HBAND:
        case ITEM_VBAND:
            if (layer == LAYER_UNDER)
                draw_span(ctx, pl, it);
            else if (layer == LAYER_LABELS)
                labels_submit(ctx, pl, it, i);
            break;
        case ITEM_BAND:
            if (layer == LAYER_UNDER)
                draw_band(ctx, pl, it, &s, &out);
            break;
        case ITEM_LINE:
            if (layer == LAYER_DATA)
                draw_line(ctx, pl, it, &s, &out);
            break;
        case ITEM_HLINE:
        case ITEM_VLINE:
            if (layer == LAYER_DATA)
                draw_ref(ctx, pl, it, &out);
            else if (layer == LAYER_LABELS)
                labels_submit(ctx, pl, it, i);
            break;
        case ITEM_POINT:
            if (layer == LAYER_DATA) {
                double x = axis_to_px(&pl->x, it->v[0]);
                double y = axis_to_px(item_yaxis(pl, it), it->v[1]);
                float ms = scaled_px(ctx, it->series.marker_size_px, ctx->th.marker_px);
                clip_rect cr = plot_grown(&pl->plot, ms / 2);
                if (x >= cr.x0 && x <= cr.x1 && y >= cr.y0 && y <= cr.y1) {
                    draw_marker(ctx, it->series.marker, x, y, ms, it->series.color);
                    marker_add(ctx, pl, x - ms / 2, y - ms / 2, x + ms / 2, y + ms / 2);
                }
            } else if (layer == LAYER_LABELS) {
                labels_submit(ctx, pl, it, i);
            }
            break;
        case ITEM_TEXT:
            if (layer == LAYER_LABELS)
                annotation_submit(ctx, pl, it, i);
            break;
        case ITEM_KEY: /* the key as a whole: key_submit */
            break;
        case ITEM_POLYGON:
        case ITEM_CIRCLE:
        case ITEM_ARC:
            if (layer == LAYER_DATA)
                shape_emit(ctx, pl, it, &s, &out);
            break;
        case ITEM_DIMENSION:
            if (layer == LAYER_DATA)
                dimension_emit(ctx, pl, it, i);
            break;
        }
    }
    if (layer == LAYER_LABELS)
        key_submit(ctx, pl); /* the colour key's parts, laid out together */
    if (s.failed || out.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory drawing the chart");
    scratch_free(&s);
    fbuf_free(&out);
}
