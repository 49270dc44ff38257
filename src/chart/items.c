/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Series, bands, reference lines, points and annotations: copied, checked, surveyed for
 * undrawable values (warnings). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chart_internal.h"
#include "theme.h"

static fr_rgba next_palette(fr_panel *p)
{
    return fr_chart_palette(p->palette_next++);
}

static fr_status check_series_style(fr_panel *p, const char *what, const fr_series_style *s)
{
    if (!(s->width_lpx >= 0) || !(s->width_lpx <= 1000) || !(s->marker_size_px >= 0) ||
        !(s->marker_size_px <= 1000) || s->marker_every < 0 || s->line < FR_LINE_SOLID ||
        s->line > FR_LINE_NONE || s->marker < FR_MARKER_NONE || s->marker > FR_MARKER_CROSS)
        return fr_error_set(&p->chart->err, FR_ERR_INPUT, "panel %d: %s: invalid style", p->index,
                            what);
    return FR_OK;
}

/* Count what a point series can draw; warn about dropped values; mark skipped. */
static void survey_points(fr_panel *p, chart_item *it, const char *what, const double *x,
                          const double *y, const double *y_hi, size_t n)
{
    fr_scale xs = p->spec.x.scale, ys = chart_y_scale(p, it->on_y2);
    size_t drawable = 0, nonpos = 0, nonfinite = 0;
    for (size_t i = 0; i < n; i++) {
        bool fin = isfinite(x[i]) && isfinite(y[i]) && (!y_hi || isfinite(y_hi[i]));
        if (!fin) {
            nonfinite++;
            continue;
        }
        if (chart_drawable_value(x[i], xs) && chart_drawable_value(y[i], ys) &&
            (!y_hi || chart_drawable_value(y_hi[i], ys)))
            drawable++;
        else
            nonpos++;
    }
    if (nonpos > 0)
        chart_warn(p->chart,
                   "panel %d: %s '%s': %zu point%s with non-positive values on a log axis dropped",
                   p->index, what, chart_name_of(it->label), nonpos, nonpos == 1 ? "" : "s");
    if (drawable == 0) {
        it->skipped = true;
        chart_warn(p->chart, "panel %d: %s '%s' has no drawable point (%s); skipped", p->index,
                   what, chart_name_of(it->label),
                   nonpos == 0 ? "all values NaN or infinite"
                               : "no finite positive values on the log axis");
    }
}

fr_status fr_panel_add_line(fr_panel *panel, const char *label, const double *x, const double *y,
                            size_t n, const fr_series_style *style)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (n == 0)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: series '%s' is empty",
                            panel->index, chart_name_of(label));
    if (!x || !y)
        return fr_error_set(&chart->err, FR_ERR_USAGE, "panel %d: series '%s' has no data",
                            panel->index, chart_name_of(label));
    fr_series_style s = style ? *style : (fr_series_style){0};
    if (check_series_style(panel, "series", &s))
        return chart->err.status;
    chart_item *it = chart_new_item(panel, ITEM_LINE, label);
    if (!it)
        return chart->err.status;
    it->n = n;
    it->x = chart_dup_doubles(x, n);
    it->y = chart_dup_doubles(y, n);
    if (!it->x || !it->y)
        return chart_nomem(chart);
    if (s.color.a == 0)
        s.color = next_palette(panel);
    it->series = s;
    it->on_y2 = s.on_y2;
    survey_points(panel, it, "series", x, y, NULL, n);
    return chart->err.status;
}

static fr_status check_fill_style(fr_panel *p, const fr_fill_style *s)
{
    if (!(s->outline_width_px >= 0) || !(s->outline_width_px <= 1000))
        return fr_error_set(&p->chart->err, FR_ERR_INPUT, "panel %d: band: invalid style",
                            p->index);
    return FR_OK;
}

static fr_fill_style resolve_fill(fr_panel *p, const fr_fill_style *style)
{
    fr_fill_style s = style ? *style : (fr_fill_style){0};
    if (s.color.a == 0) {
        s.color = next_palette(p);
        s.color.a = 64;
    }
    return s;
}

fr_status fr_panel_add_band(fr_panel *panel, const char *label, const double *x, const double *y_lo,
                            const double *y_hi, size_t n, const fr_fill_style *style)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (n == 0)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: band '%s' is empty", panel->index,
                            chart_name_of(label));
    if (!x || !y_lo || !y_hi)
        return fr_error_set(&chart->err, FR_ERR_USAGE, "panel %d: band '%s' has no data",
                            panel->index, chart_name_of(label));
    if (style && check_fill_style(panel, style))
        return chart->err.status;
    chart_item *it = chart_new_item(panel, ITEM_BAND, label);
    if (!it)
        return chart->err.status;
    it->n = n;
    it->x = chart_dup_doubles(x, n);
    it->y = chart_dup_doubles(y_lo, n);
    it->y_hi = chart_dup_doubles(y_hi, n);
    if (!it->x || !it->y || !it->y_hi)
        return chart_nomem(chart);
    it->fill = resolve_fill(panel, style);
    it->on_y2 = it->fill.on_y2;
    survey_points(panel, it, "band", x, y_lo, y_hi, n);
    return chart->err.status;
}

static fr_status add_span(fr_panel *panel, chart_item_kind kind, double v0, double v1,
                          const char *label, const fr_fill_style *style)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    const char *what = kind == ITEM_HBAND ? "horizontal band" : "vertical band";
    if (!isfinite(v0) || !isfinite(v1))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: %s '%s': bounds %g..%g are "
                            "not finite",
                            panel->index, what, chart_name_of(label), v0, v1);
    if (style && check_fill_style(panel, style))
        return chart->err.status;
    chart_item *it = chart_new_item(panel, kind, label);
    if (!it)
        return chart->err.status;
    it->v[0] = fmin(v0, v1);
    it->v[1] = fmax(v0, v1);
    it->fill = resolve_fill(panel, style);
    it->on_y2 = kind == ITEM_HBAND && it->fill.on_y2;
    fr_scale sc = kind == ITEM_HBAND ? chart_y_scale(panel, it->on_y2) : panel->spec.x.scale;
    if (sc == FR_SCALE_LOG10 && !(it->v[1] > 0)) {
        it->skipped = true;
        chart_warn(chart, "panel %d: %s '%s' lies at or below 0 on a log axis; skipped",
                   panel->index, what, chart_name_of(label));
    }
    return chart->err.status;
}

fr_status fr_panel_add_hband(fr_panel *panel, double y0, double y1, const char *label,
                             const fr_fill_style *style)
{
    return add_span(panel, ITEM_HBAND, y0, y1, label, style);
}

fr_status fr_panel_add_vband(fr_panel *panel, double x0, double x1, const char *label,
                             const fr_fill_style *style)
{
    return add_span(panel, ITEM_VBAND, x0, x1, label, style);
}

static fr_status add_ref(fr_panel *panel, chart_item_kind kind, double v, const char *label,
                         const fr_series_style *style)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    const char *what = kind == ITEM_HLINE ? "horizontal line" : "vertical line";
    if (!isfinite(v))
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s '%s' at %g is not finite",
                            panel->index, what, chart_name_of(label), v);
    fr_series_style s = style ? *style : (fr_series_style){0};
    if (check_series_style(panel, what, &s))
        return chart->err.status;
    chart_item *it = chart_new_item(panel, kind, label);
    if (!it)
        return chart->err.status;
    if (s.color.a == 0)
        s.color = THEME_AXIS_COLOR;
    it->series = s;
    it->v[0] = v;
    it->on_y2 = kind == ITEM_HLINE && s.on_y2;
    fr_scale sc = kind == ITEM_HLINE ? chart_y_scale(panel, it->on_y2) : panel->spec.x.scale;
    if (sc == FR_SCALE_LOG10 && !(v > 0)) {
        it->skipped = true;
        chart_warn(chart, "panel %d: %s '%s' at %g is not drawable on a log axis; skipped",
                   panel->index, what, chart_name_of(label), v);
    }
    return chart->err.status;
}

fr_status fr_panel_add_hline(fr_panel *panel, double y, const char *label,
                             const fr_series_style *style)
{
    return add_ref(panel, ITEM_HLINE, y, label, style);
}

fr_status fr_panel_add_vline(fr_panel *panel, double x, const char *label,
                             const fr_series_style *style)
{
    return add_ref(panel, ITEM_VLINE, x, label, style);
}

fr_status fr_panel_add_point(fr_panel *panel, double x, double y, const char *label,
                             const fr_series_style *style)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (!isfinite(x) || !isfinite(y))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: point '%s' at (%g, %g) is not finite", panel->index,
                            chart_name_of(label), x, y);
    fr_series_style s = style ? *style : (fr_series_style){0};
    if (check_series_style(panel, "point", &s))
        return chart->err.status;
    chart_item *it = chart_new_item(panel, ITEM_POINT, label);
    if (!it)
        return chart->err.status;
    if (s.color.a == 0)
        s.color = THEME_AXIS_COLOR;
    if (s.marker == FR_MARKER_NONE)
        s.marker = FR_MARKER_CIRCLE;
    it->series = s;
    it->v[0] = x;
    it->v[1] = y;
    it->on_y2 = s.on_y2;
    survey_points(panel, it, "point", &it->v[0], &it->v[1], NULL, 1);
    return chart->err.status;
}

fr_status fr_panel_add_text(fr_panel *panel, const fr_annotation *a)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (!a || !a->text || !*a->text)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: annotation without text",
                            panel->index);
    if (!isfinite(a->x) || !isfinite(a->y) ||
        (a->arrow && (!isfinite(a->arrow_x) || !isfinite(a->arrow_y))))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: annotation '%s': position is not finite", panel->index,
                            a->text);
    if (!(a->size_px >= 0) || !(a->size_px <= 1000))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: annotation '%s': invalid size %g px", panel->index, a->text,
                            (double)a->size_px);
    chart_item *it = chart_new_item(panel, ITEM_TEXT, a->text);
    if (!it)
        return chart->err.status;
    it->ann = *a;
    it->ann.text = it->label;
    it->ann.short_text = NULL;
    char why[400];
    if (!chart_short_keeps_units(a->text, a->short_text, why, sizeof why))
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: annotation: %s", panel->index,
                            why);
    if (a->short_text && *a->short_text && !(it->short_label = chart_dup_str(a->short_text)))
        return chart_nomem(chart);
    it->ann.short_text = it->short_label;
    it->priority = a->priority;
    it->placement = a->placement;
    it->group = a->group;
    if (it->ann.color.a == 0)
        it->ann.color = THEME_TEXT_COLOR;
    it->on_y2 = a->on_y2;
    it->v[0] = a->x;
    it->v[1] = a->y;
    it->v[2] = a->arrow_x;
    it->v[3] = a->arrow_y;
    fr_scale ys = chart_y_scale(panel, it->on_y2);
    if (!chart_drawable_value(a->x, panel->spec.x.scale) || !chart_drawable_value(a->y, ys) ||
        (a->arrow && (!chart_drawable_value(a->arrow_x, panel->spec.x.scale) ||
                      !chart_drawable_value(a->arrow_y, ys)))) {
        it->skipped = true;
        chart_warn(chart,
                   "panel %d: annotation '%s' is placed at a non-positive value on a log "
                   "axis; skipped",
                   panel->index, a->text);
    }
    return chart->err.status;
}

fr_status fr_panel_set_label_opts(fr_panel *panel, const fr_label_opts *opts)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    chart_item *it = panel->n_items ? &panel->items[panel->n_items - 1] : NULL;
    if (!opts || !it || !it->label)
        return fr_error_set(&chart->err, FR_ERR_USAGE,
                            "panel %d: label options for an item without a label", panel->index);
    char why[400];
    if (!chart_short_keeps_units(it->label, opts->short_text, why, sizeof why))
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s", panel->index, why);
    free(it->short_label);
    it->short_label = NULL;
    if (opts->short_text && *opts->short_text && !(it->short_label = chart_dup_str(opts->short_text)))
        return chart_nomem(chart);
    if (it->kind == ITEM_TEXT)
        it->ann.short_text = it->short_label;
    it->priority = opts->priority;
    it->placement = opts->placement;
    it->group = opts->group;
    return FR_OK;
}

fr_status fr_panel_mark_compared(fr_panel *panel)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    chart_item *it = panel->n_items ? &panel->items[panel->n_items - 1] : NULL;
    if (!it || it->kind != ITEM_LINE)
        return fr_error_set(&panel->chart->err, FR_ERR_USAGE,
                            "panel %d: only a line is marked for comparisons", panel->index);
    it->compared = true;
    return FR_OK;
}
