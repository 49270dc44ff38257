/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The quarter-car part of the catalogue (gains, road contact, road spectra, imbalance, road
 * profile; tables of frequencies, contact and ride comfort), and the helpers its files share.
 */
#ifndef FLATRIDE_FIG_QUARTER_H
#define FLATRIDE_FIG_QUARTER_H

#include <stddef.h>

#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/model_params.h"
#include "flatride/vehicle.h"

/* All quarter-car entries, in course order. */
const fr_figure_def *fr_figures_part_quarter(size_t *count);

/* ---- shared by src/figures/fig_quarter*.c ---- */

/* Display units of the vehicle's unit system (charts and tables; data stays SI). A value
 * shown = SI value / factor. */
typedef struct fq_unit {
    const char *name;  /* "lb", "kg" */
    double factor;     /* SI per display unit */
} fq_unit;

typedef struct fq_units {
    int imperial;
    fq_unit weight;     /* lb (force) | kg (as mass: W/g) */
    fq_unit length;     /* ft | m */
    fq_unit short_len;  /* in | mm */
    fq_unit stiffness;  /* lb/in | N/mm */
    fq_unit speed;      /* mph | km/h */
    fq_unit force;      /* lb | N */
    fq_unit accel;      /* in/s^2 | m/s^2 */
} fq_units;

fq_units fq_units_of(const fr_vehicle *v);
/* Weight shown: lb (imperial) or N (si) from a weight in N. */
double fq_show_weight(const fq_units *u, double weight_n);

/* The vehicle's quarter car, with a message naming the figure when it has none. */
fr_status fq_quarter(const fr_vehicle *v, fr_quarter_car *q, fr_error *err);
/* applies() for every entry that needs a quarter car. */
fr_status fq_applies_quarter(const fr_vehicle *v, fr_error *err);

/* applies() of the road-contact entries: Ws, Wus and k suffice (fig_quarter_contact.c). */
fr_status fq_applies_contact(const fr_vehicle *v, fr_error *err);

/* Charts and the hand-over of chart and data: fig_common.h. */

/* "%.*g" into buf through the locale-free formatter (3 significant digits by default). */
const char *fq_num(double v, int sig, char *buf, size_t size);

/* List key of the study, or the given defaults when the vehicle file did not set it.
 * Returns the count (<= cap). */
size_t fq_study_list(const fr_vehicle *v, const char *key, const double *defaults,
                     size_t n_defaults, double *out, size_t cap);

/* The frequency grid of gain plots: study.freq_min..freq_max (0.1-25 Hz), log spaced. */
enum { FQ_GAIN_POINTS = 1200 };
void fq_gain_grid(const fr_vehicle *v, double *f_hz, double *f_lo, double *f_hi);

/* The entries' build functions (fr_figure_def.build), by file. */
#define FQ_BUILD(name)                                                                      \
    fr_status name(const fr_figure_request *req, fr_chart **chart_out, fr_dataset *data,     \
                   fr_error *err)
/* fig_quarter_gain.c */
FQ_BUILD(fq_build_gain);
FQ_BUILD(fq_build_gain_unsprung);
FQ_BUILD(fq_build_gain_mass_ratio);
FQ_BUILD(fq_build_gain_spring_ratio);
FQ_BUILD(fq_build_gain_damping);
FQ_BUILD(fq_build_gain_tire_damping);
/* fig_quarter_contact.c */
FQ_BUILD(fq_build_contact_unsprung);
FQ_BUILD(fq_build_contact_spring);
FQ_BUILD(fq_build_contact_sprung);
FQ_BUILD(fq_build_contact_table);
/* fig_quarter_road.c */
FQ_BUILD(fq_build_road_psd);
FQ_BUILD(fq_build_accel_psd);
FQ_BUILD(fq_build_road_profile);
FQ_BUILD(fq_build_ride_comfort);
/* fig_quarter_misc.c */
FQ_BUILD(fq_build_imbalance);
FQ_BUILD(fq_build_frequencies);

#endif
