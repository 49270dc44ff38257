/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/quarter.h - quarter-car natural frequencies, damping, road shock, design guidelines.
 *
 * Everything is SI and computed from an fr_quarter_car (flatride/model_params.h). The course's
 * successive approximations (simple, intermediate, "exact" x-factor iteration; slides 9-16) are
 * given side by side with the true 2-DOF eigenfrequencies, so a report can show that they agree.
 *
 *   fr_quarter_freqs f;
 *   if (fr_quarter_frequencies(&car, &f, &err) != FR_OK) ...;
 *   printf("%g Hz\n", f.sprung_exact_hz);
 */
#ifndef FLATRIDE_QUARTER_H
#define FLATRIDE_QUARTER_H

#include <stddef.h>

#include "flatride/damping.h"
#include "flatride/model_params.h"
#include "flatride/quantity.h"
#include "flatride/status.h"
#include "flatride/title.h"
#include "flatride/unit_constants.h" /* FR_G_M_PER_S2: W = m g */

/* FR_OK when every field of q is finite and in range (masses and rates > 0, damping >= 0);
 * otherwise FR_ERR_INPUT naming the first bad field. Every fallible call below checks it. */
fr_status fr_quarter_validate(const fr_quarter_car *q, fr_error *err);

typedef struct fr_quarter_freqs {
    /* sprung mass ("bounce") */
    double sprung_simple_hz;        /* sqrt(ks/ms)/2pi: tire rigid */
    double sprung_intermediate_hz;  /* ks and kt in series: sqrt(kcs/ms)/2pi */
    double sprung_exact_hz;         /* course x-factor: sqrt(kt x/mus)/2pi */
    double sprung_eigen_hz;         /* lower root of the 2-DOF characteristic quartic */
    double x_factor;                /* converged x of x <- (mus/ms) ks(1-x)/(ks+kt(1-x)) */
    int x_iterations;               /* iterations the x-factor took to 1e-14 */
    /* unsprung mass ("wheel hop") */
    double hop_tire_hz;             /* sqrt(kt/mus)/2pi: body fixed, suspension ignored */
    double hop_parallel_hz;         /* sqrt((ks+kt)/mus)/2pi: body fixed */
    double hop_eigen_hz;            /* upper root of the 2-DOF quartic (exact) */
    /* static */
    double ride_rate_n_per_m;       /* ks kt/(ks+kt) */
    double static_deflection_m;     /* ms g/ks: the suspension's static deflection */
    double static_deflection_total_m; /* ms g/RR: spring and tire together */
} fr_quarter_freqs;

fr_status fr_quarter_frequencies(const fr_quarter_car *q, fr_quarter_freqs *out, fr_error *err);

/* The course x-factor iteration alone (slides 15-16), from x = 0, to |dx| < 1e-14. Returns the
 * converged x (in (0, 1)) and stores the iteration count in *iterations (may be NULL). */
double fr_quarter_x_factor(const fr_quarter_car *q, int *iterations);

/* Both 2-DOF undamped eigenfrequencies: roots in w^2 of
 * ms mus w^4 - (ms (ks+kt) + mus ks) w^2 + ks kt = 0 (ct, cs ignored). */
void fr_quarter_eigen_hz(const fr_quarter_car *q, double *low_hz, double *high_hz);

/* ---- damping (slides 17-22); c <-> zeta itself is in flatride/damping.h ---- */
/* Slide 22: the sprung mass sees the suspension and tire dampers in series, the unsprung mass
 * in parallel. Series: cs ct/(cs + ct), continuous down to 0 when either damper is 0 (no tire
 * damper passes no damping force in series: the tire spring alone carries the load). */
double fr_damper_series(double cs_n_s_per_m, double ct_n_s_per_m);
double fr_damper_parallel(double cs_n_s_per_m, double ct_n_s_per_m);
/* The suspension damping ratio of the corner: cs / (2 sqrt(ks ms)). */
double fr_quarter_damping_ratio(const fr_quarter_car *q);
/* Copy of q with cs set for damping ratio zeta on ks, ms. */
fr_quarter_car fr_quarter_with_damping_ratio(const fr_quarter_car *q, double zeta);

/* ---- road shock: a step of height h (slides 23-25) ---- */
typedef struct fr_step_shock {
    double course_accel_m_per_s2;   /* 1-DOF: amax = (2 pi fs)^2 h = ks h/ms */
    double peak_accel_m_per_s2;     /* 2-DOF linear model: max |zs''| after the step */
    double peak_time_s;             /* when it occurs */
    double peak_sprung_disp_m;      /* max zs (overshoot above h included) */
    double peak_tire_force_n;       /* max |kt (zr - zu) + ct (zr' - zu')| dynamic tire load */
} fr_step_shock;

/* The 2-DOF response is exact: x(t) = x_ss + e^{A t} (x0 - x_ss) with GSL's matrix
 * exponential; the peak is found on a grid of 1/400 wheel-hop period over duration_s and then
 * refined with Brent minimisation. A tire damper passes the step as an impulse on the wheel.
 * duration_s <= 0 picks 4 sprung periods. */
fr_status fr_quarter_step_shock(const fr_quarter_car *q, double step_m, double duration_s,
                                fr_step_shock *out, fr_error *err);

/* Sprung acceleration [m/s^2] at the given times after a road step of step_m (same model). */
fr_status fr_quarter_step_accel(const fr_quarter_car *q, double step_m, const double *t_s,
                                size_t n, double *accel_out, fr_error *err);

/* ---- design guidelines (course): pass/fail with the numbers ---- */
typedef struct fr_guideline {
    const char *name;        /* "sprung frequency", ... */
    const fr_quantity *quantity; /* what value/low/high are (its SI unit, display kind) */
    double value, low, high; /* pass = low <= value <= high; high INFINITY: no upper limit */
    int pass;
    fr_title rule;           /* the rule as a reader checks it, its sources as references
                              * (fr_title_compose) */
} fr_guideline;

enum { FR_QUARTER_GUIDELINE_COUNT = 3 };
/* out[0]: sprung frequency (2-DOF) in 1.0-1.5 Hz; out[1]: wheel hop (2-DOF) "about 10 Hz",
 * accepted 8-15 Hz; out[2]: suspension static deflection ms g/ks at least 5 in (seed 001: it
 * "should exceed roughly 6 inches"; seed 004: "around 5-6 in" for highway cars; neither sets
 * an upper limit, so a softer car does not fail it). */
fr_status fr_quarter_guidelines(const fr_quarter_car *q, fr_guideline out[FR_QUARTER_GUIDELINE_COUNT],
                                fr_error *err);

/* ---- the course's quantities one step from the ones above (quarter_course.c) ---- */

/* One mode of the damped 2-DOF quarter car: the eigenvalues lambda of
 * det(M s^2 + C s + K) = 0 (the quartic
 * (ms s^2 + cs s + ks)(mus s^2 + (cs+ct) s + ks+kt) - (cs s + ks)^2), one per conjugate pair.
 * An overdamped mode (two real roots r1, r2) has freq_damped_hz = 0, |lambda| = sqrt(r1 r2)
 * and zeta = -(r1 + r2)/(2 sqrt(r1 r2)). */
typedef struct fr_quarter_damped_mode {
    double re_per_s, im_rad_s;   /* lambda of the underdamped pair (Im >= 0); NaN when overdamped */
    double freq_damped_hz;       /* Im(lambda)/2pi: the frequency the mass rings at */
    double freq_undamped_hz;     /* |lambda|/2pi: the undamped-equivalent frequency */
    double damping_ratio;        /* modal zeta = -Re(lambda)/|lambda| */
} fr_quarter_damped_mode;

/* modes[0] the body ("sprung") mode, modes[1] the wheel-hop mode, by |lambda|. For the
 * course car: 1.18 Hz damped, zeta 0.28, and 13.1 Hz. This is not fn sqrt(1 - zeta^2) of the
 * 1-DOF body (1.162 Hz): the modal zeta is the 2-DOF one, not cs/(2 sqrt(ks ms)). */
fr_status fr_quarter_damped_modes(const fr_quarter_car *q, fr_quarter_damped_mode modes[2],
                                  fr_error *err);

/* Both roots of the x-factor equation (slides 15-16) written as a quadratic:
 * ms kt x^2 - (ms (ks+kt) + mus ks) x + mus ks = 0. x_ride (< 1) is the root the course's
 * iteration converges to, sqrt(kt x_ride/mus)/2pi = the body frequency; x_hop (> 1) is the
 * wheel-hop branch, sqrt(kt x_hop/mus)/2pi = the wheel-hop frequency. */
void fr_quarter_x_factor_roots(const fr_quarter_car *q, double *x_ride, double *x_hop);

/* Supremum over all t >= 0 of |zs''| after a step h with the dampers removed: the two modes
 * never decay, zs''(t) = A (cos w1 t - cos w2 t) with A = h w1^2 w2^2/(w2^2 - w1^2), so the
 * supremum is 2 |A| (approached, reached only when w2/w1 is rational). Any finite window gives
 * a value <= this. */
double fr_quarter_shock_undamped_sup(const fr_quarter_car *q, double step_m);

/* The course's road shock with the series ride rate in place of the spring rate:
 * amax = kcs h/ms, kcs = ks kt/(ks+kt). */
double fr_quarter_shock_ride_rate(const fr_quarter_car *q, double step_m);

/* Design rules of the course (slide 10: "1 Hz", "6 in" static deflection), 1-DOF on rate k:
 * static deflection for a frequency d = g/(2 pi f)^2; the sprung mass that gives frequency f,
 * ms = k/(2 pi f)^2; the sprung mass that gives static deflection d, ms = k d/g; and the
 * frequency of a static deflection, sqrt(g/d)/2pi. */
double fr_design_static_deflection_m(double freq_hz);
double fr_design_mass_for_freq_kg(double rate_n_per_m, double freq_hz);
double fr_design_mass_for_deflection_kg(double rate_n_per_m, double deflection_m);
double fr_design_freq_for_deflection_hz(double deflection_m);

#endif
