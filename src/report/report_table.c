/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A dataset's tables, scalars and notes as a document shows them (report_private.h): the
 * template tables in the vehicle's display units, and which notes make a bullet. What a
 * column, row or note is comes from its descriptor or role, never from its text.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/dataset.h"
#include "flatride/display_units.h"
#include "flatride/numfmt.h"
#include "flatride/vehicle.h"
#include "report_private.h"

static void add_cell(fr_mval *cells, const char *text, bool numeric)
{
    fr_mval *c = fr_mval_object();
    fr_mval_set_string(c, "text", text);
    fr_mval_set_bool(c, "numeric", numeric);
    fr_mval_append(cells, c);
}

/* A cell that shows a number of the dataset's table: where it came from (row, column), so a
 * reader of the HTML (the unit cross-check test) can find the SI value behind it. */
static void add_data_cell(fr_mval *cells, const char *text, size_t row, size_t col)
{
    fr_mval *c = fr_mval_object();
    fr_mval_set_string(c, "text", text);
    fr_mval_set_bool(c, "numeric", true);
    char ref[48];
    snprintf(ref, sizeof ref, "%zu,%zu", row, col);
    fr_mval_set_string(c, "ref", ref);
    fr_mval_append(cells, c);
}

static bool lengthlike(int kind)
{
    return kind == FR_KIND_LENGTH || kind == FR_KIND_ACCEL || kind == FR_DISPLAY_AREA;
}

/* The SI unit of q as a header or unit cell shows it where no display unit replaces it ("1/s");
 * "" for a pure number or no quantity. */
static void si_unit_text(const fr_quantity *q, char *buf, size_t n)
{
    buf[0] = '\0';
    if (q && q->kind != FR_QK_NUMBER)
        rp_pretty_units(q->si_unit, buf, n);
}

/* A dataset table (SI) as a template table in the vehicle's display units. What each column
 * and row is comes from its descriptor (fr_dataset_table_quantity, _row_q), never from the
 * header or unit text. Lengths, and the accelerations and areas built on them, share one
 * scale per column, or per table when the rows carry their own units (an FR_COLUMN_ROW_UNIT
 * column): body scale when the largest is >= 1 m. The figure's own formatting
 * (FR_COLUMN_SHOWN) is left out, and the course's numbers (FR_COLUMN_COURSE) in the review. */

/* Whether row r (a weight in N) is row m (a mass in kg) times g in every numeric column: in a
 * document that shows weights as the mass they weigh, the two rows would read the same. */
static bool weight_repeats_mass(const fr_dataset *ds, size_t t, size_t r, size_t m, size_t nc,
                                size_t unit_col)
{
    bool any = false;
    for (size_t c = 0; c < nc; c++) {
        if (c == unit_col)
            continue;
        fr_cell_view w = fr_dataset_table_cell(ds, t, r, c), k = fr_dataset_table_cell(ds, t, m, c);
        if (w.kind != FR_CELL_NUMBER || k.kind != FR_CELL_NUMBER)
            continue;
        if (!(fabs(w.value - k.value * FR_G_M_PER_S2) <= 1e-9 * fabs(w.value)))
            return false;
        any = true;
    }
    return any;
}

fr_mval *rp_table_of(const fr_vehicle *v, bool review, const fr_dataset *ds, size_t t)
{
    size_t nc = fr_dataset_table_columns(ds, t), nr = fr_dataset_table_rows(ds, t);
    const size_t unit_col = fr_dataset_table_role_column(ds, t, FR_COLUMN_ROW_UNIT);
    const fr_table_matrix matrix = fr_dataset_table_matrix(ds, t);
    int col_kind[64];
    fr_display_scale col_scale[64];
    bool skip[64] = {false}, numeric[64] = {false};
    if (nc > 64)
        nc = 64;
    double row_len_max = 0; /* the largest length in a table whose rows carry units */
    for (size_t c = 0; c < nc; c++) {
        col_kind[c] = fr_display_kind_of(fr_dataset_table_quantity(ds, t, c));
        double len_max = 0;
        for (size_t r = 0; r < nr; r++) {
            fr_cell_view cv = fr_dataset_table_cell(ds, t, r, c);
            if (cv.kind != FR_CELL_NUMBER)
                continue;
            numeric[c] = true;
            if (isfinite(cv.value) && fabs(cv.value) > len_max)
                len_max = fabs(cv.value);
            if (unit_col != (size_t)-1 &&
                fr_display_kind_of(fr_dataset_table_row_q(ds, t, r)) == FR_KIND_LENGTH &&
                isfinite(cv.value) && fabs(cv.value) > row_len_max)
                row_len_max = fabs(cv.value);
        }
        col_scale[c] = col_kind[c] == FR_KIND_LENGTH ? fr_display_scale_for(len_max) : FR_SCALE_PART;
        const fr_column_role role = fr_dataset_table_role(ds, t, c);
        if (role == FR_COLUMN_SHOWN)
            skip[c] = true;
        if (review && role == FR_COLUMN_COURSE)
            skip[c] = true; /* the course's own numbers: the course profile's business */
    }
    fr_display_scale row_scale = fr_display_scale_for(row_len_max);

    fr_mval *tab = fr_mval_object();
    fr_mval *cols = fr_mval_list();
    for (size_t c = 0; c < nc; c++) {
        if (skip[c])
            continue;
        char head[300], name[200];
        char raw[200];
        rp_pretty_symbols(fr_dataset_table_header(ds, t, c), raw, sizeof raw);
        rp_sentence(raw, name, sizeof name);
        /* a quantity shown as exported (1/s, cpm) keeps its SI unit in the header */
        char u[64];
        if (col_kind[c] >= 0)
            snprintf(u, sizeof u, "%s", rp_unit_text(v, col_kind[c], col_scale[c]));
        else
            si_unit_text(fr_dataset_table_quantity(ds, t, c), u, sizeof u);
        if (u[0])
            snprintf(head, sizeof head, "%s (%s)", name, u);
        else
            snprintf(head, sizeof head, "%s", name);
        add_cell(cols, head, numeric[c]);
    }
    fr_mval_set(tab, "columns", cols);
    fr_mval *rows = fr_mval_list();
    int prev_kind = -1;
    size_t prev_row = 0;
    for (size_t r = 0; r < nr; r++) {
        const fr_quantity *rq =
            unit_col != (size_t)-1 ? fr_dataset_table_row_q(ds, t, r) : NULL;
        const int rk = fr_display_kind_of(rq);
        bool repeats = rk == FR_DISPLAY_WEIGHT && prev_kind == FR_KIND_MASS &&
                       weight_repeats_mass(ds, t, r, prev_row, nc, unit_col);
        prev_kind = rk;
        prev_row = r;
        if (repeats)
            continue; /* the document shows weights as masses: the row above says it */
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        fr_display_scale rs = lengthlike(rk) ? row_scale : FR_SCALE_PART;
        for (size_t c = 0; c < nc; c++) {
            if (skip[c])
                continue;
            fr_cell_view cv = fr_dataset_table_cell(ds, t, r, c);
            if (c == unit_col) {
                char u[64];
                si_unit_text(rq, u, sizeof u);
                add_cell(cells, rk >= 0 ? rp_unit_text(v, rk, rs) : u, false);
                continue;
            }
            if (cv.kind != FR_CELL_NUMBER) {
                add_cell(cells, cv.text, false);
                continue;
            }
            if (!isfinite(cv.value)) {
                add_cell(cells, "\xe2\x80\x94", true); /* em dash: no value */
                continue;
            }
            if (matrix != FR_TABLE_NO_MATRIX && c > 0) {
                char entry[96];
                rp_matrix_cell(v, matrix,
                               fr_dataset_table_rotation(ds, t, r) +
                                   fr_dataset_table_rotation(ds, t, c - 1),
                               cv.value, entry, sizeof entry);
                add_data_cell(cells, entry, r, c);
                continue;
            }
            /* a column with a unit of its own ("at (s)") keeps it beside the row's unit */
            bool by_row = unit_col != (size_t)-1 && col_kind[c] < 0;
            int kind = by_row ? rk : col_kind[c];
            fr_display_scale sc = by_row ? rs : col_scale[c];
            char num[64];
            const fr_display_unit *du =
                kind >= 0 ? fr_display_unit_of(fr_vehicle_unit_system(v), kind, sc) : NULL;
            double shown = du ? fr_display_from_si(du, cv.value) : cv.value;
            if (kind < 0 && fabs(shown) < 1e-12)
                shown = 0; /* a share of 5e-33 is rounding noise: none */
            fr_fmt_sig(shown, 4, num, sizeof num);
            add_data_cell(cells, num, r, c);
        }
        fr_mval_set(row, "cells", cells);
        fr_mval_append(rows, row);
    }
    fr_mval_set_bool(tab, "dense", nr > 12);
    size_t shown_cols = 0;
    for (size_t c = 0; c < nc; c++)
        shown_cols += !skip[c];
    fr_mval_set_bool(tab, "wide", shown_cols > 6); /* smaller text on a slide */
    fr_mval_set(tab, "rows", rows);
    fr_mval_set_string(tab, "data_table", fr_dataset_table_name(ds, t));
    fr_mval_set_bool(tab, "unit_col", unit_col != (size_t)-1);
    return tab;
}

fr_mval *rp_scalar_table(const fr_vehicle *v, const fr_dataset *ds)
{
    fr_mval *tab = fr_mval_object();
    fr_mval *cols = fr_mval_list();
    add_cell(cols, "Quantity", false);
    add_cell(cols, "Value", true);
    fr_mval_set(tab, "columns", cols);
    fr_mval *rows = fr_mval_list();
    for (size_t i = 0, n = fr_dataset_scalar_count(ds); i < n; i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        char value[96];
        rp_fmt_scalar(v, s.value, s.q, value, sizeof value);
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        add_cell(cells, s.description[0] ? s.description : s.key, false);
        add_cell(cells, value, true);
        fr_mval_set(row, "cells", cells);
        fr_mval_append(rows, row);
    }
    for (size_t i = 0, n = fr_dataset_note_count(ds); i < n; i++) {
        const char *key, *text;
        fr_dataset_note_at(ds, i, &key, &text);
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        add_cell(cells, key, false);
        add_cell(cells, text, false);
        fr_mval_set(row, "cells", cells);
        fr_mval_append(rows, row);
    }
    fr_mval_set(tab, "rows", rows);
    return tab;
}

bool rp_note_is_bullet(const fr_dataset *ds, size_t i, bool review)
{
    const char *text;
    fr_dataset_note_at(ds, i, NULL, &text);
    const fr_note_role role = fr_dataset_note_role(ds, i);
    if (role == FR_NOTE_ERRATUM && review)
        return false; /* the course's errors: the course profile's business */
    if (role == FR_NOTE_EXPORT)
        return false; /* the data's SI units, say; the document names the units it shows */
    if (role == FR_NOTE_METHOD)
        return false; /* how it was computed: the table of values says it, not the bullets */
    return strlen(text) >= 24 && strchr(text, ' '); /* a bare value ("pitch", "pass") is not a
                                                      * finding */
}
