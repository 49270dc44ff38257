/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Edit distance against hand-counted cases. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "flatride/spell.h"

static void distances(void **state)
{
    (void)state;
    assert_int_equal(fr_edit_distance("kitten", "sitting"), 3); /* k->s, e->i, +g */
    assert_int_equal(fr_edit_distance("", "gain"), 4);
    assert_int_equal(fr_edit_distance("gain", "gain"), 0);
    assert_int_equal(fr_edit_distance("gian", "gain"), 2); /* a swap is two edits */
    assert_int_equal(fr_edit_distance("flat-rid", "flat-ride"), 1);
    assert_int_equal(fr_edit_distance("Gain", "gain"), 1);  /* case counts */
    char long_name[80];
    memset(long_name, 'a', sizeof long_name - 1);
    long_name[sizeof long_name - 1] = '\0';
    assert_int_equal(fr_edit_distance(long_name, "a"), 99);
    /* symmetric */
    assert_int_equal(fr_edit_distance("sprung_wieght", "sprung_weight"),
                     fr_edit_distance("sprung_weight", "sprung_wieght"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(distances),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
