/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chart description as stored (private to the chart area). */
#ifndef FLATRIDE_CHART_INTERNAL_H
#define FLATRIDE_CHART_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/chart.h"

typedef enum chart_item_kind {
    ITEM_LINE,
    ITEM_BAND,
    ITEM_HBAND,
    ITEM_VBAND,
    ITEM_HLINE,
    ITEM_VLINE,
    ITEM_POINT,
    ITEM_TEXT,
    ITEM_KEY,      /* a part of the colour key (key.c): label, short_label, ann.color,
                      v[0] = its fr_key_part, group */
    ITEM_POLYGON,
    ITEM_CIRCLE,
    ITEM_ARC,
    ITEM_DIMENSION
} chart_item_kind;

/* One thing drawn in a panel. Colours are resolved (palette applied) when it is added. */
typedef struct chart_item {
    chart_item_kind kind;
    char *label;             /* legend label (LINE, BAND), text (bands, ref lines, POINT,
                                DIMENSION, TEXT); NULL = none */
    double *x, *y, *y_hi;    /* LINE: x, y; BAND: x, y (= low), y_hi; POLYGON: x, y */
    size_t n;
    double v[6];             /* HBAND/VBAND: v0, v1; HLINE/VLINE: v0; POINT: x, y;
                                CIRCLE: cx, cy, r; ARC: cx, cy, r, a0_deg, a1_deg;
                                DIMENSION: x0, y0, x1, y1, offset; TEXT: x, y, tip x, tip y */
    bool on_y2;
    bool skipped;            /* nothing drawable (a warning was recorded) */
    fr_series_style series;  /* LINE, HLINE, VLINE, POINT */
    fr_fill_style fill;      /* BAND, HBAND, VBAND */
    fr_shape_style shape;    /* POLYGON, CIRCLE, ARC, DIMENSION */
    fr_annotation ann;       /* TEXT (text points at label, short_text at short_label) */
    char *short_label;       /* the label's short form; NULL = none */
    int priority;            /* label placement (fr_label_opts) */
    int placement;
    int group;
    bool compared;           /* LINE: what an overlay of vehicles draws (fr_panel_mark_compared) */
} chart_item;

struct fr_panel {
    fr_chart *chart;
    int index;               /* 1-based, for messages */
    fr_panel_spec spec;      /* strings point at copies owned by the panel */
    chart_item *items;
    size_t n_items, cap_items;
    size_t palette_next;
};

/* The resolved configuration: the logical size given and the image pixels computed from it
 * (fr_chart_image_size: the one place a logical size becomes pixels). */
typedef struct chart_cfg {
    int width_lpx, height_lpx; /* logical size */
    double scale;              /* > 0 */
    int width_px, height_px;   /* the image */
    const char *title;         /* NULL or a copy */
    fr_rgba background;
    fr_chart_typeset typeset;  /* fr_chart_set_typeset's (zero: the standard look) */
} chart_cfg;

struct fr_chart {
    chart_cfg cfg;           /* resolved defaults; title points at a copy */
    fr_title *title_parts;   /* NULL or a copy (fr_chart_config.title_parts) */
    fr_panel **panels;
    size_t n_panels, cap_panels;
    char **warnings;
    size_t n_warnings, cap_warnings;
    fr_error err;
};

/* ---- helpers shared by chart.c, items.c, drawing.c ---- */

char *chart_dup_str(const char *s);                   /* NULL for NULL or "" or no memory */
/* short_form.c: does brief keep the unit of every number it shares with full? If not, why
 * (a sentence) is written to why. */
bool chart_short_keeps_units(const char *full, const char *brief, char *why, size_t cap);
double *chart_dup_doubles(const double *v, size_t n); /* NULL when out of memory */
fr_status chart_nomem(fr_chart *chart);               /* records "out of memory" */
void chart_warn(fr_chart *chart, const char *fmt, ...) FR_PRINTF(2, 3);
/* The chart's status for a panel call (FR_ERR_USAGE for a NULL panel). */
fr_status chart_usable(const fr_panel *panel);
/* A new zeroed item with a copy of label; NULL (error recorded) on failure. */
chart_item *chart_new_item(fr_panel *p, chart_item_kind kind, const char *label);
const char *chart_name_of(const char *label);         /* "(unlabelled)" for none */
fr_scale chart_y_scale(const fr_panel *p, bool on_y2);
bool chart_drawable_value(double v, fr_scale s);      /* finite, and > 0 on a log scale */

#endif
