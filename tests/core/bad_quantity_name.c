/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Compiled by the quantity_name_checked test: a finding, report row or metric that names a
 * quantity must name one in flatride/quantity_list.h, or the build fails. With
 * -DFR_NAME_IS_KNOWN it names a real one and must compile (the control). */
#include "flatride/dataset.h"

bool finding_value(const fr_dataset *ds, double *value);
bool finding_value(const fr_dataset *ds, double *value)
{
#ifdef FR_NAME_IS_KNOWN
    return fr_dataset_scalar_find(ds, &FR_Q_pitch_freq_hz, value);
#else
    return fr_dataset_scalar_find(ds, &FR_Q_pitch_frequency_hz, value); /* no such quantity */
#endif
}
