/* SPDX-License-Identifier: GPL-3.0-or-later */
/* When each peak of a time response occurs: the first sample that reaches the metric. */
#include <math.h>

#include "flatride/response.h"

/* First time at which x[k] (or x[k] - y[k] when y is given) equals target; NaN without x. */
static double first_at(const fr_response *r, const double *x, const double *y, double target)
{
    if (!x)
        return NAN;
    for (size_t k = 0; k < r->n; k++)
        if ((y ? x[k] - y[k] : x[k]) == target)
            return r->t_s[k];
    return NAN;
}

void fr_response_peak_times_of(const fr_response *r, fr_response_peak_times *out)
{
    const fr_response_metrics *m = &r->metrics;
    fr_response_peak_times p;
    p.sprung_max_s = first_at(r, r->sprung_m, NULL, m->sprung_max_m);
    p.sprung_min_s = first_at(r, r->sprung_m, NULL, m->sprung_min_m);
    p.pitch_max_s = first_at(r, r->pitch_rad, NULL, m->pitch_max_rad);
    p.pitch_min_s = first_at(r, r->pitch_rad, NULL, m->pitch_min_rad);
    p.accel_max_s = first_at(r, r->accel_m_s2, NULL, m->accel_max_m_s2);
    p.accel_min_s = first_at(r, r->accel_m_s2, NULL, m->accel_min_m_s2);
    for (int w = 0; w < 2; w++) {
        const int has = w < r->wheels;
        p.unsprung_max_s[w] = has ? first_at(r, r->unsprung_m[w], NULL, m->unsprung_max_m[w]) : NAN;
        p.travel_max_s[w] = has ? first_at(r, r->travel_m[w], NULL, m->travel_max_m[w]) : NAN;
        p.travel_min_s[w] = has ? first_at(r, r->travel_m[w], NULL, m->travel_min_m[w]) : NAN;
        p.wheel_defl_max_s[w] =
            has ? first_at(r, r->unsprung_m[w], r->road_m[w], m->wheel_defl_max_m[w]) : NAN;
        p.wheel_defl_min_s[w] =
            has ? first_at(r, r->unsprung_m[w], r->road_m[w], m->wheel_defl_min_m[w]) : NAN;
        p.tire_load_max_s[w] = has ? first_at(r, r->tire_load_n[w], NULL, m->tire_load_max_n[w]) : NAN;
        p.tire_load_min_s[w] = has ? first_at(r, r->tire_load_n[w], NULL, m->tire_load_min_n[w]) : NAN;
    }
    *out = p;
}

double fr_settling_time_s(const double *t_s, const double *y, size_t n, double final,
                          double band_frac)
{
    if (n == 0 || !t_s || !y || !(final != 0.0) || !(band_frac > 0.0))
        return NAN;
    double band = band_frac * fabs(final);
    /* from the end back to the last sample outside the band */
    for (size_t k = n; k-- > 0;)
        if (!(fabs(y[k] - final) <= band))
            return k + 1 < n ? t_s[k + 1] : NAN;
    return t_s[0];
}
