/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Synthetic chart-like test images for the comparison tests (header-only, test code). */
#ifndef FLATRIDE_TEST_SYNTH_H
#define FLATRIDE_TEST_SYNTH_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/check.h"

typedef struct synth_image {
    int w, h;
    size_t stride;
    uint8_t *px;
} synth_image;

static inline synth_image synth_new(int w, int h, size_t pad, uint8_t grey)
{
    synth_image s = {w, h, (size_t)w * 3 + pad, NULL};
    s.px = malloc(s.stride * (size_t)h);
    memset(s.px, grey, s.stride * (size_t)h);
    return s;
}

static inline synth_image synth_copy(const synth_image *a)
{
    synth_image s = *a;
    s.px = malloc(a->stride * (size_t)a->h);
    memcpy(s.px, a->px, a->stride * (size_t)a->h);
    return s;
}

static inline void synth_free(synth_image *s)
{
    free(s->px);
    s->px = NULL;
}

static inline fr_check_image synth_view(const synth_image *s)
{
    fr_check_image v = {s->w, s->h, s->stride, s->px};
    return v;
}

static inline uint8_t *synth_at(synth_image *s, int x, int y)
{
    return s->px + (size_t)y * s->stride + 3 * (size_t)x;
}

/* Anti-aliased segment of width lw: coverage from the distance to the segment, blended
 * over what is there (the way the renderer draws lines). */
static inline void synth_line(synth_image *s, double x0, double y0, double x1, double y1,
                              double lw, const uint8_t rgb[3])
{
    double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
    for (int y = 0; y < s->h; y++)
        for (int x = 0; x < s->w; x++) {
            double px = x + 0.5, py = y + 0.5;
            double t = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0;
            if (t < 0)
                t = 0;
            if (t > 1)
                t = 1;
            double ex = px - (x0 + t * dx), ey = py - (y0 + t * dy);
            double d = sqrt(ex * ex + ey * ey);
            double cov = lw / 2 + 0.5 - d;
            if (cov <= 0)
                continue;
            if (cov > 1)
                cov = 1;
            uint8_t *p = synth_at(s, x, y);
            for (int c = 0; c < 3; c++)
                p[c] = (uint8_t)lround(p[c] * (1 - cov) + rgb[c] * cov);
        }
}

static inline void synth_rect(synth_image *s, int x0, int y0, int x1, int y1,
                              const uint8_t rgb[3])
{
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            memcpy(synth_at(s, x, y), rgb, 3);
}

/* A small chart: frame, grid, two curves, a "legend" block. */
static inline synth_image synth_chart(int w, int h, double curve_shift_px)
{
    static const uint8_t black[3] = {0, 0, 0}, grid[3] = {220, 220, 220},
                         blue[3] = {0, 114, 178}, orange[3] = {230, 159, 0};
    synth_image s = synth_new(w, h, 5, 255);
    for (int i = 1; i < 5; i++) {
        synth_line(&s, 20 + i * (w - 40) / 5.0 + 0.5, 10, 20 + i * (w - 40) / 5.0 + 0.5,
                   h - 20, 1, grid);
        synth_line(&s, 20, 10 + i * (h - 30) / 5.0 + 0.5, w - 20, 10 + i * (h - 30) / 5.0 + 0.5,
                   1, grid);
    }
    synth_line(&s, 20.5, 10, 20.5, h - 20, 1, black);
    synth_line(&s, 20, h - 19.5, w - 20, h - 19.5, 1, black);
    double px = 20, py = h / 2.0;
    for (int i = 1; i <= 60; i++) {
        double x = 20 + i * (w - 40) / 60.0;
        double y = h / 2.0 - (h / 3.0) * sin(i * 0.15) + curve_shift_px;
        synth_line(&s, px, py, x, y, 2, blue);
        px = x;
        py = y;
    }
    synth_line(&s, 20, h - 30, w - 20, 20, 1.5, orange);
    synth_rect(&s, w - 60, 14, w - 26, 26, black);
    return s;
}

/* Deterministic +-amp wobble on pixels that are not background (edges and ink), the way a
 * different rasteriser moves anti-aliased coverage. */
static inline void synth_wobble(synth_image *s, int amp, uint8_t background, int everywhere)
{
    uint32_t state = 12345u;
    for (int y = 0; y < s->h; y++)
        for (int x = 0; x < s->w; x++) {
            uint8_t *p = synth_at(s, x, y);
            if (!everywhere && p[0] == background && p[1] == background && p[2] == background)
                continue;
            state = state * 1664525u + 1013904223u;
            int d = (int)((state >> 16) % (uint32_t)(2 * amp + 1)) - amp;
            for (int c = 0; c < 3; c++) {
                int v = p[c] + d;
                p[c] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
            }
        }
}

#endif
