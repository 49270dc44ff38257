/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Every out-of-memory path of three jobs, one allocation at a time (as SQLite's tests do):
 * reading a vehicle file, building a figure's chart into a display list (no GL), and
 * assembling a report page (its data and the Mustache render). A counted run gives N, the
 * allocations the job makes; then for each n = 1..N a forked child runs the job with the nth
 * allocation failing and must return an error status with a message, free everything it
 * allocated and not crash (a crash, hang, success or leak fails the test and names n).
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

#include "alloc/alloc_fail.h"
#include "flatride/datadir.h"
#include "flatride/dataset.h"
#include "flatride/draw.h"
#include "flatride/fileio.h"
#include "flatride/figures.h"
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
        return CHILD_NO_FAILURE;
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
    for (long n = 1; n <= total; n++) {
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
    printf("%s: %ld allocations, each failed once: %d bad\n", name, total, bad);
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
    job j = {"vehicle file", vehicle_job, NULL, path};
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
        job j = {name, chart_job, NULL, &c};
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
    job j = {"report page", report_job, report_same_output, &r};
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
    };
    if (getenv("FR_ALLOC_ONLY")) /* one job by its test name, when looking into a failure */
        cmocka_set_test_filter(getenv("FR_ALLOC_ONLY"));
    return cmocka_run_group_tests(tests, NULL, NULL);
}
