/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Drawing primitives shared by the chart's item files (paint.c, private to the chart area):
 * below series.c, shapes.c, labels.c, legend.c and place.c, calling none of them. */
#ifndef FLATRIDE_CHART_PAINT_H
#define FLATRIDE_CHART_PAINT_H

#include "layout.h"

bool scratch_fit(scratch *s, size_t n); /* false (and failed set) when out of memory */
void scratch_free(scratch *s);

/* The plot rect grown by m px: geometry is cut there, the display list clips exactly. */
clip_rect plot_grown(const fr_rect_px *r, double m);
/* A stroke of at least two points. */
void emit_stroke(emit_ctx *ctx, const fbuf *b, const fr_stroke_style *st);
/* The y axis an item is plotted against. */
const axis_layout *item_yaxis(const panel_layout *pl, const chart_item *it);
/* A size given at scale 1 (0 = use dflt, already scaled) in image pixels. */
float scaled_px(const emit_ctx *ctx, float v_px, float dflt);
/* A band's extent along its axis in pixels, limited to lim0..lim1; false when empty. */
bool band_span_px(const axis_layout *a, double v0, double v1, double lim0, double lim1,
                  double *p0, double *p1);

/* Markers in pixel space (also used for legend swatches). */
void draw_marker(emit_ctx *ctx, fr_marker m, double x, double y, float size_px, fr_rgba color);
/* The stroke style for a series line style. */
fr_stroke_style line_stroke(fr_line_style line, float width_px, fr_rgba color);
/* A line from (x0, y0) to an arrow tip at (x1, y1), pixels (heads at both ends when
 * head_at_start). */
void arrow_emit(emit_ctx *ctx, panel_layout *pl, double x0, double y0, double x1, double y1,
                float w, fr_rgba color, bool head_at_start);

/* The box of text drawn at (x, y) with an anchor (unrotated). */
void text_box_px(const fr_text_metrics *m, double x, double y, int anchor, double *bx0,
                 double *by0, double *bx1, double *by1);
/* Text in the plot, also recorded as an obstacle. */
void label_text(emit_ctx *ctx, panel_layout *pl, const char *s, double x, double y, float size,
                fr_font_style font, int anchor, fr_rgba color);
/* Record a data polyline for label and legend placement. */
void obstacle_add(emit_ctx *ctx, panel_layout *pl, const fbuf *poly);

#endif
