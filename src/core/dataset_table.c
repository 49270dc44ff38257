/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a dataset table's columns and rows are beyond their numbers (flatride/dataset.h): column
 * roles, row quantities, the SI-units statement of the title and the matrix form. The report
 * reads these; the exports write the headers, units and title as they always did. */
#include "dataset_private.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/grow.h"

static fr_status failf(fr_dataset *ds, const char *table, const char *what)
{
    char msg[256];
    snprintf(msg, sizeof msg, "table '%s': %s", table, what);
    return fr_ds_fail(ds, FR_ERR_USAGE, msg);
}

/* "" is a pure number's unit as "1" is. */
static bool unit_is(const char *text, const fr_quantity *q)
{
    return strcmp(text && text[0] ? text : "1", q->si_unit) == 0;
}

static const fr_quantity *row_q(const fr_ds_table *t, size_t row)
{
    return row < t->cap_row_q ? t->row_q[row] : NULL;
}

bool fr_ds_row_unit_clash(const fr_ds_table *t, size_t row, size_t col, const char *text)
{
    if (t->roles[col] != FR_COLUMN_ROW_UNIT)
        return false;
    const fr_quantity *q = row_q(t, row);
    if (!q) /* a unit with nothing to say what it is would be read back from its text */
        return text && text[0] && strcmp(text, "1") != 0;
    return !unit_is(text, q);
}

fr_status fr_dataset_table_set_role(fr_dataset *ds, size_t t, size_t col, fr_column_role role)
{
    if (!ds || t >= ds->n_tables)
        return FR_ERR_USAGE;
    fr_ds_table *tab = &ds->tables[t];
    if (col >= tab->n_columns)
        return failf(ds, tab->name, "no such column");
    if (role == FR_COLUMN_ROW_UNIT && fr_dataset_table_role_column(ds, t, role) != (size_t)-1)
        return failf(ds, tab->name, "two unit columns");
    tab->roles[col] = role;
    return FR_OK;
}

fr_status fr_dataset_table_row_quantity(fr_dataset *ds, size_t t, const fr_quantity *q)
{
    if (!ds || t >= ds->n_tables || !q)
        return FR_ERR_USAGE;
    fr_ds_table *tab = &ds->tables[t];
    size_t row = tab->n_cells / tab->n_columns;
    size_t unit_col = fr_dataset_table_role_column(ds, t, FR_COLUMN_ROW_UNIT);
    if (unit_col != (size_t)-1 && unit_col < tab->n_cells % tab->n_columns &&
        !unit_is(tab->cells[row * tab->n_columns + unit_col].text, q))
        return failf(ds, tab->name, "a row's unit is not its quantity's");
    if (row >= tab->cap_row_q) {
        size_t old = tab->cap_row_q;
        if (fr_grow((void **)&tab->row_q, &tab->cap_row_q, row + 1, sizeof *tab->row_q, 16) !=
            FR_OK)
            return fr_ds_fail(ds, FR_ERR_NOMEM, "out of memory");
        for (size_t i = old; i < tab->cap_row_q; i++)
            tab->row_q[i] = NULL;
    }
    tab->row_q[row] = q;
    return FR_OK;
}

fr_status fr_dataset_table_set_si_units(fr_dataset *ds, size_t t, const char *units)
{
    if (!ds || t >= ds->n_tables || !units)
        return FR_ERR_USAGE;
    fr_ds_table *tab = &ds->tables[t];
    if (tab->heading)
        return failf(ds, tab->name, "SI units stated twice");
    size_t n = strlen(tab->title) + strlen(units) + sizeof ", SI: ";
    char *title = malloc(n);
    if (!title)
        return fr_ds_fail(ds, FR_ERR_NOMEM, "out of memory");
    snprintf(title, n, "%s, SI: %s", tab->title, units);
    tab->heading = tab->title;
    tab->title = title;
    return FR_OK;
}

fr_status fr_dataset_table_set_matrix(fr_dataset *ds, size_t t, fr_table_matrix matrix,
                                      const bool *rotation)
{
    if (!ds || t >= ds->n_tables || !rotation)
        return FR_ERR_USAGE;
    fr_ds_table *tab = &ds->tables[t];
    if (tab->n_columns < 2)
        return failf(ds, tab->name, "a matrix needs a coordinate column");
    bool *r = malloc((tab->n_columns - 1) * sizeof *r);
    if (!r)
        return fr_ds_fail(ds, FR_ERR_NOMEM, "out of memory");
    memcpy(r, rotation, (tab->n_columns - 1) * sizeof *r);
    free(tab->rotation);
    tab->rotation = r;
    tab->matrix = matrix;
    return FR_OK;
}

fr_status fr_dataset_add_table_of(fr_dataset *ds, const char *name, const char *title,
                                  size_t n_columns, const char *const *headers,
                                  const fr_quantity *const *quantities, size_t *table_index)
{
    if (!quantities)
        return fr_dataset_add_table(ds, name, title, n_columns, headers, NULL, table_index);
    const char *units[64];
    if (n_columns > sizeof units / sizeof units[0])
        return fr_ds_fail(ds, FR_ERR_USAGE, "a table of more than 64 columns");
    for (size_t c = 0; c < n_columns; c++)
        units[c] = quantities[c] ? quantities[c]->si_unit : "";
    size_t t = 0;
    fr_status st = fr_dataset_add_table(ds, name, title, n_columns, headers, units, &t);
    if (st == FR_OK)
        st = fr_dataset_table_set_quantities(ds, t, quantities);
    if (st == FR_OK && table_index)
        *table_index = t;
    return st;
}

/* ---- accessors ---- */

fr_column_role fr_dataset_table_role(const fr_dataset *ds, size_t t, size_t col)
{
    if (t >= ds->n_tables || col >= ds->tables[t].n_columns)
        return FR_COLUMN_VALUE;
    return ds->tables[t].roles[col];
}

size_t fr_dataset_table_role_column(const fr_dataset *ds, size_t t, fr_column_role role)
{
    for (size_t c = 0; t < ds->n_tables && c < ds->tables[t].n_columns; c++)
        if (ds->tables[t].roles[c] == role)
            return c;
    return (size_t)-1;
}

const fr_quantity *fr_dataset_table_row_q(const fr_dataset *ds, size_t t, size_t row)
{
    return t < ds->n_tables ? row_q(&ds->tables[t], row) : NULL;
}

const char *fr_dataset_table_heading(const fr_dataset *ds, size_t t)
{
    if (t >= ds->n_tables)
        return "";
    return ds->tables[t].heading ? ds->tables[t].heading : ds->tables[t].title;
}

fr_table_matrix fr_dataset_table_matrix(const fr_dataset *ds, size_t t)
{
    return t < ds->n_tables ? ds->tables[t].matrix : FR_TABLE_NO_MATRIX;
}

bool fr_dataset_table_rotation(const fr_dataset *ds, size_t t, size_t i)
{
    if (t >= ds->n_tables || !ds->tables[t].rotation || i + 1 >= ds->tables[t].n_columns)
        return false;
    return ds->tables[t].rotation[i];
}
