/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * bench_figures: per-figure cost inside one process, the way `flatride batch` and
 * `flatride report` pay it. One renderer is made once (its cost printed separately), then
 * the standard chart (bench-gain, 1600x1000) is produced and written as PNG N times.
 *
 *   bench_figures [N] [OUT_DIR] [FIGURE]
 *
 * Prints the median and min/max per stage in milliseconds. Not a test: numbers vary with
 * the machine's load; tests/bench/run_bench.py compares them with the competitors.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "flatride/dataset.h"
#include "flatride/pipeline.h"
#include "flatride/vehicle.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void summary(const char *what, double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    printf("  %-26s median %7.2f ms   min %7.2f   max %7.2f\n", what, v[n / 2], v[0], v[n - 1]);
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 30;
    const char *out_dir = argc > 2 ? argv[2] : "/tmp";
    const char *name = argc > 3 ? argv[3] : "bench-gain";
    if (n < 1 || n > 100000) {
        fprintf(stderr, "bench_figures: N must be 1..100000\n");
        return 2;
    }
    fr_error err = {0};
    const fr_figure_def *def = fr_catalogue_find(name);
    if (!def) {
        fprintf(stderr, "bench_figures: unknown figure %s\n", name);
        return 2;
    }
    fr_vehicle *v = fr_vehicle_load_builtin(def->default_vehicle ? def->default_vehicle : "course", &err);
    double t0 = now_ms();
    fr_renderer *r = v ? fr_renderer_create(NULL, &err) : NULL;
    double setup_ms = now_ms() - t0;
    fr_image *img = r ? fr_image_create(1, 1, &err) : NULL;
    if (!img) {
        fprintf(stderr, "bench_figures: %s\n", err.message);
        return 1;
    }
    double *compute = calloc((size_t)n, sizeof(double)), *layout = calloc((size_t)n, sizeof(double));
    double *render = calloc((size_t)n, sizeof(double)), *encode = calloc((size_t)n, sizeof(double));
    double *total = calloc((size_t)n, sizeof(double));
    double *geom = calloc((size_t)n, sizeof(double)), *gl = calloc((size_t)n, sizeof(double));
    double *readback = calloc((size_t)n, sizeof(double));
    for (int i = 0; i < n; i++) {
        fr_item_request req = {.def = def, .vehicle = v};
        fr_item_timing t;
        fr_dataset *data = NULL;
        double a = now_ms();
        if (fr_item_produce(r, &req, img, &data, NULL, NULL, &t, &err) != FR_OK) {
            fprintf(stderr, "bench_figures: %s\n", err.message);
            return 1;
        }
        double b = now_ms();
        char path[4096];
        snprintf(path, sizeof path, "%s/bench_%s.png", out_dir, name);
        if (fr_png_write(path, img, &err) != FR_OK) {
            fprintf(stderr, "bench_figures: %s\n", err.message);
            return 1;
        }
        double c = now_ms();
        fr_dataset_destroy(data);
        compute[i] = t.compute_ms;
        layout[i] = t.layout_ms;
        render[i] = t.render_ms;
        fr_render_timing rt = fr_renderer_timing(r);
        geom[i] = rt.build_ms;
        gl[i] = rt.gl_ms;
        readback[i] = rt.readback_ms;
        encode[i] = c - b;
        total[i] = c - a;
    }
    printf("bench_figures: %s %dx%d, %d runs in one process\n", name, img->width_px,
           img->height_px, n);
    printf("  %-26s %7.2f ms (once per process)\n", "renderer setup", setup_ms);
    summary("compute (model + chart)", compute, n);
    summary("layout (chart -> list)", layout, n);
    summary("render (GL + readback)", render, n);
    summary("  geometry (CPU)", geom, n);
    summary("  GL drawing", gl, n);
    summary("  readback", readback, n);
    summary("PNG encode + write", encode, n);
    summary("per figure, total", total, n);
    free(compute);
    free(layout);
    free(render);
    free(encode);
    free(total);
    free(geom);
    free(gl);
    free(readback);
    fr_image_destroy(img);
    fr_renderer_destroy(r);
    fr_vehicle_destroy(v);
    return 0;
}
