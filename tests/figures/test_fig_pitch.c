/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pitch-plane catalogue entries: each builds for its built-in vehicle (a chart for figures,
 * none for tables), the exported numbers agree with the model API, and vehicles that lack an
 * input are refused with a clear reason. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "figures/fig_pitch.h"
#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/olley.h"
#include "flatride/pitch.h"
#include "flatride/vehicle.h"

#define FT_M 0.3048

static const fr_figure_def *find(const char *name)
{
    size_t n = 0;
    const fr_figure_def *d = fr_figures_part_pitch(&n);
    for (size_t i = 0; i < n; i++)
        if (strcmp(d[i].name, name) == 0)
            return &d[i];
    return NULL;
}

static double scalar(const fr_dataset *ds, const char *key)
{
    double v = NAN;
    if (!fr_dataset_scalar_find_key(ds, key, &v))
        print_error("missing scalar %s\n", key);
    return v;
}

static void near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.8g, want %.8g +- %.3g\n", what, got, want, tol);
        fail();
    }
}

/* Build one entry for a built-in vehicle with the assignments sets (NULL-terminated, or
 * NULL); returns the dataset (caller destroys). */
static fr_dataset *build_sets(const char *item, const char *vehicle, const char *const *sets)
{
    const fr_figure_def *d = find(item);
    assert_non_null(d);
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_load_builtin(vehicle, &err);
    assert_non_null(v);
    for (size_t i = 0; sets && sets[i]; i++)
        assert_int_equal(fr_vehicle_set(v, sets[i], &err), FR_OK);
    if (d->applies && d->applies(v, &err) != FR_OK) {
        print_error("%s does not apply to %s: %s\n", item, vehicle, err.message);
        fail();
    }
    fr_dataset *ds = fr_dataset_create(item, vehicle);
    fr_figure_request req = { .vehicle = v, .width_lpx = d->width_lpx, .height_lpx = d->height_lpx,
                              .scale = 1.0 };
    fr_chart *c = NULL;
    fr_status st = d->build(&req, &c, ds, &err);
    if (st != FR_OK)
        print_error("%s / %s: %s\n", item, vehicle, err.message);
    assert_int_equal(st, FR_OK);
    if (d->kind == FR_ITEM_FIGURE)
        assert_non_null(c);
    else
        assert_null(c);
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    fr_chart_destroy(c);
    fr_vehicle_destroy(v);
    return ds;
}

static fr_dataset *build(const char *item, const char *vehicle, const char *set)
{
    const char *const sets[2] = {set, NULL};
    return build_sets(item, vehicle, sets);
}

static void every_entry_builds_for_its_vehicle(void **state)
{
    (void)state;
    size_t n = 0;
    const fr_figure_def *d = fr_figures_part_pitch(&n);
    assert_true(n >= 12);
    for (size_t i = 0; i < n; i++) {
        fr_dataset *ds = build(d[i].name, d[i].default_vehicle, NULL);
        fr_dataset_destroy(ds);
        for (size_t j = 0; j < i; j++)
            assert_string_not_equal(d[i].name, d[j].name);
    }
}

static void bounce_pitch_table_carries_the_jaguar_numbers(void **state)
{
    (void)state;
    fr_dataset *ds = build("bounce-pitch", "jaguar", NULL);
    near(scalar(ds, "pitch_freq_hz"), 1.457, 0.0005, "pitch");
    near(scalar(ds, "bounce_freq_hz"), 1.157, 0.0005, "bounce");
    near(scalar(ds, "node_pitch_m") / FT_M, 0.5715, 0.0005, "pitch node");
    near(scalar(ds, "node_bounce_m") / FT_M, -20.41, 0.005, "bounce node");
    near(scalar(ds, "spring_centre_from_front_m") / FT_M, 4.64, 0.005, "alpha");
    near(scalar(ds, "percussion_h_m") / FT_M, 0.5715, 0.0005, "r");
    near(scalar(ds, "percussion_j_m") / FT_M, 20.41, 0.005, "s");
    near(scalar(ds, "dynamic_index"), 0.646, 0.0005, "DI");
    near(scalar(ds, "coupling_coefficient_m_per_s2") / FT_M, 17.185, 0.002, "b");
    near(scalar(ds, "course_freq_about_h_hz"), 2.06, 0.005, "course fh (erratum)");
    assert_true(fr_dataset_table_find(ds, "bounce_pitch") != (size_t)-1);
    fr_dataset_destroy(ds);
}

static void olley_table_verdicts(void **state)
{
    (void)state;
    fr_dataset *ds = build("olley-criteria", "jaguar", NULL);
    size_t t = fr_dataset_table_find(ds, "olley_criteria");
    assert_true(t != (size_t)-1);
    assert_int_equal(fr_dataset_table_rows(ds, t), 4);
    assert_string_equal(fr_dataset_note_find(ds, "criterion_1"), "fail");
    assert_string_equal(fr_dataset_note_find(ds, "criterion_2"), "pass");
    assert_string_equal(fr_dataset_note_find(ds, "criterion_3"), "fail");
    assert_string_equal(fr_dataset_note_find(ds, "criterion_4"), "not evaluated");
    fr_dataset_destroy(ds);
}

static void flat_ride_defaults_and_coupled(void **state)
{
    (void)state;
    fr_dataset *ds = build("flat-ride", "jaguar", NULL);
    near(scalar(ds, "speed_m_per_s"), 66.5 * FR_MPH_M_PER_S, 1e-9, "66.5 mph");
    near(scalar(ds, "bump_height_m"), 0.0508, 1e-12, "2 in");
    near(scalar(ds, "own_ratio"), 1.1209 / 1.2089, 0.001, "own ratio");
    double dummy;
    assert_false(fr_dataset_scalar_find_key(ds, "coupled_rms_theta_rad", &dummy));
    fr_dataset_destroy(ds);
    ds = build("flat-ride", "jaguar", "model=coupled");
    assert_true(scalar(ds, "coupled_rms_theta_rad") > 0.0);
    fr_dataset_destroy(ds);
    ds = build("flat-ride-speed", "jaguar", NULL);
    near(scalar(ds, "optimum_ratio_40mph"), 0.6745, 0.002, "optimum at 40 mph");
    near(scalar(ds, "optimum_ratio_100mph"), 0.8689, 0.002, "optimum at 100 mph");
    fr_dataset_destroy(ds);
}

static void modes_and_steps(void **state)
{
    (void)state;
    fr_dataset *ds = build("modes", "lightcar", NULL);
    near(scalar(ds, "bounce_hz"), 1.297, 0.003, "seed 002 bounce");
    assert_true(scalar(ds, "front_wheel_hop_in_phase_hz") >= 10.097);
    assert_true(fr_dataset_table_find(ds, "modes_damped") != (size_t)-1);
    fr_dataset_destroy(ds);
    ds = build("step-metrics", "sedan", NULL);
    /* seed 003 quarter car, Table 3 row 1 (the table was sampled coarsely: a few %) */
    near(scalar(ds, "quarter_sprung_max_m"), 0.1569, 0.0016, "zs max");
    near(scalar(ds, "quarter_unsprung_max_m"), 0.1268, 0.0013, "zu max");
    near(scalar(ds, "quarter_accel_max_m_per_s2"), 16.776, 0.5, "acc max");
    fr_dataset_destroy(ds);
    ds = build("lmv", "lmv", NULL);
    assert_string_equal(fr_dataset_note_find(ds, "lmv_verdict"), "low-mass vehicle (change > 25%)");
    near(scalar(ds, "laden_damping_ratio"), 0.1375, 1e-4, "laden zeta (erratum)");
    fr_dataset_destroy(ds);
}

/* A full car whose axles are alike has wheel modes that are neither one wheel nor one axle
 * ("wheel hop (mixed)"): the figure keys each mode's frequency by the quantity the model
 * gives it, not by its label's words, so such a mode still has one and the figure builds. */
static void modes_keyed_by_quantity_not_label(void **state)
{
    (void)state;
    static const char *const alike[] = {"body.cg_to_rear=0.8 m", "rear.spring_rate=15000 N/m",
                                        "rear.damper=1189 N*s/m", "rear.unsprung_mass=41 kg",
                                        NULL};
    fr_dataset *ds = build_sets("modes", "lightcar", alike);
    assert_true(scalar(ds, "wheel_hop_mixed_hz") > 5.0);
    assert_true(scalar(ds, "roll_hz") > 0.5);
    fr_dataset_destroy(ds);
}

static void elevation_for_other_vehicles(void **state)
{
    (void)state;
    /* lightcar: the bounce node and J lie ~30 m behind, beyond the drawing (arrow branch);
     * sedan and clio: generic body styles */
    const char *vehicles[3] = { "lightcar", "sedan", "clio" };
    for (int i = 0; i < 3; i++) {
        fr_dataset *ds = build("elevation", vehicles[i], NULL);
        /* H (ahead) and J (behind) are the two nodes, whichever mode each belongs to */
        double h = scalar(ds, "percussion_h_m"), j = scalar(ds, "percussion_j_m");
        double a = scalar(ds, "node_pitch_m"), b = scalar(ds, "node_bounce_m");
        double ahead = a > 0 ? a : b, behind = a > 0 ? b : a;
        near(h, ahead, 1e-9 * fabs(ahead) + 1e-12, "H = the node ahead");
        near(j, -behind, 1e-9 * fabs(behind) + 1e-12, "J = the node behind");
        fr_dataset_destroy(ds);
        ds = build("pitch-node", vehicles[i], NULL);
        fr_dataset_destroy(ds);
    }
}

/* pitch-node draws the signed shape: the pitch mode's ends move in opposite directions and
 * the curve crosses zero at the node the bounce-pitch data gives (x behind the front axle =
 * lf - node); the largest value on the body is +1; a seat value lies on its curve. */
static void pitch_node_signed_shape(void **state)
{
    (void)state;
    fr_dataset *ds = build("pitch-node", "jaguar", NULL);
    const double ft = 0.3048, lf_ft = 4.32;
    double node_ft = scalar(ds, "node_pitch_m") / ft;
    int checked = 0;
    for (size_t k = 0; k < fr_dataset_series_count(ds); k++) {
        fr_series_view sv = fr_dataset_series_at(ds, k);
        double lo = INFINITY, hi = -INFINITY, cross = NAN;
        for (size_t i = 0; i < sv.n; i++) {
            lo = fmin(lo, sv.y[i]);
            hi = fmax(hi, sv.y[i]);
            if (i && (sv.y[i - 1] < 0) != (sv.y[i] < 0))
                cross = sv.x[i - 1] - sv.y[i - 1] * (sv.x[i] - sv.x[i - 1]) / (sv.y[i] - sv.y[i - 1]);
        }
        near(hi, 1.0, 1e-12, "largest on the body is +1");
        if (strncmp(sv.label, "pitch", 5) == 0) {
            assert_true(lo < -0.5); /* the other end moves the other way */
            near(cross, lf_ft - node_ft, 1e-6, "zero at the pitch node");
            checked++;
        } else {
            assert_true(lo > 0); /* the bounce node lies 20 ft behind: all one sign */
            checked++;
        }
    }
    assert_int_equal(checked, 2);
    double seat = scalar(ds, "seat_front_pitch_amplitude");
    assert_true(fabs(seat) <= 1.0);
    fr_dataset_destroy(ds);
}

static void refuses_vehicles_without_inputs(void **state)
{
    (void)state;
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_load_builtin("slide28", &err);
    assert_non_null(v);
    const fr_figure_def *d = find("elevation");
    fr_error_clear(&err);
    assert_int_not_equal(d->applies(v, &err), FR_OK);
    assert_true(strlen(err.message) > 0);
    assert_null(strchr(err.message, '\n'));
    fr_vehicle_destroy(v);
    v = fr_vehicle_load_builtin("jaguar", &err);
    fr_error_clear(&err);
    assert_int_not_equal(find("lmv")->applies(v, &err), FR_OK);
    fr_vehicle_destroy(v);
}

/* A sweep of the longest list the parser accepts is drawn whole: 16 frequency ratios give 16
 * curves plus the vehicle's own ratio per panel quantity (the old figure cut at 12). */
static void flat_ride_draws_every_ratio(void **state)
{
    (void)state;
    char set[256] = "frequency_ratios=";
    for (int i = 0; i < FR_SWEEP_MAX_VALUES; i++)
        snprintf(set + strlen(set), sizeof set - strlen(set), "%s%.2f", i ? "," : "",
                 0.7 + 0.04 * i);
    fr_dataset *ds = build("flat-ride", "jaguar", set);
    fr_dataset *ds0 = build("flat-ride", "jaguar", "frequency_ratios=1.0");
    size_t per_ratio = fr_dataset_series_count(ds0) / 2; /* one ratio + the own ratio */
    assert_true(per_ratio >= 1);
    assert_int_equal(fr_dataset_series_count(ds), per_ratio * (FR_SWEEP_MAX_VALUES + 1));
    fr_dataset_destroy(ds);
    fr_dataset_destroy(ds0);
}

/* Geometry the side elevation cannot draw is refused naming the keys, both by the entry's
 * applies() (the report leaves the figure out with the reason) and by its build. */
static void elevation_refuses_undrawable_geometry(void **state)
{
    (void)state;
    static const struct { const char *set, *key1, *key2; } cases[] = {
        { "wheel_radius=60 in", "geometry.wheel_radius", "body.wheelbase" },
        { "wheel_radius=30 in", "geometry.wheel_radius", "geometry.body_height" },
        { "bonnet_height=60 in", "bonnet_height", "body_height" },
        { "cg_height=60 in", "body.cg_height", "geometry.body_height" },
    };
    const fr_figure_def *d = find("elevation");
    assert_non_null(d);
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        fr_error err;
        fr_error_clear(&err);
        fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &err);
        assert_non_null(v);
        assert_int_equal(fr_vehicle_set(v, cases[k].set, &err), FR_OK);
        assert_int_equal(d->applies(v, &err), FR_ERR_INPUT);
        if (!strstr(err.message, cases[k].key1) || !strstr(err.message, cases[k].key2))
            fail_msg("%s: %s", cases[k].set, err.message);
        fr_dataset *ds = fr_dataset_create("elevation", "jaguar");
        fr_figure_request req = { .vehicle = v, .width_lpx = 1600, .height_lpx = 1000, .scale = 1 };
        fr_chart *c = NULL;
        fr_error_clear(&err);
        assert_int_equal(d->build(&req, &c, ds, &err), FR_ERR_INPUT);
        assert_null(c);
        assert_non_null(strstr(err.message, cases[k].key1));
        fr_dataset_destroy(ds);
        fr_vehicle_destroy(v);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(elevation_refuses_undrawable_geometry),
        cmocka_unit_test(flat_ride_draws_every_ratio),
        cmocka_unit_test(every_entry_builds_for_its_vehicle),
        cmocka_unit_test(bounce_pitch_table_carries_the_jaguar_numbers),
        cmocka_unit_test(olley_table_verdicts),
        cmocka_unit_test(flat_ride_defaults_and_coupled),
        cmocka_unit_test(modes_and_steps),
        cmocka_unit_test(modes_keyed_by_quantity_not_label),
        cmocka_unit_test(elevation_for_other_vehicles),
        cmocka_unit_test(pitch_node_signed_shape),
        cmocka_unit_test(refuses_vehicles_without_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
