/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fr_chart_emit: panel stacking, margins from measured text, axes, ticks, labels, titles. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "layout.h"

fr_status ctx_fail(emit_ctx *ctx, fr_status st, const char *fmt, ...)
{
    if (ctx->status != FR_OK)
        return ctx->status;
    char buf[FR_ERROR_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    ctx->status = st;
    fr_error_set(ctx->err, st, "%s", buf);
    return st;
}

fr_text_metrics ctx_measure(emit_ctx *ctx, fr_font_style font, float size_px, const char *text)
{
    fr_text_metrics m = {0};
    if (ctx->status != FR_OK)
        return m;
    fr_error e = {0};
    if (fr_text_measure(ctx->fonts, font, size_px, text, &m, &e) != FR_OK) {
        ctx_fail(ctx, e.status, "measuring \"%s\": %s", text, e.message);
        memset(&m, 0, sizeof m);
    }
    return m;
}

/* A title's size, reduced (to at most 0.6 of it) when the text is wider than max_w_px. */
static float fit_size(emit_ctx *ctx, fr_font_style font, float size_px, const char *text,
                      double max_w_px)
{
    fr_text_metrics m = ctx_measure(ctx, font, size_px, text);
    if (m.width_px <= max_w_px || !(m.width_px > 0))
        return size_px;
    float k = (float)(max_w_px / m.width_px);
    if (k < 0.6f)
        k = 0.6f;
    return floorf(size_px * k * 4) / 4;
}

static float measure_width(emit_ctx *ctx, fr_font_style font, float size_px, const char *text,
                           size_t len)
{
    char buf[1024];
    if (len >= sizeof buf)
        len = sizeof buf - 1;
    memcpy(buf, text, len);
    buf[len] = '\0';
    return ctx_measure(ctx, font, size_px, buf).width_px;
}

/* One line at full size if it fits; one line slightly smaller if that fits; otherwise two
 * lines broken at the space that balances them, shrunk (to at most 0.6) to fit. */
static title_fit fit_title(emit_ctx *ctx, fr_font_style font, float size_px, const char *text,
                           double max_w_px)
{
    title_fit f = {.size_px = size_px, .lines = 0};
    if (!text || !*text)
        return f;
    f.lines = 1;
    size_t len = strlen(text);
    float w = measure_width(ctx, font, size_px, text, len);
    if (w > max_w_px && w * 0.85 <= max_w_px) {
        f.size_px = fit_size(ctx, font, size_px, text, max_w_px);
    } else if (w > max_w_px) {
        float best = INFINITY;
        for (size_t i = 1; i + 1 < len; i++) {
            if (text[i] != ' ')
                continue;
            float a = measure_width(ctx, font, size_px, text, i);
            float b = measure_width(ctx, font, size_px, text + i + 1, len - i - 1);
            if (fmaxf(a, b) < best) {
                best = fmaxf(a, b);
                f.split = i;
            }
        }
        if (f.split > 0) {
            f.lines = 2;
            if (best > max_w_px)
                f.size_px = fmaxf(size_px * 0.6f, floorf(size_px * (float)(max_w_px / best) * 4) / 4);
        } else {
            f.size_px = fit_size(ctx, font, size_px, text, max_w_px);
        }
    }
    fr_text_metrics m = ctx_measure(ctx, font, f.size_px, "Hg");
    f.line_h_px = m.ascent_px + m.descent_px;
    return f;
}

static float title_height(const title_fit *f)
{
    return (float)f->lines * f->line_h_px;
}

static float text_height(emit_ctx *ctx, fr_font_style font, float size_px)
{
    fr_text_metrics m = ctx_measure(ctx, font, size_px, "Hg");
    return m.ascent_px + m.descent_px;
}

/* ---- data extents -------------------------------------------------------------------- */

static void extend(data_extent *e, double v)
{
    if (!isfinite(v))
        return;
    if (isnan(e->lo) || v < e->lo)
        e->lo = v;
    if (isnan(e->hi) || v > e->hi)
        e->hi = v;
}

static bool ok_on(const fr_axis_spec *s, double v)
{
    return isfinite(v) && (s->scale != FR_SCALE_LOG10 || v > 0);
}

static void item_extent(const fr_panel *p, const chart_item *it, data_extent *ex, data_extent *ey)
{
    const fr_axis_spec *xs = &p->spec.x, *ys = it->on_y2 ? &p->spec.y2 : &p->spec.y;
    switch (it->kind) {
    case ITEM_LINE:
    case ITEM_BAND:
        for (size_t i = 0; i < it->n; i++) {
            if (!ok_on(xs, it->x[i]) || !ok_on(ys, it->y[i]) ||
                (it->y_hi && !ok_on(ys, it->y_hi[i])))
                continue;
            extend(ex, it->x[i]);
            extend(ey, it->y[i]);
            if (it->y_hi)
                extend(ey, it->y_hi[i]);
        }
        break;
    case ITEM_HBAND:
        for (int i = 0; i < 2; i++)
            if (ok_on(ys, it->v[i]))
                extend(ey, it->v[i]);
        break;
    case ITEM_VBAND:
        for (int i = 0; i < 2; i++)
            if (ok_on(xs, it->v[i]))
                extend(ex, it->v[i]);
        break;
    case ITEM_HLINE:
        extend(ey, it->v[0]);
        break;
    case ITEM_VLINE:
        extend(ex, it->v[0]);
        break;
    case ITEM_POINT:
        extend(ex, it->v[0]);
        extend(ey, it->v[1]);
        break;
    case ITEM_TEXT:
        break;
    case ITEM_POLYGON:
        for (size_t i = 0; i < it->n; i++) {
            extend(ex, it->x[i]);
            extend(ey, it->y[i]);
        }
        break;
    case ITEM_CIRCLE:
        extend(ex, it->v[0] - it->v[2]);
        extend(ex, it->v[0] + it->v[2]);
        extend(ey, it->v[1] - it->v[2]);
        extend(ey, it->v[1] + it->v[2]);
        break;
    case ITEM_ARC: {
        double a0 = it->v[3], a1 = it->v[4];
        for (int i = 0; i <= 64; i++) {
            double a = (a0 + (a1 - a0) * i / 64.0) * M_PI / 180.0;
            extend(ex, it->v[0] + it->v[2] * cos(a));
            extend(ey, it->v[1] + it->v[2] * sin(a));
        }
        break;
    }
    case ITEM_DIMENSION: {
        double dx = it->v[2] - it->v[0], dy = it->v[3] - it->v[1];
        double len = hypot(dx, dy), off = it->v[4];
        double nx = -dy / len * off * 1.4, ny = dx / len * off * 1.4; /* room for the label */
        extend(ex, it->v[0]);
        extend(ey, it->v[1]);
        extend(ex, it->v[2]);
        extend(ey, it->v[3]);
        extend(ex, it->v[0] + nx);
        extend(ey, it->v[1] + ny);
        extend(ex, it->v[2] + nx);
        extend(ey, it->v[3] + ny);
        break;
    }
    }
}

static void panel_extents(emit_ctx *ctx, panel_layout *pl)
{
    const fr_panel *p = pl->panel;
    pl->ex = pl->ey = pl->ey2 = (data_extent){NAN, NAN};
    size_t skipped = 0;
    for (size_t i = 0; i < p->n_items; i++) {
        const chart_item *it = &p->items[i];
        if (it->skipped) {
            skipped++;
            continue;
        }
        if (it->on_y2)
            pl->y2.used = true;
        item_extent(p, it, &pl->ex, it->on_y2 ? &pl->ey2 : &pl->ey);
    }
    if (p->n_items > 0 && skipped == p->n_items)
        ctx_fail(ctx, FR_ERR_INPUT,
                 "panel %d: nothing to draw: every series has no drawable point (all values "
                 "NaN or infinite, or not positive on a log axis)",
                 p->index);
    data_extent *all[3] = {&pl->ex, &pl->ey, &pl->ey2};
    for (int i = 0; i < 3; i++)
        if (!isnan(all[i]->lo) && !isfinite(all[i]->hi - all[i]->lo))
            ctx_fail(ctx, FR_ERR_INPUT,
                     "panel %d: data range %g..%g is too large to show on one axis", p->index,
                     all[i]->lo, all[i]->hi);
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
            return ctx_fail(ctx, FR_ERR_INPUT,
                            "panel %d: a drawing panel cannot share its x axis",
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
            extend(&u, ctx->panels[j].ex.lo);
            extend(&u, ctx->panels[j].ex.hi);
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

typedef struct vsizes {
    float tick_h, label_h;
} vsizes;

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
        pl->title = fit_title(ctx, FR_FONT_BOLD, th->panel_title_px, s->title, title_w);
        if (pl->title.lines > 0)
            pl->top_extra_px = title_height(&pl->title) + th->gap_px;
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
                        ctx->chart->cfg.width_px, ctx->chart->cfg.height_px,
                        ctx->chart->cfg.scale);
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

/* ---- drawing axes -------------------------------------------------------------------- */

static void text_at(emit_ctx *ctx, const char *s, double x, double y, float size,
                    fr_font_style font, int anchor, int rot, fr_rgba color)
{
    fr_text_style ts = {.size_px = size, .color = color, .font = font, .anchor = anchor,
                        .rotation_deg = rot};
    fr_drawlist_text(ctx->dl, s, (float)x, (float)y, &ts);
}

/* A title in its lines, centred on cx; y is the top (top = true) or the bottom of the block. */
static void draw_title(emit_ctx *ctx, const char *text, const title_fit *f, double cx, double y,
                       bool top)
{
    int anchor = FR_ANCHOR_CENTER | (top ? FR_ANCHOR_TOP : FR_ANCHOR_BOTTOM);
    if (f->lines == 1) {
        text_at(ctx, text, cx, y, f->size_px, FR_FONT_BOLD, anchor, 0, THEME_TEXT_COLOR);
        return;
    }
    char first[1024];
    size_t n = f->split < sizeof first ? f->split : sizeof first - 1;
    memcpy(first, text, n);
    first[n] = '\0';
    const char *second = text + f->split + 1;
    double y1 = top ? y : y - f->line_h_px, y2 = top ? y + f->line_h_px : y;
    text_at(ctx, first, cx, y1, f->size_px, FR_FONT_BOLD, anchor, 0, THEME_TEXT_COLOR);
    text_at(ctx, second, cx, y2, f->size_px, FR_FONT_BOLD, anchor, 0, THEME_TEXT_COLOR);
}

static float title_width(emit_ctx *ctx, const char *text, const title_fit *f)
{
    if (f->lines == 1)
        return ctx_measure(ctx, FR_FONT_BOLD, f->size_px, text).width_px;
    size_t len = strlen(text);
    return fmaxf(measure_width(ctx, FR_FONT_BOLD, f->size_px, text, f->split),
                 measure_width(ctx, FR_FONT_BOLD, f->size_px, text + f->split + 1,
                               len - f->split - 1));
}

static void snapped_lines(emit_ctx *ctx, const fbuf *b, float width, fr_rgba color)
{
    if (b->n == 0)
        return;
    fr_stroke_style st = {.width_px = width, .color = color, .snap = true};
    fr_drawlist_stroke(ctx->dl, b->v, b->n, &st);
}

static void emit_grid(emit_ctx *ctx, panel_layout *pl, fbuf *tmp)
{
    const chart_theme *th = &ctx->th;
    const fr_rect_px *r = &pl->plot;
    const axis_layout *axes[2] = {&pl->x, &pl->y};
    for (int pass = 0; pass < 2; pass++) { /* minor first, major on top */
        bool major = pass == 1;
        for (int a = 0; a < 2; a++) {
            const axis_layout *ax = axes[a];
            fr_grid g = ax->spec->grid;
            if (ax->spec->hidden || g == FR_GRID_NONE)
                continue;
            if (!major && g != FR_GRID_MAJOR_MINOR)
                continue;
            fbuf_clear(tmp);
            for (size_t k = 0; k < ax->ticks.n; k++) {
                const chart_tick *t = &ax->ticks.t[k];
                if (t->major != major)
                    continue;
                double p = axis_to_px(ax, t->value);
                if (a == 0) {
                    if (fabs(p - r->x0) < 0.5)
                        continue; /* under the y axis line */
                    fbuf_push(tmp, p, r->y0);
                    fbuf_push(tmp, p, r->y1);
                } else {
                    if (fabs(p - r->y1) < 0.5)
                        continue;
                    fbuf_push(tmp, r->x0, p);
                    fbuf_push(tmp, r->x1, p);
                }
                fbuf_break(tmp);
            }
            snapped_lines(ctx, tmp, th->grid_width_px,
                          major ? THEME_GRID_COLOR : THEME_MINOR_GRID_COLOR);
        }
    }
}

/* side: 0 = bottom (x), 1 = left (y), 2 = right (y2) */
static void emit_axis(emit_ctx *ctx, panel_layout *pl, const axis_layout *ax, int side,
                      const vsizes *vs, fbuf *tmp)
{
    const chart_theme *th = &ctx->th;
    const fr_rect_px *r = &pl->plot;
    if (ax->spec->hidden)
        return;
    /* Axis line. */
    fbuf_clear(tmp);
    if (side == 0) {
        fbuf_push(tmp, r->x0, r->y1);
        fbuf_push(tmp, r->x1, r->y1);
    } else {
        double x = side == 1 ? r->x0 : r->x1;
        fbuf_push(tmp, x, r->y0);
        fbuf_push(tmp, x, r->y1);
    }
    snapped_lines(ctx, tmp, th->axis_width_px, THEME_AXIS_COLOR);
    /* Tick marks, outwards. */
    for (int major = 0; major < 2; major++) {
        float len = major ? th->tick_len_px : th->minor_tick_len_px;
        fbuf_clear(tmp);
        for (size_t k = 0; k < ax->ticks.n; k++) {
            const chart_tick *t = &ax->ticks.t[k];
            if (t->major != (major == 1))
                continue;
            if (!major && !ax->log && ax->spec->grid != FR_GRID_MAJOR_MINOR)
                continue; /* linear minors only with a minor grid */
            double p = axis_to_px(ax, t->value);
            if (side == 0) {
                fbuf_push(tmp, p, r->y1);
                fbuf_push(tmp, p, r->y1 + len);
            } else if (side == 1) {
                fbuf_push(tmp, r->x0, p);
                fbuf_push(tmp, r->x0 - len, p);
            } else {
                fbuf_push(tmp, r->x1, p);
                fbuf_push(tmp, r->x1 + len, p);
            }
            fbuf_break(tmp);
        }
        snapped_lines(ctx, tmp, th->axis_width_px, THEME_AXIS_COLOR);
    }
    /* Tick labels. */
    for (size_t k = 0; k < ax->ticks.n; k++) {
        const chart_tick *t = &ax->ticks.t[k];
        if (!t->labelled)
            continue;
        double p = axis_to_px(ax, t->value);
        if (side == 0)
            text_at(ctx, t->label, p, r->y1 + th->tick_len_px + th->gap_px, th->tick_px,
                    FR_FONT_REGULAR, FR_ANCHOR_CENTER | FR_ANCHOR_TOP, 0,
                    THEME_TICK_LABEL_COLOR);
        else if (side == 1)
            text_at(ctx, t->label, r->x0 - th->tick_len_px - th->gap_px, p, th->tick_px,
                    FR_FONT_REGULAR, FR_ANCHOR_RIGHT | FR_ANCHOR_MIDDLE, 0,
                    THEME_TICK_LABEL_COLOR);
        else
            text_at(ctx, t->label, r->x1 + th->tick_len_px + th->gap_px, p, th->tick_px,
                    FR_FONT_REGULAR, FR_ANCHOR_LEFT | FR_ANCHOR_MIDDLE, 0,
                    THEME_TICK_LABEL_COLOR);
    }
    /* Axis label, shrunk (to at most 0.6) when longer than the plot's side. */
    if (!ax->show_label)
        return;
    float size = fit_size(ctx, FR_FONT_REGULAR, th->label_px, ax->spec->label,
                          side == 0 ? r->x1 - r->x0 : r->y1 - r->y0);
    if (side == 0) {
        float y = r->y1 + th->tick_len_px + th->gap_px;
        if (ax->show_tick_labels)
            y += vs->tick_h + th->gap_px;
        text_at(ctx, ax->spec->label, (r->x0 + r->x1) / 2, y, size, FR_FONT_REGULAR,
                FR_ANCHOR_CENTER | FR_ANCHOR_TOP, 0, THEME_TEXT_COLOR);
    } else if (side == 1) {
        /* Rotated 90 degrees counter-clockwise: the text's top faces left. All panels'
         * y labels line up at the left margin. */
        text_at(ctx, ax->spec->label, th->pad_px, (r->y0 + r->y1) / 2, size,
                FR_FONT_REGULAR, FR_ANCHOR_CENTER | FR_ANCHOR_TOP, 90, THEME_TEXT_COLOR);
    } else {
        text_at(ctx, ax->spec->label, ctx->chart->cfg.width_px - th->pad_px,
                (r->y0 + r->y1) / 2, size, FR_FONT_REGULAR,
                FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM, 90, THEME_TEXT_COLOR);
    }
}

static void emit_panel(emit_ctx *ctx, panel_layout *pl, const vsizes *vs)
{
    const chart_theme *th = &ctx->th;
    fbuf tmp = {0};
    emit_grid(ctx, pl, &tmp);
    fr_drawlist_clip(ctx->dl, pl->plot);
    series_emit(ctx, pl, 0);
    series_emit(ctx, pl, 1);
    fr_drawlist_clip_none(ctx->dl);
    emit_axis(ctx, pl, &pl->x, 0, vs, &tmp);
    emit_axis(ctx, pl, &pl->y, 1, vs, &tmp);
    if (pl->y2.used)
        emit_axis(ctx, pl, &pl->y2, 2, vs, &tmp);
    if (pl->title.lines > 0)
        draw_title(ctx, pl->panel->spec.title, &pl->title, (pl->plot.x0 + pl->plot.x1) / 2,
                   pl->plot.y0 - th->gap_px, false);
    fr_drawlist_clip(ctx->dl, pl->plot);
    series_emit(ctx, pl, 2);
    legend_emit(ctx, pl);
    fr_drawlist_clip_none(ctx->dl);
    if (tmp.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory laying out the chart");
    fbuf_free(&tmp);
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
    const fr_chart_config *cfg = &chart->cfg;
    emit_ctx ctx = {.chart = chart, .fonts = fonts, .err = err};
    ctx.th = chart_theme_make(cfg->width_px, cfg->height_px, cfg->scale);
    if (chart->n_panels == 0)
        return fr_error_set(err, FR_ERR_INPUT, "chart has no panel");
    ctx.panels = calloc(chart->n_panels, sizeof *ctx.panels);
    if (!ctx.panels)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory laying out the chart");
    ctx.n_panels = chart->n_panels;
    for (size_t i = 0; i < ctx.n_panels; i++) {
        panel_layout *pl = &ctx.panels[i];
        pl->panel = chart->panels[i];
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
        fig_title = fit_title(&ctx, FR_FONT_BOLD, th->title_px, cfg->title,
                              cfg->width_px - 2 * th->pad_px);
        if (fig_title.lines > 0)
            top += title_height(&fig_title) + th->gap_px;
    }
    if (ctx.status == FR_OK) {
        float ol = 0, orr = 0;
        layout_pass(&ctx, &vs, top, 0, 0, false);
        if (ctx.status == FR_OK)
            overhangs(&ctx, &ol, &orr);
        if (ctx.status == FR_OK)
            layout_pass(&ctx, &vs, top, ol, orr, true);
    }
    if (ctx.status == FR_OK) {
        ctx.dl = fr_drawlist_create(cfg->width_px, cfg->height_px, cfg->background, err);
        if (!ctx.dl)
            ctx.status = err ? err->status : FR_ERR_NOMEM;
    }
    if (ctx.status == FR_OK && fig_title.lines > 0) {
        /* Centred over the plots when it fits there, else over the image. */
        float w = title_width(&ctx, cfg->title, &fig_title);
        double cx = (ctx.panels[0].plot.x0 + ctx.panels[0].plot.x1) / 2;
        if (cx - w / 2 < th->pad_px || cx + w / 2 > cfg->width_px - th->pad_px)
            cx = cfg->width_px / 2.0;
        draw_title(&ctx, cfg->title, &fig_title, cx, th->pad_px, true);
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
        for (size_t k = 0; k < pl->n_obstacles; k++)
            fbuf_free(&pl->obstacles[k]);
        free(pl->obstacles);
    }
    free(ctx.panels);
    if (ctx.status != FR_OK) {
        fr_drawlist_destroy(ctx.dl);
        return ctx.status;
    }
    *out = ctx.dl;
    return FR_OK;
}
