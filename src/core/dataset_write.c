/* SPDX-License-Identifier: GPL-3.0-or-later */
/* JSON and CSV writers of fr_dataset (formats documented in flatride/dataset.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dataset_private.h"
#include "flatride/numfmt.h"

/* Exact number, or null for NaN/inf (JSON has no literal for them). */
static void json_number(fr_strbuf *sb, double v)
{
    if (!isfinite(v)) {
        fr_strbuf_append(sb, "null");
        return;
    }
    char buf[64];
    fr_fmt_roundtrip(v, buf, sizeof buf);
    fr_strbuf_append(sb, buf);
}

static void json_values(fr_strbuf *sb, const double *v, size_t n)
{
    fr_strbuf_append_char(sb, '[');
    for (size_t i = 0; i < n; i++) {
        if (i)
            fr_strbuf_append(sb, ", ");
        json_number(sb, v[i]);
    }
    fr_strbuf_append_char(sb, ']');
}

/* An axis: its quantity's id, SI unit and human name, then the values. */
static void json_axis(fr_strbuf *sb, const fr_quantity *q, const double *v, size_t n)
{
    fr_strbuf_append(sb, "{\"id\": ");
    fr_strbuf_append_json_string(sb, q->id);
    fr_strbuf_append(sb, ", \"unit\": ");
    fr_strbuf_append_json_string(sb, q->si_unit);
    fr_strbuf_append(sb, ", \"label\": ");
    fr_strbuf_append_json_string(sb, q->name ? q->name : q->short_name);
    fr_strbuf_append(sb, ", \"values\": ");
    json_values(sb, v, n);
    fr_strbuf_append_char(sb, '}');
}

static void json_table(fr_strbuf *sb, const fr_dataset *ds, size_t t)
{
    const fr_ds_table *tb = &ds->tables[t];
    fr_strbuf_append(sb, "{\"name\": ");
    fr_strbuf_append_json_string(sb, tb->name);
    fr_strbuf_append(sb, ", \"title\": ");
    fr_strbuf_append_json_string(sb, tb->title);
    fr_strbuf_append(sb, ",\n     \"columns\": [");
    for (size_t c = 0; c < tb->n_columns; c++) {
        fr_strbuf_append(sb, c ? ", {\"name\": " : "{\"name\": ");
        fr_strbuf_append_json_string(sb, tb->headers[c]);
        fr_strbuf_append(sb, ", \"unit\": ");
        fr_strbuf_append_json_string(sb, tb->units[c]);
        fr_strbuf_append_char(sb, '}');
    }
    size_t rows = fr_dataset_table_rows(ds, t);
    for (int pass = 0; pass < 2; pass++) {
        fr_strbuf_append(sb, pass == 0 ? "],\n     \"rows\": [" : "],\n     \"display\": [");
        for (size_t r = 0; r < rows; r++) {
            fr_strbuf_append(sb, r ? ",\n       [" : "\n       [");
            for (size_t c = 0; c < tb->n_columns; c++) {
                if (c)
                    fr_strbuf_append(sb, ", ");
                fr_cell_view cell = fr_dataset_table_cell(ds, t, r, c);
                if (pass == 1)
                    fr_strbuf_append_json_string(sb, cell.text);
                else if (cell.kind == FR_CELL_NUMBER)
                    json_number(sb, cell.value);
                else if (cell.kind == FR_CELL_TEXT)
                    fr_strbuf_append_json_string(sb, cell.text);
                else
                    fr_strbuf_append(sb, "null");
            }
            fr_strbuf_append_char(sb, ']');
        }
    }
    fr_strbuf_append(sb, "]}");
}

static fr_status check_ok(const fr_dataset *ds, fr_strbuf *out, fr_error *err)
{
    if (ds->error.status != FR_OK)
        return fr_error_set(err, ds->error.status, "%s", ds->error.message);
    if (out->failed)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory writing data '%s'", ds->figure);
    return FR_OK;
}

static fr_status finish(const fr_dataset *ds, fr_strbuf *out, fr_error *err)
{
    if (out->failed)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory writing data '%s'", ds->figure);
    return FR_OK;
}

fr_status fr_dataset_write_json(const fr_dataset *ds, fr_strbuf *out, fr_error *err)
{
    fr_status st = check_ok(ds, out, err);
    if (st != FR_OK)
        return st;
    fr_strbuf_append(out, "{\n  \"figure\": ");
    fr_strbuf_append_json_string(out, ds->figure);
    fr_strbuf_append(out, ",\n  \"vehicle\": ");
    fr_strbuf_append_json_string(out, ds->vehicle);
    fr_strbuf_append(out, ",\n  \"scalars\": {");
    for (size_t i = 0; i < ds->n_scalars; i++) {
        fr_strbuf_append(out, i ? ",\n    " : "\n    ");
        fr_strbuf_append_json_string(out, ds->scalars[i].key);
        fr_strbuf_append(out, ": ");
        json_number(out, ds->scalars[i].value);
    }
    fr_strbuf_append(out, ds->n_scalars ? "\n  },\n  \"scalar_info\": {" : "},\n  \"scalar_info\": {");
    for (size_t i = 0; i < ds->n_scalars; i++) {
        fr_strbuf_append(out, i ? ",\n    " : "\n    ");
        fr_strbuf_append_json_string(out, ds->scalars[i].key);
        fr_strbuf_append(out, ": {\"unit\": ");
        fr_strbuf_append_json_string(out, ds->scalars[i].q->si_unit);
        fr_strbuf_append(out, ", \"description\": ");
        fr_strbuf_append_json_string(out, ds->scalars[i].description);
        fr_strbuf_append_char(out, '}');
    }
    fr_strbuf_append(out, ds->n_scalars ? "\n  },\n  \"notes\": {" : "},\n  \"notes\": {");
    for (size_t i = 0; i < ds->n_notes; i++) {
        fr_strbuf_append(out, i ? ",\n    " : "\n    ");
        fr_strbuf_append_json_string(out, ds->notes[i].key);
        fr_strbuf_append(out, ": ");
        fr_strbuf_append_json_string(out, ds->notes[i].text);
    }
    fr_strbuf_append(out, ds->n_notes ? "\n  },\n  \"series\": [" : "},\n  \"series\": [");
    for (size_t i = 0; i < ds->n_series; i++) {
        const fr_ds_series *s = &ds->series[i];
        char id[160];
        fr_dataset_series_id(ds, i, id, sizeof id);
        fr_strbuf_append(out, i ? ",\n    {\"id\": " : "\n    {\"id\": ");
        fr_strbuf_append_json_string(out, id);
        fr_strbuf_append(out, ", \"label\": ");
        fr_strbuf_append_json_string(out, s->label);
        fr_strbuf_append(out, ",\n     \"x\": ");
        json_axis(out, s->xq, s->x, s->n);
        fr_strbuf_append(out, ",\n     \"y\": ");
        json_axis(out, s->yq, s->y, s->n);
        fr_strbuf_append_char(out, '}');
    }
    fr_strbuf_append(out, ds->n_series ? "\n  ],\n  \"tables\": [" : "],\n  \"tables\": [");
    for (size_t t = 0; t < ds->n_tables; t++) {
        fr_strbuf_append(out, t ? ",\n    " : "\n    ");
        json_table(out, ds, t);
    }
    fr_strbuf_append(out, ds->n_tables ? "\n  ]\n}\n" : "]\n}\n");
    return finish(ds, out, err);
}

/* ---- CSV ---- */

/* Exact number, or an empty cell for NaN/inf: spreadsheets read "nan"/"inf" as text or as
 * numbers depending on their locale, an empty cell as "no value" everywhere (the same rule
 * as JSON's null). */
static void csv_number(fr_strbuf *sb, double v)
{
    if (!isfinite(v))
        return;
    char buf[64];
    fr_fmt_roundtrip(v, buf, sizeof buf);
    fr_strbuf_append(sb, buf);
}

static bool same_x(const fr_ds_series *a, const fr_ds_series *b)
{
    if (a->n != b->n || a->xq != b->xq)
        return false;
    for (size_t i = 0; i < a->n; i++)
        if (!(a->x[i] == b->x[i]) && !(isnan(a->x[i]) && isnan(b->x[i])))
            return false;
    return true;
}

static void csv_series(const fr_dataset *ds, fr_strbuf *out)
{
    bool wide = true;
    for (size_t i = 1; i < ds->n_series; i++)
        wide = wide && same_x(&ds->series[0], &ds->series[i]);
    if (wide) {
        const fr_ds_series *s0 = &ds->series[0];
        fr_csv_field(out, s0->xq->id);
        for (size_t i = 0; i < ds->n_series; i++) {
            char id[160];
            fr_dataset_series_id(ds, i, id, sizeof id);
            fr_strbuf_append_char(out, ',');
            fr_csv_field(out, id);
        }
        fr_strbuf_append_char(out, '\n');
        for (size_t r = 0; r < s0->n; r++) {
            csv_number(out, s0->x[r]);
            for (size_t i = 0; i < ds->n_series; i++) {
                fr_strbuf_append_char(out, ',');
                csv_number(out, ds->series[i].y[r]);
            }
            fr_strbuf_append_char(out, '\n');
        }
        return;
    }
    fr_strbuf_append(out, "series,x_name,x_unit,x,y_name,y_unit,y\n");
    for (size_t i = 0; i < ds->n_series; i++) {
        const fr_ds_series *s = &ds->series[i];
        char id[160];
        fr_dataset_series_id(ds, i, id, sizeof id);
        for (size_t r = 0; r < s->n; r++) {
            fr_csv_field(out, id);
            fr_strbuf_append_char(out, ',');
            fr_csv_field(out, s->xq->id);
            fr_strbuf_append_char(out, ',');
            fr_csv_field(out, s->xq->si_unit);
            fr_strbuf_append_char(out, ',');
            csv_number(out, s->x[r]);
            fr_strbuf_append_char(out, ',');
            fr_csv_field(out, s->yq->id);
            fr_strbuf_append_char(out, ',');
            fr_csv_field(out, s->yq->si_unit);
            fr_strbuf_append_char(out, ',');
            csv_number(out, s->y[r]);
            fr_strbuf_append_char(out, '\n');
        }
    }
}

static void csv_table(const fr_dataset *ds, size_t t, fr_strbuf *out)
{
    const fr_ds_table *tb = &ds->tables[t];
    for (size_t c = 0; c < tb->n_columns; c++) {
        if (c)
            fr_strbuf_append_char(out, ',');
        fr_csv_header(out, tb->headers[c], tb->units[c]);
    }
    fr_strbuf_append_char(out, '\n');
    size_t rows = fr_dataset_table_rows(ds, t);
    for (size_t r = 0; r < rows; r++) {
        for (size_t c = 0; c < tb->n_columns; c++) {
            if (c)
                fr_strbuf_append_char(out, ',');
            fr_cell_view cell = fr_dataset_table_cell(ds, t, r, c);
            if (cell.kind == FR_CELL_NUMBER)
                csv_number(out, cell.value);
            else
                fr_csv_field(out, cell.text);
        }
        fr_strbuf_append_char(out, '\n');
    }
}

static void csv_scalars(const fr_dataset *ds, fr_strbuf *out)
{
    fr_strbuf_append(out, "key,value,unit,description\n");
    for (size_t i = 0; i < ds->n_scalars; i++) {
        fr_csv_field(out, ds->scalars[i].key);
        fr_strbuf_append_char(out, ',');
        csv_number(out, ds->scalars[i].value);
        fr_strbuf_append_char(out, ',');
        fr_csv_field(out, ds->scalars[i].q->si_unit);
        fr_strbuf_append_char(out, ',');
        fr_csv_field(out, ds->scalars[i].description);
        fr_strbuf_append_char(out, '\n');
    }
}

fr_status fr_dataset_write_csv(const fr_dataset *ds, fr_strbuf *out, fr_error *err)
{
    fr_status st = check_ok(ds, out, err);
    if (st != FR_OK)
        return st;
    if (ds->n_series > 0) {
        csv_series(ds, out);
    } else if (ds->n_tables > 0) {
        for (size_t t = 0; t < ds->n_tables; t++) {
            if (t)
                fr_strbuf_append_char(out, '\n');
            csv_table(ds, t, out);
        }
    } else {
        csv_scalars(ds, out);
    }
    return finish(ds, out, err);
}

fr_status fr_dataset_write_csv_table(const fr_dataset *ds, size_t t, fr_strbuf *out,
                                     fr_error *err)
{
    fr_status st = check_ok(ds, out, err);
    if (st != FR_OK)
        return st;
    if (t >= ds->n_tables)
        return fr_error_set(err, FR_ERR_NOT_FOUND, "data '%s' has no table %zu", ds->figure, t);
    csv_table(ds, t, out);
    return finish(ds, out, err);
}

fr_status fr_dataset_write_csv_scalars(const fr_dataset *ds, fr_strbuf *out, fr_error *err)
{
    fr_status st = check_ok(ds, out, err);
    if (st != FR_OK)
        return st;
    csv_scalars(ds, out);
    return finish(ds, out, err);
}
