/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road contact over a dip: l_min and d_max (slides 26-33). */
#include <math.h>

#include "flatride/contact.h"

static int bad(double v)
{
    return !isfinite(v) || v <= 0.0;
}

fr_status fr_contact_compute(double sprung_weight_n, double unsprung_weight_n,
                             double spring_rate_n_per_m, double speed_m_per_s, double g_m_per_s2,
                             fr_contact_row *out, fr_error *err)
{
    if (bad(sprung_weight_n) || bad(unsprung_weight_n) || bad(spring_rate_n_per_m) ||
        bad(speed_m_per_s) || bad(g_m_per_s2))
        return fr_error_set(err, FR_ERR_INPUT,
                            "road contact: weights, spring rate, speed and g must be > 0");
    const double k = spring_rate_n_per_m;
    const double mus = unsprung_weight_n / g_m_per_s2;
    fr_contact_row r;
    r.sprung_weight_n = sprung_weight_n;
    r.unsprung_weight_n = unsprung_weight_n;
    r.spring_rate_n_per_m = k;
    r.speed_m_per_s = speed_m_per_s;
    r.static_deflection_m = sprung_weight_n / k;
    r.sprung_freq_hz = sqrt(k * g_m_per_s2 / sprung_weight_n) / (2.0 * M_PI);
    r.sprung_period_s = 1.0 / r.sprung_freq_hz;
    r.l_min_m = speed_m_per_s * M_PI * sqrt(mus / k);
    r.d_max_m = (sprung_weight_n + unsprung_weight_n) / k;
    *out = r;
    return FR_OK;
}

fr_status fr_contact_sweep_rows(fr_contact_sweep what, double sprung_weight_n,
                                double unsprung_weight_n, double spring_rate_n_per_m,
                                double speed_m_per_s, double g_m_per_s2, const double *factor,
                                size_t n, fr_contact_row *out, fr_error *err)
{
    for (size_t i = 0; i < n; i++) {
        double ws = sprung_weight_n, wus = unsprung_weight_n, k = spring_rate_n_per_m;
        switch (what) {
        case FR_CONTACT_VS_UNSPRUNG: wus *= factor[i]; break;
        case FR_CONTACT_VS_SPRING: k *= factor[i]; break;
        case FR_CONTACT_VS_SPRUNG: ws *= factor[i]; break;
        default: return fr_error_set(err, FR_ERR_INPUT, "road contact: unknown sweep");
        }
        fr_status st = fr_contact_compute(ws, wus, k, speed_m_per_s, g_m_per_s2, &out[i], err);
        if (st != FR_OK)
            return st;
    }
    return FR_OK;
}
