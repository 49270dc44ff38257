/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The legend: entries with swatches in an opaque box, placed in a named corner or where it
 * covers the least (matplotlib's loc="best"): no marker, arrow tip or label anchor if that
 * can be had, then the least data line length. */
#include <math.h>
#include <string.h>

#include "paint.h"

/* The text of an entry: its short form when the panel's legend uses them. */
static const char *entry_text(const panel_layout *pl, const chart_item *it)
{
    return pl->legend_short && it->short_label ? it->short_label : it->label;
}

static bool in_legend(const chart_item *it)
{
    return !it->skipped && it->label && (it->kind == ITEM_LINE || it->kind == ITEM_BAND);
}

/* The score of a box: markers, arrow tips and the first spots of the labels waiting for
 * placement under it count most (each as much as a long line), then data length (px). */
static double coverage(emit_ctx *ctx, const panel_layout *pl, const clip_rect *box)
{
    double total = 0;
    for (size_t i = 0; i < pl->n_obstacles; i++)
        total += covered_length(box, pl->obstacles[i].v, pl->obstacles[i].n);
    fr_rect_px b = {(float)box->x0, (float)box->y0, (float)box->x1, (float)box->y1};
    double heavy = 1e5;
    for (size_t i = 0; i < pl->markers.n; i++)
        if (rects_overlap(b, pl->markers.r[i], 0))
            total += heavy;
    for (size_t i = 0; i < pl->n_reqs; i++)
        if (rects_overlap(b, place_first_box(ctx, &pl->reqs[i]), 0))
            total += heavy * 0.5;
    return total;
}

/* Box geometry for a font size: rows, columns (filled top to bottom, used when one column
 * would take more than about half the plot's height and the columns still fit across). */
static void legend_measure(emit_ctx *ctx, const panel_layout *pl, float font_px, size_t cols,
                           legend_geom *g)
{
    const fr_panel *p = pl->panel;
    const chart_theme *th = &ctx->th;
    const fr_rect_px *r = &pl->plot;
    float label_w = 0;
    memset(g, 0, sizeof *g);
    for (size_t i = 0; i < p->n_items; i++) {
        const chart_item *it = &p->items[i];
        if (!in_legend(it))
            continue;
        fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, font_px, entry_text(pl, it));
        if (m.width_px > label_w)
            label_w = m.width_px;
        g->rows++;
    }
    if (g->rows == 0)
        return;
    float k = font_px / th->legend_px;
    fr_text_metrics hm = ctx_measure(ctx, FR_FONT_REGULAR, font_px, "Hg");
    g->font_px = font_px;
    g->text_h = hm.ascent_px + hm.descent_px;
    g->pad = font_px * 0.6f;
    g->row_h = fmaxf(g->text_h * 1.2f, (th->marker_px + 4 * th->k) * k);
    g->swatch_w = font_px * 2.4f;
    g->col_w = g->swatch_w + th->gap_px * k + label_w + g->pad * 1.5f;
    g->cols = 1;
    while (cols == 0 && g->cols < g->rows &&
           2 * g->pad * 0.75f + (float)((g->rows + g->cols - 1) / g->cols) * g->row_h >
               0.5f * (r->y1 - r->y0) &&
           (float)(g->cols + 1) * g->col_w + g->pad * 0.5f < 0.75f * (r->x1 - r->x0))
        g->cols++;
    if (cols > 0)
        g->cols = cols < g->rows ? cols : g->rows;
    g->per_col = (g->rows + g->cols - 1) / g->cols;
    g->width = roundf((float)g->cols * g->col_w + g->pad * 0.5f);
    g->height = roundf(2 * g->pad * 0.75f + (float)g->per_col * g->row_h);
}

/* A legend strip at most max_w_px wide: the lowest of the column counts and sizes (to 0.85)
 * that fit, the larger size on a tie; one column at 0.85 when nothing fits. */
static void strip_measure(emit_ctx *ctx, const panel_layout *pl, double max_w_px, legend_geom *g)
{
    static const float shrink[] = {1.0f, 0.85f};
    legend_measure(ctx, pl, ctx->th.legend_px * 0.85f, 1, g);
    legend_geom best = *g;
    bool found = false;
    for (size_t k = 0; k < sizeof shrink / sizeof shrink[0]; k++)
        for (size_t cols = 1; cols <= best.rows; cols++) {
            legend_geom t;
            legend_measure(ctx, pl, ctx->th.legend_px * shrink[k], cols, &t);
            if (t.width <= max_w_px && (!found || t.height < best.height)) {
                best = t;
                found = true;
            }
        }
    *g = best;
}

/* The best of the nine candidate positions of a box of geometry g: the named corner (the
 * figure's preference) unless it covers markers, labels or clearly more data than the best
 * candidate; automatic: the least covered, ties to the earlier. */
static int best_position(emit_ctx *ctx, const panel_layout *pl, const legend_geom *g,
                         float cand[9][2], double *score_out)
{
    const fr_panel *p = pl->panel;
    const chart_theme *th = &ctx->th;
    const fr_rect_px *r = &pl->plot;
    float inset = th->gap_px * 1.25f;
    float xl = r->x0 + inset, xr = r->x1 - inset - g->width, xc = (r->x0 + r->x1 - g->width) / 2;
    float yt = r->y0 + inset, yb = r->y1 - inset - g->height, yc = (r->y0 + r->y1 - g->height) / 2;
    /* Candidates in order of preference. */
    const float c9[9][2] = {{xr, yt}, {xl, yt}, {xl, yb}, {xr, yb}, {xr, yc},
                            {xl, yc}, {xc, yb}, {xc, yt}, {xc, yc}};
    memcpy(cand, c9, sizeof c9);
    int pref = 0;
    switch (p->spec.legend) {
    case FR_LEGEND_TOP_LEFT: pref = 1; break;
    case FR_LEGEND_BOTTOM_LEFT: pref = 2; break;
    case FR_LEGEND_BOTTOM_RIGHT: pref = 3; break;
    default: pref = 0; break;
    }
    double m = th->gap_px * 0.5, score[9], best = INFINITY;
    int pick = pref;
    for (int c = 0; c < 9; c++) {
        clip_rect box = {cand[c][0] - m, cand[c][1] - m, cand[c][0] + g->width + m,
                         cand[c][1] + g->height + m};
        score[c] = coverage(ctx, pl, &box);
        if (score[c] < best - 0.5) {
            best = score[c];
            if (p->spec.legend == FR_LEGEND_AUTO)
                pick = c;
        }
    }
    if (p->spec.legend != FR_LEGEND_AUTO) {
        double slack = 0.03 * (r->x1 - r->x0);
        if (score[pref] > best + slack)
            for (int c = 0; c < 9; c++)
                if (score[c] <= best + 0.5) {
                    pick = c;
                    break;
                }
    }
    *score_out = score[pick];
    return pick;
}

/* Size and position of the legend box; false when there is no legend. The standard size
 * first (smaller, to 0.6, when it would not fit inside the plot); when every position covers
 * data, smaller sizes (to 0.72) and more columns are tried, kept when they clear the data
 * (or at least the markers and labels). */
static bool legend_place(emit_ctx *ctx, const panel_layout *pl, legend_geom *g, float *bx_out,
                         float *by_out, double *cover_out)
{
    *cover_out = 0;
    const fr_panel *p = pl->panel;
    const chart_theme *th = &ctx->th;
    if (p->spec.legend == FR_LEGEND_NONE)
        return false;
    const fr_rect_px *r = &pl->plot;
    float inset = th->gap_px * 1.25f;
    static const float shrink[] = {1.0f, 0.85f, 0.72f, 0.6f};
    if (pl->legend_outside) {
        /* a strip above the plot, centred, in as many columns as fit its width */
        strip_measure(ctx, pl, pl->legend_strip_w, g);
        if (g->rows == 0 || ctx->status != FR_OK)
            return false;
        float x = fmaxf(th->pad_px, (r->x0 + r->x1 - g->width) / 2);
        *bx_out = roundf(fminf(x, (float)ctx->chart->cfg.width_px - th->pad_px - g->width));
        *by_out = roundf(r->y0 - th->gap_px * 0.5f - g->height);
        return true;
    }
    if (pl->legend_right) {
        /* one column right of the plots from the top of this one down, as far as the image
         * goes (the column is free beside the panels below): the first size that fits */
        legend_geom t = {0};
        float room = (float)ctx->chart->cfg.height_px - th->pad_px - r->y0;
        for (size_t i = (size_t)(pl - ctx->panels) + 1; i < ctx->n_panels; i++)
            if (ctx->panels[i].legend_right) { /* down to the next panel's legend */
                room = ctx->panels[i].plot.y0 - th->gap_px - r->y0;
                break;
            }
        for (size_t k = 0; k < 3; k++) {
            legend_measure(ctx, pl, th->legend_px * shrink[k], 1, &t);
            if (t.rows == 0 || ctx->status != FR_OK)
                return false;
            if (t.height <= room)
                break;
        }
        *g = t;
        *bx_out = roundf((float)ctx->chart->cfg.width_px - th->pad_px - g->width);
        *by_out = roundf(r->y0);
        return true;
    }
    size_t k0 = 0;
    for (; k0 < sizeof shrink / sizeof shrink[0]; k0++) {
        legend_measure(ctx, pl, th->legend_px * shrink[k0], 0, g);
        if (g->rows == 0 || ctx->status != FR_OK)
            return false;
        if (g->width <= r->x1 - r->x0 - 2 * inset && g->height <= r->y1 - r->y0 - 2 * inset)
            break;
    }
    if (k0 == sizeof shrink / sizeof shrink[0])
        k0--;
    float cand[9][2];
    double best_score;
    int pick = best_position(ctx, pl, g, cand, &best_score);
    float bx = cand[pick][0], by = cand[pick][1];
    legend_geom best_g = *g;
    size_t auto_cols = g->cols;
    for (size_t k = k0; k < 3 && best_score > 0.5; k++) {
        float size = th->legend_px * fmaxf(shrink[k], 0.72f);
        for (size_t cols = auto_cols; cols <= g->rows && best_score > 0.5; cols++) {
            legend_geom t;
            legend_measure(ctx, pl, size, cols, &t);
            if (t.width > r->x1 - r->x0 - 2 * inset || t.height > r->y1 - r->y0 - 2 * inset)
                continue;
            float tc[9][2];
            double sc;
            int tp = best_position(ctx, pl, &t, tc, &sc);
            /* smaller only when that clears the data, or gets off markers and labels */
            if ((sc <= 0.5 || best_score >= 1e4) && sc < best_score - 0.5) {
                best_score = sc;
                best_g = t;
                bx = tc[tp][0];
                by = tc[tp][1];
            }
        }
    }
    *g = best_g;
    *cover_out = best_score;
    *bx_out = roundf(bx);
    *by_out = roundf(by);
    return true;
}

static bool has_short_entries(const panel_layout *pl)
{
    for (size_t i = 0; i < pl->panel->n_items; i++)
        if (in_legend(&pl->panel->items[i]) && pl->panel->items[i].short_label)
            return true;
    return false;
}

/* Would the strip above the plot be lower in the entries' short forms? */
static bool strip_prefers_short(emit_ctx *ctx, const panel_layout *pl, double max_w_px)
{
    if (!has_short_entries(pl))
        return false;
    panel_layout t = *pl; /* read only: measured with the other entry texts */
    legend_geom full, brief;
    t.legend_short = false;
    strip_measure(ctx, &t, max_w_px, &full);
    t.legend_short = true;
    strip_measure(ctx, &t, max_w_px, &brief);
    return brief.rows > 0 && (brief.height < full.height - 0.5f || brief.font_px > full.font_px + 0.25f);
}

float legend_column_width(emit_ctx *ctx, const panel_layout *pl)
{
    if (pl->panel->spec.legend == FR_LEGEND_NONE)
        return 0;
    panel_layout t = *pl;
    t.legend_short = has_short_entries(pl);
    legend_geom g;
    legend_measure(ctx, &t, ctx->th.legend_px, 1, &g);
    return g.rows > 0 ? g.width : 0;
}

float legend_strip_height(emit_ctx *ctx, const panel_layout *pl, double max_w_px)
{
    panel_layout t = *pl;
    t.legend_short = strip_prefers_short(ctx, pl, max_w_px);
    legend_geom g;
    strip_measure(ctx, &t, max_w_px, &g);
    return g.rows > 0 ? g.height : 0;
}

void legend_prepare(emit_ctx *ctx, panel_layout *pl)
{
    float bx, by;
    double cover;
    /* a strip above the plot takes the short forms when they make it lower */
    pl->legend_short = pl->legend_right ? has_short_entries(pl)
                       : pl->legend_outside && strip_prefers_short(ctx, pl, pl->legend_strip_w);
    pl->legend_on = legend_place(ctx, pl, &pl->legend, &bx, &by, &cover);
    if (!pl->legend_on)
        return;
    /* The entries' short forms, when the full ones had to shrink or sit on the data and the
     * short ones do better (larger, or clear of more). */
    if (!pl->legend_outside && !pl->legend_right && has_short_entries(pl) &&
        (pl->legend.font_px < ctx->th.legend_px * 0.85f || cover > 0.25 * pl->legend.width)) {
        legend_geom g2;
        float bx2, by2;
        double cover2;
        pl->legend_short = true;
        legend_place(ctx, pl, &g2, &bx2, &by2, &cover2);
        bool bigger = g2.font_px > pl->legend.font_px + 0.25f && cover2 <= cover + 0.5;
        bool clearer = g2.font_px >= pl->legend.font_px - 0.25f && cover2 < cover - 0.5;
        if (bigger || clearer) {
            pl->legend = g2;
            bx = bx2, by = by2, cover = cover2;
        } else {
            pl->legend_short = false;
        }
    }
    /* On data (more than a tenth of its width of lines under it, or a marker or a label):
     * crowded, and moved out: to a strip above the plot when that takes less than half of
     * its height (a lower plot still shows every curve, a legend over them hides some), else
     * to a column right of the plots when that takes at most 0.4 of the image's width.
     * A legend that only cleared the data by shrinking below 0.8 of its size (unreadable)
     * moves out too. */
    const fr_rect_px *r = &pl->plot;
    double limit = (r->y1 - r->y0) / 2.0;
    bool tiny = pl->legend.font_px < ctx->th.legend_px * 0.8f;
    pl->legend_crowded = !pl->legend_outside && !pl->legend_right &&
                         (cover > 0.1 * pl->legend.width || tiny);
    pl->legend_move = 0;
    if (pl->legend_crowded) {
        if (legend_strip_height(ctx, pl, r->x1 - r->x0) < limit)
            pl->legend_move = 1;
        else if (legend_column_width(ctx, pl) <= ctx->chart->cfg.width_px * 0.4f)
            pl->legend_move = 2;
    }
    pl->legend_x = bx;
    pl->legend_y = by;
    rect_list_add(ctx, &pl->taken,
                  (fr_rect_px){bx, by, bx + pl->legend.width, by + pl->legend.height});
}

void legend_emit(emit_ctx *ctx, panel_layout *pl)
{
    const fr_panel *p = pl->panel;
    const chart_theme *th = &ctx->th;
    if (!pl->legend_on)
        return;
    legend_geom g = pl->legend;
    float bx = pl->legend_x, by = pl->legend_y;

    fr_drawlist_rect(ctx->dl, (fr_rect_px){bx, by, bx + g.width, by + g.height}, THEME_LEGEND_BG);
    float edge[8] = {bx, by, bx + g.width, by, bx + g.width, by + g.height, bx, by + g.height};
    fr_stroke_style es = {
        .width_px = th->grid_width_px, .color = THEME_LEGEND_EDGE, .snap = true, .closed = true};
    fr_drawlist_stroke(ctx->dl, edge, 4, &es);
    float half_cap = ctx_measure(ctx, FR_FONT_REGULAR, g.font_px, "H").ink_top_px / 2;
    size_t entry = 0;
    for (size_t i = 0; i < p->n_items; i++) {
        const chart_item *it = &p->items[i];
        if (!in_legend(it))
            continue;
        size_t col = entry / g.per_col, row = entry % g.per_col;
        entry++;
        float y = by + g.pad * 0.75f + g.row_h / 2 + (float)row * g.row_h;
        float sx0 = bx + g.pad + (float)col * g.col_w, sx1 = sx0 + g.swatch_w;
        if (it->kind == ITEM_LINE) {
            const fr_series_style *st = &it->series;
            float w = st->width_lpx > 0 ? st->width_lpx * th->k : th->line_width_px;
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
                fr_stroke_style os = {
                    .width_px = it->fill.outline_width_px * th->k, .color = c, .closed = true};
                fr_drawlist_stroke(ctx->dl, e2, 4, &os);
            }
        }
        /* Capitals centred on the swatch: the baseline half a cap height below it. */
        fr_text_style ts = {.size_px = g.font_px,
                            .color = THEME_TEXT_COLOR,
                            .font = FR_FONT_REGULAR,
                            .anchor = FR_ANCHOR_LEFT | FR_ANCHOR_BASELINE};
        fr_drawlist_text(ctx->dl, entry_text(pl, it), sx1 + th->gap_px * g.font_px / th->legend_px,
                         y + half_cap, &ts);
    }
}
