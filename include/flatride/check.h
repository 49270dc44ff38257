/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/check.h - figure checksum regression: image comparison, the golden manifest and
 * the `flatride check` run.
 *
 * Three levels of comparison, strictest first:
 *   1. data hash: sha256 of the figure's dataset at 6 significant digits (series relative to
 *      their scale; fr_check_data_sha256). Must always match: a change in the numbers.
 *      The display-list hash (fr_check_drawlist_sha256) is compared everywhere too.
 *   2. pixel hash: sha256 of the DECODED pixels (fr_check_pixel_sha256), not of the PNG bytes,
 *      so a zlib or libpng change alone does not break it. Compared only when the manifest was
 *      made with the same renderer fingerprint (Mesa, FreeType, libpng, font).
 *   3. tolerance: when the fingerprint differs, the new image is compared with a baseline PNG
 *      by RMS difference and structural similarity (fr_check_compare) against thresholds that
 *      each figure may override (fr_check_thresholds).
 *
 * Images are plain views (fr_check_image): 8-bit RGB, top row first. Nothing here keeps a
 * pointer to a caller's pixels after returning.
 */
#ifndef FLATRIDE_CHECK_H
#define FLATRIDE_CHECK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "flatride/hash.h"
#include "flatride/status.h"

typedef struct fr_dataset fr_dataset; /* flatride/dataset.h */

/* ---------------------------------------------------------------- images and comparison */

/* A read-only view of an 8-bit RGB image, rows top to bottom. */
typedef struct fr_check_image {
    int width_px, height_px;   /* >= 1 each */
    size_t stride_bytes;       /* bytes from the start of one row to the next, >= 3*width_px */
    const uint8_t *rgb;        /* R, G, B per pixel; no alpha */
} fr_check_image;

/* sha256 of the decoded pixels. The hashed message is "flatride-rgb8\n<width> <height>\n"
 * followed by the rows' RGB bytes without padding, so the same picture gives the same hash
 * whatever its stride, PNG encoder or compression. FR_ERR_INPUT for an invalid view. */
fr_status fr_check_pixel_sha256(const fr_check_image *img, char hex[FR_SHA256_HEX],
                                fr_error *err);

/* Pass/fail limits of the tolerance comparison. Defaults (fr_check_thresholds_default):
 *   max_rms 2.0          RMS difference over all channels, in levels of 0-255;
 *   min_ssim 0.99        mean SSIM of the luma (Gaussian 11x11 window, sigma 1.5,
 *                        K1 0.01, K2 0.03, L 255, Wang et al. 2004);
 *   min_window_ssim 0.50 worst single window: catches a line that moved, which barely moves
 *                        the mean of a mostly white chart;
 *   pixel_tolerance 16   a pixel counts as changed (and is marked red in the diff image) when
 *                        one channel differs by more than this many levels; smaller
 *                        differences (anti-aliasing wobble) are marked faintly.
 * An image passes when its size matches and rms <= max_rms, ssim >= min_ssim and
 * min_window_ssim >= min_window_ssim. The changed-pixel count is reported, not judged. */
typedef struct fr_check_thresholds {
    double max_rms;            /* levels, 0-255 */
    double min_ssim;           /* -1..1 */
    double min_window_ssim;    /* -1..1 */
    int pixel_tolerance;       /* levels, 0-255 */
} fr_check_thresholds;

fr_check_thresholds fr_check_thresholds_default(void);

typedef struct fr_check_comparison {
    bool same_size;            /* false: nothing below the sizes is computed, passed is false */
    int baseline_width_px, baseline_height_px; /* the two images' sizes, always filled */
    int new_width_px, new_height_px;
    double rms;                /* RMS difference over all channels, 0-255 */
    double ssim;               /* mean SSIM of the luma, 1 = identical */
    double min_window_ssim;    /* worst window's SSIM */
    int min_window_x_px, min_window_y_px; /* centre of the worst window */
    int max_abs_diff;          /* largest channel difference, 0-255 */
    size_t changed_px;         /* pixels with a channel difference > pixel_tolerance */
    bool passed;               /* judged against the thresholds given */
} fr_check_comparison;

/* Compare new_img with baseline. Symmetric in its two images (except for the diff image).
 * FR_ERR_INPUT for an invalid view, FR_ERR_NOMEM when the work buffers cannot be had; a size
 * mismatch is not an error (same_size = false, passed = false). */
fr_status fr_check_compare(const fr_check_image *baseline, const fr_check_image *new_img,
                           const fr_check_thresholds *limits, fr_check_comparison *out,
                           fr_error *err);

/* Mean SSIM of the luma of two same-size images (also the building block of
 * fr_check_compare). min_window may be NULL. Images smaller than the 11x11 window are judged
 * as one window over the whole image. */
fr_status fr_check_ssim(const fr_check_image *a, const fr_check_image *b, double *mean,
                        double *min_window, fr_error *err);

/* The diff picture of two same-size images into rgb_out (3*width*height bytes, tightly
 * packed): the baseline faded to a light grey, pixels differing by more than
 * pixel_tolerance in strong red (FR_CHECK_DIFF_STRONG) and smaller non-zero differences in
 * pale orange (FR_CHECK_DIFF_FAINT). */
#define FR_CHECK_DIFF_STRONG {230, 0, 40}
#define FR_CHECK_DIFF_FAINT {255, 200, 120}
fr_status fr_check_diff_image(const fr_check_image *baseline, const fr_check_image *new_img,
                              int pixel_tolerance, uint8_t *rgb_out, fr_error *err);

/* ---------------------------------------------------------------- data hash */

/* sha256 of a dataset serialised at the precision the solvers reach, with the names, units
 * and shape: scalars and table numbers at 6 significant digits (fr_fmt_sig: locale-free,
 * "-0" as "0", "nan", "inf"), series values at 6 significant digits of their series' largest
 * magnitude (x and y apart). A build with fused multiply-adds (clang, aarch64) agrees; a
 * change of about 1e-5 of the scale shows. */
fr_status fr_check_data_sha256(const fr_dataset *data, char hex[FR_SHA256_HEX], fr_error *err);

/* ---------------------------------------------------------------- display-list hash */

typedef struct fr_drawlist fr_drawlist; /* flatride/draw.h */

/* sha256 of what a figure asks the renderer to draw: every command in order with its
 * geometry rounded to 1/256 px, colours, stroke styles, clips, and text as its UTF-8 string
 * with font, size, anchor, rotation and position. It depends on no renderer, CPU or
 * rasteriser, so it is compared on every machine (the pixel hash only where the renderer
 * fingerprint matches). FR_ERR_INPUT for NULL or a list in error. */
fr_status fr_check_drawlist_sha256(const fr_drawlist *dl, char hex[FR_SHA256_HEX],
                                   fr_error *err);

/* ---------------------------------------------------------------- the manifest */

/* One entry of tests/golden/figures.json. */
typedef struct fr_check_entry {
    char *figure;                /* catalogue name */
    char *vehicle;               /* vehicle name */
    int width_px, height_px;     /* rendered size */
    char pixel_sha256[FR_SHA256_HEX];
    char data_sha256[FR_SHA256_HEX];
    char drawlist_sha256[FR_SHA256_HEX]; /* "" when the entry has none (older manifests) */
    char *invocation;            /* check lists: the list line (part of the key); NULL for
                                    the catalogue */
    char *input_path;            /* check lists: the vehicle file as written, or NULL */
    char input_sha256[FR_SHA256_HEX]; /* its sha256 ("" without input_path) */
    bool has_thresholds;         /* the entry overrides the default tolerance */
    fr_check_thresholds thresholds;
} fr_check_entry;

typedef struct fr_check_manifest fr_check_manifest;

/* An empty manifest (format version 1, no fingerprint). NULL and err on allocation failure. */
fr_check_manifest *fr_check_manifest_create(fr_error *err);
void fr_check_manifest_destroy(fr_check_manifest *m); /* NULL is a no-op */

/* Read a manifest file; errors name the file (and the entry) that is wrong. */
fr_check_manifest *fr_check_manifest_load(const char *path, fr_error *err);
/* Write atomically: entries sorted by (figure, vehicle), 2-space indent, one key per line,
 * trailing newline, so that a review diff shows exactly the entries that changed. */
fr_status fr_check_manifest_save(const fr_check_manifest *m, const char *path, fr_error *err);

/* The renderer fingerprint the manifest was made with ("" if none). */
const char *fr_check_manifest_fingerprint(const fr_check_manifest *m);
fr_status fr_check_manifest_set_fingerprint(fr_check_manifest *m, const char *fingerprint,
                                            fr_error *err);

size_t fr_check_manifest_count(const fr_check_manifest *m);
/* Entry i in sorted order (0 <= i < count); valid until the manifest changes. */
const fr_check_entry *fr_check_manifest_at(const fr_check_manifest *m, size_t i);
/* NULL when absent. find looks up catalogue entries (no invocation); find_case the entry of
 * one check-list line (invocation NULL = find). */
const fr_check_entry *fr_check_manifest_find(const fr_check_manifest *m, const char *figure,
                                             const char *vehicle);
const fr_check_entry *fr_check_manifest_find_case(const fr_check_manifest *m,
                                                  const char *figure, const char *vehicle,
                                                  const char *invocation);
/* Insert or replace the entry for (e->figure, e->vehicle, e->invocation); the strings are
 * copied. */
fr_status fr_check_manifest_put(fr_check_manifest *m, const fr_check_entry *e, fr_error *err);

/* ---------------------------------------------------------------- `flatride check` */

typedef struct fr_vehicle fr_vehicle;       /* flatride/vehicle.h */
typedef struct fr_figure_def fr_figure_def; /* flatride/figures.h */

/* One line of a user's check list (`flatride check --list FILE`): a figure invocation as in
 * `flatride batch`. The caller parses the line and owns everything pointed to. */
typedef enum fr_check_output {
    FR_CHECK_PNG = 0,                /* the figure as a PNG (OSMesa) */
    FR_CHECK_SVG,                    /* as SVG (cairo): display list + vector file + its PNG */
    FR_CHECK_PDF,                    /* as PDF, likewise */
    FR_CHECK_DATA                    /* a `data` line: the data hash alone, nothing drawn */
} fr_check_output;

enum { FR_CHECK_MAX_VEHICLES = 8 };

typedef struct fr_check_case {
    const fr_figure_def *def;        /* the figure (or, for a data line, the table) */
    const fr_vehicle *vehicle;       /* with the line's --set overrides applied; the first of
                                        vehicles[] when the line compares several */
    fr_check_output output;          /* what the line writes: its -o extension or --format */
    const fr_vehicle *const *vehicles; /* n_vehicles >= 2: several -v, one figure (overlaid or
                                        stacked) or one export of them all; else NULL */
    const char *const *vehicle_names; /* their names in legends */
    size_t n_vehicles;
    int width_lpx, height_lpx;       /* logical size; 0 = the figure's standard size */
    double scale;                    /* 0 = 1 */
    const struct fr_chart_typeset *typeset; /* --size/--font-size/--legend/--no-title's type, or
                                        NULL for the figure's own (owned by the case) */
    const char *invocation;          /* the line, normalised: its key in the manifest */
    const char *where;               /* "checks.txt:3", for messages */
    const char *input_path;          /* the vehicle file as written in the line, or NULL;
                                        several: joined by ", " */
    char input_sha256[FR_SHA256_HEX]; /* sha256 of that file ("" without one); several: the
                                        sha256 of their sha256s, one a line */
} fr_check_case;

typedef struct fr_check_options {
    const char *manifest_path;     /* NULL = FR_CHECK_DEFAULT_MANIFEST */
    const char *baseline_dir;      /* NULL = none. Baseline PNGs named <figure>--<vehicle>.png;
                                      with update, the new images are written there */
    const char *out_dir;           /* NULL = FR_CHECK_DEFAULT_OUT_DIR; gets index.html */
    const char *const *vehicles;   /* n_vehicles vehicle names or files; NULL/0 = all built-ins */
    size_t n_vehicles;
    const fr_check_case *cases;    /* n_cases > 0: check these (a check list) instead of the
                                      catalogue; vehicles is then ignored and the manifest
                                      is the list's own */
    size_t n_cases;
    bool update;                   /* rewrite the manifest from this run */
    bool strict;                   /* CI: a figure whose pixels were not compared (another
                                      renderer, no baseline) fails the run */
    const char *const *select;     /* n_select patterns (check -k): only figures whose id
                                      (FIGURE/VEHICLE, or the check-list line) contains one,
                                      or matches it as a glob (*?[); NULL/0 = all */
    size_t n_select;
    const char *junit_path;        /* NULL, or the JUnit XML of the results goes there */
    const char *json_path;         /* NULL, or the JSON of the results goes there */
    FILE *timing_log;              /* NULL, or gets the display-list hashing time */
    FILE *log;                     /* result lines (mismatches, fingerprint); NULL = stdout */
    /* NULL, or called on the calling thread after each catalogue figure (each list line with
     * cases) with the figures done and their total. */
    void (*progress)(void *ctx, size_t done, size_t total);
    void *progress_ctx;
    /* Threads encoding and writing the images while the next figure is drawn (1..8; 0: one).
     * The files, the page and the results are the same for every number. */
    size_t n_jobs;
} fr_check_options;

#define FR_CHECK_DEFAULT_MANIFEST "tests/golden/figures.json"
#define FR_CHECK_DEFAULT_OUT_DIR "out/check"

/* Render every catalogue figure (FR_ITEM_FIGURE) for every vehicle it applies to, at its
 * standard size (or the cases of a check list: PNG, SVG and PDF lines are drawn as PNG from
 * their display list, the vector file written beside the page; data lines are computed, not
 * drawn), with one renderer; compare with the manifest; write out_dir/index.html (and the
 * JUnit and JSON reports when asked).
 * Writes one line per mismatch to opts->log ("FIGURE (VEHICLE): data changed" or
 * "...: pixels changed, data unchanged"), preceded by a fingerprint line when the
 * renderer differs from the manifest's.
 * Judging: the data hash and (when recorded) the display-list hash always; the pixel hash
 * when the fingerprint matches, else the tolerance comparison against a baseline PNG; else
 * the pixels are "not compared", which the summary says apart and never counts as a match.
 * A baseline directory given without update must exist and hold PNGs. An update takes the
 * manifest's lock (its directory, flock): a second concurrent update fails at once.
 * Returns the number of mismatches (0 = all match; with update, 0 unless writing failed;
 * with strict, figures whose pixels were not compared count too), or -1 when the run itself
 * failed (unreadable manifest, renderer unavailable, unwritable output, missing baseline,
 * another update running); err then says why. */
int fr_check_run(const fr_check_options *opts, fr_error *err);

#endif
