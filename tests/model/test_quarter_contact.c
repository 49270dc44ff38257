/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road contact (slides 26-33): slide 28's table row by row, its g erratum, and the sweeps. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "flatride/contact.h"
#include "flatride/vehicle.h"
#include "quarter_fixtures.h"

#define G_COURSE (386.4 * QF_IN_M) /* the g slide 28 was computed with (errata) */

/* Slide 28, as printed: Wus (rounded for display), l (ft), d (in). */
static const double wus_pr[11] = {73, 80, 93, 106, 117, 145, 173, 184, 197, 210, 290};
static const double l_pr[11] = {4.3, 4.5, 4.9, 5.2, 5.5, 6.1, 6.6, 6.9, 7.1, 7.3, 8.6};
static const double d_pr[11] = {5.13, 5.17, 5.24, 5.31, 5.37, 5.51, 5.65, 5.71, 5.78, 5.85, 6.26};

/* The slide's table is the sweep over study.unsprung_changes; its default in the key table
 * (a vehicle that does not set it) must be the slide's 11 changes, in this order. */
static void slide_28_table(void **state)
{
    (void)state;
    static const char ini[] = "[vehicle]\nname = t\n";
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_parse(ini, sizeof ini - 1, "t.ini", &err);
    assert_non_null(v);
    const double *chg = NULL;
    assert_int_equal(fr_vehicle_list(v, "study.unsprung_changes", &chg), 11);
    static const double slide_pct[11] = {-50, -45, -36, -27, -19, 0, 19, 27, 36, 45, 100};
    double factor[11];
    for (int i = 0; i < 11; i++) {
        qf_near(chg[i] * 100, slide_pct[i], 1e-12, "key-table default = slide 28's changes");
        factor[i] = 1.0 + chg[i];
    }
    fr_vehicle_destroy(v);
    fr_contact_row rows[11];
    assert_int_equal(fr_contact_sweep_rows(FR_CONTACT_VS_UNSPRUNG, 920 * QF_LBF_N, 145 * QF_LBF_N,
                                           193.3 * QF_LBIN, 30 * QF_MPH_M_S, G_COURSE, factor, 11,
                                           rows, &err),
                     FR_OK);
    for (int i = 0; i < 11; i++) {
        const fr_contact_row *r = &rows[i];
        qf_near(r->unsprung_weight_n / QF_LBF_N, wus_pr[i], 0.5, "Wus lb");
        qf_near(r->static_deflection_m / QF_IN_M, 4.8, 0.05, "ds in");
        qf_near(r->sprung_freq_hz * 60, 86.04, 0.005, "fn cpm (g = 386.4 in/s^2)");
        qf_near(r->sprung_period_s, 0.697, 0.0005, "T s");
        qf_near(r->l_min_m / QF_FT_M, l_pr[i], 0.05, "l ft");
        qf_near(r->d_max_m / QF_IN_M, d_pr[i], 0.005, "d in");
        /* the definitions, in course units */
        double wus = 145 * (1 + slide_pct[i] / 100);
        qf_rel(r->l_min_m / QF_FT_M, 44.0 * M_PI * sqrt(wus / 386.4 / 193.3), 1e-12, "l formula");
        qf_rel(r->d_max_m / QF_IN_M, (920 + wus) / 193.3, 1e-12, "d formula");
    }
}

/* Errata: with standard g, fn is 86.01 cpm, not 86.04. */
static void slide_28_standard_g(void **state)
{
    (void)state;
    fr_contact_row r;
    assert_int_equal(fr_contact_compute(920 * QF_LBF_N, 145 * QF_LBF_N, 193.3 * QF_LBIN,
                                        30 * QF_MPH_M_S, QF_G, &r, NULL),
                     FR_OK);
    qf_near(r.sprung_freq_hz * 60, 86.01, 0.005, "fn cpm, standard g");
    qf_near(r.l_min_m / QF_FT_M, 6.1, 0.05, "l unchanged at print precision");
}

/* Sweeps: l grows with sqrt(mus) and falls with sqrt(k); d grows with weights, falls with k. */
static void sweeps(void **state)
{
    (void)state;
    const double f[5] = {0.5, 0.75, 1.0, 1.5, 2.0};
    fr_contact_row r[5];
    const double ws = 920 * QF_LBF_N, wus = 145 * QF_LBF_N, k = 193.3 * QF_LBIN, v = 13.4112;
    assert_int_equal(fr_contact_sweep_rows(FR_CONTACT_VS_UNSPRUNG, ws, wus, k, v, QF_G, f, 5, r,
                                           NULL), FR_OK);
    for (int i = 0; i < 5; i++) {
        qf_rel(r[i].l_min_m, r[2].l_min_m * sqrt(f[i]), 1e-12, "l ~ sqrt(mus)");
        qf_rel(r[i].d_max_m, (ws + wus * f[i]) / k, 1e-12, "d vs Wus");
    }
    assert_int_equal(fr_contact_sweep_rows(FR_CONTACT_VS_SPRING, ws, wus, k, v, QF_G, f, 5, r,
                                           NULL), FR_OK);
    for (int i = 0; i < 5; i++) {
        qf_rel(r[i].l_min_m, r[2].l_min_m / sqrt(f[i]), 1e-12, "l ~ 1/sqrt(k)");
        qf_rel(r[i].d_max_m, r[2].d_max_m / f[i], 1e-12, "d ~ 1/k");
    }
    assert_int_equal(fr_contact_sweep_rows(FR_CONTACT_VS_SPRUNG, ws, wus, k, v, QF_G, f, 5, r,
                                           NULL), FR_OK);
    for (int i = 0; i < 5; i++) {
        qf_rel(r[i].l_min_m, r[2].l_min_m, 1e-12, "l independent of Ws");
        qf_rel(r[i].d_max_m, (ws * f[i] + wus) / k, 1e-12, "d vs Ws");
        qf_rel(r[i].sprung_freq_hz, r[2].sprung_freq_hz / sqrt(f[i]), 1e-12, "fn ~ 1/sqrt(Ws)");
    }
    /* l is linear in speed */
    fr_contact_row a, b;
    fr_contact_compute(ws, wus, k, v, QF_G, &a, NULL);
    fr_contact_compute(ws, wus, k, 2 * v, QF_G, &b, NULL);
    qf_rel(b.l_min_m, 2 * a.l_min_m, 1e-12, "l ~ V");
}

static void bad_input(void **state)
{
    (void)state;
    fr_contact_row r;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_contact_compute(1, 0, 1, 1, QF_G, &r, &err), FR_ERR_INPUT);
    assert_true(err.message[0] != '\0');
    assert_int_equal(fr_contact_compute(1, 1, NAN, 1, QF_G, &r, NULL), FR_ERR_INPUT);
    const double f[1] = {-1};
    assert_int_equal(fr_contact_sweep_rows(FR_CONTACT_VS_SPRING, 1, 1, 1, 1, QF_G, f, 1, &r, NULL),
                     FR_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(slide_28_table),
        cmocka_unit_test(slide_28_standard_g),
        cmocka_unit_test(sweeps),
        cmocka_unit_test(bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
