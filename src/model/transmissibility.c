/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quarter-car gains from the exact complex 2x2 solve (slides 45-75). */
#include <complex.h>
#include <math.h>

#include "gsl_quiet.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include "flatride/quarter.h"
#include "flatride/transmissibility.h"

/* Cramer's rule on the symmetric 2x2 system of the header:
 *   road  Zs/Zr     = -a12 (kt + jw ct) / det
 *   axle  ms zs''/F = -ms w^2 (-a12) / det       (zs'' = -w^2 Zs)
 *   body  ms zs''/F = -ms w^2 a22 / det */
typedef struct gain_c {
    double complex road, axle, body;
} gain_c;

static gain_c solve(const fr_quarter_car *q, double freq_hz)
{
    const double w = 2.0 * M_PI * freq_hz, w2 = w * w;
    const double ms = q->sprung_mass_kg, mus = q->unsprung_mass_kg;
    const double ks = q->spring_rate_n_per_m, kt = q->tire_rate_n_per_m;
    const double cs = q->damping_n_s_per_m, ct = q->tire_damping_n_s_per_m;
    const double complex s = ks + I * w * cs;
    const double complex a11 = s - w2 * ms;
    const double complex a22 = s + kt + I * w * ct - w2 * mus;
    const double complex det = a11 * a22 - s * s;
    gain_c g;
    g.road = s * (kt + I * w * ct) / det;
    g.axle = -ms * w2 * s / det;
    g.body = -ms * w2 * a22 / det;
    return g;
}

fr_gain fr_quarter_gain_at(const fr_quarter_car *q, double freq_hz)
{
    gain_c c = solve(q, freq_hz);
    fr_gain g;
    g.road = cabs(c.road);
    g.axle = cabs(c.axle);
    g.body = cabs(c.body);
    g.road_phase_rad = carg(c.road);
    g.axle_phase_rad = carg(c.axle);
    g.body_phase_rad = carg(c.body);
    return g;
}

static fr_status check(const fr_quarter_car *q, const double *freq_hz, size_t n, fr_error *err)
{
    fr_status st = fr_quarter_validate(q, err);
    if (st != FR_OK)
        return st;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(freq_hz[i]) || freq_hz[i] < 0.0)
            return fr_error_set(err, FR_ERR_INPUT,
                                "gain: frequency %zu must be finite and >= 0 Hz", i);
    return FR_OK;
}

fr_status fr_quarter_gains(const fr_quarter_car *q, const double *freq_hz, size_t n,
                           fr_gain *out, fr_error *err)
{
    fr_status st = check(q, freq_hz, n, err);
    if (st != FR_OK)
        return st;
    for (size_t i = 0; i < n; i++)
        out[i] = fr_quarter_gain_at(q, freq_hz[i]);
    return FR_OK;
}

fr_status fr_quarter_gain_magnitudes(const fr_quarter_car *q, const double *freq_hz, size_t n,
                                     double *road, double *axle, double *body, fr_error *err)
{
    fr_status st = check(q, freq_hz, n, err);
    if (st != FR_OK)
        return st;
    for (size_t i = 0; i < n; i++) {
        gain_c c = solve(q, freq_hz[i]);
        if (road)
            road[i] = cabs(c.road);
        if (axle)
            axle[i] = cabs(c.axle);
        if (body)
            body[i] = cabs(c.body);
    }
    return FR_OK;
}

fr_quarter_car fr_quarter_vary(const fr_quarter_car *base, fr_quarter_param what, double value)
{
    fr_quarter_car c = *base;
    switch (what) {
    case FR_PARAM_UNSPRUNG_MASS: c.unsprung_mass_kg = value; break;
    case FR_PARAM_MASS_RATIO: c.unsprung_mass_kg = value * base->sprung_mass_kg; break;
    case FR_PARAM_SPRING_RATIO: c.tire_rate_n_per_m = value * base->spring_rate_n_per_m; break;
    case FR_PARAM_DAMPING_RATIO: c = fr_quarter_with_damping_ratio(base, value); break;
    case FR_PARAM_TIRE_DAMPING: c.tire_damping_n_s_per_m = value * base->damping_n_s_per_m; break;
    case FR_PARAM_SPRING_RATE: c.spring_rate_n_per_m = value; break;
    }
    return c;
}

static double neg_road_gain(double f, void *p)
{
    return -cabs(solve(p, f).road);
}

fr_status fr_quarter_road_gain_peak(const fr_quarter_car *q, double f_lo_hz, double f_hi_hz,
                                    double *peak_hz, double *peak_gain, fr_error *err)
{
    fr_status st = fr_quarter_validate(q, err);
    if (st != FR_OK)
        return st;
    if (!(f_lo_hz > 0.0) || !(f_hi_hz > f_lo_hz) || !isfinite(f_hi_hz))
        return fr_error_set(err, FR_ERR_INPUT, "gain peak: need 0 < f_lo < f_hi");
    /* Without any damper the gain is infinite at a natural frequency: a grid would only
     * return how close it came to one. */
    if (q->damping_n_s_per_m == 0.0 && q->tire_damping_n_s_per_m == 0.0) {
        double f1, f2;
        fr_quarter_eigen_hz(q, &f1, &f2);
        const double fn = f1 >= f_lo_hz && f1 <= f_hi_hz ? f1 : f2;
        if (fn >= f_lo_hz && fn <= f_hi_hz) {
            if (peak_hz)
                *peak_hz = fn;
            if (peak_gain)
                *peak_gain = INFINITY;
            return FR_OK;
        }
    }
    enum { N = 2001 };
    const double r = log(f_hi_hz / f_lo_hz) / (N - 1);
    size_t best = 0;
    double best_g = -1.0;
    for (size_t i = 0; i < N; i++) {
        double g = cabs(solve(q, f_lo_hz * exp(r * (double)i)).road);
        if (g > best_g) {
            best_g = g;
            best = i;
        }
    }
    double f0 = f_lo_hz * exp(r * (double)best);
    if (best > 0 && best < N - 1) {
        double a = f_lo_hz * exp(r * (double)(best - 1)), b = f_lo_hz * exp(r * (double)(best + 1));
        fr_gsl_quiet();
        gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
        gsl_function fn = {neg_road_gain, (void *)q};
        if (m && gsl_min_fminimizer_set(m, &fn, f0, a, b) == GSL_SUCCESS) {
            for (int it = 0; it < 100; it++) {
                gsl_min_fminimizer_iterate(m);
                if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(m),
                                          gsl_min_fminimizer_x_upper(m), 1e-12, 1e-12) ==
                    GSL_SUCCESS)
                    break;
            }
            double fm = gsl_min_fminimizer_x_minimum(m);
            double gm = cabs(solve(q, fm).road);
            if (gm >= best_g) {
                f0 = fm;
                best_g = gm;
            }
        }
        gsl_min_fminimizer_free(m);
    }
    if (peak_hz)
        *peak_hz = f0;
    if (peak_gain)
        *peak_gain = best_g;
    return FR_OK;
}

void fr_logspace(double lo, double hi, size_t n, double *out)
{
    if (n == 1) {
        out[0] = lo;
        return;
    }
    const double a = log(lo), b = log(hi);
    for (size_t i = 0; i < n; i++)
        out[i] = exp(a + (b - a) * (double)i / (double)(n - 1));
    out[0] = lo;
    out[n - 1] = hi;
}

void fr_linspace(double lo, double hi, size_t n, double *out)
{
    if (n == 1) {
        out[0] = lo;
        return;
    }
    for (size_t i = 0; i < n; i++)
        out[i] = lo + (hi - lo) * (double)i / (double)(n - 1);
    out[n - 1] = hi;
}
