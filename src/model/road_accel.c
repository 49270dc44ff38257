/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The road's own acceleration spectrum at a speed, integrated over a band in closed form;
 * the named forms of the class spectra. */
#include <math.h>

#include "flatride/road.h"

/* int_{lo}^{hi} f^p df */
static double power_integral(double p, double lo, double hi)
{
    if (fabs(p + 1.0) < 1e-12)
        return log(hi / lo);
    return (pow(hi, p + 1.0) - pow(lo, p + 1.0)) / (p + 1.0);
}

fr_status fr_road_accel_rms_band(const fr_road_psd *r, double speed_m_per_s, double f_lo_hz,
                                 double f_hi_hz, double *rms_m_per_s2, fr_error *err)
{
    if (!(f_lo_hz > 0.0) || !(f_hi_hz > f_lo_hz) || !isfinite(f_hi_hz))
        return fr_error_set(err, FR_ERR_INPUT, "road acceleration RMS: need a band "
                                               "0 < f_lo < f_hi");
    if (!(speed_m_per_s > 0.0) || !isfinite(speed_m_per_s))
        return fr_error_set(err, FR_ERR_INPUT, "road acceleration RMS: speed must be > 0");
    const double v = speed_m_per_s;
    double ms;
    if (r->model == FR_ROAD_ISO8608) {
        /* Ga(f) = (2 pi f)^4 Gd(n0) (f/(V n0))^-w / V, n0 the reference (0.1 cycle/m) */
        const double n0 = fr_road_ref_wavenumber(r);
        ms = pow(2.0 * M_PI, 4) * r->gd_n0_m3 * pow(v * n0, r->waviness) / v *
             power_integral(4.0 - r->waviness, f_lo_hz, f_hi_hz);
    } else {
        const double nv = r->nu0_cycles_per_m * v;
        ms = 4.0 * M_PI * M_PI * v * r->g0_m_per_cycle *
             ((pow(f_hi_hz, 3) - pow(f_lo_hz, 3)) / 3.0 + nv * nv * (f_hi_hz - f_lo_hz));
    }
    *rms_m_per_s2 = sqrt(ms > 0.0 ? ms : 0.0);
    return FR_OK;
}

fr_road_psd fr_road_class_preset(fr_road_preset preset, int class_index, double waviness)
{
    fr_road_psd r = fr_road_iso8608(class_index);
    r.waviness = waviness;
    if (preset == FR_ROAD_PRESET_LMV_THESIS) {
        r.ref_n_cycles_per_m = 1.0 / (2.0 * M_PI);
        r.gd_n0_m3 = 2.0 * M_PI * fr_iso8608_phi_omega0_m3(class_index);
    }
    return r;
}
