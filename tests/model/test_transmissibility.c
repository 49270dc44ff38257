/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Transmissibility (slides 45-75, seed 001): the complex solve against Gillespie's closed forms
 * with the errata applied (K1 = kt/ms, K2 = ks/ms, axle numerator K2 w^2, body denominator w^2),
 * limits, peaks and the parameter families. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <complex.h>
#include <math.h>

#include "flatride/quarter.h"
#include "flatride/transmissibility.h"
#include "quarter_fixtures.h"

typedef struct closed {
    double complex road;
    double axle, body;
} closed;

/* Gillespie, Fundamentals of Vehicle Dynamics (seed 001), corrected; ct = 0. */
static closed gillespie(const fr_quarter_car *q, double f)
{
    const double w = 2 * M_PI * f;
    const double mu = q->unsprung_mass_kg / q->sprung_mass_kg;
    const double C = q->damping_n_s_per_m / q->sprung_mass_kg;
    const double K1 = q->tire_rate_n_per_m / q->sprung_mass_kg;
    const double K2 = q->spring_rate_n_per_m / q->sprung_mass_kg;
    const double w2 = w * w, w3 = w2 * w, w4 = w2 * w2;
    const double complex den =
        (mu * w4 - (K1 + K2 * mu + K2) * w2 + K1 * K2) + I * (K1 * C * w - (1 + mu) * C * w3);
    closed c;
    c.road = (K1 * K2 + I * K1 * C * w) / den;
    c.axle = cabs(K2 * w2 + I * C * w3) / cabs(den);
    c.body = cabs(mu * w4 - (K1 + K2) * w2 + I * C * w3) / cabs(den);
    return c;
}

static fr_quarter_car cars(int i)
{
    fr_quarter_car q = i == 1 ? qf_clio() : qf_course_car();
    if (i == 2)
        q.damping_n_s_per_m = 0.0;
    if (i == 3)
        q = fr_quarter_with_damping_ratio(&q, 1.2);
    if (i == 4)
        q.unsprung_mass_kg = 0.4 * q.sprung_mass_kg;
    return q;
}

static void closed_forms_agree(void **state)
{
    (void)state;
    enum { N = 400 };
    double f[N];
    fr_logspace(0.05, 100.0, N, f);
    fr_gain g[N];
    for (int c = 0; c < 5; c++) {
        fr_quarter_car q = cars(c);
        assert_int_equal(fr_quarter_gains(&q, f, N, g, NULL), FR_OK);
        for (int i = 0; i < N; i++) {
            closed k = gillespie(&q, f[i]);
            if (c == 2 && fabs(cabs(k.road)) > 1e6)
                continue; /* undamped resonance */
            qf_rel(g[i].road, cabs(k.road), 1e-9, "road gain");
            qf_near(g[i].road_phase_rad, carg(k.road), 1e-9, "road phase");
            qf_rel(g[i].axle, k.axle, 1e-9, "axle gain");
            qf_rel(g[i].body, k.body, 1e-9, "body gain");
        }
    }
}

/* Erratum (slide 49 swaps K1 and K2): with the slide's labels the road gain of the course car
 * peaks near 976 instead of the corrected ~1.9. */
static void slide_49_swap(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    fr_quarter_car sw = q;
    /* swapping the labels = exchanging ks and kt in the formula */
    sw.spring_rate_n_per_m = q.tire_rate_n_per_m;
    sw.tire_rate_n_per_m = q.spring_rate_n_per_m;
    double pk_hz = 0, pk = 0, pk_sw = 0;
    assert_int_equal(fr_quarter_road_gain_peak(&q, 0.1, 50, &pk_hz, &pk, NULL), FR_OK);
    assert_true(pk > 1.2 && pk < 3.0);
    assert_int_equal(fr_quarter_road_gain_peak(&sw, 0.1, 50, NULL, &pk_sw, NULL), FR_OK);
    print_message("corrected peak %.4g at %.4g Hz; slide-49 labels give %.4g\n", pk, pk_hz, pk_sw);
    qf_near(pk_sw, 976.0, 1.0, "slide-49 labels peak near 976");
}

/* No damper at all: the road gain is infinite at the natural frequencies, so the peak is
 * INFINITY at the lower one, not the 1.45e8 the frequency grid happened to reach; any damper,
 * the tire's alone included, bounds it. */
static void undamped_peak_is_unbounded(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    q.damping_n_s_per_m = 0.0;
    q.tire_damping_n_s_per_m = 0.0;
    double f1, f2, pk_hz = 0, pk = 0;
    fr_quarter_eigen_hz(&q, &f1, &f2);
    assert_int_equal(fr_quarter_road_gain_peak(&q, 0.1, 50, &pk_hz, &pk, NULL), FR_OK);
    assert_true(isinf(pk) && pk > 0);
    qf_near(pk_hz, f1, 0.0, "at the body frequency");
    /* a band above the body frequency: the wheel hop is the unbounded one */
    assert_int_equal(fr_quarter_road_gain_peak(&q, 5.0, 50, &pk_hz, &pk, NULL), FR_OK);
    assert_true(isinf(pk));
    qf_near(pk_hz, f2, 0.0, "at the wheel-hop frequency");
    /* no natural frequency in the band: finite */
    assert_int_equal(fr_quarter_road_gain_peak(&q, 2.0, 5.0, &pk_hz, &pk, NULL), FR_OK);
    assert_true(isfinite(pk));
    q.tire_damping_n_s_per_m = 50.0;
    assert_int_equal(fr_quarter_road_gain_peak(&q, 0.1, 50, &pk_hz, &pk, NULL), FR_OK);
    assert_true(isfinite(pk));
}

static void limits(void **state)
{
    (void)state;
    for (int c = 0; c < 5; c++) {
        fr_quarter_car q = cars(c);
        fr_gain lo = fr_quarter_gain_at(&q, 1e-6), hi = fr_quarter_gain_at(&q, 1e5);
        qf_near(lo.road, 1.0, 1e-9, "road gain 1 at 0 Hz");
        qf_near(lo.road_phase_rad, 0.0, 1e-6, "road phase 0 at 0 Hz");
        qf_near(lo.axle, 0.0, 1e-9, "axle gain 0 at 0 Hz");
        qf_near(lo.body, 0.0, 1e-9, "body gain 0 at 0 Hz");
        qf_near(hi.body, 1.0, 1e-4, "body gain -> 1 at high f");
        qf_near(hi.body_phase_rad, 0.0, 1e-3, "body in phase at high f");
        assert_true(hi.road < 1e-4);
        assert_true(hi.axle < 1e-2);
        fr_gain z = fr_quarter_gain_at(&q, 0.0);
        qf_near(z.road, 1.0, 1e-12, "road gain at exactly 0 Hz");
        qf_near(z.axle, 0.0, 1e-12, "axle gain at exactly 0 Hz");
        /* the axle gain -> ks/kt... at low f it grows as ms w^2/ kt */
        const double f = 0.01, w = 2 * M_PI * f;
        qf_rel(fr_quarter_gain_at(&q, f).axle, q.sprung_mass_kg * w * w / q.tire_rate_n_per_m, 2e-3,
               "axle gain ~ ms w^2/kt at low f");
    }
}

/* The road gain peaks near the sprung natural frequency; damping lowers the peak. */
static void peaks(void **state)
{
    (void)state;
    for (int c = 0; c < 2; c++) {
        fr_quarter_car q = cars(c);
        fr_quarter_freqs fr;
        fr_quarter_frequencies(&q, &fr, NULL);
        double pk_hz, pk;
        assert_int_equal(fr_quarter_road_gain_peak(&q, 0.1, 5.0, &pk_hz, &pk, NULL), FR_OK);
        assert_true(fabs(pk_hz / fr.sprung_eigen_hz - 1) < 0.15);
        /* light damping: peak close to the undamped frequency and high */
        fr_quarter_car l = fr_quarter_with_damping_ratio(&q, 0.05);
        double pk2_hz, pk2;
        fr_quarter_road_gain_peak(&l, 0.1, 5.0, &pk2_hz, &pk2, NULL);
        qf_rel(pk2_hz, fr.sprung_eigen_hz, 0.01, "lightly damped peak at f_s");
        assert_true(pk2 > pk);
        /* 1-DOF base excitation: sqrt(1 + 4 zeta^2)/(2 zeta) = 10.05; the tire in series
         * softens the effective spring, so the effective zeta is lower and the peak higher. */
        assert_true(pk2 > 10.05 && pk2 < 1.25 * 10.05);
        /* wheel hop peak shows in the axle gain near hop frequency */
        double f[2000], ax[2000];
        fr_logspace(2, 40, 2000, f);
        fr_quarter_gain_magnitudes(&l, f, 2000, NULL, ax, NULL, NULL);
        int im = 0;
        for (int i = 1; i < 2000; i++)
            if (ax[i] > ax[im])
                im = i;
        qf_rel(f[im], fr.hop_eigen_hz, 0.03, "axle gain peaks at wheel hop");
    }
}

static void families(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    fr_quarter_car a = fr_quarter_vary(&q, FR_PARAM_MASS_RATIO, 0.2);
    qf_rel(a.unsprung_mass_kg, 0.2 * q.sprung_mass_kg, 1e-15, "mass ratio");
    a = fr_quarter_vary(&q, FR_PARAM_SPRING_RATIO, 10);
    qf_rel(a.tire_rate_n_per_m, 10 * q.spring_rate_n_per_m, 1e-15, "kt/ks");
    a = fr_quarter_vary(&q, FR_PARAM_DAMPING_RATIO, 0.7);
    qf_rel(fr_quarter_damping_ratio(&a), 0.7, 1e-14, "zeta");
    a = fr_quarter_vary(&q, FR_PARAM_TIRE_DAMPING, 0.1);
    qf_rel(a.tire_damping_n_s_per_m, 0.1 * q.damping_n_s_per_m, 1e-15, "ct = 0.1 cs");
    a = fr_quarter_vary(&q, FR_PARAM_UNSPRUNG_MASS, 50);
    qf_rel(a.unsprung_mass_kg, 50, 1e-15, "mus");
    a = fr_quarter_vary(&q, FR_PARAM_SPRING_RATE, 3e4);
    qf_rel(a.spring_rate_n_per_m, 3e4, 1e-15, "ks");
    /* Slide 61 (Turkay and Akcay): ct = 0.1 cs lowers the response at wheel hop. */
    fr_quarter_freqs fr;
    fr_quarter_frequencies(&q, &fr, NULL);
    fr_quarter_car t = fr_quarter_vary(&q, FR_PARAM_TIRE_DAMPING, 0.1);
    double g0 = fr_quarter_gain_at(&q, fr.hop_eigen_hz).road;
    double g1 = fr_quarter_gain_at(&t, fr.hop_eigen_hz).road;
    assert_true(g1 < g0);
    /* heavier wheel: lower hop frequency, worse isolation above it */
    fr_quarter_car h = fr_quarter_vary(&q, FR_PARAM_MASS_RATIO, 0.3);
    fr_quarter_freqs fh;
    fr_quarter_frequencies(&h, &fh, NULL);
    assert_true(fh.hop_eigen_hz < fr.hop_eigen_hz);
}

/* The base-excited 1-DOF mount against its complex ratio X/Y = (1 + j 2 zeta r) /
 * (1 - r^2 + j 2 zeta r): magnitude and phase, and the fixed points 1 at r = 0 and sqrt(2). */
static void base_excited_mount(void **state)
{
    (void)state;
    const double zetas[] = {0.0, 0.15, 0.3, 0.6, 1.0};
    for (size_t z = 0; z < sizeof zetas / sizeof zetas[0]; z++) {
        for (double r = 0.0; r < 30.0; r = r * 1.07 + 0.01) {
            if (zetas[z] == 0.0 && fabs(r - 1.0) < 1e-3)
                continue; /* undamped resonance: unbounded */
            double complex h = (1 + I * 2 * zetas[z] * r) / (1 - r * r + I * 2 * zetas[z] * r);
            qf_rel(fr_base_transmissibility(r, zetas[z]), cabs(h), 1e-12, "|X/Y|");
            qf_near(fr_base_transmissibility_phase_rad(r, zetas[z]), carg(h), 1e-12, "phase");
        }
        qf_near(fr_base_transmissibility(0.0, zetas[z]), 1.0, 1e-15, "1 at r = 0");
        qf_near(fr_base_transmissibility(sqrt(2.0), zetas[z]), 1.0, 1e-12, "1 at sqrt 2");
    }
}

static void magnitudes_match_full(void **state)
{
    (void)state;
    fr_quarter_car q = qf_course_car();
    q.tire_damping_n_s_per_m = 50;
    double f[300], r[300], a[300], b[300];
    fr_gain g[300];
    fr_linspace(0, 30, 300, f);
    assert_int_equal(fr_quarter_gains(&q, f, 300, g, NULL), FR_OK);
    assert_int_equal(fr_quarter_gain_magnitudes(&q, f, 300, r, a, b, NULL), FR_OK);
    for (int i = 0; i < 300; i++) {
        assert_true(r[i] == g[i].road && a[i] == g[i].axle && b[i] == g[i].body);
    }
    f[7] = -1;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_quarter_gains(&q, f, 300, g, &err), FR_ERR_INPUT);
    q.sprung_mass_kg = 0;
    assert_int_equal(fr_quarter_gain_magnitudes(&q, f, 1, r, NULL, NULL, NULL), FR_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(closed_forms_agree), cmocka_unit_test(slide_49_swap),
        cmocka_unit_test(undamped_peak_is_unbounded),
        cmocka_unit_test(limits),             cmocka_unit_test(peaks),
        cmocka_unit_test(families),           cmocka_unit_test(magnitudes_match_full),
        cmocka_unit_test(base_excited_mount),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
