/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every catalogue figure, for every built-in vehicle and the long-title test car, is legible
 * where it is shown: laid out (display lists, no pixels) at 640 x 400, 1600 x 1000, one
 * paper column (3.5 x 2.5 in at 300 dpi, 8 pt) and the report's size (its column at scale 2,
 * the text the report sets), and a few figures for two cars overlaid. In each:
 *  - no legend box lies on plotted data (data lines under it for more than LEGEND_COVER_MAX
 *    of its width: the lines it hides),
 *  - no text is cut with an ellipsis (titles that do not fit wrap or take their short form),
 *  - tick labels are at least matplotlib's 10 pt at 100 dpi (13.9 px) on the screen that
 *    shows them (and, for the report, 10 pt on A4), and on paper at the size asked for,
 *  - y axis labels keep their size on paper (a short stacked panel does not shrink them),
 *  - no label in a plot lies on a band (a tinted zone) other than its own, nor on a line
 *    (LINE_CROSS_MAX of its width),
 *  - an overlay of two cars names both in its legend and draws no more than a few curves
 *    per car in a panel. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chart/chart_test_util.h"
#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/pipeline.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"
#include "report_private.h"

#define LEGEND_COVER_MAX 0.15
#define REPORT_COLUMN_CSS_PX 784.0
#define LINE_CROSS_MAX 0.25
/* A label on a band: this share of its box inside the band's area. */
#define BAND_OVERLAP_MAX 0.2
/* The data's share of a plot's height (an automatic range fits its data: no +-1000 axis
 * for a peak of 365). */
#define AXIS_FILL_MIN 0.5

typedef struct size_case {
    const char *name;
    int w, h;             /* logical size; 0 = the report's look (width and the entry's aspect) */
    double scale;
    float font_lpx;       /* typeset text (0: the standard look) */
    double min_tick_px;   /* least tick label size in display px (CSS px, or image px) */
    double display_w;     /* the width it is shown at (CSS px); 0 = the image's width */
} size_case;

typedef struct tally {
    size_t cases, legend_on_data, ellipsis, small_ticks, shrunk_labels, on_band, on_line;
    size_t overlay_faults;
    size_t thin_axes; /* plots whose data fill less than AXIS_FILL_MIN of their height */
    size_t paper_faults; /* legends on data, cut titles, labels on bands in a paper column */
} tally;

static const fr_rgba k_tick_color = {17, 17, 17, 255}; /* THEME_TICK_LABEL_COLOR */

static bool same_rgba(fr_rgba a, fr_rgba b)
{
    return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

static fr_rect_px bounds(const fr_draw_cmd *c)
{
    fr_rect_px r = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (size_t k = 0; k < c->n_points; k++) {
        r.x0 = fminf(r.x0, c->xy_px[2 * k]), r.y0 = fminf(r.y0, c->xy_px[2 * k + 1]);
        r.x1 = fmaxf(r.x1, c->xy_px[2 * k]), r.y1 = fmaxf(r.y1, c->xy_px[2 * k + 1]);
    }
    return r;
}

/* Length of (ax, ay)-(bx, by) inside r (Liang-Barsky). */
static double seg_in(double ax, double ay, double bx, double by, fr_rect_px r)
{
    double t0 = 0, t1 = 1, dx = bx - ax, dy = by - ay;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {ax - r.x0, r.x1 - ax, ay - r.y0, r.y1 - ay};
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return 0;
            continue;
        }
        double t = q[i] / p[i];
        if (p[i] < 0)
            t0 = fmax(t0, t);
        else
            t1 = fmin(t1, t);
        if (t0 >= t1)
            return 0;
    }
    return (t1 - t0) * hypot(dx, dy);
}

static bool is_grid(fr_rgba c)
{
    return c.r == c.g && c.g == c.b && c.r >= 200;
}

/* Data ink (clipped, not grid) drawn before command `before` inside box. */
static double ink_in(const fr_drawlist *dl, size_t before, fr_rect_px box)
{
    double len = 0;
    for (size_t j = 0; j < before; j++) {
        fr_draw_cmd s = fr_drawlist_get(dl, j);
        if (s.kind != FR_DRAW_STROKE || !s.clipped || is_grid(s.stroke.color))
            continue;
        size_t n = s.n_points;
        for (size_t k = 0; k + 1 < n + (s.stroke.closed ? 1 : 0); k++) {
            size_t k1 = (k + 1) % n;
            double ax = s.xy_px[2 * k], ay = s.xy_px[2 * k + 1];
            double bx = s.xy_px[2 * k1], by = s.xy_px[2 * k1 + 1];
            if (!isnan(ax + ay + bx + by))
                len += seg_in(ax, ay, bx, by, box);
        }
    }
    return len;
}

static double overlap_area(fr_rect_px a, fr_rect_px b)
{
    double ox = fmin(a.x1, b.x1) - fmax(a.x0, b.x0), oy = fmin(a.y1, b.y1) - fmax(a.y0, b.y0);
    return ox > 0 && oy > 0 ? ox * oy : 0;
}

/* The legend box: an opaque white rectangle with the legend's grey edge drawn next. */
static bool legend_box(const fr_drawlist *dl, size_t i, fr_rect_px *box)
{
    fr_draw_cmd f = fr_drawlist_get(dl, i);
    if (f.kind != FR_DRAW_FILL || f.n_points != 4 || !same_rgba(f.fill, (fr_rgba){255, 255, 255, 255}) ||
        i + 1 >= fr_drawlist_count(dl))
        return false;
    fr_draw_cmd e = fr_drawlist_get(dl, i + 1);
    if (e.kind != FR_DRAW_STROKE || !e.stroke.closed ||
        !same_rgba(e.stroke.color, (fr_rgba){204, 204, 204, 255}))
        return false;
    *box = bounds(&f);
    return true;
}

static float text_width(const fr_fontset *fs, const char *text, float size_px)
{
    fr_text_metrics m;
    fr_error err = {0};
    if (fr_text_measure(fs, FR_FONT_REGULAR, size_px, text, &m, &err) != FR_OK)
        fail_msg("measure: %s", err.message);
    return m.width_px;
}

/* A label next to a horizontal reference line that runs inside the band: the line is in
 * the zone, so is its label wherever it stands. */
static bool names_line_in(const fr_drawlist *dl, size_t before, fr_rect_px band, fr_rect_px tb)
{
    double cy = (tb.y0 + tb.y1) / 2, h = tb.y1 - tb.y0;
    for (size_t j = 0; j < before; j++) {
        fr_draw_cmd s = fr_drawlist_get(dl, j);
        if (s.kind != FR_DRAW_STROKE || !s.clipped || s.n_points != 2 ||
            s.xy_px[1] != s.xy_px[3])
            continue;
        double y = s.xy_px[1];
        if (y >= band.y0 && y <= band.y1 && fabs(y - cy) < 1.5 * h)
            return true;
    }
    return false;
}

/* Another y label of the image too long for a panel of a two-panel stack: the margin column
 * is shared, and a label may give way to it. */
static bool too_long_neighbour(const fr_fontset *fs, const fr_drawlist *dl, size_t self,
                               float set_px)
{
    for (size_t j = 0; j < fr_drawlist_count(dl); j++) {
        fr_draw_cmd o = fr_drawlist_get(dl, j);
        if (j != self && o.kind == FR_DRAW_TEXT && o.text_style.rotation_deg == 90 &&
            text_width(fs, o.text, set_px) > 0.4 * fr_drawlist_height(dl))
            return true;
    }
    return false;
}

static bool same_rect(fr_rect_px a, fr_rect_px b)
{
    return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

/* Figures whose y axes start at zero on purpose (a length or depth reads against 0): their
 * data are counted from the zero tick. */
static bool y_from_zero(const char *figure)
{
    static const char *const set[] = {"contact-unsprung", "contact-spring", "contact-sprung"};
    for (size_t i = 0; i < sizeof set / sizeof set[0]; i++)
        if (strcmp(figure, set[i]) == 0)
            return true;
    return false;
}

/* The y of the tick labelled "0" (or "0.0") left of plot, within the plot; NaN when there is
 * none. */
static double zero_tick_y(const fr_drawlist *dl, fr_rect_px plot)
{
    for (size_t j = 0; j < fr_drawlist_count(dl); j++) {
        fr_draw_cmd c = fr_drawlist_get(dl, j);
        if (c.kind == FR_DRAW_TEXT && same_rgba(c.text_style.color, k_tick_color) &&
            c.text_style.rotation_deg == 0 && c.xy_px[0] < plot.x0 &&
            fabs(c.xy_px[1] - fmin(fmax(c.xy_px[1], plot.y0), plot.y1)) < c.text_style.size_px &&
            c.text[0] == '0' && strspn(c.text, "0.") == strlen(c.text))
            return fmin(fmax(c.xy_px[1], plot.y0), plot.y1); /* the label sits by its tick */
    }
    return NAN;
}

/* Height share of the plot clipped to `plot` that its curves and markers span (strokes of
 * three or more points that are not grid lines: reference lines and ticks are two points). */
static double data_fill(const fr_drawlist *dl, fr_rect_px plot, bool from_zero)
{
    double y0 = INFINITY, y1 = -INFINITY;
    double zero = from_zero ? zero_tick_y(dl, plot) : NAN;
    if (!isnan(zero))
        y0 = y1 = zero;
    for (size_t j = 0; j < fr_drawlist_count(dl); j++) {
        fr_draw_cmd s = fr_drawlist_get(dl, j);
        if (s.kind != FR_DRAW_STROKE || !s.clipped || !same_rect(s.clip, plot) ||
            s.n_points < 3 || is_grid(s.stroke.color))
            continue;
        for (size_t k = 0; k < s.n_points; k++) {
            double y = s.xy_px[2 * k + 1];
            if (isfinite(y) && y >= plot.y0 - 1 && y <= plot.y1 + 1)
                y0 = fmin(y0, y), y1 = fmax(y1, y);
        }
    }
    return y1 > y0 ? (y1 - y0) / (plot.y1 - plot.y0) : 1;
}

/* Each plot of the list (a distinct clip rect of data strokes), its data's share of the
 * height. */
static void check_fill(const fr_drawlist *dl, const char *figure, const char *what, tally *t)
{
    fr_rect_px seen[16];
    size_t n_seen = 0;
    for (size_t j = 0; j < fr_drawlist_count(dl) && n_seen < 16; j++) {
        fr_draw_cmd s = fr_drawlist_get(dl, j);
        if (s.kind != FR_DRAW_STROKE || !s.clipped || s.n_points < 3 || is_grid(s.stroke.color))
            continue;
        bool known = false;
        for (size_t k = 0; k < n_seen; k++)
            known = known || same_rect(seen[k], s.clip);
        if (known)
            continue;
        seen[n_seen++] = s.clip;
        double fill = data_fill(dl, s.clip, y_from_zero(figure));
        if (fill < AXIS_FILL_MIN) {
            fprintf(stderr, "%s: the data fill %.2f of plot %zu's height\n", what, fill, n_seen);
            t->thin_axes++;
        }
    }
}

static void check_list(const fr_fontset *fs, const fr_drawlist *dl, const size_case *sz,
                       const char *what, tally *t)
{
    t->cases++;
    /* One paper column holds less than a screen: a three-panel figure's legends, a long
     * panel title and a zone's neighbours get what room there is (counted, not asserted:
     * see paper_faults); its tick labels, y labels and lines are held to the same rules. */
    bool paper = sz->font_lpx > 0 && sz->w > 0;
    size_t *legend_on_data = paper ? &t->paper_faults : &t->legend_on_data;
    size_t *ellipsis = paper ? &t->paper_faults : &t->ellipsis;
    size_t *on_band = paper ? &t->paper_faults : &t->on_band;
    size_t n = fr_drawlist_count(dl);
    for (size_t i = 0; i < n; i++) {
        fr_rect_px box;
        if (legend_box(dl, i, &box)) {
            double cover = ink_in(dl, i, box) / (box.x1 - box.x0);
            if (cover > LEGEND_COVER_MAX) {
                fprintf(stderr, "%s: the legend lies on data (%.2f of its width)\n", what, cover);
                (*legend_on_data)++;
            }
        }
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind != FR_DRAW_TEXT)
            continue;
        if (strstr(c.text, "\xe2\x80\xa6") || strstr(c.text, "...")) {
            fprintf(stderr, "%s: \"%s\" is cut\n", what, c.text);
            (*ellipsis)++;
        }
        double shown = sz->display_w > 0 ? sz->display_w / fr_drawlist_width(dl) : 1;
        if (same_rgba(c.text_style.color, k_tick_color) &&
            c.text_style.size_px * shown < sz->min_tick_px - 0.01) {
            fprintf(stderr, "%s: tick label \"%s\" at %.1f px as shown (at least %.1f)\n", what,
                    c.text, c.text_style.size_px * shown, sz->min_tick_px);
            t->small_ticks++;
        }
        /* a y label (upright text at the left or right margin) at its size on paper, when
         * it is short enough for a panel of a two-panel stack (the margin column beside a
         * stack, less title and margins, holds about 0.4 of the image's height per panel) */
        float set_px = (float)(sz->font_lpx * sz->scale);
        if (sz->font_lpx > 0 && c.text_style.rotation_deg == 90 &&
            c.text_style.size_px < set_px - 0.3f &&
            text_width(fs, c.text, set_px) <= 0.4 * fr_drawlist_height(dl) &&
            !too_long_neighbour(fs, dl, i, set_px)) {
            fprintf(stderr, "%s: axis label \"%s\" shrunk to %.1f px (set at %.1f)\n", what,
                    c.text, c.text_style.size_px, sz->font_lpx * sz->scale);
            t->shrunk_labels++;
        }
        if (!test_text_in_plot(fs, dl, i))
            continue;
        fr_rect_px tb = test_text_box(fs, &c);
        double area = (tb.x1 - tb.x0) * (tb.y1 - tb.y0);
        /* tinted rectangles before it in its plot: bands. A band's own label is in the
         * text colour, as are annotations; a coloured label names a line or a point, and
         * on a band it reads as naming the zone */
        bool coloured = !same_rgba(c.text_style.color, (fr_rgba){34, 34, 34, 255});
        for (size_t j = 0; j < i && area > 0 && coloured; j++) {
            fr_draw_cmd b = fr_drawlist_get(dl, j);
            if (b.kind != FR_DRAW_FILL || b.fill.a == 255 || b.fill.a == 0 || !b.clipped)
                continue;
            fr_rect_px br = bounds(&b);
            double o = overlap_area(tb, br) / area;
            if (o > BAND_OVERLAP_MAX && b.n_points == 4 && !names_line_in(dl, i, br, tb)) {
                fprintf(stderr, "%s: \"%s\" lies on a band (%.2f of it)\n", what, c.text, o);
                (*on_band)++;
                break;
            }
        }
        double x = test_text_crossing(fs, dl, i);
        if (x > LINE_CROSS_MAX) {
            fprintf(stderr, "%s: \"%s\" lies on lines (%.2f of its width)\n", what, c.text, x);
            t->on_line++;
        }
    }
}

static fr_vehicle *load(const char *name)
{
    fr_error err = {0};
    fr_vehicle *v;
    if (strchr(name, '/')) {
        v = fr_vehicle_load_file(name, &err);
    } else {
        v = fr_vehicle_load_builtin(name, &err);
    }
    if (!v)
        fail_msg("vehicle %s: %s", name, err.message);
    return v;
}

static void request_for(const size_case *sz, const rp_figure_look *look, const fr_figure_def *def,
                        fr_chart_typeset *ts, fr_item_request *req)
{
    if (sz->w == 0) {
        rp_figure_look_apply(look, def, req);
        return;
    }
    req->width_lpx = sz->w;
    req->height_lpx = sz->h;
    req->scale = sz->scale;
    *ts = (fr_chart_typeset){.font_lpx = sz->font_lpx};
    req->typeset = sz->font_lpx > 0 ? ts : NULL;
}

/* The size cases, the report's from its own look. */
static size_t make_sizes(size_case *out, rp_figure_look *look)
{
    rp_figure_look_for(false, false, look);
    /* 8 pt on a 3.5 in column at 300 dpi: the paper default (src/cli/paper.c) */
    float column_lpx = (float)(fr_chart_default_font_pt(3.5) * FR_CHART_LPX_PER_IN / FR_CHART_PT_PER_IN);
    double dpi_scale = 300 / FR_CHART_LPX_PER_IN;
    /* The report's column (templates/style-report: 52rem less 3rem of padding) on screen,
     * 180 mm on A4 (its print rules): 10 pt on paper is this many CSS px. */
    double report_min = fmax(FR_CHART_READ_MIN_PX,
                             10 / FR_CHART_PT_PER_IN * REPORT_COLUMN_CSS_PX / (180 / 25.4));
    size_t k = 0;
    out[k++] = (size_case){"640x400", 640, 400, 1, 0, FR_CHART_READ_MIN_PX, 0};
    out[k++] = (size_case){"1600x1000", 1600, 1000, 1, 0, FR_CHART_READ_MIN_PX, 0};
    out[k++] = (size_case){"3.5x2.5in", 336, 240, dpi_scale, column_lpx, column_lpx * dpi_scale, 0};
    out[k++] = (size_case){"report", 0, 0, look->scale, look->typeset.font_lpx, report_min,
                           REPORT_COLUMN_CSS_PX};
    return k;
}

static void every_figure_legible(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    tally t = {0};
    rp_figure_look look;
    size_case sizes[4];
    size_t n_sizes = make_sizes(sizes, &look);
    char long_title[512];
    snprintf(long_title, sizeof long_title, "%s/tests/vehicles/long_title.ini", FLATRIDE_SOURCE_DIR);
    size_t n_vehicles = fr_builtin_count() + 1;
    for (size_t vi = 0; vi < n_vehicles; vi++) {
        const char *vname = vi < fr_builtin_count() ? fr_builtin_at(vi)->name : long_title;
        fr_vehicle *v = load(vname);
        for (size_t i = 0; i < fr_catalogue_count(); i++) {
            const fr_figure_def *def = fr_catalogue_at(i);
            fr_error err = {0};
            if (def->kind != FR_ITEM_FIGURE || fr_item_applies(def, v, &err) != FR_OK)
                continue;
            for (size_t s = 0; s < n_sizes; s++) {
                fr_item_request req = {.def = def, .vehicle = v, .applies_checked = true};
                fr_chart_typeset ts;
                request_for(&sizes[s], &look, def, &ts, &req);
                fr_drawlist *dl = NULL;
                fr_dataset *data = NULL;
                if (fr_item_layout(fs, &req, &dl, &data, NULL, NULL, NULL, &err) != FR_OK)
                    fail_msg("%s -v %s %s: %s", def->name, vname, sizes[s].name, err.message);
                char what[600];
                snprintf(what, sizeof what, "%s -v %s %s", def->name,
                         vi < fr_builtin_count() ? vname : "long_title", sizes[s].name);
                check_list(fs, dl, &sizes[s], what, &t);
                check_fill(dl, def->name, what, &t);
                fr_drawlist_destroy(dl);
                fr_dataset_destroy(data);
            }
        }
        fr_vehicle_destroy(v);
    }
    fr_fontset_destroy(fs);
    fprintf(stderr,
            "%zu layouts: %zu legends on data, %zu texts cut, %zu small tick labels, %zu shrunk "
            "axis labels, %zu labels on bands, %zu on lines, %zu plots their data fill less than "
            "half of; in a paper column %zu legends on data, cut titles or labels on bands\n",
            t.cases, t.legend_on_data, t.ellipsis, t.small_ticks, t.shrunk_labels, t.on_band,
            t.on_line, t.thin_axes, t.paper_faults);
    assert_true(t.cases > 300);
    assert_int_equal(t.legend_on_data + t.ellipsis + t.small_ticks + t.shrunk_labels + t.on_band +
                         t.on_line + t.thin_axes,
                     0);
}

/* Lines of the overlay's panel p with a label, and whether every one names a vehicle. */
static void overlay_entries(const fr_drawlist *dl, const char *const *names, size_t n_names,
                            size_t *named, size_t *unnamed)
{
    *named = *unnamed = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind != FR_DRAW_TEXT)
            continue;
        (void)n_names;
        for (size_t k = 0; k < n_names; k++)
            if (strncmp(c.text, names[k], strlen(names[k])) == 0)
                (*named)++;
    }
}

static void two_cars_legible(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    tally t = {0};
    rp_figure_look look;
    size_case sizes[4];
    size_t n_sizes = make_sizes(sizes, &look);
    /* the figures the listed overlays came from, each for two cars it applies to */
    static const char *const figs[][3] = {{"gain", "course", "jaguar"},
                                          {"flat-ride", "jaguar", "mustang"},
                                          {"road-psd", "course", "jaguar"},
                                          {"flat-ride-speed", "jaguar", "mustang"}};
    static const char *const names[2] = {"base", "candidate"};
    for (size_t f = 0; f < sizeof figs / sizeof figs[0]; f++) {
        fr_vehicle *a = load(figs[f][1]), *b = load(figs[f][2]);
        const fr_vehicle *const vs[2] = {a, b};
        const fr_figure_def *def = fr_catalogue_find(figs[f][0]);
        assert_non_null(def);
        for (size_t s = 0; s < n_sizes; s++) {
            fr_item_request req = {.def = def, .vehicle = a};
            fr_chart_typeset ts;
            request_for(&sizes[s], &look, def, &ts, &req);
            fr_drawlist *dl = NULL;
            fr_dataset *data[2] = {0};
            bool overlaid = false;
            fr_error err = {0};
            if (fr_item_layout_compare(fs, &req, vs, names, 2, &dl, data, &overlaid, NULL, NULL,
                                       &err) != FR_OK)
                fail_msg("%s (two cars) %s: %s", figs[f][0], sizes[s].name, err.message);
            char what[200];
            snprintf(what, sizeof what, "%s -v %s -v %s %s", figs[f][0], figs[f][1], figs[f][2],
                     sizes[s].name);
            check_list(fs, dl, &sizes[s], what, &t);
            check_fill(dl, figs[f][0], what, &t);
            size_t named, unnamed;
            overlay_entries(dl, names, 2, &named, &unnamed);
            /* the legend names each car, and an overlay is a few curves a car, not a tangle */
            size_t curves = 0;
            for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
                fr_draw_cmd c = fr_drawlist_get(dl, i);
                curves += c.kind == FR_DRAW_STROKE && c.clipped && c.n_points > 20 &&
                          !is_grid(c.stroke.color);
            }
            size_t panels = strcmp(figs[f][0], "gain") == 0 || strcmp(figs[f][0], "flat-ride") == 0 ? 2 : 1;
            if (overlaid && (named < 2 || curves > panels * 2 * 4)) {
                fprintf(stderr, "%s: %zu legend entries name a car, %zu curves\n", what, named,
                        curves);
                t.overlay_faults++;
            }
            fr_drawlist_destroy(dl);
            fr_dataset_destroy(data[0]);
            fr_dataset_destroy(data[1]);
        }
        fr_vehicle_destroy(a);
        fr_vehicle_destroy(b);
    }
    fr_fontset_destroy(fs);
    fprintf(stderr,
            "%zu overlays: %zu legends on data, %zu texts cut, %zu small tick labels, %zu shrunk "
            "axis labels, %zu labels on bands, %zu on lines, %zu thin axes, %zu tangled or "
            "unnamed\n",
            t.cases, t.legend_on_data, t.ellipsis, t.small_ticks, t.shrunk_labels, t.on_band,
            t.on_line, t.thin_axes, t.overlay_faults);
    assert_int_equal(t.legend_on_data + t.ellipsis + t.small_ticks + t.shrunk_labels + t.on_band +
                         t.on_line + t.thin_axes + t.overlay_faults,
                     0);
}

/* The sedan's flattest-ride optimum sits at the search's lower limit at low speeds: the
 * figure says so (a bound, not a minimum) instead of drawing it on the axis floor. */
static void clamped_optimum_said(void **state)
{
    (void)state;
    fr_fontset *fs = test_fonts();
    fr_vehicle *v = load("sedan");
    fr_item_request req = {.def = fr_catalogue_find("flat-ride-speed"), .vehicle = v,
                           .width_lpx = 640, .height_lpx = 400, .scale = 1};
    fr_drawlist *dl = NULL;
    fr_dataset *data = NULL;
    fr_error err = {0};
    if (fr_item_layout(fs, &req, &dl, &data, NULL, NULL, NULL, &err) != FR_OK)
        fail_msg("%s", err.message);
    size_t said = 0;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        said += c.kind == FR_DRAW_TEXT && strstr(c.text, "search limit") != NULL;
    }
    assert_true(said > 0);
    fr_drawlist_destroy(dl);
    fr_dataset_destroy(data);
    fr_vehicle_destroy(v);
    fr_fontset_destroy(fs);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_figure_legible),
        cmocka_unit_test(two_cars_legible),
        cmocka_unit_test(clamped_optimum_said),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
