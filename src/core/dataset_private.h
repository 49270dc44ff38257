/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Storage of fr_dataset, shared by dataset.c (building, accessors) and dataset_write.c. */
#ifndef FLATRIDE_DATASET_PRIVATE_H
#define FLATRIDE_DATASET_PRIVATE_H

#include "flatride/dataset.h"

typedef struct fr_ds_scalar {
    const fr_quantity *q;
    char *key, *description, *member;
    int index;
    double value;
} fr_ds_scalar;

typedef struct fr_ds_note {
    char *key, *text;
    fr_note_role role;
    fr_note_verdict verdict;
    const fr_quantity *about; /* what a verdict judges; NULL for other notes */
} fr_ds_note;

typedef struct fr_ds_series {
    const fr_quantity *xq, *yq;
    char *label;
    double *x, *y;
    size_t n;
} fr_ds_series;

typedef struct fr_ds_cell {
    fr_cell_kind kind;
    double value;
    char *text;
} fr_ds_cell;

typedef struct fr_ds_table {
    char *name, *title; /* title: as exported, with the SI-units statement when there is one */
    char *heading;      /* the title without it; NULL: the title */
    size_t n_columns;
    char **headers, **units;
    const fr_quantity **quantities; /* per column; NULL: text, or rows carry their unit */
    fr_column_role *roles;          /* per column */
    const fr_quantity **row_q;      /* per row (fr_dataset_table_row_quantity); NULL: none */
    size_t cap_row_q;
    fr_table_matrix matrix;
    bool *rotation;                 /* matrix tables: per coordinate (n_columns - 1) */
    fr_ds_cell *cells; /* row-major */
    size_t n_cells, cap_cells;
} fr_ds_table;

struct fr_dataset {
    char *figure, *vehicle;
    fr_error error;
    fr_ds_scalar *scalars;
    size_t n_scalars, cap_scalars;
    fr_ds_note *notes;
    size_t n_notes, cap_notes;
    fr_ds_series *series;
    size_t n_series, cap_series;
    fr_ds_table *tables;
    size_t n_tables, cap_tables;
    bool scalars_only; /* fr_dataset_set_scalars_only */
};

/* fail() of dataset.c for the other files of the dataset: record message as ds's first
 * failure, return st. */
fr_status fr_ds_fail(fr_dataset *ds, fr_status st, const char *message);
/* Whether text, put in column col of row of t, is a unit cell that is not its row's
 * quantity's SI unit (dataset_table.c). */
bool fr_ds_row_unit_clash(const fr_ds_table *t, size_t row, size_t col, const char *text);

#endif
