/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The malloc-tunable re-exec decision (src/cli/tune.c): when it re-execs, with what value,
 * and that its own result never asks for another exec. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <string.h>

#include "cli/tune.h"

static void unset_variable_gets_the_tunable(void **state)
{
    (void)state;
    char v[256];
    assert_int_equal(fr_cli_tune_plan("figure", NULL, NULL, NULL, v, sizeof v), 1);
    assert_string_equal(v, "glibc.malloc.hugetlb=1");
    assert_int_equal(fr_cli_tune_plan("report", "", NULL, NULL, v, sizeof v), 1);
    assert_string_equal(v, "glibc.malloc.hugetlb=1");
}

static void other_tunables_are_kept(void **state)
{
    (void)state;
    char v[256];
    assert_int_equal(fr_cli_tune_plan("batch", "glibc.malloc.check=0", NULL, NULL, v, sizeof v), 1);
    assert_string_equal(v, "glibc.malloc.check=0:glibc.malloc.hugetlb=1");
}

static void never_loops(void **state)
{
    (void)state;
    char v[256], w[256];
    assert_int_equal(fr_cli_tune_plan("figure", "glibc.malloc.check=0", NULL, NULL, v, sizeof v), 1);
    /* the exec'd process sees the value the first one set */
    assert_int_equal(fr_cli_tune_plan("figure", v, NULL, NULL, w, sizeof w), 0);
    /* a user's own choice, even 0, is left alone */
    assert_int_equal(fr_cli_tune_plan("figure", "glibc.malloc.hugetlb=0", NULL, NULL, w, sizeof w), 0);
}

static void skipped_when_not_drawing_opted_out_or_under_valgrind(void **state)
{
    (void)state;
    char v[256];
    assert_int_equal(fr_cli_tune_plan("data", NULL, NULL, NULL, v, sizeof v), 0);
    assert_int_equal(fr_cli_tune_plan("list", NULL, NULL, NULL, v, sizeof v), 0);
    assert_int_equal(fr_cli_tune_plan(NULL, NULL, NULL, NULL, v, sizeof v), 0);
    assert_int_equal(fr_cli_tune_plan("figure", NULL, "0", NULL, v, sizeof v), 0);
    assert_int_equal(fr_cli_tune_plan("figure", NULL, "1", NULL, v, sizeof v), 1);
    assert_int_equal(fr_cli_tune_plan(
                         "figure", NULL, NULL,
                         "/usr/libexec/valgrind/vgpreload_core-amd64-linux.so", v, sizeof v),
                     0);
}

static void too_long_a_value_is_no_exec(void **state)
{
    (void)state;
    char v[16];
    assert_int_equal(fr_cli_tune_plan("figure", "glibc.malloc.check=0", NULL, NULL, v, sizeof v), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(unset_variable_gets_the_tunable),
        cmocka_unit_test(other_tunables_are_kept),
        cmocka_unit_test(never_loops),
        cmocka_unit_test(skipped_when_not_drawing_opted_out_or_under_valgrind),
        cmocka_unit_test(too_long_a_value_is_no_exec),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
