/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The course quantities one step from the basic quarter-car ones: damped 2-DOF modes (quartic
 * roots vs the state-space eigen-solver), both x-factor roots, the undamped road-shock
 * supremum (closed form vs the time march), the shock on the ride rate and the design rules
 * (seed 004's printed payload limits). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>

#include "flatride/multidof.h"
#include "flatride/olley.h"
#include "flatride/pitch.h"
#include "flatride/response.h"
#include "flatride/road.h"
#include "flatride/quarter.h"
#include "quarter_fixtures.h"

/* The quartic's roots against GSL's nonsymmetric eigen-solver on the 4x4 state matrix
 * (fr_mdof_modes), for the course car, the Clio and a car with tire damping. */
static void damped_modes_match_state_space(void **state)
{
    (void)state;
    fr_quarter_car cars[3] = {qf_course_car(), qf_clio(), qf_course_car()};
    cars[2].tire_damping_n_s_per_m = 0.1 * cars[2].damping_n_s_per_m;
    for (int c = 0; c < 3; c++) {
        fr_quarter_damped_mode m[2];
        assert_int_equal(fr_quarter_damped_modes(&cars[c], m, NULL), FR_OK);
        fr_mdof_system s;
        assert_int_equal(fr_quarter_car_system(&cars[c], &s, NULL), FR_OK);
        fr_mode um[FR_MDOF_MAX_DOF];
        fr_damped_mode dm[2 * FR_MDOF_MAX_DOF];
        int nd = 0;
        assert_int_equal(fr_mdof_modes(&s, um, dm, &nd, NULL), FR_OK);
        assert_int_equal(nd, 2);
        for (int i = 0; i < 2; i++) {
            qf_rel(m[i].freq_damped_hz, dm[i].freq_im_hz, 1e-9, "Im(lambda)/2pi");
            qf_rel(m[i].freq_undamped_hz, dm[i].freq_abs_hz, 1e-9, "|lambda|/2pi");
            qf_rel(m[i].damping_ratio, dm[i].damping_ratio, 1e-8, "modal zeta");
            qf_rel(m[i].freq_damped_hz,
                   m[i].freq_undamped_hz * sqrt(1.0 - m[i].damping_ratio * m[i].damping_ratio),
                   1e-12, "fd = |lambda| sqrt(1 - zeta^2) within a mode");
        }
    }
}

/* Course car: about 1.18 Hz with zeta 0.28 and 13.1 Hz; not the 1-DOF 1.162 Hz. */
static void course_car_damped_modes(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    fr_quarter_damped_mode m[2];
    assert_int_equal(fr_quarter_damped_modes(&q, m, NULL), FR_OK);
    qf_near(m[0].freq_damped_hz, 1.18, 0.005, "body damped 1.18 Hz");
    qf_near(m[0].damping_ratio, 0.28, 0.005, "body modal zeta 0.28");
    qf_near(m[1].freq_damped_hz, 13.1, 0.05, "wheel hop damped 13.1 Hz");
    fr_quarter_freqs f;
    assert_int_equal(fr_quarter_frequencies(&q, &f, NULL), FR_OK);
    const double one_dof = fr_damped_frequency(f.sprung_eigen_hz, 0.3);
    qf_near(one_dof, 1.162, 0.0005, "1-DOF fn sqrt(1 - zeta^2)");
    assert_true(fabs(m[0].freq_damped_hz - one_dof) > 0.01);
    /* Vieta: the product of the four roots is ks kt/(ms mus), whatever the damping. */
    const double w1 = 2 * M_PI * m[0].freq_undamped_hz, w2 = 2 * M_PI * m[1].freq_undamped_hz;
    qf_rel(pow(w1 * w2, 2),
           q.spring_rate_n_per_m * q.tire_rate_n_per_m / (q.sprung_mass_kg * q.unsprung_mass_kg),
           1e-10, "product of roots");
}

/* Limits: no damping gives the undamped eigenfrequencies and zeta 0; heavy damping makes the
 * body mode overdamped (a real pair, damped frequency 0, zeta > 1) and Vieta still holds. */
static void damped_modes_limits(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    q.damping_n_s_per_m = 0.0;
    fr_quarter_damped_mode m[2];
    assert_int_equal(fr_quarter_damped_modes(&q, m, NULL), FR_OK);
    double lo, hi;
    fr_quarter_eigen_hz(&q, &lo, &hi);
    qf_rel(m[0].freq_damped_hz, lo, 1e-10, "undamped body");
    qf_rel(m[1].freq_damped_hz, hi, 1e-10, "undamped hop");
    qf_near(m[0].damping_ratio, 0.0, 1e-9, "zeta 0");
    fr_quarter_car h = fr_quarter_with_damping_ratio(&q, 1.9);
    assert_int_equal(fr_quarter_damped_modes(&h, m, NULL), FR_OK);
    qf_near(m[0].freq_damped_hz, 0.0, 0.0, "overdamped body rings at 0 Hz");
    assert_true(m[0].damping_ratio > 1.0);
    assert_true(m[1].freq_damped_hz > 1.0);
    const double w1 = 2 * M_PI * m[0].freq_undamped_hz, w2 = 2 * M_PI * m[1].freq_undamped_hz;
    qf_rel(pow(w1 * w2, 2),
           h.spring_rate_n_per_m * h.tire_rate_n_per_m / (h.sprung_mass_kg * h.unsprung_mass_kg),
           1e-9, "product of roots, overdamped");
    q.sprung_mass_kg = -1.0;
    assert_int_equal(fr_quarter_damped_modes(&q, m, NULL), FR_ERR_INPUT);
}

/* Both x-factor roots: the small one is the iteration's, the large one gives the wheel hop. */
static void x_factor_both_roots(void **state)
{
    (void)state;
    fr_quarter_car cars[2] = {qf_course_car(), qf_clio()};
    for (int c = 0; c < 2; c++) {
        const fr_quarter_car *q = &cars[c];
        double xr, xh;
        fr_quarter_x_factor_roots(q, &xr, &xh);
        qf_rel(xr, fr_quarter_x_factor(q, NULL), 1e-10, "ride root = iteration");
        assert_true(xr < 1.0 && xh > 1.0);
        double lo, hi;
        fr_quarter_eigen_hz(q, &lo, &hi);
        qf_rel(sqrt(q->tire_rate_n_per_m * xh / q->unsprung_mass_kg) / (2 * M_PI), hi, 1e-10,
               "hop root gives the wheel-hop frequency");
        /* each root satisfies the fixed-point form x = (mus/ms) ks (1-x)/(ks + kt (1-x)) */
        const double ms = q->sprung_mass_kg, mus = q->unsprung_mass_kg;
        const double ks = q->spring_rate_n_per_m, kt = q->tire_rate_n_per_m;
        qf_rel(xh, (mus / ms) * ks * (1 - xh) / (ks + kt * (1 - xh)), 1e-10, "fixed point");
    }
}

/* The undamped supremum bounds every window and is approached by a long one. */
static void undamped_shock_supremum(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    q.damping_n_s_per_m = 0.0;
    const double h = 2 * QF_IN_M, sup = fr_quarter_shock_undamped_sup(&q, h);
    /* in course units: 2 h w1^2 w2^2/(w2^2 - w1^2) = 236 in/s^2 */
    qf_near(sup / QF_IN_M, 236.3, 0.2, "sup in/s^2");
    fr_step_shock short_w, long_w;
    assert_int_equal(fr_quarter_step_shock(&q, h, 0.0, &short_w, NULL), FR_OK);
    assert_int_equal(fr_quarter_step_shock(&q, h, 60.0, &long_w, NULL), FR_OK);
    assert_true(short_w.peak_accel_m_per_s2 <= sup * (1 + 1e-9));
    assert_true(long_w.peak_accel_m_per_s2 <= sup * (1 + 1e-9));
    assert_true(long_w.peak_accel_m_per_s2 >= short_w.peak_accel_m_per_s2);
    qf_rel(long_w.peak_accel_m_per_s2, sup, 2e-3, "60 s window approaches the sup");
}

/* Road shock on the ride rate, and the design rules with seed 004's printed limits. */
static void shock_ride_rate_and_design_rules(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    const double h = 2 * QF_IN_M;
    qf_near(fr_quarter_shock_ride_rate(&q, h) / QF_IN_M, 111.799 * 2 / 1.907, 0.01,
            "kcs h/ms in/s^2");
    assert_true(fr_quarter_shock_ride_rate(&q, h) < q.spring_rate_n_per_m * h / q.sprung_mass_kg);
    qf_near(fr_design_static_deflection_m(1.0) / QF_IN_M, 9.78, 0.005, "1 Hz -> 9.78 in");
    qf_near(fr_design_freq_for_deflection_hz(6 * QF_IN_M), 1.277, 0.0005, "6 in -> 1.277 Hz");
    qf_rel(fr_design_freq_for_deflection_hz(fr_design_static_deflection_m(1.3)), 1.3, 1e-12,
           "round trip");
    /* seed 004 s.4.5: Ks 14900 N/m carries 377 kg at 1 Hz, 231.5 kg at 6 in */
    qf_near(fr_design_mass_for_freq_kg(14900.0, 1.0), 377.0, 0.5, "Ms for 1 Hz");
    qf_near(fr_design_mass_for_deflection_kg(14900.0, 6 * QF_IN_M), 231.5, 0.1, "Ms for 6 in");
    fr_quarter_car c = q;
    c.sprung_mass_kg = fr_design_mass_for_freq_kg(q.spring_rate_n_per_m, 1.1);
    fr_quarter_freqs f;
    assert_int_equal(fr_quarter_frequencies(&c, &f, NULL), FR_OK);
    qf_rel(f.sprung_simple_hz, 1.1, 1e-12, "mass for a frequency gives it");
}

static double road_accel(double f, void *p)
{
    const fr_road_psd *r = p;
    return fr_road_accel_psd(r, 25.0, f);
}

/* The road-input acceleration RMS in closed form against adaptive quadrature of Ga(f), for
 * Gillespie, ISO (w = 2), a steeper waviness and the logarithmic case w = 5. */
static void road_accel_rms_vs_quadrature(void **state)
{
    (void)state;
    fr_road_psd roads[5] = {fr_road_gillespie_ft(FR_GILLESPIE_G0_ROUGH_FT, 0.05),
                            fr_road_iso8608(2), fr_road_iso8608(3), fr_road_iso8608(1),
                            fr_road_class_preset(FR_ROAD_PRESET_LMV_THESIS, 4, 2.5)};
    roads[2].waviness = 3.0;
    roads[3].waviness = 5.0;
    const double bands[2][2] = {{0.5, 80.0}, {0.5, 25.0}};
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
    for (int r = 0; r < 5; r++)
        for (int b = 0; b < 2; b++) {
            gsl_function fn = {road_accel, &roads[r]};
            double ms = 0, abserr = 0;
            assert_int_equal(gsl_integration_qag(&fn, bands[b][0], bands[b][1], 0.0, 1e-11,
                                                 1000, GSL_INTEG_GAUSS61, ws, &ms, &abserr),
                             0);
            double rms = 0;
            assert_int_equal(fr_road_accel_rms_band(&roads[r], 25.0, bands[b][0], bands[b][1],
                                                    &rms, NULL),
                             FR_OK);
            qf_rel(rms, sqrt(ms), 1e-9, "closed form vs quadrature");
        }
    gsl_integration_workspace_free(ws);
    double rms;
    assert_int_equal(fr_road_accel_rms_band(&roads[0], 25.0, 25.0, 0.5, &rms, NULL),
                     FR_ERR_INPUT);
    assert_int_equal(fr_road_accel_rms_band(&roads[0], 0.0, 0.5, 25.0, &rms, NULL),
                     FR_ERR_INPUT);
}

/* A half car with identical ends (lf = lr, same rates and wheels) hit under both wheels at
 * once is a pure bounce: no pitch, and the body moves as the quarter car with ms = M/4 (the
 * half car lumps two wheels per axle). With the rear delayed by l/V it pitches, and the rear
 * peaks come after the lag. Each peak time is a sample at which the series has its metric. */
static void half_car_wheel_timing(void **state)
{
    (void)state;
    fr_full_car c = {0};
    c.sprung_mass_kg = 1200;
    c.pitch_inertia_kg_m2 = 1500;
    c.roll_inertia_kg_m2 = 400;
    c.cg_to_front_m = c.cg_to_rear_m = 1.3;
    c.half_track_front_m = c.half_track_rear_m = 0.75;
    c.spring_front_n_per_m = c.spring_rear_n_per_m = 20000;
    c.damper_front_n_s_per_m = c.damper_rear_n_s_per_m = 1500;
    c.tire_rate_front_n_per_m = c.tire_rate_rear_n_per_m = 180000;
    c.unsprung_front_kg = c.unsprung_rear_kg = 40;
    fr_quarter_car q = {0};
    q.sprung_mass_kg = 300;
    q.unsprung_mass_kg = 40;
    q.spring_rate_n_per_m = 20000;
    q.tire_rate_n_per_m = 180000;
    q.damping_n_s_per_m = 1500;
    fr_road_input in = {.kind = FR_ROAD_STEP, .height_m = 0.05, .speed_m_per_s = 10.0,
                        .simultaneous = 1};
    fr_response_config cfg = {.duration_s = 2.0, .dt_s = 1e-3};
    fr_response rh, rq, rd;
    assert_int_equal(fr_response_half(&c, &in, &cfg, &rh, NULL), FR_OK);
    assert_int_equal(fr_response_quarter(&q, &in, &cfg, &rq, NULL), FR_OK);
    for (size_t k = 0; k < rh.n; k++) {
        qf_near(rh.pitch_rad[k], 0.0, 1e-12, "no pitch");
        qf_near(rh.sprung_m[k], rq.sprung_m[k], 1e-9, "bounce = quarter car M/4");
    }
    in.simultaneous = 0;
    assert_int_equal(fr_response_half(&c, &in, &cfg, &rd, NULL), FR_OK);
    assert_true(rd.metrics.pitch_max_rad > 1e-3);
    fr_response_peak_times p;
    fr_response_peak_times_of(&rd, &p);
    const double lag = 2.6 / 10.0;
    assert_true(p.unsprung_max_s[1] > lag && p.tire_load_max_s[1] >= lag);
    assert_true(p.unsprung_max_s[0] < lag);
    const size_t k = (size_t)llround(p.accel_max_s / cfg.dt_s);
    qf_near(rd.accel_m_s2[k], rd.metrics.accel_max_m_s2, 0.0, "accel max at its time");
    const size_t j = (size_t)llround(p.pitch_min_s / cfg.dt_s);
    qf_near(rd.pitch_rad[j], rd.metrics.pitch_min_rad, 0.0, "pitch min at its time");
    fr_response_peak_times_of(&rq, &p);
    assert_true(isnan(p.pitch_max_s) && isnan(p.travel_max_s[1]));
    fr_response_free(&rh);
    fr_response_free(&rq);
    fr_response_free(&rd);
}

typedef struct end_1dof {
    double w, zeta, h;
} end_1dof;

/* z'' + 2 zeta w z' + w^2 z = w^2 h: the bump through the spring only */
static int spring_only_rhs(double t, const double y[], double dydt[], void *p)
{
    (void)t;
    const end_1dof *e = p;
    dydt[0] = y[1];
    dydt[1] = e->w * e->w * (e->h - y[0]) - 2.0 * e->zeta * e->w * y[1];
    return GSL_SUCCESS;
}

/* Olley's spring-only end in closed form against GSL's ODE solver (under-, critically and
 * over-damped); it differs from the spring-and-damper form by the damper's kick, the
 * impulse response h (2 zeta w/wd) e^(-zeta w t) sin wd t. */
static void olley_spring_only_vs_ode(void **state)
{
    (void)state;
    const double zetas[3] = {0.3, 1.0, 1.5}, f = 1.2, h = 0.05;
    for (int z = 0; z < 3; z++) {
        end_1dof e = {2 * M_PI * f, zetas[z], h};
        gsl_odeiv2_system sys = {spring_only_rhs, NULL, 2, &e};
        gsl_odeiv2_driver *d =
            gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-4, 1e-12, 0.0);
        double y[2] = {0.0, 0.0}, t = 0.0;
        for (int k = 1; k <= 30; k++) {
            const double tk = 0.1 * k;
            assert_int_equal(gsl_odeiv2_driver_apply(d, &t, tk, y), GSL_SUCCESS);
            qf_near(fr_olley_step_response(h, f, zetas[z], tk, 1), y[0], 1e-9,
                    "spring-only closed form vs ODE");
        }
        gsl_odeiv2_driver_free(d);
    }
    const double w = 2 * M_PI * f, zeta = 0.3, wd = w * sqrt(1 - zeta * zeta);
    for (double t = 0.0; t < 3.0; t += 0.07)
        qf_near(fr_olley_step_response(h, f, zeta, t, 0) - fr_olley_step_response(h, f, zeta, t, 1),
                h * 2 * zeta * w / wd * exp(-zeta * w * t) * sin(wd * t), 1e-12, "damper kick");
    qf_near(fr_olley_step_response(h, f, zeta, -0.1, 1), 0.0, 0.0, "before the bump");
}

/* The spring-only flat ride: the RMS search's phasor route equals the direct trace. */
static void olley_spring_only_traces(void **state)
{
    (void)state;
    fr_pitch_plane p = {0};
    p.sprung_mass_kg = 96.91 * QF_LBF_N / QF_FT_M;
    p.pitch_inertia_kg_m2 = 1130.5 * QF_LBF_N * QF_FT_M;
    p.cg_to_front_m = 4.32 * QF_FT_M;
    p.cg_to_rear_m = 4.18 * QF_FT_M;
    p.front_rate_n_per_m = 2364.0 * QF_LBF_N / QF_FT_M;
    p.rear_rate_n_per_m = 2841.6 * QF_LBF_N / QF_FT_M;
    p.front_damping_ratio = p.rear_damping_ratio = 0.3;
    fr_olley_config cfg = {.speed_m_per_s = 66.5 * 0.44704, .bump_m = 2 * 0.0254, .duration_s = 3.0,
                           .dt_s = 1e-3}; /* slide 108 */
    cfg.spring_only = 1;
    for (double ratio = 0.7; ratio < 1.25; ratio += 0.1) {
        fr_olley_trace tr;
        assert_int_equal(fr_olley_traces(&p, &cfg, ratio, &tr, NULL), FR_OK);
        double rms;
        assert_int_equal(fr_olley_rms_theta(&p, &cfg, ratio, &rms, NULL), FR_OK);
        qf_rel(rms, tr.rms_theta_rad, 1e-9, "phasor vs direct");
        qf_near(tr.zf_m[500], fr_olley_step_response(cfg.bump_m, tr.front_hz, 0.3, 0.5, 1),
                1e-15, "front end trace");
        fr_olley_trace_free(&tr);
    }
}

/* The thesis form written out in its own variables (seed 004 eq. 3.11: Phi(Omega) =
 * Phi(Omega0) (Omega/Omega0)^-w, Omega0 = 1 rad/m, class A 1e-6 and E 256e-6 m^3 as it
 * prints them), converted to cycles (Gd(n) = 2 pi Phi(2 pi n)); and its 0.53% offset from ISO
 * at w = 2. */
static void road_thesis_preset(void **state)
{
    (void)state;
    const double phi0[2] = {1e-6, 256e-6};
    const int cls[2] = {0, 4};
    const double ws[3] = {2.0, 1.5, 3.0};
    for (int c = 0; c < 2; c++)
        for (int j = 0; j < 3; j++) {
            fr_road_psd r = fr_road_class_preset(FR_ROAD_PRESET_LMV_THESIS, cls[c], ws[j]);
            for (double n = 0.01; n < 10.0; n *= 1.7) {
                const double omega = 2 * M_PI * n;
                qf_rel(fr_road_psd_spatial(&r, n), 2 * M_PI * phi0[c] * pow(omega / 1.0, -ws[j]),
                       1e-12, "thesis Phi(Omega) in cycles");
            }
        }
    fr_road_psd iso = fr_road_class_preset(FR_ROAD_PRESET_ISO8608, 2, 2.0);
    fr_road_psd plain = fr_road_iso8608(2);
    fr_road_psd th = fr_road_class_preset(FR_ROAD_PRESET_LMV_THESIS, 2, 2.0);
    qf_rel(fr_road_psd_spatial(&iso, 0.3), fr_road_psd_spatial(&plain, 0.3), 1e-15,
           "ISO preset = fr_road_iso8608");
    qf_rel(fr_road_psd_spatial(&th, 0.3) / fr_road_psd_spatial(&iso, 0.3),
           1.0 / (2 * M_PI * 0.01 * 16.0), 1e-12, "thesis / ISO at w = 2");
    /* a steeper waviness pivots the ISO form about 0.1 cycle/m */
    fr_road_psd steep = fr_road_class_preset(FR_ROAD_PRESET_ISO8608, 2, 3.0);
    qf_rel(fr_road_psd_spatial(&steep, 0.1), 256e-6, 1e-12, "pivot at n0");
    qf_rel(fr_road_psd_spatial(&steep, 1.0), 256e-9, 1e-12, "w = 3: a decade down is 1e-3");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(damped_modes_match_state_space),
        cmocka_unit_test(course_car_damped_modes),
        cmocka_unit_test(damped_modes_limits),
        cmocka_unit_test(x_factor_both_roots),
        cmocka_unit_test(undamped_shock_supremum),
        cmocka_unit_test(shock_ride_rate_and_design_rules),
        cmocka_unit_test(road_accel_rms_vs_quadrature),
        cmocka_unit_test(half_car_wheel_timing),
        cmocka_unit_test(olley_spring_only_vs_ode),
        cmocka_unit_test(olley_spring_only_traces),
        cmocka_unit_test(road_thesis_preset),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
