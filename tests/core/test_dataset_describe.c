/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a table's columns and rows are (flatride/dataset.h): a unit column's cells must be
 * their row's quantity's unit, so the report can take the quantity and never read the text;
 * a matrix states its SI units apart from its heading; a note keeps its role. The exports
 * write what they always wrote. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "flatride/dataset.h"

static fr_dataset *unit_table(size_t *t)
{
    fr_dataset *ds = fr_dataset_create("t", "v");
    const char *hdr[3] = {"quantity", "value", "unit"};
    assert_int_equal(fr_dataset_add_table(ds, "rows", "Rows", 3, hdr, NULL, t), FR_OK);
    assert_int_equal(fr_dataset_table_set_role(ds, *t, 2, FR_COLUMN_ROW_UNIT), FR_OK);
    return ds;
}

static void test_row_quantities(void **state)
{
    (void)state;
    size_t t = 0;
    fr_dataset *ds = unit_table(&t);
    assert_int_equal(fr_dataset_table_role_column(ds, t, FR_COLUMN_ROW_UNIT), 2);
    assert_int_equal(fr_dataset_table_role(ds, t, 1), FR_COLUMN_VALUE);
    assert_int_equal(fr_dataset_table_row_quantity(ds, t, &FR_Q_static_deflection_m), FR_OK);
    fr_dataset_table_text(ds, t, "static deflection");
    fr_dataset_table_number_sig(ds, t, 0.2, 6);
    assert_int_equal(fr_dataset_table_text(ds, t, "m"), FR_OK);
    /* a pure number: "" stands for "1" */
    fr_dataset_table_row_quantity(ds, t, &FR_Q_damping_ratio);
    fr_dataset_table_text(ds, t, "damping ratio");
    fr_dataset_table_number_sig(ds, t, 0.3, 6);
    assert_int_equal(fr_dataset_table_text(ds, t, ""), FR_OK);
    /* a row of text only: no quantity, no unit */
    fr_dataset_table_text(ds, t, "modes");
    fr_dataset_table_text(ds, t, "degenerate");
    assert_int_equal(fr_dataset_table_text(ds, t, ""), FR_OK);
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    assert_ptr_equal(fr_dataset_table_row_q(ds, t, 0), &FR_Q_static_deflection_m);
    assert_ptr_equal(fr_dataset_table_row_q(ds, t, 1), &FR_Q_damping_ratio);
    assert_null(fr_dataset_table_row_q(ds, t, 2));
    assert_null(fr_dataset_table_row_q(ds, t, 99));
    /* the export is as before: the unit cell is text */
    assert_string_equal(fr_dataset_table_cell(ds, t, 0, 2).text, "m");
    fr_dataset_destroy(ds);
}

/* A unit the row's quantity does not have, or a unit without a quantity, fails the dataset:
 * otherwise the report would have to read it back from the text. */
static void test_row_unit_must_be_the_quantity_s(void **state)
{
    (void)state;
    size_t t = 0;
    fr_dataset *ds = unit_table(&t);
    fr_dataset_table_row_quantity(ds, t, &FR_Q_sprung_weight_n);
    fr_dataset_table_text(ds, t, "sprung weight");
    fr_dataset_table_number_sig(ds, t, 3000, 6);
    assert_int_equal(fr_dataset_table_text(ds, t, "kg"), FR_ERR_USAGE);
    assert_int_equal(fr_dataset_error(ds)->status, FR_ERR_USAGE);
    assert_non_null(strstr(fr_dataset_error(ds)->message, "unit 'kg'"));
    fr_dataset_destroy(ds);

    ds = unit_table(&t);
    fr_dataset_table_text(ds, t, "static deflection");
    fr_dataset_table_number_sig(ds, t, 0.2, 6);
    assert_int_equal(fr_dataset_table_text(ds, t, "m"), FR_ERR_USAGE);
    fr_dataset_destroy(ds);

    /* a quantity given after its unit cell must agree with it */
    ds = unit_table(&t);
    fr_dataset_table_text(ds, t, "ratio");
    fr_dataset_table_number_sig(ds, t, 0.2, 6);
    fr_dataset_table_text(ds, t, "");
    fr_dataset_table_text(ds, t, "next");
    assert_int_equal(fr_dataset_table_row_quantity(ds, t, &FR_Q_damping_ratio), FR_OK);
    fr_dataset_destroy(ds);

    /* one unit column to a table */
    ds = unit_table(&t);
    assert_int_equal(fr_dataset_table_set_role(ds, t, 1, FR_COLUMN_ROW_UNIT), FR_ERR_USAGE);
    assert_int_equal(fr_dataset_table_set_role(ds, t, 7, FR_COLUMN_SHOWN), FR_ERR_USAGE);
    fr_dataset_destroy(ds);
}

/* The exported title states the SI units; the heading a document shows does not. */
static void test_matrix_title_and_rotations(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("t", "v");
    const char *hdr[3] = {"row", "bounce", "pitch"};
    size_t t = 0;
    assert_int_equal(fr_dataset_add_table(ds, "mass_matrix", "Mass matrix M", 3, hdr, NULL, &t),
                     FR_OK);
    assert_int_equal(fr_dataset_table_set_si_units(ds, t, "kg, kg*m^2"), FR_OK);
    const bool rotation[2] = {false, true};
    assert_int_equal(fr_dataset_table_set_matrix(ds, t, FR_TABLE_MASS_MATRIX, rotation), FR_OK);
    assert_string_equal(fr_dataset_table_title(ds, t), "Mass matrix M, SI: kg, kg*m^2");
    assert_string_equal(fr_dataset_table_heading(ds, t), "Mass matrix M");
    assert_int_equal(fr_dataset_table_matrix(ds, t), FR_TABLE_MASS_MATRIX);
    assert_false(fr_dataset_table_rotation(ds, t, 0));
    assert_true(fr_dataset_table_rotation(ds, t, 1));
    assert_false(fr_dataset_table_rotation(ds, t, 2)); /* past the coordinates */
    fr_strbuf sb = {0};
    fr_error err = {0};
    fr_dataset_table_text(ds, t, "bounce");
    assert_int_equal(fr_dataset_write_json(ds, &sb, &err), FR_OK);
    assert_non_null(strstr(fr_strbuf_cstr(&sb), "\"title\": \"Mass matrix M, SI: kg, kg*m^2\""));
    fr_strbuf_free(&sb);
    /* a table without the statement: heading and title are one */
    const char *h1[1] = {"x"};
    fr_dataset_add_table(ds, "plain", "Plain", 1, h1, NULL, &t);
    assert_string_equal(fr_dataset_table_heading(ds, t), "Plain");
    assert_int_equal(fr_dataset_table_matrix(ds, t), FR_TABLE_NO_MATRIX);
    /* stated once (a failure is sticky: the writers then refuse the dataset) */
    assert_int_equal(fr_dataset_table_set_si_units(ds, 0, "kg"), FR_ERR_USAGE);
    fr_dataset_destroy(ds);
}

static void test_note_roles(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("t", "v");
    assert_int_equal(fr_dataset_add_note(ds, "erratum_slide_99", "plain after all"), FR_OK);
    assert_int_equal(fr_dataset_add_note_as(ds, FR_NOTE_ERRATUM, "factor_two", "x"), FR_OK);
    assert_int_equal(fr_dataset_add_note_as(ds, FR_NOTE_EXPORT, "units", "SI"), FR_OK);
    assert_int_equal(fr_dataset_add_note_as(ds, FR_NOTE_EXPORT, "units", "twice"), FR_ERR_USAGE);
    assert_int_equal(fr_dataset_note_role(ds, 0), FR_NOTE_PLAIN);
    assert_int_equal(fr_dataset_note_role(ds, 1), FR_NOTE_ERRATUM);
    assert_int_equal(fr_dataset_note_role(ds, 2), FR_NOTE_EXPORT);
    assert_int_equal(fr_dataset_note_role(ds, 3), FR_NOTE_PLAIN); /* past the end */
    assert_string_equal(fr_dataset_note_find(ds, "factor_two"), "x");
    fr_dataset_destroy(ds);
}

/* A table whose columns all name their quantity needs no unit strings: each column's unit is
 * its quantity's SI unit in the exports, a text column has none. */
static void test_units_from_quantities(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("t", "v");
    const char *hdr[3] = {"mode", "frequency", "real part"};
    const fr_quantity *cols[3] = {NULL, &FR_Q_mode_freq_damped_hz, &FR_Q_eigen_real_part_per_s};
    size_t t = 9;
    assert_int_equal(fr_dataset_add_table_of(ds, "modes", "Modes", 3, hdr, cols, &t), FR_OK);
    assert_int_equal(t, 0);
    assert_string_equal(fr_dataset_table_unit(ds, t, 0), "");
    assert_string_equal(fr_dataset_table_unit(ds, t, 1), "Hz");
    assert_string_equal(fr_dataset_table_unit(ds, t, 2), "1/s");
    assert_ptr_equal(fr_dataset_table_quantity(ds, t, 2), &FR_Q_eigen_real_part_per_s);
    fr_dataset_table_text(ds, t, "body");
    fr_dataset_table_number(ds, t, 1.5, 2);
    fr_dataset_table_number(ds, t, -2, 1);
    fr_strbuf sb = {0};
    assert_int_equal(fr_dataset_write_csv_table(ds, t, &sb, NULL), FR_OK);
    assert_string_equal(fr_strbuf_cstr(&sb), "mode,frequency [Hz],real part [1/s]\nbody,1.5,-2\n");
    fr_strbuf_free(&sb);
    fr_dataset_destroy(ds);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_row_quantities),
        cmocka_unit_test(test_row_unit_must_be_the_quantity_s),
        cmocka_unit_test(test_matrix_title_and_rotations),
        cmocka_unit_test(test_note_roles),
        cmocka_unit_test(test_units_from_quantities),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
