/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/tidy.h - series in long ("tidy") form: one row per observation, the form pandas
 * (read_csv, then groupby or pivot), R (read.csv, ggplot2's aes(colour = series)) and gnuplot
 * (one block per series) read directly.
 *
 *   vehicle,series,x,y,x_name,x_unit,y_name,y_unit
 *   course,road gain,0.1,1.0002,frequency,Hz,gain,1
 *
 * Numbers are SI and read back exactly; a non-finite value is an empty cell.
 */
#ifndef FLATRIDE_TIDY_H
#define FLATRIDE_TIDY_H

#include <stddef.h>

#include "flatride/dataset.h"
#include "flatride/status.h"
#include "flatride/strbuf.h"

/* Every series of each ds[i], its rows named by vehicles[i] (NULL: the dataset's vehicle).
 * FR_ERR_USAGE when no dataset has a series (tables and scalars have their own CSV). */
fr_status fr_tidy_write_csv(const fr_dataset *const *ds, const char *const *vehicles, size_t n,
                            fr_strbuf *out, fr_error *err);

#endif
