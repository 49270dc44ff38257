/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a verdict is, and what a written value's unit is, the report reads from data, never back
 * from text: a note whose text starts "fail: " but that is no verdict makes no failed finding,
 * a failing verdict does whatever its text and key say, and a length written "0.8 metres" is
 * written in metres as much as "0.8 m" is. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "flatride/dataset.h"
#include "flatride/mustache.h"
#include "flatride/vehicle.h"
#include "compare_private.h"
#include "report_private.h"

static fr_vehicle *si_vehicle(void)
{
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("sedan", &err);
    assert_non_null(v);
    assert_int_equal(fr_vehicle_unit_system(v), FR_UNITS_SI);
    return v;
}

/* The half car's front wheel leaving the road: the scalars a failing road-holding verdict
 * explains itself with. */
static fr_dataset *front_wheel_lifts(void)
{
    fr_dataset *ds = fr_dataset_create("step-half", "sedan");
    fr_dataset_add_scalar(ds, &FR_Q_half_front_lift_off_s, 0.0391, NULL);
    fr_dataset_add_scalar(ds, &FR_Q_half_front_tire_load_min_n, -2041.0, NULL);
    fr_dataset_add_scalar(ds, &FR_Q_half_front_static_tire_load_n, 1080.0, NULL);
    return ds;
}

static void test_fail_text_is_no_verdict(void **state)
{
    (void)state;
    fr_vehicle *v = si_vehicle();
    fr_dataset *ds = front_wheel_lifts();
    fr_dataset_add_note(ds, "half_front_road_holding", "fail: a sentence, not a verdict");
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    assert_int_equal(fr_dataset_note_verdict(ds, 0, NULL), FR_NOTE_NO_VERDICT);
    char buf[1024] = "";
    if (rp_finding(v, "step-half", ds, false, buf, sizeof buf))
        assert_null(strstr(buf, "oad holding fails"));
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

static void test_failing_verdict_is_a_finding(void **state)
{
    (void)state;
    fr_vehicle *v = si_vehicle();
    fr_dataset *ds = front_wheel_lifts();
    /* neither the key nor the text says which wheel or that it fails: the verdict does */
    fr_dataset_add_verdict(ds, "front_check", FR_NOTE_FAIL, &FR_Q_half_front_lift_off_s,
                           "the tire leaves the road");
    const fr_quantity *about = NULL;
    assert_int_equal(fr_dataset_note_verdict(ds, 0, &about), FR_NOTE_FAIL);
    assert_ptr_equal(about, &FR_Q_half_front_lift_off_s);
    char buf[1024] = "";
    assert_true(rp_finding(v, "step-half", ds, false, buf, sizeof buf));
    assert_non_null(strstr(buf, "oad holding fails, half car: the front tire leaves the road"));
    fr_dataset_destroy(ds);
    fr_vehicle_destroy(v);
}

/* A verdict needs a verdict and what it judges. */
static void test_verdict_needs_its_subject(void **state)
{
    (void)state;
    fr_dataset *ds = fr_dataset_create("step-half", "sedan");
    assert_int_equal(fr_dataset_add_verdict(ds, "check", FR_NOTE_PASS, NULL, "fine"),
                     FR_ERR_USAGE);
    assert_int_equal(fr_dataset_note_count(ds), 0);
    fr_dataset_destroy(ds);
}

/* The comparison's verdict cell is the verdict's word, whatever the text begins with. */
static void test_verdict_cell_from_verdict(void **state)
{
    (void)state;
    fr_vehicle *v = si_vehicle();
    fr_dataset *a = front_wheel_lifts(), *b = front_wheel_lifts();
    fr_dataset_add_verdict(a, "half_front_road_holding", FR_NOTE_PASS,
                           &FR_Q_half_front_lift_off_s, "the tire force stays above zero");
    fr_dataset_add_verdict(b, "half_front_road_holding", FR_NOTE_FAIL,
                           &FR_Q_half_front_lift_off_s, "the tire leaves the road at 0.04 s");
    fr_mval *list = fr_mval_list();
    rp_compare_verdict_rows(list, v, "Step, half car", a, b);
    assert_int_equal(fr_mval_length(list), 1);
    const fr_mval *row = fr_mval_item(list, 0);
    assert_string_equal(fr_mval_str(fr_mval_get(row, "base")), "pass");
    assert_string_equal(fr_mval_str(fr_mval_get(row, "candidate")), "fail");
    fr_mval_destroy(list);
    fr_dataset_destroy(a);
    fr_dataset_destroy(b);
    fr_vehicle_destroy(v);
}

/* cg height written "0.8 metres" is written in the body-scale unit (m) as "0.8 m" would be:
 * the comparison keeps it in m, as the report's Table 1 does, not 800 mm. */
static void test_written_unit_not_text(void **state)
{
    (void)state;
    fr_vehicle *a = si_vehicle(), *b = si_vehicle();
    fr_error err = {0};
    assert_int_equal(fr_vehicle_set(a, "body.cg_height=0.8 metres", &err), FR_OK);
    assert_int_equal(fr_vehicle_set(b, "body.cg_height=0.7 metres", &err), FR_OK);
    fr_mval *rows = rp_compare_changes(a, b, false);
    const fr_mval *row = NULL;
    for (size_t i = 0; i < fr_mval_length(rows); i++) {
        const char *k = fr_mval_str(fr_mval_get(fr_mval_item(rows, i), "key"));
        if (k && strcmp(k, "body.cg_height") == 0)
            row = fr_mval_item(rows, i);
    }
    assert_non_null(row);
    assert_string_equal(fr_mval_str(fr_mval_get(row, "base")), "0.8 m");
    assert_string_equal(fr_mval_str(fr_mval_get(row, "candidate")), "0.7 m");
    fr_mval_destroy(rows);
    fr_vehicle_destroy(a);
    fr_vehicle_destroy(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fail_text_is_no_verdict),
        cmocka_unit_test(test_failing_verdict_is_a_finding),
        cmocka_unit_test(test_verdict_needs_its_subject),
        cmocka_unit_test(test_verdict_cell_from_verdict),
        cmocka_unit_test(test_written_unit_not_text),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
