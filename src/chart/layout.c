/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fr_chart_emit: shared-x groups, panel stacking, margins from measured text, equal aspect
 * for drawing panels, in two passes (the second knows the first pass's tick labels). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "layout.h"

static float text_height(emit_ctx *ctx, fr_font_style font, float size_px)
{
    fr_text_metrics m = ctx_measure(ctx, font, size_px, "Hg");
    return m.ascent_px + m.descent_px;
}

/* ---- layout -------------------------------------------------------------------------- */

static void init_axis(axis_layout *a, const fr_axis_spec *spec)
{
    bool used = a->used;
    memset(a, 0, sizeof *a);
    a->used = used;
    a->spec = spec;
    a->log = spec->scale == FR_SCALE_LOG10;
    a->lo = 0;
    a->hi = 1;
    a->show_tick_labels = !spec->hidden;
    a->show_label = !spec->hidden && spec->label;
}

static fr_status shared_groups(emit_ctx *ctx)
{
    for (size_t i = 0; i < ctx->n_panels; i++) {
        panel_layout *pl = &ctx->panels[i];
        pl->group_first = (int)i;
        if (i > 0 && pl->panel->spec.share_x)
            pl->group_first = ctx->panels[i - 1].group_first;
    }
    for (size_t i = 0; i < ctx->n_panels; i++) {
        panel_layout *pl = &ctx->panels[i];
        pl->group_bottom = i + 1 == ctx->n_panels || !ctx->panels[i + 1].panel->spec.share_x;
        if (pl->group_first == (int)i)
            continue;
        panel_layout *first = &ctx->panels[pl->group_first];
        if (pl->panel->spec.x.scale != first->panel->spec.x.scale)
            return ctx_fail(ctx, FR_ERR_INPUT,
                            "panel %d shares x with panel %d but has another x scale",
                            pl->panel->index, first->panel->index);
        if (pl->panel->spec.drawing || first->panel->spec.drawing)
            return ctx_fail(ctx, FR_ERR_INPUT, "panel %d: a drawing panel cannot share its x axis",
                            pl->panel->index);
    }
    /* Union of extents and one spec per group (the first explicit range wins). */
    for (size_t i = 0; i < ctx->n_panels; i++) {
        panel_layout *pl = &ctx->panels[i];
        if (pl->group_first != (int)i)
            continue;
        data_extent u = {NAN, NAN};
        const fr_axis_spec *spec = &pl->panel->spec.x;
        for (size_t j = i; j < ctx->n_panels && ctx->panels[j].group_first == (int)i; j++) {
            extent_add(&u, ctx->panels[j].ex.lo);
            extent_add(&u, ctx->panels[j].ex.hi);
            const fr_axis_spec *sj = &ctx->panels[j].panel->spec.x;
            if (!(spec->min < spec->max) && sj->min < sj->max)
                spec = sj;
        }
        for (size_t j = i; j < ctx->n_panels && ctx->panels[j].group_first == (int)i; j++) {
            ctx->panels[j].ex = u;
            ctx->panels[j].x.spec = spec;
        }
    }
    return FR_OK;
}

static fr_status vertical_layout(emit_ctx *ctx, const vsizes *vs, float top_px)
{
    const chart_theme *th = &ctx->th;
    float h = (float)ctx->chart->cfg.height_px;
    float bottom = h - th->pad_px;
    float fixed = 0, weights = 0;
    for (size_t i = 0; i < ctx->n_panels; i++) {
        panel_layout *pl = &ctx->panels[i];
        const fr_panel_spec *s = &pl->panel->spec;
        bool y_visible = !s->y.hidden || (pl->y2.used && !s->y2.hidden);
        pl->top_extra_px = y_visible ? vs->tick_h / 2 : 0;
        double title_w = pl->plot.x1 > pl->plot.x0 ? pl->plot.x1 - pl->plot.x0
                                                   : ctx->chart->cfg.width_px - 2 * th->pad_px;
        pl->title = title_fit_text(ctx, FR_FONT_BOLD, th->panel_title_px, s->title, title_w);
        if (pl->title.lines > 0)
            pl->top_extra_px = title_fit_height(&pl->title) + th->gap_px;
        pl->legend_strip_px = 0;
        if (pl->legend_outside) {
            pl->legend_strip_w = title_w;
            pl->legend_strip_px = legend_strip_height(ctx, pl, title_w);
            pl->top_extra_px += pl->legend_strip_px + th->gap_px;
        }
        float be = 0;
        if (!pl->x.spec->hidden) {
            be = th->tick_len_px;
            if (pl->group_bottom)
                be += th->gap_px + vs->tick_h;
            if (pl->group_bottom && pl->x.spec->label)
                be += th->gap_px + vs->label_h;
        }
        if (y_visible && be < vs->tick_h / 2)
            be = vs->tick_h / 2;
        pl->bottom_extra_px = be;
        fixed += pl->top_extra_px + be;
        if (i > 0)
            fixed += pl->panel->spec.share_x ? th->gap_px * 1.5f : th->gap_px * 3;
        weights += (float)s->height_weight;
    }
    float avail = bottom - top_px - fixed;
    if (avail < 8 * ctx->n_panels)
        return ctx_fail(ctx, FR_ERR_LIMIT,
                        "chart %dx%d px is too small for its panels and text at scale %g",
                        ctx->chart->cfg.width_px, ctx->chart->cfg.height_px, ctx->chart->cfg.scale);
    float y = top_px;
    for (size_t i = 0; i < ctx->n_panels; i++) {
        panel_layout *pl = &ctx->panels[i];
        if (i > 0)
            y += pl->panel->spec.share_x ? th->gap_px * 1.5f : th->gap_px * 3;
        y += pl->top_extra_px;
        float ph = avail * (float)pl->panel->spec.height_weight / weights;
        pl->plot.y0 = roundf(y);
        pl->plot.y1 = roundf(y + ph);
        y += ph + pl->bottom_extra_px;
    }
    return FR_OK;
}

static void set_pixels(panel_layout *pl)
{
    pl->x.p0 = pl->plot.x0;
    pl->x.p1 = pl->plot.x1;
    pl->y.p0 = pl->y2.p0 = pl->plot.y1;
    pl->y.p1 = pl->y2.p1 = pl->plot.y0;
}

/* Drawing mode: widen one range so that a data unit has the same length in x and y. */
static void equal_aspect(panel_layout *pl, float margin_px)
{
    const fr_panel_spec *s = &pl->panel->spec;
    double xl, xh, yl, yh;
    if (s->x.min < s->x.max) {
        xl = s->x.min;
        xh = s->x.max;
    } else {
        xl = isnan(pl->ex.lo) ? 0 : pl->ex.lo;
        xh = isnan(pl->ex.hi) ? 1 : pl->ex.hi;
        double m = (xh - xl) * 0.04;
        xl -= m;
        xh += m;
    }
    if (s->y.min < s->y.max) {
        yl = s->y.min;
        yh = s->y.max;
    } else {
        yl = isnan(pl->ey.lo) ? 0 : pl->ey.lo;
        yh = isnan(pl->ey.hi) ? 1 : pl->ey.hi;
        double m = (yh - yl) * 0.04;
        yl -= m;
        yh += m;
    }
    if (!(xh > xl))
        xl -= 0.5, xh += 0.5;
    if (!(yh > yl))
        yl -= 0.5, yh += 0.5;
    double w = pl->plot.x1 - pl->plot.x0, h = pl->plot.y1 - pl->plot.y0;
    /* The data fit inside the area less a margin, so labels at the edges stay visible. */
    double wi = fmax(w - 2 * margin_px, w * 0.5), hi = fmax(h - 2 * margin_px, h * 0.5);
    double sc = fmin(wi / (xh - xl), hi / (yh - yl)); /* px per data unit */
    double cx = (xl + xh) / 2, cy = (yl + yh) / 2;
    pl->x.lo = cx - w / sc / 2;
    pl->x.hi = cx + w / sc / 2;
    pl->y.lo = cy - h / sc / 2;
    pl->y.hi = cy + h / sc / 2;
}

static void layout_pass(emit_ctx *ctx, const vsizes *vs, float top_px, float overhang_l,
                        float overhang_r, bool final)
{
    const chart_theme *th = &ctx->th;
    float w = (float)ctx->chart->cfg.width_px;
    if (vertical_layout(ctx, vs, top_px) != FR_OK)
        return;
    /* y axes first: their label widths set the margins. */
    float left_need = 0, right_need = 0;
    for (size_t i = 0; i < ctx->n_panels; i++) {
        panel_layout *pl = &ctx->panels[i];
        const fr_panel_spec *s = &pl->panel->spec;
        set_pixels(pl);
        bool keep = s->drawing && final;
        axis_choose(ctx, &pl->y, pl->ey, true, keep);
        float ln = 0;
        if (!s->y.hidden) {
            ln = th->tick_len_px + th->gap_px + pl->y.tick_label_extent_px;
            if (pl->y.show_label)
                ln += th->gap_px + vs->label_h;
        }
        if (ln > left_need)
            left_need = ln;
        if (pl->y2.used) {
            axis_choose(ctx, &pl->y2, pl->ey2, true, false);
            float rn = 0;
            if (!s->y2.hidden) {
                rn = th->tick_len_px + th->gap_px + pl->y2.tick_label_extent_px;
                if (pl->y2.show_label)
                    rn += th->gap_px + vs->label_h;
            }
            if (rn > right_need)
                right_need = rn;
        }
    }
    /* a legend moved right of the plots takes a column there */
    float column = 0;
    for (size_t i = 0; i < ctx->n_panels; i++)
        if (ctx->panels[i].legend_right)
            column = fmaxf(column, legend_column_width(ctx, &ctx->panels[i]));
    if (column > 0)
        right_need += 2 * th->gap_px + column;
    float x0 = th->pad_px + fmaxf(left_need, overhang_l);
    float x1 = w - th->pad_px - fmaxf(right_need, overhang_r);
    if (x1 - x0 < 8) {
        ctx_fail(ctx, FR_ERR_LIMIT, "chart %dx%d px is too narrow for its labels at scale %g",
                 ctx->chart->cfg.width_px, ctx->chart->cfg.height_px, ctx->chart->cfg.scale);
        return;
    }
    for (size_t i = 0; i < ctx->n_panels; i++) {
        panel_layout *pl = &ctx->panels[i];
        pl->plot.x0 = roundf(x0);
        pl->plot.x1 = roundf(x1);
        set_pixels(pl);
        if (pl->panel->spec.drawing) {
            equal_aspect(pl, th->annot_px * 1.5f);
            axis_choose(ctx, &pl->y, pl->ey, true, true);
            axis_choose(ctx, &pl->x, pl->ex, false, true);
        } else {
            axis_choose(ctx, &pl->x, pl->ex, false, false);
        }
    }
}

/* The length a side's y labels may take, as matplotlib sets them: centred on their plot and
 * reaching beyond it into the stack's gaps and a neighbour's span as long as they stay clear
 * of the neighbours' labels (a short phase panel under a tall gain panel keeps "Phase (deg)"
 * at full size); shrunk only when that is not enough. Top to bottom, each label stays clear
 * of the one above as finally set and of the one below at no more than its own plot's
 * height, so that the one below keeps at least its plot's height too. */
/* Neighbouring labels keep this much more than their measured length apart: a label's
 * drawn length can exceed its measure by a few percent (glyphs from a fallback face). */
#define LABEL_SLACK 1.12f

static void label_rooms(emit_ctx *ctx, bool y2, float top_px)
{
    const chart_theme *th = &ctx->th;
    float prev_end = -INFINITY; /* where the label above ends */
    for (size_t i = 0; i < ctx->n_panels; i++) {
        panel_layout *pl = &ctx->panels[i];
        const axis_layout *ax = y2 ? &pl->y2 : &pl->y;
        float h = pl->plot.y1 - pl->plot.y0, c = (pl->plot.y0 + pl->plot.y1) / 2;
        float *room = y2 ? &pl->y2_label_room_px : &pl->y_label_room_px;
        *room = h;
        if ((y2 && !pl->y2.used) || !ax->show_label)
            continue;
        float len = ctx_measure(ctx, FR_FONT_REGULAR, th->label_px, ax->spec->label).width_px;
        /* the top panel's up to the figure title, the bottom one's down to the image's
         * margin: the margin column left of the plots holds nothing else (panel titles and
         * legend strips stand within the plots' width) */
        float top = i == 0 ? top_px : -INFINITY;
        float bottom = i + 1 == ctx->n_panels ? (float)ctx->chart->cfg.height_px - th->pad_px
                                              : INFINITY;
        top = fmaxf(top, prev_end + th->gap_px);
        if (i + 1 < ctx->n_panels) {
            const panel_layout *nx = &ctx->panels[i + 1];
            const axis_layout *nax = y2 ? &nx->y2 : &nx->y;
            float nh = nx->plot.y1 - nx->plot.y0, nc = (nx->plot.y0 + nx->plot.y1) / 2;
            float nlen = 0;
            if ((!y2 || nx->y2.used) && nax->show_label) {
                float full = ctx_measure(ctx, FR_FONT_REGULAR, th->label_px,
                                         nax->spec->label).width_px;
                nlen = fmaxf(fminf(nh, full), 0.6f * full); /* shrunk at most to 0.6 */
            }
            bottom = fminf(bottom, nc - nlen * LABEL_SLACK / 2 - th->gap_px);
        }
        float half = fminf(c - top, bottom - c);
        *room = fmaxf(h, fminf(len, 2 * half));
        prev_end = c + fmaxf(fminf(len, *room), 0.6f * len) * LABEL_SLACK / 2;
    }
}

/* How far the first and last x tick labels reach beyond the plot's left and right edges. */
static void overhangs(emit_ctx *ctx, float *left, float *right)
{
    *left = *right = 0;
    for (size_t i = 0; i < ctx->n_panels; i++) {
        panel_layout *pl = &ctx->panels[i];
        for (size_t k = 0; k < pl->x.ticks.n; k++) {
            const chart_tick *t = &pl->x.ticks.t[k];
            if (!t->labelled)
                continue;
            fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, ctx->th.tick_px, t->label);
            double px = axis_to_px(&pl->x, t->value);
            float l = (float)(pl->plot.x0 - (px - m.width_px / 2));
            float r = (float)((px + m.width_px / 2) - pl->plot.x1);
            if (l > *left)
                *left = l;
            if (r > *right)
                *right = r;
        }
    }
}

static void emit_panel(emit_ctx *ctx, panel_layout *pl, const vsizes *vs)
{
    const chart_theme *th = &ctx->th;
    fbuf tmp = {0};
    grid_emit(ctx, pl, &tmp);
    fr_drawlist_clip(ctx->dl, pl->plot);
    series_emit(ctx, pl, LAYER_UNDER);
    series_emit(ctx, pl, LAYER_DATA);
    fr_drawlist_clip_none(ctx->dl);
    axis_emit(ctx, pl, &pl->x, SIDE_BOTTOM, vs, &tmp);
    axis_emit(ctx, pl, &pl->y, SIDE_LEFT, vs, &tmp);
    if (pl->y2.used)
        axis_emit(ctx, pl, &pl->y2, SIDE_RIGHT, vs, &tmp);
    if (pl->title.lines > 0)
        title_emit(ctx, pl->panel->spec.title, &pl->title, (pl->plot.x0 + pl->plot.x1) / 2,
                   pl->plot.y0 - th->gap_px -
                       (pl->legend_outside ? pl->legend_strip_px + th->gap_px : 0),
                   false);
    fr_drawlist_clip(ctx->dl, pl->plot);
    series_emit(ctx, pl, LAYER_LABELS); /* labels (with the dimension labels of layer 1) submitted */
    legend_prepare(ctx, pl);
    place_run(ctx, pl);
    if (pl->legend_outside || pl->legend_right)
        fr_drawlist_clip_none(ctx->dl); /* above or beside the plot */
    legend_emit(ctx, pl);
    fr_drawlist_clip_none(ctx->dl);
    if (tmp.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory laying out the chart");
    fbuf_free(&tmp);
}

/* One layout and emission. where[i]: panel i's legend goes inside (0), in a strip above its
 * plot (1) or in a column right of the plots (2); on return move[i] says where a legend that
 * inside still sits on data (or markers) would go instead (0: it stays). */
static fr_status emit_attempt(const fr_chart *chart, const fr_fontset *fonts, const int *where,
                              int *move, fr_drawlist **out, fr_error *err)
{
    if (out)
        *out = NULL;
    if (!chart || !fonts || !out)
        return fr_error_set(err, FR_ERR_USAGE, "fr_chart_emit: chart, fonts and out are required");
    if (chart->err.status != FR_OK)
        return fr_chart_status(chart, err);
    const chart_cfg *cfg = &chart->cfg;
    emit_ctx ctx = {.chart = chart, .fonts = fonts, .err = err};
    ctx.th = cfg->typeset.font_lpx > 0
                 ? chart_theme_typeset(cfg->typeset.font_lpx, cfg->scale)
                 : chart_theme_make(cfg->width_lpx, cfg->height_lpx, cfg->scale);
    if (chart->n_panels == 0)
        return fr_error_set(err, FR_ERR_INPUT, "chart has no panel");
    ctx.panels = calloc(chart->n_panels, sizeof *ctx.panels);
    if (!ctx.panels)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory laying out the chart");
    ctx.n_panels = chart->n_panels;
    for (size_t i = 0; i < ctx.n_panels; i++) {
        panel_layout *pl = &ctx.panels[i];
        pl->panel = chart->panels[i];
        pl->legend_outside = where[i] == 1;
        pl->legend_right = where[i] == 2;
        panel_extents(&ctx, pl);
        init_axis(&pl->x, &pl->panel->spec.x);
        init_axis(&pl->y, &pl->panel->spec.y);
        init_axis(&pl->y2, &pl->panel->spec.y2);
    }
    if (ctx.status == FR_OK)
        shared_groups(&ctx);
    for (size_t i = 0; i < ctx.n_panels && ctx.status == FR_OK; i++) {
        panel_layout *pl = &ctx.panels[i];
        init_axis(&pl->x, pl->x.spec); /* the group's spec */
        pl->x.show_tick_labels = pl->x.show_tick_labels && pl->group_bottom;
        pl->x.show_label = pl->x.show_label && pl->group_bottom;
    }
    const chart_theme *th = &ctx.th;
    vsizes vs = {0};
    title_fit fig_title = {0};
    float top = th->pad_px;
    if (ctx.status == FR_OK) {
        vs.tick_h = text_height(&ctx, FR_FONT_REGULAR, th->tick_px);
        vs.label_h = text_height(&ctx, FR_FONT_REGULAR, th->label_px);
        fig_title = title_fit_text(&ctx, FR_FONT_BOLD, th->title_px, cfg->title,
                                   cfg->width_px - 2 * th->pad_px);
        if (fig_title.lines > 0)
            top += title_fit_height(&fig_title) + th->gap_px;
    }
    if (ctx.status == FR_OK) {
        float ol = 0, orr = 0;
        layout_pass(&ctx, &vs, top, 0, 0, false);
        if (ctx.status == FR_OK)
            overhangs(&ctx, &ol, &orr);
        if (ctx.status == FR_OK)
            layout_pass(&ctx, &vs, top, ol, orr, true);
        if (ctx.status == FR_OK) {
            label_rooms(&ctx, false, top);
            label_rooms(&ctx, true, top);
        }
    }
    if (ctx.status == FR_OK) {
        ctx.dl = fr_drawlist_create(cfg->width_px, cfg->height_px, cfg->background, err);
        if (!ctx.dl)
            ctx.status = err ? err->status : FR_ERR_NOMEM;
    }
    if (ctx.status == FR_OK && fig_title.lines > 0) {
        /* Centred over the plots when it fits there, else over the image. */
        float w = title_fit_width(&ctx, cfg->title, &fig_title);
        double cx = (ctx.panels[0].plot.x0 + ctx.panels[0].plot.x1) / 2;
        if (cx - w / 2 < th->pad_px || cx + w / 2 > cfg->width_px - th->pad_px)
            cx = cfg->width_px / 2.0;
        title_emit(&ctx, cfg->title, &fig_title, cx, th->pad_px, true);
    }
    for (size_t i = 0; i < ctx.n_panels && ctx.status == FR_OK; i++)
        emit_panel(&ctx, &ctx.panels[i], &vs);
    if (ctx.status == FR_OK && ctx.dl) {
        fr_error e = {0};
        if (fr_drawlist_status(ctx.dl, &e) != FR_OK)
            ctx_fail(&ctx, e.status, "display list: %s", e.message);
    }
    for (size_t i = 0; i < ctx.n_panels; i++) {
        panel_layout *pl = &ctx.panels[i];
        move[i] = pl->legend_move;
        for (size_t k = 0; k < pl->n_obstacles; k++)
            fbuf_free(&pl->obstacles[k]);
        free(pl->obstacles);
        rect_list_free(&pl->markers);
        rect_list_free(&pl->taken);
        free(pl->reqs);
    }
    free(ctx.panels);
    if (ctx.status != FR_OK) {
        fr_drawlist_destroy(ctx.dl);
        return ctx.status;
    }
    *out = ctx.dl;
    return FR_OK;
}

fr_status fr_chart_emit(const fr_chart *chart, const fr_fontset *fonts, fr_drawlist **out,
                        fr_error *err)
{
    if (out)
        *out = NULL;
    if (!chart || !fonts || !out)
        return fr_error_set(err, FR_ERR_USAGE, "fr_chart_emit: chart, fonts and out are required");
    if (chart->err.status != FR_OK)
        return fr_chart_status(chart, err);
    if (chart->n_panels == 0)
        return fr_error_set(err, FR_ERR_INPUT, "chart has no panel");
    int *where = calloc(chart->n_panels, sizeof *where);
    int *move = calloc(chart->n_panels, sizeof *move);
    if (!where || !move) {
        free(where);
        free(move);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory laying out the chart");
    }
    /* A legend that finds no place inside its plot clear of the data moves out, to a strip
     * above the plot (which gets lower for it) or a column beside the plots (which get
     * narrower); the chart is laid out once more. */
    fr_legend_mode mode = chart->cfg.typeset.legend;
    for (size_t i = 0; i < chart->n_panels; i++)
        where[i] = mode == FR_LEGEND_MODE_OUTSIDE ? 1 : 0;
    fr_status st = emit_attempt(chart, fonts, where, move, out, err);
    /* Moving one legend changes the room of the others: at most three layouts, a legend
     * still on the data joining the column beside the plots once there is one. */
    for (int attempt = 1; attempt < 3 && st == FR_OK && mode == FR_LEGEND_MODE_AUTO; attempt++) {
        bool column = false, again = false;
        for (size_t i = 0; i < chart->n_panels; i++)
            column = column || where[i] == 2;
        for (size_t i = 0; i < chart->n_panels; i++)
            if (where[i] == 0 && move[i]) {
                where[i] = column ? 2 : move[i];
                again = true;
            }
        if (!again)
            break;
        fr_drawlist *first = *out;
        *out = NULL;
        fr_error e2 = {0};
        fr_status st2 = emit_attempt(chart, fonts, where, move, out, &e2);
        if (st2 == FR_OK) {
            fr_drawlist_destroy(first);
        } else if (st2 == FR_ERR_NOMEM) {
            /* out of memory is a failure, not a layout that does not fit */
            fr_drawlist_destroy(first);
            st = fr_error_set(err, st2, "%s", e2.message);
        } else {
            *out = first; /* too small for it: keep the layout before */
            break;
        }
    }
    free(where);
    free(move);
    return st;
}
