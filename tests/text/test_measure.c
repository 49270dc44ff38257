/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Measuring and shaping: widths, kerning, the characters ride charts need, bad UTF-8. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/text.h"
#include "flatride_config.h"

static fr_fontset *fs;

static int setup(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fs = fr_fontset_load(FLATRIDE_STAGE_DATA_DIR "/fonts", &e);
    if (!fs)
        fprintf(stderr, "%s\n", e.message);
    return fs ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    fr_fontset_destroy(fs);
    return 0;
}

static float width(fr_font_style font, float size, const char *s)
{
    fr_text_metrics m;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_text_measure(fs, font, size, s, &m, &e), FR_OK);
    return m.width_px;
}

static void widths_grow_with_length(void **state)
{
    (void)state;
    float prev = 0;
    const char *s = "Frequency (Hz) of the sprung mass";
    char buf[64];
    for (size_t n = 1; n <= strlen(s); n++) {
        memcpy(buf, s, n);
        buf[n] = '\0';
        float w = width(FR_FONT_REGULAR, 16, buf);
        if (buf[n - 1] != ' ')
            assert_true(w > prev);
        else
            assert_true(w >= prev);
        assert_true(w == floorf(w)); /* integer pixel advances */
        prev = w;
    }
    /* Bigger and bolder is wider. */
    assert_true(width(FR_FONT_REGULAR, 32, "Gain") > 1.8f * width(FR_FONT_REGULAR, 16, "Gain"));
    assert_true(width(FR_FONT_BOLD, 16, "Gain") > width(FR_FONT_REGULAR, 16, "Gain"));
    assert_true(width(FR_FONT_REGULAR, 16, "") == 0);
}

static void kerning_applied(void **state)
{
    (void)state;
    float av = width(FR_FONT_REGULAR, 40, "AV");
    float a = width(FR_FONT_REGULAR, 40, "A"), v = width(FR_FONT_REGULAR, 40, "V");
    assert_true(av < a + v);
    /* The shaped positions agree with the measured width. */
    fr_glyph_pos g[2];
    size_t n;
    fr_text_metrics m;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_text_shape(fs, FR_FONT_REGULAR, 40, "AV", g, &n, &m, &e), FR_OK);
    assert_int_equal(n, 2);
    assert_int_equal(g[0].x_px, 0);
    assert_true(g[1].x_px < a);
    assert_true(m.width_px == av);
}

static void ride_characters_present(void **state)
{
    (void)state;
    /* degree, zeta, theta, mu, superscript two, plus ASCII and a minus sign */
    const char *s = "20 \xC2\xB0" "C \xCE\xB6 \xCE\xB8 \xCE\xBC m/s\xC2\xB2 \xE2\x88\x92" "1";
    fr_glyph_pos g[64];
    size_t n;
    fr_error e;
    fr_error_clear(&e);
    for (int font = 0; font < FR_FONT_STYLE_COUNT; font++) {
        assert_int_equal(fr_text_shape(fs, (fr_font_style)font, 14, s, g, &n, NULL, &e), FR_OK);
        assert_int_equal(n, 19);
        for (size_t i = 0; i < n; i++)
            assert_int_not_equal(g[i].glyph_index, 0);
    }
    assert_int_equal(g[3].codepoint, 0xB0);
    assert_int_equal(g[6].codepoint, 0x3B6);
    assert_int_equal(g[8].codepoint, 0x3B8);
    assert_int_equal(g[10].codepoint, 0x3BC);
    assert_int_equal(g[15].codepoint, 0xB2);
    /* A character DejaVu lacks maps to .notdef (0) rather than failing. */
    assert_int_equal(fr_text_shape(fs, FR_FONT_REGULAR, 14, "\xE4\xB8\x80", g, &n, NULL, &e),
                     FR_OK);
    assert_int_equal(n, 1);
    assert_int_equal(g[0].glyph_index, 0);
}

static void invalid_utf8_is_error(void **state)
{
    (void)state;
    const char *bad[] = {
        "abc\xC3",         /* truncated */
        "\x80",            /* stray continuation */
        "\xC0\xAF",        /* overlong '/' */
        "\xE0\x80\xAF",    /* overlong */
        "\xED\xA0\x80",    /* surrogate */
        "\xF4\x90\x80\x80", /* > U+10FFFF */
        "\xFF",
        "x\xCE(",          /* bad continuation */
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        fr_text_metrics m;
        fr_error e;
        fr_error_clear(&e);
        assert_int_equal(fr_text_measure(fs, FR_FONT_REGULAR, 12, bad[i], &m, &e), FR_ERR_INPUT);
        assert_non_null(strstr(e.message, "invalid UTF-8"));
    }
    uint32_t cp;
    assert_int_equal(fr_utf8_decode("\xF0\x9F\x98\x80", 4, &cp), 4);
    assert_int_equal(cp, 0x1F600);
    assert_int_equal(fr_utf8_decode("\xEF\xBF\xBF", 3, &cp), 3);
    assert_int_equal(cp, 0xFFFF);
}

static void metrics_sane(void **state)
{
    (void)state;
    fr_text_metrics m;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_text_measure(fs, FR_FONT_REGULAR, 20, "gyp", &m, &e), FR_OK);
    assert_true(m.ascent_px > 14 && m.ascent_px < 22);
    assert_true(m.descent_px > 3 && m.descent_px < 8);
    assert_true(m.ink_bottom_px > 2);
    assert_int_equal(fr_text_measure(fs, FR_FONT_REGULAR, 20, "ace", &m, &e), FR_OK);
    assert_true(m.ink_bottom_px <= 1);
    assert_true(m.ink_top_px > 8 && m.ink_top_px < 14);
    assert_int_equal(fr_text_measure(fs, FR_FONT_REGULAR, -1, "a", &m, &e), FR_ERR_INPUT);
    /* Glyph bitmaps exist for ink and are empty for a space. */
    fr_glyph_pos g[2];
    size_t n;
    assert_int_equal(fr_text_shape(fs, FR_FONT_REGULAR, 20, "H ", g, &n, NULL, &e), FR_OK);
    fr_glyph_bitmap b;
    assert_int_equal(fr_text_glyph_bitmap(fs, FR_FONT_REGULAR, 20, g[0].glyph_index, &b, &e),
                     FR_OK);
    assert_true(b.width_px > 8 && b.height_px > 10 && b.top_px == b.height_px);
    assert_int_equal(fr_text_glyph_bitmap(fs, FR_FONT_REGULAR, 20, g[1].glyph_index, &b, &e),
                     FR_OK);
    assert_int_equal(b.width_px * b.height_px, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(widths_grow_with_length),
        cmocka_unit_test(kerning_applied),
        cmocka_unit_test(ride_characters_present),
        cmocka_unit_test(invalid_utf8_is_error),
        cmocka_unit_test(metrics_sane),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
