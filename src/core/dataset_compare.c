/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The data of one item for several vehicles: JSON with an object per vehicle, CSV with a
 * column per vehicle. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/dataset.h"
#include "flatride/numfmt.h"

static void csv_number(fr_strbuf *sb, double v)
{
    char buf[64];
    fr_fmt_roundtrip(v, buf, sizeof buf);
    fr_strbuf_append(sb, buf);
}

static fr_status check_all(const fr_dataset *const *ds, size_t n, fr_error *err)
{
    for (size_t i = 0; i < n; i++)
        if (fr_dataset_error(ds[i])->status != FR_OK)
            return fr_error_set(err, FR_ERR_INPUT, "%s", fr_dataset_error(ds[i])->message);
    return FR_OK;
}

fr_status fr_dataset_write_json_many(const fr_dataset *const *ds, const char *const *names,
                                     size_t n, fr_strbuf *out, fr_error *err)
{
    if (check_all(ds, n, err) != FR_OK)
        return err->status;
    fr_strbuf_append(out, "{\"figure\": ");
    fr_strbuf_append_json_string(out, n ? fr_dataset_figure(ds[0]) : "");
    fr_strbuf_append(out, ", \"names\": [");
    for (size_t i = 0; i < n; i++) {
        if (i)
            fr_strbuf_append(out, ", ");
        fr_strbuf_append_json_string(out, names[i]);
    }
    fr_strbuf_append(out, "],\n\"vehicles\": [\n");
    for (size_t i = 0; i < n; i++) {
        fr_strbuf one = {0};
        if (fr_dataset_write_json(ds[i], &one, err) != FR_OK) {
            fr_strbuf_free(&one);
            return err->status;
        }
        size_t len = one.len;
        while (len && one.data[len - 1] == '\n')
            len--;
        fr_strbuf_append_n(out, one.data, len);
        fr_strbuf_append(out, i + 1 < n ? ",\n" : "\n");
        fr_strbuf_free(&one);
    }
    fr_strbuf_append(out, "]}\n");
    return out->failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory") : FR_OK;
}

/* Every series of every vehicle on one x grid (same quantity and values). */
static bool shared_x(const fr_dataset *const *ds, size_t n)
{
    if (fr_dataset_series_count(ds[0]) == 0)
        return false;
    fr_series_view a = fr_dataset_series_at(ds[0], 0);
    for (size_t i = 0; i < n; i++)
        for (size_t s = 0; s < fr_dataset_series_count(ds[i]); s++) {
            fr_series_view b = fr_dataset_series_at(ds[i], s);
            if (b.n != a.n || a.xq != b.xq)
                return false;
            for (size_t k = 0; k < a.n; k++)
                if (!(a.x[k] == b.x[k]) && !(isnan(a.x[k]) && isnan(b.x[k])))
                    return false;
        }
    return true;
}

static void csv_series_wide(const fr_dataset *const *ds, const char *const *names, size_t n,
                            fr_strbuf *out)
{
    fr_series_view a = fr_dataset_series_at(ds[0], 0);
    fr_csv_field(out, a.xq->id);
    for (size_t i = 0; i < n; i++)
        for (size_t s = 0; s < fr_dataset_series_count(ds[i]); s++) {
            char id[160], name[512];
            fr_dataset_series_id(ds[i], s, id, sizeof id);
            snprintf(name, sizeof name, "%s: %s", names[i], id);
            fr_strbuf_append_char(out, ',');
            fr_csv_field(out, name);
        }
    fr_strbuf_append_char(out, '\n');
    for (size_t k = 0; k < a.n; k++) {
        csv_number(out, a.x[k]);
        for (size_t i = 0; i < n; i++)
            for (size_t s = 0; s < fr_dataset_series_count(ds[i]); s++) {
                fr_strbuf_append_char(out, ',');
                csv_number(out, fr_dataset_series_at(ds[i], s).y[k]);
            }
        fr_strbuf_append_char(out, '\n');
    }
}

static void csv_series_long(const fr_dataset *const *ds, const char *const *names, size_t n,
                            fr_strbuf *out)
{
    fr_strbuf_append(out, "vehicle,series,x_name,x_unit,x,y_name,y_unit,y\n");
    for (size_t i = 0; i < n; i++)
        for (size_t s = 0; s < fr_dataset_series_count(ds[i]); s++) {
            fr_series_view v = fr_dataset_series_at(ds[i], s);
            char id[160];
            fr_dataset_series_id(ds[i], s, id, sizeof id);
            for (size_t k = 0; k < v.n; k++) {
                const char *cells[] = {names[i], id, v.xq->id, v.x_unit};
                for (size_t c = 0; c < 4; c++) {
                    fr_csv_field(out, cells[c]);
                    fr_strbuf_append_char(out, ',');
                }
                csv_number(out, v.x[k]);
                fr_strbuf_append_char(out, ',');
                fr_csv_field(out, v.yq->id);
                fr_strbuf_append_char(out, ',');
                fr_csv_field(out, v.y_unit);
                fr_strbuf_append_char(out, ',');
                csv_number(out, v.y[k]);
                fr_strbuf_append_char(out, '\n');
            }
        }
}

/* The scalars of all vehicles, one row per key in first-seen order, a column per vehicle
 * (empty where a vehicle lacks the key). */
static void csv_scalars(const fr_dataset *const *ds, const char *const *names, size_t n,
                        fr_strbuf *out)
{
    fr_strbuf_append(out, "key,unit");
    for (size_t i = 0; i < n; i++) {
        fr_strbuf_append_char(out, ',');
        fr_csv_field(out, names[i]);
    }
    fr_strbuf_append(out, ",description\n");
    for (size_t i = 0; i < n; i++)
        for (size_t k = 0; k < fr_dataset_scalar_count(ds[i]); k++) {
            fr_scalar_view sv = fr_dataset_scalar_at(ds[i], k);
            bool earlier = false;
            for (size_t j = 0; j < i && !earlier; j++)
                earlier = fr_dataset_scalar_find_key(ds[j], sv.key, NULL);
            if (earlier)
                continue;
            fr_csv_field(out, sv.key);
            fr_strbuf_append_char(out, ',');
            fr_csv_field(out, sv.unit);
            for (size_t j = 0; j < n; j++) {
                double v;
                fr_strbuf_append_char(out, ',');
                if (fr_dataset_scalar_find_key(ds[j], sv.key, &v))
                    csv_number(out, v);
            }
            fr_strbuf_append_char(out, ',');
            fr_csv_field(out, sv.description);
            fr_strbuf_append_char(out, '\n');
        }
}

/* Each table once, its rows for every vehicle with the vehicle in a first column. */
static void csv_tables(const fr_dataset *const *ds, const char *const *names, size_t n,
                       fr_strbuf *out)
{
    for (size_t t = 0; t < fr_dataset_table_count(ds[0]); t++) {
        const char *tname = fr_dataset_table_name(ds[0], t);
        size_t cols = fr_dataset_table_columns(ds[0], t);
        fr_strbuf_append(out, "\nvehicle");
        for (size_t c = 0; c < cols; c++) {
            fr_strbuf_append_char(out, ',');
            fr_csv_header(out, fr_dataset_table_header(ds[0], t, c),
                       fr_dataset_table_unit(ds[0], t, c));
        }
        fr_strbuf_append_char(out, '\n');
        for (size_t i = 0; i < n; i++) {
            size_t ti = fr_dataset_table_find(ds[i], tname);
            if (ti == (size_t)-1 || fr_dataset_table_columns(ds[i], ti) != cols)
                continue;
            for (size_t r = 0; r < fr_dataset_table_rows(ds[i], ti); r++) {
                fr_csv_field(out, names[i]);
                for (size_t c = 0; c < cols; c++) {
                    fr_cell_view cell = fr_dataset_table_cell(ds[i], ti, r, c);
                    fr_strbuf_append_char(out, ',');
                    if (cell.kind == FR_CELL_NUMBER)
                        csv_number(out, cell.value);
                    else
                        fr_csv_field(out, cell.text);
                }
                fr_strbuf_append_char(out, '\n');
            }
        }
    }
}

fr_status fr_dataset_write_csv_many(const fr_dataset *const *ds, const char *const *names,
                                    size_t n, fr_strbuf *out, fr_error *err)
{
    if (n == 0)
        return fr_error_set(err, FR_ERR_USAGE, "no datasets");
    if (check_all(ds, n, err) != FR_OK)
        return err->status;
    bool series = false;
    for (size_t i = 0; i < n; i++)
        series = series || fr_dataset_series_count(ds[i]) > 0;
    if (series) {
        if (shared_x(ds, n))
            csv_series_wide(ds, names, n, out);
        else
            csv_series_long(ds, names, n, out);
    } else {
        csv_scalars(ds, names, n, out);
        csv_tables(ds, names, n, out);
    }
    return out->failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory") : FR_OK;
}
