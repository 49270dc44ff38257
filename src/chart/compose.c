/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Charts made of other charts: one figure of several vehicles overlaid, or stacked as small
 * multiples. Items are copied as stored, so each keeps its data and style exactly. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart_internal.h"

/* Copy one item into panel p with a new label (NULL: none). */
static chart_item *copy_item(fr_panel *p, const chart_item *src, const char *label)
{
    chart_item *it = chart_new_item(p, src->kind, label);
    if (!it)
        return NULL;
    char *own = it->label;
    *it = *src;
    it->label = own;
    it->x = it->y = it->y_hi = NULL;
    it->short_label = NULL;
    if (src->short_label && !(it->short_label = chart_dup_str(src->short_label)))
        goto nomem;
    if (src->x && !(it->x = chart_dup_doubles(src->x, src->n)))
        goto nomem;
    if (src->y && !(it->y = chart_dup_doubles(src->y, src->n)))
        goto nomem;
    if (src->y_hi && !(it->y_hi = chart_dup_doubles(src->y_hi, src->n)))
        goto nomem;
    if (src->kind == ITEM_TEXT) {
        it->ann.text = it->label;
        it->ann.short_text = it->short_label;
    }
    return it;
nomem:
    chart_nomem(p->chart);
    return NULL;
}

static bool same_label(const char *a, const char *b)
{
    return strcmp(a ? a : "", b ? b : "") == 0;
}

bool fr_chart_can_overlay(const fr_chart *const *charts, size_t n)
{
    if (n == 0)
        return false;
    const fr_chart *c0 = charts[0];
    for (size_t i = 0; i < n; i++) {
        const fr_chart *c = charts[i];
        if (!c || c->err.status != FR_OK || c->n_panels != c0->n_panels)
            return false;
        for (size_t k = 0; k < c->n_panels; k++) {
            const fr_panel *p = c->panels[k], *q = c0->panels[k];
            /* line art has no common axes; differing axis labels mean different quantities
             * or units */
            if (p->spec.drawing || p->spec.x.scale != q->spec.x.scale ||
                p->spec.y.scale != q->spec.y.scale || !same_label(p->spec.x.label, q->spec.x.label) ||
                !same_label(p->spec.y.label, q->spec.y.label) ||
                !same_label(p->spec.y2.label, q->spec.y2.label))
                return false;
            /* shapes (bars, outlines) of two vehicles would hide each other */
            for (size_t j = 0; j < p->n_items; j++)
                if (p->items[j].kind >= ITEM_POLYGON)
                    return false;
        }
    }
    return true;
}

/* Whether two panels' legends would list the same entries, in the same order. */
static bool same_entries(const fr_panel *a, const fr_panel *b)
{
    size_t i = 0, j = 0;
    for (;;) {
        while (i < a->n_items && !(a->items[i].kind == ITEM_LINE && a->items[i].label))
            i++;
        while (j < b->n_items && !(b->items[j].kind == ITEM_LINE && b->items[j].label))
            j++;
        if (i == a->n_items || j == b->n_items)
            return i == a->n_items && j == b->n_items;
        if (!same_label(a->items[i].label, b->items[j].label))
            return false;
        i++, j++;
    }
}

/* An explicit range of every chart widened to hold all of them; auto stays auto. */
static void union_range(fr_axis_spec *out, const fr_chart *const *charts, size_t n, size_t k,
                        int which)
{
    for (size_t i = 0; i < n; i++) {
        const fr_panel *p = charts[i]->panels[k];
        const fr_axis_spec *a = which == 0 ? &p->spec.x : which == 1 ? &p->spec.y : &p->spec.y2;
        if (!(a->min < a->max)) {
            out->min = out->max = 0; /* one chart chose its range from its data: so do we */
            return;
        }
        if (a->min < out->min)
            out->min = a->min;
        if (a->max > out->max)
            out->max = a->max;
    }
}

static const fr_line_style family_styles[] = {FR_LINE_SOLID, FR_LINE_DASHED, FR_LINE_DOTTED,
                                              FR_LINE_DASH_DOT};

fr_chart *fr_chart_overlay(const fr_chart *const *charts, const char *const *names, size_t n,
                           const char *title, fr_error *err)
{
    if (!fr_chart_can_overlay(charts, n)) {
        fr_error_set(err, FR_ERR_USAGE, "these charts do not overlay (different panels or axes)");
        return NULL;
    }
    const fr_chart *c0 = charts[0];
    fr_chart_config cfg = {.width_lpx = c0->cfg.width_lpx, .height_lpx = c0->cfg.height_lpx,
                           .scale = c0->cfg.scale, .background = c0->cfg.background,
                           .title = title ? title : c0->cfg.title};
    fr_chart *out = fr_chart_create(&cfg, err);
    if (!out)
        return NULL;
    for (size_t k = 0; k < c0->n_panels; k++) {
        fr_panel_spec spec = c0->panels[k]->spec;
        union_range(&spec.x, charts, n, k, 0);
        union_range(&spec.y, charts, n, k, 1);
        union_range(&spec.y2, charts, n, k, 2);
        spec.legend = spec.legend == FR_LEGEND_NONE ? FR_LEGEND_AUTO : spec.legend;
        fr_panel *p = fr_chart_add_panel(out, &spec);
        if (!p)
            break;
        for (size_t i = 0; i < n; i++) {
            const fr_panel *src = charts[i]->panels[k];
            bool marked = false;
            for (size_t j = 0; j < src->n_items; j++)
                marked = marked || (src->items[j].kind == ITEM_LINE && src->items[j].compared);
            size_t lines = 0;
            for (size_t j = 0; j < src->n_items; j++)
                lines += src->items[j].kind == ITEM_LINE && !src->items[j].skipped &&
                         (!marked || src->items[j].compared);
            size_t family = 0;
            for (size_t j = 0; j < src->n_items; j++) {
                const chart_item *it = &src->items[j];
                /* what belongs to every vehicle alike (bands, notes) is drawn once */
                bool per_vehicle = it->kind == ITEM_LINE || it->kind == ITEM_HLINE ||
                                   it->kind == ITEM_VLINE || it->kind == ITEM_POINT;
                if (!per_vehicle && i > 0)
                    continue;
                if (it->kind == ITEM_LINE && (it->skipped || (marked && !it->compared)))
                    continue;
                char label[512];
                const char *lab = NULL;
                bool named = false; /* the label says the vehicle's name before its own */
                if (it->kind == ITEM_LINE) {
                    if (lines <= 1 && !marked)
                        lab = names[i];
                    else if (it->label) {
                        snprintf(label, sizeof label, "%s: %s", names[i], it->label);
                        lab = label;
                        named = true;
                    }
                } else {
                    lab = i == 0 ? it->label : NULL;
                }
                chart_item *c = copy_item(p, it, lab);
                if (!c)
                    break;
                if (it->kind == ITEM_LINE && c->short_label && (!named || !lab)) {
                    /* the only line names its vehicle in full: no short form needed */
                    free(c->short_label);
                    c->short_label = NULL;
                } else if (named && c->short_label) {
                    /* the short form names the vehicle too */
                    size_t len = strlen(names[i]) + strlen(c->short_label) + 3;
                    char *sh = malloc(len);
                    if (!sh) {
                        chart_nomem(out);
                        break;
                    }
                    snprintf(sh, len, "%s: %s", names[i], c->short_label);
                    free(c->short_label);
                    c->short_label = sh;
                }
                /* a colour per vehicle; the figure's own families by line style */
                if (per_vehicle) {
                    c->series.color = fr_chart_palette(i);
                    if (it->kind == ITEM_LINE)
                        c->series.line = family_styles[family++ % 4];
                }
            }
        }
        /* A panel the figure gave no legend gets one to name the vehicles, unless the panel
         * above already names the same curves (flat-ride's pitch under its zf - zr). */
        if (k > 0 && c0->panels[k]->spec.legend == FR_LEGEND_NONE &&
            same_entries(out->panels[k - 1], p))
            p->spec.legend = FR_LEGEND_NONE;
    }
    if (fr_chart_status(out, err) != FR_OK) {
        fr_chart_destroy(out);
        return NULL;
    }
    return out;
}

fr_chart *fr_chart_stack(const fr_chart *const *charts, const char *const *names, size_t n,
                         int width_lpx, int height_lpx, const char *title, fr_error *err)
{
    if (n == 0 || !charts[0]) {
        fr_error_set(err, FR_ERR_USAGE, "nothing to stack");
        return NULL;
    }
    const chart_cfg *c0 = &charts[0]->cfg;
    fr_chart_config cfg = {.width_lpx = width_lpx, .height_lpx = height_lpx, .scale = c0->scale,
                           .background = c0->background, .title = title ? title : c0->title};
    fr_chart *out = fr_chart_create(&cfg, err);
    if (!out)
        return NULL;
    for (size_t i = 0; i < n && out->err.status == FR_OK; i++) {
        const fr_chart *c = charts[i];
        for (size_t k = 0; k < c->n_panels; k++) {
            const fr_panel *src = c->panels[k];
            fr_panel_spec spec = src->spec;
            char t[512];
            if (k == 0) {
                snprintf(t, sizeof t, "%s%s%s", names[i], spec.title ? ": " : "",
                         spec.title ? spec.title : "");
                spec.title = t;
                spec.share_x = false; /* a new vehicle starts a new x axis */
            }
            fr_panel *p = fr_chart_add_panel(out, &spec);
            if (!p)
                break;
            for (size_t j = 0; j < src->n_items; j++)
                if (!copy_item(p, &src->items[j], src->items[j].label))
                    break;
        }
    }
    if (fr_chart_status(out, err) != FR_OK) {
        fr_chart_destroy(out);
        return NULL;
    }
    return out;
}

const char *fr_chart_title(const fr_chart *chart)
{
    return chart && chart->cfg.title ? chart->cfg.title : "";
}

const fr_title *fr_chart_title_parts(const fr_chart *chart)
{
    return chart ? chart->title_parts : NULL;
}
