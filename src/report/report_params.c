/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vehicle parameters table: every numeric key the file gave (or that was derived). */
#include <stdio.h>
#include <string.h>

#include "flatride/vehicle.h"
#include "report_private.h"

static void cell(fr_mval *cells, const char *text, bool numeric)
{
    fr_mval *c = fr_mval_object();
    fr_mval_set_string(c, "text", text);
    fr_mval_set_bool(c, "numeric", numeric);
    fr_mval_append(cells, c);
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
        if (!fr_vehicle_has(v, key))
            continue;
        char raw[256];
        fr_vehicle_format_key(v, key, raw, sizeof raw);
        if (!raw[0])
            continue;
        rp_pretty_units(raw, value, sizeof value);
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        cell(cells, k->section, false);
        cell(cells, k->name, false);
        cell(cells, value, true);
        cell(cells, fr_vehicle_derived(v, key) ? "derived" : "given", false);
        cell(cells, k->meaning ? k->meaning : "", false);
        fr_mval_set(row, "cells", cells);
        fr_mval_append(rows, row);
    }
    fr_mval_set(t, "rows", rows);
    return t;
}
