/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The comparison report: base vs candidate, inputs that differ, every scalar with its change,
 * verdicts side by side, overlaid figures. Built beside the single-vehicle report, from the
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
#include "report_private.h"

enum { FIGURE_WIDTH_LPX = 1200, FIGURE_HEIGHT_LPX = 750 };

static bool same_number(double a, double b)
{
    return a == b || (isnan(a) && isnan(b)) || fabs(a - b) <= 1e-12 * fmax(fabs(a), fabs(b));
}

/* One key's value as a vehicle shows it ("2364 lb/ft", "-" when absent). */
static void shown_key(const fr_vehicle *v, const fr_vehicle_key_info *k, const char *key,
                      fr_display_scale scale, char *buf, size_t n)
{
    if (k->type == FR_KEY_TEXT || k->type == FR_KEY_CHOICE) {
        snprintf(buf, n, "%s", fr_vehicle_text(v, key));
    } else if (!fr_vehicle_has(v, key)) {
        snprintf(buf, n, "-");
    } else if (k->type == FR_KEY_NUMBER && k->kind != FR_KIND_RATIO) {
        /* in the comparison's display unit, as every result below */
        double si;
        fr_vehicle_value(v, key, &si);
        rp_fmt_scaled(v, (int)k->kind, scale, si, 5, buf, n);
    } else {
        fr_vehicle_format_key(v, key, buf, n);
        if (!buf[0]) {
            double x;
            fr_vehicle_value(v, key, &x);
            fr_fmt_sig(x, 6, buf, n);
        }
    }
}

static bool key_differs(const fr_vehicle *a, const fr_vehicle *b, const fr_vehicle_key_info *k,
                        const char *key)
{
    if (k->type == FR_KEY_TEXT || k->type == FR_KEY_CHOICE)
        return strcmp(fr_vehicle_text(a, key), fr_vehicle_text(b, key)) != 0;
    if (fr_vehicle_has(a, key) != fr_vehicle_has(b, key))
        return true;
    if (k->type == FR_KEY_LIST) {
        const double *x, *y;
        size_t nx = fr_vehicle_list(a, key, &x);
        size_t ny = fr_vehicle_list(b, key, &y);
        if (nx != ny)
            return true;
        for (size_t i = 0; i < nx; i++)
            if (!same_number(x[i], y[i]))
                return true;
        return false;
    }
    double x, y;
    fr_vehicle_value(a, key, &x);
    fr_vehicle_value(b, key, &y);
    return !same_number(x, y);
}

static fr_mval *changes(const fr_vehicle *a, const fr_vehicle *b)
{
    fr_mval *list = fr_mval_list();
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        char key[128];
        snprintf(key, sizeof key, "%s.%s", k->section, k->name);
        /* the unit system was made one for the comparison */
        if (strcmp(key, "vehicle.units") == 0 || !key_differs(a, b, k, key))
            continue;
        /* both sides of a length at one scale, from the larger */
        double xa = 0, xb = 0;
        if (k->type != FR_KEY_NUMBER || !fr_vehicle_value(a, key, &xa) || !isfinite(xa))
            xa = 0;
        if (k->type != FR_KEY_NUMBER || !fr_vehicle_value(b, key, &xb) || !isfinite(xb))
            xb = 0;
        fr_display_scale scale = k->kind == FR_KIND_LENGTH
                                     ? fr_display_scale_for(fmax(fabs(xa), fabs(xb)))
                                     : FR_SCALE_PART;
        char va[256], vb[256];
        shown_key(a, k, key, scale, va, sizeof va);
        shown_key(b, k, key, scale, vb, sizeof vb);
        fr_mval *row = fr_mval_object();
        fr_mval_set_string(row, "key", key);
        fr_mval_set_string(row, "base", va);
        fr_mval_set_string(row, "candidate", vb);
        fr_mval_append(list, row);
    }
    return list;
}

static void sig(double v, char *buf, size_t n)
{
    if (isnan(v))
        snprintf(buf, n, "-");
    else
        fr_fmt_sig(v, 5, buf, n);
}

/* The scalars of one item in the display units of the comparison's unit system (the data
 * exports stay SI): both values, change, change in %. A length pair shares one scale. */
static fr_mval *scalar_rows(const fr_vehicle *v, const fr_dataset *a, const fr_dataset *b,
                            bool review)
{
    fr_mval *list = fr_mval_list();
    for (size_t i = 0; i < fr_dataset_scalar_count(a); i++) {
        fr_scalar_view s = fr_dataset_scalar_at(a, i);
        if (review && (s.q->flags & FR_QF_COURSE))
            continue; /* the course's own (wrong) number: the course profile's, as in a report */
        double cand = NAN;
        fr_dataset_scalar_find_key(b, s.key, &cand);
        double change = cand - s.value;
        double pct = s.value != 0 ? 100.0 * change / fabs(s.value) : NAN;
        int kind = fr_display_kind_of(s.q);
        double largest = fmax(isfinite(s.value) ? fabs(s.value) : 0, isfinite(cand) ? fabs(cand) : 0);
        fr_display_scale scale = kind == FR_KIND_LENGTH ? fr_display_scale_for(largest) : FR_SCALE_PART;
        const fr_display_unit *du =
            kind >= 0 ? fr_display_unit_of(fr_vehicle_unit_system(v), kind, scale) : NULL;
        char unit[64];
        if (du)
            snprintf(unit, sizeof unit, "%s", du->text);
        else if (s.unit[0] && strcmp(s.unit, "1") != 0)
            rp_pretty_units(s.unit, unit, sizeof unit);
        else
            unit[0] = '\0';
        char vb[64], vc[64], vd[80], vp[64], d[64];
        sig(du ? fr_display_from_si(du, s.value) : s.value, vb, sizeof vb);
        sig(du ? fr_display_from_si(du, cand) : cand, vc, sizeof vc);
        sig(du ? fr_display_from_si(du, change) : change, d, sizeof d);
        snprintf(vd, sizeof vd, "%s%s", !isnan(change) && change > 0 ? "+" : "", d);
        if (isnan(pct))
            snprintf(vp, sizeof vp, "-");
        else
            snprintf(vp, sizeof vp, "%+.2f %%", pct);
        fr_mval *row = fr_mval_object();
        fr_mval_set_string(row, "key", s.key);
        fr_mval_set_string(row, "unit", unit);
        char what[512], name[256];
        rp_scalar_name(&s, !review, name, sizeof name);
        rp_pretty_symbols(name, what, sizeof what);
        fr_mval_set_string(row, "description", what);
        fr_mval_set_string(row, "base", vb);
        fr_mval_set_string(row, "candidate", vc);
        fr_mval_set_string(row, "change", vd);
        fr_mval_set_string(row, "percent", vp);
        fr_mval_set_bool(row, "changed", !same_number(s.value, cand));
        fr_mval_append(list, row);
    }
    return list;
}

static void verdict_rows(fr_mval *list, const char *item, const fr_dataset *a,
                         const fr_dataset *b)
{
    for (size_t i = 0; i < fr_dataset_note_count(a); i++) {
        const char *key, *text;
        fr_dataset_note_at(a, i, &key, &text);
        const char *other = fr_dataset_note_find(b, key);
        /* a verdict is a short result (pass, a comfort band, a mode's name); long notes
         * explain the method and are the same for both */
        if (strlen(text) > 60 && (!other || strlen(other) > 60))
            continue;
        fr_mval *row = fr_mval_object();
        fr_mval_set_string(row, "item", item);
        fr_mval_set_string(row, "key", key);
        fr_mval_set_string(row, "base", text);
        fr_mval_set_string(row, "candidate", other ? other : "-");
        fr_mval_set_bool(row, "changed", !other || strcmp(other, text) != 0);
        fr_mval_append(list, row);
    }
}

/* The items the comparison looks at (those it may leave out too), for its progress. */
static size_t count_items(const fr_compare_report_options *o)
{
    size_t n = 0;
    for (size_t i = 0; i < fr_catalogue_count(); i++) {
        const fr_figure_def *def = fr_catalogue_at(i);
        n += !def->not_in_report &&
             rp_section_in(o->sections, o->skip_sections, rp_section_id_of(def));
    }
    return n;
}

/* An item left out of the comparison, with its reason (one line). */
static void leave_out(fr_mval *left_out, const fr_figure_def *def, const char *reason)
{
    fr_mval *row = fr_mval_object();
    fr_mval_set_string(row, "name", def->name);
    fr_mval_set_string(row, "reason", reason);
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
    const fr_vehicle *pair[2] = {o->base, o->candidate};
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
    fr_mval *ch = show_changes ? changes(o->base, o->candidate) : fr_mval_list();
    fr_mval_set_bool(root, "show_changes", show_changes);
    fr_mval_set_bool(root, "has_changes", fr_mval_length(ch) > 0);
    fr_mval_set(root, "changes", ch);
    fr_mval *items = fr_mval_list(), *figures = fr_mval_list(), *verdicts = fr_mval_list(),
            *left_out = fr_mval_list();

    fr_output *out = fr_output_open(svg ? FR_OUTPUT_SVG : FR_OUTPUT_PNG, NULL, err);
    fr_status st = out ? FR_OK : err->status;
    /* tables first, then figures: the order of `flatride list` within each kind */
    size_t n_items = o->progress ? count_items(o) : 0, n_done = 0;
    for (int pass = 0; pass < 2 && st == FR_OK; pass++) {
        for (size_t i = 0; i < fr_catalogue_count() && st == FR_OK; i++) {
            const fr_figure_def *def = fr_catalogue_at(i);
            if ((def->kind == FR_ITEM_TABLE) != (pass == 0) || def->not_in_report ||
                !rp_section_in(o->sections, o->skip_sections, rp_section_id_of(def)))
                continue;
            if (o->progress)
                o->progress(o->progress_ctx, n_done++, n_items);
            fr_error why = {0};
            bool applies = true;
            for (int k = 0; k < 2 && applies; k++)
                applies = fr_item_applies(def, pair[k], &why) == FR_OK;
            if (!applies) {
                leave_out(left_out, def, why.message);
                continue;
            }
            char said[1024], summary[1024];
            fr_figure_summary(def, !review, said, sizeof said); /* the review cites no slides */
            rp_pretty_symbols(said, summary, sizeof summary);
            fr_dataset *data[2] = {NULL, NULL};
            bool draw = def->kind == FR_ITEM_FIGURE;
            fr_item_request req = {.def = def, .vehicle = o->base, .width_lpx = FIGURE_WIDTH_LPX,
                                   .height_lpx = FIGURE_HEIGHT_LPX, .scale = 1,
                                   .applies_checked = true, .review = review};
            fr_error item_err = {0};
            fr_drawlist *dl = NULL;
            fr_output_page *page = NULL;
            fr_status ist = fr_item_layout_compare(fr_output_fontset(out), &req, pair, names, 2,
                                                   draw ? &dl : NULL, data, NULL, NULL, NULL,
                                                   &item_err);
            if (ist == FR_OK && draw) {
                ist = fr_output_draw(out, dl, NULL, &page, &item_err);
                if (ist != FR_OK)
                    fr_error_prefix(&item_err, "%s", def->name);
            }
            fr_drawlist_destroy(dl);
            if (item_failure(ist)) {
                leave_out(left_out, def, item_err.message);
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
                uint8_t *bytes = NULL;
                size_t n_bytes = 0;
                st = fr_output_page_encode(page, &bytes, &n_bytes, err);
                if (st == FR_OK)
                    st = rp_files_write(&files, file, bytes, n_bytes, err);
                free(bytes);
                fr_mval *f = fr_mval_object();
                fr_mval_set_string(f, "name", def->name);
                fr_mval_set_string(f, "summary", summary);
                fr_mval_set_string(f, "file", file);
                fr_mval_set_string(f, "base", names[0]);
                fr_mval_set_string(f, "candidate", names[1]);
                fr_mval_set_number(f, "width", fr_output_page_width_px(page));
                fr_mval_append(figures, f);
            }
            fr_output_page_free(page);
            if (st == FR_OK && fr_dataset_scalar_count(data[0]) > 0) {
                fr_mval *it = fr_mval_object();
                fr_mval_set_string(it, "name", def->name);
                fr_mval_set_string(it, "summary", summary);
                fr_mval_set(it, "scalars", scalar_rows(o->base, data[0], data[1], review));
                fr_mval_append(items, it);
            }
            if (st == FR_OK)
                verdict_rows(verdicts, def->name, data[0], data[1]);
            fr_dataset_destroy(data[0]);
            fr_dataset_destroy(data[1]);
        }
    }
    if (st == FR_OK && o->progress) /* 0 of 0 too: a selection with no item is done */
        o->progress(o->progress_ctx, n_items, n_items);
    fr_output_close(out);
    fr_mval_set(root, "items", items);
    fr_mval_set(root, "figures", figures);
    fr_mval_set(root, "verdicts", verdicts);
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
    rp_files_free(&files);
    fr_strbuf_free(&html);
    fr_mval_destroy(root);
    return st;
}
