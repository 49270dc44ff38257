/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road roughness: ISO 8608 class values (and seed 004's erratum), Gillespie's PSD (seed 001,
 * corrected exponents), the temporal input at a speed, and seeded random profiles whose
 * estimated PSD matches their class. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_rng.h>

#include "flatride/road.h"
#include "quarter_fixtures.h"

static void iso8608_classes(void **state)
{
    (void)state;
    static const double phi[8] = {1, 4, 16, 64, 256, 1024, 4096, 16384};
    static const double gd[8] = {16, 64, 256, 1024, 4096, 16384, 65536, 262144};
    for (int k = 0; k < 8; k++) {
        qf_rel(fr_iso8608_phi_omega0_m3(k), phi[k] * 1e-6, 1e-15, "Phi(Omega0)");
        qf_rel(fr_iso8608_gd_n0_m3(k), gd[k] * 1e-6, 1e-15, "Gd(n0)");
        /* the two tables agree to 2 pi n0^2 x 16 = 1.005 */
        qf_rel(fr_iso8608_phi_omega0_m3(k), 2 * M_PI * 0.01 * fr_iso8608_gd_n0_m3(k), 6e-3,
               "Phi(Omega0) = 2 pi n0^2 Gd(n0)");
        assert_int_equal(fr_iso8608_classify(gd[k] * 1e-6), 'A' + k);
        assert_int_equal(fr_iso8608_classify(gd[k] * 1e-6 * 1.9), 'A' + k);
        fr_road_psd r = fr_road_iso8608(k);
        qf_rel(fr_road_psd_spatial(&r, 0.1), gd[k] * 1e-6, 1e-14, "Gd at n0");
        qf_rel(fr_road_psd_spatial(&r, 0.2), gd[k] * 1e-6 / 4, 1e-14, "w = 2");
        /* angular form: Phi(Omega) = Gd(Omega/2pi)/(2 pi), at Omega = 1 rad/m */
        qf_rel(fr_road_psd_spatial(&r, 1 / (2 * M_PI)) / (2 * M_PI), phi[k] * 1e-6, 6e-3,
               "Phi(1 rad/m) from Gd");
    }
    /* seed 004's B, C, D (64.75, 128.5, 192.25 e-6) are wrong */
    assert_true(fabs(fr_iso8608_phi_omega0_m3(1) - 64.75e-6) > 1e-5);
    assert_true(fabs(fr_iso8608_phi_omega0_m3(2) - 128.5e-6) > 1e-5);
    assert_true(fabs(fr_iso8608_phi_omega0_m3(3) - 192.25e-6) > 1e-5);
    assert_int_equal(fr_iso8608_classify(1e-9), '?');
    assert_int_equal(fr_iso8608_classify(1.0), '?');
    assert_true(isnan(fr_iso8608_gd_n0_m3(8)));
}

static void gillespie_psd(void **state)
{
    (void)state;
    /* Errata (seed 001): the G0 exponents are negative, and nu0 = 0.05 cycle/ft (not 0.5). */
    assert_true(FR_GILLESPIE_G0_ROUGH_FT == 1.25e-5);
    assert_true(FR_GILLESPIE_G0_SMOOTH_FT == 1.25e-6);
    assert_true(FR_GILLESPIE_NU0_PER_FT == 0.05);
    fr_road_psd r = fr_road_gillespie_ft(FR_GILLESPIE_G0_ROUGH_FT, FR_GILLESPIE_NU0_PER_FT);
    /* in course units: Gz(nu) = G0 [1 + (nu0/nu)^2]/(2 pi nu)^2 [ft^2/(cycle/ft)] */
    for (double nu_ft = 0.01; nu_ft < 10; nu_ft *= 1.7) {
        double gz_ft = 1.25e-5 * (1 + pow(0.05 / nu_ft, 2)) / pow(2 * M_PI * nu_ft, 2);
        double gz_si = fr_road_psd_spatial(&r, nu_ft / QF_FT_M);
        qf_rel(gz_si, gz_ft * QF_FT_M * QF_FT_M * QF_FT_M, 1e-12, "Gz ft^3 -> m^3");
    }
    fr_road_psd s = fr_road_gillespie_ft(FR_GILLESPIE_G0_SMOOTH_FT, 0.05);
    qf_rel(fr_road_psd_spatial(&r, 0.3) / fr_road_psd_spatial(&s, 0.3), 10, 1e-12, "rough/smooth");
    /* Ga(f) = 4 pi^2 V G0 (f^2 + nu0^2 V^2) */
    for (double v = 5; v < 40; v *= 2)
        for (double f = 0.1; f < 100; f *= 3) {
            double want = 4 * M_PI * M_PI * v * r.g0_m_per_cycle *
                          (f * f + r.nu0_cycles_per_m * r.nu0_cycles_per_m * v * v);
            qf_rel(fr_road_accel_psd(&r, v, f), want, 1e-12, "Ga closed form");
        }
    /* Erratum: at a fixed temporal frequency, Ga grows about linearly with speed. */
    qf_rel(fr_road_accel_psd(&r, 40, 50) / fr_road_accel_psd(&r, 20, 50), 2.0, 0.015,
           "Ga ~ V at fixed f");
    /* the variance of elevation is the same in space and in time over matching bands */
    double sum_t = 0, sum_x = 0;
    const double v = 20, n1 = 0.05, n2 = 5;
    const int N = 200000;
    for (int i = 0; i < N; i++) {
        double n = n1 + (n2 - n1) * (i + 0.5) / N;
        sum_x += fr_road_psd_spatial(&r, n) * (n2 - n1) / N;
        sum_t += fr_road_psd_temporal(&r, v, n * v) * v * (n2 - n1) / N;
    }
    qf_rel(sum_t, sum_x, 1e-12, "variance invariant");
    assert_true(fr_road_psd_spatial(&r, 0) == 0.0);
}

static void profile_deterministic(void **state)
{
    (void)state;
    enum { N = 4096 };
    static double a[N], b[N], c[N];
    fr_profile_spec sp = {fr_road_iso8608(2), 0.1, 42, 0, 0};
    assert_int_equal(fr_road_profile(&sp, N, a, NULL), FR_OK);
    assert_int_equal(fr_road_profile(&sp, N, b, NULL), FR_OK);
    assert_memory_equal(a, b, sizeof a);
    sp.seed = 43;
    assert_int_equal(fr_road_profile(&sp, N, c, NULL), FR_OK);
    assert_true(memcmp(a, c, sizeof a) != 0);
    /* independent route: the same phases from the generator, summed as cosines directly */
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 42);
    static double phi[N / 2];
    for (int k = 1; k < N / 2; k++)
        phi[k] = 2 * M_PI * gsl_rng_uniform(rng);
    gsl_rng_free(rng);
    const double L = N * 0.1, dn = 1 / L;
    fr_road_psd psd = fr_road_iso8608(2);
    double var = 0;
    for (int k = 1; k < N / 2; k++)
        var += fr_road_psd_spatial(&psd, k * dn) * dn;
    for (int j = 0; j < N; j += 511) {
        double z = 0;
        for (int k = 1; k < N / 2; k++)
            z += sqrt(2 * fr_road_psd_spatial(&psd, k * dn) * dn) *
                 cos(2 * M_PI * (double)k * j / N + phi[k]);
        qf_near(a[j], z, 1e-9 * sqrt(var), "FFT = direct cosine sum");
    }
    double ss = 0;
    for (int j = 0; j < N; j++)
        ss += a[j] * a[j];
    qf_rel(ss / N, var, 1e-9, "profile variance = integral of PSD (Parseval)");
}

static void profile_psd_matches_class(void **state)
{
    (void)state;
    enum { N = 1 << 17, SEG = 2048 };
    double *z = malloc(N * sizeof *z), psd[SEG / 2 + 1];
    assert_non_null(z);
    for (int cls = 0; cls < 8; cls += 3) {
        fr_profile_spec sp = {fr_road_iso8608(cls), 0.05, 7, 0.011, 2.83};
        assert_int_equal(fr_road_profile(&sp, N, z, NULL), FR_OK);
        const double fs = 1 / sp.spacing_m; /* samples per m: PSD per cycle/m */
        assert_int_equal(fr_psd_welch(z, N, fs, SEG, psd, NULL), FR_OK);
        /* octave bands from 0.08 to 2.56 cycle/m: the average estimate within 15% */
        for (double lo = 0.08; lo < 2.5; lo *= 2) {
            double est = 0, tgt = 0;
            int cnt = 0;
            for (int k = 1; k < SEG / 2; k++) {
                double n = k * fs / SEG;
                if (n >= lo && n < 2 * lo) {
                    est += psd[k];
                    tgt += fr_road_psd_spatial(&sp.psd, n);
                    cnt++;
                }
            }
            assert_true(cnt > 2);
            qf_rel(est / tgt, 1.0, 0.15, "Welch PSD / class PSD in an octave");
            /* and the class of the estimate at n0 */
        }
        double k0 = 0.1 * SEG / fs, e0 = 0;
        int c0 = 0;
        for (int k = (int)(k0 * 0.8); k <= (int)(k0 * 1.25); k++) {
            e0 += psd[k] * pow(k * fs / SEG / 0.1, 2);
            c0++;
        }
        assert_int_equal(fr_iso8608_classify(e0 / c0), 'A' + cls);
    }
    free(z);
}

static void welch_known_signals(void **state)
{
    (void)state;
    enum { N = 1 << 14, SEG = 1024 };
    static double x[N];
    double p[SEG / 2 + 1];
    const double fs = 100.0, f0 = 12.5, A = 0.3; /* f0 on a bin: 12.5 = 128 fs/SEG */
    for (int i = 0; i < N; i++)
        x[i] = A * sin(2 * M_PI * f0 * i / fs);
    assert_int_equal(fr_psd_welch(x, N, fs, SEG, p, NULL), FR_OK);
    double tot = 0;
    for (int k = 0; k <= SEG / 2; k++)
        tot += p[k] * fs / SEG;
    qf_rel(tot, A * A / 2, 1e-6, "sine power A^2/2");
    /* white noise of variance s^2: flat one-sided density 2 s^2/fs */
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 1);
    for (int i = 0; i < N; i++)
        x[i] = gsl_rng_uniform(rng) - 0.5; /* variance 1/12 */
    gsl_rng_free(rng);
    assert_int_equal(fr_psd_welch(x, N, fs, SEG, p, NULL), FR_OK);
    double mean = 0;
    for (int k = 10; k < SEG / 2 - 10; k++)
        mean += p[k];
    mean /= SEG / 2 - 20;
    qf_rel(mean, 2.0 / 12.0 / fs, 0.03, "white noise density");
    assert_int_equal(fr_psd_welch(x, 100, fs, SEG, p, NULL), FR_ERR_INPUT);
    assert_int_equal(fr_psd_welch(x, N, fs, 1000, p, NULL), FR_ERR_INPUT);
}

static void profile_bad_input(void **state)
{
    (void)state;
    double z[64];
    fr_profile_spec sp = {fr_road_iso8608(0), 0.1, 1, 0, 0};
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_road_profile(&sp, 63, z, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "power of two"));
    sp.spacing_m = 0;
    assert_int_equal(fr_road_profile(&sp, 64, z, NULL), FR_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(iso8608_classes),       cmocka_unit_test(gillespie_psd),
        cmocka_unit_test(profile_deterministic), cmocka_unit_test(profile_psd_matches_class),
        cmocka_unit_test(welch_known_signals),   cmocka_unit_test(profile_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
