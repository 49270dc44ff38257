/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The pitch-plane and multi-DOF part of the catalogue: bounce/pitch tables and the side
 * elevation, Olley's flat ride, modes of the half and full car, step and random responses, the
 * low-mass-vehicle study. Helpers shared by src/figures/fig_pitch*.c are prefixed fp_.
 */
#ifndef FLATRIDE_FIG_PITCH_H
#define FLATRIDE_FIG_PITCH_H

#include <stddef.h>

#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/model_params.h"
#include "flatride/multidof.h"
#include "flatride/numfmt.h" /* fr_fmt_fixed, fr_fmt_sig for labels */
#include "flatride/olley.h"
#include "flatride/response.h"
#include "flatride/pitch.h"
#include "flatride/vehicle.h"

/* All entries of this part, in course order. */
const fr_figure_def *fr_figures_part_pitch(size_t *count);

/* ---- shared by src/figures/fig_pitch*.c ---- */

/* The vehicle's pitch plane (validated) and its analysis. */
fr_status fp_pitch(const fr_vehicle *v, fr_pitch_plane *p, fr_pitch_result *r, fr_error *err);
fr_status fp_applies_pitch(const fr_vehicle *v, fr_error *err);
/* The pitch plane and a geometry the side elevation can draw (fig_pitch_elevation.c). */
fr_status fp_applies_elevation(const fr_vehicle *v, fr_error *err);
fr_status fp_applies_full(const fr_vehicle *v, fr_error *err);
fr_status fp_applies_half(const fr_vehicle *v, fr_error *err);
/* The full car when the vehicle has one; otherwise a half-car-capable record (roll inertia and
 * track filled with placeholders). */
fr_status fp_half_car(const fr_vehicle *v, fr_full_car *out, fr_error *err);
fr_status fp_applies_quarter(const fr_vehicle *v, fr_error *err);
fr_status fp_applies_lmv(const fr_vehicle *v, fr_error *err);

/* Roll frequency of the vehicle's full car when it has one (NAN otherwise). */
double fp_roll_freq_hz(const fr_vehicle *v);

/* Length in the vehicle's display unit (ft or m): factor = SI per display unit. */
typedef struct fp_len {
    const char *name;
    double factor;
    const char *small_name; /* in or mm */
    double small_factor;
} fp_len;
fp_len fp_len_of(const fr_vehicle *v);

/* A principal mode's signed shape along the body: the vertical displacement z + a theta at
 * n points x_disp[i] behind the front axle (display units; lf_disp the c.g.'s, si_per_disp
 * the unit's SI factor, a = (lf - x) in metres), scaled so that the largest magnitude on the
 * body is 1 and of positive sign. A pitch mode's ends come out of opposite sign; a bounce
 * mode's node is where the shape crosses zero. */
void fp_mode_shape(double z_m, double theta_rad, double lf_disp, double si_per_disp,
                   const double *x_disp, size_t n, double *shape_out);

/* Decimals of a response metric in the step tables, by what it is: forces to the newton, times
 * to 0.1 s, angles to 1e-5 rad, accelerations to 1e-3 m/s^2, lengths to 0.1 mm. */
int fp_metric_decimals(const fr_quantity *q);
/* fig_pitch_tables.c */
fr_status fp_build_bounce_pitch(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err);
fr_status fp_build_olley_criteria(const fr_figure_request *req, fr_chart **chart_out,
                                  fr_dataset *data, fr_error *err);
/* fig_pitch_elevation.c */
fr_status fp_build_elevation(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err);
fr_status fp_build_pitch_node(const fr_figure_request *req, fr_chart **chart_out,
                              fr_dataset *data, fr_error *err);
/* fig_pitch_flat.c */
fr_status fp_build_flat_ride(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err);
fr_status fp_build_flat_ride_speed(const fr_figure_request *req, fr_chart **chart_out,
                                   fr_dataset *data, fr_error *err);
/* fig_pitch_modes.c */
fr_status fp_build_modes(const fr_figure_request *req, fr_chart **chart_out,
                         fr_dataset *data, fr_error *err);
/* fig_pitch_matrices.c: M, K and C of the model as tables mass_matrix, stiffness_matrix,
 * damping_matrix (rows and columns in DOF order) and a note on their units. */
void fp_add_system_matrices(const fr_mdof_system *s, fr_dataset *data);
/* fig_pitch_peaks.c: the time of each step-response peak as scalars "<prefix>_<metric>_time_s";
 * step-metrics' tables of those times and of the half car with the rear wheel delayed l/V
 * beside both wheels at once (rh, car NULL without a half car). */
void fp_peak_time_scalars(fr_dataset *data, const char *prefix, const fr_response *r);
/* fig_lift_off.c: wheel lift-off of a response as scalars <prefix>_[front_|rear_]
 * static_tire_load_n, tire_force_min_n, lift_off_s (null when none), airborne_s and the note
 * <prefix>_[front_|rear_]road_holding ("fail: ..." / "pass: ..."); and an unlabelled dash-dot
 * line on the panel at each lift-off, which fp_lift_off_title names in the panel's title (a
 * label would lie on the curves). Where the vehicle gives bump_travel / droop_travel, also
 * <prefix>_[front_|rear_]{bump,droop}_stop_s (null: not reached) and _past_m, and the note
 * <prefix>_[front_|rear_]travel_limits ("fail: ..." / "pass: ..."). */
void fp_lift_off_data(fr_dataset *data, const fr_vehicle *v, const char *prefix,
                      const fr_response *r);
void fp_lift_off_marks(fr_panel *p, const fr_vehicle *v, const fr_response *r);
/* base, then "; dash-dot: tire lift-off at 0.0395 s (front), 0.245 s (rear)" for the
 * responses r[nr] that lift off and "; dotted: travel limit at ..." for those that pass a
 * travel limit (NULL entries skipped; with nr > 1 each names its model). */
void fp_lift_off_title(const fr_vehicle *v, const fr_response *const *r, size_t nr,
                       const char *base, char *buf, size_t size);
/* fig_pitch_olley_input.c: flat-ride's table of RMS and peak pitch with the bump through
 * spring and damper beside the spring only, for ratios[nr] and the vehicle's own ratio. */
fr_status fp_olley_input_table(fr_dataset *data, const fr_pitch_plane *pp,
                               const fr_olley_config *cfg, const double *ratios, size_t nr,
                               double own, fr_error *err);
void fp_step_timing_tables(fr_dataset *data, const fr_response *rq, const fr_response *rh,
                           const fr_full_car *car, const fr_road_input *in,
                           const fr_response_config *cfg);
/* fig_pitch_response.c */
fr_status fp_build_step_quarter(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err);
fr_status fp_build_step_half(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err);
fr_status fp_build_random_response(const fr_figure_request *req, fr_chart **chart_out,
                                   fr_dataset *data, fr_error *err);
fr_status fp_build_step_metrics(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err);
fr_status fp_build_lmv(const fr_figure_request *req, fr_chart **chart_out,
                       fr_dataset *data, fr_error *err);

#endif
