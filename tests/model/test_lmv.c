/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Low-mass-vehicle study (seed 004): Clio kerb/laden, the LMV example, Tables 4.2 and 4.3. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "flatride/lmv.h"

static void near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.8g, want %.8g +- %.3g\n", what, got, want, tol);
        fail();
    }
}

static const fr_quarter_car clio = { 168.0, 38.42, 14900, 150000, 475, 0 };

static void clio_kerb_and_laden(void **state)
{
    (void)state;
    fr_lmv_study s;
    /* the 6 in static-deflection limit: 231.5 kg (payload 63.5 kg) */
    assert_int_equal(fr_lmv_analyse(&clio, 231.5, &s, NULL), FR_OK);
    near(s.kerb.sprung_simple_hz, 1.49, 0.01, "kerb 1.49 Hz (9.42 rad/s)");
    near(s.kerb.sprung_simple_hz * 2 * M_PI, 9.42, 0.005, "kerb rad/s");
    near(s.kerb.static_deflection_m / 0.0254, 4.35, 0.01, "kerb SD 4.35 in");
    /* errata: the seed's "2-DOF" values are 1-DOF formulas; true 1.428 and 10.437 Hz */
    near(s.kerb.sprung_eigen_hz, 1.428, 0.001, "2-DOF sprung");
    near(s.kerb.hop_eigen_hz, 10.437, 0.001, "2-DOF hop");
    near(s.kerb.hop_simple_hz, 10.42, 0.01, "seed's hop 10.42");
    near(s.mass_for_1hz_kg, 377.0, 0.5, "1.0 Hz at 377 kg");
    near(s.mass_for_6in_kg, 231.5, 0.1, "6 in at 231.5 kg");
    near(s.laden.sprung_simple_hz, 1.27, 0.01, "laden 1.27 Hz");
    near(s.kerb.damping_ratio, 0.15, 0.001, "zeta 0.15");
    near(s.freq_change, 1.499 / 1.277 - 1.0, 0.002, "change");
    assert_false(s.is_lmv); /* 17% < 25% */
    assert_false(s.kerb.deflection_in_range);
    assert_true(s.laden.deflection_in_range);
}

static void lmv_example(void **state)
{
    (void)state;
    /* LMV quarter car: 60 kg kerb, 125 kg laden, Ks 8000, Cs 275 */
    fr_quarter_car q = { 60.0, 38.42, 8000, 150000, 275, 0 };
    fr_lmv_study s;
    assert_int_equal(fr_lmv_analyse(&q, 125.0, &s, NULL), FR_OK);
    near(s.laden.sprung_simple_hz, 1.27, 0.005, "laden 1.27 Hz");
    near(s.laden.static_deflection_m, 0.1532, 0.0005, "laden SD 0.1532 m");
    near(s.kerb.sprung_simple_hz, 1.83, 0.01, "kerb 1.83 Hz");
    /* erratum: with Cs 275 the laden damping ratio is 0.1375, not 0.2 */
    near(s.laden.damping_ratio, 0.1375, 1e-4, "laden zeta");
    assert_true(s.is_lmv);
    near(s.freq_change, sqrt(125.0 / 60.0) - 1.0, 1e-12, "change");
    assert_false(s.kerb.freq_in_range);
    assert_true(s.laden.freq_in_range);
}

static void tables_4_2_and_4_3(void **state)
{
    (void)state;
    const double red[6] = { 0, 0.1, 0.2, 0.3, 0.4, 0.5 };
    const double t42_f1[6] = { 1.49, 1.58, 1.67, 1.79, 1.93, 2.12 };
    const double t43_ks[6] = { 14900, 13410, 11920, 10430, 8940, 7450 };
    const double t43_f2[6] = { 10.42, 10.38, 10.33, 10.28, 10.23, 10.19 };
    const double t43_ratio[6] = { 4.37, 3.93, 3.49, 3.06, 2.62, 2.18 };
    fr_lmv_retune_row rows[6];
    assert_int_equal(fr_lmv_retune(&clio, red, 6, rows, NULL), FR_OK);
    for (int i = 0; i < 6; i++) {
        near(rows[i].fixed_sprung_hz, t42_f1[i], 0.01, "Table 4.2 w1");
        near(rows[i].retuned_spring_n_per_m, t43_ks[i], 1e-6, "Table 4.3 Ks");
        near(rows[i].retuned_sprung_hz, 1.50, 0.01, "Table 4.3 w1");
        /* the seed truncates: 10.4267 -> 10.42, 10.2374 -> 10.23 */
        near(rows[i].retuned_hop_hz, t43_f2[i], 0.011, "Table 4.3 w2");
        near(rows[i].mass_ratio, t43_ratio[i], 0.01, "Ms/Mu (truncated in the seed)");
        near(rows[i].static_deflection_m, rows[0].static_deflection_m, 1e-12, "SD unchanged");
    }
    /* damping ratio rises as mass and spring fall: 0.15, 0.21 (30%), 0.30 (50%) */
    near(rows[0].retuned_damping_ratio, 0.15, 0.001, "zeta 0%");
    near(rows[3].retuned_damping_ratio, 0.21, 0.005, "zeta 30%");
    near(rows[5].retuned_damping_ratio, 0.30, 0.001, "zeta 50%");
}

static void bad_inputs(void **state)
{
    (void)state;
    fr_lmv_study s;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_lmv_analyse(&clio, 0.0, &s, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "laden"));
    double r = 1.0;
    fr_lmv_retune_row row;
    assert_int_equal(fr_lmv_retune(&clio, &r, 1, &row, NULL), FR_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(clio_kerb_and_laden),
        cmocka_unit_test(lmv_example),
        cmocka_unit_test(tables_4_2_and_4_3),
        cmocka_unit_test(bad_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
