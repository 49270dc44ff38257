/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * fr_report_build: plan the sections in course order, build every catalogue item that
 * applies to the vehicle, fill the template context, render index.html, write the manifest
 * and swap the finished directory into place.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "flatride/datadir.h"
#include "flatride/display_units.h"
#include "flatride/fileio.h"
#include "flatride/figures.h"
#include "flatride/hash.h"
#include "flatride/image.h"
#include "flatride/render.h"
#include "flatride/multidof.h"
#include "flatride/output.h"
#include "flatride/pipeline.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"
#include "flatride/clock.h"
#include "report_private.h"

typedef fr_status (*worked_fn)(const fr_vehicle *v, bool course_ref, fr_mval *section,
                               fr_error *err);

typedef struct section_def {
    const char *id;
    const char *heading;
    fr_title intro; /* text NULL: said for the vehicle (modes_intro) */
    worked_fn worked;
} section_def;

/* Course order (the list). Each catalogue entry names its section and its place in it
 * (fr_figure_def.report); entries of no section here go into "Further figures". */
static const section_def plan[] = {
    {"quarter", "Natural frequencies and damping",
     {.text = "The quarter car - one corner's share of the body on its spring and damper, the "
              "wheel on its tire - sets the ride frequency the rest of the report builds on."},
     rp_worked_quarter},
    {"shock", "Road shock",
     {.text = "How hard a step in the road hits the body: the spring-only estimate "
              "beside the full two-mass answer."},
     rp_worked_shock},
    {"holding", "Road holding",
     {.text = "A wheel that leaves the road cannot steer or brake. The shortest road wavelength l "
              "the wheel can follow and the deepest dip d it can follow measure how well the tire "
              "stays in contact as the unsprung weight, spring rate and sprung weight change",
      .ref = "slide 28", .after = "."},
     NULL},
    {"trans", "Transmissibility",
     {.text = "The gains from road, axle and body inputs to the body show where the suspension "
              "isolates and where it amplifies: the body resonance near the ride frequency, wheel "
              "hop near 10 Hz, and isolation above."},
     NULL},
    {"road", "Road roughness and ride comfort",
     {.text = "A road is a random profile with a falling spectrum. Passed through the "
              "suspension's gain it gives the body's acceleration spectrum, whose "
              "frequency-weighted RMS (ISO 2631-1) decides how comfortable the ride is."},
     NULL},
    {"imbalance", "Wheel imbalance",
     {.text = "An out-of-balance wheel forces the axle once per revolution; the force grows with "
              "the square of speed and the body feels it through the axle gain."},
     NULL},
    {"pitch", "Bounce and pitch",
     {.text = "Front and rear springs couple bounce and pitch. The principal modes, their nodes, "
              "the spring centre and the conjugate centres of percussion tell where on the car "
              "the ride is best and how the two motions interact."},
     rp_worked_pitch},
    {"olley", "Olley's flat ride",
     {.text = "The front wheels meet a bump first. If the rear then oscillates faster, it catches "
              "up and the body bounces flat instead of pitching: Olley's rule of a softer front."},
     NULL},
    {"modes", "Full-car modes",
     {.text = NULL}, /* said for the vehicle: a half car has no roll (modes_intro) */
     NULL},
    {"step", "Step responses",
     {.text = "Time responses of the quarter car and half car to a road step, a bump and a random "
              "road, with the peaks a designer checks."},
     NULL},
    {"lmv", "Low-mass vehicle",
     {.text = "A light car's ride changes with its load more than a heavy one's: kerb against "
              "laden."},
     NULL},
};

/* The plan's id of the section def is placed in (pointer-comparable), NULL for Further
 * figures (no section, "other", or an id the plan does not have). */
static const char *rp_plan_section_of(const fr_figure_def *def)
{
    for (size_t s = 0; def->report.section && s < sizeof plan / sizeof plan[0]; s++)
        if (strcmp(plan[s].id, def->report.section) == 0)
            return plan[s].id;
    return NULL;
}

const char *const *fr_report_section_ids(void)
{
    static const char *const ids[] = {"params", "quarter", "shock", "holding", "trans",
                                      "road", "imbalance", "pitch", "olley", "modes",
                                      "step", "lmv", "other", NULL};
    return ids;
}

/* Whether id is in the comma-separated list (NULL: no list). */
static bool in_list(const char *list, const char *id)
{
    size_t n = strlen(id);
    for (const char *p = list; p && *p;) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        if (len == n && strncmp(p, id, n) == 0)
            return true;
        p = e ? e + 1 : p + len;
    }
    return false;
}

fr_status rp_check_section_list(const char *option, const char *list, fr_error *err)
{
    for (const char *p = list; p && *p;) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        bool ok = false;
        for (const char *const *id = fr_report_section_ids(); *id && !ok; id++)
            ok = strlen(*id) == len && strncmp(*id, p, len) == 0;
        if (!ok)
            return fr_error_set(err, FR_ERR_USAGE,
                                "%s: unknown section '%.*s' (params, quarter, shock, holding, "
                                "trans, road, imbalance, pitch, olley, modes, step, lmv, other)",
                                option, (int)len, p);
        p = e ? e + 1 : p + len;
    }
    return FR_OK;
}

bool rp_section_in(const char *sections, const char *skip_sections, const char *id)
{
    if (sections && !in_list(sections, id))
        return false;
    return !in_list(skip_sections, id);
}

const char *rp_section_id_of(const fr_figure_def *def)
{
    const char *id = rp_plan_section_of(def);
    return id ? id : "other";
}

const char *rp_section_heading(const char *id)
{
    for (size_t s = 0; s < sizeof plan / sizeof plan[0]; s++)
        if (strcmp(plan[s].id, id) == 0)
            return plan[s].heading;
    return strcmp(id, "params") == 0 ? "Vehicle parameters" : "Further figures";
}

static bool section_wanted(const fr_report_options *o, const char *id)
{
    return rp_section_in(o->sections, o->skip_sections, id);
}

/* Rewrite the string, or list of strings, at obj[key] with its symbols in Unicode. */
static void text_at(fr_mval *obj, const char *key)
{
    const fr_mval *v = fr_mval_get(obj, key);
    char buf[2048];
    if (fr_mval_str(v)) {
        rp_pretty_symbols(fr_mval_str(v), buf, sizeof buf);
        fr_mval_set_string(obj, key, buf);
    } else if (v && fr_mval_kind_of(v) == FR_MVAL_LIST) {
        fr_mval *list = fr_mval_list();
        for (size_t i = 0; i < fr_mval_length(v); i++) {
            const char *t = fr_mval_str(fr_mval_item(v, i));
            if (!t) {
                fr_mval_append(list, fr_mval_copy(fr_mval_item(v, i)));
                continue;
            }
            rp_pretty_symbols(t, buf, sizeof buf);
            fr_mval_append(list, fr_mval_string(buf));
        }
        fr_mval_set(obj, key, list);
    }
}

/* Two value lists with the same keys and values (an empty one is never "the same"). */
static bool same_values(const fr_mval *a, const fr_mval *b)
{
    size_t n = fr_mval_length(a);
    if (n == 0 || n != fr_mval_length(b))
        return false;
    for (size_t i = 0; i < n; i++) {
        const char *ka = fr_mval_str(fr_mval_get(fr_mval_item(a, i), "key"));
        const char *kb = fr_mval_str(fr_mval_get(fr_mval_item(b, i), "key"));
        const char *va = fr_mval_str(fr_mval_get(fr_mval_item(a, i), "value"));
        const char *vb = fr_mval_str(fr_mval_get(fr_mval_item(b, i), "value"));
        if (!ka || !kb || !va || !vb || strcmp(ka, kb) != 0 || strcmp(va, vb) != 0)
            return false;
    }
    return true;
}

/* A cell that shows nothing: no value ("") or none (an em dash). */
static bool cell_empty(const fr_mval *cell)
{
    const char *t = fr_mval_str(fr_mval_get(cell, "text"));
    return !t || !t[0] || strcmp(t, "\xe2\x80\x94") == 0;
}

/* A table without what the vehicle has no data for: a row with nothing after its label but
 * a unit (pitch rows of a car without pitch data), and then a column empty in every row left
 * (the half car's columns): a table shows what this car has. */
static void drop_empty(fr_mval *table_item)
{
    const fr_mval *cols = fr_mval_get(table_item, "columns");
    const fr_mval *rows = fr_mval_get(table_item, "rows");
    size_t nc = fr_mval_length(cols), nr = fr_mval_length(rows);
    if (!nc || !nr)
        return;
    fr_mval *kept_rows = fr_mval_list();
    for (size_t r = 0; r < nr; r++) {
        const fr_mval *cells = fr_mval_get(fr_mval_item(rows, r), "cells");
        bool any = false; /* a cell after the label shows something, its unit aside */
        for (size_t c = 1; c < fr_mval_length(cells) && c < nc; c++) {
            const char *head = fr_mval_str(fr_mval_get(fr_mval_item(cols, c), "text"));
            if (head && strcmp(head, "Unit") == 0)
                continue;
            any = any || !cell_empty(fr_mval_item(cells, c));
        }
        if (any)
            fr_mval_append(kept_rows, fr_mval_copy(fr_mval_item(rows, r)));
    }
    bool keep_col[64];
    size_t n_keep = nc < 64 ? nc : 64;
    for (size_t c = 0; c < n_keep; c++) {
        keep_col[c] = c == 0;
        for (size_t r = 0; r < fr_mval_length(kept_rows) && !keep_col[c]; r++) {
            const fr_mval *cell = fr_mval_item(fr_mval_get(fr_mval_item(kept_rows, r), "cells"), c);
            keep_col[c] = cell && !cell_empty(cell);
        }
    }
    if (nc > n_keep || fr_mval_length(kept_rows) == 0) { /* nothing to show: leave it whole */
        fr_mval_destroy(kept_rows);
        return;
    }
    fr_mval *new_cols = fr_mval_list(), *new_rows = fr_mval_list();
    for (size_t c = 0; c < nc; c++)
        if (keep_col[c])
            fr_mval_append(new_cols, fr_mval_copy(fr_mval_item(cols, c)));
    for (size_t r = 0; r < fr_mval_length(kept_rows); r++) {
        fr_mval *row = fr_mval_copy(fr_mval_item(kept_rows, r));
        const fr_mval *cells = fr_mval_get(row, "cells");
        fr_mval *new_cells = fr_mval_list();
        for (size_t c = 0; c < fr_mval_length(cells); c++)
            if (c >= nc || keep_col[c])
                fr_mval_append(new_cells, fr_mval_copy(fr_mval_item(cells, c)));
        fr_mval_set(row, "cells", new_cells);
        fr_mval_append(new_rows, row);
    }
    fr_mval_destroy(kept_rows);
    fr_mval_set(table_item, "columns", new_cols);
    fr_mval_set(table_item, "rows", new_rows);
}

/* Every text of a section as the reader gets it: symbols in Unicode; in the review profile
 * not the course's own numbers in value lists. The texts come composed for the profile
 * (fr_title_compose: a review's cite no slide or seed). */
static void reader_section(fr_mval *sec, bool review)
{
    static const char *const sec_keys[] = {"intro", "paras", "headline", "bullets"};
    static const char *const item_keys[] = {"caption", "alt", "finding", "bullets", "text"};
    for (size_t k = 0; k < sizeof sec_keys / sizeof sec_keys[0]; k++)
        text_at(sec, sec_keys[k]);
    /* paragraphs as HTML: their inline equations are MathML */
    const fr_mval *paras = fr_mval_get(sec, "paras");
    if (paras) {
        fr_mval *html = fr_mval_list();
        for (size_t i = 0; i < fr_mval_length(paras); i++) {
            fr_strbuf sb = {0};
            rp_para_html(fr_mval_str(fr_mval_item(paras, i)), &sb);
            fr_mval_append(html, fr_mval_string(fr_strbuf_cstr(&sb)));
            fr_strbuf_free(&sb);
        }
        fr_mval_set(sec, "paras_html", html);
    }
    /* a figure's value list that repeats the one before (three road-contact figures of the
     * same car) is shown once */
    const fr_mval *its = fr_mval_get(sec, "items");
    fr_mval *shown = NULL; /* the last list kept */
    for (size_t i = 0; i < fr_mval_length(its); i++) {
        fr_mval *it = (fr_mval *)fr_mval_item(its, i);
        const fr_mval *kn = fr_mval_get(it, "key_numbers");
        if (shown && same_values(shown, kn)) {
            fr_mval_set(it, "key_numbers", fr_mval_list());
            fr_mval_set_bool(it, "has_key_numbers", false);
        } else if (fr_mval_length(kn)) {
            fr_mval_destroy(shown);
            shown = fr_mval_copy(kn);
        }
    }
    fr_mval_destroy(shown);
    static const char *const lists[] = {"items", "refs"};
    for (size_t l = 0; l < 2; l++) {
        const fr_mval *items = fr_mval_get(sec, lists[l]);
        for (size_t i = 0; i < fr_mval_length(items); i++) {
            fr_mval *it = (fr_mval *)fr_mval_item(items, i);
            for (size_t k = 0; k < sizeof item_keys / sizeof item_keys[0]; k++)
                text_at(it, item_keys[k]);
            const fr_mval *keys = fr_mval_get(it, "key_numbers");
            fr_mval *kept = fr_mval_list();
            for (size_t j = 0; j < fr_mval_length(keys); j++) {
                if (review && fr_mval_num(fr_mval_get(fr_mval_item(keys, j), "course_apparatus")) != 0)
                    continue; /* the course's own (wrong) number: the course profile's */
                fr_mval *k = fr_mval_copy(fr_mval_item(keys, j));
                text_at(k, "label");
                text_at(k, "why");
                fr_mval_append(kept, k);
            }
            if (keys)
                fr_mval_set(it, "key_numbers", kept);
            else
                fr_mval_destroy(kept);
            if (fr_mval_get(it, "rows"))
                drop_empty(it);
            /* table headers and cells: "2 sqrt(ks ms)" -> "2 √(ks ms)" */
            const fr_mval *cols = fr_mval_get(it, "columns");
            for (size_t j = 0; j < fr_mval_length(cols); j++)
                text_at((fr_mval *)fr_mval_item(cols, j), "text");
            const fr_mval *rows = fr_mval_get(it, "rows");
            for (size_t j = 0; j < fr_mval_length(rows); j++) {
                const fr_mval *cells = fr_mval_get(fr_mval_item(rows, j), "cells");
                for (size_t c = 0; c < fr_mval_length(cells); c++)
                    text_at((fr_mval *)fr_mval_item(cells, c), "text");
            }
        }
    }
}

/* The modes section's introduction for the model the vehicle has. */
static const char *modes_intro(const fr_vehicle *v)
{
    fr_full_car c;
    if (fr_vehicle_full_car(v, &c, NULL) == FR_OK && fr_full_car_check(&c, NULL) == FR_OK)
        return "The full car adds roll and the four wheels to bounce and pitch: its modes, "
               "undamped and damped, classified by shape.";
    return "The half car adds the two wheels to bounce and pitch (it has no roll): its modes, "
           "undamped and damped, classified by shape.";
}

static void append_str(fr_mval *list, const char *s)
{
    fr_mval_append(list, fr_mval_string(s));
}

/* The course profile's note where an item is left out: named by its title, the reason in
 * words (as the review's list gives them). */
static void note_left_out(const fr_vehicle *v, fr_mval *notes, const fr_figure_def *def,
                          const char *reason)
{
    char title[512], plain[FR_ERROR_MESSAGE_MAX], text[FR_ERROR_MESSAGE_MAX + 700];
    fr_title_compose(&def->summary, &(fr_title_options){.course_ref = true}, title,
                     sizeof title);
    rp_reader_reason(v, reason, plain, sizeof plain);
    snprintf(text, sizeof text, "Left out (%s): %s.", title, plain);
    append_str(notes, text);
}

/* ISO 8608 defines its class levels in its own unit: said once, with the document's unit
 * beside it (an imperial report shows them in ft^2/(cycle/ft) everywhere else). */
static void standard_units_note(const fr_vehicle *v, fr_mval *sec)
{
    const fr_unit_system sys = fr_vehicle_unit_system(v);
    const fr_display_unit *ug = fr_display_unit_of(sys, FR_DISPLAY_ELEVATION_PSD, FR_SCALE_PART);
    const fr_display_unit *un = fr_display_unit_of(sys, FR_KIND_WAVENUMBER, FR_SCALE_PART);
    char n0[48], text[320];
    fr_display_format(un, 0.1, 3, n0, sizeof n0);
    if (sys == FR_UNITS_IMPERIAL)
        snprintf(text, sizeof text,
                 "ISO 8608 defines the class levels Gd(n0) in m\xc2\xb3 at n0 = 0.1 cycle/m; "
                 "this report gives them in %s at n0 = %s.", ug->text, n0);
    else
        snprintf(text, sizeof text,
                 "ISO 8608 defines the class levels Gd(n0) in m\xc2\xb3 (%s) at n0 = %s, the "
                 "units of this report.", ug->text, n0);
    fr_mval_set_string(sec, "standard_note", text);
}

/* A review's entry of the left-out list for one item: its title and the reason in words. */
static void left_out_item(const fr_vehicle *v, fr_mval *left_out, const fr_figure_def *def,
                          const char *reason)
{
    char title[512], heading[512], plain[FR_ERROR_MESSAGE_MAX];
    fr_title_compose(&def->summary, &(fr_title_options){.course_ref = false}, title,
                     sizeof title);
    rp_sentence(title, heading, sizeof heading);
    rp_reader_reason(v, reason, plain, sizeof plain);
    fr_mval *o = fr_mval_object();
    fr_mval_set_string(o, "heading", heading);
    fr_mval_set_string(o, "reason", plain);
    fr_mval_append(left_out, o);
}

/* The left-out list with the entries of one reason merged: "Bounce and pitch; Olley's flat
 * ride; ... - the vehicle file gives no pitch moment of inertia", one line per reason, in the
 * order the reasons first come. */
static fr_mval *left_out_by_reason(const fr_mval *left_out)
{
    fr_mval *merged = fr_mval_list();
    size_t n = fr_mval_length(left_out);
    for (size_t i = 0; i < n; i++) {
        const char *reason = fr_mval_str(fr_mval_get(fr_mval_item(left_out, i), "reason"));
        bool seen = false;
        for (size_t j = 0; j < i && !seen; j++)
            seen = strcmp(reason, fr_mval_str(fr_mval_get(fr_mval_item(left_out, j),
                                                          "reason"))) == 0;
        if (seen)
            continue;
        fr_strbuf headings = {0};
        for (size_t j = i; j < n; j++) {
            const fr_mval *o = fr_mval_item(left_out, j);
            if (strcmp(reason, fr_mval_str(fr_mval_get(o, "reason"))) != 0)
                continue;
            if (headings.len)
                fr_strbuf_append(&headings, "; ");
            fr_strbuf_append(&headings, fr_mval_str(fr_mval_get(o, "heading")));
        }
        fr_mval *o = fr_mval_object();
        fr_mval_set_string(o, "heading", fr_strbuf_cstr(&headings));
        fr_mval_set_string(o, "reason", reason);
        fr_mval_append(merged, o);
        fr_strbuf_free(&headings);
    }
    return merged;
}

/* One item of a section and whether it applies to the vehicle (asked once, through the
 * pipeline, when the report is planned). */
typedef struct plan_item {
    const fr_figure_def *def;
    fr_status applies;
    fr_error why; /* the reason when applies != FR_OK */
} plan_item;

static fr_status build_section(rp_build *b, const section_def *sd, const plan_item *plan_items,
                               size_t n_defs, fr_mval *sections, fr_mval *left_out,
                               int *number, fr_error *err)
{
    const fr_vehicle *v = b->vehicle;
    fr_mval *sec = fr_mval_object();
    fr_mval *items = fr_mval_list(), *refs = fr_mval_list(), *notes = fr_mval_list();
    /* a review's items left out: listed when the section stays, else the section is */
    fr_mval *items_out = fr_mval_list();
    fr_mval_set_string(sec, "id", sd->id);
    fr_mval_set_string(sec, "heading", sd->heading);
    char intro[1024];
    if (sd->intro.text) {
        fr_title_compose(&sd->intro, &(fr_title_options){.course_ref = !b->review}, intro,
                         sizeof intro);
        fr_mval_set_string(sec, "intro", intro);
    } else if (strcmp(sd->id, "modes") == 0)
        fr_mval_set_string(sec, "intro", modes_intro(v));
    if (strcmp(sd->id, "road") == 0)
        standard_units_note(v, sec);
    char reason[FR_ERROR_MESSAGE_MAX] = "";
    bool has_worked = false;
    if (sd->worked) {
        fr_error werr = {0};
        double t0 = fr_clock_ms();
        fr_status st = sd->worked(v, !b->review, sec, &werr);
        b->stats.compute_ms += fr_clock_ms() - t0;
        if (st == FR_OK)
            has_worked = true;
        else if (st == FR_ERR_INPUT || st == FR_ERR_NOT_FOUND || st == FR_ERR_NUMERIC)
            snprintf(reason, sizeof reason, "%s", werr.message);
        else {
            fr_mval_destroy(sec);
            fr_mval_destroy(items);
            fr_mval_destroy(refs);
            fr_mval_destroy(notes);
            fr_mval_destroy(items_out);
            return fr_error_set(err, st, "%s: %s", sd->heading, werr.message);
        }
    }
    for (size_t i = 0; i < n_defs; i++) {
        const fr_figure_def *def = plan_items[i].def;
        fr_error ierr = plan_items[i].why;
        fr_status st = plan_items[i].applies;
        if (st == FR_OK)
            st = rp_build_item(b, def, items, refs, &ierr);
        if (st == FR_OK)
            continue;
        if (st == FR_ERR_INPUT || st == FR_ERR_NOT_FOUND || st == FR_ERR_NUMERIC) {
            if (b->review) /* one list at the top, the item named by its title */
                left_out_item(v, items_out, def, ierr.message);
            else
                note_left_out(v, notes, def, ierr.message);
            b->stats.n_left_out++;
            if (!reason[0])
                snprintf(reason, sizeof reason, "%s", ierr.message);
            continue;
        }
        fr_mval_destroy(sec);
        fr_mval_destroy(items);
        fr_mval_destroy(refs);
        fr_mval_destroy(notes);
        fr_mval_destroy(items_out);
        return fr_error_set(err, st, "%s", ierr.message);
    }
    /* An item that could not be added would leave a section that looks empty (and is then
     * dropped with the failure): out of memory is the report's failure, not a missing item. */
    if (fr_mval_failed(sec) || fr_mval_failed(items) || fr_mval_failed(refs) ||
        fr_mval_failed(notes)) {
        fr_mval_destroy(sec);
        fr_mval_destroy(items);
        fr_mval_destroy(refs);
        fr_mval_destroy(notes);
        fr_mval_destroy(items_out);
        return fr_error_set(err, FR_ERR_NOMEM, "report: out of memory");
    }
    bool empty = !has_worked && fr_mval_length(items) == 0;
    fr_mval_set_bool(sec, "has_refs", fr_mval_length(refs) > 0);
    fr_mval_set_bool(sec, "has_bullets", fr_mval_length(fr_mval_get(sec, "bullets")) > 0);
    fr_mval_set(sec, "items", items);
    fr_mval_set(sec, "refs", refs);
    fr_mval_set(sec, "notes", notes);
    if (empty) {
        fr_mval_destroy(sec);
        fr_mval_destroy(items_out);
        if (reason[0] || n_defs > 0) {
            fr_mval *o = fr_mval_object();
            fr_mval_set_string(o, "heading", sd->heading);
            char plain[FR_ERROR_MESSAGE_MAX];
            if (reason[0])
                rp_reader_reason(v, reason, plain, sizeof plain);
            else
                snprintf(plain, sizeof plain, "%s", reason[0] ? reason : "no item applies");
            fr_mval_set_string(o, "reason", plain);
            fr_mval_append(left_out, o);
        }
        return FR_OK;
    }
    for (size_t i = 0; i < fr_mval_length(items_out); i++)
        fr_mval_append(left_out, fr_mval_copy(fr_mval_item(items_out, i)));
    fr_mval_destroy(items_out);
    reader_section(sec, b->review);
    if (b->review) {
        /* An erratum is a footnote where the section uses the course's formula. */
        fr_mval *foot = fr_mval_list();
        for (size_t i = 0; i < fr_errata_count(); i++) {
            const fr_erratum *e = fr_erratum_at(i);
            if (strcmp(e->section, sd->id) != 0 || !e->formula || !e->review)
                continue;
            /* in words that hold for this vehicle: the course's quote and its correct value
             * are numbers of the course's cars (and units) */
            char text[1024];
            snprintf(text, sizeof text, "Note on a course formula this section corrects: %s.",
                     e->review);
            char pretty[1200];
            rp_pretty_symbols(text, pretty, sizeof pretty);
            fr_mval_append(foot, fr_mval_string(pretty));
        }
        fr_mval_set(sec, "footnotes", foot);
    }
    ++*number;
    fr_mval_set_number(sec, "number", *number);
    char anchor[64];
    snprintf(anchor, sizeof anchor, "sec-%s", sd->id);
    fr_mval_set_string(sec, "anchor", anchor);
    /* the mval calls say only a status: the message is the report's */
    if (fr_mval_append(sections, sec) != FR_OK)
        return fr_error_set(err, FR_ERR_NOMEM, "report: out of memory");
    return FR_OK;
}

/* A headline stays on one line: longer ones get a smaller size (slides.mustache). */
static void set_headline(fr_mval *slide, const char *text)
{
    fr_mval_set_string(slide, "headline", text);
    size_t n = strlen(text);
    if (n > 100)
        fr_mval_set_string(slide, "headline_class", "longer");
    else if (n > 78)
        fr_mval_set_string(slide, "headline_class", "long");
}

/* A headline the audience reads at a glance: at most SLIDE_HEADLINE_CHARS (two lines at
 * the long headline's 28 px). A longer finding keeps its leading clauses (up to a "; ", or
 * else a ", ", outside brackets) and gives the rest to rest, the slide's first bullet,
 * capitalised; rest is "" otherwise. */
enum { SLIDE_HEADLINE_CHARS = 120 };

static void split_headline(char *head, char *rest, size_t rest_size)
{
    rest[0] = '\0';
    if (strlen(head) <= SLIDE_HEADLINE_CHARS)
        return;
    char *cut = NULL, *comma = NULL; /* the last "; " and ", " outside brackets that fit */
    int depth = 0;
    for (char *p = head; *p && p - head <= SLIDE_HEADLINE_CHARS; p++) {
        depth += *p == '(' ? 1 : *p == ')' ? -1 : 0;
        if (depth == 0 && p[1] == ' ' && (*p == ';' || *p == ','))
            *(*p == ';' ? &cut : &comma) = p;
    }
    cut = cut ? cut : comma;
    if (!cut)
        return;
    snprintf(rest, rest_size, "%s", cut + 2);
    *cut = '\0';
    if (rest[0] >= 'a' && rest[0] <= 'z')
        rest[0] = (char)(rest[0] - 'a' + 'A');
}

/* Bullets seen so far in the deck: a bullet says its thing once. */
typedef struct seen_bullets {
    const char *text[256];
    size_t n;
} seen_bullets;

/* Characters of bullets the 260 px column holds at the deck's 24 px body size: about 17 a
 * line, 16 lines of the body's height. */
enum { SLIDE_BULLET_CHARS = 270 };

/* The bullets of bl not yet on an earlier slide and not the headline itself, at most three
 * and, after the first, no more than the column holds. */
static fr_mval *fresh_bullets(seen_bullets *seen, const fr_mval *bl, const char *headline)
{
    fr_mval *out = fr_mval_list();
    size_t chars = 0;
    for (size_t i = 0; i < fr_mval_length(bl) && fr_mval_length(out) < 3; i++) {
        const char *t = fr_mval_str(fr_mval_item(bl, i));
        if (t && fr_mval_length(out) > 0 && chars + strlen(t) > SLIDE_BULLET_CHARS)
            break;
        bool dup = !t || (headline && strcmp(t, headline) == 0);
        for (size_t k = 0; k < seen->n && !dup; k++)
            dup = strcmp(seen->text[k], t) == 0;
        if (dup)
            continue;
        if (seen->n < sizeof seen->text / sizeof seen->text[0])
            seen->text[seen->n++] = t;
        chars += strlen(t);
        fr_mval_append(out, fr_mval_string(t));
    }
    return out;
}

/* Characters of a cell's text (UTF-8 continuation bytes not counted). */
static size_t text_chars(const fr_mval *cell)
{
    const char *t = fr_mval_str(fr_mval_get(cell, "text"));
    size_t n = 0;
    for (; t && *t; t++)
        n += ((unsigned char)*t & 0xc0) != 0x80;
    return n;
}

/* A table on a slide is set in the deck's one table size (style-slides.mustache: 24 px on
 * the 1280 x 720 logical slide); no table's type is sized to fit it. Instead a slide holds
 * what fits at that size: a line of the body holds `line_chars` characters (1200 px, or 924
 * px beside the bullets, at 0.6 em, a wide sans character, each cell 2 more for its padding),
 * and the body `lines` lines of rows under the caption and a two-line header. A row takes as
 * many lines as its cells' text needs in the widths the browser gives the columns
 * (slide_col_widths); columns whose widest cells together exceed a line are
 * split into groups, each repeating the columns that name the row (those before the first
 * numeric one; a text column wraps, so it counts a quarter line at most), and trailing
 * groups of text columns only are dropped; rows that exceed the lines continue on further
 * slides, balanced (6 + 5, not 10 + 1). */
typedef struct slide_table_limits {
    size_t lines, line_chars;
} slide_table_limits;

static const slide_table_limits k_table_alone = {.lines = 11, .line_chars = 80};
static const slide_table_limits k_table_beside_bullets = {.lines = 11, .line_chars = 60};

/* Characters of column c's widest cell, its header's included: `unwrapped`, its whole header
 * on one line (what the browser gives a column when the table has room); otherwise the
 * header over two lines, and a text column at most a quarter of the line (both wrap). */
static size_t slide_col_chars(const fr_mval *table, size_t c, const slide_table_limits *lim,
                              bool unwrapped)
{
    const fr_mval *col = fr_mval_item(fr_mval_get(table, "columns"), c);
    size_t head = text_chars(col), widest = unwrapped ? head : (head + 1) / 2;
    const char *h = fr_mval_str(fr_mval_get(col, "text"));
    for (size_t run = 0; h && *h && !unwrapped; h++) { /* a header wraps between words only */
        run = *h == ' ' ? 0 : run + (((unsigned char)*h & 0xc0) != 0x80);
        widest = run > widest ? run : widest;
    }
    const fr_mval *rows = fr_mval_get(table, "rows");
    for (size_t r = 0; r < fr_mval_length(rows); r++) {
        size_t w = text_chars(fr_mval_item(fr_mval_get(fr_mval_item(rows, r), "cells"), c));
        widest = w > widest ? w : widest;
    }
    if (!unwrapped && fr_mval_num(fr_mval_get(col, "numeric")) == 0 && widest > lim->line_chars / 4)
        widest = lim->line_chars / 4;
    return widest + 2;
}

/* Characters of text's longest word (whole text when nowrap). */
static size_t slide_word_chars(const char *t, bool nowrap)
{
    size_t widest = 0, run = 0;
    for (; t && *t; t++) {
        run = (*t == ' ' && !nowrap) ? 0 : run + (((unsigned char)*t & 0xc0) != 0x80);
        widest = run > widest ? run : widest;
    }
    return widest;
}

/* The width in characters the browser gives column c of the shown columns ([0, lead) and
 * [c0, c1)): the auto table layout gives every column its unwrapped width when they fit a
 * line, else its narrowest (longest word; a number does not wrap) plus a share of the room
 * left, in proportion to how much wider it is unwrapped. */
static void slide_col_widths(const fr_mval *table, size_t lead, size_t c0, size_t c1,
                             const slide_table_limits *lim, double *width, size_t max_cols)
{
    const fr_mval *cols = fr_mval_get(table, "columns"), *rows = fr_mval_get(table, "rows");
    double lo[64], hi[64], sum_lo = 0, sum_hi = 0;
    for (size_t c = 0; c < c1 && c < max_cols && c < 64; c++) {
        lo[c] = hi[c] = 0;
        if (c >= lead && c < c0)
            continue;
        const fr_mval *col = fr_mval_item(cols, c);
        bool num = fr_mval_num(fr_mval_get(col, "numeric")) != 0;
        const char *h = fr_mval_str(fr_mval_get(col, "text"));
        size_t l = slide_word_chars(h, false), u = text_chars(col);
        for (size_t r = 0; r < fr_mval_length(rows); r++) {
            const fr_mval *cell = fr_mval_item(fr_mval_get(fr_mval_item(rows, r), "cells"), c);
            size_t w = slide_word_chars(fr_mval_str(fr_mval_get(cell, "text")), num);
            size_t n = text_chars(cell);
            l = w > l ? w : l;
            u = n > u ? n : u;
        }
        lo[c] = (double)l + 2;
        hi[c] = (double)u + 2;
        sum_lo += lo[c];
        sum_hi += hi[c];
    }
    double line = (double)lim->line_chars;
    double share = sum_hi <= line ? 1 : sum_hi > sum_lo ? (line - sum_lo) / (sum_hi - sum_lo) : 0;
    share = share < 0 ? 0 : share;
    for (size_t c = 0; c < c1 && c < max_cols && c < 64; c++)
        width[c] = lo[c] + (hi[c] - lo[c]) * share;
}

/* Lines row r of table takes on a slide whose shown columns have the given widths (0: not
 * shown): each cell's text over its column's width, the tallest cell's. */
static size_t slide_row_lines(const fr_mval *table, size_t r, const double *width, size_t nc)
{
    const fr_mval *cells = fr_mval_get(fr_mval_item(fr_mval_get(table, "rows"), r), "cells");
    size_t lines = 1;
    for (size_t c = 0; c < fr_mval_length(cells) && c < nc; c++) {
        if (width[c] <= 2)
            continue;
        double n = (double)text_chars(fr_mval_item(cells, c)) + 2;
        size_t l = (size_t)(n / width[c] + 0.999);
        lines = l > lines ? l : lines;
    }
    return lines;
}

/* The columns that name a row: those before the first numeric one (at least one). */
static size_t slide_lead_cols(const fr_mval *cols)
{
    size_t lead = 0;
    while (lead < fr_mval_length(cols) &&
           fr_mval_num(fr_mval_get(fr_mval_item(cols, lead), "numeric")) == 0)
        lead++;
    return lead == 0 ? 1 : lead >= fr_mval_length(cols) ? fr_mval_length(cols) : lead;
}

/* Whether the columns [c0, c1) hold text only, no numbers. */
static bool slide_cols_all_text(const fr_mval *cols, size_t c0, size_t c1)
{
    for (size_t c = c0; c < c1; c++)
        if (fr_mval_num(fr_mval_get(fr_mval_item(cols, c), "numeric")) != 0)
            return false;
    return true;
}

/* The column groups of table beyond its lead columns: starts[0..n]; returns n (>= 1). */
static size_t slide_col_groups(const fr_mval *table, size_t lead, const slide_table_limits *lim,
                               size_t *starts, size_t max_groups)
{
    size_t nc = fr_mval_length(fr_mval_get(table, "columns")), lead_chars = 0, rest = 0;
    for (size_t c = 0; c < lead; c++)
        lead_chars += slide_col_chars(table, c, lim, false);
    for (size_t c = lead; c < nc; c++)
        rest += slide_col_chars(table, c, lim, false);
    size_t room = lim->line_chars > lead_chars ? lim->line_chars - lead_chars : 1;
    size_t n = (rest + room - 1) / room;
    n = n == 0 ? 1 : n > max_groups ? max_groups : n;
    size_t target = (rest + n - 1) / n, g = 0, used = 0;
    starts[0] = lead;
    for (size_t c = lead; c < nc; c++) {
        size_t w = slide_col_chars(table, c, lim, false);
        if (used > 0 && (used + w > room || used >= target) && g + 1 < max_groups) {
            starts[++g] = c;
            used = 0;
        }
        used += w;
    }
    starts[++g] = nc;
    return g;
}

/* The part of table for one slide: rows [r0, r1) and columns [0, lead) and [c0, c1). */
static fr_mval *slide_table_part(const fr_mval *table, size_t r0, size_t r1, size_t lead,
                                 size_t c0, size_t c1)
{
    fr_mval *copy = fr_mval_copy(table);
    const fr_mval *cols = fr_mval_get(table, "columns"), *rows = fr_mval_get(table, "rows");
    fr_mval *part_cols = fr_mval_list(), *part_rows = fr_mval_list();
    for (size_t c = 0; c < fr_mval_length(cols); c++)
        if (c < lead || (c >= c0 && c < c1))
            fr_mval_append(part_cols, fr_mval_copy(fr_mval_item(cols, c)));
    for (size_t r = r0; r < r1; r++) {
        const fr_mval *row = fr_mval_item(rows, r), *cells = fr_mval_get(row, "cells");
        fr_mval *part_row = fr_mval_copy(row), *part_cells = fr_mval_list();
        for (size_t c = 0; c < fr_mval_length(cells); c++)
            if (c < lead || (c >= c0 && c < c1))
                fr_mval_append(part_cells, fr_mval_copy(fr_mval_item(cells, c)));
        fr_mval_set(part_row, "cells", part_cells);
        fr_mval_append(part_rows, part_row);
    }
    fr_mval_set(copy, "columns", part_cols);
    fr_mval_set(copy, "rows", part_rows);
    return copy;
}

/* The row groups of table on slides showing columns [0, lead) and [c0, c1): starts[0..n]
 * (starts[n] = the row count); returns n (>= 1). */
static size_t slide_row_groups(const fr_mval *table, size_t lead, size_t c0, size_t c1,
                               const slide_table_limits *lim, size_t *starts, size_t max_groups)
{
    size_t nr = fr_mval_length(fr_mval_get(table, "rows")), total = 0;
    double width[64];
    size_t nc = c1 < 64 ? c1 : 64;
    slide_col_widths(table, lead, c0, c1, lim, width, nc);
    for (size_t r = 0; r < nr; r++)
        total += slide_row_lines(table, r, width, nc);
    size_t n = (total + lim->lines - 1) / lim->lines;
    n = n == 0 ? 1 : n > max_groups ? max_groups : n;
    size_t target = (total + n - 1) / n, g = 0, used = 0;
    starts[0] = 0;
    for (size_t r = 0; r < nr; r++) {
        size_t l = slide_row_lines(table, r, width, nc);
        if (used > 0 && (used + l > lim->lines || used >= target) && g + 1 < max_groups) {
            starts[++g] = r;
            used = 0;
        }
        used += l;
    }
    starts[++g] = nr;
    return g;
}

/* The slides: one per figure or table (long tables continue), one per worked example. */
static void build_slides(fr_mval *root, const fr_mval *sections, const char *deck_title)
{
    fr_mval *slides = fr_mval_list();
    seen_bullets seen = {.n = 0};
    int page = 1; /* the title slide */
    for (size_t s = 0; s < fr_mval_length(sections); s++) {
        const fr_mval *sec = fr_mval_item(sections, s);
        const fr_mval *items = fr_mval_get(sec, "items");
        const char *sec_head = fr_mval_str(fr_mval_get(sec, "headline"));
        const fr_mval *sec_bullets = fr_mval_get(sec, "bullets");
        size_t n_items = fr_mval_length(items);
        const fr_mval *worked = fr_mval_get(sec, "worked");
        /* A section's worked example gets its own slide, with the section's finding as the
         * headline; so does a section without items. */
        if (worked || n_items == 0) {
            fr_mval *sl = fr_mval_object();
            fr_mval_set_number(sl, "page", ++page);
            fr_mval_set_string(sl, "section", fr_mval_str(fr_mval_get(sec, "heading")));
            set_headline(sl, sec_head ? sec_head : fr_mval_str(fr_mval_get(sec, "heading")));
            /* A worked example takes the slide's width; a section without one has bullets. */
            fr_mval *fresh = worked ? fr_mval_list() : fresh_bullets(&seen, sec_bullets, sec_head);
            fr_mval_set_bool(sl, "has_bullets", fr_mval_length(fresh) > 0);
            fr_mval_set(sl, "bullets", fresh);
            if (worked)
                fr_mval_set(sl, "worked", fr_mval_copy(worked));
            fr_mval_set_string(sl, "deck_title", deck_title);
            fr_mval_append(slides, sl);
        }
        for (size_t i = 0; i < n_items; i++) {
            const fr_mval *it = fr_mval_item(items, i);
            char head[600];
            bool first = i == 0 && !worked && sec_head;
            const char *finding = fr_mval_str(fr_mval_get(it, "finding"));
            if (first)
                snprintf(head, sizeof head, "%s", sec_head);
            else if (finding)
                snprintf(head, sizeof head, "%s", finding);
            else
                snprintf(head, sizeof head, "%s", fr_mval_str(fr_mval_get(it, "caption")));
            /* a headline taken from the caption: the caption under the chart or over the
             * table says its rest, so the rest is not a bullet too */
            const bool head_is_caption = !first && !finding;
            /* The section's bullets go with its first chart or table (not beside the worked
             * example, which needs the slide's width); later items bring their own. */
            const fr_mval *bl = (i == 0 && fr_mval_length(sec_bullets)) ? sec_bullets
                                                                         : fr_mval_get(it, "bullets");
            /* A table continues over as many slides as its rows and columns need:
             * each group of columns in turn, its rows over one slide or more. */
            const fr_mval *cols = fr_mval_get(it, "columns");
            size_t nc = fr_mval_length(cols);
            char rest[600];
            split_headline(head, rest, sizeof rest);
            fr_mval *fresh = fresh_bullets(&seen, bl, head); /* on the first part */
            if (rest[0] && !head_is_caption) {
                fr_mval *with_rest = fr_mval_list();
                fr_mval_append(with_rest, fr_mval_string(rest));
                for (size_t k = 0; k < fr_mval_length(fresh) && k < 2; k++)
                    fr_mval_append(with_rest, fr_mval_copy(fr_mval_item(fresh, k)));
                fr_mval_destroy(fresh);
                fresh = with_rest;
            }
            bool with_bullets = fr_mval_length(fresh) > 0;
            const slide_table_limits *lim = with_bullets ? &k_table_beside_bullets : &k_table_alone;
            enum { MAX_GROUPS = 16 };
            size_t lead = nc ? slide_lead_cols(cols) : 0;
            size_t col_starts[MAX_GROUPS + 1] = {0, 0}, n_col_parts = 1;
            if (nc)
                n_col_parts = slide_col_groups(it, lead, lim, col_starts, MAX_GROUPS);
            /* Trailing groups of text columns only (explanations: "Meaning", "Rule") are
             * dropped: the slide keeps the numbers, the report keeps the words. */
            while (n_col_parts > 1 &&
                   slide_cols_all_text(cols, col_starts[n_col_parts - 1], col_starts[n_col_parts]))
                n_col_parts--;
            size_t row_starts[MAX_GROUPS][MAX_GROUPS + 1], n_rows_of[MAX_GROUPS], n_parts = 0;
            for (size_t g = 0; g < n_col_parts; g++) {
                n_rows_of[g] = nc ? slide_row_groups(it, lead, col_starts[g], col_starts[g + 1],
                                                     lim, row_starts[g], MAX_GROUPS)
                                  : 1;
                n_parts += n_rows_of[g];
            }
            for (size_t part = 0, g = 0, rp = 0; part < n_parts; part++, rp++) {
                if (rp == n_rows_of[g]) {
                    g++;
                    rp = 0;
                }
                fr_mval *sl = fr_mval_object();
                fr_mval_set_number(sl, "page", ++page);
                fr_mval_set_string(sl, "section", fr_mval_str(fr_mval_get(sec, "heading")));
                char h[700];
                if (part == 0)
                    snprintf(h, sizeof h, "%s", head);
                else
                    snprintf(h, sizeof h, "%s (continued)", head);
                set_headline(sl, h);
                if (part == 0) {
                    fr_mval_set_bool(sl, "has_bullets", with_bullets);
                    fr_mval_set(sl, "bullets", fresh);
                }
                fr_mval *copy;
                if (nc) {
                    copy = slide_table_part(it, row_starts[g][rp], row_starts[g][rp + 1], lead,
                                            col_starts[g], col_starts[g + 1]);
                } else {
                    copy = fr_mval_copy(it);
                }
                if (n_parts > 1 && copy) {
                    /* "Table 1, part 2 of 3": each part's caption, and so the name of its
                     * box a screen reader lists, differs from the others' */
                    char label[96];
                    snprintf(label, sizeof label, "%s, part %zu of %zu",
                             fr_mval_str(fr_mval_get(it, "label")), part + 1, n_parts);
                    fr_mval_set_string(copy, "label", label);
                    if (part > 0) { /* ids stay unique: tab-1, tab-1-2, ... */
                        char anchor[64];
                        snprintf(anchor, sizeof anchor, "%s-%zu",
                                 fr_mval_str(fr_mval_get(it, "anchor")), part + 1);
                        fr_mval_set_string(copy, "anchor", anchor);
                    }
                }
                fr_mval_set(sl, "item", copy);
                fr_mval_set_string(sl, "deck_title", deck_title);
                fr_mval_append(slides, sl);
            }
        }
    }
    fr_mval_set_number(root, "page_count", page);
    fr_mval_set(root, "slides", slides);
}

static void build_errata(fr_mval *root, const fr_mval *sections)
{
    fr_mval *list = fr_mval_list();
    for (size_t i = 0; i < fr_errata_count(); i++) {
        const fr_erratum *e = fr_erratum_at(i);
        bool present = false;
        for (size_t s = 0; s < fr_mval_length(sections); s++) {
            const char *id = fr_mval_str(fr_mval_get(fr_mval_item(sections, s), "id"));
            if (id && strcmp(id, e->section) == 0)
                present = true;
        }
        if (!present)
            continue;
        fr_mval *o = fr_mval_object();
        fr_mval_set_string(o, "source", e->source);
        fr_mval_set_string(o, "course", e->course);
        fr_mval_set_string(o, "correct", e->correct);
        fr_mval_set_string(o, "why", e->why);
        text_at(o, "course");
        text_at(o, "correct");
        text_at(o, "why");
        fr_mval_append(list, o);
    }
    fr_mval_set_bool(root, "has_errata", fr_mval_length(list) > 0);
    fr_mval_set(root, "errata", list);
}

/* The model threads and the writer threads of a build: --jobs N, two by default. */
static size_t rp_threads(const fr_report_options *o)
{
    return o->n_jobs ? o->n_jobs : 2;
}

static fr_status input_sha(const fr_report_options *o, char hex[FR_SHA256_HEX], fr_error *err)
{
    if (o->input_sha256) {
        snprintf(hex, FR_SHA256_HEX, "%s", o->input_sha256);
        return FR_OK;
    }
    fr_strbuf ini = {0};
    fr_status st = fr_vehicle_write_ini(o->vehicle, &ini, err);
    if (st == FR_OK)
        fr_sha256_hex(ini.data ? ini.data : "", ini.len, hex);
    fr_strbuf_free(&ini);
    return st;
}

static fr_status start_renderer(rp_build *b, fr_error *err)
{
    double t0 = fr_clock_ms();
    b->renderer = fr_renderer_create(&(fr_renderer_options){.fonts_dir = b->opts->fonts_dir},
                                     err);
    if (!b->renderer)
        return err->status;
    b->output = fr_output_open(b->opts->figures == FR_REPORT_FIGURES_SVG ? FR_OUTPUT_SVG
                                                                         : FR_OUTPUT_PNG,
                               b->renderer, err);
    if (!b->output)
        return err->status;
    b->stats.setup_ms += fr_clock_ms() - t0;
    return FR_OK;
}

/* Everything that goes into the page: sections, items, slides, errata, footer. */
static fr_status build_context(rp_build *b, fr_mval *root, fr_error *err)
{
    const fr_vehicle *v = b->vehicle;
    fr_mval *sections = fr_mval_list(), *left_out = fr_mval_list();
    int number = 0;

    /* Section 0: the vehicle's parameters (unless left out with --skip / --sections). */
    bool want_params = section_wanted(b->opts, "params");
    fr_mval *params = fr_mval_object();
    fr_mval_set_string(params, "id", "params");
    fr_mval_set_string(params, "heading", "Vehicle parameters");
    fr_mval_set_string(params, "anchor", "sec-params");
    fr_mval_set_number(params, "number", ++number);
    char intro[512];
    snprintf(intro, sizeof intro,
             "Every value below comes from the vehicle file (%s) or is derived from it; the "
             "report uses no hidden defaults for them.", fr_vehicle_source(v));
    fr_mval_set_string(params, "intro", intro);
    fr_mval *ptab = rp_params_table(v);
    b->n_tables++;
    char label[32], anchor[32];
    snprintf(label, sizeof label, "Table %d", b->n_tables);
    snprintf(anchor, sizeof anchor, "tab-%d", b->n_tables);
    fr_mval_set_bool(ptab, "is_table", true);
    fr_mval_set_string(ptab, "name", "parameters");
    fr_mval_set_number(ptab, "number", b->n_tables);
    fr_mval_set_string(ptab, "label", label);
    fr_mval_set_string(ptab, "anchor", anchor);
    fr_mval_set_string(ptab, "caption",
                       "Vehicle parameters in the report's units: given in the file (as written "
                       "when that differs), or derived from what it gives or the key table's "
                       "default where it gives none (in italics)");
    fr_mval_set_bool(ptab, "dense", fr_mval_length(fr_mval_get(ptab, "rows")) > 12);
    fr_mval *pitems = fr_mval_list(), *prefs = fr_mval_list();
    fr_mval_append(pitems, ptab); /* owns ptab from here, also when it fails (frees it) */
    fr_mval *r = fr_mval_object();
    fr_mval_set_string(r, "label", label);
    fr_mval_set_string(r, "anchor", anchor);
    fr_mval_set_string(r, "verb", "lists");
    fr_mval_set_string(r, "text", "the parameters of the vehicle, given and derived");
    fr_mval_append(prefs, r);
    fr_mval_set(params, "items", pitems);
    fr_mval_set(params, "notes", fr_mval_list());
    fr_mval_set_bool(params, "has_refs", true);
    fr_mval_set(params, "refs", prefs);
    fr_mval_set_string(params, "headline", fr_vehicle_title(v));
    if (want_params) {
        fr_mval_append(sections, params);
    } else {
        fr_mval_destroy(params);
        b->n_tables = 0;
        number = 0;
    }

    /* Which catalogue entries each section gets (in their report order), whether each applies
     * (asked once), and how many figures will be drawn. */
    size_t n_cat = fr_catalogue_count(), n_plan = sizeof plan / sizeof plan[0];
    plan_item *all = calloc(n_cat + 1, sizeof *all);
    size_t *first = calloc(n_plan + 2, sizeof *first); /* section s: all[first[s]..first[s+1]) */
    if (!all || !first) {
        free(all);
        free(first);
        fr_mval_destroy(sections);
        fr_mval_destroy(left_out);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    size_t n_all = 0;
    for (size_t s = 0; s <= n_plan; s++) {
        first[s] = n_all;
        if (!section_wanted(b->opts, s < n_plan ? plan[s].id : "other"))
            continue;
        for (size_t c = 0; c < n_cat; c++) {
            const fr_figure_def *d = fr_catalogue_at(c);
            if (d->not_in_report || rp_plan_section_of(d) != (s < n_plan ? plan[s].id : NULL))
                continue;
            /* insertion by report order; equal orders keep catalogue order */
            size_t at = n_all;
            while (at > first[s] && all[at - 1].def->report.order > d->report.order) {
                all[at] = all[at - 1];
                at--;
            }
            all[at] = (plan_item){.def = d};
            all[at].applies = fr_item_applies(d, v, &all[at].why);
            n_all++;
            if (all[at].applies == FR_OK)
                b->progress_n++;
        }
    }
    first[n_plan + 1] = n_all;

    static const section_def further = {
        "other", "Further figures", {.text = "Other figures of the catalogue for this vehicle."},
        NULL};
    /* The items the sections will build, in their order, for the model thread (only those
     * that apply: the plan asked each once). */
    const fr_figure_def **order = calloc(n_all + 1, sizeof *order);
    size_t n_order = 0;
    for (size_t i = 0; order && i < n_all; i++)
        if (all[i].applies == FR_OK)
            order[n_order++] = all[i].def;
    fr_status st = FR_OK;
    b->prebuild = order ? rp_prebuild_start(v, b->review, &b->look, order, n_order,
                                            rp_threads(b->opts), err)
                        : NULL;
    if (!order)
        st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    else if (!b->prebuild)
        st = err->status;
    /* The renderer (libOSMesa loaded, context, programs: tens of ms) is set up while the
     * model thread builds the first items. */
    if (st == FR_OK)
        st = start_renderer(b, err);
    for (size_t s = 0; s <= n_plan && st == FR_OK; s++)
        if (section_wanted(b->opts, s < n_plan ? plan[s].id : "other"))
            st = build_section(b, s < n_plan ? &plan[s] : &further, all + first[s],
                               first[s + 1] - first[s], sections, left_out, &number, err);
    rp_prebuild_stop(b->prebuild);
    b->prebuild = NULL;
    free(order);
    free(all);
    free(first);
    if (st != FR_OK) {
        fr_mval_destroy(sections);
        fr_mval_destroy(left_out);
        return st;
    }
    /* The table of contents shows the sections in order with the appendix last. */
    if (b->review) {
        fr_mval_set_bool(root, "has_errata", false);
        fr_mval_set(root, "errata", fr_mval_list());
    } else {
        build_errata(root, sections);
    }
    char deck[512];
    snprintf(deck, sizeof deck, "%s - ride analysis", fr_vehicle_title(v));
    build_slides(root, sections, deck);
    fr_mval_set_string(root, "deck_title", deck);
    fr_mval_set_number(root, "appendix_number", number + 1);
    fr_mval_set_number(root, "figure_count", b->n_figures);
    fr_mval_set_number(root, "table_count", b->n_tables);
    char counts[96];
    snprintf(counts, sizeof counts, "%d figure%s, %d table%s", b->n_figures,
             b->n_figures == 1 ? "" : "s", b->n_tables, b->n_tables == 1 ? "" : "s");
    fr_mval_set_string(root, "counts", counts);
    fr_mval_set(root, "sections", sections);
    if (b->review) {
        fr_mval *merged = left_out_by_reason(left_out);
        fr_mval_destroy(left_out);
        left_out = merged;
    }
    fr_mval_set_bool(root, "has_left_out", fr_mval_length(left_out) > 0);
    fr_mval_set(root, "left_out", left_out);
    return FR_OK;
}

static fr_status render_page(rp_build *b, const char *templates_dir, const char *tmpl,
                             const fr_mval *root, fr_error *err)
{
    fr_strbuf html = {0};
    fr_status st = fr_mustache_render_dir(templates_dir, tmpl, root, &html, err);
    if (st == FR_OK)
        st = rp_files_write(&b->files, "index.html", html.data, html.len, err);
    fr_strbuf_free(&html);
    return st;
}

/* The built page onto a stream (report --self-contained -o -). */
static fr_status copy_page(const char *build_dir, FILE *to, fr_error *err)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/index.html", build_dir);
    char *html = NULL;
    size_t len = 0;
    fr_status st = fr_file_read_regular(path, (size_t)1 << 30, &html, &len, err);
    if (st == FR_OK && (fwrite(html, 1, len, to) != len || fflush(to) != 0))
        st = fr_error_set(err, FR_ERR_IO, "stdout: write failed: %s", strerror(errno));
    free(html);
    return st;
}

fr_status fr_report_build(const fr_report_options *o, fr_error *err)
{
    if (!o || !o->vehicle)
        return fr_error_set(err, FR_ERR_USAGE, "report: no vehicle");
    const char *tmpl = o->template_name ? o->template_name : "report";
    if (strcmp(tmpl, "report") != 0 && strcmp(tmpl, "slides") != 0)
        return fr_error_set(err, FR_ERR_USAGE,
                            "--template %s: unknown template (use report or slides)", tmpl);
    char out_dir[4096];
    snprintf(out_dir, sizeof out_dir, "%s", o->output_dir && o->output_dir[0] ? o->output_dir : "out/report");
    for (size_t n = strlen(out_dir); n > 1 && out_dir[n - 1] == '/'; n--)
        out_dir[n - 1] = '\0'; /* "out/report/" names the same directory */
    char templates_dir[4096];
    if (fr_data_subdir(o->templates_dir, "templates", templates_dir, sizeof templates_dir,
                       err) != FR_OK)
        return err->status;
    if (rp_check_section_list("--sections", o->sections, err) != FR_OK ||
        rp_check_section_list("--skip", o->skip_sections, err) != FR_OK)
        return err->status;
    if (rp_check_output_dir(out_dir, err) != FR_OK)
        return err->status;
    char date[11];
    if (o->date)
        snprintf(date, sizeof date, "%s", o->date);
    else if (fr_report_date(date, err) != FR_OK)
        return err->status;
    char sha[FR_SHA256_HEX];
    if (input_sha(o, sha, err) != FR_OK)
        return err->status;

    rp_build b = {.opts = o, .vehicle = o->vehicle};
    b.review = o->profile == FR_REPORT_PROFILE_REVIEW ||
               (o->profile == FR_REPORT_PROFILE_AUTO &&
                strncmp(fr_vehicle_source(o->vehicle), "builtin:", 8) != 0);
    rp_figure_look_for(strcmp(tmpl, "slides") == 0, o->figures == FR_REPORT_FIGURES_SVG,
                       &b.look);
    fr_mval *root = fr_mval_object();
    fr_status st = root ? FR_OK : fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    rp_dir_build dir = {.lock_fd = -1};
    if (st == FR_OK)
        st = rp_dir_build_begin(out_dir, &dir, err);
    if (st == FR_OK && !(b.files.root = fr_str_dup(dir.tmp)))
        st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    if (st == FR_OK && !o->self_contained) {
        b.writer = rp_writer_start(&b.files, rp_threads(o), err);
        if (!b.writer)
            st = err->status;
    }
    if (st == FR_OK) {
        const fr_vehicle *v = o->vehicle;
        fr_mval_set_string(root, "title", fr_vehicle_title(v));
        fr_mval_set_string(root, "vehicle_name", fr_vehicle_name(v));
        fr_mval_set_string(root, "vehicle_notes", fr_vehicle_notes(v));
        fr_mval_set_string(root, "source", fr_vehicle_source(v));
        char units[96]; /* as the comparison report names them */
        fr_display_system_summary(fr_vehicle_unit_system(v), units, sizeof units);
        fr_mval_set_string(root, "units", units);
        fr_mval_set_string(root, "version", FLATRIDE_VERSION);
        fr_mval_set_string(root, "input_sha256", sha);
        fr_mval_set_string(root, "date", date);
        fr_mval_set_bool(root, "self_contained", o->self_contained);
        st = build_context(&b, root, err);
    }
    if (st == FR_OK)
        fr_mval_set_string(root, "fingerprint", fr_renderer_fingerprint(b.renderer));
    /* Every item's files are written before the page and the manifest that list them. */
    fr_error werr = {0};
    fr_status wst = rp_writer_finish(b.writer, &b.stats, &werr);
    b.writer = NULL;
    if (st == FR_OK && wst != FR_OK)
        st = fr_error_set(err, wst, "%s", werr.message);
    double t1 = fr_clock_ms();
    if (st == FR_OK && fr_mval_failed(root))
        st = fr_error_set(err, FR_ERR_NOMEM, "report: out of memory");
    if (st == FR_OK)
        st = render_page(&b, templates_dir, tmpl, root, err);
    if (st == FR_OK)
        st = rp_files_write_manifest(&b.files, err);
    if (st == FR_OK && o->page_stream)
        st = copy_page(dir.tmp, o->page_stream, err);
    if (st == FR_OK && !o->page_stream)
        st = rp_dir_build_commit(&dir, err);
    else
        rp_dir_build_abort(&dir);
    /* Done, also for a selection with no catalogue item (--sections params: 0 of 0). */
    if (st == FR_OK && o->progress)
        o->progress(o->progress_ctx, b.progress_n, b.progress_n);
    b.stats.html_ms += fr_clock_ms() - t1;
    b.stats.n_figures = (size_t)b.n_figures; /* as the page counts them (Table 1 included) */
    b.stats.n_tables = (size_t)b.n_tables;
    if (o->stats)
        *o->stats = b.stats;
    fr_mval_destroy(root);
    rp_files_free(&b.files);
    fr_output_close(b.output); /* every page is freed: the writer has finished */
    fr_renderer_destroy(b.renderer);
    return st;
}
