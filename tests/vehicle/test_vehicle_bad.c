/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every bad vehicle file under tests/bad/vehicle/ fails with one "file:line: problem" line
 * that names the file and line listed in expected.txt and contains the expected text; and
 * every file of the directory is listed. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/vehicle.h"
#include "flatride_config.h"

static const char *source_dir(void)
{
    const char *d = getenv("FLATRIDE_SOURCE_DIR");
    return d && d[0] ? d : FLATRIDE_SOURCE_DIR;
}

enum { MAX_CASES = 128 };

typedef struct bad_case {
    char file[128];
    int line;
    char expect[512];
} bad_case;

static size_t read_expectations(bad_case *cases)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/bad/vehicle/expected.txt", source_dir());
    FILE *f = fopen(path, "r");
    if (!f)
        fail_msg("cannot open %s", path);
    char line[1024];
    size_t n = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || line[0] == '\n')
            continue;
        line[strcspn(line, "\n")] = '\0';
        char *t1 = strchr(line, '\t');
        char *t2 = t1 ? strchr(t1 + 1, '\t') : NULL;
        if (!t1 || !t2 || n == MAX_CASES)
            fail_msg("bad line in expected.txt: %s", line);
        *t1 = *t2 = '\0';
        snprintf(cases[n].file, sizeof cases[n].file, "%.100s", line);
        cases[n].line = atoi(t1 + 1);
        snprintf(cases[n].expect, sizeof cases[n].expect, "%.500s", t2 + 1);
        n++;
    }
    fclose(f);
    return n;
}

static void test_each_bad_file(void **state)
{
    (void)state;
    static bad_case cases[MAX_CASES];
    size_t n = read_expectations(cases);
    assert_true(n >= 40);
    int failures = 0;
    for (size_t i = 0; i < n; i++) {
        /* the relative path the user would type, so that messages can be compared whole */
        char rel[256], abs_path[1400], prefix[1500];
        snprintf(rel, sizeof rel, "tests/bad/vehicle/%.120s", cases[i].file);
        snprintf(abs_path, sizeof abs_path, "%.1000s/%s", source_dir(), rel);
        fr_error err;
        fr_error_clear(&err);
        fr_vehicle *v = fr_vehicle_load_file(abs_path, &err);
        if (v) {
            print_error("%s loaded but should fail with '%s'\n", cases[i].file, cases[i].expect);
            fr_vehicle_destroy(v);
            failures++;
            continue;
        }
        if (err.status != FR_ERR_INPUT) {
            print_error("%s: status %s: %s\n", cases[i].file, fr_status_name(err.status),
                        err.message);
            failures++;
        }
        if (cases[i].line > 0)
            snprintf(prefix, sizeof prefix, "%.1400s:%d: ", abs_path, cases[i].line);
        else
            snprintf(prefix, sizeof prefix, "%.1400s: ", abs_path);
        if (strncmp(err.message, prefix, strlen(prefix)) != 0) {
            print_error("%s: message '%s' does not start with '%s'\n", cases[i].file,
                        err.message, prefix);
            failures++;
        }
        if (!strstr(err.message, cases[i].expect)) {
            print_error("%s: message '%s' lacks '%s'\n", cases[i].file, err.message,
                        cases[i].expect);
            failures++;
        }
        if (strchr(err.message, '\n')) {
            print_error("%s: message has more than one line\n", cases[i].file);
            failures++;
        }
    }
    assert_int_equal(failures, 0);
}

static void test_every_file_listed(void **state)
{
    (void)state;
    static bad_case cases[MAX_CASES];
    size_t n = read_expectations(cases);
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/bad/vehicle", source_dir());
    DIR *d = opendir(path);
    assert_non_null(d);
    struct dirent *e;
    size_t files = 0;
    while ((e = readdir(d))) {
        size_t len = strlen(e->d_name);
        if (len < 4 || strcmp(e->d_name + len - 4, ".ini") != 0)
            continue;
        files++;
        bool found = false;
        for (size_t i = 0; i < n; i++)
            found = found || strcmp(cases[i].file, e->d_name) == 0;
        if (!found)
            fail_msg("%s has no line in expected.txt", e->d_name);
    }
    closedir(d);
    assert_int_equal(files, n);
}

/* The same problems reach a caller of fr_vehicle_parse with its own source name. */
static void test_source_name_in_messages(void **state)
{
    (void)state;
    const char *text = "[vehicle]\nname = x\n[front]\nride_rate = 12 kg\n";
    fr_error err;
    fr_error_clear(&err);
    assert_null(fr_vehicle_parse(text, strlen(text), "my.ini", &err));
    assert_string_equal(err.message,
                        "my.ini:4: ride_rate needs a stiffness (e.g. lb/in, N/m), got kg (mass)");
    fr_error_clear(&err);
    assert_null(fr_vehicle_load_file("/nonexistent/car.ini", &err));
    assert_int_not_equal(err.status, FR_OK);
    assert_non_null(strstr(err.message, "/nonexistent/car.ini"));
    fr_error_clear(&err);
    assert_null(fr_vehicle_load_builtin("batmobile", &err));
    assert_int_equal(err.status, FR_ERR_NOT_FOUND);
    assert_non_null(strstr(err.message, "jaguar"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_bad_file),
        cmocka_unit_test(test_every_file_listed),
        cmocka_unit_test(test_source_name_in_messages),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
