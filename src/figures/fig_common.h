/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fig_common.h - what every catalogue entry does the same way: make the chart at the
 * requested size and hand it (or a table) back with the first error of chart or data. */
#ifndef FLATRIDE_FIG_COMMON_H
#define FLATRIDE_FIG_COMMON_H

#include <stdbool.h>

#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/road.h"
#include "flatride/vehicle.h"

/* A chart of the requested size and scale with this title (NULL and err set on failure). */
fr_chart *fr_fig_chart(const fr_figure_request *req, const char *title, fr_error *err);
/* The same with the title as fields (flatride/title.h): a title that names the vehicle gives
 * it as .vehicle, so that a comparison can name every vehicle in its place. */
fr_chart *fr_fig_chart_titled(const fr_figure_request *req, const fr_title *title,
                               fr_error *err);

/* Hand c to *chart_out when neither the chart nor the data met an error; otherwise destroy
 * c and return that error. */
fr_status fr_fig_finish(fr_chart *c, fr_dataset *data, fr_chart **chart_out, fr_error *err);

/* The first error the data met, for tables (no chart). */
fr_status fr_fig_finish_table(fr_dataset *data, fr_error *err);

/* The description of a scalar computed at entry k (0-based) of the study's speeds list, whose
 * key carries k + 1 ("iso_2_rms_m_per_s2"): what, and which speed that entry is ("ISO 8608
 * class C; speeds entry 2 = 17.88 m/s"), so that the id stays the same across designs and the
 * value is still named. */
const char *fr_fig_at_speed(const char *what, size_t k, double speed_m_per_s, char *buf,
                            size_t buf_size);

/* The study's road-class spectrum: class study.road_class in the form study.road_psd
 * (iso8608 | lmv_thesis) with waviness study.road_waviness; name gets "ISO 8608 class C" or
 * "ISO 8608 class C, LMV thesis form" (with "w = 2.5" when w is not 2). fig_road_preset.c */
fr_road_psd fr_fig_study_road(const fr_vehicle *v, char *name, size_t name_size);
/* The same as data: note road_psd, scalars road_waviness, road_ref_wavenumber_cycle_per_m and
 * road_gd_ref_m3. */
void fr_fig_study_road_data(const fr_road_psd *r, const char *name, fr_dataset *data);

#endif
