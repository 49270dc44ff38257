/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The catalogue's "did you mean" for misspelt figure and table names. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "flatride/figures.h"

static void catalogue_suggestions(void **state)
{
    (void)state;
    assert_string_equal(fr_catalogue_nearest("gian", true)->name, "gain");
    assert_string_equal(fr_catalogue_nearest("flat-rid", true)->name, "flat-ride");
    assert_string_equal(fr_catalogue_nearest("olley-criterias", false)->name, "olley-criteria");
    /* tables are not offered where only figures make sense */
    const fr_figure_def *d = fr_catalogue_nearest("olley-criterias", true);
    assert_true(d == NULL || d->kind == FR_ITEM_FIGURE);
    assert_null(fr_catalogue_nearest("zzzzzzzz", false));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(catalogue_suggestions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
