/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/olley.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gsl_quiet.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include "flatride/damping.h"
#include "flatride/multidof.h"
#include "flatride/pitch.h"
#include "flatride/unit_constants.h"
#include "response_lti.h"

/* The sign in front of the second term of z(tau) (olley.h): - with spring and damper, whose
 * damper kicks the body up at once, + with the spring only, which starts it at rest. The two
 * inputs differ in nothing else. */
static double second_term_sign(int spring_only)
{
    return spring_only ? 1.0 : -1.0;
}

double fr_olley_step_response(double h, double freq_hz, double zeta, double tau,
                              int spring_only)
{
    if (tau < 0.0)
        return 0.0;
    const double sign = second_term_sign(spring_only);
    double w = FR_TWO_PI * freq_hz;
    double decay = exp(-zeta * w * tau);
    if (zeta < 1.0 - 1e-9) {
        double wd = fr_damped_frequency(w, zeta);
        return h * (1.0 - decay * (cos(wd * tau) + sign * (zeta * w / wd) * sin(wd * tau)));
    }
    if (zeta <= 1.0 + 1e-9)
        return h * (1.0 - decay * (1.0 + sign * w * tau));
    /* overdamped: the hyperbolic twin, sqrt(zeta^2 - 1) in place of sqrt(1 - zeta^2) */
    double wd = w * sqrt(zeta * zeta - 1.0);
    return h * (1.0 - decay * (cosh(wd * tau) + sign * (zeta * w / wd) * sinh(wd * tau)));
}

void fr_olley_trace_free(fr_olley_trace *tr)
{
    if (!tr)
        return;
    free(tr->t_s);
    free(tr->zf_m);
    free(tr->zr_m);
    free(tr->dz_m);
    free(tr->theta_rad);
    memset(tr, 0, sizeof *tr);
}

static fr_status check_cfg(const fr_olley_config *c, fr_error *err)
{
    if (!c)
        return fr_error_set(err, FR_ERR_INPUT, "flat ride: no configuration");
    if (!isfinite(c->speed_m_per_s) || !(c->speed_m_per_s > 0.0))
        return fr_error_set(err, FR_ERR_INPUT, "flat ride: speed must be > 0 (got %g m/s)",
                            c->speed_m_per_s);
    if (!isfinite(c->bump_m) || c->bump_m == 0.0)
        return fr_error_set(err, FR_ERR_INPUT, "flat ride: bump height must be non-zero");
    if (!isfinite(c->duration_s) || !(c->duration_s > 0.0) || !isfinite(c->dt_s) ||
        !(c->dt_s > 0.0) || c->duration_s / c->dt_s > 1e7)
        return fr_error_set(err, FR_ERR_INPUT,
                            "flat ride: need duration > 0 and 0 < dt with at most 1e7 samples "
                            "(duration %g s, dt %g s)",
                            c->duration_s, c->dt_s);
    return FR_OK;
}

fr_status fr_olley_own_ratio(const fr_pitch_plane *p, double *ff, double *fr, double *ratio,
                             fr_error *err)
{
    fr_pitch_result r;
    fr_status st = fr_pitch_analyse(p, &r, err);
    if (st != FR_OK)
        return st;
    if (ff)
        *ff = r.front_end_hz;
    if (fr)
        *fr = r.rear_end_hz;
    if (ratio)
        *ratio = r.front_end_hz / r.rear_end_hz;
    return FR_OK;
}

fr_status fr_olley_window_residual(const fr_pitch_plane *p, const fr_olley_config *cfg,
                                   double *residual, fr_error *err)
{
    fr_status st = check_cfg(cfg, err);
    double ff, fr;
    if (st == FR_OK)
        st = fr_olley_own_ratio(p, &ff, &fr, NULL, err);
    if (st != FR_OK)
        return st;
    const double lag = (p->cg_to_front_m + p->cg_to_rear_m) / cfg->speed_m_per_s;
    const double tau_r = fmax(cfg->duration_s - lag, 0.0);
    const double left_f = exp(-p->front_damping_ratio * FR_TWO_PI * ff * cfg->duration_s);
    const double left_r = exp(-p->rear_damping_ratio * FR_TWO_PI * fr * tau_r);
    *residual = fmax(left_f, left_r);
    return FR_OK;
}

typedef struct ends {
    double ff, fr, zf, zr, l, lag;
    size_t n;
} ends;

static fr_status setup(const fr_pitch_plane *p, const fr_olley_config *cfg, double ratio, ends *e,
                       fr_error *err)
{
    fr_status st = check_cfg(cfg, err);
    if (st != FR_OK)
        return st;
    double ff, fr, own;
    st = fr_olley_own_ratio(p, &ff, &fr, &own, err);
    if (st != FR_OK)
        return st;
    if (!isfinite(ratio))
        return fr_error_set(err, FR_ERR_INPUT, "flat ride: frequency ratio is not finite");
    if (ratio > 0.0) {
        double mean = 0.5 * (ff + fr);
        ff = 2.0 * mean * ratio / (1.0 + ratio);
        fr = 2.0 * mean / (1.0 + ratio);
    }
    e->ff = ff;
    e->fr = fr;
    e->zf = p->front_damping_ratio;
    e->zr = p->rear_damping_ratio;
    e->l = p->cg_to_front_m + p->cg_to_rear_m;
    e->lag = e->l / cfg->speed_m_per_s;
    e->n = (size_t)ceil(cfg->duration_s / cfg->dt_s - 1e-9);
    if (e->n < 2)
        e->n = 2;
    return FR_OK;
}

/* One underdamped end's step response at t_k = t0 + k dt by a decaying, rotating phasor:
 * one complex multiplication per sample instead of exp, cos and sin. The optimum-ratio
 * search evaluates thousands of samples hundreds of times, so this is its whole cost. */
typedef struct step_phasor {
    double re, im;       /* e^{-zeta w t} (cos wd t, sin wd t) at the current sample */
    double c_re, c_im;   /* the same over one dt: the factor between samples */
    double k, h;         /* zeta w / wd, bump height */
} step_phasor;

static step_phasor phasor_start(double h, double freq_hz, double zeta, double t0, double dt,
                                int spring_only)
{
    double w = FR_TWO_PI * freq_hz, wd = fr_damped_frequency(w, zeta);
    double d0 = exp(-zeta * w * t0), d1 = exp(-zeta * w * dt);
    /* z = h (1 - (re - k im)): k carries the second term's sign (second_term_sign) */
    const double k = -second_term_sign(spring_only) * zeta * w / wd;
    return (step_phasor){d0 * cos(wd * t0), d0 * sin(wd * t0), d1 * cos(wd * dt),
                         d1 * sin(wd * dt), k, h};
}

/* One end's response with the input the configuration names. */
static double end_response(const fr_olley_config *cfg, double freq_hz, double zeta, double tau)
{
    return fr_olley_step_response(cfg->bump_m, freq_hz, zeta, tau, cfg->spring_only);
}

static double phasor_next(step_phasor *p)
{
    double z = p->h * (1.0 - (p->re - p->k * p->im));
    double re = p->re * p->c_re - p->im * p->c_im;
    p->im = p->re * p->c_im + p->im * p->c_re;
    p->re = re;
    return z;
}

static double rms_fast(const ends *e, const fr_olley_config *cfg)
{
    const double dt = cfg->dt_s;
    /* first sample at or after the rear hit, by the same test the direct formula uses */
    size_t kr = 0;
    while (kr < e->n && (double)kr * dt - e->lag < 0.0)
        kr++;
    step_phasor front = phasor_start(cfg->bump_m, e->ff, e->zf, 0.0, dt, cfg->spring_only);
    step_phasor rear = phasor_start(cfg->bump_m, e->fr, e->zr, (double)kr * dt - e->lag, dt,
                                    cfg->spring_only);
    double acc = 0.0;
    for (size_t k = 0; k < e->n; k++) {
        double zf = phasor_next(&front);
        double zr = k >= kr ? phasor_next(&rear) : 0.0;
        double th = (zf - zr) / e->l;
        acc += th * th;
    }
    return sqrt(acc / (double)e->n);
}

static double rms_of(const ends *e, const fr_olley_config *cfg)
{
    if (e->zf < 1.0 - 1e-9 && e->zr < 1.0 - 1e-9)
        return rms_fast(e, cfg);
    double acc = 0.0;
    for (size_t k = 0; k < e->n; k++) {
        double t = (double)k * cfg->dt_s;
        double th = (end_response(cfg, e->ff, e->zf, t) -
                     end_response(cfg, e->fr, e->zr, t - e->lag)) /
                    e->l;
        acc += th * th;
    }
    return sqrt(acc / (double)e->n);
}

static fr_status alloc_trace(fr_olley_trace *out, size_t n, fr_error *err)
{
    memset(out, 0, sizeof *out);
    out->t_s = malloc(n * sizeof(double));
    out->zf_m = malloc(n * sizeof(double));
    out->zr_m = malloc(n * sizeof(double));
    out->dz_m = malloc(n * sizeof(double));
    out->theta_rad = malloc(n * sizeof(double));
    if (!out->t_s || !out->zf_m || !out->zr_m || !out->dz_m || !out->theta_rad) {
        fr_olley_trace_free(out);
        return fr_error_set(err, FR_ERR_NOMEM, "flat ride: out of memory");
    }
    out->n = n;
    return FR_OK;
}

static void finish_stats(fr_olley_trace *out)
{
    double acc = 0.0, peak = 0.0;
    for (size_t k = 0; k < out->n; k++) {
        acc += out->theta_rad[k] * out->theta_rad[k];
        if (fabs(out->theta_rad[k]) > peak)
            peak = fabs(out->theta_rad[k]);
    }
    out->rms_theta_rad = sqrt(acc / (double)out->n);
    out->peak_theta_rad = peak;
}

fr_status fr_olley_traces(const fr_pitch_plane *p, const fr_olley_config *cfg, double ratio,
                          fr_olley_trace *out, fr_error *err)
{
    ends e;
    fr_status st = setup(p, cfg, ratio, &e, err);
    if (st != FR_OK)
        return st;
    st = alloc_trace(out, e.n, err);
    if (st != FR_OK)
        return st;
    out->dt_s = cfg->dt_s;
    out->ratio = e.ff / e.fr;
    out->front_hz = e.ff;
    out->rear_hz = e.fr;
    out->lag_s = e.lag;
    for (size_t k = 0; k < e.n; k++) {
        double t = (double)k * cfg->dt_s;
        out->t_s[k] = t;
        out->zf_m[k] = end_response(cfg, e.ff, e.zf, t);
        out->zr_m[k] = end_response(cfg, e.fr, e.zr, t - e.lag);
        out->dz_m[k] = out->zf_m[k] - out->zr_m[k];
        out->theta_rad[k] = out->dz_m[k] / e.l;
    }
    finish_stats(out);
    return FR_OK;
}

fr_status fr_olley_rms_theta(const fr_pitch_plane *p, const fr_olley_config *cfg, double ratio,
                             double *rms_rad, fr_error *err)
{
    ends e;
    fr_status st = setup(p, cfg, ratio, &e, err);
    if (st != FR_OK)
        return st;
    *rms_rad = rms_of(&e, cfg);
    return FR_OK;
}

typedef struct min_ctx {
    const fr_pitch_plane *p;
    const fr_olley_config *cfg;
} min_ctx;

static double rms_at(double ratio, void *vctx)
{
    const min_ctx *c = vctx;
    ends e;
    if (setup(c->p, c->cfg, ratio, &e, NULL) != FR_OK)
        return HUGE_VAL;
    return rms_of(&e, c->cfg);
}

fr_status fr_olley_optimum_ratio(const fr_pitch_plane *p, const fr_olley_config *cfg, double lo,
                                 double hi, double *ratio_out, double *rms_out, fr_error *err)
{
    ends e;
    fr_status st = setup(p, cfg, 1.0, &e, err);
    if (st != FR_OK)
        return st;
    if (!(lo > 0.0) || !(hi > lo) || !isfinite(hi))
        return fr_error_set(err, FR_ERR_INPUT, "flat ride: ratio range must satisfy 0 < lo < hi");
    min_ctx ctx = { p, cfg };
    /* scan to bracket the global minimum: RMS theta can have several local minima */
    int steps = (int)ceil((hi - lo) / 0.01);
    if (steps < 4)
        steps = 4;
    double best = HUGE_VAL;
    int bi = 0;
    for (int i = 0; i <= steps; i++) {
        double r = lo + (hi - lo) * i / steps;
        double v = rms_at(r, &ctx);
        if (v < best) {
            best = v;
            bi = i;
        }
    }
    double x = lo + (hi - lo) * bi / steps;
    if (bi == 0 || bi == steps) { /* minimum on the boundary of the range */
        *ratio_out = x;
        if (rms_out)
            *rms_out = best;
        return FR_OK;
    }
    double a = lo + (hi - lo) * (bi - 1) / steps, b = lo + (hi - lo) * (bi + 1) / steps;
    gsl_function fn = { rms_at, &ctx };
    gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (!m)
        return fr_error_set(err, FR_ERR_NOMEM, "flat ride: out of memory");
    fr_gsl_quiet();
    int rc = gsl_min_fminimizer_set_with_values(m, &fn, x, best, a, rms_at(a, &ctx), b,
                                                rms_at(b, &ctx));
    for (int it = 0; rc == GSL_SUCCESS && it < 100; it++) {
        rc = gsl_min_fminimizer_iterate(m);
        if (rc != GSL_SUCCESS)
            break;
        double xl = gsl_min_fminimizer_x_lower(m), xu = gsl_min_fminimizer_x_upper(m);
        if (gsl_min_test_interval(xl, xu, 1e-6, 0.0) == GSL_SUCCESS)
            break;
    }
    if (rc == GSL_SUCCESS) {
        x = gsl_min_fminimizer_x_minimum(m);
        best = gsl_min_fminimizer_f_minimum(m);
    }
    gsl_min_fminimizer_free(m);
    if (rc != GSL_SUCCESS)
        return fr_error_set(err, FR_ERR_NUMERIC, "flat ride: the front/rear frequency ratio of least pitch cannot be "
                            "found: %s; check speed, ride_rate and damping_ratio",
                            fr_gsl_explain(rc));
    *ratio_out = x;
    if (rms_out)
        *rms_out = best;
    return FR_OK;
}

typedef struct bump_ctx {
    double h, lag;
} bump_ctx;

static void bump_input(void *vctx, double t, double *u)
{
    const bump_ctx *c = vctx;
    u[0] = t >= 0.0 ? c->h : 0.0;
    u[1] = t >= c->lag ? c->h : 0.0;
}

fr_status fr_olley_coupled(const fr_pitch_plane *p, const fr_olley_config *cfg,
                           fr_olley_trace *out, fr_error *err)
{
    ends e;
    fr_status st = setup(p, cfg, 0.0, &e, err);
    if (st != FR_OK)
        return st;
    fr_mdof_system s;
    st = fr_pitch_plane_system(p, &s, err);
    if (st != FR_OK)
        return st;
    size_t n = e.n;
    double *x = malloc(sizeof(double) * 4 * n);
    if (!x)
        return fr_error_set(err, FR_ERR_NOMEM, "flat ride: out of memory");
    bump_ctx bc = { cfg->bump_m, e.lag };
    double breaks[1] = { e.lag };
    st = fr_lti_simulate(&s, NULL, cfg->dt_s, n - 1, bump_input, &bc, breaks, 1, x, err);
    if (st == FR_OK)
        st = alloc_trace(out, n, err);
    if (st != FR_OK) {
        free(x);
        return st;
    }
    out->dt_s = cfg->dt_s;
    out->ratio = NAN;
    out->front_hz = e.ff;
    out->rear_hz = e.fr;
    out->lag_s = e.lag;
    for (size_t k = 0; k < n; k++) {
        double z = x[4 * k], th = x[4 * k + 1];
        out->t_s[k] = (double)k * cfg->dt_s;
        out->zf_m[k] = z + p->cg_to_front_m * th;
        out->zr_m[k] = z - p->cg_to_rear_m * th;
        out->dz_m[k] = out->zf_m[k] - out->zr_m[k];
        out->theta_rad[k] = th;
    }
    free(x);
    finish_stats(out);
    return FR_OK;
}
