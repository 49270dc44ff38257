/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quarter-car catalogue entries: every entry builds for an imperial and an SI vehicle, charts
 * for figures and none for tables, and the exported data agree with the model API. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "figures/fig_quarter.h"
#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/quarter.h"
#include "flatride/transmissibility.h"
#include "flatride/vehicle.h"

static const char course_ini[] = "[vehicle]\n"
                                 "name = course\n"
                                 "units = imperial\n"
                                 "[quarter]\n"
                                 "sprung_mass = 1.907 lb*s^2/in\n"
                                 "unsprung_mass = 0.336 lb*s^2/in\n"
                                 "spring_rate = 117.6 lb/in\n"
                                 "tire_rate = 2266.5 lb/in\n"
                                 "damping_ratio = 0.3\n";

static const char clio_ini[] = "[vehicle]\n"
                               "name = clio\n"
                               "units = si\n"
                               "[quarter]\n"
                               "sprung_mass = 168 kg\n"
                               "unsprung_mass = 38.42 kg\n"
                               "spring_rate = 14900 N/m\n"
                               "tire_rate = 150000 N/m\n"
                               "damping = 475 N*s/m\n"
                               "[study]\n"
                               "road_class = D\n"
                               "speeds = 50, 90 km/h\n";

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

static const fr_figure_def *find(const char *name)
{
    size_t n = 0;
    const fr_figure_def *d = fr_figures_part_quarter(&n);
    for (size_t i = 0; i < n; i++)
        if (strcmp(d[i].name, name) == 0)
            return &d[i];
    return NULL;
}

static void all_entries_build(void **state)
{
    (void)state;
    static const char *const want[] = {
        "gain", "gain-unsprung", "gain-mass-ratio", "gain-spring-ratio", "gain-damping",
        "gain-tire-damping", "contact-unsprung", "contact-spring", "contact-sprung", "road-psd",
        "accel-psd", "imbalance", "road-profile", "frequencies", "contact-table", "ride-comfort"};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
        if (!find(want[i])) {
            print_error("missing entry %s\n", want[i]);
            fail();
        }
    const char *texts[2] = {course_ini, clio_ini};
    size_t n = 0;
    const fr_figure_def *defs = fr_figures_part_quarter(&n);
    for (int t = 0; t < 2; t++) {
        fr_vehicle *v = load(texts[t]);
        for (size_t i = 0; i < n; i++) {
            const fr_figure_def *d = &defs[i];
            fr_error err;
            fr_error_clear(&err);
            if (d->applies)
                assert_int_equal(d->applies(v, &err), FR_OK);
            fr_dataset *ds = fr_dataset_create(d->name, fr_vehicle_name(v));
            fr_chart *c = NULL;
            fr_figure_request req = {.vehicle = v, .width_lpx = d->width_lpx, .height_lpx = d->height_lpx, .scale = 1.0};
            fr_status st = d->build(&req, &c, ds, &err);
            if (st != FR_OK) {
                print_error("%s (%s): %s\n", d->name, fr_vehicle_name(v), err.message);
                fail();
            }
            assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
            if (d->kind == FR_ITEM_FIGURE) {
                assert_non_null(c);
                assert_true(fr_dataset_series_count(ds) > 0);
                for (size_t w = 0; w < fr_chart_warning_count(c); w++)
                    print_message("%s: warning: %s\n", d->name, fr_chart_warning_at(c, w));
            } else {
                assert_null(c);
                assert_true(fr_dataset_table_count(ds) > 0);
            }
            /* every scalar key ends in a unit or names a pure number, all finite */
            for (size_t k = 0; k < fr_dataset_scalar_count(ds); k++)
                assert_true(isfinite(fr_dataset_scalar_at(ds, k).value));
            fr_chart_destroy(c);
            fr_dataset_destroy(ds);
        }
        fr_vehicle_destroy(v);
    }
}

static fr_dataset *build(const char *name, fr_vehicle *v, fr_chart **c)
{
    const fr_figure_def *d = find(name);
    assert_non_null(d);
    fr_dataset *ds = fr_dataset_create(name, fr_vehicle_name(v));
    fr_figure_request req = {.vehicle = v, .width_lpx = 1600, .height_lpx = 1000, .scale = 1.0};
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(d->build(&req, c, ds, &err), FR_OK);
    return ds;
}

/* Every marked natural frequency of a gain family lies inside the frequency axis with a
 * margin: the course car's mu = 0.05 wheel hop (25.2 Hz) is past the 25 Hz default end. The
 * default range stays where nothing is past it (the damping family, 12.6 Hz). */
static void gain_axis_covers_markers(void **state)
{
    (void)state;
    fr_vehicle *v = load(course_ini);
    static const char *const fams[] = {"gain-mass-ratio", "gain-unsprung", "gain-spring-ratio",
                                       "gain-damping", "gain"};
    for (size_t k = 0; k < sizeof fams / sizeof fams[0]; k++) {
        fr_chart *c = NULL;
        fr_dataset *ds = build(fams[k], v, &c);
        fr_series_view s = fr_dataset_series_at(ds, 0);
        double top = s.x[s.n - 1], marked = 0;
        for (size_t i = 0; i < fr_dataset_scalar_count(ds); i++) {
            fr_scalar_view sv = fr_dataset_scalar_at(ds, i);
            if (strncmp(sv.key, "hop_freq_exact", 14) == 0 && sv.value > marked)
                marked = sv.value;
        }
        assert_true(marked > 0);
        if (!(top >= 1.25 * marked * (1 - 1e-9))) {
            print_error("%s: axis ends at %g Hz, marker at %g Hz\n", fams[k], top, marked);
            fail();
        }
        if (1.25 * marked <= 25.0)
            assert_true(fabs(top - 25.0) < 1e-9); /* nothing past the default: unchanged */
        fr_chart_destroy(c);
        fr_dataset_destroy(ds);
    }
    fr_vehicle_destroy(v);
}

static void gain_data_match_model(void **state)
{
    (void)state;
    fr_vehicle *v = load(course_ini);
    fr_quarter_car q;
    assert_int_equal(fr_vehicle_quarter_car(v, &q, NULL), FR_OK);
    fr_quarter_freqs f;
    fr_quarter_frequencies(&q, &f, NULL);
    fr_chart *c = NULL;
    fr_dataset *ds = build("gain", v, &c);
    double val;
    assert_true(fr_dataset_scalar_find_key(ds, "sprung_freq_exact_hz", &val));
    assert_true(fabs(val - f.sprung_eigen_hz) < 1e-12);
    assert_true(fabs(val - 1.2183) < 1e-4);
    fr_series_view s = fr_dataset_series_at(ds, 0);
    assert_string_equal(s.y_name, "road_gain");
    for (size_t i = 0; i < s.n; i += 97)
        assert_true(fabs(s.y[i] - fr_quarter_gain_at(&q, s.x[i]).road) < 1e-12);
    fr_chart_destroy(c);
    fr_dataset_destroy(ds);

    /* damping family: one curve per study value, at that damping ratio */
    c = NULL;
    ds = build("gain-damping", v, &c);
    assert_int_equal(fr_dataset_series_count(ds), 5);
    s = fr_dataset_series_at(ds, 2);
    assert_string_equal(s.label, "\xce\xb6 = 0.3");
    fr_quarter_car z = fr_quarter_with_damping_ratio(&q, 0.3);
    for (size_t i = 0; i < s.n; i += 101)
        assert_true(fabs(s.y[i] - fr_quarter_gain_at(&z, s.x[i]).road) < 1e-12);
    fr_chart_destroy(c);
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

static void contact_table_matches_slide_28(void **state)
{
    (void)state;
    static const char slide28[] = "[vehicle]\nname = slide28\nunits = imperial\n"
                                  "[quarter]\nsprung_weight = 920 lb\nunsprung_weight = 145 lb\n"
                                  "spring_rate = 193.3 lb/in\n";
    fr_vehicle *v = load(slide28);
    /* no tire rate: road contact applies, the gain figures do not */
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(find("contact-unsprung")->applies(v, &err), FR_OK);
    assert_int_equal(find("gain")->applies(v, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "tire_rate"));
    fr_chart *c = NULL;
    fr_dataset *ds = build("contact-table", v, &c);
    size_t t = fr_dataset_table_find(ds, "contact_table");
    assert_true(t != (size_t)-1);
    assert_int_equal(fr_dataset_table_rows(ds, t), 11);
    /* Slide 28's l (ft) and d (in), as it rounds them; the table itself is SI. */
    static const double l_ft[11] = {4.3, 4.5, 4.9, 5.2, 5.5, 6.1, 6.6, 6.9, 7.1, 7.3, 8.6};
    static const double d_in[11] = {5.13, 5.17, 5.24, 5.31, 5.37, 5.51,
                                    5.65, 5.71, 5.78, 5.85, 6.26};
    assert_string_equal(fr_dataset_table_unit(ds, t, 7), "m");
    assert_string_equal(fr_dataset_table_unit(ds, t, 8), "m");
    assert_string_equal(fr_dataset_table_unit(ds, t, 5), "Hz");
    for (size_t r = 0; r < 11; r++) {
        assert_true(fabs(fr_dataset_table_cell(ds, t, r, 7).value / FR_FT_M - l_ft[r]) <= 0.05);
        assert_true(fabs(fr_dataset_table_cell(ds, t, r, 8).value / FR_IN_M - d_in[r]) <= 0.005);
        /* standard g: 86.01 cpm (slide 28 printed 86.04 with g = 386.4 in/s^2) */
        assert_true(fabs(fr_dataset_table_cell(ds, t, r, 5).value * 60.0 - 86.01) < 0.005);
    }
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(all_entries_build),
        cmocka_unit_test(gain_data_match_model),
        cmocka_unit_test(gain_axis_covers_markers),
        cmocka_unit_test(contact_table_matches_slide_28),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
