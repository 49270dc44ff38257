/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a -v word names (fr_vehicle_spec_is_file, fr_vehicle_load_spec): the one rule of every
 * command, the check-list reader and the check run. Run in a scratch directory of its own. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "flatride/vehicle.h"

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void words_name_files_or_builtins(void **state)
{
    (void)state;
    char dir[] = "/tmp/flatride-spec.XXXXXX";
    assert_non_null(mkdtemp(dir));
    char here[4096];
    assert_non_null(getcwd(here, sizeof here));
    assert_int_equal(chdir(dir), 0);
    const char *course = fr_builtin_find("course")->text;
    put("CAR.INI", course);
    put("carfile", course);
    put("jaguar", course); /* a stray file with a built-in's name */
    assert_int_equal(mkdir("adir", 0700), 0);

    assert_true(fr_vehicle_spec_is_file("CAR.INI"));      /* any case of .ini */
    assert_true(fr_vehicle_spec_is_file("Other.Ini"));    /* even before it exists */
    assert_true(fr_vehicle_spec_is_file("carfile"));      /* an existing file, no extension */
    assert_true(fr_vehicle_spec_is_file("./jaguar"));     /* a path names the file */
    assert_true(fr_vehicle_spec_is_file("cars/x"));
    assert_false(fr_vehicle_spec_is_file("jaguar"));      /* the built-in wins */
    assert_false(fr_vehicle_spec_is_file("nosuch"));
    assert_false(fr_vehicle_spec_is_file("adir"));        /* not a regular file */
    assert_false(fr_vehicle_spec_is_file(""));
    assert_false(fr_vehicle_spec_is_file(NULL));

    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_load_spec("CAR.INI", &err);
    assert_non_null(v);
    assert_string_equal(fr_vehicle_source(v), "CAR.INI");
    fr_vehicle_destroy(v);
    v = fr_vehicle_load_spec("jaguar", &err);
    assert_non_null(v);
    assert_string_equal(fr_vehicle_source(v), "builtin:jaguar");
    fr_vehicle_destroy(v);
    fr_error_clear(&err);
    assert_null(fr_vehicle_load_spec("nosuch", &err));
    assert_int_equal(err.status, FR_ERR_USAGE);
    assert_non_null(strstr(err.message, "-v nosuch: no such built-in vehicle or file"));

    unlink("CAR.INI");
    unlink("carfile");
    unlink("jaguar");
    rmdir("adir");
    assert_int_equal(chdir(here), 0);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(words_name_files_or_builtins),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
