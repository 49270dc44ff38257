/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Wheel imbalance (slides 66-68): force and frequency in course units, and the F/ms erratum. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "flatride/imbalance.h"
#include "flatride/transmissibility.h"
#include "quarter_fixtures.h"

static void course_example(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    fr_imbalance im = {FR_IMBALANCE_COURSE_MASS_KG, FR_IMBALANCE_COURSE_RADIUS_M,
                       FR_IMBALANCE_COURSE_ROLLING_RADIUS_M};
    /* slide 67's conversions */
    qf_near(im.rolling_radius_m, 0.3579, 5e-5, "R m");
    qf_near(im.mass_kg / QF_LBIN, 0.00259, 5e-6, "m lb-s^2/in");
    double v[3] = {0.0, 60 * QF_MPH_M_S, 100 * QF_MPH_M_S};
    fr_imbalance_point p[3];
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_imbalance_response(&q, &im, v, 3, p, &err), FR_OK);
    qf_near(p[0].force_n, 0.0, 1e-12, "no force at rest");
    /* 60 mph = 1056 in/s; w = 1056/14.09 rad/s; F = (1/386.0886) x 12 x w^2 lb */
    const double w = 1056.0 / 14.09;
    qf_rel(p[1].freq_hz, w / (2 * M_PI), 1e-5, "f at 60 mph");
    qf_near(p[1].freq_hz, 11.93, 0.005, "11.93 Hz");
    qf_rel(p[1].force_n / QF_LBF_N, 12.0 * w * w / 386.08858, 1e-5, "F lb");
    qf_near(p[1].force_n / QF_LBF_N, 174.6, 0.05, "174.6 lb");
    qf_rel(p[2].force_n, p[1].force_n * (100.0 / 60) * (100.0 / 60), 1e-12, "F ~ V^2");
    /* sprung acceleration = (F/ms) x axle gain, and slide 68's F/mus is ms/mus = 5.7x more */
    double ax = fr_quarter_gain_at(&q, p[1].freq_hz).axle;
    qf_rel(p[1].axle_gain, ax, 1e-14, "axle gain");
    qf_rel(p[1].sprung_accel_m_per_s2, p[1].force_n / q.sprung_mass_kg * ax, 1e-14, "F/ms");
    qf_near(p[1].course_accel_m_per_s2 / p[1].sprung_accel_m_per_s2, 5.68, 0.005,
            "slide 68 overstates by ms/mus");
}

static void bad_input(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    fr_imbalance im = {0, 1, 1};
    double v = 10;
    fr_imbalance_point p;
    assert_int_equal(fr_imbalance_response(&q, &im, &v, 1, &p, NULL), FR_ERR_INPUT);
    im.mass_kg = 1;
    v = -1;
    assert_int_equal(fr_imbalance_response(&q, &im, &v, 1, &p, NULL), FR_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(course_example),
        cmocka_unit_test(bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
