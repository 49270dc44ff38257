/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A report table takes what each column, row and note is from its descriptor or role, never
 * from its header, label, unit or key text: a header or label that reads like a weight does
 * not make a force one, a row's quantity decides its display unit, a matrix's coordinates say
 * which turn whatever they are called, and a note's role, not its key, says whether a document
 * shows it. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "flatride/dataset.h"
#include "flatride/mustache.h"
#include "flatride/vehicle.h"
#include "report_private.h"

/* The text of cell (row, col) of a template table; row -1: the header row. */
static const char *cell(const fr_mval *tab, int row, size_t col)
{
    const fr_mval *cells =
        row < 0 ? fr_mval_get(tab, "columns")
                : fr_mval_get(fr_mval_item(fr_mval_get(tab, "rows"), (size_t)row), "cells");
    const char *s = fr_mval_str(fr_mval_get(fr_mval_item(cells, col), "text"));
    return s ? s : "(none)";
}

static fr_vehicle *si_vehicle(void)
{
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("sedan", &err);
    assert_non_null(v);
    assert_int_equal(fr_vehicle_unit_system(v), FR_UNITS_SI);
    return v;
}

/* Column "Ws" in N is a tire load (a force: N), column "load" a weight (kg); a column the
 * figure gave no quantity is shown as it is, whatever its header says. */
static void test_column_descriptor_decides_unit(void **state)
{
    (void)state;
    fr_vehicle *v = si_vehicle();
    fr_dataset *ds = fr_dataset_create("t", "sedan");
    const char *hdr[3] = {"Ws", "load", "Wus"};
    const char *un[3] = {"N", "N", "N"};
    size_t t = 0;
    assert_int_equal(fr_dataset_add_table(ds, "forces", "Forces", 3, hdr, un, &t), FR_OK);
    const fr_quantity *cols[3] = {&FR_Q_step_tire_load_max_n, &FR_Q_sprung_weight_n, NULL};
    assert_int_equal(fr_dataset_table_set_quantities(ds, t, cols), FR_OK);
    for (int c = 0; c < 3; c++)
        fr_dataset_table_number_sig(ds, t, 9806.65, 6);
    fr_mval *tab = rp_table_of(v, false, ds, t);
    assert_string_equal(cell(tab, -1, 0), "Ws (N)");
    assert_string_equal(cell(tab, -1, 1), "Load (kg)");
    assert_string_equal(cell(tab, -1, 2), "Wus");
    assert_string_equal(cell(tab, 0, 0), "9807");
    assert_string_equal(cell(tab, 0, 1), "1000");
    assert_string_equal(cell(tab, 0, 2), "9807");
    fr_mval_destroy(tab);
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* Rows that carry their unit: the row's quantity decides, not its label ("sprung weight" of a
 * tire load stays N) nor its unit text; the figure's own formatting is left out. */
static void test_row_quantity_decides_unit(void **state)
{
    (void)state;
    fr_vehicle *v = si_vehicle();
    fr_dataset *ds = fr_dataset_create("t", "sedan");
    const char *hdr[4] = {"quantity", "value", "unit", "as drawn"};
    size_t t = 0;
    assert_int_equal(fr_dataset_add_table(ds, "rows", "Rows", 4, hdr, NULL, &t), FR_OK);
    fr_dataset_table_set_role(ds, t, 2, FR_COLUMN_ROW_UNIT);
    fr_dataset_table_set_role(ds, t, 3, FR_COLUMN_SHOWN);
    const struct {
        const char *label;
        const fr_quantity *q;
    } rows[3] = {{"sprung weight", &FR_Q_step_tire_load_max_n},
                 {"tire load", &FR_Q_sprung_weight_n},
                 {"decay", &FR_Q_eigen_real_part_per_s}};
    for (int r = 0; r < 3; r++) {
        assert_int_equal(fr_dataset_table_row_quantity(ds, t, rows[r].q), FR_OK);
        fr_dataset_table_text(ds, t, rows[r].label);
        fr_dataset_table_number_sig(ds, t, 9806.65, 6);
        fr_dataset_table_text(ds, t, rows[r].q->si_unit);
        fr_dataset_table_text(ds, t, "drawn");
    }
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    fr_mval *tab = rp_table_of(v, false, ds, t);
    assert_int_equal(fr_mval_length(fr_mval_get(tab, "columns")), 3); /* "as drawn" left out */
    assert_string_equal(cell(tab, 0, 2), "N");
    assert_string_equal(cell(tab, 0, 1), "9807");
    assert_string_equal(cell(tab, 1, 2), "kg");
    assert_string_equal(cell(tab, 1, 1), "1000");
    assert_string_equal(cell(tab, 2, 2), "1/s");
    fr_mval_destroy(tab);
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* A matrix's entries take their unit from the coordinates' kinds as the figure gave them:
 * coordinate "b" turns, "a" does not, whatever the names, and the table's name is no clue. */
static void test_matrix_rotations_are_given(void **state)
{
    (void)state;
    fr_vehicle *v = si_vehicle();
    fr_dataset *ds = fr_dataset_create("t", "sedan");
    const char *hdr[3] = {"row", "a", "b"};
    size_t t = 0;
    assert_int_equal(fr_dataset_add_table(ds, "inertia", "M", 3, hdr, NULL, &t), FR_OK);
    const bool rotation[2] = {false, true};
    assert_int_equal(fr_dataset_table_set_matrix(ds, t, FR_TABLE_MASS_MATRIX, rotation), FR_OK);
    fr_dataset_table_text(ds, t, "a");
    fr_dataset_table_number_sig(ds, t, 100, 6);
    fr_dataset_table_number_sig(ds, t, 2, 6);
    fr_dataset_table_text(ds, t, "b");
    fr_dataset_table_number_sig(ds, t, 2, 6);
    fr_dataset_table_number_sig(ds, t, 50, 6);
    fr_mval *tab = rp_table_of(v, false, ds, t);
    assert_string_equal(cell(tab, 0, 1), "100 kg");
    assert_string_equal(cell(tab, 0, 2), "2 kg\xc2\xb7m");
    assert_string_equal(cell(tab, 1, 2), "50 kg\xc2\xb7m\xc2\xb2");
    fr_mval_destroy(tab);
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* The course's column goes in the review only by its role; a column headed "course" without
 * it is an ordinary column. */
static void test_course_column_by_role(void **state)
{
    (void)state;
    fr_vehicle *v = si_vehicle();
    fr_dataset *ds = fr_dataset_create("t", "sedan");
    const char *hdr[3] = {"what", "course", "slides"};
    size_t t = 0;
    assert_int_equal(fr_dataset_add_table(ds, "c", "C", 3, hdr, NULL, &t), FR_OK);
    fr_dataset_table_set_role(ds, t, 2, FR_COLUMN_COURSE);
    fr_dataset_table_text(ds, t, "x");
    fr_dataset_table_text(ds, t, "kept");
    fr_dataset_table_text(ds, t, "slide 3");
    fr_mval *review = rp_table_of(v, true, ds, t), *course = rp_table_of(v, false, ds, t);
    assert_int_equal(fr_mval_length(fr_mval_get(review, "columns")), 2);
    assert_string_equal(cell(review, 0, 1), "kept");
    assert_int_equal(fr_mval_length(fr_mval_get(course, "columns")), 3);
    fr_mval_destroy(review);
    fr_mval_destroy(course);
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* Whether a note makes a bullet is its role's business: an erratum under any key is left out
 * of the review, a note about the export of every document, and a key that merely starts with
 * "erratum" or reads "matrix_units" says nothing. */
static void test_note_roles(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("t", "sedan");
    const char *sentence = "the course's formula counts the axle rates twice over";
    fr_dataset_add_note_as(ds, FR_NOTE_ERRATUM, "slide_101", sentence);
    fr_dataset_add_note_as(ds, FR_NOTE_EXPORT, "units", sentence);
    fr_dataset_add_note(ds, "erratum_free", sentence);
    fr_dataset_add_note(ds, "matrix_units", sentence);
    fr_dataset_add_note(ds, "verdict", "pass");
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    assert_int_equal(fr_dataset_note_role(ds, 0), FR_NOTE_ERRATUM);
    assert_false(rp_note_is_bullet(ds, 0, true));
    assert_true(rp_note_is_bullet(ds, 0, false));
    assert_false(rp_note_is_bullet(ds, 1, false));
    assert_true(rp_note_is_bullet(ds, 2, true));
    assert_true(rp_note_is_bullet(ds, 3, false));
    assert_false(rp_note_is_bullet(ds, 4, false)); /* a bare value */
    fr_dataset_destroy(ds);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_column_descriptor_decides_unit),
        cmocka_unit_test(test_row_quantity_decides_unit),
        cmocka_unit_test(test_matrix_rotations_are_given),
        cmocka_unit_test(test_course_column_by_role),
        cmocka_unit_test(test_note_roles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
