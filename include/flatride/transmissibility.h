/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/transmissibility.h - quarter-car gains (slides 45-75, Gillespie).
 *
 * The exact steady-state solve of the 2-DOF quarter car
 *   [ks + jw cs - w^2 ms      -(ks + jw cs)                  ] [Zs]   [Fs                  ]
 *   [-(ks + jw cs)            ks + kt + jw (cs+ct) - w^2 mus ] [Zu] = [Fus + (kt + jw ct) Zr]
 * gives three gains, each with its phase:
 *   road  Zs/Zr            (= zs''/zr''; 1 at 0 Hz)
 *   axle  ms zs''/Fus      (0 at 0 Hz; the force an axle input puts on the body)
 *   body  ms zs''/Fs       (-> 1 at high frequency)
 * Phases are those of the complex ratios (accelerations, e^{jwt} convention), in radians.
 */
#ifndef FLATRIDE_TRANSMISSIBILITY_H
#define FLATRIDE_TRANSMISSIBILITY_H

#include <stddef.h>

#include "flatride/model_params.h"
#include "flatride/status.h"

typedef struct fr_gain {
    double road, axle, body;                         /* magnitudes, dimensionless */
    double road_phase_rad, axle_phase_rad, body_phase_rad;
} fr_gain;

/* One frequency (>= 0 Hz). q is assumed valid (fr_quarter_validate). */
fr_gain fr_quarter_gain_at(const fr_quarter_car *q, double freq_hz);

/* n frequencies; out[i] for freq_hz[i]. Validates q and every frequency (finite, >= 0). */
fr_status fr_quarter_gains(const fr_quarter_car *q, const double *freq_hz, size_t n,
                           fr_gain *out, fr_error *err);

/* Magnitude-only fast path for long sweeps: any output pointer may be NULL. */
fr_status fr_quarter_gain_magnitudes(const fr_quarter_car *q, const double *freq_hz, size_t n,
                                     double *road, double *axle, double *body, fr_error *err);

/* The parameter families of slides 53-65. value means:
 *   UNSPRUNG_MASS   mus [kg]           MASS_RATIO    mus/ms (ms kept)
 *   SPRING_RATIO    kt/ks (ks kept)    DAMPING_RATIO cs/(2 sqrt(ks ms))
 *   TIRE_DAMPING    ct/cs (e.g. 0.1)   SPRING_RATE   ks [N/m] (cs kept) */
typedef enum fr_quarter_param {
    FR_PARAM_UNSPRUNG_MASS,
    FR_PARAM_MASS_RATIO,
    FR_PARAM_SPRING_RATIO,
    FR_PARAM_DAMPING_RATIO,
    FR_PARAM_TIRE_DAMPING,
    FR_PARAM_SPRING_RATE
} fr_quarter_param;

/* Copy of base with one parameter set to value (see above). */
fr_quarter_car fr_quarter_vary(const fr_quarter_car *base, fr_quarter_param what, double value);

/* Frequency [Hz] of the largest road gain on [f_lo, f_hi] (grid + Brent refinement). With no
 * damper at all (cs = ct = 0) and a natural frequency in the band the peak is unbounded:
 * *peak_gain = INFINITY at that natural frequency (the lower one when both are in the band). */
fr_status fr_quarter_road_gain_peak(const fr_quarter_car *q, double f_lo_hz, double f_hi_hz,
                                    double *peak_hz, double *peak_gain, fr_error *err);

/* The 1-DOF mount (mass on a spring and a viscous damper) excited at its base, at frequency
 * ratio r = f/fn >= 0 and damping ratio zeta (base_excitation.c):
 *   |X/Y| = sqrt((1 + (2 zeta r)^2) / ((1 - r^2)^2 + (2 zeta r)^2))
 *   phase = -atan2(2 zeta r^3, 1 - r^2 + 4 zeta^2 r^2)  (rad, a lag is negative)
 * 1 at r = 0 and at r = sqrt(2) for every zeta; isolation (< 1) above sqrt(2). */
double fr_base_transmissibility(double r, double zeta);
double fr_base_transmissibility_phase_rad(double r, double zeta);

/* n points from lo to hi, evenly spaced in log (lo > 0) or linear. */
void fr_logspace(double lo, double hi, size_t n, double *out);
void fr_linspace(double lo, double hi, size_t n, double *out);

#endif
