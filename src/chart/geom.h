/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pixel geometry for the chart layer: growable point buffers and clipping in double
 * precision, so that huge or far-away values never reach the float display list. */
#ifndef FLATRIDE_CHART_GEOM_H
#define FLATRIDE_CHART_GEOM_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/draw.h"

/* Float (x, y) pairs as the display list takes them; a NaN pair breaks a polyline. */
typedef struct fbuf {
    float *v;
    size_t n;     /* points */
    size_t cap;   /* points */
    bool failed;  /* an allocation failed; contents are incomplete */
} fbuf;

void fbuf_clear(fbuf *b);
void fbuf_free(fbuf *b);
void fbuf_push(fbuf *b, double x, double y);
void fbuf_break(fbuf *b);    /* a NaN pair, unless the buffer is empty or already broken */

typedef struct clip_rect {
    double x0, y0, x1, y1;
} clip_rect;

/* Clipping through flatride/drawgeom.h, the one clipper of the display list's users.
 * Liang-Barsky: clip segment (x0,y0)-(x1,y1) to r; false when nothing is inside. On return
 * t0 <= t1 are the parameters of the visible part. */
bool clip_segment(const clip_rect *r, double *x0, double *y0, double *x1, double *y1, double *t0,
                  double *t1);

/* Append the polyline (x[i], y[i]) in pixels, NaN = break, clipped to r, to out, with NaN
 * breaks between visible pieces. */
void clip_polyline(const clip_rect *r, const double *x, const double *y, size_t n, fbuf *out);

/* Sutherland-Hodgman (sides x0, y0, x1, y1 in turn): the polygon (x[i], y[i]) (all finite)
 * clipped to r, replacing out's contents. A polygon entirely outside leaves out empty. */
void clip_polygon(const clip_rect *r, const double *x, const double *y, size_t n, fbuf *out);

/* Length of the segments of a (NaN-broken) polyline that lies inside r. */
double covered_length(const clip_rect *r, const float *xy, size_t n);

#endif
