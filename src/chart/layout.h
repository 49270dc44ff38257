/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Layout state shared by the files that emit a chart (private to the chart area). */
#ifndef FLATRIDE_CHART_LAYOUT_H
#define FLATRIDE_CHART_LAYOUT_H

#include <stdbool.h>

#include "chart_internal.h"
#include "flatride/text.h"
#include "geom.h"
#include "theme.h"
#include "ticks.h"

/* One axis once laid out: range, ticks, and how it maps to pixels. */
typedef struct axis_layout {
    const fr_axis_spec *spec;
    bool used;             /* y2: some item is on it */
    bool log;
    double lo, hi;         /* data range shown */
    double step;           /* linear major step */
    chart_ticks ticks;
    bool show_tick_labels; /* false for the upper panels of a shared-x group, hidden axes */
    bool show_label;
    float tick_label_extent_px; /* widest y tick label, or x tick label height */
    double p0, p1;         /* pixel position of lo and hi */
} axis_layout;

typedef struct data_extent {
    double lo, hi;         /* NaN when nothing contributed */
} data_extent;

/* A title set in one or two lines, shrunk when needed to fit a width. */
typedef struct title_fit {
    float size_px;
    int lines;             /* 0 (no title), 1 or 2 */
    size_t split;          /* two lines: byte offset of the space that breaks them */
    float line_h_px;       /* ascent + descent at size_px */
} title_fit;

typedef struct panel_layout {
    const fr_panel *panel;
    axis_layout x, y, y2;
    data_extent ex, ey, ey2;
    fr_rect_px plot;       /* the plot area */
    title_fit title;       /* the panel title as laid out */
    float top_extra_px;    /* above the plot area: title, or half a tick label */
    float bottom_extra_px; /* below: x tick labels and label */
    bool group_bottom;     /* lowest panel of its shared-x group */
    int group_first;       /* index of the first panel of its shared-x group */
    fbuf *obstacles;       /* clipped pixel polylines of data, for legend placement */
    size_t n_obstacles, cap_obstacles;
} panel_layout;

typedef struct emit_ctx {
    const fr_chart *chart;
    const fr_fontset *fonts;
    fr_drawlist *dl;
    chart_theme th;
    panel_layout *panels;
    size_t n_panels;
    fr_error *err;
    fr_status status;      /* first failure (also in err) */
} emit_ctx;

/* Heights of the text lines the vertical layout reserves room for. */
typedef struct vsizes {
    float tick_h, label_h;
} vsizes;

/* ---- context.c ---- */

/* Measure text; on failure record it in ctx and return zero metrics. */
fr_text_metrics ctx_measure(emit_ctx *ctx, fr_font_style font, float size_px, const char *text);
fr_status ctx_fail(emit_ctx *ctx, fr_status st, const char *fmt, ...) FR_PRINTF(3, 4);
/* Width of the first len bytes of text. */
float text_width_n(emit_ctx *ctx, fr_font_style font, float size_px, const char *text,
                   size_t len);
/* size_px, reduced (to at most 0.6 of it) when the text is wider than max_w_px. */
float text_fit_size(emit_ctx *ctx, fr_font_style font, float size_px, const char *text,
                    double max_w_px);
/* A TEXT command. */
void emit_text(emit_ctx *ctx, const char *s, double x, double y, float size,
               fr_font_style font, int anchor, int rot, fr_rgba color);

/* ---- titles.c ---- */

title_fit title_fit_text(emit_ctx *ctx, fr_font_style font, float size_px, const char *text,
                         double max_w_px);
float title_fit_height(const title_fit *f);
float title_fit_width(emit_ctx *ctx, const char *text, const title_fit *f);
/* Centred on cx; y is the top (top = true) or the bottom of the block of lines. */
void title_emit(emit_ctx *ctx, const char *text, const title_fit *f, double cx, double y,
                bool top);

/* ---- extent.c ---- */

void extent_add(data_extent *e, double v); /* ignores non-finite values */
/* The panel's x, y and y2 data extents over its drawable items (marks y2 used); an error
 * when every item was skipped or a range overflows. */
void panel_extents(emit_ctx *ctx, panel_layout *pl);

/* ---- axes_draw.c ---- */

void grid_emit(emit_ctx *ctx, panel_layout *pl, fbuf *tmp);
/* side: 0 = bottom (x), 1 = left (y), 2 = right (y2) */
void axis_emit(emit_ctx *ctx, panel_layout *pl, const axis_layout *ax, int side,
               const vsizes *vs, fbuf *tmp);

/* Data value -> pixel (double; NaN for values the axis cannot show). Results are limited to
 * +-1e12 px so that later arithmetic stays finite; clipping removes them. */
double axis_to_px(const axis_layout *a, double v);

/* Choose range and ticks of an axis spanning pixels p0..p1 (set by the caller) whose labels
 * are laid out along it (x: horizontal labels side by side; y: stacked vertically), so that
 * labels never overlap. ext is the data extent (auto ranges); explicit ranges come from the
 * spec. keep_range: use a->lo, a->hi as they are (drawing mode). */
void axis_choose(emit_ctx *ctx, axis_layout *a, data_extent ext, bool vertical, bool keep_range);

/* series.c: draw the items of a panel. layer 0: bands under the grid lines' overlay
 * (hband, vband, band); layer 1: lines, markers, shapes, reference lines; layer 2: text
 * annotations and labels. */
void series_emit(emit_ctx *ctx, panel_layout *pl, int layer);

/* ---- shared by series.c, shapes.c, labels.c ---- */

/* Two double arrays that grow (pixel coordinates before clipping). */
typedef struct scratch {
    double *x, *y;
    size_t cap;
    bool failed;
} scratch;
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

/* shapes.c: polygons, circles, arcs (layer 1); dimension lines; arrows in pixels. */
void shape_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, scratch *s, fbuf *out);
void dimension_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it);
void arrow_emit(emit_ctx *ctx, panel_layout *pl, double x0, double y0, double x1, double y1,
                float w, fr_rgba color, bool head_at_start);

/* labels.c: the box of text drawn at (x, y) with an anchor (unrotated); text in the plot,
 * recorded as a legend obstacle; annotations; labels of reference lines, bands, points
 * (legend: the box of a legend in a named corner, or NULL). */
void text_box_px(const fr_text_metrics *m, double x, double y, int anchor, double *bx0,
                 double *by0, double *bx1, double *by1);
void label_text(emit_ctx *ctx, panel_layout *pl, const char *s, double x, double y, float size,
                fr_font_style font, int anchor, fr_rgba color);
void annotation_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it);
void labels_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, const fr_rect_px *legend);

/* Markers in pixel space (also used for legend swatches). */
void draw_marker(emit_ctx *ctx, fr_marker m, double x, double y, float size_px, fr_rgba color);

/* The stroke style for a series line style. */
fr_stroke_style line_stroke(fr_line_style line, float width_px, fr_rgba color);

/* legend.c: the panel's legend, placed and drawn (after the data). */
void legend_emit(emit_ctx *ctx, panel_layout *pl);

/* The legend's box when it sits in a named corner (known before the data are drawn, so that
 * labels can keep clear of it); false for automatic placement or no legend. */
bool legend_fixed_box(emit_ctx *ctx, const panel_layout *pl, fr_rect_px *box);

/* Record a data polyline for legend placement. */
void obstacle_add(emit_ctx *ctx, panel_layout *pl, const fbuf *poly);

#endif
