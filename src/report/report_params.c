/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vehicle parameters table: every numeric key the file gave (or that was derived). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/display_units.h"
#include "flatride/vehicle.h"
#include "report_private.h"

static void cell(fr_mval *cells, const char *text, bool numeric)
{
    fr_mval *c = fr_mval_object();
    fr_mval_set_string(c, "text", text);
    fr_mval_set_bool(c, "numeric", numeric);
    fr_mval_append(cells, c);
}

/* A key of the vehicle file, shown as what it is: the spelling the file uses (<code>). */
static void key_cell(fr_mval *cells, const char *key)
{
    fr_mval *c = fr_mval_object();
    fr_mval_set_string(c, "text", key);
    fr_mval_set_bool(c, "numeric", false);
    fr_mval_set_bool(c, "code", true);
    fr_mval_append(cells, c);
}

bool rp_written_scale(const fr_vehicle *v, const char *key, fr_display_scale *scale)
{
    fr_vehicle_set_target t;
    fr_error err;
    fr_error_clear(&err);
    if (fr_vehicle_set_target_of(v, key, &t, &err) != FR_OK || !t.present || !t.unit ||
        t.info->kind != FR_KIND_LENGTH)
        return false;
    const fr_unit_system sys = fr_vehicle_unit_system(v);
    const fr_display_scale scales[2] = {FR_SCALE_BODY, FR_SCALE_PART};
    for (int i = 0; i < 2; i++)
        if (t.unit == fr_unit_find(fr_display_unit_of(sys, FR_KIND_LENGTH, scales[i])->ascii)) {
            *scale = scales[i];
            return true;
        }
    return false;
}

/* A length written in one of the system's two display units keeps it (51.5 in stays 51.5
 * in beside an 8.5 ft wheelbase); any other is shown at the scale rule's choice. */
static fr_display_scale length_scale(const fr_vehicle *v, fr_unit_kind kind, const char *key,
                                     double si)
{
    if (kind != FR_KIND_LENGTH)
        return FR_SCALE_PART;
    fr_display_scale scale;
    return rp_written_scale(v, key, &scale) ? scale : fr_display_scale_for(si);
}

/* Whether the file gives any key of section. */
static bool section_given(const fr_vehicle *v, const char *section)
{
    for (size_t i = 0, n = fr_vehicle_key_count(); i < n; i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        char key[128];
        snprintf(key, sizeof key, "%s.%s", k->section, k->name);
        if (strcmp(k->section, section) == 0 && fr_vehicle_has(v, key) && !fr_vehicle_derived(v, key))
            return true;
    }
    return false;
}

/* A key the file lacks whose key-table default the figures use: a number of the body or its
 * side-elevation geometry (c.g. height, wheel radius, heights) when the file describes the
 * body. The default's value in SI, or false. The ends' damping_ratio default is not listed: a
 * given damper replaces it without making it a derived key. */
static bool used_default(const fr_vehicle *v, const fr_vehicle_key_info *k, const char *key,
                         double *si)
{
    if (k->type != FR_KEY_NUMBER || fr_vehicle_has(v, key) ||
        (strcmp(k->section, "body") != 0 && strcmp(k->section, "geometry") != 0))
        return false;
    const char *described = strcmp(k->section, "geometry") == 0 ? "body" : k->section;
    if (!section_given(v, k->section) && !section_given(v, described))
        return false;
    fr_vehicle_value(v, key, si); /* absent: the default, NaN when it has none */
    return isfinite(*si);
}

fr_mval *rp_params_table(const fr_vehicle *v)
{
    fr_mval *t = fr_mval_object();
    fr_mval *cols = fr_mval_list();
    const char *heads[] = {"Section", "Parameter", "Value", "Source", "Meaning"};
    for (int i = 0; i < 5; i++) {
        fr_mval *c = fr_mval_object();
        fr_mval_set_string(c, "text", heads[i]);
        fr_mval_set_bool(c, "numeric", i == 2);
        fr_mval_append(cols, c);
    }
    fr_mval_set(t, "columns", cols);
    fr_mval *rows = fr_mval_list();
    for (size_t i = 0, n = fr_vehicle_key_count(); i < n; i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        if (k->type != FR_KEY_NUMBER && k->type != FR_KEY_LIST && k->type != FR_KEY_INTEGER)
            continue;
        char key[128], value[256];
        snprintf(key, sizeof key, "%s.%s", k->section, k->name);
        double def_si = NAN;
        if (used_default(v, k, key, &def_si)) {
            /* a default is a round number in SI (0.15 m): three digits say all it knows, where
             * five made 5.9055 in of it in an imperial report */
            rp_fmt_scaled(v, (int)k->kind,
                          k->kind == FR_KIND_LENGTH ? fr_display_scale_for(def_si) : FR_SCALE_PART,
                          def_si, 3, value, sizeof value);
            char meaning[512];
            rp_pretty_symbols(k->meaning ? k->meaning : "", meaning, sizeof meaning);
            fr_mval *row = fr_mval_object();
            fr_mval *cells = fr_mval_list();
            cell(cells, k->section, false);
            key_cell(cells, k->name);
            cell(cells, value, true);
            cell(cells, "default (not in the file)", false);
            cell(cells, meaning, false);
            fr_mval_set_bool(row, "derived", true);
            fr_mval_set(row, "cells", cells);
            fr_mval_append(rows, row);
            continue;
        }
        if (!fr_vehicle_has(v, key))
            continue;
        /* as written in the file (its own unit spelling, or the derived value's default) */
        char raw[256], written[256];
        fr_vehicle_format_key(v, key, raw, sizeof raw);
        if (!raw[0])
            continue;
        rp_pretty_units(raw, written, sizeof written);
        /* shown in the document's display unit, the unit every other table uses; a length
         * alone takes its own scale (0.55 m -> 550 mm, 2.5 m) */
        double si;
        if (k->type == FR_KEY_NUMBER && k->kind != FR_KIND_RATIO && fr_vehicle_value(v, key, &si))
            rp_fmt_scaled(v, (int)k->kind, length_scale(v, k->kind, key, si), si, 5, value,
                          sizeof value);
        else
            snprintf(value, sizeof value, "%s", written);
        bool derived = fr_vehicle_derived(v, key);
        char source[300];
        if (derived)
            snprintf(source, sizeof source, "derived");
        else if (strtod(value, NULL) != strtod(written, NULL)) /* not only a spelling */
            snprintf(source, sizeof source, "given as %s", written);
        else
            snprintf(source, sizeof source, "given");
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        cell(cells, k->section, false);
        key_cell(cells, k->name);
        cell(cells, value, true);
        cell(cells, source, false);
        char meaning[512];
        rp_pretty_symbols(k->meaning ? k->meaning : "", meaning, sizeof meaning);
        cell(cells, meaning, false);
        fr_mval_set_bool(row, "derived", derived);
        fr_mval_set(row, "cells", cells);
        fr_mval_append(rows, row);
    }
    fr_mval_set(t, "rows", rows);
    return t;
}
