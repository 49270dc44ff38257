/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Compiled by the quantity_name_checked test: a finding, report row, metric, table column or
 * table row that names a quantity must name one in flatride/quantity_list.h, or the build
 * fails. -DFR_BAD_PATH=n names a quantity that does not exist on path n only (1: a finding's
 * value, 2: a table column, 3: a table row); without it every path names a real one and the
 * file must compile (the control). */
#include "flatride/dataset.h"

bool finding_value(const fr_dataset *ds, double *value);
bool finding_value(const fr_dataset *ds, double *value)
{
#if FR_BAD_PATH == 1
    return fr_dataset_scalar_find(ds, &FR_Q_pitch_frequency_hz, value); /* no such quantity */
#else
    return fr_dataset_scalar_find(ds, &FR_Q_pitch_freq_hz, value);
#endif
}

fr_status table_column(fr_dataset *ds, size_t t);
fr_status table_column(fr_dataset *ds, size_t t)
{
#if FR_BAD_PATH == 2
    const fr_quantity *cols[2] = {NULL, &FR_Q_pitch_frequency_hz}; /* no such quantity */
#else
    const fr_quantity *cols[2] = {NULL, &FR_Q_pitch_freq_hz};
#endif
    return fr_dataset_table_set_quantities(ds, t, cols);
}

fr_status table_row(fr_dataset *ds, size_t t);
fr_status table_row(fr_dataset *ds, size_t t)
{
#if FR_BAD_PATH == 3
    return fr_dataset_table_row_quantity(ds, t, &FR_Q_pitch_frequency_hz); /* no such quantity */
#else
    return fr_dataset_table_row_quantity(ds, t, &FR_Q_pitch_freq_hz);
#endif
}
