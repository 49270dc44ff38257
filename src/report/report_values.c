/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The value list under a figure: every number named by its quantity, in its display unit,
 * with why it is there. Scalars of a family of curves ("hop_freq_exact_3_hz" for the third
 * curve) become one table with a row per curve, so every curve is listed; the others are a
 * list of named values. Names, kinds and scales are the quantity descriptors'
 * (flatride/quantity_list.h).
 */
#define _GNU_SOURCE /* strcasestr */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "flatride/dataset.h"
#include "flatride/display_units.h"
#include "flatride/numfmt.h"
#include "flatride/title.h"
#include "flatride/vehicle.h"
#include "report_private.h"

/* name with "{band}" replaced by the item's RMS band ("0.5-25 Hz", from its rms_band_low_hz
 * and rms_band_high_hz), or "the RMS band" when it has none: the band is study.rms_band, not
 * a fixed 0.5-80 Hz. NULL stays NULL. */
static const char *band_named(const fr_dataset *ds, const char *name, char *buf, size_t n)
{
    const char *at = name ? strstr(name, "{band}") : NULL;
    if (!at)
        return name;
    double lo, hi;
    char band[64], a[32], b[32];
    if (ds && fr_dataset_scalar_find(ds, &FR_Q_rms_band_low_hz, &lo) &&
        fr_dataset_scalar_find(ds, &FR_Q_rms_band_high_hz, &hi) && isfinite(lo) && isfinite(hi))
        snprintf(band, sizeof band, "%s-%s Hz", fr_fmt_sig(lo, 3, a, sizeof a),
                 fr_fmt_sig(hi, 3, b, sizeof b));
    else
        snprintf(band, sizeof band, "over the RMS band");
    snprintf(buf, n, "%.*s%s%s", (int)(at - name), name, band, at + strlen("{band}"));
    return buf;
}

static void format_value(const fr_vehicle *v, const fr_quantity *q, double si, char *buf,
                         size_t n)
{
    int kind = fr_display_kind_of(q);
    if (kind >= 0) {
        rp_fmt_scaled(v, kind, fr_display_scale_of(q), si, 4, buf, n);
        return;
    }
    rp_fmt_scalar(v, si, q, buf, n);
}

enum { FAMILY_MAX_QTY = 6, FAMILY_MAX_ROWS = 24 };

/* text without its "the "s, lower case */
static void without_the(const char *in, char *out, size_t n)
{
    size_t w = 0;
    for (const char *p = in; *p && w + 1 < n; p++) {
        if (strncasecmp(p, "the ", 4) == 0 && (p == in || p[-1] == ' ')) {
            p += 3;
            continue;
        }
        out[w++] = (char)(*p >= 'A' && *p <= 'Z' ? *p - 'A' + 'a' : *p);
    }
    out[w] = '\0';
}

/* One text contains the other, "the"s aside: the second would only repeat the first. */
static bool says_the_same(const char *a, const char *b)
{
    char x[256], y[256];
    without_the(a, x, sizeof x);
    without_the(b, y, sizeof y);
    return strstr(x, y) || strstr(y, x);
}

/* Most of the note's words (of four letters or more) are in the name already: "lowest tire
 * force, static + dynamic (... < 0: off the road)" needs no "(static + lowest dynamic tire
 * load; below 0 the tire has left the road)". */
static bool mostly_in(const char *name, const char *note)
{
    char n[256];
    without_the(name, n, sizeof n);
    int words = 0, found = 0;
    for (const char *p = note; *p;) {
        while (*p && !((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z')))
            p++;
        const char *w = p;
        while ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z'))
            p++;
        size_t len = (size_t)(p - w);
        if (len < 4 || len >= 64)
            continue;
        char word[64];
        for (size_t i = 0; i < len; i++)
            word[i] = (char)(w[i] >= 'A' && w[i] <= 'Z' ? w[i] - 'A' + 'a' : w[i]);
        word[len] = '\0';
        words++;
        found += strstr(n, word) != NULL;
    }
    return words > 0 && 2 * found >= words;
}

/* A number (not a whole one: those recur by chance) that a table of the dataset shows. */
static bool in_a_table(const fr_dataset *ds, double x)
{
    if (!isfinite(x) || x == floor(x))
        return false;
    for (size_t t = 0; t < fr_dataset_table_count(ds); t++)
        for (size_t r = 0, nr = fr_dataset_table_rows(ds, t); r < nr; r++)
            for (size_t c = 0, nc = fr_dataset_table_columns(ds, t); c < nc; c++) {
                fr_cell_view cv = fr_dataset_table_cell(ds, t, r, c);
                if (cv.kind == FR_CELL_NUMBER && fabs(cv.value - x) <= 1e-9 * fabs(x))
                    return true;
            }
    return false;
}

/* More than one scalar of the dataset has this description. */
static bool description_shared(const fr_dataset *ds, const char *description)
{
    int n = 0;
    for (size_t i = 0; description[0] && i < fr_dataset_scalar_count(ds) && n < 2; i++)
        n += strcmp(fr_dataset_scalar_at(ds, i).description, description) == 0;
    return n > 1;
}

/* Names that cite the course: the reference a field of its own, so that a review names them
 * without it. */
static const struct {
    const fr_quantity *q;
    fr_title name;
} k_cited_names[] = {
    {&FR_Q_sprung_freq_damped_simple_hz,
     {.text = "damped body frequency, tire rigid (course", .ref = "slide 20",
      .ref_form = FR_REF_COMMA, .after = ")"}},
    {&FR_Q_body_period_simple_s, {.text = "body period 1/fs, tire rigid", .ref = "slide 24"}},
};

/* q's name, with the names that cite the course composed into buf with or without it. */
static const char *quantity_name(const fr_quantity *q, bool course_ref, char *buf, size_t n)
{
    if (!q)
        return NULL;
    for (size_t i = 0; i < sizeof k_cited_names / sizeof k_cited_names[0]; i++)
        if (k_cited_names[i].q == q) {
            fr_title_compose(&k_cited_names[i].name,
                             &(fr_title_options){.course_ref = course_ref}, buf, n);
            return buf;
        }
    return q->name;
}

void rp_scalar_name(const fr_scalar_view *s, bool course_ref, char *out, size_t n)
{
    char named[200], cited[200];
    const char *name =
        band_named(NULL, quantity_name(s->q, course_ref, cited, sizeof cited), named, sizeof named);
    if (name)
        snprintf(out, n, "%s", name);
    else if (s->description[0])
        snprintf(out, n, "%s", s->description);
    else
        snprintf(out, n, "%s", s->q && s->q->short_name[0] ? s->q->short_name : s->key);
    size_t l = strlen(out);
    if (s->member[0])
        snprintf(out + l, n > l ? n - l : 0, ", %s", s->member);
    else if (s->index > 0)
        snprintf(out + l, n > l ? n - l : 0, " (%d)", s->index);
}

bool rp_values(const fr_vehicle *v, const fr_dataset *ds, bool course_ref, fr_mval *item,
               char *summary, size_t summary_n)
{
    size_t n = fr_dataset_scalar_count(ds);
    if (summary_n)
        summary[0] = '\0';
    /* Family quantities: those whose members come with an index, in first-seen order. */
    const fr_quantity *fam[FAMILY_MAX_QTY];
    int fam_kind[FAMILY_MAX_QTY];
    size_t n_fam = 0;
    int max_index = 0;
    for (size_t i = 0; i < n; i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        int idx = s.index;
        if (idx <= 0 || idx > FAMILY_MAX_ROWS)
            continue;
        if (idx > max_index)
            max_index = idx;
        bool known = false;
        for (size_t f = 0; f < n_fam; f++)
            known = known || fam[f] == s.q;
        if (!known && n_fam < FAMILY_MAX_QTY) {
            fam[n_fam] = s.q;
            fam_kind[n_fam++] = fr_display_kind_of(s.q);
        }
    }
    fr_mval *list = fr_mval_list();
    for (size_t i = 0; i < n; i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        if ((s.index > 0 && s.index <= FAMILY_MAX_ROWS && n_fam) || !isfinite(s.value))
            continue;
        char named[200];
        char cited[200];
        const char *name =
            band_named(ds, quantity_name(s.q, course_ref, cited, sizeof cited), named, sizeof named);
        if (s.q->flags & FR_QF_UNLISTED)
            continue; /* e.g. a peak the list does not show: the table of peak times has it */
        if (!name && !s.description[0])
            continue; /* nothing to call it by: the data export has it */
        if (in_a_table(ds, s.value))
            continue; /* a table of the item shows it already, named by its row and column */
        char value[96], label[256];
        format_value(v, s.q, s.value, value, sizeof value);
        rp_sentence(name ? name : s.description, label, sizeof label);
        if (!name && !s.member[0] && description_shared(ds, s.description)) {
            /* "time of the peak after the front wheel's input" for ten peaks: say which */
            size_t l = strlen(label);
            snprintf(label + l, sizeof label - l, ": %s", s.q->short_name);
        }
        if (s.member[0]) { /* "iso_c_gd_n0": which road class */
            size_t l = strlen(label);
            snprintf(label + l, sizeof label - l, ", %s", s.member);
        }
        fr_mval *o = fr_mval_object();
        fr_mval_set_string(o, "label", label);
        fr_mval_set_string(o, "value", value);
        fr_mval_set_string(o, "key", s.key);
        /* the course's apparatus: a review leaves it out after the repeats are merged */
        fr_mval_set_bool(o, "course_apparatus", (s.q->flags & FR_QF_COURSE) != 0);
        char why[256];
        rp_pretty_symbols(s.description, why, sizeof why);
        char pretty_name[256];
        rp_pretty_symbols(name ? name : "", pretty_name, sizeof pretty_name);
        /* a note that repeats the name, or names a key (study.rms_band), says nothing */
        if (name && why[0] && !says_the_same(pretty_name, why) && !mostly_in(pretty_name, why) &&
            !strchr(why, '_') && !strstr(why, "study."))
            fr_mval_set_string(o, "why", why);
        fr_mval_append(list, o);
    }
    fr_mval_set_bool(item, "has_key_numbers", fr_mval_length(list) > 0);
    fr_mval_set(item, "key_numbers", list);
    if (!n_fam)
        return false;

    /* The family table: a row per curve (its legend text), a column per quantity. */
    fr_mval *fam_tab = fr_mval_object();
    fr_mval *cols = fr_mval_list();
    fr_mval *c0 = fr_mval_object();
    fr_mval_set_string(c0, "text", "Curve");
    fr_mval_append(cols, c0);
    for (size_t f = 0; f < n_fam; f++) {
        char named[200];
        const char *name = band_named(ds, fam[f]->name, named, sizeof named);
        char head[200], label[160];
        rp_sentence(name ? name : fam[f]->stem, label, sizeof label);
        const char *ut =
            fam_kind[f] >= 0 ? rp_unit_text(v, fam_kind[f], fr_display_scale_of(fam[f])) : "";
        if (ut[0])
            snprintf(head, sizeof head, "%s (%s)", label, ut);
        else
            snprintf(head, sizeof head, "%s", label);
        fr_mval *c = fr_mval_object();
        fr_mval_set_string(c, "text", head);
        fr_mval_append(cols, c);
    }
    fr_mval_set(fam_tab, "columns", cols);
    fr_mval *rows = fr_mval_list();
    /* The quantity that changes most across the curves makes the summary. */
    double first[FAMILY_MAX_QTY], last[FAMILY_MAX_QTY];
    char first_label[128] = "", last_label[128] = "";
    for (size_t f = 0; f < n_fam; f++)
        first[f] = last[f] = NAN;
    /* Curves are named by their scalars' descriptions when those tell them apart. */
    bool distinct = false;
    {
        const char *d1 = NULL;
        for (size_t i = 0; i < n && !distinct; i++) {
            fr_scalar_view s = fr_dataset_scalar_at(ds, i);
            if (s.index <= 0 || !s.description[0] || s.q != fam[0])
                continue; /* the first quantity's descriptions name the curves, or none do */
            if (!d1)
                d1 = s.description;
            else if (strcmp(d1, s.description) != 0)
                distinct = true;
        }
    }
    bool all_by_first = true; /* every curve named by its value of the first quantity */
    for (int idx = 1; idx <= max_index; idx++) {
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        char curve[128] = "";
        fr_mval *vals = fr_mval_list();
        bool any = false;
        double row_first = NAN; /* this row's value of the first quantity */
        for (size_t f = 0; f < n_fam; f++) {
            fr_mval *c = fr_mval_object();
            for (size_t i = 0; i < n; i++) {
                fr_scalar_view s = fr_dataset_scalar_at(ds, i);
                if (s.index != idx || s.q != fam[f])
                    continue;
                char value[64];
                const fr_display_unit *du = fam_kind[f] >= 0
                    ? fr_display_unit_of(fr_vehicle_unit_system(v), fam_kind[f],
                                         fr_display_scale_of(fam[f]))
                    : NULL;
                fr_fmt_sig(du ? fr_display_from_si(du, s.value) : s.value, 4, value, sizeof value);
                if (!isfinite(s.value))
                    snprintf(value, sizeof value, "\xe2\x80\x94");
                fr_mval_set_string(c, "text", value);
                fr_mval_set_string(c, "key", s.key);
                if (!curve[0] && s.description[0])
                    snprintf(curve, sizeof curve, "%s", s.description);
                if (f == 0)
                    row_first = s.value;
                if (isnan(first[f]))
                    first[f] = s.value;
                last[f] = s.value;
                any = true;
            }
            if (!fr_mval_get(c, "text"))
                fr_mval_set_string(c, "text", "");
            fr_mval_append(vals, c);
        }
        if (!any) {
            fr_mval_destroy(row);
            fr_mval_destroy(cells);
            fr_mval_destroy(vals);
            continue;
        }
        const bool by_first = (!curve[0] || !distinct) && fam_kind[0] >= 0 && isfinite(row_first);
        all_by_first = all_by_first && by_first;
        if (by_first)
            /* no names: the first quantity tells the curves apart ("32.2 km/h"), by this
             * row's own value (an earlier row's would name the wrong curve) */
            rp_fmt_scaled(v, fam_kind[0], fr_display_scale_of(fam[0]), row_first, 3, curve,
                          sizeof curve);
        else if (!curve[0] || !distinct)
            snprintf(curve, sizeof curve, "%d", idx);
        if (!first_label[0])
            snprintf(first_label, sizeof first_label, "%s", curve);
        snprintf(last_label, sizeof last_label, "%s", curve);
        fr_mval_set_string(row, "curve", curve);
        fr_mval_set(row, "values", vals);
        fr_mval_destroy(cells);
        fr_mval_append(rows, row);
    }
    if (all_by_first && n_fam > 1 && fr_mval_length(rows) > 0) {
        /* the curve's name is its value of the first quantity ("20 mph"): a column of the
         * same numbers beside it would say each twice */
        fr_mval *cols2 = fr_mval_list();
        for (size_t c = 0; c < fr_mval_length(cols); c++)
            if (c != 1)
                fr_mval_append(cols2, fr_mval_copy(fr_mval_item(cols, c)));
        fr_mval_set(fam_tab, "columns", cols2);
        fr_mval *rows2 = fr_mval_list();
        for (size_t r = 0; r < fr_mval_length(rows); r++) {
            fr_mval *row = fr_mval_copy(fr_mval_item(rows, r));
            const fr_mval *vals = fr_mval_get(row, "values");
            fr_mval *vals2 = fr_mval_list();
            for (size_t c = 1; c < fr_mval_length(vals); c++)
                fr_mval_append(vals2, fr_mval_copy(fr_mval_item(vals, c)));
            fr_mval_set(row, "values", vals2);
            fr_mval_append(rows2, row);
        }
        fr_mval_destroy(rows);
        rows = rows2;
    }
    fr_mval_set(fam_tab, "rows", rows);
    fr_mval_set(item, "family", fam_tab);
    fr_mval_set_bool(item, "has_family", true);

    size_t best = (size_t)-1;
    double best_change = 0.01;
    for (size_t f = 0; f < n_fam; f++) {
        if (fam_kind[f] < 0 || !isfinite(first[f]) || !isfinite(last[f]) || first[f] == 0)
            continue;
        if (all_by_first && f == 0)
            continue; /* the curves' own names: "Speed goes from 20 mph to 80 mph" says nothing */
        double change = fabs(last[f] - first[f]) / fabs(first[f]);
        if (change > best_change) {
            best_change = change;
            best = f;
        }
    }
    if (best == (size_t)-1 || !summary_n || strcmp(first_label, last_label) == 0)
        return false;
    char named[200];
    const char *name = band_named(ds, fam[best]->name, named, sizeof named);
    fr_display_scale sc = fr_display_scale_of(fam[best]);
    char a[64], b[64];
    rp_fmt_scaled(v, fam_kind[best], sc, first[best], 3, a, sizeof a);
    rp_fmt_scaled(v, fam_kind[best], sc, last[best], 3, b, sizeof b);
    char what[160];
    rp_sentence(name ? name : fam[best]->stem, what, sizeof what);
    if (strcmp(a, first_label) == 0 && strcmp(b, last_label) == 0)
        /* the curves are named by this very quantity: "Speed goes from 20 mph to 80 mph" */
        snprintf(summary, summary_n, "%s goes from %s to %s", what, a, b);
    else
        snprintf(summary, summary_n, "%s goes from %s (%s) to %s (%s)", what, a, first_label,
                 b, last_label);
    return true;
}
