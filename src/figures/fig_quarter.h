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
#include "flatride/numfmt.h" /* fr_fmt_sig for labels */
#include "flatride/quarter.h"
#include "flatride/road.h"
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

/* The units themselves are the display-units table's (flatride/display_units.h); the fields
 * name the kind and scale each takes from it. */
typedef struct fq_units {
    int imperial;
    fq_unit weight;     /* FR_DISPLAY_WEIGHT: a weight, shown as the mass it weighs */
    fq_unit mass;       /* FR_KIND_MASS */
    fq_unit length;     /* FR_KIND_LENGTH, body scale */
    fq_unit short_len;  /* FR_KIND_LENGTH, part scale */
    fq_unit stiffness;  /* FR_KIND_STIFFNESS */
    fq_unit speed;      /* FR_KIND_SPEED */
    fq_unit force;      /* FR_KIND_FORCE */
    fq_unit accel;      /* FR_KIND_ACCEL, part scale */
} fq_units;

fq_units fq_units_of(const fr_vehicle *v);
/* Weight shown (in u->weight, the mass it weighs) from a weight in N. */
double fq_show_weight(const fq_units *u, double weight_n);

/* The vehicle's quarter car, with a message naming the figure when it has none. */
fr_status fq_quarter(const fr_vehicle *v, fr_quarter_car *q, fr_error *err);
/* applies() for every entry that needs a quarter car. */
fr_status fq_applies_quarter(const fr_vehicle *v, fr_error *err);

/* applies() of the road-contact entries: Ws, Wus and k suffice (fig_quarter_contact.c). */
fr_status fq_applies_contact(const fr_vehicle *v, fr_error *err);

/* Charts and the hand-over of chart and data: fig_common.h. */

/* List key of the study: the vehicle's values, or the key table's default list (the one
 * source of every study default: `flatride vehicle keys`). Returns the count (<= cap). */
size_t fq_study_list(const fr_vehicle *v, const char *key, double *out, size_t cap);

/* The frequency grid of gain plots: study.freq_min..freq_max (0.1-25 Hz), log spaced. */
enum { FQ_GAIN_POINTS = 1200 };
void fq_gain_grid(const fr_vehicle *v, double *f_hz, double *f_lo, double *f_hi);
/* The same grid, widened so that every marked frequency marks[0..n) lies inside it with a
 * margin (a quarter beyond the outermost, out to a round 1-1.5-2-3-4-5-6-8 value): a family's
 * wheel hop at 25.5 Hz is drawn, not cut at the 25 Hz default. */
void fq_gain_grid_covering(const fr_vehicle *v, const double *marks, size_t n, double *f_hz,
                           double *f_lo, double *f_hi);

/* The entries' build functions (fr_figure_def.build), by file. */
/* fig_quarter_gain.c */
fr_status fq_build_gain(const fr_figure_request *req, fr_chart **chart_out,
                        fr_dataset *data, fr_error *err);
fr_status fq_build_gain_unsprung(const fr_figure_request *req, fr_chart **chart_out,
                                 fr_dataset *data, fr_error *err);
fr_status fq_build_gain_mass_ratio(const fr_figure_request *req, fr_chart **chart_out,
                                   fr_dataset *data, fr_error *err);
fr_status fq_build_gain_spring_ratio(const fr_figure_request *req, fr_chart **chart_out,
                                     fr_dataset *data, fr_error *err);
fr_status fq_build_gain_damping(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err);
fr_status fq_build_gain_tire_damping(const fr_figure_request *req, fr_chart **chart_out,
                                     fr_dataset *data, fr_error *err);
/* fig_quarter_contact.c */
fr_status fq_build_contact_unsprung(const fr_figure_request *req, fr_chart **chart_out,
                                    fr_dataset *data, fr_error *err);
fr_status fq_build_contact_spring(const fr_figure_request *req, fr_chart **chart_out,
                                  fr_dataset *data, fr_error *err);
fr_status fq_build_contact_sprung(const fr_figure_request *req, fr_chart **chart_out,
                                  fr_dataset *data, fr_error *err);
fr_status fq_build_contact_table(const fr_figure_request *req, fr_chart **chart_out,
                                 fr_dataset *data, fr_error *err);
/* fig_quarter_road.c */
fr_status fq_build_road_psd(const fr_figure_request *req, fr_chart **chart_out,
                            fr_dataset *data, fr_error *err);
fr_status fq_build_accel_psd(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err);
fr_status fq_build_road_profile(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err);
fr_status fq_build_ride_comfort(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err);
/* fig_quarter_misc.c */
fr_status fq_build_imbalance(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err);
fr_status fq_build_frequencies(const fr_figure_request *req, fr_chart **chart_out,
                               fr_dataset *data, fr_error *err);
/* fig_quarter_course.c: the frequencies table's damped 2-DOF modes, design rules and the
 * scalars of the quantities the course prints one step from the basic ones. */
void fq_frequencies_more(const fr_figure_request *req, const fr_quarter_car *q,
                         const fr_quarter_freqs *f, const fr_quarter_damped_mode dm[2],
                         double shock_window_s, fr_dataset *data);
/* The band of RMS values, study.rms_band (0.5, 80 Hz): FR_ERR_INPUT unless two frequencies
 * 0 < low < high. label gets "0.5-80 Hz". */
fr_status fq_rms_band(const fr_vehicle *v, double *lo_hz, double *hi_hz, char *label,
                      size_t label_size, fr_error *err);
/* ride-comfort's table of the road's own acceleration RMS over the band beside the sprung
 * one, for roads[2] named roadname[2] at speeds v[nv]. */
fr_status fq_road_input_table(const fr_vehicle *veh, const fr_quarter_car *q,
                              const fr_road_psd roads[2], char roadname[2][48], const double *v,
                              size_t nv, fr_dataset *data, fr_error *err);

#endif
