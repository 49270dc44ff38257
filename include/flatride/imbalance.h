/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/imbalance.h - wheel imbalance as an axle input (slides 66-68).
 *
 * An imbalance mass m at radius r on a wheel of rolling radius R turns at w = V/R and pushes the
 * axle with F = m r w^2 at f = w/2pi. The sprung acceleration is (F/ms) x axle gain, because the
 * axle gain is ms zs''/Fus (slide 68's F/mus overstates it by ms/mus).
 * Course example: m = 1 lb (0.4536 kg) at r = 12 in (0.3048 m), R = 14.09 in (0.3579 m).
 */
#ifndef FLATRIDE_IMBALANCE_H
#define FLATRIDE_IMBALANCE_H

#include <stddef.h>

#include "flatride/model_params.h"
#include "flatride/status.h"
#include "flatride/unit_constants.h" /* exact unit constants */

#define FR_IMBALANCE_COURSE_MASS_KG FR_LB_KG
#define FR_IMBALANCE_COURSE_RADIUS_M 0.3048
#define FR_IMBALANCE_COURSE_ROLLING_RADIUS_M 0.357886  /* 14.09 in */

typedef struct fr_imbalance {
    double mass_kg, radius_m, rolling_radius_m;   /* all > 0 */
} fr_imbalance;

typedef struct fr_imbalance_point {
    double speed_m_per_s;
    double freq_hz;               /* wheel rotation frequency */
    double force_n;               /* F = m r w^2 */
    double axle_gain;             /* |ms zs''/Fus| at freq_hz */
    double sprung_accel_m_per_s2; /* (F/ms) x axle gain */
    double course_accel_m_per_s2; /* slide 68's (F/mus) x axle gain, for comparison only */
} fr_imbalance_point;

fr_status fr_imbalance_response(const fr_quarter_car *q, const fr_imbalance *im,
                                const double *speed_m_per_s, size_t n, fr_imbalance_point *out,
                                fr_error *err);

#endif
