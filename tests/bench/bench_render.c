/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * bench_render [N] [--png] [--single]: renders a display list resembling the standard benchmark chart
 * (1600x1000, 3 polylines x 2000 points, grid, ~40 labels, legend) N times in one process
 * and prints the one-time set-up and the per-figure split (median and max, ms):
 * CPU geometry build, GL draw (to glFinish), readback, PNG encode. --png also prints a table
 * of zlib level / strategy / row filter against time and size, the measurement behind the
 * PNG settings in src/render/png.c. Without --single a second pass of N figures reports CPU
 * time per figure (all threads), which other load on the machine disturbs less than wall
 * time; --single renders the N figures once (for whole-process timing against the anchors).
 */
#include <png.h>
#include <sys/resource.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <zlib.h>

#include "flatride/image.h"
#include "flatride/render.h"
#include "flatride_config.h"
#include "png_internal.h"
#include "scenes.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

/* CPU time of the whole process (all threads, llvmpipe's included): less sensitive than
 * wall time to other load on the machine. */
static double cpu_ms(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 +
           (double)(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

static void png_table(const fr_image *img)
{
    static const struct {
        const char *name;
        int f;
    } filters[] = {{"none", PNG_FILTER_NONE}, {"sub", PNG_FILTER_SUB}, {"up", PNG_FILTER_UP},
                   {"paeth", PNG_FILTER_PAETH}, {"adaptive", PNG_ALL_FILTERS}};
    static const struct {
        const char *name;
        int s;
    } strategies[] = {{"default", Z_DEFAULT_STRATEGY}, {"rle", Z_RLE}, {"filtered", Z_FILTERED}};
    const int levels[] = {1, 3, 6};
    printf("\nPNG of the %dx%d chart: level strategy filter -> median ms of 5, bytes\n",
           img->width_px, img->height_px);
    for (size_t l = 0; l < sizeof levels / sizeof levels[0]; l++)
        for (size_t s = 0; s < sizeof strategies / sizeof strategies[0]; s++)
            for (size_t f = 0; f < sizeof filters / sizeof filters[0]; f++) {
                fr_png_settings set = {FR_PNG_ZLIB, levels[l], strategies[s].s, filters[f].f};
                double t[5];
                size_t bytes = 0;
                for (int k = 0; k < 5; k++) {
                    uint8_t *data;
                    double t0 = now_ms();
                    if (fr_png_encode_with(img, &set, &data, &bytes, NULL) != FR_OK)
                        return;
                    t[k] = now_ms() - t0;
                    free(data);
                }
                printf("  zlib  level %d %-8s %-8s %7.2f ms %8zu bytes\n", levels[l],
                       strategies[s].name, filters[f].name, median(t, 5), bytes);
            }
    for (int l = 0; l <= 2; l++)
        for (int f = 0; f < 2; f++) {
            fr_png_settings set = {FR_PNG_ISAL, l, 0, f ? PNG_FILTER_UP : PNG_FILTER_NONE};
            double t[5];
            size_t bytes = 0;
            for (int k = 0; k < 5; k++) {
                uint8_t *data;
                double t0 = now_ms();
                if (fr_png_encode_with(img, &set, &data, &bytes, NULL) != FR_OK)
                    return;
                t[k] = now_ms() - t0;
                free(data);
            }
            printf("  ISA-L level %d %-8s %-8s %7.2f ms %8zu bytes\n", l, "", f ? "up" : "none",
                   median(t, 5), bytes);
        }
}

int main(int argc, char **argv)
{
    int n = 20;
    int table = 0, single = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--png"))
            table = 1;
        else if (!strcmp(argv[i], "--single"))
            single = 1;
        else
            n = atoi(argv[i]);
    }
    if (n < 1 || n > 1000) {
        fprintf(stderr, "usage: bench_render [N 1..1000] [--png] [--single]\n");
        return 2;
    }
    fr_error e;
    fr_error_clear(&e);
    double t0 = now_ms();
    fr_renderer_options o = {.fonts_dir = FLATRIDE_STAGE_DATA_DIR "/fonts"};
    fr_renderer *r = fr_renderer_create(&o, &e);
    double setup = now_ms() - t0;
    fr_image *img = fr_image_create(1, 1, &e);
    if (!r || !img) {
        fprintf(stderr, "bench_render: %s\n", e.message);
        return 1;
    }
    printf("%s\n", fr_renderer_fingerprint(r));
    printf("setup (context + shaders + fonts): %.1f ms\n", setup);
    double *list = malloc(6 * (size_t)n * sizeof *list), *build = list + n, *gl = list + 2 * n,
           *rb = list + 3 * n, *png = list + 4 * n, *total = list + 5 * n;
    size_t png_bytes = 0;
    for (int i = 0; i < n; i++) {
        double a = now_ms();
        fr_drawlist *dl = scene_standard_chart(fr_renderer_fontset(r), 0.025 * (i % 12));
        double b = now_ms();
        if (fr_renderer_draw(r, dl, img, &e) != FR_OK) {
            fprintf(stderr, "bench_render: %s\n", e.message);
            return 1;
        }
        double c = now_ms();
        uint8_t *data;
        if (fr_png_encode(img, &data, &png_bytes, &e) != FR_OK) {
            fprintf(stderr, "bench_render: %s\n", e.message);
            return 1;
        }
        double d = now_ms();
        free(data);
        fr_drawlist_destroy(dl);
        fr_render_timing t = fr_renderer_timing(r);
        list[i] = b - a;
        build[i] = t.build_ms;
        gl[i] = t.gl_ms;
        rb[i] = t.readback_ms;
        png[i] = d - c;
        total[i] = d - b;
        if (i == 0)
            printf("first figure: render %.1f ms (build %.1f, gl %.1f, readback %.1f), png %.1f ms\n",
                   c - b, t.build_ms, t.gl_ms, t.readback_ms, d - c);
    }
    double c0 = cpu_ms(), w0 = now_ms();
    for (int i = 0; i < n && !single; i++) {
        fr_drawlist *dl = scene_standard_chart(fr_renderer_fontset(r), 0.025 * (i % 12));
        uint8_t *data;
        if (fr_renderer_draw(r, dl, img, &e) != FR_OK ||
            fr_png_encode(img, &data, &png_bytes, &e) != FR_OK) {
            fprintf(stderr, "bench_render: %s\n", e.message);
            return 1;
        }
        free(data);
        fr_drawlist_destroy(dl);
    }
    if (!single)
        printf("second pass of %d figures: %.2f ms CPU (all threads) and %.2f ms wall per figure, "
           "display list + render + png\n",
           n, (cpu_ms() - c0) / n, (now_ms() - w0) / n);
    double mx = 0;
    for (int i = 1; i < n; i++)
        mx = total[i] > mx ? total[i] : mx;
    printf("per figure over %d figures, median ms: display list %.2f | build %.2f, gl %.2f, "
           "readback %.2f | png %.2f (%zu bytes) | render+png %.2f (max after first %.2f)\n",
           n, median(list, n), median(build, n), median(gl, n), median(rb, n), median(png, n),
           png_bytes, median(total, n), mx);
    if (table)
        png_table(img);
    free(list);
    fr_image_destroy(img);
    fr_renderer_destroy(r);
    return 0;
}
