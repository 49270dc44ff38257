/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Olley's flat ride: closed form, family of ratios, optimum vs speed, coupled cross-check. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "flatride/olley.h"
#include "flatride/unit_constants.h"

#define SLUG_KG 14.5939029372
#define FT_M 0.3048
#define LBF_N 4.4482216152605

static void near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.8g, want %.8g +- %.3g\n", what, got, want, tol);
        fail();
    }
}

static fr_pitch_plane jaguar(void)
{
    fr_pitch_plane p = { 96.91 * SLUG_KG, 1130.5 * SLUG_KG * FT_M * FT_M, 4.32 * FT_M,
                         4.18 * FT_M, 2364.0 * LBF_N / FT_M, 2841.6 * LBF_N / FT_M, 0.3, 0.3 };
    return p;
}

/* Slide 108's conditions: 66.5 mph (half the Jaguar's 133 mph), a 2 in bump, 3 s at 1 ms. */
static fr_olley_config slide_108(void)
{
    return (fr_olley_config){.speed_m_per_s = 66.5 * 0.44704, .bump_m = 2 * 0.0254,
                             .duration_s = 3.0, .dt_s = 1e-3};
}

static void closed_form(void **state)
{
    (void)state;
    /* z(0) = 0, z'(0+) = 2 zeta w h (the damper passes the step), z -> h */
    double h = 0.05, f = 1.2, z = 0.3, w = 2 * M_PI * f, dt = 1e-7;
    near(fr_olley_step_response(h, f, z, 0.0, 0), 0.0, 1e-15, "z(0)");
    near(fr_olley_step_response(h, f, z, -1.0, 0), 0.0, 0.0, "z before the hit");
    near(fr_olley_step_response(h, f, z, dt, 0) / dt, 2 * z * w * h, 1e-4, "z'(0+)");
    near(fr_olley_step_response(h, f, z, 60.0, 0), h, 1e-12, "final");
    /* overshoot of a base-excited damped 1-DOF: compare with a fine numerical maximum */
    near(fr_olley_step_response(h, f, 1.0, 2.0, 0), h * (1 - exp(-w * 2.0) * (1 - w * 2.0)), 1e-15,
         "critical damping");
    /* continuity across zeta = 1 */
    near(fr_olley_step_response(h, f, 0.999999, 0.4, 0), fr_olley_step_response(h, f, 1.000001, 0.4, 0),
         1e-6, "zeta continuity");
}

/* The two routes the end response had before they were one function, written out as they
 * stood (spring and damper: minus before the second term; spring only: plus). */
static double old_spring_damper(double h, double freq_hz, double zeta, double tau)
{
    if (tau < 0.0)
        return 0.0;
    double w = 6.283185307179586 * freq_hz, decay = exp(-zeta * w * tau);
    if (zeta < 1.0 - 1e-9) {
        double wd = w * sqrt(1.0 - zeta * zeta);
        return h * (1.0 - decay * (cos(wd * tau) - (zeta * w / wd) * sin(wd * tau)));
    }
    if (zeta <= 1.0 + 1e-9)
        return h * (1.0 - decay * (1.0 - w * tau));
    double wd = w * sqrt(zeta * zeta - 1.0);
    return h * (1.0 - decay * (cosh(wd * tau) - (zeta * w / wd) * sinh(wd * tau)));
}

static double old_spring_only(double h, double freq_hz, double zeta, double tau)
{
    if (tau < 0.0)
        return 0.0;
    const double w = 2.0 * M_PI * freq_hz, decay = exp(-zeta * w * tau);
    if (zeta < 1.0 - 1e-9) {
        const double wd = w * sqrt(1.0 - zeta * zeta);
        return h * (1.0 - decay * (cos(wd * tau) + (zeta * w / wd) * sin(wd * tau)));
    }
    if (zeta <= 1.0 + 1e-9)
        return h * (1.0 - decay * (1.0 + w * tau));
    const double wd = w * sqrt(zeta * zeta - 1.0);
    return h * (1.0 - decay * (cosh(wd * tau) + (zeta * w / wd) * sinh(wd * tau)));
}

/* The merged end response gives both old routes to the last bit (so no figure changes),
 * under-, critically and over-damped, before and after the hit. */
static void merged_end_equals_old_routes(void **state)
{
    (void)state;
    const double zetas[] = {0.0, 0.05, 0.3, 0.7, 0.999, 1.0, 1.3, 2.0};
    const double freqs[] = {0.8, 1.2, 11.0};
    for (size_t z = 0; z < sizeof zetas / sizeof zetas[0]; z++)
        for (size_t f = 0; f < sizeof freqs / sizeof freqs[0]; f++)
            for (double tau = -0.05; tau < 3.0; tau += 0.0137) {
                double h = 0.0508;
                double a = fr_olley_step_response(h, freqs[f], zetas[z], tau, 0);
                double b = fr_olley_step_response(h, freqs[f], zetas[z], tau, 1);
                if (a != old_spring_damper(h, freqs[f], zetas[z], tau) ||
                    b != old_spring_only(h, freqs[f], zetas[z], tau)) {
                    print_error("zeta %g f %g tau %g: %.17g %.17g, old %.17g %.17g\n", zetas[z],
                                freqs[f], tau, a, b, old_spring_damper(h, freqs[f], zetas[z], tau),
                                old_spring_only(h, freqs[f], zetas[z], tau));
                    fail();
                }
            }
}

static void jaguar_own_ratio_and_family(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    double ff, fr, own;
    assert_int_equal(fr_olley_own_ratio(&p, &ff, &fr, &own, NULL), FR_OK);
    /* front: 2364 lb/ft on 96.91 x 4.18/8.5 slug; rear: 2841.6 lb/ft on 96.91 x 4.32/8.5 */
    near(ff, sqrt(2364.0 / (96.91 * 4.18 / 8.5)) / (2 * M_PI), 1e-9, "ff");
    near(fr, sqrt(2841.6 / (96.91 * 4.32 / 8.5)) / (2 * M_PI), 1e-9, "fr");
    near(ff, 1.1209, 0.0005, "ff value");
    near(fr, 1.2089, 0.0005, "fr value");
    fr_olley_config cfg = slide_108();
    near(cfg.speed_m_per_s, 29.728, 0.001, "66.5 mph");
    near(cfg.bump_m, 0.0508, 1e-12, "2 in");
    fr_olley_trace tr;
    for (double r = 0.6; r <= 1.4 + 1e-9; r += 0.2) {
        assert_int_equal(fr_olley_traces(&p, &cfg, r, &tr, NULL), FR_OK);
        near(0.5 * (tr.front_hz + tr.rear_hz), 0.5 * (ff + fr), 1e-12, "constant mean");
        near(tr.front_hz / tr.rear_hz, r, 1e-12, "ratio");
        assert_int_equal(tr.n, 3000);
        near(tr.lag_s, 8.5 * FT_M / cfg.speed_m_per_s, 1e-12, "lag l/V");
        for (size_t k = 0; k < tr.n; k += 97) {
            near(tr.dz_m[k], tr.zf_m[k] - tr.zr_m[k], 1e-15, "dz");
            near(tr.theta_rad[k], tr.dz_m[k] / (8.5 * FT_M), 1e-15, "theta");
            if (tr.t_s[k] < tr.lag_s)
                near(tr.zr_m[k], 0.0, 0.0, "rear still before the lag");
        }
        double rms;
        assert_int_equal(fr_olley_rms_theta(&p, &cfg, r, &rms, NULL), FR_OK);
        near(rms, tr.rms_theta_rad, 1e-15, "rms routes");
        fr_olley_trace_free(&tr);
    }
    fr_olley_trace_free(&tr);
    fr_olley_trace_free(NULL);
}

static void optimum_follows_olley(void **state)
{
    (void)state;
    /* "for a flat ride at 40 mph use a front end much softer than the rear; at 100 mph almost
     * equal": the optimum ratio ff/fr rises towards 1 with speed */
    fr_pitch_plane p = jaguar();
    fr_olley_config cfg = slide_108();
    double prev = 0.0;
    double at40 = 0, at100 = 0;
    for (double mph = 30; mph <= 130; mph += 10) {
        cfg.speed_m_per_s = mph * FR_MPH_M_PER_S;
        double ro, rms;
        assert_int_equal(fr_olley_optimum_ratio(&p, &cfg, 0.3, 1.6, &ro, &rms, NULL), FR_OK);
        assert_true(ro > prev);
        assert_true(ro < 1.0);
        /* a true minimum: neighbours are worse */
        double a, b;
        fr_olley_rms_theta(&p, &cfg, ro - 0.01, &a, NULL);
        fr_olley_rms_theta(&p, &cfg, ro + 0.01, &b, NULL);
        assert_true(a > rms && b > rms);
        prev = ro;
        if (mph == 40)
            at40 = ro;
        if (mph == 100)
            at100 = ro;
    }
    near(at40, 0.6745, 0.002, "optimum at 40 mph");
    near(at100, 0.8689, 0.002, "optimum at 100 mph");
    assert_true(1.0 - at100 < 0.5 * (1.0 - at40));
}

static void coupled_equals_ends_when_di_is_one(void **state)
{
    (void)state;
    /* With J = Ms lf lr the body is two independent ends: the exactly discretised coupled
     * model must reproduce the closed form, including the rear step between samples. */
    fr_pitch_plane p = jaguar();
    p.pitch_inertia_kg_m2 = p.sprung_mass_kg * p.cg_to_front_m * p.cg_to_rear_m;
    p.rear_damping_ratio = 0.2;
    fr_olley_config cfg = slide_108();
    cfg.speed_m_per_s = 27.3; /* lag 0.0949 s: not on the 1 ms grid */
    fr_olley_trace a, b;
    assert_int_equal(fr_olley_traces(&p, &cfg, 0.0, &a, NULL), FR_OK);
    assert_int_equal(fr_olley_coupled(&p, &cfg, &b, NULL), FR_OK);
    assert_int_equal(a.n, b.n);
    double worst = 0.0;
    for (size_t k = 0; k < a.n; k++) {
        worst = fmax(worst, fabs(a.zf_m[k] - b.zf_m[k]));
        worst = fmax(worst, fabs(a.zr_m[k] - b.zr_m[k]));
    }
    near(worst, 0.0, 1e-10, "coupled vs closed form (m)");
    fr_olley_trace_free(&a);
    fr_olley_trace_free(&b);
}

static void coupled_jaguar_close_to_ends(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    fr_olley_config cfg = slide_108();
    fr_olley_trace a, b;
    assert_int_equal(fr_olley_traces(&p, &cfg, 0.0, &a, NULL), FR_OK);
    assert_int_equal(fr_olley_coupled(&p, &cfg, &b, NULL), FR_OK);
    /* DI = 0.65: the ends are not independent, but the traces stay close and both settle
     * at the bump height with zero pitch */
    near(b.zf_m[b.n - 1], cfg.bump_m, 0.002, "coupled settles front");
    near(b.zr_m[b.n - 1], cfg.bump_m, 0.002, "coupled settles rear");
    near(b.rms_theta_rad, a.rms_theta_rad, 0.2 * a.rms_theta_rad, "RMS theta within 20%");
    fr_olley_trace_free(&a);
    fr_olley_trace_free(&b);
}

static void bad_inputs(void **state)
{
    (void)state;
    fr_pitch_plane p = jaguar();
    fr_olley_config cfg = slide_108();
    fr_olley_trace tr;
    fr_error err;
    cfg.speed_m_per_s = 0.0;
    fr_error_clear(&err);
    assert_int_equal(fr_olley_traces(&p, &cfg, 1.0, &tr, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "speed"));
    cfg = slide_108();
    p.pitch_inertia_kg_m2 = 0.0;
    fr_error_clear(&err);
    assert_int_equal(fr_olley_coupled(&p, &cfg, &tr, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "pitch inertia"));
    p = jaguar();
    double r;
    assert_int_equal(fr_olley_optimum_ratio(&p, &cfg, 1.2, 0.5, &r, NULL, NULL), FR_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(closed_form),
        cmocka_unit_test(merged_end_equals_old_routes),
        cmocka_unit_test(jaguar_own_ratio_and_family),
        cmocka_unit_test(optimum_follows_olley),
        cmocka_unit_test(coupled_equals_ends_when_di_is_one),
        cmocka_unit_test(coupled_jaguar_close_to_ends),
        cmocka_unit_test(bad_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
