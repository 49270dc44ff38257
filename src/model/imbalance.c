/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Wheel imbalance as an axle input (slides 66-68), with the corrected F/ms scaling. */
#include <math.h>

#include "flatride/imbalance.h"
#include "flatride/quarter.h"
#include "flatride/transmissibility.h"

fr_status fr_imbalance_response(const fr_quarter_car *q, const fr_imbalance *im,
                                const double *speed_m_per_s, size_t n, fr_imbalance_point *out,
                                fr_error *err)
{
    fr_status st = fr_quarter_validate(q, err);
    if (st != FR_OK)
        return st;
    if (!im || !(im->mass_kg > 0.0) || !(im->radius_m > 0.0) || !(im->rolling_radius_m > 0.0) ||
        !isfinite(im->mass_kg) || !isfinite(im->radius_m) || !isfinite(im->rolling_radius_m))
        return fr_error_set(err, FR_ERR_INPUT,
                            "imbalance: mass, radius and rolling radius must be > 0");
    for (size_t i = 0; i < n; i++) {
        const double v = speed_m_per_s[i];
        if (!isfinite(v) || v < 0.0)
            return fr_error_set(err, FR_ERR_INPUT, "imbalance: speeds must be >= 0");
        const double w = v / im->rolling_radius_m;
        fr_imbalance_point p;
        p.speed_m_per_s = v;
        p.freq_hz = w / (2.0 * M_PI);
        p.force_n = im->mass_kg * im->radius_m * w * w;
        p.axle_gain = fr_quarter_gain_at(q, p.freq_hz).axle;
        p.sprung_accel_m_per_s2 = p.force_n / q->sprung_mass_kg * p.axle_gain;
        p.course_accel_m_per_s2 = p.force_n / q->unsprung_mass_kg * p.axle_gain;
        out[i] = p;
    }
    return FR_OK;
}
