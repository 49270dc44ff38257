/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Data extents of panels: what automatic ranges must show. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "layout.h"

void extent_add(data_extent *e, double v)
{
    if (!isfinite(v))
        return;
    if (isnan(e->lo) || v < e->lo)
        e->lo = v;
    if (isnan(e->hi) || v > e->hi)
        e->hi = v;
}

static bool ok_on(const fr_axis_spec *s, double v)
{
    return isfinite(v) && (s->scale != FR_SCALE_LOG10 || v > 0);
}

static void item_extent(const fr_panel *p, const chart_item *it, data_extent *ex, data_extent *ey)
{
    const fr_axis_spec *xs = &p->spec.x, *ys = it->on_y2 ? &p->spec.y2 : &p->spec.y;
    switch (it->kind) {
    case ITEM_LINE:
    case ITEM_BAND:
        for (size_t i = 0; i < it->n; i++) {
            if (!ok_on(xs, it->x[i]) || !ok_on(ys, it->y[i]) ||
                (it->y_hi && !ok_on(ys, it->y_hi[i])))
                continue;
            extent_add(ex, it->x[i]);
            extent_add(ey, it->y[i]);
            if (it->y_hi)
                extent_add(ey, it->y_hi[i]);
        }
        break;
    case ITEM_HBAND:
        for (int i = 0; i < 2; i++)
            if (ok_on(ys, it->v[i]))
                extent_add(ey, it->v[i]);
        break;
    case ITEM_VBAND:
        for (int i = 0; i < 2; i++)
            if (ok_on(xs, it->v[i]))
                extent_add(ex, it->v[i]);
        break;
    case ITEM_HLINE: extent_add(ey, it->v[0]); break;
    case ITEM_VLINE: extent_add(ex, it->v[0]); break;
    case ITEM_POINT:
        extent_add(ex, it->v[0]);
        extent_add(ey, it->v[1]);
        break;
    case ITEM_TEXT:
    case ITEM_KEY: break;
    case ITEM_POLYGON:
        for (size_t i = 0; i < it->n; i++) {
            extent_add(ex, it->x[i]);
            extent_add(ey, it->y[i]);
        }
        break;
    case ITEM_CIRCLE:
        extent_add(ex, it->v[0] - it->v[2]);
        extent_add(ex, it->v[0] + it->v[2]);
        extent_add(ey, it->v[1] - it->v[2]);
        extent_add(ey, it->v[1] + it->v[2]);
        break;
    case ITEM_ARC: {
        double a0 = it->v[3], a1 = it->v[4];
        for (int i = 0; i <= 64; i++) {
            double a = (a0 + (a1 - a0) * i / 64.0) * M_PI / 180.0;
            extent_add(ex, it->v[0] + it->v[2] * cos(a));
            extent_add(ey, it->v[1] + it->v[2] * sin(a));
        }
        break;
    }
    case ITEM_DIMENSION: {
        double dx = it->v[2] - it->v[0], dy = it->v[3] - it->v[1];
        double len = hypot(dx, dy), off = it->v[4];
        double nx = -dy / len * off * 1.4, ny = dx / len * off * 1.4; /* room for the label */
        extent_add(ex, it->v[0]);
        extent_add(ey, it->v[1]);
        extent_add(ex, it->v[2]);
        extent_add(ey, it->v[3]);
        extent_add(ex, it->v[0] + nx);
        extent_add(ey, it->v[1] + ny);
        extent_add(ex, it->v[2] + nx);
        extent_add(ey, it->v[3] + ny);
        break;
    }
    }
}

void panel_extents(emit_ctx *ctx, panel_layout *pl)
{
    const fr_panel *p = pl->panel;
    pl->ex = pl->ey = pl->ey2 = (data_extent){NAN, NAN};
    size_t skipped = 0;
    for (size_t i = 0; i < p->n_items; i++) {
        const chart_item *it = &p->items[i];
        if (it->skipped) {
            skipped++;
            continue;
        }
        if (it->on_y2)
            pl->y2.used = true;
        item_extent(p, it, &pl->ex, it->on_y2 ? &pl->ey2 : &pl->ey);
    }
    if (p->n_items > 0 && skipped == p->n_items)
        ctx_fail(ctx, FR_ERR_INPUT,
                 "panel %d: nothing to draw: every series has no drawable point (all values "
                 "NaN or infinite, or not positive on a log axis)",
                 p->index);
    data_extent *all[3] = {&pl->ex, &pl->ey, &pl->ey2};
    for (int i = 0; i < 3; i++)
        if (!isnan(all[i]->lo) && !isfinite(all[i]->hi - all[i]->lo))
            ctx_fail(ctx, FR_ERR_INPUT,
                     "panel %d: data range %g..%g is too large to show on one axis", p->index,
                     all[i]->lo, all[i]->hi);
}
