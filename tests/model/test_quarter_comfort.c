/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sprung acceleration spectra, band RMS and ISO 2631-1 comfort. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "flatride/comfort.h"
#include "flatride/transmissibility.h"
#include "quarter_fixtures.h"

/* ISO 2631-1:1997 Table 3, Wk x 1000 at the one-third-octave centre frequencies. */
static void wk_table(void **state)
{
    (void)state;
    static const double f[] = {0.1, 0.2, 0.5, 1, 2, 4, 5, 6.3, 8, 10, 12.5, 16, 20, 31.5, 50, 80};
    static const double w[] = {31.2, 121, 418, 482, 531, 967, 1039, 1054,
                               1036, 988, 902, 768, 636, 405, 246, 132};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        qf_rel(fr_iso2631_wk(f[i]) * 1000, w[i], 0.006, "Wk");
    assert_true(fr_iso2631_wk(0) == 0.0);
    assert_true(fr_iso2631_wk(1e-3) < 1e-4);
    assert_true(fr_iso2631_wk(1e4) < 1e-3);
}

static void verdicts(void **state)
{
    (void)state;
    assert_string_equal(fr_comfort_verdict(0.2), "not uncomfortable");
    assert_string_equal(fr_comfort_verdict(0.4), "a little uncomfortable");
    assert_string_equal(fr_comfort_verdict(0.55), "a little uncomfortable / fairly uncomfortable");
    assert_string_equal(fr_comfort_verdict(0.7), "fairly uncomfortable");
    assert_string_equal(fr_comfort_verdict(0.9), "fairly uncomfortable / uncomfortable");
    assert_string_equal(fr_comfort_verdict(1.1), "uncomfortable");
    assert_string_equal(fr_comfort_verdict(1.4), "uncomfortable / very uncomfortable");
    assert_string_equal(fr_comfort_verdict(1.8), "very uncomfortable");
    assert_string_equal(fr_comfort_verdict(2.2), "very uncomfortable / extremely uncomfortable");
    assert_string_equal(fr_comfort_verdict(3.0), "extremely uncomfortable");
    assert_string_equal(fr_comfort_verdict(NAN), "invalid");
    /* the verdict agrees with the band table */
    for (double a = 0.01; a < 4; a *= 1.013) {
        const char *v = fr_comfort_verdict(a);
        for (int b = 0; b < FR_COMFORT_BAND_COUNT; b++) {
            int in = a >= fr_comfort_bands[b].low && a < fr_comfort_bands[b].high;
            /* "uncomfortable" is a substring of every label: match whole parts */
            const char *lab = fr_comfort_bands[b].label;
            int named = strcmp(v, lab) == 0 || (strncmp(v, lab, strlen(lab)) == 0 &&
                                                strncmp(v + strlen(lab), " / ", 3) == 0) ||
                        (strlen(v) > strlen(lab) + 3 &&
                         strcmp(v + strlen(v) - strlen(lab), lab) == 0 &&
                         strncmp(v + strlen(v) - strlen(lab) - 3, " / ", 3) == 0);
            if (in != named) {
                print_error("a = %g: verdict '%s', band '%s'\n", a, v, lab);
                fail();
            }
        }
    }
}

/* RMS by an independent quadrature: trapezoid on a fine log grid. */
static double trap_rms(const fr_quarter_car *q, const fr_road_psd *r, double v, double lo,
                       double hi, int weighted)
{
    enum { N = 200000 };
    double s = 0, prev = 0, fprev = 0;
    for (int i = 0; i < N; i++) {
        double f = lo * pow(hi / lo, (double)i / (N - 1));
        double w = weighted ? fr_iso2631_wk(f) : 1.0;
        double y = w * w * fr_sprung_accel_psd(q, r, v, f);
        if (i)
            s += 0.5 * (y + prev) * (f - fprev);
        prev = y;
        fprev = f;
    }
    return sqrt(s);
}

static void rms(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    fr_road_psd rough = fr_road_gillespie_ft(FR_GILLESPIE_G0_ROUGH_FT, 0.05);
    fr_road_psd smooth = fr_road_gillespie_ft(FR_GILLESPIE_G0_SMOOTH_FT, 0.05);
    const double v = 60 * QF_MPH_M_S;
    fr_ride_rms a, b;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_ride_rms_band(&q, &rough, v, 0.5, 80, &a, &err), FR_OK);
    assert_int_equal(fr_ride_rms_band(&q, &smooth, v, 0.5, 80, &b, &err), FR_OK);
    print_message("rough road at 60 mph: rms %.4g, Wk rms %.4g m/s^2 (%s)\n", a.rms_m_per_s2,
                  a.weighted_rms_m_per_s2, fr_comfort_verdict(a.weighted_rms_m_per_s2));
    qf_rel(a.rms_m_per_s2, trap_rms(&q, &rough, v, 0.5, 80, 0), 1e-5, "RMS vs trapezoid");
    qf_rel(a.weighted_rms_m_per_s2, trap_rms(&q, &rough, v, 0.5, 80, 1), 1e-5, "Wk RMS vs trapezoid");
    /* RMS scales with sqrt(G0) */
    qf_rel(a.rms_m_per_s2 / b.rms_m_per_s2, sqrt(10.0), 1e-9, "RMS ~ sqrt(G0)");
    qf_rel(a.weighted_rms_m_per_s2 / b.weighted_rms_m_per_s2, sqrt(10.0), 1e-9, "Wk RMS ~ sqrt(G0)");
    assert_true(a.weighted_rms_m_per_s2 < a.rms_m_per_s2);
    /* ISO classes: each class is 4x the PSD, 2x the RMS */
    fr_road_psd ca = fr_road_iso8608(0), cb = fr_road_iso8608(1);
    assert_int_equal(fr_ride_rms_band(&q, &ca, v, 0.5, 80, &a, NULL), FR_OK);
    assert_int_equal(fr_ride_rms_band(&q, &cb, v, 0.5, 80, &b, NULL), FR_OK);
    qf_rel(b.weighted_rms_m_per_s2 / a.weighted_rms_m_per_s2, 2.0, 1e-9, "class step = 2x RMS");
    /* road elevation RMS against the closed form: Gd n0^2 (1/n1 - 1/n2) */
    const double n1 = 0.5 / v, n2 = 80 / v;
    qf_rel(a.road_rms_m, sqrt(16e-6 * 0.01 * (1 / n1 - 1 / n2)), 1e-7, "road RMS closed form");
    /* band limits: zero-width is an error, a tiny band gives a small RMS */
    assert_int_equal(fr_ride_rms_band(&q, &ca, v, 1, 1, &a, NULL), FR_ERR_INPUT);
    assert_int_equal(fr_ride_rms_band(&q, &ca, 0, 1, 2, &a, NULL), FR_ERR_INPUT);
    assert_int_equal(fr_ride_rms_band(&q, &ca, v, 1, 1.000001, &a, NULL), FR_OK);
    assert_true(a.rms_m_per_s2 < 1e-3);
}

static void spectrum(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    fr_road_psd r = fr_road_iso8608(2);
    const double v = 25;
    for (double f = 0.1; f < 50; f *= 1.3) {
        double h = fr_quarter_gain_at(&q, f).road;
        qf_rel(fr_sprung_accel_psd(&q, &r, v, f), h * h * fr_road_accel_psd(&r, v, f), 1e-14,
               "|H|^2 Ga");
    }
    /* at low frequency the body follows the road: sprung PSD -> road acceleration PSD */
    qf_rel(fr_sprung_accel_psd(&q, &r, v, 0.01), fr_road_accel_psd(&r, v, 0.01), 1e-3, "low f");
}

/* No damping: the resonance peaks of the PSD are infinite and the RMS is unbounded. The error
 * names the quantity and the key (not GSL's bare "singularity"), and GSL does not abort. */
static void undamped_rms_is_refused_by_name(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    q.damping_n_s_per_m = 0.0;
    q.tire_damping_n_s_per_m = 0.0;
    fr_road_psd rough = fr_road_gillespie_ft(FR_GILLESPIE_G0_ROUGH_FT, 0.05);
    fr_ride_rms a;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_ride_rms_band(&q, &rough, 60 * QF_MPH_M_S, 0.5, 80, &a, &err),
                     FR_ERR_NUMERIC);
    assert_non_null(strstr(err.message, "RMS sprung acceleration"));
    assert_non_null(strstr(err.message, "damping_ratio"));
    assert_null(strstr(err.message, "singularity or extremely bad"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(wk_table),
        cmocka_unit_test(verdicts),
        cmocka_unit_test(rms),
        cmocka_unit_test(spectrum),
        cmocka_unit_test(undamped_rms_is_refused_by_name),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
