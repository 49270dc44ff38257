/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Time responses: seed 003's quarter-car step, exact discretisation checks, half-car delay,
 * sine steady state against the transfer function, seeded random roads. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <complex.h>
#include <math.h>
#include <string.h>

#include "flatride/response.h"

static void near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.8g, want %.8g +- %.3g\n", what, got, want, tol);
        fail();
    }
}

/* 3 s at 1 ms, the whole record in the RMS window. */
static fr_response_config cfg_3s_1ms(void)
{
    return (fr_response_config){.duration_s = 3.0, .dt_s = 1e-3};
}

/* Seed 003 baseline (errata: Table 1's Cs 1000, Kt 190000 are not what its results use). */
static const fr_quarter_car seed003 = { 400, 40, 21000, 150000, 1500, 0 };

static void seed003_quarter_step(void **state)
{
    (void)state;
    fr_road_input in = { .kind = FR_ROAD_STEP, .height_m = 0.1 };
    fr_response_config cfg = cfg_3s_1ms();
    cfg.dt_s = 1e-4;
    fr_response r;
    assert_int_equal(fr_response_quarter(&seed003, &in, &cfg, &r, NULL), FR_OK);
    const fr_response_metrics *m = &r.metrics;
    /* Table 3 row 1: 0.1569, 0.1268, 16.776 / -2.969, 0.050 / -0.115, 0.0268 / -0.100. The
     * seed's table was sampled coarsely, so its peaks are a little low: within a few % here. */
    near(m->sprung_max_m, 0.1569, 0.01 * 0.1569, "max sprung");
    near(m->unsprung_max_m[0], 0.1268, 0.01 * 0.1268, "max unsprung");
    near(m->accel_max_m_s2, 16.776, 0.03 * 16.776, "max acceleration");
    near(m->travel_max_m[0], 0.050, 0.03 * 0.050, "travel max");
    near(m->travel_min_m[0], -0.115, 0.03 * 0.115, "travel min");
    near(m->wheel_defl_max_m[0], 0.0268, 0.02 * 0.0268, "wheel deflection max");
    near(m->wheel_defl_min_m[0], -0.100, 1e-12, "wheel deflection min (the step itself)");
    /* The true minimum acceleration, -3.31 m/s^2, is a 10 ms dip at 0.076 s during wheel hop
     * that coarse sampling misses; the table's -2.969 (-2.959 in row 9, erratum) is the slow
     * body minimum near 0.35 s, which the model reproduces: */
    near(m->accel_min_m_s2, -3.307, 0.01, "true min acceleration");
    double slow_min = 0.0;
    for (size_t k = 0; k < r.n; k++)
        if (r.t_s[k] > 0.2)
            slow_min = fmin(slow_min, r.accel_m_s2[k]);
    near(slow_min, -2.964, 0.01 * 2.964, "slow min acceleration");
    /* the RMS window is stated, the seed's 0.5829 matches no common window (errata) */
    near(m->rms_start_s, 0.0, 0.0, "rms window start");
    near(m->rms_end_s, 3.0, 0.0, "rms window end");
    /* dynamic tire load: kt x wheel deflection (no tire damping) */
    near(m->tire_load_min_n[0], -150000 * m->wheel_defl_max_m[0], 1e-6, "tire load");
    /* settles on the step */
    near(r.sprung_m[r.n - 1], 0.1, 2e-4, "settled");
    fr_response_free(&r);
    fr_response_free(NULL);
}

static void discretisation_independent_of_dt(void **state)
{
    (void)state;
    /* exact discretisation: a step response sampled on a 10 ms grid equals the 0.1 ms one */
    fr_road_input in = { .kind = FR_ROAD_STEP, .height_m = 0.1 };
    fr_response_config a = cfg_3s_1ms(), b = a;
    a.dt_s = 0.01;
    b.dt_s = 0.0001;
    fr_response ra, rb;
    assert_int_equal(fr_response_quarter(&seed003, &in, &a, &ra, NULL), FR_OK);
    assert_int_equal(fr_response_quarter(&seed003, &in, &b, &rb, NULL), FR_OK);
    for (size_t k = 0; k < ra.n; k++) {
        near(ra.sprung_m[k], rb.sprung_m[k * 100], 1e-10, "zs on both grids");
        near(ra.unsprung_m[0][k], rb.unsprung_m[0][k * 100], 1e-10, "zu on both grids");
    }
    fr_response_free(&ra);
    fr_response_free(&rb);
}

static double complex road_gain(const fr_quarter_car *q, double f)
{
    double w = 2 * M_PI * f;
    double complex ks = q->spring_rate_n_per_m + I * w * q->damping_n_s_per_m;
    double complex a = ks - w * w * q->sprung_mass_kg, b = -ks;
    double complex c = -ks, d = ks + q->tire_rate_n_per_m - w * w * q->unsprung_mass_kg;
    double complex det = a * d - b * c;
    return -b * q->tire_rate_n_per_m / det; /* Zs/Zr */
}

static void sine_steady_state_matches_transfer_function(void **state)
{
    (void)state;
    fr_road_input in = { .kind = FR_ROAD_SINE, .height_m = 0.01, .freq_hz = 1.5 };
    fr_response_config cfg = cfg_3s_1ms();
    cfg.duration_s = 12.0;
    fr_response r;
    assert_int_equal(fr_response_quarter(&seed003, &in, &cfg, &r, NULL), FR_OK);
    double amp = 0.0;
    for (size_t k = 0; k < r.n; k++)
        if (r.t_s[k] > 8.0)
            amp = fmax(amp, fabs(r.sprung_m[k]));
    near(amp, 0.01 * cabs(road_gain(&seed003, 1.5)), 0.002 * amp, "steady amplitude");
    fr_response_free(&r);
}

static void half_car_delay_and_bump(void **state)
{
    (void)state;
    fr_full_car c = { 0 };
    c.sprung_mass_kg = 400;
    c.pitch_inertia_kg_m2 = 1100;
    c.roll_inertia_kg_m2 = 300;
    c.cg_to_front_m = 1.4;
    c.cg_to_rear_m = 1.47;
    c.half_track_front_m = c.half_track_rear_m = 0.7;
    c.spring_front_n_per_m = c.spring_rear_n_per_m = 10500;
    c.damper_front_n_s_per_m = c.damper_rear_n_s_per_m = 750;
    c.tire_rate_front_n_per_m = c.tire_rate_rear_n_per_m = 75000;
    c.unsprung_front_kg = c.unsprung_rear_kg = 20;
    fr_road_input in = { .kind = FR_ROAD_STEP, .height_m = 0.1, .speed_m_per_s = 10.0 };
    fr_response_config cfg = cfg_3s_1ms();
    fr_response r;
    assert_int_equal(fr_response_half(&c, &in, &cfg, &r, NULL), FR_OK);
    assert_int_equal(r.wheels, 2);
    double lag = 2.87 / 10.0;
    for (size_t k = 0; k < r.n; k++) {
        if (r.t_s[k] < lag - 1e-9)
            near(r.road_m[1][k], 0.0, 0.0, "rear road before the lag");
        else
            near(r.road_m[1][k], 0.1, 0.0, "rear road after the lag");
    }
    assert_true(r.metrics.pitch_max_rad > 0.0); /* nose up first */
    near(r.sprung_m[r.n - 1], 0.1, 0.002, "settled");
    fr_response_free(&r);

    fr_road_input bump = { .kind = FR_ROAD_BUMP, .height_m = 0.05, .length_m = 1.0,
                           .speed_m_per_s = 10.0 };
    cfg.duration_s = 6.0;
    assert_int_equal(fr_response_half(&c, &bump, &cfg, &r, NULL), FR_OK);
    near(r.sprung_m[r.n - 1], 0.0, 1e-4, "back to rest after the bump");
    assert_true(r.metrics.sprung_max_m > 0.0 && r.metrics.sprung_max_m < 0.05);
    fr_response_free(&r);
}

/* Wheel lift-off: the course car (slides 10-25) over its 2 in step pulls its tire to a
 * dynamic load of about -11186 N against a static (ms + mus) g = 3852 N, so the tire leaves
 * the road; every response says when and by how much. A sine at the wheel-hop frequency
 * lifts the wheel off above an amplitude, and the half car checks each axle on its own
 * static share. */
static void lift_off_against_static_load(void **state)
{
    (void)state;
    const double lb_s2_in = 4.4482216152605 / 0.0254, lb_in = 4.4482216152605 / 0.0254;
    const fr_quarter_car course = { 1.907 * lb_s2_in, 0.336 * lb_s2_in, 117.6 * lb_in,
                                    2266.5 * lb_in,
                                    0.3 * 2.0 * sqrt(117.6 * lb_in * 1.907 * lb_s2_in), 0 };
    fr_road_input in = { .kind = FR_ROAD_STEP, .height_m = 2 * 0.0254 };
    fr_response_config cfg = cfg_3s_1ms();
    cfg.dt_s = 1e-4;
    fr_response r;
    assert_int_equal(fr_response_quarter(&course, &in, &cfg, &r, NULL), FR_OK);
    const fr_response_metrics *m = &r.metrics;
    near(m->static_tire_load_n[0], (1.907 + 0.336) * 386.08858 * 4.4482216152605, 0.5,
         "static (ms + mus) g");
    near(m->tire_load_min_n[0], -11186, 15, "dynamic load");
    near(m->tire_force_min_n[0], m->static_tire_load_n[0] + m->tire_load_min_n[0], 1e-9,
         "static + dynamic");
    assert_true(m->tire_force_min_n[0] < -7000);
    assert_true(m->lift_off_s[0] > 0.02 && m->lift_off_s[0] < 0.03);
    assert_true(m->static_tire_load_n[0] + r.tire_load_n[0][(size_t)(m->lift_off_s[0] / cfg.dt_s + 0.5)] < 0);
    assert_true(m->airborne_s[0] > 0.0);
    fr_response_free(&r);
    /* seed 003's car on its 0.1 m step keeps its tire on the road */
    assert_int_equal(fr_response_quarter(&seed003, &(fr_road_input){ .kind = FR_ROAD_STEP,
                                                                     .height_m = 0.1 },
                                         &cfg, &r, NULL), FR_OK);
    assert_true(isnan(r.metrics.lift_off_s[0]));
    assert_true(r.metrics.tire_force_min_n[0] > 0.0);
    near(r.metrics.airborne_s[0], 0.0, 0.0, "never airborne");
    fr_response_free(&r);
    /* harmonic input at the wheel-hop frequency: 1 mm stays on, 30 mm lifts off */
    cfg = cfg_3s_1ms();
    fr_road_input sine = { .kind = FR_ROAD_SINE, .height_m = 0.001, .freq_hz = 10.0 };
    assert_int_equal(fr_response_quarter(&seed003, &sine, &cfg, &r, NULL), FR_OK);
    assert_true(isnan(r.metrics.lift_off_s[0]));
    fr_response_free(&r);
    sine.height_m = 0.03;
    assert_int_equal(fr_response_quarter(&seed003, &sine, &cfg, &r, NULL), FR_OK);
    assert_true(r.metrics.lift_off_s[0] > 0.0);
    fr_response_free(&r);
    /* half car: each axle against its own share, Ms g lr/l + 2 mus g at the front */
    fr_full_car c = { 0 };
    c.sprung_mass_kg = 400;
    c.pitch_inertia_kg_m2 = 1100;
    c.roll_inertia_kg_m2 = 300;
    c.cg_to_front_m = 1.4;
    c.cg_to_rear_m = 1.47;
    c.half_track_front_m = c.half_track_rear_m = 0.7;
    c.spring_front_n_per_m = c.spring_rear_n_per_m = 10500;
    c.damper_front_n_s_per_m = c.damper_rear_n_s_per_m = 750;
    c.tire_rate_front_n_per_m = c.tire_rate_rear_n_per_m = 75000;
    c.unsprung_front_kg = c.unsprung_rear_kg = 20;
    fr_road_input step = { .kind = FR_ROAD_STEP, .height_m = 0.1, .speed_m_per_s = 10.0 };
    assert_int_equal(fr_response_half(&c, &step, &cfg, &r, NULL), FR_OK);
    near(r.metrics.static_tire_load_n[0], (400 * 1.47 / 2.87 + 40) * 9.80665, 1e-9, "front");
    near(r.metrics.static_tire_load_n[1], (400 * 1.4 / 2.87 + 40) * 9.80665, 1e-9, "rear");
    for (int w = 0; w < 2; w++)
        assert_true(isnan(r.metrics.lift_off_s[w]) ==
                    (r.metrics.tire_force_min_n[w] >= 0.0));
    fr_response_free(&r);
}

/* Travel limits: seed 003's step compresses the suspension 0.1125 m and extends it 0.050 m;
 * a 0.1 m bump stop is passed by 12.5 mm, a 60 mm droop limit keeps 10 mm of room. */
static void travel_past_bump_stop_and_droop(void **state)
{
    (void)state;
    fr_road_input in = { .kind = FR_ROAD_STEP, .height_m = 0.1 };
    fr_response_config cfg = cfg_3s_1ms();
    cfg.dt_s = 1e-4;
    fr_response r;
    assert_int_equal(fr_response_quarter(&seed003, &in, &cfg, &r, NULL), FR_OK);
    fr_travel_limits lim;
    fr_response_travel_limits(&r, 0, 0.1, 0.06, &lim);
    near(lim.bump_past_m, 0.0125, 0.002, "past the bump stop");
    assert_true(lim.bump_s > 0.0 && lim.bump_s < 0.1);
    assert_true(r.travel_m[0][(size_t)(lim.bump_s / cfg.dt_s + 0.5)] < -0.1);
    assert_true(r.travel_m[0][(size_t)(lim.bump_s / cfg.dt_s + 0.5) - 1] >= -0.1);
    assert_true(isnan(lim.droop_s));
    near(lim.droop_past_m, 0.050 - 0.06, 0.002, "room to full droop");
    fr_response_travel_limits(&r, 0, NAN, 0.04, &lim); /* no bump stop given */
    assert_true(isnan(lim.bump_s) && isnan(lim.bump_past_m));
    assert_true(lim.droop_s > 0.0);
    fr_response_free(&r);
}

static void random_road_is_seeded(void **state)
{
    (void)state;
    fr_road_input in = { .kind = FR_ROAD_RANDOM, .iso_class = 2, .seed = 42, .speed_m_per_s = 20 };
    fr_response_config cfg = cfg_3s_1ms();
    fr_response a, b, c;
    assert_int_equal(fr_response_quarter(&seed003, &in, &cfg, &a, NULL), FR_OK);
    assert_int_equal(fr_response_quarter(&seed003, &in, &cfg, &b, NULL), FR_OK);
    in.seed = 43;
    assert_int_equal(fr_response_quarter(&seed003, &in, &cfg, &c, NULL), FR_OK);
    assert_memory_equal(a.sprung_m, b.sprung_m, a.n * sizeof(double));
    assert_true(memcmp(a.sprung_m, c.sprung_m, a.n * sizeof(double)) != 0);
    /* class C gives RMS body acceleration of the order of 1 m/s^2 at 20 m/s */
    assert_true(a.metrics.rms_accel_m_s2 > 0.2 && a.metrics.rms_accel_m_s2 < 5.0);
    /* starts at rest on the road: no start-up jump in wheel deflection */
    near(a.unsprung_m[0][0] - a.road_m[0][0], 0.0, 1e-9, "at rest on the road");
    fr_response_free(&a);
    fr_response_free(&b);
    fr_response_free(&c);
}

static void bad_inputs(void **state)
{
    (void)state;
    fr_full_car c = { 0 };
    fr_road_input in = { .kind = FR_ROAD_STEP, .height_m = 0.1, .speed_m_per_s = 0.0 };
    fr_response_config cfg = cfg_3s_1ms();
    fr_response r;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_response_half(&c, &in, &cfg, &r, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "speed must be > 0"));
    in.kind = FR_ROAD_BUMP;
    in.speed_m_per_s = 10;
    in.length_m = 0;
    fr_error_clear(&err);
    assert_int_equal(fr_response_quarter(&seed003, &in, &cfg, &r, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "bump length"));
    cfg.dt_s = 0;
    assert_int_equal(fr_response_quarter(&seed003, &in, &cfg, &r, NULL), FR_ERR_INPUT);
}

/* A decaying oscillation 1 - e^(-t/tau) cos(w t) sampled finely: its last excursion past 5%
 * ends before the envelope tau ln(20) and after the last crossing of the 5% band, found here by
 * its own search of the envelope peaks; a record that ends outside the band has none. */
static void settling_time_of_a_decay(void **state)
{
    (void)state;
    enum { N = 20001 };
    static double t[N], y[N];
    const double tau = 0.3, w = 2 * M_PI * 1.5, dt = 1e-4;
    for (int k = 0; k < N; k++) {
        t[k] = k * dt;
        y[k] = 1.0 - exp(-t[k] / tau) * cos(w * t[k]);
    }
    double ts = fr_settling_time_s(t, y, N, 1.0, 0.05);
    assert_true(ts > 0 && ts <= tau * log(20.0) + dt);
    /* independent: the last sample whose error exceeds 5% is one step before ts */
    int last = -1;
    for (int k = 0; k < N; k++)
        if (fabs(y[k] - 1.0) > 0.05)
            last = k;
    assert_true(last >= 0);
    assert_true(fabs(ts - t[last + 1]) < 1e-12);
    /* inside from the start; ends outside; degenerate inputs */
    double flat[3] = {1.0, 1.01, 0.99}, tt[3] = {0, 1, 2};
    assert_true(fr_settling_time_s(tt, flat, 3, 1.0, 0.05) == 0.0);
    double late[3] = {1.0, 1.0, 2.0};
    assert_true(isnan(fr_settling_time_s(tt, late, 3, 1.0, 0.05)));
    assert_true(isnan(fr_settling_time_s(tt, flat, 0, 1.0, 0.05)));
    assert_true(isnan(fr_settling_time_s(tt, flat, 3, 0.0, 0.05)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(seed003_quarter_step),
        cmocka_unit_test(discretisation_independent_of_dt),
        cmocka_unit_test(sine_steady_state_matches_transfer_function),
        cmocka_unit_test(half_car_delay_and_bump),
        cmocka_unit_test(random_road_is_seeded),
        cmocka_unit_test(lift_off_against_static_load),
        cmocka_unit_test(travel_past_bump_stop_and_droop),
        cmocka_unit_test(bad_inputs),
        cmocka_unit_test(settling_time_of_a_decay),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
