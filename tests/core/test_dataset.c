/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Data export: JSON parses back (cJSON) with exact numbers; CSV shapes (wide, long, tables,
 * scalars); accessors; sticky errors. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/dataset.h"

static const double k_hard[] = {0.1, 1.0 / 3.0, 1e-300, 12345.678, -2.5e-7, 6.02214076e23,
                                 5e-324, 1.7976931348623157e308};
#define N_HARD (sizeof k_hard / sizeof k_hard[0])

static fr_dataset *sample(void)
{
    fr_dataset *ds = fr_dataset_create("gain", "course \"quoted\"");
    assert_non_null(ds);
    assert_int_equal(fr_dataset_add_scalar(ds, &FR_Q_sprung_freq_exact_hz, 1.0 / 3.0,
                                           "2-DOF eigenfrequency"), FR_OK);
    assert_int_equal(fr_dataset_add_scalar(ds, &FR_Q_l_min_m, 0.1, NULL), FR_OK);
    assert_int_equal(fr_dataset_add_scalar(ds, &FR_Q_hop_freq_exact_hz, NAN, NULL), FR_OK);
    assert_int_equal(fr_dataset_add_note(ds, "comfort_band", "a little, uncomfortable\n"), FR_OK);
    double x[N_HARD], y1[N_HARD], y2[N_HARD];
    for (size_t i = 0; i < N_HARD; i++) {
        x[i] = (double)i + 0.5;
        y1[i] = k_hard[i];
        y2[i] = -k_hard[i];
    }
    assert_int_equal(fr_dataset_add_series(ds, "road gain", &FR_Q_frequency_hz, x, &FR_Q_road_gain,
                                           y1, N_HARD), FR_OK);
    assert_int_equal(fr_dataset_add_series(ds, "body gain, zeta = 0.3", &FR_Q_frequency_hz, x,
                                           &FR_Q_road_gain, y2, N_HARD), FR_OK);
    return ds;
}

static void test_json_round_trip(void **state)
{
    (void)state;
    fr_dataset *ds = sample();
    const char *headers[] = {"quantity", "value", "unit"};
    const char *units[] = {"", "", ""};
    size_t t = 99;
    assert_int_equal(fr_dataset_add_table(ds, "frequencies", "Natural frequencies", 3, headers,
                                          units, &t), FR_OK);
    assert_int_equal(t, 0);
    fr_dataset_table_text(ds, t, "sprung, simple");
    fr_dataset_table_number(ds, t, 1.1803398874989485, 2);
    fr_dataset_table_text(ds, t, "Hz");
    fr_dataset_table_text(ds, t, "wheel hop");
    fr_dataset_table_number_sig(ds, t, 10.437, 3);
    fr_strbuf sb = {0};
    assert_int_equal(fr_dataset_write_json(ds, &sb, NULL), FR_OK);
    cJSON *root = cJSON_Parse(fr_strbuf_cstr(&sb));
    if (!root)
        fail_msg("JSON does not parse:\n%s", fr_strbuf_cstr(&sb));
    assert_string_equal(cJSON_GetObjectItem(root, "figure")->valuestring, "gain");
    assert_string_equal(cJSON_GetObjectItem(root, "vehicle")->valuestring, "course \"quoted\"");
    cJSON *scalars = cJSON_GetObjectItem(root, "scalars");
    assert_true(cJSON_GetObjectItem(scalars, "sprung_freq_exact_hz")->valuedouble == 1.0 / 3.0);
    assert_true(cJSON_GetObjectItem(scalars, "l_min_m")->valuedouble == 0.1);
    assert_true(cJSON_IsNull(cJSON_GetObjectItem(scalars, "hop_freq_exact_hz")));
    cJSON *info = cJSON_GetObjectItem(cJSON_GetObjectItem(root, "scalar_info"), "sprung_freq_exact_hz");
    assert_string_equal(cJSON_GetObjectItem(info, "unit")->valuestring, "Hz");
    assert_string_equal(cJSON_GetObjectItem(info, "description")->valuestring,
                        "2-DOF eigenfrequency");
    assert_string_equal(cJSON_GetObjectItem(cJSON_GetObjectItem(root, "notes"), "comfort_band")
                            ->valuestring, "a little, uncomfortable\n");
    cJSON *series = cJSON_GetObjectItem(root, "series");
    assert_int_equal(cJSON_GetArraySize(series), 2);
    cJSON *s0 = cJSON_GetArrayItem(series, 0);
    assert_string_equal(cJSON_GetObjectItem(s0, "label")->valuestring, "road gain");
    assert_string_equal(cJSON_GetObjectItem(s0, "id")->valuestring, "road_gain_1");
    assert_string_equal(cJSON_GetObjectItem(cJSON_GetArrayItem(series, 1), "id")->valuestring,
                        "road_gain_2");
    cJSON *sx = cJSON_GetObjectItem(s0, "x"), *sy = cJSON_GetObjectItem(s0, "y");
    assert_string_equal(cJSON_GetObjectItem(sx, "id")->valuestring, "frequency_hz");
    assert_string_equal(cJSON_GetObjectItem(sx, "label")->valuestring, "frequency");
    assert_string_equal(cJSON_GetObjectItem(sx, "unit")->valuestring, "Hz");
    assert_string_equal(cJSON_GetObjectItem(sy, "unit")->valuestring, "1");
    cJSON *yv = cJSON_GetObjectItem(sy, "values");
    assert_int_equal(cJSON_GetArraySize(yv), N_HARD);
    for (size_t i = 0; i < N_HARD; i++) {
        /* cJSON 1.7 reads with strtod: exact when the writer printed a round-trip form */
        double got = cJSON_GetArrayItem(yv, (int)i)->valuedouble;
        if (got != k_hard[i])
            fail_msg("value %zu: %.17g != %.17g", i, got, k_hard[i]);
    }
    cJSON *tables = cJSON_GetObjectItem(root, "tables");
    assert_int_equal(cJSON_GetArraySize(tables), 1);
    cJSON *t0 = cJSON_GetArrayItem(tables, 0);
    assert_string_equal(cJSON_GetObjectItem(t0, "name")->valuestring, "frequencies");
    assert_string_equal(cJSON_GetObjectItem(t0, "title")->valuestring, "Natural frequencies");
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItem(t0, "columns")), 3);
    cJSON *rows = cJSON_GetObjectItem(t0, "rows");
    assert_int_equal(cJSON_GetArraySize(rows), 2);
    cJSON *r0 = cJSON_GetArrayItem(rows, 0);
    assert_string_equal(cJSON_GetArrayItem(r0, 0)->valuestring, "sprung, simple");
    assert_true(cJSON_GetArrayItem(r0, 1)->valuedouble == 1.1803398874989485);
    cJSON *r1 = cJSON_GetArrayItem(rows, 1);
    assert_true(cJSON_IsNull(cJSON_GetArrayItem(r1, 2))); /* the unfilled cell */
    cJSON *disp = cJSON_GetArrayItem(cJSON_GetObjectItem(t0, "display"), 1);
    assert_string_equal(cJSON_GetArrayItem(disp, 1)->valuestring, "10.4");
    cJSON_Delete(root);
    fr_strbuf_free(&sb);

    /* an empty dataset is valid JSON too */
    fr_dataset *e = fr_dataset_create("x", "y");
    assert_int_equal(fr_dataset_write_json(e, &sb, NULL), FR_OK);
    root = cJSON_Parse(fr_strbuf_cstr(&sb));
    assert_non_null(root);
    assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItem(root, "series")), 0);
    cJSON_Delete(root);
    fr_strbuf_free(&sb);
    fr_dataset_destroy(e);
    fr_dataset_destroy(ds);
}

static size_t count_lines(const char *s)
{
    size_t n = 0;
    for (; *s; s++)
        n += *s == '\n';
    return n;
}

static void test_csv_shapes(void **state)
{
    (void)state;
    /* wide: all series share x */
    fr_dataset *ds = sample();
    fr_strbuf sb = {0};
    assert_int_equal(fr_dataset_write_csv(ds, &sb, NULL), FR_OK);
    const char *csv = fr_strbuf_cstr(&sb);
    /* stable ids, not the labels (which may carry results): "zeta = 0.3" stays in the JSON */
    assert_true(strncmp(csv, "frequency_hz,road_gain_1,road_gain_2\n", 37) == 0);
    assert_null(strstr(csv, "zeta"));
    assert_int_equal(count_lines(csv), 1 + N_HARD);
    /* numbers read back exactly */
    const char *row = strchr(csv, '\n') + 1;
    double a = 0, b = 0, c = 0;
    assert_int_equal(sscanf(row, "%lf,%lf,%lf", &a, &b, &c), 3);
    assert_true(a == 0.5 && b == 0.1 && c == -0.1);
    fr_strbuf_free(&sb);

    /* long: a series with another x */
    double x2[2] = {1, 2}, y2[2] = {3, 4};
    assert_int_equal(fr_dataset_add_series(ds, "l_min", &FR_Q_imbalance_mass_kg, x2,
                                           &FR_Q_l_min_m, y2, 2), FR_OK);
    assert_int_equal(fr_dataset_write_csv(ds, &sb, NULL), FR_OK);
    csv = fr_strbuf_cstr(&sb);
    assert_true(strncmp(csv, "series,x_name,x_unit,x,y_name,y_unit,y\n", 39) == 0);
    assert_int_equal(count_lines(csv), 1 + 2 * N_HARD + 2);
    assert_non_null(strstr(csv, "\nl_min_m,imbalance_mass_kg,kg,2,l_min_m,m,4\n"));
    assert_non_null(strstr(csv, "\nroad_gain_2,frequency_hz,Hz,0.5,road_gain,1,-0.1\n"));
    fr_strbuf_free(&sb);
    fr_dataset_destroy(ds);

    /* tables only: each table with its header row, one empty line between */
    ds = fr_dataset_create("contact-table", "slide28");
    const char *h1[] = {"Wus", "l", "verdict"};
    const char *u1[] = {"lb", "ft", NULL};
    size_t t1, t2;
    assert_int_equal(fr_dataset_add_table(ds, "contact", "Road contact", 3, h1, u1, &t1), FR_OK);
    fr_dataset_table_number(ds, t1, 145, 0);
    fr_dataset_table_number(ds, t1, 6.1, 1);
    fr_dataset_table_text(ds, t1, "say \"ok\"");
    const char *h2[] = {"key"};
    assert_int_equal(fr_dataset_add_table(ds, "extra", "Extra", 1, h2, NULL, &t2), FR_OK);
    fr_dataset_table_text(ds, t2, "x");
    assert_int_equal(fr_dataset_write_csv(ds, &sb, NULL), FR_OK);
    assert_string_equal(fr_strbuf_cstr(&sb),
                        "Wus [lb],l [ft],verdict\n145,6.1,\"say \"\"ok\"\"\"\n\nkey\nx\n");
    fr_strbuf_free(&sb);
    assert_int_equal(fr_dataset_write_csv_table(ds, t2, &sb, NULL), FR_OK);
    assert_string_equal(fr_strbuf_cstr(&sb), "key\nx\n");
    fr_strbuf_free(&sb);
    assert_int_equal(fr_dataset_write_csv_table(ds, 7, &sb, NULL), FR_ERR_NOT_FOUND);
    fr_strbuf_free(&sb);
    /* accessors */
    assert_int_equal(fr_dataset_table_count(ds), 2);
    assert_int_equal(fr_dataset_table_find(ds, "extra"), 1);
    assert_int_equal(fr_dataset_table_find(ds, "nope"), (size_t)-1);
    assert_int_equal(fr_dataset_table_rows(ds, t1), 1);
    assert_int_equal(fr_dataset_table_columns(ds, t1), 3);
    assert_string_equal(fr_dataset_table_header(ds, t1, 1), "l");
    assert_string_equal(fr_dataset_table_unit(ds, t1, 1), "ft");
    assert_string_equal(fr_dataset_table_unit(ds, t1, 2), "");
    fr_cell_view cell = fr_dataset_table_cell(ds, t1, 0, 1);
    assert_int_equal(cell.kind, FR_CELL_NUMBER);
    assert_true(cell.value == 6.1);
    assert_string_equal(cell.text, "6.1");
    assert_int_equal(fr_dataset_table_cell(ds, t1, 5, 0).kind, FR_CELL_EMPTY);
    assert_string_equal(fr_dataset_table_title(ds, t1), "Road contact");
    fr_dataset_destroy(ds);

    /* scalars only */
    ds = fr_dataset_create("frequencies", "course");
    fr_dataset_add_scalar(ds, &FR_Q_sprung_freq_simple_hz, 1.1803, "simple, ks/ms");
    assert_int_equal(fr_dataset_write_csv(ds, &sb, NULL), FR_OK);
    assert_string_equal(fr_strbuf_cstr(&sb),
                        "key,value,unit,description\nsprung_freq_simple_hz,1.1803,Hz,\"simple, ks/ms\"\n");
    fr_strbuf_free(&sb);
    fr_dataset_destroy(ds);
}

/* The n-th series of a y quantity, numbered as the stable ids number it, whatever its label. */
static void test_series_find(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("step", "t");
    const double t[2] = {0, 1}, body[2] = {1, 2}, wheel[2] = {3, 4}, road[2] = {5, 6};
    assert_int_equal(fr_dataset_add_series(ds, "a", &FR_Q_time_s, t, &FR_Q_displacement_m, body, 2), FR_OK);
    assert_int_equal(fr_dataset_add_series(ds, "b", &FR_Q_time_s, t, &FR_Q_elevation_m, road, 2), FR_OK);
    assert_int_equal(fr_dataset_add_series(ds, "c", &FR_Q_time_s, t, &FR_Q_displacement_m, wheel, 2), FR_OK);
    fr_series_view s = {0};
    assert_true(fr_dataset_series_find(ds, &FR_Q_displacement_m, 2, &s));
    assert_true(s.yq == &FR_Q_displacement_m && s.n == 2 && s.y[0] == 3);
    assert_true(fr_dataset_series_find(ds, &FR_Q_elevation_m, 1, &s) && s.y[1] == 6);
    assert_true(fr_dataset_series_find(ds, &FR_Q_displacement_m, 1, &s) && s.y[0] == 1);
    assert_false(fr_dataset_series_find(ds, &FR_Q_displacement_m, 3, &s));
    assert_false(fr_dataset_series_find(ds, &FR_Q_displacement_m, 0, &s));
    assert_false(fr_dataset_series_find(ds, &FR_Q_pitch_rad, 1, &s));
    fr_dataset_destroy(ds);
}

static void test_accessors_and_errors(void **state)
{
    (void)state;
    fr_dataset *ds = sample();
    assert_string_equal(fr_dataset_figure(ds), "gain");
    assert_int_equal(fr_dataset_scalar_count(ds), 3);
    fr_scalar_view s = fr_dataset_scalar_at(ds, 0);
    assert_string_equal(s.key, "sprung_freq_exact_hz");
    assert_string_equal(s.unit, "Hz");
    double v = 0;
    assert_true(fr_dataset_scalar_find(ds, &FR_Q_l_min_m, &v) && v == 0.1);
    assert_true(fr_dataset_scalar_at(ds, 1).q == &FR_Q_l_min_m);
    assert_false(fr_dataset_scalar_find(ds, &FR_Q_d_max_m, &v));
    assert_false(fr_dataset_scalar_find_key(ds, "nope", &v));
    assert_string_equal(fr_dataset_scalar_at(ds, 1).description, "");
    const char *k = NULL, *t = NULL;
    fr_dataset_note_at(ds, 0, &k, &t);
    assert_string_equal(k, "comfort_band");
    assert_null(fr_dataset_note_find(ds, "none"));
    fr_series_view sv = fr_dataset_series_at(ds, 1);
    assert_string_equal(sv.label, "body gain, zeta = 0.3");
    assert_int_equal(sv.n, N_HARD);
    assert_true(sv.y[0] == -0.1);
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);

    /* unknown and duplicate keys fail, are remembered, and the writers refuse */
    assert_int_equal(fr_dataset_add_scalar_id(ds, "Bad Key", 1, NULL), FR_ERR_USAGE);
    assert_int_equal(fr_dataset_add_scalar(ds, &FR_Q_l_min_m, 1, NULL), FR_ERR_USAGE);
    assert_int_equal(fr_dataset_add_note(ds, "l_min_m", "x"), FR_ERR_USAGE);
    assert_int_equal(fr_dataset_error(ds)->status, FR_ERR_USAGE);
    assert_non_null(strstr(fr_dataset_error(ds)->message, "Bad Key")); /* the first one */
    assert_int_equal(fr_dataset_scalar_count(ds), 3);
    fr_strbuf sb = {0};
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_dataset_write_json(ds, &sb, &err), FR_ERR_USAGE);
    assert_non_null(strstr(err.message, "data 'gain'"));
    assert_int_equal(sb.len, 0);
    fr_strbuf_free(&sb);
    fr_dataset_destroy(ds);
    fr_dataset_destroy(NULL);
}

/* A table column carries the descriptor it was given; one whose SI unit is not the column's unit
 * is refused and leaves the columns as they were. */
static void test_table_column_quantities(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("freq", "course");
    const char *headers[] = {"mode", "frequency", "ratio"};
    const char *units[] = {"", "Hz", ""};
    size_t t = 99;
    assert_int_equal(fr_dataset_add_table(ds, "modes", "Modes", 3, headers, units, &t), FR_OK);
    assert_null(fr_dataset_table_quantity(ds, t, 1)); /* none until said */
    const fr_quantity *wrong[] = {NULL, &FR_Q_l_min_m, NULL};
    assert_int_equal(fr_dataset_table_set_quantities(ds, t, wrong), FR_ERR_USAGE);
    assert_null(fr_dataset_table_quantity(ds, t, 1));
    const fr_quantity *cols[] = {NULL, &FR_Q_natural_freq_hz, &FR_Q_road_gain};
    assert_int_equal(fr_dataset_table_set_quantities(ds, t, cols), FR_OK);
    assert_null(fr_dataset_table_quantity(ds, t, 0));
    assert_ptr_equal(fr_dataset_table_quantity(ds, t, 1), &FR_Q_natural_freq_hz);
    assert_ptr_equal(fr_dataset_table_quantity(ds, t, 2), &FR_Q_road_gain);
    assert_null(fr_dataset_table_quantity(ds, t, 3));
    assert_null(fr_dataset_table_quantity(ds, 5, 0));
    assert_int_equal(fr_dataset_table_set_quantities(ds, 5, cols), FR_ERR_USAGE);
    fr_dataset_destroy(ds);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_json_round_trip),
        cmocka_unit_test(test_csv_shapes),
        cmocka_unit_test(test_accessors_and_errors),
        cmocka_unit_test(test_table_column_quantities),
        cmocka_unit_test(test_series_find),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
