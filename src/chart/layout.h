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

/* A title set in one or two lines, shrunk (to 0.6 of its size at most) when needed to fit a
 * width, and shortened with an ellipsis when even that is too wide. */
typedef struct title_fit {
    float size_px;
    int lines;             /* 0 (no title), 1 or 2 */
    size_t start[2], len[2]; /* each line: bytes of the title it shows */
    bool ellipsis[2];      /* the line ends in "…" (cut short) */
    float line_h_px;       /* ascent + descent at size_px */
} title_fit;

/* A candidate position for a label: the text drawn at (x, y) with an anchor, pixels. */
typedef struct label_spot {
    double x, y;
    int anchor;
} label_spot;

enum { LABEL_MAX_SPOTS = 40 };

/* A label waiting for placement (place.c). Strings belong to the chart. */
typedef struct label_req {
    const char *text, *short_text;
    fr_font_style font;
    float size_px;
    fr_rgba color;
    label_spot spot[LABEL_MAX_SPOTS];
    size_t n_spots;
    int priority, placement, group; /* fr_label_opts */
    size_t order;            /* submission order: ties in priority keep it */
    bool arrow;              /* an arrow from the placed box to (tip_x, tip_y), pixels */
    double tip_x, tip_y;
} label_req;

/* A growing array of pixel rectangles. */
typedef struct rect_list {
    fr_rect_px *r;
    size_t n, cap;
} rect_list;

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
    bool group_bottom;     /* lowest panel of its shared-x group */
    int group_first;       /* index of the first panel of its shared-x group */
    fbuf *obstacles;       /* clipped pixel polylines of data, for legend placement */
    size_t n_obstacles, cap_obstacles;
    rect_list markers;     /* boxes of markers and arrow tips: no text over them */
    rect_list taken;       /* boxes of placed text and the legend */
    label_req *reqs;       /* labels waiting for placement */
    size_t n_reqs, cap_reqs;
    bool legend_on;        /* the legend, placed before the labels */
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
void dimension_emit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, size_t order);
void arrow_emit(emit_ctx *ctx, panel_layout *pl, double x0, double y0, double x1, double y1,
                float w, fr_rgba color, bool head_at_start);

/* labels.c: the box of text drawn at (x, y) with an anchor (unrotated); text in the plot,
 * recorded as a legend obstacle; annotations; labels of reference lines, bands, points
 * (legend: the box of a legend in a named corner, or NULL). */
void text_box_px(const fr_text_metrics *m, double x, double y, int anchor, double *bx0,
                 double *by0, double *bx1, double *by1);
void label_text(emit_ctx *ctx, panel_layout *pl, const char *s, double x, double y, float size,
                fr_font_style font, int anchor, fr_rgba color);
/* Submit the label of an item (annotation, reference line, band, point, dimension). */
void annotation_submit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, size_t order);
void labels_submit(emit_ctx *ctx, panel_layout *pl, const chart_item *it, size_t order);

/* Markers in pixel space (also used for legend swatches). */
void draw_marker(emit_ctx *ctx, fr_marker m, double x, double y, float size_px, fr_rgba color);

/* The stroke style for a series line style. */
fr_stroke_style line_stroke(fr_line_style line, float width_px, fr_rgba color);

/* legend.c: place the panel's legend (after the data and the collection of labels, before
 * the labels are placed: its box becomes taken), then draw it (after the labels). */
void legend_prepare(emit_ctx *ctx, panel_layout *pl);
void legend_emit(emit_ctx *ctx, panel_layout *pl);

/* place.c: labels placed by priority against what the panel holds (see flatride/chart.h). */
void rect_list_add(emit_ctx *ctx, rect_list *l, fr_rect_px r);
void rect_list_free(rect_list *l);
bool rects_overlap(fr_rect_px a, fr_rect_px b, double slack_px);
/* A box where no text may go (a marker, an arrow tip). */
void marker_add(emit_ctx *ctx, panel_layout *pl, double x0, double y0, double x1, double y1);
/* A label request; its spots are tried in order. */
void place_submit(emit_ctx *ctx, panel_layout *pl, const label_req *req);
/* Spots around the point (x, y) at distances d (pixels) and further by line heights. */
void spots_around(label_req *req, double x, double y, double d, double line_h_px);
/* Place and draw every submitted label (and annotation arrows); empties the queue. */
void place_run(emit_ctx *ctx, panel_layout *pl);
/* The box of the first spot of a request (full text). */
fr_rect_px place_first_box(emit_ctx *ctx, const label_req *req);

/* Record a data polyline for legend placement. */
void obstacle_add(emit_ctx *ctx, panel_layout *pl, const fbuf *poly);

#endif
