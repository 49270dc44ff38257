/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/chart.h - the chart description: what a figure shows, in data units, with no GL.
 *
 * A chart is a stack of panels (top to bottom). A panel has an x axis, a y axis and an
 * optional secondary y axis on the right, and holds series (lines, markers, bands), reference
 * lines, annotations and - in drawing mode, with equal aspect in data units - line art
 * (polygons, circles, arcs, dimension lines). fr_chart_emit() lays everything out in pixels
 * (measuring text with fr_text_measure) and produces a display list (flatride/draw.h) for a
 * renderer.
 *
 * Usage:
 *     fr_error err = {0};
 *     fr_chart *c = fr_chart_create(&(fr_chart_config){.title = "Transmissibility"}, &err);
 *     fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){
 *         .x = {.label = "Frequency (Hz)", .scale = FR_SCALE_LOG10, .min = 0.1, .max = 25},
 *         .y = {.label = "Gain |zs/zr|", .min = 0, .max = 3}});
 *     fr_panel_add_line(p, "zeta 0.2", f_hz, gain, n, NULL);
 *     fr_drawlist *dl = NULL;
 *     if (fr_chart_emit(c, fonts, &dl, &err) != FR_OK) ...
 *     fr_chart_destroy(c);
 *
 * Sizes: the chart is given a logical size (_lpx: a logical pixel is an image pixel at scale 1)
 * and a scale; it alone turns them into image pixels (fr_chart_image_size). Style sizes in
 * these structs are logical too, at the standard 1600 x 1000 image: line and outline widths
 * (width_lpx) and, not yet renamed, marker_size_px, outline_width_px and the font size_px
 * fields. The chart multiplies them by the scale (2 = HiDPI) and shrinks them somewhat for
 * images smaller than standard so that text stays in proportion.
 *
 * Text that does not fit is made to fit: titles break into two lines and shrink, axis labels
 * and legends shrink (to 0.6 of their size at most), tick labels thin out so they never
 * overlap.
 *
 * Defaults: every struct is meant for designated initialisers; a zero field means "the
 * default" as documented next to it. Passing NULL for a style pointer means all defaults.
 *
 * Ownership: the chart copies every string and every data array it is given; the caller
 * keeps its buffers. Panels belong to their chart (no separate destroy).
 *
 * Errors are sticky, as in flatride/draw.h: the first failing call (bad argument, empty
 * series, out of memory) records a message in the chart; later calls are ignored and return
 * that status, and fr_chart_emit() reports it. Data problems that still leave something to
 * draw (an all-NaN series next to good ones, non-positive values on a log axis) are warnings,
 * readable with fr_chart_warning_count()/fr_chart_warning_at(); emit fails with a clear
 * message when a panel has nothing drawable at all.
 */
#ifndef FLATRIDE_CHART_H
#define FLATRIDE_CHART_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/draw.h"
#include "flatride/status.h"
#include "flatride/title.h"

typedef struct fr_fontset fr_fontset; /* flatride/text.h */

typedef struct fr_chart fr_chart;
typedef struct fr_panel fr_panel;

/* ---- chart --------------------------------------------------------------------------- */

enum { FR_CHART_STANDARD_WIDTH_PX = 1600, FR_CHART_STANDARD_HEIGHT_PX = 1000 };

/* The one valid range of a scale (fonts, lines and image alike). */
#define FR_CHART_SCALE_MIN 0.25
#define FR_CHART_SCALE_MAX 8.0

typedef struct fr_chart_config {
    int width_lpx;            /* logical width; 0 = 1600 */
    int height_lpx;           /* logical height; 0 = 1000 */
    double scale;             /* FR_CHART_SCALE_MIN..MAX, 0 = 1; 2 = HiDPI: the image is
                                 scale x the logical size, fonts, lines and margins alike */
    const char *title;        /* figure title above the panels; NULL or "" = none */
    fr_rgba background;       /* a == 0: white (the light theme) */
    /* The title as fields (flatride/title.h), kept by the chart (a copy) for whoever composes
     * it again (a comparison names its vehicles); with title NULL the chart's title is their
     * one-vehicle form. NULL = none. */
    const fr_title *title_parts;
} fr_chart_config;

/* Image pixels of a logical size at a scale (0 = 1): round(lpx x scale) per side. FR_ERR_INPUT
 * for a scale outside FR_CHART_SCALE_MIN..MAX, FR_ERR_LIMIT for a side outside
 * 1..FR_IMAGE_MAX_SIDE_PX ("image 16000x1000 px at scale 2 exceeds 16384 px per side"). Every
 * caller that checks a size before building a chart asks here. width_px/height_px may be NULL. */
fr_status fr_chart_image_size(int width_lpx, int height_lpx, double scale, int *width_px,
                              int *height_px, fr_error *err);

/* A new, empty chart. cfg may be NULL (all defaults). Returns NULL and sets err for a size or
 * scale fr_chart_image_size refuses, or out of memory. */
fr_chart *fr_chart_create(const fr_chart_config *cfg, fr_error *err);
void fr_chart_destroy(fr_chart *chart); /* NULL is a no-op */

/* FR_OK, or the first error any call on this chart met (copied into err if non-NULL). */
fr_status fr_chart_status(const fr_chart *chart, fr_error *err);

/* Warnings collected while adding data, one line each ("panel 1: series 'zeta 0.2': 12
 * non-positive values dropped on the log y axis"). Valid until the chart is destroyed. */
size_t fr_chart_warning_count(const fr_chart *chart);
const char *fr_chart_warning_at(const fr_chart *chart, size_t i); /* NULL if out of range */

int fr_chart_width_px(const fr_chart *chart);
int fr_chart_height_px(const fr_chart *chart);

/* ---- typesetting for a physical size ------------------------------------------------ */

/* Where legends go, for every panel that has one. */
typedef enum fr_legend_mode {
    FR_LEGEND_MODE_AUTO = 0,    /* inside where it covers the least; a strip above the plot
                                   when it would sit on the data */
    FR_LEGEND_MODE_INSIDE = 1,  /* inside, even on the data */
    FR_LEGEND_MODE_OUTSIDE = 2, /* a strip above the plot, in as many columns as fit */
    FR_LEGEND_MODE_NONE = 3     /* no legend */
} fr_legend_mode;

/* How the text of a figure made for print is set, applied to a chart already described. */
typedef struct fr_chart_typeset {
    float font_lpx;         /* text size of tick labels, legend, axis labels, panel titles and
                               annotations, logical px (1/96 in); the figure title 1.2 x;
                               lines, ticks and margins in proportion. 0 = the standard
                               sizes for the image size */
    bool no_title;          /* no figure title (a one-panel chart also loses its panel title,
                               which is the figure's title there): the caption says it */
    fr_legend_mode legend;
} fr_chart_typeset;

/* Applies ts to chart (a copy is kept; ts NULL: no change). Titles dropped are freed. */
void fr_chart_set_typeset(fr_chart *chart, const fr_chart_typeset *ts);

/* The least size of text read on its own (tick labels, legend): matplotlib's default,
 * 10 pt at 100 dpi, in pixels of the display it is seen on. */
#define FR_CHART_READ_MIN_PX 13.9
/* Logical px (CSS px) in an inch, and points in an inch. */
#define FR_CHART_LPX_PER_IN 96.0
#define FR_CHART_PT_PER_IN 72.0

/* The text size (pt) for a figure of that physical width: 8 pt for one paper column
 * (3.5 in) or less, matplotlib's 10 pt from its default 6.4 in up, linearly between. */
double fr_chart_default_font_pt(double width_in);

/* Where a document shows a figure: the width it gives it in logical (CSS) px, the zoom at
 * which a screen shows those px (1.5: a 1280 px slide on a 1920 px display), and the width
 * it takes on paper (0: as on screen, 1/96 in a px). */
typedef struct fr_chart_display {
    double width_lpx;
    double screen_zoom;      /* 0 = 1 */
    double print_width_in;
    double min_screen_px;    /* least text size in display px; 0 = FR_CHART_READ_MIN_PX */
} fr_chart_display;

/* The text size (logical px, fr_chart_typeset.font_lpx) of a figure designed for that
 * display: the paper rule for its width (fr_chart_default_font_pt), raised until the text is
 * at least min_screen_px on the screen and 10 pt on paper. */
float fr_chart_display_font_lpx(const fr_chart_display *d);

/* Lay the chart out and append it to a new display list (*out, owned by the caller; left
 * NULL on failure). fonts is used to measure text (flatride/text.h). Deterministic: the same
 * chart and fonts give the same list. Emitting does not change the chart. */
fr_status fr_chart_emit(const fr_chart *chart, const fr_fontset *fonts, fr_drawlist **out,
                        fr_error *err);

/* ---- colours ------------------------------------------------------------------------- */

enum { FR_PALETTE_SIZE = 8 };

/* Okabe-Ito colour-blind-safe palette in the order series take it: blue, vermillion,
 * bluish green, orange, reddish purple, sky blue, yellow, black; i wraps around. */
fr_rgba fr_chart_palette(size_t i);
/* The palette's colours by name: a figure that gives a meaning its own colour (body bounce
 * blue, pitch vermillion in every figure) names it here instead of repeating the value. */
enum {
    FR_HUE_BLUE = 0,
    FR_HUE_VERMILLION = 1,
    FR_HUE_GREEN = 2,  /* bluish green */
    FR_HUE_ORANGE = 3,
    FR_HUE_PURPLE = 4, /* reddish purple */
    FR_HUE_SKY = 5,    /* sky blue */
    FR_HUE_YELLOW = 6,
    FR_HUE_BLACK = 7
};
/* Palette colour i with opacity alpha (0..255): the tint of a band or zone. */
fr_rgba fr_chart_palette_alpha(size_t i, uint8_t alpha);

/* ---- panels and axes ----------------------------------------------------------------- */

typedef enum fr_scale {
    FR_SCALE_LINEAR = 0,
    FR_SCALE_LOG10 = 1          /* data must be > 0; other values are dropped with a warning */
} fr_scale;

typedef enum fr_grid {
    FR_GRID_DEFAULT = 0,        /* major grid lines */
    FR_GRID_NONE = 1,
    FR_GRID_MAJOR = 2,
    FR_GRID_MAJOR_MINOR = 3     /* plus fainter lines at minor ticks (log: 2..9 per decade) */
} fr_grid;

typedef struct fr_axis_spec {
    const char *label;          /* with unit: "Frequency (Hz)"; NULL = none */
    fr_scale scale;
    double min, max;            /* explicit range in data units when min < max (log: min > 0);
                                   otherwise auto: the data range rounded out to nice ticks */
    bool include_zero;          /* auto range on a linear axis: extend it to include 0 */
    fr_grid grid;               /* grid lines of this axis across the plot area (the default is
                                   major lines; y2 never draws a grid, it would clash with y's) */
    double tick_step;           /* linear axis: major tick step in data units; 0 = automatic */
    bool hidden;                /* no axis line, ticks, tick labels or grid (drawing mode) */
} fr_axis_spec;

typedef enum fr_legend_pos {
    FR_LEGEND_AUTO = 0,         /* inside the plot area, where it covers the fewest data points */
    FR_LEGEND_NONE = 1,
    FR_LEGEND_TOP_LEFT = 2,
    FR_LEGEND_TOP_RIGHT = 3,
    FR_LEGEND_BOTTOM_LEFT = 4,
    FR_LEGEND_BOTTOM_RIGHT = 5
} fr_legend_pos;

typedef struct fr_panel_spec {
    const char *title;          /* above the plot area; NULL = none */
    double height_weight;       /* share of the stack's height relative to other panels; 0 = 1 */
    bool share_x;               /* share the x axis with the panel above: same range (union of
                                   both panels' data unless one is explicit), tick labels and
                                   x label only on the lowest panel of the shared group */
    bool drawing;               /* drawing mode: one data unit is the same length in x and y;
                                   the range given (or the data's) is widened to fit the area */
    fr_axis_spec x;
    fr_axis_spec y;
    fr_axis_spec y2;            /* secondary y axis on the right; shown when an item uses it */
    fr_legend_pos legend;       /* entries: labelled lines and bands, in the order added; the
                                   box switches to columns when one would be too tall */
} fr_panel_spec;

/* A new panel below the existing ones. spec may be NULL (all defaults). Returns NULL on error
 * (recorded in the chart; every fr_panel_* call accepts NULL and returns FR_ERR_USAGE). */
fr_panel *fr_chart_add_panel(fr_chart *chart, const fr_panel_spec *spec);

/* ---- series -------------------------------------------------------------------------- */

typedef enum fr_line_style {
    FR_LINE_SOLID = 0,
    FR_LINE_DASHED = 1,
    FR_LINE_DOTTED = 2,
    FR_LINE_DASH_DOT = 3,
    FR_LINE_NONE = 4            /* markers only / fill only */
} fr_line_style;

typedef enum fr_marker {
    FR_MARKER_NONE = 0,
    FR_MARKER_CIRCLE = 1,
    FR_MARKER_SQUARE = 2,
    FR_MARKER_TRIANGLE = 3,
    FR_MARKER_CROSS = 4
} fr_marker;

typedef struct fr_series_style {
    fr_rgba color;              /* a == 0: the panel's next palette colour (lines); the
                                   theme's dark grey for reference lines and points */
    float width_lpx;            /* line width, logical; 0 = theme (3 for series, 2 reference) */
    fr_line_style line;
    fr_marker marker;
    float marker_size_px;       /* marker diameter; 0 = theme (12 px) */
    int marker_every;           /* marker on every n-th point (dense curves); 0 or 1 = every */
    bool on_y2;                 /* plot against the secondary y axis */
} fr_series_style;

/* A polyline through (x[i], y[i]) with optional markers; label NULL = not in the legend.
 * NaN or inf in x or y breaks the line there. n == 0 is an error; a series with no drawable
 * point (all NaN, or nothing positive on a log axis) is skipped with a warning. */
fr_status fr_panel_add_line(fr_panel *panel, const char *label, const double *x, const double *y,
                            size_t n, const fr_series_style *style);

typedef struct fr_fill_style {
    fr_rgba color;              /* a == 0: the panel's next palette colour at 25% opacity */
    float outline_width_px;     /* 0 = no outline; otherwise the edges, in the fill's colour
                                   at full opacity */
    bool on_y2;                 /* band values are on the secondary y axis */
} fr_fill_style;

/* The area between y_lo(x) and y_hi(x) (e.g. a tolerance band); label NULL = not in the
 * legend. A non-finite value breaks the band into pieces. */
fr_status fr_panel_add_band(fr_panel *panel, const char *label, const double *x,
                            const double *y_lo, const double *y_hi, size_t n,
                            const fr_fill_style *style);

/* A horizontal band y0..y1 across the whole plot (a comfort zone), label drawn inside it at
 * the top left (NULL = none). Bands are drawn under the series. */
fr_status fr_panel_add_hband(fr_panel *panel, double y0, double y1, const char *label,
                             const fr_fill_style *style);
/* A vertical band x0..x1 over the whole height (e.g. a frequency range). */
fr_status fr_panel_add_vband(fr_panel *panel, double x0, double x1, const char *label,
                             const fr_fill_style *style);

/* Reference lines across the whole plot area with a small label (NULL = none): an hline's
 * label sits above its right end, a vline's beside its top. Default style: 2 px dark grey,
 * solid (FR_LINE_DASHED is a common choice). */
fr_status fr_panel_add_hline(fr_panel *panel, double y, const char *label,
                             const fr_series_style *style);
fr_status fr_panel_add_vline(fr_panel *panel, double x, const char *label,
                             const fr_series_style *style);

/* One marker at (x, y) with a text label beside it (label NULL = marker only); the style's
 * marker defaults to a circle. Not in the legend. */
fr_status fr_panel_add_point(fr_panel *panel, double x, double y, const char *label,
                             const fr_series_style *style);

/* ---- label placement ------------------------------------------------------------------ */

/* Every text the chart draws inside a plot - annotations, point labels, reference-line and
 * band labels, dimension labels - is placed by the chart, not by the figure: the layout
 * collects them per panel, then places them one by one, higher priority first (ties in the
 * order added), each at the first of its candidate positions (the given one, then the eight
 * around its anchor, then farther out) that stays inside the plot clear of text already
 * placed, of markers, arrow tips and the legend, preferring spots over the fewest data
 * lines. When no spot fits, the short form is tried; when that does not fit either, the label
 * is left out (FR_PLACE_KEEP: drawn at its least crowded spot instead). Deterministic. */
enum {
    FR_PLACE_FIXED = 1,         /* exactly where given, never moved nor dropped (placed first) */
    FR_PLACE_KEEP = 2,          /* never dropped */
    FR_PLACE_STILL = 4          /* only where given: shortened or dropped, never moved (labels
                                   in a row, such as those above bars) */
};
enum { FR_PRIORITY_LOW = -10, FR_PRIORITY_NORMAL = 0, FR_PRIORITY_HIGH = 10 };

typedef struct fr_label_opts {
    const char *short_text;     /* used when the full text fits nowhere; NULL = none */
    int priority;               /* FR_PRIORITY_*, any int; 0 = normal */
    int placement;              /* FR_PLACE_* flags; 0 = candidates as described above */
    int group;                  /* non-zero: labels of one group (in one panel) take their
                                   short forms together when any of them needs it */
} fr_label_opts;

/* Placement options for the label of the item added last to the panel (a point, a reference
 * line, a band, a dimension or an annotation); FR_ERR_USAGE when it has no label. For a
 * labelled line or band the short text is its legend entry's short form: the legend uses
 * the short forms when the full ones would shrink it or put it on the data. */
fr_status fr_panel_set_label_opts(fr_panel *panel, const fr_label_opts *opts);

typedef struct fr_annotation {
    const char *text;           /* UTF-8; required */
    double x, y;                /* where the text is anchored, data units */
    int anchor;                 /* FR_ANCHOR_* flags (flatride/draw.h); 0 = left, baseline */
    bool arrow;                 /* draw an arrow from the text to (arrow_x, arrow_y) */
    double arrow_x, arrow_y;    /* arrow tip, data units */
    fr_rgba color;              /* a == 0: theme text colour */
    float size_px;              /* font size; 0 = theme annotation size (18 px) */
    bool bold;
    bool on_y2;                 /* y and arrow_y are on the secondary y axis */
    const char *short_text;     /* placement (see above): the short form; NULL = none */
    int priority;               /* FR_PRIORITY_*; 0 = normal */
    int placement;              /* FR_PLACE_* flags */
    int group;                  /* fr_label_opts.group */
    int stack;                  /* non-zero: a column of text with the other annotations of
                                   this stack in the panel, set by the chart in the order
                                   added (those with an arrow last), each one line beyond the
                                   last one shown (measured): above it when the first added is
                                   anchored at its bottom, below it otherwise. The first is
                                   placed at (x, y); the others keep their x and horizontal
                                   anchor, their y is the stack's. No row lies across an arrow
                                   of a row before it, nor its arrow across their text; a
                                   member left out lets a less important one below give way */
    bool leader;                /* with arrow: a dotted line (no head) from the nearest point
                                   of the text's box to the tip, a leader to what it names */
} fr_annotation;

/* Text in data coordinates, optionally with an arrow from the text's box to the tip; drawn
 * on top, clipped to the plot area, placed as described above ((x, y) with the anchor is the
 * first candidate). Not part of the automatic range. */
fr_status fr_panel_add_text(fr_panel *panel, const fr_annotation *annotation);

/* ---- colour key ------------------------------------------------------------------------ */

typedef enum fr_key_part {
    FR_KEY_ENTRY = 0,           /* "\u25a0 text" in bold, in the colour it stands for */
    FR_KEY_CAPTION = 1,         /* before the entries ("coordinate colours:"), grey */
    FR_KEY_NOTE = 2             /* after them, right-aligned, grey; left out (or shortened with
                                   its group) when there is no room */
} fr_key_part;

typedef struct fr_key_entry {
    const char *text;           /* UTF-8; required */
    const char *short_text;     /* the short form; NULL = none */
    fr_rgba color;              /* an entry's colour (a == 0: the panel's next palette colour);
                                   caption and note: a == 0 = the theme's grey */
    fr_key_part part;
    int group;                  /* a note's fr_label_opts.group */
} fr_key_entry;

/* One part of the panel's colour key, a row across the top of the plot area inside it, for
 * what a figure draws in colours of its own (bars, shapes): caption, entries and note in the
 * order added, measured with the fonts at the theme's annotation size and set a space apart.
 * The entries take their short forms together when the full row does not fit the plot's
 * width; when the short one does not either, the caption is left out, then the entries wrap
 * onto further rows; they are placed
 * first (the plot's labels keep clear of them) and never left out. */
fr_status fr_panel_add_key(fr_panel *panel, const fr_key_entry *entry);

/* ---- drawing mode (line art; usable in any panel, meant for drawing panels) ------------ */

typedef struct fr_shape_style {
    fr_rgba fill;               /* a == 0: not filled */
    fr_rgba stroke;             /* a == 0: theme dark grey */
    float width_lpx;            /* outline width, logical; 0 = theme (2.5) */
    fr_line_style line;         /* FR_LINE_NONE = no outline (fill only) */
} fr_shape_style;

/* A closed polygon through n >= 3 vertices, data units. */
fr_status fr_panel_add_polygon(fr_panel *panel, const double *x, const double *y, size_t n,
                               const fr_shape_style *style);
/* A circle of radius r (data units; in drawing mode it stays round). */
fr_status fr_panel_add_circle(fr_panel *panel, double cx, double cy, double r,
                              const fr_shape_style *style);
/* An arc of radius r from angle a0_deg to a1_deg, counter-clockwise from +x in data space
 * (stroke only; the style's fill is ignored). */
fr_status fr_panel_add_arc(fr_panel *panel, double cx, double cy, double r, double a0_deg,
                           double a1_deg, const fr_shape_style *style);

/* A dimension line measuring (x0, y0)-(x1, y1): the dimension line is drawn parallel to it at
 * a distance `offset` (data units, positive = to the left going from point 0 to point 1),
 * with extension lines from the points, arrows at both ends and `label` centred on it
 * (NULL = none). */
fr_status fr_panel_add_dimension(fr_panel *panel, double x0, double y0, double x1, double y1,
                                 double offset, const char *label, const fr_shape_style *style);

/* ---- charts of charts: one figure for several vehicles --------------------------------- */

/* true when the charts (the same figure for different vehicles) can share their axes: the
 * same panels, none in drawing mode or holding shapes (bars, outlines), the same axis scales
 * and labels (so the same units). */
bool fr_chart_can_overlay(const fr_chart *const *charts, size_t n);

/* Marks the line added last to the panel as one that compares across vehicles (the
 * vehicle's own design among curves of what-if variants): an overlay of several vehicles
 * draws only a panel's marked lines when it has any, the variants would be a tangle of
 * curves that no two cars share. FR_ERR_USAGE when the last item is not a line. */
fr_status fr_panel_mark_compared(fr_panel *panel);

/* One chart with panel k holding panel k of every chart: chart i's lines, reference lines
 * and points take palette colour i, each panel's lines of one chart are told apart by line
 * style (solid, dashed, dotted, dash-dot: the figure's own families), legend entries read
 * "names[i]: label" (names[i] alone for a panel's only line, unless marked), short forms
 * "names[i]: short". A panel with lines marked by fr_panel_mark_compared brings only those.
 * Bands and text come from the first chart only. Explicit axis ranges widen to hold every
 * chart. title NULL = the first chart's. NULL with FR_ERR_USAGE when !fr_chart_can_overlay.
 * Caller destroys. */
fr_chart *fr_chart_overlay(const fr_chart *const *charts, const char *const *names, size_t n,
                           const char *title, fr_error *err);

/* The chart's title ("" when none). */
const char *fr_chart_title(const fr_chart *chart);
/* Its fields as the builder gave them (fr_chart_config.title_parts); NULL when it gave none. */
const fr_title *fr_chart_title_parts(const fr_chart *chart);

/* Small multiples: every panel of every chart stacked top to bottom in a chart of the given
 * logical size at the first chart's scale, each chart's first panel titled with names[i].
 * Items are copied unchanged. */
fr_chart *fr_chart_stack(const fr_chart *const *charts, const char *const *names, size_t n,
                         int width_lpx, int height_lpx, const char *title, fr_error *err);

#endif
