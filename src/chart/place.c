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

/* The rows of a stack set before a member (place_run): their boxes and their arrows and
 * leaders, which the member's text and its own arrow may not cross. */
enum { GUARD_MAX = 16 };
typedef struct stack_guard {
    fr_rect_px box[GUARD_MAX];
    double seg[GUARD_MAX][4]; /* x0, y0, x1, y1 */
    size_t n_box, n_seg;
} stack_guard;

static bool stack_crossing(const emit_ctx *ctx, const label_req *q, fr_rect_px b);

/* Area of box b on the panel's bands (tinted zones across the plot) other than the label's
 * own (item `own`), as a share of the box's area: a label there reads as naming the zone. */
static double band_share(const panel_layout *pl, fr_rect_px b, size_t own)
{
    double area = (b.x1 - b.x0) * (b.y1 - b.y0), on = 0;
    if (!(area > 0) || own >= pl->panel->n_items)
        return 0;
    int own_kind = pl->panel->items[own].kind;
    if (own_kind == ITEM_HBAND || own_kind == ITEM_VBAND)
        return 0; /* bands' labels keep to their own places, crossing zones as they did */
    const fr_rect_px *r = &pl->plot;
    for (size_t j = 0; j < pl->panel->n_items; j++) {
        const chart_item *it = &pl->panel->items[j];
        if (j == own || (it->kind != ITEM_HBAND && it->kind != ITEM_VBAND))
            continue;
        double p0, p1;
        fr_rect_px z = *r;
        if (it->kind == ITEM_HBAND) {
            if (!band_span_px(item_yaxis(pl, it), it->v[0], it->v[1], r->y0, r->y1, &p0, &p1))
                continue;
            z.y0 = (float)p0, z.y1 = (float)p1;
        } else {
            if (!band_span_px(&pl->x, it->v[0], it->v[1], r->x0, r->x1, &p0, &p1))
                continue;
            z.x0 = (float)p0, z.x1 = (float)p1;
        }
        double ox = fmin(b.x1, z.x1) - fmax(b.x0, z.x0), oy = fmin(b.y1, z.y1) - fmax(b.y0, z.y0);
        if (ox > 0 && oy > 0)
            on += ox * oy;
    }
    return on / area;
}

/* Line ink a label may have across its box, as a fraction of the box's width, in the first
 * pass: about one upright crossing of a short label, or a curve clipping a corner. A label
 * with more reads as lying on the line; it tries its short form and a smaller size first. */
#define CLEAR_CROSSING 0.2
/* In the second pass: more than this reads as lying on the line, and a label that has no
 * spot with less is shortened or left out (FR_PLACE_KEEP: set at its least bad spot). */
#define ON_LINE_CROSSING 0.25

/* The best free spot for text: least data underneath, earlier spots preferred by a pixel
 * each; -1 when every spot conflicts or has more line across it than CLEAR_CROSSING
 * (clear) or ON_LINE_CROSSING of its width. */
static int best_spot(emit_ctx *ctx, const panel_layout *pl, const label_req *q, const char *text,
                     bool clear)
{
    fr_text_metrics m = ctx_measure(ctx, q->font, q->size_px, text);
    double grow = 0, best = INFINITY;
    int pick = -1;
    for (size_t i = 0; i < q->n_spots; i++) {
        fr_rect_px b = box_at(&m, &q->spot[i]);
        if (conflicts(pl, b, false) || stack_crossing(ctx, q, b))
            continue;
        double under = data_under(pl, b, grow);
        if (under > (clear ? CLEAR_CROSSING : ON_LINE_CROSSING) * (b.x1 - b.x0))
            continue;
        /* on another's band: as bad as a line along a third of the text */
        double cost = under * 4 + (double)i * ctx->th.k +
                      band_share(pl, b, q->order) * (b.x1 - b.x0) * 4 / 3;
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

/* A leader leaves the box at its point nearest the tip (straight down from a label above
 * the point it names); false when the tip is under the text. */
static bool leader_start(const emit_ctx *ctx, const label_req *q, fr_rect_px box, double *sx,
                         double *sy)
{
    double g = ctx->th.gap_px * 0.5;
    *sx = fmin(fmax(q->tip_x, box.x0 - g), box.x1 + g);
    *sy = fmin(fmax(q->tip_y, box.y0 - g), box.y1 + g);
    return *sx != q->tip_x || *sy != q->tip_y;
}

static bool segment_hits(fr_rect_px b, const double s[4])
{
    clip_rect r = {b.x0, b.y0, b.x1, b.y1};
    double x0 = s[0], y0 = s[1], x1 = s[2], y1 = s[3], t0, t1;
    return clip_segment(&r, &x0, &y0, &x1, &y1, &t0, &t1);
}

/* Where a label's arrow or leader runs from box b to its tip; false when it has none. */
static bool pointer_of(const emit_ctx *ctx, const label_req *q, fr_rect_px b, double s[4])
{
    if (!q->arrow || !(q->leader ? leader_start(ctx, q, b, &s[0], &s[1])
                                 : arrow_start(ctx, q, b, &s[0], &s[1])))
        return false;
    s[2] = q->tip_x;
    s[3] = q->tip_y;
    return true;
}

/* Would text at box b lie across an arrow or leader of its stack's rows set before it, or its
 * own arrow or leader run across their text? */
static bool stack_crossing(const emit_ctx *ctx, const label_req *q, fr_rect_px b)
{
    const stack_guard *g = q->guard;
    if (!g)
        return false;
    for (size_t k = 0; k < g->n_seg; k++)
        if (segment_hits(b, g->seg[k]))
            return true;
    double s[4];
    if (pointer_of(ctx, q, b, s))
        for (size_t k = 0; k < g->n_box; k++)
            if (segment_hits(g->box[k], s))
                return true;
    return false;
}

static void draw_leader(emit_ctx *ctx, panel_layout *pl, const label_req *q, double sx, double sy)
{
    float w = ctx->th.ref_width_px * 0.75f;
    double lx[2] = {sx, q->tip_x}, ly[2] = {sy, q->tip_y};
    fbuf seg = {0};
    clip_rect cr = plot_grown(&pl->plot, w + 1);
    clip_polyline(&cr, lx, ly, 2, &seg);
    fr_stroke_style ss = line_stroke(FR_LINE_DOTTED, w, q->color);
    emit_stroke(ctx, &seg, &ss);
    if (seg.failed)
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory drawing a leader");
    fbuf_free(&seg);
}

static void draw_arrow(emit_ctx *ctx, panel_layout *pl, const label_req *q, fr_rect_px box)
{
    double sx, sy;
    if (q->leader) {
        if (leader_start(ctx, q, box, &sx, &sy))
            draw_leader(ctx, pl, q, sx, sy);
    } else if (arrow_start(ctx, q, box, &sx, &sy)) {
        arrow_emit(ctx, pl, sx, sy, q->tip_x, q->tip_y, ctx->th.ref_width_px * 0.9f, q->color,
                   false);
    }
}

/* A placed label's arrow is a line the labels placed after it keep off. */
static void arrow_obstacle(emit_ctx *ctx, panel_layout *pl, const label_req *q, fr_rect_px box)
{
    double sx, sy;
    if (!q->arrow || !(q->leader ? leader_start(ctx, q, box, &sx, &sy)
                                 : arrow_start(ctx, q, box, &sx, &sy)))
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
    label_spot spot;         /* spot[pick] of the request decided (a stacked one's own) */
    fr_rect_px box;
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
    d.spot = q->spot[d.pick];
    d.box = box_at(&m, &d.spot);
    rect_list_add(ctx, &pl->taken, d.box);
    arrow_obstacle(ctx, pl, q, d.box);
    return d;
}

static void emit_placed(emit_ctx *ctx, panel_layout *pl, const label_req *q, const placed *d)
{
    if (!d->shown)
        return;
    const label_spot *s = &d->spot;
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
    if (a->sort_priority != b->sort_priority)
        return a->sort_priority > b->sort_priority ? -1 : 1;
    if (a->sort_key != b->sort_key)
        return a->sort_key < b->sort_key ? -1 : 1;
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

/* A stack is placed as one: at the priority of its most important member, where its first
 * member comes in order; within it in the order added, except that members with an arrow or
 * a leader come last, nearest what they point at (so that it crosses fewer rows). */
static void stack_sort_keys(panel_layout *pl)
{
    for (size_t i = 0; i < pl->n_reqs; i++) {
        label_req *q = &pl->reqs[i];
        q->sort_priority = q->priority;
        q->sort_key = (double)q->order;
        if (!q->stack)
            continue;
        size_t first = q->order, ahead = 0, count = 0;
        bool points = q->arrow;
        for (size_t j = 0; j < pl->n_reqs; j++) {
            const label_req *o = &pl->reqs[j];
            if (o->stack != q->stack)
                continue;
            bool o_points = o->arrow;
            count++;
            ahead += (o_points < points) || (o_points == points && o->order < q->order);
            if (o->order < first)
                first = o->order;
            if (o->priority > q->sort_priority)
                q->sort_priority = o->priority;
        }
        q->sort_key = (double)first + 0.5 * (double)(ahead + 1) / (double)(count + 1);
    }
}

/* The member of q's stack shown last before q (sorted order: members in the order added);
 * -1 when none. */
static int stack_last_shown(const panel_layout *pl, const placed *d, size_t i)
{
    for (size_t j = i; j-- > 0;)
        if (pl->reqs[j].stack == pl->reqs[i].stack && d[j].shown)
            return (int)j;
    return -1;
}

/* Is the stack of request i built upwards (its first member added anchored at its bottom)? */
static bool stack_up(const panel_layout *pl, size_t i)
{
    const label_req *first = NULL;
    for (size_t j = 0; j < pl->n_reqs; j++)
        if (pl->reqs[j].stack == pl->reqs[i].stack && (!first || pl->reqs[j].order < first->order))
            first = &pl->reqs[j];
    return first && (first->spot[0].anchor & FR_ANCHOR_VMASK) == FR_ANCHOR_BOTTOM;
}

/* A stacked label's spots: a line beyond the box below (or above) it, at its own x and
 * horizontal anchor; unless it stays still, then with the other horizontal anchors (its box
 * turned about its x), then the same a line and two lines further on. */
static void restack(const emit_ctx *ctx, label_req *q, fr_rect_px last, bool up)
{
    double gap = ctx->th.gap_px * 0.5, x = q->spot[0].x;
    int h = q->spot[0].anchor & FR_ANCHOR_HMASK, v = up ? FR_ANCHOR_BOTTOM : FR_ANCHOR_TOP;
    double y = up ? last.y0 - gap : last.y1 + gap, step = (q->line_h_px + gap) * (up ? -1 : 1);
    static const int hs[3] = {FR_ANCHOR_LEFT, FR_ANCHOR_CENTER, FR_ANCHOR_RIGHT};
    q->n_spots = 0;
    q->spot[q->n_spots++] = (label_spot){x, y, h | v};
    if (q->placement & FR_PLACE_STILL)
        return;
    for (int line = 0; line < 3; line++)
        for (int k = 0; k < 3; k++)
            if (line > 0 || hs[k] != h)
                q->spot[q->n_spots++] = (label_spot){x, y + line * step, hs[k] | v};
}

/* A stack member left out makes room: the least important member shown below it in its
 * stack, if less important than it, gives way (yield[j]) for the next pass. The count of
 * members that newly gave way. */
static size_t stack_yield(const panel_layout *pl, const placed *d, bool *yield)
{
    size_t count = 0;
    for (size_t i = 0; i < pl->n_reqs; i++) {
        const label_req *q = &pl->reqs[i];
        if (!q->stack || d[i].shown || yield[i])
            continue;
        int pick = -1;
        for (size_t j = 0; j < i; j++)
            if (pl->reqs[j].stack == q->stack && d[j].shown &&
                pl->reqs[j].priority < q->priority &&
                (pick < 0 || pl->reqs[j].priority <= pl->reqs[pick].priority))
                pick = (int)j;
        if (pick >= 0) {
            yield[pick] = true;
            count++;
        }
    }
    return count;
}

/* The rows of request i's stack shown before it, with their arrows and leaders. */
static void stack_guard_of(const emit_ctx *ctx, const panel_layout *pl, const placed *d,
                           size_t i, stack_guard *g)
{
    g->n_box = g->n_seg = 0;
    for (size_t j = 0; j < i; j++) {
        if (pl->reqs[j].stack != pl->reqs[i].stack || !d[j].shown)
            continue;
        if (g->n_box < GUARD_MAX)
            g->box[g->n_box++] = d[j].box;
        if (g->n_seg < GUARD_MAX && pointer_of(ctx, &pl->reqs[j], d[j].box, g->seg[g->n_seg]))
            g->n_seg++;
    }
}

void place_run(emit_ctx *ctx, panel_layout *pl)
{
    size_t n = pl->n_reqs, taken0 = pl->taken.n, obstacles0 = pl->n_obstacles, n_forced = 0;
    stack_sort_keys(pl);
    if (n > 1) /* qsort wants a valid base even for no element: reqs is NULL when empty */
        qsort(pl->reqs, n, sizeof *pl->reqs, by_priority);
    placed *d = calloc(n ? n : 1, sizeof *d);
    int *forced = calloc(n ? n : 1, sizeof *forced);
    bool *yield = calloc(n ? n : 1, sizeof *yield);
    if (!d || !forced || !yield) {
        ctx_fail(ctx, FR_ERR_NOMEM, "out of memory placing labels");
        free(d);
        free(forced);
        free(yield);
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
            if (yield[i]) {
                d[i] = (placed){.shown = false};
                continue;
            }
            label_req stacked;
            stack_guard guard;
            int last = q->stack ? stack_last_shown(pl, d, i) : -1;
            if (last >= 0) {
                stacked = *q;
                restack(ctx, &stacked, d[last].box, stack_up(pl, i));
                stack_guard_of(ctx, pl, d, i, &guard);
                stacked.guard = &guard;
                q = &stacked;
            }
            d[i] = decide(ctx, pl, q, q->group != 0 && is_forced(forced, n_forced, q->group));
        }
        size_t before = n_forced;
        for (size_t i = 0; i < n; i++) {
            int g = pl->reqs[i].group;
            if (g != 0 && pl->reqs[i].short_text && (d[i].used_short || !d[i].shown) &&
                !is_forced(forced, n_forced, g))
                forced[n_forced++] = g;
        }
        size_t yielded = stack_yield(pl, d, yield);
        if ((n_forced == before && yielded == 0) || ctx->status != FR_OK)
            break;
    }
    for (size_t i = 0; i < n && ctx->status == FR_OK; i++)
        emit_placed(ctx, pl, &pl->reqs[i], &d[i]);
    free(d);
    free(forced);
    free(yield);
    pl->n_reqs = 0;
}
