/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/drawgeom.h"
#include "flatride/grow.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

/* Point where the line a-b meets the boundary `axis = v` (axis 0: x, 1: y) at parameter t,
 * computed from the nearer end point so that far-away coordinates do not cancel. */
static void on_boundary(const double a[2], const double b[2], int axis, double v, double t,
                        double out[2])
{
    const double *base = t < 0.5 ? a : b;
    int o = 1 - axis;
    double d_axis = b[axis] - a[axis], d_other = b[o] - a[o];
    out[axis] = v;
    out[o] = base[o] + (v - base[axis]) * (d_other / d_axis);
}

bool fr_clip_segment(const double lim[4], const double a[2], const double b[2], double c0[2],
                     double c1[2], double *t0, double *t1)
{
    double dx = b[0] - a[0], dy = b[1] - a[1];
    double p[4] = {-dx, dx, -dy, dy};
    double q[4] = {a[0] - lim[0], lim[2] - a[0], a[1] - lim[1], lim[3] - a[1]};
    double lo = 0, hi = 1;
    int lo_edge = -1, hi_edge = -1;
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return false;
        } else {
            double r = q[i] / p[i];
            if (p[i] < 0) {
                if (r > hi)
                    return false;
                if (r > lo)
                    lo = r, lo_edge = i;
            } else {
                if (r < lo)
                    return false;
                if (r < hi)
                    hi = r, hi_edge = i;
            }
        }
    }
    if (lo > hi)
        return false;
    const double bound[4] = {lim[0], lim[2], lim[1], lim[3]};
    if (lo_edge < 0)
        c0[0] = a[0], c0[1] = a[1];
    else
        on_boundary(a, b, lo_edge / 2, bound[lo_edge], lo, c0);
    if (hi_edge < 0)
        c1[0] = b[0], c1[1] = b[1];
    else
        on_boundary(a, b, hi_edge / 2, bound[hi_edge], hi, c1);
    *t0 = lo_edge < 0 ? 0 : lo;
    *t1 = hi_edge < 0 ? 1 : hi;
    return true;
}

size_t fr_clip_polygon_side(const double *in, size_t n, double *out, int side, double v)
{
    size_t m = 0;
    int axis = side & 1; /* 0: x, 1: y */
    bool keep_less = side >= 2;
    for (size_t i = 0; i < n; i++) {
        const double *a = in + 2 * i, *c = in + 2 * ((i + 1) % n);
        double da = a[axis] - v, dc = c[axis] - v;
        bool ina = keep_less ? da <= 0 : da >= 0, inc = keep_less ? dc <= 0 : dc >= 0;
        if (ina) {
            out[2 * m] = a[0], out[2 * m + 1] = a[1];
            m++;
        }
        if (ina != inc) {
            on_boundary(a, c, axis, v, da / (da - dc), out + 2 * m);
            m++;
        }
    }
    return m;
}

/* Room for `points` points in *buf (capacity in doubles); false on overflow or no memory. */
static bool reserve(double **buf, size_t *cap, size_t points)
{
    if (points > SIZE_MAX / 2 / sizeof(double))
        return false;
    return fr_grow((void **)buf, cap, 2 * points, sizeof **buf, 128) == FR_OK;
}

bool fr_clip_polygon(const double lim[4], double **buf, size_t *cap_buf, double **spare,
                     size_t *cap_spare, size_t *n)
{
    size_t m = *n;
    for (int side = 0; side < 4 && m; side++) {
        /* each pass at most doubles the count (a vertex and a crossing per edge) */
        if (m > SIZE_MAX / 4 || !reserve(spare, cap_spare, 2 * m)) {
            *n = 0;
            return false;
        }
        m = fr_clip_polygon_side(*buf, m, *spare, side, lim[side]);
        double *t = *buf;
        size_t tc = *cap_buf;
        *buf = *spare, *cap_buf = *cap_spare;
        *spare = t, *cap_spare = tc;
    }
    *n = m;
    return true;
}

bool fr_draw_visible_box(const fr_draw_cmd *cmd, int width_px, int height_px, double box[4])
{
    double x0 = 0, y0 = 0, x1 = width_px, y1 = height_px;
    if (cmd->clipped) {
        if (!(cmd->clip.x0 < cmd->clip.x1) || !(cmd->clip.y0 < cmd->clip.y1))
            return false;
        x0 = fmax(x0, cmd->clip.x0), y0 = fmax(y0, cmd->clip.y0);
        x1 = fmin(x1, cmd->clip.x1), y1 = fmin(y1, cmd->clip.y1);
    }
    x0 = floor(x0), y0 = floor(y0), x1 = ceil(x1), y1 = ceil(y1);
    if (!(x0 < x1) || !(y0 < y1))
        return false;
    box[0] = x0, box[1] = y0, box[2] = x1, box[3] = y1;
    return true;
}

fr_stroke_shape fr_stroke_shape_of(const fr_stroke_style *st)
{
    fr_stroke_shape s = {.width_px = st->width_px, .odd = true, .n_dash = st->n_dash};
    if (st->snap) {
        s.width_px = fmax(1.0, floor(s.width_px + 0.5));
        s.odd = ((long)s.width_px & 1) == 1;
    }
    for (int i = 0; i < s.n_dash; i++) {
        s.dash_px[i] = fmax(0.0, (double)st->dash_px[i]);
        s.period_px += s.dash_px[i];
    }
    if (s.n_dash && !(s.period_px >= 1.0))
        s.n_dash = 0; /* a sub-pixel pattern is drawn solid */
    s.invisible = st->color.a == 0 || (s.n_dash && s.dash_px[0] <= 0);
    return s;
}

double fr_snap_coord(double c, bool odd)
{
    return odd ? floor(c) + 0.5 : floor(c + 0.5);
}

/* Asked only of closed pieces: a closed stroke with a break is drawn open. */
static bool all_finite(const float *v, size_t n)
{
    for (size_t k = 0; k < n; k++)
        if (!isfinite(v[k]))
            return false;
    return true;
}

size_t fr_stroke_next_piece(const fr_draw_cmd *cmd, const fr_stroke_shape *shape, size_t *i,
                            double *pts, bool *closed)
{
    const fr_stroke_style *st = &cmd->stroke;
    size_t n = 0;
    for (; *i < cmd->n_points; (*i)++) {
        double x = cmd->xy_px[2 * *i], y = cmd->xy_px[2 * *i + 1];
        if (!isfinite(x) || !isfinite(y)) {
            (*i)++;
            break;
        }
        if (st->snap)
            x = fr_snap_coord(x, shape->odd), y = fr_snap_coord(y, shape->odd);
        if (n && pts[2 * n - 2] == x && pts[2 * n - 1] == y)
            continue;
        pts[2 * n] = x, pts[2 * n + 1] = y;
        n++;
    }
    *closed = st->closed && n >= 3 && all_finite(cmd->xy_px, 2 * cmd->n_points);
    if (*closed && pts[0] == pts[2 * n - 2] && pts[1] == pts[2 * n - 1])
        n--;
    return n;
}

void fr_stroke_square_ends(double *pts, size_t n, double half_width_px)
{
    double dx = pts[2] - pts[0], dy = pts[3] - pts[1], l = hypot(dx, dy);
    pts[0] -= dx / l * half_width_px, pts[1] -= dy / l * half_width_px;
    dx = pts[2 * n - 2] - pts[2 * n - 4], dy = pts[2 * n - 1] - pts[2 * n - 3];
    l = hypot(dx, dy);
    pts[2 * n - 2] += dx / l * half_width_px, pts[2 * n - 1] += dy / l * half_width_px;
}
