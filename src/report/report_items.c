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
#include <strings.h>

#include "flatride/chart.h"
#include "flatride/clock.h"
#include "flatride/dataset.h"
#include "flatride/display_units.h"
#include "flatride/figures.h"
#include "flatride/image.h"
#include "flatride/numfmt.h"
#include "flatride/output.h"
#include "flatride/pipeline.h"
#include "flatride/render.h"
#include "flatride/vehicle.h"
#include "report_private.h"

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

/* A cell that shows a number of the dataset's table: where it came from (row, column), so a
 * reader of the HTML (the unit cross-check test) can find the SI value behind it. */
static void add_data_cell(fr_mval *cells, const char *text, size_t row, size_t col)
{
    fr_mval *c = fr_mval_object();
    fr_mval_set_string(c, "text", text);
    fr_mval_set_bool(c, "numeric", true);
    char ref[48];
    snprintf(ref, sizeof ref, "%zu,%zu", row, col);
    fr_mval_set_string(c, "ref", ref);
    fr_mval_append(cells, c);
}

static bool lengthlike(int kind)
{
    return kind == FR_KIND_LENGTH || kind == FR_KIND_ACCEL || kind == FR_DISPLAY_AREA;
}

static bool same_word(const char *a, const char *b)
{
    return a && strcasecmp(a, b) == 0;
}

/* "RMS a (m/s²)" -> "RMS a": the report states the display unit itself. A parenthesis that
 * is not a unit ("Re(lambda)") stays. */
static void strip_unit(char *name)
{
    size_t n = strlen(name);
    if (n && (name[n - 1] == ')' || name[n - 1] == ']')) {
        char *open = strrchr(name, name[n - 1] == ')' ? '(' : '[');
        char inner[64] = "";
        if (open && (size_t)(name + n - 1 - open - 1) < sizeof inner)
            memcpy(inner, open + 1, (size_t)(name + n - 1 - open - 1));
        if (open && open > name && (fr_unit_find(inner) || strcmp(inner, "%") == 0)) {
            *open = '\0';
            for (n = strlen(name); n && name[n - 1] == ' '; n--)
                name[n - 1] = '\0';
        }
    }
}

/* A dataset table (SI) as a template table in the vehicle's display units. Lengths, and the
 * accelerations and areas built on them, share one scale per column, or per table when the
 * rows carry their own units (a "unit" column): body scale when the largest is >= 1 m. The
 * "shown" column of such tables (the figure's own formatting) is left out. */

/* Whether row r (a weight in N) is row m (a mass in kg) times g in every numeric column: in a
 * document that shows weights as the mass they weigh, the two rows would read the same. */
static bool weight_repeats_mass(const fr_dataset *ds, size_t t, size_t r, size_t m, size_t nc,
                                size_t unit_col)
{
    bool any = false;
    for (size_t c = 0; c < nc; c++) {
        if (c == unit_col)
            continue;
        fr_cell_view w = fr_dataset_table_cell(ds, t, r, c), k = fr_dataset_table_cell(ds, t, m, c);
        if (w.kind != FR_CELL_NUMBER || k.kind != FR_CELL_NUMBER)
            continue;
        if (!(fabs(w.value - k.value * FR_G_M_PER_S2) <= 1e-9 * fabs(w.value)))
            return false;
        any = true;
    }
    return any;
}

static fr_mval *table_of(rp_build *b, const fr_dataset *ds, size_t t)
{
    const fr_vehicle *v = b->vehicle;
    size_t nc = fr_dataset_table_columns(ds, t), nr = fr_dataset_table_rows(ds, t);
    size_t unit_col = (size_t)-1;
    for (size_t c = 0; c < nc; c++)
        if (same_word(fr_dataset_table_header(ds, t, c), "unit"))
            unit_col = c;
    int col_kind[64];
    fr_display_scale col_scale[64];
    bool skip[64] = {false}, numeric[64] = {false};
    if (nc > 64)
        nc = 64;
    double row_len_max = 0; /* the largest length in a table whose rows carry units */
    for (size_t c = 0; c < nc; c++) {
        /* a column the figure described: its descriptor says what it is; the others still
         * go by their unit and header text */
        const fr_quantity *cq = fr_dataset_table_quantity(ds, t, c);
        col_kind[c] = cq ? fr_display_kind_of(cq)
                         : fr_display_kind_of_quantity(fr_dataset_table_unit(ds, t, c),
                                                       fr_dataset_table_header(ds, t, c));
        double len_max = 0;
        for (size_t r = 0; r < nr; r++) {
            fr_cell_view cv = fr_dataset_table_cell(ds, t, r, c);
            if (cv.kind != FR_CELL_NUMBER)
                continue;
            numeric[c] = true;
            if (isfinite(cv.value) && fabs(cv.value) > len_max)
                len_max = fabs(cv.value);
            if (unit_col != (size_t)-1 &&
                fr_display_kind_of_si(fr_dataset_table_cell(ds, t, r, unit_col).text) ==
                    FR_KIND_LENGTH &&
                isfinite(cv.value) && fabs(cv.value) > row_len_max)
                row_len_max = fabs(cv.value);
        }
        col_scale[c] = col_kind[c] == FR_KIND_LENGTH ? fr_display_scale_for(len_max) : FR_SCALE_PART;
        if (unit_col != (size_t)-1 && same_word(fr_dataset_table_header(ds, t, c), "shown"))
            skip[c] = true;
        if (b->review && same_word(fr_dataset_table_header(ds, t, c), "course"))
            skip[c] = true; /* the course's own numbers: the course profile's business */
    }
    fr_display_scale row_scale = fr_display_scale_for(row_len_max);

    fr_mval *tab = fr_mval_object();
    fr_mval *cols = fr_mval_list();
    for (size_t c = 0; c < nc; c++) {
        if (skip[c])
            continue;
        const char *unit = fr_dataset_table_unit(ds, t, c);
        char head[300], name[200];
        char raw[200];
        rp_pretty_symbols(fr_dataset_table_header(ds, t, c), raw, sizeof raw);
        rp_sentence(raw, name, sizeof name);
        if (col_kind[c] >= 0) {
            strip_unit(name);
            const char *ut = rp_unit_text(v, col_kind[c], col_scale[c]);
            if (ut[0])
                snprintf(head, sizeof head, "%s (%s)", name, ut);
            else
                snprintf(head, sizeof head, "%s", name);
        } else if (unit && unit[0] && strcmp(unit, "1") != 0) {
            /* the values stay in `unit` here (only imperial tables are converted below), so
             * the header names it rather than the system's display unit (rad, not deg) */
            char u[64];
            rp_pretty_units(unit, u, sizeof u);
            snprintf(head, sizeof head, "%s (%s)", name, u);
        } else {
            snprintf(head, sizeof head, "%s", name);
        }
        add_cell(cols, head, numeric[c]);
    }
    fr_mval_set(tab, "columns", cols);
    fr_mval *rows = fr_mval_list();
    int prev_kind = -1;
    size_t prev_row = 0;
    for (size_t r = 0; r < nr; r++) {
        int rk = -1;
        if (unit_col != (size_t)-1) {
            fr_cell_view label = fr_dataset_table_cell(ds, t, r, 0);
            rk = fr_display_kind_of_quantity(fr_dataset_table_cell(ds, t, r, unit_col).text,
                                             label.kind == FR_CELL_NUMBER ? NULL : label.text);
        }
        bool repeats = rk == FR_DISPLAY_WEIGHT && prev_kind == FR_KIND_MASS &&
                       weight_repeats_mass(ds, t, r, prev_row, nc, unit_col);
        prev_kind = rk;
        prev_row = r;
        if (repeats)
            continue; /* the document shows weights as masses: the row above says it */
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        fr_display_scale rs = lengthlike(rk) ? row_scale : FR_SCALE_PART;
        for (size_t c = 0; c < nc; c++) {
            if (skip[c])
                continue;
            fr_cell_view cv = fr_dataset_table_cell(ds, t, r, c);
            if (c == unit_col) {
                char u[64];
                rp_pretty_units(cv.text, u, sizeof u);
                add_cell(cells, rk >= 0 ? rp_unit_text(v, rk, rs) : (strcmp(u, "1") ? u : ""),
                         false);
                continue;
            }
            if (cv.kind != FR_CELL_NUMBER) {
                add_cell(cells, cv.text, false);
                continue;
            }
            if (!isfinite(cv.value)) {
                add_cell(cells, "\xe2\x80\x94", true); /* em dash: no value */
                continue;
            }
            if (rp_matrix_table(fr_dataset_table_name(ds, t))) {
                char entry[96];
                rp_matrix_cell(v, fr_dataset_table_name(ds, t),
                               fr_dataset_table_cell(ds, t, r, 0).text,
                               fr_dataset_table_header(ds, t, c), cv.value, entry, sizeof entry);
                add_data_cell(cells, entry, r, c);
                continue;
            }
            /* a column with a unit of its own ("at (s)") keeps it beside the row's unit */
            bool by_row = unit_col != (size_t)-1 && col_kind[c] < 0;
            int kind = by_row ? rk : col_kind[c];
            fr_display_scale sc = by_row ? rs : col_scale[c];
            char num[64];
            const fr_display_unit *du =
                kind >= 0 ? fr_display_unit_of(fr_vehicle_unit_system(v), kind, sc) : NULL;
            double shown = du ? fr_display_from_si(du, cv.value) : cv.value;
            if (kind < 0 && fabs(shown) < 1e-12)
                shown = 0; /* a share of 5e-33 is rounding noise: none */
            fr_fmt_sig(shown, 4, num, sizeof num);
            add_data_cell(cells, num, r, c);
        }
        fr_mval_set(row, "cells", cells);
        fr_mval_append(rows, row);
    }
    fr_mval_set_bool(tab, "dense", nr > 12);
    size_t shown_cols = 0;
    for (size_t c = 0; c < nc; c++)
        shown_cols += !skip[c];
    fr_mval_set_bool(tab, "wide", shown_cols > 6); /* smaller text on a slide */
    fr_mval_set(tab, "rows", rows);
    fr_mval_set_string(tab, "data_table", fr_dataset_table_name(ds, t));
    fr_mval_set_bool(tab, "unit_col", unit_col != (size_t)-1);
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
        rp_fmt_scalar(b->vehicle, s.value, s.q, value, sizeof value);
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

/* The value list (report_values.c) and the slide's bullets: what the curves show across the
 * family, then the item's notes; never a list of bare scalars. */
static void key_numbers(rp_build *b, const fr_dataset *ds, fr_mval *item)
{
    fr_mval *bullets = fr_mval_list();
    char summary[512];
    if (rp_values(b->vehicle, ds, !b->review, item, summary, sizeof summary))
        fr_mval_append(bullets, fr_mval_string(summary));
    for (size_t i = 0, n = fr_dataset_note_count(ds); i < n && fr_mval_length(bullets) < 3; i++) {
        const char *key, *text;
        fr_dataset_note_at(ds, i, &key, &text);
        if (strncmp(key, "erratum", 7) == 0 && b->review)
            continue;
        if (strcmp(key, "matrix_units") == 0)
            continue; /* the data's SI units; the matrices' captions name the units shown */
        if (strlen(text) < 24 || !strchr(text, ' '))
            continue; /* a bare value ("pitch", "pass") is not a finding */
        char sentence[400];
        rp_sentence(text, sentence, sizeof sentence);
        fr_mval_append(bullets, fr_mval_string(sentence));
    }
    fr_mval_set(item, "bullets", bullets);
    if (summary[0])
        fr_mval_set_string(item, "family_summary", summary);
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
                       const char *said, const char *summary, const char *csv_href,
                       bool scalars_if_none, fr_mval *items, fr_mval *refs)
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
        if (nt && rp_matrix_table(fr_dataset_table_name(ds, t))) {
            bool rot = false;
            for (size_t r = 0; r < fr_dataset_table_rows(ds, t); r++) {
                const char *dof = fr_dataset_table_cell(ds, t, r, 0).text;
                rot = rot || rp_dof_is_rotation(dof);
            }
            rp_matrix_caption(b->vehicle, fr_dataset_table_name(ds, t), rot, caption,
                              sizeof caption);
        }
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
            rp_finding(b->vehicle, def->name, ds, b->review, finding, sizeof finding))
            fr_mval_set_string(tab, "finding", finding);
        fr_mval_append(items, tab);
        /* One table: the item's summary; several (or a figure's): each one's own title. */
        char what[512];
        snprintf(what, sizeof what, "%s",
                 nt > 1 || def->kind == FR_ITEM_FIGURE ? fr_dataset_table_title(ds, t) : said);
        char *si_note = strstr(what, ", SI: "); /* a matrix: its caption names the units shown */
        if (si_note && rp_matrix_table(fr_dataset_table_name(ds, t)))
            *si_note = '\0';
        rp_lower_first(what);
        add_ref(refs, label, anchor, "lists", what);
    }
}

fr_status rp_build_item(rp_build *b, const fr_figure_def *def, fr_mval *items, fr_mval *refs,
                        fr_error *err)
{
    char stem[96], said[512], summary[512];
    slug(def->name, stem, sizeof stem);
    fr_figure_summary(def, !b->review, said, sizeof said); /* the review cites no slides */
    rp_sentence(said, summary, sizeof summary);
    bool is_figure = def->kind == FR_ITEM_FIGURE;
    if (is_figure && b->opts->progress)
        b->opts->progress(b->opts->progress_ctx, b->progress_i++, b->progress_n);
    /* the plan asked fr_item_applies already */
    fr_item_request req = {.def = def, .vehicle = b->vehicle, .applies_checked = true,
                              .review = b->review};
    rp_figure_look_apply(&b->look, def, &req);
    fr_item_built built;
    rp_csv csv = {0}; /* the data as CSV when the model thread formatted it */
    if (rp_prebuild_take(b->prebuild, def, &built, &csv))
        req.built = &built; /* produce consumes it */
    fr_dataset *ds = NULL;
    fr_item_timing tm = {0};
    fr_drawlist *dl = NULL;
    fr_status st = fr_item_layout(fr_output_fontset(b->output), &req, is_figure ? &dl : NULL,
                                  &ds, NULL, NULL, &tm, err);
    b->stats.compute_ms += tm.compute_ms;
    b->stats.render_ms += tm.layout_ms;
    fr_strbuf href = {0};
    fr_output_page *page = NULL; /* the figure drawn by the report's backend */
    uint8_t *bytes = NULL;
    size_t n_bytes = 0;
    int width_px = 0, height_px = 0;
    if (st != FR_OK)
        goto done;
    if (is_figure) {
        double t0 = fr_clock_ms();
        st = fr_output_draw(b->output, dl, NULL, &page, err);
        b->stats.render_ms += fr_clock_ms() - t0;
        if (st != FR_OK) {
            fr_error_prefix(err, "%s", def->name);
            goto done;
        }
        /* the page's size in CSS px: what the figure is shown at, whatever its pixels */
        width_px = req.width_lpx ? req.width_lpx : fr_output_page_width_px(page);
        height_px = req.height_lpx ? req.height_lpx : fr_output_page_height_px(page);
    }

    /* The data behind the item: written by a writer thread once the page has what it
     * needs from it, or here when the report embeds its files. */
    char csv_rel[160], png_rel[160];
    snprintf(csv_rel, sizeof csv_rel, "data/%s.csv", stem);
    snprintf(png_rel, sizeof png_rel, "figures/%s.%s", stem,
             fr_output_ext(fr_output_format_of(b->output)));
    fr_strbuf csv_link = {0};
    if (b->writer) {
        fr_strbuf_append(&csv_link, csv_rel);
    } else {
        double t1 = fr_clock_ms();
        st = rp_csv_ensure(ds, &csv, err);
        if (st == FR_OK)
            st = store(b, csv_rel, "text/csv", csv.text.data ? csv.text.data : "", csv.text.len,
                       &csv_link, err);
        b->stats.data_ms += fr_clock_ms() - t1 + csv.ms;
    }

    if (st == FR_OK && is_figure) {
        if (b->writer) {
            fr_strbuf_append(&href, png_rel);
        } else {
            double t2 = fr_clock_ms();
            st = fr_output_page_encode(page, &bytes, &n_bytes, err);
            if (st == FR_OK)
                st = store(b, png_rel, fr_output_media_type(fr_output_format_of(b->output)),
                           bytes, n_bytes, &href, err);
            b->stats.encode_ms += fr_clock_ms() - t2;
        }
        if (st == FR_OK && (href.failed || csv_link.failed)) /* a page without its links */
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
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
            if (rp_finding(b->vehicle, def->name, ds, b->review, finding, sizeof finding))
                fr_mval_set_string(it, "finding", finding);
            fr_mval_append(items, it);
            add_ref(refs, label, anchor, "shows", said);
        }
    }
    if (st == FR_OK)
        add_tables(b, def, ds, said, summary, fr_strbuf_cstr(&csv_link), !is_figure, items,
                   refs);
    fr_strbuf_free(&csv_link);
    if (st == FR_OK && b->writer) {
        st = rp_writer_submit(b->writer, ds, &csv, page, csv_rel, png_rel, err);
        ds = NULL; /* the writer owns both now */
        page = NULL;
    }
done:
    rp_csv_free(&csv);
    free(bytes);
    fr_output_page_free(page);
    fr_drawlist_destroy(dl);
    fr_strbuf_free(&href);
    fr_dataset_destroy(ds);
    return st;
}
