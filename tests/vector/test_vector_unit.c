/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vector backend on small hand-made display lists: text stays text, lines stay paths,
 * SOURCE_DATE_EPOCH gives the PDF its dates and nothing else does, the output is the same
 * bytes every time, and a failed display list is an error, not a blank document. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/vector.h"
#include "flatride_config.h"

typedef struct fixture {
    fr_fontset *fonts;
    fr_vector_writer *w;
    fr_drawlist *dl;
} fixture;

static int setup(void **state)
{
    fr_error err = {0};
    fixture *f = calloc(1, sizeof *f);
    f->fonts = fr_fontset_load(FLATRIDE_STAGE_DATA_DIR "/fonts", &err);
    if (!f->fonts)
        fail_msg("%s", err.message);
    f->w = fr_vector_writer_create(f->fonts, &err);
    if (!f->w)
        fail_msg("%s", err.message);
    /* an 'F'-like asymmetric scene: a dashed polyline with a NaN break, a filled triangle,
     * upright and rotated text */
    f->dl = fr_drawlist_create(320, 200, (fr_rgba){255, 255, 255, 255}, &err);
    const float line[] = {10, 10, 100, 10, NAN, NAN, 10, 50, 60, 50, 60, 90};
    fr_stroke_style st = {.width_px = 2, .color = {200, 30, 30, 255}, .dash_px = {6, 3},
                          .n_dash = 2};
    fr_drawlist_stroke(f->dl, line, 6, &st);
    const float tri[] = {150, 150, 200, 100, 250, 150};
    fr_drawlist_fill(f->dl, tri, 3, (fr_rgba){30, 30, 200, 255});
    fr_text_style ts = {.size_px = 14, .color = {0, 0, 0, 255}, .anchor = FR_ANCHOR_LEFT};
    fr_drawlist_text(f->dl, "Gain zs/zr", 120, 40, &ts);
    ts.rotation_deg = 90;
    ts.font = FR_FONT_BOLD;
    fr_drawlist_text(f->dl, "Phase", 20, 180, &ts);
    assert_int_equal(fr_drawlist_status(f->dl, &err), FR_OK);
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fixture *f = *state;
    fr_drawlist_destroy(f->dl);
    fr_vector_writer_destroy(f->w);
    fr_fontset_destroy(f->fonts);
    free(f);
    return 0;
}

static void render(fixture *f, fr_vector_format fmt, const fr_vector_options *o, fr_strbuf *sb)
{
    fr_error err = {0};
    fr_strbuf_reset(sb);
    if (fr_vector_render(f->w, f->dl, fmt, o, sb, &err) != FR_OK)
        fail_msg("%s", err.message);
}

static void svg_has_paths_and_no_images(void **state)
{
    fixture *f = *state;
    fr_strbuf sb = {0};
    render(f, FR_VECTOR_SVG, NULL, &sb);
    const char *s = fr_strbuf_cstr(&sb);
    assert_non_null(strstr(s, "width=\"320px\" height=\"200px\""));
    assert_non_null(strstr(s, "stroke-dasharray:6,3;"));
    assert_non_null(strstr(s, "<g id=\"surface1\">")); /* renumbered: the same in any process */
    assert_non_null(strstr(s, "<symbol")); /* glyph outlines, placed with <use> */
    assert_null(strstr(s, "<image"));     /* nothing rasterised */
    fr_strbuf_free(&sb);
}

static size_t count(const char *hay, size_t n, const char *needle)
{
    size_t c = 0, m = strlen(needle);
    for (size_t i = 0; i + m <= n; i++)
        c += memcmp(hay + i, needle, m) == 0;
    return c;
}

static void pdf_dates_only_when_asked(void **state)
{
    fixture *f = *state;
    fr_strbuf sb = {0};
    render(f, FR_VECTOR_PDF, NULL, &sb);
    assert_int_equal(count(sb.data, sb.len, "/CreationDate"), 0);
    assert_int_equal(count(sb.data, sb.len, "/ModDate"), 0);
    /* 320 x 200 px is 240 x 150 pt */
    assert_true(count(sb.data, sb.len, "/MediaBox [ 0 0 240 150 ]") == 1);
    fr_vector_options o = {.title = "A title", .date_utc = "2021-02-03T04:05:06Z"};
    render(f, FR_VECTOR_PDF, &o, &sb);
    assert_int_equal(count(sb.data, sb.len, "/CreationDate (20210203040506Z)") +
                         count(sb.data, sb.len, "/CreationDate (D:20210203040506Z)"), 1);
    assert_int_equal(count(sb.data, sb.len, "/Title (A title)"), 1);
    fr_strbuf_free(&sb);
}

static void same_bytes_every_time(void **state)
{
    fixture *f = *state;
    for (int fmt = 0; fmt < 2; fmt++) {
        fr_strbuf a = {0}, b = {0};
        render(f, (fr_vector_format)fmt, NULL, &a);
        render(f, (fr_vector_format)fmt, NULL, &b);
        assert_int_equal(a.len, b.len);
        assert_memory_equal(a.data, b.data, a.len);
        fr_strbuf_free(&a);
        fr_strbuf_free(&b);
    }
}

static void source_date_epoch(void **state)
{
    (void)state;
    char buf[21];
    bool has = true;
    fr_error err = {0};
    unsetenv("SOURCE_DATE_EPOCH");
    assert_int_equal(fr_vector_source_date(buf, &has, &err), FR_OK);
    assert_false(has);
    setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
    assert_int_equal(fr_vector_source_date(buf, &has, &err), FR_OK);
    assert_true(has);
    assert_string_equal(buf, "2023-11-14T22:13:20Z"); /* date -u -d @1700000000 */
    setenv("SOURCE_DATE_EPOCH", "17e8", 1);
    assert_int_equal(fr_vector_source_date(buf, &has, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "SOURCE_DATE_EPOCH"));
    unsetenv("SOURCE_DATE_EPOCH");
}

static void failed_list_is_an_error(void **state)
{
    fixture *f = *state;
    fr_error err = {0};
    fr_drawlist *bad = fr_drawlist_create(10, 10, (fr_rgba){255, 255, 255, 255}, &err);
    fr_stroke_style st = {.width_px = -1};
    const float xy[] = {0, 0, 1, 1};
    fr_drawlist_stroke(bad, xy, 2, &st);
    fr_strbuf sb = {0};
    assert_int_not_equal(fr_vector_render(f->w, bad, FR_VECTOR_PDF, NULL, &sb, &err), FR_OK);
    fr_strbuf_free(&sb);
    fr_drawlist_destroy(bad);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(svg_has_paths_and_no_images),
        cmocka_unit_test(pdf_dates_only_when_asked),
        cmocka_unit_test(same_bytes_every_time),
        cmocka_unit_test(source_date_epoch),
        cmocka_unit_test(failed_list_is_an_error),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
