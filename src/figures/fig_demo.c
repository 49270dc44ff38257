/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The `demo` figure: a showcase of the chart layer, not a ride analysis. Upper panel: the
 * base-excitation transmissibility of a single-degree-of-freedom mount (log frequency axis,
 * three damping ratios in different line styles, markers, the phase on a secondary axis, a
 * filled envelope, an isolation band, reference lines, an annotated resonance). Lower panel:
 * a car's side elevation in drawing mode (polygons, circles, arcs, a dimension line, text).
 */
#include "fig_common.h"
#include "fig_demo.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>

#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/transmissibility.h"

enum { DEMO_POINTS = 600, DEMO_SAMPLES = 12 };

#define DEMO_FN_HZ 1.2 /* natural frequency of the mount */
#define ZETA "\xce\xb6" /* U+03B6 */

/* Phase (deg, lag negative) of base excitation at frequency ratio r. */
static double phase_deg(double r, double zeta)
{
    return fr_base_transmissibility_phase_rad(r, zeta) * 180 / M_PI;
}

static void add_response_panel(fr_chart *c, fr_dataset *data)
{
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){
               .title = "Base-excited mount, fn = 1.2 Hz",
               .height_weight = 3,
               .x = {.label = "Frequency (Hz)", .scale = FR_SCALE_LOG10, .min = 0.1, .max = 30,
                     .grid = FR_GRID_MAJOR_MINOR},
               .y = {.label = "Transmissibility |X/Y| (-)", .min = 0, .max = 4},
               .y2 = {.label = "Phase (deg)", .min = -180, .max = 0, .tick_step = 45}});
    static const double zetas[3] = {0.15, 0.3, 0.6};
    static const fr_line_style styles[3] = {FR_LINE_SOLID, FR_LINE_DASHED, FR_LINE_DOTTED};
    double f[DEMO_POINTS], t[3][DEMO_POINTS], lo[DEMO_POINTS], hi[DEMO_POINTS];
    double ph[DEMO_POINTS];
    for (int i = 0; i < DEMO_POINTS; i++)
        f[i] = pow(10, -1 + (log10(30) + 1) * i / (DEMO_POINTS - 1));
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < DEMO_POINTS; i++)
            t[k][i] = fr_base_transmissibility(f[i] / DEMO_FN_HZ, zetas[k]);
    for (int i = 0; i < DEMO_POINTS; i++) {
        lo[i] = fmin(t[0][i], t[2][i]);
        hi[i] = fmax(t[0][i], t[2][i]);
        ph[i] = phase_deg(f[i] / DEMO_FN_HZ, 0.3);
    }
    /* Background first: the isolation region and the envelope of the damping range. */
    const fr_fill_style iso = {.color = fr_chart_palette_alpha(FR_HUE_GREEN, 28)};
    fr_panel_add_vband(p, DEMO_FN_HZ * sqrt(2.0), 30, "isolation", &iso);
    fr_panel_add_band(p, ZETA " 0.15 to 0.6 envelope", f, lo, hi, DEMO_POINTS,
                      &(fr_fill_style){.color = fr_chart_palette_alpha(FR_HUE_SKY, 60)});
    fr_panel_add_hband(p, 0, 0.5, "comfort zone |X/Y| < 0.5",
                       &(fr_fill_style){.color = fr_chart_palette_alpha(FR_HUE_ORANGE, 40)});
    fr_panel_set_label_opts(p, &(fr_label_opts){.short_text = "comfort zone"});
    for (int k = 0; k < 3; k++) {
        char label[48];
        snprintf(label, sizeof label, ZETA " = %.2g", zetas[k]);
        /* The lightest damping also carries markers: the legend shows line and marker. */
        fr_panel_add_line(p, label, f, t[k], DEMO_POINTS,
                          &(fr_series_style){.color = fr_chart_palette((size_t)k),
                                             .line = styles[k],
                                             .marker = k == 0 ? FR_MARKER_TRIANGLE : 0,
                                             .marker_every = 50});
        fr_dataset_add_series(data, label, &FR_Q_frequency_hz, f, &FR_Q_transmissibility, t[k], DEMO_POINTS);
    }
    fr_panel_add_line(p, "phase, " ZETA " = 0.3", f, ph, DEMO_POINTS,
                      &(fr_series_style){.color = fr_chart_palette(4), .line = FR_LINE_DASH_DOT,
                                         .width_lpx = 2, .on_y2 = true});
    double ph_rad[DEMO_POINTS]; /* every export is SI: radians (the chart reads degrees) */
    for (size_t i = 0; i < DEMO_POINTS; i++)
        ph_rad[i] = ph[i] * M_PI / 180.0;
    fr_dataset_add_series(data, "phase", &FR_Q_frequency_hz, f, &FR_Q_phase_rad, ph_rad,
                          DEMO_POINTS);
    /* "Measured" points: the model at 12 frequencies with a fixed scatter. */
    static const double scatter[DEMO_SAMPLES] = {0.03, -0.02, 0.05, -0.04, 0.08, -0.1,
                                                 0.06, -0.05, 0.02, -0.03, 0.01, -0.01};
    double fs[DEMO_SAMPLES], ts[DEMO_SAMPLES];
    for (int i = 0; i < DEMO_SAMPLES; i++) {
        fs[i] = pow(10, -0.7 + 1.7 * i / (DEMO_SAMPLES - 1));
        ts[i] = fr_base_transmissibility(fs[i] / DEMO_FN_HZ, 0.3) * (1 + scatter[i]);
    }
    fr_panel_add_line(p, "test rig", fs, ts, DEMO_SAMPLES,
                      &(fr_series_style){.color = fr_chart_palette(3), .line = FR_LINE_NONE,
                                         .marker = FR_MARKER_SQUARE, .marker_size_px = 11});
    fr_dataset_add_series(data, "test rig", &FR_Q_frequency_hz, fs, &FR_Q_transmissibility, ts, DEMO_SAMPLES);
    fr_panel_add_hline(p, 1.0, "unity gain", &(fr_series_style){.line = FR_LINE_DASHED});
    fr_panel_set_label_opts(p, &(fr_label_opts){.short_text = "1", .priority = FR_PRIORITY_LOW});
    /* fn is in the panel title too: its label may give way */
    fr_panel_add_vline(p, DEMO_FN_HZ, "fn", &(fr_series_style){.line = FR_LINE_DOTTED});
    fr_panel_set_label_opts(p, &(fr_label_opts){.priority = FR_PRIORITY_LOW});
    double peak = fr_base_transmissibility(1.0, zetas[0]);
    fr_panel_add_text(p, &(fr_annotation){.text = "resonance, " ZETA " = 0.15", .x = 0.18,
                                          .y = 3.0, .arrow = true, .arrow_x = DEMO_FN_HZ * 0.98,
                                          .arrow_y = peak});
    fr_panel_add_point(p, DEMO_FN_HZ * sqrt(2.0), 1.0, "\xe2\x88\x9a" "2 fn",
                       &(fr_series_style){.marker = FR_MARKER_CIRCLE, .marker_size_px = 12});
    fr_panel_add_point(p, 20, 0.02 + fr_base_transmissibility(20 / DEMO_FN_HZ, 0.6), "cross",
                       &(fr_series_style){.marker = FR_MARKER_CROSS, .marker_size_px = 14,
                                          .color = fr_chart_palette(1)});
    fr_dataset_add_scalar(data, &FR_Q_natural_freq_hz, DEMO_FN_HZ, "natural frequency");
    fr_dataset_add_scalar(data, &FR_Q_peak_transmissibility, peak, "at fn, zeta 0.15");
}

static void add_elevation_panel(fr_chart *c, fr_dataset *data)
{
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){.title = "Side elevation (m)", .height_weight = 2, .drawing = true,
                            .x = {.hidden = true}, .y = {.hidden = true},
                            .legend = FR_LEGEND_NONE});
    const double wheelbase_m = 2.6, r_wheel_m = 0.32, front_x = 0.0, rear_x = wheelbase_m;
    /* Body outline: bonnet, windscreen, roof, rear screen, boot; clockwise from the front. */
    static const double bx[] = {-0.85, -0.85, -0.7, 0.45, 1.05, 2.25, 2.95, 3.45, 3.45, 3.35};
    static const double by[] = {0.22, 0.55, 0.72, 0.82, 1.32, 1.34, 0.9, 0.85, 0.5, 0.22};
    fr_panel_add_polygon(p, bx, by, sizeof bx / sizeof bx[0],
                         &(fr_shape_style){.fill = {220, 228, 236, 255}, .width_lpx = 2.5});
    /* Windows as a second, darker polygon. */
    static const double wx[] = {1.12, 2.18, 2.72, 0.6};
    static const double wy[] = {1.24, 1.26, 0.92, 0.88};
    fr_panel_add_polygon(p, wx, wy, 4,
                         &(fr_shape_style){.fill = {150, 180, 205, 255}, .line = FR_LINE_NONE});
    const double axle_x[2] = {front_x, rear_x};
    for (int i = 0; i < 2; i++) {
        /* Wheel arch above the wheel, then tyre and hub. */
        fr_panel_add_arc(p, axle_x[i], r_wheel_m, r_wheel_m + 0.07, 0, 180,
                         &(fr_shape_style){.width_lpx = 2.5});
        fr_panel_add_circle(p, axle_x[i], r_wheel_m, r_wheel_m,
                            &(fr_shape_style){.fill = {60, 60, 60, 255}});
        fr_panel_add_circle(p, axle_x[i], r_wheel_m, r_wheel_m * 0.5,
                            &(fr_shape_style){.fill = {190, 190, 190, 255}, .width_lpx = 1.5});
    }
    /* Ground line. */
    const double gx[4] = {-1.2, 3.8, 3.8, -1.2}, gy[4] = {0, 0, -0.04, -0.04};
    fr_panel_add_polygon(p, gx, gy, 4,
                         &(fr_shape_style){.fill = {120, 120, 120, 255}, .line = FR_LINE_NONE});
    fr_panel_add_dimension(p, front_x, 0, rear_x, 0, -0.3, "wheelbase 2.60 m", NULL);
    fr_panel_add_dimension(p, 3.45, 0, 3.45, 1.34, -0.3, "1.34 m", NULL);
    const double cg_x = 1.15, cg_y = 0.55;
    fr_panel_add_point(p, cg_x, cg_y, "CG", &(fr_series_style){.color = fr_chart_palette(1),
                                                               .marker = FR_MARKER_CIRCLE,
                                                               .marker_size_px = 14});
    fr_panel_add_text(p, &(fr_annotation){.text = "front axle", .x = -0.9, .y = 1.3,
                                          .anchor = FR_ANCHOR_LEFT, .arrow = true,
                                          .arrow_x = front_x, .arrow_y = r_wheel_m + 0.05});
    fr_dataset_add_scalar(data, &FR_Q_wheelbase_m, wheelbase_m, "drawn wheelbase");
}

static fr_status build_demo(const fr_figure_request *req, fr_chart **chart_out,
                            fr_dataset *data, fr_error *err)
{
    fr_chart *c = fr_fig_chart(req, "flatride chart features", err);
    if (!c)
        return err->status;
    add_response_panel(c, data);
    add_elevation_panel(c, data);
    return fr_fig_finish(c, data, chart_out, err);
}

const fr_figure_def *fr_demo_figure(void)
{
    static const fr_figure_def def = {
        .name = "demo",
        .kind = FR_ITEM_FIGURE,
        .summary = {.text = "chart features: log axis, styles, markers, y2, bands, annotations, drawing"},
        .width_lpx = 1600,
        .height_lpx = 1000,
        .default_vehicle = "course",
        .applies = NULL,
        .build = build_demo,
        .not_in_report = true,
    };
    return &def;
}
