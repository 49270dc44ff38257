/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quarter-car quantities the course prints one step from the basic ones: the damped 2-DOF
 * modes, both roots of the x-factor equation, the undamped road-shock supremum, the shock on
 * the ride rate and the "1 Hz / 6 in" design rules. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>

#include "flatride/quarter.h"

static int by_magnitude(const void *a, const void *b)
{
    const double x = fabs(*(const double *)a), y = fabs(*(const double *)b);
    return (x > y) - (x < y);
}

static fr_quarter_damped_mode underdamped(double re, double im)
{
    const double mag = hypot(re, im);
    return (fr_quarter_damped_mode){re, im, im / (2.0 * M_PI), mag / (2.0 * M_PI), -re / mag};
}

static fr_quarter_damped_mode overdamped(double r1, double r2)
{
    const double mag = sqrt(r1 * r2);
    return (fr_quarter_damped_mode){NAN, NAN, 0.0, mag / (2.0 * M_PI),
                                    -(r1 + r2) / (2.0 * mag)};
}

fr_status fr_quarter_damped_modes(const fr_quarter_car *q, fr_quarter_damped_mode modes[2],
                                  fr_error *err)
{
    fr_status st = fr_quarter_validate(q, err);
    if (st != FR_OK)
        return st;
    const double ms = q->sprung_mass_kg, mus = q->unsprung_mass_kg;
    const double ks = q->spring_rate_n_per_m, kt = q->tire_rate_n_per_m;
    const double cs = q->damping_n_s_per_m, ct = q->tire_damping_n_s_per_m;
    /* det(M s^2 + C s + K) in powers of sigma = s/w0, w0 = sqrt(kt/mus), so that the
     * coefficients are of order one and the companion matrix is well balanced. */
    const double w0 = sqrt(kt / mus);
    const double a4 = ms * mus;
    double c[5] = {ks * kt / a4 / pow(w0, 4), (cs * kt + ks * ct) / a4 / pow(w0, 3),
                   (ms * (ks + kt) + mus * ks + cs * ct) / a4 / (w0 * w0),
                   (ms * (cs + ct) + cs * mus) / a4 / w0, 1.0};
    double z[8];
    gsl_poly_complex_workspace *ws = gsl_poly_complex_workspace_alloc(5);
    if (!ws)
        return fr_error_set(err, FR_ERR_NOMEM, "quarter car modes: out of memory");
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int rc = gsl_poly_complex_solve(c, 5, ws, z);
    gsl_set_error_handler(old);
    gsl_poly_complex_workspace_free(ws);
    if (rc != GSL_SUCCESS)
        return fr_error_set(err, FR_ERR_NUMERIC, "quarter car modes: the quartic did not solve");
    /* Underdamped pairs by their Im > 0 member; real roots (Im = 0 to rounding) apart. */
    fr_quarter_damped_mode found[2];
    int n_found = 0, n_real = 0;
    double real[4];
    for (int i = 0; i < 4; i++) {
        const double re = z[2 * i] * w0, im = z[2 * i + 1] * w0;
        if (fabs(im) <= 1e-9 * hypot(re, im))
            real[n_real++] = re;
        else if (im > 0.0 && n_found < 2)
            found[n_found++] = underdamped(re, im);
    }
    qsort(real, (size_t)n_real, sizeof real[0], by_magnitude);
    for (int i = 0; i + 1 < n_real && n_found < 2; i += 2)
        found[n_found++] = overdamped(real[i], real[i + 1]);
    if (n_found != 2)
        return fr_error_set(err, FR_ERR_NUMERIC, "quarter car modes: roots do not pair");
    const int swap = found[0].freq_undamped_hz > found[1].freq_undamped_hz;
    modes[0] = found[swap];
    modes[1] = found[!swap];
    return FR_OK;
}

void fr_quarter_x_factor_roots(const fr_quarter_car *q, double *x_ride, double *x_hop)
{
    const double ms = q->sprung_mass_kg, mus = q->unsprung_mass_kg;
    const double ks = q->spring_rate_n_per_m, kt = q->tire_rate_n_per_m;
    double r0 = NAN, r1 = NAN;
    /* Its discriminant is that of the frequency quadratic (x = mus w^2/kt): always > 0. */
    gsl_poly_solve_quadratic(ms * kt, -(ms * (ks + kt) + mus * ks), mus * ks, &r0, &r1);
    if (x_ride)
        *x_ride = r0;
    if (x_hop)
        *x_hop = r1;
}

double fr_quarter_shock_undamped_sup(const fr_quarter_car *q, double step_m)
{
    double f1, f2;
    fr_quarter_eigen_hz(q, &f1, &f2);
    const double w1s = pow(2.0 * M_PI * f1, 2), w2s = pow(2.0 * M_PI * f2, 2);
    return 2.0 * fabs(step_m) * w1s * w2s / (w2s - w1s);
}

double fr_quarter_shock_ride_rate(const fr_quarter_car *q, double step_m)
{
    const double ks = q->spring_rate_n_per_m, kt = q->tire_rate_n_per_m;
    return ks * kt / (ks + kt) * fabs(step_m) / q->sprung_mass_kg;
}

double fr_design_static_deflection_m(double freq_hz)
{
    return FR_G_M_PER_S2 / pow(2.0 * M_PI * freq_hz, 2);
}

double fr_design_mass_for_freq_kg(double rate_n_per_m, double freq_hz)
{
    return rate_n_per_m / pow(2.0 * M_PI * freq_hz, 2);
}

double fr_design_mass_for_deflection_kg(double rate_n_per_m, double deflection_m)
{
    return rate_n_per_m * deflection_m / FR_G_M_PER_S2;
}

double fr_design_freq_for_deflection_hz(double deflection_m)
{
    return sqrt(FR_G_M_PER_S2 / deflection_m) / (2.0 * M_PI);
}
