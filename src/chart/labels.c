/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Text in the plot: the candidate spots of annotations (with arrows) and of the labels of
 * reference lines, bands and points, submitted for placement (place.c). */
#include <math.h>

#include "paint.h"

static label_req req_for(emit_ctx *ctx, const chart_item *it, const char *text, size_t order)
{
    label_req q = {.text = text,
                   .short_text = it->short_label,
                   .font = FR_FONT_REGULAR,
                   .size_px = ctx->th.annot_px,
                   .color = THEME_TEXT_COLOR,
                   .priority = it->priority,
                   .placement = it->placement,
                   .group = it->group,
                   .order = order};
    return q;
}

/* The colour of a reference line's label: the line's own, unless that is a grey (a light
 * grey reads poorly on a projector), then the theme's text colour. */
static fr_rgba label_color(fr_rgba line)
{
    int hi = line.r > line.g ? (line.r > line.b ? line.r : line.b) : (line.g > line.b ? line.g : line.b);
    int lo = line.r < line.g ? (line.r < line.b ? line.r : line.b) : (line.g < line.b ? line.g : line.b);
    return hi - lo < 40 ? THEME_TEXT_COLOR : line;
}

static float line_height(emit_ctx *ctx, fr_font_style font, float size)
{
    fr_text_metrics m = ctx_measure(ctx, font, size, "Hg");
    return m.ascent_px + m.descent_px;
}

void annotation_submit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, size_t order)
{
    const fr_annotation *a = &it->ann;
    const axis_layout *ya = item_yaxis(pl, it);
    label_req q = req_for(ctx, it, a->text, order);
    q.size_px = a->size_px > 0 ? a->size_px * ctx->th.k : ctx->th.annot_px;
    q.font = a->bold ? FR_FONT_BOLD : FR_FONT_REGULAR;
    q.color = a->color;
    q.stack = a->stack;
    q.line_h_px = line_height(ctx, q.font, q.size_px);
    double x = axis_to_px(&pl->x, a->x), y = axis_to_px(ya, a->y);
    if (!(x > -1e6 && x < 1e6 && y > -1e6 && y < 1e6))
        return; /* far outside; clipped anyway */
    q.spot[q.n_spots++] = (label_spot){x, y, a->anchor};
    if (a->arrow) {
        double tx = axis_to_px(&pl->x, a->arrow_x), ty = axis_to_px(ya, a->arrow_y);
        if (!isnan(tx) && !isnan(ty)) {
            q.arrow = true;
            q.leader = a->leader;
            q.tip_x = tx;
            q.tip_y = ty;
            double h = fmax(10 * ctx->th.k, 3.6 * ctx->th.ref_width_px); /* the head */
            marker_add(ctx, pl, tx - h, ty - h, tx + h, ty + h);
        }
    }
    /* The alternatives: the box turned around the given point, so that it still reads as
     * the label of what is there. */
    if (!(it->placement & FR_PLACE_STILL))
        spots_around(&q, x, y, ctx->th.gap_px * 0.3, q.line_h_px);
    place_submit(ctx, pl, &q);
}

void labels_submit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, size_t order)
{
    const chart_theme *th = &ctx->th;
    const fr_rect_px *r = &pl->plot;
    if (!it->label)
        return;
    double g = th->gap_px;
    label_req q = req_for(ctx, it, it->label, order);
    double lh = line_height(ctx, q.font, q.size_px);
    switch (it->kind) {
    case ITEM_HLINE: {
        double p = axis_to_px(item_yaxis(pl, it), it->v[0]);
        if (!(p >= r->y0 && p <= r->y1))
            return;
        q.color = label_color(it->series.color);
        /* Above the right end; else the left end; else below; then towards the middle. */
        const double xs[3] = {r->x1 - g, r->x0 + g, (r->x0 + r->x1) / 2};
        const int hs[3] = {FR_ANCHOR_RIGHT, FR_ANCHOR_LEFT, FR_ANCHOR_CENTER};
        for (int k = 0; k < 3; k++) {
            q.spot[q.n_spots++] = (label_spot){xs[k], p - g * 0.5, hs[k] | FR_ANCHOR_BOTTOM};
            q.spot[q.n_spots++] = (label_spot){xs[k], p + g * 0.5, hs[k] | FR_ANCHOR_TOP};
        }
        for (int k = 1; k < 4; k++) {
            double x = r->x0 + (r->x1 - r->x0) * k / 4.0;
            q.spot[q.n_spots++] = (label_spot){x, p - g * 0.5, FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM};
            q.spot[q.n_spots++] = (label_spot){x, p + g * 0.5, FR_ANCHOR_CENTER | FR_ANCHOR_TOP};
        }
        break;
    }
    case ITEM_VLINE: {
        double p = axis_to_px(&pl->x, it->v[0]);
        if (!(p >= r->x0 && p <= r->x1))
            return;
        q.color = label_color(it->series.color);
        /* Right of the top end; else left of it; else at the bottom; then lower down. */
        for (int k = 0; k < 8; k++) {
            double y = k == 0   ? r->y0 + g * 0.6
                       : k == 1 ? r->y1 - g * 0.6
                                : r->y0 + g * 0.6 + (lh + g * 0.3) * (k - 1);
            int v = k == 1 ? FR_ANCHOR_BOTTOM : FR_ANCHOR_TOP;
            q.spot[q.n_spots++] = (label_spot){p + g * 0.6, y, FR_ANCHOR_LEFT | v};
            q.spot[q.n_spots++] = (label_spot){p - g * 0.6, y, FR_ANCHOR_RIGHT | v};
        }
        break;
    }
    case ITEM_HBAND: {
        double p0, p1;
        if (!band_span_px(item_yaxis(pl, it), it->v[0], it->v[1], r->y0, r->y1, &p0, &p1))
            return;
        if (p1 - p0 >= lh + g) {
            q.spot[q.n_spots++] = (label_spot){r->x0 + g, p0 + g * 0.5, FR_ANCHOR_LEFT | FR_ANCHOR_TOP};
            q.spot[q.n_spots++] = (label_spot){r->x1 - g, p0 + g * 0.5, FR_ANCHOR_RIGHT | FR_ANCHOR_TOP};
            q.spot[q.n_spots++] = (label_spot){r->x0 + g, p1 - g * 0.5, FR_ANCHOR_LEFT | FR_ANCHOR_BOTTOM};
            q.spot[q.n_spots++] = (label_spot){r->x1 - g, p1 - g * 0.5, FR_ANCHOR_RIGHT | FR_ANCHOR_BOTTOM};
            q.spot[q.n_spots++] = (label_spot){(r->x0 + r->x1) / 2, p0 + g * 0.5, FR_ANCHOR_CENTER | FR_ANCHOR_TOP};
            /* along the band, then just outside its edges (still beside what it names) */
            for (int k = 1; k < 4; k += 2) {
                double x = r->x0 + (r->x1 - r->x0) * k / 4.0;
                q.spot[q.n_spots++] = (label_spot){x, p0 + g * 0.5, FR_ANCHOR_CENTER | FR_ANCHOR_TOP};
                q.spot[q.n_spots++] = (label_spot){x, p1 - g * 0.5, FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM};
            }
        } else {
            q.spot[q.n_spots++] = (label_spot){r->x0 + g, (p0 + p1) / 2, FR_ANCHOR_LEFT | FR_ANCHOR_MIDDLE};
            q.spot[q.n_spots++] = (label_spot){r->x1 - g, (p0 + p1) / 2, FR_ANCHOR_RIGHT | FR_ANCHOR_MIDDLE};
        }
        for (int k = 0; k < 5; k++) {
            double x = k == 0 ? r->x1 - g : k == 1 ? r->x0 + g : r->x0 + (r->x1 - r->x0) * (k - 1) / 4.0;
            int h = k == 0 ? FR_ANCHOR_RIGHT : k == 1 ? FR_ANCHOR_LEFT : FR_ANCHOR_CENTER;
            q.spot[q.n_spots++] = (label_spot){x, p0 - g * 0.3, h | FR_ANCHOR_BOTTOM};
            q.spot[q.n_spots++] = (label_spot){x, p1 + g * 0.3, h | FR_ANCHOR_TOP};
        }
        break;
    }
    case ITEM_VBAND: {
        double p0, p1;
        if (!band_span_px(&pl->x, it->v[0], it->v[1], r->x0, r->x1, &p0, &p1))
            return;
        for (int k = 0; k < 24; k++) { /* down the band a line at a time */
            double y = r->y0 + g * 0.6 + (lh + g * 0.3) * k * 0.5;
            if (y + lh > r->y1 - g * 0.6)
                break;
            q.spot[q.n_spots++] = (label_spot){(p0 + p1) / 2, y, FR_ANCHOR_CENTER | FR_ANCHOR_TOP};
        }
        q.spot[q.n_spots++] = (label_spot){(p0 + p1) / 2, r->y1 - g * 0.6, FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM};
        break;
    }
    case ITEM_POINT: {
        double x = axis_to_px(&pl->x, it->v[0]), y = axis_to_px(item_yaxis(pl, it), it->v[1]);
        if (isnan(x) || isnan(y))
            return;
        float ms = scaled_px(ctx, it->series.marker_size_px, th->marker_px);
        spots_around(&q, x, y, ms / 2 + g * 0.6, lh);
        break;
    }
    default: return;
    }
    place_submit(ctx, pl, &q);
}
