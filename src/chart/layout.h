/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Layout state shared by the files that emit a chart (private to the chart area). */
#ifndef FLATRIDE_CHART_LAYOUT_H
#define FLATRIDE_CHART_LAYOUT_H

#include <stdbool.h>

#include "chart_internal.h"
#include "flatride/text.h"
#include "geom.h"
#include "theme.h"
#include "place.h"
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

/* A title set in one or two lines, shrunk (to 0.6 of its size at most) when needed to fit a
 * width, and shortened with an ellipsis when even that is too wide. */
typedef struct title_fit {
    float size_px;
    int lines;             /* 0 (no title), 1, 2 or (a very long one) 3 */
    size_t start[3], len[3]; /* each line: bytes of the title it shows */
    bool ellipsis[3];      /* the line ends in "…" (cut short) */
    float line_h_px;       /* ascent + descent at size_px */
} title_fit;

/* The legend box's geometry at its chosen font size (legend.c). */
typedef struct legend_geom {
    float font_px, pad, row_h, swatch_w, text_h, col_w, width, height;
    size_t rows, cols, per_col;
} legend_geom;

typedef struct panel_layout {
    const fr_panel *panel;
    axis_layout x, y, y2;
    data_extent ex, ey, ey2;
    fr_rect_px plot;       /* the plot area */
    title_fit title;       /* the panel title as laid out */
    float top_extra_px;    /* above the plot area: title, or half a tick label */
    float bottom_extra_px; /* below: x tick labels and label */
    float y_label_room_px, y2_label_room_px; /* the length its y (y2) label may take */
    bool group_bottom;     /* lowest panel of its shared-x group */
    int group_first;       /* index of the first panel of its shared-x group */
    fbuf *obstacles;       /* clipped pixel polylines of data, for legend placement */
    size_t n_obstacles, cap_obstacles;
    rect_list markers;     /* boxes of markers and arrow tips: no text over them */
    rect_list taken;       /* boxes of placed text and the legend */
    label_req *reqs;       /* labels waiting for placement */
    size_t n_reqs, cap_reqs;
    bool legend_on;        /* the legend, placed before the labels */
    bool legend_outside;   /* in a strip above the plot (it found no clear place inside) */
    bool legend_right;     /* in a column right of the plots (the strip would be too tall) */
    int legend_move;       /* crowded: where it would go (1 above, 2 right, 0 nowhere) */
    float legend_strip_px; /* that strip's height */
    double legend_strip_w; /* the width it was measured for */
    bool legend_crowded;   /* inside, the best place still covers data or markers */
    bool legend_short;     /* its entries in their short forms (fr_label_opts) */
    legend_geom legend;
    float legend_x, legend_y;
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

/* The edge of the plot an axis is drawn on. */
typedef enum axis_side { SIDE_BOTTOM, SIDE_LEFT, SIDE_RIGHT } axis_side;

void grid_emit(emit_ctx *ctx, panel_layout *pl, fbuf *tmp);
/* x at the bottom, y on the left, y2 on the right. */
void axis_emit(emit_ctx *ctx, panel_layout *pl, const axis_layout *ax, axis_side side,
               const vsizes *vs, fbuf *tmp);

/* Data value -> pixel (double; NaN for values the axis cannot show). Results are limited to
 * +-1e12 px so that later arithmetic stays finite; clipping removes them. */
double axis_to_px(const axis_layout *a, double v);

/* Choose range and ticks of an axis spanning pixels p0..p1 (set by the caller) whose labels
 * are laid out along it (x: horizontal labels side by side; y: stacked vertically), so that
 * labels never overlap. ext is the data extent (auto ranges); explicit ranges come from the
 * spec. keep_range: use a->lo, a->hi as they are (drawing mode). */
void axis_choose(emit_ctx *ctx, axis_layout *a, data_extent ext, bool vertical, bool keep_range);

/* The passes over a panel's items, in drawing order. */
typedef enum series_layer {
    LAYER_UNDER,   /* bands (hband, vband, band), under the data */
    LAYER_DATA,    /* lines, markers, shapes, reference lines, dimension lines */
    LAYER_LABELS   /* text: annotations and labels, submitted for placement */
} series_layer;

/* series.c: draw (or submit the labels of) the items of a panel for one layer. */
void series_emit(emit_ctx *ctx, panel_layout *pl, series_layer layer);

/* Two double arrays that grow (pixel coordinates before clipping). */
typedef struct scratch {
    double *x, *y;
    size_t cap;
    bool failed;
} scratch;

/* shapes.c: polygons, circles, arcs (LAYER_DATA); dimension lines, their labels submitted. */
void shape_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, scratch *s, fbuf *out);
void dimension_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, size_t order);

/* labels.c: the candidate spots of annotations and of the labels of reference lines, bands
 * and points, submitted for placement (order: the item's index). */
void annotation_submit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, size_t order);
void labels_submit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, size_t order);

/* legend.c: place the panel's legend (after the data and the collection of labels, before
 * the labels are placed: its box becomes taken), then draw it (after the labels). */
void legend_prepare(emit_ctx *ctx, panel_layout *pl);
/* The height of a legend set above a plot max_w_px wide, in as many columns as fit. */
float legend_strip_height(emit_ctx *ctx, const panel_layout *pl, double max_w_px);
/* The width of the panel's legend as a column right of the plots (0: no legend). */
float legend_column_width(emit_ctx *ctx, const panel_layout *pl);
void legend_emit(emit_ctx *ctx, panel_layout *pl);

#endif
