/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Images and PNG files: size limits, round trip, deterministic bytes, clear errors. */
#include <setjmp.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "flatride/fileio.h"
#include "flatride/image.h"
#include "png.h"
#include "png_internal.h"

static bool exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

static fr_image *pattern(int w, int h)
{
    fr_image *img = fr_image_create(w, h, NULL);
    assert_non_null(img);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *p = fr_image_at(img, x, y);
            p[0] = (uint8_t)(x * 7 + y);
            p[1] = (uint8_t)(y * 3);
            p[2] = (uint8_t)((x ^ y) * 11);
        }
    return img;
}

static void sizes_checked(void **state)
{
    (void)state;
    fr_error e;
    const int bad[][2] = {{0, 10}, {10, 0}, {-1, 10}, {16385, 10}, {10, 16385}, {1 << 30, 1 << 30}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        fr_error_clear(&e);
        assert_null(fr_image_create(bad[i][0], bad[i][1], &e));
        assert_int_equal(e.status, FR_ERR_LIMIT);
        assert_int_equal(fr_image_bytes(bad[i][0], bad[i][1], 3), 0);
    }
    assert_int_equal(fr_image_bytes(16384, 16384, 4), (size_t)16384 * 16384 * 4);
    assert_int_equal(fr_image_bytes(3, 2, 3), 18);
    fr_image *img = fr_image_create(4, 3, &e);
    assert_non_null(img);
    assert_int_equal(img->stride_bytes, 12);
    fr_error_clear(&e);
    assert_int_equal(fr_image_resize(img, 16385, 2, &e), FR_ERR_LIMIT);
    assert_int_equal(img->width_px, 4); /* unchanged */
    assert_int_equal(fr_image_resize(img, 2, 2, &e), FR_OK);
    assert_int_equal(img->stride_bytes, 6);
    fr_image_destroy(img);
    fr_image_destroy(NULL);
}

/* A clone has the source's size and every pixel, in its own buffer: a source grown and shrunk
 * (capacity larger than its pixels) copies only its own rows. */
static void clone_copies_pixels(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_image *src = pattern(37, 23);
    assert_int_equal(fr_image_resize(src, 40, 30, &e), FR_OK);
    assert_int_equal(fr_image_resize(src, 11, 7, &e), FR_OK);
    for (int y = 0; y < 7; y++)
        for (int x = 0; x < 11; x++) {
            uint8_t *p = fr_image_at(src, x, y);
            p[0] = (uint8_t)(x * 20), p[1] = (uint8_t)(y * 30), p[2] = (uint8_t)(x + 11 * y);
        }
    fr_image *copy = fr_image_clone(src, &e);
    assert_non_null(copy);
    assert_int_equal(copy->width_px, 11);
    assert_int_equal(copy->height_px, 7);
    assert_ptr_not_equal(copy->pixels, src->pixels);
    for (int y = 0; y < 7; y++)
        assert_memory_equal(fr_image_at(copy, 0, y), fr_image_at(src, 0, y), 33);
    fr_image_at(src, 3, 4)[1] = 255;
    assert_int_equal(fr_image_at(copy, 3, 4)[1], 120);
    fr_image_destroy(copy);
    fr_image_destroy(src);
}

static void round_trip_and_deterministic(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_image *img = pattern(37, 23);
    assert_int_equal(fr_png_write("rt.png", img, &e), FR_OK);
    fr_image *back = NULL;
    assert_int_equal(fr_png_read("rt.png", &back, &e), FR_OK);
    assert_int_equal(back->width_px, 37);
    assert_int_equal(back->height_px, 23);
    assert_memory_equal(back->pixels, img->pixels, 37 * 23 * 3);
    /* Same pixels, same bytes; the file holds only IHDR, IDAT and IEND chunks. */
    uint8_t *a, *b;
    size_t na, nb;
    assert_int_equal(fr_png_encode(img, &a, &na, &e), FR_OK);
    assert_int_equal(fr_png_encode(img, &b, &nb, &e), FR_OK);
    assert_int_equal(na, nb);
    assert_memory_equal(a, b, na);
    char *file;
    size_t nf;
    assert_int_equal(fr_file_read("rt.png", 1 << 20, &file, &nf, &e), FR_OK);
    assert_int_equal(nf, na);
    assert_memory_equal(file, a, na);
    for (size_t at = 8; at + 8 <= na;) {
        uint32_t len = (uint32_t)a[at] << 24 | (uint32_t)a[at + 1] << 16 |
                       (uint32_t)a[at + 2] << 8 | a[at + 3];
        char type[5] = {(char)a[at + 4], (char)a[at + 5], (char)a[at + 6], (char)a[at + 7], 0};
        assert_true(!strcmp(type, "IHDR") || !strcmp(type, "IDAT") || !strcmp(type, "IEND"));
        if (!strcmp(type, "IHDR"))
            assert_int_equal(a[at + 8 + 9], 2); /* colour type 2: RGB */
        at += 12 + len;
    }
    free(a);
    free(b);
    free(file);
    fr_image_destroy(back);
    fr_image_destroy(img);
    unlink("rt.png");
}

static void bad_files_are_clear_errors(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_file_write_atomic("not.png", "GIF89a not a png at all", 23, &e), FR_OK);
    fr_image *img = NULL;
    assert_int_equal(fr_png_read("not.png", &img, &e), FR_ERR_INPUT);
    assert_null(img);
    assert_string_equal(e.message, "not.png: not a PNG file");
    unlink("not.png");
    fr_error_clear(&e);
    assert_int_not_equal(fr_png_read("missing.png", &img, &e), FR_OK);
    /* A truncated PNG fails to decode. */
    fr_image *p = pattern(20, 20);
    uint8_t *data;
    size_t n;
    assert_int_equal(fr_png_encode(p, &data, &n, &e), FR_OK);
    fr_error_clear(&e);
    assert_int_equal(fr_png_decode(data, n / 2, "half.png", &img, &e), FR_ERR_INPUT);
    assert_non_null(strstr(e.message, "half.png: bad PNG"));
    free(data);
    /* Writing into a missing directory fails and leaves nothing behind. */
    fr_error_clear(&e);
    assert_int_not_equal(fr_png_write("no-such-dir/x.png", p, &e), FR_OK);
    assert_false(exists("no-such-dir/x.png"));
    /* An image without pixels is refused and no file appears. */
    fr_image empty = {.width_px = 0, .height_px = 0};
    fr_error_clear(&e);
    assert_int_not_equal(fr_png_write("empty.png", &empty, &e), FR_OK);
    assert_false(exists("empty.png"));
    fr_image_destroy(p);
}

/* The image pool hands back what it was given (no copy, no new allocation) and frees what
 * it cannot keep; a new image when empty. */
static void image_pool_recycles(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_image_pool *p = fr_image_pool_create(&e);
    assert_non_null(p);
    fr_image *a = fr_image_pool_take(p, &e);
    assert_non_null(a);
    assert_int_equal(a->width_px, 1);
    assert_int_equal(fr_image_resize(a, 640, 480, &e), FR_OK);
    uint8_t *pixels = a->pixels;
    fr_image_pool_give(p, a);
    fr_image *b = fr_image_pool_take(p, &e);
    assert_ptr_equal(b, a);
    assert_ptr_equal(b->pixels, pixels);
    assert_int_equal(b->width_px, 640);
    fr_image *c = fr_image_pool_take(p, &e); /* empty again: a new one */
    assert_non_null(c);
    assert_ptr_not_equal(c, b);
    fr_image_pool_give(p, b);
    fr_image_pool_give(p, c);
    fr_image_pool_give(p, NULL);
    for (int i = 0; i < 20; i++) /* more than it keeps: the rest are freed (sanitizers) */
        fr_image_pool_give(p, fr_image_create(2, 2, &e));
    fr_image_pool_destroy(p);
    fr_image_pool_destroy(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sizes_checked),
        cmocka_unit_test(clone_copies_pixels),
        cmocka_unit_test(round_trip_and_deterministic),
        cmocka_unit_test(bad_files_are_clear_errors),
        cmocka_unit_test(image_pool_recycles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
