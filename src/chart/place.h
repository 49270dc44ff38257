/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Label placement (place.c, private to the chart area): what a label asks for, and the
 * greedy placer that answers (see "label placement" in flatride/chart.h). */
#ifndef FLATRIDE_CHART_PLACE_H
#define FLATRIDE_CHART_PLACE_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/draw.h"
#include "flatride/text.h"

typedef struct emit_ctx emit_ctx;
typedef struct panel_layout panel_layout;

/* A candidate position for a label: the text drawn at (x, y) with an anchor, pixels. */
typedef struct label_spot {
    double x, y;
    int anchor;
} label_spot;

enum { LABEL_MAX_SPOTS = 80 };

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
    bool leader;             /* the arrow drawn as a dotted leader without a head */
    double tip_x, tip_y;
    int stack;               /* fr_annotation.stack: 0 = none */
    float line_h_px;         /* a line of the text: the spots around a stacked position */
    int sort_priority;       /* place_run: the priority, or its stack's highest */
    double sort_key;         /* place_run: the order, or its place in its stack's */
    const struct stack_guard *guard; /* place_run: its stack's rows already set (or NULL) */
} label_req;

/* A growing array of pixel rectangles. */
typedef struct rect_list {
    fr_rect_px *r;
    size_t n, cap;
} rect_list;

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
/* key.c: the panel's colour key, laid out and submitted (placed first, FR_PLACE_FIXED). */
void key_submit(emit_ctx *ctx, panel_layout *pl);
/* The box of the first spot of a request (full text). */
fr_rect_px place_first_box(emit_ctx *ctx, const label_req *req);

#endif
