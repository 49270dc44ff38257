/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sprung acceleration spectra, band RMS and ISO 2631-1 Wk comfort. */
#include <complex.h>
#include <math.h>
#include <stdbool.h>

#include "gsl_quiet.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "flatride/comfort.h"
#include "flatride/quarter.h"
#include "flatride/transmissibility.h"

double fr_sprung_accel_psd(const fr_quarter_car *q, const fr_road_psd *road,
                           double speed_m_per_s, double freq_hz)
{
    double h = fr_quarter_gain_at(q, freq_hz).road;
    return h * h * fr_road_accel_psd(road, speed_m_per_s, freq_hz);
}

double fr_iso2631_wk(double freq_hz)
{
    /* ISO 2631-1:1997 Annex A, filters in s = j 2 pi f. */
    const double f1 = 0.4, f2 = 100.0, f3 = 12.5, f4 = 12.5, q4 = 0.63;
    const double f5 = 2.37, q5 = 0.91, f6 = 3.35, q6 = 0.91;
    const double w1 = 2 * M_PI * f1, w2 = 2 * M_PI * f2, w3 = 2 * M_PI * f3, w4 = 2 * M_PI * f4;
    const double w5 = 2 * M_PI * f5, w6 = 2 * M_PI * f6;
    if (!(freq_hz > 0.0))
        return 0.0;
    const double complex s = I * 2.0 * M_PI * freq_hz;
    const double complex hh = 1.0 / (1.0 + M_SQRT2 * w1 / s + (w1 / s) * (w1 / s));
    const double complex hl = 1.0 / (1.0 + M_SQRT2 * s / w2 + (s / w2) * (s / w2));
    const double complex ht = (1.0 + s / w3) / (1.0 + s / (q4 * w4) + (s / w4) * (s / w4));
    const double complex hs = (1.0 + s / (q5 * w5) + (s / w5) * (s / w5)) /
                              (1.0 + s / (q6 * w6) + (s / w6) * (s / w6)) * (w5 / w6) *
                              (w5 / w6);
    return cabs(hh * hl * ht * hs);
}

typedef struct rms_ctx {
    const fr_quarter_car *q;
    const fr_road_psd *road;
    double v;
    int what; /* 0 unweighted accel, 1 weighted accel, 2 road elevation */
} rms_ctx;

/* Integrand in u = ln f: PSD(f) f. */
static double integrand(double u, void *p)
{
    const rms_ctx *c = p;
    const double f = exp(u);
    switch (c->what) {
    case 0: return fr_sprung_accel_psd(c->q, c->road, c->v, f) * f;
    case 1: {
        double wk = fr_iso2631_wk(f);
        return wk * wk * fr_sprung_accel_psd(c->q, c->road, c->v, f) * f;
    }
    default: return fr_road_psd_temporal(c->road, c->v, f) * f;
    }
}

static fr_status integrate(rms_ctx *c, double lo, double hi, double *out, fr_error *err)
{
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
    if (!ws)
        return fr_error_set(err, FR_ERR_NOMEM, "RMS: out of memory");
    gsl_function fn = {integrand, c};
    double res = 0.0, abserr = 0.0;
    fr_gsl_quiet();
    int rc = gsl_integration_qag(&fn, log(lo), log(hi), 0.0, 1e-9, 2000, GSL_INTEG_GAUSS41, ws,
                                 &res, &abserr);
    gsl_integration_workspace_free(ws);
    if (rc != GSL_SUCCESS && rc != GSL_EROUND) {
        static const char *const what[3] = { "RMS sprung acceleration",
                                             "ISO 2631 weighted RMS acceleration",
                                             "RMS road elevation" };
        /* the usual cause: no damping, so the resonance peaks of the PSD are infinite */
        const bool undamped = c->what != 2 && !(c->q->damping_n_s_per_m > 0.0) &&
                              !(c->q->tire_damping_n_s_per_m > 0.0);
        if (undamped)
            return fr_error_set(err, FR_ERR_NUMERIC,
                                "%s over %g-%g Hz is unbounded: damping_ratio = 0 (no damper) "
                                "leaves the resonances undamped on a random road; give "
                                "damping_ratio > 0",
                                what[c->what], lo, hi);
        return fr_error_set(err, FR_ERR_NUMERIC, "%s over %g-%g Hz: %s", what[c->what], lo, hi,
                            fr_gsl_explain(rc));
    }
    *out = sqrt(res > 0.0 ? res : 0.0);
    return FR_OK;
}

fr_status fr_ride_rms_band(const fr_quarter_car *q, const fr_road_psd *road,
                           double speed_m_per_s, double f_lo_hz, double f_hi_hz,
                           fr_ride_rms *out, fr_error *err)
{
    fr_status st = fr_quarter_validate(q, err);
    if (st != FR_OK)
        return st;
    if (!(f_lo_hz > 0.0) || !(f_hi_hz > f_lo_hz) || !isfinite(f_hi_hz))
        return fr_error_set(err, FR_ERR_INPUT, "RMS: need a band 0 < f_lo < f_hi");
    if (!(speed_m_per_s > 0.0) || !isfinite(speed_m_per_s))
        return fr_error_set(err, FR_ERR_INPUT, "RMS: speed must be > 0");
    rms_ctx c = {q, road, speed_m_per_s, 0};
    if ((st = integrate(&c, f_lo_hz, f_hi_hz, &out->rms_m_per_s2, err)) != FR_OK)
        return st;
    c.what = 1;
    if ((st = integrate(&c, f_lo_hz, f_hi_hz, &out->weighted_rms_m_per_s2, err)) != FR_OK)
        return st;
    c.what = 2;
    return integrate(&c, f_lo_hz, f_hi_hz, &out->road_rms_m, err);
}

const fr_comfort_band fr_comfort_bands[FR_COMFORT_BAND_COUNT] = {
    {"not uncomfortable", 0.0, 0.315},
    {"a little uncomfortable", 0.315, 0.63},
    {"fairly uncomfortable", 0.5, 1.0},
    {"uncomfortable", 0.8, 1.6},
    {"very uncomfortable", 1.25, 2.5},
    {"extremely uncomfortable", 2.0, INFINITY},
};

const char *fr_comfort_verdict(double a)
{
    /* Intervals between consecutive band edges, each with its one or two labels. */
    static const struct {
        double below;
        const char *text;
    } steps[] = {
        {0.315, "not uncomfortable"},
        {0.5, "a little uncomfortable"},
        {0.63, "a little uncomfortable / fairly uncomfortable"},
        {0.8, "fairly uncomfortable"},
        {1.0, "fairly uncomfortable / uncomfortable"},
        {1.25, "uncomfortable"},
        {1.6, "uncomfortable / very uncomfortable"},
        {2.0, "very uncomfortable"},
        {2.5, "very uncomfortable / extremely uncomfortable"},
    };
    if (!(a >= 0.0))
        return "invalid";
    for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++)
        if (a < steps[i].below)
            return steps[i].text;
    return "extremely uncomfortable";
}
