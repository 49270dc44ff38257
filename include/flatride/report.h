/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/report.h - the report assembler: a vehicle -> a course-style HTML report or slide
 * deck with every figure, table and worked number.
 *
 *     fr_report_options o = {.vehicle = v, .template_name = "report", .output_dir = "out/report"};
 *     fr_error err = {0};
 *     if (fr_report_build(&o, &err) != FR_OK) { fprintf(stderr, "flatride: %s\n", err.message); }
 *
 * Output (DIR = output_dir):
 *   DIR/index.html       the page (report: one long page; slides: one 16:9 page per item)
 *   DIR/figures/NAME.png every figure of the catalogue that applies to the vehicle (NAME.svg
 *                        with figures = FR_REPORT_FIGURES_SVG: vector, the same chart, so a
 *                        page printed to PDF keeps its figures sharp at any zoom)
 *   DIR/data/NAME.csv    the data behind each figure and table
 *   DIR/manifest.json    {"files": [{"path": ..., "sha256": ..., "bytes": N}, ...]} sorted
 * With self_contained, DIR holds only index.html (figures and data as base64 data: URIs) and
 * manifest.json.
 *
 * The report is built in a temporary sibling directory (DIR.tmp-XXXXXX) and swapped into place
 * only when complete, so a failed or interrupted run leaves the previous report intact. An
 * existing DIR is replaced only when it is empty or a previous report (has manifest.json);
 * anything else is refused, so `-o ~` cannot wipe a directory. Every file name is generated
 * from catalogue names ([a-z0-9-]), so nothing is written outside DIR.
 *
 * Every string from the vehicle file is HTML-escaped by the templates. The date in the footer
 * is SOURCE_DATE_EPOCH (UTC, YYYY-MM-DD) when set, else today (UTC): with a fixed
 * SOURCE_DATE_EPOCH two runs give byte-identical files.
 */
#ifndef FLATRIDE_REPORT_H
#define FLATRIDE_REPORT_H

#include <stdbool.h>
#include <stdio.h>
#include <stddef.h>

#include "flatride/status.h"
#include "flatride/strbuf.h"

typedef struct fr_vehicle fr_vehicle; /* flatride/vehicle.h */

/* Time per stage of the last build, for benchmarks (milliseconds, monotonic clock). */
typedef struct fr_report_stats {
    size_t n_figures, n_tables;    /* items in the report */
    size_t n_left_out;             /* items whose inputs the vehicle lacks */
    double setup_ms;               /* renderer (GL context, shaders, fonts) */
    double compute_ms;             /* catalogue builds: model + chart description + data */
    double render_ms;              /* layout + drawing */
    double encode_ms;              /* PNG (or SVG) encoding and file writes of figures */
    double data_ms;                /* CSV exports of every item and their file writes */
    double html_ms;                /* context, templates, index.html, manifest, swap */
} fr_report_stats;

typedef enum fr_report_figures {
    FR_REPORT_FIGURES_PNG = 0,    /* OSMesa PNGs (the default) */
    FR_REPORT_FIGURES_SVG         /* SVG through cairo (vector.h) */
} fr_report_figures;

/* Who reads the report. Course: slide references, the course's formulas beside the model's,
 * the errata appendix (the default for the built-in course vehicles). Review: the vehicle's
 * results and verdicts, no slide numbers, an erratum only as a footnote where a course formula
 * is used (the default for vehicle files). */
typedef enum fr_report_profile {
    FR_REPORT_PROFILE_AUTO,   /* course for built-in vehicles, review for files */
    FR_REPORT_PROFILE_COURSE,
    FR_REPORT_PROFILE_REVIEW,
} fr_report_profile;

typedef struct fr_report_options {
    const fr_vehicle *vehicle;     /* required; not modified */
    const char *template_name;     /* "report" (default when NULL) or "slides" */
    const char *templates_dir;     /* NULL = fr_data_dir()/templates */
    const char *fonts_dir;         /* NULL = the renderer's default (fr_data_dir()/fonts) */
    const char *output_dir;        /* NULL = "out/report" */
    bool self_contained;           /* one HTML file with data: URIs */
    /* With self_contained: the page goes to this stream instead of into output_dir, which
     * only names the build (output_dir.tmp-XXXXXX, removed at the end; one a killed run
     * left is removed by the next run with the same output_dir). */
    FILE *page_stream;
    fr_report_figures figures;     /* file format of the figures */
    bool quiet;                    /* no messages on stderr */
    /* NULL, or called on the calling thread with the items (figures and tables) built so far
     * and their total, and once more at the end with done == total (0 of 0 for a selection
     * with no item); the caller decides where and whether it shows: flatride's rule is a
     * terminal, or --progress, never --quiet. */
    void (*progress)(void *ctx, size_t done, size_t total);
    void *progress_ctx;
    /* sha256 (hex) of the input file for the footer; NULL = sha256 of the vehicle as an INI
     * file (fr_vehicle_write_ini), which is what a built-in vehicle's text gives. */
    const char *input_sha256;
    const char *date;              /* "YYYY-MM-DD"; NULL = SOURCE_DATE_EPOCH or today */
    fr_report_stats *stats;        /* filled when non-NULL */
    fr_report_profile profile;     /* FR_REPORT_PROFILE_AUTO (0) by default */
    /* Comma-separated section ids to keep (NULL = all) and to leave out (NULL = none):
     * params, quarter, shock, holding, trans, road, imbalance, pitch, olley, modes, step,
     * lmv, other. An unknown id is FR_ERR_USAGE. */
    const char *sections;
    const char *skip_sections;
    /* Threads computing the items' models ahead of drawing, and as many encoding and writing
     * the files (1..8; 0: two). The bytes written are the same for every number. */
    size_t n_jobs;
} fr_report_options;

/* The section ids in report order, NULL-terminated (for --sections and its help). */
const char *const *fr_report_section_ids(void);

/* Build the report. Errors: FR_ERR_USAGE (no vehicle, unknown template name, an output
 * directory that is not a report), FR_ERR_TEMPLATE (template:line: problem), the renderer's
 * and catalogue's errors, FR_ERR_IO. Items whose inputs the vehicle lacks are left out with a
 * note in the report, not an error. */
fr_status fr_report_build(const fr_report_options *opts, fr_error *err);

/* ---- pieces the report is made of (also used by tests) ---- */

/* Standard base64 (RFC 4648, with padding) of n_bytes appended to out. */
void fr_base64_append(fr_strbuf *out, const void *data, size_t n_bytes);

/* "YYYY-MM-DD" (UTC) for SOURCE_DATE_EPOCH when set and valid, else for now. An invalid
 * SOURCE_DATE_EPOCH (not a non-negative integer) is FR_ERR_INPUT. */
fr_status fr_report_date(char buf[11], fr_error *err);

/* The errata of the course material that a report can cite. */
typedef struct fr_erratum {
    const char *section;  /* report section id it belongs to ("pitch", "quarter", ...) */
    const char *source;   /* "Wiegand slides, slide 101" */
    const char *course;   /* what the course says */
    const char *correct;  /* what is right */
    const char *why;      /* one sentence */
    bool formula;         /* a course formula every report applies, corrected (the review
                             profile's footnotes); false: a number of one source's car */
    const char *review;   /* the review profile's footnote: the correction in words that hold
                             for any vehicle (no number of the course's cars); NULL: none */
} fr_erratum;
size_t fr_errata_count(void);
const fr_erratum *fr_erratum_at(size_t i);

#endif
