/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The report assembler end to end: a report for every built-in vehicle, checked for
 * well-formed HTML (xmllint, XML and HTML parsers), links and images that resolve inside the
 * output, manifest hashes, byte-identical rebuilds, escaping of hostile vehicle text,
 * self-contained output, slides, and the safety rules of the output directory.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <cJSON.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "flatride/fileio.h"
#include "flatride/hash.h"
#include "flatride/report.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"

#define TEMPLATES FLATRIDE_SOURCE_DIR "/templates"
#define FONTS FLATRIDE_STAGE_DATA_DIR "/fonts"

__attribute__((noinline)) static char *read_all(const char *path)
{
    char *text = NULL;
    size_t len = 0;
    fr_error err = {0};
    if (fr_file_read(path, 64u << 20, &text, &len, &err) != FR_OK)
        fail_msg("%s", err.message);
    return text;
}

static fr_status build(const fr_vehicle *v, const char *tmpl, const char *dir, bool self_contained,
                       fr_error *err)
{
    fr_report_options o = {.vehicle = v, .template_name = tmpl, .templates_dir = TEMPLATES,
                           .fonts_dir = FONTS, .output_dir = dir,
                           .self_contained = self_contained, .quiet = true};
    return fr_report_build(&o, err);
}

static void build_ok(const fr_vehicle *v, const char *tmpl, const char *dir, bool self_contained)
{
    fr_error err = {0};
    if (build(v, tmpl, dir, self_contained, &err) != FR_OK)
        fail_msg("report %s -> %s: %s", fr_vehicle_name(v), dir, err.message);
}

static int run(const char *cmd)
{
    int rc = system(cmd);
    return rc;
}

/* xmllint in XML mode must accept the page (well-formed, polyglot markup); in HTML mode the
 * only complaints allowed are HTML5/MathML element names unknown to libxml2's HTML 4 parser. */
static void check_wellformed(const char *index)
{
    if (run("command -v xmllint >/dev/null 2>&1") != 0) {
        fprintf(stderr, "note: xmllint not installed (libxml2-utils): HTML not parsed\n");
        return;
    }
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "xmllint --noout --nonet '%s'", index);
    if (run(cmd) != 0)
        fail_msg("%s is not well-formed (xmllint)", index);
    snprintf(cmd, sizeof cmd,
             "xmllint --html --noout --nonet '%s' 2>&1 | grep -E 'error|warning' | "
             "grep -v -E 'Tag (section|header|footer|nav|main|figure|figcaption|math|mrow|mi|mo|"
             "mn|msub|msup|msubsup|mfrac|msqrt|mtext|mspace) invalid' | grep . >&2", index);
    if (run(cmd) == 0)
        fail_msg("%s: the HTML parser reports the errors above", index);
}

/* Every src="..." and href="..." is an in-page anchor that exists, a data: URI, or a file
 * inside dir (no "..", no absolute paths, no scheme). */
static size_t check_links(const char *dir, const char *html, bool expect_files)
{
    size_t n = 0;
    const char *attrs[] = {" src=\"", " href=\""};
    for (int a = 0; a < 2; a++) {
        for (const char *p = strstr(html, attrs[a]); p; p = strstr(p + 1, attrs[a])) {
            const char *v = p + strlen(attrs[a]);
            const char *end = strchr(v, '"');
            assert_non_null(end);
            size_t len = (size_t)(end - v);
            char val[1024];
            if (len >= 5 && strncmp(v, "data:", 5) == 0) {
                n++;
                continue;
            }
            assert_true(len < sizeof val);
            memcpy(val, v, len);
            val[len] = '\0';
            if (val[0] == '#') {
                char id[1100];
                snprintf(id, sizeof id, "id=\"%s\"", val + 1);
                if (!strstr(html, id))
                    fail_msg("anchor %s has no target", val);
                continue;
            }
            if (!expect_files)
                fail_msg("self-contained page links to %s", val);
            if (val[0] == '/' || strstr(val, "..") || strchr(val, ':'))
                fail_msg("link %s leaves the output directory", val);
            char path[2048];
            snprintf(path, sizeof path, "%s/%s", dir, val);
            struct stat sb;
            if (stat(path, &sb) != 0 || !S_ISREG(sb.st_mode) || sb.st_size == 0)
                fail_msg("link %s does not resolve to a file in %s", val, dir);
            n++;
        }
    }
    return n;
}

/* The manifest lists every file of the directory (but itself), sorted, with the right hash. */
static size_t check_manifest(const char *dir)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/manifest.json", dir);
    char *text = read_all(path);
    cJSON *doc = cJSON_Parse(text);
    free(text);
    assert_non_null(doc);
    const cJSON *files = cJSON_GetObjectItemCaseSensitive(doc, "files");
    assert_true(cJSON_IsArray(files));
    size_t n = 0;
    char prev[1024] = "";
    const cJSON *f;
    cJSON_ArrayForEach(f, files)
    {
        const char *rel = cJSON_GetObjectItemCaseSensitive(f, "path")->valuestring;
        const char *sha = cJSON_GetObjectItemCaseSensitive(f, "sha256")->valuestring;
        assert_true(strcmp(prev, rel) < 0);
        snprintf(prev, sizeof prev, "%s", rel);
        snprintf(path, sizeof path, "%s/%s", dir, rel);
        char hex[FR_SHA256_HEX];
        fr_error err = {0};
        assert_int_equal(fr_sha256_file_hex(path, hex, &err), FR_OK);
        if (strcmp(hex, sha) != 0)
            fail_msg("%s: manifest says %s, file has %s", rel, sha, hex);
        n++;
    }
    /* Count the files on disk: index.html, figures/ and data/ entries. */
    size_t on_disk = 0;
    const char *subs[] = {"", "figures", "data"};
    for (int s = 0; s < 3; s++) {
        snprintf(path, sizeof path, "%s/%s", dir, subs[s]);
        DIR *d = opendir(path);
        if (!d)
            continue;
        struct dirent *e;
        while ((e = readdir(d))) {
            if (e->d_name[0] == '.' || strcmp(e->d_name, "manifest.json") == 0 ||
                strcmp(e->d_name, "figures") == 0 || strcmp(e->d_name, "data") == 0)
                continue;
            on_disk++;
        }
        closedir(d);
    }
    assert_int_equal(on_disk, n);
    cJSON_Delete(doc);
    return n;
}

static void test_every_builtin(void **state)
{
    (void)state;
    setenv("SOURCE_DATE_EPOCH", "1765670400", 1);
    for (size_t i = 0; i < fr_builtin_count(); i++) {
        const fr_builtin *bi = fr_builtin_at(i);
        fr_error err = {0};
        fr_vehicle *v = fr_vehicle_load_builtin(bi->name, &err);
        assert_non_null(v);
        /* Slides for two vehicles (the layout is the same for all), the page for every one. */
        bool slides = strcmp(bi->name, "jaguar") == 0 || strcmp(bi->name, "course") == 0;
        for (int t = 0; t < (slides ? 2 : 1); t++) {
            char dir[512], index[600];
            snprintf(dir, sizeof dir, "out/%s-%s", bi->name, t ? "slides" : "report");
            build_ok(v, t ? "slides" : "report", dir, false);
            snprintf(index, sizeof index, "%s/index.html", dir);
            char *html = read_all(index);
            check_wellformed(index);
            size_t links = check_links(dir, html, true);
            size_t files = check_manifest(dir);
            assert_true(files >= 1);
            assert_non_null(strstr(html, "2025-12-14"));
            assert_non_null(strstr(html, "flatride " FLATRIDE_VERSION));
            if (!t && strcmp(bi->name, "course") == 0) {
                /* worked examples: inline MathML in a paragraph and in a step's note, the
                 * note's own text escaped around it */
                assert_non_null(strstr(html, "The simple formula, <math><msub><mi>f</mi>"));
                assert_non_null(strstr(html, "<p class=\"why\">critical damping (not the "
                                             "course&#39;s <math><mfrac>"));
                assert_non_null(strstr(html, "<p class=\"why\">x-factor iteration, "
                                             "<math><mi>x</mi><mo>=</mo><mn>"));
            }
            fprintf(stderr, "%-9s %-7s %zu files, %zu links/images\n", bi->name,
                    t ? "slides" : "report", files, links);
            free(html);
        }
        fr_vehicle_destroy(v);
    }
}

static void test_reproducible(void **state)
{
    (void)state;
    setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &err);
    assert_non_null(v);
    build_ok(v, "report", "out/repro-a", false);
    build_ok(v, "report", "out/repro-b", false);
    char *a = read_all("out/repro-a/manifest.json");
    char *b = read_all("out/repro-b/manifest.json");
    assert_string_equal(a, b); /* same files, same hashes */
    free(a);
    free(b);
    a = read_all("out/repro-a/index.html");
    b = read_all("out/repro-b/index.html");
    assert_string_equal(a, b);
    assert_non_null(strstr(a, "2023-11-14"));
    free(a);
    free(b);
    /* A rebuild over the same directory replaces it in place. */
    build_ok(v, "report", "out/repro-a", false);
    a = read_all("out/repro-a/manifest.json");
    b = read_all("out/repro-b/manifest.json");
    assert_string_equal(a, b);
    free(a);
    free(b);
    fr_vehicle_destroy(v);
}

static const char hostile_ini[] =
    "[vehicle]\n"
    "name = hostile\n"
    "title = <script>alert('t')</script> \"Evil\" & Co {{title}} {{{vehicle_notes}}}\n"
    "notes = <img src=x onerror=alert(1)> a&b \"q\" 'a' {{#sections}}x{{/sections}}\n"
    "units = si\n"
    "[body]\n"
    "sprung_mass = 1200 kg\n"
    "pitch_inertia = 1800 kg*m^2\n"
    "cg_to_front = 1.2 m\n"
    "cg_to_rear = 1.4 m\n"
    "[front]\n"
    "ride_rate = 40000 N/m\n"
    "[rear]\n"
    "ride_rate = 45000 N/m\n";

static void test_hostile_text_escaped(void **state)
{
    (void)state;
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_parse(hostile_ini, strlen(hostile_ini), "hostile.ini", &err);
    if (!v)
        fail_msg("%s", err.message);
    for (int t = 0; t < 2; t++) {
        const char *dir = t ? "out/hostile-slides" : "out/hostile";
        build_ok(v, t ? "slides" : "report", dir, false);
        char index[256];
        snprintf(index, sizeof index, "%s/index.html", dir);
        char *html = read_all(index);
        /* the deck's own inline script is the only one on its page */
        const char *script = strstr(html, "<script");
        if (t) {
            assert_non_null(script);
            assert_ptr_equal(script, strstr(html, "<script>\n(function () {"));
            assert_null(strstr(script + 1, "<script"));
        } else {
            assert_null(script);
        }
        assert_null(strstr(html, "<img src=x"));
        assert_null(strstr(html, "alert('t')"));
        assert_non_null(strstr(html, "&lt;script&gt;alert(&#39;t&#39;)&lt;/script&gt; &quot;Evil&quot; &amp; Co {{title}} {{{vehicle_notes}}}"));
        assert_non_null(strstr(html, "&lt;img src=x onerror=alert(1)&gt; a&amp;b &quot;q&quot; &#39;a&#39; {{#sections}}x{{/sections}}"));
        check_wellformed(index);
        free(html);
    }
    fr_vehicle_destroy(v);
}

static void test_self_contained(void **state)
{
    (void)state;
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &err);
    assert_non_null(v);
    build_ok(v, "report", "out/single", true);
    char *html = read_all("out/single/index.html");
    check_links("out/single", html, false);
    assert_int_equal(check_manifest("out/single"), 1);
    struct stat sb;
    assert_int_not_equal(stat("out/single/figures", &sb), 0);
    check_wellformed("out/single/index.html");
    free(html);
    fr_vehicle_destroy(v);
}

static void test_slides_pages(void **state)
{
    (void)state;
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &err);
    assert_non_null(v);
    build_ok(v, "slides", "out/slides", false);
    char *html = read_all("out/slides/index.html");
    size_t n = 0;
    for (const char *p = strstr(html, "<section class=\"slide"); p; p = strstr(p + 1, "<section class=\"slide"))
        n++;
    char want[64];
    snprintf(want, sizeof want, "-page\">%zu / %zu</span>", n, n);
    if (!strstr(html, want))
        fail_msg("last slide should be numbered %s", want);
    free(html);
    fr_vehicle_destroy(v);
}

static void write_text(const char *path, const char *text)
{
    fr_error err = {0};
    assert_int_equal(fr_file_write_atomic(path, text, strlen(text), &err), FR_OK);
}

static void test_output_dir_safety(void **state)
{
    (void)state;
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &err);
    assert_non_null(v);
    /* A directory that is not a report is never replaced. */
    assert_int_equal(fr_mkdir_p("out/precious", &err), FR_OK);
    write_text("out/precious/thesis.txt", "keep me");
    assert_int_equal(build(v, "report", "out/precious", false, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "out/precious exists and is not a report flatride wrote"));
    char *kept = read_all("out/precious/thesis.txt");
    assert_string_equal(kept, "keep me");
    free(kept);
    /* Nor is one that only happens to hold a manifest.json (a browser extension). */
    write_text("out/precious/manifest.json", "{\"manifest_version\": 3}");
    fr_error_clear(&err);
    assert_int_equal(build(v, "report", "out/precious", false, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "manifest.json was not written by flatride"));
    kept = read_all("out/precious/thesis.txt");
    assert_string_equal(kept, "keep me");
    free(kept);

    /* A failing build (broken template) leaves the previous report as it was. */
    build_ok(v, "report", "out/keep", false);
    char *before = read_all("out/keep/index.html");
    assert_int_equal(fr_mkdir_p("out/badtemplates", &err), FR_OK);
    write_text("out/badtemplates/report.mustache", "<html>\n{{#sections}}\n<p>{{heading}}</p>\n");
    fr_error_clear(&err);
    fr_report_options o = {.vehicle = v, .templates_dir = "out/badtemplates", .fonts_dir = FONTS,
                           .output_dir = "out/keep", .quiet = true};
    assert_int_equal(fr_report_build(&o, &err), FR_ERR_TEMPLATE);
    assert_non_null(strstr(err.message, "report.mustache:2: unclosed section 'sections'"));
    char *after = read_all("out/keep/index.html");
    assert_string_equal(before, after);
    free(before);
    free(after);
    /* ... and no temporary directory behind. */
    DIR *d = opendir("out");
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d)))
        if (strstr(e->d_name, ".tmp-") || strstr(e->d_name, ".old-"))
            fail_msg("left behind: out/%s", e->d_name);
    closedir(d);

    /* A partial that tries to leave the templates directory. */
    write_text("out/badtemplates/report.mustache", "{{> ../../etc/passwd}}");
    fr_error_clear(&err);
    assert_int_equal(fr_report_build(&o, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "leaves the templates directory"));
    fr_error_clear(&err);
    fr_report_options bad = o;
    bad.template_name = "../report";
    assert_int_equal(fr_report_build(&bad, &err), FR_ERR_USAGE);
    fr_vehicle_destroy(v);
}

static void test_date_and_base64(void **state)
{
    (void)state;
    char date[11];
    fr_error err = {0};
    setenv("SOURCE_DATE_EPOCH", "0", 1);
    assert_int_equal(fr_report_date(date, &err), FR_OK);
    assert_string_equal(date, "1970-01-01");
    setenv("SOURCE_DATE_EPOCH", "1765670400", 1);
    assert_int_equal(fr_report_date(date, &err), FR_OK);
    assert_string_equal(date, "2025-12-14");
    setenv("SOURCE_DATE_EPOCH", "12ab", 1);
    assert_int_equal(fr_report_date(date, &err), FR_ERR_INPUT);
    unsetenv("SOURCE_DATE_EPOCH");
    fr_error_clear(&err);
    assert_int_equal(fr_report_date(date, &err), FR_OK);
    assert_int_equal(strlen(date), 10);
    const char *in[] = {"", "f", "fo", "foo", "foob", "fooba", "foobar"};
    const char *out[] = {"", "Zg==", "Zm8=", "Zm9v", "Zm9vYg==", "Zm9vYmE=", "Zm9vYmFy"};
    for (int i = 0; i < 7; i++) {
        fr_strbuf sb = {0};
        fr_base64_append(&sb, in[i], strlen(in[i]));
        assert_string_equal(fr_strbuf_cstr(&sb), out[i]);
        fr_strbuf_free(&sb);
    }
    /* Errata: every entry complete. */
    assert_true(fr_errata_count() >= 10);
    for (size_t i = 0; i < fr_errata_count(); i++) {
        const fr_erratum *e = fr_erratum_at(i);
        assert_true(e->section[0] && e->source[0] && e->course[0] && e->correct[0] && e->why[0]);
    }
}

/* What the report calls a number is what it is: the RMS band in a name is the vehicle's
 * study.rms_band (it said 0.5-80 Hz whatever the band), and the course car's step response
 * says its tire leaves the road. */
static void test_names_and_limits(void **state)
{
    (void)state;
    static const char band_ini[] = "[vehicle]\nname = bandcar\nunits = si\n[quarter]\n"
                                   "sprung_mass = 300 kg\nunsprung_mass = 40 kg\n"
                                   "spring_rate = 20 kN/m\ntire_rate = 200 kN/m\n"
                                   "[study]\nrms_band = 0.5..25 Hz\n";
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_parse(band_ini, strlen(band_ini), "bandcar.ini", &err);
    assert_non_null(v);
    fr_report_options o = {.vehicle = v, .templates_dir = TEMPLATES, .fonts_dir = FONTS,
                           .output_dir = "out/test-names-band", .quiet = true,
                           .sections = "road"};
    if (fr_report_build(&o, &err) != FR_OK)
        fail_msg("%s", err.message);
    char *html = read_all("out/test-names-band/index.html");
    assert_non_null(strstr(html, "RMS body acceleration, 0.5-25 Hz"));
    assert_null(strstr(html, "0.5-80 Hz"));
    free(html);
    fr_vehicle_destroy(v);
    v = fr_vehicle_load_builtin("course", &err);
    assert_non_null(v);
    o.vehicle = v;
    o.output_dir = "out/test-names-course";
    o.sections = "step";
    if (fr_report_build(&o, &err) != FR_OK)
        fail_msg("%s", err.message);
    html = read_all("out/test-names-course/index.html");
    assert_non_null(strstr(html, "road holding fails, quarter car: the tire leaves the road at "
                                 "0.025 s (dynamic load -2514 lb against a static 866 lb)"));
    free(html);
    fr_vehicle_destroy(v);
}

int main(void)
{
    fr_error err = {0};
    fr_mkdir_p("out", &err);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_date_and_base64),
        cmocka_unit_test(test_every_builtin),
        cmocka_unit_test(test_reproducible),
        cmocka_unit_test(test_hostile_text_escaped),
        cmocka_unit_test(test_self_contained),
        cmocka_unit_test(test_slides_pages),
        cmocka_unit_test(test_output_dir_safety),
        cmocka_unit_test(test_names_and_limits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
