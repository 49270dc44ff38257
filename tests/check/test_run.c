/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The check run end to end on the real catalogue (one vehicle, to stay quick): record a
 * manifest, check it clean, then change a figure's recorded pixels and data and see the run
 * fail with the right lines and a diff page; a renderer fingerprint change falls back to the
 * tolerance comparison. Skips when no renderer can be created here.
 */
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

#include "flatride/check.h"
#include "flatride/fileio.h"
#include "flatride/image.h"
#include "flatride/render.h"

#define DIR "check_run_tmp"
#define MANIFEST DIR "/figures.json"
#define BASE DIR "/baseline"
#define OUT DIR "/out"

static const char *const vehicles[] = {"course"};

static char *slurp(const char *path)
{
    char *text = NULL;
    if (fr_file_read(path, 64u << 20, &text, NULL, NULL) != FR_OK)
        return NULL;
    return text;
}

/* Run the check, returning its result; *log_out gets what it printed (caller frees). */
static int run_check_strict(bool update, bool strict, const char *baseline, char **log_out,
                            fr_error *err)
{
    FILE *log = fopen(DIR "/log.txt", "w");
    assert_non_null(log);
    fr_check_options o = {.manifest_path = MANIFEST,
                          .baseline_dir = baseline,
                          .out_dir = OUT,
                          .vehicles = vehicles,
                          .n_vehicles = 1,
                          .update = update,
                          .strict = strict,
                          .log = log};
    fr_error_clear(err);
    int n = fr_check_run(&o, err);
    fclose(log);
    *log_out = slurp(DIR "/log.txt");
    assert_non_null(*log_out);
    return n;
}

static int run_check(bool update, const char *baseline, char **log_out, fr_error *err)
{
    return run_check_strict(update, false, baseline, log_out, err);
}

static int setup(void **state)
{
    (void)state;
    fr_error err;
    fr_error_clear(&err);
    fr_renderer *r = fr_renderer_create(NULL, &err);
    if (!r) {
        print_message("no renderer here (%s): skipping the check-run tests\n", err.message);
        return 0;
    }
    fr_renderer_destroy(r);
    if (system("rm -rf " DIR) != 0)
        return -1;
    mkdir(DIR, 0755);
    *state = (void *)1;
    return 0;
}

static void set_manifest_field(const char *figure, const char *field, const char *value,
                               bool set_fingerprint)
{
    fr_check_manifest *m = fr_check_manifest_load(MANIFEST, NULL);
    assert_non_null(m);
    if (set_fingerprint)
        assert_int_equal(fr_check_manifest_set_fingerprint(m, value, NULL), FR_OK);
    if (figure) {
        const fr_check_entry *e = fr_check_manifest_find(m, figure, "course");
        assert_non_null(e);
        fr_check_entry copy = *e;
        if (strcmp(field, "pixel") == 0)
            memcpy(copy.pixel_sha256, value, FR_SHA256_HEX);
        else if (strcmp(field, "drawlist") == 0)
            memcpy(copy.drawlist_sha256, value, FR_SHA256_HEX);
        else
            memcpy(copy.data_sha256, value, FR_SHA256_HEX);
        assert_int_equal(fr_check_manifest_put(m, &copy, NULL), FR_OK);
    }
    assert_int_equal(fr_check_manifest_save(m, MANIFEST, NULL), FR_OK);
    fr_check_manifest_destroy(m);
}

static void record_check_and_detect_changes(void **state)
{
    if (!*state)
        skip();
    fr_error err;
    char *log = NULL;

    /* A missing manifest is an error of the run, with the way out in the message. */
    assert_int_equal(run_check(false, NULL, &log, &err), -1);
    assert_non_null(strstr(err.message, "check --update"));
    free(log);

    /* Record. */
    assert_int_equal(run_check(true, BASE, &log, &err), 0);
    free(log);
    fr_check_manifest *m = fr_check_manifest_load(MANIFEST, &err);
    if (!m)
        fail_msg("%s", err.message);
    size_t n = fr_check_manifest_count(m);
    assert_true(n >= 1);
    const fr_check_entry *first = fr_check_manifest_at(m, 0);
    char figure[128];
    snprintf(figure, sizeof figure, "%s", first->figure);
    char pixel[FR_SHA256_HEX], data[FR_SHA256_HEX], drawlist[FR_SHA256_HEX];
    memcpy(pixel, first->pixel_sha256, FR_SHA256_HEX);
    memcpy(data, first->data_sha256, FR_SHA256_HEX);
    memcpy(drawlist, first->drawlist_sha256, FR_SHA256_HEX);
    assert_int_equal(strlen(drawlist), 64);
    assert_true(fr_check_manifest_fingerprint(m)[0] != '\0');
    /* The recorded fingerprint ends with the hash of the probe render (what it draws). */
    const char *probe = strstr(fr_check_manifest_fingerprint(m), "; probe ");
    assert_non_null(probe);
    assert_int_equal(strlen(probe + 8), 16);
    char fingerprint[1200];
    snprintf(fingerprint, sizeof fingerprint, "%s", fr_check_manifest_fingerprint(m));
    fr_check_manifest_destroy(m);
    print_message("recorded %zu figures; changing '%s'\n", n, figure);

    /* Same build: everything matches, the page says so; strict passes with pixels compared. */
    assert_int_equal(run_check_strict(false, true, NULL, &log, &err), 0);
    assert_non_null(strstr(log, "figures match (pixels compared)"));
    free(log);
    char *page = slurp(OUT "/index.html");
    assert_non_null(page);
    assert_non_null(strstr(page, "All "));
    free(page);

    /* A deliberately changed figure: the committed baseline shows something else (a block
     * drawn into it) and the manifest's pixel hash is that of the changed picture. */
    char path[512];
    snprintf(path, sizeof path, BASE "/%s--course.png", figure);
    fr_image *img = NULL;
    assert_int_equal(fr_png_read(path, &img, &err), FR_OK);
    for (int y = 100; y < 160; y++)
        for (int x = 200; x < 300 && x < img->width_px; x++)
            memset(fr_image_at(img, x, y), 0, 3);
    assert_int_equal(fr_png_write(path, img, &err), FR_OK);
    fr_image_destroy(img);
    set_manifest_field(figure, "pixel",
                       "0000000000000000000000000000000000000000000000000000000000000000", false);
    assert_int_equal(run_check(false, BASE, &log, &err), 1);
    print_message("%s", log);
    char want[256];
    snprintf(want, sizeof want, "%s (course): pixels changed, data unchanged", figure);
    assert_non_null(strstr(log, want));
    free(log);
    page = slurp(OUT "/index.html");
    assert_non_null(page);
    snprintf(want, sizeof want, "%s--course.diff.png", figure);
    assert_non_null(strstr(page, want));
    assert_non_null(strstr(page, "worst-window SSIM"));
    free(page);
    /* The diff picture marks the block in strong red. */
    snprintf(path, sizeof path, OUT "/%s--course.diff.png", figure);
    assert_int_equal(fr_png_read(path, &img, &err), FR_OK);
    const uint8_t strong[3] = FR_CHECK_DIFF_STRONG;
    assert_memory_equal(fr_image_at(img, 250, 130), strong, 3);
    fr_image_destroy(img);

    /* Changed data is named as such. */
    set_manifest_field(figure, "pixel", pixel, false);
    set_manifest_field(figure, "data",
                       "1111111111111111111111111111111111111111111111111111111111111111", false);
    assert_int_equal(run_check(false, NULL, &log, &err), 1);
    snprintf(want, sizeof want, "%s (course): data changed", figure);
    assert_non_null(strstr(log, want));
    free(log);
    set_manifest_field(figure, "data", data, false);

    /* Another renderer: said first; with the (tampered) baseline the tolerance comparison
     * catches the block, the other figures pass within tolerance. */
    set_manifest_field(NULL, NULL, "some other renderer", true);
    assert_int_equal(run_check(false, BASE, &log, &err), 1);
    assert_true(strncmp(log, "renderer differs", 16) == 0);
    snprintf(want, sizeof want, "%s (course): pixels changed beyond tolerance, data unchanged",
             figure);
    assert_non_null(strstr(log, want));
    free(log);
    /* Without baselines, the pixels cannot be judged: the display lists decide, the summary
     * says the pixels were not compared and never counts them as matches; --strict fails. */
    assert_int_equal(run_check(false, NULL, &log, &err), 0);
    assert_non_null(strstr(log, "pixels not compared"));
    assert_non_null(strstr(log, "display-list hashes decide"));
    snprintf(want, sizeof want, "check: 0 match, %zu pixels not compared", n);
    assert_non_null(strstr(log, want));
    free(log);
    page = slurp(OUT "/index.html");
    assert_non_null(strstr(page, "pixels not compared"));
    free(page);
    assert_int_equal(run_check_strict(false, true, NULL, &log, &err), (int)n);
    assert_non_null(strstr(log, "--strict"));
    free(log);
    /* Something drawn moved (a tick, say): the display-list hash catches it on another
     * renderer, and on this one too. */
    set_manifest_field(figure, "drawlist",
                       "2222222222222222222222222222222222222222222222222222222222222222", false);
    assert_int_equal(run_check(false, NULL, &log, &err), 1);
    snprintf(want, sizeof want, "%s (course): display list changed", figure);
    assert_non_null(strstr(log, want));
    free(log);
    set_manifest_field(NULL, NULL, fingerprint, true);
    assert_int_equal(run_check(false, NULL, &log, &err), 1);
    assert_non_null(strstr(log, want));
    free(log);
    set_manifest_field(figure, "drawlist", drawlist, false);

    /* A baseline directory that does not exist or holds no images is an error, not a
     * comparison of nothing. */
    assert_int_equal(run_check(false, DIR "/no/such/dir", &log, &err), -1);
    assert_non_null(strstr(err.message, "no such baseline directory"));
    free(log);
    mkdir(DIR "/empty", 0755);
    assert_int_equal(run_check(false, DIR "/empty", &log, &err), -1);
    assert_non_null(strstr(err.message, "holds no PNG"));
    free(log);

    /* --update brings it back to a clean state. */
    assert_int_equal(run_check(true, NULL, &log, &err), 0);
    free(log);
    assert_int_equal(run_check(false, NULL, &log, &err), 0);
    free(log);
}

static void unknown_vehicle_is_an_error(void **state)
{
    if (!*state)
        skip();
    const char *const bad[] = {"no-such-car"};
    fr_check_options o = {.manifest_path = MANIFEST, .out_dir = OUT, .vehicles = bad,
                          .n_vehicles = 1, .log = stderr};
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_check_run(&o, &err), -1);
    assert_non_null(strstr(err.message, "no-such-car"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(record_check_and_detect_changes),
        cmocka_unit_test(unknown_vehicle_is_an_error),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
