/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/drawgeom.h - the plane geometry every user of the display list shares: clipping
 * segments and polygons to a rectangle, and cutting a stroke command into the pieces that
 * are drawn. The chart layer clips its data with it before filling the display list; the
 * PNG renderer and the vector writer clip and cut strokes with it, so the three agree.
 *
 * Rectangles are double lim[4] = {x0, y0, x1, y1} (x0 <= x1, y0 <= y1), points double[2].
 * Nothing here allocates except fr_clip_polygon, which grows the caller's buffers.
 */
#ifndef FLATRIDE_DRAWGEOM_H
#define FLATRIDE_DRAWGEOM_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/draw.h"

/* Liang-Barsky: the part c0..c1 of segment a-b inside lim; false when none is. t0 <= t1 is
 * its parameter range; t0 == 0 means c0 == a exactly and t1 == 1 means c1 == b. A point on
 * a side of lim lies exactly on it, and its other coordinate is computed from the nearer end
 * of a-b, so that far-away coordinates do not cancel (a horizontal line from -1e30 to 1e30
 * keeps its exact y). */
bool fr_clip_segment(const double lim[4], const double a[2], const double b[2], double c0[2],
                     double c1[2], double *t0, double *t1);

/* One Sutherland-Hodgman pass of the polygon in (n points, x y pairs) against one side:
 * side 0: x >= v, 1: y >= v, 2: x <= v, 3: y <= v. out must hold 2 * n points; returns the
 * number written. Keeps the winding (so even-odd parity) inside. */
size_t fr_clip_polygon_side(const double *in, size_t n, double *out, int side, double v);

/* The polygon in *buf (*n points, x y pairs, all finite) clipped to lim in place, sides in
 * the order 0, 1, 2, 3. *buf and *spare are caller-owned growable buffers (malloc'ed or
 * NULL; capacities in doubles, *cap_buf >= 2 * *n), which may be swapped and grown; the
 * result is in *buf, *n points (0 when nothing is inside; fewer than 3 is no area). Returns
 * false when an allocation failed (*n is then 0; both buffers stay valid for free()). */
bool fr_clip_polygon(const double lim[4], double **buf, size_t *cap_buf, double **spare,
                     size_t *cap_spare, size_t *n);

/* The visible box of a command on a width x height canvas: the canvas, intersected with the
 * command's clip rectangle, widened to whole pixels (the PNG renderer's scissor box).
 * false when nothing of it is visible. */
bool fr_draw_visible_box(const fr_draw_cmd *cmd, int width_px, int height_px, double box[4]);

/* ---- strokes: how a stroke command is drawn, the same in every backend ---------------- */

typedef struct fr_stroke_shape {
    double width_px;             /* drawn width: snapped strokes round to whole pixels, >= 1 */
    bool odd;                    /* snapped width is odd: points go on pixel centres */
    int n_dash;                  /* 0 = solid (also for a pattern shorter than 1 px) */
    double dash_px[FR_DASH_MAX]; /* on, off, ... lengths (>= 0) */
    double period_px;            /* sum of dash_px */
    bool invisible;              /* transparent, or a pattern whose first dash is empty */
} fr_stroke_shape;

/* The drawing rules for st (width snapping, dash pattern). */
fr_stroke_shape fr_stroke_shape_of(const fr_stroke_style *st);

/* A snapped coordinate: odd widths on pixel centres, even widths on pixel edges. */
double fr_snap_coord(double c, bool odd);

/* The next piece of a stroke command from point *i on: the run of finite points up to the
 * next non-finite one (which is skipped), snapped when the stroke snaps, consecutive repeats
 * dropped. pts must hold 2 * cmd->n_points doubles. *closed is set when the stroke is closed,
 * every point of the command is finite and the piece has 3 or more points (a repeated first
 * point at the end is then dropped). Returns the number of points (a piece of fewer than 2
 * draws nothing); call while *i < cmd->n_points. */
size_t fr_stroke_next_piece(const fr_draw_cmd *cmd, const fr_stroke_shape *shape, size_t *i,
                            double *pts, bool *closed);

/* Square caps for a snapped open piece: its two ends pushed out by half_width_px along the
 * end segments, so the ends fall on pixel edges. */
void fr_stroke_square_ends(double *pts, size_t n, double half_width_px);

#endif
