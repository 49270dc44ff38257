/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the run reports about itself: the summary counts what was compared, the renderer
 * change is named by its component, JUnit XML escapes and counts. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <string.h>

#include "check/check_private.h"

#define FP_22                                                                                    \
    "OSMesa llvmpipe (LLVM 15.0.6); OpenGL 4.5 (Core Profile) Mesa 22.3.6; x86_64; FreeType "    \
    "2.12.1 (TrueType interpreter 40, no stem darkening, Adobe CFF engine); fonts "              \
    "DejaVuSans.ttf:abdc775b21b1bc470d50c97e790d276f2054b7504e56e5bd3e64f48d68582322; probe "    \
    "437a5e337d6033e1"

static void one_component_named(void **state)
{
    (void)state;
    char out[1024];
    const char *fp23 =
        "OSMesa llvmpipe (LLVM 15.0.6); OpenGL 4.5 (Core Profile) Mesa 23.2.1; x86_64; FreeType "
        "2.12.1 (TrueType interpreter 40, no stem darkening, Adobe CFF engine); fonts "
        "DejaVuSans.ttf:abdc775b21b1bc470d50c97e790d276f2054b7504e56e5bd3e64f48d68582322; probe "
        "437a5e337d6033e1";
    fr_check_fingerprint_diff(FP_22, fp23, out, sizeof out);
    assert_string_equal(out, "Mesa 22.3.6 vs 23.2.1");
}

static void several_components_named(void **state)
{
    (void)state;
    char out[1024];
    const char *other =
        "OSMesa llvmpipe (LLVM 16.0.6); OpenGL 4.5 (Core Profile) Mesa 22.3.6; aarch64; FreeType "
        "2.12.1 (TrueType interpreter 40, no stem darkening, Adobe CFF engine); fonts "
        "DejaVuSans.ttf:abdc775b21b1bc470d50c97e790d276f2054b7504e56e5bd3e64f48d68582322; probe "
        "0123456789abcdef";
    fr_check_fingerprint_diff(FP_22, other, out, sizeof out);
    assert_string_equal(out, "LLVM 15.0.6 vs 16.0.6; x86_64 vs aarch64; probe 437a5e337d6033e1 vs "
                             "0123456789abcdef");
    fr_check_fingerprint_diff("", FP_22, out, sizeof out);
    assert_string_equal(out, "the manifest records no renderer");
}

static fr_check_result result(fr_check_verdict v, bool compared)
{
    fr_check_result r;
    memset(&r, 0, sizeof r);
    snprintf(r.figure, sizeof r.figure, "gain");
    snprintf(r.vehicle, sizeof r.vehicle, "mycar");
    r.verdict = v;
    r.pixels_compared = compared;
    return r;
}

/* Three lines whose input changed and one removed line: nothing matched, and the summary must
 * not claim "pixels compared" for figures never compared. */
static void summary_counts_what_it_compared(void **state)
{
    (void)state;
    fr_check_result r[4] = {result(FR_VERDICT_INPUT_CHANGED, false),
                            result(FR_VERDICT_INPUT_CHANGED, false),
                            result(FR_VERDICT_INPUT_CHANGED, false),
                            result(FR_VERDICT_MISMATCH, false)};
    r[3].unrecorded = true;
    fr_check_counts c;
    fr_check_count_results(r, 4, &c);
    char text[512];
    fr_check_summary_text(&c, text, sizeof text);
    assert_string_equal(text, "0 of 4 figures match (pixels compared for 0 of 4), 3 input "
                              "changed, 1 not recorded or not listed");
    fr_check_result ok[2] = {result(FR_VERDICT_MATCH, true), result(FR_VERDICT_MATCH, true)};
    fr_check_count_results(ok, 2, &c);
    fr_check_summary_text(&c, text, sizeof text);
    assert_string_equal(text, "2 of 2 figures match (pixels compared)");
}

static void junit_counts_and_escapes(void **state)
{
    (void)state;
    fr_check_result r[3] = {result(FR_VERDICT_MATCH, true), result(FR_VERDICT_MISMATCH, true),
                            result(FR_VERDICT_UNCHECKED, false)};
    snprintf(r[1].message, sizeof r[1].message, "data changed <&> \"x\"");
    snprintf(r[1].where, sizeof r[1].where, "checks.txt:7");
    snprintf(r[1].invocation, sizeof r[1].invocation, "figure gain -v a&b.ini");
    snprintf(r[1].new_png, sizeof r[1].new_png, "gain--mycar.png");
    fr_check_counts c;
    fr_check_count_results(r, 3, &c);
    fr_check_report rep = {.manifest_path = "checks.json", .out_dir = "out/check",
                           .renderer_fingerprint = "fp", .strict = false, .results = r,
                           .n_results = 3, .counts = &c};
    fr_strbuf sb = {0};
    assert_int_equal(fr_check_junit_format(&rep, &sb), FR_OK);
    const char *x = fr_strbuf_cstr(&sb);
    assert_non_null(strstr(x, "tests=\"3\" failures=\"1\" errors=\"0\" skipped=\"1\""));
    assert_non_null(strstr(x, "name=\"figure gain -v a&amp;b.ini\" file=\"checks.txt\" line=\"7\""));
    assert_non_null(strstr(x, "message=\"data changed &lt;&amp;&gt; &quot;x&quot;\""));
    assert_non_null(strstr(x, "diff page: out/check/index.html#r1"));
    assert_non_null(strstr(x, "new image: out/check/gain--mycar.png"));
    assert_null(strstr(x, "<&>"));
    fr_strbuf_free(&sb);
    /* under --strict, not compared is a failure, never skipped or passed */
    rep.strict = true;
    assert_int_equal(fr_check_junit_format(&rep, &sb), FR_OK);
    assert_non_null(strstr(fr_strbuf_cstr(&sb), "failures=\"2\" errors=\"0\" skipped=\"0\""));
    fr_strbuf_free(&sb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(one_component_named),
        cmocka_unit_test(several_components_named),
        cmocka_unit_test(summary_counts_what_it_compared),
        cmocka_unit_test(junit_counts_and_escapes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
