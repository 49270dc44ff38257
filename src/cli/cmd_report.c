/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride report / check: the whole catalogue at once. */
#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check_list.h"
#include "cli.h"
#include "commands.h"
#include "io_guard.h"
#include "progress.h"
#include "flatride/compare_report.h"
#include "flatride/check.h"
#include "flatride/datadir.h"
#include "flatride/fileio.h"
#include "flatride/hash.h"
#include "flatride/report.h"
#include "flatride/vehicle.h"

const fr_option fr_cli_report_options[] = {
    {"vehicle", 'v', true, true, "VEHICLE  built-in name or vehicle file (default jaguar); "
                                 "-v BASE -v CANDIDATE: a comparison", FR_IO_IN_VEHICLE},
    {"set", 0, true, true, "KEY=VALUE  override a vehicle or study key", FR_IO_NONE},
    {"template", 0, true, false, "report|slides  page layout (default report)", FR_IO_NONE},
    {"templates", 0, true, false, "DIR  templates directory (default: installed)",
     FR_IO_IN_TEMPLATES},
    {"output", 'o', true, false, "DIR  output directory (default out/report; '-' with --self-contained: stdout)",
     FR_IO_OUT_DIR},
    {"self-contained", 0, false, false, "one HTML file with figures embedded", FR_IO_NONE},
    {"figures", 0, true, false, "png|svg  figure files (default png; svg stays vector in print)", FR_IO_NONE},
    {"profile", 0, true, false,
     "course|review  slide references and errata (course, default for built-ins) or the "
     "vehicle's results only (review, default for files)", FR_IO_NONE},
    {"sections", 0, true, false, "A,B  only these sections (params, quarter, shock, holding, "
     "trans, road, imbalance, pitch, olley, modes, step, lmv, other)", FR_IO_NONE},
    {"skip", 0, true, false, "A,B  leave these sections out", FR_IO_NONE},
    {"own-conditions", 0, false, false, "with -v BASE -v CANDIDATE: each vehicle at its own "
                                        "[study] conditions (default: both at the base's)",
     FR_IO_NONE},
    {"progress", 0, false, false, "show progress on stderr also when it is not a terminal",
     FR_IO_NONE},
    {"quiet", 'q', false, false, "no progress or \"Output created\" line on stderr (errors only)",
     FR_IO_NONE},
    {"stats", 0, false, false, "print the time of each stage on stderr", FR_IO_NONE},
    {"jobs", 'j', true, false, "N  threads computing the figures ahead and as many encoding "
                               "and writing them, while one draws (default: the cores, at most "
                               "8); same bytes for every N", FR_IO_NONE},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
const size_t fr_cli_report_n_options = sizeof fr_cli_report_options / sizeof fr_cli_report_options[0];

static void print_help(const fr_option *opts, size_t n, const char *synopsis)
{
    printf("usage: %s\n", synopsis);
    for (size_t i = 0; i < n; i++) {
        if (opts[i].short_name)
            printf("  -%c, --%-15s %s\n", opts[i].short_name, opts[i].long_name, opts[i].help);
        else
            printf("      --%-15s %s\n", opts[i].long_name, opts[i].help);
    }
}

/* report -v BASE -v CANDIDATE: the comparison report (templates/compare.mustache). */
static int compare_report(const fr_args *a, const char *tmpl, fr_report_figures figures,
                          fr_report_profile profile, size_t n_jobs)
{
    fr_error err = {0};
    const char *const *specs, *const *sets;
    int n = fr_args_values(a, "vehicle", &specs);
    int n_sets = fr_args_values(a, "set", &sets);
    if (n != 2) {
        fr_error_set(&err, FR_ERR_USAGE,
                     "a comparison report takes -v BASE -v CANDIDATE (two vehicles, not %d)", n);
        return fr_cli_fail(&err);
    }
    if (tmpl || fr_args_has(a, "self-contained")) {
        fr_error_set(&err, FR_ERR_USAGE,
                     "--template and --self-contained are for one vehicle's report");
        return fr_cli_fail(&err);
    }
    fr_cli_vehicle_set vs;
    if (fr_cli_vehicles(specs, n, "jaguar", sets, n_sets, NULL, &vs, &err) != FR_OK)
        return fr_cli_fail(&err);
    fr_compare_report_options o = {
        .base = vs.vehicles[0],
        .candidate = vs.vehicles[1],
        .base_name = vs.names[0],
        .candidate_name = vs.names[1],
        .templates_dir = fr_args_value(a, "templates"),
        .output_dir = fr_args_value(a, "output") ? fr_args_value(a, "output") : "out/compare",
        .quiet = fr_args_has(a, "quiet"),
        .figures = figures,
        .profile = profile,
        .sections = fr_args_value(a, "sections"),
        .skip_sections = fr_args_value(a, "skip"),
        .own_conditions = fr_args_has(a, "own-conditions"),
        .n_jobs = n_jobs,
        .progress = fr_cli_progress_update,
    };
    fr_cli_progress progress;
    fr_cli_progress_init(&progress, a, "compare", "items");
    o.progress_ctx = &progress;
    fr_status st = fr_compare_report_build(&o, &err);
    fr_cli_progress_end(&progress);
    if (st == FR_OK && !o.quiet) {
        /* the one line the report prints too */
        size_t n_dir = strlen(o.output_dir);
        fprintf(stderr, "Output created: %s%sindex.html\n", o.output_dir,
                n_dir && o.output_dir[n_dir - 1] == '/' ? "" : "/");
    }
    fr_cli_vehicles_free(&vs);
    return st == FR_OK ? FR_EXIT_OK : fr_cli_fail(&err);
}

int fr_cmd_report(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    const size_t n_opts = fr_cli_report_n_options;
    if (fr_args_parse(&a, fr_cli_report_options, n_opts, argc, argv, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        print_help(fr_cli_report_options, n_opts, "flatride report [OPTIONS]");
        return FR_EXIT_OK;
    }
    /* The output directory is replaced whole: no input may be it or lie in it. */
    if (fr_io_guard_args(&a, FR_IO_NONE,
                         fr_args_count(&a, "vehicle") > 1 ? "out/compare" : "out/report",
                         FR_IO_DIR, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (a.n_positional != 0) {
        fr_error_set(&err, FR_ERR_USAGE, "report: unexpected argument '%s'", a.positional[0]);
        return fr_cli_fail(&err);
    }
    size_t n_jobs;
    if (fr_cli_jobs(&a, &n_jobs, &err) != FR_OK)
        return fr_cli_fail(&err);
    const char *tmpl = fr_args_value(&a, "template");
    if (tmpl && strcmp(tmpl, "report") != 0 && strcmp(tmpl, "slides") != 0) {
        fr_error_set(&err, FR_ERR_USAGE, "--template: '%s' is not report or slides", tmpl);
        return fr_cli_fail(&err);
    }
    const char *figs = fr_args_value(&a, "figures");
    if (figs && strcmp(figs, "png") != 0 && strcmp(figs, "svg") != 0) {
        fr_error_set(&err, FR_ERR_USAGE, "--figures: '%s' is not png or svg", figs);
        return fr_cli_fail(&err);
    }
    const char *profile = fr_args_value(&a, "profile");
    fr_report_profile prof = FR_REPORT_PROFILE_AUTO;
    if (profile && strcmp(profile, "course") == 0)
        prof = FR_REPORT_PROFILE_COURSE;
    else if (profile && strcmp(profile, "review") == 0)
        prof = FR_REPORT_PROFILE_REVIEW;
    else if (profile) {
        fr_error_set(&err, FR_ERR_USAGE, "--profile: '%s' is not course or review", profile);
        return fr_cli_fail(&err);
    }
    fr_report_figures figures =
        figs && !strcmp(figs, "svg") ? FR_REPORT_FIGURES_SVG : FR_REPORT_FIGURES_PNG;
    if (fr_args_count(&a, "vehicle") > 1)
        return compare_report(&a, tmpl, figures, prof, n_jobs);
    if (fr_args_has(&a, "own-conditions")) {
        fr_error_set(&err, FR_ERR_USAGE, "--own-conditions is for a comparison (-v BASE -v CANDIDATE)");
        return fr_cli_fail(&err);
    }
    const char *const *sets;
    int n_sets = fr_args_values(&a, "set", &sets);
    const char *spec = fr_args_value(&a, "vehicle");
    fr_vehicle *v = fr_cli_vehicle(spec, "jaguar", sets, n_sets, &err);
    if (!v)
        return fr_cli_fail(&err);
    /* The footer names the input file's hash; a built-in's input is its own text. */
    char input_hex[FR_SHA256_HEX];
    const char *input_sha = NULL;
    if (spec && fr_vehicle_spec_is_file(spec)) {
        if (fr_sha256_file_hex(spec, input_hex, &err) != FR_OK) {
            fr_vehicle_destroy(v);
            return fr_cli_fail(&err);
        }
        input_sha = input_hex;
    }
    fr_report_stats stats = {0};
    const char *out = fr_args_value(&a, "output");
    if (out && !*out) {
        fr_vehicle_destroy(v);
        fr_error_set(&err, FR_ERR_USAGE, "report -o '': an empty directory name");
        return fr_cli_fail(&err);
    }
    bool to_stdout = out && strcmp(out, "-") == 0;
    char stage[4096];
    if (to_stdout && !fr_args_has(&a, "self-contained")) {
        fr_vehicle_destroy(v);
        fr_error_set(&err, FR_ERR_USAGE, "report -o -: a report is a directory of files; "
                     "add --self-contained for one HTML page on stdout");
        return fr_cli_fail(&err);
    }
    if (to_stdout) {
        /* Built as TMPDIR/flatride-stdout-report.tmp-XXXXXX, like any report build: the page
         * goes to stdout and the build is removed; one a killed run left behind is removed
         * by the next run. */
        const char *tmpdir = getenv("TMPDIR");
        snprintf(stage, sizeof stage, "%s/flatride-stdout-report",
                 tmpdir && *tmpdir ? tmpdir : "/tmp");
        out = stage;
    }
    fr_report_options o = {
        .vehicle = v,
        .template_name = tmpl,
        .templates_dir = fr_args_value(&a, "templates"),
        .output_dir = out,
        .self_contained = fr_args_has(&a, "self-contained"),
        .figures = figures,
        .quiet = fr_args_has(&a, "quiet"),
        .input_sha256 = input_sha,
        .stats = &stats,
        .profile = prof,
        .sections = fr_args_value(&a, "sections"),
        .skip_sections = fr_args_value(&a, "skip"),
        .page_stream = to_stdout ? stdout : NULL,
        .progress = fr_cli_progress_update,
        .n_jobs = n_jobs,
    };
    fr_cli_progress progress;
    fr_cli_progress_init(&progress, &a, "report", "items");
    o.progress_ctx = &progress;
    fr_status st = fr_report_build(&o, &err);
    fr_cli_progress_end(&progress);
    if (st == FR_OK && !o.quiet && !to_stdout) {
        /* Where the output went, as Quarto says it. */
        const char *dir = o.output_dir && o.output_dir[0] ? o.output_dir : "out/report";
        size_t n = strlen(dir);
        fprintf(stderr, "Output created: %s%sindex.html\n", dir, n && dir[n - 1] == '/' ? "" : "/");
    }
    if (st == FR_OK && fr_args_has(&a, "stats") && !o.quiet)
        fprintf(stderr,
                "report: %zu figures, %zu tables (%zu left out); ms: setup %.1f, compute %.1f, "
                "render %.1f, PNG %.1f, CSV %.1f, html %.1f\n",
                stats.n_figures, stats.n_tables, stats.n_left_out, stats.setup_ms,
                stats.compute_ms, stats.render_ms, stats.encode_ms, stats.data_ms, stats.html_ms);
    fr_vehicle_destroy(v);
    return st == FR_OK ? FR_EXIT_OK : fr_cli_fail(&err);
}

const fr_option fr_cli_check_options[] = {
    {"list", 0, true, false, "FILE  check the figure and data lines of FILE instead of the catalogue",
     FR_IO_IN_CHECK_LIST},
    {"manifest", 0, true, false, "FILE  checksum manifest (default " FR_CHECK_DEFAULT_MANIFEST
                                 "; with --list, the list's name with .json)", FR_IO_IN_MANIFEST},
    {"update", 0, false, false, "rewrite the manifest from this run", FR_IO_NONE},
    {"baseline", 0, true, false, "DIR  baseline PNGs for the tolerance comparison",
     FR_IO_IN_BASELINE},
    {"output", 'o', true, false, "DIR  where index.html goes (default " FR_CHECK_DEFAULT_OUT_DIR ")",
     FR_IO_OUT_DIR},
    {"vehicle", 'v', true, true, "NAME|FILE  only these vehicles (repeatable; a built-in name, else a vehicle file)",
     FR_IO_IN_VEHICLE},
    {"strict", 0, false, false, "fail when any figure's pixels were not compared (for CI)", FR_IO_NONE},
    {"select", 'k', true, true, "PATTERN  only figures whose id (FIGURE/VEHICLE, or the list "
                                "line) contains PATTERN or matches it as a glob (repeatable)",
     FR_IO_NONE},
    {"junit", 0, true, false, "FILE  write the results as JUnit XML (one testcase per figure)",
     FR_IO_OUT_FILE},
    {"json", 0, true, false, "FILE  write the results as JSON (one object per figure)",
     FR_IO_OUT_FILE},
    {"stats", 0, false, false, "print the display-list hashing time to stderr", FR_IO_NONE},
    {"progress", 0, false, false, "show progress on stderr also when it is not a terminal",
     FR_IO_NONE},
    {"quiet", 'q', false, false, "no progress or timing on stderr, errors only (the results "
                                 "stay on stdout)", FR_IO_NONE},
    {"jobs", 'j', true, false, "N  threads encoding and writing the images while the next "
                               "figure is drawn (default: the cores, at most 8); same bytes for "
                               "every N", FR_IO_NONE},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
const size_t fr_cli_check_n_options = sizeof fr_cli_check_options / sizeof fr_cli_check_options[0];

/* check -o DIR writes DIR/index.html: a page there that the check did not write (a user's
 * website, a report) is not replaced. */
static fr_status refuse_foreign_check_page(const char *dir, fr_error *err)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/index.html", dir);
    char *html = NULL;
    fr_error e = {0};
    if (fr_file_read_regular(path, (size_t)64 << 20, &html, NULL, &e) != FR_OK)
        return e.status == FR_ERR_NOT_FOUND ? FR_OK : fr_error_set(err, e.status, "%s", e.message);
    bool ours = strstr(html, "<title>flatride check</title>") != NULL;
    free(html);
    if (ours)
        return FR_OK;
    return fr_error_set(err, FR_ERR_INPUT, "%s is not a page flatride check wrote: refusing to "
                        "replace it; choose another -o directory", path);
}

/* The catalogue's manifest: tests/golden/figures.json in the source tree (the current
 * directory), else the one installed beside the fonts (share/flatride/figures.json), so an
 * installed flatride checks itself from any directory. */
static fr_status resolve_default_manifest(char *out, size_t cap, fr_error *err)
{
    struct stat sb;
    if (stat(FR_CHECK_DEFAULT_MANIFEST, &sb) == 0) {
        snprintf(out, cap, "%s", FR_CHECK_DEFAULT_MANIFEST);
        return FR_OK;
    }
    char dir[4096];
    fr_error e = {0};
    if (fr_data_dir(dir, sizeof dir, &e) == FR_OK) {
        snprintf(out, cap, "%s/figures.json", dir);
        if (stat(out, &sb) == 0)
            return FR_OK;
    }
    return fr_error_set(err, FR_ERR_NOT_FOUND,
                        "%s: no such file here, and no installed manifest (share/flatride/"
                        "figures.json beside the fonts): run in flatride's source tree, or pass "
                        "--manifest FILE (check --list FILE checks figures of your own)",
                        FR_CHECK_DEFAULT_MANIFEST);
}

int fr_cmd_check(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    const size_t n_opts = fr_cli_check_n_options;
    if (fr_args_parse(&a, fr_cli_check_options, n_opts, argc, argv, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        print_help(fr_cli_check_options, n_opts, "flatride check [OPTIONS]");
        return FR_EXIT_OK;
    }
    if (a.n_positional != 0) {
        fr_error_set(&err, FR_ERR_USAGE, "check: unexpected argument '%s'", a.positional[0]);
        return fr_cli_fail(&err);
    }
    size_t n_jobs;
    if (fr_cli_jobs(&a, &n_jobs, &err) != FR_OK)
        return fr_cli_fail(&err);
    const char *check_out = fr_args_value(&a, "output");
    if (check_out && (strcmp(check_out, "-") == 0 || !*check_out)) {
        fr_error_set(&err, FR_ERR_USAGE, "check -o '%s': the check writes a directory (a page "
                     "and its images); give a directory", check_out);
        return fr_cli_fail(&err);
    }
    if (refuse_foreign_check_page(check_out ? check_out : FR_CHECK_DEFAULT_OUT_DIR, &err) != FR_OK)
        return fr_cli_fail(&err);
    const char *const *vehicles;
    int n_vehicles = fr_args_values(&a, "vehicle", &vehicles);
    const char *list_path = fr_args_value(&a, "list");
    if (list_path && n_vehicles) {
        fr_error_set(&err, FR_ERR_USAGE, "check: -v and --list do not go together (a list line "
                                         "names its vehicle)");
        return fr_cli_fail(&err);
    }
    /* Each -v names a built-in or a vehicle file by the rule every command uses; a word that
     * names neither is a usage error before anything runs (a file's own faults are reported
     * with file:line by the run). */
    for (int i = 0; i < n_vehicles; i++)
        if (!fr_builtin_find(vehicles[i]) && !fr_vehicle_spec_is_file(vehicles[i])) {
            /* the word names neither: the loader refuses it with the message every command
             * gives (the built-ins listed) */
            fr_vehicle_destroy(fr_vehicle_load_spec(vehicles[i], &err));
            return fr_cli_fail(&err);
        }
    fr_cli_check_list list = {0};
    char list_manifest[4096];
    const char *manifest = fr_args_value(&a, "manifest");
    if (list_path) {
        if (fr_cli_check_list_load(list_path, &list, &err) != FR_OK)
            return fr_cli_fail(&err);
        if (!manifest) {
            /* checks.txt -> checks.json beside it */
            snprintf(list_manifest, sizeof list_manifest, "%s", list_path);
            char *dot = strrchr(list_manifest, '.'), *slash = strrchr(list_manifest, '/');
            if (dot && (!slash || dot > slash + 1))
                *dot = '\0';
            size_t n = strlen(list_manifest);
            if (n + 6 > sizeof list_manifest) {
                fr_cli_check_list_free(&list);
                fr_error_set(&err, FR_ERR_LIMIT, "%.200s...: path too long", list_path);
                return fr_cli_fail(&err);
            }
            memcpy(list_manifest + n, ".json", 6);
            manifest = list_manifest;
        }
    }
    char installed[4200];
    if (!manifest && !fr_args_has(&a, "update") &&
        resolve_default_manifest(installed, sizeof installed, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (!manifest && !fr_args_has(&a, "update"))
        manifest = installed;
    /* Nothing this run reads may be what it writes: `check --baseline bl -o bl` would write
     * each new render over its baseline and then compare it with itself. */
    fr_io_set io = {0};
    /* the diff page is a file of its own in -o's folder: --junit DIR/index.html would
     * otherwise replace it (or it them) without a word; added first, so that the message
     * names the option to change */
    char page[4200];
    const char *page_dir = check_out ? check_out : FR_CHECK_DEFAULT_OUT_DIR;
    size_t page_dir_len = strlen(page_dir);
    while (page_dir_len > 1 && page_dir[page_dir_len - 1] == '/')
        page_dir_len--;
    snprintf(page, sizeof page, "%.*s/index.html", (int)page_dir_len, page_dir);
    fr_io_add_output(&io, "the diff page", page, FR_IO_FILE);
    fr_io_add_args(&io, &a, FR_IO_NONE);
    if (!check_out)
        fr_io_add_output(&io, "-o", FR_CHECK_DEFAULT_OUT_DIR, FR_IO_DIR);
    if (!fr_args_value(&a, "manifest")) {
        const char *m = manifest ? manifest : FR_CHECK_DEFAULT_MANIFEST;
        if (fr_args_has(&a, "update"))
            fr_io_add_output(&io, "manifest", m, FR_IO_FILE);
        else
            fr_io_add_input(&io, "manifest", m, FR_IO_FILE);
    }
    for (size_t i = 0; i < list.n_files; i++)
        fr_io_add_input(&io, "check list's vehicle", list.files[i], FR_IO_FILE);
    fr_status guarded = fr_io_refuse_overlap(&io, &err);
    fr_io_set_free(&io);
    if (guarded != FR_OK) {
        fr_cli_check_list_free(&list);
        return fr_cli_fail(&err);
    }
    const char *const *selects;
    int n_selects = fr_args_values(&a, "select", &selects);
    for (int i = 0; i < n_selects; i++)
        if (!selects[i][0]) {
            fr_cli_check_list_free(&list);
            fr_error_set(&err, FR_ERR_USAGE, "-k '': an empty pattern selects every figure; leave "
                                             "out -k");
            return fr_cli_fail(&err);
        }
    const char *reports[2] = {fr_args_value(&a, "junit"), fr_args_value(&a, "json")};
    for (int i = 0; i < 2; i++)
        if (reports[i] && (!reports[i][0] || strcmp(reports[i], "-") == 0)) {
            fr_cli_check_list_free(&list);
            fr_error_set(&err, FR_ERR_USAGE, "--%s '%s': give a file name", i ? "json" : "junit",
                         reports[i]);
            return fr_cli_fail(&err);
        }
    fr_check_options o = {
        .manifest_path = manifest,
        .cases = list.cases,
        .n_cases = list.n,
        .baseline_dir = fr_args_value(&a, "baseline"),
        .out_dir = fr_args_value(&a, "output"),
        .vehicles = vehicles,
        .n_vehicles = (size_t)n_vehicles,
        .update = fr_args_has(&a, "update"),
        .strict = fr_args_has(&a, "strict"),
        .select = selects,
        .n_select = (size_t)n_selects,
        .junit_path = fr_args_value(&a, "junit"),
        .json_path = fr_args_value(&a, "json"),
        .timing_log = fr_args_has(&a, "stats") && !fr_args_has(&a, "quiet") ? stderr : NULL,
        .log = stdout,
        .progress = fr_cli_progress_update,
        .n_jobs = n_jobs,
    };
    fr_cli_progress progress;
    fr_cli_progress_init(&progress, &a, "check", "figures");
    o.progress_ctx = &progress;
    int mismatches = fr_check_run(&o, &err);
    fr_cli_progress_end(&progress);
    fr_cli_check_list_free(&list);
    if (mismatches < 0)
        return fr_cli_fail(&err);
    return mismatches == 0 ? FR_EXIT_OK : FR_EXIT_FAILURE;
}
