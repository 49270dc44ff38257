/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The legend: entries with swatches in an opaque box, placed in a named corner or where it
 * covers the least data. */
#include <math.h>

#include "layout.h"

typedef struct legend_geom {
    float pad, row_h, swatch_w, text_h, width, height;
} legend_geom;

static bool in_legend(const chart_item *it)
{
    return !it->skipped && it->label && (it->kind == ITEM_LINE || it->kind == ITEM_BAND);
}

/* Data length (px) under the box, markers counted by their size. */
static double coverage(const panel_layout *pl, const clip_rect *box)
{
    double total = 0;
    for (size_t i = 0; i < pl->n_obstacles; i++)
        total += covered_length(box, pl->obstacles[i].v, pl->obstacles[i].n);
    return total;
}

void legend_emit(emit_ctx *ctx, panel_layout *pl)
{
    const fr_panel *p = pl->panel;
    const chart_theme *th = &ctx->th;
    if (p->spec.legend == FR_LEGEND_NONE)
        return;
    size_t rows = 0;
    float label_w = 0;
    for (size_t i = 0; i < p->n_items; i++) {
        const chart_item *it = &p->items[i];
        if (!in_legend(it))
            continue;
        fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, th->legend_px, it->label);
        if (m.width_px > label_w)
            label_w = m.width_px;
        rows++;
    }
    if (rows == 0 || ctx->status != FR_OK)
        return;
    fr_text_metrics hm = ctx_measure(ctx, FR_FONT_REGULAR, th->legend_px, "Hg");
    legend_geom g;
    g.text_h = hm.ascent_px + hm.descent_px;
    g.pad = th->legend_px * 0.6f;
    g.row_h = fmaxf(g.text_h * 1.2f, th->marker_px + 4 * th->k);
    g.swatch_w = th->legend_px * 2.4f;
    const fr_rect_px *r = &pl->plot;
    /* Entries in columns (filled top to bottom) when one column would take more than about
     * half the plot's height and the columns still fit across. */
    float col_w = g.swatch_w + th->gap_px + label_w + g.pad * 1.5f;
    size_t cols = 1;
    while (cols < rows && 2 * g.pad * 0.75f + (float)((rows + cols - 1) / cols) * g.row_h >
                              0.5f * (r->y1 - r->y0) &&
           (float)(cols + 1) * col_w + g.pad * 0.5f < 0.75f * (r->x1 - r->x0))
        cols++;
    size_t per_col = (rows + cols - 1) / cols;
    g.width = roundf((float)cols * col_w + g.pad * 0.5f);
    g.height = roundf(2 * g.pad * 0.75f + (float)per_col * g.row_h);
    float inset = th->gap_px * 1.25f;
    float xl = r->x0 + inset, xr = r->x1 - inset - g.width, xc = (r->x0 + r->x1 - g.width) / 2;
    float yt = r->y0 + inset, yb = r->y1 - inset - g.height, yc = (r->y0 + r->y1 - g.height) / 2;
    /* Candidates in order of preference (ties keep the earlier one). */
    const float cand[9][2] = {{xr, yt}, {xl, yt}, {xl, yb}, {xr, yb}, {xr, yc},
                              {xl, yc}, {xc, yb}, {xc, yt}, {xc, yc}};
    float bx, by;
    switch (p->spec.legend) {
    case FR_LEGEND_TOP_LEFT: bx = xl, by = yt; break;
    case FR_LEGEND_BOTTOM_LEFT: bx = xl, by = yb; break;
    case FR_LEGEND_BOTTOM_RIGHT: bx = xr, by = yb; break;
    case FR_LEGEND_TOP_RIGHT: bx = xr, by = yt; break;
    default: {
        double best = INFINITY;
        bx = xr;
        by = yt;
        for (int c = 0; c < 9; c++) {
            double m = th->gap_px * 0.5;
            clip_rect box = {cand[c][0] - m, cand[c][1] - m, cand[c][0] + g.width + m,
                             cand[c][1] + g.height + m};
            double cov = coverage(pl, &box);
            if (cov < best - 0.5) {
                best = cov;
                bx = cand[c][0];
                by = cand[c][1];
            }
        }
        break;
    }
    }
    bx = roundf(bx);
    by = roundf(by);
    fr_drawlist_rect(ctx->dl, (fr_rect_px){bx, by, bx + g.width, by + g.height}, THEME_LEGEND_BG);
    float edge[8] = {bx, by, bx + g.width, by, bx + g.width, by + g.height, bx, by + g.height};
    fr_stroke_style es = {.width_px = th->grid_width_px, .color = THEME_LEGEND_EDGE, .snap = true,
                          .closed = true};
    fr_drawlist_stroke(ctx->dl, edge, 4, &es);
    size_t entry = 0;
    for (size_t i = 0; i < p->n_items; i++) {
        const chart_item *it = &p->items[i];
        if (!in_legend(it))
            continue;
        size_t col = entry / per_col, row = entry % per_col;
        entry++;
        float y = by + g.pad * 0.75f + g.row_h / 2 + (float)row * g.row_h;
        float sx0 = bx + g.pad + (float)col * col_w, sx1 = sx0 + g.swatch_w;
        if (it->kind == ITEM_LINE) {
            const fr_series_style *st = &it->series;
            float w = st->width_px > 0 ? st->width_px * th->k : th->line_width_px;
            if (st->line != FR_LINE_NONE) {
                float seg[4] = {sx0, y, sx1, y};
                fr_stroke_style ss = line_stroke(st->line, w, st->color);
                fr_drawlist_stroke(ctx->dl, seg, 2, &ss);
            }
            if (st->marker != FR_MARKER_NONE) {
                float ms = st->marker_size_px > 0 ? st->marker_size_px * th->k : th->marker_px;
                draw_marker(ctx, st->marker, (sx0 + sx1) / 2, y, ms, st->color);
            }
        } else {
            float hh = g.text_h * 0.35f;
            fr_drawlist_rect(ctx->dl, (fr_rect_px){sx0, y - hh, sx1, y + hh}, it->fill.color);
            if (it->fill.outline_width_px > 0) {
                fr_rgba c = it->fill.color;
                c.a = 255;
                float e2[8] = {sx0, y - hh, sx1, y - hh, sx1, y + hh, sx0, y + hh};
                fr_stroke_style os = {.width_px = it->fill.outline_width_px * th->k,
                                      .color = c, .closed = true};
                fr_drawlist_stroke(ctx->dl, e2, 4, &os);
            }
        }
        fr_text_style ts = {.size_px = th->legend_px, .color = THEME_TEXT_COLOR,
                            .font = FR_FONT_REGULAR, .anchor = FR_ANCHOR_LEFT | FR_ANCHOR_MIDDLE};
        fr_drawlist_text(ctx->dl, it->label, sx1 + th->gap_px, y, &ts);
    }
}
