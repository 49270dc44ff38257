/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * out/check/index.html: one self-contained page (inline CSS, no script, relative links) that
 * works when opened from a CI artifact. Mismatches come first, each with the baseline, the
 * new image and the diff picture side by side and the comparison numbers; every text that
 * came from outside (names, messages, fingerprints) is escaped. Verdicts are words, their
 * colour only repeats them; the list of all figures scrolls sideways in a box the keyboard
 * reaches on a narrow screen.
 */
#include <string.h>

#include "check_private.h"
#include "flatride/numfmt.h"

void fr_check_html_escape(fr_strbuf *out, const char *text)
{
    fr_strbuf_append_html(out, text);
}

static const char *verdict_word(fr_check_verdict v)
{
    return fr_check_verdict_name(v);
}

static const char *verdict_class(fr_check_verdict v)
{
    switch (v) {
    case FR_VERDICT_MATCH: return "ok";
    case FR_VERDICT_UPDATED: return "ok";
    case FR_VERDICT_UNCHECKED: return "warn";
    default: return "bad";
    }
}

static void number(fr_strbuf *out, double v, int sig)
{
    char buf[64];
    fr_fmt_sig(v, sig, buf, sizeof buf);
    fr_strbuf_append(out, buf);
}

static void figure_img(fr_strbuf *out, const char *file, const char *caption)
{
    fr_strbuf_append(out, "<figure>");
    if (file[0]) {
        fr_strbuf_append(out, "<a href=\"");
        fr_check_html_escape(out, file);
        fr_strbuf_append(out, "\"><img src=\"");
        fr_check_html_escape(out, file);
        fr_strbuf_append(out, "\" alt=\"");
        fr_check_html_escape(out, caption);
        fr_strbuf_append(out, "\"></a>");
    } else {
        fr_strbuf_append(out, "<div class=\"none\">none</div>");
    }
    fr_strbuf_append(out, "<figcaption>");
    fr_check_html_escape(out, caption);
    fr_strbuf_append(out, "</figcaption></figure>");
}

static void comparison_table(fr_strbuf *out, const fr_check_result *r)
{
    const fr_check_comparison *c = &r->cmp;
    if (!c->same_size) { /* nothing was measured: the sizes are the difference */
        fr_strbuf_appendf(out, "<p>Not compared: the baseline image is %dx%d, the new image "
                               "%dx%d.</p>",
                          c->baseline_width_px, c->baseline_height_px, c->new_width_px,
                          c->new_height_px);
        return;
    }
    fr_strbuf_append(out, "<table class=\"nums\"><tr><th>measure</th><th>value</th>"
                          "<th>limit</th></tr>");
    fr_strbuf_append(out, "<tr><td>RMS difference (0-255)</td><td>");
    number(out, c->rms, 4);
    fr_strbuf_append(out, "</td><td>&le; ");
    number(out, r->limits.max_rms, 4);
    fr_strbuf_append(out, "</td></tr><tr><td>mean SSIM</td><td>");
    number(out, c->ssim, 6);
    fr_strbuf_append(out, "</td><td>&ge; ");
    number(out, r->limits.min_ssim, 6);
    fr_strbuf_append(out, "</td></tr><tr><td>worst-window SSIM</td><td>");
    number(out, c->min_window_ssim, 4);
    fr_strbuf_appendf(out, " at (%d, %d)", c->min_window_x_px, c->min_window_y_px);
    fr_strbuf_append(out, "</td><td>&ge; ");
    number(out, r->limits.min_window_ssim, 4);
    fr_strbuf_appendf(out, "</td></tr><tr><td>changed pixels (&gt; %d levels)</td><td>%zu</td>"
                           "<td>reported</td></tr>",
                      r->limits.pixel_tolerance, c->changed_px);
    fr_strbuf_appendf(out, "<tr><td>largest channel difference</td><td>%d</td><td>reported</td>"
                           "</tr></table>",
                      c->max_abs_diff);
}

static void result_block(fr_strbuf *out, const fr_check_result *r, size_t index)
{
    /* r<index>: the anchor the JUnit and JSON reports point at */
    fr_strbuf_appendf(out, "<section class=\"result\" id=\"r%zu\"><h2>", index);
    fr_check_html_escape(out, r->figure);
    fr_strbuf_append(out, " <span class=\"veh\">(");
    fr_check_html_escape(out, r->vehicle);
    fr_strbuf_appendf(out, ")</span> <span class=\"%s\">", verdict_class(r->verdict));
    fr_check_html_escape(out, verdict_word(r->verdict));
    fr_strbuf_append(out, "</span></h2><p>");
    if (r->invocation[0]) {
        fr_strbuf_append(out, "<code>");
        fr_check_html_escape(out, r->where);
        fr_strbuf_append(out, ": ");
        fr_check_html_escape(out, r->invocation);
        fr_strbuf_append(out, "</code><br>");
    }
    fr_check_html_escape(out, r->message);
    fr_strbuf_append(out, "</p>");
    if (r->has_comparison)
        comparison_table(out, r);
    if (!r->data_only) { /* a data line draws nothing */
        fr_strbuf_append(out, "<div class=\"imgs\">");
        figure_img(out, r->base_png, "baseline");
        figure_img(out, r->new_png, "new");
        figure_img(out, r->diff_png, "difference (red: changed, orange: small)");
        fr_strbuf_append(out, "</div>");
    }
    if (r->new_vector[0]) {
        fr_strbuf_append(out, "<p>The line's vector file (the new image is its display list "
                              "drawn as PNG): <a href=\"");
        fr_check_html_escape(out, r->new_vector);
        fr_strbuf_append(out, "\">");
        fr_check_html_escape(out, r->new_vector);
        fr_strbuf_append(out, "</a></p>");
    }
    fr_strbuf_append(out, "</section>\n");
}

static void summary_row(fr_strbuf *out, const fr_check_result *r)
{
    fr_strbuf_appendf(out, "<tr class=\"%s\"><td>", verdict_class(r->verdict));
    fr_check_html_escape(out, r->figure);
    fr_strbuf_append(out, "</td><td>");
    fr_check_html_escape(out, r->vehicle);
    if (r->invocation[0]) {
        fr_strbuf_append(out, "<br><code>");
        fr_check_html_escape(out, r->invocation);
        fr_strbuf_append(out, "</code>");
    }
    fr_strbuf_appendf(out, "</td><td>%dx%d</td><td>", r->width_px, r->height_px);
    fr_check_html_escape(out, verdict_word(r->verdict));
    fr_strbuf_append(out, "</td><td>");
    fr_check_html_escape(out, r->message);
    fr_strbuf_append(out, "</td><td>");
    if (r->new_png[0]) {
        /* the picture is the link's only content: its text names the link */
        fr_strbuf_append(out, "<a href=\"");
        fr_check_html_escape(out, r->new_png);
        fr_strbuf_append(out, "\"><img class=\"thumb\" src=\"");
        fr_check_html_escape(out, r->new_png);
        fr_strbuf_append(out, "\" alt=\"");
        fr_check_html_escape(out, r->figure);
        fr_strbuf_append(out, " (");
        fr_check_html_escape(out, r->vehicle);
        fr_strbuf_append(out, "), new image\"></a>");
    }
    fr_strbuf_append(out, "</td></tr>\n");
}

static bool is_problem(fr_check_verdict v)
{
    return v == FR_VERDICT_MISMATCH || v == FR_VERDICT_FAILED || v == FR_VERDICT_INPUT_CHANGED;
}

fr_status fr_check_page_html(const fr_check_page *page, fr_strbuf *out)
{
    fr_strbuf_append(out,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
        "<title>flatride check</title>\n<style>\n"
        "body{font-family:sans-serif;margin:1.5em;color:#222}\n"
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;"
        "text-align:left;vertical-align:top}\n"
        ".ok{color:#05651f}.warn{color:#8a5a00}.bad{color:#b00020;font-weight:bold}\n"
        "tr.bad td{background:#fde8eb}.thumb{height:60px}\n"
        ".imgs{display:flex;flex-wrap:wrap;gap:12px}figure{margin:0}"
        "figure img{width:min(480px,30vw);border:1px solid #999}\n"
        ".none{width:min(480px,30vw);height:300px;border:1px dashed #999;display:flex;"
        "align-items:center;justify-content:center;color:#595959}\n"
        ".veh{font-weight:normal}code{word-break:break-all}\n"
        ".scroll{overflow-x:auto}[tabindex]:focus-visible{outline:2px solid #0b5cad}\n"
        "</style></head><body>\n<main>\n<h1>flatride check</h1>\n");
    size_t n_ok = 0, n_match = 0;
    for (size_t i = 0; i < page->n_results; i++) {
        if (!is_problem(page->results[i].verdict))
            n_ok++;
        if (page->results[i].verdict == FR_VERDICT_MATCH)
            n_match++;
    }
    fr_strbuf_append(out, "<p>");
    if (page->update)
        fr_strbuf_appendf(out, "Manifest updated: %zu figures recorded", n_ok);
    else if (page->n_mismatch == 0 && page->n_unchecked == 0)
        fr_strbuf_appendf(out, "<span class=\"ok\">All %zu figures match.</span>", n_ok);
    else if (page->n_mismatch == 0)
        /* Not compared is not a match: said apart, never counted with the matches. */
        fr_strbuf_appendf(out,
                          "<span class=\"ok\">%zu figures match</span>; <span class=\"warn\">"
                          "%zu pixels not compared (renderer differs; data and display lists "
                          "judged)</span>.",
                          n_match, page->n_unchecked);
    else {
        fr_check_counts counts;
        char summary[512];
        fr_check_count_results(page->results, page->n_results, &counts);
        fr_check_summary_text(&counts, summary, sizeof summary);
        fr_strbuf_appendf(out, "<span class=\"bad\">%zu of %zu figures do not match.</span> ",
                          page->n_mismatch, page->n_results);
        fr_check_html_escape(out, summary);
        fr_strbuf_append(out, ".");
    }
    fr_strbuf_append(out, "</p>\n<table><tr><td>manifest</td><td><code>");
    fr_check_html_escape(out, page->manifest_path);
    fr_strbuf_append(out, "</code></td></tr>\n<tr><td>renderer</td><td><code>");
    fr_check_html_escape(out, page->renderer_fingerprint);
    fr_strbuf_append(out, "</code></td></tr>\n");
    bool differs = !page->update &&
                   strcmp(page->manifest_fingerprint, page->renderer_fingerprint) != 0;
    if (differs) {
        char what[1024];
        fr_check_fingerprint_diff(page->manifest_fingerprint, page->renderer_fingerprint, what,
                                  sizeof what);
        fr_strbuf_append(out, "<tr><td class=\"warn\">renderer differs in</td><td><code>");
        fr_check_html_escape(out, what); /* in code: long hashes break, the page stays narrow */
        fr_strbuf_append(out, "</code></td></tr>\n");
        fr_strbuf_append(out, "<tr><td class=\"warn\">manifest renderer (differs)</td><td><code>");
        fr_check_html_escape(out, page->manifest_fingerprint);
        fr_strbuf_append(out, "</code></td></tr>\n<tr><td>pixels</td><td>");
        if (page->baseline_dir) {
            fr_strbuf_append(out, "tolerance comparison against <code>");
            fr_check_html_escape(out, page->baseline_dir);
            fr_strbuf_append(out, "</code>");
        } else {
            fr_strbuf_append(out, "not compared (no baseline directory given); the "
                                  "display-list hashes decide");
        }
        fr_strbuf_append(out, "</td></tr>\n");
    }
    fr_strbuf_append(out, "</table>\n");

    if (page->n_mismatch) {
        fr_strbuf_append(out, "<h2>Changes</h2>\n");
        for (size_t i = 0; i < page->n_results; i++)
            if (is_problem(page->results[i].verdict))
                result_block(out, &page->results[i], i);
    }
    fr_strbuf_append(out, "<h2 id=\"all\">All figures</h2>\n<div class=\"scroll\" tabindex=\"0\" "
                          "role=\"region\" aria-labelledby=\"all\">\n<table><tr><th>figure</th>"
                          "<th>vehicle</th><th>size</th><th>result</th><th>detail</th>"
                          "<th>image</th></tr>\n");
    for (size_t i = 0; i < page->n_results; i++)
        summary_row(out, &page->results[i]);
    fr_strbuf_append(out, "</table>\n</div>\n</main>\n</body></html>\n");
    return out->failed ? FR_ERR_NOMEM : FR_OK;
}
