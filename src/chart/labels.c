/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Text in the plot: annotations with arrows, and the labels of reference lines, bands and
 * points, placed clear of a legend in a named corner. */
#include <math.h>

#include "layout.h"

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

void annotation_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it)
{
    const fr_annotation *a = &it->ann;
    const axis_layout *ya = item_yaxis(pl, it);
    float size = a->size_px > 0 ? a->size_px * ctx->th.k : ctx->th.annot_px;
    fr_font_style font = a->bold ? FR_FONT_BOLD : FR_FONT_REGULAR;
    double x = axis_to_px(&pl->x, a->x), y = axis_to_px(ya, a->y);
    if (isnan(x) || isnan(y))
        return;
    label_text(ctx, pl, a->text, x, y, size, font, a->anchor, a->color);
    if (!a->arrow)
        return;
    double tx = axis_to_px(&pl->x, a->arrow_x), ty = axis_to_px(ya, a->arrow_y);
    if (isnan(tx) || isnan(ty))
        return;
    fr_text_metrics m = ctx_measure(ctx, font, size, a->text);
    double bx0, by0, bx1, by1;
    text_box_px(&m, x, y, a->anchor, &bx0, &by0, &bx1, &by1);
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
    arrow_emit(ctx, pl, sx, sy, tx, ty, ctx->th.ref_width_px * 0.9f, a->color, false);
}

typedef struct label_spot {
    double x, y;
    int anchor;
} label_spot;

/* The first spot whose text box stays clear of the legend (named corners) and inside the
 * plot; the first spot when none does. */
static void place_label(emit_ctx *ctx, panel_layout *pl, const char *text, float size,
                        const label_spot *spots, size_t n, const fr_rect_px *legend, fr_rgba color)
{
    fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, size, text);
    const fr_rect_px *r = &pl->plot;
    size_t pick = 0;
    for (size_t i = 0; i < n; i++) {
        double x0, y0, x1, y1;
        text_box_px(&m, spots[i].x, spots[i].y, spots[i].anchor, &x0, &y0, &x1, &y1);
        bool inside = x0 >= r->x0 && x1 <= r->x1 && y0 >= r->y0 && y1 <= r->y1;
        bool clear =
            !legend || x1 <= legend->x0 || x0 >= legend->x1 || y1 <= legend->y0 || y0 >= legend->y1;
        if (inside && clear) {
            pick = i;
            break;
        }
    }
    label_text(ctx, pl, text, spots[pick].x, spots[pick].y, size, FR_FONT_REGULAR,
               spots[pick].anchor, color);
}

void labels_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, const fr_rect_px *legend)
{
    const chart_theme *th = &ctx->th;
    const fr_rect_px *r = &pl->plot;
    if (!it->label)
        return;
    float size = th->annot_px;
    double g = th->gap_px;
    switch (it->kind) {
    case ITEM_HLINE: {
        double p = axis_to_px(item_yaxis(pl, it), it->v[0]);
        if (!(p >= r->y0 && p <= r->y1))
            return;
        /* Above the right end; else the left end; else below. */
        const label_spot spots[4] = {{r->x1 - g, p - g * 0.5, FR_ANCHOR_RIGHT | FR_ANCHOR_BOTTOM},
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
        if (!band_span_px(item_yaxis(pl, it), it->v[0], it->v[1], r->y0, r->y1, &p0, &p1))
            return;
        fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, size, it->label);
        if (p1 - p0 >= m.ascent_px + m.descent_px + th->gap_px)
            label_text(ctx, pl, it->label, r->x0 + th->gap_px, p0 + th->gap_px * 0.5, size,
                       FR_FONT_REGULAR, FR_ANCHOR_LEFT | FR_ANCHOR_TOP, THEME_TEXT_COLOR);
        else
            label_text(ctx, pl, it->label, r->x0 + th->gap_px, (p0 + p1) / 2, size, FR_FONT_REGULAR,
                       FR_ANCHOR_LEFT | FR_ANCHOR_MIDDLE, THEME_TEXT_COLOR);
        break;
    }
    case ITEM_VBAND: {
        double p0, p1;
        if (!band_span_px(&pl->x, it->v[0], it->v[1], r->x0, r->x1, &p0, &p1))
            return;
        label_text(ctx, pl, it->label, (p0 + p1) / 2, r->y0 + th->gap_px * 0.6, size,
                   FR_FONT_REGULAR, FR_ANCHOR_CENTER | FR_ANCHOR_TOP, THEME_TEXT_COLOR);
        break;
    }
    case ITEM_POINT: {
        double x = axis_to_px(&pl->x, it->v[0]), y = axis_to_px(item_yaxis(pl, it), it->v[1]);
        if (isnan(x) || isnan(y))
            return;
        float ms = scaled_px(ctx, it->series.marker_size_px, th->marker_px);
        fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, size, it->label);
        double lx = x + ms / 2 + th->gap_px * 0.6;
        if (lx + m.width_px > r->x1)
            label_text(ctx, pl, it->label, x - ms / 2 - th->gap_px * 0.6, y, size, FR_FONT_REGULAR,
                       FR_ANCHOR_RIGHT | FR_ANCHOR_MIDDLE, THEME_TEXT_COLOR);
        else
            label_text(ctx, pl, it->label, lx, y, size, FR_FONT_REGULAR,
                       FR_ANCHOR_LEFT | FR_ANCHOR_MIDDLE, THEME_TEXT_COLOR);
        break;
    }
    default: break;
    }
}
