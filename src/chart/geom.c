/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "geom.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "flatride/drawgeom.h"
#include "flatride/grow.h"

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
    /* b->cap counts points, two floats each */
    if (fr_grow((void **)&b->v, &b->cap, b->n + 1, 2 * sizeof *b->v, 64) != FR_OK) {
        b->failed = true;
        return;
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
    const double lim[4] = {r->x0, r->y0, r->x1, r->y1};
    const double a[2] = {*x0, *y0}, b[2] = {*x1, *y1};
    double c0[2], c1[2];
    if (!fr_clip_segment(lim, a, b, c0, c1, t0, t1))
        return false;
    *x0 = c0[0], *y0 = c0[1], *x1 = c1[0], *y1 = c1[1];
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

void clip_polygon(const clip_rect *r, const double *x, const double *y, size_t n, fbuf *out)
{
    fbuf_clear(out);
    if (n > SIZE_MAX / (2 * sizeof(double))) {
        out->failed = true;
        return;
    }
    size_t cap = 2 * n, cap_spare = 0;
    double *buf = malloc((cap ? cap : 1) * sizeof *buf), *spare = NULL;
    if (!buf) {
        out->failed = true;
        return;
    }
    for (size_t i = 0; i < n; i++)
        buf[2 * i] = x[i], buf[2 * i + 1] = y[i];
    const double lim[4] = {r->x0, r->y0, r->x1, r->y1};
    size_t m = n;
    if (!fr_clip_polygon(lim, &buf, &cap, &spare, &cap_spare, &m))
        out->failed = true;
    else if (m >= 3)
        for (size_t i = 0; i < m; i++)
            fbuf_push(out, buf[2 * i], buf[2 * i + 1]);
    free(buf);
    free(spare);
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
