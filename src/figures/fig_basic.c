/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The catalogue's basic part: the renderer's showcase (`demo`) and the standard benchmark
 * chart (`bench-gain`: the course car's road gain for three damping ratios, as in the
 * matplotlib, gnuplot and PLplot anchors).
 */
#include <math.h>
#include <stdio.h>

#include "catalogue_parts.h"
#include "fig_common.h"
#include "fig_demo.h"
#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/quarter.h"
#include "flatride/transmissibility.h"
#include "flatride/vehicle.h"

enum { BENCH_POINTS = 2000, BENCH_CURVES = 3 };

/* Curves at the vehicle's damping ratio and 0.1 either side: the course car (zeta 0.3) gives
 * the standard 0.2 / 0.3 / 0.4; --set quarter.damping_ratio=Z moves the set (report workload). */
static fr_status build_bench_gain(const fr_figure_request *req, fr_chart **chart_out,
                                  fr_dataset *data, fr_error *err)
{
    fr_quarter_car base;
    if (fr_vehicle_quarter_car(req->vehicle, &base, err) != FR_OK)
        return err->status;
    double centre = fr_quarter_damping_ratio(&base);
    double f_hz[BENCH_POINTS];
    fr_logspace(0.1, 25.0, BENCH_POINTS, f_hz);

    fr_chart *c = fr_fig_chart(req, "Sprung mass transmissibility", err);
    if (!c)
        return err->status;
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){.x = {.label = "Frequency (Hz)", .scale = FR_SCALE_LOG10,
                                  .min = 0.1, .max = 25.0, .grid = FR_GRID_MAJOR},
                            .y = {.label = "Gain |zs/zr|", .min = 0.0, .max = 3.0,
                                  .grid = FR_GRID_MAJOR},
                            .legend = FR_LEGEND_TOP_RIGHT});
    double gain[BENCH_POINTS];
    for (int k = 0; k < BENCH_CURVES; k++) {
        double zeta = centre + 0.1 * (k - 1);
        if (!(zeta >= 0.0)) {
            fr_chart_destroy(c);
            return fr_error_set(err, FR_ERR_INPUT,
                                "bench-gain: damping ratio %.3g leaves %.3g below 0", centre,
                                zeta);
        }
        fr_quarter_car q = fr_quarter_with_damping_ratio(&base, zeta);
        if (fr_quarter_gain_magnitudes(&q, f_hz, BENCH_POINTS, gain, NULL, NULL, err) != FR_OK) {
            fr_chart_destroy(c);
            return err->status;
        }
        char label[32];
        snprintf(label, sizeof label, "\xce\xb6 = %.3g", zeta); /* U+03B6 zeta */
        fr_panel_add_line(p, label, f_hz, gain, BENCH_POINTS, NULL);
        fr_dataset_add_series(data, label, &FR_Q_frequency_hz, f_hz, &FR_Q_road_gain, gain, BENCH_POINTS);
    }
    return fr_fig_finish(c, data, chart_out, err);
}

static fr_status bench_applies(const fr_vehicle *v, fr_error *err)
{
    fr_quarter_car q;
    return fr_vehicle_quarter_car(v, &q, err);
}

const fr_figure_def *fr_figures_part_basic(size_t *count)
{
    static const fr_figure_def defs[] = {
        {.name = "bench-gain",
         .kind = FR_ITEM_FIGURE,
         .summary = {.text = "standard benchmark chart: road gain for three damping ratios"},
         .width_lpx = 1600,
         .height_lpx = 1000,
         .default_vehicle = "course",
         .applies = bench_applies,
         .build = build_bench_gain,
         .not_in_report = true},
    };
    *count = sizeof defs / sizeof defs[0];
    return defs;
}

/* The demo entry lives with the chart code it exercises (fig_demo.c). */
const fr_figure_def *fr_figures_part_demo(size_t *count)
{
    *count = 1;
    return fr_demo_figure();
}
