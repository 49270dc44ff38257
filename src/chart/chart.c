/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chart description: creation, panels and their axes, warnings, the palette. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart_internal.h"
#include "theme.h"
#include "flatride/grow.h"
#include "flatride/strbuf.h"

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

fr_rgba fr_chart_palette_alpha(size_t i, uint8_t alpha)
{
    fr_rgba c = fr_chart_palette(i);
    c.a = alpha;
    return c;
}

char *chart_dup_str(const char *s)
{
    return !s || !*s ? NULL : fr_str_dup(s);
}

double *chart_dup_doubles(const double *v, size_t n)
{
    if (n > ((size_t)-1) / sizeof *v)
        return NULL;
    double *d = malloc(n * sizeof *d);
    if (d)
        memcpy(d, v, n * sizeof *d);
    return d;
}

fr_status fr_chart_image_size(int width_lpx, int height_lpx, double scale, int *width_px,
                              int *height_px, fr_error *err)
{
    if (scale == 0)
        scale = 1;
    if (!(scale >= FR_CHART_SCALE_MIN && scale <= FR_CHART_SCALE_MAX))
        return fr_error_set(err, FR_ERR_INPUT, "scale %g is outside %g..%g", scale,
                            FR_CHART_SCALE_MIN, FR_CHART_SCALE_MAX);
    double w = width_lpx * scale + 0.5, h = height_lpx * scale + 0.5;
    if (!(w >= 1 && h >= 1))
        return fr_error_set(err, FR_ERR_LIMIT, "image %dx%d at scale %g has no pixels",
                            width_lpx, height_lpx, scale);
    if (w >= FR_IMAGE_MAX_SIDE_PX + 1 || h >= FR_IMAGE_MAX_SIDE_PX + 1)
        return fr_error_set(err, FR_ERR_LIMIT, "image %dx%d px at scale %g exceeds %d px per side",
                            width_lpx, height_lpx, scale, FR_IMAGE_MAX_SIDE_PX);
    if (width_px)
        *width_px = (int)w;
    if (height_px)
        *height_px = (int)h;
    return FR_OK;
}

fr_chart *fr_chart_create(const fr_chart_config *cfg, fr_error *err)
{
    fr_chart_config given = cfg ? *cfg : (fr_chart_config){0};
    chart_cfg c = {.width_lpx = given.width_lpx ? given.width_lpx : FR_CHART_STANDARD_WIDTH_PX,
                   .height_lpx = given.height_lpx ? given.height_lpx : FR_CHART_STANDARD_HEIGHT_PX,
                   .scale = given.scale == 0 ? 1 : given.scale,
                   .title = given.title,
                   .background = given.background};
    if (fr_chart_image_size(c.width_lpx, c.height_lpx, c.scale, &c.width_px, &c.height_px, err) !=
        FR_OK)
        return NULL;
    if (c.background.a == 0)
        c.background = (fr_rgba){255, 255, 255, 255};
    fr_chart *chart = calloc(1, sizeof *chart);
    if (!chart) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory creating a chart");
        return NULL;
    }
    chart->cfg = c;
    chart->cfg.title = NULL;
    char composed[1024];
    if (!c.title && given.title_parts) {
        fr_title_compose(given.title_parts, NULL, composed, sizeof composed);
        c.title = composed;
    }
    bool failed = false;
    if (c.title && *c.title) {
        chart->cfg.title = chart_dup_str(c.title);
        failed = !chart->cfg.title;
    }
    if (given.title_parts) {
        chart->title_parts = fr_title_dup(given.title_parts);
        failed = failed || !chart->title_parts;
    }
    if (failed) {
        free((char *)chart->cfg.title);
        fr_title_free(chart->title_parts);
        free(chart);
        fr_error_set(err, FR_ERR_NOMEM, "out of memory creating a chart");
        return NULL;
    }
    return chart;
}

static void free_item(chart_item *it)
{
    free(it->label);
    free(it->short_label);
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
    fr_title_free(chart->title_parts);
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

fr_status chart_nomem(fr_chart *chart)
{
    return fr_error_set(&chart->err, FR_ERR_NOMEM, "out of memory building the chart");
}

void chart_warn(fr_chart *chart, const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (fr_grow((void **)&chart->warnings, &chart->cap_warnings, chart->n_warnings + 1,
                sizeof *chart->warnings, 8) != FR_OK) {
        chart_nomem(chart);
        return;
    }
    char *copy = chart_dup_str(buf);
    if (!copy) {
        chart_nomem(chart);
        return;
    }
    chart->warnings[chart->n_warnings++] = copy;
}

static fr_status check_axis(fr_chart *chart, int panel, const char *name, const fr_axis_spec *a)
{
    if (a->scale != FR_SCALE_LINEAR && a->scale != FR_SCALE_LOG10)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s axis: unknown scale %d", panel,
                            name, (int)a->scale);
    if (a->grid < FR_GRID_DEFAULT || a->grid > FR_GRID_MAJOR_MINOR)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: %s axis: unknown grid %d", panel,
                            name, (int)a->grid);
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
                            "panel %d: %s axis: range min %g is above max %g", panel, name, a->min,
                            a->max);
    if (!(a->tick_step >= 0) || isinf(a->tick_step))
        return fr_error_set(&chart->err, FR_ERR_INPUT,
                            "panel %d: %s axis: tick step %g must be >= 0 and finite", panel, name,
                            a->tick_step);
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
        fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: height weight %g must be >= 0", index,
                     s.height_weight);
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
    if (fr_grow((void **)&chart->panels, &chart->cap_panels, chart->n_panels + 1,
                sizeof *chart->panels, 4) != FR_OK) {
        chart_nomem(chart);
        return NULL;
    }
    fr_panel *p = calloc(1, sizeof *p);
    if (!p) {
        chart_nomem(chart);
        return NULL;
    }
    p->chart = chart;
    p->index = index;
    p->spec = s;
    p->spec.title = chart_dup_str(s.title);
    p->spec.x.label = chart_dup_str(s.x.label);
    p->spec.y.label = chart_dup_str(s.y.label);
    p->spec.y2.label = chart_dup_str(s.y2.label);
    if ((s.title && *s.title && !p->spec.title) || (s.x.label && *s.x.label && !p->spec.x.label) ||
        (s.y.label && *s.y.label && !p->spec.y.label) ||
        (s.y2.label && *s.y2.label && !p->spec.y2.label)) {
        free_panel(p);
        chart_nomem(chart);
        return NULL;
    }
    chart->panels[chart->n_panels++] = p;
    return p;
}

/* ---- shared by items.c and drawing.c ---- */

fr_status chart_usable(const fr_panel *panel)
{
    if (!panel)
        return FR_ERR_USAGE;
    return panel->chart->err.status;
}

/* A new zeroed item with a copy of label; NULL (error recorded) on failure. */
chart_item *chart_new_item(fr_panel *p, chart_item_kind kind, const char *label)
{
    fr_chart *chart = p->chart;
    if (fr_grow((void **)&p->items, &p->cap_items, p->n_items + 1, sizeof *p->items, 8) != FR_OK) {
        chart_nomem(chart);
        return NULL;
    }
    chart_item *it = &p->items[p->n_items];
    memset(it, 0, sizeof *it);
    it->kind = kind;
    if (label && *label) {
        it->label = chart_dup_str(label);
        if (!it->label) {
            chart_nomem(chart);
            return NULL;
        }
    }
    p->n_items++;
    return it;
}

const char *chart_name_of(const char *label)
{
    return label && *label ? label : "(unlabelled)";
}

fr_scale chart_y_scale(const fr_panel *p, bool on_y2)
{
    return on_y2 ? p->spec.y2.scale : p->spec.y.scale;
}

bool chart_drawable_value(double v, fr_scale s)
{
    return isfinite(v) && (s != FR_SCALE_LOG10 || v > 0);
}
