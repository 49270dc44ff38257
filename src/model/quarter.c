/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quarter-car natural frequencies, damping and design guidelines (slides 9-22). */
#include <math.h>

#include <gsl/gsl_poly.h>

#include "flatride/quarter.h"

static fr_status check_positive(double v, const char *name, fr_error *err)
{
    if (!isfinite(v) || v <= 0.0)
        return fr_error_set(err, FR_ERR_INPUT, "quarter car: %s must be a finite value > 0",
                            name);
    return FR_OK;
}

static fr_status check_nonnegative(double v, const char *name, fr_error *err)
{
    if (!isfinite(v) || v < 0.0)
        return fr_error_set(err, FR_ERR_INPUT, "quarter car: %s must be a finite value >= 0",
                            name);
    return FR_OK;
}

fr_status fr_quarter_validate(const fr_quarter_car *q, fr_error *err)
{
    if (!q)
        return fr_error_set(err, FR_ERR_INPUT, "quarter car: no parameters");
    fr_status st;
    if ((st = check_positive(q->sprung_mass_kg, "sprung mass", err)) != FR_OK ||
        (st = check_positive(q->unsprung_mass_kg, "unsprung mass", err)) != FR_OK ||
        (st = check_positive(q->spring_rate_n_per_m, "spring rate", err)) != FR_OK ||
        (st = check_positive(q->tire_rate_n_per_m, "tire rate", err)) != FR_OK ||
        (st = check_nonnegative(q->damping_n_s_per_m, "damping", err)) != FR_OK ||
        (st = check_nonnegative(q->tire_damping_n_s_per_m, "tire damping", err)) != FR_OK)
        return st;
    return FR_OK;
}

static double hz(double k, double m)
{
    return sqrt(k / m) / (2.0 * M_PI);
}

double fr_quarter_x_factor(const fr_quarter_car *q, int *iterations)
{
    const double ms = q->sprung_mass_kg, mus = q->unsprung_mass_kg;
    const double ks = q->spring_rate_n_per_m, kt = q->tire_rate_n_per_m;
    /* A contraction on [0, 1): the slope is (mus/ms) ks^2/(ks+kt(1-x))^2 << 1 for any car
     * with mus < ms; the cap keeps a pathological input from looping forever. */
    double x = 0.0;
    int it = 0;
    while (it < 10000) {
        double next = (mus / ms) * ks * (1.0 - x) / (ks + kt * (1.0 - x));
        it++;
        double dx = fabs(next - x);
        x = next;
        if (dx < 1e-14)
            break;
    }
    if (iterations)
        *iterations = it;
    return x;
}

void fr_quarter_eigen_hz(const fr_quarter_car *q, double *low_hz, double *high_hz)
{
    const double ms = q->sprung_mass_kg, mus = q->unsprung_mass_kg;
    const double ks = q->spring_rate_n_per_m, kt = q->tire_rate_n_per_m;
    double r0 = 0.0, r1 = 0.0;
    /* Quadratic in w^2; its discriminant is always positive for positive parameters. */
    gsl_poly_solve_quadratic(ms * mus, -(ms * (ks + kt) + mus * ks), ks * kt, &r0, &r1);
    if (low_hz)
        *low_hz = sqrt(r0) / (2.0 * M_PI);
    if (high_hz)
        *high_hz = sqrt(r1) / (2.0 * M_PI);
}

fr_status fr_quarter_frequencies(const fr_quarter_car *q, fr_quarter_freqs *out, fr_error *err)
{
    fr_status st = fr_quarter_validate(q, err);
    if (st != FR_OK)
        return st;
    const double ms = q->sprung_mass_kg, mus = q->unsprung_mass_kg;
    const double ks = q->spring_rate_n_per_m, kt = q->tire_rate_n_per_m;
    const double kcs = ks * kt / (ks + kt);
    fr_quarter_freqs f = {0};
    f.sprung_simple_hz = hz(ks, ms);
    f.sprung_intermediate_hz = hz(kcs, ms);
    f.x_factor = fr_quarter_x_factor(q, &f.x_iterations);
    f.sprung_exact_hz = hz(kt * f.x_factor, mus);
    fr_quarter_eigen_hz(q, &f.sprung_eigen_hz, &f.hop_eigen_hz);
    f.hop_tire_hz = hz(kt, mus);
    f.hop_parallel_hz = hz(ks + kt, mus);
    f.ride_rate_n_per_m = kcs;
    f.static_deflection_m = ms * FR_G_M_PER_S2 / ks;
    f.static_deflection_total_m = ms * FR_G_M_PER_S2 / kcs;
    *out = f;
    return FR_OK;
}

double fr_damper_series(double cs_n_s_per_m, double ct_n_s_per_m)
{
    if (!(cs_n_s_per_m > 0.0 && ct_n_s_per_m > 0.0)) /* the limit of the product form */
        return 0.0;
    return cs_n_s_per_m * ct_n_s_per_m / (cs_n_s_per_m + ct_n_s_per_m);
}

double fr_damper_parallel(double cs_n_s_per_m, double ct_n_s_per_m)
{
    return cs_n_s_per_m + ct_n_s_per_m;
}

double fr_quarter_damping_ratio(const fr_quarter_car *q)
{
    return fr_damping_ratio(q->damping_n_s_per_m, q->spring_rate_n_per_m, q->sprung_mass_kg);
}

fr_quarter_car fr_quarter_with_damping_ratio(const fr_quarter_car *q, double zeta)
{
    fr_quarter_car c = *q;
    c.damping_n_s_per_m = fr_damping_coefficient(zeta, q->spring_rate_n_per_m, q->sprung_mass_kg);
    return c;
}

fr_status fr_quarter_guidelines(const fr_quarter_car *q, fr_guideline out[FR_QUARTER_GUIDELINE_COUNT],
                                fr_error *err)
{
    fr_quarter_freqs f;
    fr_status st = fr_quarter_frequencies(q, &f, err);
    if (st != FR_OK)
        return st;
    out[0] = (fr_guideline){"sprung frequency", &FR_Q_sprung_freq_eigen_hz, f.sprung_eigen_hz, 1.0, 1.5, 0,
                            {.text = "1.0 to 1.5 Hz"}};
    out[1] = (fr_guideline){"wheel hop frequency", &FR_Q_hop_freq_exact_hz, f.hop_eigen_hz, 8.0, 15.0, 0,
                            {.text = "about 10 Hz, 8 to 15 Hz accepted"}};
    /* a minimum: the sources ask for at least about 5-6 in and name no maximum */
    /* in words without a unit: the table beside it gives the limit in the document's */
    static const fr_title thesis = {.text = ", the low-mass-vehicle thesis", .ref = "seed 004",
                                    .after = " up to a fifth above it for highway cars"};
    out[2] = (fr_guideline){"static deflection", &FR_Q_static_deflection_m,
                            f.static_deflection_m, 5.0 * FR_IN_M,
                            INFINITY, 0,
                            {.text = "no maximum; the ride chapter", .ref = "seed 001",
                             .after = " asks for about a fifth above this limit", .then = &thesis}};
    for (int i = 0; i < FR_QUARTER_GUIDELINE_COUNT; i++)
        out[i].pass = out[i].value >= out[i].low && out[i].value <= out[i].high;
    return FR_OK;
}
