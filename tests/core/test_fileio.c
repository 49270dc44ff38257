/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "flatride/fileio.h"

static char dir[256];

static int count_entries(const char *path)
{
    DIR *d = opendir(path);
    int n = 0;
    for (struct dirent *e; (e = readdir(d));)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n++;
    closedir(d);
    return n;
}

static void atomic_write_replaces(void **state)
{
    (void)state;
    char path[300];
    snprintf(path, sizeof path, "%s/a.txt", dir);
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_file_write_atomic(path, "old", 3, &e), FR_OK);
    fr_atomic *a = fr_atomic_open(path, &e);
    assert_non_null(a);
    fputs("new content", fr_atomic_stream(a));
    /* Before commit the old file is intact. */
    char *data;
    size_t len;
    assert_int_equal(fr_file_read(path, 1 << 20, &data, &len, &e), FR_OK);
    assert_string_equal(data, "old");
    free(data);
    fr_atomic_abort(a);
    assert_int_equal(count_entries(dir), 1); /* temporary removed */
    assert_int_equal(fr_file_write_atomic(path, "new", 3, &e), FR_OK);
    assert_int_equal(fr_file_read(path, 1 << 20, &data, &len, &e), FR_OK);
    assert_string_equal(data, "new");
    free(data);
}

static void missing_directory_is_clear_error(void **state)
{
    (void)state;
    char path[300];
    snprintf(path, sizeof path, "%s/no/such/dir/x.png", dir);
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_file_write_atomic(path, "x", 1, &e), FR_ERR_IO);
    assert_non_null(strstr(e.message, "no/such/dir/x.png"));
}

/* Writing to /dev/null must not rename a regular file over the device node (as root it
 * could). */
static void special_files_are_written_in_place(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_file_write_atomic("/dev/null", "abc", 3, &e), FR_OK);
    struct stat st;
    assert_int_equal(stat("/dev/null", &st), 0);
    assert_true(S_ISCHR(st.st_mode));
    assert_int_equal(fr_file_write_atomic(dir, "abc", 3, &e), FR_ERR_IO); /* a directory */
    assert_non_null(strstr(e.message, "is a directory"));
}

static void read_limit(void **state)
{
    (void)state;
    char path[300];
    snprintf(path, sizeof path, "%s/big.txt", dir);
    fr_error e;
    fr_error_clear(&e);
    char buf[10000];
    memset(buf, 'x', sizeof buf);
    assert_int_equal(fr_file_write_atomic(path, buf, sizeof buf, &e), FR_OK);
    char *data = NULL;
    assert_int_equal(fr_file_read(path, 100, &data, NULL, &e), FR_ERR_LIMIT);
    assert_null(data);
    unlink(path);
}

static void mkdir_parents(void **state)
{
    (void)state;
    char path[300];
    snprintf(path, sizeof path, "%s/p/q/r", dir);
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_mkdir_p(path, &e), FR_OK);
    assert_int_equal(fr_mkdir_p(path, &e), FR_OK);
}

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/flatride-test-fileio-XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(atomic_write_replaces),
        cmocka_unit_test(missing_directory_is_clear_error),
        cmocka_unit_test(special_files_are_written_in_place),
        cmocka_unit_test(read_limit),
        cmocka_unit_test(mkdir_parents),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
