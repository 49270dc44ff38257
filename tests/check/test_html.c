/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The check page: escaped text, relative links, mismatches first with their numbers. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <string.h>

#include "check/check_private.h"

static void hostile_text_is_escaped(void **state)
{
    (void)state;
    fr_check_result r[2];
    memset(r, 0, sizeof r);
    snprintf(r[0].figure, sizeof r[0].figure, "<script>alert('x')</script>");
    snprintf(r[0].vehicle, sizeof r[0].vehicle, "a&b\"c");
    r[0].verdict = FR_VERDICT_MISMATCH;
    snprintf(r[0].message, sizeof r[0].message, "pixels changed <b>");
    r[0].has_comparison = true;
    r[0].cmp.same_size = true; /* the numbers below were measured */
    r[0].cmp.rms = 3.25;
    r[0].cmp.ssim = 0.95;
    r[0].cmp.min_window_ssim = 0.125;
    r[0].limits = fr_check_thresholds_default();
    snprintf(r[0].new_png, sizeof r[0].new_png, "x--y.png");
    snprintf(r[0].diff_png, sizeof r[0].diff_png, "x--y.diff.png");
    snprintf(r[1].figure, sizeof r[1].figure, "gain");
    snprintf(r[1].vehicle, sizeof r[1].vehicle, "course");
    r[1].verdict = FR_VERDICT_MATCH;
    fr_check_page page = {.manifest_path = "tests/golden/<figures>.json",
                          .manifest_fingerprint = "old <renderer>",
                          .renderer_fingerprint = "new & shiny",
                          .baseline_dir = NULL,
                          .results = r,
                          .n_results = 2,
                          .n_mismatch = 1};
    fr_strbuf sb = {0};
    assert_int_equal(fr_check_page_html(&page, &sb), FR_OK);
    const char *html = fr_strbuf_cstr(&sb);
    assert_null(strstr(html, "<script>"));
    assert_null(strstr(html, "<b>"));
    assert_null(strstr(html, "<figures>"));
    assert_non_null(strstr(html, "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"));
    assert_non_null(strstr(html, "a&amp;b&quot;c"));
    assert_non_null(strstr(html, "new &amp; shiny"));
    assert_non_null(strstr(html, "old &lt;renderer&gt;"));
    /* Relative links only, no server, no script. */
    assert_non_null(strstr(html, "src=\"x--y.diff.png\""));
    assert_null(strstr(html, "http"));
    assert_null(strstr(html, "file:"));
    /* The numbers and the verdicts. */
    assert_non_null(strstr(html, "3.25"));
    assert_non_null(strstr(html, "0.125"));
    assert_non_null(strstr(html, "1 of 2 figures do not match"));
    assert_non_null(strstr(html, "not compared (no baseline directory given)"));
    /* Mismatch block before the full table. */
    assert_true(strstr(html, "Changes") < strstr(html, "All figures"));
    fr_strbuf_free(&sb);
    /* images of two sizes were not measured: the page gives the sizes, not zeros */
    memset(&r[0].cmp, 0, sizeof r[0].cmp);
    r[0].cmp.baseline_width_px = 320, r[0].cmp.baseline_height_px = 200;
    r[0].cmp.new_width_px = 400, r[0].cmp.new_height_px = 300;
    assert_int_equal(fr_check_page_html(&page, &sb), FR_OK);
    html = fr_strbuf_cstr(&sb);
    assert_non_null(strstr(html, "the baseline image is 320x200, the new image 400x300"));
    assert_null(strstr(html, "RMS difference"));
    fr_strbuf_free(&sb);
}

static void clean_run_says_all_match(void **state)
{
    (void)state;
    fr_check_result r;
    memset(&r, 0, sizeof r);
    snprintf(r.figure, sizeof r.figure, "gain");
    snprintf(r.vehicle, sizeof r.vehicle, "course");
    r.verdict = FR_VERDICT_MATCH;
    fr_check_page page = {.manifest_path = "m.json", .manifest_fingerprint = "fp",
                          .renderer_fingerprint = "fp", .results = &r, .n_results = 1};
    fr_strbuf sb = {0};
    assert_int_equal(fr_check_page_html(&page, &sb), FR_OK);
    assert_non_null(strstr(fr_strbuf_cstr(&sb), "All 1 figures match."));
    assert_null(strstr(fr_strbuf_cstr(&sb), "Changes"));
    assert_null(strstr(fr_strbuf_cstr(&sb), "differs"));
    fr_strbuf_free(&sb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hostile_text_is_escaped),
        cmocka_unit_test(clean_run_says_all_match),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
