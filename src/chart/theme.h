/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The light slide theme: colours and sizes (private to the chart area). */
#ifndef FLATRIDE_CHART_THEME_H
#define FLATRIDE_CHART_THEME_H

#include "flatride/draw.h"

#define THEME_TEXT_COLOR ((fr_rgba){34, 34, 34, 255})
#define THEME_AXIS_COLOR ((fr_rgba){68, 68, 68, 255})
#define THEME_TICK_LABEL_COLOR ((fr_rgba){17, 17, 17, 255}) /* near black: read from afar */
#define THEME_GRID_COLOR ((fr_rgba){221, 221, 221, 255})
#define THEME_MINOR_GRID_COLOR ((fr_rgba){238, 238, 238, 255})
#define THEME_LEGEND_BG ((fr_rgba){255, 255, 255, 255})
#define THEME_LEGEND_EDGE ((fr_rgba){204, 204, 204, 255})
#define THEME_NOTE_COLOR ((fr_rgba){70, 70, 70, 255}) /* a key's caption and note */

/* Every size in pixels of the final image. */
typedef struct chart_theme {
    float k;                 /* multiplier applied to the standard sizes (scale x size factor) */
    float title_px;          /* figure title */
    float panel_title_px;
    float label_px;          /* axis labels */
    float tick_px;           /* tick labels */
    float legend_px;
    float annot_px;          /* annotations, reference line and band labels */
    float axis_width_px;     /* axis lines and ticks (integer: crisp when snapped) */
    float grid_width_px;
    float tick_len_px, minor_tick_len_px;
    float line_width_px;     /* default series line width */
    float ref_width_px;      /* default reference line width */
    float shape_width_px;    /* default outline of drawing shapes */
    float marker_px;         /* default marker diameter */
    float pad_px;            /* outer margin of the image */
    float gap_px;            /* between a tick and its label, a label and the next thing */
    float tick_space_v_px;   /* least room per labelled tick on a vertical axis */
    float tick_space_h_px;   /* and on a horizontal one (labels are also checked for overlap) */
} chart_theme;

/* Sizes for an image of width x height px at a given scale: the standard sizes are for
 * 1600 x 1000 at scale 1; smaller images shrink them (by the square root of the linear size
 * ratio, to at most half), larger images keep them (use scale for HiDPI). */
chart_theme chart_theme_make(int width_lpx, int height_lpx, double scale);

/* Sizes for text of font_lpx logical px (fr_chart_typeset, a figure for print) at a scale:
 * tick labels, legend, axis labels, panel titles and annotations at that size, the figure
 * title 1.2 x, as matplotlib sets them; lines, ticks and margins in the standard proportion
 * to the text. */
chart_theme chart_theme_typeset(float font_lpx, double scale);

#endif
