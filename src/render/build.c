/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "build.h"
#include "shaders.h"

#include "flatride/drawgeom.h"
#include "flatride/grow.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void rbuild_reset(rbuild *b)
{
    b->n_v = 0;
    b->n_ops = 0;
    b->has_polygon = false;
}

void rbuild_free(rbuild *b)
{
    free(b->v);
    free(b->ops);
    free(b->glyphs);
    free(b->poly);
    free(b->poly2);
    free(b->tiles);
    memset(b, 0, sizeof *b);
}

static fr_status grow(void **buf, size_t *cap, size_t need, size_t elem, fr_error *err)
{
    fr_status st = fr_grow(buf, cap, need, elem, 1024);
    if (st == FR_ERR_LIMIT)
        return fr_error_set(err, st, "render: geometry too large");
    if (st != FR_OK)
        return fr_error_set(err, st, "render: out of memory for geometry");
    return FR_OK;
}

static rvertex *add_vertices(rbuild *b, size_t n, fr_error *err)
{
    if (grow((void **)&b->v, &b->cap_v, b->n_v + n, sizeof *b->v, err) != FR_OK)
        return NULL;
    rvertex *v = b->v + b->n_v;
    b->n_v += n;
    memset(v, 0, n * sizeof *v);
    const uint8_t c[4] = {b->color.r, b->color.g, b->color.b, b->color.a};
    for (size_t i = 0; i < n; i++) {
        memcpy(v[i].rgba, c, 4);
        v[i].mode = b->mode;
    }
    return v;
}

static rop *add_op(rbuild *b, rop_kind kind, fr_rgba color, const int sc[4], fr_error *err)
{
    if (grow((void **)&b->ops, &b->cap_ops, b->n_ops + 1, sizeof *b->ops, err) != FR_OK)
        return NULL;
    rop *o = &b->ops[b->n_ops++];
    memset(o, 0, sizeof *o);
    o->kind = kind;
    o->color = color;
    o->sx = sc[0], o->sy = sc[1], o->sw = sc[2], o->sh = sc[3];
    o->first = b->n_v;
    b->color = color;
    return o;
}

/* A quad as two triangles, every vertex sharing p and q. Corners in order around. */
static fr_status quad(rbuild *b, const double c[8], const float p[4], const float q[4],
                      fr_error *err)
{
    static const int order[6] = {0, 1, 2, 0, 2, 3};
    rvertex *v = add_vertices(b, 6, err);
    if (!v)
        return FR_ERR_NOMEM;
    for (int i = 0; i < 6; i++) {
        v[i].x = (float)c[2 * order[i]];
        v[i].y = (float)c[2 * order[i] + 1];
        memcpy(v[i].p, p, sizeof v[i].p);
        memcpy(v[i].q, q, sizeof v[i].q);
    }
    return FR_OK;
}

/* Visible region: canvas intersected with the clip rect, as an integer scissor box.
 * Returns false when nothing is visible. */
static bool visible_box(const fr_draw_cmd *cmd, int w, int h, int sc[4], double box[4])
{
    if (!fr_draw_visible_box(cmd, w, h, box))
        return false;
    sc[0] = (int)box[0], sc[1] = (int)box[1];
    sc[2] = (int)(box[2] - box[0]), sc[3] = (int)(box[3] - box[1]);
    return true;
}

/* ---- strokes ---------------------------------------------------------------------------- */

typedef struct stroke_ctx {
    rbuild *b;
    fr_error *err;
    double hw;          /* half width used for coverage */
    float alpha_scale;  /* < 1 for lines thinner than 1 px */
    double lim[4];      /* segments are clipped to this rectangle (visible box + margin) */
    /* dashes */
    int n_dash;
    double dash[FR_DASH_MAX];
    double period;
    size_t n_segments;  /* sub-segments emitted for this command */
    bool all_axis;      /* every segment horizontal or vertical */
} stroke_ctx;

/* Tiles of the canvas that a polyline touches: its colour is composited over these only
 * (drawing the segments again would cost a second pass of thousands of tiny triangles). */
enum { TILE_PX = 32 };

static void mark_tiles(rbuild *b, double x0, double y0, double x1, double y1, double r)
{
    double len = hypot(x1 - x0, y1 - y0);
    /* Thick lines cover their whole box anyway: one step (bounded work for any width). */
    int steps = r > 4 * TILE_PX ? 1 : (int)(len / TILE_PX) + 1;
    for (int k = 0; k < steps; k++) {
        double ta = (double)k / steps, tb = (double)(k + 1) / steps;
        double ax = x0 + (x1 - x0) * ta, ay = y0 + (y1 - y0) * ta;
        double bx = x0 + (x1 - x0) * tb, by = y0 + (y1 - y0) * tb;
        int i0 = (int)floor((fmin(ax, bx) - r) / TILE_PX), i1 = (int)floor((fmax(ax, bx) + r) / TILE_PX);
        int j0 = (int)floor((fmin(ay, by) - r) / TILE_PX), j1 = (int)floor((fmax(ay, by) + r) / TILE_PX);
        if (i0 < 0) i0 = 0;
        if (j0 < 0) j0 = 0;
        if (i1 >= b->tiles_w) i1 = b->tiles_w - 1;
        if (j1 >= b->tiles_h) j1 = b->tiles_h - 1;
        for (int j = j0; j <= j1; j++)
            for (int i = i0; i <= i1; i++)
                b->tiles[(size_t)j * (size_t)b->tiles_w + (size_t)i] = 1;
    }
}

/* One quad per horizontal run of marked tiles; clears the marks. */
static fr_status emit_tile_runs(rbuild *b, int w, int h, fr_error *err)
{
    const float z[4] = {0, 0, 0, 0};
    b->mode = FR_MODE_SOLID;
    for (int j = 0; j < b->tiles_h; j++) {
        uint8_t *row = b->tiles + (size_t)j * (size_t)b->tiles_w;
        for (int i = 0; i < b->tiles_w;) {
            if (!row[i]) {
                i++;
                continue;
            }
            int i1 = i;
            while (i1 < b->tiles_w && row[i1])
                row[i1++] = 0;
            double x0 = i * TILE_PX, x1 = fmin(w, i1 * TILE_PX);
            double y0 = j * TILE_PX, y1 = fmin(h, (j + 1) * TILE_PX);
            double c[8] = {x0, y0, x1, y0, x1, y1, x0, y1};
            fr_status st = quad(b, c, z, z, err);
            if (st != FR_OK)
                return st;
            i = i1;
        }
    }
    return FR_OK;
}

static const double STROKE_REACH_PX = 0.5 + 1.0 / 16.0;

/* Emit the piece [u0, u1] (in px along a->b of length len) with the given end styles. */
static fr_status emit_sub(stroke_ctx *s, double ax, double ay, double ux, double uy,
                          double u0, double u1, bool round0, bool round1)
{
    if (u1 - u0 <= 1e-9)
        return FR_OK; /* a dash boundary on a vertex: nothing to draw (a dot would show) */
    double x0 = ax + ux * u0, y0 = ay + uy * u0, x1 = ax + ux * u1, y1 = ay + uy * u1;
    double nx = -uy, ny = ux;
    /* Coverage is 0 from hw + 0.5 on (a 1-px box filter), so the quad reaches that far plus
     * a margin for the rasteriser's 1/256-px vertex snapping: fragments beyond it would only
     * blend nothing (22-29% fewer fragments for 1-2 px lines than a 1-px margin). */
    double across = s->hw + STROKE_REACH_PX;
    double e0 = round0 ? s->hw + STROKE_REACH_PX : STROKE_REACH_PX;
    double e1 = round1 ? s->hw + STROKE_REACH_PX : STROKE_REACH_PX;
    double c[8] = {
        x0 - ux * e0 + nx * across, y0 - uy * e0 + ny * across,
        x1 + ux * e1 + nx * across, y1 + uy * e1 + ny * across,
        x1 + ux * e1 - nx * across, y1 + uy * e1 - ny * across,
        x0 - ux * e0 - nx * across, y0 - uy * e0 - ny * across,
    };
    const float p[4] = {(float)x0, (float)y0, (float)x1, (float)y1};
    const float q[4] = {(float)s->hw, s->alpha_scale, round0 ? 1.0f : 0.0f, round1 ? 1.0f : 0.0f};
    s->n_segments++;
    s->b->mode = FR_MODE_STROKE;
    mark_tiles(s->b, x0, y0, x1, y1, s->hw + 1.0);
    return quad(s->b, c, p, q, s->err);
}

/* Dash element containing position ph (0 <= ph < period): index and offset inside it. */
static int dash_element(const stroke_ctx *s, double ph, double *off)
{
    int k = 0;
    while (k < s->n_dash - 1 && ph >= s->dash[k]) {
        ph -= s->dash[k];
        k++;
    }
    *off = ph;
    return k;
}

/* One piece (no NaN inside) of a polyline: pts[0..n), closed = last joins the first.
 * Interior joins are round (overlapping capsules; the max accumulation keeps them from
 * darkening), the piece's ends are butt. Dashes carry their phase from segment to segment. */
static fr_status stroke_piece(stroke_ctx *s, const double *pts, size_t n, bool closed)
{
    size_t n_seg = closed ? n : n - 1;
    double phase = 0; /* dash position at the start of the current segment, in [0, period) */
    /* short dash pieces across a vertex (see below): set for the next segment */
    bool skip_next = false, skip_next_start = false;
    double carry_next = 0, carry_back = 0;
    for (size_t i = 0; i < n_seg; i++) {
        double ax = pts[2 * i], ay = pts[2 * i + 1];
        double bx = pts[2 * ((i + 1) % n)], by = pts[2 * ((i + 1) % n) + 1];
        double dx = bx - ax, dy = by - ay, len = hypot(dx, dy);
        if (!(len > 0))
            continue;
        double ux = dx / len, uy = dy / len;
        if (dx != 0 && dy != 0)
            s->all_axis = false;
        bool first = !closed && i == 0, last = i == n_seg - 1 && !closed;
        bool joins_next = !(i == n_seg - 1) || closed;
        double t0, t1, c0[2], c1[2];
        const double pa[2] = {ax, ay}, pb[2] = {bx, by};
        bool vis = fr_clip_segment(s->lim, pa, pb, c0, c1, &t0, &t1);
        /* Distances are measured from c0 (never from a far-away a). */
        double vlen = vis ? hypot(c1[0] - c0[0], c1[1] - c0[1]) : 0;
        if (s->n_dash == 0) {
            if (vis) {
                fr_status st = emit_sub(s, c0[0], c0[1], ux, uy, 0, vlen, !first && t0 == 0,
                                        !last && t1 == 1);
                if (st != FR_OK)
                    return st;
            }
            continue;
        }
        if (vis) {
            /* Start at the visible part directly: a far-away segment must not cost one step
             * per dash. */
            double off;
            int k = dash_element(s, fmod(phase + t0 * len, s->period), &off);
            for (double u = 0; u < vlen;) {
                double rest = fmax(0.0, s->dash[k] - off);
                double u_end = fmin(vlen, u + rest);
                if ((k & 1) == 0) {
                    bool from_prev = u == 0 && t0 == 0 && off > 0 && i > 0;
                    bool into_next = u_end == vlen && t1 == 1 && u + rest > vlen &&
                                     joins_next && !(closed && i == n_seg - 1);
                    double a0 = u, a1 = u_end;
                    bool r0 = from_prev, r1 = into_next, draw = true;
                    /* A dash that crosses a vertex by less than the half width would show
                     * the round join past its end: extend the longer part straight instead
                     * (butt ends at the right arc length). */
                    if (from_prev && skip_next_start) {
                        draw = false;
                    } else if (from_prev && carry_back > 0) {
                        a0 = -carry_back;
                        r0 = false;
                    }
                    if (draw && into_next) {
                        double extra = u + rest - vlen;
                        if (!r0 && a1 - a0 < s->hw) {
                            carry_next = a1 - a0;
                            draw = false;
                        } else if (extra < s->hw) {
                            a1 = vlen + extra;
                            r1 = false;
                            skip_next = true;
                        }
                    }
                    if (draw) {
                        fr_status st = emit_sub(s, c0[0], c0[1], ux, uy, a0, a1, r0, r1);
                        if (st != FR_OK)
                            return st;
                    }
                }
                u += rest;
                off = 0;
                k = (k + 1) % s->n_dash;
            }
        }
        skip_next_start = skip_next;
        carry_back = carry_next;
        skip_next = false;
        carry_next = 0;
        phase = fmod(phase + len, s->period);
    }
    return FR_OK;
}

/* Squared distance from p to segment a-b (no square root: the simplifier calls this for
 * every point of every run). */
static double seg_dist2(const double *p, const double *a, const double *b)
{
    double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    /* measured from the nearer end, so that a far-away end point cannot cancel */
    double ex, ey;
    if (t > 0.5)
        ex = p[0] - b[0] - (t - 1) * dx, ey = p[1] - b[1] - (t - 1) * dy;
    else
        ex = p[0] - a[0] - t * dx, ey = p[1] - a[1] - t * dy;
    return ex * ex + ey * ey;
}

/* Only points near the canvas are worth simplifying (and only there is the arithmetic
 * exact enough). */
static bool near_canvas(const double *p)
{
    return fabs(p[0]) < 1e6 && fabs(p[1]) < 1e6;
}

/* Drop points that lie within SIMPLIFY_PX of the segment joining their neighbours' run:
 * dense data (thousands of points, a fraction of a pixel apart) then becomes a few hundred
 * segments that draw the same pixels to within a few grey levels, at a fraction of the
 * triangles. Runs are capped so the work stays linear. Returns the new count. */
enum { SIMPLIFY_MAX_RUN = 48 };
static const double SIMPLIFY_PX = 0.03;

static size_t simplify(double *pts, size_t n)
{
    if (n < 3)
        return n;
    size_t out = 1, i = 0;
    while (i < n - 1) {
        size_t j = i + 1;
        while (j + 1 < n && j + 1 - i <= SIMPLIFY_MAX_RUN && near_canvas(pts + 2 * i) &&
               near_canvas(pts + 2 * (j + 1))) {
            bool ok = true;
            for (size_t k = i + 1; k <= j && ok; k++)
                ok = seg_dist2(pts + 2 * k, pts + 2 * i, pts + 2 * (j + 1)) <=
                     SIMPLIFY_PX * SIMPLIFY_PX;
            if (!ok)
                break;
            j++;
        }
        pts[2 * out] = pts[2 * j];
        pts[2 * out + 1] = pts[2 * j + 1];
        out++;
        i = j;
    }
    return out;
}

static fr_status build_stroke(rbuild *b, const fr_draw_cmd *cmd, int w, int h, fr_error *err)
{
    int sc[4];
    double box[4];
    if (!visible_box(cmd, w, h, sc, box) || cmd->stroke.color.a == 0)
        return FR_OK;
    const fr_stroke_style *st = &cmd->stroke;
    const fr_stroke_shape shape = fr_stroke_shape_of(st);
    if (shape.invisible)
        return FR_OK;
    double width = shape.width_px;
    bool odd = shape.odd;
    stroke_ctx s = {.b = b, .err = err, .all_axis = true};
    if (width < 1.0) {
        s.hw = 0.5;
        s.alpha_scale = (float)width;
    } else {
        s.hw = width / 2;
        s.alpha_scale = 1.0f;
    }
    double m = s.hw + 2.0;
    s.lim[0] = box[0] - m, s.lim[1] = box[1] - m, s.lim[2] = box[2] + m, s.lim[3] = box[3] + m;
    s.n_dash = shape.n_dash;
    s.period = shape.period_px;
    memcpy(s.dash, shape.dash_px, sizeof s.dash);

    int tw = (w + TILE_PX - 1) / TILE_PX, th = (h + TILE_PX - 1) / TILE_PX;
    fr_status rt = grow((void **)&b->tiles, &b->cap_tiles, (size_t)tw * (size_t)th, 1, err);
    if (rt != FR_OK)
        return rt;
    if (b->tiles_w != tw || b->tiles_h != th)
        memset(b->tiles, 0, (size_t)tw * (size_t)th);
    b->tiles_w = tw, b->tiles_h = th;

    size_t first_v = b->n_v;
    rop *o = add_op(b, ROP_STROKE_MAX, st->color, sc, err);
    if (!o)
        return FR_ERR_NOMEM;
    size_t op_index = b->n_ops - 1;

    /* Pieces between non-finite points, consecutive duplicates dropped, snapped if asked. */
    fr_status rc = grow((void **)&b->poly, &b->cap_poly, 2 * cmd->n_points + 4, sizeof(double),
                        err);
    if (rc != FR_OK)
        return rc;
    size_t i = 0;
    while (i < cmd->n_points) {
        double *pts = b->poly;
        bool closed;
        size_t n = fr_stroke_next_piece(cmd, &shape, &i, pts, &closed);
        if (n < 2)
            continue;
        if (!st->snap)
            n = simplify(pts, n);
        if (st->snap && !closed)
            fr_stroke_square_ends(pts, n, s.hw); /* crisp ends on pixel edges */
        rc = stroke_piece(&s, pts, n, closed);
        if (rc != FR_OK)
            return rc;
    }
    o = &b->ops[op_index];
    o->count = b->n_v - first_v;
    /* One segment cannot overlap itself; snapped axis-aligned opaque lines of odd width
     * have coverage 0 or 1 only, so overlaps (corners) cannot darken either. */
    bool binary = st->snap && odd && s.all_axis && st->color.a == 255;
    if (o->count == 0 || s.n_segments == 1 || binary) {
        memset(b->tiles, 0, (size_t)tw * (size_t)th);
        if (o->count == 0)
            b->n_ops--;
        else
            o->kind = ROP_STROKE_DIRECT;
        return FR_OK;
    }
    o->first3 = b->n_v;
    rc = emit_tile_runs(b, w, h, err);
    o = &b->ops[op_index];
    o->count3 = b->n_v - o->first3;
    return rc;
}

/* ---- fills ------------------------------------------------------------------------------ */

static bool is_axis_rect(const float *xy, size_t n, double r[4])
{
    if (n != 4)
        return false;
    bool a = xy[1] == xy[3] && xy[2] == xy[4] && xy[5] == xy[7] && xy[6] == xy[0];
    bool c = xy[0] == xy[2] && xy[3] == xy[5] && xy[4] == xy[6] && xy[7] == xy[1];
    if (!a && !c)
        return false;
    r[0] = fmin(fmin(xy[0], xy[2]), xy[4]);
    r[2] = fmax(fmax(xy[0], xy[2]), xy[4]);
    r[1] = fmin(fmin(xy[1], xy[3]), xy[5]);
    r[3] = fmax(fmax(xy[1], xy[3]), xy[5]);
    return true;
}

/* Convex polygons (markers, most shapes of a drawing) are drawn without the stencil: an
 * interior fan inset by half a pixel at full coverage plus a one-pixel ring whose coverage
 * ramps from 1 to 0 across the edge (the box-filter coverage of a straight edge). The pieces
 * do not overlap, so ordinary blending in one draw call is exact, and the operation merges
 * with neighbouring ones. Returns false (nothing added) when the polygon is not convex or is
 * too thin for the inset, so the general path takes it. */
static bool convex_fill(rbuild *b, const double *A, size_t n_in, fr_rgba color, const int sc[4],
                        fr_error *err, fr_status *st)
{
    enum { MAX_CONVEX = 256 };
    double p[2 * MAX_CONVEX];
    size_t n = 0;
    for (size_t i = 0; i < n_in; i++) {
        if (n >= MAX_CONVEX)
            return false;
        if (n && fabs(A[2 * i] - p[2 * n - 2]) < 1e-6 && fabs(A[2 * i + 1] - p[2 * n - 1]) < 1e-6)
            continue;
        p[2 * n] = A[2 * i], p[2 * n + 1] = A[2 * i + 1];
        n++;
    }
    while (n > 1 && fabs(p[0] - p[2 * n - 2]) < 1e-6 && fabs(p[1] - p[2 * n - 1]) < 1e-6)
        n--;
    /* drop collinear vertices, check one turning direction and one turn in total */
    double q[2 * MAX_CONVEX];
    size_t m = 0;
    double turn = 0, sign = 0;
    for (size_t i = 0; i < n; i++) {
        const double *a = p + 2 * ((i + n - 1) % n), *c = p + 2 * i, *d = p + 2 * ((i + 1) % n);
        double e0x = c[0] - a[0], e0y = c[1] - a[1], e1x = d[0] - c[0], e1y = d[1] - c[1];
        double z = e0x * e1y - e0y * e1x, dot = e0x * e1x + e0y * e1y;
        double l = hypot(e0x, e0y) * hypot(e1x, e1y);
        if (fabs(z) <= 1e-9 * l && dot > 0)
            continue;
        if (fabs(z) <= 1e-9 * l)
            return false; /* a spike back along itself */
        if (sign == 0)
            sign = z > 0 ? 1 : -1;
        if ((z > 0 ? 1 : -1) != sign)
            return false;
        turn += atan2(z, dot);
        q[2 * m] = c[0], q[2 * m + 1] = c[1];
        m++;
    }
    if (m < 3 || fabs(fabs(turn) - 2 * M_PI) > 1e-3)
        return false;
    /* outward unit normals of the edges q[i] -> q[i+1] */
    double nx[MAX_CONVEX], ny[MAX_CONVEX], cx = 0, cy = 0;
    for (size_t i = 0; i < m; i++) {
        const double *a = q + 2 * i, *c = q + 2 * ((i + 1) % m);
        double dx = c[0] - a[0], dy = c[1] - a[1], l = hypot(dx, dy);
        nx[i] = sign * dy / l, ny[i] = -sign * dx / l;
        cx += a[0] / (double)m, cy += a[1] / (double)m;
    }
    /* too thin for a half-pixel inset: general path */
    for (size_t i = 0; i < m; i++)
        if ((q[2 * i] - cx) * nx[i] + (q[2 * i + 1] - cy) * ny[i] < 1.0)
            return false;
    double in[2 * MAX_CONVEX], out[2 * MAX_CONVEX];
    for (size_t i = 0; i < m; i++) {
        size_t h = (i + m - 1) % m; /* edges h (into vertex i) and i (out of it) */
        double mx = nx[h] + nx[i], my = ny[h] + ny[i], k = 1 + nx[h] * nx[i] + ny[h] * ny[i];
        if (k < 1e-3)
            return false;
        mx /= k, my /= k; /* at distance 1 from both edge lines */
        double ml = hypot(mx, my);
        if (ml > 4)
            mx *= 4 / ml, my *= 4 / ml;
        in[2 * i] = q[2 * i] - 0.5 * mx, in[2 * i + 1] = q[2 * i + 1] - 0.5 * my;
        out[2 * i] = q[2 * i] + 0.5 * mx, out[2 * i + 1] = q[2 * i + 1] + 0.5 * my;
    }
    rop *o = add_op(b, ROP_RECT, color, sc, err);
    b->mode = FR_MODE_RAMP;
    rvertex *v = o ? add_vertices(b, 3 * (m - 2) + 6 * m, err) : NULL;
    if (!v) {
        *st = FR_ERR_NOMEM;
        return true;
    }
    /* Coverage comes from flat parameters, never from an interpolated varying: llvmpipe
     * interpolates with a multiply-add that is fused only on CPUs with FMA, which moved
     * pixels by one level between machines. p = (point on the edge line, outward unit
     * normal), q.x = coverage offset: cov = q.x - (P - point) . normal, the box-filter
     * coverage of a straight edge at its signed distance. The interior fan has a zero
     * normal and q.x = 1 (full coverage). */
    size_t k = 0;
#define PUT(X, Y, PX, PY, NX, NY, OFS)                                                          \
    (v[k].x = (float)(X), v[k].y = (float)(Y), v[k].p[0] = (float)(PX), v[k].p[1] = (float)(PY), \
     v[k].p[2] = (float)(NX), v[k].p[3] = (float)(NY), v[k].q[0] = (float)(OFS), k++)
    for (size_t i = 1; i + 1 < m; i++) {
        PUT(in[0], in[1], 0, 0, 0, 0, 1);
        PUT(in[2 * i], in[2 * i + 1], 0, 0, 0, 0, 1);
        PUT(in[2 * i + 2], in[2 * i + 3], 0, 0, 0, 0, 1);
    }
    for (size_t i = 0; i < m; i++) {
        size_t j = (i + 1) % m;
        const double ex = q[2 * i], ey = q[2 * i + 1];
        PUT(in[2 * i], in[2 * i + 1], ex, ey, nx[i], ny[i], 0.5);
        PUT(in[2 * j], in[2 * j + 1], ex, ey, nx[i], ny[i], 0.5);
        PUT(out[2 * j], out[2 * j + 1], ex, ey, nx[i], ny[i], 0.5);
        PUT(in[2 * i], in[2 * i + 1], ex, ey, nx[i], ny[i], 0.5);
        PUT(out[2 * j], out[2 * j + 1], ex, ey, nx[i], ny[i], 0.5);
        PUT(out[2 * i], out[2 * i + 1], ex, ey, nx[i], ny[i], 0.5);
    }
#undef PUT
    b->ops[b->n_ops - 1].count = k;
    *st = FR_OK;
    return true;
}

static fr_status build_fill(rbuild *b, const fr_draw_cmd *cmd, int w, int h, fr_error *err)
{
    int sc[4];
    double box[4];
    if (!visible_box(cmd, w, h, sc, box) || cmd->fill.a == 0)
        return FR_OK;
    double lim[4] = {box[0] - 2, box[1] - 2, box[2] + 2, box[3] + 2};
    double r[4];
    if (is_axis_rect(cmd->xy_px, cmd->n_points, r)) {
        for (int i = 0; i < 2; i++) {
            r[i] = fmax(r[i], lim[i]);
            r[i + 2] = fmin(r[i + 2], lim[i + 2]);
        }
        if (!(r[0] < r[2]) || !(r[1] < r[3]))
            return FR_OK;
        rop *o = add_op(b, ROP_RECT, cmd->fill, sc, err);
        if (!o)
            return FR_ERR_NOMEM;
        double c[8] = {r[0] - 1, r[1] - 1, r[2] + 1, r[1] - 1, r[2] + 1, r[3] + 1, r[0] - 1, r[3] + 1};
        const float p[4] = {(float)r[0], (float)r[1], (float)r[2], (float)r[3]};
        const float q[4] = {0, 0, 0, 0};
        b->mode = FR_MODE_RECT;
        fr_status st = quad(b, c, p, q, err);
        if (st != FR_OK)
            return st;
        b->ops[b->n_ops - 1].count = 6;
        return FR_OK;
    }
    /* Clip to the visible box (plus margin) so far-away vertices cannot reach the rasteriser. */
    size_t n = cmd->n_points;
    fr_status st = grow((void **)&b->poly, &b->cap_poly, 2 * n, sizeof(double), err);
    if (st != FR_OK)
        return st;
    for (size_t i = 0; i < 2 * n; i++)
        b->poly[i] = cmd->xy_px[i];
    if (!fr_clip_polygon(lim, &b->poly, &b->cap_poly, &b->poly2, &b->cap_poly2, &n))
        return fr_error_set(err, FR_ERR_NOMEM, "render: out of memory for geometry");
    double *A = b->poly;
    if (n >= 3 && convex_fill(b, A, n, cmd->fill, sc, err, &st))
        return st;
    if (n < 3)
        return FR_OK;
    double bb[4] = {A[0], A[1], A[0], A[1]};
    for (size_t i = 1; i < n; i++) {
        bb[0] = fmin(bb[0], A[2 * i]), bb[1] = fmin(bb[1], A[2 * i + 1]);
        bb[2] = fmax(bb[2], A[2 * i]), bb[3] = fmax(bb[3], A[2 * i + 1]);
    }
    rop *o = add_op(b, ROP_POLYGON, cmd->fill, sc, err);
    if (!o)
        return FR_ERR_NOMEM;
    b->has_polygon = true;
    size_t op_index = b->n_ops - 1;
    b->mode = FR_MODE_SOLID;
    rvertex *v = add_vertices(b, 3 * (n - 2), err);
    if (!v)
        return FR_ERR_NOMEM;
    for (size_t i = 1; i + 1 < n; i++) {
        rvertex *t = v + 3 * (i - 1);
        t[0].x = (float)A[0], t[0].y = (float)A[1];
        t[1].x = (float)A[2 * i], t[1].y = (float)A[2 * i + 1];
        t[2].x = (float)A[2 * i + 2], t[2].y = (float)A[2 * i + 3];
    }
    b->ops[op_index].count = 3 * (n - 2);
    b->ops[op_index].first2 = b->n_v;
    b->mode = FR_MODE_FRINGE;
    for (size_t i = 0; i < n; i++) {
        double ax = A[2 * i], ay = A[2 * i + 1];
        double cx = A[2 * ((i + 1) % n)], cy = A[2 * ((i + 1) % n) + 1];
        double dx = cx - ax, dy = cy - ay, l = hypot(dx, dy);
        if (!(l > 0))
            continue;
        double ux = dx / l, uy = dy / l, nx = -uy, ny = ux, e = 1.0;
        double c[8] = {ax - ux * e + nx * e, ay - uy * e + ny * e, cx + ux * e + nx * e,
                       cy + uy * e + ny * e, cx + ux * e - nx * e, cy + uy * e - ny * e,
                       ax - ux * e - nx * e, ay - uy * e - ny * e};
        const float p[4] = {(float)ax, (float)ay, (float)cx, (float)cy};
        const float q[4] = {0, 0, 0, 0};
        st = quad(b, c, p, q, err);
        if (st != FR_OK)
            return st;
    }
    b->ops[op_index].count2 = b->n_v - b->ops[op_index].first2;
    b->ops[op_index].first3 = b->n_v;
    b->mode = FR_MODE_SOLID;
    double c[8] = {bb[0] - 1, bb[1] - 1, bb[2] + 1, bb[1] - 1, bb[2] + 1, bb[3] + 1, bb[0] - 1, bb[3] + 1};
    const float z[4] = {0, 0, 0, 0};
    st = quad(b, c, z, z, err);
    if (st != FR_OK)
        return st;
    b->ops[op_index].count3 = 6;
    return FR_OK;
}

/* ---- text ------------------------------------------------------------------------------- */

static fr_status build_text(rbuild *b, const fr_draw_cmd *cmd, int w, int h,
                            const fr_fontset *fs, fr_atlas *atlas, fr_error *err)
{
    int sc[4];
    double box[4];
    const fr_text_style *ts = &cmd->text_style;
    if (!visible_box(cmd, w, h, sc, box) || ts->color.a == 0)
        return FR_OK;
    size_t len = strlen(cmd->text);
    fr_status st = grow((void **)&b->glyphs, &b->cap_glyphs, len + 1, sizeof *b->glyphs, err);
    if (st != FR_OK)
        return st;
    size_t n;
    fr_text_metrics m;
    st = fr_text_shape(fs, ts->font, ts->size_px, cmd->text, b->glyphs, &n, &m, err);
    if (st != FR_OK)
        return st;
    bool rot = ts->rotation_deg == 90;
    long gx, gy;
    if (!fr_text_origin(ts, &m, cmd->xy_px[0], cmd->xy_px[1], &gx, &gy))
        return FR_OK;
    rop *o = add_op(b, ROP_TEXT, ts->color, sc, err);
    if (!o)
        return FR_ERR_NOMEM;
    size_t op_index = b->n_ops - 1, first = b->n_v;
    for (size_t i = 0; i < n; i++) {
        b->mode = FR_MODE_TEXT;
        fr_atlas_glyph g;
        st = fr_atlas_get(atlas, fs, ts->font, ts->size_px, b->glyphs[i].glyph_index, &g, err);
        if (st != FR_OK)
            return st;
        if (g.w == 0 || g.h == 0)
            continue;
        /* unrotated rectangle of the bitmap relative to the origin: x right, y down */
        double l = b->glyphs[i].x_px + g.left, t = -g.top, rr = l + g.w, bo = t + g.h;
        double u0 = g.x, v0 = g.y, u1 = g.x + g.w, v1 = g.y + g.h;
        double c[8];
        float uv[4][2] = {{(float)u0, (float)v0}, {(float)u1, (float)v0}, {(float)u1, (float)v1},
                          {(float)u0, (float)v1}};
        if (!rot) {
            double cc[8] = {gx + l, gy + t, gx + rr, gy + t, gx + rr, gy + bo, gx + l, gy + bo};
            memcpy(c, cc, sizeof c);
        } else { /* (dx, dy) -> (dy, -dx) */
            double cc[8] = {gx + t, gy - l, gx + t, gy - rr, gx + bo, gy - rr, gx + bo, gy - l};
            memcpy(c, cc, sizeof c);
        }
        static const int order[6] = {0, 1, 2, 0, 2, 3};
        rvertex *v = add_vertices(b, 6, err);
        if (!v)
            return FR_ERR_NOMEM;
        for (int k = 0; k < 6; k++) {
            v[k].x = (float)c[2 * order[k]];
            v[k].y = (float)c[2 * order[k] + 1];
            v[k].p[0] = uv[order[k]][0];
            v[k].p[1] = uv[order[k]][1];
        }
    }
    b->ops[op_index].count = b->n_v - first;
    if (b->ops[op_index].count == 0)
        b->n_ops--;
    return FR_OK;
}

void rbuild_merge(rbuild *b)
{
    size_t m = 0;
    for (size_t i = 0; i < b->n_ops; i++) {
        rop *o = &b->ops[i];
        if (m > 0) {
            rop *p = &b->ops[m - 1];
            /* one program and "over" blending: one draw call */
            bool simple = o->kind == p->kind &&
                          (o->kind == ROP_STROKE_DIRECT || o->kind == ROP_RECT ||
                           o->kind == ROP_TEXT);
            if (simple && p->first + p->count == o->first &&
                p->sx == o->sx && p->sy == o->sy && p->sw == o->sw && p->sh == o->sh) {
                p->count += o->count;
                continue;
            }
        }
        b->ops[m++] = *o;
    }
    b->n_ops = m;
}

fr_status rbuild_command(rbuild *b, const fr_draw_cmd *cmd, int width_px, int height_px,
                         const fr_fontset *fs, fr_atlas *atlas, fr_error *err)
{
    switch (cmd->kind) {
    case FR_DRAW_STROKE: return build_stroke(b, cmd, width_px, height_px, err);
    case FR_DRAW_FILL: return build_fill(b, cmd, width_px, height_px, err);
    case FR_DRAW_TEXT: return build_text(b, cmd, width_px, height_px, fs, atlas, err);
    }
    return fr_error_set(err, FR_ERR_INPUT, "render: unknown draw command %d", (int)cmd->kind);
}
