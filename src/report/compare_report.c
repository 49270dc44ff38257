/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The comparison report: base vs candidate at the base's study conditions, the verdicts, the
 * inputs that differ (compare_inputs.c), every scalar with its change (compare_rows.c) in
 * the report's sections, overlaid figures. Built beside the single-vehicle report, from the
 * same catalogue and pipeline. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/compare_report.h"
#include "flatride/datadir.h"
#include "flatride/dataset.h"
#include "flatride/display_units.h"
#include "flatride/fileio.h"
#include "flatride/image.h"
#include "flatride/mustache.h"
#include "flatride/numfmt.h"
#include "flatride/pipeline.h"
#include "flatride/render.h"
#include "flatride/report.h"
#include "flatride/output.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"
#include "compare_private.h"
#include "report_private.h"

/* Whether def is an item of section sec's pass (0: tables, 1: figures) that the options keep. */
static bool item_of(const fr_compare_report_options *o, const fr_figure_def *def,
                    const char *sec, int pass)
{
    return (def->kind == FR_ITEM_TABLE) == (pass == 0) && !def->not_in_report &&
           strcmp(rp_section_id_of(def), sec) == 0 &&
           rp_section_in(o->sections, o->skip_sections, sec);
}

/* The items the comparison builds, in its order, into defs (room for the catalogue): those
 * of the sections kept that apply to both vehicles. Their count is the progress's total, as
 * the one-vehicle report counts, and their models are built ahead in this order. */
static size_t plan_items(const fr_compare_report_options *o, const fr_vehicle *const *pair,
                         const char *const *ids, size_t n_sections,
                         const fr_figure_def **defs)
{
    size_t n = 0;
    for (size_t sec_i = 0; sec_i < n_sections; sec_i++)
        for (int pass = 0; pass < 2; pass++)
            for (size_t i = 0; i < fr_catalogue_count(); i++) {
                const fr_figure_def *def = fr_catalogue_at(i);
                fr_error why = {0};
                if (item_of(o, def, ids[sec_i], pass) &&
                    fr_item_applies(def, pair[0], &why) == FR_OK &&
                    fr_item_applies(def, pair[1], &why) == FR_OK)
                    defs[n++] = def;
            }
    return n;
}

/* An item left out of the comparison, with its reason (one line). */
static void leave_out(fr_mval *left_out, const fr_figure_def *def,
                      const fr_vehicle *const *pair, const char *reason)
{
    char said[1024], pretty[1024], name[1024];
    fr_figure_summary(def, false, said, sizeof said);
    rp_pretty_symbols(said, pretty, sizeof pretty);
    rp_sentence(pretty, name, sizeof name);
    /* the message names the item by its id ("ride-comfort (Softer front): ..."), which the
     * row's summary does in words, and a vehicle by its name ("vehicle 'si_hatch'"), which
     * the page does by its title */
    char text[1024];
    size_t id_len = strlen(def->name);
    const char *rest = NULL;
    if (strncmp(reason, def->name, id_len) == 0 && (reason[id_len] == ' ' || reason[id_len] == ':'))
        rest = strstr(reason + id_len, ": ");
    if (rest && reason[id_len] == ' ' && reason[id_len + 1] == '(')
        snprintf(text, sizeof text, "%.*s: %s", (int)(rest - 1 - (reason + id_len + 2)),
                 reason + id_len + 2, rest + 2);
    else
        snprintf(text, sizeof text, "%s", rest ? rest + 2 : reason);
    for (int k = 0; k < 2; k++) {
        char quoted[200];
        snprintf(quoted, sizeof quoted, "vehicle '%s'", fr_vehicle_name(pair[k]));
        char *at = strstr(text, quoted);
        if (at) {
            char tail[1024];
            snprintf(tail, sizeof tail, "%s", at + strlen(quoted));
            snprintf(at, sizeof text - (size_t)(at - text), "%s%s", fr_vehicle_title(pair[k]),
                     tail);
        }
    }
    char plain[1024];
    rp_words_of_keys(text, plain, sizeof plain);
    fr_mval *row = fr_mval_object();
    fr_mval_set_string(row, "name", name);
    fr_mval_set_string(row, "reason", plain);
    fr_mval_append(left_out, row);
}

/* A failure of one item that leaves the rest of the comparison standing: the vehicle or a
 * model refuses it, as an item the one-vehicle report leaves out. */
static bool item_failure(fr_status st)
{
    return st == FR_ERR_INPUT || st == FR_ERR_NOT_FOUND || st == FR_ERR_NUMERIC;
}

fr_status fr_compare_report_build(const fr_compare_report_options *o, fr_error *err)
{
    if (!o || !o->base || !o->candidate)
        return fr_error_set(err, FR_ERR_USAGE, "a comparison needs a base and a candidate");
    if (rp_check_section_list("--sections", o->sections, err) != FR_OK ||
        rp_check_section_list("--skip", o->skip_sections, err) != FR_OK)
        return err->status;
    bool review = o->profile == FR_REPORT_PROFILE_REVIEW ||
                  (o->profile == FR_REPORT_PROFILE_AUTO &&
                   strncmp(fr_vehicle_source(o->base), "builtin:", 8) != 0);
    bool svg = o->figures == FR_REPORT_FIGURES_SVG;
    char templates_dir[4096];
    if (fr_data_subdir(o->templates_dir, "templates", templates_dir, sizeof templates_dir,
                       err) != FR_OK)
        return err->status;
    char date[11];
    if (o->date)
        snprintf(date, sizeof date, "%s", o->date);
    else if (fr_report_date(date, err) != FR_OK)
        return err->status;
    const char *dir = o->output_dir ? o->output_dir : "out/compare";
    /* As the report is: built beside the target and swapped in whole, so a failure or a kill
     * leaves the previous comparison as it was. Only an empty directory or one that
     * flatride's manifest proves it wrote may be replaced. */
    rp_dir_build build;
    if (rp_dir_build_begin(dir, &build, err) != FR_OK)
        return err->status;
    char *root_dir = fr_str_dup(build.tmp);
    if (!root_dir) {
        rp_dir_build_abort(&build);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    rp_files files = {.root = root_dir}; /* owns root_dir */
    /* like with like: the candidate at the base's study conditions, unless asked otherwise */
    fr_vehicle *cand_at_base = NULL;
    if (!o->own_conditions) {
        cand_at_base = rp_compare_at_base_conditions(o->base, o->candidate, err);
        if (!cand_at_base) {
            rp_files_free(&files);
            rp_dir_build_abort(&build);
            return err->status;
        }
    }
    const fr_vehicle *pair[2] = {o->base, cand_at_base ? cand_at_base : o->candidate};
    const char *names[2] = {o->base_name ? o->base_name : fr_vehicle_title(o->base),
                            o->candidate_name ? o->candidate_name
                                              : fr_vehicle_title(o->candidate)};

    fr_mval *root = fr_mval_object();
    fr_mval_set_string(root, "version", FLATRIDE_VERSION);
    fr_mval_set_string(root, "base", names[0]);
    fr_mval_set_string(root, "candidate", names[1]);
    fr_mval_set_string(root, "base_source", fr_vehicle_source(o->base));
    fr_mval_set_string(root, "candidate_source", fr_vehicle_source(o->candidate));
    fr_mval_set_string(root, "date", date);
    char units[96];
    fr_display_system_summary(fr_vehicle_unit_system(o->base), units, sizeof units);
    fr_mval_set_string(root, "units", units);
    /* the inputs that changed are the comparison's params section */
    bool show_changes = rp_section_in(o->sections, o->skip_sections, "params");
    fr_mval *ch = show_changes ? rp_compare_changes(o->base, o->candidate, !o->own_conditions)
                               : fr_mval_list();
    char cond_base[256], cond_cand[256];
    rp_compare_conditions_text(pair[0], cond_base, sizeof cond_base);
    rp_compare_conditions_text(pair[1], cond_cand, sizeof cond_cand);
    bool same_conditions = strcmp(cond_base, cond_cand) == 0;
    fr_mval_set_bool(root, "own_conditions", o->own_conditions);
    fr_mval_set_bool(root, "same_conditions", same_conditions);
    fr_mval_set_string(root, "conditions_base", cond_base);
    fr_mval_set_string(root, "conditions_candidate", cond_cand);
    fr_mval_set_bool(root, "show_changes", show_changes);
    fr_mval_set_bool(root, "has_changes", fr_mval_length(ch) > 0);
    fr_mval_set(root, "changes", ch);
    fr_mval *verdicts = fr_mval_list(), *left_out = fr_mval_list();
    /* the results in the one-vehicle report's sections, in its order */
    enum { MAX_SECTIONS = 16 };
    const char *const *ids = fr_report_section_ids();
    fr_mval *sec_items[MAX_SECTIONS] = {0}, *sec_same[MAX_SECTIONS] = {0};
    size_t n_sections = 0;
    while (ids[n_sections] && n_sections < MAX_SECTIONS) {
        sec_items[n_sections] = fr_mval_list();
        sec_same[n_sections] = fr_mval_list();
        n_sections++;
    }
    int n_tables = 0, n_figures = 0;
    fr_mval *shown = fr_mval_object(); /* the rows shown so far (rp_compare_scalar_rows) */

    fr_output *out = fr_output_open(svg ? FR_OUTPUT_SVG : FR_OUTPUT_PNG, NULL, err);
    fr_status st = out ? FR_OK : err->status;
    /* as the one-vehicle report: figure k is encoded and written on the writer's threads
     * while figure k+1 is computed and drawn here (each file's bytes are its own item's) */
    rp_writer *writer = NULL;
    if (st == FR_OK) {
        writer = rp_writer_start(&files, o->n_jobs ? o->n_jobs : 2, err);
        st = writer ? FR_OK : err->status;
    }
    /* section by section, and in each its tables first, then its figures (each with its
     * table): the order of `flatride list` within each kind; numbered in that order */
    const fr_figure_def **plan = calloc(fr_catalogue_count() + 1, sizeof *plan);
    if (!plan && st == FR_OK)
        st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    size_t n_items = plan ? plan_items(o, pair, ids, n_sections, plan) : 0, n_done = 0;
    /* as the one-vehicle report: the models of the next items are computed on other threads
     * while this one lays out and draws (each result depends only on its item) */
    rp_prebuild *prebuild = NULL;
    if (st == FR_OK) {
        prebuild = rp_prebuild_start_pair(pair, review, plan, n_items,
                                          o->n_jobs ? o->n_jobs : 2, err);
        st = prebuild ? FR_OK : err->status;
    }
    for (size_t sec_i = 0; sec_i < n_sections && st == FR_OK; sec_i++)
    for (int pass = 0; pass < 2 && st == FR_OK; pass++) {
        for (size_t i = 0; i < fr_catalogue_count() && st == FR_OK; i++) {
            const fr_figure_def *def = fr_catalogue_at(i);
            if (!item_of(o, def, ids[sec_i], pass))
                continue;
            fr_error why = {0};
            bool applies = true;
            for (int k = 0; k < 2 && applies; k++)
                applies = fr_item_applies(def, pair[k], &why) == FR_OK;
            if (!applies) {
                leave_out(left_out, def, pair, why.message);
                continue;
            }
            if (o->progress)
                o->progress(o->progress_ctx, n_done++, n_items);
            char said[1024], summary[1024];
            char pretty[1024];
            size_t sec = sec_i;
            fr_figure_summary(def, !review, said, sizeof said); /* the review cites no slides */
            rp_pretty_symbols(said, pretty, sizeof pretty);
            rp_sentence(pretty, summary, sizeof summary);
            fr_dataset *data[2] = {NULL, NULL};
            bool draw = def->kind == FR_ITEM_FIGURE;
            /* the figure options of the one-vehicle report: each item at its own size */
            fr_item_built built[2] = {{0}, {0}};
            rp_csv no_csv; /* the pair's threads format none */
            bool ahead = rp_prebuild_take(prebuild, def, &built[0], &no_csv) &&
                         rp_prebuild_take(prebuild, def, &built[1], &no_csv);
            fr_item_request req = {.def = def, .vehicle = o->base, .applies_checked = true,
                                   .review = review, .built = ahead ? built : NULL};
            fr_error item_err = {0};
            fr_drawlist *dl = NULL;
            fr_output_page *page = NULL;
            fr_status ist = fr_item_layout_compare(fr_output_fontset(out), &req, pair, names, 2,
                                                   draw ? &dl : NULL, data, NULL, NULL, NULL,
                                                   &item_err);
            fr_item_built_release(&built[0]); /* what the layout did not take */
            fr_item_built_release(&built[1]);
            if (ist == FR_OK && draw) {
                ist = fr_output_draw(out, dl, NULL, &page, &item_err);
                if (ist != FR_OK)
                    fr_error_prefix(&item_err, "%s", def->name);
            }
            fr_drawlist_destroy(dl);
            if (item_failure(ist)) {
                leave_out(left_out, def, pair, item_err.message);
                fr_dataset_destroy(data[0]); /* layout can succeed and drawing still fail */
                fr_dataset_destroy(data[1]);
                continue;
            }
            if (ist != FR_OK)
                st = fr_error_set(err, ist, "%s", item_err.message);
            if (st == FR_OK && draw) {
                char file[256];
                snprintf(file, sizeof file, "%s.%s", def->name,
                         fr_output_ext(fr_output_format_of(out)));
                char label[32], anchor[32], alt[1400], caption[2048];
                snprintf(label, sizeof label, "Figure %d", ++n_figures);
                snprintf(anchor, sizeof anchor, "fig-%d", n_figures);
                snprintf(alt, sizeof alt, "%s: %s, %s and %s", label, summary, names[0], names[1]);
                if (same_conditions)
                    snprintf(caption, sizeof caption, "%s", summary);
                else /* each at its own conditions: the caption names both */
                    snprintf(caption, sizeof caption, "%s; %s at %s, %s at %s", summary,
                             names[0], cond_base, names[1], cond_cand);
                fr_mval *f = fr_mval_object();
                fr_mval_set_string(f, "name", def->name);
                fr_mval_set_string(f, "label", label);
                fr_mval_set_string(f, "anchor", anchor);
                fr_mval_set_string(f, "caption", caption);
                fr_mval_set_string(f, "alt", alt);
                fr_mval_set_string(f, "src", file);
                fr_mval_set_number(f, "width", fr_output_page_width_px(page));
                fr_mval_set_number(f, "height", fr_output_page_height_px(page));
                fr_mval_set_bool(f, "is_figure", true);
                fr_mval_append(sec_items[sec], f); /* its table, if any, follows it */
                st = rp_writer_submit(writer, NULL, NULL, page, NULL, file, err);
                page = NULL; /* the writer owns it now */
            }
            fr_output_page_free(page);
            if (st == FR_OK && fr_dataset_scalar_count(data[0]) > 0) {
                fr_mval *rows = rp_compare_scalar_rows(o->base, data[0], data[1], review,
                                                      shown);
                bool any_changed = false;
                for (size_t r = 0; r < fr_mval_length(rows) && !any_changed; r++)
                    any_changed = fr_mval_num(fr_mval_get(fr_mval_item(rows, r), "changed")) != 0;
                if (fr_mval_length(rows) > 0 && !any_changed) {
                    /* the road's spectra, the study's own numbers: one line, not a table of
                     * equal pairs */
                    fr_mval *same = fr_mval_object();
                    fr_mval_set_string(same, "summary", summary);
                    fr_mval_append(sec_same[sec], same);
                }
                if (fr_mval_length(rows) == 0 || !any_changed) {
                    fr_mval_destroy(rows);
                } else {
                    char label[32], anchor[32];
                    snprintf(label, sizeof label, "Table %d", ++n_tables);
                    snprintf(anchor, sizeof anchor, "tab-%d", n_tables);
                    fr_mval *it = fr_mval_object();
                    fr_mval_set_string(it, "name", def->name);
                    fr_mval_set_string(it, "label", label);
                    fr_mval_set_string(it, "anchor", anchor);
                    if (draw) { /* under its figure: the caption would repeat the figure's */
                        char of[64];
                        snprintf(of, sizeof of, "The values of Figure %d", n_figures);
                        fr_mval_set_string(it, "summary", of);
                    } else {
                        fr_mval_set_string(it, "summary", summary);
                    }
                    fr_mval_set(it, "scalars", rows);
                    fr_mval_set_bool(it, "is_table", true);
                    fr_mval_append(sec_items[sec], it);
                }
            }
            if (st == FR_OK)
                rp_compare_verdict_rows(verdicts, o->base, summary, data[0], data[1]);
            fr_dataset_destroy(data[0]);
            fr_dataset_destroy(data[1]);
        }
    }
    rp_prebuild_stop(prebuild);
    free(plan);
    /* every figure written (or the first write error) before the page and the manifest */
    fr_error werr = {0};
    fr_status wst = rp_writer_finish(writer, NULL, &werr);
    if (st == FR_OK && wst != FR_OK)
        st = fr_error_set(err, wst, "%s", werr.message);
    fr_output_close(out);
    fr_mval *sections = fr_mval_list();
    for (size_t s = 0; s < n_sections; s++) {
        if (fr_mval_length(sec_items[s]) + fr_mval_length(sec_same[s]) == 0) {
            fr_mval_destroy(sec_items[s]);
            fr_mval_destroy(sec_same[s]);
            continue;
        }
        fr_mval *sec = fr_mval_object();
        fr_mval_set_string(sec, "id", ids[s]);
        fr_mval_set_string(sec, "heading", rp_section_heading(ids[s]));
        fr_mval_set(sec, "items", sec_items[s]);
        fr_mval_set_bool(sec, "has_same", fr_mval_length(sec_same[s]) > 0);
        fr_mval_set(sec, "same", sec_same[s]);
        fr_mval_append(sections, sec);
    }
    fr_mval_set(root, "sections", sections);
    fr_mval_destroy(shown);
    fr_vehicle_destroy(cand_at_base);
    fr_mval_set(root, "verdicts", verdicts);
    fr_mval_set_bool(root, "has_left_out", fr_mval_length(left_out) > 0);
    fr_mval_set(root, "left_out", left_out);
    if (st == FR_OK && fr_mval_failed(root))
        st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    fr_strbuf html = {0};
    if (st == FR_OK)
        st = fr_mustache_render_dir(templates_dir, "compare", root, &html, err);
    if (st == FR_OK)
        st = html.failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory")
                         : rp_files_write(&files, "index.html", html.data, html.len, err);
    if (st == FR_OK)
        st = rp_files_write_manifest(&files, err);
    if (st == FR_OK)
        st = rp_dir_build_commit(&build, err);
    else
        rp_dir_build_abort(&build);
    /* done once the directory is in place, 0 of 0 too (a selection with no item), as the
     * one-vehicle report says it */
    if (st == FR_OK && o->progress)
        o->progress(o->progress_ctx, n_items, n_items);
    rp_files_free(&files);
    fr_strbuf_free(&html);
    fr_mval_destroy(root);
    return st;
}
