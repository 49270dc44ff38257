/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drawing the items of a panel: data to pixels in double precision, clipped geometrically
 * (and by the display list's clip rect) before anything becomes a float. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "layout.h"

fr_stroke_style line_stroke(fr_line_style line, float width_px, fr_rgba color)
{
    fr_stroke_style st = {.width_px = width_px, .color = color};
    float w = width_px < 1 ? 1 : width_px;
    switch (line) {
    case FR_LINE_DASHED:
        st.n_dash = 2;
        st.dash_px[0] = 3.7f * w;
        st.dash_px[1] = 1.8f * w;
        break;
    case FR_LINE_DOTTED:
        st.n_dash = 2;
        st.dash_px[0] = 1.0f * w;
        st.dash_px[1] = 1.8f * w;
        break;
    case FR_LINE_DASH_DOT:
        st.n_dash = 4;
        st.dash_px[0] = 6.0f * w;
        st.dash_px[1] = 1.8f * w;
        st.dash_px[2] = 1.0f * w;
        st.dash_px[3] = 1.8f * w;
        break;
    default: break;
    }
    return st;
}

void emit_stroke(emit_ctx *ctx, const fbuf *b, const fr_stroke_style *st)
{
    if (b->n >= 2)
        fr_drawlist_stroke(ctx->dl, b->v, b->n, st);
}

void draw_marker(emit_ctx *ctx, fr_marker m, double x, double y, float size_px, fr_rgba color)
{
    double r = size_px / 2.0;
    float pts[2 * 32];
    size_t n = 0;
    switch (m) {
    case FR_MARKER_CIRCLE:
        n = 24;
        for (size_t i = 0; i < n; i++) {
            double a = 2 * M_PI * (double)i / (double)n;
            pts[2 * i] = (float)(x + r * cos(a));
            pts[2 * i + 1] = (float)(y + r * sin(a));
        }
        break;
    case FR_MARKER_SQUARE: {
        double h = r * 0.886; /* same area as the circle */
        const double sq[8] = {-h, -h, h, -h, h, h, -h, h};
        n = 4;
        for (size_t i = 0; i < 8; i += 2) {
            pts[i] = (float)(x + sq[i]);
            pts[i + 1] = (float)(y + sq[i + 1]);
        }
        break;
    }
    case FR_MARKER_TRIANGLE: {
        double h = r * 1.2;
        n = 3;
        for (size_t i = 0; i < 3; i++) {
            double a = -M_PI / 2 + 2 * M_PI * (double)i / 3.0;
            pts[2 * i] = (float)(x + h * cos(a));
            pts[2 * i + 1] = (float)(y + h * 0.15 + h * sin(a));
        }
        break;
    }
    case FR_MARKER_CROSS: {
        double h = r * 0.85;
        float c[10] = {(float)(x - h), (float)(y - h), (float)(x + h), (float)(y + h), NAN, NAN,
                       (float)(x - h), (float)(y + h), (float)(x + h), (float)(y - h)};
        fr_stroke_style st = {.width_px = fmaxf(1.5f, size_px / 5), .color = color};
        fr_drawlist_stroke(ctx->dl, c, 5, &st);
        return;
    }
    default: return;
    }
    fr_drawlist_fill(ctx->dl, pts, n, color);
}

void obstacle_add(emit_ctx *ctx, panel_layout *pl, const fbuf *poly)
{
    if (poly->n < 2)
        return;
    if (pl->n_obstacles == pl->cap_obstacles) {
        size_t cap = pl->cap_obstacles ? pl->cap_obstacles * 2 : 8;
        fbuf *o = realloc(pl->obstacles, cap * sizeof *o);
        if (!o) {
            ctx_fail(ctx, FR_ERR_NOMEM, "out of memory placing the legend");
            return;
        }
        pl->obstacles = o;
        pl->cap_obstacles = cap;
    }
    fbuf *dst = &pl->obstacles[pl->n_obstacles++];
    memset(dst, 0, sizeof *dst);
    for (size_t i = 0; i < poly->n; i++)
        fbuf_push(dst, poly->v[2 * i], poly->v[2 * i + 1]);
    if (dst->failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory placing the legend");
}

/* The plot rect grown by m px: geometry is cut there, the display list clips exactly. */
clip_rect plot_grown(const fr_rect_px *r, double m)
{
    return (clip_rect){r->x0 - m, r->y0 - m, r->x1 + m, r->y1 + m};
}

void scratch_free(scratch *s)
{
    free(s->x);
    free(s->y);
    s->x = s->y = NULL;
    s->cap = 0;
}

bool scratch_fit(scratch *s, size_t n)
{
    if (n <= s->cap)
        return !s->failed;
    double *x = realloc(s->x, n * sizeof *x);
    if (!x) {
        s->failed = true;
        return false;
    }
    s->x = x;
    double *y = realloc(s->y, n * sizeof *y);
    if (!y) {
        s->failed = true;
        return false;
    }
    s->y = y;
    s->cap = n;
    return true;
}

const axis_layout *item_yaxis(const panel_layout *pl, const chart_item *it)
{
    return it->on_y2 ? &pl->y2 : &pl->y;
}

float scaled_px(const emit_ctx *ctx, float v_px, float dflt)
{
    return v_px > 0 ? v_px * ctx->th.k : dflt;
}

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
    float w = scaled_px(ctx, st->width_px, ctx->th.line_width_px);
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

/* The span of a band along its axis in pixels, limited to lim0..lim1. On a log axis a bound
 * at or below 0 means "beyond the low end". */
static double bound_px(const axis_layout *a, double v)
{
    if (a->log && !(v > 0))
        return a->p0 - (a->p1 > a->p0 ? 1e12 : -1e12);
    return axis_to_px(a, v);
}

bool band_span_px(const axis_layout *a, double v0, double v1, double lim0, double lim1, double *p0,
                  double *p1)
{
    double a0 = bound_px(a, v0), a1 = bound_px(a, v1);
    *p0 = fmax(fmin(a0, a1), lim0);
    *p1 = fmin(fmax(a0, a1), lim1);
    return *p1 > *p0;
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
    float w = scaled_px(ctx, it->series.width_px, ctx->th.ref_width_px);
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

void series_emit(emit_ctx *ctx, panel_layout *pl, int layer)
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
            if (layer == 0)
                draw_span(ctx, pl, it);
            else if (layer == 2)
                labels_submit(ctx, pl, it, i);
            break;
        case ITEM_BAND:
            if (layer == 0)
                draw_band(ctx, pl, it, &s, &out);
            break;
        case ITEM_LINE:
            if (layer == 1)
                draw_line(ctx, pl, it, &s, &out);
            break;
        case ITEM_HLINE:
        case ITEM_VLINE:
            if (layer == 1)
                draw_ref(ctx, pl, it, &out);
            else if (layer == 2)
                labels_submit(ctx, pl, it, i);
            break;
        case ITEM_POINT:
            if (layer == 1) {
                double x = axis_to_px(&pl->x, it->v[0]);
                double y = axis_to_px(item_yaxis(pl, it), it->v[1]);
                float ms = scaled_px(ctx, it->series.marker_size_px, ctx->th.marker_px);
                clip_rect cr = plot_grown(&pl->plot, ms / 2);
                if (x >= cr.x0 && x <= cr.x1 && y >= cr.y0 && y <= cr.y1) {
                    draw_marker(ctx, it->series.marker, x, y, ms, it->series.color);
                    marker_add(ctx, pl, x - ms / 2, y - ms / 2, x + ms / 2, y + ms / 2);
                }
            } else if (layer == 2) {
                labels_submit(ctx, pl, it, i);
            }
            break;
        case ITEM_TEXT:
            if (layer == 2)
                annotation_submit(ctx, pl, it, i);
            break;
        case ITEM_POLYGON:
        case ITEM_CIRCLE:
        case ITEM_ARC:
            if (layer == 1)
                shape_emit(ctx, pl, it, &s, &out);
            break;
        case ITEM_DIMENSION:
            if (layer == 1)
                dimension_emit(ctx, pl, it, i);
            break;
        }
    }
    if (s.failed || out.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory drawing the chart");
    scratch_free(&s);
    fbuf_free(&out);
}
