/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The run's results for machines: JUnit XML (one testcase per figure, what every CI system's
 * test tab reads) and JSON (one object per figure keyed by its id, in the spirit of
 * pytest-mpl's --mpl-generate-summary=json). Both come from the same results and counts as the
 * terminal line and the page (summary.c), so they never disagree.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_private.h"
#include "flatride/numfmt.h"

const char *fr_check_verdict_name(fr_check_verdict v)
{
    switch (v) {
    case FR_VERDICT_MATCH: return "match";
    case FR_VERDICT_MISMATCH: return "MISMATCH";
    case FR_VERDICT_FAILED: return "FAILED";
    case FR_VERDICT_UNCHECKED: return "pixels not compared";
    case FR_VERDICT_UPDATED: return "updated";
    case FR_VERDICT_INPUT_CHANGED: return "input changed";
    }
    return "?";
}

/* passed / failed / error / skipped, as JUnit and pytest name them. Not compared is a failure
 * under --strict (the run fails on it) and skipped otherwise: never passed. */
static const char *status_of(const fr_check_result *r, bool strict)
{
    switch (r->verdict) {
    case FR_VERDICT_MATCH:
    case FR_VERDICT_UPDATED: return "passed";
    case FR_VERDICT_UNCHECKED: return strict ? "failed" : "skipped";
    case FR_VERDICT_FAILED: return "error";
    case FR_VERDICT_MISMATCH:
    case FR_VERDICT_INPUT_CHANGED: return "failed";
    }
    return "error";
}

/* The figure's id: its check-list line, else FIGURE/VEHICLE. */
static void result_id(const fr_check_result *r, char *out, size_t cap)
{
    if (r->invocation[0])
        snprintf(out, cap, "%s", r->invocation);
    else
        snprintf(out, cap, "%s/%s", r->figure, r->vehicle);
}

/* out_dir/file, or "" when file is "". */
static void out_path(char *dst, size_t cap, const char *out_dir, const char *file)
{
    if (file[0])
        snprintf(dst, cap, "%s/%s", out_dir, file);
    else
        dst[0] = '\0';
}

fr_status fr_check_junit_format(const fr_check_report *rep, fr_strbuf *out)
{
    size_t n_fail = 0, n_err = 0, n_skip = 0;
    for (size_t i = 0; i < rep->n_results; i++) {
        const char *s = status_of(&rep->results[i], rep->strict);
        n_fail += strcmp(s, "failed") == 0;
        n_err += strcmp(s, "error") == 0;
        n_skip += strcmp(s, "skipped") == 0;
    }
    char summary[512];
    fr_check_summary_text(rep->counts, summary, sizeof summary);
    fr_strbuf_append(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fr_strbuf_appendf(out,
                      "<testsuites name=\"flatride check\" tests=\"%zu\" failures=\"%zu\" "
                      "errors=\"%zu\" skipped=\"%zu\">\n",
                      rep->n_results, n_fail, n_err, n_skip);
    fr_strbuf_append(out, "  <testsuite name=\"");
    fr_strbuf_append_xml(out, rep->manifest_path);
    fr_strbuf_appendf(out, "\" tests=\"%zu\" failures=\"%zu\" errors=\"%zu\" skipped=\"%zu\">\n",
                      rep->n_results, n_fail, n_err, n_skip);
    fr_strbuf_append(out, "    <properties>\n      <property name=\"summary\" value=\"");
    fr_strbuf_append_xml(out, summary);
    fr_strbuf_append(out, "\"/>\n      <property name=\"renderer\" value=\"");
    fr_strbuf_append_xml(out, rep->renderer_fingerprint);
    fr_strbuf_append(out, "\"/>\n    </properties>\n");
    for (size_t i = 0; i < rep->n_results; i++) {
        const fr_check_result *r = &rep->results[i];
        char id[FR_CHECK_FILE_MAX + 8];
        result_id(r, id, sizeof id);
        fr_strbuf_append(out, "    <testcase classname=\"flatride.check.");
        fr_strbuf_append_xml(out, r->figure);
        fr_strbuf_append(out, "\" name=\"");
        fr_strbuf_append_xml(out, id);
        fr_strbuf_append(out, "\"");
        if (r->where[0]) {
            const char *colon = strrchr(r->where, ':');
            fr_strbuf_append(out, " file=\"");
            char file[FR_CHECK_FILE_MAX];
            snprintf(file, sizeof file, "%.*s", colon ? (int)(colon - r->where) : (int)strlen(r->where),
                     r->where);
            fr_strbuf_append_xml(out, file);
            fr_strbuf_append(out, "\"");
            if (colon)
                fr_strbuf_appendf(out, " line=\"%ld\"", strtol(colon + 1, NULL, 10));
        }
        const char *s = status_of(r, rep->strict);
        if (strcmp(s, "passed") == 0) {
            fr_strbuf_append(out, "/>\n");
            continue;
        }
        const char *tag = strcmp(s, "skipped") == 0 ? "skipped"
                          : strcmp(s, "error") == 0 ? "error"
                                                    : "failure";
        fr_strbuf_appendf(out, ">\n      <%s type=\"", tag);
        fr_strbuf_append_xml(out, fr_check_verdict_name(r->verdict));
        fr_strbuf_append(out, "\" message=\"");
        fr_strbuf_append_xml(out, r->message);
        fr_strbuf_append(out, "\">");
        fr_strbuf_append_xml(out, r->message);
        fr_strbuf_append(out, "&#10;diff page: ");
        char page[FR_CHECK_FILE_MAX + 64];
        bool has_block = r->verdict == FR_VERDICT_MISMATCH || r->verdict == FR_VERDICT_FAILED ||
                         r->verdict == FR_VERDICT_INPUT_CHANGED; /* html.c's is_problem */
        if (has_block)
            snprintf(page, sizeof page, "%s/index.html#r%zu", rep->out_dir, i);
        else
            snprintf(page, sizeof page, "%s/index.html", rep->out_dir);
        fr_strbuf_append_xml(out, page);
        char img[2 * FR_CHECK_FILE_MAX];
        const char *names[3] = {r->base_png, r->new_png, r->diff_png};
        const char *labels[3] = {"baseline", "new image", "difference"};
        for (int k = 0; k < 3; k++) {
            out_path(img, sizeof img, rep->out_dir, names[k]);
            if (!img[0])
                continue;
            fr_strbuf_appendf(out, "&#10;%s: ", labels[k]);
            fr_strbuf_append_xml(out, img);
        }
        fr_strbuf_appendf(out, "</%s>\n    </testcase>\n", tag);
    }
    fr_strbuf_append(out, "  </testsuite>\n</testsuites>\n");
    return out->failed ? FR_ERR_NOMEM : FR_OK;
}

static void json_key_string(fr_strbuf *out, const char *key, const char *value, bool comma)
{
    fr_strbuf_appendf(out, "%s\n      \"%s\": ", comma ? "," : "", key);
    if (value && value[0])
        fr_strbuf_append_json_string(out, value);
    else
        fr_strbuf_append(out, "null");
}

static void json_number(fr_strbuf *out, double v)
{
    char buf[64];
    fr_fmt_roundtrip(v, buf, sizeof buf);
    fr_strbuf_append(out, buf);
}

fr_status fr_check_json_format(const fr_check_report *rep, fr_strbuf *out)
{
    const fr_check_counts *c = rep->counts;
    char summary[512];
    fr_check_summary_text(c, summary, sizeof summary);
    fr_strbuf_append(out, "{\n  \"format\": \"flatride-check-results\",\n  \"version\": 1,\n"
                          "  \"manifest\": ");
    fr_strbuf_append_json_string(out, rep->manifest_path);
    fr_strbuf_append(out, ",\n  \"page\": ");
    char page[FR_CHECK_FILE_MAX + 32];
    snprintf(page, sizeof page, "%s/index.html", rep->out_dir);
    fr_strbuf_append_json_string(out, page);
    fr_strbuf_append(out, ",\n  \"renderer\": ");
    fr_strbuf_append_json_string(out, rep->renderer_fingerprint);
    fr_strbuf_append(out, ",\n  \"renderer_differs\": ");
    if (rep->renderer_diff && rep->renderer_diff[0])
        fr_strbuf_append_json_string(out, rep->renderer_diff);
    else
        fr_strbuf_append(out, "null");
    fr_strbuf_append(out, ",\n  \"summary\": ");
    fr_strbuf_append_json_string(out, summary);
    fr_strbuf_appendf(out,
                      ",\n  \"counts\": {\"total\": %zu, \"match\": %zu, \"pixels_not_compared\": "
                      "%zu, \"changed\": %zu, \"input_changed\": %zu, \"failed\": %zu, "
                      "\"not_recorded\": %zu, \"updated\": %zu, \"pixels_compared\": %zu},\n"
                      "  \"figures\": {",
                      c->total, c->match, c->unchecked, c->changed, c->input_changed, c->failed,
                      c->unrecorded, c->updated, c->pixels_compared);
    for (size_t i = 0; i < rep->n_results; i++) {
        const fr_check_result *r = &rep->results[i];
        char id[FR_CHECK_FILE_MAX + 8], img[2 * FR_CHECK_FILE_MAX];
        result_id(r, id, sizeof id);
        fr_strbuf_append(out, i ? ",\n    " : "\n    ");
        fr_strbuf_append_json_string(out, id);
        fr_strbuf_append(out, ": {");
        json_key_string(out, "status", status_of(r, rep->strict), false);
        json_key_string(out, "verdict", fr_check_verdict_name(r->verdict), true);
        json_key_string(out, "status_msg", r->message, true);
        json_key_string(out, "figure", r->figure, true);
        json_key_string(out, "vehicle", r->vehicle, true);
        json_key_string(out, "where", r->where, true);
        fr_strbuf_appendf(out, ",\n      \"width\": %d,\n      \"height\": %d", r->width_px,
                          r->height_px);
        fr_strbuf_appendf(out, ",\n      \"data_changed\": %s,\n      \"display_list_changed\": "
                               "%s,\n      \"pixels_changed\": %s,\n      \"pixels_compared\": %s",
                          r->data_changed ? "true" : "false",
                          r->drawlist_changed ? "true" : "false",
                          r->pixels_changed ? "true" : "false",
                          r->pixels_compared ? "true" : "false");
        out_path(img, sizeof img, rep->out_dir, r->new_png);
        json_key_string(out, "result_image", img, true);
        out_path(img, sizeof img, rep->out_dir, r->base_png);
        json_key_string(out, "baseline_image", img, true);
        out_path(img, sizeof img, rep->out_dir, r->diff_png);
        json_key_string(out, "diff_image", img, true);
        if (r->has_comparison && r->cmp.same_size) {
            fr_strbuf_append(out, ",\n      \"rms\": ");
            json_number(out, r->cmp.rms);
            fr_strbuf_append(out, ",\n      \"ssim\": ");
            json_number(out, r->cmp.ssim);
            fr_strbuf_append(out, ",\n      \"min_window_ssim\": ");
            json_number(out, r->cmp.min_window_ssim);
            fr_strbuf_append(out, ",\n      \"tolerance\": {\"max_rms\": ");
            json_number(out, r->limits.max_rms);
            fr_strbuf_append(out, ", \"min_ssim\": ");
            json_number(out, r->limits.min_ssim);
            fr_strbuf_append(out, ", \"min_window_ssim\": ");
            json_number(out, r->limits.min_window_ssim);
            fr_strbuf_append(out, "}");
        }
        fr_strbuf_append(out, "\n    }");
    }
    fr_strbuf_append(out, rep->n_results ? "\n  }\n}\n" : "}\n}\n");
    return out->failed ? FR_ERR_NOMEM : FR_OK;
}
