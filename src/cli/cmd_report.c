/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride report / check: the whole catalogue at once. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "flatride/check.h"
#include "flatride/hash.h"
#include "flatride/report.h"
#include "flatride/vehicle.h"

static const fr_option report_options[] = {
    {"vehicle", 'v', true, false, "VEHICLE  built-in name or vehicle file (default jaguar)"},
    {"set", 0, true, true, "KEY=VALUE  override a vehicle or study key"},
    {"template", 0, true, false, "report|slides  page layout (default report)"},
    {"templates", 0, true, false, "DIR  templates directory (default: installed)"},
    {"output", 'o', true, false, "DIR  output directory (default out/report)"},
    {"self-contained", 0, false, false, "one HTML file with figures embedded"},
    {"profile", 0, true, false,
     "course|review  slide references and errata (course, default for built-ins) or the "
     "vehicle's results only (review, default for files)"},
    {"sections", 0, true, false, "A,B  only these sections (params, quarter, shock, holding, "
     "trans, road, imbalance, pitch, olley, modes, step, lmv, other)"},
    {"skip", 0, true, false, "A,B  leave these sections out"},
    {"quiet", 'q', false, false, "no progress on stderr"},
    {"stats", 0, false, false, "print the time of each stage on stderr"},
    {"help", 'h', false, false, "this text"},
};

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

int fr_cmd_report(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    const size_t n_opts = sizeof report_options / sizeof report_options[0];
    if (fr_args_parse(&a, report_options, n_opts, argc, argv, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        print_help(report_options, n_opts, "flatride report [OPTIONS]");
        return FR_EXIT_OK;
    }
    if (a.n_positional != 0) {
        fr_error_set(&err, FR_ERR_USAGE, "report: unexpected argument '%s'", a.positional[0]);
        return fr_cli_fail(&err);
    }
    const char *tmpl = fr_args_value(&a, "template");
    if (tmpl && strcmp(tmpl, "report") != 0 && strcmp(tmpl, "slides") != 0) {
        fr_error_set(&err, FR_ERR_USAGE, "--template: '%s' is not report or slides", tmpl);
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
    const char *const *sets;
    int n_sets = fr_args_values(&a, "set", &sets);
    const char *spec = fr_args_value(&a, "vehicle");
    fr_vehicle *v = fr_cli_vehicle(spec, "jaguar", sets, n_sets, &err);
    if (!v)
        return fr_cli_fail(&err);
    /* The footer names the input file's hash; a built-in's input is its own text. */
    char input_hex[FR_SHA256_HEX];
    const char *input_sha = NULL;
    if (spec && !fr_builtin_find(spec)) {
        if (fr_sha256_file_hex(spec, input_hex, &err) != FR_OK) {
            fr_vehicle_destroy(v);
            return fr_cli_fail(&err);
        }
        input_sha = input_hex;
    }
    fr_report_stats stats = {0};
    fr_report_options o = {
        .vehicle = v,
        .template_name = tmpl,
        .templates_dir = fr_args_value(&a, "templates"),
        .output_dir = fr_args_value(&a, "output"),
        .self_contained = fr_args_has(&a, "self-contained"),
        .quiet = fr_args_has(&a, "quiet"),
        .input_sha256 = input_sha,
        .stats = &stats,
        .profile = prof,
        .sections = fr_args_value(&a, "sections"),
        .skip_sections = fr_args_value(&a, "skip"),
    };
    fr_status st = fr_report_build(&o, &err);
    if (st == FR_OK && !o.quiet) {
        /* Where the output went, as Quarto says it. */
        const char *dir = o.output_dir && o.output_dir[0] ? o.output_dir : "out/report";
        size_t n = strlen(dir);
        fprintf(stderr, "Output created: %s%sindex.html\n", dir, n && dir[n - 1] == '/' ? "" : "/");
    }
    if (st == FR_OK && fr_args_has(&a, "stats"))
        fprintf(stderr,
                "report: %zu figures, %zu tables (%zu left out); ms: setup %.1f, compute %.1f, "
                "render %.1f, PNG %.1f, CSV %.1f, html %.1f\n",
                stats.n_figures, stats.n_tables, stats.n_left_out, stats.setup_ms,
                stats.compute_ms, stats.render_ms, stats.encode_ms, stats.data_ms, stats.html_ms);
    fr_vehicle_destroy(v);
    return st == FR_OK ? FR_EXIT_OK : fr_cli_fail(&err);
}

static const fr_option check_options[] = {
    {"manifest", 0, true, false, "FILE  checksum manifest (default " FR_CHECK_DEFAULT_MANIFEST ")"},
    {"update", 0, false, false, "rewrite the manifest from this run"},
    {"baseline", 0, true, false, "DIR  baseline PNGs for the tolerance comparison"},
    {"output", 'o', true, false, "DIR  where index.html goes (default " FR_CHECK_DEFAULT_OUT_DIR ")"},
    {"vehicle", 'v', true, true, "NAME  only these built-in vehicles (repeatable)"},
    {"help", 'h', false, false, "this text"},
};

int fr_cmd_check(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    const size_t n_opts = sizeof check_options / sizeof check_options[0];
    if (fr_args_parse(&a, check_options, n_opts, argc, argv, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        print_help(check_options, n_opts, "flatride check [OPTIONS]");
        return FR_EXIT_OK;
    }
    if (a.n_positional != 0) {
        fr_error_set(&err, FR_ERR_USAGE, "check: unexpected argument '%s'", a.positional[0]);
        return fr_cli_fail(&err);
    }
    const char *const *vehicles;
    int n_vehicles = fr_args_values(&a, "vehicle", &vehicles);
    for (int i = 0; i < n_vehicles; i++)
        if (!fr_builtin_find(vehicles[i])) {
            fr_error_set(&err, FR_ERR_USAGE, "-v %s: no such built-in vehicle", vehicles[i]);
            return fr_cli_fail(&err);
        }
    fr_check_options o = {
        .manifest_path = fr_args_value(&a, "manifest"),
        .baseline_dir = fr_args_value(&a, "baseline"),
        .out_dir = fr_args_value(&a, "output"),
        .vehicles = vehicles,
        .n_vehicles = (size_t)n_vehicles,
        .update = fr_args_has(&a, "update"),
        .log = stdout,
    };
    int mismatches = fr_check_run(&o, &err);
    if (mismatches < 0)
        return fr_cli_fail(&err);
    return mismatches == 0 ? FR_EXIT_OK : FR_EXIT_FAILURE;
}
