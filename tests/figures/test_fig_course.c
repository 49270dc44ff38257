/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The course quantities in the exports: each scalar agrees with the model API (or a closed
 * form written here), study keys move them, and each sits in the table a reader expects. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_sort_vector.h>

#include "figures/fig_pitch.h"
#include "figures/fig_quarter.h"
#include "flatride/comfort.h"
#include "flatride/dataset.h"
#include "flatride/quarter.h"
#include "flatride/road.h"
#include "flatride/strbuf.h"
#include "flatride/vehicle.h"

#define IN_M 0.0254

static const char clio_ini[] = "[vehicle]\nname = clio\nunits = si\n"
                               "[quarter]\nsprung_mass = 168 kg\nunsprung_mass = 38.42 kg\n"
                               "spring_rate = 14900 N/m\ntire_rate = 150000 N/m\n"
                               "damping = 475 N*s/m\n";

static fr_vehicle *load(const char *text)
{
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_parse(text, strlen(text), "test.ini", &err);
    if (!v)
        print_error("vehicle: %s\n", err.message);
    assert_non_null(v);
    return v;
}

static fr_dataset *build_quarter(const char *name, const fr_vehicle *v)
{
    size_t n = 0;
    const fr_figure_def *d = fr_figures_part_quarter(&n), *def = NULL;
    for (size_t i = 0; i < n; i++)
        if (strcmp(d[i].name, name) == 0)
            def = &d[i];
    assert_non_null(def);
    fr_dataset *ds = fr_dataset_create(name, fr_vehicle_name(v));
    fr_chart *c = NULL;
    fr_error err;
    fr_error_clear(&err);
    fr_figure_request req = {.vehicle = v, .width_lpx = def->width_lpx, .height_lpx = def->height_lpx, .scale = 1.0};
    if (def->build(&req, &c, ds, &err) != FR_OK)
        print_error("%s: %s\n", name, err.message);
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    fr_chart_destroy(c);
    return ds;
}

static fr_dataset *build_pitch(const char *name, const fr_vehicle *v)
{
    size_t n = 0;
    const fr_figure_def *d = fr_figures_part_pitch(&n), *def = NULL;
    for (size_t i = 0; i < n; i++)
        if (strcmp(d[i].name, name) == 0)
            def = &d[i];
    assert_non_null(def);
    fr_dataset *ds = fr_dataset_create(name, fr_vehicle_name(v));
    fr_chart *c = NULL;
    fr_error err;
    fr_error_clear(&err);
    fr_figure_request req = {.vehicle = v, .width_lpx = def->width_lpx, .height_lpx = def->height_lpx, .scale = 1.0};
    if (def->build(&req, &c, ds, &err) != FR_OK)
        print_error("%s: %s\n", name, err.message);
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    fr_chart_destroy(c);
    return ds;
}

static fr_vehicle *builtin(const char *name)
{
    fr_vehicle *v = fr_vehicle_load_builtin(name, NULL);
    assert_non_null(v);
    return v;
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

static void near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.10g, want %.10g +- %.3g\n", what, got, want, tol);
        fail();
    }
}

/* Row of table `name` whose first cell starts with `prefix`; its column `col` as a number. */
static double row_number(const fr_dataset *ds, const char *name, const char *prefix, size_t col)
{
    size_t t = fr_dataset_table_find(ds, name);
    assert_true(t != (size_t)-1);
    for (size_t r = 0; r < fr_dataset_table_rows(ds, t); r++) {
        fr_cell_view c0 = fr_dataset_table_cell(ds, t, r, 0);
        if (strncmp(c0.text, prefix, strlen(prefix)) == 0)
            return fr_dataset_table_cell(ds, t, r, col).value;
    }
    print_error("table %s has no row '%s'\n", name, prefix);
    fail();
    return NAN;
}

/* Each name gives the quantity it names (course car, slides 20-25): the course's period 1/fs
 * of the simple body frequency sits beside amax = ks h/ms, the 2-DOF 1/f1 has its own name,
 * and the damped frequencies are the course's simple one and the damped 2-DOF mode (the
 * 2-DOF undamped frequency times sqrt(1 - zeta^2), 1.1622 Hz, was exported as
 * sprung_freq_damped_hz and is neither). */
static void course_names_match_numbers(void **state)
{
    (void)state;
    fr_vehicle *v = builtin("course");
    fr_dataset *ds = build_quarter("frequencies", v);
    near(scalar(ds, "body_period_simple_s"), 0.8001, 1e-4, "1/fs, slide 24");
    near(scalar(ds, "body_period_2dof_s"), 0.8208, 1e-4, "1/f1, 2-DOF");
    near(scalar(ds, "body_period_simple_s"), 1.0 / scalar(ds, "sprung_freq_simple_hz"), 1e-12,
         "1/fs");
    near(row_number(ds, "road_shock", "course body period 1/fs", 1), 0.8001, 1e-4, "shock row");
    near(row_number(ds, "static_damping", "body period 1/f1", 1), 0.8208, 1e-4, "1/f1 row");
    near(scalar(ds, "sprung_freq_damped_simple_hz"), 1.1923, 1e-4, "course damped fs");
    near(scalar(ds, "sprung_freq_damped_2dof_hz"), 1.1795, 1e-4, "damped 2-DOF mode");
    double x;
    assert_false(fr_dataset_scalar_find_key(ds, "sprung_freq_damped_hz", &x));
    assert_false(fr_dataset_scalar_find_key(ds, "body_period_s", &x));
    /* no row of the frequencies table holds the hybrid 1.1622 Hz */
    size_t t = fr_dataset_table_find(ds, "frequencies");
    for (size_t r = 0; r < fr_dataset_table_rows(ds, t); r++)
        assert_false(fabs(fr_dataset_table_cell(ds, t, r, 2).value - 1.1622) < 1e-4);
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* The frequencies item: damped modes, x-factor roots, shock window and supremum, design
 * rules (seed 004 s.4.5 prints 377 kg for 1 Hz and 231.5 kg for 6 in on Ks 14900 N/m). */
static void frequencies_course_quantities(void **state)
{
    (void)state;
    fr_vehicle *v = load(clio_ini);
    fr_dataset *ds = build_quarter("frequencies", v);
    fr_quarter_car q;
    assert_int_equal(fr_vehicle_quarter_car(v, &q, NULL), FR_OK);
    fr_quarter_damped_mode m[2];
    assert_int_equal(fr_quarter_damped_modes(&q, m, NULL), FR_OK);
    near(scalar(ds, "sprung_freq_damped_2dof_hz"), m[0].freq_damped_hz, 1e-12, "body fd");
    near(scalar(ds, "hop_modal_damping_ratio"), m[1].damping_ratio, 1e-12, "hop zeta");
    near(row_number(ds, "damped_modes", "body", 1), m[0].freq_damped_hz, 1e-12, "table fd");
    near(row_number(ds, "damped_modes", "wheel hop", 3), m[1].damping_ratio, 1e-12, "table z");
    double lo, hi;
    fr_quarter_eigen_hz(&q, &lo, &hi);
    near(sqrt(q.tire_rate_n_per_m * scalar(ds, "x_factor_hop") / q.unsprung_mass_kg) /
             (2 * M_PI), hi, 1e-9, "x_hop gives the wheel hop");
    near(scalar(ds, "body_period_2dof_s"), 1.0 / lo, 1e-12, "period");
    near(scalar(ds, "shock_window_s"), 4.0 / lo, 1e-12, "window 4 body periods");
    assert_true(scalar(ds, "shock_peak_2dof_undamped_m_per_s2") <=
                scalar(ds, "shock_peak_2dof_undamped_sup_m_per_s2"));
    near(scalar(ds, "shock_ride_rate_m_per_s2"),
         14900.0 * 150000.0 / 164900.0 * 0.050 / 168.0, 1e-9, "kcs h/ms"); /* SI car: 50 mm step */
    near(scalar(ds, "design_mass_for_freq_kg"), 377.0, 0.5, "seed 004: 377 kg at 1 Hz");
    near(scalar(ds, "design_mass_for_deflection_kg"), 231.5, 0.1, "seed 004: 231.5 kg at 6 in");
    near(row_number(ds, "design_rules", "sprung mass for 1 Hz", 1), 377.0, 0.5, "table kg");
    /* an SI car shows the 6 in target as the 152.4 mm it computes with, not "152 mm" */
    near(row_number(ds, "design_rules", "sprung mass for 152.4 mm", 1), 231.5, 0.1, "152.4 mm");
    near(row_number(ds, "design_rules", "frequency for 152.4 mm static deflection", 1),
         sqrt(FR_G_M_PER_S2 / 0.1524) / (2 * M_PI), 1e-9, "f for 152.4 mm");
    fr_dataset_destroy(ds);
    /* the targets are study keys */
    assert_int_equal(fr_vehicle_set(v, "study.design_freq=1.5 Hz", NULL), FR_OK);
    assert_int_equal(fr_vehicle_set(v, "study.design_static_deflection=100 mm", NULL), FR_OK);
    ds = build_quarter("frequencies", v);
    near(scalar(ds, "design_deflection_for_freq_m"), 9.80665 / pow(3 * M_PI, 2), 1e-12,
         "g/(2 pi 1.5)^2");
    near(scalar(ds, "design_freq_for_deflection_hz"), sqrt(98.0665) / (2 * M_PI), 1e-12,
         "sqrt(g/0.1)/2pi");
    near(scalar(ds, "design_mass_for_deflection_kg"), 14900.0 * 0.1 / 9.80665, 1e-9, "ks d/g");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* study.rms_band moves every RMS of ride-comfort and accel-psd; the default is ISO 2631-1's
 * 0.5-80 Hz; the road input RMS agrees with the model; a bad band is refused. */
static void rms_band_and_road_input(void **state)
{
    (void)state;
    fr_vehicle *v = load(clio_ini);
    fr_quarter_car q;
    assert_int_equal(fr_vehicle_quarter_car(v, &q, NULL), FR_OK);
    const double speed = 30 / 3.6; /* the Clio is SI: its first default speed is 30 km/h */
    const fr_road_psd iso = fr_road_iso8608(2);
    fr_ride_rms wide, narrow;
    assert_int_equal(fr_ride_rms_band(&q, &iso, speed, 0.5, 80.0, &wide, NULL), FR_OK);
    assert_int_equal(fr_ride_rms_band(&q, &iso, speed, 0.5, 25.0, &narrow, NULL), FR_OK);
    fr_dataset *ds = build_quarter("ride-comfort", v);
    near(scalar(ds, "iso_1_rms_m_per_s2"), wide.rms_m_per_s2, 1e-12, "default band 0.5-80");
    near(scalar(ds, "rms_band_high_hz"), 80.0, 0.0, "default high");
    double road_rms;
    assert_int_equal(fr_road_accel_rms_band(&iso, speed, 0.5, 80.0, &road_rms, NULL), FR_OK);
    near(scalar(ds, "iso_1_road_accel_rms_m_per_s2"), road_rms, 1e-12, "road input RMS");
    near(row_number(ds, "road_input", "8.3333", 2), road_rms, 1e-12, "road input table");
    fr_dataset_destroy(ds);
    /* the spelling of a band */
    assert_int_equal(fr_vehicle_set(v, "study.rms_band=0.5..25Hz", NULL), FR_OK);
    ds = build_quarter("ride-comfort", v);
    near(scalar(ds, "iso_1_rms_m_per_s2"), narrow.rms_m_per_s2, 1e-12, "band 0.5-25");
    assert_true(narrow.rms_m_per_s2 < wide.rms_m_per_s2);
    size_t t = fr_dataset_table_find(ds, "ride_comfort");
    assert_non_null(strstr(fr_dataset_table_title(ds, t), "0.5-25 Hz"));
    fr_dataset_destroy(ds);
    ds = build_quarter("accel-psd", v);
    near(scalar(ds, "rms_band_high_hz"), 25.0, 0.0, "accel-psd band");
    /* each speed's road input spectrum is exported beside the sprung one */
    fr_series_view road = fr_dataset_series_at(ds, 1);
    assert_string_equal(road.y_name, "road_accel_psd");
    fr_dataset_destroy(ds);
    /* one value, or high below low: refused */
    static const char *const bad[2] = {"study.rms_band=25 Hz", "study.rms_band=25, 0.5 Hz"};
    for (int i = 0; i < 2; i++) {
        assert_int_equal(fr_vehicle_set(v, bad[i], NULL), FR_OK);
        size_t n = 0;
        const fr_figure_def *d = fr_figures_part_quarter(&n), *def = NULL;
        for (size_t k = 0; k < n; k++)
            if (strcmp(d[k].name, "ride-comfort") == 0)
                def = &d[k];
        fr_dataset *bd = fr_dataset_create("ride-comfort", "clio");
        fr_chart *c = NULL;
        fr_error err;
        fr_error_clear(&err);
        fr_figure_request req = {.vehicle = v, .width_lpx = def->width_lpx, .height_lpx = def->height_lpx, .scale = 1.0};
        assert_int_equal(def->build(&req, &c, bd, &err), FR_ERR_INPUT);
        assert_non_null(strstr(err.message, "study.rms_band"));
        fr_dataset_destroy(bd);
    }
    fr_vehicle_destroy(v);
}

static double cell(const fr_dataset *ds, size_t t, size_t r, size_t c)
{
    fr_cell_view v = fr_dataset_table_cell(ds, t, r, c);
    assert_int_equal(v.kind, FR_CELL_NUMBER);
    return v.value;
}

/* The 7-DOF matrices in the modes export: entries written out from seed 002's Table 1
 * (M 656, Iy 1000, Ix 500 kg m^2, lf 0.8, lr 1.29, half-track 0.87 m, ks 15000 / 8650,
 * cs 1189 / 802, kt 150000, ct 1500), symmetric, and their eigenvalues (GSL gensymm on the
 * exported numbers) give the undamped modes table. */
static void modes_export_matrices(void **state)
{
    (void)state;
    fr_vehicle *v = builtin("lightcar");
    fr_dataset *ds = build_pitch("modes", v);
    const size_t tm = fr_dataset_table_find(ds, "mass_matrix");
    const size_t tk = fr_dataset_table_find(ds, "stiffness_matrix");
    const size_t tc = fr_dataset_table_find(ds, "damping_matrix");
    assert_true(tm != (size_t)-1 && tk != (size_t)-1 && tc != (size_t)-1);
    assert_int_equal(fr_dataset_table_rows(ds, tk), 7);
    assert_int_equal(fr_dataset_table_columns(ds, tk), 8);
    const double lf = 0.8, lr = 1.29, b = 0.87, kf = 15000, kr = 8650, cf = 1189, cr = 802;
    static const double mdiag[7] = {656, 1000, 500, 41, 41, 46, 46};
    for (size_t i = 0; i < 7; i++)
        near(cell(ds, tm, i, 1 + i), mdiag[i], 1e-9, "M diagonal");
    near(cell(ds, tk, 0, 1), 2 * (kf + kr), 1e-9, "K zz");
    near(cell(ds, tk, 0, 2), 2 * (kf * lf - kr * lr), 1e-9, "K z theta");
    near(cell(ds, tk, 1, 2), 2 * (kf * lf * lf + kr * lr * lr), 1e-9, "K theta theta");
    near(cell(ds, tk, 2, 3), 2 * b * b * (kf + kr), 1e-9, "K phi phi");
    near(cell(ds, tk, 3, 4), kf + 150000, 1e-9, "K wheel FL");
    near(cell(ds, tk, 1, 4), -kf * lf, 1e-9, "K theta, wheel FL");
    near(cell(ds, tc, 0, 1), 2 * (cf + cr), 1e-9, "C zz");
    near(cell(ds, tc, 1, 2), 2 * (cf * lf * lf + cr * lr * lr), 1e-9, "C theta theta");
    near(cell(ds, tc, 6, 7), cr + 1500, 1e-9, "C wheel RR");
    double M[49], K[49];
    for (size_t i = 0; i < 7; i++)
        for (size_t j = 0; j < 7; j++) {
            near(cell(ds, tk, i, 1 + j), cell(ds, tk, j, 1 + i), 1e-9, "K symmetric");
            near(cell(ds, tc, i, 1 + j), cell(ds, tc, j, 1 + i), 1e-9, "C symmetric");
            M[i * 7 + j] = cell(ds, tm, i, 1 + j);
            K[i * 7 + j] = cell(ds, tk, i, 1 + j);
        }
    gsl_matrix_view km = gsl_matrix_view_array(K, 7, 7), mm = gsl_matrix_view_array(M, 7, 7);
    gsl_vector *ev = gsl_vector_alloc(7);
    gsl_eigen_gensymm_workspace *w = gsl_eigen_gensymm_alloc(7);
    assert_int_equal(gsl_eigen_gensymm(&km.matrix, &mm.matrix, ev, w), 0);
    gsl_sort_vector(ev);
    const size_t tu = fr_dataset_table_find(ds, "modes_undamped");
    for (size_t k = 0; k < 7; k++)
        near(cell(ds, tu, k, 1), sqrt(gsl_vector_get(ev, k)) / (2 * M_PI), 1e-9,
             "undamped modes from the exported M, K");
    gsl_eigen_gensymm_free(w);
    gsl_vector_free(ev);
    assert_non_null(fr_dataset_note_find(ds, "matrix_units"));
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* study.wheel_timing: step-metrics shows both timings, the step-half figure follows the key,
 * and every peak has its time. */
static void step_wheel_timing_and_peak_times(void **state)
{
    (void)state;
    fr_vehicle *v = builtin("sedan");
    fr_dataset *ds = build_pitch("step-metrics", v);
    assert_true(fr_dataset_table_find(ds, "step_peak_times") != (size_t)-1);
    const size_t t = fr_dataset_table_find(ds, "half_car_wheel_timing");
    assert_true(t != (size_t)-1);
    near(cell(ds, t, 0, 2), scalar(ds, "half_sprung_max_m"), 0.0, "delayed = today's half car");
    near(cell(ds, t, 0, 4), scalar(ds, "half_simultaneous_sprung_max_m"), 0.0, "simultaneous");
    near(cell(ds, t, 0, 3), scalar(ds, "half_sprung_max_time_s"), 0.0, "time column");
    assert_true(scalar(ds, "half_rear_unsprung_max_time_s") > 0.0);
    const double delayed_pitch = scalar(ds, "half_pitch_max_rad");
    const double sim_pitch = scalar(ds, "half_simultaneous_pitch_max_rad");
    assert_true(sim_pitch < 0.1 * delayed_pitch);
    fr_dataset_destroy(ds);
    assert_int_equal(fr_vehicle_set(v, "study.wheel_timing=simultaneous", NULL), FR_OK);
    ds = build_pitch("step-half", v);
    near(scalar(ds, "half_pitch_max_rad"), sim_pitch, 1e-4, "figure follows the key");
    assert_string_equal(fr_dataset_note_find(ds, "wheel_timing"), "both wheels at t = 0");
    (void)scalar(ds, "half_accel_max_time_s");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* flat-ride: spring-only beside spring-and-damper in its table; study.olley_input picks the
 * drawn curves (their RMS scalars follow). */
static void flat_ride_spring_only(void **state)
{
    (void)state;
    fr_vehicle *v = builtin("jaguar");
    fr_dataset *ds = build_pitch("flat-ride", v);
    const size_t t = fr_dataset_table_find(ds, "olley_input");
    assert_true(t != (size_t)-1);
    const double both = scalar(ds, "rms_theta_ratio_0_80_rad");
    const double spring = scalar(ds, "spring_only_rms_theta_ratio_0_80_rad");
    near(row_number(ds, "olley_input", "0.80", 1), both, 0.0, "table, spring and damper");
    near(row_number(ds, "olley_input", "0.80", 2), spring, 0.0, "table, spring only");
    assert_true(fabs(both - spring) > 1e-5);
    fr_dataset_destroy(ds);
    assert_int_equal(fr_vehicle_set(v, "study.olley_input=spring", NULL), FR_OK);
    ds = build_pitch("flat-ride", v);
    near(scalar(ds, "rms_theta_ratio_0_80_rad"), spring, 1e-15, "curves follow the key");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* study.road_psd = lmv_thesis: the comfort RMS scales by the square root of the spectra's
 * ratio, the name says which form, and the random entries follow. */
static void road_psd_preset(void **state)
{
    (void)state;
    fr_vehicle *v = load(clio_ini);
    fr_dataset *ds = build_quarter("ride-comfort", v);
    const double iso = scalar(ds, "iso_1_rms_m_per_s2");
    assert_string_equal(fr_dataset_note_find(ds, "road_psd"), "ISO 8608 class C");
    fr_dataset_destroy(ds);
    assert_int_equal(fr_vehicle_set(v, "study.road_psd=lmv_thesis", NULL), FR_OK);
    ds = build_quarter("ride-comfort", v);
    near(scalar(ds, "iso_1_rms_m_per_s2"), iso * sqrt(1.0 / (2 * M_PI * 0.16)), 1e-9 * iso,
         "RMS scales by sqrt(thesis/ISO)");
    /* the thesis's form with ISO's levels, named so (not the thesis's own 128.5e-6 for C) */
    assert_string_equal(fr_dataset_note_find(ds, "road_psd"), "ISO 8608 class C, LMV thesis form");
    const char *levels = fr_dataset_note_find(ds, "road_psd_levels");
    assert_non_null(levels);
    assert_non_null(strstr(levels, "ISO 8608's tabulated levels"));
    assert_non_null(strstr(levels, "128.5"));
    near(scalar(ds, "road_gd_ref_m3"), 2 * M_PI * 16e-6, 1e-18, "ISO's Phi(1 rad/m) for C");
    near(scalar(ds, "road_ref_wavenumber_cycle_per_m"), 1.0 / (2 * M_PI), 1e-15, "1 rad/m");
    fr_dataset_destroy(ds);
    assert_int_equal(fr_vehicle_set(v, "study.road_waviness=2.5", NULL), FR_OK);
    ds = build_quarter("road-profile", v);
    assert_string_equal(fr_dataset_note_find(ds, "road_psd"),
                        "ISO 8608 class C, LMV thesis form, w = 2.5");
    near(scalar(ds, "road_waviness"), 2.5, 0.0, "waviness key");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* gain of an undamped car: road_gain_peak is null with its reason (a note and the scalar's
 * description), never the grid's 1.45e8. */
static void undamped_gain_peak_null(void **state)
{
    (void)state;
    fr_vehicle *v = builtin("course");
    assert_int_equal(fr_vehicle_set(v, "quarter.damping_ratio=0", NULL), FR_OK);
    fr_dataset *ds = build_quarter("gain", v);
    const double pk = scalar(ds, "road_gain_peak");
    assert_true(isinf(pk));
    near(scalar(ds, "road_gain_peak_freq_hz"), scalar(ds, "sprung_freq_exact_hz"), 1e-6,
         "at the body frequency");
    const char *why = fr_dataset_note_find(ds, "road_gain_peak_unbounded");
    assert_non_null(why);
    assert_non_null(strstr(why, "unbounded"));
    fr_strbuf out = {0};
    assert_int_equal(fr_dataset_write_json(ds, &out, NULL), FR_OK);
    assert_non_null(strstr(fr_strbuf_cstr(&out), "\"road_gain_peak\": null"));
    fr_strbuf_free(&out);
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* step-quarter of the course car: its tire leaves the road at about 0.025 s, and the data
 * says so (road_holding fails, lift-off time, lowest tire force); step-metrics' table too. */
static void step_lift_off_reported(void **state)
{
    (void)state;
    fr_vehicle *v = builtin("course");
    fr_dataset *ds = build_pitch("step-quarter", v);
    const char *rh = fr_dataset_note_find(ds, "quarter_road_holding");
    assert_non_null(rh);
    assert_int_equal(strncmp(rh, "fail: the tire leaves the road at 0.025 s", 41), 0);
    near(scalar(ds, "quarter_lift_off_s"), 0.025, 1e-3, "lift-off time");
    near(scalar(ds, "quarter_static_tire_load_n"), 3852.1, 0.5, "static load");
    assert_true(scalar(ds, "quarter_tire_force_min_n") < -7000.0);
    fr_dataset_destroy(ds);
    ds = build_pitch("step-metrics", v);
    near(row_number(ds, "step_metrics", "wheel lift-off", 2), 0.025, 1e-3, "table row");
    /* travel limits only where the vehicle gives them; 2 in of bump travel is passed */
    assert_null(fr_dataset_note_find(ds, "quarter_travel_limits"));
    fr_dataset_destroy(ds);
    assert_int_equal(fr_vehicle_set(v, "quarter.bump_travel=2 in", NULL), FR_OK);
    ds = build_pitch("step-quarter", v);
    const char *tl = fr_dataset_note_find(ds, "quarter_travel_limits");
    assert_non_null(tl);
    assert_non_null(strstr(tl, "fail: the suspension reaches its bump stop at "));
    near(scalar(ds, "quarter_bump_past_m"), 2.81 * IN_M - 2 * IN_M, 0.01 * IN_M, "past by");
    assert_true(scalar(ds, "quarter_bump_stop_s") < scalar(ds, "quarter_lift_off_s"));
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
    v = builtin("jaguar"); /* 2 in at the Jaguar's rates: the tire stays on */
    ds = build_pitch("step-quarter", v);
    assert_int_equal(strncmp(fr_dataset_note_find(ds, "quarter_road_holding"), "pass: ", 6), 0);
    assert_true(isnan(scalar(ds, "quarter_lift_off_s")));
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* ride-comfort's road input: the RMS road acceleration is set by the band's upper edge (a
 * class C road at 20 mph: 78 m/s^2 over 0.5-80 Hz, 1 - 2^-3 = 87.5% of its mean square in
 * 40-80 Hz), so the export says so and does not call sprung/road a transmissibility. */
static void road_input_band_edge(void **state)
{
    (void)state;
    fr_vehicle *v = builtin("course");
    fr_dataset *ds = build_quarter("ride-comfort", v);
    near(scalar(ds, "iso_1_road_accel_top_octave_share"), 0.875, 1e-4, "top octave share");
    near(scalar(ds, "iso_1_road_accel_rms_m_per_s2"), 78.03, 0.05, "8 g at 20 mph");
    const char *why = fr_dataset_note_find(ds, "road_input_band_edge");
    assert_non_null(why);
    assert_non_null(strstr(why, "not a transmissibility"));
    const size_t t = fr_dataset_table_find(ds, "road_input");
    assert_true(t != (size_t)-1);
    near(fr_dataset_table_cell(ds, t, 0, 3).value, 0.875, 1e-4, "table share column");
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* Olley's optimum of an undamped car (0.957 for the Jaguar) is decided by the 3 s window:
 * the export says so (window_residual 1, note window_decides); damped, it does not. */
static void flat_ride_window_decides(void **state)
{
    (void)state;
    fr_vehicle *v = builtin("jaguar");
    fr_dataset *ds = build_pitch("flat-ride-speed", v);
    assert_true(scalar(ds, "window_residual") < 0.01);
    assert_null(fr_dataset_note_find(ds, "window_decides"));
    fr_dataset_destroy(ds);
    assert_int_equal(fr_vehicle_set(v, "damping_ratio=0", NULL), FR_OK);
    ds = build_pitch("flat-ride-speed", v);
    near(scalar(ds, "optimum_ratio_design_speed"), 0.957, 1e-3, "undamped optimum");
    near(scalar(ds, "window_residual"), 1.0, 1e-12, "nothing decays");
    const char *why = fr_dataset_note_find(ds, "window_decides");
    assert_non_null(why);
    assert_non_null(strstr(why, "study.duration"));
    fr_dataset_destroy(ds);
    ds = build_pitch("flat-ride", v);
    assert_non_null(fr_dataset_note_find(ds, "window_decides"));
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(frequencies_course_quantities),
        cmocka_unit_test(course_names_match_numbers),
        cmocka_unit_test(rms_band_and_road_input),
        cmocka_unit_test(modes_export_matrices),
        cmocka_unit_test(step_wheel_timing_and_peak_times),
        cmocka_unit_test(flat_ride_spring_only),
        cmocka_unit_test(road_psd_preset),
        cmocka_unit_test(undamped_gain_peak_null),
        cmocka_unit_test(step_lift_off_reported),
        cmocka_unit_test(road_input_band_edge),
        cmocka_unit_test(flat_ride_window_decides),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
