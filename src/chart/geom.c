/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "geom.h"

#include <math.h>
#include <stdlib.h>

void fbuf_clear(fbuf *b)
{
    b->n = 0;
}

void fbuf_free(fbuf *b)
{
    free(b->v);
    b->v = NULL;
    b->n = b->cap = 0;
}

void fbuf_push(fbuf *b, double x, double y)
{
    if (b->failed)
        return;
    if (b->n == b->cap) {
        size_t cap = b->cap ? b->cap * 2 : 64;
        if (cap > ((size_t)-1) / (2 * sizeof(float))) {
            b->failed = true;
            return;
        }
        float *v = realloc(b->v, cap * 2 * sizeof(float));
        if (!v) {
            b->failed = true;
            return;
        }
        b->v = v;
        b->cap = cap;
    }
    b->v[2 * b->n] = (float)x;
    b->v[2 * b->n + 1] = (float)y;
    b->n++;
}

void fbuf_break(fbuf *b)
{
    if (b->n == 0 || isnan(b->v[2 * b->n - 2]))
        return;
    fbuf_push(b, NAN, NAN);
}

bool clip_segment(const clip_rect *r, double *x0, double *y0, double *x1, double *y1, double *t0,
                  double *t1)
{
    double dx = *x1 - *x0, dy = *y1 - *y0;
    double p[4] = {-dx, dx, -dy, dy};
    double q[4] = {*x0 - r->x0, r->x1 - *x0, *y0 - r->y0, r->y1 - *y0};
    double a = 0, b = 1;
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return false;
            continue;
        }
        double t = q[i] / p[i];
        if (p[i] < 0) {
            if (t > b)
                return false;
            if (t > a)
                a = t;
        } else {
            if (t < a)
                return false;
            if (t < b)
                b = t;
        }
    }
    if (!(a <= b))
        return false;
    double ox = *x0, oy = *y0;
    if (b < 1) {
        *x1 = ox + b * dx;
        *y1 = oy + b * dy;
    }
    if (a > 0) {
        *x0 = ox + a * dx;
        *y0 = oy + a * dy;
    }
    *t0 = a;
    *t1 = b;
    return true;
}

void clip_polyline(const clip_rect *r, const double *x, const double *y, size_t n, fbuf *out)
{
    bool open = false; /* the last pushed point is the unclipped end of the previous segment */
    for (size_t i = 1; i < n; i++) {
        double ax = x[i - 1], ay = y[i - 1], bx = x[i], by = y[i];
        double t0, t1;
        if (!isfinite(ax) || !isfinite(ay) || !isfinite(bx) || !isfinite(by) ||
            !clip_segment(r, &ax, &ay, &bx, &by, &t0, &t1)) {
            if (open)
                fbuf_break(out);
            open = false;
            continue;
        }
        if (!open || t0 > 0) {
            fbuf_break(out);
            fbuf_push(out, ax, ay);
        }
        fbuf_push(out, bx, by);
        open = t1 >= 1;
        if (!open)
            fbuf_break(out);
    }
}

/* One Sutherland-Hodgman pass against the half-plane side(p) >= 0 of an axis-parallel edge. */
typedef struct dpoly {
    double *x, *y;
    size_t n, cap;
    bool failed;
} dpoly;

static void dpoly_push(dpoly *p, double x, double y)
{
    if (p->failed)
        return;
    if (p->n == p->cap) {
        size_t cap = p->cap ? p->cap * 2 : 64;
        double *nx = realloc(p->x, cap * sizeof *nx);
        if (!nx) {
            p->failed = true;
            return;
        }
        p->x = nx;
        double *ny = realloc(p->y, cap * sizeof *ny);
        if (!ny) {
            p->failed = true;
            return;
        }
        p->y = ny;
        p->cap = cap;
    }
    p->x[p->n] = x;
    p->y[p->n] = y;
    p->n++;
}

/* edge: 0 = x >= v, 1 = x <= v, 2 = y >= v, 3 = y <= v */
static bool inside(int edge, double v, double x, double y)
{
    switch (edge) {
    case 0: return x >= v;
    case 1: return x <= v;
    case 2: return y >= v;
    default: return y <= v;
    }
}

static void intersect(int edge, double v, double ax, double ay, double bx, double by, double *ox,
                      double *oy)
{
    if (edge < 2) {
        double t = (v - ax) / (bx - ax);
        *ox = v;
        *oy = ay + t * (by - ay);
    } else {
        double t = (v - ay) / (by - ay);
        *ox = ax + t * (bx - ax);
        *oy = v;
    }
}

static void clip_pass(int edge, double v, const dpoly *in, dpoly *out)
{
    out->n = 0;
    for (size_t i = 0; i < in->n; i++) {
        size_t j = (i + 1) % in->n;
        double ax = in->x[i], ay = in->y[i], bx = in->x[j], by = in->y[j];
        bool ia = inside(edge, v, ax, ay), ib = inside(edge, v, bx, by);
        if (ia)
            dpoly_push(out, ax, ay);
        if (ia != ib) {
            double ox, oy;
            intersect(edge, v, ax, ay, bx, by, &ox, &oy);
            dpoly_push(out, ox, oy);
        }
    }
}

void clip_polygon(const clip_rect *r, const double *x, const double *y, size_t n, fbuf *out)
{
    fbuf_clear(out);
    dpoly a = {0}, b = {0};
    for (size_t i = 0; i < n; i++)
        dpoly_push(&a, x[i], y[i]);
    const int edges[4] = {0, 1, 2, 3};
    const double vals[4] = {r->x0, r->x1, r->y0, r->y1};
    dpoly *in = &a, *res = &b;
    for (int e = 0; e < 4 && in->n > 0; e++) {
        clip_pass(edges[e], vals[e], in, res);
        dpoly *t = in;
        in = res;
        res = t;
    }
    if (a.failed || b.failed)
        out->failed = true;
    else if (in->n >= 3)
        for (size_t i = 0; i < in->n; i++)
            fbuf_push(out, in->x[i], in->y[i]);
    free(a.x);
    free(a.y);
    free(b.x);
    free(b.y);
}

double covered_length(const clip_rect *r, const float *xy, size_t n)
{
    double total = 0;
    for (size_t i = 1; i < n; i++) {
        double ax = xy[2 * i - 2], ay = xy[2 * i - 1], bx = xy[2 * i], by = xy[2 * i + 1];
        double t0, t1;
        if (isnan(ax) || isnan(bx))
            continue;
        if (clip_segment(r, &ax, &ay, &bx, &by, &t0, &t1))
            total += hypot(bx - ax, by - ay);
    }
    return total;
}
