/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared between the files of src/check/ only. */
#ifndef FLATRIDE_CHECK_PRIVATE_H
#define FLATRIDE_CHECK_PRIVATE_H

#include "flatride/check.h"
#include "flatride/strbuf.h"

/* FR_OK when img is a usable view (non-NULL pixels, sizes >= 1 and <= 65535, stride large
 * enough); otherwise FR_ERR_INPUT naming `what`. */
fr_status fr_check_image_valid(const fr_check_image *img, const char *what, fr_error *err);

/* Luma of one RGB pixel (ITU-R BT.601 weights, as in the reference SSIM code). */
static inline double fr_check_luma(const uint8_t *px)
{
    return 0.299 * px[0] + 0.587 * px[1] + 0.114 * px[2];
}

/* fr_check_ssim that also gives the centre of the worst window (min_x, min_y may be NULL). */
fr_status fr_check_ssim_at(const fr_check_image *a, const fr_check_image *b, double *mean,
                           double *min_window, int *min_x, int *min_y, fr_error *err);

/* A manifest from memory (text need not be NUL-terminated); path names it in messages. */
fr_check_manifest *fr_check_manifest_parse(const char *text, size_t len, const char *path,
                                           fr_error *err);

/* The manifest text exactly as fr_check_manifest_save writes it (appended to sb). */

fr_status fr_check_manifest_format(const fr_check_manifest *m, fr_strbuf *sb);

/* Take the exclusive lock of a manifest update (its directory, flock, non-blocking): FR_OK
 * and *fd_out to close when done, or an error saying another update is running. */
fr_status fr_check_lock_manifest(const char *manifest_path, int *fd_out, fr_error *err);

typedef struct fr_renderer fr_renderer; /* flatride/render.h */

/* The fingerprint a manifest records: fr_renderer_fingerprint plus "; probe <16 hex>", the
 * pixel hash of a small render with every kind of primitive (fingerprint.c). */
enum { FR_CHECK_FINGERPRINT_MAX = 1200 };
fr_status fr_check_fingerprint(fr_renderer *r, char *out, size_t cap, fr_error *err);

/* ---- the run's per-figure results, shared by run.c and html.c ---- */

typedef enum fr_check_verdict {
    FR_VERDICT_MATCH,      /* hashes (or tolerance) agree */
    FR_VERDICT_MISMATCH,   /* data or pixels changed */
    FR_VERDICT_FAILED,     /* the figure could not be built or rendered */
    FR_VERDICT_UNCHECKED,  /* data (and display list) match; pixels not compared (other
                              renderer, no baseline): never counted as a match */
    FR_VERDICT_UPDATED,    /* --update: recorded */
    FR_VERDICT_INPUT_CHANGED /* check list: the vehicle file differs from the recorded one */
} fr_check_verdict;

enum { FR_CHECK_NAME_MAX = 128, FR_CHECK_FILE_MAX = 300 };

typedef struct fr_check_result {
    char figure[FR_CHECK_NAME_MAX];
    char vehicle[FR_CHECK_NAME_MAX];
    char where[FR_CHECK_FILE_MAX];      /* check list: "checks.txt:3", else "" */
    char invocation[FR_CHECK_FILE_MAX]; /* check list: the line, else "" */
    fr_check_verdict verdict;
    char message[FR_ERROR_MESSAGE_MAX]; /* one line: what changed or why it failed */
    bool data_changed, pixels_changed, drawlist_changed;
    bool pixels_compared;               /* by hash or by tolerance against a baseline */
    bool drawlist_compared;             /* the manifest entry had a display-list hash */
    bool unrecorded;                    /* a mismatch because the manifest or the list lacks
                                           the figure (nothing was compared) */
    int width_px, height_px;
    bool has_comparison;                /* cmp holds tolerance numbers */
    fr_check_comparison cmp;
    fr_check_thresholds limits;         /* the limits cmp was judged by */
    char new_png[FR_CHECK_FILE_MAX];    /* file names inside out_dir, "" when absent */
    char base_png[FR_CHECK_FILE_MAX];
    char diff_png[FR_CHECK_FILE_MAX];
    char new_vector[FR_CHECK_FILE_MAX]; /* an SVG or PDF line: its file, else "" */
    bool data_only;                     /* a data line: the data hash alone */
} fr_check_result;

typedef struct fr_check_page {
    const char *manifest_path;
    const char *manifest_fingerprint;   /* "" when none */
    const char *renderer_fingerprint;
    const char *baseline_dir;           /* NULL when none */
    bool update;
    const fr_check_result *results;
    size_t n_results;
    size_t n_mismatch;
    size_t n_unchecked;                 /* pixels not compared */
} fr_check_page;

/* What a run found, counted once for every report of it (summary.c). */
typedef struct fr_check_counts {
    size_t total;
    size_t match;            /* verdict match */
    size_t unchecked;        /* data and display list match, pixels not compared */
    size_t changed;          /* data, display list or pixels changed */
    size_t input_changed;    /* a check list's vehicle file was edited */
    size_t failed;           /* could not be drawn */
    size_t unrecorded;       /* not in the manifest, or not in the check list */
    size_t updated;          /* --update */
    size_t pixels_compared;  /* by hash or against a baseline, whatever the verdict */
    size_t data_only;        /* data lines: no pixels to compare */
} fr_check_counts;

void fr_check_count_results(const fr_check_result *results, size_t n, fr_check_counts *out);
/* "3 of 4 figures match (pixels compared)" or, when not all is well, the breakdown. */
void fr_check_summary_text(const fr_check_counts *c, char *buf, size_t cap);

/* The components of two renderer fingerprints that differ, e.g. "Mesa 22.3.6 vs 23.2.1;
 * probe 437a5e337d6033e1 vs 0b1c...": each differing word after the word before it. */
void fr_check_fingerprint_diff(const char *recorded, const char *current, char *out,
                               size_t cap);

/* What the machine-readable reports are made from. */
typedef struct fr_check_report {
    const char *manifest_path;
    const char *out_dir;               /* where the page and images are */
    const char *renderer_fingerprint;
    const char *renderer_diff;         /* fr_check_fingerprint_diff, or NULL when the same */
    bool strict;                       /* pixels not compared is then a failure */
    const fr_check_result *results;
    size_t n_results;
    const fr_check_counts *counts;
} fr_check_report;

/* The verdict as a word ("match", "MISMATCH", "input changed", ...). */
const char *fr_check_verdict_name(fr_check_verdict v);
/* JUnit XML: one testcase per result; failures carry the verdict, the message and the paths
 * of the diff page and images. */
fr_status fr_check_junit_format(const fr_check_report *rep, fr_strbuf *out);
/* JSON: {"format": "flatride-check-results", ..., "figures": {ID: {"status", "verdict",
 * "status_msg", ..., "result_image", "baseline_image", "diff_image", "rms"?}}}. */
fr_status fr_check_json_format(const fr_check_report *rep, fr_strbuf *out);

/* The report page as HTML (self-contained, relative links, all text escaped). */
fr_status fr_check_page_html(const fr_check_page *page, fr_strbuf *out);

/* Append text with &, <, >, " and ' escaped. */
void fr_check_html_escape(fr_strbuf *out, const char *text);

#endif
