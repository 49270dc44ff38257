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

/* The value list (report_values.c) and the slide's bullets: what the curves show across the
 * family, then the item's notes; never a list of bare scalars. */
static void key_numbers(rp_build *b, const fr_dataset *ds, fr_mval *item)
{
    fr_mval *bullets = fr_mval_list();
    char summary[512];
    if (rp_values(b->vehicle, ds, !b->review, item, summary, sizeof summary))
        fr_mval_append(bullets, fr_mval_string(summary));
    for (size_t i = 0, n = fr_dataset_note_count(ds); i < n && fr_mval_length(bullets) < 3; i++) {
        if (!rp_note_is_bullet(ds, i, b->review))
            continue;
        const char *text;
        fr_dataset_note_at(ds, i, NULL, &text);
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
        fr_mval *tab = nt ? rp_table_of(b->vehicle, b->review, ds, t)
                           : rp_scalar_table(b->vehicle, ds);
        b->n_tables++;
        b->stats.n_tables++;
        char label[32], anchor[32], caption[512];
        snprintf(label, sizeof label, "Table %d", b->n_tables);
        snprintf(anchor, sizeof anchor, "tab-%d", b->n_tables);
        /* the heading without the export's statement of SI units: a matrix's caption names
         * the units shown */
        rp_sentence(nt ? fr_dataset_table_heading(ds, t) : summary, caption, sizeof caption);
        const fr_table_matrix matrix = nt ? fr_dataset_table_matrix(ds, t) : FR_TABLE_NO_MATRIX;
        if (matrix != FR_TABLE_NO_MATRIX) {
            bool rot = false;
            for (size_t r = 0; r < fr_dataset_table_rows(ds, t); r++)
                rot = rot || fr_dataset_table_rotation(ds, t, r);
            rp_matrix_caption(b->vehicle, matrix, rot, caption, sizeof caption);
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
                 nt > 1 || def->kind == FR_ITEM_FIGURE ? fr_dataset_table_heading(ds, t) : said);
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
    if (b->opts->progress) /* every item, so a section of tables shows its progress too */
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
