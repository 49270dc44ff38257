/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * One catalogue item in the report: build it (model + chart + data), draw and encode the
 * figure, write its data, and describe it for the templates (numbered figure or tables,
 * caption, alt text, key numbers, cross-reference sentence).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/image.h"
#include "flatride/numfmt.h"
#include "flatride/pipeline.h"
#include "flatride/render.h"
#include "flatride/vector.h"
#include "flatride/vehicle.h"
#include "report_private.h"

enum { KEY_NUMBERS_MAX = 6 };

double rp_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

/* File-name stem from a catalogue name: [a-z0-9-] only. */
static void slug(const char *name, char *buf, size_t n)
{
    size_t w = 0;
    for (const char *p = name; *p && w + 1 < n; p++) {
        char c = *p;
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        buf[w++] = ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) ? c : '-';
    }
    buf[w] = '\0';
    if (!w)
        snprintf(buf, n, "item");
}

/* Store bytes as DIR/rel, or as a data: URI when the report is self-contained; *href_out is
 * what the page links to. */
static fr_status store(rp_build *b, const char *rel, const char *mime, const void *data,
                       size_t n, fr_strbuf *href, fr_error *err)
{
    fr_strbuf_reset(href);
    if (b->opts->self_contained) {
        fr_strbuf_appendf(href, "data:%s;base64,", mime);
        fr_base64_append(href, data, n);
        return href->failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory") : FR_OK;
    }
    fr_strbuf_append(href, rel);
    return rp_files_write(&b->files, rel, data, n, err);
}

static void add_cell(fr_mval *cells, const char *text, bool numeric)
{
    fr_mval *c = fr_mval_object();
    fr_mval_set_string(c, "text", text);
    fr_mval_set_bool(c, "numeric", numeric);
    fr_mval_append(cells, c);
}

/* A dataset table as a template table; numbers shown in the vehicle's units when the column's
 * SI unit is known and the vehicle uses imperial units. */
static fr_mval *table_of(rp_build *b, const fr_dataset *ds, size_t t)
{
    const fr_vehicle *v = b->vehicle;
    bool imperial = fr_vehicle_unit_system(v) == FR_UNITS_IMPERIAL;
    size_t nc = fr_dataset_table_columns(ds, t), nr = fr_dataset_table_rows(ds, t);
    fr_mval *tab = fr_mval_object();
    fr_mval *cols = fr_mval_list();
    for (size_t c = 0; c < nc; c++) {
        const char *unit = fr_dataset_table_unit(ds, t, c);
        fr_unit_kind kind;
        char head[300], name[200];
        bool numeric = false;
        rp_sentence(fr_dataset_table_header(ds, t, c), name, sizeof name);
        for (size_t r = 0; r < nr; r++)
            if (fr_dataset_table_cell(ds, t, r, c).kind == FR_CELL_NUMBER)
                numeric = true;
        if (strchr(name, '(') || strchr(name, '[')) {
            snprintf(head, sizeof head, "%s", name); /* the header names its unit already */
        } else if (rp_kind_of_si_unit(unit, &kind) && imperial &&
                   fr_unit_display(kind, FR_UNITS_IMPERIAL)) {
            char u[64];
            rp_fmt_si(v, kind, 1.0, 1, u, sizeof u); /* "x unit": take the unit part */
            const char *sp = strchr(u, ' ');
            snprintf(head, sizeof head, "%s (%s)", name, sp ? sp + 1 : u);
        } else if (unit && unit[0] && strcmp(unit, "1") != 0) {
            /* the values stay in `unit` here (only imperial tables are converted below), so
             * the header names it rather than the system's display unit (rad, not deg) */
            char u[64];
            rp_pretty_units(unit, u, sizeof u);
            snprintf(head, sizeof head, "%s (%s)", name, u);
        } else {
            snprintf(head, sizeof head, "%s", name);
        }
        add_cell(cols, head, numeric);
    }
    fr_mval_set(tab, "columns", cols);
    fr_mval *rows = fr_mval_list();
    for (size_t r = 0; r < nr; r++) {
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        for (size_t c = 0; c < nc; c++) {
            fr_cell_view cv = fr_dataset_table_cell(ds, t, r, c);
            const char *unit = fr_dataset_table_unit(ds, t, c);
            fr_unit_kind kind;
            if (cv.kind == FR_CELL_NUMBER && imperial && rp_kind_of_si_unit(unit, &kind) &&
                kind != FR_KIND_FREQUENCY) {
                const fr_unit *u = fr_unit_display(kind, FR_UNITS_IMPERIAL);
                double value;
                char num[64];
                if (u && fr_unit_from_si_as(u, kind, cv.value, &value)) {
                    fr_fmt_sig(value, 4, num, sizeof num);
                    add_cell(cells, num, true);
                    continue;
                }
            }
            if (cv.kind == FR_CELL_NUMBER && !isfinite(cv.value))
                add_cell(cells, "\xe2\x80\x94", true); /* em dash: no value */
            else
                add_cell(cells, cv.text, cv.kind == FR_CELL_NUMBER);
        }
        fr_mval_set(row, "cells", cells);
        fr_mval_append(rows, row);
    }
    fr_mval_set_bool(tab, "dense", nr > 12);
    fr_mval_set(tab, "rows", rows);
    return tab;
}

/* A table of the dataset's scalars (items that are tables without tables of their own). */
static fr_mval *scalar_table(rp_build *b, const fr_dataset *ds)
{
    fr_mval *tab = fr_mval_object();
    fr_mval *cols = fr_mval_list();
    add_cell(cols, "Quantity", false);
    add_cell(cols, "Value", true);
    fr_mval_set(tab, "columns", cols);
    fr_mval *rows = fr_mval_list();
    for (size_t i = 0, n = fr_dataset_scalar_count(ds); i < n; i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        char value[96];
        rp_fmt_scalar(b->vehicle, s.value, s.unit, value, sizeof value);
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        add_cell(cells, s.description[0] ? s.description : s.key, false);
        add_cell(cells, value, true);
        fr_mval_set(row, "cells", cells);
        fr_mval_append(rows, row);
    }
    for (size_t i = 0, n = fr_dataset_note_count(ds); i < n; i++) {
        const char *key, *text;
        fr_dataset_note_at(ds, i, &key, &text);
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        add_cell(cells, key, false);
        add_cell(cells, text, false);
        fr_mval_set(row, "cells", cells);
        fr_mval_append(rows, row);
    }
    fr_mval_set(tab, "rows", rows);
    return tab;
}

/* Up to KEY_NUMBERS_MAX described scalars ("Sprung frequency (exact)": "1.18 Hz") and the
 * notes, for the figure's caption block and the slide's bullets. */
static void key_numbers(rp_build *b, const fr_dataset *ds, fr_mval *item)
{
    fr_mval *list = fr_mval_list();
    fr_mval *bullets = fr_mval_list();
    size_t n_out = 0;
    for (size_t i = 0, n = fr_dataset_scalar_count(ds); i < n && n_out < KEY_NUMBERS_MAX; i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        if (!s.description[0] || !isfinite(s.value))
            continue;
        char value[96], label[256], bullet[400];
        rp_fmt_scalar(b->vehicle, s.value, s.unit, value, sizeof value);
        rp_sentence(s.description, label, sizeof label);
        fr_mval *o = fr_mval_object();
        fr_mval_set_string(o, "label", label);
        fr_mval_set_string(o, "value", value);
        fr_mval_append(list, o);
        if (n_out < 3) {
            snprintf(bullet, sizeof bullet, "%s: %s", label, value);
            fr_mval_append(bullets, fr_mval_string(bullet));
        }
        n_out++;
    }
    for (size_t i = 0, n = fr_dataset_note_count(ds); i < n && fr_mval_length(bullets) < 3; i++) {
        const char *key, *text;
        fr_dataset_note_at(ds, i, &key, &text);
        char sentence[400];
        rp_sentence(text, sentence, sizeof sentence);
        fr_mval_append(bullets, fr_mval_string(sentence));
    }
    fr_mval_set_bool(item, "has_key_numbers", fr_mval_length(list) > 0);
    fr_mval_set(item, "key_numbers", list);
    fr_mval_set(item, "bullets", bullets);
}

static void add_ref(fr_mval *refs, const char *label, const char *anchor, const char *verb,
                    const char *summary)
{
    fr_mval *r = fr_mval_object();
    fr_mval_set_string(r, "label", label);
    fr_mval_set_string(r, "anchor", anchor);
    fr_mval_set_string(r, "verb", verb);
    fr_mval_set_string(r, "text", summary);
    fr_mval_append(refs, r);
}

/* The dataset's tables as numbered report tables (a table item without tables of its own
 * shows its scalars instead; a figure shows its tables, if any, after the picture). */
static void add_tables(rp_build *b, const fr_figure_def *def, const fr_dataset *ds,
                       const char *summary, const char *csv_href, bool scalars_if_none,
                       fr_mval *items, fr_mval *refs)
{
    size_t nt = fr_dataset_table_count(ds);
    if (nt == 0 && !scalars_if_none)
        return;
    for (size_t t = 0; t < (nt ? nt : 1); t++) {
        fr_mval *tab = nt ? table_of(b, ds, t) : scalar_table(b, ds);
        b->n_tables++;
        b->stats.n_tables++;
        char label[32], anchor[32], caption[512];
        snprintf(label, sizeof label, "Table %d", b->n_tables);
        snprintf(anchor, sizeof anchor, "tab-%d", b->n_tables);
        rp_sentence(nt ? fr_dataset_table_title(ds, t) : summary, caption, sizeof caption);
        if (!caption[0])
            snprintf(caption, sizeof caption, "%s", summary);
        fr_mval_set_bool(tab, "is_table", true);
        fr_mval_set_string(tab, "name", def->name);
        fr_mval_set_number(tab, "number", b->n_tables);
        fr_mval_set_string(tab, "label", label);
        fr_mval_set_string(tab, "anchor", anchor);
        fr_mval_set_string(tab, "caption", caption);
        fr_mval_set_string(tab, "csv", csv_href);
        key_numbers(b, ds, tab);
        char finding[512];
        if (t == 0 && def->kind == FR_ITEM_TABLE &&
            rp_finding(b->vehicle, def->name, ds, finding, sizeof finding))
            fr_mval_set_string(tab, "finding", finding);
        fr_mval_append(items, tab);
        /* One table: the item's summary; several (or a figure's): each one's own title. */
        char what[512];
        snprintf(what, sizeof what, "%s",
                 nt > 1 || def->kind == FR_ITEM_FIGURE ? fr_dataset_table_title(ds, t) : def->summary);
        if (what[0] >= 'A' && what[0] <= 'Z' && !(what[1] >= 'A' && what[1] <= 'Z'))
            what[0] = (char)(what[0] - 'A' + 'a');
        add_ref(refs, label, anchor, "lists", what);
    }
}

fr_status rp_build_item(rp_build *b, const fr_figure_def *def, fr_mval *items, fr_mval *refs,
                        fr_error *err)
{
    char stem[96], summary[512];
    slug(def->name, stem, sizeof stem);
    rp_sentence(def->summary, summary, sizeof summary);
    char *semi = strstr(summary, "; its data"); /* list-only remarks stay out of captions */
    if (semi)
        *semi = '\0';
    bool is_figure = def->kind == FR_ITEM_FIGURE;
    if (is_figure && b->progress) {
        fprintf(stderr, "\rflatride: figure %zu of %zu (%s)\033[K", ++b->progress_i,
                b->progress_n, def->name);
        fflush(stderr);
    }
    fr_item_request req = {.def = def, .vehicle = b->vehicle};
    fr_dataset *ds = NULL;
    fr_item_timing tm = {0};
    fr_drawlist *dl = NULL; /* SVG figures: the chart as drawn, for the vector writer */
    fr_status st = b->vector ? fr_item_layout(fr_renderer_fontset(b->renderer), &req,
                                              is_figure ? &dl : NULL, &ds, NULL, NULL, &tm, err)
                             : fr_item_produce(b->renderer, &req, is_figure ? b->image : NULL,
                                               &ds, NULL, NULL, &tm, err);
    b->stats.compute_ms += tm.compute_ms;
    b->stats.render_ms += tm.layout_ms + tm.render_ms;
    fr_strbuf href = {0};
    uint8_t *png = NULL;
    size_t png_len = 0;
    fr_strbuf svg = {0};
    int width_px = 0, height_px = 0;
    if (st != FR_OK)
        goto done;
    if (is_figure && dl) {
        double t0 = rp_now_ms();
        st = fr_vector_render(b->vector, dl, FR_VECTOR_SVG, NULL, &svg, err);
        b->stats.encode_ms += rp_now_ms() - t0;
        width_px = fr_drawlist_width(dl), height_px = fr_drawlist_height(dl);
        if (st != FR_OK)
            goto done;
    } else if (is_figure) {
        width_px = b->image->width_px, height_px = b->image->height_px;
    }

    /* The data behind the item: written by the writer thread once the page has what it
     * needs from it, or here when the report embeds its files. */
    char csv_rel[160], png_rel[160];
    snprintf(csv_rel, sizeof csv_rel, "data/%s.csv", stem);
    snprintf(png_rel, sizeof png_rel, "figures/%s.%s", stem, dl ? "svg" : "png");
    fr_strbuf csv_link = {0};
    if (b->writer) {
        fr_strbuf_append(&csv_link, csv_rel);
    } else {
        double t1 = rp_now_ms();
        fr_strbuf csv = {0};
        st = fr_dataset_write_csv(ds, &csv, err);
        if (st == FR_OK)
            st = store(b, csv_rel, "text/csv", csv.data ? csv.data : "", csv.len, &csv_link, err);
        fr_strbuf_free(&csv);
        b->stats.data_ms += rp_now_ms() - t1;
    }

    if (st == FR_OK && is_figure) {
        if (b->writer) {
            fr_strbuf_append(&href, png_rel);
        } else if (dl) {
            st = store(b, png_rel, "image/svg+xml", svg.data, svg.len, &href, err);
        } else {
            double t2 = rp_now_ms();
            st = fr_png_encode(b->image, &png, &png_len, err);
            if (st == FR_OK)
                st = store(b, png_rel, "image/png", png, png_len, &href, err);
            b->stats.encode_ms += rp_now_ms() - t2;
        }
        if (st == FR_OK) {
            b->n_figures++;
            b->stats.n_figures++;
            char label[32], anchor[32], alt[700];
            snprintf(label, sizeof label, "Figure %d", b->n_figures);
            snprintf(anchor, sizeof anchor, "fig-%d", b->n_figures);
            snprintf(alt, sizeof alt, "%s: %s for %s", label, summary,
                     fr_vehicle_title(b->vehicle));
            fr_mval *it = fr_mval_object();
            fr_mval_set_bool(it, "is_figure", true);
            fr_mval_set_string(it, "name", def->name);
            fr_mval_set_number(it, "number", b->n_figures);
            fr_mval_set_string(it, "label", label);
            fr_mval_set_string(it, "anchor", anchor);
            fr_mval_set_string(it, "caption", summary);
            fr_mval_set_string(it, "alt", alt);
            fr_mval_set_string(it, "src", fr_strbuf_cstr(&href));
            fr_mval_set_number(it, "width", width_px);
            fr_mval_set_number(it, "height", height_px);
            fr_mval_set_string(it, "csv", fr_strbuf_cstr(&csv_link));
            key_numbers(b, ds, it);
            char finding[512];
            if (rp_finding(b->vehicle, def->name, ds, finding, sizeof finding))
                fr_mval_set_string(it, "finding", finding);
            fr_mval_append(items, it);
            add_ref(refs, label, anchor, "shows", def->summary);
        }
    }
    if (st == FR_OK)
        add_tables(b, def, ds, summary, fr_strbuf_cstr(&csv_link), !is_figure, items, refs);
    fr_strbuf_free(&csv_link);
    if (st == FR_OK && b->writer && dl) {
        size_t n = svg.len;
        st = rp_writer_submit_bytes(b->writer, ds, csv_rel, fr_strbuf_take(&svg), n, png_rel,
                                    err);
        ds = NULL; /* the writer owns both now */
    } else if (st == FR_OK && b->writer) {
        st = rp_writer_submit(b->writer, ds, is_figure ? b->image : NULL, csv_rel, png_rel, err);
        ds = NULL; /* the writer owns it now */
    }
done:
    free(png);
    fr_strbuf_free(&svg);
    fr_drawlist_destroy(dl);
    fr_strbuf_free(&href);
    fr_dataset_destroy(ds);
    return st;
}
