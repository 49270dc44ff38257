/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Properties of rendered pixels: orientation and channels, exact flat colours, ink of
 * anti-aliased lines, smooth gradients, crisp snapped lines, clipping of far-away geometry,
 * text where it was measured, determinism in one process and across processes. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "flatride/fileio.h"
#include "flatride/image.h"
#include "flatride/render.h"
#include "flatride_config.h"
#include "scenes.h"

static fr_renderer *R;
static const fr_rgba white = {255, 255, 255, 255}, black = {0, 0, 0, 255};

static int setup(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    fr_renderer_options o = {.fonts_dir = FLATRIDE_STAGE_DATA_DIR "/fonts"};
    R = fr_renderer_create(&o, &e);
    if (!R)
        fprintf(stderr, "renderer: %s\n", e.message);
    return R ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    fr_renderer_destroy(R);
    return 0;
}

/* Draws and destroys dl. */
static fr_image *draw(fr_drawlist *dl)
{
    fr_error e;
    fr_error_clear(&e);
    fr_image *img = fr_image_create(1, 1, &e);
    assert_non_null(img);
    if (fr_renderer_draw(R, dl, img, &e) != FR_OK)
        fail_msg("draw: %s", e.message);
    fr_drawlist_destroy(dl);
    return img;
}

static void assert_px(const fr_image *img, int x, int y, int r, int g, int b)
{
    const uint8_t *p = fr_image_at(img, x, y);
    if (p[0] != r || p[1] != g || p[2] != b)
        fail_msg("pixel (%d,%d) = (%d,%d,%d), expected (%d,%d,%d)", x, y, p[0], p[1], p[2], r, g,
                 b);
}

/* Ink of black-on-white: 0 for white, 1 for black, per pixel. */
static double ink_at(const fr_image *img, int x, int y)
{
    const uint8_t *p = fr_image_at(img, x, y);
    return (765.0 - p[0] - p[1] - p[2]) / 765.0;
}

static double ink(const fr_image *img, int x0, int y0, int x1, int y1)
{
    double s = 0;
    for (int y = y0 < 0 ? 0 : y0; y < y1 && y < img->height_px; y++)
        for (int x = x0 < 0 ? 0 : x0; x < x1 && x < img->width_px; x++)
            s += ink_at(img, x, y);
    return s;
}

static void orientation_and_channels(void **state)
{
    (void)state;
    fr_image *img = draw(scene_orientation());
    assert_int_equal(img->width_px, 64);
    assert_int_equal(img->height_px, 48);
    assert_px(img, 2, 2, 0, 0, 255);    /* top-left: background */
    assert_px(img, 12, 36, 255, 0, 0);  /* stem, low */
    assert_px(img, 36, 10, 255, 0, 0);  /* top bar, right end */
    assert_px(img, 30, 22, 255, 0, 0);  /* middle bar */
    assert_px(img, 36, 22, 0, 0, 255);  /* right of the middle bar */
    assert_px(img, 30, 36, 0, 0, 255);  /* right of the stem, low */
    assert_px(img, 57, 41, 0, 255, 0);  /* green block bottom right */
    assert_px(img, 57, 6, 0, 0, 255);   /* not top right */
    /* Integer-edged rectangles are pixel-exact: edges are hard. */
    assert_px(img, 7, 20, 0, 0, 255);
    assert_px(img, 8, 20, 255, 0, 0);
    assert_px(img, 15, 39, 255, 0, 0);
    assert_px(img, 16, 39, 0, 0, 255);
    assert_px(img, 15, 40, 0, 0, 255);
    fr_image_destroy(img);
}

static void flat_colours_exact(void **state)
{
    (void)state;
    fr_drawlist *dl = fr_drawlist_create(100, 80, (fr_rgba){12, 34, 56, 255}, NULL);
    fr_drawlist_rect(dl, (fr_rect_px){10.5f, 10.25f, 60.5f, 50.75f}, (fr_rgba){230, 159, 1, 255});
    fr_drawlist_fill(dl, (float[]){70, 10, 95, 10, 90, 70, 65, 60}, 4, (fr_rgba){86, 180, 233, 255});
    fr_image *img = draw(dl);
    for (int y = 12; y < 49; y++)
        for (int x = 12; x < 59; x++)
            assert_px(img, x, y, 230, 159, 1);
    assert_px(img, 80, 30, 86, 180, 233);
    assert_px(img, 2, 2, 12, 34, 56);
    assert_px(img, 99, 79, 12, 34, 56);
    /* A half-covered edge column is a mix. */
    const uint8_t *p = fr_image_at(img, 10, 30);
    assert_true(p[0] > 12 && p[0] < 230);
    fr_image_destroy(img);
}

/* Anti-aliased polygon edges: the ink of a filled shape equals its area (within 0.5 %), a
 * star's even-odd hole stays empty, and a clip rectangle keeps everything inside it. */
static void polygon_area_and_clip(void **state)
{
    (void)state;
    fr_drawlist *dl = fr_drawlist_create(400, 300, white, NULL);
    /* triangle, area 0.5 * 150 * 97.3 */
    fr_drawlist_fill(dl, (float[]){20.3f, 30.1f, 170.3f, 30.1f, 60.7f, 127.4f}, 3, black);
    /* square turned by 30 degrees, side 60 -> area 3600 */
    float sq[8];
    for (int i = 0; i < 4; i++) {
        double a = M_PI / 6 + i * M_PI / 2;
        sq[2 * i] = (float)(300 + 60 / sqrt(2.0) * cos(a));
        sq[2 * i + 1] = (float)(80 + 60 / sqrt(2.0) * sin(a));
    }
    fr_drawlist_fill(dl, sq, 4, black);
    /* five-pointed star drawn as one self-intersecting path: the pentagon inside is a hole */
    float star[10];
    for (int i = 0; i < 5; i++) {
        double a = -M_PI / 2 + i * 4 * M_PI / 5;
        star[2 * i] = (float)(100 + 60 * cos(a));
        star[2 * i + 1] = (float)(220 + 60 * sin(a));
    }
    fr_drawlist_fill(dl, star, 5, black);
    /* a tiny hexagon (too thin for the convex inset: general path), circumradius 1.2 */
    float hex[12];
    for (int i = 0; i < 6; i++) {
        hex[2 * i] = (float)(200.3 + 1.2 * cos(i * M_PI / 3));
        hex[2 * i + 1] = (float)(250.6 + 1.2 * sin(i * M_PI / 3));
    }
    fr_drawlist_fill(dl, hex, 6, black);
    /* clipped: a big thick stroke and a fill reaching out of the clip rect */
    fr_drawlist_clip(dl, (fr_rect_px){250, 180, 350, 260});
    fr_stroke_style st = {.width_px = 9, .color = black};
    fr_drawlist_stroke(dl, (float[]){200, 150, 400, 300, 220, 290}, 3, &st);
    fr_drawlist_fill(dl, (float[]){240, 240, 380, 240, 380, 290}, 3, black);
    fr_image *img = draw(dl);
    double tri = ink(img, 0, 0, 200, 140), tri_area = 0.5 * 150 * (127.4 - 30.1);
    double squ = ink(img, 230, 0, 400, 160);
    print_message("polygon ink: triangle %.1f / %.1f, square %.1f / 3600\n", tri, tri_area, squ);
    assert_true(fabs(tri / tri_area - 1) < 0.005);
    assert_true(fabs(squ / 3600 - 1) < 0.005);
    double hex_ink = ink(img, 195, 245, 206, 256), hex_area = 1.5 * sqrt(3.0) * 1.2 * 1.2;
    print_message("tiny hexagon: ink %.2f / area %.2f\n", hex_ink, hex_area);
    assert_true(fabs(hex_ink / hex_area - 1) < 0.1);
    assert_true(ink_at(img, 100, 220) < 0.01);  /* centre of the star: hole */
    assert_true(ink_at(img, 100, 172) > 0.99);  /* in the top point */
    assert_true(ink(img, 230, 160, 400, 300) - ink(img, 250, 180, 350, 260) < 0.01);
    assert_true(ink(img, 250, 180, 350, 260) > 500);
    fr_image_destroy(img);
}

/* A dense 1-px sine keeps the ink of an ideal line (length x width) within 5 %. */
static void dense_sine_ink(void **state)
{
    (void)state;
    enum { N = 6000 };
    float *xy = malloc(2 * N * sizeof *xy);
    double length = 0;
    for (int i = 0; i < N; i++) {
        xy[2 * i] = 20 + 760.0f * i / (N - 1);
        xy[2 * i + 1] = 200 + 150 * (float)sin(i * 0.02);
        if (i)
            length += hypot(xy[2 * i] - xy[2 * i - 2], xy[2 * i + 1] - xy[2 * i - 1]);
    }
    fr_drawlist *dl = fr_drawlist_create(800, 400, white, NULL);
    fr_stroke_style st = {.width_px = 1, .color = black};
    fr_drawlist_stroke(dl, xy, N, &st);
    free(xy);
    fr_image *img = draw(dl);
    double got = ink(img, 0, 0, 800, 400), rel = got / length;
    print_message("sine: ink %.1f, ideal %.1f (ratio %.3f)\n", got, length, rel);
    assert_true(rel > 0.95 && rel < 1.05);
    fr_image_destroy(img);
}

/* A 1-px line at 3 degrees: a smooth gradient (many grey levels), even ink per column. */
static void shallow_line_gradient(void **state)
{
    (void)state;
    fr_drawlist *dl = fr_drawlist_create(600, 100, white, NULL);
    double a = 3 * M_PI / 180;
    float xy[4] = {10, 20, (float)(10 + 580 * cos(a)), (float)(20 + 580 * sin(a))};
    fr_stroke_style st = {.width_px = 1, .color = black};
    fr_drawlist_stroke(dl, xy, 2, &st);
    fr_image *img = draw(dl);
    int seen[256] = {0}, levels = 0;
    double min_col = 1e9, max_col = 0;
    for (int x = 20; x < 570; x++) {
        double col = 0;
        for (int y = 0; y < 100; y++) {
            int v = fr_image_at(img, x, y)[0];
            if (v < 255 && !seen[v]++)
                levels++;
            col += ink_at(img, x, y);
        }
        min_col = fmin(min_col, col);
        max_col = fmax(max_col, col);
    }
    print_message("3 deg line: %d grey levels, column ink %.3f..%.3f\n", levels, min_col,
                  max_col);
    assert_true(levels >= 16);
    /* ideal ink per column: 1 / cos(3 deg) = 1.0014 */
    assert_true(min_col > 0.93 && max_col < 1.07);
    fr_image_destroy(img);
}

/* Overlapping segments of one translucent polyline do not darken (max accumulation). */
static void overlap_does_not_darken(void **state)
{
    (void)state;
    fr_drawlist *dl = fr_drawlist_create(200, 60, white, NULL);
    fr_stroke_style st = {.width_px = 4, .color = {0, 0, 0, 128}};
    fr_drawlist_stroke(dl, (float[]){20, 20, 180, 20}, 2, &st);
    /* back and forth over the same line, plus a sharp zig-zag */
    fr_drawlist_stroke(dl, (float[]){20, 40, 180, 40, 60, 40, 150, 40.01f}, 4, &st);
    fr_image *img = draw(dl);
    for (int x = 30; x < 140; x++)
        for (int dy = -3; dy <= 3; dy++)
            assert_true(abs(fr_image_at(img, x, 20 + dy)[0] - fr_image_at(img, x, 40 + dy)[0]) <= 1);
    assert_int_equal(fr_image_at(img, 100, 20)[0], 127);
    fr_image_destroy(img);
}

static void snapped_lines_crisp(void **state)
{
    (void)state;
    fr_drawlist *dl = fr_drawlist_create(100, 100, white, NULL);
    fr_stroke_style st = {.width_px = 1, .color = black, .snap = true};
    fr_drawlist_stroke(dl, (float[]){10.2f, 50.3f, 90.7f, 50.3f}, 2, &st);
    fr_drawlist_stroke(dl, (float[]){30.6f, 5, 30.6f, 40}, 2, &st);
    st.width_px = 2;
    fr_drawlist_stroke(dl, (float[]){10, 70.4f, 90, 70.4f}, 2, &st);
    fr_image *img = draw(dl);
    for (int x = 12; x < 88; x++) {
        assert_px(img, x, 50, 0, 0, 0);
        assert_px(img, x, 49, 255, 255, 255);
        assert_px(img, x, 51, 255, 255, 255);
        assert_px(img, x, 69, 0, 0, 0);
        assert_px(img, x, 70, 0, 0, 0);
        assert_px(img, x, 68, 255, 255, 255);
        assert_px(img, x, 71, 255, 255, 255);
    }
    for (int y = 8; y < 38; y++) {
        assert_px(img, 30, y, 0, 0, 0);
        assert_px(img, 29, y, 255, 255, 255);
        assert_px(img, 31, y, 255, 255, 255);
    }
    fr_image_destroy(img);
}

static void far_coordinates_nan_and_dashes(void **state)
{
    (void)state;
    fr_drawlist *dl = fr_drawlist_create(200, 100, white, NULL);
    fr_stroke_style st = {.width_px = 1, .color = black, .snap = true};
    fr_drawlist_stroke(dl, (float[]){-1e30f, 10, 1e30f, 10}, 2, &st);
    st.snap = false;
    fr_drawlist_stroke(dl, (float[]){10, 30.5f, 60, 30.5f, NAN, NAN, 80, 30.5f, 190, 30.5f}, 5,
                       &st);
    fr_stroke_style dash = {.width_px = 1, .color = black, .dash_px = {10, 10}, .n_dash = 2};
    /* dashes continue over the vertex at x = 55: on 0-10, 20-30, 40-50, 60-70, ... */
    fr_drawlist_stroke(dl, (float[]){0, 50.5f, 55, 50.5f, 200, 50.5f}, 3, &dash);
    /* an absurdly wide stroke stays bounded work and fills its clip */
    fr_drawlist_clip(dl, (fr_rect_px){150, 60, 200, 70});
    fr_stroke_style wide = {.width_px = 1e6f, .color = black};
    fr_drawlist_stroke(dl, (float[]){0, 0, 1, 1, 2, 0}, 3, &wide);
    /* a huge triangle covering the bottom rows */
    fr_drawlist_clip(dl, (fr_rect_px){0, 80, 200, 100});
    fr_drawlist_fill(dl, (float[]){-1e20f, -1e20f, 1e20f, -1e20f, 0, 1e20f}, 3, black);
    fr_image *img = draw(dl);
    assert_px(img, 175, 65, 0, 0, 0);
    assert_px(img, 175, 59, 255, 255, 255);
    for (int x = 0; x < 200; x++) {
        assert_px(img, x, 10, 0, 0, 0);
        assert_px(img, x, 9, 255, 255, 255);
        assert_px(img, x, 90, 0, 0, 0);
        assert_px(img, x, 79, 255, 255, 255);
    }
    assert_true(ink(img, 15, 29, 55, 32) > 38);
    assert_true(ink(img, 62, 25, 78, 36) < 0.01); /* the NaN gap */
    assert_true(ink(img, 85, 29, 185, 32) > 98);
    for (int k = 0; k < 9; k++) {
        int x = 20 * k + 5;
        assert_true(ink_at(img, x, 50) > 0.99);      /* on */
        assert_true(ink_at(img, x + 10, 50) < 0.01); /* off */
    }
    fr_image_destroy(img);
}

/* A dashed straight line looks the same whatever the number of vertices along it (the
 * pattern continues over vertices; no round-join stubs at dash ends near a vertex). */
static void dashes_ignore_vertices(void **state)
{
    (void)state;
    fr_stroke_style dash = {.width_px = 1.5f, .color = {213, 94, 0, 255}, .dash_px = {8, 4},
                            .n_dash = 2};
    const int counts[] = {2, 50, 400, 4000};
    fr_image *ref = NULL;
    for (size_t c = 0; c < sizeof counts / sizeof counts[0]; c++) {
        int n = counts[c];
        float *xy = malloc(2 * (size_t)n * sizeof *xy);
        for (int i = 0; i < n; i++) {
            xy[2 * i] = 60 + i * 560.0f / (n - 1);
            xy[2 * i + 1] = 330 - 160.0f * i / (n - 1);
        }
        fr_drawlist *dl = fr_drawlist_create(640, 400, white, NULL);
        fr_drawlist_stroke(dl, xy, (size_t)n, &dash);
        free(xy);
        fr_image *img = draw(dl);
        if (!ref) {
            ref = img;
            continue;
        }
        int worst = 0;
        for (size_t i = 0; i < 640 * 400 * 3; i++) {
            int d = abs(img->pixels[i] - ref->pixels[i]);
            worst = d > worst ? d : worst;
        }
        print_message("dashes over %d vertices: largest difference %d\n", n, worst);
        assert_true(worst <= 2);
        fr_image_destroy(img);
    }
    fr_image_destroy(ref);
}

/* Text ink lies inside the measured box, and nowhere far outside it. */
static void text_where_measured(void **state)
{
    (void)state;
    const fr_fontset *fs = fr_renderer_fontset(R);
    const char *s = "Gain \xCE\xB6 = 0.3 AV";
    fr_text_metrics m;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_text_measure(fs, FR_FONT_REGULAR, 20, s, &m, &e), FR_OK);
    fr_drawlist *dl = fr_drawlist_create(400, 300, white, NULL);
    fr_text_style ts = {.size_px = 20, .color = black, .anchor = FR_ANCHOR_LEFT};
    fr_drawlist_text(dl, s, 50, 60, &ts);
    ts.anchor = FR_ANCHOR_CENTER | FR_ANCHOR_MIDDLE;
    ts.rotation_deg = 90;
    fr_drawlist_text(dl, s, 300, 150, &ts);
    fr_image *img = draw(dl);
    /* unrotated: x 50..50+w, y 60-ink_top..60+ink_bottom */
    int x0 = 50, x1 = 50 + (int)m.width_px, y0 = 60 - (int)ceilf(m.ink_top_px),
        y1 = 60 + (int)ceilf(m.ink_bottom_px);
    double inside = ink(img, x0 - 1, y0 - 1, x1 + 2, y1 + 1);
    double total = ink(img, 0, 0, 250, 300);
    print_message("text: ink %.1f inside the box of %.0f px, %.1f total\n", inside,
                  m.width_px * (m.ink_top_px + m.ink_bottom_px), total);
    assert_true(inside > 0.1 * m.width_px * m.ink_top_px);
    assert_true(total - inside < 0.5);
    /* rotated, centred on (300, 150): ink within a width x height box turned by 90 degrees */
    double h = m.ascent_px + m.descent_px;
    double rin = ink(img, (int)(300 - h / 2) - 2, (int)(150 - m.width_px / 2) - 2,
                     (int)(300 + h / 2) + 3, (int)(150 + m.width_px / 2) + 3);
    double rtotal = ink(img, 250, 0, 400, 300);
    assert_true(fabs(rin - inside) < 0.02 * inside + 1); /* rotation copies the glyphs */
    assert_true(rtotal - rin < 0.5);
    fr_image_destroy(img);
}

static uint8_t *png_of(fr_drawlist *dl, size_t *n)
{
    fr_image *img = draw(dl);
    uint8_t *data;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_png_encode(img, &data, n, &e), FR_OK);
    fr_image_destroy(img);
    return data;
}

static void same_bytes_in_one_process(void **state)
{
    (void)state;
    const fr_fontset *fs = fr_renderer_fontset(R);
    size_t n1, n2, n3;
    uint8_t *a = png_of(scene_mixed(fs), &n1);
    uint8_t *b = png_of(scene_standard_chart(fs, 0.05), &n2); /* other glyphs, other sizes */
    uint8_t *c = png_of(scene_mixed(fs), &n3);
    assert_int_equal(n1, n3);
    assert_memory_equal(a, c, n1);
    free(a);
    free(b);
    free(c);
}

static void same_bytes_across_processes(void **state)
{
    (void)state;
    const char *tool = FLATRIDE_BINARY_DIR "/stage/bin/render_scene";
    char cmd[1024];
    /* the second process with one llvmpipe thread: output must not depend on thread count */
    for (int i = 0; i < 2; i++) {
        snprintf(cmd, sizeof cmd, "%s%s mixed proc%d.png", i ? "LP_NUM_THREADS=1 " : "", tool, i);
        assert_int_equal(system(cmd), 0);
    }
    char *a, *b;
    size_t na, nb;
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(fr_file_read("proc0.png", 1 << 24, &a, &na, &e), FR_OK);
    assert_int_equal(fr_file_read("proc1.png", 1 << 24, &b, &nb, &e), FR_OK);
    assert_int_equal(na, nb);
    assert_memory_equal(a, b, na);
    size_t nc;
    uint8_t *c = png_of(scene_mixed(fr_renderer_fontset(R)), &nc);
    assert_int_equal(nc, na);
    assert_memory_equal(c, a, na);
    free(a);
    free(b);
    free(c);
    unlink("proc0.png");
    unlink("proc1.png");
}

static void bad_lists_and_sizes(void **state)
{
    (void)state;
    fr_error e;
    fr_error_clear(&e);
    assert_null(fr_drawlist_create(0, 10, white, &e));
    assert_int_equal(e.status, FR_ERR_LIMIT);
    fr_error_clear(&e);
    assert_null(fr_drawlist_create(16385, 10, white, &e));
    assert_int_equal(e.status, FR_ERR_LIMIT);
    /* A display list with a sticky error is not drawn. */
    fr_drawlist *dl = fr_drawlist_create(10, 10, white, NULL);
    fr_stroke_style st = {.width_px = -1, .color = black};
    fr_drawlist_stroke(dl, (float[]){0, 0, 5, 5}, 2, &st);
    fr_image *img = fr_image_create(1, 1, NULL);
    fr_error_clear(&e);
    assert_int_equal(fr_renderer_draw(R, dl, img, &e), FR_ERR_INPUT);
    fr_drawlist_destroy(dl);
    /* Invalid UTF-8 in a label is an error, not a blank image. */
    dl = fr_drawlist_create(10, 10, white, NULL);
    fr_text_style ts = {.size_px = 10, .color = black};
    fr_drawlist_text(dl, "bad \xC3", 1, 8, &ts);
    fr_error_clear(&e);
    assert_int_equal(fr_renderer_draw(R, dl, img, &e), FR_ERR_INPUT);
    assert_non_null(strstr(e.message, "invalid UTF-8"));
    fr_drawlist_destroy(dl);
    fr_image_destroy(img);
    /* The renderer still works afterwards. */
    fr_image *ok = draw(scene_orientation());
    assert_px(ok, 12, 36, 255, 0, 0);
    fr_image_destroy(ok);
    assert_non_null(strstr(fr_renderer_fingerprint(R), "OpenGL"));
    /* What changes pixels is named; what does not (libpng, llvmpipe's vector width) is not,
     * so that machines drawing the same pixels share one fingerprint. */
    assert_null(strstr(fr_renderer_fingerprint(R), "libpng"));
    assert_null(strstr(fr_renderer_fingerprint(R), " bits)"));
    assert_non_null(strstr(fr_renderer_fingerprint(R), "FreeType 2."));
    assert_non_null(strstr(fr_renderer_fingerprint(R), "interpreter 40"));
    assert_non_null(strstr(fr_renderer_fingerprint(R), "DejaVuSans.ttf:"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(orientation_and_channels),
        cmocka_unit_test(flat_colours_exact),
        cmocka_unit_test(polygon_area_and_clip),
        cmocka_unit_test(dense_sine_ink),
        cmocka_unit_test(shallow_line_gradient),
        cmocka_unit_test(overlap_does_not_darken),
        cmocka_unit_test(snapped_lines_crisp),
        cmocka_unit_test(far_coordinates_nan_and_dashes),
        cmocka_unit_test(dashes_ignore_vertices),
        cmocka_unit_test(text_where_measured),
        cmocka_unit_test(same_bytes_in_one_process),
        cmocka_unit_test(same_bytes_across_processes),
        cmocka_unit_test(bad_lists_and_sizes),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
