/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The on-disk program cache (src/render/program_cache.c): a first renderer stores its
 * programs, a second one loads them and draws the same pixels, damaged or foreign files fall
 * back to compiling (and are replaced), and "off" or an unwritable directory changes
 * nothing but speed. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "flatride/fileio.h"
#include "flatride/image.h"
#include "flatride/render.h"
#include "flatride_config.h"
#include "scenes.h"

static char dir[256];
static char programs[300];

/* One renderer's whole life: create, draw the mixed scene, destroy. */
static fr_image *render_once(void)
{
    fr_error e;
    fr_error_clear(&e);
    fr_renderer_options o = {.fonts_dir = FLATRIDE_STAGE_DATA_DIR "/fonts"};
    fr_renderer *r = fr_renderer_create(&o, &e);
    if (!r)
        fail_msg("renderer: %s", e.message);
    fr_image *img = fr_image_create(1, 1, &e);
    assert_non_null(img);
    fr_drawlist *dl = scene_mixed(fr_renderer_fontset(r));
    if (fr_renderer_draw(r, dl, img, &e) != FR_OK)
        fail_msg("draw: %s", e.message);
    fr_drawlist_destroy(dl);
    fr_renderer_destroy(r);
    return img;
}

static void assert_same_pixels(const fr_image *a, const fr_image *b)
{
    assert_int_equal(a->width_px, b->width_px);
    assert_int_equal(a->height_px, b->height_px);
    for (int y = 0; y < a->height_px; y++)
        assert_memory_equal(fr_image_at(a, 0, y), fr_image_at(b, 0, y), 3 * (size_t)a->width_px);
}

/* Calls f(path) for every cached program file; returns their number. */
static int each_program(void (*f)(const char *path))
{
    DIR *d = opendir(programs);
    if (!d)
        return 0;
    int n = 0;
    struct dirent *de;
    while ((de = readdir(d))) {
        size_t len = strlen(de->d_name);
        if (len < 5 || strcmp(de->d_name + len - 4, ".bin"))
            continue;
        char path[600];
        snprintf(path, sizeof path, "%s/%s", programs, de->d_name);
        if (f)
            f(path);
        n++;
    }
    closedir(d);
    return n;
}

static void damage(const char *path)
{
    /* right header, wrong body: the driver must reject it */
    char *data = NULL;
    size_t len = 0;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_file_read(path, 1 << 24, &data, &len, &e), FR_OK);
    assert_true(len > 32);
    memset(data + 16, 0x5a, len - 16);
    assert_int_equal(fr_file_write_atomic(path, data, len, &e), FR_OK);
    free(data);
}

static void assert_valid(const char *path)
{
    char *data = NULL;
    size_t len = 0;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_file_read(path, 1 << 24, &data, &len, &e), FR_OK);
    assert_true(len > 16);
    assert_memory_equal(data, "FRPROG1", 8);
    /* the body is the driver's again, not our 0x5a filler */
    size_t filler = 0;
    for (size_t i = 16; i < len; i++)
        filler += (unsigned char)data[i] == 0x5a;
    assert_true(filler < (len - 16) / 2);
    free(data);
}

static void truncate_file(const char *path)
{
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_file_write_atomic(path, "FRPROG1", 8, &e), FR_OK);
}

static void stores_then_loads_the_same_pixels(void **state)
{
    (void)state;
    setenv("FLATRIDE_CACHE_DIR", "off", 1);
    fr_image *plain = render_once();
    assert_int_equal(each_program(NULL), 0);

    setenv("FLATRIDE_CACHE_DIR", dir, 1);
    fr_image *first = render_once();  /* compiles and stores */
    int n = each_program(NULL);
    if (n == 0) {
        fr_image_destroy(plain);
        fr_image_destroy(first);
        skip(); /* a driver without program binary formats (Mesa's shader cache disabled) */
    }
    assert_int_equal(n, 4); /* stroke, shape, fringe and solid programs */
    fr_image *second = render_once(); /* loads */
    assert_same_pixels(plain, first);
    assert_same_pixels(plain, second);

    each_program(damage);
    fr_image *third = render_once();  /* rejects, compiles, replaces */
    assert_same_pixels(plain, third);
    each_program(assert_valid);

    each_program(truncate_file);
    fr_image *fourth = render_once();
    assert_same_pixels(plain, fourth);
    each_program(assert_valid);

    setenv("FLATRIDE_CACHE_DIR", "/proc/no-such-dir", 1); /* cannot be created */
    fr_image *fifth = render_once();
    assert_same_pixels(plain, fifth);

    fr_image_destroy(plain);
    fr_image_destroy(first);
    fr_image_destroy(second);
    fr_image_destroy(third);
    fr_image_destroy(fourth);
    fr_image_destroy(fifth);
}

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s/flatride-progcache-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(dir))
        return -1;
    snprintf(programs, sizeof programs, "%s/programs", dir);
    return 0;
}

static void remove_file(const char *path) { unlink(path); }

static int teardown(void **state)
{
    (void)state;
    each_program(remove_file);
    rmdir(programs);
    rmdir(dir);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(stores_then_loads_the_same_pixels),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
