/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Line art for drawing panels: polygons, circles, arcs, dimension lines. */
#include <math.h>
#include <string.h>

#include "chart_internal.h"
#include "theme.h"

static fr_status resolve_shape(fr_panel *p, const char *what, const fr_shape_style *style,
                               fr_shape_style *out)
{
    fr_shape_style s = style ? *style : (fr_shape_style){0};
    if (!(s.width_lpx >= 0) || !(s.width_lpx <= 1000) || s.line < FR_LINE_SOLID ||
        s.line > FR_LINE_NONE)
        return fr_error_set(&p->chart->err, FR_ERR_INPUT, "panel %d: %s: invalid style", p->index,
                            what);
    if (s.stroke.a == 0)
        s.stroke = THEME_AXIS_COLOR;
    *out = s;
    return FR_OK;
}

static fr_status check_linear_shape(fr_panel *p, const char *what)
{
    /* Circles and arcs are defined by lengths in data units, which a log axis has not. */
    if (p->spec.x.scale == FR_SCALE_LOG10 || p->spec.y.scale == FR_SCALE_LOG10)
        return fr_error_set(&p->chart->err, FR_ERR_INPUT,
                            "panel %d: %s needs linear axes (the panel has a log axis)", p->index,
                            what);
    return FR_OK;
}

fr_status fr_panel_add_polygon(fr_panel *panel, const double *x, const double *y, size_t n,
                               const fr_shape_style *style)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (n < 3 || !x || !y)
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: a polygon needs at least 3 vertices (got %zu)", panel->index,
                            n);
    for (size_t i = 0; i < n; i++)
        if (!chart_drawable_value(x[i], panel->spec.x.scale) ||
            !chart_drawable_value(y[i], panel->spec.y.scale))
            return fr_error_set(&chart->err, FR_ERR_INPUT,
                                "panel %d: polygon vertex %zu (%g, %g) is not drawable",
                                panel->index, i, x[i], y[i]);
    fr_shape_style s;
    if (resolve_shape(panel, "polygon", style, &s))
        return chart->err.status;
    chart_item *it = chart_new_item(panel, ITEM_POLYGON, NULL);
    if (!it)
        return chart->err.status;
    it->shape = s;
    it->n = n;
    it->x = chart_dup_doubles(x, n);
    it->y = chart_dup_doubles(y, n);
    if (!it->x || !it->y)
        return chart_nomem(chart);
    return FR_OK;
}

static fr_status add_round(fr_panel *panel, chart_item_kind kind, const double v[5],
                           const fr_shape_style *style)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    const char *what = kind == ITEM_CIRCLE ? "circle" : "arc";
    int nv = kind == ITEM_CIRCLE ? 3 : 5;
    for (int i = 0; i < nv; i++)
        if (!isfinite(v[i]))
            return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s: value is not finite",
                                panel->index, what);
    if (!(v[2] > 0))
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s radius %g must be > 0",
                            panel->index, what, v[2]);
    if (check_linear_shape(panel, what))
        return chart->err.status;
    fr_shape_style s;
    if (resolve_shape(panel, what, style, &s))
        return chart->err.status;
    chart_item *it = chart_new_item(panel, kind, NULL);
    if (!it)
        return chart->err.status;
    it->shape = s;
    memcpy(it->v, v, (size_t)nv * sizeof v[0]);
    return FR_OK;
}

fr_status fr_panel_add_circle(fr_panel *panel, double cx, double cy, double r,
                              const fr_shape_style *style)
{
    const double v[5] = {cx, cy, r, 0, 0};
    return add_round(panel, ITEM_CIRCLE, v, style);
}

fr_status fr_panel_add_arc(fr_panel *panel, double cx, double cy, double r, double a0_deg,
                           double a1_deg, const fr_shape_style *style)
{
    const double v[5] = {cx, cy, r, a0_deg, a1_deg};
    return add_round(panel, ITEM_ARC, v, style);
}

fr_status fr_panel_add_dimension(fr_panel *panel, double x0, double y0, double x1, double y1,
                                 double offset, const char *label, const fr_shape_style *style)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (!isfinite(x0) || !isfinite(y0) || !isfinite(x1) || !isfinite(y1) || !isfinite(offset))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: dimension '%s': value is not finite", panel->index,
                            chart_name_of(label));
    if (x0 == x1 && y0 == y1)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: dimension '%s' has zero length",
                            panel->index, chart_name_of(label));
    if (check_linear_shape(panel, "dimension line"))
        return chart->err.status;
    fr_shape_style s;
    if (resolve_shape(panel, "dimension line", style, &s))
        return chart->err.status;
    chart_item *it = chart_new_item(panel, ITEM_DIMENSION, label);
    if (!it)
        return chart->err.status;
    it->shape = s;
    it->v[0] = x0;
    it->v[1] = y0;
    it->v[2] = x1;
    it->v[3] = y1;
    it->v[4] = offset;
    return FR_OK;
}
