/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Loading fonts from a manifest: good manifest, bad hash, missing role, missing file. */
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

#include "flatride/fileio.h"
#include "flatride/text.h"
#include "flatride_config.h"

#define FONTS FLATRIDE_STAGE_DATA_DIR "/fonts"

static const char *regular_sha =
    "abdc775b21b1bc470d50c97e790d276f2054b7504e56e5bd3e64f48d68582322";

static void loads_staged_fonts(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_fontset *fs = fr_fontset_load(FONTS, &e);
    assert_non_null(fs);
    const char *fp = fr_fontset_fingerprint(fs);
    assert_non_null(strstr(fp, "DejaVuSans.ttf:"));
    assert_non_null(strstr(fp, regular_sha));
    assert_non_null(strstr(fp, ";DejaVuSans-Bold.ttf:"));
    assert_non_null(strstr(fr_fontset_freetype_version(fs), "FreeType 2."));
    fr_fontset_destroy(fs);
    fr_fontset_destroy(NULL);
}

/* Writes a manifest into a scratch dir that links the real fonts, then loads it. */
static fr_fontset *load_with_manifest(const char *manifest, fr_error *e)
{
    char dir[] = "fonts-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char p[512], q[512];
    const char *files[] = {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf"};
    for (int i = 0; i < 2; i++) {
        snprintf(p, sizeof p, "%s/%s", FONTS, files[i]);
        snprintf(q, sizeof q, "%s/%s", dir, files[i]);
        assert_int_equal(symlink(p, q), 0);
    }
    snprintf(q, sizeof q, "%s/fonts.manifest", dir);
    fr_error we;
    fr_error_clear(&we);
    assert_int_equal(fr_file_write_atomic(q, manifest, strlen(manifest), &we), FR_OK);
    fr_fontset *fs = fr_fontset_load(dir, e);
    unlink(q);
    for (int i = 0; i < 2; i++) {
        snprintf(q, sizeof q, "%s/%s", dir, files[i]);
        unlink(q);
    }
    rmdir(dir);
    return fs;
}

static void wrong_sha_is_clear_error(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_fontset *fs = load_with_manifest(
        "# comment\n"
        "regular DejaVuSans.ttf abdc775b21b1bc470d50c97e790d276f2054b7504e56e5bd3e64f48d68582323\n"
        "bold DejaVuSans-Bold.ttf 0d977336a6d5fba34eab8e3199eb218327161b5143749f802982c2bc34df0c96\n",
        &e);
    assert_null(fs);
    assert_int_equal(e.status, FR_ERR_INPUT);
    assert_non_null(strstr(e.message, "fonts.manifest:2: sha256 of "));
    assert_non_null(strstr(e.message, "manifest expects"));
}

static void good_scratch_manifest_loads(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_fontset *fs = load_with_manifest(
        "\nbold DejaVuSans-Bold.ttf 0d977336a6d5fba34eab8e3199eb218327161b5143749f802982c2bc34df0c96\n"
        "regular\tDejaVuSans.ttf   abdc775b21b1bc470d50c97e790d276f2054b7504e56e5bd3e64f48d68582322",
        &e);
    assert_non_null(fs);
    fr_fontset_destroy(fs);
}

static void missing_role_and_bad_lines(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    assert_null(load_with_manifest(
        "regular DejaVuSans.ttf abdc775b21b1bc470d50c97e790d276f2054b7504e56e5bd3e64f48d68582322\n",
        &e));
    assert_non_null(strstr(e.message, "no \"bold\" font"));
    fr_error_clear(&e);
    assert_null(load_with_manifest("italic x.ttf 00\n", &e));
    assert_non_null(strstr(e.message, "fonts.manifest:1: unknown font role"));
    fr_error_clear(&e);
    assert_null(load_with_manifest("regular DejaVuSans.ttf\n", &e));
    assert_non_null(strstr(e.message, "fonts.manifest:1: expected"));
    fr_error_clear(&e);
    assert_null(load_with_manifest(
        "regular Missing.ttf abdc775b21b1bc470d50c97e790d276f2054b7504e56e5bd3e64f48d68582322\n"
        "bold DejaVuSans-Bold.ttf 0d977336a6d5fba34eab8e3199eb218327161b5143749f802982c2bc34df0c96\n",
        &e));
    assert_int_equal(e.status, FR_ERR_IO);
    assert_non_null(strstr(e.message, "fonts.manifest:1"));
    assert_non_null(strstr(e.message, "Missing.ttf"));
    fr_error_clear(&e);
    assert_null(fr_fontset_load("/nonexistent-flatride-fonts", &e));
    assert_int_not_equal(e.status, FR_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(loads_staged_fonts),
        cmocka_unit_test(wrong_sha_is_clear_error),
        cmocka_unit_test(good_scratch_manifest_loads),
        cmocka_unit_test(missing_role_and_bad_lines),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
