/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "scenes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static const fr_rgba red = {255, 0, 0, 255}, blue = {0, 0, 255, 255}, green = {0, 255, 0, 255};

fr_drawlist *scene_orientation(void)
{
    fr_drawlist *dl = fr_drawlist_create(64, 48, blue, NULL);
    fr_drawlist_rect(dl, (fr_rect_px){8, 8, 16, 40}, red);
    fr_drawlist_rect(dl, (fr_rect_px){8, 8, 40, 16}, red);
    fr_drawlist_rect(dl, (fr_rect_px){8, 20, 32, 26}, red);
    fr_drawlist_rect(dl, (fr_rect_px){56, 40, 60, 44}, green);
    return dl;
}

static void label(fr_drawlist *dl, const char *s, float x, float y, float size, int anchor,
                  int rot, fr_font_style font)
{
    fr_text_style ts = {.size_px = size, .color = {34, 34, 34, 255}, .font = font,
                        .anchor = anchor, .rotation_deg = rot};
    fr_drawlist_text(dl, s, x, y, &ts);
}

fr_drawlist *scene_mixed(const fr_fontset *fs)
{
    (void)fs;
    fr_drawlist *dl = fr_drawlist_create(640, 400, (fr_rgba){255, 255, 255, 255}, NULL);
    fr_stroke_style axis = {.width_px = 1, .color = {0, 0, 0, 255}, .snap = true};
    fr_stroke_style grid = {.width_px = 1, .color = {0, 0, 0, 40}, .snap = true};
    float frame[] = {60, 20, 620, 20, 620, 360, 60, 360};
    axis.closed = true;
    fr_drawlist_fill(dl, (float[]){400, 60, 560, 60, 600, 200, 480, 300, 380, 180}, 5,
                     (fr_rgba){230, 159, 0, 120});
    /* a star: even-odd leaves a hole in the middle */
    float star[10];
    for (int i = 0; i < 5; i++) {
        double a = -M_PI / 2 + i * 4 * M_PI / 5;
        star[2 * i] = (float)(160 + 70 * cos(a));
        star[2 * i + 1] = (float)(250 + 70 * sin(a));
    }
    fr_drawlist_fill(dl, star, 5, (fr_rgba){86, 180, 233, 255});
    for (int i = 1; i < 6; i++) {
        float y = 20 + i * 340.0f / 6;
        fr_drawlist_stroke(dl, (float[]){60, y, 620, y}, 2, &grid);
    }
    fr_drawlist_stroke(dl, frame, 4, &axis);
    fr_drawlist_clip(dl, (fr_rect_px){60, 20, 620, 360});
    enum { N = 400 };
    float xy[2 * N];
    for (int i = 0; i < N; i++) {
        xy[2 * i] = 60 + i * 560.0f / (N - 1);
        xy[2 * i + 1] = 190 - 150 * (float)sin(i * 0.05) * (float)exp(-i * 0.004);
    }
    xy[2 * 200 + 1] = NAN;
    fr_stroke_style data = {.width_px = 2, .color = {0, 114, 178, 255}};
    fr_drawlist_stroke(dl, xy, N, &data);
    for (int i = 0; i < N; i++)
        xy[2 * i + 1] = 330 - 0.4f * (float)i;
    fr_stroke_style dashed = {.width_px = 1.5f, .color = {213, 94, 0, 255}, .dash_px = {8, 4},
                              .n_dash = 2};
    fr_drawlist_stroke(dl, xy, N, &dashed);
    /* far-away coordinates, clipped */
    fr_stroke_style far = {.width_px = 3, .color = {0, 158, 115, 200}};
    fr_drawlist_stroke(dl, (float[]){-1e30f, -1e30f, 300, 200, 1e9f, 1e8f}, 3, &far);
    fr_drawlist_clip_none(dl);
    label(dl, "Sprung mass transmissibility", 340, 14, 16, FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM,
          0, FR_FONT_BOLD);
    label(dl, "Gain |zs/zr|", 20, 190, 13, FR_ANCHOR_CENTER | FR_ANCHOR_MIDDLE, 90,
          FR_FONT_REGULAR);
    label(dl, "Frequency (Hz) \xCE\xB6 = 0.3, \xCE\xB8, \xCE\xBC, 20 \xC2\xB0" "C, m/s\xC2\xB2",
          340, 380, 13, FR_ANCHOR_CENTER | FR_ANCHOR_TOP, 0, FR_FONT_REGULAR);
    label(dl, "AV Wa To", 70, 50, 20, FR_ANCHOR_LEFT | FR_ANCHOR_BASELINE, 0, FR_FONT_REGULAR);
    return dl;
}

/* Road-input gain of the quarter car (single dof with damping ratio zeta), r = f/fn. */
static double gain(double f_hz, double zeta)
{
    double r = f_hz / 1.2;
    double num = 1 + (2 * zeta * r) * (2 * zeta * r);
    double den = (1 - r * r) * (1 - r * r) + (2 * zeta * r) * (2 * zeta * r);
    return sqrt(num / den);
}

fr_drawlist *scene_standard_chart(const fr_fontset *fs, double shift)
{
    (void)fs;
    const int W = 1600, H = 1000;
    const float L = 110, R = 1560, T = 70, B = 900;
    fr_drawlist *dl = fr_drawlist_create(W, H, (fr_rgba){255, 255, 255, 255}, NULL);
    fr_stroke_style grid = {.width_px = 1, .color = {0, 0, 0, 38}, .snap = true};
    fr_stroke_style axis = {.width_px = 1, .color = {0, 0, 0, 255}, .snap = true};
    fr_stroke_style tick = axis;
    char buf[32];
    /* log x 0.1 .. 25 */
    double lx0 = log10(0.1), lx1 = log10(25);
#define XPX(f) ((float)(L + (log10(f) - lx0) / (lx1 - lx0) * (R - L)))
#define YPX(v) ((float)(B - (v) / 3.0 * (B - T)))
    const double xt[] = {0.1, 1, 10};
    for (int i = 0; i < 3; i++) {
        float x = XPX(xt[i]);
        fr_drawlist_stroke(dl, (float[]){x, T, x, B}, 2, &grid);
        fr_drawlist_stroke(dl, (float[]){x, B, x, B + 8}, 2, &tick);
        snprintf(buf, sizeof buf, "%g", xt[i]);
        fr_text_style ts = {.size_px = 18, .color = {34, 34, 34, 255},
                            .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_TOP};
        fr_drawlist_text(dl, buf, x, B + 12, &ts);
    }
    for (int d = -1; d <= 1; d++)
        for (int m = 2; m <= 9; m++) {
            double f = m * pow(10, d);
            if (f > 25)
                break;
            float x = XPX(f);
            fr_drawlist_stroke(dl, (float[]){x, B, x, B + 4}, 2, &tick);
            if (m == 2 || m == 5) {
                snprintf(buf, sizeof buf, "%g", f);
                fr_text_style ts = {.size_px = 15, .color = {80, 80, 80, 255},
                                    .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_TOP};
                fr_drawlist_text(dl, buf, x, B + 10, &ts);
            }
        }
    for (int i = 0; i <= 12; i++) {
        double v = i * 0.25;
        float y = YPX(v);
        if (i % 2 == 0) {
            fr_drawlist_stroke(dl, (float[]){L, y, R, y}, 2, &grid);
            snprintf(buf, sizeof buf, "%.1f", v);
            fr_text_style ts = {.size_px = 18, .color = {34, 34, 34, 255},
                                .anchor = FR_ANCHOR_RIGHT | FR_ANCHOR_MIDDLE};
            fr_drawlist_text(dl, buf, L - 12, y, &ts);
        }
        fr_drawlist_stroke(dl, (float[]){L - (i % 2 ? 4 : 8), y, L, y}, 2, &tick);
    }
    axis.closed = true;
    fr_drawlist_stroke(dl, (float[]){L, T, R, T, R, B, L, B}, 4, &axis);
    static const fr_rgba colors[3] = {{0, 114, 178, 255}, {213, 94, 0, 255}, {0, 158, 115, 255}};
    enum { N = 2000 };
    float *xy = malloc(2 * N * sizeof *xy);
    fr_drawlist_clip(dl, (fr_rect_px){L, T, R, B});
    for (int c = 0; c < 3; c++) {
        double zeta = 0.2 + 0.1 * c + shift;
        for (int i = 0; i < N; i++) {
            double f = pow(10, lx0 + (lx1 - lx0) * i / (N - 1));
            xy[2 * i] = XPX(f);
            xy[2 * i + 1] = YPX(gain(f, zeta));
        }
        fr_stroke_style st = {.width_px = 2, .color = colors[c]};
        fr_drawlist_stroke(dl, xy, N, &st);
    }
    fr_drawlist_clip_none(dl);
    free(xy);
    /* legend */
    float lx = R - 260, ly = T + 20;
    fr_drawlist_rect(dl, (fr_rect_px){lx, ly, lx + 240, ly + 110}, (fr_rgba){255, 255, 255, 230});
    fr_stroke_style lb = {.width_px = 1, .color = {204, 204, 204, 255}, .snap = true,
                          .closed = true};
    fr_drawlist_stroke(dl, (float[]){lx, ly, lx + 240, ly, lx + 240, ly + 110, lx, ly + 110}, 4,
                       &lb);
    for (int c = 0; c < 3; c++) {
        float y = ly + 25 + c * 30;
        fr_stroke_style st = {.width_px = 2, .color = colors[c]};
        fr_drawlist_stroke(dl, (float[]){lx + 15, y, lx + 55, y}, 2, &st);
        snprintf(buf, sizeof buf, "\xCE\xB6 = %.2f", 0.2 + 0.1 * c + shift);
        fr_text_style ts = {.size_px = 18, .color = {34, 34, 34, 255},
                            .anchor = FR_ANCHOR_LEFT | FR_ANCHOR_MIDDLE};
        fr_drawlist_text(dl, buf, lx + 65, y, &ts);
    }
    fr_text_style title = {.size_px = 24, .color = {0, 0, 0, 255}, .font = FR_FONT_BOLD,
                           .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM};
    fr_drawlist_text(dl, "Sprung mass transmissibility", (L + R) / 2, T - 14, &title);
    fr_text_style xl = {.size_px = 20, .color = {0, 0, 0, 255},
                        .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_TOP};
    fr_drawlist_text(dl, "Frequency (Hz)", (L + R) / 2, B + 45, &xl);
    xl.rotation_deg = 90;
    xl.anchor = FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM;
    fr_drawlist_text(dl, "Gain |zs/zr|", L - 60, (T + B) / 2, &xl);
    return dl;
#undef XPX
#undef YPX
}
