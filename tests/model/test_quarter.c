/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quarter-car natural frequencies, damping, road shock and guidelines: the course car
 * (slides 10-25), the Mustang (seed 001), the Clio (seed 004, corrected per the errata), and the
 * agreement of the course's x-factor route with the 2-DOF eigenproblem. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>

#include "flatride/quarter.h"
#include "quarter_fixtures.h"

/* Course car, computed here in the course's own units (lb, in, s) as the independent route. */
static void course_car_frequencies(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    fr_quarter_freqs f;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_quarter_frequencies(&q, &f, &err), FR_OK);
    const double ms = 1.907, mus = 0.336, ks = 117.6, kt = 2266.5;
    qf_rel(f.sprung_simple_hz, sqrt(ks / ms) / (2 * M_PI), 1e-12, "simple");
    qf_near(f.sprung_simple_hz, 1.2498, 5e-5, "simple 1.250 Hz");
    const double kcs = ks * kt / (ks + kt);
    qf_near(kcs, 111.80, 0.005, "kcs 111.80 lb/in");
    qf_rel(f.ride_rate_n_per_m, kcs * QF_LBIN, 1e-12, "ride rate");
    qf_rel(f.sprung_intermediate_hz, sqrt(kcs / ms) / (2 * M_PI), 1e-12, "intermediate");
    qf_near(f.sprung_intermediate_hz, 1.2186, 5e-5, "intermediate 1.219 Hz");
    /* The exact value lies between intermediate and simple, just below intermediate. */
    assert_true(f.sprung_exact_hz < f.sprung_intermediate_hz);
    qf_near(f.sprung_exact_hz, 1.2183, 5e-5, "exact 1.218 Hz");
    qf_rel(f.sprung_exact_hz, f.sprung_eigen_hz, 1e-12, "x-factor = eigen");
    assert_true(f.x_factor > 0.0 && f.x_factor < 1.0);
    qf_near(f.x_factor, mus * pow(2 * M_PI * f.sprung_eigen_hz, 2) / kt, 1e-12,
            "x = mus w^2/kt");
    qf_rel(f.hop_tire_hz, sqrt(kt / mus) / (2 * M_PI), 1e-12, "hop tire only");
    qf_rel(f.hop_parallel_hz, sqrt((ks + kt) / mus) / (2 * M_PI), 1e-12, "hop parallel");
    qf_near(f.hop_parallel_hz, 13.41, 0.005, "hop parallel 13.41 Hz");
    assert_true(f.hop_eigen_hz > f.hop_parallel_hz);
    /* Static deflection: W/ks = 736.35 lb / 117.6 lb/in = 6.26 in (slide 10's weight). */
    qf_near(f.static_deflection_m / QF_IN_M, 736.35 / 117.6, 0.01, "static deflection in");
}

/* The 2-DOF eigenvalues by a different route: GSL's generalized symmetric eigensolver on
 * K v = w^2 M v. */
static void eigen_route_agrees(void **state)
{
    (void)state;
    fr_quarter_car cars[3] = {qf_course_car(), qf_clio(), qf_course_car()};
    cars[2].unsprung_mass_kg = cars[2].sprung_mass_kg * 0.5; /* heavy wheel */
    for (int c = 0; c < 3; c++) {
        const fr_quarter_car *q = &cars[c];
        double K[4] = {q->spring_rate_n_per_m, -q->spring_rate_n_per_m, -q->spring_rate_n_per_m,
                       q->spring_rate_n_per_m + q->tire_rate_n_per_m};
        double M[4] = {q->sprung_mass_kg, 0, 0, q->unsprung_mass_kg};
        gsl_matrix_view k = gsl_matrix_view_array(K, 2, 2), m = gsl_matrix_view_array(M, 2, 2);
        gsl_vector *ev = gsl_vector_alloc(2);
        gsl_eigen_gensymm_workspace *w = gsl_eigen_gensymm_alloc(2);
        assert_int_equal(gsl_eigen_gensymm(&k.matrix, &m.matrix, ev, w), 0);
        double a = gsl_vector_get(ev, 0), b = gsl_vector_get(ev, 1);
        double lo = sqrt(fmin(a, b)) / (2 * M_PI), hi = sqrt(fmax(a, b)) / (2 * M_PI);
        gsl_eigen_gensymm_free(w);
        gsl_vector_free(ev);
        fr_quarter_freqs f;
        assert_int_equal(fr_quarter_frequencies(q, &f, NULL), FR_OK);
        qf_rel(f.sprung_eigen_hz, lo, 1e-10, "eigen low");
        qf_rel(f.hop_eigen_hz, hi, 1e-10, "eigen high");
        qf_rel(f.sprung_exact_hz, lo, 1e-10, "x-factor vs gensymm");
        assert_true(f.x_iterations > 1 && f.x_iterations < 200);
    }
}

/* Seed 004 prints 1.5 and 10.4 Hz as its "2-DOF" values; errata: the true ones are 1.428 and
 * 10.437 Hz. Its Table 4.2/4.3 columns are the simple formulas (sqrt(ks/ms), sqrt((ks+kt)/mu)),
 * right as such, and its static deflections. */
static void clio_seed_004(void **state)
{
    (void)state;
    fr_quarter_car q = qf_clio();
    fr_quarter_freqs f;
    assert_int_equal(fr_quarter_frequencies(&q, &f, NULL), FR_OK);
    qf_near(f.sprung_eigen_hz, 1.428, 0.0005, "Clio 2-DOF sprung (errata)");
    qf_near(f.hop_eigen_hz, 10.437, 0.0005, "Clio 2-DOF wheel hop (errata)");
    qf_near(f.sprung_simple_hz, 1.4989, 5e-5, "w1 (simple) 1.499 Hz");
    qf_near(f.hop_parallel_hz, 10.42, 0.01, "Table 4.2 w2 (parallel)");
    qf_near(f.static_deflection_m / QF_IN_M, 4.35, 0.005, "SD 4.35 in");
    /* Table 4.2: sprung mass reduced, ks kept. */
    static const double ms42[] = {168.0, 151.2, 134.4, 117.6, 100.8, 84.0};
    static const double w142[] = {1.49, 1.58, 1.67, 1.79, 1.93, 2.12};
    for (int i = 0; i < 6; i++) {
        fr_quarter_car c = q;
        c.sprung_mass_kg = ms42[i];
        assert_int_equal(fr_quarter_frequencies(&c, &f, NULL), FR_OK);
        /* the seed truncates some entries (1.6757 -> 1.67) */
        qf_near(f.sprung_simple_hz, w142[i], 0.009, "Table 4.2 w1");
        qf_near(f.hop_parallel_hz, 10.42, 0.01, "Table 4.2 w2");
    }
    /* Table 4.3: ms and ks reduced together. */
    static const double ks43[] = {14900, 13410, 11920, 10430, 8940, 7450};
    static const double w243[] = {10.42, 10.38, 10.33, 10.28, 10.23, 10.19};
    for (int i = 0; i < 6; i++) {
        fr_quarter_car c = q;
        c.sprung_mass_kg = ms42[i];
        c.spring_rate_n_per_m = ks43[i];
        assert_int_equal(fr_quarter_frequencies(&c, &f, NULL), FR_OK);
        qf_near(f.sprung_simple_hz, 1.50, 0.011, "Table 4.3 w1");
        qf_near(f.hop_parallel_hz, w243[i], 0.009, "Table 4.3 w2");
        qf_near(ms42[i] / 38.42, 4.37 - 0.437 * i, 0.01, "Table 4.3 Ms/Mu");
    }
    /* Payload limits (seed 004 s.4.5): 1.0 Hz at 377 kg; SD 6 in at 231.5 kg. */
    qf_near(14900.0 / pow(2 * M_PI, 2), 377.0, 0.5, "Ms for 1 Hz");
    qf_near(14900.0 * 6 * QF_IN_M / QF_G, 231.5, 0.1, "Ms for SD 6 in");
}

/* Seed 001 (Gillespie): 5.0 L Mustang, kt 1198 lb/in, ks 143 front / 100 rear, tire loads
 * 957 / 730 lb. Ride rates 127.7 and 92.3 lb/in; frequencies 1.14 and 1.11 Hz. */
static void mustang_seed_001(void **state)
{
    (void)state;
    static const double ks[2] = {143.0, 100.0}, w[2] = {957.0, 730.0};
    static const double rr[2] = {127.7, 92.3}, fn[2] = {1.14, 1.11};
    for (int i = 0; i < 2; i++) {
        fr_quarter_car q = {0};
        q.sprung_mass_kg = w[i] * QF_LBF_N / QF_G;
        q.unsprung_mass_kg = q.sprung_mass_kg / 10.0; /* not used by the ride-rate formula */
        q.spring_rate_n_per_m = ks[i] * QF_LBIN;
        q.tire_rate_n_per_m = 1198.0 * QF_LBIN;
        fr_quarter_freqs f;
        assert_int_equal(fr_quarter_frequencies(&q, &f, NULL), FR_OK);
        qf_near(f.ride_rate_n_per_m / QF_LBIN, rr[i], 0.06, "Mustang ride rate lb/in");
        qf_near(f.sprung_intermediate_hz, fn[i], 0.005, "Mustang fn = 0.159 sqrt(RR g/W)");
    }
    /* Seed 001: a static deflection of 10 in gives 1 Hz. */
    qf_near(sqrt(QF_G / (10 * QF_IN_M)) / (2 * M_PI), 0.99, 0.005, "10 in -> ~1 Hz");
}

/* Slides 19-22 and the slide-20 erratum: critical damping is 2 sqrt(k m), not 4k/m. */
static void damping(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    const double k = q.spring_rate_n_per_m, m = q.sprung_mass_kg;
    qf_rel(fr_critical_damping(k, m), sqrt(4 * k * m), 1e-14, "cc = sqrt(4 k m)");
    assert_true(fabs(fr_critical_damping(k, m) - 4 * k / m) > 1.0);
    /* in course units: cc = 2 sqrt(117.6 x 1.907) = 29.95 lb-s/in */
    qf_near(fr_critical_damping(117.6, 1.907), 29.95, 0.005, "cc lb-s/in");
    qf_rel(fr_quarter_damping_ratio(&q), 0.3, 1e-12, "zeta of course car");
    qf_rel(fr_damping_ratio(fr_damping_coefficient(0.37, k, m), k, m), 0.37, 1e-14, "round trip");
    fr_quarter_freqs f;
    assert_int_equal(fr_quarter_frequencies(&q, &f, NULL), FR_OK);
    qf_near(fr_damped_frequency(f.sprung_simple_hz, 0.3), 1.1923, 5e-5, "fd 1.192 Hz");
    assert_true(fr_damped_frequency(1.0, 1.0) == 0.0);
    qf_rel(fr_damper_series(100.0, 300.0), 75.0, 1e-14, "series");
    qf_rel(fr_damper_parallel(100.0, 300.0), 400.0, 1e-14, "parallel");
    /* ct = 0: no tire damper, nothing passes in series; continuous as ct -> 0 */
    assert_true(fr_damper_series(100.0, 0.0) == 0.0);
    assert_true(fr_damper_series(0.0, 100.0) == 0.0);
    qf_rel(fr_damper_series(100.0, 1e-6), 1e-6 * 100.0 / (100.0 + 1e-6), 1e-12, "ct = 1e-6");
    assert_true(fr_damper_series(100.0, 1e-300) <= 1.000001e-300);
    fr_quarter_car z = fr_quarter_with_damping_ratio(&q, 0.5);
    qf_rel(fr_quarter_damping_ratio(&z), 0.5, 1e-14, "with damping ratio");
}

/* Slides 23-25: 2 in step on the course car: amax = ks h/ms = 123.3 in/s^2 = 0.32 g.
 * The exact 2-DOF peak beside it: undamped, the two modes superpose to more than the 1-DOF value;
 * damping raises it further (slide 17: damping increases road shock transmission), because an
 * ideal step drives the wheel fast and the damper passes that velocity to the body. Also checked
 * against a dense sampling of the independent fr_quarter_step_accel route. */
static void road_shock(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    const double h = 2 * QF_IN_M;
    fr_step_shock s, s0;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_quarter_step_shock(&q, h, 0, &s, &err), FR_OK);
    qf_near(s.course_accel_m_per_s2 / QF_IN_M, 117.6 * 2 / 1.907, 1e-9, "course amax in/s^2");
    qf_near(s.course_accel_m_per_s2 / QF_IN_M, 123.33, 0.01, "123.3 in/s^2");
    fr_quarter_car u = q;
    u.damping_n_s_per_m = 0;
    assert_int_equal(fr_quarter_step_shock(&u, h, 0, &s0, &err), FR_OK);
    assert_true(s0.peak_accel_m_per_s2 > s0.course_accel_m_per_s2);
    assert_true(s0.peak_accel_m_per_s2 < 2.0 * s0.course_accel_m_per_s2);
    assert_true(s.peak_accel_m_per_s2 > s0.peak_accel_m_per_s2);
    /* dense independent sampling */
    enum { N = 20000 };
    static double t[N], a[N];
    const double T = 4.0 / 1.2136;
    for (int i = 0; i < N; i++)
        t[i] = T * i / (N - 1);
    assert_int_equal(fr_quarter_step_accel(&q, h, t, N, a, NULL), FR_OK);
    double mx = 0;
    for (int i = 0; i < N; i++)
        mx = fmax(mx, fabs(a[i]));
    qf_rel(s.peak_accel_m_per_s2, mx, 2e-4, "peak vs dense sampling");
    assert_true(s.peak_accel_m_per_s2 >= mx * (1 - 1e-12));
    /* initial acceleration is zero (the step acts through the tire spring), final is zero */
    qf_near(a[0], 0.0, 1e-9, "a(0)");
    /* undamped, nearly rigid tire: the body sees its own mode (ks h/ms) plus the undamped
     * ringing of the wheel about h (amplitude h through ks): the peak tends to 2 ks h/ms. */
    fr_quarter_car r = q;
    r.damping_n_s_per_m = 0;
    r.tire_rate_n_per_m = q.spring_rate_n_per_m * 1e3;
    r.unsprung_mass_kg = q.unsprung_mass_kg * 0.1;
    assert_int_equal(fr_quarter_step_shock(&r, h, 0, &s, NULL), FR_OK);
    assert_true(s.peak_accel_m_per_s2 <= 2.0 * s.course_accel_m_per_s2 * (1 + 1e-3));
    assert_true(s.peak_accel_m_per_s2 > 1.9 * s.course_accel_m_per_s2);
    /* linearity */
    fr_step_shock s2;
    assert_int_equal(fr_quarter_step_shock(&q, 2 * h, 0, &s2, NULL), FR_OK);
    fr_quarter_step_shock(&q, h, 0, &s, NULL);
    qf_rel(s2.peak_accel_m_per_s2, 2 * s.peak_accel_m_per_s2, 1e-9, "linear in h");
    /* tire damper: impulse on the wheel, response still finite and larger tire force */
    fr_quarter_car c = q;
    c.tire_damping_n_s_per_m = 0.1 * q.damping_n_s_per_m;
    assert_int_equal(fr_quarter_step_shock(&c, h, 0, &s2, NULL), FR_OK);
    assert_true(isfinite(s2.peak_accel_m_per_s2) && s2.peak_accel_m_per_s2 > 0);
}

static void guidelines(void **state)
{
    (void)state;
    fr_guideline g[FR_QUARTER_GUIDELINE_COUNT];
    fr_quarter_car q = qf_course_car();
    assert_int_equal(fr_quarter_guidelines(&q, g, NULL), FR_OK);
    assert_true(g[0].pass);                 /* 1.21 Hz in 1.0-1.5 */
    assert_true(g[1].pass);                 /* ~13.6 Hz accepted as "about 10 Hz" */
    /* 6.26 in: the sources ask for at least about 5-6 in (seed 001 "should exceed roughly
     * 6 inches", seed 004 "around 5-6 in"); none sets a maximum, so softer passes */
    assert_true(g[2].pass);
    assert_true(isinf(g[2].high));
    qf_near(g[2].low / QF_IN_M, 5.0, 1e-12, "at least 5 in");
    char rule[512];
    fr_title_compose(&g[2].rule, &(fr_title_options){.course_ref = true}, rule, sizeof rule);
    /* in words without a unit (the limit beside it is in the document's) */
    assert_string_equal(rule, "no maximum; the ride chapter (seed 001) asks for about a fifth "
                              "above this limit, the low-mass-vehicle thesis (seed 004) up to a "
                              "fifth above it for highway cars");
    fr_title_compose(&g[2].rule, &(fr_title_options){.course_ref = false}, rule, sizeof rule);
    assert_string_equal(rule, "no maximum; the ride chapter asks for about a fifth above this "
                              "limit, the low-mass-vehicle thesis up to a fifth above it for "
                              "highway cars");
    qf_near(g[2].value / QF_IN_M, 6.26, 0.005, "static deflection");
    q.spring_rate_n_per_m /= 4.0; /* 25 in of static deflection: soft, not failed */
    assert_int_equal(fr_quarter_guidelines(&q, g, NULL), FR_OK);
    assert_true(g[2].pass);
    fr_quarter_car c = qf_clio();
    assert_int_equal(fr_quarter_guidelines(&c, g, NULL), FR_OK);
    assert_true(g[0].pass);
    assert_true(g[1].pass);
    assert_false(g[2].pass); /* 4.35 in */
}

static void bad_input(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    fr_quarter_freqs f;
    fr_error err;
    fr_error_clear(&err);
    q.unsprung_mass_kg = 0;
    assert_int_equal(fr_quarter_frequencies(&q, &f, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "unsprung mass"));
    q = qf_course_car();
    q.damping_n_s_per_m = NAN;
    fr_error_clear(&err);
    assert_int_equal(fr_quarter_validate(&q, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "damping"));
    q = qf_course_car();
    q.spring_rate_n_per_m = -1;
    fr_step_shock s;
    assert_int_equal(fr_quarter_step_shock(&q, 0.05, 0, &s, NULL), FR_ERR_INPUT);
    assert_int_equal(fr_quarter_validate(NULL, NULL), FR_ERR_INPUT);
}

/* A wheel hop no time step can resolve (1e-290 kg unsprung mass: 1e147 Hz) is refused by
 * name, without converting an overflowing step count to size_t (undefined behaviour). */
static void road_shock_unresolvable_hop(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    q.unsprung_mass_kg = 1e-290;
    fr_step_shock s;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_quarter_step_shock(&q, 0.05, 0.0, &s, &err), FR_ERR_LIMIT);
    assert_non_null(strstr(err.message, "unsprung_mass"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(course_car_frequencies), cmocka_unit_test(eigen_route_agrees),
        cmocka_unit_test(clio_seed_004),          cmocka_unit_test(mustang_seed_001),
        cmocka_unit_test(damping),                cmocka_unit_test(road_shock),
        cmocka_unit_test(road_shock_unresolvable_hop),
        cmocka_unit_test(guidelines),             cmocka_unit_test(bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
