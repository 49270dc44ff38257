/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * `flatride check`: render every catalogue figure for every vehicle it applies to with one
 * renderer, hash pixels and data, judge against the manifest (exact hashes when the renderer
 * fingerprint matches, tolerance against baseline PNGs when it does not), print one line per
 * mismatch and write the HTML page with the images. With update, record instead of judging.
 */
#include <dirent.h>
#include <fnmatch.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "check_private.h"
#include "png_writer.h"
#include "flatride/dataset.h"
#include "flatride/fileio.h"
#include "flatride/figures.h"
#include "flatride/grow.h"
#include "flatride/image.h"
#include "flatride/numfmt.h"
#include "flatride/pipeline.h"
#include "flatride/render.h"
#include "flatride/vector.h"
#include "flatride/vehicle.h"
#include "flatride/draw.h"

typedef struct run_vehicle {
    fr_vehicle *vehicle;
    const char *name; /* fr_vehicle_name */
} run_vehicle;

typedef struct run_ctx {
    const fr_check_options *opts;
    FILE *log;
    const char *manifest_path;
    const char *out_dir;
    fr_renderer *renderer;
    fr_image *img;               /* the figure being drawn (from png's pool) */
    fr_check_png_writer *png;    /* writes the images beside the drawing */
    char baseline_out[4096];     /* update: where the figure's baseline PNG goes ("": none;
                                  * PATH_MAX_BYTES, as join_path writes) */
    fr_vector_writer *vector;    /* made for the first SVG or PDF line */
    fr_check_manifest *old;      /* the committed manifest (empty when updating a new one) */
    bool *old_seen;              /* per old entry: rendered in this run */
    fr_check_manifest *next;     /* update: the manifest being written */
    fr_atomic *next_file;        /* update: its file, opened before any rendering */
    bool same_renderer;
    run_vehicle *vehicles;
    size_t n_vehicles;
    fr_check_result *results;
    size_t n_results, cap_results;
    size_t n_mismatch;
    size_t n_unchecked;          /* figures whose pixels were not compared */
    size_t n_unselected;         /* figures left out by -k */
    int lock_fd;                 /* update: the manifest lock, -1 when none */
    char fingerprint[FR_CHECK_FINGERPRINT_MAX]; /* renderer + probe render */
    double drawlist_hash_ms;     /* total time spent hashing display lists */
    size_t n_drawlist_hashes;
} run_ctx;

/* ---------------------------------------------------------------- small helpers */

static void copy_name(char *dst, size_t cap, const char *src)
{
    snprintf(dst, cap, "%s", src ? src : "");
}

/* File-name stem for a (figure, vehicle) pair: only [A-Za-z0-9._-], never a leading dot, so
 * a hostile name cannot leave the output directory or hide a file. */
static void file_stem(char *dst, size_t cap, const char *figure, const char *vehicle)
{
    char raw[2 * FR_CHECK_NAME_MAX + 4];
    snprintf(raw, sizeof raw, "%s--%s", figure, vehicle);
    size_t n = 0;
    for (const char *p = raw; *p && n + 1 < cap; p++) {
        char c = *p;
        bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '-' || c == '_' || (c == '.' && n > 0);
        dst[n++] = ok ? c : '_';
    }
    dst[n] = '\0';
}

enum { STEM_MAX = 256, PATH_MAX_BYTES = 4096 };

/* dir/file into dst[PATH_MAX_BYTES]; a path that does not fit is an error, never a
 * truncated name that would write somewhere else. */
static fr_status join_path(char *dst, const char *dir, const char *file, fr_error *err)
{
    int n = snprintf(dst, PATH_MAX_BYTES, "%s/%s", dir, file);
    if (n < 0 || n >= PATH_MAX_BYTES)
        return fr_error_set(err, FR_ERR_LIMIT, "%.200s...: path too long", dir);
    return FR_OK;
}

static fr_check_image view_of(const fr_image *img)
{
    fr_check_image v = {img->width_px, img->height_px, img->stride_bytes, img->pixels};
    return v;
}

static fr_check_result *new_result(run_ctx *ctx, const char *figure, const char *vehicle)
{
    if (fr_grow((void **)&ctx->results, &ctx->cap_results, ctx->n_results + 1,
                sizeof *ctx->results, 64) != FR_OK)
        return NULL;
    fr_check_result *r = &ctx->results[ctx->n_results++];
    memset(r, 0, sizeof *r);
    copy_name(r->figure, sizeof r->figure, figure);
    copy_name(r->vehicle, sizeof r->vehicle, vehicle);
    r->limits = fr_check_thresholds_default();
    return r;
}

static void report_problem(run_ctx *ctx, const fr_check_result *r)
{
    ctx->n_mismatch++;
    if (r->where[0])
        fprintf(ctx->log, "%s: %s (%s): %s\n", r->where, r->figure, r->vehicle, r->message);
    else
        fprintf(ctx->log, "%s (%s): %s\n", r->figure, r->vehicle, r->message);
}

/* The manifest entry of a result (catalogue: figure and vehicle; check list: its line). */
static const fr_check_entry *entry_of(const run_ctx *ctx, const fr_check_result *r)
{
    return fr_check_manifest_find_case(ctx->old, r->figure, r->vehicle,
                                       r->invocation[0] ? r->invocation : NULL);
}

static void append_numbers(char *msg, size_t cap, const fr_check_comparison *c)
{
    if (!c->same_size) { /* no numbers were computed: say why */
        size_t n = strlen(msg);
        snprintf(msg + n, cap - n, " (baseline image %dx%d, new image %dx%d: sizes differ)",
                 c->baseline_width_px, c->baseline_height_px, c->new_width_px,
                 c->new_height_px);
        return;
    }
    char rms[32], ssim[32], win[32];
    fr_fmt_sig(c->rms, 3, rms, sizeof rms);
    fr_fmt_sig(c->ssim, 5, ssim, sizeof ssim);
    fr_fmt_sig(c->min_window_ssim, 3, win, sizeof win);
    size_t n = strlen(msg);
    snprintf(msg + n, cap - n, " (rms %s, ssim %s, worst window %s at %d,%d, %zu px changed)",
             rms, ssim, win, c->min_window_x_px, c->min_window_y_px, c->changed_px);
}

/* ---------------------------------------------------------------- set-up */

static fr_status load_vehicles(run_ctx *ctx, fr_error *err)
{
    const fr_check_options *o = ctx->opts;
    if (o->n_cases)
        return FR_OK; /* a check list brings its own vehicles */
    size_t n = (o->vehicles && o->n_vehicles) ? o->n_vehicles : fr_builtin_count();
    ctx->vehicles = calloc(n ? n : 1, sizeof *ctx->vehicles);
    if (!ctx->vehicles)
        return fr_error_set(err, FR_ERR_NOMEM, "check: out of memory");
    for (size_t i = 0; i < n; i++) {
        const char *name = (o->vehicles && o->n_vehicles) ? o->vehicles[i] : fr_builtin_at(i)->name;
        fr_error e;
        fr_error_clear(&e);
        fr_vehicle *v = fr_vehicle_load_spec(name, &e);
        if (!v)
            return fr_error_set(err, e.status, "%s", e.message);
        ctx->vehicles[ctx->n_vehicles].vehicle = v;
        ctx->vehicles[ctx->n_vehicles].name = fr_vehicle_name(v);
        ctx->n_vehicles++;
    }
    return FR_OK;
}

static bool vehicle_selected(const run_ctx *ctx, const char *name)
{
    if (ctx->opts->n_cases)
        return true; /* a check list's manifest is its own: every entry is in the run */
    for (size_t i = 0; i < ctx->n_vehicles; i++)
        if (strcmp(ctx->vehicles[i].name, name) == 0)
            return true;
    return false;
}

static fr_status load_manifest(run_ctx *ctx, fr_error *err)
{
    fr_error e;
    fr_error_clear(&e);
    ctx->old = fr_check_manifest_load(ctx->manifest_path, &e);
    if (!ctx->old) {
        if (!(ctx->opts->update && e.status == FR_ERR_NOT_FOUND)) {
            if (e.status == FR_ERR_NOT_FOUND)
                return fr_error_set(err, FR_ERR_NOT_FOUND,
                                    "%s (create it with flatride check --update)", e.message);
            return fr_error_set(err, e.status, "%s", e.message);
        }
        ctx->old = fr_check_manifest_create(err); /* first update: start empty */
        if (!ctx->old)
            return FR_ERR_NOMEM;
    }
    size_t n = fr_check_manifest_count(ctx->old);
    ctx->old_seen = calloc(n ? n : 1, sizeof *ctx->old_seen);
    if (!ctx->old_seen)
        return fr_error_set(err, FR_ERR_NOMEM, "check: out of memory");
    if (!ctx->opts->update)
        return FR_OK;
    ctx->next = fr_check_manifest_create(err);
    if (!ctx->next)
        return FR_ERR_NOMEM;
    /* Entries of vehicles outside this run stay as they are. */
    for (size_t i = 0; i < n; i++) {
        const fr_check_entry *old = fr_check_manifest_at(ctx->old, i);
        if (!vehicle_selected(ctx, old->vehicle) &&
            fr_check_manifest_put(ctx->next, old, err) != FR_OK)
            return err ? err->status : FR_ERR_NOMEM;
    }
    return FR_OK;
}

/* ---------------------------------------------------------------- one figure */

typedef struct figure_hashes {
    char pixel[FR_SHA256_HEX];
    char data[FR_SHA256_HEX];
    char drawlist[FR_SHA256_HEX];
    fr_status drawlist_status;
    fr_error drawlist_err;
    run_ctx *ctx;
} figure_hashes;

/* CPU time of this thread: what the hashing costs, not what a loaded machine makes it wait. */
static double thread_cpu_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

static void hash_drawlist(void *arg, const fr_drawlist *dl)
{
    figure_hashes *h = arg;
    double t0 = thread_cpu_ms();
    fr_error_clear(&h->drawlist_err);
    h->drawlist_status = fr_check_drawlist_sha256(dl, h->drawlist, &h->drawlist_err);
    h->ctx->drawlist_hash_ms += thread_cpu_ms() - t0;
    h->ctx->n_drawlist_hashes++;
}

/* The data hash of one or several vehicles' datasets (several: the sha256 of their hashes,
 * one a line, so one figure of n vehicles has one hash). */
static fr_status data_hash(fr_dataset *const *ds, size_t n, char hex[FR_SHA256_HEX],
                           fr_error *err)
{
    if (n == 1)
        return fr_check_data_sha256(ds[0], hex, err);
    char lines[FR_CHECK_MAX_VEHICLES * FR_SHA256_HEX];
    size_t len = 0;
    for (size_t i = 0; i < n; i++) {
        if (fr_check_data_sha256(ds[i], lines + len, err) != FR_OK)
            return err->status;
        len += FR_SHA256_HEX - 1;
        lines[len++] = '\n';
    }
    fr_sha256_hex(lines, len, hex);
    return FR_OK;
}

/* Build and render def for v into ctx->img (through the pipeline every command uses) and
 * hash its pixels, data and display list. A check-list case brings its vehicles (several:
 * one compared figure, as `figure -v A -v B` draws it) and its output: a data line computes
 * without drawing (data hash only). */
static fr_status write_vector_copy(run_ctx *ctx, const fr_item_request *req,
                                   fr_check_output output, const char *drawlist_hex,
                                   const char *file, fr_error *err);

static fr_status render_figure(run_ctx *ctx, const fr_figure_def *def, const fr_vehicle *v,
                               const fr_check_case *c, figure_hashes *h,
                               const char *vector_file, fr_error *err)
{
    h->ctx = ctx;
    h->drawlist_status = FR_ERR_RENDER;
    snprintf(h->drawlist_err.message, sizeof h->drawlist_err.message, "no display list");
    bool data_only = c && c->output == FR_CHECK_DATA;
    fr_item_request req = {.def = def,
                           .vehicle = v,
                           .width_lpx = c ? c->width_lpx : 0,
                           .height_lpx = c ? c->height_lpx : 0,
                           .scale = c ? c->scale : 0,
                           .typeset = c ? c->typeset : NULL,
                           .on_drawlist = data_only ? NULL : hash_drawlist,
                           .on_drawlist_ctx = h};
    fr_dataset *ds[FR_CHECK_MAX_VEHICLES] = {0};
    size_t n_ds = c && c->n_vehicles > 1 ? c->n_vehicles : 1;
    fr_renderer *r = data_only ? NULL : ctx->renderer;
    fr_image *img = data_only ? NULL : ctx->img;
    fr_status st =
        n_ds > 1 ? fr_item_produce_compare(r, &req, c->vehicles, c->vehicle_names, n_ds, img, ds,
                                           NULL, NULL, NULL, err)
                 : fr_item_produce(r, &req, img, &ds[0], NULL, NULL, NULL, err);
    if (st == FR_OK && !data_only && h->drawlist_status != FR_OK)
        st = fr_error_set(err, h->drawlist_status, "%s", h->drawlist_err.message);
    if (st == FR_OK && !data_only) {
        fr_check_image view = view_of(ctx->img);
        st = fr_check_pixel_sha256(&view, h->pixel, err);
    } else {
        h->pixel[0] = h->drawlist[0] = '\0';
    }
    if (st == FR_OK)
        st = data_hash(ds, n_ds, h->data, err);
    for (size_t i = 0; i < n_ds; i++)
        fr_dataset_destroy(ds[i]);
    if (st == FR_OK && c && (c->output == FR_CHECK_SVG || c->output == FR_CHECK_PDF))
        st = write_vector_copy(ctx, &req, c->output, h->drawlist, vector_file, err);
    return st;
}

/* An SVG or PDF line: the figure laid out again for the vector writer (the entry point the
 * figure command writes with) into out_dir/file. Its display list must be the one the PNG was
 * drawn from, so the PNG's pixels stand for the vector file's (the rasterised comparison). */
static fr_status write_vector_copy(run_ctx *ctx, const fr_item_request *req,
                                   fr_check_output output, const char *drawlist_hex,
                                   const char *file, fr_error *err)
{
    const fr_fontset *fs = fr_renderer_fontset(ctx->renderer);
    if (!ctx->vector && !(ctx->vector = fr_vector_writer_create(fs, err)))
        return err->status;
    fr_drawlist *dl = NULL;
    fr_dataset *ds = NULL;
    fr_status st = fr_item_layout(fs, req, &dl, &ds, NULL, NULL, NULL, err);
    fr_dataset_destroy(ds);
    char hex[FR_SHA256_HEX];
    if (st == FR_OK)
        st = fr_check_drawlist_sha256(dl, hex, err);
    if (st == FR_OK && strcmp(hex, drawlist_hex) != 0)
        st = fr_error_set(err, FR_ERR_RENDER, "the %s's display list is not the PNG's",
                          output == FR_CHECK_SVG ? "SVG" : "PDF");
    char path[PATH_MAX_BYTES];
    if (st == FR_OK)
        st = join_path(path, ctx->out_dir, file, err);
    if (st == FR_OK)
        st = fr_vector_write(ctx->vector, dl, output == FR_CHECK_SVG ? FR_VECTOR_SVG
                                                                      : FR_VECTOR_PDF,
                             NULL, path, err);
    fr_drawlist_destroy(dl);
    return st;
}

/* Tolerance numbers and the baseline/diff pictures, when a baseline PNG exists. Returns
 * FR_NOT_FOUND (without err) when there is none; other failures are errors of the run. */
static fr_status compare_with_baseline(run_ctx *ctx, fr_check_result *r, const char *stem,
                                       const fr_check_thresholds *limits, fr_error *err)
{
    char file[FR_CHECK_FILE_MAX], path[PATH_MAX_BYTES];
    snprintf(file, sizeof file, "%s.png", stem);
    if (join_path(path, ctx->opts->baseline_dir, file, err) != FR_OK)
        return FR_ERR_LIMIT;
    if (access(path, F_OK) != 0)
        return FR_ERR_NOT_FOUND;
    fr_image *base = NULL;
    fr_error e;
    fr_error_clear(&e);
    if (fr_png_read(path, &base, &e) != FR_OK)
        return fr_error_set(err, e.status, "baseline %s", e.message);
    fr_check_image vb = view_of(base), vn = view_of(ctx->img);
    r->limits = *limits;
    fr_status st = fr_check_compare(&vb, &vn, limits, &r->cmp, err);
    if (st == FR_OK)
        r->has_comparison = true;
    /* The baseline is copied next to the page so its links stay relative; the diff is made
     * from it first, as the writer takes it. */
    if (st == FR_OK && r->cmp.same_size) {
        fr_image *diff = fr_image_create(base->width_px, base->height_px, err);
        st = diff ? fr_check_diff_image(&vb, &vn, limits->pixel_tolerance, diff->pixels, err)
                  : FR_ERR_NOMEM;
        if (st == FR_OK) {
            snprintf(r->diff_png, sizeof r->diff_png, "%s.diff.png", stem);
            st = join_path(path, ctx->out_dir, r->diff_png, err);
        }
        if (st == FR_OK)
            st = fr_check_png_writer_submit(ctx->png, diff, false, path, NULL, err);
        else
            fr_image_destroy(diff);
    }
    snprintf(r->base_png, sizeof r->base_png, "%s.baseline.png", stem);
    if (st == FR_OK)
        st = join_path(path, ctx->out_dir, r->base_png, err);
    if (st == FR_OK)
        return fr_check_png_writer_submit(ctx->png, base, false, path, NULL, err);
    fr_image_destroy(base);
    return st;
}

static void describe_change(fr_check_result *r, const fr_check_entry *entry, bool size_changed,
                            bool by_tolerance)
{
    char *m = r->message;
    size_t cap = sizeof r->message;
    const char *how = by_tolerance ? " beyond tolerance" : "";
    if (r->data_changed)
        snprintf(m, cap, "data changed%s%s", r->pixels_changed ? " and pixels changed" : "",
                 r->pixels_changed ? how : "");
    else if (r->pixels_changed)
        snprintf(m, cap, "pixels changed%s, data unchanged", how);
    else
        snprintf(m, cap, "display list changed (something drawn moved or changed), data "
                         "unchanged%s",
                 r->pixels_compared ? "" : "; pixels not compared (renderer differs)");
    if (r->drawlist_changed && (r->data_changed || r->pixels_changed)) {
        size_t n = strlen(m);
        snprintf(m + n, cap - n, "; display list changed");
    }
    if (size_changed) {
        size_t n = strlen(m);
        snprintf(m + n, cap - n, " (size %dx%d, manifest %dx%d)", r->width_px, r->height_px,
                 entry->width_px, entry->height_px);
    }
}

/* A check-list line whose vehicle file was edited: the edit is named first, then whether the
 * figure changed with it (a key the figure does not read leaves it as recorded). */
static void describe_input_change(fr_check_result *r, const fr_check_case *c,
                                  const fr_check_entry *entry, bool size_changed,
                                  bool by_tolerance)
{
    r->verdict = FR_VERDICT_INPUT_CHANGED;
    bool figure_changed = r->data_changed || r->pixels_changed || r->drawlist_changed;
    char what[FR_ERROR_MESSAGE_MAX] = "";
    if (figure_changed) {
        fr_check_result tmp = *r;
        describe_change(&tmp, entry, size_changed, by_tolerance);
        snprintf(what, sizeof what, "%s", tmp.message);
    }
    int n = snprintf(r->message, sizeof r->message,
                     "input changed, figure %s: %.200s is not the file the manifest was recorded "
                     "with (sha256 %.12s..., recorded %.12s...)",
                     figure_changed ? "changed" : "unchanged", c->input_path, c->input_sha256,
                     entry->input_sha256);
    size_t used = n < 0 ? 0 : (size_t)n < sizeof r->message ? (size_t)n : sizeof r->message - 1;
    if (figure_changed)
        snprintf(r->message + used, sizeof r->message - used, "; the figure: %s", what);
    else
        snprintf(r->message + used, sizeof r->message - used, "; data%s%s as recorded",
                 r->drawlist_compared ? ", display list" : "",
                 r->data_only         ? ""
                 : r->pixels_compared ? " and pixels"
                                      : " (pixels not compared)");
    used = strlen(r->message);
    snprintf(r->message + used, sizeof r->message - used,
             "; record it with --update if the edit is meant");
    if (r->has_comparison && figure_changed)
        append_numbers(r->message, sizeof r->message, &r->cmp);
}

/* A data line: the numbers alone, the same on every renderer. */
static fr_status judge_data(run_ctx *ctx, fr_check_result *r, const fr_check_case *c,
                            const fr_check_entry *entry, bool input_changed)
{
    if (input_changed) {
        describe_input_change(r, c, entry, false, false);
        report_problem(ctx, r);
    } else if (r->data_changed) {
        r->verdict = FR_VERDICT_MISMATCH;
        snprintf(r->message, sizeof r->message, "data changed");
        report_problem(ctx, r);
    } else {
        r->verdict = FR_VERDICT_MATCH;
        snprintf(r->message, sizeof r->message, "data hash matches (a data line: nothing drawn)");
    }
    return FR_OK;
}

/* Judge one rendered figure against the manifest; write its images. Returns run errors. */
static fr_status judge(run_ctx *ctx, fr_check_result *r, const char *stem,
                       const fr_check_case *c, const figure_hashes *h, fr_error *err)
{
    const char *pix_hex = h->pixel, *data_hex = h->data;
    const fr_check_entry *entry = entry_of(ctx, r);
    if (entry)
        ctx->old_seen[entry - fr_check_manifest_at(ctx->old, 0)] = true;
    fr_check_thresholds limits =
        entry && entry->has_thresholds ? entry->thresholds : fr_check_thresholds_default();

    if (ctx->opts->update) {
        fr_check_entry e = {0};
        e.figure = r->figure;
        e.vehicle = r->vehicle;
        e.width_px = r->width_px;
        e.height_px = r->height_px;
        memcpy(e.pixel_sha256, pix_hex, FR_SHA256_HEX);
        memcpy(e.data_sha256, data_hex, FR_SHA256_HEX);
        memcpy(e.drawlist_sha256, h->drawlist, FR_SHA256_HEX);
        if (c) {
            e.invocation = (char *)c->invocation;
            e.input_path = (char *)c->input_path;
            if (c->input_path)
                memcpy(e.input_sha256, c->input_sha256, FR_SHA256_HEX);
        }
        if (entry && entry->has_thresholds) {
            e.has_thresholds = true;
            e.thresholds = entry->thresholds;
        }
        r->verdict = FR_VERDICT_UPDATED;
        if (!entry)
            snprintf(r->message, sizeof r->message, "added");
        else if (strcmp(entry->data_sha256, data_hex) || strcmp(entry->pixel_sha256, pix_hex) ||
                 strcmp(entry->drawlist_sha256, h->drawlist) ||
                 (c && c->input_path && strcmp(entry->input_sha256, c->input_sha256)) ||
                 entry->width_px != r->width_px || entry->height_px != r->height_px)
            snprintf(r->message, sizeof r->message, "changed");
        else
            snprintf(r->message, sizeof r->message, "unchanged");
        fr_status st = fr_check_manifest_put(ctx->next, &e, err);
        if (st == FR_OK && ctx->opts->baseline_dir && !r->data_only) {
            char file[FR_CHECK_FILE_MAX];
            snprintf(file, sizeof file, "%s.png", stem);
            /* written with the new render by check_one */
            st = join_path(ctx->baseline_out, ctx->opts->baseline_dir, file, err);
        }
        return st;
    }

    if (!entry) {
        r->verdict = FR_VERDICT_MISMATCH;
        r->unrecorded = true;
        snprintf(r->message, sizeof r->message,
                 "not in the manifest (record it with flatride check --update)");
        report_problem(ctx, r);
        return FR_OK;
    }
    /* An edited vehicle file changes the figure on purpose: said as such, not as a plot
     * regression; the figure is still compared, so the page shows what the edit did. */
    bool input_changed = c && c->input_path && entry->input_path &&
                         strcmp(entry->input_sha256, c->input_sha256) != 0;
    bool size_changed = entry->width_px != r->width_px || entry->height_px != r->height_px;
    r->data_changed = strcmp(entry->data_sha256, data_hex) != 0;
    if (r->data_only) /* a data line: nothing drawn, the data hash decides on every machine */
        return judge_data(ctx, r, c, entry, input_changed);
    /* The display list is compared on every machine; pixels only where they can be. */
    r->drawlist_compared = entry->drawlist_sha256[0] != '\0';
    r->drawlist_changed = r->drawlist_compared && strcmp(entry->drawlist_sha256, h->drawlist);
    bool have_baseline = false;
    /* With a baseline, every figure that is not byte for byte as recorded (an edited input
     * included) is shown beside it. */
    if (ctx->opts->baseline_dir &&
        (input_changed || !ctx->same_renderer || strcmp(entry->pixel_sha256, pix_hex))) {
        fr_status st = compare_with_baseline(ctx, r, stem, &limits, err);
        if (st != FR_OK && st != FR_ERR_NOT_FOUND)
            return st;
        have_baseline = st == FR_OK;
    }
    if (ctx->same_renderer) {
        r->pixels_changed = size_changed || strcmp(entry->pixel_sha256, pix_hex) != 0;
        r->pixels_compared = true;
    } else if (have_baseline) {
        r->pixels_changed = !r->cmp.passed;
        r->pixels_compared = true;
    } else {
        r->pixels_changed = size_changed;
    }
    if (input_changed) {
        describe_input_change(r, c, entry, size_changed, !ctx->same_renderer && have_baseline);
        report_problem(ctx, r);
    } else if (r->data_changed || r->pixels_changed || r->drawlist_changed) {
        r->verdict = FR_VERDICT_MISMATCH;
        describe_change(r, entry, size_changed, !ctx->same_renderer && have_baseline);
        if (r->has_comparison)
            append_numbers(r->message, sizeof r->message, &r->cmp);
        else if ((r->pixels_changed || r->drawlist_changed) && !ctx->opts->baseline_dir) {
            size_t n = strlen(r->message);
            snprintf(r->message + n, sizeof r->message - n,
                     "; pass --baseline DIR for a diff image");
        }
        report_problem(ctx, r);
    } else if (ctx->same_renderer) {
        r->verdict = FR_VERDICT_MATCH;
        snprintf(r->message, sizeof r->message,
                 r->drawlist_compared ? "data, display-list and pixel hashes match"
                                      : "data and pixel hashes match");
    } else if (have_baseline) {
        r->verdict = FR_VERDICT_MATCH;
        snprintf(r->message, sizeof r->message, "%s, pixels within tolerance",
                 r->drawlist_compared ? "data and display-list hashes match"
                                      : "data hash matches");
        append_numbers(r->message, sizeof r->message, &r->cmp);
    } else {
        r->verdict = FR_VERDICT_UNCHECKED;
        ctx->n_unchecked++;
        snprintf(r->message, sizeof r->message, "%s; pixels not compared (renderer differs%s)",
                 r->drawlist_compared ? "data and display-list hashes match"
                                      : "data hash matches (no display-list hash recorded)",
                 ctx->opts->baseline_dir ? ", no baseline image" : "");
    }
    return FR_OK;
}

/* Whether -k selects a figure: a pattern with a glob character matches its id, or the
 * figure name, whole; any other pattern is a substring of the id (as pytest's -k). The id is
 * the check-list line, else FIGURE/VEHICLE. */
static bool is_selected(const run_ctx *ctx, const char *figure, const char *vehicle,
                        const char *invocation)
{
    if (!ctx->opts->n_select)
        return true;
    char id[2 * FR_CHECK_FILE_MAX];
    if (invocation)
        snprintf(id, sizeof id, "%s", invocation);
    else
        snprintf(id, sizeof id, "%s/%s", figure, vehicle);
    for (size_t i = 0; i < ctx->opts->n_select; i++) {
        const char *p = ctx->opts->select[i];
        if (strpbrk(p, "*?[") ? fnmatch(p, id, 0) == 0 || fnmatch(p, figure, 0) == 0
                              : strstr(id, p) != NULL)
            return true;
    }
    return false;
}

/* A figure -k leaves out: its manifest entry is neither judged nor reported missing, and an
 * update keeps it as it was. */
static fr_status skip_unselected(run_ctx *ctx, const char *figure, const char *vehicle,
                                 const char *invocation, fr_error *err)
{
    ctx->n_unselected++;
    const fr_check_entry *entry =
        fr_check_manifest_find_case(ctx->old, figure, vehicle, invocation);
    if (!entry)
        return FR_OK;
    ctx->old_seen[entry - fr_check_manifest_at(ctx->old, 0)] = true;
    return ctx->opts->update ? fr_check_manifest_put(ctx->next, entry, err) : FR_OK;
}

/* One figure: def for vehicle v, or the check-list line c (then def and v are its). */
static fr_status check_one(run_ctx *ctx, const fr_figure_def *def, const fr_vehicle *v,
                           const fr_check_case *c, fr_error *err)
{
    /* several vehicles in one figure: "a+b", as the manifest names the case */
    char joined[FR_CHECK_NAME_MAX] = "";
    for (size_t i = 0; c && c->n_vehicles > 1 && i < c->n_vehicles; i++) {
        size_t used = strlen(joined);
        snprintf(joined + used, sizeof joined - used, "%s%s", i ? "+" : "",
                 fr_vehicle_name(c->vehicles[i]));
    }
    const char *vname = joined[0] ? joined : fr_vehicle_name(v);
    bool data_only = c && c->output == FR_CHECK_DATA;
    if (!is_selected(ctx, def->name, vname, c ? c->invocation : NULL))
        return skip_unselected(ctx, def->name, vname, c ? c->invocation : NULL, err);
    fr_check_result *r = new_result(ctx, def->name, vname);
    if (!r)
        return fr_error_set(err, FR_ERR_NOMEM, "check: out of memory");
    r->width_px = def->width_lpx;
    r->height_px = def->height_lpx;
    char stem[STEM_MAX];
    figure_hashes h;
    file_stem(stem, sizeof stem, def->name, vname);
    if (c) {
        /* File names of a line that stay the same when lines are added or moved. */
        copy_name(r->where, sizeof r->where, c->where);
        copy_name(r->invocation, sizeof r->invocation, c->invocation);
        char ih[FR_SHA256_HEX];
        fr_sha256_hex(c->invocation, strlen(c->invocation), ih);
        size_t n = strlen(stem);
        snprintf(stem + n, sizeof stem - n, "--%.10s", ih);
    }
    r->data_only = data_only;
    if (data_only)
        r->width_px = r->height_px = 0;
    if (c && (c->output == FR_CHECK_SVG || c->output == FR_CHECK_PDF))
        snprintf(r->new_vector, sizeof r->new_vector, "%s.%s", stem,
                 c->output == FR_CHECK_SVG ? "svg" : "pdf");
    fr_error fe;
    fr_error_clear(&fe);
    if (render_figure(ctx, def, v, c, &h, r->new_vector, &fe) != FR_OK) {
        /* A figure that cannot be drawn is a finding of the check, not the end of it. */
        r->verdict = FR_VERDICT_FAILED;
        snprintf(r->message, sizeof r->message, "failed: %.1000s", fe.message);
        report_problem(ctx, r);
        const fr_check_entry *entry = entry_of(ctx, r);
        if (entry)
            ctx->old_seen[entry - fr_check_manifest_at(ctx->old, 0)] = true;
        if (ctx->opts->update && entry)
            return fr_check_manifest_put(ctx->next, entry, err); /* keep the old record */
        return FR_OK;
    }
    if (data_only)
        return judge(ctx, r, stem, c, &h, err);
    r->width_px = ctx->img->width_px;
    r->height_px = ctx->img->height_px;
    snprintf(r->new_png, sizeof r->new_png, "%s.png", stem);
    char path[PATH_MAX_BYTES];
    fr_status st = join_path(path, ctx->out_dir, r->new_png, err);
    ctx->baseline_out[0] = '\0';
    if (st == FR_OK)
        st = judge(ctx, r, stem, c, &h, err);
    if (st != FR_OK)
        return st;
    /* The image goes to a writer thread; the next figure is drawn into another. */
    st = fr_check_png_writer_submit(ctx->png, ctx->img, true, path,
                                    ctx->baseline_out[0] ? ctx->baseline_out : NULL, err);
    ctx->img = NULL; /* the writer's now, also on failure */
    if (st == FR_OK && !(ctx->img = fr_check_png_writer_image(ctx->png, err)))
        return err->status;
    return st;
}

/* Manifest entries of this run's vehicles that nothing rendered (a figure removed or renamed,
 * or one that no longer applies to the vehicle). */
static fr_status report_unseen(run_ctx *ctx, fr_error *err)
{
    for (size_t i = 0, n = fr_check_manifest_count(ctx->old); i < n; i++) {
        const fr_check_entry *e = fr_check_manifest_at(ctx->old, i);
        if (ctx->old_seen[i] || !vehicle_selected(ctx, e->vehicle))
            continue;
        if (!is_selected(ctx, e->figure, e->vehicle, e->invocation)) {
            if (ctx->opts->update && fr_check_manifest_put(ctx->next, e, err) != FR_OK)
                return err->status;
            continue;
        }
        fr_check_result *r = new_result(ctx, e->figure, e->vehicle);
        if (!r)
            return fr_error_set(err, FR_ERR_NOMEM, "check: out of memory");
        if (e->invocation)
            copy_name(r->invocation, sizeof r->invocation, e->invocation);
        r->width_px = e->width_px;
        r->height_px = e->height_px;
        if (ctx->opts->update) {
            r->verdict = FR_VERDICT_UPDATED;
            snprintf(r->message, sizeof r->message, "removed (no longer rendered)");
        } else {
            r->verdict = FR_VERDICT_MISMATCH;
            r->unrecorded = true;
            snprintf(r->message, sizeof r->message,
                     ctx->opts->n_cases
                         ? "in the manifest but not in the check list (line removed or "
                           "changed; record the list with --update)"
                         : "in the manifest but not rendered (figure removed, renamed or no "
                           "longer applicable)");
            report_problem(ctx, r);
        }
    }
    return FR_OK;
}

static fr_status write_page(run_ctx *ctx, fr_error *err)
{
    fr_check_page page = {.manifest_path = ctx->manifest_path,
                          .manifest_fingerprint = fr_check_manifest_fingerprint(ctx->old),
                          .renderer_fingerprint = ctx->fingerprint,
                          .baseline_dir = ctx->opts->baseline_dir,
                          .update = ctx->opts->update,
                          .results = ctx->results,
                          .n_results = ctx->n_results,
                          .n_mismatch = ctx->n_mismatch,
                          .n_unchecked = ctx->n_unchecked};
    fr_strbuf sb = {0};
    char path[PATH_MAX_BYTES];
    fr_status st = join_path(path, ctx->out_dir, "index.html", err);
    if (st != FR_OK)
        return st;
    st = fr_check_page_html(&page, &sb);
    if (st != FR_OK)
        st = fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", path);
    else
        st = fr_file_write_atomic(path, sb.data, sb.len, err);
    fr_strbuf_free(&sb);
    return st;
}

/* check --junit FILE / --json FILE, each written atomically. */
static fr_status write_machine_reports(run_ctx *ctx, fr_error *err)
{
    fr_check_counts counts;
    fr_check_count_results(ctx->results, ctx->n_results, &counts);
    char diff[1024] = "";
    if (!ctx->same_renderer && !ctx->opts->update)
        fr_check_fingerprint_diff(fr_check_manifest_fingerprint(ctx->old), ctx->fingerprint, diff,
                                  sizeof diff);
    const fr_check_report rep = {.manifest_path = ctx->manifest_path,
                                 .out_dir = ctx->out_dir,
                                 .renderer_fingerprint = ctx->fingerprint,
                                 .renderer_diff = diff,
                                 .strict = ctx->opts->strict,
                                 .results = ctx->results,
                                 .n_results = ctx->n_results,
                                 .counts = &counts};
    const char *paths[2] = {ctx->opts->junit_path, ctx->opts->json_path};
    for (int k = 0; k < 2; k++) {
        if (!paths[k])
            continue;
        fr_strbuf sb = {0};
        fr_status st = k == 0 ? fr_check_junit_format(&rep, &sb) : fr_check_json_format(&rep, &sb);
        if (st != FR_OK)
            st = fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", paths[k]);
        else
            st = fr_file_write_atomic(paths[k], sb.data, sb.len, err);
        fr_strbuf_free(&sb);
        if (st != FR_OK)
            return st;
    }
    return FR_OK;
}

/* ---------------------------------------------------------------- the run */

static fr_status save_manifest(run_ctx *ctx, fr_error *err)
{
    fr_strbuf sb = {0};
    fr_status st = fr_check_manifest_format(ctx->next, &sb);
    if (st != FR_OK) {
        fr_strbuf_free(&sb);
        return fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", ctx->manifest_path);
    }
    FILE *f = fr_atomic_stream(ctx->next_file);
    if (fwrite(sb.data, 1, sb.len, f) != sb.len) {
        fr_strbuf_free(&sb);
        return fr_error_set(err, FR_ERR_IO, "%s: write failed", ctx->manifest_path);
    }
    fr_strbuf_free(&sb);
    fr_atomic *a = ctx->next_file;
    ctx->next_file = NULL; /* commit frees it, whatever happens */
    return fr_atomic_commit(a, err);
}

/* A baseline directory to compare with must exist and hold baseline PNGs: a typo in the path
 * would otherwise compare nothing and pass. */
static fr_status check_baseline_dir(const char *dir, fr_error *err)
{
    struct stat sb;
    if (stat(dir, &sb) != 0)
        return fr_error_set(err, FR_ERR_NOT_FOUND,
                            "%s: no such baseline directory (write one with flatride check "
                            "--update --baseline DIR)",
                            dir);
    if (!S_ISDIR(sb.st_mode))
        return fr_error_set(err, FR_ERR_INPUT, "%s: the baseline is not a directory", dir);
    DIR *d = opendir(dir);
    if (!d)
        return fr_error_set(err, FR_ERR_IO, "%s: cannot read the baseline directory", dir);
    bool any = false;
    for (struct dirent *e; !any && (e = readdir(d));) {
        size_t n = strlen(e->d_name);
        any = e->d_name[0] != '.' && n > 4 && strcmp(e->d_name + n - 4, ".png") == 0;
    }
    closedir(d);
    if (!any)
        return fr_error_set(err, FR_ERR_NOT_FOUND,
                            "%s: the baseline directory holds no PNG images (write them with "
                            "flatride check --update --baseline DIR)",
                            dir);
    return FR_OK;
}

static fr_status run(run_ctx *ctx, fr_error *err)
{
    fr_status st = load_vehicles(ctx, err);
    if (st == FR_OK && !ctx->opts->update && ctx->opts->baseline_dir)
        st = check_baseline_dir(ctx->opts->baseline_dir, err);
    /* Two updates of one manifest would each write their own entries over the other's. */
    if (st == FR_OK && ctx->opts->update)
        st = fr_check_lock_manifest(ctx->manifest_path, &ctx->lock_fd, err);
    if (st == FR_OK)
        st = load_manifest(ctx, err);
    if (st != FR_OK)
        return st;
    /* An unwritable manifest is found now, before any directory is made or any figure
     * rendered. */
    if (ctx->opts->update) {
        ctx->next_file = fr_atomic_open(ctx->manifest_path, err);
        if (!ctx->next_file)
            return err ? err->status : FR_ERR_IO;
    }
    st = fr_mkdir_p(ctx->out_dir, err);
    if (st == FR_OK && ctx->opts->update && ctx->opts->baseline_dir)
        st = fr_mkdir_p(ctx->opts->baseline_dir, err);
    if (st != FR_OK)
        return st;
    ctx->renderer = fr_renderer_create(NULL, err);
    if (!ctx->renderer)
        return err ? err->status : FR_ERR_RENDER;
    ctx->png = fr_check_png_writer_start(ctx->opts->n_jobs ? ctx->opts->n_jobs : 1, err);
    if (!ctx->png)
        return err ? err->status : FR_ERR_NOMEM;
    ctx->img = fr_check_png_writer_image(ctx->png, err);
    if (!ctx->img)
        return err ? err->status : FR_ERR_NOMEM;
    st = fr_check_fingerprint(ctx->renderer, ctx->fingerprint, sizeof ctx->fingerprint, err);
    if (st != FR_OK)
        return st;
    const char *fp = ctx->fingerprint;
    ctx->same_renderer = strcmp(fp, fr_check_manifest_fingerprint(ctx->old)) == 0;
    if (ctx->opts->update && ctx->opts->n_select && !ctx->same_renderer &&
        fr_check_manifest_count(ctx->old))
        return fr_error_set(err, FR_ERR_USAGE,
                            "check --update -k: the renderer differs from the manifest's, so "
                            "every figure must be recorded again (leave out -k)");
    if (!ctx->opts->update && !ctx->same_renderer) {
        char what[1024];
        fr_check_fingerprint_diff(fr_check_manifest_fingerprint(ctx->old), fp, what,
                                  sizeof what);
        fprintf(ctx->log, "renderer differs from the manifest's (%s): pixel hashes not "
                          "comparable; %s\n",
                what,
                ctx->opts->baseline_dir ? "comparing pixels with tolerance against the baseline "
                                          "images"
                                        : "pixels not compared (give --baseline DIR); the "
                                          "display-list hashes decide");
    }
    const fr_check_options *o = ctx->opts;
    for (size_t i = 0; i < o->n_cases; i++) {
        const fr_check_case *c = &o->cases[i];
        st = check_one(ctx, c->def, c->vehicle, c, err);
        if (st != FR_OK)
            return st;
        if (o->progress)
            o->progress(o->progress_ctx, i + 1, o->n_cases);
    }
    size_t n_figures = 0, n_done = 0;
    for (size_t i = 0, n = o->n_cases ? 0 : fr_catalogue_count(); i < n; i++) {
        const fr_figure_def *def = fr_catalogue_at(i);
        n_figures += def && def->kind == FR_ITEM_FIGURE && def->build;
    }
    for (size_t i = 0, n = o->n_cases ? 0 : fr_catalogue_count(); i < n; i++) {
        const fr_figure_def *def = fr_catalogue_at(i);
        if (!def || def->kind != FR_ITEM_FIGURE || !def->build)
            continue;
        if (o->progress)
            o->progress(o->progress_ctx, n_done++, n_figures);
        for (size_t k = 0; k < ctx->n_vehicles; k++) {
            fr_error ae;
            fr_error_clear(&ae);
            if (fr_item_applies(def, ctx->vehicles[k].vehicle, &ae) != FR_OK)
                continue;
            st = check_one(ctx, def, ctx->vehicles[k].vehicle, NULL, err);
            if (st != FR_OK)
                return st;
        }
    }
    if (o->progress && n_figures)
        o->progress(o->progress_ctx, n_figures, n_figures);
    /* Every image is written before the page that shows them. */
    st = fr_check_png_writer_finish(ctx->png, err);
    ctx->png = NULL;
    if (st == FR_OK)
        st = report_unseen(ctx, err);
    if (st == FR_OK && ctx->opts->n_select && ctx->n_results == 0)
        return fr_error_set(err, FR_ERR_USAGE, "-k %s: no figure matches (ids are FIGURE/VEHICLE, "
                            "or the check-list line)", ctx->opts->select[0]);
    if (st == FR_OK && ctx->opts->update) {
        st = fr_check_manifest_set_fingerprint(ctx->next, fp, err);
        if (st == FR_OK)
            st = save_manifest(ctx, err);
    }
    if (st == FR_OK)
        st = write_page(ctx, err);
    if (st == FR_OK)
        st = write_machine_reports(ctx, err);
    if (st != FR_OK)
        return st;
    char page[PATH_MAX_BYTES];
    if (join_path(page, ctx->out_dir, "index.html", err) != FR_OK)
        return FR_ERR_LIMIT;
    if (ctx->opts->update) {
        fprintf(ctx->log, "check: %s updated (%zu figures); report %s\n", ctx->manifest_path,
                ctx->n_results, page);
    } else {
        fr_check_counts counts;
        fr_check_count_results(ctx->results, ctx->n_results, &counts);
        char summary[512];
        fr_check_summary_text(&counts, summary, sizeof summary);
        fprintf(ctx->log, "check: %s; report %s\n", summary, page);
        if (ctx->opts->strict && ctx->n_unchecked)
            fprintf(ctx->log, "check: --strict: %zu figures were not compared pixel for pixel; "
                              "fails\n",
                    ctx->n_unchecked);
    }
    if (ctx->opts->timing_log && ctx->n_drawlist_hashes)
        fprintf(ctx->opts->timing_log, "check: display-list hash %.3f ms CPU per figure (%zu figures)\n",
                ctx->drawlist_hash_ms / (double)ctx->n_drawlist_hashes, ctx->n_drawlist_hashes);
    return FR_OK;
}

int fr_check_run(const fr_check_options *opts, fr_error *err)
{
    fr_check_options defaults = {0};
    if (!opts)
        opts = &defaults;
    run_ctx ctx = {.opts = opts,
                   .log = opts->log ? opts->log : stdout,
                   .manifest_path = opts->manifest_path ? opts->manifest_path
                                                        : FR_CHECK_DEFAULT_MANIFEST,
                   .out_dir = opts->out_dir ? opts->out_dir : FR_CHECK_DEFAULT_OUT_DIR,
                   .lock_fd = -1};
    fr_status st = run(&ctx, err);
    fflush(ctx.log);
    for (size_t i = 0; i < ctx.n_vehicles; i++)
        fr_vehicle_destroy(ctx.vehicles[i].vehicle);
    free(ctx.vehicles);
    fr_error ignored = {0}; /* the run's own error is the one to report */
    fr_image_destroy(ctx.img);
    (void)fr_check_png_writer_finish(ctx.png, &ignored);
    fr_vector_writer_destroy(ctx.vector);
    fr_renderer_destroy(ctx.renderer);
    fr_check_manifest_destroy(ctx.old);
    fr_check_manifest_destroy(ctx.next);
    fr_atomic_abort(ctx.next_file); /* still open only when the run failed */
    free(ctx.old_seen);
    free(ctx.results);
    if (ctx.lock_fd >= 0)
        close(ctx.lock_fd); /* after the manifest is in place */
    if (st != FR_OK)
        return -1;
    /* With update, only figures that failed to render count (they could not be recorded). */
    return (int)(ctx.n_mismatch + (opts->strict && !opts->update ? ctx.n_unchecked : 0));
}
