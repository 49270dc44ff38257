/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road shock: exact response of the linear 2-DOF quarter car to a road step (slides 23-25). */
#include <math.h>
#include <stdlib.h>

#include "gsl_quiet.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_min.h>

#include "flatride/quarter.h"

/* State x = [zs, zu, vs, vu]; after the step zr = h for t > 0, the equilibrium is zs = zu = h.
 * With e = x - x_ss the motion is free: e' = A e, e(t) = e^{A t} e(0). */
typedef struct step_model {
    fr_quarter_car q;
    double h;
    double A[16];
    double e0[4];
} step_model;

static void build_model(const fr_quarter_car *q, double h, step_model *m)
{
    const double ms = q->sprung_mass_kg, mus = q->unsprung_mass_kg;
    const double ks = q->spring_rate_n_per_m, kt = q->tire_rate_n_per_m;
    const double cs = q->damping_n_s_per_m, ct = q->tire_damping_n_s_per_m;
    const double A[16] = {
        0, 0, 1, 0,
        0, 0, 0, 1,
        -ks / ms, ks / ms, -cs / ms, cs / ms,
        ks / mus, -(ks + kt) / mus, cs / mus, -(cs + ct) / mus,
    };
    m->q = *q;
    m->h = h;
    for (int i = 0; i < 16; i++)
        m->A[i] = A[i];
    /* An ideal step through the tire damper is an impulse ct h on the wheel at t = 0+. */
    m->e0[0] = -h;
    m->e0[1] = -h;
    m->e0[2] = 0.0;
    m->e0[3] = ct * h / mus;
}

static int state_at(const step_model *m, double t, double x[4])
{
    fr_gsl_quiet();
    double At[16], eAt[16];
    for (int i = 0; i < 16; i++)
        At[i] = m->A[i] * t;
    gsl_matrix_const_view a = gsl_matrix_const_view_array(At, 4, 4);
    gsl_matrix_view ea = gsl_matrix_view_array(eAt, 4, 4);
    int rc = gsl_linalg_exponential_ss(&a.matrix, &ea.matrix, GSL_PREC_DOUBLE);
    for (int i = 0; i < 4; i++) {
        double s = 0.0;
        for (int j = 0; j < 4; j++)
            s += eAt[i * 4 + j] * m->e0[j];
        x[i] = s + (i < 2 ? m->h : 0.0);
    }
    return rc;
}

static double sprung_accel(const step_model *m, const double x[4])
{
    const fr_quarter_car *q = &m->q;
    return (-q->spring_rate_n_per_m * (x[0] - x[1]) - q->damping_n_s_per_m * (x[2] - x[3])) /
           q->sprung_mass_kg;
}

static double neg_abs_accel(double t, void *p)
{
    const step_model *m = p;
    double x[4];
    state_at(m, t, x);
    return -fabs(sprung_accel(m, x));
}

static fr_status check_step(const fr_quarter_car *q, double step_m, fr_error *err)
{
    fr_status st = fr_quarter_validate(q, err);
    if (st != FR_OK)
        return st;
    if (!isfinite(step_m))
        return fr_error_set(err, FR_ERR_INPUT, "step height must be finite");
    return FR_OK;
}

fr_status fr_quarter_step_accel(const fr_quarter_car *q, double step_m, const double *t_s,
                                size_t n, double *accel_out, fr_error *err)
{
    fr_status st = check_step(q, step_m, err);
    if (st != FR_OK)
        return st;
    step_model m;
    build_model(q, step_m, &m);
    for (size_t i = 0; i < n; i++) {
        double x[4];
        if (!isfinite(t_s[i]) || t_s[i] < 0.0)
            return fr_error_set(err, FR_ERR_INPUT, "step response: times must be >= 0");
        state_at(&m, t_s[i], x);
        accel_out[i] = sprung_accel(&m, x);
    }
    return FR_OK;
}

fr_status fr_quarter_step_shock(const fr_quarter_car *q, double step_m, double duration_s,
                                fr_step_shock *out, fr_error *err)
{
    fr_status st = check_step(q, step_m, err);
    if (st != FR_OK)
        return st;
    fr_quarter_freqs f;
    fr_quarter_frequencies(q, &f, NULL);
    if (!(duration_s > 0.0))
        duration_s = 4.0 / f.sprung_eigen_hz;
    step_model m;
    build_model(q, step_m, &m);

    /* March with the one-step transition matrix Phi = e^{A dt} (exact discretisation). */
    /* 400 samples per wheel-hop period, fewer (down to 20, the peak is then refined on the
     * exact solution) when that would take more than 2000000 steps. The count is kept in
     * double until it is known to fit: a 1e140 Hz wheel hop would overflow size_t. */
    if (!(f.hop_eigen_hz > 0.0 && isfinite(f.hop_eigen_hz) && isfinite(f.sprung_eigen_hz)))
        return fr_error_set(err, FR_ERR_NUMERIC,
                            "road shock: the natural frequencies cannot be resolved; check "
                            "sprung_mass, unsprung_mass, spring_rate and tire_rate");
    enum { MAX_STEPS = 2000000 };
    const double dt = fmax(1.0 / (400.0 * f.hop_eigen_hz), duration_s / MAX_STEPS);
    if (!(dt <= 1.0 / (20.0 * f.hop_eigen_hz)))
        return fr_error_set(err, FR_ERR_LIMIT,
                            "road shock: %g s at 20 or more samples per wheel-hop period "
                            "(%g Hz, from unsprung_mass and tire_rate) needs more than %d "
                            "steps; check unsprung_mass, tire_rate and sprung_mass",
                            duration_s, f.hop_eigen_hz, MAX_STEPS);
    const double steps_d = ceil(duration_s / dt);
    const size_t steps = (size_t)steps_d;
    fr_gsl_quiet();
    double Adt[16], Phi[16];
    for (int i = 0; i < 16; i++)
        Adt[i] = m.A[i] * dt;
    gsl_matrix_const_view a = gsl_matrix_const_view_array(Adt, 4, 4);
    gsl_matrix_view ph = gsl_matrix_view_array(Phi, 4, 4);
    if (gsl_linalg_exponential_ss(&a.matrix, &ph.matrix, GSL_PREC_DOUBLE) != GSL_SUCCESS)
        return fr_error_set(err, FR_ERR_NUMERIC, "step response: matrix exponential failed");

    const double kt = q->tire_rate_n_per_m, ct = q->tire_damping_n_s_per_m;
    double e[4] = {m.e0[0], m.e0[1], m.e0[2], m.e0[3]};
    double best = -1.0, best_t = 0.0, max_zs = -INFINITY, max_tire = 0.0;
    for (size_t k = 0; k <= steps; k++) {
        double x[4] = {e[0] + step_m, e[1] + step_m, e[2], e[3]};
        double a_s = fabs(sprung_accel(&m, x));
        if (a_s > best) {
            best = a_s;
            best_t = (double)k * dt;
        }
        if (x[0] > max_zs)
            max_zs = x[0];
        double tire = fabs(kt * (step_m - x[1]) - ct * x[3]);
        if (k > 0 && tire > max_tire)
            max_tire = tire;
        double nx[4];
        for (int i = 0; i < 4; i++) {
            nx[i] = 0.0;
            for (int j = 0; j < 4; j++)
                nx[i] += Phi[i * 4 + j] * e[j];
        }
        for (int i = 0; i < 4; i++)
            e[i] = nx[i];
    }

    /* Refine the peak inside its grid cell neighbourhood. */
    double lo = best_t - dt, hi = best_t + dt;
    if (lo < 0.0)
        lo = 0.0;
    if (best_t > lo && best_t < hi) {
        fr_gsl_quiet();
        gsl_min_fminimizer *mz = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
        gsl_function fn = {neg_abs_accel, &m};
        if (mz && gsl_min_fminimizer_set(mz, &fn, best_t, lo, hi) == GSL_SUCCESS) {
            for (int it = 0; it < 100; it++) {
                gsl_min_fminimizer_iterate(mz);
                double a0 = gsl_min_fminimizer_x_lower(mz), b0 = gsl_min_fminimizer_x_upper(mz);
                if (gsl_min_test_interval(a0, b0, 1e-12, 0.0) == GSL_SUCCESS)
                    break;
            }
            double tm = gsl_min_fminimizer_x_minimum(mz);
            double v = -neg_abs_accel(tm, &m);
            if (v > best) {
                best = v;
                best_t = tm;
            }
        }
        gsl_min_fminimizer_free(mz);
    }

    out->course_accel_m_per_s2 = q->spring_rate_n_per_m * fabs(step_m) / q->sprung_mass_kg;
    out->peak_accel_m_per_s2 = best;
    out->peak_time_s = best_t;
    out->peak_sprung_disp_m = max_zs;
    out->peak_tire_force_n = max_tire;
    return FR_OK;
}
