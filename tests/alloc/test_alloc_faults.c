/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Every out-of-memory path of the jobs, one allocation at a time (as SQLite's tests do):
 * reading a vehicle file, building a figure's chart into a display list (no GL), assembling a
 * report page (its data and the Mustache render), a figure through each backend (a renderer
 * of its own: the GL build, the image pool, the PNG encoder; cairo's SVG and PDF), and a
 * report with figures (its model thread and writer threads). A counted run gives N, the
 * allocations the job makes; then for each n = 1..N a forked child runs the job with the nth
 * allocation failing and must return an error status with a message, free everything it
 * allocated and not crash (a crash, hang, success or leak fails the test and names n). The two
 * jobs that start GL in every child (tens of ms each) fail every kth allocation instead, k
 * spreading about a hundred children over all N (FR_ALLOC_MAX_CHILDREN=M: at most M children
 * for every job; FR_ALLOC_ALL=1: each allocation of every job).
 */
#include <setjmp.h>
#include <stdbool.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo.h>

#include "alloc/alloc_fail.h"
#include "flatride/datadir.h"
#include "flatride/dataset.h"
#include "flatride/draw.h"
#include "flatride/fileio.h"
#include "flatride/figures.h"
#include "flatride/output.h"
#include "flatride/pipeline.h"
#include "flatride/report.h"
#include "flatride/strbuf.h"
#include "flatride/text.h"
#include "flatride/vehicle.h"

/* After the project headers: <signal.h> defines si_value, a field name of vehicle.h. */
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

typedef fr_status (*job_fn)(void *ctx, fr_error *err);
/* For a job that may absorb a failure by a fallback (a cache it can do without): true when
 * its output equals the reference run's. NULL: success after a failure is a bug. */
typedef bool (*same_output_fn)(void *ctx);

typedef struct job {
    const char *name;
    job_fn run;
    same_output_fn same_output;
    void *ctx;
    bool threaded; /* allocations on several threads: their order, and N, vary a little */
    long max_children; /* 0: FR_ALLOC_MAX_CHILDREN; less for a job that starts GL each time */
} job;

enum { CHILD_OK = 0, CHILD_SUCCEEDED = 1, CHILD_LEAKED = 2, CHILD_NO_FAILURE = 3,
       CHILD_NO_MESSAGE = 4 };

/* A job that hangs after its failure: say where the allocation failed, then end. */
static void on_alarm(int sig)
{
    (void)sig;
    fprintf(stderr, "hung:\n");
    alloc_print_failed_site(stderr);
    _exit(5);
}

static int run_child(const job *j, long n)
{
    signal(SIGALRM, on_alarm);
    alarm(20);
    fr_error e;
    fr_error_clear(&e);
    alloc_track_begin(n);
    fr_status st = j->run(j->ctx, &e);
    alloc_track_end();
    if (!alloc_failure_happened())
        return j->threaded && st == FR_OK && j->same_output && j->same_output(j->ctx) &&
                       alloc_leaks(NULL) == 0
                   ? CHILD_OK /* n beyond this run's count */
                   : CHILD_NO_FAILURE;
    if (st == FR_OK && j->same_output && j->same_output(j->ctx) && alloc_leaks(NULL) == 0)
        return CHILD_OK; /* absorbed by a fallback, same output */
    int verdict = st == FR_OK ? CHILD_SUCCEEDED : !e.message[0] ? CHILD_NO_MESSAGE
                  : alloc_leaks(NULL) > 0 ? CHILD_LEAKED : CHILD_OK;
    if (verdict != CHILD_OK) {
        fprintf(stderr, "allocation %ld (%s): %zu blocks leaked\n", n, e.message, alloc_leaks(NULL));
        alloc_print_failed_site(stderr);
    }
    return verdict;
}

/* Runs job once to warm caches, once counted (it must succeed and leak nothing), then with
 * each allocation failing in turn. Returns the number of failing n. */
static int exercise(const job *j)
{
    const char *name = j->name;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(j->run(j->ctx, &e), FR_OK);
    alloc_warm_up();
    alloc_track_begin(0);
    fr_status st = j->run(j->ctx, &e);
    long total = alloc_track_end();
    if (st != FR_OK)
        fail_msg("%s: %s", name, e.message);
    assert_int_equal(alloc_leaks(stderr), 0);
    assert_true(total > 0);
    if (getenv("FR_ALLOC_N")) /* one n in this process, for a debugger */
        return run_child(j, atol(getenv("FR_ALLOC_N"))) != CHILD_OK;
    int bad = 0;
    const char *what[] = {"ok", "succeeded anyway", "leaked", "no allocation failed",
                          "no error message", "hung"};
    long most = getenv("FR_ALLOC_MAX_CHILDREN") ? atol(getenv("FR_ALLOC_MAX_CHILDREN")) : 0;
    if (j->max_children > 0 && (most < 1 || j->max_children < most))
        most = j->max_children;
    long stride = getenv("FR_ALLOC_ALL") || most < 1 || total <= most ? 1 : (total + most - 1) / most;
    for (long n = 1; n <= total; n += stride) {
        fflush(NULL);
        pid_t pid = fork();
        assert_true(pid >= 0);
        if (pid == 0)
            _exit(run_child(j, n));
        int status = 0;
        assert_int_equal(waitpid(pid, &status, 0), pid);
        if (WIFEXITED(status) && WEXITSTATUS(status) == CHILD_OK)
            continue;
        bad++;
        if (WIFSIGNALED(status))
            fprintf(stderr, "%s: allocation %ld of %ld failing: killed by signal %d\n", name, n,
                    total, WTERMSIG(status));
        else
            fprintf(stderr, "%s: allocation %ld of %ld failing: %s\n", name, n, total,
                    WEXITSTATUS(status) < 6 ? what[WEXITSTATUS(status)] : "exit status");
    }
    if (stride == 1)
        printf("%s: %ld allocations, each failed once: %d bad\n", name, total, bad);
    else
        printf("%s: %ld allocations, every %ldth failed once: %d bad\n", name, total, stride,
               bad);
    return bad;
}

/* ---- the vehicle reader ---- */

static fr_status vehicle_job(void *ctx, fr_error *err)
{
    const char *path = ctx;
    fr_vehicle *v = fr_vehicle_load_file(path, err);
    if (!v)
        return err->status;
    fr_strbuf ini = {0};
    fr_status st = fr_vehicle_set(v, "front.damping_ratio=0.35", err);
    if (st == FR_OK)
        st = fr_vehicle_write_ini(v, &ini, err);
    fr_strbuf_free(&ini);
    fr_vehicle_destroy(v);
    return st;
}

static void vehicle_reader(void **state)
{
    (void)state;
    const char *src = getenv("FLATRIDE_SOURCE_DIR");
    assert_non_null(src);
    char path[4096];
    snprintf(path, sizeof path, "%s/tests/report/cars/imperial_saloon.ini", src);
    job j = {"vehicle file", vehicle_job, NULL, path, false, 0};
    assert_int_equal(exercise(&j), 0);
}

/* ---- a chart built into a display list ---- */

typedef struct chart_ctx {
    const fr_fontset *fonts;
    const fr_vehicle *vehicle;
    const fr_figure_def *def;
} chart_ctx;

static fr_status chart_job(void *ctx, fr_error *err)
{
    const chart_ctx *c = ctx;
    fr_item_request req = {.def = c->def, .vehicle = c->vehicle, .width_lpx = 800, .height_lpx = 500};
    fr_drawlist *dl = NULL;
    fr_dataset *data = NULL;
    fr_status st = fr_item_layout(c->fonts, &req, &dl, &data, NULL, NULL, NULL, err);
    fr_drawlist_destroy(dl);
    fr_dataset_destroy(data);
    return st;
}

static fr_fontset *load_fonts(void)
{
    char dir[4096];
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_data_dir(dir, sizeof dir - 8, &e), FR_OK);
    strcat(dir, "/fonts");
    fr_fontset *fs = fr_fontset_load(dir, &e);
    if (!fs)
        fail_msg("%s", e.message);
    return fs;
}

static void chart_build(void **state)
{
    (void)state;
    fr_fontset *fs = load_fonts();
    fr_error e;
    fr_error_clear(&e);
    const char *figures[][2] = {{"gain", "course"}, {"elevation", "jaguar"}, {"pitch-node", "jaguar"},
                                {"flat-ride", "jaguar"}, {"accel-psd", "course"},
                                {"modes", "lightcar"}};
    int bad = 0;
    for (size_t i = 0; i < sizeof figures / sizeof figures[0]; i++) {
        fr_vehicle *v = fr_vehicle_load_builtin(figures[i][1], &e);
        assert_non_null(v);
        chart_ctx c = {fs, v, fr_catalogue_find(figures[i][0])};
        assert_non_null(c.def);
        char name[64];
        snprintf(name, sizeof name, "chart %s", figures[i][0]);
        job j = {name, chart_job, NULL, &c, false, 0};
        bad += exercise(&j);
        fr_vehicle_destroy(v);
    }
    fr_fontset_destroy(fs);
    assert_int_equal(bad, 0);
}

/* ---- the report page: its data and the Mustache render ---- */

typedef struct report_ctx {
    fr_report_options opts;
    char *reference; /* the page of a run without failures */
    size_t reference_len;
} report_ctx;

static fr_status report_job(void *ctx, fr_error *err)
{
    const report_ctx *r = ctx;
    return fr_report_build(&r->opts, err);
}

static char *read_page(const char *dir, size_t *len)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/index.html", dir);
    char *data = NULL;
    fr_error e;
    fr_error_clear(&e);
    return fr_file_read(path, 64 << 20, &data, len, &e) == FR_OK ? data : NULL;
}

/* The renderer's shader-program cache is optional: without it the programs are compiled. */
static bool report_same_output(void *ctx)
{
    const report_ctx *r = ctx;
    size_t len = 0;
    char *page = read_page(r->opts.output_dir, &len);
    bool same = page && len == r->reference_len && memcmp(page, r->reference, len) == 0;
    free(page);
    return same;
}

static void report_page(void **state)
{
    (void)state;
    const char *src = getenv("FLATRIDE_SOURCE_DIR");
    assert_non_null(src);
    char templates[4096];
    snprintf(templates, sizeof templates, "%s/templates", src);
    fr_error e;
    fr_error_clear(&e);
    fr_vehicle *v = fr_vehicle_load_builtin("course", &e);
    assert_non_null(v);
    /* The parameters section alone: every template and the page's data, no figure drawn. */
    report_ctx r = {.opts = {.vehicle = v, .templates_dir = templates,
                             .output_dir = "alloc_report", .self_contained = true, .quiet = true,
                             .date = "2026-01-01", .sections = "params"}};
    assert_int_equal(report_job(&r, &e), FR_OK);
    r.reference = read_page(r.opts.output_dir, &r.reference_len);
    assert_non_null(r.reference);
    assert_true(r.reference_len > 1000);
    job j = {"report page", report_job, report_same_output, &r, false, 0};
    int bad = exercise(&j);
    free(r.reference);
    fr_vehicle_destroy(v);
    assert_int_equal(bad, 0);
}

/* ---- one figure through each backend, with a renderer (or fonts) of its own ---- */

typedef struct figure_ctx {
    const fr_vehicle *vehicle;
    const fr_figure_def *def;
    fr_output_format format;
    uint8_t *reference; /* the bytes of a run without failures (untracked) */
    size_t reference_len;
    bool same;          /* the last run wrote the reference's bytes */
} figure_ctx;

static fr_status figure_job(void *ctx, fr_error *err)
{
    figure_ctx *c = ctx;
    c->same = false;
    fr_output *o = fr_output_open(c->format, NULL, err);
    if (!o)
        return err->status;
    fr_item_request req = {.def = c->def, .vehicle = c->vehicle, .width_lpx = 800,
                           .height_lpx = 500};
    fr_drawlist *dl = NULL;
    fr_dataset *data = NULL;
    fr_output_page *page = NULL;
    uint8_t *bytes = NULL;
    size_t n_bytes = 0;
    fr_status st = fr_item_layout(fr_output_fontset(o), &req, &dl, &data, NULL, NULL, NULL, err);
    if (st == FR_OK)
        st = fr_output_draw(o, dl, NULL, &page, err);
    if (st == FR_OK)
        st = fr_output_page_encode(page, &bytes, &n_bytes, err);
    if (st == FR_OK && !c->reference) {
        c->reference = bytes; /* the first run's, before any tracking */
        c->reference_len = n_bytes;
        bytes = NULL;
    }
    c->same = st == FR_OK && n_bytes == c->reference_len &&
              (!bytes || memcmp(bytes, c->reference, n_bytes) == 0);
    free(bytes);
    fr_output_page_free(page);
    fr_drawlist_destroy(dl);
    fr_dataset_destroy(data);
    fr_output_close(o);
    /* cairo keeps font faces in its caches after the writer lets go (vector_fonts.c): release
     * them, so that what is left is what the project leaked */
    if (c->format != FR_OUTPUT_PNG)
        cairo_debug_reset_static_data();
    return st;
}

/* The program cache and huge pages are optional: without them the bytes are the same. */
static bool figure_same_output(void *ctx)
{
    return ((const figure_ctx *)ctx)->same;
}

static void figure_backends(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_vehicle *v = fr_vehicle_load_builtin("course", &e);
    assert_non_null(v);
    const fr_output_format formats[] = {FR_OUTPUT_PNG, FR_OUTPUT_SVG, FR_OUTPUT_PDF};
    int bad = 0;
    for (size_t i = 0; i < 3; i++) {
        figure_ctx c = {v, fr_catalogue_find("gain"), formats[i], NULL, 0, false};
        assert_non_null(c.def);
        char name[64];
        snprintf(name, sizeof name, "%s figure", fr_output_ext(formats[i]));
        /* a PNG child makes a GL context (tens of ms): every other allocation of it */
        job j = {name, figure_job, figure_same_output, &c, false,
                 formats[i] == FR_OUTPUT_PNG ? 110 : 0};
        bad += exercise(&j);
        free(c.reference);
    }
    fr_vehicle_destroy(v);
    assert_int_equal(bad, 0);
}

/* ---- a report with figures: the model thread, the renderer, the writer threads ---- */

static void report_figures(void **state)
{
    (void)state;
    const char *src = getenv("FLATRIDE_SOURCE_DIR");
    assert_non_null(src);
    char templates[4096];
    snprintf(templates, sizeof templates, "%s/templates", src);
    fr_error e;
    fr_error_clear(&e);
    fr_vehicle *v = fr_vehicle_load_builtin("course", &e);
    assert_non_null(v);
    /* one section with a few figures, written by the writer threads (not self-contained) */
    report_ctx r = {.opts = {.vehicle = v, .templates_dir = templates,
                             .output_dir = "alloc_report_figures", .quiet = true,
                             .date = "2026-01-01", .sections = "imbalance"}};
    assert_int_equal(report_job(&r, &e), FR_OK);
    r.reference = read_page(r.opts.output_dir, &r.reference_len);
    assert_non_null(r.reference);
    /* a child renders a report section (GL context, threads): about 80 of them */
    job j = {"report figures", report_job, report_same_output, &r, true, 80};
    int bad = exercise(&j);
    free(r.reference);
    fr_vehicle_destroy(v);
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(vehicle_reader),
        cmocka_unit_test(chart_build),
        cmocka_unit_test(report_page),
        cmocka_unit_test(figure_backends),
        cmocka_unit_test(report_figures),
    };
    /* llvmpipe without its rasterizer threads: a child forked from a process that has used
     * GL (the counted run) then never waits for a thread it did not inherit */
    setenv("LP_NUM_THREADS", "0", 1);
    if (getenv("FR_ALLOC_ONLY")) /* one job by its test name, when looking into a failure */
        cmocka_set_test_filter(getenv("FR_ALLOC_ONLY"));
    return cmocka_run_group_tests(tests, NULL, NULL);
}
