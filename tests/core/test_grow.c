/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one array-growing step and the one HTML escaper of core. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "flatride/datadir.h"
#include "flatride/grow.h"
#include "flatride/strbuf.h"

static void grow_doubles_from_first_cap(void **state)
{
    (void)state;
    int *a = NULL;
    size_t cap = 0;
    assert_int_equal(fr_grow((void **)&a, &cap, 1, sizeof *a, 8), FR_OK);
    assert_int_equal(cap, 8);
    assert_int_equal(fr_grow((void **)&a, &cap, 8, sizeof *a, 8), FR_OK); /* fits */
    assert_int_equal(cap, 8);
    assert_int_equal(fr_grow((void **)&a, &cap, 9, sizeof *a, 8), FR_OK);
    assert_int_equal(cap, 16);
    assert_int_equal(fr_grow((void **)&a, &cap, 100, sizeof *a, 8), FR_OK);
    assert_int_equal(cap, 128);
    for (int i = 0; i < 100; i++)
        a[i] = i; /* the room is there */
    free(a);
}

static void grow_refuses_overflow_and_keeps_the_array(void **state)
{
    (void)state;
    double *a = NULL;
    size_t cap = 0;
    assert_int_equal(fr_grow((void **)&a, &cap, 4, sizeof *a, 4), FR_OK);
    a[3] = 1.5;
    assert_int_equal(fr_grow((void **)&a, &cap, SIZE_MAX / 4, sizeof *a, 4), FR_ERR_LIMIT);
    assert_int_equal(cap, 4);
    assert_true(a[3] == 1.5);
    assert_int_equal(fr_grow((void **)&a, &cap, SIZE_MAX, 1, 4), FR_ERR_LIMIT);
    assert_int_equal(cap, 4);
    free(a);
}

static void html_escapes_the_five(void **state)
{
    (void)state;
    fr_strbuf sb = {0};
    fr_strbuf_append_html(&sb, "a<b>&\"c\" 'd'");
    assert_string_equal(fr_strbuf_cstr(&sb), "a&lt;b&gt;&amp;&quot;c&quot; &#39;d&#39;");
    fr_strbuf_reset(&sb);
    fr_strbuf_append_html(&sb, NULL);
    assert_string_equal(fr_strbuf_cstr(&sb), "");
    fr_strbuf_append_html_n(&sb, "x&y<z", 3); /* only the first three bytes */
    assert_string_equal(fr_strbuf_cstr(&sb), "x&amp;y");
    fr_strbuf_append_html(&sb, "\xc3\xa9 plain"); /* UTF-8 passes through */
    assert_string_equal(fr_strbuf_cstr(&sb), "x&amp;y\xc3\xa9 plain");
    assert_false(sb.failed);
    fr_strbuf_free(&sb);
}

static void data_subdir_prefers_the_given(void **state)
{
    (void)state;
    char buf[64];
    fr_error err = {0};
    assert_int_equal(fr_data_subdir("/my/templates", "templates", buf, sizeof buf, &err), FR_OK);
    assert_string_equal(buf, "/my/templates");
    char tiny[4];
    assert_int_equal(fr_data_subdir("/my/templates", "templates", tiny, sizeof tiny, &err),
                     FR_ERR_LIMIT);
    setenv("FLATRIDE_DATA_DIR", "/", 1);
    assert_int_equal(fr_data_subdir(NULL, "fonts", buf, sizeof buf, &err), FR_OK);
    assert_string_equal(buf, "//fonts");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(grow_doubles_from_first_cap),
        cmocka_unit_test(grow_refuses_overflow_and_keeps_the_array),
        cmocka_unit_test(html_escapes_the_five),
        cmocka_unit_test(data_subdir_prefers_the_given),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
