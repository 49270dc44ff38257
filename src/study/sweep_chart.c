/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chart of a sweep: key on x in the vehicle's unit, metrics on one or two y axes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/chart.h"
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
    if (fr_sweep_kind_of_si_unit(m->unit, &r.kind))
        r.unit = fr_unit_display(r.kind, fr_vehicle_unit_system(s->base));
    snprintf(r.unit_name, sizeof r.unit_name, "%s",
             r.unit ? r.unit->name : (strcmp(m->unit, "1") == 0 ? "" : m->unit));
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
    if (unit[0])
        snprintf(buf, n, "%s (%s)", names, unit);
    else
        snprintf(buf, n, "%s", names);
}

fr_status fr_sweep_chart(const fr_sweep *s, int width_px, int height_px, double scale,
                         fr_chart **chart_out, fr_error *err)
{
    *chart_out = NULL;
    if (!s->values)
        return fr_error_set(err, FR_ERR_USAGE, "sweep: nothing computed yet");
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
        &(fr_chart_config){.width_px = width_px, .height_px = height_px, .scale = scale,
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
    static const fr_line_style styles[] = {FR_LINE_SOLID, FR_LINE_DASHED, FR_LINE_DOTTED,
                                           FR_LINE_DASH_DOT};
    bool sparse = n1 <= 30;
    for (size_t j = 0; j < n2; j++) {
        for (size_t m = 0; m < s->n_metrics; m++) {
            for (size_t i = 0; i < n1; i++)
                y[i] = to_shown(&sh[m], s->values[(j * n1 + i) * s->n_metrics + m]);
            /* one axis: a colour per metric; a grid: a colour per value of the second key,
             * a line style per metric */
            size_t colour = ax2 ? j : m;
            fr_series_style st = {.color = fr_chart_palette(colour),
                                  .line = ax2 ? styles[m % 4] : (right[m] ? FR_LINE_DASHED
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
             * own value need not be a curve) */
            if (!ax2 && ax->has_vehicle_value && isfinite(s->metrics[m].vehicle_value))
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
