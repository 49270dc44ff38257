/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweep internals shared by src/study/sweep*.c (not part of the public API). */
#ifndef FLATRIDE_SWEEP_PRIVATE_H
#define FLATRIDE_SWEEP_PRIVATE_H

#include "flatride/figures.h"
#include "flatride/sweep.h"
#include "flatride/vehicle.h"

typedef struct fr_sweep_axis {
    char key[96];               /* resolved "section.key" (the first of a bare key's targets) */
    char set_key[96];           /* the key as the user wrote it: what each point's --set names */
    char unit_text[32];         /* unit written in the spec, "" for a bare number */
    fr_unit_kind kind;
    const fr_unit *display_unit;
    size_t n;
    double *values;             /* in the spec's unit: the numbers each --set writes */
    double *si;                 /* the same in SI */
    bool has_vehicle_value;
    double vehicle_si;
} fr_sweep_axis;

typedef struct fr_sweep_metric {
    char name[96];
    const fr_figure_def *item;
    char unit[32];
    char description[256];
    double vehicle_value;
} fr_sweep_metric;

struct fr_sweep {
    fr_vehicle *base;
    fr_sweep_axis axes[FR_SWEEP_MAX_AXES];
    size_t n_axes;
    fr_sweep_metric metrics[FR_SWEEP_MAX_METRICS];
    size_t n_metrics;
    size_t n_points;            /* product of the axes' counts (0 before the first axis) */
    double *values;             /* n_points x n_metrics, NaN until computed or in a gap */
    char **notes;               /* n_points, NULL when not a gap */
};

/* Parse one axis spec into ax (values allocated); the key is resolved against v. */
fr_status fr_sweep_parse_axis(const fr_vehicle *v, const char *spec, fr_sweep_axis *ax,
                              fr_error *err);
void fr_sweep_axis_free(fr_sweep_axis *ax);

/* The kind whose SI unit string is `si_unit` ("Hz", "m", "N/m", "1" -> ratio); false when
 * the unit is none of them (the value is then shown in SI as it is). */
bool fr_sweep_kind_of_si_unit(const char *si_unit, fr_unit_kind *kind);

#endif
