/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road roughness PSDs: Gillespie's model and the ISO 8608 classes. */
#include <math.h>

#include "flatride/road.h"

fr_road_psd fr_road_gillespie_ft(double g0_ft_per_cycle, double nu0_cycles_per_ft)
{
    /* G0 is a slope PSD, (ft/ft)^2/(cycle/ft) = ft/cycle: it scales with length once. */
    fr_road_psd r = {0};
    r.model = FR_ROAD_GILLESPIE;
    r.g0_m_per_cycle = g0_ft_per_cycle * FR_FT_M;
    r.nu0_cycles_per_m = nu0_cycles_per_ft / FR_FT_M;
    return r;
}

double fr_iso8608_gd_n0_m3(int class_index)
{
    if (class_index < 0 || class_index >= FR_ISO8608_CLASS_COUNT)
        return NAN;
    return 16e-6 * ldexp(1.0, 2 * class_index);
}

double fr_iso8608_phi_omega0_m3(int class_index)
{
    if (class_index < 0 || class_index >= FR_ISO8608_CLASS_COUNT)
        return NAN;
    return 1e-6 * ldexp(1.0, 2 * class_index);
}

fr_road_psd fr_road_iso8608(int class_index)
{
    fr_road_psd r = {0};
    r.model = FR_ROAD_ISO8608;
    r.gd_n0_m3 = fr_iso8608_gd_n0_m3(class_index);
    r.waviness = 2.0;
    return r;
}

char fr_iso8608_classify(double gd_n0_m3)
{
    if (!(gd_n0_m3 > 0.0) || !isfinite(gd_n0_m3))
        return '?';
    for (int k = 0; k < FR_ISO8608_CLASS_COUNT; k++) {
        double mid = fr_iso8608_gd_n0_m3(k);
        if (gd_n0_m3 >= mid / 2.0 && gd_n0_m3 < mid * 2.0)
            return (char)('A' + k);
    }
    return '?';
}

double fr_road_ref_wavenumber(const fr_road_psd *r)
{
    return r->ref_n_cycles_per_m > 0.0 ? r->ref_n_cycles_per_m : FR_ISO8608_N0_CYCLES_PER_M;
}

double fr_road_psd_spatial(const fr_road_psd *r, double n)
{
    if (!(n > 0.0))
        return 0.0;
    if (r->model == FR_ROAD_ISO8608)
        return r->gd_n0_m3 * pow(n / fr_road_ref_wavenumber(r), -r->waviness);
    const double a = 2.0 * M_PI * n, ratio = r->nu0_cycles_per_m / n;
    return r->g0_m_per_cycle * (1.0 + ratio * ratio) / (a * a);
}

double fr_road_psd_temporal(const fr_road_psd *r, double speed_m_per_s, double freq_hz)
{
    if (!(speed_m_per_s > 0.0))
        return 0.0;
    return fr_road_psd_spatial(r, freq_hz / speed_m_per_s) / speed_m_per_s;
}

double fr_road_accel_psd(const fr_road_psd *r, double speed_m_per_s, double freq_hz)
{
    const double w = 2.0 * M_PI * freq_hz, w2 = w * w;
    return w2 * w2 * fr_road_psd_temporal(r, speed_m_per_s, freq_hz);
}
