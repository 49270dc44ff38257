/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bounce and pitch: the Jaguar XK150S (slides 97-103), seed 001's worked problems and the
 * Mustang, the slide errata as corrected values, and the invariants of the 2-DOF model. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/pitch.h"

#define SLUG_KG 14.5939029372
#define FT_M 0.3048
#define IN_M 0.0254
#define LBF_N 4.4482216152605
#define G_IN_S2 386.08858

static void near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.6g, want %.6g +- %.3g\n", what, got, want, tol);
        fail();
    }
}

/* Jaguar XK150S, slide 97, converted to SI. */
static fr_pitch_plane jaguar(void)
{
    fr_pitch_plane p = { 0 };
    p.sprung_mass_kg = 96.91 * SLUG_KG;
    p.pitch_inertia_kg_m2 = 1130.5 * SLUG_KG * FT_M * FT_M;
    p.cg_to_front_m = 4.32 * FT_M;
    p.cg_to_rear_m = 4.18 * FT_M;
    p.front_rate_n_per_m = 2364.0 * LBF_N / FT_M;
    p.rear_rate_n_per_m = 2841.6 * LBF_N / FT_M;
    p.front_damping_ratio = 0.3;
    p.rear_damping_ratio = 0.3;
    return p;
}

static void jaguar_slide_98_coefficients(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    fr_pitch_result r;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_pitch_analyse(&p, &r, &err), FR_OK);
    near(r.a_per_s2, 53.72, 0.01, "a (1/s^2)");
    near(r.coupling_b_m_per_s2 / FT_M, 17.185, 0.002, "b (ft/s^2)");
    near(r.c_per_s2, 82.94, 0.01, "c (1/s^2)");
    near(r.c_per_s2 - r.a_per_s2, 29.23, 0.01, "c - a");
    near(r.radius_gyration_sq_m2 / (FT_M * FT_M), 11.6654, 1e-3, "K^2 (ft^2)");
    near(r.dynamic_index, 0.646, 0.0005, "DI");
    near(r.wheelbase_m / FT_M, 8.5, 1e-9, "wheelbase");
}

static void jaguar_frequencies_both_routes(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    /* exact (domain.md) */
    near(r.modes[0].freq_hz, 1.457, 0.0005, "f1 exact");
    near(r.modes[1].freq_hz, 1.157, 0.0005, "f2 exact");
    /* course approximation, slide 99: 9.15 and 7.27 rad/s, 1.46 and 1.16 cps */
    near(r.modes[0].freq_approx_hz * 2 * M_PI, 9.15, 0.005, "w1 approx");
    near(r.modes[1].freq_approx_hz * 2 * M_PI, 7.27, 0.005, "w2 approx");
    near(r.modes[0].freq_approx_hz, 1.46, 0.005, "f1 approx");
    near(r.modes[1].freq_approx_hz, 1.16, 0.005, "f2 approx");
    /* the generalised symmetric eigenproblem (GSL) is an independent route */
    double f[2], x[2];
    assert_int_equal(fr_pitch_modes_eigen(&p, f, x, NULL), FR_OK);
    near(f[0], r.modes[0].freq_hz, 1e-10, "f1 eigen");
    near(f[1], r.modes[1].freq_hz, 1e-10, "f2 eigen");
    near(x[0], r.modes[0].node_m, 1e-9, "X1 eigen");
    near(x[1], r.modes[1].node_m, 1e-7, "X2 eigen");
    /* naming: mode 1's node is inside the wheelbase -> pitch */
    assert_int_equal(r.pitch_mode, 0);
    assert_int_equal(r.modes[0].kind, FR_MODE_PITCH);
    assert_int_equal(r.modes[1].kind, FR_MODE_BOUNCE);
    assert_false(r.naming_ambiguous);
    near(r.pitch_freq_hz, 1.457, 0.0005, "pitch");
    near(r.bounce_freq_hz, 1.157, 0.0005, "bounce");
    near(r.beat_hz, 0.300, 0.001, "beat");
    /* coupled frequencies lie outside the uncoupled pair */
    double lo = fmin(r.bounce_uncoupled_hz, r.pitch_uncoupled_hz);
    double hi = fmax(r.bounce_uncoupled_hz, r.pitch_uncoupled_hz);
    assert_true(r.modes[0].freq_hz > hi);
    assert_true(r.modes[1].freq_hz < lo);
}

static void jaguar_nodes_and_slide_99_erratum(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    near(r.modes[0].node_m / FT_M, 0.5715, 0.0005, "X1 (ft, ahead)");
    near(r.modes[1].node_m / FT_M, -20.41, 0.005, "X2 (ft, behind)");
    /* Erratum slide 99: its X2 = -19.84 ft comes from the approximate w2; the exact node is
     * -20.41 ft. Both are reproduced; the exact one is what flatride reports. */
    near(r.modes[1].node_approx_m / FT_M, -19.84, 0.01, "X2 from approximate w2");
    near(r.modes[0].node_approx_m / FT_M, 0.57, 0.01, "X1 from approximate w1");
    /* invariant X1 X2 = -K^2 */
    near(r.modes[0].node_m * r.modes[1].node_m, -r.radius_gyration_sq_m2, 1e-9, "X1 X2");
    assert_true(r.modes[0].node_inside_wheelbase);
    assert_false(r.modes[1].node_inside_wheelbase);
}

static void jaguar_spring_centre_percussion(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    near(r.spring_centre_alpha_m / FT_M, 4.64, 0.005, "alpha");
    near(r.spring_centre_beta_m / FT_M, 3.86, 0.005, "beta");
    near(r.spring_centre_alpha_m + r.spring_centre_beta_m, r.wheelbase_m, 1e-12, "alpha+beta");
    near(r.spring_centre_behind_cg_m / FT_M, 0.32, 0.005, "e");
    near(r.percussion_c2_m2 / (FT_M * FT_M), 17.91, 0.02, "c2");
    near(r.percussion_h_m / FT_M, 0.5715, 0.0005, "r");
    near(r.percussion_j_m / FT_M, 20.41, 0.005, "s");
    /* the conjugate centres are the nodes (errata, slide 103): r = X1, s = -X2 */
    near(r.percussion_h_m, r.modes[0].node_m, 1e-9, "r = X1");
    near(r.percussion_j_m, -r.modes[1].node_m, 1e-7, "s = -X2");
    /* Slide 101 erratum: frequencies about H and J equal f1 and f2; the slide's 2.06 and
     * 1.64 cps double-count the axle rates (sqrt(2) too high). */
    near(r.freq_about_h_hz, r.modes[0].freq_hz, 1e-9, "f about H");
    near(r.freq_about_j_hz, r.modes[1].freq_hz, 1e-9, "f about J");
    near(r.course_freq_about_h_hz, 2.06, 0.005, "course fh");
    near(r.course_freq_about_j_hz, 1.64, 0.005, "course fj");
}

static void jaguar_olley(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    fr_pitch_result r;
    fr_olley_verdict v;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    fr_pitch_olley_criteria(&p, &r, NAN, &v);
    /* kf/kr = 0.832 (16.8% lower), spring centre 0.32/8.5 = 3.8%: fails */
    assert_int_equal(v.criteria[0].verdict, FR_VERDICT_FAIL);
    near(v.criteria[0].value, 2364.0 / 2841.6, 1e-9, "kf/kr");
    assert_int_equal(v.criteria[1].verdict, FR_VERDICT_PASS);
    near(v.criteria[1].value, 1.157 / 1.457, 0.001, "fb/fp");
    assert_int_equal(v.criteria[2].verdict, FR_VERDICT_FAIL); /* pitch 1.457 > 1.3 */
    assert_int_equal(v.criteria[3].verdict, FR_VERDICT_NOT_EVALUATED);
    assert_int_equal(v.evaluated, 3);
    assert_int_equal(v.passed, 1);
    assert_non_null(strstr(v.criteria[0].detail, "0.832"));
    fr_pitch_olley_criteria(&p, &r, 1.3, &v);
    assert_int_equal(v.criteria[3].verdict, FR_VERDICT_PASS);
    fr_pitch_olley_criteria(&p, &r, 2.0, &v);
    assert_int_equal(v.criteria[3].verdict, FR_VERDICT_FAIL);
}

/* Seed 001 problems give per-wheel ride rates and per-tire loads (lb, in); the car is the
 * pitch plane with axle rates 2 x RR, Ms = 2 (Wf + Wr)/g and K^2 = DI b c. */
static fr_pitch_plane gillespie_car(double rr_front_lb_in, double w_front_lb, double rr_rear_lb_in,
                                    double w_rear_lb, double wheelbase_in, double di)
{
    fr_pitch_plane p = { 0 };
    double w = 2.0 * (w_front_lb + w_rear_lb);
    double m_slinch = w / G_IN_S2;                     /* lb s^2/in */
    double b_in = wheelbase_in * w_rear_lb / (w_front_lb + w_rear_lb);
    double c_in = wheelbase_in - b_in;
    double k2_in2 = di * b_in * c_in;
    p.sprung_mass_kg = m_slinch * LBF_N / IN_M;
    p.pitch_inertia_kg_m2 = p.sprung_mass_kg * k2_in2 * IN_M * IN_M;
    p.cg_to_front_m = b_in * IN_M;
    p.cg_to_rear_m = c_in * IN_M;
    p.front_rate_n_per_m = 2.0 * rr_front_lb_in * LBF_N / IN_M;
    p.rear_rate_n_per_m = 2.0 * rr_rear_lb_in * LBF_N / IN_M;
    return p;
}

/* Gillespie's own route: w^2 = (alpha+gamma)/2 +- sqrt((alpha-gamma)^2/4 + beta^2/k^2),
 * centres x = Z/theta = -beta/(alpha - w^2) measured with HIS sign of theta. */
static void gillespie_route(const fr_pitch_plane *p, double f[2])
{
    double m = p->sprung_mass_kg, k2 = p->pitch_inertia_kg_m2 / m;
    double kf = p->front_rate_n_per_m, kr = p->rear_rate_n_per_m;
    double b = p->cg_to_front_m, c = p->cg_to_rear_m;
    double al = (kf + kr) / m, be = (kr * c - kf * b) / m, ga = (kf * b * b + kr * c * c) / (m * k2);
    double root = sqrt((al - ga) * (al - ga) / 4.0 + be * be / k2);
    f[0] = sqrt((al + ga) / 2.0 + root) / (2 * M_PI);
    f[1] = sqrt((al + ga) / 2.0 - root) / (2 * M_PI);
}

static void seed001_mustang_ride_rates(void **state)
{
    (void)state;
    /* 5.0 L Mustang: tire 1198 lb/in, suspension 143 (front) and 100 (rear) lb/in; tires at
     * 957 and 730 lb. RR = ks kt/(ks+kt); fn = 0.159 sqrt(RR g/W). */
    double rr_f = 143.0 * 1198.0 / (143.0 + 1198.0), rr_r = 100.0 * 1198.0 / 1298.0;
    near(rr_f, 127.75, 0.01, "RR front (lb/in)");
    near(rr_r, 92.30, 0.01, "RR rear (lb/in)");
    fr_pitch_plane p = gillespie_car(rr_f, 957.0, rr_r, 730.0, 100.6, 1.1);
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    near(r.front_end_hz, 1.14, 0.005, "front natural frequency");
    near(r.rear_end_hz, 1.11, 0.005, "rear natural frequency");
    near(r.front_end_hz, sqrt(rr_f * G_IN_S2 / 957.0) / (2 * M_PI), 1e-9, "front fn formula");
}

static void seed001_problem_1(void **state)
{
    (void)state;
    /* front RR 127 lb/in at 957 lb, rear 92.3 lb/in at 730 lb, wheelbase 100.6 in, DI 1.1 */
    fr_pitch_plane p = gillespie_car(127.0, 957.0, 92.3, 730.0, 100.6, 1.1);
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    double g[2], fe[2], xe[2];
    gillespie_route(&p, g);
    assert_int_equal(fr_pitch_modes_eigen(&p, fe, xe, NULL), FR_OK);
    near(r.modes[0].freq_hz, g[0], 1e-12, "f1 vs Gillespie's formula");
    near(r.modes[1].freq_hz, g[1], 1e-12, "f2 vs Gillespie's formula");
    near(r.modes[0].freq_hz, fe[0], 1e-10, "f1 vs eigen");
    near(r.modes[1].freq_hz, fe[1], 1e-10, "f2 vs eigen");
    near(r.modes[0].node_m, xe[0], 1e-9, "X1 vs eigen");
    near(r.modes[1].node_m, xe[1], 1e-9, "X2 vs eigen");
    /* b = 43.53 in, c = 57.07 in; the numbers flatride computes for this car: */
    near(p.cg_to_front_m / IN_M, 43.53, 0.01, "b (in)");
    near(r.dynamic_index, 1.1, 1e-12, "DI");
    /* higher mode: bounce at 1.130 Hz, centre 233.9 in behind the c.g.; lower: pitch at
     * 1.069 Hz, centre 11.69 in ahead (inside the wheelbase) */
    near(r.modes[0].freq_hz, 1.1304, 0.0005, "f1");
    near(r.modes[1].freq_hz, 1.0685, 0.0005, "f2");
    near(r.modes[0].node_m / IN_M, -233.86, 0.05, "X1 (in)");
    near(r.modes[1].node_m / IN_M, 11.685, 0.005, "X2 (in)");
    assert_int_equal(r.bounce_mode, 0);
    assert_int_equal(r.pitch_mode, 1);
    near(r.modes[0].node_m * r.modes[1].node_m, -r.radius_gyration_sq_m2, 1e-9, "X1 X2");
    print_message("problem 1: f1 %.4f Hz node %.2f in, f2 %.4f Hz node %.2f in (%s / %s)\n",
                  r.modes[0].freq_hz, r.modes[0].node_m / IN_M, r.modes[1].freq_hz,
                  r.modes[1].node_m / IN_M, r.modes[0].kind == FR_MODE_PITCH ? "pitch" : "bounce",
                  r.modes[1].kind == FR_MODE_PITCH ? "pitch" : "bounce");
}

static void seed001_problem_2_sweep(void **state)
{
    (void)state;
    /* front RR 132 lb/in at 1035 lb, rear 93 lb/in at 567..1000 lb, wheelbase 112 in,
     * DI 1.05. Coupling vanishes where kf b = kr c, i.e. at Wr = 93 x 1035/132 = 729.2 lb. */
    double prev_b = NAN;
    for (double wr = 567.0; wr <= 1000.0 + 1e-9; wr += 433.0 / 20.0) {
        fr_pitch_plane p = gillespie_car(132.0, 1035.0, 93.0, wr, 112.0, 1.05);
        fr_pitch_result r;
        assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
        double g[2];
        gillespie_route(&p, g);
        near(r.modes[0].freq_hz, g[0], 1e-12, "f1 sweep");
        near(r.modes[1].freq_hz, g[1], 1e-12, "f2 sweep");
        if (isfinite(r.modes[1].node_m) && isfinite(r.modes[0].node_m))
            near(r.modes[0].node_m * r.modes[1].node_m, -r.radius_gyration_sq_m2,
                 1e-9 * r.radius_gyration_sq_m2 + 1e-12, "X1 X2 sweep");
        if (isfinite(prev_b) && prev_b * r.coupling_b_m_per_s2 < 0.0)
            assert_true(wr > 729.2 && wr - 433.0 / 20.0 < 729.2);
        prev_b = r.coupling_b_m_per_s2;
        if (wr == 567.0) { /* rear end stiffer: 1.248 Hz bounce about a centre 49.6 in ahead (just ahead of
                            * the front axle), 1.106 Hz pitch about 60.7 in behind */
            near(r.modes[0].freq_hz, 1.2481, 0.0005, "f1 at 567 lb");
            near(r.modes[0].node_m / IN_M, 49.58, 0.01, "X1 at 567 lb");
            near(r.modes[1].freq_hz, 1.1059, 0.0005, "f2 at 567 lb");
            near(r.modes[1].node_m / IN_M, -60.74, 0.01, "X2 at 567 lb");
            assert_int_equal(r.bounce_mode, 0);
        }
    }
    /* at the zero-coupling load: nodes at the c.g. (pitch) and at infinity (bounce) */
    fr_pitch_plane p0 = gillespie_car(132.0, 1035.0, 93.0, 93.0 * 1035.0 / 132.0, 112.0, 1.05);
    fr_pitch_result r0;
    assert_int_equal(fr_pitch_analyse(&p0, &r0, NULL), FR_OK);
    near(r0.coupling_b_m_per_s2, 0.0, 1e-9, "b = 0");
    near(r0.front_end_hz, r0.rear_end_hz, 1e-5, "equal end frequencies at b = 0");
    assert_true(fabs(r0.modes[r0.bounce_mode].node_m) > 1e6);
    near(r0.modes[r0.pitch_mode].node_m, 0.0, 1e-6, "pitch node at c.g.");
    near(r0.bounce_freq_hz, r0.bounce_uncoupled_hz, 1e-9, "uncoupled bounce");
    near(r0.pitch_freq_hz, r0.pitch_uncoupled_hz, 1e-9, "uncoupled pitch");
}

static void dynamic_index_one_puts_nodes_on_axles(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    p.pitch_inertia_kg_m2 = p.sprung_mass_kg * p.cg_to_front_m * p.cg_to_rear_m;
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    near(r.dynamic_index, 1.0, 1e-12, "DI");
    /* front and rear ends become independent: the nodes are the axles, the frequencies the
     * ends' own, and the conjugate centres sit on the axles */
    double hi = fmax(r.front_end_hz, r.rear_end_hz), lo = fmin(r.front_end_hz, r.rear_end_hz);
    near(r.modes[0].freq_hz, hi, 1e-9, "f1 = rear end");
    near(r.modes[1].freq_hz, lo, 1e-9, "f2 = front end");
    near(r.modes[0].node_m, p.cg_to_front_m, 1e-9, "node at front axle");
    near(r.modes[1].node_m, -p.cg_to_rear_m, 1e-9, "node at rear axle");
    near(r.percussion_h_m, p.cg_to_front_m, 1e-9, "H on the front axle");
    near(r.percussion_j_m, p.cg_to_rear_m, 1e-9, "J on the rear axle");
}

/* tests/vehicles/uncoupled.ini in SI: kf lf = kr lr = 10800 lb exactly in the file, a few ulps
 * apart after the unit conversions. */
static fr_pitch_plane uncoupled_car(void)
{
    fr_pitch_plane p = jaguar();
    p.cg_to_front_m = 4.0 * FT_M;
    p.cg_to_rear_m = 4.5 * FT_M;
    p.front_rate_n_per_m = 2700.0 * LBF_N / FT_M;
    p.rear_rate_n_per_m = 2400.0 * LBF_N / FT_M;
    return p;
}

static void uncoupled_car_has_exact_zero_coupling(void **state)
{
    (void)state;
    fr_pitch_plane p = uncoupled_car();
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    assert_true(r.uncoupled);
    assert_false(r.modes_degenerate);
    assert_true(r.coupling_b_m_per_s2 == 0.0);
    assert_true(r.spring_centre_behind_cg_m == 0.0);
    /* pure bounce at sqrt(a), pitch about the c.g. at sqrt(c) */
    const fr_pitch_mode *pm = &r.modes[r.pitch_mode], *bm = &r.modes[r.bounce_mode];
    assert_true(pm->node_m == 0.0);
    assert_true(isinf(bm->node_m));
    assert_true(bm->shape_theta_rad == 0.0 && bm->shape_z_m == 1.0);
    near(pm->freq_hz, sqrt((p.front_rate_n_per_m * p.cg_to_front_m * p.cg_to_front_m +
                            p.rear_rate_n_per_m * p.cg_to_rear_m * p.cg_to_rear_m) /
                           p.pitch_inertia_kg_m2) / (2 * M_PI),
         1e-12, "pitch = sqrt(c)/2pi");
    near(bm->freq_hz, sqrt((p.front_rate_n_per_m + p.rear_rate_n_per_m) / p.sprung_mass_kg) /
                          (2 * M_PI),
         1e-12, "bounce = sqrt(a)/2pi");
    /* the approximation is exact without coupling, and has a defined node for both modes */
    assert_null(r.approx_undefined);
    near(pm->freq_approx_hz, pm->freq_hz, 1e-12, "approximate pitch");
    near(bm->freq_approx_hz, bm->freq_hz, 1e-12, "approximate bounce");
    assert_true(pm->node_approx_m == 0.0 && isinf(bm->node_approx_m));
    /* H is the c.g., J at infinity; frequencies about them are the modes' */
    assert_true(r.percussion_h_m == 0.0 && isinf(r.percussion_j_m));
    near(r.freq_about_h_hz, pm->freq_hz, 1e-12, "about H");
    near(r.freq_about_j_hz, bm->freq_hz, 1e-12, "about J");
    /* independent route: the GSL eigenproblem gives the same frequencies */
    double f[2], x[2];
    assert_int_equal(fr_pitch_modes_eigen(&p, f, x, NULL), FR_OK);
    near(f[0], r.modes[0].freq_hz, 1e-9, "eigen f1");
    near(f[1], r.modes[1].freq_hz, 1e-9, "eigen f2");
}

static void uncoupled_dynamic_index_one_is_degenerate(void **state)
{
    (void)state;
    fr_pitch_plane p = uncoupled_car();
    p.pitch_inertia_kg_m2 = p.sprung_mass_kg * p.cg_to_front_m * p.cg_to_rear_m; /* DI = 1 */
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    assert_true(r.uncoupled);
    assert_true(r.modes_degenerate);
    assert_false(r.nodes_at_axles); /* every point is a node: the axles are not special */
    near(r.modes[0].freq_hz, r.modes[1].freq_hz, 1e-12, "one repeated frequency");
    near(r.beat_hz, 0.0, 1e-12, "no beat");
    /* the basis shown: pitch about the c.g. and pure bounce, never two pitches */
    const fr_pitch_mode *pm = &r.modes[r.pitch_mode], *bm = &r.modes[r.bounce_mode];
    assert_int_not_equal(r.pitch_mode, r.bounce_mode);
    assert_true(pm->node_m == 0.0 && pm->shape_theta_rad == 1.0);
    assert_true(isinf(bm->node_m) && bm->shape_theta_rad == 0.0);
    assert_true(isfinite(pm->freq_approx_hz) && isfinite(bm->freq_approx_hz));
}

static void dynamic_index_one_approximation_undefined(void **state)
{
    (void)state;
    /* the Jaguar at DI = 1: c is within 0.25% of a, the slide 99 correction b^2/(K^2 (c - a))
     * exceeds a, so the approximation has no real frequencies */
    fr_pitch_plane p = jaguar();
    p.pitch_inertia_kg_m2 = p.sprung_mass_kg * p.cg_to_front_m * p.cg_to_rear_m;
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    assert_true(r.nodes_at_axles);
    assert_false(r.uncoupled);
    assert_non_null(r.approx_undefined);
    for (int m = 0; m < 2; m++) {
        assert_true(isnan(r.modes[m].freq_approx_hz));
        assert_true(isnan(r.modes[m].node_approx_m));
    }
    /* the exact nodes are exactly the axles, so X1 X2 = -K^2 = -lf lr */
    assert_true(r.modes[0].node_m == p.cg_to_front_m);
    assert_true(r.modes[1].node_m == -p.cg_to_rear_m);
    near(r.modes[0].node_m * r.modes[1].node_m, -r.radius_gyration_sq_m2, 1e-12, "X1 X2");
    assert_true(r.naming_ambiguous);
    /* lf = lr: c = a exactly, the approximation divides by zero */
    p.cg_to_front_m = p.cg_to_rear_m = 4.25 * FT_M;
    p.pitch_inertia_kg_m2 = p.sprung_mass_kg * p.cg_to_front_m * p.cg_to_rear_m;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    assert_non_null(r.approx_undefined);
    assert_non_null(strstr(r.approx_undefined, "c - a"));
    assert_true(isnan(r.modes[0].freq_approx_hz));
    near(r.modes[0].node_m, 4.25 * FT_M, 1e-15, "node on the front axle");
    near(r.modes[1].node_m, -4.25 * FT_M, 1e-15, "node on the rear axle");
    double f[2], x[2];
    assert_int_equal(fr_pitch_modes_eigen(&p, f, x, NULL), FR_OK);
    near(f[0], r.modes[0].freq_hz, 1e-9, "eigen f1");
    near(x[0], r.modes[0].node_m, 1e-9, "eigen X1");
    near(x[1], r.modes[1].node_m, 1e-9, "eigen X2");
}

/* Through DI = 1 the two modes change continuously (each is one end on its spring), so what
 * they are called and Olley's criteria must not jump between DI = 1 - 1e-9 and 1 + 1e-9: the
 * names swapped there, and criterion 2 read 0.927 below and 1.078 above. */
static void dynamic_index_one_end_modes_continuous(void **state)
{
    (void)state;
    const double di[3] = { 1.0 - 1e-9, 1.0, 1.0 + 1e-9 };
    fr_olley_verdict v[3];
    fr_pitch_result r[3];
    for (int i = 0; i < 3; i++) {
        fr_pitch_plane p = jaguar();
        p.pitch_inertia_kg_m2 = di[i] * p.sprung_mass_kg * p.cg_to_front_m * p.cg_to_rear_m;
        assert_int_equal(fr_pitch_analyse(&p, &r[i], NULL), FR_OK);
        fr_pitch_olley_criteria(&p, &r[i], NAN, &v[i]);
        assert_true(r[i].end_modes);
        /* the higher mode has its node on the front axle: the rear end on its spring */
        assert_int_equal(r[i].modes[0].kind, FR_MODE_REAR_END);
        assert_int_equal(r[i].modes[1].kind, FR_MODE_FRONT_END);
        assert_string_equal(fr_pitch_mode_kind_name(r[i].modes[1].kind), "front end");
        near(r[i].modes[0].freq_hz, r[i].rear_end_hz, 1e-6, "rear end mode = kr on its share");
        near(r[i].modes[1].freq_hz, r[i].front_end_hz, 1e-6, "front end mode = kf on its share");
        /* criterion 2: the higher over the lower, 1.2089/1.1209 for the Jaguar's rates */
        near(v[i].criteria[1].value, 1.07846, 5e-5, "criterion 2 at DI = 1");
        near(fr_pitch_bounce_to_pitch_ratio(&r[i]), v[i].criteria[1].value, 0.0, "ratio");
        assert_int_equal(v[i].criteria[1].verdict, FR_VERDICT_PASS);
    }
    for (int i = 1; i < 3; i++) {
        near(v[i].criteria[1].value, v[0].criteria[1].value, 1e-8, "criterion 2 continuous");
        near(v[i].criteria[2].value, v[0].criteria[2].value, 1e-8, "criterion 3 continuous");
        near(r[i].pitch_freq_hz, r[0].pitch_freq_hz, 1e-8, "pitch index does not swap");
        assert_int_equal(r[i].pitch_mode, r[0].pitch_mode);
    }
    /* far from DI = 1 the modes are bounce and pitch as before (the Jaguar, DI 0.646) */
    fr_pitch_plane p = jaguar();
    fr_pitch_result rj;
    fr_olley_verdict vj;
    assert_int_equal(fr_pitch_analyse(&p, &rj, NULL), FR_OK);
    fr_pitch_olley_criteria(&p, &rj, NAN, &vj);
    assert_false(rj.end_modes);
    assert_int_equal(rj.modes[0].kind, FR_MODE_PITCH);
    near(vj.criteria[1].value, 1.157 / 1.457, 5e-4, "Jaguar bounce/pitch");
}

static void bad_inputs(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    fr_pitch_result r;
    fr_error err;
    p.pitch_inertia_kg_m2 = 0.0;
    fr_error_clear(&err);
    assert_int_equal(fr_pitch_analyse(&p, &r, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "pitch inertia"));
    p = jaguar();
    p.cg_to_rear_m = -0.2; /* c.g. behind the rear axle */
    fr_error_clear(&err);
    assert_int_equal(fr_pitch_analyse(&p, &r, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "inside the wheelbase"));
    p = jaguar();
    p.front_rate_n_per_m = NAN;
    fr_error_clear(&err);
    assert_int_equal(fr_pitch_analyse(&p, &r, &err), FR_ERR_INPUT);
    assert_null(strchr(err.message, '\n'));
    assert_int_equal(fr_pitch_analyse(NULL, &r, NULL), FR_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(jaguar_slide_98_coefficients),
        cmocka_unit_test(jaguar_frequencies_both_routes),
        cmocka_unit_test(jaguar_nodes_and_slide_99_erratum),
        cmocka_unit_test(jaguar_spring_centre_percussion),
        cmocka_unit_test(jaguar_olley),
        cmocka_unit_test(seed001_mustang_ride_rates),
        cmocka_unit_test(seed001_problem_1),
        cmocka_unit_test(seed001_problem_2_sweep),
        cmocka_unit_test(dynamic_index_one_puts_nodes_on_axles),
        cmocka_unit_test(uncoupled_car_has_exact_zero_coupling),
        cmocka_unit_test(uncoupled_dynamic_index_one_is_degenerate),
        cmocka_unit_test(dynamic_index_one_approximation_undefined),
        cmocka_unit_test(dynamic_index_one_end_modes_continuous),
        cmocka_unit_test(bad_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
