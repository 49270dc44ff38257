/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drawing primitives of the chart's item files (series.c, shapes.c, labels.c, legend.c,
 * place.c): strokes, markers, arrows and text in pixels, the obstacles they leave for label
 * and legend placement, and the small conversions they share. Calls nothing above it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "paint.h"
#include "flatride/grow.h"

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
    if (fr_grow((void **)&pl->obstacles, &pl->cap_obstacles, pl->n_obstacles + 1,
                sizeof *pl->obstacles, 8) != FR_OK) {
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory placing the legend");
        return;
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

/* Text in the plot, also recorded as an obstacle (its box's diagonals and midline) so the
 * legend avoids labels too. */
void label_text(emit_ctx *ctx, panel_layout *pl, const char *s, double x, double y, float size,
                fr_font_style font, int anchor, fr_rgba color)
{
    if (!(x > -1e6 && x < 1e6 && y > -1e6 && y < 1e6))
        return; /* far outside; clipped anyway */
    fr_text_style ts = {.size_px = size, .color = color, .font = font, .anchor = anchor};
    fr_drawlist_text(ctx->dl, s, (float)x, (float)y, &ts);
    fr_text_metrics m = ctx_measure(ctx, font, size, s);
    double x0, y0, x1, y1;
    text_box_px(&m, x, y, anchor, &x0, &y0, &x1, &y1);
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

/* The box of text drawn at (x, y) with an anchor (unrotated). */
void text_box_px(const fr_text_metrics *m, double x, double y, int anchor, double *bx0, double *by0,
                 double *bx1, double *by1)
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

/* A filled arrow head with its tip at (tx, ty), pointing along (dx, dy) (unit). */
static void arrow_head(emit_ctx *ctx, double tx, double ty, double dx, double dy, float len,
                       fr_rgba color)
{
    double bx = tx - dx * len, by = ty - dy * len;
    double hw = len * 0.38;
    float tri[6] = {(float)tx,
                    (float)ty,
                    (float)(bx - dy * hw),
                    (float)(by + dx * hw),
                    (float)(bx + dy * hw),
                    (float)(by - dx * hw)};
    fr_drawlist_fill(ctx->dl, tri, 3, color);
}

/* A line from (x0, y0) to an arrow tip at (x1, y1), pixels. */
void arrow_emit(emit_ctx *ctx, panel_layout *pl, double x0, double y0, double x1, double y1,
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
    double sx = x0 + (head_at_start ? dx * head * 0.8 : 0),
           sy = y0 + (head_at_start ? dy * head * 0.8 : 0);
    double ex = x1 - dx * head * 0.8, ey = y1 - dy * head * 0.8;
    double lx[2] = {sx, ex}, ly[2] = {sy, ey};
    fbuf seg = {0};
    clip_rect cr = plot_grown(&pl->plot, w + 1);
    clip_polyline(&cr, lx, ly, 2, &seg);
    fr_stroke_style ss = {.width_px = w, .color = color};
    emit_stroke(ctx, &seg, &ss);
    if (seg.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory drawing an arrow");
    fbuf_free(&seg);
    if (x1 > cr.x0 && x1 < cr.x1 && y1 > cr.y0 && y1 < cr.y1)
        arrow_head(ctx, x1, y1, dx, dy, head, color);
    if (head_at_start && x0 > cr.x0 && x0 < cr.x1 && y0 > cr.y0 && y0 < cr.y1)
        arrow_head(ctx, x0, y0, -dx, -dy, head, color);
}
