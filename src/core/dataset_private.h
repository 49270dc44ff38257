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
    char *name, *title;
    size_t n_columns;
    char **headers, **units;
    const fr_quantity **quantities; /* per column; NULL: text, or rows carry their unit */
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

#endif
