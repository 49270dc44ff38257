/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Load: 2000 figures rendered and PNG-encoded in one process with one renderer, cycling
 * through every catalogue figure for its default vehicle, with flat memory: the resident set
 * after figure 2000 is within a few MB of that after figure 100 (buffers are reused, nothing
 * accumulates). Skips when no renderer can be created. FLATRIDE_LOAD_FIGURES overrides the
 * count (for a quick local run).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/image.h"
#include "flatride/pipeline.h"
#include "flatride/render.h"
#include "flatride/vehicle.h"

/* AddressSanitizer keeps freed blocks in quarantine, so the resident set grows by design
 * there: the memory bound is judged in ordinary builds only. */
#if defined(__SANITIZE_ADDRESS__)
#define FR_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FR_UNDER_ASAN 1
#endif
#endif
#ifndef FR_UNDER_ASAN
#define FR_UNDER_ASAN 0
#endif

enum { WARMUP = 100, TOTAL = 2000, MAX_GROWTH_KB = 4096, WIDTH_PX = 800, HEIGHT_PX = 500 };

static long rss_kb(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f)
        return -1;
    long size = 0, resident = 0;
    int n = fscanf(f, "%ld %ld", &size, &resident);
    fclose(f);
    return n == 2 ? resident * (sysconf(_SC_PAGESIZE) / 1024) : -1;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

typedef struct job {
    const fr_figure_def *def;
    fr_vehicle *vehicle;
} job;

static void many_figures_flat_memory(void **state)
{
    (void)state;
    fr_error err;
    fr_error_clear(&err);
    fr_renderer *r = fr_renderer_create(NULL, &err);
    if (!r) {
        print_message("no renderer here (%s): skipped\n", err.message);
        skip();
    }
    long total = TOTAL;
    const char *env = getenv("FLATRIDE_LOAD_FIGURES");
    if (env && atol(env) > WARMUP)
        total = atol(env);
    if (rss_kb() < 0) {
        fr_renderer_destroy(r);
        skip(); /* no /proc */
    }

    /* Every figure with its default vehicle, when that vehicle has what it needs. */
    job jobs[256];
    size_t n_jobs = 0;
    for (size_t i = 0; i < fr_catalogue_count() && n_jobs < 256; i++) {
        const fr_figure_def *d = fr_catalogue_at(i);
        if (d->kind != FR_ITEM_FIGURE)
            continue;
        fr_vehicle *v = fr_vehicle_load_builtin(d->default_vehicle ? d->default_vehicle : "course",
                                                NULL);
        if (!v)
            continue;
        if (d->applies && d->applies(v, NULL) != FR_OK) {
            fr_vehicle_destroy(v);
            continue;
        }
        jobs[n_jobs].def = d;
        jobs[n_jobs].vehicle = v;
        n_jobs++;
    }
    assert_true(n_jobs > 0);

    fr_image *img = fr_image_create(1, 1, &err);
    assert_non_null(img);
    long rss_warm = 0;
    double t0 = now_s(), t_warm = 0;
    size_t png_bytes = 0;
    for (long k = 0; k < total; k++) {
        const job *j = &jobs[(size_t)k % n_jobs];
        fr_item_request req = {.def = j->def, .vehicle = j->vehicle, .width_lpx = WIDTH_PX,
                               .height_lpx = HEIGHT_PX};
        fr_dataset *ds = NULL;
        fr_error_clear(&err);
        if (fr_item_produce(r, &req, img, &ds, NULL, NULL, NULL, &err) != FR_OK)
            fail_msg("figure %ld (%s): %s", k, j->def->name, err.message);
        uint8_t *png = NULL;
        size_t len = 0;
        assert_int_equal(fr_png_encode(img, &png, &len, &err), FR_OK);
        png_bytes += len;
        free(png);
        fr_dataset_destroy(ds);
        if (k + 1 == WARMUP) {
            rss_warm = rss_kb();
            t_warm = now_s();
        }
    }
    long rss_end = rss_kb();
    double t_end = now_s();
    print_message("%zu distinct figures, %ld renders at %dx%d: RSS %ld kB after %d, %ld kB after "
                  "%ld (growth %ld kB); %.1f ms per figure; %zu PNG bytes\n",
                  n_jobs, total, WIDTH_PX, HEIGHT_PX, rss_warm, WARMUP, rss_end, total,
                  rss_end - rss_warm, (t_end - t_warm) * 1e3 / (double)(total - WARMUP),
                  png_bytes);
    (void)t0;
    if (FR_UNDER_ASAN)
        print_message("AddressSanitizer build: memory growth reported, not judged\n");
    else
        assert_true(rss_end - rss_warm <= MAX_GROWTH_KB);
    fr_image_destroy(img);
    for (size_t i = 0; i < n_jobs; i++)
        fr_vehicle_destroy(jobs[i].vehicle);
    fr_renderer_destroy(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(many_figures_flat_memory),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
