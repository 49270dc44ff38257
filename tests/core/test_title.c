/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fr_title_compose: every form a title is shown in, from the same fields, and the copy a chart
 * keeps. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <string.h>

#include "flatride/title.h"

static const char *compose(const fr_title *t, const fr_title_options *o)
{
    static char buf[256];
    size_t n = fr_title_compose(t, o, buf, sizeof buf);
    assert_int_equal(n, strlen(buf));
    return buf;
}

static void references(void **state)
{
    (void)state;
    const fr_title_options course = {.course_ref = true}, review = {0};
    fr_title paren = {.text = "road gain for several unsprung masses", .ref = "slide 53"};
    assert_string_equal(compose(&paren, &course), "road gain for several unsprung masses (slide 53)");
    assert_string_equal(compose(&paren, &review), "road gain for several unsprung masses");
    fr_title lead = {.text = "road contact parameters", .ref = "slide 28",
                     .ref_form = FR_REF_LEAD};
    assert_string_equal(compose(&lead, &course), "slide 28: road contact parameters");
    assert_string_equal(compose(&lead, &review), "road contact parameters");
    fr_title comma = {.text = "Design rules (1-DOF body", .ref = "slide 10",
                      .ref_form = FR_REF_COMMA, .after = ")"};
    assert_string_equal(compose(&comma, &course), "Design rules (1-DOF body, slide 10)");
    assert_string_equal(compose(&comma, &review), "Design rules (1-DOF body)");
    fr_title second = {.text = ", then", .ref = "seed 004", .after = " end"};
    fr_title chain = {.text = "first", .ref = "seed 001", .after = " middle", .then = &second};
    assert_string_equal(compose(&chain, &course), "first (seed 001) middle, then (seed 004) end");
    assert_string_equal(compose(&chain, &review), "first middle, then end");
    assert_string_equal(compose(&chain, NULL), "first (seed 001) middle, then (seed 004) end");
}

static void vehicles(void **state)
{
    (void)state;
    const char *const both[] = {"Base", "Candidate"};
    const fr_title_options one = {.vehicle = true}, none = {0},
                           compared = {.vehicle = true, .vehicles = both, .n_vehicles = 2},
                           stacked = {.vehicle = false, .vehicles = both, .n_vehicles = 2};
    fr_title lead = {.text = "side elevation", .vehicle = "Jaguar"};
    assert_string_equal(compose(&lead, &one), "Jaguar: side elevation");
    assert_string_equal(compose(&lead, &none), "side elevation");
    assert_string_equal(compose(&lead, &compared), "side elevation: Base vs Candidate");
    assert_string_equal(compose(&lead, &stacked), "side elevation");
    fr_title trail = {.text = "Quarter-car transmissibility", .vehicle = "Quarter",
                      .vehicle_form = FR_VEHICLE_TRAIL, .detail = " (z = 0.3)"};
    assert_string_equal(compose(&trail, &one), "Quarter-car transmissibility: Quarter (z = 0.3)");
    assert_string_equal(compose(&trail, &compared),
                        "Quarter-car transmissibility: Base vs Candidate");
    fr_title no_vehicle = {.text = "Random road profile"};
    assert_string_equal(compose(&no_vehicle, &one), "Random road profile");
    assert_string_equal(compose(&no_vehicle, &compared), "Random road profile: Base vs Candidate");
}

static void cut_and_copied(void **state)
{
    (void)state;
    fr_title t = {.text = "abcdef", .ref = "slide 1", .vehicle = "V"};
    char small[8];
    size_t n = fr_title_compose(&t, NULL, small, sizeof small);
    assert_int_equal(n, strlen("V: abcdef (slide 1)"));
    assert_string_equal(small, "V: abcd");
    assert_int_equal(fr_title_compose(&t, NULL, NULL, 0), n);
    fr_title second = {.text = " and", .ref = "seed 2"};
    char text[16] = "words";
    t.text = text;
    t.then = &second;
    fr_title *copy = fr_title_dup(&t);
    assert_non_null(copy);
    text[0] = 'X'; /* the copy owns its strings */
    char a[64];
    fr_title_compose(copy, NULL, a, sizeof a);
    assert_string_equal(a, "V: words (slide 1) and (seed 2)");
    fr_title_free(copy);
    fr_title_free(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(references),
        cmocka_unit_test(vehicles),
        cmocka_unit_test(cut_and_copied),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
