/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The colour key: a caption, "■ name" entries in the colours they stand for and a note, set
 * across the top of the plot by their measured widths (fr_panel_add_key). The figure names
 * the parts; where they go and in which form is the chart's. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "paint.h"

enum { KEY_MAX_PARTS = 32 };

/* "■ text" for an entry, the text itself for a caption or note (NULL for NULL). */
static char *part_text(fr_key_part part, const char *text, fr_status *st)
{
    if (!text || !*text)
        return NULL;
    size_t n = strlen(text) + sizeof "\xe2\x96\xa0 ";
    char *s = part == FR_KEY_ENTRY ? malloc(n) : chart_dup_str(text);
    if (!s) {
        *st = FR_ERR_NOMEM;
        return NULL;
    }
    if (part == FR_KEY_ENTRY)
        snprintf(s, n, "\xe2\x96\xa0 %s", text);
    return s;
}

fr_status fr_panel_add_key(fr_panel *panel, const fr_key_entry *e)
{
    fr_status st = chart_usable(panel);
    if (st != FR_OK)
        return st;
    fr_chart *chart = panel->chart;
    if (!e || !e->text || !*e->text)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: key entry without text",
                            panel->index);
    if (e->part < FR_KEY_ENTRY || e->part > FR_KEY_NOTE)
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: key entry '%s': invalid part",
                            panel->index, e->text);
    size_t parts = 0;
    for (size_t i = 0; i < panel->n_items; i++)
        parts += panel->items[i].kind == ITEM_KEY;
    if (parts >= KEY_MAX_PARTS)
        return fr_error_set(&chart->err, FR_ERR_LIMIT, "panel %d: more than %d key entries",
                            panel->index, KEY_MAX_PARTS);
    char why[400];
    if (!chart_short_keeps_units(e->text, e->short_text, why, sizeof why))
        return fr_error_set(&chart->err, FR_ERR_INPUT, "panel %d: key entry: %s", panel->index,
                            why);
    char *full = part_text(e->part, e->text, &st);
    char *brief = part_text(e->part, e->short_text, &st);
    chart_item *it = full ? chart_new_item(panel, ITEM_KEY, full) : NULL;
    free(full);
    if (!it) {
        free(brief);
        return chart->err.status != FR_OK ? chart->err.status : chart_nomem(chart);
    }
    it->short_label = brief;
    if (st != FR_OK)
        return chart_nomem(chart);
    it->v[0] = e->part;
    it->group = e->group;
    it->ann.color = e->color;
    if (it->ann.color.a == 0)
        it->ann.color = e->part == FR_KEY_ENTRY ? fr_chart_palette(panel->palette_next++)
                                                : THEME_NOTE_COLOR;
    return FR_OK;
}

static fr_key_part part_of(const chart_item *it)
{
    return (fr_key_part)(int)it->v[0];
}

static fr_font_style font_of(const chart_item *it)
{
    return part_of(it) == FR_KEY_ENTRY ? FR_FONT_BOLD : FR_FONT_REGULAR;
}

static const char *text_of(const chart_item *it, bool brief)
{
    return brief && it->short_label ? it->short_label : it->label;
}

/* Width of caption and entries side by side, sep apart. */
static double row_width(emit_ctx *ctx, const fr_panel *p, const size_t *idx, size_t n, float size,
                        bool brief, double sep)
{
    double w = 0;
    for (size_t k = 0; k < n; k++) {
        const chart_item *it = &p->items[idx[k]];
        w += ctx_measure(ctx, font_of(it), size, text_of(it, brief)).width_px + (k ? sep : 0);
    }
    return w;
}

void key_submit(emit_ctx *ctx, panel_layout *pl)
{
    const fr_panel *p = pl->panel;
    const chart_theme *th = &ctx->th;
    size_t idx[KEY_MAX_PARTS], n = 0, note = 0;
    bool has_note = false;
    for (size_t i = 0; i < p->n_items; i++) {
        const chart_item *it = &p->items[i];
        if (it->kind != ITEM_KEY)
            continue;
        if (part_of(it) == FR_KEY_NOTE)
            note = i, has_note = true;
        else if (n < KEY_MAX_PARTS)
            idx[n++] = i;
    }
    if (n == 0 && !has_note)
        return;
    const float size = th->annot_px;
    /* Parts sit an em apart: a space alone lets "■ bounce ■ pitch" read as one phrase. */
    const double sep = size;
    const double left = pl->plot.x0 + th->gap_px, right = pl->plot.x1 - th->gap_px;
    bool brief = row_width(ctx, p, idx, n, size, false, sep) > right - left;
    if (brief && row_width(ctx, p, idx, n, size, true, sep) > right - left) {
        /* the caption goes before the entries take a second row (rows cost the plot room) */
        size_t kept = 0;
        for (size_t k = 0; k < n; k++)
            if (part_of(&p->items[idx[k]]) != FR_KEY_CAPTION)
                idx[kept++] = idx[k];
        n = kept;
    }
    fr_text_metrics hm = ctx_measure(ctx, FR_FONT_BOLD, size, "Hg");
    const double row_h = hm.ascent_px + hm.descent_px + th->gap_px * 0.5;
    double x = left, y = pl->plot.y0 + th->gap_px * 0.6;
    for (size_t k = 0; k < n; k++) {
        const chart_item *it = &p->items[idx[k]];
        const char *text = text_of(it, brief);
        double w = ctx_measure(ctx, font_of(it), size, text).width_px;
        if (x > left && x + w > right) { /* wrap onto the next row */
            x = left;
            y += row_h;
        }
        label_req q = {.text = text, .font = font_of(it), .size_px = size,
                       .color = it->ann.color, .priority = FR_PRIORITY_HIGH,
                       .placement = FR_PLACE_FIXED, .order = idx[k]};
        q.spot[q.n_spots++] = (label_spot){x, y, FR_ANCHOR_LEFT | FR_ANCHOR_TOP};
        place_submit(ctx, pl, &q);
        x += w + sep;
    }
    /* The plot's labels keep a little clear of the key (a box no text may enter). */
    if (n > 0)
        marker_add(ctx, pl, left, y + hm.ascent_px + hm.descent_px,
                   right, y + hm.ascent_px + hm.descent_px + th->gap_px * 0.5);
    if (has_note) { /* at the end of the last row, else on a row of its own below */
        const chart_item *it = &p->items[note];
        label_req q = {.text = it->label, .short_text = it->short_label,
                       .font = FR_FONT_REGULAR, .size_px = size, .color = it->ann.color,
                       .priority = FR_PRIORITY_LOW, .group = it->group, .order = note};
        q.spot[q.n_spots++] = (label_spot){right, y, FR_ANCHOR_RIGHT | FR_ANCHOR_TOP};
        q.spot[q.n_spots++] = (label_spot){right, y + row_h, FR_ANCHOR_RIGHT | FR_ANCHOR_TOP};
        place_submit(ctx, pl, &q);
    }
}
