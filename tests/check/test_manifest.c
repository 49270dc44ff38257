/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The golden manifest: stable sorted layout, round trip, and clear errors for bad files. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "flatride/check.h"
#include "flatride/fileio.h"

static const char H1[] = "1111111111111111111111111111111111111111111111111111111111111111";
static const char H2[] = "2222222222222222222222222222222222222222222222222222222222222222";
static const char HA[] = "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";

static fr_check_entry entry(const char *fig, const char *veh, const char *pix, const char *data)
{
    fr_check_entry e = {0};
    e.figure = (char *)fig;
    e.vehicle = (char *)veh;
    e.width_px = 1600;
    e.height_px = 1000;
    memcpy(e.pixel_sha256, pix, FR_SHA256_HEX);
    memcpy(e.data_sha256, data, FR_SHA256_HEX);
    return e;
}

static char *slurp(const char *path)
{
    char *text = NULL;
    assert_int_equal(fr_file_read(path, 1 << 20, &text, NULL, NULL), FR_OK);
    return text;
}

static void save_is_sorted_and_stable(void **state)
{
    (void)state;
    fr_check_manifest *m = fr_check_manifest_create(NULL);
    assert_non_null(m);
    assert_int_equal(fr_check_manifest_set_fingerprint(m, "Mesa \"llvmpipe\"; ft 2.12", NULL),
                     FR_OK);
    /* Inserted out of order. */
    fr_check_entry e = entry("gain", "jaguar", H2, HA);
    assert_int_equal(fr_check_manifest_put(m, &e, NULL), FR_OK);
    e = entry("elevation", "course", H1, H2);
    e.width_px = 800;
    e.height_px = 600;
    e.has_thresholds = true;
    e.thresholds = fr_check_thresholds_default();
    e.thresholds.max_rms = 3.5;
    assert_int_equal(fr_check_manifest_put(m, &e, NULL), FR_OK);
    e = entry("gain", "course", H1, H1);
    assert_int_equal(fr_check_manifest_put(m, &e, NULL), FR_OK);
    assert_int_equal(fr_check_manifest_count(m), 3);
    assert_string_equal(fr_check_manifest_at(m, 0)->figure, "elevation");
    assert_string_equal(fr_check_manifest_at(m, 1)->vehicle, "course");
    assert_string_equal(fr_check_manifest_at(m, 2)->vehicle, "jaguar");

    assert_int_equal(fr_check_manifest_save(m, "manifest_test.json", NULL), FR_OK);
    char *text = slurp("manifest_test.json");
    char expect[4096];
    snprintf(expect, sizeof expect,
             "{\n"
             "  \"format\": \"flatride-figures\",\n"
             "  \"version\": 1,\n"
             "  \"renderer\": \"Mesa \\\"llvmpipe\\\"; ft 2.12\",\n"
             "  \"figures\": [\n"
             "    {\n"
             "      \"figure\": \"elevation\",\n"
             "      \"vehicle\": \"course\",\n"
             "      \"width\": 800,\n"
             "      \"height\": 600,\n"
             "      \"pixel_sha256\": \"%s\",\n"
             "      \"data_sha256\": \"%s\",\n"
             "      \"tolerance\": {\n"
             "        \"max_rms\": 3.5,\n"
             "        \"min_ssim\": 0.99,\n"
             "        \"min_window_ssim\": 0.5,\n"
             "        \"pixel_tolerance\": 16\n"
             "      }\n"
             "    },\n"
             "    {\n"
             "      \"figure\": \"gain\",\n"
             "      \"vehicle\": \"course\",\n"
             "      \"width\": 1600,\n"
             "      \"height\": 1000,\n"
             "      \"pixel_sha256\": \"%s\",\n"
             "      \"data_sha256\": \"%s\"\n"
             "    },\n"
             "    {\n"
             "      \"figure\": \"gain\",\n"
             "      \"vehicle\": \"jaguar\",\n"
             "      \"width\": 1600,\n"
             "      \"height\": 1000,\n"
             "      \"pixel_sha256\": \"%s\",\n"
             "      \"data_sha256\": \"%s\"\n"
             "    }\n"
             "  ]\n"
             "}\n",
             H1, H2, H1, H1, H2, HA);
    assert_string_equal(text, expect);

    /* Load and save again: byte-identical. */
    fr_error err;
    fr_error_clear(&err);
    fr_check_manifest *m2 = fr_check_manifest_load("manifest_test.json", &err);
    if (!m2)
        fail_msg("%s", err.message);
    assert_string_equal(fr_check_manifest_fingerprint(m2), "Mesa \"llvmpipe\"; ft 2.12");
    const fr_check_entry *f = fr_check_manifest_find(m2, "elevation", "course");
    assert_non_null(f);
    assert_true(f->has_thresholds);
    assert_true(f->thresholds.max_rms == 3.5);
    assert_int_equal(f->width_px, 800);
    assert_false(fr_check_manifest_find(m2, "gain", "course")->has_thresholds);
    assert_null(fr_check_manifest_find(m2, "gain", "nobody"));
    assert_int_equal(fr_check_manifest_save(m2, "manifest_test2.json", NULL), FR_OK);
    char *text2 = slurp("manifest_test2.json");
    assert_string_equal(text, text2);
    free(text);
    free(text2);
    fr_check_manifest_destroy(m);
    fr_check_manifest_destroy(m2);
    unlink("manifest_test.json");
    unlink("manifest_test2.json");
}

static void put_replaces_existing(void **state)
{
    (void)state;
    fr_check_manifest *m = fr_check_manifest_create(NULL);
    fr_check_entry e = entry("gain", "course", H1, H1);
    assert_int_equal(fr_check_manifest_put(m, &e, NULL), FR_OK);
    e = entry("gain", "course", H2, H1);
    assert_int_equal(fr_check_manifest_put(m, &e, NULL), FR_OK);
    assert_int_equal(fr_check_manifest_count(m), 1);
    assert_string_equal(fr_check_manifest_at(m, 0)->pixel_sha256, H2);
    e.figure = "";
    assert_int_equal(fr_check_manifest_put(m, &e, NULL), FR_ERR_INPUT);
    fr_check_manifest_destroy(m);
    fr_check_manifest_destroy(NULL);
}

static void empty_manifest_round_trips(void **state)
{
    (void)state;
    fr_check_manifest *m = fr_check_manifest_create(NULL);
    assert_int_equal(fr_check_manifest_save(m, "empty_manifest.json", NULL), FR_OK);
    char *text = slurp("empty_manifest.json");
    assert_string_equal(text, "{\n  \"format\": \"flatride-figures\",\n  \"version\": 1,\n"
                              "  \"renderer\": \"\",\n  \"figures\": []\n}\n");
    free(text);
    fr_check_manifest *m2 = fr_check_manifest_load("empty_manifest.json", NULL);
    assert_non_null(m2);
    assert_int_equal(fr_check_manifest_count(m2), 0);
    fr_check_manifest_destroy(m);
    fr_check_manifest_destroy(m2);
    unlink("empty_manifest.json");
}

/* Write, read back, write again: the same bytes. The golden manifest as committed (written by
 * check --update) saves to its own bytes; a check list's entries (invocations with quotes and
 * blanks, an input file, thresholds) save, load and save to the same bytes and fields. */
static void written_manifests_read_back_to_their_bytes(void **state)
{
    (void)state;
    const char *src = getenv("FLATRIDE_SOURCE_DIR");
    assert_non_null(src);
    char golden[4096];
    snprintf(golden, sizeof golden, "%s/tests/golden/figures.json", src);
    fr_check_manifest *g = fr_check_manifest_load(golden, NULL);
    assert_non_null(g);
    assert_true(fr_check_manifest_count(g) > 100);
    assert_int_equal(fr_check_manifest_save(g, "golden_again.json", NULL), FR_OK);
    char *want = NULL, *got = slurp("golden_again.json");
    assert_int_equal(fr_file_read(golden, 1 << 22, &want, NULL, NULL), FR_OK);
    assert_string_equal(got, want);
    free(want);
    free(got);
    fr_check_manifest_destroy(g);
    unlink("golden_again.json");

    fr_check_manifest *m = fr_check_manifest_create(NULL);
    assert_int_equal(fr_check_manifest_set_fingerprint(m, "osmesa llvmpipe \"x\"", NULL), FR_OK);
    fr_check_entry a = entry("gain", "my car", H1, H2);
    a.invocation = "figure gain -v \"cars/my car.ini\" --set 'vehicle.title=x\"y' --width 800";
    a.input_path = "cars/my car.ini";
    memcpy(a.input_sha256, HA, FR_SHA256_HEX);
    a.has_thresholds = true;
    a.thresholds = fr_check_thresholds_default();
    a.thresholds.max_rms = 0.125;
    assert_int_equal(fr_check_manifest_put(m, &a, NULL), FR_OK);
    fr_check_entry b = entry("modes", "jaguar", H2, H1);
    b.invocation = "figure modes -v jaguar";
    assert_int_equal(fr_check_manifest_put(m, &b, NULL), FR_OK);
    assert_int_equal(fr_check_manifest_save(m, "list_once.json", NULL), FR_OK);
    fr_check_manifest *back = fr_check_manifest_load("list_once.json", NULL);
    assert_non_null(back);
    assert_int_equal(fr_check_manifest_save(back, "list_twice.json", NULL), FR_OK);
    char *once = slurp("list_once.json"), *twice = slurp("list_twice.json");
    assert_string_equal(once, twice);
    const fr_check_entry *e = fr_check_manifest_find_case(back, "gain", "my car", a.invocation);
    assert_non_null(e);
    assert_string_equal(e->input_path, a.input_path);
    assert_string_equal(e->input_sha256, HA);
    assert_true(e->has_thresholds);
    assert_true(e->thresholds.max_rms == 0.125);
    free(once);
    free(twice);
    fr_check_manifest_destroy(m);
    fr_check_manifest_destroy(back);
    unlink("list_once.json");
    unlink("list_twice.json");
}

/* A bad manifest is one clear message that names the file (and the entry or line). */
static void expect_load_error(const char *content, const char *want_substring)
{
    const char *path = "bad_manifest.json";
    assert_int_equal(fr_file_write_atomic(path, content, strlen(content), NULL), FR_OK);
    fr_error err;
    fr_error_clear(&err);
    fr_check_manifest *m = fr_check_manifest_load(path, &err);
    if (m)
        fail_msg("loaded a bad manifest: %s", content);
    assert_int_not_equal(err.status, FR_OK);
    if (!strstr(err.message, want_substring) || strncmp(err.message, path, strlen(path)) != 0 ||
        strchr(err.message, '\n'))
        fail_msg("message \"%s\" lacks \"%s\"", err.message, want_substring);
    unlink(path);
}

#define ENTRY_HEAD "{\"format\":\"flatride-figures\",\"version\":1,\"renderer\":\"r\",\"figures\":["

static void bad_manifests_are_clear_errors(void **state)
{
    (void)state;
    char buf[2048];
    expect_load_error("", "empty file");
    expect_load_error("{\n  \"format\": \"flatride-figures\",\n  oops\n}\n",
                      "bad_manifest.json:3: malformed JSON");
    expect_load_error("[1, 2]", "not a JSON object");
    expect_load_error("{\"format\":\"other\",\"version\":1,\"figures\":[]}", "expected");
    expect_load_error("{\"format\":\"flatride-figures\",\"version\":7,\"figures\":[]}",
                      "unsupported manifest version");
    expect_load_error("{\"format\":\"flatride-figures\",\"version\":1}", "\"figures\"");
    expect_load_error(ENTRY_HEAD "3]}", "figures[0]: must be an object");
    expect_load_error(ENTRY_HEAD "{\"vehicle\":\"v\"}]}", "figures[0]: missing \"figure\"");
    snprintf(buf, sizeof buf,
             ENTRY_HEAD "{\"figure\":\"f\",\"vehicle\":\"v\",\"width\":0,\"height\":10,"
                        "\"pixel_sha256\":\"%s\",\"data_sha256\":\"%s\"}]}",
             H1, H1);
    expect_load_error(buf, "figures[0] (f, v): \"width\" must be an integer");
    snprintf(buf, sizeof buf,
             ENTRY_HEAD "{\"figure\":\"f\",\"vehicle\":\"v\",\"width\":10,\"height\":10.5,"
                        "\"pixel_sha256\":\"%s\",\"data_sha256\":\"%s\"}]}",
             H1, H1);
    expect_load_error(buf, "\"height\" must be an integer");
    snprintf(buf, sizeof buf,
             ENTRY_HEAD "{\"figure\":\"f\",\"vehicle\":\"v\",\"width\":10,\"height\":10,"
                        "\"pixel_sha256\":\"%.63s\",\"data_sha256\":\"%s\"}]}",
             H1, H1);
    expect_load_error(buf, "64 lower-case hex");
    snprintf(buf, sizeof buf,
             ENTRY_HEAD "{\"figure\":\"f\",\"vehicle\":\"v\",\"width\":10,\"height\":10,"
                        "\"pixel_sha256\":\"%s\",\"data_sha256\":\"%s\"},"
                        "{\"figure\":\"f\",\"vehicle\":\"v\",\"width\":10,\"height\":10,"
                        "\"pixel_sha256\":\"%s\",\"data_sha256\":\"%s\"}]}",
             H1, H1, H1, H1);
    expect_load_error(buf, "figures[1] (f, v): listed twice");
    snprintf(buf, sizeof buf,
             ENTRY_HEAD "{\"figure\":\"f\",\"vehicle\":\"v\",\"width\":10,\"height\":10,"
                        "\"pixel_sha256\":\"%s\",\"data_sha256\":\"%s\","
                        "\"tolerance\":{\"max_rsm\":3}}]}",
             H1, H1);
    expect_load_error(buf, "unknown tolerance \"max_rsm\"");
    snprintf(buf, sizeof buf,
             ENTRY_HEAD "{\"figure\":\"f\",\"vehicle\":\"v\",\"width\":10,\"height\":10,"
                        "\"pixel_sha256\":\"%s\",\"data_sha256\":\"%s\","
                        "\"tolerance\":{\"min_ssim\":2}}]}",
             H1, H1);
    expect_load_error(buf, "tolerance \"min_ssim\" must be a number in -1..1");
    expect_load_error("{\"format\":\"flatride-figures\",\"version\":1,\"figures\":[]}\n\nxyz\n",
                      "bad_manifest.json:3: malformed JSON");
    expect_load_error("\x89PNG\r\n\x1a\n\x01\x02garbage", "malformed JSON");
}

static void partial_tolerance_takes_defaults(void **state)
{
    (void)state;
    char buf[2048];
    snprintf(buf, sizeof buf,
             ENTRY_HEAD "{\"figure\":\"f\",\"vehicle\":\"v\",\"width\":10,\"height\":10,"
                        "\"pixel_sha256\":\"%s\",\"data_sha256\":\"%s\","
                        "\"tolerance\":{\"min_window_ssim\":0.2}}]}",
             H1, H1);
    assert_int_equal(fr_file_write_atomic("partial.json", buf, strlen(buf), NULL), FR_OK);
    fr_check_manifest *m = fr_check_manifest_load("partial.json", NULL);
    assert_non_null(m);
    const fr_check_entry *e = fr_check_manifest_at(m, 0);
    assert_true(e->has_thresholds);
    assert_true(e->thresholds.min_window_ssim == 0.2);
    assert_true(e->thresholds.max_rms == fr_check_thresholds_default().max_rms);
    fr_check_manifest_destroy(m);
    unlink("partial.json");
}

static void missing_file_is_not_found(void **state)
{
    (void)state;
    fr_error err;
    fr_error_clear(&err);
    assert_null(fr_check_manifest_load("no/such/manifest.json", &err));
    assert_int_equal(err.status, FR_ERR_NOT_FOUND);
    assert_non_null(strstr(err.message, "no/such/manifest.json"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(save_is_sorted_and_stable),
        cmocka_unit_test(put_replaces_existing),
        cmocka_unit_test(empty_manifest_round_trips),
        cmocka_unit_test(written_manifests_read_back_to_their_bytes),
        cmocka_unit_test(bad_manifests_are_clear_errors),
        cmocka_unit_test(partial_tolerance_takes_defaults),
        cmocka_unit_test(missing_file_is_not_found),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
