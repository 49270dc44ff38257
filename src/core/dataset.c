/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The data export of a figure or table (flatride/dataset.h): storage and accessors. The JSON
 * and CSV writers are in dataset_write.c. */
#include "dataset_private.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/grow.h"
#include "flatride/numfmt.h"

/* Grow an array of `elem` bytes to hold one more than *count; false when out of memory. */
static bool grow(void **items, size_t *cap, size_t count, size_t elem)
{
    return fr_grow(items, cap, count + 1, elem, 8) == FR_OK;
}

static fr_status fail(fr_dataset *ds, fr_status st, const char *fmt, ...) FR_PRINTF(3, 4);
static fr_status fail(fr_dataset *ds, fr_status st, const char *fmt, ...)
{
    char msg[FR_ERROR_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (ds)
        fr_error_set(&ds->error, st, "data '%s': %s", ds->figure, msg);
    return st;
}

fr_dataset *fr_dataset_create(const char *figure_name, const char *vehicle_name)
{
    fr_dataset *ds = calloc(1, sizeof *ds);
    if (!ds)
        return NULL;
    ds->figure = fr_str_dup(figure_name);
    ds->vehicle = fr_str_dup(vehicle_name);
    if (!ds->figure || !ds->vehicle) {
        fr_dataset_destroy(ds);
        return NULL;
    }
    fr_error_clear(&ds->error);
    return ds;
}

static void free_table(fr_ds_table *t)
{
    free(t->name);
    free(t->title);
    for (size_t c = 0; c < t->n_columns; c++) {
        if (t->headers)
            free(t->headers[c]);
        if (t->units)
            free(t->units[c]);
    }
    free(t->headers);
    free(t->units);
    free(t->quantities);
    free(t->heading);
    free(t->roles);
    free(t->row_q);
    free(t->rotation);
    for (size_t i = 0; i < t->n_cells; i++)
        free(t->cells[i].text);
    free(t->cells);
}

void fr_dataset_destroy(fr_dataset *ds)
{
    if (!ds)
        return;
    for (size_t i = 0; i < ds->n_scalars; i++) {
        free(ds->scalars[i].key);
        free(ds->scalars[i].description);
        free(ds->scalars[i].member);
    }
    free(ds->scalars);
    for (size_t i = 0; i < ds->n_notes; i++) {
        free(ds->notes[i].key);
        free(ds->notes[i].text);
    }
    free(ds->notes);
    for (size_t i = 0; i < ds->n_series; i++) {
        fr_ds_series *s = &ds->series[i];
        free(s->label);
        free(s->x);
        free(s->y);
    }
    free(ds->series);
    for (size_t i = 0; i < ds->n_tables; i++)
        free_table(&ds->tables[i]);
    free(ds->tables);
    free(ds->figure);
    free(ds->vehicle);
    free(ds);
}

const char *fr_dataset_figure(const fr_dataset *ds)
{
    return ds->figure;
}

const char *fr_dataset_vehicle(const fr_dataset *ds)
{
    return ds->vehicle;
}

const fr_error *fr_dataset_error(const fr_dataset *ds)
{
    return &ds->error;
}

/* snake_case: a letter, then [a-z0-9_]. */
static bool valid_key(const char *key)
{
    if (!key || !(key[0] >= 'a' && key[0] <= 'z'))
        return false;
    for (const char *p = key; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_'))
            return false;
    return strlen(key) <= 128;
}

static bool key_used(const fr_dataset *ds, const char *key)
{
    for (size_t i = 0; i < ds->n_scalars; i++)
        if (strcmp(ds->scalars[i].key, key) == 0)
            return true;
    for (size_t i = 0; i < ds->n_notes; i++)
        if (strcmp(ds->notes[i].key, key) == 0)
            return true;
    return false;
}

static fr_status check_key(fr_dataset *ds, const char *key)
{
    if (!valid_key(key))
        return fail(ds, FR_ERR_USAGE, "key '%s' is not snake_case", key ? key : "(null)");
    if (key_used(ds, key))
        return fail(ds, FR_ERR_USAGE, "key '%s' added twice", key);
    return FR_OK;
}

static fr_status add_scalar(fr_dataset *ds, const fr_quantity *q, const char *key, int index,
                            const char *member, double value, const char *description)
{
    if (!ds)
        return FR_ERR_USAGE;
    if (!q)
        return fail(ds, FR_ERR_USAGE, "scalar '%s' has no quantity", key ? key : "(null)");
    fr_status st = check_key(ds, key);
    if (st != FR_OK)
        return st;
    if (!grow((void **)&ds->scalars, &ds->cap_scalars, ds->n_scalars, sizeof *ds->scalars))
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    fr_ds_scalar *s = &ds->scalars[ds->n_scalars];
    s->q = q;
    s->key = fr_str_dup(key);
    s->description = fr_str_dup(description);
    s->member = fr_str_dup(member);
    s->index = index;
    s->value = value;
    if (!s->key || !s->description || !s->member) {
        free(s->key);
        free(s->description);
        free(s->member);
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    }
    ds->n_scalars++;
    return FR_OK;
}

fr_status fr_dataset_add_scalar(fr_dataset *ds, const fr_quantity *q, double value,
                                const char *note)
{
    return add_scalar(ds, q, q ? q->id : NULL, 0, NULL, value, note);
}

fr_status fr_dataset_add_member(fr_dataset *ds, const fr_quantity *q, int index, double value,
                                const char *note)
{
    if (!q || index < 1)
        return fail(ds, FR_ERR_USAGE, "member %d of quantity '%s'", index, q ? q->id : "(null)");
    char key[160];
    fr_quantity_member_key(q, index, key, sizeof key);
    return add_scalar(ds, q, key, index, NULL, value, note);
}

fr_status fr_dataset_add_member_key(fr_dataset *ds, const fr_quantity *q, const char *key,
                                    const char *member, double value, const char *note)
{
    if (!q || !fr_quantity_key_fits(q, key))
        return fail(ds, FR_ERR_USAGE, "key '%s' is no member of quantity '%s'",
                    key ? key : "(null)", q ? q->id : "(null)");
    return add_scalar(ds, q, key, 0, member, value, note);
}

fr_status fr_dataset_add_scalar_id(fr_dataset *ds, const char *id, double value,
                                   const char *note)
{
    const fr_quantity *q = fr_quantity_find(id);
    if (!q)
        return fail(ds, FR_ERR_USAGE, "no quantity '%s' (flatride/quantity_list.h)",
                    id ? id : "(null)");
    return add_scalar(ds, q, id, 0, NULL, value, note);
}

fr_status fr_ds_fail(fr_dataset *ds, fr_status st, const char *message)
{
    return fail(ds, st, "%s", message);
}

fr_status fr_dataset_add_note(fr_dataset *ds, const char *key, const char *text)
{
    return fr_dataset_add_note_as(ds, FR_NOTE_PLAIN, key, text);
}

fr_status fr_dataset_add_note_as(fr_dataset *ds, fr_note_role role, const char *key,
                                 const char *text)
{
    if (!ds)
        return FR_ERR_USAGE;
    fr_status st = check_key(ds, key);
    if (st != FR_OK)
        return st;
    if (!grow((void **)&ds->notes, &ds->cap_notes, ds->n_notes, sizeof *ds->notes))
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    fr_ds_note *n = &ds->notes[ds->n_notes];
    n->key = fr_str_dup(key);
    n->text = fr_str_dup(text);
    n->role = role;
    n->verdict = FR_NOTE_NO_VERDICT;
    n->about = NULL;
    if (!n->key || !n->text) {
        free(n->key);
        free(n->text);
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    }
    ds->n_notes++;
    return FR_OK;
}

fr_status fr_dataset_add_verdict(fr_dataset *ds, const char *key, fr_note_verdict verdict,
                                 const fr_quantity *about, const char *text)
{
    if (ds && (verdict == FR_NOTE_NO_VERDICT || !about))
        return fail(ds, FR_ERR_USAGE, "verdict note '%s' without a verdict or a quantity",
                    key ? key : "(null)");
    fr_status st = fr_dataset_add_note_as(ds, FR_NOTE_PLAIN, key, text);
    if (st != FR_OK)
        return st;
    ds->notes[ds->n_notes - 1].verdict = verdict;
    ds->notes[ds->n_notes - 1].about = about;
    return FR_OK;
}

static double *dup_values(const double *v, size_t n)
{
    double *d = malloc((n ? n : 1) * sizeof *d);
    if (d && n)
        memcpy(d, v, n * sizeof *d);
    return d;
}

fr_status fr_dataset_add_series(fr_dataset *ds, const char *label, const fr_quantity *x,
                                const double *xv, const fr_quantity *y, const double *yv,
                                size_t n)
{
    if (!ds)
        return FR_ERR_USAGE;
    if (!x || !y)
        return fail(ds, FR_ERR_USAGE, "series '%s' has no quantity", label ? label : "");
    if (n > 0 && (!xv || !yv))
        return fail(ds, FR_ERR_USAGE, "series '%s' has no values", label ? label : "");
    if (!grow((void **)&ds->series, &ds->cap_series, ds->n_series, sizeof *ds->series))
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    fr_ds_series *s = &ds->series[ds->n_series];
    memset(s, 0, sizeof *s);
    s->xq = x;
    s->yq = y;
    s->label = fr_str_dup(label);
    s->x = dup_values(xv, n);
    s->y = dup_values(yv, n);
    s->n = n;
    if (!s->label || !s->x || !s->y) {
        free(s->label);
        free(s->x);
        free(s->y);
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    }
    ds->n_series++;
    return FR_OK;
}

fr_status fr_dataset_add_table(fr_dataset *ds, const char *name, const char *title,
                               size_t n_columns, const char *const *headers,
                               const char *const *units, size_t *table_index)
{
    if (!ds)
        return FR_ERR_USAGE;
    if (!valid_key(name))
        return fail(ds, FR_ERR_USAGE, "table name '%s' is not snake_case", name ? name : "");
    if (fr_dataset_table_find(ds, name) != (size_t)-1)
        return fail(ds, FR_ERR_USAGE, "table '%s' added twice", name);
    if (n_columns == 0 || !headers)
        return fail(ds, FR_ERR_USAGE, "table '%s' has no columns", name);
    if (!grow((void **)&ds->tables, &ds->cap_tables, ds->n_tables, sizeof *ds->tables))
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    fr_ds_table *t = &ds->tables[ds->n_tables];
    memset(t, 0, sizeof *t);
    t->name = fr_str_dup(name);
    t->title = fr_str_dup(title);
    t->headers = calloc(n_columns, sizeof *t->headers);
    t->units = calloc(n_columns, sizeof *t->units);
    t->quantities = calloc(n_columns, sizeof *t->quantities);
    t->roles = calloc(n_columns, sizeof *t->roles); /* all FR_COLUMN_VALUE */
    bool ok = t->name && t->title && t->headers && t->units && t->quantities && t->roles;
    if (ok) {
        t->n_columns = n_columns;
        for (size_t c = 0; c < n_columns; c++) {
            t->headers[c] = fr_str_dup(headers[c]);
            t->units[c] = fr_str_dup(units ? units[c] : "");
            ok = ok && t->headers[c] && t->units[c];
        }
    }
    if (!ok) {
        free_table(t);
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    }
    if (table_index)
        *table_index = ds->n_tables;
    ds->n_tables++;
    return FR_OK;
}

static fr_status add_cell(fr_dataset *ds, size_t ti, fr_cell_kind kind, double value,
                          const char *text)
{
    if (!ds)
        return FR_ERR_USAGE;
    if (ti >= ds->n_tables)
        return fail(ds, FR_ERR_USAGE, "no table %zu", ti);
    fr_ds_table *t = &ds->tables[ti];
    if (fr_ds_row_unit_clash(t, t->n_cells / t->n_columns, t->n_cells % t->n_columns, text))
        return fail(ds, FR_ERR_USAGE, "table '%s' row %zu: unit '%s' is not its quantity's",
                    t->name, t->n_cells / t->n_columns + 1, text);
    if (!grow((void **)&t->cells, &t->cap_cells, t->n_cells, sizeof *t->cells))
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    fr_ds_cell *c = &t->cells[t->n_cells];
    c->kind = kind;
    c->value = value;
    c->text = fr_str_dup(text);
    if (!c->text)
        return fail(ds, FR_ERR_NOMEM, "out of memory");
    t->n_cells++;
    return FR_OK;
}

/* The display text of a cell with no finite value: empty for NaN ("no value"), the sign of
 * infinity in words, never the C library's "nan"/"inf". Figures that know why a value is
 * missing put the reason in a text cell instead. */
static bool nonfinite_display(double value, char *buf, size_t size)
{
    if (isfinite(value))
        return false;
    snprintf(buf, size, "%s", isnan(value) ? "" : value > 0 ? "infinite" : "minus infinity");
    return true;
}

fr_status fr_dataset_table_number(fr_dataset *ds, size_t table_index, double value, int decimals)
{
    char buf[64];
    if (nonfinite_display(value, buf, sizeof buf))
        return add_cell(ds, table_index, FR_CELL_NUMBER, value, buf);
    fr_fmt_fixed(value, decimals < 0 ? 0 : decimals > 15 ? 15 : decimals, buf, sizeof buf);
    return add_cell(ds, table_index, FR_CELL_NUMBER, value, buf);
}

fr_status fr_dataset_table_number_sig(fr_dataset *ds, size_t table_index, double value, int sig)
{
    char buf[64];
    if (nonfinite_display(value, buf, sizeof buf))
        return add_cell(ds, table_index, FR_CELL_NUMBER, value, buf);
    fr_fmt_sig(value, sig < 1 ? 1 : sig > 17 ? 17 : sig, buf, sizeof buf);
    return add_cell(ds, table_index, FR_CELL_NUMBER, value, buf);
}

fr_status fr_dataset_table_text(fr_dataset *ds, size_t table_index, const char *text)
{
    return add_cell(ds, table_index, FR_CELL_TEXT, NAN, text);
}

void fr_dataset_set_scalars_only(fr_dataset *ds)
{
    ds->scalars_only = true;
}

bool fr_dataset_scalars_only(const fr_dataset *ds)
{
    return ds->scalars_only;
}

/* ---- accessors ---- */

size_t fr_dataset_scalar_count(const fr_dataset *ds)
{
    return ds->n_scalars;
}

fr_scalar_view fr_dataset_scalar_at(const fr_dataset *ds, size_t i)
{
    fr_scalar_view v = {NULL, "", "", "", "", 0, NAN};
    if (i < ds->n_scalars) {
        const fr_ds_scalar *s = &ds->scalars[i];
        v.q = s->q;
        v.key = s->key;
        v.unit = s->q->si_unit;
        v.description = s->description;
        v.member = s->member;
        v.index = s->index;
        v.value = s->value;
    }
    return v;
}

bool fr_dataset_scalar_find(const fr_dataset *ds, const fr_quantity *q, double *value)
{
    return q && fr_dataset_scalar_find_key(ds, q->id, value);
}

bool fr_dataset_member_find(const fr_dataset *ds, const fr_quantity *q, int index, double *value)
{
    for (size_t i = 0; q && i < ds->n_scalars; i++)
        if (ds->scalars[i].q == q && ds->scalars[i].index == index) {
            if (value)
                *value = ds->scalars[i].value;
            return true;
        }
    return false;
}

bool fr_dataset_scalar_find_key(const fr_dataset *ds, const char *key, double *value)
{
    for (size_t i = 0; i < ds->n_scalars; i++)
        if (strcmp(ds->scalars[i].key, key) == 0) {
            if (value)
                *value = ds->scalars[i].value;
            return true;
        }
    return false;
}

size_t fr_dataset_note_count(const fr_dataset *ds)
{
    return ds->n_notes;
}

void fr_dataset_note_at(const fr_dataset *ds, size_t i, const char **key, const char **text)
{
    bool ok = i < ds->n_notes;
    if (key)
        *key = ok ? ds->notes[i].key : "";
    if (text)
        *text = ok ? ds->notes[i].text : "";
}

fr_note_role fr_dataset_note_role(const fr_dataset *ds, size_t i)
{
    return i < ds->n_notes ? ds->notes[i].role : FR_NOTE_PLAIN;
}

fr_note_verdict fr_dataset_note_verdict(const fr_dataset *ds, size_t i, const fr_quantity **about)
{
    const bool ok = i < ds->n_notes;
    if (about)
        *about = ok ? ds->notes[i].about : NULL;
    return ok ? ds->notes[i].verdict : FR_NOTE_NO_VERDICT;
}

const char *fr_dataset_note_find(const fr_dataset *ds, const char *key)
{
    for (size_t i = 0; i < ds->n_notes; i++)
        if (strcmp(ds->notes[i].key, key) == 0)
            return ds->notes[i].text;
    return NULL;
}

size_t fr_dataset_series_count(const fr_dataset *ds)
{
    return ds->n_series;
}

fr_series_view fr_dataset_series_at(const fr_dataset *ds, size_t i)
{
    fr_series_view v = {NULL, NULL, "", "", "", "", "", NULL, NULL, 0};
    if (i < ds->n_series) {
        const fr_ds_series *s = &ds->series[i];
        v.xq = s->xq;
        v.yq = s->yq;
        v.label = s->label;
        v.x_name = s->xq->stem;
        v.x_unit = s->xq->si_unit;
        v.y_name = s->yq->stem;
        v.y_unit = s->yq->si_unit;
        v.x = s->x;
        v.y = s->y;
        v.n = s->n;
    }
    return v;
}

void fr_dataset_series_id(const fr_dataset *ds, size_t i, char *buf, size_t size)
{
    if (i >= ds->n_series) {
        snprintf(buf, size, "%s", "");
        return;
    }
    const fr_quantity *y = ds->series[i].yq;
    int number = 0, of = 0;
    for (size_t k = 0; k < ds->n_series; k++)
        if (ds->series[k].yq == y) {
            of++;
            if (k <= i)
                number++;
        }
    if (of > 1)
        fr_quantity_member_key(y, number, buf, size);
    else
        snprintf(buf, size, "%s", y->id);
}

bool fr_dataset_series_find(const fr_dataset *ds, const fr_quantity *y, int number,
                            fr_series_view *out)
{
    int seen = 0;
    for (size_t i = 0; i < ds->n_series; i++)
        if (ds->series[i].yq == y && ++seen == number) {
            *out = fr_dataset_series_at(ds, i);
            return true;
        }
    return false;
}

size_t fr_dataset_table_count(const fr_dataset *ds)
{
    return ds->n_tables;
}

size_t fr_dataset_table_find(const fr_dataset *ds, const char *name)
{
    for (size_t i = 0; i < ds->n_tables; i++)
        if (strcmp(ds->tables[i].name, name) == 0)
            return i;
    return (size_t)-1;
}

const char *fr_dataset_table_name(const fr_dataset *ds, size_t t)
{
    return t < ds->n_tables ? ds->tables[t].name : "";
}

const char *fr_dataset_table_title(const fr_dataset *ds, size_t t)
{
    return t < ds->n_tables ? ds->tables[t].title : "";
}

size_t fr_dataset_table_columns(const fr_dataset *ds, size_t t)
{
    return t < ds->n_tables ? ds->tables[t].n_columns : 0;
}

const char *fr_dataset_table_header(const fr_dataset *ds, size_t t, size_t col)
{
    if (t >= ds->n_tables || col >= ds->tables[t].n_columns)
        return "";
    return ds->tables[t].headers[col];
}

fr_status fr_dataset_table_set_quantities(fr_dataset *ds, size_t t,
                                          const fr_quantity *const *quantities)
{
    if (!ds || !quantities || t >= ds->n_tables)
        return FR_ERR_USAGE;
    fr_ds_table *tab = &ds->tables[t];
    /* check every column first, so that a refused call leaves the table as it was */
    for (size_t c = 0; c < tab->n_columns; c++) {
        const fr_quantity *q = quantities[c];
        if (q && strcmp(q->si_unit, tab->units[c][0] ? tab->units[c] : "1") != 0)
            return fail(ds, FR_ERR_USAGE, "table '%s' column '%s': unit '%s' is not %s's '%s'",
                        tab->name, tab->headers[c], tab->units[c], q->id, q->si_unit);
    }
    for (size_t c = 0; c < tab->n_columns; c++)
        tab->quantities[c] = quantities[c];
    return FR_OK;
}

const fr_quantity *fr_dataset_table_quantity(const fr_dataset *ds, size_t t, size_t col)
{
    if (t >= ds->n_tables || col >= ds->tables[t].n_columns)
        return NULL;
    return ds->tables[t].quantities[col];
}

const char *fr_dataset_table_unit(const fr_dataset *ds, size_t t, size_t col)
{
    if (t >= ds->n_tables || col >= ds->tables[t].n_columns)
        return "";
    return ds->tables[t].units[col];
}

size_t fr_dataset_table_rows(const fr_dataset *ds, size_t t)
{
    if (t >= ds->n_tables)
        return 0;
    const fr_ds_table *tb = &ds->tables[t];
    return (tb->n_cells + tb->n_columns - 1) / tb->n_columns;
}

fr_cell_view fr_dataset_table_cell(const fr_dataset *ds, size_t t, size_t row, size_t col)
{
    fr_cell_view v = {FR_CELL_EMPTY, NAN, ""};
    if (t >= ds->n_tables)
        return v;
    const fr_ds_table *tb = &ds->tables[t];
    if (col >= tb->n_columns)
        return v;
    size_t i = row * tb->n_columns + col;
    if (i >= tb->n_cells)
        return v;
    v.kind = tb->cells[i].kind;
    v.value = tb->cells[i].value;
    v.text = tb->cells[i].text;
    return v;
}
