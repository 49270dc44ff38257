/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chart of a sweep: key on x in the vehicle's unit, metrics on one or two y axes. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/chart.h"
#include "flatride/display_units.h"
#include "flatride/numfmt.h"
#include "sweep_private.h"

/* How a metric is shown: its display unit in the vehicle's system (NULL: as exported). */
typedef struct shown {
    fr_unit_kind kind;
    const fr_unit *unit;
    char unit_name[32];
} shown;

static shown metric_shown(const fr_sweep *s, const fr_sweep_metric *m)
{
    shown r = {.kind = FR_KIND_RATIO};
    if (fr_display_unit_kind_of(m->q, &r.kind))
        r.unit = fr_unit_display(r.kind, fr_vehicle_unit_system(s->base));
    snprintf(r.unit_name, sizeof r.unit_name, "%s",
             r.unit ? r.unit->name : m->q->kind == FR_QK_NUMBER ? "" : m->q->si_unit);
    return r;
}

static double to_shown(const shown *sh, double si)
{
    double v = si;
    if (sh->unit && isfinite(si))
        fr_unit_from_si_as(sh->unit, sh->kind, si, &v);
    return v;
}

static double axis_shown(const fr_sweep_axis *a, double si)
{
    double v = si;
    if (a->display_unit && isfinite(si))
        fr_unit_from_si_as(a->display_unit, a->kind, si, &v);
    return v;
}

static void axis_label(const char *names, const char *unit, char *buf, size_t n)
{
    /* A label longer than buf is cut: the axis shows what fits. */
    int len = unit[0] ? snprintf(buf, n, "%s (%s)", names, unit) : snprintf(buf, n, "%s", names);
    if (len < 0 && n)
        buf[0] = '\0';
}

static const fr_line_style grid_styles[] = {FR_LINE_SOLID, FR_LINE_DASHED, FR_LINE_DOTTED,
                                            FR_LINE_DASH_DOT};
enum { GRID_MAX_METRICS = sizeof grid_styles / sizeof grid_styles[0] };

fr_status fr_sweep_chart_check(const fr_sweep *s, fr_error *err)
{
    if (s->n_axes < 2)
        return FR_OK;
    /* a grid: a colour per value of the second key, a line style per metric; beyond the
     * palette or the styles two curves would look alike */
    const fr_sweep_axis *ax2 = &s->axes[1];
    if (ax2->n > FR_PALETTE_SIZE)
        return fr_error_set(err, FR_ERR_USAGE,
                            "sweep chart: a grid draws a curve per value of %s, each in its own "
                            "colour: %zu values, at most %d (give fewer, draw a heat map with "
                            "--map, or write CSV/JSON)",
                            ax2->key, ax2->n, FR_PALETTE_SIZE);
    if (s->n_metrics > GRID_MAX_METRICS)
        return fr_error_set(err, FR_ERR_USAGE,
                            "sweep chart: a grid draws each metric in its own line style: %zu "
                            "metrics, at most %d (chart them separately or write CSV/JSON)",
                            s->n_metrics, (int)GRID_MAX_METRICS);
    return FR_OK;
}

/* The base vehicle's own value of axis a lies within the swept values. */
static bool vehicle_inside(const fr_sweep_axis *a)
{
    if (!a->has_vehicle_value)
        return false;
    double lo = a->si[0], hi = a->si[0];
    for (size_t i = 1; i < a->n; i++) {
        lo = fmin(lo, a->si[i]);
        hi = fmax(hi, a->si[i]);
    }
    return a->vehicle_si >= lo && a->vehicle_si <= hi;
}

fr_status fr_sweep_chart(const fr_sweep *s, int width_lpx, int height_lpx, double scale,
                         fr_chart **chart_out, fr_error *err)
{
    *chart_out = NULL;
    if (!s->values)
        return fr_error_set(err, FR_ERR_USAGE, "sweep: nothing computed yet");
    if (fr_sweep_chart_check(s, err) != FR_OK)
        return err->status;
    const fr_sweep_axis *ax = &s->axes[0];
    const fr_sweep_axis *ax2 = s->n_axes > 1 ? &s->axes[1] : NULL;

    /* y axes by display unit: the first metric's unit on the left, a second on the right */
    shown sh[FR_SWEEP_MAX_METRICS];
    const char *units[2] = {NULL, NULL};
    bool right[FR_SWEEP_MAX_METRICS];
    char names[2][512] = {"", ""};
    for (size_t m = 0; m < s->n_metrics; m++) {
        sh[m] = metric_shown(s, &s->metrics[m]);
        int side = -1;
        for (int k = 0; k < 2; k++)
            if (side < 0 && units[k] && strcmp(units[k], sh[m].unit_name) == 0)
                side = k;
        if (side < 0) {
            side = units[0] ? 1 : 0;
            if (units[side])
                return fr_error_set(err, FR_ERR_USAGE,
                                    "sweep chart: metrics in more than two units (%s, %s, %s); "
                                    "chart them separately or write CSV/JSON",
                                    units[0], units[1], sh[m].unit_name[0] ? sh[m].unit_name : "1");
            units[side] = sh[m].unit_name;
        }
        right[m] = side == 1;
        size_t used = strlen(names[side]);
        snprintf(names[side] + used, sizeof names[side] - used, "%s%s", used ? ", " : "",
                 s->metrics[m].name);
    }

    char title[1024], xl[256], yl[600], y2l[600];
    snprintf(title, sizeof title, "%s swept: %s", ax2 ? "grid" : ax->key,
             fr_vehicle_title(s->base));
    if (ax2)
        snprintf(title, sizeof title, "%s and %s swept: %s", ax->key, ax2->key,
                 fr_vehicle_title(s->base));
    axis_label(ax->key, ax->display_unit ? ax->display_unit->name : "", xl, sizeof xl);
    axis_label(names[0], units[0], yl, sizeof yl);
    axis_label(names[1], units[1] ? units[1] : "", y2l, sizeof y2l);

    fr_chart *c = fr_chart_create(
        &(fr_chart_config){.width_lpx = width_lpx, .height_lpx = height_lpx, .scale = scale,
                           .title = title},
        err);
    if (!c)
        return err->status;
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){.x = {.label = xl}, .y = {.label = yl}, .y2 = {.label = y2l}});

    size_t n1 = ax->n, n2 = ax2 ? ax2->n : 1;
    double *x = malloc(n1 * sizeof *x), *y = malloc(n1 * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        fr_chart_destroy(c);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    for (size_t i = 0; i < n1; i++)
        x[i] = axis_shown(ax, ax->si[i]);
    bool sparse = n1 <= 30;
    for (size_t j = 0; j < n2; j++) {
        for (size_t m = 0; m < s->n_metrics; m++) {
            for (size_t i = 0; i < n1; i++)
                y[i] = to_shown(&sh[m], fr_sweep_value(s, j * n1 + i, m));
            /* one axis: a colour per metric; a grid: a colour per value of the second key,
             * a line style per metric */
            size_t colour = ax2 ? j : m;
            fr_series_style st = {.color = fr_chart_palette(colour),
                                  .line = ax2 ? grid_styles[m] : (right[m] ? FR_LINE_DASHED
                                                                          : FR_LINE_SOLID),
                                  .marker = sparse ? FR_MARKER_CIRCLE : FR_MARKER_NONE,
                                  .marker_size_px = 8, .on_y2 = right[m]};
            char label[400];
            if (ax2) {
                char num[64];
                fr_fmt_sig(ax2->values[j], 4, num, sizeof num);
                snprintf(label, sizeof label, "%s, %s = %s%s%s", s->metrics[m].name, ax2->key,
                         num, ax2->unit_text[0] ? " " : "", ax2->unit_text);
            } else {
                snprintf(label, sizeof label, "%s%s", s->metrics[m].name,
                         right[m] ? " (right axis)" : "");
            }
            fr_panel_add_line(p, label, x, y, n1, &st);
            /* the vehicle's own value on its curve (one key only: on a grid the second key's
             * own value need not be a curve), when the study reaches it: a study away from
             * the vehicle keeps its own axes */
            if (!ax2 && vehicle_inside(ax) && isfinite(s->metrics[m].vehicle_value))
                fr_panel_add_point(p, axis_shown(ax, ax->vehicle_si),
                                   to_shown(&sh[m], s->metrics[m].vehicle_value), NULL,
                                   &(fr_series_style){.color = fr_chart_palette(colour),
                                                      .marker = FR_MARKER_SQUARE,
                                                      .marker_size_px = 16,
                                                      .on_y2 = right[m]});
        }
    }
    if (ax->has_vehicle_value) {
        double bx = axis_shown(ax, ax->vehicle_si), lo = x[0], hi = x[n1 - 1];
        if (lo > hi) {
            double t = lo;
            lo = hi, hi = t;
        }
        if (bx >= lo && bx <= hi) {
            char num[64], label[160];
            fr_fmt_sig(bx, 4, num, sizeof num);
            snprintf(label, sizeof label, "%s: %s%s%s", fr_vehicle_name(s->base), num,
                     ax->display_unit && ax->display_unit->name[0] ? " " : "",
                     ax->display_unit ? ax->display_unit->name : "");
            fr_panel_add_vline(p, bx, label, &(fr_series_style){.line = FR_LINE_DASHED});
        }
    }
    free(x);
    free(y);
    if (fr_chart_status(c, err) != FR_OK) {
        fr_chart_destroy(c);
        return err->status;
    }
    *chart_out = c;
    return FR_OK;
}

/* Viridis at 5 stops, linearly between them: perceptually ordered, colour-blind safe. */
static fr_rgba heat_colour(double t)
{
    static const double stops[5][3] = {
        {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    if (!(t >= 0))
        t = 0;
    if (t > 1)
        t = 1;
    double s = t * 4;
    int i = s >= 4 ? 3 : (int)s;
    double f = s - i;
    fr_rgba c = {0, 0, 0, 255};
    c.r = (uint8_t)lround(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]));
    c.g = (uint8_t)lround(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]));
    c.b = (uint8_t)lround(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]));
    return c;
}

/* Cell edges of value i of a sorted or reversed axis: halfway to the neighbours. */
static void cell_edges(const double *v, size_t n, size_t i, double *lo, double *hi)
{
    double left = i > 0 ? (v[i - 1] + v[i]) / 2 : v[0] - (n > 1 ? (v[1] - v[0]) / 2 : 0.5);
    double right = i + 1 < n ? (v[i] + v[i + 1]) / 2
                             : v[n - 1] + (n > 1 ? (v[n - 1] - v[n - 2]) / 2 : 0.5);
    *lo = fmin(left, right);
    *hi = fmax(left, right);
}

fr_status fr_sweep_chart_map(const fr_sweep *s, int width_lpx, int height_lpx, double scale,
                             fr_chart **chart_out, fr_error *err)
{
    *chart_out = NULL;
    if (!s->values)
        return fr_error_set(err, FR_ERR_USAGE, "sweep: nothing computed yet");
    if (s->n_axes != 2 || s->n_metrics != 1)
        return fr_error_set(err, FR_ERR_USAGE,
                            "--map draws one metric over a grid of two keys (%zu keys, %zu "
                            "metrics given)",
                            s->n_axes, s->n_metrics);
    const fr_sweep_axis *ax = &s->axes[0], *ay = &s->axes[1];
    const fr_sweep_metric *m = &s->metrics[0];
    shown sh = metric_shown(s, m);
    size_t nx = ax->n, ny = ay->n;
    double lo = INFINITY, hi = -INFINITY;
    for (size_t p = 0; p < nx * ny; p++) {
        double v = to_shown(&sh, fr_sweep_value(s, p, 0));
        if (isfinite(v)) {
            lo = fmin(lo, v);
            hi = fmax(hi, v);
        }
    }
    if (!(lo <= hi))
        return fr_error_set(err, FR_ERR_INPUT, "sweep: every point is a gap; nothing to map");
    double span = hi > lo ? hi - lo : 1;

    char title[1024], xl[256], yl[256], bl[256];
    snprintf(title, sizeof title, "%s over %s and %s: %s", m->name, ax->key, ay->key,
             fr_vehicle_title(s->base));
    axis_label(ax->key, ax->display_unit ? ax->display_unit->name : "", xl, sizeof xl);
    axis_label(ay->key, ay->display_unit ? ay->display_unit->name : "", yl, sizeof yl);
    axis_label(m->name, sh.unit_name, bl, sizeof bl);
    double *xv = nx && ny ? malloc(nx * sizeof *xv) : NULL;
    double *yv = xv ? malloc(ny * sizeof *yv) : NULL;
    if (!xv || !yv) {
        free(xv);
        free(yv);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    for (size_t i = 0; i < nx; i++)
        xv[i] = axis_shown(ax, ax->si[i]);
    for (size_t j = 0; j < ny; j++)
        yv[j] = axis_shown(ay, ay->si[j]);
    /* the axes span the grid's cells exactly: the map fills its plot */
    double x_lo, x_hi, y_lo, y_hi, lo_edge, hi_edge;
    cell_edges(xv, nx, 0, &x_lo, &x_hi);
    cell_edges(xv, nx, nx - 1, &lo_edge, &hi_edge);
    x_lo = fmin(x_lo, lo_edge), x_hi = fmax(x_hi, hi_edge);
    cell_edges(yv, ny, 0, &y_lo, &y_hi);
    cell_edges(yv, ny, ny - 1, &lo_edge, &hi_edge);
    y_lo = fmin(y_lo, lo_edge), y_hi = fmax(y_hi, hi_edge);
    fr_chart *c = fr_chart_create(
        &(fr_chart_config){.width_lpx = width_lpx, .height_lpx = height_lpx, .scale = scale,
                           .title = title},
        err);
    if (!c) {
        free(xv);
        free(yv);
        return err->status;
    }
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){.x = {.label = xl, .grid = FR_GRID_NONE, .min = x_lo, .max = x_hi},
                            .y = {.label = yl, .grid = FR_GRID_NONE, .min = y_lo, .max = y_hi},
                            .legend = FR_LEGEND_NONE});
    for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++) {
            double v = to_shown(&sh, fr_sweep_value(s, j * nx + i, 0));
            if (!isfinite(v))
                continue; /* a gap stays blank */
            double x0, x1, y0, y1;
            cell_edges(xv, nx, i, &x0, &x1);
            cell_edges(yv, ny, j, &y0, &y1);
            double px[4] = {x0, x1, x1, x0}, py[4] = {y0, y0, y1, y1};
            /* an outline in the fill's colour closes the anti-aliased seams between cells */
            fr_rgba colour = heat_colour((v - lo) / span);
            fr_panel_add_polygon(p, px, py, 4,
                                 &(fr_shape_style){.fill = colour, .stroke = colour,
                                                   .width_lpx = 1.5f});
        }
    /* the vehicle's own point only inside the study: a study away from it keeps the map's
     * own extent */
    if (vehicle_inside(ax) && vehicle_inside(ay))
        fr_panel_add_point(p, axis_shown(ax, ax->vehicle_si), axis_shown(ay, ay->vehicle_si),
                           fr_vehicle_name(s->base),
                           &(fr_series_style){.color = {255, 255, 255, 255},
                                              .marker = FR_MARKER_CROSS,
                                              .marker_size_px = 18});
    /* the colour scale: a thin panel below, the metric on its x axis */
    fr_panel *bar = fr_chart_add_panel(
        c, &(fr_panel_spec){.height_weight = 0.12, .x = {.label = bl, .min = lo, .max = lo + span},
                            .y = {.hidden = true, .min = 0, .max = 1},
                            .legend = FR_LEGEND_NONE});
    enum { STEPS = 64 };
    for (int k = 0; k < STEPS; k++) {
        double a = lo + span * k / STEPS, b = lo + span * (k + 1) / STEPS;
        double px[4] = {a, b, b, a}, py[4] = {0, 0, 1, 1};
        fr_rgba colour = heat_colour((k + 0.5) / STEPS);
        fr_panel_add_polygon(bar, px, py, 4,
                             &(fr_shape_style){.fill = colour, .stroke = colour,
                                               .width_lpx = 1.5f});
    }
    free(xv);
    free(yv);
    if (fr_chart_status(c, err) != FR_OK) {
        fr_chart_destroy(c);
        return err->status;
    }
    *chart_out = c;
    return FR_OK;
}
