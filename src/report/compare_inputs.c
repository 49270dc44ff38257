/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The inputs of a comparison: the table of the keys that differ (named by their meaning in
 * the key table, in the document's display units), the candidate at the base's study
 * conditions, and those conditions in words.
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
        double si = NAN;
        fr_vehicle_value(v, key, &si); /* the key table's default, NaN when it has none */
        char value[96];
        if (k->type == FR_KEY_NUMBER && k->kind != FR_KIND_RATIO && isfinite(si)) {
            rp_fmt_scaled(v, (int)k->kind, scale, si, 5, value, sizeof value);
            snprintf(buf, n, "%s (default)", value);
        } else {
            snprintf(buf, n, "-");
        }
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

/* text with every key of the key table it names ("quarter.laden_sprung_mass",
 * "pitch_inertia") in words ("laden sprung mass", "pitch inertia"): a reader's text. */
static bool ident_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

void rp_words_of_keys(const char *text, char *out, size_t n)
{
    size_t w = 0;
    const char *p = text;
    while (*p && w + 1 < n) {
        if (p == text || !(ident_char(p[-1]) || p[-1] == '.')) {
            /* a key of the table here, with or without its section: its name in words */
            const fr_vehicle_key_info *hit = NULL;
            size_t len = 0;
            for (size_t i = 0; i < fr_vehicle_key_count() && !hit; i++) {
                const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
                size_t ls = strlen(k->section), ln = strlen(k->name);
                if (strncmp(p, k->section, ls) == 0 && p[ls] == '.' &&
                    strncmp(p + ls + 1, k->name, ln) == 0 && !ident_char(p[ls + 1 + ln]))
                    hit = k, len = ls + 1 + ln;
                else if (strchr(k->name, '_') && strncmp(p, k->name, ln) == 0 &&
                         !ident_char(p[ln])) /* a bare one-word key is a word already */
                    hit = k, len = ln;
            }
            if (hit) {
                for (const char *c = hit->name; *c && w + 1 < n; c++)
                    out[w++] = *c == '_' ? ' ' : *c;
                p += len;
                continue;
            }
        }
        out[w++] = *p++;
    }
    out[w] = '\0';
}

/* The inputs that differ, each named by its meaning in the key table (the report's Table 1
 * column), in the document's display units. A study key the comparison overrides (both cars
 * at the base's conditions) says so. */
fr_mval *rp_compare_changes(const fr_vehicle *a, const fr_vehicle *b, bool at_base_conditions)
{
    fr_mval *list = fr_mval_list();
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        char key[128];
        snprintf(key, sizeof key, "%s.%s", k->section, k->name);
        /* the unit system was made one for the comparison; name and title head the page */
        if (strcmp(key, "vehicle.units") == 0 || strcmp(key, "vehicle.name") == 0 ||
            strcmp(key, "vehicle.title") == 0 ||
            !key_differs(a, b, k, key))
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
        fr_display_scale wa = FR_SCALE_PART, wb = FR_SCALE_PART;
        if (k->kind == FR_KIND_LENGTH && ((rp_written_scale(a, key, &wa) && wa == FR_SCALE_BODY) ||
                                          (rp_written_scale(b, key, &wb) && wb == FR_SCALE_BODY)))
            scale = FR_SCALE_BODY; /* as the report's Table 1 keeps 0.8 m as 0.8 m */
        char va[256], vb[256], name[300], meaning[300];
        shown_key(a, k, key, scale, va, sizeof va);
        shown_key(b, k, key, scale, vb, sizeof vb);
        char words[300];
        rp_words_of_keys(k->meaning && k->meaning[0] ? k->meaning : k->name, words, sizeof words);
        rp_pretty_symbols(words, meaning, sizeof meaning);
        rp_sentence(meaning, name, sizeof name);
        fr_mval *row = fr_mval_object();
        fr_mval_set_string(row, "key", key);
        fr_mval_set_string(row, "section", k->section);
        /* a text (the notes, a body style) wraps; a number stays on its line, right-aligned */
        fr_mval_set_bool(row, "numeric", k->type != FR_KEY_TEXT && k->type != FR_KEY_CHOICE);
        fr_mval_set_string(row, "name", name);
        fr_mval_set_string(row, "base", va);
        fr_mval_set_string(row, "candidate", vb);
        if (at_base_conditions && strcmp(k->section, "study") == 0)
            fr_mval_set_string(row, "note", "not used: both cars at the base's");
        fr_mval_append(list, row);
    }
    return list;
}

/* The candidate at the base's study conditions: a copy with every [study] key that differs
 * set to the base's value (speed, road, bump, speeds and the other lists, the model), so
 * that a difference in a result is the design's, not the conditions'. NULL on failure. */
fr_vehicle *rp_compare_at_base_conditions(const fr_vehicle *base, const fr_vehicle *cand,
                                          fr_error *err)
{
    fr_vehicle *v = fr_vehicle_clone(cand);
    if (!v) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        char key[128];
        snprintf(key, sizeof key, "%s.%s", k->section, k->name);
        if (strcmp(k->section, "study") != 0 || !key_differs(base, v, k, key))
            continue;
        char value[1024] = "", assignment[1200];
        if (fr_vehicle_has(base, key))
            fr_vehicle_format_key(base, key, value, sizeof value);
        if (!value[0] && (k->type == FR_KEY_TEXT || k->type == FR_KEY_CHOICE))
            snprintf(value, sizeof value, "%s", fr_vehicle_text(base, key));
        else if (!value[0] && k->type == FR_KEY_LIST) {
            /* the base's default list, in its display unit */
            const double *x;
            size_t n = fr_vehicle_list(base, key, &x);
            size_t l = 0;
            for (size_t j = 0; j < n && l < sizeof value; j++) {
                char one[64];
                if (k->kind == FR_KIND_RATIO)
                    fr_fmt_sig(x[j], 12, one, sizeof one);
                else
                    rp_fmt_scaled(base, (int)k->kind, FR_SCALE_PART, x[j], 12, one,
                                  sizeof one);
                l += (size_t)snprintf(value + l, sizeof value - l, "%s%s", j ? ", " : "", one);
            }
        } else if (!value[0]) {
            double si;
            fr_vehicle_value(base, key, &si);
            if (k->type == FR_KEY_INTEGER || k->kind == FR_KIND_RATIO)
                fr_fmt_sig(si, 12, value, sizeof value);
            else
                rp_fmt_scaled(base, (int)k->kind, FR_SCALE_PART, si, 12, value, sizeof value);
        }
        snprintf(assignment, sizeof assignment, "%s=%s", key, value);
        if (fr_vehicle_set(v, assignment, err) != FR_OK) {
            fr_error_prefix(err, "the base's study conditions for '%s'", fr_vehicle_name(cand));
            fr_vehicle_destroy(v);
            return NULL;
        }
    }
    return v;
}

/* The study conditions a result depends on, in words: "50 km/h; ISO 8608 class C road,
 * Gillespie rough road; a 50 mm bump". */
void rp_compare_conditions_text(const fr_vehicle *v, char *buf, size_t n)
{
    double speed, bump;
    fr_vehicle_value(v, "study.speed", &speed);
    fr_vehicle_value(v, "study.bump_height", &bump);
    char s[64], h[64];
    rp_fmt_scaled(v, FR_KIND_SPEED, FR_SCALE_PART, speed, 4, s, sizeof s);
    rp_fmt_scaled(v, FR_KIND_LENGTH, FR_SCALE_PART, bump, 3, h, sizeof h);
    snprintf(buf, n, "%s; ISO 8608 class %s road, Gillespie %s road; a %s bump", s,
             fr_vehicle_text(v, "study.road_class"), fr_vehicle_text(v, "study.road"), h);
}
