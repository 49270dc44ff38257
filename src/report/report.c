/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * fr_report_build: plan the sections in course order, build every catalogue item that
 * applies to the vehicle, fill the template context, render index.html, write the manifest
 * and swap the finished directory into place.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "flatride/datadir.h"
#include "flatride/figures.h"
#include "flatride/hash.h"
#include "flatride/image.h"
#include "flatride/render.h"
#include "flatride/vector.h"
#include "flatride/multidof.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"
#include "report_private.h"

typedef fr_status (*worked_fn)(const fr_vehicle *v, fr_mval *section, fr_error *err);

typedef struct section_def {
    const char *id;
    const char *heading;
    const char *intro;
    worked_fn worked;
    const char *const items[8]; /* catalogue names, NULL-terminated */
} section_def;

/* Course order (the list). Items not named here go into "Further figures". */
static const section_def plan[] = {
    {"quarter", "Natural frequencies and damping",
     "The quarter car - one corner's share of the body on its spring and damper, the wheel on "
     "its tire - sets the ride frequency the rest of the course builds on.",
     rp_worked_quarter, {"frequencies", NULL}},
    {"shock", "Road shock",
     "How hard a step in the road hits the body: the course's spring-only estimate beside the "
     "full two-mass answer.",
     rp_worked_shock, {"road-shock", "shock", "step-shock", NULL}},
    {"holding", "Road holding",
     "A wheel that leaves the road cannot steer or brake. The shortest road wavelength l the "
     "wheel can follow and the deepest dip d it can follow measure how well the tire stays in "
     "contact as the unsprung weight, spring rate and sprung weight change (slide 28).",
     NULL, {"contact-table", "contact-unsprung", "contact-spring", "contact-sprung", NULL}},
    {"trans", "Transmissibility",
     "The gains from road, axle and body inputs to the body show where the suspension "
     "isolates and where it amplifies: the body resonance near the ride frequency, wheel hop "
     "near 10 Hz, and isolation above.",
     NULL,
     {"gain", "gain-unsprung", "gain-mass-ratio", "gain-spring-ratio", "gain-damping",
      "gain-tire-damping", NULL}},
    {"road", "Road roughness and ride comfort",
     "A road is a random profile with a falling spectrum. Passed through the suspension's gain "
     "it gives the body's acceleration spectrum, whose frequency-weighted RMS (ISO 2631-1) "
     "decides how comfortable the ride is.",
     NULL, {"road-psd", "road-profile", "accel-psd", "ride-comfort", NULL}},
    {"imbalance", "Wheel imbalance",
     "An out-of-balance wheel forces the axle once per revolution; the force grows with the "
     "square of speed and the body feels it through the axle gain.",
     NULL, {"imbalance", NULL}},
    {"pitch", "Bounce and pitch",
     "Front and rear springs couple bounce and pitch. The principal modes, their nodes, the "
     "spring centre and the conjugate centres of percussion tell where on the car the ride is "
     "best and how the two motions interact.",
     rp_worked_pitch, {"bounce-pitch", "elevation", "pitch-node", "beat", NULL}},
    {"olley", "Olley's flat ride",
     "The front wheels meet a bump first. If the rear then oscillates faster, it catches up "
     "and the body bounces flat instead of pitching: Olley's rule of a softer front.",
     NULL, {"flat-ride", "flat-ride-speed", "olley-criteria", NULL}},
    {"modes", "Full-car modes",
     NULL, /* said for the vehicle: a half car has no roll (modes_intro) */
     NULL, {"modes", "modes-table", "modes-half", NULL}},
    {"step", "Step responses",
     "Time responses of the quarter car and half car to a road step, a bump and a random road, "
     "with the peaks a designer checks.",
     NULL, {"step-quarter", "step-half", "random-response", "step-metrics", NULL}},
    {"lmv", "Low-mass vehicle",
     "A light car's ride changes with its load more than a heavy one's: kerb against laden.",
     NULL, {"lmv", "lmv-table", NULL}},
};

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

/* Every id of list is a section id; else FR_ERR_USAGE naming it. */
static fr_status check_list(const char *option, const char *list, fr_error *err)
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

static bool section_wanted(const fr_report_options *o, const char *id)
{
    if (o->sections && !in_list(o->sections, id))
        return false;
    return !in_list(o->skip_sections, id);
}

/* The review profile's text: the course apparatus removed. " (slide 28)", " (slides 23-25)",
 * " (seed 003)" and a leading "slide 28: " go; the rest stays as written. */
static void strip_course_refs(const char *in, char *out, size_t n)
{
    size_t w = 0;
    for (const char *p = in; *p && w + 1 < n;) {
        if (strncmp(p, " (slide", 7) == 0 || strncmp(p, " (seed ", 7) == 0) {
            const char *close = strchr(p, ')');
            if (close) {
                p = close + 1;
                continue;
            }
        }
        if (p == in && strncmp(p, "slide ", 6) == 0) {
            const char *colon = strstr(p, ": ");
            if (colon && colon - p < 16) {
                p = colon + 2;
                continue;
            }
        }
        out[w++] = *p++;
    }
    out[w] = '\0';
}

/* Rewrite the string, or list of strings, at obj[key] without course references. */
static void strip_refs_at(fr_mval *obj, const char *key)
{
    const fr_mval *v = fr_mval_get(obj, key);
    char buf[2048];
    if (fr_mval_str(v)) {
        strip_course_refs(fr_mval_str(v), buf, sizeof buf);
        fr_mval_set_string(obj, key, buf);
    } else if (v && fr_mval_kind_of(v) == FR_MVAL_LIST) {
        fr_mval *list = fr_mval_list();
        for (size_t i = 0; i < fr_mval_length(v); i++) {
            const char *t = fr_mval_str(fr_mval_item(v, i));
            if (!t) {
                fr_mval_append(list, fr_mval_copy(fr_mval_item(v, i)));
                continue;
            }
            strip_course_refs(t, buf, sizeof buf);
            fr_mval_append(list, fr_mval_string(buf));
        }
        fr_mval_set(obj, key, list);
    }
}

/* The review profile: no slide or seed numbers anywhere in a section. */
static void strip_section_refs(fr_mval *sec)
{
    static const char *const sec_keys[] = {"intro", "paras", "headline", "bullets"};
    static const char *const item_keys[] = {"caption", "alt", "finding", "bullets", "text"};
    for (size_t k = 0; k < sizeof sec_keys / sizeof sec_keys[0]; k++)
        strip_refs_at(sec, sec_keys[k]);
    static const char *const lists[] = {"items", "refs"};
    for (size_t l = 0; l < 2; l++) {
        const fr_mval *items = fr_mval_get(sec, lists[l]);
        for (size_t i = 0; i < fr_mval_length(items); i++) {
            fr_mval *it = (fr_mval *)fr_mval_item(items, i);
            for (size_t k = 0; k < sizeof item_keys / sizeof item_keys[0]; k++)
                strip_refs_at(it, item_keys[k]);
            const fr_mval *keys = fr_mval_get(it, "key_numbers");
            for (size_t j = 0; j < fr_mval_length(keys); j++) {
                strip_refs_at((fr_mval *)fr_mval_item(keys, j), "label");
                strip_refs_at((fr_mval *)fr_mval_item(keys, j), "why");
            }
        }
    }
}

/* Catalogue items that are not part of the report (benchmark and showcase). */
static bool excluded(const char *name)
{
    return strcmp(name, "bench-gain") == 0 || strcmp(name, "demo") == 0;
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

static void note_left_out(fr_mval *notes, const fr_figure_def *def, const char *reason)
{
    char text[FR_ERROR_MESSAGE_MAX + 128];
    snprintf(text, sizeof text, "%s '%s' left out: %s.",
             def->kind == FR_ITEM_FIGURE ? "Figure" : "Table", def->name, reason);
    append_str(notes, text);
}

typedef struct planned {
    const fr_figure_def *defs[32];
    size_t n;
} planned;

static fr_status build_section(rp_build *b, const section_def *sd, const fr_figure_def **defs,
                               size_t n_defs, fr_mval *sections, fr_mval *left_out,
                               int *number, fr_error *err)
{
    const fr_vehicle *v = b->vehicle;
    fr_mval *sec = fr_mval_object();
    fr_mval *items = fr_mval_list(), *refs = fr_mval_list(), *notes = fr_mval_list();
    fr_mval_set_string(sec, "id", sd->id);
    fr_mval_set_string(sec, "heading", sd->heading);
    if (sd->intro)
        fr_mval_set_string(sec, "intro", sd->intro);
    else if (strcmp(sd->id, "modes") == 0)
        fr_mval_set_string(sec, "intro", modes_intro(v));
    char reason[FR_ERROR_MESSAGE_MAX] = "";
    bool has_worked = false;
    if (sd->worked) {
        fr_error werr = {0};
        double t0 = rp_now_ms();
        fr_status st = sd->worked(v, sec, &werr);
        b->stats.compute_ms += rp_now_ms() - t0;
        if (st == FR_OK)
            has_worked = true;
        else if (st == FR_ERR_INPUT || st == FR_ERR_NOT_FOUND || st == FR_ERR_NUMERIC)
            snprintf(reason, sizeof reason, "%s", werr.message);
        else {
            fr_mval_destroy(sec);
            fr_mval_destroy(items);
            fr_mval_destroy(refs);
            fr_mval_destroy(notes);
            return fr_error_set(err, st, "%s: %s", sd->heading, werr.message);
        }
    }
    for (size_t i = 0; i < n_defs; i++) {
        const fr_figure_def *def = defs[i];
        fr_error ierr = {0};
        fr_status st = def->applies ? def->applies(v, &ierr) : FR_OK;
        if (st == FR_OK)
            st = rp_build_item(b, def, items, refs, &ierr);
        if (st == FR_OK)
            continue;
        if (st == FR_ERR_INPUT || st == FR_ERR_NOT_FOUND || st == FR_ERR_NUMERIC) {
            note_left_out(notes, def, ierr.message);
            b->stats.n_left_out++;
            if (!reason[0])
                snprintf(reason, sizeof reason, "%s", ierr.message);
            continue;
        }
        fr_mval_destroy(sec);
        fr_mval_destroy(items);
        fr_mval_destroy(refs);
        fr_mval_destroy(notes);
        return fr_error_set(err, st, "%s", ierr.message);
    }
    bool empty = !has_worked && fr_mval_length(items) == 0;
    fr_mval_set_bool(sec, "has_refs", fr_mval_length(refs) > 0);
    fr_mval_set_bool(sec, "has_bullets", fr_mval_length(fr_mval_get(sec, "bullets")) > 0);
    fr_mval_set(sec, "items", items);
    fr_mval_set(sec, "refs", refs);
    fr_mval_set(sec, "notes", notes);
    if (empty) {
        fr_mval_destroy(sec);
        if (reason[0] || n_defs > 0) {
            fr_mval *o = fr_mval_object();
            fr_mval_set_string(o, "heading", sd->heading);
            fr_mval_set_string(o, "reason", reason[0] ? reason : "no item applies");
            fr_mval_append(left_out, o);
        }
        return FR_OK;
    }
    if (b->review) {
        strip_section_refs(sec);
        /* An erratum is a footnote where the section uses the course's formula. */
        fr_mval *foot = fr_mval_list();
        for (size_t i = 0; i < fr_errata_count(); i++) {
            const fr_erratum *e = fr_erratum_at(i);
            if (strcmp(e->section, sd->id) != 0 || !e->formula)
                continue;
            char text[1024];
            snprintf(text, sizeof text, "Note on a course formula (%s): %s; correct: %s (%s).",
                     e->source, e->course, e->correct, e->why);
            fr_mval_append(foot, fr_mval_string(text));
        }
        fr_mval_set(sec, "footnotes", foot);
    }
    ++*number;
    fr_mval_set_number(sec, "number", *number);
    char anchor[64];
    snprintf(anchor, sizeof anchor, "sec-%s", sd->id);
    fr_mval_set_string(sec, "anchor", anchor);
    return fr_mval_append(sections, sec);
}

/* Rows of a table that fit on one slide in the dense style. */
enum { SLIDE_TABLE_ROWS = 12 };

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

/* Bullets seen so far in the deck: a bullet says its thing once. */
typedef struct seen_bullets {
    const char *text[256];
    size_t n;
} seen_bullets;

/* The bullets of bl not yet on an earlier slide and not the headline itself, at most three. */
static fr_mval *fresh_bullets(seen_bullets *seen, const fr_mval *bl, const char *headline)
{
    fr_mval *out = fr_mval_list();
    for (size_t i = 0; i < fr_mval_length(bl) && fr_mval_length(out) < 3; i++) {
        const char *t = fr_mval_str(fr_mval_item(bl, i));
        bool dup = !t || (headline && strcmp(t, headline) == 0);
        for (size_t k = 0; k < seen->n && !dup; k++)
            dup = strcmp(seen->text[k], t) == 0;
        if (dup)
            continue;
        if (seen->n < sizeof seen->text / sizeof seen->text[0])
            seen->text[seen->n++] = t;
        fr_mval_append(out, fr_mval_string(t));
    }
    return out;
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
            /* The section's bullets go with its first chart or table (not beside the worked
             * example, which needs the slide's width); later items bring their own. */
            const fr_mval *bl = (i == 0 && fr_mval_length(sec_bullets)) ? sec_bullets
                                                                         : fr_mval_get(it, "bullets");
            /* A long table continues over as many slides as it needs. */
            const fr_mval *rows = fr_mval_get(it, "rows");
            size_t n_rows = fr_mval_length(rows);
            size_t n_parts = n_rows > SLIDE_TABLE_ROWS ? (n_rows + SLIDE_TABLE_ROWS - 1) / SLIDE_TABLE_ROWS : 1;
            for (size_t part = 0; part < n_parts; part++) {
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
                    fr_mval *fresh = fresh_bullets(&seen, bl, head);
                    fr_mval_set_bool(sl, "has_bullets", fr_mval_length(fresh) > 0);
                    fr_mval_set(sl, "bullets", fresh);
                }
                fr_mval *copy = fr_mval_copy(it);
                if (n_parts > 1 && copy) {
                    fr_mval *slice = fr_mval_list();
                    size_t r0 = part * SLIDE_TABLE_ROWS;
                    for (size_t r = r0; r < n_rows && r < r0 + SLIDE_TABLE_ROWS; r++)
                        fr_mval_append(slice, fr_mval_copy(fr_mval_item(rows, r)));
                    fr_mval_set(copy, "rows", slice);
                    fr_mval_set_bool(copy, "dense", true);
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
        fr_mval_append(list, o);
    }
    fr_mval_set_bool(root, "has_errata", fr_mval_length(list) > 0);
    fr_mval_set(root, "errata", list);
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
                       "Vehicle parameters: given in the file, or derived from what it gives");
    fr_mval *pitems = fr_mval_list(), *prefs = fr_mval_list();
    fr_mval_append(pitems, ptab);
    fr_mval *r = fr_mval_object();
    fr_mval_set_string(r, "label", label);
    fr_mval_set_string(r, "anchor", anchor);
    fr_mval_set_string(r, "verb", "lists");
    fr_mval_set_string(r, "text", "the parameters of the vehicle in its own units");
    fr_mval_append(prefs, r);
    fr_mval_set(params, "items", pitems);
    fr_mval_set(params, "notes", fr_mval_list());
    fr_mval_set_bool(params, "has_refs", true);
    fr_mval_set_bool(ptab, "dense", fr_mval_length(fr_mval_get(ptab, "rows")) > 12);
    fr_mval_set(params, "refs", prefs);
    fr_mval_set_string(params, "headline", fr_vehicle_title(v));
    if (want_params) {
        fr_mval_append(sections, params);
    } else {
        fr_mval_destroy(params);
        b->n_tables = 0;
        number = 0;
    }

    /* Which catalogue entries each section gets, and how many figures will be drawn. */
    size_t n_cat = fr_catalogue_count();
    bool *claimed = calloc(n_cat + 1, sizeof *claimed);
    if (!claimed)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    planned per_section[sizeof plan / sizeof plan[0] + 1];
    memset(per_section, 0, sizeof per_section);
    size_t n_plan = sizeof plan / sizeof plan[0];
    for (size_t s = 0; s < n_plan; s++) {
        for (size_t k = 0; plan[s].items[k]; k++) {
            for (size_t c = 0; c < n_cat; c++) {
                const fr_figure_def *d = fr_catalogue_at(c);
                if (!claimed[c] && strcmp(d->name, plan[s].items[k]) == 0 &&
                    per_section[s].n < 32) {
                    claimed[c] = true;
                    per_section[s].defs[per_section[s].n++] = d;
                }
            }
        }
    }
    planned *other = &per_section[n_plan];
    for (size_t c = 0; c < n_cat; c++) {
        const fr_figure_def *d = fr_catalogue_at(c);
        if (!claimed[c] && !excluded(d->name) && other->n < 32)
            other->defs[other->n++] = d;
    }
    free(claimed);
    for (size_t s = 0; s <= n_plan; s++)
        if (!section_wanted(b->opts, s < n_plan ? plan[s].id : "other"))
            per_section[s].n = 0;
    for (size_t s = 0; s <= n_plan; s++)
        for (size_t i = 0; i < per_section[s].n; i++)
            if (per_section[s].defs[i]->kind == FR_ITEM_FIGURE &&
                (!per_section[s].defs[i]->applies ||
                 per_section[s].defs[i]->applies(v, NULL) == FR_OK))
                b->progress_n++;

    static const section_def further = {"other", "Further figures",
                                        "Other figures of the catalogue for this vehicle.",
                                        NULL, {NULL}};
    /* The items the sections will build, in their order, for the model thread. */
    const fr_figure_def *order[(sizeof plan / sizeof plan[0] + 1) * 32];
    size_t n_order = 0;
    for (size_t s = 0; s <= n_plan; s++)
        if (section_wanted(b->opts, s < n_plan ? plan[s].id : "other"))
            for (size_t i = 0; i < per_section[s].n; i++) {
                const fr_figure_def *d = per_section[s].defs[i];
                if (!d->applies || d->applies(v, NULL) == FR_OK)
                    order[n_order++] = d;
            }
    fr_status st = FR_OK;
    b->prebuild = rp_prebuild_start(v, order, n_order, err);
    if (!b->prebuild)
        st = err->status;
    for (size_t s = 0; s <= n_plan && st == FR_OK; s++)
        if (section_wanted(b->opts, s < n_plan ? plan[s].id : "other"))
            st = build_section(b, s < n_plan ? &plan[s] : &further, per_section[s].defs,
                           per_section[s].n, sections, left_out, &number, err);
    rp_prebuild_stop(b->prebuild);
    b->prebuild = NULL;
    if (b->progress && b->progress_i)
        fputs("\r\033[K", stderr); /* the progress line goes; "Output created" follows */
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
    if (o->templates_dir) {
        snprintf(templates_dir, sizeof templates_dir, "%s", o->templates_dir);
    } else {
        char data[4000];
        if (fr_data_dir(data, sizeof data, err) != FR_OK)
            return err->status;
        snprintf(templates_dir, sizeof templates_dir, "%s/templates", data);
    }
    if (check_list("--sections", o->sections, err) != FR_OK ||
        check_list("--skip", o->skip_sections, err) != FR_OK)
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
    b.progress = !o->quiet && isatty(STDERR_FILENO);
    double t0 = rp_now_ms();
    b.renderer = fr_renderer_create(&(fr_renderer_options){.fonts_dir = o->fonts_dir}, err);
    if (!b.renderer)
        return err->status;
    if (o->figures == FR_REPORT_FIGURES_SVG) {
        b.vector = fr_vector_writer_create(fr_renderer_fontset(b.renderer), err);
        if (!b.vector) {
            fr_renderer_destroy(b.renderer);
            return err->status;
        }
    }
    b.stats.setup_ms = rp_now_ms() - t0;
    b.image = fr_image_create(1, 1, err);
    fr_mval *root = fr_mval_object();
    fr_status st = b.image && root ? FR_OK : fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    char *tmp = NULL;
    int lock_fd = -1;
    if (st == FR_OK)
        st = rp_make_temp_dir(out_dir, &tmp, &lock_fd, err);
    b.files.root = tmp;
    if (st == FR_OK && !o->self_contained) {
        b.writer = rp_writer_start(&b.files, err);
        if (!b.writer)
            st = err->status;
    }
    if (st == FR_OK) {
        const fr_vehicle *v = o->vehicle;
        fr_mval_set_string(root, "title", fr_vehicle_title(v));
        fr_mval_set_string(root, "vehicle_name", fr_vehicle_name(v));
        fr_mval_set_string(root, "vehicle_notes", fr_vehicle_notes(v));
        fr_mval_set_string(root, "source", fr_vehicle_source(v));
        fr_mval_set_string(root, "units", fr_unit_system_name(fr_vehicle_unit_system(v)));
        fr_mval_set_string(root, "version", FLATRIDE_VERSION);
        fr_mval_set_string(root, "fingerprint", fr_renderer_fingerprint(b.renderer));
        fr_mval_set_string(root, "input_sha256", sha);
        fr_mval_set_string(root, "date", date);
        fr_mval_set_bool(root, "self_contained", o->self_contained);
        st = build_context(&b, root, err);
    }
    /* Every item's files are written before the page and the manifest that list them. */
    fr_error werr = {0};
    fr_status wst = rp_writer_finish(b.writer, &b.stats, &werr);
    b.writer = NULL;
    if (st == FR_OK && wst != FR_OK)
        st = fr_error_set(err, wst, "%s", werr.message);
    double t1 = rp_now_ms();
    if (st == FR_OK && fr_mval_failed(root))
        st = fr_error_set(err, FR_ERR_NOMEM, "report: out of memory");
    if (st == FR_OK)
        st = render_page(&b, templates_dir, tmpl, root, err);
    if (st == FR_OK)
        st = rp_files_write_manifest(&b.files, err);
    if (st == FR_OK)
        st = rp_swap_into_place(tmp, out_dir, err);
    b.stats.html_ms += rp_now_ms() - t1;
    if (st != FR_OK && tmp)
        rp_remove_tree(tmp);
    if (lock_fd >= 0)
        close(lock_fd);
    b.stats.n_figures = (size_t)b.n_figures; /* as the page counts them (Table 1 included) */
    b.stats.n_tables = (size_t)b.n_tables;
    if (o->stats)
        *o->stats = b.stats;
    fr_mval_destroy(root);
    rp_files_free(&b.files);
    fr_image_destroy(b.image);
    fr_vector_writer_destroy(b.vector);
    fr_renderer_destroy(b.renderer);
    return st;
}
