/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figures `step-quarter`, `step-half`, `random-response`, `lmv`; table `step-metrics`. */
#include <complex.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fig_common.h"
#include "fig_pitch.h"
#include "flatride/display_units.h"
#include "flatride/lmv.h"
#include "flatride/quarter.h"
#include "flatride/response.h"
#include "flatride/transmissibility.h"

static const fr_rgba k_grey = { 110, 110, 110, 255 };

/* The study's step (or bump when a bump length is set) at its speed, over study.duration at
 * study.time_step: every condition a study key (given, or the key table's default). */
static fr_road_input step_input(const fr_vehicle *v, fr_response_config *cfg)
{
    fr_study s;
    fr_vehicle_study(v, &s);
    fr_road_input in;
    memset(&in, 0, sizeof in);
    in.kind = s.bump_length_m > 0 ? FR_ROAD_BUMP : FR_ROAD_STEP;
    in.height_m = s.bump_height_m;
    in.length_m = s.bump_length_m;
    in.speed_m_per_s = s.speed_m_per_s; /* > 0: the key table's check and default */
    in.simultaneous = strcmp(fr_vehicle_text(v, "study.wheel_timing"), "simultaneous") == 0;
    *cfg = (fr_response_config){.duration_s = s.duration_s, .dt_s = s.time_step_s};
    return in;
}

/* The discretisation note of a response sampled at dt_s. */
static void discretisation_note(fr_dataset *data, double dt_s)
{
    char note[96], ms[32];
    snprintf(note, sizeof note, "exact zero-order hold (matrix exponential), dt %s ms",
             fr_fmt_sig(dt_s * 1e3, 3, ms, sizeof ms));
    fr_dataset_add_note_as(data, FR_NOTE_METHOD, "discretisation", note);
}

static void scaled(const double *x, size_t n, double k, double *out)
{
    for (size_t i = 0; i < n; i++)
        out[i] = x[i] * k;
}

static void metrics_scalars(fr_dataset *d, const fr_vehicle *v, const char *prefix,
                            const fr_response *r)
{
    const fr_response_metrics *m = &r->metrics;
    char key[96];
#define S(name, val)                                                                         \
    do {                                                                                     \
        snprintf(key, sizeof key, "%s_%s", prefix, name);                                    \
        fr_dataset_add_scalar_id(d, key, val, NULL);                                         \
    } while (0)
    S("sprung_max_m", m->sprung_max_m);
    S("sprung_min_m", m->sprung_min_m);
    S("accel_max_m_per_s2", m->accel_max_m_s2);
    S("accel_min_m_per_s2", m->accel_min_m_s2);
    S("rms_accel_m_per_s2", m->rms_accel_m_s2);
    S("rms_window_start_s", m->rms_start_s);
    S("rms_window_end_s", m->rms_end_s);
    for (int w = 0; w < r->wheels; w++) {
        const char *end = r->wheels == 1 ? "" : (w == 0 ? "front_" : "rear_");
        char nm[64];
        snprintf(nm, sizeof nm, "%sunsprung_max_m", end);
        S(nm, m->unsprung_max_m[w]);
        snprintf(nm, sizeof nm, "%stravel_max_m", end);
        S(nm, m->travel_max_m[w]);
        snprintf(nm, sizeof nm, "%stravel_min_m", end);
        S(nm, m->travel_min_m[w]);
        snprintf(nm, sizeof nm, "%swheel_deflection_max_m", end);
        S(nm, m->wheel_defl_max_m[w]);
        snprintf(nm, sizeof nm, "%swheel_deflection_min_m", end);
        S(nm, m->wheel_defl_min_m[w]);
        snprintf(nm, sizeof nm, "%stire_load_max_n", end);
        S(nm, m->tire_load_max_n[w]);
        snprintf(nm, sizeof nm, "%stire_load_min_n", end);
        S(nm, m->tire_load_min_n[w]);
    }
    if (r->pitch_rad) {
        S("pitch_max_rad", m->pitch_max_rad);
        S("pitch_min_rad", m->pitch_min_rad);
    }
#undef S
    fp_lift_off_data(d, v, prefix, r);
}

/* Three stacked panels sharing time: displacements, body acceleration, travel and tire, in
 * the vehicle's display units (mm, m/s² or in, in/s²). */
static fr_status response_chart(const fr_figure_request *req, const fr_title *title,
                                const fr_response *r, bool half, fr_chart **out, fr_error *err)
{
    fr_chart *c = fr_fig_chart_titled(req, title, err);
    if (!c)
        return err ? err->status : FR_ERR_NOMEM;
    const size_t n = r->n;
    double *buf = malloc(sizeof(double) * 4 * n);
    if (!buf) {
        fr_chart_destroy(c);
        return fr_error_set(err, FR_ERR_NOMEM, "response figure: out of memory");
    }
    double *tmp[4] = { buf, buf + n, buf + 2 * n, buf + 3 * n };
    double tmax = r->t_s[n - 1];
    const fr_unit_system sys = fr_vehicle_unit_system(req->vehicle);
    const fr_display_unit *len = fr_display_unit_of(sys, FR_KIND_LENGTH, FR_SCALE_PART);
    const fr_display_unit *acc = fr_display_unit_of(sys, FR_KIND_ACCEL, FR_SCALE_PART);
    const double per_m = 1.0 / len->si_per_unit;
    fr_panel *p1 = fr_chart_add_panel(c, &(fr_panel_spec){
        .title = "Displacements", .height_weight = 1.3f,
        .x = { .label = "Time (s)", .min = 0, .max = tmax }, .y = { .label = len->text, .include_zero = true },
        .legend = FR_LEGEND_BOTTOM_RIGHT });
    fr_panel *p2 = fr_chart_add_panel(c, &(fr_panel_spec){
        .share_x = true, .title = "Body acceleration at the c.g.",
        .x = { .label = "Time (s)", .min = 0, .max = tmax }, .y = { .label = acc->text }, .legend = FR_LEGEND_NONE });
    char t3[256];
    fp_lift_off_title(req->vehicle, &r, 1, "Suspension travel (body - wheel) and tire deflection (wheel - road)",
                      t3, sizeof t3);
    fr_panel *p3 = fr_chart_add_panel(c, &(fr_panel_spec){
        .share_x = true, .title = t3,
        .x = { .label = "Time (s)", .min = 0, .max = tmax }, .y = { .label = len->text },
        .legend = FR_LEGEND_BOTTOM_RIGHT });
    scaled(r->sprung_m, n, per_m, tmp[0]);
    fr_panel_add_line(p1, "body at the c.g.", r->t_s, tmp[0], n, &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE) });
    for (int w = 0; w < r->wheels; w++) {
        const char *end = r->wheels == 1 ? "" : (w == 0 ? " front" : " rear");
        char lab[64];
        scaled(r->unsprung_m[w], n, per_m, tmp[1]);
        snprintf(lab, sizeof lab, "wheel%s", end);
        fr_panel_add_line(p1, lab, r->t_s, tmp[1], n,
                          &(fr_series_style){ .color = w == 0 ? fr_chart_palette(FR_HUE_VERMILLION) : fr_chart_palette(FR_HUE_ORANGE), .width_lpx = 2 });
        scaled(r->road_m[w], n, per_m, tmp[2]);
        snprintf(lab, sizeof lab, "road%s", end);
        fr_panel_add_line(p1, lab, r->t_s, tmp[2], n,
                          &(fr_series_style){ .color = k_grey, .width_lpx = 2,
                                              .line = w == 0 ? FR_LINE_DASHED : FR_LINE_DOTTED });
        scaled(r->travel_m[w], n, per_m, tmp[3]);
        snprintf(lab, sizeof lab, "suspension travel%s", end);
        fr_panel_add_line(p3, lab, r->t_s, tmp[3], n,
                          &(fr_series_style){ .color = w == 0 ? fr_chart_palette(FR_HUE_GREEN) : fr_chart_palette(FR_HUE_BLUE), .width_lpx = 2.5f });
        for (size_t k = 0; k < n; k++)
            tmp[3][k] = per_m * (r->unsprung_m[w][k] - r->road_m[w][k]);
        snprintf(lab, sizeof lab, "tire deflection%s", end);
        fr_panel_add_line(p3, lab, r->t_s, tmp[3], n,
                          &(fr_series_style){ .color = w == 0 ? fr_chart_palette(FR_HUE_VERMILLION) : fr_chart_palette(FR_HUE_ORANGE), .width_lpx = 2,
                                              .line = FR_LINE_DASHED });
    }
    scaled(r->accel_m_s2, n, 1.0 / acc->si_per_unit, tmp[0]);
    fr_panel_add_line(p2, "body acceleration", r->t_s, tmp[0], n,
                      &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE) });
    fp_lift_off_marks(p3, req->vehicle, r);
    char lab[128], n1[32], n2[32], n3[32], n4[32], n5[32];
    snprintf(lab, sizeof lab, "max %s, min %s %s; RMS %s %s over %s-%s s",
             fr_fmt_fixed(fr_display_from_si(acc, r->metrics.accel_max_m_s2), 2, n1, sizeof n1),
             fr_fmt_fixed(fr_display_from_si(acc, r->metrics.accel_min_m_s2), 2, n2, sizeof n2),
             acc->text, fr_fmt_fixed(fr_display_from_si(acc, r->metrics.rms_accel_m_s2), 3, n3, sizeof n3),
             acc->text,
             fr_fmt_fixed(r->metrics.rms_start_s, 1, n4, sizeof n4),
             fr_fmt_fixed(r->metrics.rms_end_s, 1, n5, sizeof n5));
    fr_panel_add_hline(p2, 0.0, lab, &(fr_series_style){ .color = k_grey, .width_lpx = 1 });
    (void)half;
    free(buf);
    *out = c;
    return FR_OK;
}

static void add_series(fr_dataset *d, const char *prefix, const fr_response *r)
{
    char lab[80];
    snprintf(lab, sizeof lab, "%s body", prefix);
    fr_dataset_add_series(d, lab, &FR_Q_time_s, r->t_s, &FR_Q_displacement_m, r->sprung_m, r->n);
    snprintf(lab, sizeof lab, "%s body acceleration", prefix);
    fr_dataset_add_series(d, lab, &FR_Q_time_s, r->t_s, &FR_Q_acceleration_m_per_s2, r->accel_m_s2, r->n);
    for (int w = 0; w < r->wheels; w++) {
        const char *end = r->wheels == 1 ? "" : (w == 0 ? " front" : " rear");
        snprintf(lab, sizeof lab, "%s wheel%s", prefix, end);
        fr_dataset_add_series(d, lab, &FR_Q_time_s, r->t_s, &FR_Q_displacement_m, r->unsprung_m[w], r->n);
        snprintf(lab, sizeof lab, "%s road%s", prefix, end);
        fr_dataset_add_series(d, lab, &FR_Q_time_s, r->t_s, &FR_Q_elevation_m, r->road_m[w], r->n);
    }
    if (r->pitch_rad) {
        snprintf(lab, sizeof lab, "%s pitch", prefix);
        fr_dataset_add_series(d, lab, &FR_Q_time_s, r->t_s, &FR_Q_pitch_rad, r->pitch_rad, r->n);
    }
}

fr_status fp_build_step_quarter(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err)
{
    const fr_vehicle *v = req->vehicle;
    fr_quarter_car q;
    fr_status st = fr_vehicle_quarter_car(v, &q, err);
    if (st != FR_OK)
        return st;
    fr_response_config cfg;
    fr_road_input in = step_input(v, &cfg);
    fr_response r;
    st = fr_response_quarter(&q, &in, &cfg, &r, err);
    if (st != FR_OK)
        return st;
    char title[400], n1[32];
    fr_unit_system sys = fr_vehicle_unit_system(v);
    fr_display_format(fr_display_unit_of(sys, FR_KIND_LENGTH, FR_SCALE_PART), in.height_m, 3, n1,
                      sizeof n1);
    snprintf(title, sizeof title, "quarter car over a %s road %s", n1,
             in.kind == FR_ROAD_STEP ? "step" : "bump");
    st = response_chart(req, &(fr_title){.text = title, .vehicle = fr_vehicle_title(v)}, &r,
                        false, chart_out, err);
    if (st == FR_OK) {
        metrics_scalars(data, v, "quarter", &r);
        fp_peak_time_scalars(data, "quarter", &r);
        add_series(data, "quarter", &r);
        discretisation_note(data, cfg.dt_s);
        st = fr_fig_finish(*chart_out, data, chart_out, err);
    }
    fr_response_free(&r);
    return st;
}

fr_status fp_build_step_half(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err)
{
    const fr_vehicle *v = req->vehicle;
    fr_full_car car;
    fr_status st = fp_half_car(v, &car, err);
    if (st != FR_OK)
        return st;
    fr_response_config cfg;
    fr_road_input in = step_input(v, &cfg);
    fr_response r;
    st = fr_response_half(&car, &in, &cfg, &r, err);
    if (st != FR_OK)
        return st;
    char title[400], n1[32], n2[32], n3[32], lag[48];
    double l = car.cg_to_front_m + car.cg_to_rear_m;
    fr_unit_system sys = fr_vehicle_unit_system(v);
    fr_display_format(fr_display_unit_of(sys, FR_KIND_LENGTH, FR_SCALE_PART), in.height_m, 3, n1,
                      sizeof n1);
    fr_display_format(fr_display_unit_of(sys, FR_KIND_SPEED, FR_SCALE_PART), in.speed_m_per_s, 3,
                      n2, sizeof n2);
    if (in.simultaneous)
        snprintf(lag, sizeof lag, "both wheels at once");
    else
        snprintf(lag, sizeof lag, "rear %s s later", fr_fmt_fixed(l / in.speed_m_per_s, 3, n3, sizeof n3));
    snprintf(title, sizeof title, "half car, %s %s at %s (%s)", n1,
             in.kind == FR_ROAD_STEP ? "step" : "bump", n2, lag);
    st = response_chart(req, &(fr_title){.text = title, .vehicle = fr_vehicle_title(v)}, &r,
                        true, chart_out, err);
    if (st == FR_OK) {
        metrics_scalars(data, v, "half", &r);
        add_series(data, "half", &r);
        fr_dataset_add_scalar(data, &FR_Q_lag_s, l / in.speed_m_per_s, "wheelbase/speed");
        fp_peak_time_scalars(data, "half", &r);
        fr_dataset_add_note(data, "wheel_timing", in.simultaneous ? "both wheels at t = 0"
                                                                  : "rear wheel after l/V");
        st = fr_fig_finish(*chart_out, data, chart_out, err);
    }
    fr_response_free(&r);
    return st;
}

fr_status fp_build_random_response(const fr_figure_request *req, fr_chart **chart_out,
                                   fr_dataset *data, fr_error *err)
{
    const fr_vehicle *v = req->vehicle;
    fr_full_car car;
    fr_quarter_car q;
    fr_status st = fp_half_car(v, &car, err);
    if (st != FR_OK)
        return st;
    int has_q = fr_vehicle_quarter_car(v, &q, NULL) == FR_OK && fr_quarter_validate(&q, NULL) == FR_OK;
    fr_study s;
    fr_vehicle_study(v, &s);
    fr_road_input in;
    memset(&in, 0, sizeof in);
    in.kind = FR_ROAD_RANDOM;
    in.iso_class = s.road_class - 'A'; /* 'A'..'H': the key table's choices */
    in.seed = (unsigned long)s.seed;
    in.speed_m_per_s = s.speed_m_per_s; /* > 0: the key table's check and default */
    char roadname[48];
    const fr_road_psd road = fr_fig_study_road(v, roadname, sizeof roadname);
    in.psd = &road;
    fr_response_config cfg = {
        .duration_s = fmax(s.duration_s, s.random_duration_min_s),
        .dt_s = s.random_time_step_s,
        .rms_start_s = s.random_rms_start_s, /* leave out the start-up */
    };
    fr_response rh, rq;
    memset(&rq, 0, sizeof rq);
    st = fr_response_half(&car, &in, &cfg, &rh, err);
    if (st != FR_OK)
        return st;
    if (has_q && (st = fr_response_quarter(&q, &in, &cfg, &rq, err)) != FR_OK) {
        fr_response_free(&rh);
        return st;
    }
    char title[400], n1[32];
    const fr_display_unit *speed =
        fr_display_unit_of(fr_vehicle_unit_system(v), FR_KIND_SPEED, FR_SCALE_PART);
    snprintf(title, sizeof title, "random road, %s at %s %s (seed %lu)", roadname,
             fr_fmt_fixed(fr_display_from_si(speed, in.speed_m_per_s), 1, n1, sizeof n1),
             speed->text, in.seed);
    fr_chart *c = fr_fig_chart_titled(req, &(fr_title){.text = title,
                                                       .vehicle = fr_vehicle_title(v)},
                                      err);
    if (!c) {
        fr_response_free(&rh);
        fr_response_free(&rq);
        return err ? err->status : FR_ERR_NOMEM;
    }
    size_t n = rh.n;
    double *buf = malloc(sizeof(double) * 3 * n);
    if (!buf) {
        fr_chart_destroy(c);
        fr_response_free(&rh);
        fr_response_free(&rq);
        return fr_error_set(err, FR_ERR_NOMEM, "random response: out of memory");
    }
    double *tmp[3] = { buf, buf + n, buf + 2 * n };
    double tmax = rh.t_s[n - 1];
    const fr_unit_system sys = fr_vehicle_unit_system(v);
    const fr_display_unit *len = fr_display_unit_of(sys, FR_KIND_LENGTH, FR_SCALE_PART);
    const fr_display_unit *acc = fr_display_unit_of(sys, FR_KIND_ACCEL, FR_SCALE_PART);
    const double per_m = 1.0 / len->si_per_unit, per_acc = 1.0 / acc->si_per_unit;
    fr_panel *p1 = fr_chart_add_panel(c, &(fr_panel_spec){
        .title = "Road under the wheels and body displacement",
        .x = { .label = "Time (s)", .min = 0, .max = tmax },
        .y = { .label = len->text }, .legend = FR_LEGEND_BOTTOM_RIGHT });
    char t2[256];
    const fr_response *lifted[2] = { &rh, has_q ? &rq : NULL };
    fp_lift_off_title(v, lifted, 2, "Body acceleration (RMS after the first second)", t2,
                      sizeof t2);
    fr_panel *p2 = fr_chart_add_panel(c, &(fr_panel_spec){
        .share_x = true, .title = t2,
        .x = { .label = "Time (s)", .min = 0, .max = tmax }, .y = { .label = acc->text },
        .legend = FR_LEGEND_BOTTOM_RIGHT });
    scaled(rh.road_m[0], n, per_m, tmp[0]);
    fr_panel_add_line(p1, "road, front wheel", rh.t_s, tmp[0], n,
                      &(fr_series_style){ .color = k_grey, .width_lpx = 1.5f });
    scaled(rh.road_m[1], n, per_m, tmp[1]);
    fr_panel_add_line(p1, "road, rear wheel (delayed l/V)", rh.t_s, tmp[1], n,
                      &(fr_series_style){ .color = fr_chart_palette(FR_HUE_ORANGE), .width_lpx = 1.5f, .line = FR_LINE_DOTTED });
    scaled(rh.sprung_m, n, per_m, tmp[2]);
    fr_panel_add_line(p1, "half car body at the c.g.", rh.t_s, tmp[2], n, &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE) });
    char lab[96], n2[32];
    snprintf(lab, sizeof lab, "half car (RMS %s %s)",
             fr_fmt_fixed(rh.metrics.rms_accel_m_s2 * per_acc, 3, n2, sizeof n2), acc->text);
    scaled(rh.accel_m_s2, n, per_acc, tmp[0]);
    fr_panel_add_line(p2, lab, rh.t_s, tmp[0], n, &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE), .width_lpx = 2 });
    if (has_q) {
        scaled(rq.sprung_m, n, per_m, tmp[2]);
        fr_panel_add_line(p1, "quarter car body", rq.t_s, tmp[2], n,
                          &(fr_series_style){ .color = fr_chart_palette(FR_HUE_VERMILLION), .width_lpx = 2, .line = FR_LINE_DASHED });
        snprintf(lab, sizeof lab, "quarter car (RMS %s %s)",
                 fr_fmt_fixed(rq.metrics.rms_accel_m_s2 * per_acc, 3, n2, sizeof n2), acc->text);
        scaled(rq.accel_m_s2, n, per_acc, tmp[1]);
        fr_panel_add_line(p2, lab, rq.t_s, tmp[1], n,
                          &(fr_series_style){ .color = fr_chart_palette(FR_HUE_VERMILLION), .width_lpx = 1.5f, .line = FR_LINE_DASHED });
        metrics_scalars(data, v, "quarter", &rq);
        add_series(data, "quarter", &rq);
    }
    metrics_scalars(data, v, "half", &rh);
    add_series(data, "half", &rh);
    fp_lift_off_marks(p2, v, &rh);
    if (has_q)
        fp_lift_off_marks(p2, v, &rq);
    fr_dataset_add_note_as(data, FR_NOTE_METHOD,
                           "road", "ISO 8608 profile from flatride's seeded generator (road.h)");
    fr_fig_study_road_data(&road, roadname, data);
    free(buf);
    fr_response_free(&rh);
    fr_response_free(&rq);
    return fr_fig_finish(c, data, chart_out, err);
}

fr_status fp_build_step_metrics(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err)
{
    (void)chart_out;
    const fr_vehicle *v = req->vehicle;
    fr_quarter_car q;
    fr_status st = fr_vehicle_quarter_car(v, &q, err);
    if (st != FR_OK)
        return st;
    fr_response_config cfg;
    fr_road_input in = step_input(v, &cfg);
    fr_study s;
    fr_vehicle_study(v, &s);
    cfg.dt_s = s.peak_time_step_s;
    fr_response rq, rh;
    memset(&rh, 0, sizeof rh);
    st = fr_response_quarter(&q, &in, &cfg, &rq, err);
    if (st != FR_OK)
        return st;
    fr_full_car car;
    int has_half = fp_half_car(v, &car, NULL) == FR_OK &&
                   fr_response_half(&car, &in, &cfg, &rh, NULL) == FR_OK;
    static const char *const hdr[5] = { "metric", "unit", "quarter car",
                                        "half car (c.g. or front)", "half car rear" };
    size_t t = 0;
    fr_dataset_add_table(data, "step_metrics", "Step response metrics", 5, hdr, NULL, &t);
    fr_dataset_table_set_role(data, t, 1, FR_COLUMN_ROW_UNIT);
#define ROW(name, q, qv, hf, hr)                                                               \
    do {                                                                                       \
        const int dec_ = fp_metric_decimals(q);                                                \
        fr_dataset_table_row_quantity(data, t, q);                                             \
        fr_dataset_table_text(data, t, name);                                                  \
        fr_dataset_table_text(data, t, (q)->si_unit);                                          \
        fr_dataset_table_number(data, t, qv, dec_);                                            \
        if (has_half) {                                                                        \
            fr_dataset_table_number(data, t, hf, dec_);                                        \
            if (isnan(hr))                                                                     \
                fr_dataset_table_text(data, t, "");                                            \
            else                                                                               \
                fr_dataset_table_number(data, t, hr, dec_);                                    \
        } else {                                                                               \
            fr_dataset_table_text(data, t, "");                                                \
            fr_dataset_table_text(data, t, "");                                                \
        }                                                                                      \
    } while (0)
    const fr_response_metrics *a = &rq.metrics, *b = &rh.metrics;
    ROW("peak body displacement (c.g.)", &FR_Q_step_sprung_max_m, a->sprung_max_m, b->sprung_max_m, NAN);
    ROW("peak wheel displacement", &FR_Q_step_unsprung_max_m, a->unsprung_max_m[0], b->unsprung_max_m[0], b->unsprung_max_m[1]);
    ROW("body acceleration max", &FR_Q_step_accel_max_m_per_s2, a->accel_max_m_s2, b->accel_max_m_s2, NAN);
    ROW("body acceleration min", &FR_Q_step_accel_min_m_per_s2, a->accel_min_m_s2, b->accel_min_m_s2, NAN);
    ROW("suspension travel max", &FR_Q_step_travel_max_m, a->travel_max_m[0], b->travel_max_m[0], b->travel_max_m[1]);
    ROW("suspension travel min", &FR_Q_step_travel_min_m, a->travel_min_m[0], b->travel_min_m[0], b->travel_min_m[1]);
    ROW("wheel deflection max", &FR_Q_step_wheel_deflection_max_m, a->wheel_defl_max_m[0], b->wheel_defl_max_m[0], b->wheel_defl_max_m[1]);
    ROW("wheel deflection min", &FR_Q_step_wheel_deflection_min_m, a->wheel_defl_min_m[0], b->wheel_defl_min_m[0], b->wheel_defl_min_m[1]);
    ROW("dynamic tire load max", &FR_Q_step_tire_load_max_n, a->tire_load_max_n[0], b->tire_load_max_n[0], b->tire_load_max_n[1]);
    ROW("dynamic tire load min", &FR_Q_step_tire_load_min_n, a->tire_load_min_n[0], b->tire_load_min_n[0], b->tire_load_min_n[1]);
    ROW("lowest tire force (static + dynamic; < 0: lift-off)", &FR_Q_step_tire_force_min_n, a->tire_force_min_n[0],
        b->tire_force_min_n[0], b->tire_force_min_n[1]);
    ROW("RMS body acceleration", &FR_Q_rms_accel_m_per_s2, a->rms_accel_m_s2, b->rms_accel_m_s2, NAN);
    ROW("RMS window end (from 0 s)", &FR_Q_rms_window_end_s, a->rms_end_s, b->rms_end_s, NAN);
#undef ROW
    /* the first lift-off, to the sample (blank: the tire stays on the road) */
    fr_dataset_table_row_quantity(data, t, &FR_Q_step_lift_off_s);
    fr_dataset_table_text(data, t, "wheel lift-off (tire force < 0) at");
    fr_dataset_table_text(data, t, FR_Q_step_lift_off_s.si_unit);
    const double lo[3] = { a->lift_off_s[0], has_half ? b->lift_off_s[0] : NAN,
                           has_half ? b->lift_off_s[1] : NAN };
    for (int k = 0; k < 3; k++) {
        if (isnan(lo[k]))
            fr_dataset_table_text(data, t, "");
        else
            fr_dataset_table_number(data, t, lo[k], 4);
    }
    metrics_scalars(data, v, "quarter", &rq);
    if (has_half)
        metrics_scalars(data, v, "half", &rh);
    fp_step_timing_tables(data, &rq, has_half ? &rh : NULL, has_half ? &car : NULL, &in, &cfg);
    fr_dataset_add_note(data, "input", in.kind == FR_ROAD_STEP
                                           ? (in.simultaneous ? "road step at t = 0 under both wheels"
                                                              : "road step at t = 0 (rear after l/V)")
                                           : "1 - cos bump");
    fr_response_free(&rq);
    fr_response_free(&rh);
    const fr_error *e = fr_dataset_error(data);
    if (e->status != FR_OK)
        return fr_error_set(err, e->status, "%s", e->message);
    return FR_OK;
}

fr_status fp_build_lmv(const fr_figure_request *req, fr_chart **chart_out,
                       fr_dataset *data, fr_error *err)
{
    const fr_vehicle *v = req->vehicle;
    fr_quarter_car q;
    fr_status st = fr_vehicle_quarter_car(v, &q, err);
    double laden = NAN;
    if (st == FR_OK)
        st = fr_vehicle_require(v, "quarter.laden_sprung_mass", "the kerb vs laden study", &laden, err);
    fr_lmv_study s;
    if (st == FR_OK)
        st = fr_lmv_analyse(&q, laden, &s, err);
    if (st != FR_OK)
        return st;
    fr_quarter_car ql = q;
    ql.sprung_mass_kg = laden;
    enum { N = 600 };
    double f[N], gk[N], gl[N];
    fr_logspace(0.3, 25.0, N, f);
    st = fr_quarter_gain_magnitudes(&q, f, N, gk, NULL, NULL, err);
    if (st == FR_OK)
        st = fr_quarter_gain_magnitudes(&ql, f, N, gl, NULL, NULL, err);
    if (st != FR_OK)
        return st;
    char title[400], n1[32], n2[32], n3[32];
    snprintf(title, sizeof title, "kerb vs laden (%s)",
             s.is_lmv ? "a low-mass vehicle" : "not a low-mass vehicle");
    fr_chart *c = fr_fig_chart_titled(req, &(fr_title){.text = title,
                                                       .vehicle = fr_vehicle_title(v)},
                                      err);
    if (!c)
        return err ? err->status : FR_ERR_NOMEM;
    snprintf(title, sizeof title,
             "Road gain; sprung frequency sqrt(ks/ms)/2\xcf\x80 kerb %s Hz, laden %s Hz: %s%% change (LMV when > 25%%)",
             fr_fmt_fixed(s.kerb.sprung_simple_hz, 2, n1, sizeof n1),
             fr_fmt_fixed(s.laden.sprung_simple_hz, 2, n2, sizeof n2),
             fr_fmt_fixed(100 * s.freq_change, 0, n3, sizeof n3));
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){
        .title = title,
        .x = { .label = "Frequency (Hz)", .scale = FR_SCALE_LOG10, .min = 0.3, .max = 25, .grid = FR_GRID_MAJOR_MINOR },
        .y = { .label = "Road gain |zs/zr|", .include_zero = true },
        .legend = FR_LEGEND_TOP_RIGHT });
    fr_panel_add_vband(p, 1.0, 1.5, "1.0-1.5 Hz ride range", &(fr_fill_style){ .color = fr_chart_palette_alpha(FR_HUE_GREEN, 35) });
    fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = "ride range" });
    char lab[128], dfl[32];
    const fr_unit_system sys = fr_vehicle_unit_system(v);
    const fr_display_unit *mass = fr_display_unit_of(sys, FR_KIND_MASS, FR_SCALE_PART);
    const fr_display_unit *defl = fr_display_unit_of(sys, FR_KIND_LENGTH, FR_SCALE_PART);
    snprintf(lab, sizeof lab, "kerb %s %s: 2-DOF f %s Hz, \xce\xb6 %s, static deflection %s",
             fr_fmt_fixed(fr_display_from_si(mass, q.sprung_mass_kg), 1, n1, sizeof n1), mass->text,
             fr_fmt_fixed(s.kerb.sprung_eigen_hz, 2, n2, sizeof n2),
             fr_fmt_fixed(s.kerb.damping_ratio, 3, n3, sizeof n3),
             (fr_display_format(defl, s.kerb.static_deflection_m, 3, dfl, sizeof dfl), dfl));
    fr_panel_add_line(p, lab, f, gk, N, &(fr_series_style){ .color = fr_chart_palette(FR_HUE_VERMILLION) });
    char brief[128]; /* the static deflection stays in the data */
    snprintf(brief, sizeof brief, "kerb %s %s: f %s Hz, \xce\xb6 %s", n1, mass->text, n2, n3);
    fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = brief });
    snprintf(lab, sizeof lab, "laden %s %s: 2-DOF f %s Hz, \xce\xb6 %s, static deflection %s",
             fr_fmt_fixed(fr_display_from_si(mass, laden), 1, n1, sizeof n1), mass->text,
             fr_fmt_fixed(s.laden.sprung_eigen_hz, 2, n2, sizeof n2),
             fr_fmt_fixed(s.laden.damping_ratio, 3, n3, sizeof n3),
             (fr_display_format(defl, s.laden.static_deflection_m, 3, dfl, sizeof dfl), dfl));
    fr_panel_add_line(p, lab, f, gl, N, &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE) });
    snprintf(brief, sizeof brief, "laden %s %s: f %s Hz, \xce\xb6 %s", n1, mass->text, n2, n3);
    fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = brief });
    fr_dataset_add_series(data, "kerb", &FR_Q_frequency_hz, f, &FR_Q_road_gain, gk, N);
    fr_dataset_add_series(data, "laden", &FR_Q_frequency_hz, f, &FR_Q_road_gain, gl, N);
    fr_dataset_add_scalar(data, &FR_Q_kerb_sprung_hz, s.kerb.sprung_simple_hz, "sqrt(ks/ms)/2pi");
    fr_dataset_add_scalar(data, &FR_Q_laden_sprung_hz, s.laden.sprung_simple_hz, "sqrt(ks/ms)/2pi");
    fr_dataset_add_scalar(data, &FR_Q_kerb_sprung_eigen_hz, s.kerb.sprung_eigen_hz, "2-DOF");
    fr_dataset_add_scalar(data, &FR_Q_laden_sprung_eigen_hz, s.laden.sprung_eigen_hz, "2-DOF");
    fr_dataset_add_scalar(data, &FR_Q_kerb_hop_eigen_hz, s.kerb.hop_eigen_hz, "2-DOF");
    fr_dataset_add_scalar(data, &FR_Q_kerb_static_deflection_m, s.kerb.static_deflection_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_laden_static_deflection_m, s.laden.static_deflection_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_kerb_damping_ratio, s.kerb.damping_ratio, NULL);
    fr_dataset_add_scalar(data, &FR_Q_laden_damping_ratio, s.laden.damping_ratio, NULL);
    fr_dataset_add_scalar(data, &FR_Q_frequency_change, s.freq_change, "kerb/laden - 1");
    fr_dataset_add_note(data, "lmv_verdict", s.is_lmv ? "low-mass vehicle (change > 25%)"
                                                      : "not a low-mass vehicle (change <= 25%)");
    /* the retune table (seed 004 Tables 4.2 and 4.3) */
    static const double red[6] = { 0, 0.1, 0.2, 0.3, 0.4, 0.5 };
    fr_lmv_retune_row rows[6];
    st = fr_lmv_retune(&q, red, 6, rows, err);
    if (st != FR_OK) {
        fr_chart_destroy(c);
        return st;
    }
    static const char *const hdr[9] = { "mass reduction", "ms", "f1 with ks kept", "ks retuned",
                                        "f1 retuned", "f2 retuned", "f1 retuned (2-DOF)",
                                        "ms/mus", "damping ratio" };
    size_t t = 0;
    static const fr_quantity *const cols[9] = {
        &FR_Q_lmv_mass_reduction,         &FR_Q_lmv_sprung_mass_kg,
        &FR_Q_lmv_fixed_sprung_freq_hz,   &FR_Q_lmv_retuned_spring_rate_n_per_m,
        &FR_Q_lmv_retuned_sprung_freq_hz, &FR_Q_lmv_retuned_hop_freq_hz,
        &FR_Q_lmv_retuned_sprung_freq_2dof_hz, &FR_Q_lmv_sprung_to_unsprung_ratio,
        &FR_Q_lmv_retuned_damping_ratio};
    fr_dataset_add_table_of(data, "lmv_retune", "Stiffness retune for mass reduction", 9, hdr, cols,
                            &t);
    for (int i = 0; i < 6; i++) {
        fr_dataset_table_number(data, t, rows[i].reduction, 2);
        fr_dataset_table_number(data, t, rows[i].sprung_mass_kg, 1);
        fr_dataset_table_number(data, t, rows[i].fixed_sprung_hz, 2);
        fr_dataset_table_number(data, t, rows[i].retuned_spring_n_per_m, 0);
        fr_dataset_table_number(data, t, rows[i].retuned_sprung_hz, 2);
        fr_dataset_table_number(data, t, rows[i].retuned_hop_hz, 2);
        fr_dataset_table_number(data, t, rows[i].retuned_sprung_eigen_hz, 3);
        fr_dataset_table_number(data, t, rows[i].mass_ratio, 2);
        fr_dataset_table_number(data, t, rows[i].retuned_damping_ratio, 3);
    }
    return fr_fig_finish(c, data, chart_out, err);
}
