/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Label placement: the labels of a panel are collected, then placed greedily by priority,
 * each at the first candidate spot that stays inside the plot and clear of placed text, the
 * legend, markers and arrow tips, preferring spots over the least data. A label that fits
 * nowhere tries its short form, then is left out (unless it must stay). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "paint.h"
#include "flatride/grow.h"

void rect_list_add(emit_ctx *ctx, rect_list *l, fr_rect_px r)
{
    if (fr_grow((void **)&l->r, &l->cap, l->n + 1, sizeof *l->r, 16) != FR_OK) {
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory placing labels");
        return;
    }
    l->r[l->n++] = r;
}

void rect_list_free(rect_list *l)
{
    free(l->r);
    memset(l, 0, sizeof *l);
}

bool rects_overlap(fr_rect_px a, fr_rect_px b, double slack_px)
{
    return fmin(a.x1, b.x1) - fmax(a.x0, b.x0) > slack_px &&
           fmin(a.y1, b.y1) - fmax(a.y0, b.y0) > slack_px;
}

void marker_add(emit_ctx *ctx, panel_layout *pl, double x0, double y0, double x1, double y1)
{
    if (!(x1 >= pl->plot.x0 && x0 <= pl->plot.x1 && y1 >= pl->plot.y0 && y0 <= pl->plot.y1))
        return; /* outside the plot: clipped away */
    rect_list_add(ctx, &pl->markers, (fr_rect_px){(float)x0, (float)y0, (float)x1, (float)y1});
}

void place_submit(emit_ctx *ctx, panel_layout *pl, const label_req *req)
{
    if (!req->text || req->n_spots == 0)
        return;
    if (fr_grow((void **)&pl->reqs, &pl->cap_reqs, pl->n_reqs + 1, sizeof *pl->reqs, 8) != FR_OK) {
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory placing labels");
        return;
    }
    pl->reqs[pl->n_reqs++] = *req;
}

static void add_spot(label_req *req, double x, double y, int anchor)
{
    if (req->n_spots < LABEL_MAX_SPOTS)
        req->spot[req->n_spots++] = (label_spot){x, y, anchor};
}

void spots_around(label_req *req, double x, double y, double d, double line_h_px)
{
    /* right, left, above, below first (text beside a point reads best level with it), then
     * the corners; the same again one to five line heights further out */
    for (int ring = 0; ring < 6; ring++) {
        double e = d + ring * line_h_px, c = d * 0.7 + ring * line_h_px * 0.7;
        add_spot(req, x + e, y, FR_ANCHOR_LEFT | FR_ANCHOR_MIDDLE);
        add_spot(req, x - e, y, FR_ANCHOR_RIGHT | FR_ANCHOR_MIDDLE);
        add_spot(req, x, y - e, FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM);
        add_spot(req, x, y + e, FR_ANCHOR_CENTER | FR_ANCHOR_TOP);
        add_spot(req, x + c, y - c, FR_ANCHOR_LEFT | FR_ANCHOR_BOTTOM);
        add_spot(req, x - c, y - c, FR_ANCHOR_RIGHT | FR_ANCHOR_BOTTOM);
        add_spot(req, x + c, y + c, FR_ANCHOR_LEFT | FR_ANCHOR_TOP);
        add_spot(req, x - c, y + c, FR_ANCHOR_RIGHT | FR_ANCHOR_TOP);
        /* above and below, but beside a vertical through the point (a line up to it) */
        add_spot(req, x + d * 0.5, y - e, FR_ANCHOR_LEFT | FR_ANCHOR_BOTTOM);
        add_spot(req, x - d * 0.5, y - e, FR_ANCHOR_RIGHT | FR_ANCHOR_BOTTOM);
        add_spot(req, x + d * 0.5, y + e, FR_ANCHOR_LEFT | FR_ANCHOR_TOP);
        add_spot(req, x - d * 0.5, y + e, FR_ANCHOR_RIGHT | FR_ANCHOR_TOP);
    }
}

static fr_rect_px box_at(const fr_text_metrics *m, const label_spot *s)
{
    double x0, y0, x1, y1;
    text_box_px(m, s->x, s->y, s->anchor, &x0, &y0, &x1, &y1);
    return (fr_rect_px){(float)x0, (float)y0, (float)x1, (float)y1};
}

fr_rect_px place_first_box(emit_ctx *ctx, const label_req *req)
{
    fr_text_metrics m = ctx_measure(ctx, req->font, req->size_px, req->text);
    return box_at(&m, &req->spot[0]);
}

/* Data line length under the box (grown by grow px). */
static double data_under(const panel_layout *pl, fr_rect_px b, double grow)
{
    clip_rect c = {b.x0 - grow, b.y0 - grow, b.x1 + grow, b.y1 + grow};
    double total = 0;
    for (size_t i = 0; i < pl->n_obstacles; i++)
        total += covered_length(&c, pl->obstacles[i].v, pl->obstacles[i].n);
    return total;
}

/* Hard conflicts of a box: outside the plot, over placed text, the legend or a marker. */
static size_t conflicts(const panel_layout *pl, fr_rect_px b, bool count_all)
{
    const fr_rect_px *r = &pl->plot;
    size_t n = 0;
    if (b.x0 < r->x0 + 1 || b.x1 > r->x1 - 1 || b.y0 < r->y0 + 1 || b.y1 > r->y1 - 1) {
        if (!count_all)
            return 1;
        n += 4;
    }
    for (size_t i = 0; i < pl->taken.n; i++)
        if (rects_overlap(b, pl->taken.r[i], 0.5) && (n++, !count_all))
            return n;
    for (size_t i = 0; i < pl->markers.n; i++)
        if (rects_overlap(b, pl->markers.r[i], 0.5) && (n++, !count_all))
            return n;
    return n;
}

/* Line ink a label may have across its box, as a fraction of the box's width, in the first
 * pass: about one upright crossing of a short label, or a curve clipping a corner. A label
 * with more reads as lying on the line; it tries its short form and a smaller size first. */
#define CLEAR_CROSSING 0.2

/* The best free spot for text: least data underneath, earlier spots preferred by a pixel
 * each; -1 when every spot conflicts (or, when clear, has more line across it than
 * CLEAR_CROSSING of its width). */
static int best_spot(emit_ctx *ctx, const panel_layout *pl, const label_req *q, const char *text,
                     bool clear)
{
    fr_text_metrics m = ctx_measure(ctx, q->font, q->size_px, text);
    double grow = 0, best = INFINITY;
    int pick = -1;
    for (size_t i = 0; i < q->n_spots; i++) {
        fr_rect_px b = box_at(&m, &q->spot[i]);
        if (conflicts(pl, b, false))
            continue;
        double under = data_under(pl, b, grow);
        if (clear && under > CLEAR_CROSSING * (b.x1 - b.x0))
            continue;
        double cost = under * 4 + (double)i * ctx->th.k;
        if (cost < best) {
            best = cost;
            pick = (int)i;
        }
    }
    return pick;
}

/* The least crowded spot (for labels that must stay). */
static int least_bad_spot(emit_ctx *ctx, const panel_layout *pl, const label_req *q,
                          const char *text)
{
    fr_text_metrics m = ctx_measure(ctx, q->font, q->size_px, text);
    double best = INFINITY;
    int pick = 0;
    for (size_t i = 0; i < q->n_spots; i++) {
        fr_rect_px b = box_at(&m, &q->spot[i]);
        double cost = (double)conflicts(pl, b, true) * 1e6 + data_under(pl, b, 0) + (double)i;
        if (cost < best) {
            best = cost;
            pick = (int)i;
        }
    }
    return pick;
}

/* Where an arrow from a label's box to its tip starts: where the line from the box centre
 * to the tip leaves the box (grown by half a gap); false when the tip is under the text. */
static bool arrow_start(const emit_ctx *ctx, const label_req *q, fr_rect_px box, double *sx,
                        double *sy)
{
    double g = ctx->th.gap_px * 0.5;
    double bx0 = box.x0 - g, by0 = box.y0 - g, bx1 = box.x1 + g, by1 = box.y1 + g;
    double tx = q->tip_x, ty = q->tip_y;
    if (tx >= bx0 && tx <= bx1 && ty >= by0 && ty <= by1)
        return false;
    double ex = tx, ey = ty, t0, t1;
    *sx = (bx0 + bx1) / 2;
    *sy = (by0 + by1) / 2;
    clip_rect cb = {bx0, by0, bx1, by1};
    if (clip_segment(&cb, sx, sy, &ex, &ey, &t0, &t1)) {
        *sx = ex;
        *sy = ey;
    }
    return true;
}

static void draw_arrow(emit_ctx *ctx, panel_layout *pl, const label_req *q, fr_rect_px box)
{
    double sx, sy;
    if (arrow_start(ctx, q, box, &sx, &sy))
        arrow_emit(ctx, pl, sx, sy, q->tip_x, q->tip_y, ctx->th.ref_width_px * 0.9f, q->color,
                   false);
}

/* A placed label's arrow is a line the labels placed after it keep off. */
static void arrow_obstacle(emit_ctx *ctx, panel_layout *pl, const label_req *q, fr_rect_px box)
{
    double sx, sy;
    if (!q->arrow || !arrow_start(ctx, q, box, &sx, &sy))
        return;
    fbuf b = {0};
    fbuf_push(&b, sx, sy);
    fbuf_push(&b, q->tip_x, q->tip_y);
    obstacle_add(ctx, pl, &b);
    if (b.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory placing labels");
    fbuf_free(&b);
}

/* Where a label goes: its text (full or short), size and spot; shown false when left out. */
typedef struct placed {
    bool shown, used_short;
    const char *text;
    float size_px;
    int pick;
} placed;

static placed decide(emit_ctx *ctx, panel_layout *pl, const label_req *q, bool force_short)
{
    placed d = {.shown = true, .text = q->text, .size_px = q->size_px, .pick = 0};
    label_req t = *q;
    if (!(q->placement & FR_PLACE_FIXED)) {
        /* the full text, the short one, then both somewhat smaller */
        static const float shrink[] = {1.0f, 0.85f};
        d.pick = -1;
        /* first clear of lines, then anywhere free */
        for (int pass = 0; pass < 2 && d.pick < 0; pass++) {
            bool clear = pass == 0;
            for (size_t k = 0; k < sizeof shrink / sizeof shrink[0] && d.pick < 0; k++) {
                t.size_px = q->size_px * shrink[k];
                d.text = q->text;
                if (!(force_short && q->short_text))
                    d.pick = best_spot(ctx, pl, &t, d.text, clear);
                if (d.pick < 0 && q->short_text) {
                    d.text = q->short_text;
                    d.pick = best_spot(ctx, pl, &t, d.text, clear);
                }
            }
        }
        d.size_px = t.size_px;
        if (d.pick < 0) {
            if (!(q->placement & FR_PLACE_KEEP)) {
                d.shown = false; /* fits nowhere: left out */
                return d;
            }
            t.size_px = d.size_px = q->size_px;
            d.text = q->short_text ? q->short_text : q->text;
            d.pick = least_bad_spot(ctx, pl, &t, d.text);
        }
    }
    d.used_short = d.text != q->text;
    fr_text_metrics m = ctx_measure(ctx, q->font, d.size_px, d.text);
    fr_rect_px box = box_at(&m, &q->spot[d.pick]);
    rect_list_add(ctx, &pl->taken, box);
    arrow_obstacle(ctx, pl, q, box);
    return d;
}

static void emit_placed(emit_ctx *ctx, panel_layout *pl, const label_req *q, const placed *d)
{
    if (!d->shown)
        return;
    const label_spot *s = &q->spot[d->pick];
    fr_text_metrics m = ctx_measure(ctx, q->font, d->size_px, d->text);
    label_text(ctx, pl, d->text, s->x, s->y, d->size_px, q->font, s->anchor, q->color);
    if (q->arrow)
        draw_arrow(ctx, pl, q, box_at(&m, s));
}

/* Fixed labels first (the others must avoid them), then by priority, then in order. */
static int by_priority(const void *pa, const void *pb)
{
    const label_req *a = pa, *b = pb;
    int fa = (a->placement & FR_PLACE_FIXED) != 0, fb = (b->placement & FR_PLACE_FIXED) != 0;
    if (fa != fb)
        return fb - fa;
    if (a->priority != b->priority)
        return a->priority > b->priority ? -1 : 1;
    return a->order < b->order ? -1 : a->order > b->order;
}

/* Is group g (non-zero) among the first n_forced entries of forced? */
static bool is_forced(const int *forced, size_t n_forced, int g)
{
    for (size_t i = 0; i < n_forced; i++)
        if (forced[i] == g)
            return true;
    return false;
}

void place_run(emit_ctx *ctx, panel_layout *pl)
{
    size_t n = pl->n_reqs, taken0 = pl->taken.n, obstacles0 = pl->n_obstacles, n_forced = 0;
    if (n > 1) /* qsort wants a valid base even for no element: reqs is NULL when empty */
        qsort(pl->reqs, n, sizeof *pl->reqs, by_priority);
    placed *d = calloc(n ? n : 1, sizeof *d);
    int *forced = calloc(n ? n : 1, sizeof *forced);
    if (!d || !forced) {
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory placing labels");
        free(d);
        free(forced);
        return;
    }
    /* A group whose labels cannot all be shown in full is placed again in short forms (each
     * pass forces at least one more group, so this ends). */
    for (;;) {
        pl->taken.n = taken0;
        while (pl->n_obstacles > obstacles0) /* the arrows of the last pass */
            fbuf_free(&pl->obstacles[--pl->n_obstacles]);
        for (size_t i = 0; i < n && ctx->status == FR_OK; i++) {
            const label_req *q = &pl->reqs[i];
            d[i] = decide(ctx, pl, q, q->group != 0 && is_forced(forced, n_forced, q->group));
        }
        size_t before = n_forced;
        for (size_t i = 0; i < n; i++) {
            int g = pl->reqs[i].group;
            if (g != 0 && pl->reqs[i].short_text && (d[i].used_short || !d[i].shown) &&
                !is_forced(forced, n_forced, g))
                forced[n_forced++] = g;
        }
        if (n_forced == before || ctx->status != FR_OK)
            break;
    }
    for (size_t i = 0; i < n && ctx->status == FR_OK; i++)
        emit_placed(ctx, pl, &pl->reqs[i], &d[i]);
    free(d);
    free(forced);
    pl->n_reqs = 0;
}
