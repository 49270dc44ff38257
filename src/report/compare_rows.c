/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The rows of the comparison report: every scalar of an item named as the one-vehicle
 * report's value list names it (rp_values: the quantity's name, a family member by its
 * column and curve), in the same display units (the quantity's display kind and scale), with
 * both values and the change; and the verdicts, named in words from the item's own data.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/display_units.h"
#include "flatride/numfmt.h"
#include "flatride/vehicle.h"
#include "compare_private.h"
#include "report_private.h"

/* text with its trailing " (suffix)" removed (a family column's unit) */
static void without_suffix(const char *text, const char *suffix, char *out, size_t n)
{
    char tail[80];
    snprintf(tail, sizeof tail, " (%s)", suffix);
    size_t l = strlen(text), t = strlen(tail);
    if (suffix[0] && l > t && strcmp(text + l - t, tail) == 0)
        snprintf(out, n, "%.*s", (int)(l - t), text);
    else
        snprintf(out, n, "%s", text);
}

/* A curve named by a data export's description ("ISO 8608 class C; speeds entry 2 =
 * 16.67 m/s", SI by design) in the reader's words and units: "ISO 8608 class C at 60 km/h". */
static void curve_words(const fr_vehicle *v, const char *curve, char *out, size_t n)
{
    const char *at = strstr(curve, "; speeds entry ");
    const char *eq = at ? strstr(at, " = ") : NULL;
    double speed_m_per_s = eq ? strtod(eq + 3, NULL) : NAN;
    if (!at || !isfinite(speed_m_per_s) || speed_m_per_s <= 0) {
        snprintf(out, n, "%s", curve);
        return;
    }
    char speed[64];
    rp_fmt_scaled(v, FR_KIND_SPEED, FR_SCALE_PART, speed_m_per_s, 3, speed, sizeof speed);
    snprintf(out, n, "%.*s at %s", (int)(at - curve), curve, speed);
}

/* Whether the members of q in ds tell their curves apart by their descriptions (a band
 * such as "0.5-80 Hz" said of every member names none). */
static bool names_curves(const fr_dataset *ds, const fr_quantity *q)
{
    const char *first = NULL;
    for (size_t i = 0; i < fr_dataset_scalar_count(ds); i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        if (s.q != q || s.index <= 0 || !s.description[0])
            continue;
        if (!first)
            first = s.description;
        else if (strcmp(first, s.description) != 0)
            return true;
    }
    return false;
}

/* The report's name for scalar key in item (what rp_values made of the dataset): a listed
 * value's label, or a family member's column heading and curve. False when the value list
 * does not show it. */
static bool report_label(const fr_vehicle *v, const fr_dataset *ds, const fr_mval *item,
                         const fr_scalar_view *s, char *out, size_t n)
{
    const fr_mval *list = fr_mval_get(item, "key_numbers");
    for (size_t i = 0; i < fr_mval_length(list); i++) {
        const fr_mval *o = fr_mval_item(list, i);
        const char *k = fr_mval_str(fr_mval_get(o, "key"));
        const char *label = fr_mval_str(fr_mval_get(o, "label"));
        if (k && label && strcmp(k, s->key) == 0) {
            snprintf(out, n, "%s", label);
            return true;
        }
    }
    const fr_mval *fam = fr_mval_get(item, "family");
    const fr_mval *cols = fr_mval_get(fam, "columns"), *rows = fr_mval_get(fam, "rows");
    for (size_t r = 0; r < fr_mval_length(rows); r++) {
        const fr_mval *row = fr_mval_item(rows, r);
        const fr_mval *vals = fr_mval_get(row, "values");
        for (size_t c = 0; c < fr_mval_length(vals); c++) {
            const char *k = fr_mval_str(fr_mval_get(fr_mval_item(vals, c), "key"));
            if (!k || strcmp(k, s->key) != 0)
                continue;
            const char *head = fr_mval_str(fr_mval_get(fr_mval_item(cols, c + 1), "text"));
            int kind = fr_display_kind_of(s->q);
            const char *ut = kind >= 0 ? rp_unit_text(v, kind, fr_display_scale_of(s->q)) : "";
            char column[180], curve[200];
            without_suffix(head ? head : "", ut, column, sizeof column);
            /* the member's own description names its curve when it has one: the report's
             * family table lists members of several quantities by index in one row */
            const char *named = names_curves(ds, s->q) ? s->description
                                                       : fr_mval_str(fr_mval_get(row, "curve"));
            curve_words(v, named ? named : "", curve, sizeof curve);
            snprintf(out, n, "%s, %s", column, curve);
            return true;
        }
    }
    return false;
}

/* "+1.5", "-0.25", "0": a change with its sign, 4 significant digits. */
static void signed_sig(double x, char *buf, size_t n)
{
    char d[48];
    fr_fmt_sig(x, 4, d, sizeof d);
    snprintf(buf, n, "%s%s", x > 0 ? "+" : "", d);
}

static bool same_value(double a, double b)
{
    return a == b || (isnan(a) && isnan(b)) || fabs(a - b) <= 1e-12 * fmax(fabs(a), fabs(b));
}

/* Whether a row of list is named label already (before its symbols are made pretty). */
static bool name_taken(const fr_mval *list, const char *label)
{
    for (size_t i = 0; i < fr_mval_length(list); i++) {
        const char *plain = fr_mval_str(fr_mval_get(fr_mval_item(list, i), "label"));
        if (plain && strcmp(plain, label) == 0)
            return true;
    }
    return false;
}

/* Whether q is the parameter a family of curves is drawn for (the study's list of mass
 * ratios, unsprung weight changes): every member of q in a has its value in b too, and there
 * are several. At the same study conditions both cars have it by construction; its rows would
 * only restate the curves' names ("Mass ratio, mus/ms = 0.1: 0.1 and 0.1"). */
static bool curve_parameter(const fr_dataset *a, const fr_dataset *b, const fr_quantity *q)
{
    int members = 0;
    for (size_t i = 0; i < fr_dataset_scalar_count(a); i++) {
        fr_scalar_view s = fr_dataset_scalar_at(a, i);
        if (s.q != q || s.index <= 0)
            continue;
        double other = NAN;
        if (!fr_dataset_scalar_find_key(b, s.key, &other) || !same_value(s.value, other))
            return false;
        members++;
    }
    return members > 1;
}

fr_mval *rp_compare_scalar_rows(const fr_vehicle *v, const fr_dataset *a, const fr_dataset *b,
                                bool review, fr_mval *shown)
{
    fr_mval *named = fr_mval_object(); /* the report's value list of the base's data */
    char unused[8];
    rp_values(v, a, !review, named, unused, sizeof unused);
    fr_mval *list = fr_mval_list();
    for (size_t i = 0; i < fr_dataset_scalar_count(a); i++) {
        fr_scalar_view s = fr_dataset_scalar_at(a, i);
        if (review && (s.q->flags & FR_QF_COURSE))
            continue; /* the course's own (wrong) number: the course profile's, as in a report */
        double cand = NAN;
        fr_dataset_scalar_find_key(b, s.key, &cand);
        if (!isfinite(s.value) && !isfinite(cand))
            continue; /* neither car has it (no lift-off, no roll data): nothing to compare */
        if (s.index > 0 && curve_parameter(a, b, s.q))
            continue;
        char name[400], label[400];
        if (!report_label(v, a, named, &s, label, sizeof label)) {
            char plain[400];
            rp_scalar_name(&s, !review, plain, sizeof plain);
            rp_sentence(plain, label, sizeof label);
        }
        /* a name another row of the item has already says which one by its quantity's
         * short name ("time of the peak ...: quarter car, body displacement max") */
        if (name_taken(list, label) && s.q->short_name[0]) {
            size_t l = strlen(label);
            snprintf(label + l, sizeof label - l, ": %s", s.q->short_name);
        }
        if (name_taken(list, label) && s.index > 0) {
            size_t l = strlen(label);
            snprintf(label + l, sizeof label - l, " (curve %d)", s.index);
        }
        rp_pretty_symbols(label, name, sizeof name);
        /* the one-vehicle report's display unit of the quantity: its kind at its scale */
        int kind = fr_display_kind_of(s.q);
        fr_display_scale scale = fr_display_scale_of(s.q);
        if (kind == FR_DISPLAY_AREA) /* as the report's tables: m² once the side is a metre */
            scale = fr_display_scale_for(sqrt(fmax(isfinite(s.value) ? fabs(s.value) : 0,
                                                   isfinite(cand) ? fabs(cand) : 0)));
        const fr_display_unit *du =
            kind >= 0 ? fr_display_unit_of(fr_vehicle_unit_system(v), kind, scale) : NULL;
        char unit[64];
        if (du)
            snprintf(unit, sizeof unit, "%s", du->text);
        else if (s.q->kind != FR_QK_NUMBER) /* a pure number shows no unit */
            rp_pretty_units(s.unit, unit, sizeof unit);
        else
            unit[0] = '\0';
        double base_shown = du ? fr_display_from_si(du, s.value) : s.value;
        double cand_shown = du ? fr_display_from_si(du, cand) : cand;
        char vb[64] = "-", vc[64] = "-", vd[64] = "-", vp[64] = "-";
        if (isfinite(base_shown))
            fr_fmt_sig(base_shown, 4, vb, sizeof vb);
        if (isfinite(cand_shown))
            fr_fmt_sig(cand_shown, 4, vc, sizeof vc);
        double change = cand_shown - base_shown;
        if (isfinite(change))
            signed_sig(change, vd, sizeof vd);
        /* a per cent of a magnitude: both values positive (a signed position that crosses
         * zero, or a minimum below zero, has none) */
        if (isfinite(change) && s.value > 0 && cand > 0) {
            char p[32];
            double pct = 100.0 * (cand - s.value) / s.value;
            fr_fmt_fixed(pct, fabs(pct) < 10 ? 1 : 0, p, sizeof p);
            snprintf(vp, sizeof vp, "%s%s %%", pct > 0 ? "+" : "", p);
        }
        /* a value pair an earlier table showed (the nominal point under each road-contact
         * figure) is not repeated */
        char seen[400];
        snprintf(seen, sizeof seen, "%.200s|%.60s|%.60s|%.60s", s.key, vb, vc, unit);
        if (fr_mval_get(shown, seen))
            continue;
        fr_mval_set_bool(shown, seen, true);
        fr_mval *row = fr_mval_object();
        fr_mval_set_string(row, "key", s.key);
        fr_mval_set_string(row, "label", label);
        fr_mval_set_string(row, "description", name);
        fr_mval_set_string(row, "unit", unit);
        fr_mval_set_string(row, "base", vb);
        fr_mval_set_string(row, "candidate", vc);
        fr_mval_set_string(row, "change", vd);
        fr_mval_set_string(row, "percent", vp);
        fr_mval_set_bool(row, "changed", !same_value(s.value, cand));
        fr_mval_append(list, row);
    }
    fr_mval_destroy(named);
    return list;
}

/* Row r's first cell of table `name` of ds ("" when absent). */
static const char *table_row_head(const fr_dataset *ds, const char *name, size_t r)
{
    size_t t = fr_dataset_table_find(ds, name);
    if (t == (size_t)-1 || r >= fr_dataset_table_rows(ds, t))
        return "";
    return fr_dataset_table_cell(ds, t, r, 0).text;
}

/* The curve a comfort verdict belongs to: its weighted RMS member's curve, in words. */
static bool comfort_name(const fr_dataset *ds, const char *key, char *out, size_t n)
{
    size_t l = strlen(key);
    if (l < 9 || strcmp(key + l - 8, "_comfort") != 0)
        return false;
    char member[80];
    snprintf(member, sizeof member, "%.*s_weighted_rms", (int)(l - 8), key);
    for (size_t i = 0; i < fr_dataset_scalar_count(ds); i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        if (strncmp(s.key, member, strlen(member)) != 0 || !s.description[0])
            continue;
        char what[200];
        snprintf(what, sizeof what, "%s", s.description);
        snprintf(out, n, "comfort (ISO 2631-1), %s", what);
        return true;
    }
    return false;
}

/* The verdict note key of ds named in words into out; false when the note is no verdict. */
static bool verdict_name(const fr_vehicle *v, const fr_dataset *ds, const char *key, char *out,
                         size_t n)
{
    int k = 0;
    char tail;
    if (comfort_name(ds, key, out, n)) {
        char words[300];
        curve_words(v, out, words, sizeof words);
        rp_sentence(words, out, n);
        return true;
    }
    if (strncmp(key, "guideline_", 10) == 0) {
        /* the guidelines table has a row per guideline, in the notes' order */
        size_t row = 0;
        for (size_t i = 0; i < fr_dataset_note_count(ds); i++) {
            const char *nk, *text;
            fr_dataset_note_at(ds, i, &nk, &text);
            if (strcmp(nk, key) == 0)
                break;
            row += strncmp(nk, "guideline_", 10) == 0;
        }
        const char *what = table_row_head(ds, "guidelines", row);
        if (!what[0])
            return false;
        char s[200];
        rp_sentence(what, s, sizeof s);
        snprintf(out, n, "Design guideline: %s", s);
        return true;
    }
    if (sscanf(key, "criterion_%d%c", &k, &tail) == 1 && k > 0) {
        const char *what = table_row_head(ds, "olley_criteria", (size_t)k - 1);
        snprintf(out, n, "Olley's criterion %d%s%s", k, what[0] ? ": " : "", what);
        return true;
    }
    if (sscanf(key, "mode_%d%c", &k, &tail) == 1 && (k == 1 || k == 2)) {
        const fr_quantity *q = k == 1 ? &FR_Q_f1_hz : &FR_Q_f2_hz;
        snprintf(out, n, "Kind of the mode at the %s", q->name ? q->name : q->meaning);
        return true;
    }
    /* the step's pass/fail notes: "<model>_[<wheel>_]road_holding" and "..._travel_limits" */
    const char *what = NULL;
    size_t l = strlen(key);
    if (l > 13 && strcmp(key + l - 13, "_road_holding") == 0)
        what = "the tire stays on the road";
    else if (l > 14 && strcmp(key + l - 14, "_travel_limits") == 0)
        what = "the suspension stays within its travel";
    if (what) {
        const char *model = strncmp(key, "quarter_", 8) == 0 ? "Quarter car"
                            : strncmp(key, "half_", 5) == 0  ? "Half car"
                                                             : NULL;
        const char *rest = strchr(key, '_') + 1;
        const char *wheel = strncmp(rest, "front_", 6) == 0  ? ", front wheel"
                            : strncmp(rest, "rear_", 5) == 0 ? ", rear wheel"
                                                             : "";
        if (!model)
            return false;
        snprintf(out, n, "%s%s: %s", model, wheel, what);
        return true;
    }
    return false;
}

/* Note `key` of ds as its verdict cell shows it: "pass" or "fail" for a verdict, whose numbers
 * the item's rows give in the document's units; another note's text as it is; "-" when ds
 * has no such note. */
static void verdict_word(const fr_dataset *ds, const char *key, char *out, size_t n)
{
    snprintf(out, n, "-");
    for (size_t i = 0; i < fr_dataset_note_count(ds); i++) {
        const char *k, *text;
        fr_dataset_note_at(ds, i, &k, &text);
        if (strcmp(k, key) != 0)
            continue;
        const fr_note_verdict verdict = fr_dataset_note_verdict(ds, i, NULL);
        snprintf(out, n, "%s",
                 verdict == FR_NOTE_PASS   ? "pass"
                 : verdict == FR_NOTE_FAIL ? "fail"
                                              : text);
        return;
    }
}

void rp_compare_verdict_rows(fr_mval *list, const fr_vehicle *v, const char *heading,
                             const fr_dataset *a, const fr_dataset *b)
{
    for (size_t i = 0; i < fr_dataset_note_count(a); i++) {
        const char *key, *text;
        fr_dataset_note_at(a, i, &key, &text);
        char name[400], pretty[700];
        if (!verdict_name(v, a, key, name, sizeof name))
            continue;
        rp_pretty_symbols(name, pretty, sizeof pretty);
        char vb[80], vc[80];
        verdict_word(a, key, vb, sizeof vb);
        verdict_word(b, key, vc, sizeof vc);
        /* several items judge the same (the step's road holding in the quarter-car, half-car
         * and metrics items): said once; a different judgement says which item's it is */
        bool repeat = false, differs = false;
        for (size_t r = 0; r < fr_mval_length(list); r++) {
            const fr_mval *o = fr_mval_item(list, r);
            const char *k = fr_mval_str(fr_mval_get(o, "key"));
            if (!k || strcmp(k, key) != 0)
                continue;
            const char *ob = fr_mval_str(fr_mval_get(o, "base"));
            const char *oc = fr_mval_str(fr_mval_get(o, "candidate"));
            if (ob && oc && strcmp(ob, vb) == 0 && strcmp(oc, vc) == 0)
                repeat = true;
            else
                differs = true;
        }
        if (repeat)
            continue;
        if (differs) {
            size_t l = strlen(pretty);
            snprintf(pretty + l, sizeof pretty - l, " (%s)", heading);
        }
        fr_mval *row = fr_mval_object();
        fr_mval_set_string(row, "item", heading);
        fr_mval_set_string(row, "key", key);
        fr_mval_set_string(row, "name", pretty);
        fr_mval_set_string(row, "base", vb);
        fr_mval_set_string(row, "candidate", vc);
        fr_mval_set_bool(row, "changed", strcmp(vb, vc) != 0);
        fr_mval_append(list, row);
    }
}
