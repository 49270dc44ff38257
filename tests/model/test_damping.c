/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride/damping.h against independent routes: the damping ratio against the logarithmic
 * decrement of a numerically integrated free vibration, critical damping against the onset of
 * overshoot, the axle shares against the static equilibrium of a beam on two springs; limits.
 * And the half car built from the vehicle file: the same record as the full car where both
 * exist, dampers on each wheel's share of Ms (not a given corner_weight). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "flatride/damping.h"
#include "flatride/multidof.h"
#include "flatride/vehicle.h"

static void near_rel(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol * fabs(want)))
        fail_msg("%s: %.12g, expected %.12g (rel tol %g)", what, got, want, tol);
}

/* Free vibration x'' = -(c x' + k x)/m from x = 1, v = 0 by RK4; the successive positive peaks
 * (by parabolic interpolation) give the logarithmic decrement. Returns delta over n periods. */
static double log_decrement(double m, double k, double c, int *overshoot)
{
    const double wn = sqrt(k / m), dt = 2.0 * M_PI / wn / 4000.0;
    double x = 1.0, v = 0.0, prev2 = NAN, prev1 = 1.0, first_peak = NAN, last_peak = NAN;
    int peaks = 0;
    *overshoot = 0;
    for (int i = 0; i < 4000 * 6; i++) {
        double k1x = v, k1v = -(c * v + k * x) / m;
        double k2x = v + 0.5 * dt * k1v, k2v = -(c * k2x + k * (x + 0.5 * dt * k1x)) / m;
        double k3x = v + 0.5 * dt * k2v, k3v = -(c * k3x + k * (x + 0.5 * dt * k2x)) / m;
        double k4x = v + dt * k3v, k4v = -(c * k4x + k * (x + dt * k3x)) / m;
        x += dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (x < 0.0)
            *overshoot = 1;
        if (i >= 2 && prev1 > prev2 && prev1 >= x && prev1 > 0.0) {
            /* vertex of the parabola through the three samples */
            double a = 0.5 * (prev2 + x) - prev1, b = 0.5 * (x - prev2);
            double peak = prev1 - b * b / (4.0 * a);
            if (peaks == 0)
                first_peak = peak;
            last_peak = peak;
            peaks++;
        }
        prev2 = prev1;
        prev1 = x;
    }
    /* the start x = 1 is itself a peak of the damped motion only approximately; count from the
     * first interior peak */
    return peaks >= 2 ? log(first_peak / last_peak) / (peaks - 1) : NAN;
}

static void test_ratio_matches_log_decrement(void **state)
{
    (void)state;
    const double m = 312.0, k = 21000.0;
    const double zetas[] = {0.05, 0.2, 0.4};
    for (size_t i = 0; i < sizeof zetas / sizeof zetas[0]; i++) {
        double c = fr_damping_coefficient(zetas[i], k, m);
        int over;
        double delta = log_decrement(m, k, c, &over);
        /* delta = 2 pi zeta / sqrt(1 - zeta^2) for viscous damping */
        double zeta_numeric = delta / sqrt(4.0 * M_PI * M_PI + delta * delta);
        near_rel(zeta_numeric, zetas[i], 1e-6, "zeta from the log decrement");
        near_rel(fr_damping_ratio(c, k, m), zetas[i], 1e-15, "round trip zeta -> c -> zeta");
    }
}

static void test_critical_is_onset_of_overshoot(void **state)
{
    (void)state;
    const double m = 45.0, k = 190000.0;
    double cc = fr_critical_damping(k, m);
    int over;
    log_decrement(m, k, 0.97 * cc, &over);
    assert_true(over);
    log_decrement(m, k, 1.0 * cc, &over);
    assert_false(over);
    near_rel(fr_damping_ratio(cc, k, m), 1.0, 1e-15, "critical has ratio 1");
    assert_true(fr_damping_coefficient(0.0, k, m) == 0.0);
}

/* Static equilibrium of a rigid beam (c.g. at 0, front support at +lf, rear at -lr) on springs
 * kf, kr under weight W: solve for bounce z and pitch theta, return the front support force.
 * The force does not depend on kf, kr: a statically determinate beam. */
static void beam_forces(double w, double lf, double lr, double kf, double kr, double *ff,
                        double *fr)
{
    /* kf (z + lf t) + kr (z - lr t) = w;  kf (z + lf t) lf - kr (z - lr t) lr = 0 */
    double a11 = kf + kr, a12 = kf * lf - kr * lr;
    double a21 = kf * lf - kr * lr, a22 = kf * lf * lf + kr * lr * lr;
    double det = a11 * a22 - a12 * a21;
    double z = (w * a22) / det, t = (-a21 * w) / det;
    *ff = kf * (z + lf * t);
    *fr = kr * (z - lr * t);
}

static void test_axle_share_is_static_equilibrium(void **state)
{
    (void)state;
    const double ms = 1300.0, lf = 1.05, lr = 1.62, g = 9.80665;
    double ff, fr;
    beam_forces(ms * g, lf, lr, 38000.0, 29000.0, &ff, &fr);
    near_rel(fr_axle_share_kg(ms, lf, lr, FR_AXLE_FRONT), ff / g, 1e-12, "front share");
    near_rel(fr_axle_share_kg(ms, lf, lr, FR_AXLE_REAR), fr / g, 1e-12, "rear share");
    near_rel(fr_corner_share_kg(ms, lf, lr, FR_AXLE_FRONT), ff / g / 2, 1e-12, "front corner");
    near_rel(fr_axle_share_kg(ms, lf, lr, FR_AXLE_FRONT) + fr_axle_share_kg(ms, lf, lr, FR_AXLE_REAR),
             ms, 1e-15, "shares add up to Ms");
}

static void test_axle_share_limits(void **state)
{
    (void)state;
    near_rel(fr_axle_share_kg(1000.0, 1.3, 1.3, FR_AXLE_REAR), 500.0, 1e-15, "c.g. mid-way");
    /* c.g. almost over the front axle: the front carries it all */
    near_rel(fr_axle_share_kg(1000.0, 1e-9, 2.5, FR_AXLE_FRONT), 1000.0, 1e-8, "c.g. over front");
    assert_true(fr_axle_share_kg(1000.0, 1e-9, 2.5, FR_AXLE_REAR) < 1e-5);
    assert_true(isnan(fr_axle_share_kg(1000.0, 0.0, 0.0, FR_AXLE_FRONT)));
    assert_true(isnan(fr_corner_share_kg(1000.0, -1.0, 0.5, FR_AXLE_REAR)));
}

static fr_vehicle *parse(const char *text)
{
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_parse(text, strlen(text), "test.ini", &err);
    if (!v)
        fail_msg("%s", err.message);
    return v;
}

#define CAR_BODY                                                                               \
    "[vehicle]\nname = t\n[body]\nsprung_mass = 1200 kg\npitch_inertia = 1800 kg*m^2\n"     \
    "cg_to_front = 1.1 m\ncg_to_rear = 1.5 m\n"
#define CAR_ENDS                                                                               \
    "[front]\nspring_rate = 24000 N/m\ntire_rate = 200000 N/m\nunsprung_mass = 40 kg\n"     \
    "damping_ratio = 0.25\n"                                                                 \
    "[rear]\nspring_rate = 21000 N/m\ntire_rate = 200000 N/m\nunsprung_mass = 45 kg\n"
#define CAR_ROLL "roll_inertia = 450 kg*m^2\ntrack_front = 1.5 m\ntrack_rear = 1.5 m\n"

static void test_half_car_is_the_full_car(void **state)
{
    (void)state;
    fr_vehicle *full = parse(CAR_BODY CAR_ROLL CAR_ENDS);
    fr_vehicle *half = parse(CAR_BODY CAR_ENDS);
    fr_full_car a, b, c;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_full_car(full, &a, &err), FR_OK);
    assert_int_equal(fr_vehicle_half_car(full, &b, &err), FR_OK);
    assert_memory_equal(&a, &b, sizeof a);
    assert_int_equal(fr_vehicle_full_car(half, &c, NULL), FR_ERR_INPUT);
    assert_int_equal(fr_vehicle_half_car(half, &c, &err), FR_OK);
    assert_int_equal(fr_full_car_check(&c, &err), FR_OK);
    /* every value the bounce-pitch model reads is the full car's */
    near_rel(c.damper_front_n_s_per_m, a.damper_front_n_s_per_m, 0.0, "front damper");
    near_rel(c.damper_rear_n_s_per_m, a.damper_rear_n_s_per_m, 0.0, "rear damper");
    near_rel(c.sprung_mass_kg, a.sprung_mass_kg, 0.0, "Ms");
    /* front: the given 0.25 on 24000 N/m and 1200 x 1.5 / 2.6 / 2 kg; rear: the key default 0.3 */
    near_rel(c.damper_front_n_s_per_m, 2 * 0.25 * sqrt(24000.0 * 1200 * 1.5 / 2.6 / 2), 1e-14,
             "front damper value");
    near_rel(c.damper_rear_n_s_per_m, 2 * 0.3 * sqrt(21000.0 * 1200 * 1.1 / 2.6 / 2), 1e-14,
             "rear damper value");
    fr_vehicle_destroy(full);
    fr_vehicle_destroy(half);
}

static void test_given_corner_weight_does_not_change_the_dampers(void **state)
{
    (void)state;
    /* corner_weight holding the tire load (sprung + unsprung): the full car used it as the
     * damped mass, the half car used Ms lr / l / 2, so one car had two dampers */
    fr_vehicle *v = parse(CAR_BODY CAR_ROLL CAR_ENDS "corner_weight = 300 kg\n");
    fr_full_car a, b;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_full_car(v, &a, &err), FR_OK);
    near_rel(a.damper_rear_n_s_per_m,
             fr_damping_coefficient(0.3, 21000.0, fr_corner_share_kg(1200, 1.1, 1.5, FR_AXLE_REAR)),
             1e-15, "rear damper on Ms lf / l / 2");
    fr_vehicle_destroy(v);
    fr_vehicle *h = parse(CAR_BODY CAR_ENDS "corner_weight = 300 kg\n");
    assert_int_equal(fr_vehicle_half_car(h, &b, &err), FR_OK);
    near_rel(b.damper_rear_n_s_per_m, a.damper_rear_n_s_per_m, 0.0, "half car = full car");
    fr_vehicle_destroy(h);
}

/* The damped frequency is the imaginary part of the roots of s^2 + 2 zeta w s + w^2 = 0, in
 * whatever unit w is given (Hz in, Hz out), and 0 where the roots are real. */
static void test_damped_frequency_is_the_root_imaginary_part(void **state)
{
    (void)state;
    for (double zeta = 0.0; zeta < 0.999; zeta += 0.037) {
        double w = 7.5, b = 2 * zeta * w, disc = b * b - 4 * w * w; /* < 0: complex roots */
        double im = sqrt(-disc) / 2;
        assert_true(fabs(fr_damped_frequency(w, zeta) - im) <= 1e-12 * w);
        assert_true(fabs(fr_damped_frequency(w / (2 * M_PI), zeta) - im / (2 * M_PI)) <= 1e-12 * w);
    }
    assert_true(fr_damped_frequency(3.0, 1.0) == 0.0);
    assert_true(fr_damped_frequency(3.0, 1.5) == 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ratio_matches_log_decrement),
        cmocka_unit_test(test_damped_frequency_is_the_root_imaginary_part),
        cmocka_unit_test(test_critical_is_onset_of_overshoot),
        cmocka_unit_test(test_axle_share_is_static_equilibrium),
        cmocka_unit_test(test_axle_share_limits),
        cmocka_unit_test(test_half_car_is_the_full_car),
        cmocka_unit_test(test_given_corner_weight_does_not_change_the_dampers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
