/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sweep: axis specs, metric values against the closed form of the bounce/pitch modes,
 * gaps, and its chart (built without any renderer). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../chart/chart_test_util.h"
#include "flatride/chart.h"
#include "flatride/sweep.h"
#include "flatride/vehicle.h"

static fr_vehicle *jaguar(void)
{
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &err);
    assert_non_null(v);
    return v;
}

static fr_sweep *sweep_of(const fr_vehicle *v, const char *spec, fr_error *err)
{
    fr_sweep *s = fr_sweep_create(v, err);
    assert_non_null(s);
    if (fr_sweep_add_axis(s, spec, err) != FR_OK) {
        fr_sweep_destroy(s);
        return NULL;
    }
    return s;
}

static void expect_axis(const char *spec, size_t n, double first_si, double last_si)
{
    fr_vehicle *v = jaguar();
    fr_error err = {0};
    fr_sweep *s = sweep_of(v, spec, &err);
    if (!s)
        fail_msg("%s: %s", spec, err.message);
    fr_sweep_axis_view a = fr_sweep_axis_at(s, 0);
    if (a.n != n || fabs(a.si_values[0] - first_si) > 1e-9 * fabs(first_si) + 1e-12 ||
        fabs(a.si_values[n - 1] - last_si) > 1e-9 * fabs(last_si) + 1e-12)
        fail_msg("%s: %zu points %g..%g, expected %zu %g..%g", spec, a.n, a.si_values[0],
                 a.si_values[a.n - 1], n, first_si, last_si);
    fr_sweep_destroy(s);
    fr_vehicle_destroy(v);
}

static void test_axis_specs(void **state)
{
    (void)state;
    expect_axis("front.ride_rate=20..40kN/m:21", 21, 20e3, 40e3);
    expect_axis("front.ride_rate=20..40:5kN/m", 5, 20e3, 40e3);
    expect_axis("front.ride_rate=20..40 kN/m", 21, 20e3, 40e3);  /* default count */
    expect_axis("front.ride_rate=20kN/m..40kN/m:3", 3, 20e3, 40e3);
    expect_axis("front.ride_rate=20..40kN/m/5", 5, 20e3, 40e3);  /* a step: 20 25 30 35 40 */
    expect_axis("front.ride_rate=20..41kN/m/5", 5, 20e3, 40e3);  /* the step stops short */
    expect_axis("front.ride_rate=40..20lb/in:3", 3, 40 * 4.4482216152605 / 0.0254,
                20 * 4.4482216152605 / 0.0254);
    expect_axis("speed=20,40,60mph", 3, 20 * 0.44704, 60 * 0.44704);
    expect_axis("damping_ratio=0.2..0.4/0.1", 3, 0.2, 0.4);      /* a bare ratio */
    expect_axis("study.seed=1,2,3", 3, 1, 3);

    fr_vehicle *v = jaguar();
    static const struct {
        const char *spec;
        fr_status status;
        const char *words;
    } bad[] = {
        {"front.ride_rate", FR_ERR_USAGE, "KEY="},
        {"front.ride_rate=20..40kg", FR_ERR_INPUT, "needs a stiffness"},
        {"front.ride_rate=20..40", FR_ERR_INPUT, "has no unit"},
        {"front.rid_rate=20..40kN/m", FR_ERR_INPUT, "did you mean 'ride_rate'"},
        {"front.ride_rate=20..40kN/m:1", FR_ERR_USAGE, "at least 2"},
        {"front.ride_rate=20..40kN/m:1e9", FR_ERR_USAGE, "N is more than 10000000 points"},
        {"front.ride_rate=20...40kN/m", FR_ERR_USAGE, "exactly two dots"},
        {"front.ride_rate=20..40..60kN/m", FR_ERR_USAGE, "one '..'"},
        {"front.ride_rate=20..40,60kN/m", FR_ERR_USAGE, "not both"},
        {"front.ride_rate=20kN/m..40", FR_ERR_USAGE, "the unit goes after TO"},
        {"front.ride_rate=0x10..0x20kN/m", FR_ERR_USAGE, "FROM is not a number"},
        {"front.ride_rate=20,0x30kN/m", FR_ERR_USAGE, "not a number"},
        {"front.ride_rate=20..20kN/m", FR_ERR_USAGE, "equal"},
        {"front.ride_rate=20kN/m,30kN/m", FR_ERR_USAGE, "once, after the last"},
        {"front.ride_rate=20lb/in..40kN/m", FR_ERR_USAGE, "two different units"},
        {"front.ride_rate=20..40kN/m/0", FR_ERR_USAGE, "STEP"},
        {"study.speeds=20..40mph", FR_ERR_USAGE, "not a single number"},
        {"geometry.style=1,2", FR_ERR_USAGE, "not a single number"},
        {"study.seed=1.5,2", FR_ERR_USAGE, "whole numbers"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        fr_error err = {0};
        fr_sweep *s = sweep_of(v, bad[i].spec, &err);
        if (s || err.status != bad[i].status || !strstr(err.message, bad[i].words))
            fail_msg("%s: status %d '%s', expected %d with '%s'", bad[i].spec, err.status,
                     err.message, bad[i].status, bad[i].words);
    }
    fr_vehicle_destroy(v);
}

/* Bounce/pitch frequencies of a pitch plane from the 2x2 characteristic equation. */
static void closed_form(const fr_pitch_plane *p, double *hi_hz, double *lo_hz)
{
    double m = p->sprung_mass_kg, j = p->pitch_inertia_kg_m2, lf = p->cg_to_front_m,
           lr = p->cg_to_rear_m, kf = p->front_rate_n_per_m, kr = p->rear_rate_n_per_m;
    double a = (kf + kr) / m, b = (kr * lr - kf * lf) / m, c = (kf * lf * lf + kr * lr * lr) / j;
    double k2 = j / m;
    double mid = (a + c) / 2, rad = sqrt((a - c) * (a - c) / 4 + b * b / k2);
    *hi_hz = sqrt(mid + rad) / (2 * M_PI);
    *lo_hz = sqrt(mid - rad) / (2 * M_PI);
}

static void test_values_match_closed_form(void **state)
{
    (void)state;
    fr_vehicle *v = jaguar();
    fr_error err = {0};
    fr_sweep *s = sweep_of(v, "front.ride_rate=1500..3500lb/ft:9", &err);
    assert_non_null(s);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "bounce-pitch.bounce_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "olley-criteria.bounce_to_pitch_ratio", &err), FR_OK);
    assert_string_equal(fr_sweep_metric_at(s, 0).item, "bounce-pitch");
    assert_string_equal(fr_sweep_metric_at(s, 0).unit, "Hz");
    assert_int_equal(fr_sweep_run(s, 0, fr_sweep_point_count(s), &err), FR_OK);
    assert_int_equal(fr_sweep_gap_count(s), 0);
    fr_pitch_plane p;
    assert_int_equal(fr_vehicle_pitch_plane(v, &p, &err), FR_OK);
    for (size_t i = 0; i < 9; i++) {
        p.front_rate_n_per_m = (1500 + 250 * (double)i) * 4.4482216152605 / 0.3048;
        assert_float_equal(fr_sweep_axis_at(s, 0).si_values[i], p.front_rate_n_per_m,
                           1e-9 * p.front_rate_n_per_m);
        double hi, lo;
        closed_form(&p, &hi, &lo);
        double f_pitch = fr_sweep_value(s, i, 0), f_bounce = fr_sweep_value(s, i, 1);
        /* the modes are named by their node; the pair is the two roots */
        double got_hi = fmax(f_pitch, f_bounce), got_lo = fmin(f_pitch, f_bounce);
        assert_float_equal(got_hi, hi, 1e-9 * hi);
        assert_float_equal(got_lo, lo, 1e-9 * lo);
        assert_float_equal(fr_sweep_value(s, i, 2), f_bounce / f_pitch, 1e-6);
    }
    /* the vehicle's own value and metrics: the file's 2364 lb/ft, the course's 1.46 Hz */
    fr_sweep_axis_view a = fr_sweep_axis_at(s, 0);
    assert_true(a.has_vehicle_value);
    assert_float_equal(a.vehicle_si_value, 2364 * 4.4482216152605 / 0.3048, 1e-6);
    assert_string_equal(a.display_unit->name, "lb/ft");
    assert_float_equal(fr_sweep_metric_at(s, 0).vehicle_value, 1.4568, 1e-3);
    char text[128];
    fr_sweep_point_text(s, 4, text, sizeof text);
    assert_string_equal(text, "front.ride_rate=2500 lb/ft");
    fr_sweep_destroy(s);
    fr_vehicle_destroy(v);
}

static void test_metric_errors(void **state)
{
    (void)state;
    fr_vehicle *v = jaguar();
    fr_error err = {0};
    fr_sweep *s = sweep_of(v, "front.ride_rate=20..40kN/m:3", &err);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freqq_hz", &err), FR_ERR_USAGE);
    assert_non_null(strstr(err.message, "--metrics"));
    fr_error_clear(&err);
    assert_int_equal(fr_sweep_add_metric(s, "nosuch.pitch_freq_hz", &err), FR_ERR_USAGE);
    fr_error_clear(&err);
    assert_int_equal(fr_sweep_add_metric(s, "gain.pitch_freq_hz", &err), FR_ERR_USAGE);
    fr_error_clear(&err);
    /* running without a metric is a usage error */
    assert_int_equal(fr_sweep_run(s, 0, 3, &err), FR_ERR_USAGE);
    fr_sweep_destroy(s);
    fr_vehicle_destroy(v);
}

/* A value the vehicle refuses is a gap with a note; the other points are computed. */
static void test_gaps(void **state)
{
    (void)state;
    fr_vehicle *v = jaguar();
    fr_error err = {0};
    fr_sweep *s = sweep_of(v, "front.unsprung_weight=-100..100lb:3", &err);
    assert_non_null(s);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "hop_freq_exact_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_run(s, 0, 3, &err), FR_OK);
    assert_true(isnan(fr_sweep_value(s, 0, 0)));
    assert_non_null(fr_sweep_note(s, 0));
    assert_non_null(strstr(fr_sweep_note(s, 0), "unsprung"));
    assert_null(strchr(fr_sweep_note(s, 0), '\n'));
    /* zero unsprung mass: pitch still computes, a wheel hop does not */
    assert_false(isnan(fr_sweep_value(s, 2, 0)));
    assert_null(fr_sweep_note(s, 2));
    assert_true(fr_sweep_gap_count(s) >= 1);
    fr_sweep_destroy(s);
    fr_vehicle_destroy(v);
}

static void test_chart_axes(void **state)
{
    (void)state;
    fr_vehicle *v = jaguar();
    fr_error err = {0};
    fr_sweep *s = sweep_of(v, "front.ride_rate=20..40kN/m:5", &err);
    assert_int_equal(fr_sweep_add_axis(s, "rear.ride_rate=30,40kN/m", &err), FR_OK);
    assert_int_equal(fr_sweep_point_count(s), 10);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "node_pitch_m", &err), FR_OK);
    assert_int_equal(fr_sweep_run(s, 0, 10, &err), FR_OK);
    /* the first key varies fastest */
    assert_float_equal(fr_sweep_axis_at(s, 1).si_values[1], 40e3, 1e-9);
    fr_chart *c = NULL;
    assert_int_equal(fr_sweep_chart(s, 800, 500, 1, &c, &err), FR_OK);
    assert_non_null(c);
    fr_chart_destroy(c);
    /* a heat map shows one metric */
    c = NULL;
    assert_int_equal(fr_sweep_chart_map(s, 800, 500, 1, &c, &err), FR_ERR_USAGE);
    assert_null(c);
    fr_sweep_destroy(s);
    fr_error_clear(&err);
    s = sweep_of(v, "front.ride_rate=20..40kN/m:5", &err);
    assert_int_equal(fr_sweep_add_axis(s, "body.cg_to_front=-1,2,4ft", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_run(s, 0, 15, &err), FR_OK);
    assert_int_equal(fr_sweep_gap_count(s), 5); /* the row of cg_to_front = -1 ft */
    assert_int_equal(fr_sweep_chart_map(s, 800, 500, 1, &c, &err), FR_OK);
    assert_non_null(c);
    assert_int_equal(fr_chart_warning_count(c), 0);
    fr_chart_destroy(c);
    fr_sweep_destroy(s);

    /* a third unit has no axis */
    s = sweep_of(v, "front.ride_rate=20..40kN/m:3", &err);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "node_pitch_m", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "dynamic_index", &err), FR_OK);
    assert_int_equal(fr_sweep_run(s, 0, 3, &err), FR_OK);
    c = NULL;
    assert_int_equal(fr_sweep_chart(s, 800, 500, 1, &c, &err), FR_ERR_USAGE);
    assert_null(c);
    assert_non_null(strstr(err.message, "more than two units"));
    fr_sweep_destroy(s);
    fr_vehicle_destroy(v);
}

/* The share of a plot that data of colour `c` (any colour when c is NULL) covers: the bounding
 * box of the clipped FILL (fills) or STROKE commands inside the first such command's clip
 * rect, over that rect. */
static double plot_share(const fr_chart *chart, bool fills, const fr_rgba *c)
{
    fr_error err = {0};
    fr_drawlist *dl = NULL;
    fr_fontset *fonts = test_fonts();
    assert_int_equal(fr_chart_emit(chart, fonts, &dl, &err), FR_OK);
    fr_fontset_destroy(fonts);
    fr_rect_px clip = {0}, box = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    bool have_clip = false;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        fr_rgba col = fills ? cmd.fill : cmd.stroke.color;
        if (!cmd.clipped || cmd.kind != (fills ? FR_DRAW_FILL : FR_DRAW_STROKE) ||
            (c && (col.r != c->r || col.g != c->g || col.b != c->b)) ||
            (!fills && cmd.stroke.snap))
            continue;
        if (!have_clip)
            clip = cmd.clip, have_clip = true;
        if (memcmp(&cmd.clip, &clip, sizeof clip) != 0)
            continue;
        for (size_t k = 0; k < cmd.n_points; k++) {
            box.x0 = fminf(box.x0, cmd.xy_px[2 * k]);
            box.x1 = fmaxf(box.x1, cmd.xy_px[2 * k]);
            box.y0 = fminf(box.y0, cmd.xy_px[2 * k + 1]);
            box.y1 = fmaxf(box.y1, cmd.xy_px[2 * k + 1]);
        }
    }
    fr_drawlist_destroy(dl);
    assert_true(have_clip);
    double w = fmin(box.x1, clip.x1) - fmax(box.x0, clip.x0);
    double h = fmin(box.y1, clip.y1) - fmax(box.y0, clip.y0);
    return w > 0 && h > 0 ? w * h / ((clip.x1 - clip.x0) * (clip.y1 - clip.y0)) : 0;
}

/* A study away from the vehicle's own value keeps its own axes: the map's cells and the
 * curve fill the plot, the vehicle's point is not drawn out there. */
static void test_chart_away_from_vehicle(void **state)
{
    (void)state;
    fr_vehicle *v = jaguar(); /* front 34.5 kN/m, rear 41.5 kN/m */
    fr_error err = {0};
    fr_sweep *s = sweep_of(v, "front.ride_rate=60..80kN/m:5", &err);
    assert_int_equal(fr_sweep_add_axis(s, "rear.ride_rate=70..90kN/m:5", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_run(s, 0, 25, &err), FR_OK);
    fr_chart *c = NULL;
    assert_int_equal(fr_sweep_chart_map(s, 800, 500, 1, &c, &err), FR_OK);
    double share = plot_share(c, true, NULL);
    if (share < 0.9)
        fail_msg("the map's cells fill %.1f%% of the plot", 100 * share);
    fr_chart_destroy(c);
    fr_sweep_destroy(s);
    s = sweep_of(v, "front.ride_rate=60..80kN/m:5", &err);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_run(s, 0, 5, &err), FR_OK);
    assert_int_equal(fr_sweep_chart(s, 800, 500, 1, &c, &err), FR_OK);
    fr_rgba first = fr_chart_palette(0);
    share = plot_share(c, false, &first);
    if (share < 0.5)
        fail_msg("the curve spans %.1f%% of the plot", 100 * share);
    fr_chart_destroy(c);
    fr_sweep_destroy(s);
    fr_vehicle_destroy(v);
}

/* A grid chart tells its curves apart: a colour per value of the second key (at most the
 * palette), a line style per metric (at most four); beyond that a usage error before any
 * point is computed. */
static void test_chart_grid_limits(void **state)
{
    (void)state;
    fr_vehicle *v = jaguar();
    fr_error err = {0};
    fr_sweep *s = sweep_of(v, "front.ride_rate=20..40kN/m:3", &err);
    assert_int_equal(fr_sweep_add_axis(s, "rear.ride_rate=30..50kN/m:9", &err), FR_OK);
    assert_int_equal(fr_sweep_add_metric(s, "pitch_freq_hz", &err), FR_OK);
    assert_int_equal(fr_sweep_chart_check(s, &err), FR_ERR_USAGE);
    assert_non_null(strstr(err.message, "a curve per value of rear.ride_rate, each in its own "
                                        "colour: 9 values, at most 8"));
    assert_int_equal(fr_sweep_run(s, 0, 27, &err), FR_OK);
    fr_chart *c = NULL;
    fr_error e2 = {0};
    assert_int_equal(fr_sweep_chart(s, 800, 500, 1, &c, &e2), FR_ERR_USAGE);
    assert_null(c);
    fr_sweep_destroy(s);
    s = sweep_of(v, "front.ride_rate=20..40kN/m:3", &err);
    assert_int_equal(fr_sweep_add_axis(s, "rear.ride_rate=30..50kN/m:8", &err), FR_OK);
    static const char *const metrics[] = {"pitch_freq_hz", "bounce_freq_hz", "f1_hz", "f2_hz",
                                          "beat_hz"};
    for (int m = 0; m < 4; m++)
        assert_int_equal(fr_sweep_add_metric(s, metrics[m], &err), FR_OK);
    assert_int_equal(fr_sweep_chart_check(s, &err), FR_OK);
    assert_int_equal(fr_sweep_run(s, 0, 24, &err), FR_OK);
    assert_int_equal(fr_sweep_chart(s, 800, 500, 1, &c, &err), FR_OK);
    fr_chart_destroy(c);
    fr_sweep_destroy(s);
    s = sweep_of(v, "front.ride_rate=20..40kN/m:3", &err);
    assert_int_equal(fr_sweep_add_axis(s, "rear.ride_rate=30,40kN/m", &err), FR_OK);
    for (int m = 0; m < 5; m++)
        assert_int_equal(fr_sweep_add_metric(s, metrics[m], &err), FR_OK);
    fr_error e3 = {0};
    assert_int_equal(fr_sweep_chart_check(s, &e3), FR_ERR_USAGE);
    assert_non_null(strstr(e3.message, "5 metrics, at most 4"));
    fr_sweep_destroy(s);
    fr_vehicle_destroy(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_axis_specs),
        cmocka_unit_test(test_values_match_closed_form),
        cmocka_unit_test(test_metric_errors),
        cmocka_unit_test(test_gaps),
        cmocka_unit_test(test_chart_axes),
        cmocka_unit_test(test_chart_away_from_vehicle),
        cmocka_unit_test(test_chart_grid_limits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
