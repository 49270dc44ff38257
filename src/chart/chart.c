/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chart description: creation, copying of what callers add, validation and warnings. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart_internal.h"
#include "theme.h"

static const fr_rgba okabe_ito[FR_PALETTE_SIZE] = {
    {0, 114, 178, 255},   /* blue */
    {213, 94, 0, 255},    /* vermillion */
    {0, 158, 115, 255},   /* bluish green */
    {230, 159, 0, 255},   /* orange */
    {204, 121, 167, 255}, /* reddish purple */
    {86, 180, 233, 255},  /* sky blue */
    {240, 228, 66, 255},  /* yellow */
    {0, 0, 0, 255},       /* black */
};

fr_rgba fr_chart_palette(size_t i)
{
    return okabe_ito[i % FR_PALETTE_SIZE];
}

static char *dup_str(const char *s)
{
    if (!s || !*s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static double *dup_doubles(const double *v, size_t n)
{
    if (n > ((size_t)-1) / sizeof *v)
        return NULL;
    double *d = malloc(n * sizeof *d);
    if (d)
        memcpy(d, v, n * sizeof *d);
    return d;
}

fr_chart *fr_chart_create(const fr_chart_config *cfg, fr_error *err)
{
    fr_chart_config c = cfg ? *cfg : (fr_chart_config){0};
    if (c.width_px == 0)
        c.width_px = FR_CHART_STANDARD_WIDTH_PX;
    if (c.height_px == 0)
        c.height_px = FR_CHART_STANDARD_HEIGHT_PX;
    if (c.scale == 0)
        c.scale = 1;
    if (c.width_px < 1 || c.height_px < 1 || c.width_px > FR_IMAGE_MAX_SIDE_PX ||
        c.height_px > FR_IMAGE_MAX_SIDE_PX) {
        fr_error_set(err, FR_ERR_LIMIT, "chart size %dx%d px is outside 1..%d per side",
                     c.width_px, c.height_px, FR_IMAGE_MAX_SIDE_PX);
        return NULL;
    }
    if (!(c.scale > 0 && c.scale <= 16)) {
        fr_error_set(err, FR_ERR_INPUT, "chart scale %g is outside (0, 16]", c.scale);
        return NULL;
    }
    if (c.background.a == 0)
        c.background = (fr_rgba){255, 255, 255, 255};
    fr_chart *chart = calloc(1, sizeof *chart);
    if (!chart) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory creating a chart");
        return NULL;
    }
    chart->cfg = c;
    chart->cfg.title = NULL;
    if (c.title && *c.title) {
        chart->cfg.title = dup_str(c.title);
        if (!chart->cfg.title) {
            free(chart);
            fr_error_set(err, FR_ERR_NOMEM, "out of memory creating a chart");
            return NULL;
        }
    }
    return chart;
}

static void free_item(chart_item *it)
{
    free(it->label);
    free(it->x);
    free(it->y);
    free(it->y_hi);
}

static void free_panel(fr_panel *p)
{
    if (!p)
        return;
    for (size_t i = 0; i < p->n_items; i++)
        free_item(&p->items[i]);
    free(p->items);
    free((char *)p->spec.title);
    free((char *)p->spec.x.label);
    free((char *)p->spec.y.label);
    free((char *)p->spec.y2.label);
    free(p);
}

void fr_chart_destroy(fr_chart *chart)
{
    if (!chart)
        return;
    for (size_t i = 0; i < chart->n_panels; i++)
        free_panel(chart->panels[i]);
    free(chart->panels);
    for (size_t i = 0; i < chart->n_warnings; i++)
        free(chart->warnings[i]);
    free(chart->warnings);
    free((char *)chart->cfg.title);
    free(chart);
}

fr_status fr_chart_status(const fr_chart *chart, fr_error *err)
{
    if (!chart)
        return fr_error_set(err, FR_ERR_USAGE, "no chart");
    if (chart->err.status != FR_OK && err && err->status == FR_OK)
        *err = chart->err;
    return chart->err.status;
}

size_t fr_chart_warning_count(const fr_chart *chart)
{
    return chart ? chart->n_warnings : 0;
}

const char *fr_chart_warning_at(const fr_chart *chart, size_t i)
{
    return chart && i < chart->n_warnings ? chart->warnings[i] : NULL;
}

int fr_chart_width_px(const fr_chart *chart)
{
    return chart ? chart->cfg.width_px : 0;
}

int fr_chart_height_px(const fr_chart *chart)
{
    return chart ? chart->cfg.height_px : 0;
}

static fr_status nomem(fr_chart *chart)
{
    return fr_error_set(&chart->err, FR_ERR_NOMEM, "out of memory building the chart");
}

static void warn(fr_chart *chart, const char *fmt, ...) FR_PRINTF(2, 3);
static void warn(fr_chart *chart, const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (chart->n_warnings == chart->cap_warnings) {
        size_t cap = chart->cap_warnings ? chart->cap_warnings * 2 : 8;
        char **w = realloc(chart->warnings, cap * sizeof *w);
        if (!w) {
            nomem(chart);
            return;
        }
        chart->warnings = w;
        chart->cap_warnings = cap;
    }
    char *copy = dup_str(buf);
    if (!copy) {
        nomem(chart);
        return;
    }
    chart->warnings[chart->n_warnings++] = copy;
}

static fr_status check_axis(fr_chart *chart, int panel, const char *name, const fr_axis_spec *a)
{
    if (a->scale != FR_SCALE_LINEAR && a->scale != FR_SCALE_LOG10)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s axis: unknown scale %d",
                            panel, name, (int)a->scale);
    if (a->grid < FR_GRID_DEFAULT || a->grid > FR_GRID_MAJOR_MINOR)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s axis: unknown grid %d",
                            panel, name, (int)a->grid);
    if (isnan(a->min) || isnan(a->max) || isinf(a->min) || isinf(a->max))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: %s axis: range %g..%g is not finite", panel, name, a->min,
                            a->max);
    if (a->min < a->max && a->scale == FR_SCALE_LOG10 && !(a->min > 0))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: %s axis: a log axis needs a range above 0 (got %g..%g)",
                            panel, name, a->min, a->max);
    if (a->min > a->max)
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: %s axis: range min %g is above max %g", panel, name,
                            a->min, a->max);
    if (!(a->tick_step >= 0) || isinf(a->tick_step))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: %s axis: tick step %g must be >= 0 and finite", panel,
                            name, a->tick_step);
    return FR_OK;
}

fr_panel *fr_chart_add_panel(fr_chart *chart, const fr_panel_spec *spec)
{
    if (!chart || chart->err.status != FR_OK)
        return NULL;
    fr_panel_spec s = spec ? *spec : (fr_panel_spec){0};
    int index = (int)chart->n_panels + 1;
    if (check_axis(chart, index, "x", &s.x) || check_axis(chart, index, "y", &s.y) ||
        check_axis(chart, index, "y2", &s.y2))
        return NULL;
    if (!(s.height_weight >= 0) || isinf(s.height_weight)) {
        fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: height weight %g must be >= 0",
                     index, s.height_weight);
        return NULL;
    }
    if (s.height_weight == 0)
        s.height_weight = 1;
    if (s.legend < FR_LEGEND_AUTO || s.legend > FR_LEGEND_BOTTOM_RIGHT) {
        fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: unknown legend position %d", index,
                     (int)s.legend);
        return NULL;
    }
    if (index == 1)
        s.share_x = false;
    if (chart->n_panels == chart->cap_panels) {
        size_t cap = chart->cap_panels ? chart->cap_panels * 2 : 4;
        fr_panel **pp = realloc(chart->panels, cap * sizeof *pp);
        if (!pp) {
            nomem(chart);
            return NULL;
        }
        chart->panels = pp;
        chart->cap_panels = cap;
    }
    fr_panel *p = calloc(1, sizeof *p);
    if (!p) {
        nomem(chart);
        return NULL;
    }
    p->chart = chart;
    p->index = index;
    p->spec = s;
    p->spec.title = dup_str(s.title);
    p->spec.x.label = dup_str(s.x.label);
    p->spec.y.label = dup_str(s.y.label);
    p->spec.y2.label = dup_str(s.y2.label);
    if ((s.title && *s.title && !p->spec.title) || (s.x.label && *s.x.label && !p->spec.x.label) ||
        (s.y.label && *s.y.label && !p->spec.y.label) ||
        (s.y2.label && *s.y2.label && !p->spec.y2.label)) {
        free_panel(p);
        nomem(chart);
        return NULL;
    }
    chart->panels[chart->n_panels++] = p;
    return p;
}

/* ---- items --------------------------------------------------------------------------- */

static fr_status usable(const fr_panel *panel)
{
    if (!panel)
        return FR_ERR_USAGE;
    return panel->chart->err.status;
}

/* A new zeroed item with a copy of label; NULL (error recorded) on failure. */
static chart_item *new_item(fr_panel *p, chart_item_kind kind, const char *label)
{
    fr_chart *chart = p->chart;
    if (p->n_items == p->cap_items) {
        size_t cap = p->cap_items ? p->cap_items * 2 : 8;
        chart_item *it = realloc(p->items, cap * sizeof *it);
        if (!it) {
            nomem(chart);
            return NULL;
        }
        p->items = it;
        p->cap_items = cap;
    }
    chart_item *it = &p->items[p->n_items];
    memset(it, 0, sizeof *it);
    it->kind = kind;
    if (label && *label) {
        it->label = dup_str(label);
        if (!it->label) {
            nomem(chart);
            return NULL;
        }
    }
    p->n_items++;
    return it;
}

static const char *name_of(const char *label)
{
    return label && *label ? label : "(unlabelled)";
}

static fr_rgba next_palette(fr_panel *p)
{
    return fr_chart_palette(p->palette_next++);
}

static fr_scale y_scale(const fr_panel *p, bool on_y2)
{
    return on_y2 ? p->spec.y2.scale : p->spec.y.scale;
}

static bool drawable_value(double v, fr_scale s)
{
    return isfinite(v) && (s != FR_SCALE_LOG10 || v > 0);
}

static fr_status check_series_style(fr_panel *p, const char *what, const fr_series_style *s)
{
    if (!(s->width_px >= 0) || !(s->width_px <= 1000) || !(s->marker_size_px >= 0) ||
        !(s->marker_size_px <= 1000) || s->marker_every < 0 || s->line < FR_LINE_SOLID ||
        s->line > FR_LINE_NONE || s->marker < FR_MARKER_NONE || s->marker > FR_MARKER_CROSS)
        return fr_error_set(&p->chart->err, FR_ERR_INPUT, "panel %d: %s: invalid style",
                            p->index, what);
    return FR_OK;
}

/* Count what a point series can draw; warn about dropped values; mark skipped. */
static void survey_points(fr_panel *p, chart_item *it, const char *what, const double *x,
                          const double *y, const double *y_hi, size_t n)
{
    fr_scale xs = p->spec.x.scale, ys = y_scale(p, it->on_y2);
    size_t drawable = 0, nonpos = 0, nonfinite = 0;
    for (size_t i = 0; i < n; i++) {
        bool fin = isfinite(x[i]) && isfinite(y[i]) && (!y_hi || isfinite(y_hi[i]));
        if (!fin) {
            nonfinite++;
            continue;
        }
        if (drawable_value(x[i], xs) && drawable_value(y[i], ys) &&
            (!y_hi || drawable_value(y_hi[i], ys)))
            drawable++;
        else
            nonpos++;
    }
    if (nonpos > 0)
        warn(p->chart,
             "panel %d: %s '%s': %zu point%s with non-positive values on a log axis dropped",
             p->index, what, name_of(it->label), nonpos, nonpos == 1 ? "" : "s");
    if (drawable == 0) {
        it->skipped = true;
        warn(p->chart, "panel %d: %s '%s' has no drawable point (%s); skipped", p->index, what,
             name_of(it->label),
             nonpos == 0 ? "all values NaN or infinite"
                         : "no finite positive values on the log axis");
    }
}

fr_status fr_panel_add_line(fr_panel *panel, const char *label, const double *x, const double *y,
                            size_t n, const fr_series_style *style)
{
    fr_status st = usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (n == 0)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: series '%s' is empty",
                            panel->index, name_of(label));
    if (!x || !y)
        return fr_error_set(&chart->err, FR_ERR_USAGE, "panel %d: series '%s' has no data",
                            panel->index, name_of(label));
    fr_series_style s = style ? *style : (fr_series_style){0};
    if (check_series_style(panel, "series", &s))
        return chart->err.status;
    chart_item *it = new_item(panel, ITEM_LINE, label);
    if (!it)
        return chart->err.status;
    it->n = n;
    it->x = dup_doubles(x, n);
    it->y = dup_doubles(y, n);
    if (!it->x || !it->y)
        return nomem(chart);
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

fr_status fr_panel_add_band(fr_panel *panel, const char *label, const double *x,
                            const double *y_lo, const double *y_hi, size_t n,
                            const fr_fill_style *style)
{
    fr_status st = usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (n == 0)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: band '%s' is empty",
                            panel->index, name_of(label));
    if (!x || !y_lo || !y_hi)
        return fr_error_set(&chart->err, FR_ERR_USAGE, "panel %d: band '%s' has no data",
                            panel->index, name_of(label));
    if (style && check_fill_style(panel, style))
        return chart->err.status;
    chart_item *it = new_item(panel, ITEM_BAND, label);
    if (!it)
        return chart->err.status;
    it->n = n;
    it->x = dup_doubles(x, n);
    it->y = dup_doubles(y_lo, n);
    it->y_hi = dup_doubles(y_hi, n);
    if (!it->x || !it->y || !it->y_hi)
        return nomem(chart);
    it->fill = resolve_fill(panel, style);
    it->on_y2 = it->fill.on_y2;
    survey_points(panel, it, "band", x, y_lo, y_hi, n);
    return chart->err.status;
}

static fr_status add_span(fr_panel *panel, chart_item_kind kind, double v0, double v1,
                          const char *label, const fr_fill_style *style)
{
    fr_status st = usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    const char *what = kind == ITEM_HBAND ? "horizontal band" : "vertical band";
    if (!isfinite(v0) || !isfinite(v1))
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s '%s': bounds %g..%g are "
                            "not finite", panel->index, what, name_of(label), v0, v1);
    if (style && check_fill_style(panel, style))
        return chart->err.status;
    chart_item *it = new_item(panel, kind, label);
    if (!it)
        return chart->err.status;
    it->v[0] = fmin(v0, v1);
    it->v[1] = fmax(v0, v1);
    it->fill = resolve_fill(panel, style);
    it->on_y2 = kind == ITEM_HBAND && it->fill.on_y2;
    fr_scale sc = kind == ITEM_HBAND ? y_scale(panel, it->on_y2) : panel->spec.x.scale;
    if (sc == FR_SCALE_LOG10 && !(it->v[1] > 0)) {
        it->skipped = true;
        warn(chart, "panel %d: %s '%s' lies at or below 0 on a log axis; skipped", panel->index,
             what, name_of(label));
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
    fr_status st = usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    const char *what = kind == ITEM_HLINE ? "horizontal line" : "vertical line";
    if (!isfinite(v))
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s '%s' at %g is not finite",
                            panel->index, what, name_of(label), v);
    fr_series_style s = style ? *style : (fr_series_style){0};
    if (check_series_style(panel, what, &s))
        return chart->err.status;
    chart_item *it = new_item(panel, kind, label);
    if (!it)
        return chart->err.status;
    if (s.color.a == 0)
        s.color = THEME_AXIS_COLOR;
    it->series = s;
    it->v[0] = v;
    it->on_y2 = kind == ITEM_HLINE && s.on_y2;
    fr_scale sc = kind == ITEM_HLINE ? y_scale(panel, it->on_y2) : panel->spec.x.scale;
    if (sc == FR_SCALE_LOG10 && !(v > 0)) {
        it->skipped = true;
        warn(chart, "panel %d: %s '%s' at %g is not drawable on a log axis; skipped",
             panel->index, what, name_of(label), v);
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
    fr_status st = usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (!isfinite(x) || !isfinite(y))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: point '%s' at (%g, %g) is not finite", panel->index,
                            name_of(label), x, y);
    fr_series_style s = style ? *style : (fr_series_style){0};
    if (check_series_style(panel, "point", &s))
        return chart->err.status;
    chart_item *it = new_item(panel, ITEM_POINT, label);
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
    fr_status st = usable(panel);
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
                            "panel %d: annotation '%s': invalid size %g px", panel->index,
                            a->text, (double)a->size_px);
    chart_item *it = new_item(panel, ITEM_TEXT, a->text);
    if (!it)
        return chart->err.status;
    it->ann = *a;
    it->ann.text = it->label;
    if (it->ann.color.a == 0)
        it->ann.color = THEME_TEXT_COLOR;
    it->on_y2 = a->on_y2;
    it->v[0] = a->x;
    it->v[1] = a->y;
    it->v[2] = a->arrow_x;
    it->v[3] = a->arrow_y;
    fr_scale ys = y_scale(panel, it->on_y2);
    if (!drawable_value(a->x, panel->spec.x.scale) || !drawable_value(a->y, ys) ||
        (a->arrow && (!drawable_value(a->arrow_x, panel->spec.x.scale) ||
                      !drawable_value(a->arrow_y, ys)))) {
        it->skipped = true;
        warn(chart, "panel %d: annotation '%s' is placed at a non-positive value on a log "
             "axis; skipped", panel->index, a->text);
    }
    return chart->err.status;
}

/* ---- drawing mode -------------------------------------------------------------------- */

static fr_status resolve_shape(fr_panel *p, const char *what, const fr_shape_style *style,
                               fr_shape_style *out)
{
    fr_shape_style s = style ? *style : (fr_shape_style){0};
    if (!(s.width_px >= 0) || !(s.width_px <= 1000) || s.line < FR_LINE_SOLID ||
        s.line > FR_LINE_NONE)
        return fr_error_set(&p->chart->err, FR_ERR_INPUT, "panel %d: %s: invalid style",
                            p->index, what);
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
                            "panel %d: %s needs linear axes (the panel has a log axis)",
                            p->index, what);
    return FR_OK;
}

fr_status fr_panel_add_polygon(fr_panel *panel, const double *x, const double *y, size_t n,
                               const fr_shape_style *style)
{
    fr_status st = usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (n < 3 || !x || !y)
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: a polygon needs at least 3 vertices (got %zu)",
                            panel->index, n);
    for (size_t i = 0; i < n; i++)
        if (!drawable_value(x[i], panel->spec.x.scale) ||
            !drawable_value(y[i], panel->spec.y.scale))
            return fr_error_set(&chart->err, FR_ERR_INPUT,
                                "panel %d: polygon vertex %zu (%g, %g) is not drawable",
                                panel->index, i, x[i], y[i]);
    fr_shape_style s;
    if (resolve_shape(panel, "polygon", style, &s))
        return chart->err.status;
    chart_item *it = new_item(panel, ITEM_POLYGON, NULL);
    if (!it)
        return chart->err.status;
    it->shape = s;
    it->n = n;
    it->x = dup_doubles(x, n);
    it->y = dup_doubles(y, n);
    if (!it->x || !it->y)
        return nomem(chart);
    return FR_OK;
}

static fr_status add_round(fr_panel *panel, chart_item_kind kind, const double v[5],
                           const fr_shape_style *style)
{
    fr_status st = usable(panel);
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
    chart_item *it = new_item(panel, kind, NULL);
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
    fr_status st = usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (!isfinite(x0) || !isfinite(y0) || !isfinite(x1) || !isfinite(y1) || !isfinite(offset))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: dimension '%s': value is not finite", panel->index,
                            name_of(label));
    if (x0 == x1 && y0 == y1)
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: dimension '%s' has zero length", panel->index,
                            name_of(label));
    if (check_linear_shape(panel, "dimension line"))
        return chart->err.status;
    fr_shape_style s;
    if (resolve_shape(panel, "dimension line", style, &s))
        return chart->err.status;
    chart_item *it = new_item(panel, ITEM_DIMENSION, label);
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
