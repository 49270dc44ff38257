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
    default:
        break;
    }
    return st;
}

static void stroke_buf(emit_ctx *ctx, const fbuf *b, const fr_stroke_style *st)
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
    default:
        return;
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
static clip_rect grown(const fr_rect_px *r, double m)
{
    return (clip_rect){r->x0 - m, r->y0 - m, r->x1 + m, r->y1 + m};
}

typedef struct scratch {
    double *x, *y;
    size_t cap;
    bool failed;
} scratch;

static bool scratch_fit(scratch *s, size_t n)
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

static const axis_layout *yaxis(const panel_layout *pl, const chart_item *it)
{
    return it->on_y2 ? &pl->y2 : &pl->y;
}

static float px(const emit_ctx *ctx, float v_px, float dflt)
{
    return v_px > 0 ? v_px * ctx->th.k : dflt;
}

static void draw_line(emit_ctx *ctx, panel_layout *pl, const chart_item *it, scratch *s,
                      fbuf *out)
{
    const axis_layout *ya = yaxis(pl, it);
    if (!scratch_fit(s, it->n))
        return;
    for (size_t i = 0; i < it->n; i++) {
        s->x[i] = axis_to_px(&pl->x, it->x[i]);
        s->y[i] = axis_to_px(ya, it->y[i]);
    }
    const fr_series_style *st = &it->series;
    float w = px(ctx, st->width_px, ctx->th.line_width_px);
    if (st->line != FR_LINE_NONE) {
        fbuf_clear(out);
        clip_rect cr = grown(&pl->plot, w + 1);
        clip_polyline(&cr, s->x, s->y, it->n, out);
        fr_stroke_style ss = line_stroke(st->line, w, st->color);
        stroke_buf(ctx, out, &ss);
        obstacle_add(ctx, pl, out);
    }
    if (st->marker != FR_MARKER_NONE) {
        float ms = px(ctx, st->marker_size_px, ctx->th.marker_px);
        clip_rect cr = grown(&pl->plot, ms / 2);
        int every = st->marker_every > 1 ? st->marker_every : 1;
        fbuf_clear(out);
        for (size_t i = 0; i < it->n; i += (size_t)every) {
            double x = s->x[i], y = s->y[i];
            if (!(x >= cr.x0 && x <= cr.x1 && y >= cr.y0 && y <= cr.y1))
                continue; /* also drops NaN */
            draw_marker(ctx, st->marker, x, y, ms, st->color);
            /* A marker is an obstacle the size of its diameter. */
            fbuf_push(out, x - ms / 2, y);
            fbuf_push(out, x + ms / 2, y);
            fbuf_break(out);
        }
        obstacle_add(ctx, pl, out);
    }
}

static void draw_band(emit_ctx *ctx, panel_layout *pl, const chart_item *it, scratch *s,
                      fbuf *out)
{
    const axis_layout *ya = yaxis(pl, it);
    if (!scratch_fit(s, 2 * it->n))
        return;
    clip_rect cr = grown(&pl->plot, 1);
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
                    stroke_buf(ctx, out, &ss);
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

static bool span_px(const axis_layout *a, double v0, double v1, double lim0, double lim1,
                    double *p0, double *p1)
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
        if (!span_px(yaxis(pl, it), it->v[0], it->v[1], r->y0, r->y1, &p0, &p1))
            return;
        fr_drawlist_rect(ctx->dl, (fr_rect_px){r->x0, (float)p0, r->x1, (float)p1},
                         it->fill.color);
    } else {
        if (!span_px(&pl->x, it->v[0], it->v[1], r->x0, r->x1, &p0, &p1))
            return;
        fr_drawlist_rect(ctx->dl, (fr_rect_px){(float)p0, r->y0, (float)p1, r->y1},
                         it->fill.color);
    }
}

static void draw_ref(emit_ctx *ctx, panel_layout *pl, const chart_item *it, fbuf *out)
{
    const fr_rect_px *r = &pl->plot;
    float w = px(ctx, it->series.width_px, ctx->th.ref_width_px);
    fbuf_clear(out);
    if (it->kind == ITEM_HLINE) {
        double p = axis_to_px(yaxis(pl, it), it->v[0]);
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
    stroke_buf(ctx, out, &ss);
    obstacle_add(ctx, pl, out);
}

/* Fill and outline a closed shape given in pixels. */
static void draw_closed(emit_ctx *ctx, panel_layout *pl, const fr_shape_style *st, double *x,
                        double *y, size_t n, fbuf *out)
{
    float w = px(ctx, st->width_px, ctx->th.shape_width_px);
    clip_rect cr = grown(&pl->plot, w + 1);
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
        stroke_buf(ctx, out, &ss);
    }
}

static size_t circle_segments(double r_px)
{
    size_t n = (size_t)fmin(360, fmax(24, r_px * 0.8));
    return n;
}

static void draw_shape(emit_ctx *ctx, panel_layout *pl, const chart_item *it, scratch *s,
                       fbuf *out)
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
    float w = px(ctx, it->shape.width_px, ctx->th.shape_width_px);
    clip_rect cr = grown(&pl->plot, w + 1);
    fbuf_clear(out);
    clip_polyline(&cr, s->x, s->y, n + 1, out);
    fr_stroke_style ss = line_stroke(it->shape.line, w, it->shape.stroke);
    stroke_buf(ctx, out, &ss);
}

/* A filled arrow head with its tip at (tx, ty), pointing along (dx, dy) (unit). */
static void arrow_head(emit_ctx *ctx, double tx, double ty, double dx, double dy, float len,
                       fr_rgba color)
{
    double bx = tx - dx * len, by = ty - dy * len;
    double hw = len * 0.38;
    float tri[6] = {(float)tx, (float)ty, (float)(bx - dy * hw), (float)(by + dx * hw),
                    (float)(bx + dy * hw), (float)(by - dx * hw)};
    fr_drawlist_fill(ctx->dl, tri, 3, color);
}

/* A line from (x0, y0) to an arrow tip at (x1, y1), pixels. */
static void arrow(emit_ctx *ctx, panel_layout *pl, double x0, double y0, double x1, double y1,
                  float w, fr_rgba color, bool head_at_start)
{
    double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
    if (!(len > 1))
        return;
    dx /= len;
    dy /= len;
    float head = fmaxf(4 * w, 10 * ctx->th.k);
    if (head > len * 0.45)
        head = (float)(len * 0.45);
    double sx = x0 + (head_at_start ? dx * head * 0.8 : 0), sy = y0 + (head_at_start ? dy * head * 0.8 : 0);
    double ex = x1 - dx * head * 0.8, ey = y1 - dy * head * 0.8;
    double lx[2] = {sx, ex}, ly[2] = {sy, ey};
    fbuf seg = {0};
    clip_rect cr = grown(&pl->plot, w + 1);
    clip_polyline(&cr, lx, ly, 2, &seg);
    fr_stroke_style ss = {.width_px = w, .color = color};
    stroke_buf(ctx, &seg, &ss);
    if (seg.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory drawing an arrow");
    fbuf_free(&seg);
    if (x1 > cr.x0 && x1 < cr.x1 && y1 > cr.y0 && y1 < cr.y1)
        arrow_head(ctx, x1, y1, dx, dy, head, color);
    if (head_at_start && x0 > cr.x0 && x0 < cr.x1 && y0 > cr.y0 && y0 < cr.y1)
        arrow_head(ctx, x0, y0, -dx, -dy, head, color);
}

static void text_box(const fr_text_metrics *m, double x, double y, int anchor, double *bx0,
                     double *by0, double *bx1, double *by1);

/* Text in the plot, also recorded as an obstacle (its box's diagonals and midline) so the
 * legend avoids labels too. */
static void text_px(emit_ctx *ctx, panel_layout *pl, const char *s, double x, double y,
                    float size, fr_font_style font, int anchor, fr_rgba color)
{
    if (!(x > -1e6 && x < 1e6 && y > -1e6 && y < 1e6))
        return; /* far outside; clipped anyway */
    fr_text_style ts = {.size_px = size, .color = color, .font = font, .anchor = anchor};
    fr_drawlist_text(ctx->dl, s, (float)x, (float)y, &ts);
    fr_text_metrics m = ctx_measure(ctx, font, size, s);
    double x0, y0, x1, y1;
    text_box(&m, x, y, anchor, &x0, &y0, &x1, &y1);
    fbuf b = {0};
    fbuf_push(&b, x0, y0);
    fbuf_push(&b, x1, y1);
    fbuf_break(&b);
    fbuf_push(&b, x0, y1);
    fbuf_push(&b, x1, y0);
    fbuf_break(&b);
    fbuf_push(&b, x0, (y0 + y1) / 2);
    fbuf_push(&b, x1, (y0 + y1) / 2);
    obstacle_add(ctx, pl, &b);
    if (b.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory placing the legend");
    fbuf_free(&b);
}

static void draw_dimension(emit_ctx *ctx, panel_layout *pl, const chart_item *it)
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
    float w = px(ctx, st->width_px, ctx->th.shape_width_px) * 0.6f;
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
        clip_rect cr = grown(&pl->plot, w + 1);
        clip_polyline(&cr, ex, ey, 5, &b);
        fr_stroke_style ss = {.width_px = w, .color = st->stroke};
        stroke_buf(ctx, &b, &ss);
        if (b.failed)
            ctx_fail(ctx, FR_ERR_NOMEM, "out of memory drawing a dimension");
        fbuf_free(&b);
    } else {
        enx = 0;
        eny = -1;
    }
    arrow(ctx, pl, d0x, d0y, d1x, d1y, w, st->stroke, true);
    if (!it->label)
        return;
    /* The label sits on the outer side of the dimension line, centred. */
    double mx = (d0x + d1x) / 2 + enx * ctx->th.gap_px * 0.5;
    double my = (d0y + d1y) / 2 + eny * ctx->th.gap_px * 0.5;
    int anchor;
    if (fabs(eny) >= fabs(enx))
        anchor = FR_ANCHOR_CENTER | (eny > 0 ? FR_ANCHOR_TOP : FR_ANCHOR_BOTTOM);
    else
        anchor = FR_ANCHOR_MIDDLE | (enx > 0 ? FR_ANCHOR_LEFT : FR_ANCHOR_RIGHT);
    text_px(ctx, pl, it->label, mx, my, ctx->th.annot_px, FR_FONT_REGULAR, anchor, THEME_TEXT_COLOR);
}

/* The box of text drawn at (x, y) with an anchor (unrotated). */
static void text_box(const fr_text_metrics *m, double x, double y, int anchor, double *bx0,
                     double *by0, double *bx1, double *by1)
{
    double w = m->width_px, asc = m->ascent_px, desc = m->descent_px;
    int h = anchor & FR_ANCHOR_HMASK, v = anchor & FR_ANCHOR_VMASK;
    double left = h == FR_ANCHOR_CENTER ? x - w / 2 : h == FR_ANCHOR_RIGHT ? x - w : x;
    double base = v == FR_ANCHOR_TOP      ? y + asc
                  : v == FR_ANCHOR_MIDDLE ? y + (asc - desc) / 2
                  : v == FR_ANCHOR_BOTTOM ? y - desc
                                          : y;
    *bx0 = left;
    *bx1 = left + w;
    *by0 = base - asc;
    *by1 = base + desc;
}

static void draw_annotation(emit_ctx *ctx, panel_layout *pl, const chart_item *it)
{
    const fr_annotation *a = &it->ann;
    const axis_layout *ya = yaxis(pl, it);
    float size = a->size_px > 0 ? a->size_px * ctx->th.k : ctx->th.annot_px;
    fr_font_style font = a->bold ? FR_FONT_BOLD : FR_FONT_REGULAR;
    double x = axis_to_px(&pl->x, a->x), y = axis_to_px(ya, a->y);
    if (isnan(x) || isnan(y))
        return;
    text_px(ctx, pl, a->text, x, y, size, font, a->anchor, a->color);
    if (!a->arrow)
        return;
    double tx = axis_to_px(&pl->x, a->arrow_x), ty = axis_to_px(ya, a->arrow_y);
    if (isnan(tx) || isnan(ty))
        return;
    fr_text_metrics m = ctx_measure(ctx, font, size, a->text);
    double bx0, by0, bx1, by1;
    text_box(&m, x, y, a->anchor, &bx0, &by0, &bx1, &by1);
    double g = ctx->th.gap_px * 0.5;
    bx0 -= g, by0 -= g, bx1 += g, by1 += g;
    if (tx >= bx0 && tx <= bx1 && ty >= by0 && ty <= by1)
        return; /* the tip is under the text */
    /* Start where the line from the box centre to the tip leaves the box. */
    double cx = (bx0 + bx1) / 2, cy = (by0 + by1) / 2;
    double sx = cx, sy = cy, ex = tx, ey = ty, t0, t1;
    clip_rect box = {bx0, by0, bx1, by1};
    if (clip_segment(&box, &sx, &sy, &ex, &ey, &t0, &t1)) {
        sx = ex;
        sy = ey;
    }
    arrow(ctx, pl, sx, sy, tx, ty, ctx->th.ref_width_px * 0.9f, a->color, false);
}

typedef struct label_spot {
    double x, y;
    int anchor;
} label_spot;

/* The first spot whose text box stays clear of the legend (named corners) and inside the
 * plot; the first spot when none does. */
static void place_label(emit_ctx *ctx, panel_layout *pl, const char *text, float size,
                        const label_spot *spots, size_t n, const fr_rect_px *legend,
                        fr_rgba color)
{
    fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, size, text);
    const fr_rect_px *r = &pl->plot;
    size_t pick = 0;
    for (size_t i = 0; i < n; i++) {
        double x0, y0, x1, y1;
        text_box(&m, spots[i].x, spots[i].y, spots[i].anchor, &x0, &y0, &x1, &y1);
        bool inside = x0 >= r->x0 && x1 <= r->x1 && y0 >= r->y0 && y1 <= r->y1;
        bool clear = !legend || x1 <= legend->x0 || x0 >= legend->x1 || y1 <= legend->y0 ||
                     y0 >= legend->y1;
        if (inside && clear) {
            pick = i;
            break;
        }
    }
    text_px(ctx, pl, text, spots[pick].x, spots[pick].y, size, FR_FONT_REGULAR,
            spots[pick].anchor, color);
}

static void draw_labels(emit_ctx *ctx, panel_layout *pl, const chart_item *it,
                        const fr_rect_px *legend)
{
    const chart_theme *th = &ctx->th;
    const fr_rect_px *r = &pl->plot;
    if (!it->label)
        return;
    float size = th->annot_px;
    double g = th->gap_px;
    switch (it->kind) {
    case ITEM_HLINE: {
        double p = axis_to_px(yaxis(pl, it), it->v[0]);
        if (!(p >= r->y0 && p <= r->y1))
            return;
        /* Above the right end; else the left end; else below. */
        const label_spot spots[4] = {
            {r->x1 - g, p - g * 0.5, FR_ANCHOR_RIGHT | FR_ANCHOR_BOTTOM},
            {r->x0 + g, p - g * 0.5, FR_ANCHOR_LEFT | FR_ANCHOR_BOTTOM},
            {r->x1 - g, p + g * 0.5, FR_ANCHOR_RIGHT | FR_ANCHOR_TOP},
            {r->x0 + g, p + g * 0.5, FR_ANCHOR_LEFT | FR_ANCHOR_TOP}};
        place_label(ctx, pl, it->label, size, spots, 4, legend, it->series.color);
        break;
    }
    case ITEM_VLINE: {
        double p = axis_to_px(&pl->x, it->v[0]);
        if (!(p >= r->x0 && p <= r->x1))
            return;
        /* Right of the top end; else left of it; else at the bottom. */
        const label_spot spots[4] = {
            {p + g * 0.6, r->y0 + g * 0.6, FR_ANCHOR_LEFT | FR_ANCHOR_TOP},
            {p - g * 0.6, r->y0 + g * 0.6, FR_ANCHOR_RIGHT | FR_ANCHOR_TOP},
            {p + g * 0.6, r->y1 - g * 0.6, FR_ANCHOR_LEFT | FR_ANCHOR_BOTTOM},
            {p - g * 0.6, r->y1 - g * 0.6, FR_ANCHOR_RIGHT | FR_ANCHOR_BOTTOM}};
        place_label(ctx, pl, it->label, size, spots, 4, legend, it->series.color);
        break;
    }
    case ITEM_HBAND: {
        double p0, p1;
        if (!span_px(yaxis(pl, it), it->v[0], it->v[1], r->y0, r->y1, &p0, &p1))
            return;
        fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, size, it->label);
        if (p1 - p0 >= m.ascent_px + m.descent_px + th->gap_px)
            text_px(ctx, pl, it->label, r->x0 + th->gap_px, p0 + th->gap_px * 0.5, size,
                    FR_FONT_REGULAR, FR_ANCHOR_LEFT | FR_ANCHOR_TOP, THEME_TEXT_COLOR);
        else
            text_px(ctx, pl, it->label, r->x0 + th->gap_px, (p0 + p1) / 2, size, FR_FONT_REGULAR,
                    FR_ANCHOR_LEFT | FR_ANCHOR_MIDDLE, THEME_TEXT_COLOR);
        break;
    }
    case ITEM_VBAND: {
        double p0, p1;
        if (!span_px(&pl->x, it->v[0], it->v[1], r->x0, r->x1, &p0, &p1))
            return;
        text_px(ctx, pl, it->label, (p0 + p1) / 2, r->y0 + th->gap_px * 0.6, size,
                FR_FONT_REGULAR, FR_ANCHOR_CENTER | FR_ANCHOR_TOP, THEME_TEXT_COLOR);
        break;
    }
    case ITEM_POINT: {
        double x = axis_to_px(&pl->x, it->v[0]), y = axis_to_px(yaxis(pl, it), it->v[1]);
        if (isnan(x) || isnan(y))
            return;
        float ms = px(ctx, it->series.marker_size_px, th->marker_px);
        fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, size, it->label);
        double lx = x + ms / 2 + th->gap_px * 0.6;
        if (lx + m.width_px > r->x1)
            text_px(ctx, pl, it->label, x - ms / 2 - th->gap_px * 0.6, y, size, FR_FONT_REGULAR,
                    FR_ANCHOR_RIGHT | FR_ANCHOR_MIDDLE, THEME_TEXT_COLOR);
        else
            text_px(ctx, pl, it->label, lx, y, size, FR_FONT_REGULAR,
                    FR_ANCHOR_LEFT | FR_ANCHOR_MIDDLE, THEME_TEXT_COLOR);
        break;
    }
    default:
        break;
    }
}

void series_emit(emit_ctx *ctx, panel_layout *pl, int layer)
{
    const fr_panel *p = pl->panel;
    fr_rect_px legend_box;
    const fr_rect_px *legend = NULL;
    if (layer == 2 && legend_fixed_box(ctx, pl, &legend_box))
        legend = &legend_box;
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
                draw_labels(ctx, pl, it, legend);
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
                draw_labels(ctx, pl, it, legend);
            break;
        case ITEM_POINT:
            if (layer == 1) {
                double x = axis_to_px(&pl->x, it->v[0]);
                double y = axis_to_px(yaxis(pl, it), it->v[1]);
                float ms = px(ctx, it->series.marker_size_px, ctx->th.marker_px);
                clip_rect cr = grown(&pl->plot, ms / 2);
                if (x >= cr.x0 && x <= cr.x1 && y >= cr.y0 && y <= cr.y1)
                    draw_marker(ctx, it->series.marker, x, y, ms, it->series.color);
            } else if (layer == 2) {
                draw_labels(ctx, pl, it, legend);
            }
            break;
        case ITEM_TEXT:
            if (layer == 2)
                draw_annotation(ctx, pl, it);
            break;
        case ITEM_POLYGON:
        case ITEM_CIRCLE:
        case ITEM_ARC:
            if (layer == 1)
                draw_shape(ctx, pl, it, &s, &out);
            break;
        case ITEM_DIMENSION:
            if (layer == 1)
                draw_dimension(ctx, pl, it);
            break;
        }
    }
    if (s.failed || out.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory drawing the chart");
    free(s.x);
    free(s.y);
    fbuf_free(&out);
}
