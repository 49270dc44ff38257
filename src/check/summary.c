/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The run's counts and its one summary line, shared by the terminal, the page and the
 * machine-readable reports so that they never count differently. A figure counts as a match
 * only when its verdict is a match; "pixels compared" is claimed only for the figures whose
 * pixels were compared (by hash or against a baseline).
 */
#include <stdio.h>
#include <string.h>

#include "check_private.h"

void fr_check_count_results(const fr_check_result *results, size_t n, fr_check_counts *out)
{
    memset(out, 0, sizeof *out);
    out->total = n;
    for (size_t i = 0; i < n; i++) {
        const fr_check_result *r = &results[i];
        if (r->pixels_compared)
            out->pixels_compared++;
        if (r->data_only)
            out->data_only++;
        switch (r->verdict) {
        case FR_VERDICT_MATCH: out->match++; break;
        case FR_VERDICT_UNCHECKED: out->unchecked++; break;
        case FR_VERDICT_FAILED: out->failed++; break;
        case FR_VERDICT_INPUT_CHANGED: out->input_changed++; break;
        case FR_VERDICT_UPDATED: out->updated++; break;
        case FR_VERDICT_MISMATCH:
            if (r->unrecorded)
                out->unrecorded++;
            else
                out->changed++;
            break;
        }
    }
}

/* ", N what" for a non-zero count. */
static void part(char *buf, size_t cap, size_t count, const char *what)
{
    if (!count)
        return;
    size_t n = strlen(buf);
    snprintf(buf + n, cap - n, ", %zu %s", count, what);
}

void fr_check_summary_text(const fr_check_counts *c, char *buf, size_t cap)
{
    size_t problems = c->changed + c->input_changed + c->failed + c->unrecorded;
    if (problems == 0 && c->unchecked == 0 && c->pixels_compared + c->data_only == c->total) {
        snprintf(buf, cap, "%zu of %zu figures match (pixels compared)", c->match, c->total);
        part(buf, cap, c->data_only, "of them data lines (data hash, nothing drawn)");
        return;
    }
    if (problems == 0) {
        /* Figures whose pixels were not compared are said apart, never counted as matches. */
        snprintf(buf, cap,
                 "%zu match, %zu pixels not compared (renderer differs; data and display lists "
                 "judged), 0 mismatched, of %zu figures",
                 c->match, c->unchecked, c->total);
        return;
    }
    snprintf(buf, cap, "%zu of %zu figures match (pixels compared for %zu of %zu)", c->match,
             c->total, c->pixels_compared, c->total - c->data_only);
    part(buf, cap, c->data_only, "data lines");
    part(buf, cap, c->unchecked, "pixels not compared");
    part(buf, cap, c->changed, "changed");
    part(buf, cap, c->input_changed, "input changed");
    part(buf, cap, c->failed, "failed");
    part(buf, cap, c->unrecorded, "not recorded or not listed");
}
