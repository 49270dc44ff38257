/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/olley.h - Olley's flat ride (slides 105-110).
 *
 * Each end of the car is a damped 1-DOF on its axle rate with its static share of the sprung
 * mass (front Ms lr/l, rear Ms lf/l), excited through spring and damper by a step bump h at
 * t = 0 (front) and t_lag = l/V (rear):
 *     z(tau) = h [1 - e^(-zeta w tau) (cos wd tau - (zeta w/wd) sin wd tau)],  tau >= 0,
 * or, the course's variant, through the spring only (z'' + 2 zeta w z' + w^2 z = w^2 h):
 *     z(tau) = h [1 - e^(-zeta w tau) (cos wd tau + (zeta w/wd) sin wd tau)],  tau >= 0,
 * which starts with zero velocity instead of the damper's kick 2 zeta w h. The two differ in
 * that one sign only, so one function computes both.
 * theta = (zf - zr)/l (nose up +). A family of front/rear frequency ratios rho = ff/fr keeps
 * the mean (ff + fr)/2 of the vehicle's own end frequencies. RMS theta is taken over the
 * samples t = 0, dt, ..., < duration.
 *
 *   fr_olley_config cfg = {.speed_m_per_s = 29.7, .bump_m = 0.0508, .duration_s = 3,
 *                          .dt_s = 1e-3};   (the study keys: the key table holds the defaults)
 *   fr_olley_trace tr;  fr_olley_traces(&plane, &cfg, 0.9, &tr, &err); ... fr_olley_trace_free(&tr);
 */
#ifndef FLATRIDE_OLLEY_H
#define FLATRIDE_OLLEY_H

#include <stddef.h>

#include "flatride/model_params.h"
#include "flatride/status.h"

/* The conditions of a flat-ride run. The model has no defaults of its own: the figures fill
 * every field from the vehicle's study keys (speed, bump_height, duration,
 * flat_ride_time_step), whose defaults are the key table's. */
typedef struct fr_olley_config {
    double speed_m_per_s;   /* V > 0 */
    double bump_m;          /* h, non-zero */
    double duration_s;      /* window from the front hit */
    double dt_s;            /* sample spacing */
    int spring_only;        /* 1: the bump acts through the spring only (the course's variant,
                               fr_olley_step_response); 0 (default): spring and damper.
                               The coupled cross-check always uses spring and damper. */
} fr_olley_config;

/* The closed-form response of one end (0 for tau < 0), the bump through spring and damper
 * (spring_only 0) or the spring only (1). freq_hz > 0, zeta >= 0; for zeta >= 1 the
 * critically/over-damped forms are used. */
double fr_olley_step_response(double h_m, double freq_hz, double zeta, double tau_s,
                              int spring_only);

typedef struct fr_olley_trace {
    size_t n;                 /* samples */
    double dt_s;
    double ratio;             /* ff/fr used (NAN for the coupled model) */
    double front_hz, rear_hz; /* end frequencies used */
    double lag_s;             /* l/V */
    double *t_s, *zf_m, *zr_m, *dz_m, *theta_rad; /* owned; free with fr_olley_trace_free */
    double rms_theta_rad, peak_theta_rad;          /* peak = max |theta| */
} fr_olley_trace;

void fr_olley_trace_free(fr_olley_trace *tr); /* NULL-safe, leaves the struct zeroed */

/* The vehicle's own end frequencies, their mean, and the ratio ff/fr. */
fr_status fr_olley_own_ratio(const fr_pitch_plane *p, double *front_hz, double *rear_hz,
                             double *ratio, fr_error *err);

/* Uncoupled end model at front/rear ratio (<= 0: the vehicle's own). */
fr_status fr_olley_traces(const fr_pitch_plane *p, const fr_olley_config *cfg, double ratio,
                          fr_olley_trace *out, fr_error *err);

/* RMS theta only (no allocation kept). */
fr_status fr_olley_rms_theta(const fr_pitch_plane *p, const fr_olley_config *cfg, double ratio,
                             double *rms_rad, fr_error *err);

/* The ratio in [lo, hi] minimising RMS theta at cfg's speed: a scan (step 0.01) brackets the
 * global minimum, then GSL's Brent minimiser refines it to 1e-6. */
fr_status fr_olley_optimum_ratio(const fr_pitch_plane *p, const fr_olley_config *cfg, double lo,
                                 double hi, double *ratio_out, double *rms_out, fr_error *err);

/* How much of each end's transient is left when the RMS window ends: the larger of
 * e^(-zeta w tau) at the front (tau = duration) and the rear (tau = duration - l/V), on the
 * vehicle's own end frequencies. Near 1 (an undamped end) the RMS pitch and the optimum ratio
 * are decided by the window, not by the car. */
fr_status fr_olley_window_residual(const fr_pitch_plane *p, const fr_olley_config *cfg,
                                   double *residual, fr_error *err);
/* Above this residual flatride says that the window decides the numbers. */
#define FR_OLLEY_WINDOW_RESIDUAL_MAX 0.05

/* Cross-check: the coupled bounce/pitch body (flatride/multidof.h fr_pitch_plane_system) over
 * the same bump with the wheelbase delay, exact discretisation; zf/zr are the body at the
 * axles, theta the body pitch. Uses the vehicle's own rates. */
fr_status fr_olley_coupled(const fr_pitch_plane *p, const fr_olley_config *cfg,
                           fr_olley_trace *out, fr_error *err);

#endif
