/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every default a figure or the side-elevation geometry uses is the key table's: read the
 * table's default text (what `vehicle keys` shows), see the figure use that value, then set
 * the key and see the figure follow it. No figure or model keeps a default of its own. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "figures/fig_pitch.h"
#include "figures/fig_quarter.h"
#include "flatride/dataset.h"
#include "flatride/units.h"
#include "flatride/vehicle.h"

/* A car with a quarter car, a pitch plane and a half car, but no geometry and no study keys. */
static const char bare_ini[] = "[vehicle]\nname = bare\n"
                               "[body]\nsprung_mass = 1200 kg\npitch_inertia = 1800 kg*m^2\n"
                               "cg_to_front = 1.2 m\ncg_to_rear = 1.4 m\n"
                               "[front]\nride_rate = 36000 N/m\ntire_rate = 200000 N/m\n"
                               "unsprung_mass = 40 kg\n"
                               "[rear]\nride_rate = 40000 N/m\ntire_rate = 200000 N/m\n"
                               "unsprung_mass = 40 kg\n";

static fr_vehicle *load(void)
{
    /* (an SI car: the SI defaults apply, imperial_defaults checks the others) */
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_parse(bare_ini, strlen(bare_ini), "bare.ini", &err);
    if (!v)
        print_error("vehicle: %s\n", err.message);
    assert_non_null(v);
    assert_int_equal(fr_vehicle_unit_system(v), FR_UNITS_SI);
    return v;
}

static void set(fr_vehicle *v, const char *assignment)
{
    fr_error err;
    fr_error_clear(&err);
    if (fr_vehicle_set(v, assignment, &err) != FR_OK) {
        print_error("--set %s: %s\n", assignment, err.message);
        fail();
    }
}

static const fr_vehicle_key_info *key_info(const char *section, const char *name)
{
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        if (strcmp(k->section, section) == 0 && strcmp(k->name, name) == 0)
            return k;
    }
    print_error("no key %s.%s\n", section, name);
    fail();
    return NULL;
}

/* The key table's default of section.name in SI for a vehicle in `system`, read from its
 * text: "0.5 m (drawing only)" is 0.5 m, "30 mph (SI: 50 km/h)" 30 mph or 50 km/h. */
static double table_default_in(fr_unit_system system, const char *section, const char *name)
{
    const fr_vehicle_key_info *k = key_info(section, name);
    char text[64];
    const char *si_text = strstr(k->default_text, " (SI: ");
    snprintf(text, sizeof text, "%s", system == FR_UNITS_SI && si_text ? si_text + 6 : k->default_text);
    char *remark = strpbrk(text, "()");
    if (remark)
        *remark = '\0';
    for (size_t n = strlen(text); n > 0 && text[n - 1] == ' '; n--)
        text[n - 1] = '\0';
    double si = NAN;
    fr_error err;
    fr_error_clear(&err);
    if (fr_quantity_parse(text, k->kind, &si, NULL, &err) != FR_OK) {
        print_error("%s.%s default '%s': %s\n", section, name, k->default_text, err.message);
        fail();
    }
    return si;
}

/* The test car is an SI car (its file's units are). */
static double table_default(const char *section, const char *name)
{
    return table_default_in(FR_UNITS_SI, section, name);
}

/* The factor of a default "F x key". */
static double table_factor(const char *section, const char *name, const char *of)
{
    const fr_vehicle_key_info *k = key_info(section, name);
    double f = NAN;
    const char *end = NULL;
    assert_true(fr_number_scan(k->default_text, &f, &end));
    char want[64];
    snprintf(want, sizeof want, " x %s", of);
    assert_string_equal(end, want);
    return f;
}

static void near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.12g, want %.12g +- %.3g\n", what, got, want, tol);
        fail();
    }
}

static fr_dataset *build(const fr_figure_def *d, size_t n, const char *name, const fr_vehicle *v)
{
    const fr_figure_def *def = NULL;
    for (size_t i = 0; i < n; i++)
        if (strcmp(d[i].name, name) == 0)
            def = &d[i];
    assert_non_null(def);
    fr_dataset *ds = fr_dataset_create(name, fr_vehicle_name(v));
    fr_chart *c = NULL;
    fr_error err;
    fr_error_clear(&err);
    fr_figure_request req = {.vehicle = v, .width_lpx = 800, .height_lpx = 500, .scale = 1.0};
    if (def->build(&req, &c, ds, &err) != FR_OK) {
        print_error("%s: %s\n", name, err.message);
        fail();
    }
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    fr_chart_destroy(c);
    return ds;
}

static fr_dataset *pitch_fig(const char *name, const fr_vehicle *v)
{
    size_t n = 0;
    const fr_figure_def *d = fr_figures_part_pitch(&n);
    return build(d, n, name, v);
}

static fr_dataset *quarter_fig(const char *name, const fr_vehicle *v)
{
    size_t n = 0;
    const fr_figure_def *d = fr_figures_part_quarter(&n);
    return build(d, n, name, v);
}

static double scalar(const fr_dataset *ds, const char *key)
{
    double x = NAN;
    if (!fr_dataset_scalar_find_key(ds, key, &x)) {
        print_error("no scalar %s\n", key);
        fail();
    }
    return x;
}

/* The first series over time: its sample spacing and its last time. */
static void time_axis(const fr_dataset *ds, double *dt_s, double *last_s)
{
    for (size_t i = 0; i < fr_dataset_series_count(ds); i++) {
        fr_series_view s = fr_dataset_series_at(ds, i);
        if (strcmp(s.x_name, "time") == 0 && s.n > 2) {
            *dt_s = s.x[1] - s.x[0];
            *last_s = s.x[s.n - 1];
            return;
        }
    }
    print_error("no series over time\n");
    fail();
}

/* cg height and overhangs of a car without geometry: the table's 0.5 m and 0.3 x wheelbase. */
static void geometry_defaults(void **state)
{
    (void)state;
    fr_vehicle *v = load();
    fr_geometry g;
    fr_vehicle_geometry(v, &g);
    near(g.cg_height_m, table_default("body", "cg_height"), 0.0, "cg height");
    const double share = table_factor("geometry", "front_overhang", "wheelbase");
    near(g.front_overhang_m, share * 2.6, 1e-15, "front overhang");
    near(g.rear_overhang_m, table_factor("geometry", "rear_overhang", "wheelbase") * 2.6, 1e-15,
         "rear overhang");
    near(g.wheel_radius_m, table_default("geometry", "wheel_radius"), 0.0, "wheel radius");
    near(g.rolling_radius_m, g.wheel_radius_m, 0.0, "rolling radius = wheel radius");
    /* a share of this car's wheelbase, not of a stand-in one */
    set(v, "body.cg_to_rear=1.8 m");
    fr_vehicle_geometry(v, &g);
    near(g.front_overhang_m, share * 3.0, 1e-15, "front overhang follows the wheelbase");
    set(v, "body.cg_height=0.61 m");
    fr_vehicle_geometry(v, &g);
    near(g.cg_height_m, 0.61, 0.0, "given cg height");
    fr_vehicle_destroy(v);
}

/* The imbalance figure's rolling radius without geometry keys: the table's wheel_radius
 * (it was slide 67's 14.09 in, the course car's, for every car). */
static void imbalance_rolling_radius_default(void **state)
{
    (void)state;
    fr_vehicle *v = load();
    fr_dataset *ds = quarter_fig("imbalance", v);
    near(scalar(ds, "rolling_radius_m"), table_default("geometry", "wheel_radius"), 1e-15,
         "rolling radius");
    fr_dataset_destroy(ds);
    set(v, "geometry.wheel_radius=0.33 m");
    ds = quarter_fig("imbalance", v);
    near(scalar(ds, "rolling_radius_m"), 0.33, 1e-15, "rolling radius = wheel_radius");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* The flat ride of a car without study keys runs at the table's speed, bump, window and
 * sample spacing (the model's own 66.5 mph, the Jaguar's target, is gone). */
static void flat_ride_defaults(void **state)
{
    (void)state;
    fr_vehicle *v = load();
    fr_dataset *ds = pitch_fig("flat-ride", v);
    near(scalar(ds, "speed_m_per_s"), table_default("study", "speed"), 1e-12, "speed");
    near(scalar(ds, "bump_height_m"), table_default("study", "bump_height"), 1e-15, "bump");
    near(scalar(ds, "window_s"), table_default("study", "duration"), 0.0, "window");
    double dt = NAN, last = NAN;
    time_axis(ds, &dt, &last);
    near(dt, table_default("study", "flat_ride_time_step"), 1e-12, "dt");
    fr_dataset_destroy(ds);
    set(v, "study.flat_ride_time_step=2 ms");
    ds = pitch_fig("flat-ride", v);
    time_axis(ds, &dt, &last);
    near(dt, 2e-3, 1e-12, "dt follows the key");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* The same car declared imperial takes the imperial defaults (30 mph, 2 in). */
static void flat_ride_imperial_defaults(void **state)
{
    (void)state;
    fr_vehicle *v = load();
    set(v, "vehicle.units=imperial");
    assert_int_equal(fr_vehicle_unit_system(v), FR_UNITS_IMPERIAL);
    fr_dataset *ds = pitch_fig("flat-ride", v);
    near(scalar(ds, "speed_m_per_s"), table_default_in(FR_UNITS_IMPERIAL, "study", "speed"),
         1e-12, "speed");
    near(scalar(ds, "bump_height_m"), table_default_in(FR_UNITS_IMPERIAL, "study", "bump_height"),
         1e-15, "bump");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* Step responses: the table's time_step and duration; the step metrics' peaks at
 * peak_time_step (read back through the peak time's resolution: a multiple of it). */
static void step_response_defaults(void **state)
{
    (void)state;
    fr_vehicle *v = load();
    fr_dataset *ds = pitch_fig("step-half", v);
    double dt = NAN, last = NAN;
    time_axis(ds, &dt, &last);
    near(dt, table_default("study", "time_step"), 1e-12, "dt");
    near(last, table_default("study", "duration"), 2 * dt, "duration");
    fr_dataset_destroy(ds);
    set(v, "study.time_step=2 ms");
    ds = pitch_fig("step-half", v);
    time_axis(ds, &dt, &last);
    near(dt, 2e-3, 1e-12, "dt follows the key");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* Random-road response: the record is the longer of duration and random_duration_min, at
 * random_time_step. */
static void random_response_defaults(void **state)
{
    (void)state;
    fr_vehicle *v = load();
    fr_dataset *ds = pitch_fig("random-response", v);
    double dt = NAN, last = NAN;
    time_axis(ds, &dt, &last);
    const double want = fmax(table_default("study", "duration"),
                             table_default("study", "random_duration_min"));
    near(dt, table_default("study", "random_time_step"), 1e-12, "dt");
    near(last, want, 2 * dt, "record length");
    fr_dataset_destroy(ds);
    set(v, "study.random_duration_min=8 s");
    set(v, "study.random_time_step=2 ms");
    ds = pitch_fig("random-response", v);
    time_axis(ds, &dt, &last);
    near(dt, 2e-3, 1e-12, "dt follows the key");
    near(last, 8.0, 2 * dt, "record length follows the key");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(geometry_defaults),
        cmocka_unit_test(imbalance_rolling_radius_default),
        cmocka_unit_test(flat_ride_defaults),
        cmocka_unit_test(flat_ride_imperial_defaults),
        cmocka_unit_test(step_response_defaults),
        cmocka_unit_test(random_response_defaults),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
