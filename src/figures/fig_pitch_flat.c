/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figures `flat-ride` (slides 108-110) and `flat-ride-speed` (the optimum ratio vs speed). */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "fig_common.h"
#include "fig_pitch.h"
#include "flatride/display_units.h"
#include "flatride/numfmt.h"
#include "flatride/olley.h"

static const fr_rgba k_ink = { 20, 20, 20, 255 };
static const fr_rgba k_grey = { 110, 110, 110, 255 };
static const double rad_deg = 57.29577951308232;

typedef struct speed_unit {
    const char *name;
    double factor; /* m/s per unit */
} speed_unit;

static speed_unit speed_of(const fr_vehicle *v)
{
    const fr_display_unit *d =
        fr_display_unit_of(fr_vehicle_unit_system(v), FR_KIND_SPEED, FR_SCALE_PART);
    return (speed_unit){ d->text, d->si_per_unit };
}

/* Olley's statement at `mph` (shown at `shown` in su): in an mph document his words as he
 * wrote them (`own`, short form `own_short`); in another "Olley at 40 mph (64.4 km/h): "a
 * front end ..."", the document's speed beside his (short form without the words). */
static void olley_quote(const speed_unit *su, int mph, double shown, const char *own,
                        const char *own_short, const char *words, bool brief, char *buf,
                        size_t n)
{
    if (su->factor == FR_MPH_M_PER_S) {
        snprintf(buf, n, "%s", brief ? own_short : own);
        return;
    }
    char v[32];
    fr_fmt_sig(shown, 3, v, sizeof v);
    if (brief)
        snprintf(buf, n, "Olley at %d mph (%s %s)", mph, v, su->name);
    else
        snprintf(buf, n, "Olley at %d mph (%s %s): \"%s\"", mph, v, su->name, words);
}

/* The flat ride's conditions, all from the study keys (given or the key table's default). */
static fr_olley_config config_of(const fr_vehicle *v)
{
    fr_study s;
    fr_vehicle_study(v, &s);
    return (fr_olley_config){
        .speed_m_per_s = s.speed_m_per_s,
        .bump_m = s.bump_height_m,
        .duration_s = s.duration_s,
        .dt_s = s.flat_ride_time_step_s,
        .spring_only = strcmp(fr_vehicle_text(v, "study.olley_input"), "spring") == 0,
    };
}

/* How much of the transient the RMS window leaves (scalar window_residual at cfg's speed),
 * and where that decides the numbers (note window_decides; also checked at slowest_m_per_s,
 * where the rear wheel's hit comes latest, when it is > 0). */
static void window_data(fr_dataset *d, const fr_pitch_plane *pp, fr_olley_config cfg,
                        double slowest_m_per_s)
{
    double left = NAN, worst = NAN;
    if (fr_olley_window_residual(pp, &cfg, &left, NULL) != FR_OK)
        return;
    worst = left;
    if (slowest_m_per_s > 0.0) {
        cfg.speed_m_per_s = slowest_m_per_s;
        if (fr_olley_window_residual(pp, &cfg, &worst, NULL) != FR_OK || worst < left)
            worst = left;
    }
    fr_dataset_add_scalar(d, &FR_Q_window_residual, left, "largest share of an end's transient left when the RMS window ends");
    if (worst > FR_OLLEY_WINDOW_RESIDUAL_MAX) {
        char why[300], a[32], b[32];
        snprintf(why, sizeof why,
                 "the window decides: %s%% of an end's transient is left when the %s s window "
                 "ends, so the RMS pitch and the optimum ratio depend on study.duration, not "
                 "only on the car",
                 fr_fmt_sig(100.0 * worst, 3, a, sizeof a), fr_fmt_sig(cfg.duration_s, 3, b, sizeof b));
        fr_dataset_add_note(d, "window_decides", why);
    }
}

static void key_for_ratio(char *key, size_t cap, const char *prefix, double ratio, const char *suffix)
{
    char n[32];
    fr_fmt_fixed(ratio, 2, n, sizeof n);
    for (char *q = n; *q; q++)
        if (*q == '.')
            *q = '_';
    snprintf(key, cap, "%s_%s_%s", prefix, n, suffix);
}

fr_status fp_build_flat_ride(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err)
{
    const fr_vehicle *v = req->vehicle;
    fr_pitch_plane pp;
    fr_pitch_result r;
    fr_status st = fp_pitch(v, &pp, &r, err);
    if (st != FR_OK)
        return st;
    fr_olley_config cfg = config_of(v);
    fr_study study;
    fr_vehicle_study(v, &study);
    fp_len L = fp_len_of(v);
    speed_unit su = speed_of(v);
    double own;
    st = fr_olley_own_ratio(&pp, NULL, NULL, &own, err);
    if (st != FR_OK)
        return st;
    const double *ratios = NULL;
    size_t nr = fr_vehicle_list(v, "study.frequency_ratios", &ratios); /* or the key's default */
    if (nr > FR_SWEEP_MAX_VALUES) /* the parser refuses longer lists */
        nr = FR_SWEEP_MAX_VALUES;

    char title[400], n1[32], n2[32], n3[32];
    snprintf(title, sizeof title, "Olley's flat ride, %s %s over a %s %s bump",
             fr_fmt_fixed(cfg.speed_m_per_s / su.factor, 1, n1, sizeof n1),
             su.name, fr_fmt_fixed(cfg.bump_m / L.small_factor, L.small_factor < 0.01 ? 1 : 0, n2, sizeof n2),
             L.small_name);
    fr_chart *c = fr_fig_chart_titled(req, &(fr_title){.text = title,
                                                       .vehicle = fr_vehicle_title(v)},
                                      err);
    if (!c)
        return err ? err->status : FR_ERR_NOMEM;
    char yl1[64];
    snprintf(yl1, sizeof yl1, "zf - zr (%s)", L.small_name);
    fr_panel *p1 = fr_chart_add_panel(c, &(fr_panel_spec){
        .title = "Body height difference front - rear (one curve per front/rear frequency ratio ff/fr at constant mean frequency)",
        .x = { .label = "Time from the front wheel's hit (s)", .min = 0, .max = cfg.duration_s },
        .y = { .label = yl1, .include_zero = true },
        .legend = FR_LEGEND_TOP_RIGHT });
    fr_panel *p2 = fr_chart_add_panel(c, &(fr_panel_spec){
        .share_x = true,
        .title = "Pitch angle (nose up +)",
        .x = { .label = "Time from the front wheel's hit (s)", .min = 0, .max = cfg.duration_s },
        .y = { .label = "\xce\xb8 (deg)", .include_zero = true },
        .legend = FR_LEGEND_NONE });

    fr_dataset_add_scalar(data, &FR_Q_speed_m_per_s, cfg.speed_m_per_s, NULL);
    fr_dataset_add_scalar(data, &FR_Q_bump_height_m, cfg.bump_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_lag_s, r.wheelbase_m / cfg.speed_m_per_s, "l/V");
    fr_dataset_add_scalar(data, &FR_Q_own_ratio, own, "the vehicle's ff/fr");
    fr_dataset_add_scalar(data, &FR_Q_front_end_hz, r.front_end_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_rear_end_hz, r.rear_end_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_mean_end_hz, 0.5 * (r.front_end_hz + r.rear_end_hz), "kept constant across the family");
    fr_dataset_add_scalar(data, &FR_Q_window_s, cfg.duration_s, "RMS window from the front hit");
    window_data(data, &pp, cfg, 0.0);

    for (size_t i = 0; i <= nr; i++) {
        double ratio = i < nr ? ratios[i] : own;
        if (!(ratio > 0) || !isfinite(ratio))
            continue;
        fr_olley_trace tr;
        st = fr_olley_traces(&pp, &cfg, ratio, &tr, err);
        if (st != FR_OK) {
            fr_chart_destroy(c);
            return st;
        }
        for (size_t k = 0; k < tr.n; k++) {
            tr.dz_m[k] /= L.small_factor;
            tr.theta_rad[k] *= rad_deg;
        }
        char lab[96];
        bool is_own = i == nr;
        if (is_own)
            snprintf(lab, sizeof lab, "own ff/fr = %s (RMS \xce\xb8 %s\xc2\xb0)",
                     fr_fmt_fixed(ratio, 3, n1, sizeof n1),
                     fr_fmt_fixed(tr.rms_theta_rad * rad_deg, 3, n3, sizeof n3));
        else
            snprintf(lab, sizeof lab, "ff/fr = %s (RMS \xce\xb8 %s\xc2\xb0)", fr_fmt_fixed(ratio, 2, n1, sizeof n1),
                     fr_fmt_fixed(tr.rms_theta_rad * rad_deg, 3, n3, sizeof n3));
        fr_series_style sty = { 0 };
        if (is_own) {
            sty.color = k_ink;
            sty.width_lpx = 5;
        } else {
            /* Distinct hues in ratio order (the palette's sixth, sky blue, is too close to its
             * first for 0.70 beside 1.20); black is the vehicle's own ratio. */
            static const size_t family[5] = { FR_HUE_BLUE, FR_HUE_GREEN, FR_HUE_ORANGE,
                                              FR_HUE_VERMILLION, FR_HUE_PURPLE };
            static const fr_rgba brown = { 140, 86, 40, 255 };
            sty.color = i < 5 ? fr_chart_palette(family[i]) : i == 5 ? brown : fr_chart_palette(i);
            sty.width_lpx = 2.5f;
        }
        fr_panel_add_line(p1, lab, tr.t_s, tr.dz_m, tr.n, &sty);
        char brief[96]; /* the RMS angle is the lower panel's; the full label stays in the data */
        snprintf(brief, sizeof brief, "%s%s (%s\xc2\xb0)", is_own ? "own " : "ff/fr ", n1, n3);
        fr_panel_set_label_opts(p1, &(fr_label_opts){ .short_text = brief });
        if (is_own) /* two cars compare as designed; the what-if ratios are each car's own */
            fr_panel_mark_compared(p1);
        fr_panel_add_line(p2, lab, tr.t_s, tr.theta_rad, tr.n, &sty);
        if (is_own)
            fr_panel_mark_compared(p2);
        char key[80];
        if (is_own) {
            fr_dataset_add_scalar(data, &FR_Q_own_rms_theta_rad, tr.rms_theta_rad, NULL);
        } else {
            key_for_ratio(key, sizeof key, "rms_theta_ratio", ratio, "rad");
            char which[48], nb[32];
            snprintf(which, sizeof which, "ff/fr = %s", fr_fmt_fixed(ratio, 2, nb, sizeof nb));
            fr_dataset_add_member_key(data, &FR_Q_rms_theta_ratio_rad, key, which,
                                      tr.rms_theta_rad, NULL);
        }
        /* data in SI */
        for (size_t k = 0; k < tr.n; k++) {
            tr.dz_m[k] *= L.small_factor;
            tr.theta_rad[k] /= rad_deg;
        }
        fr_dataset_add_series(data, lab, &FR_Q_time_s, tr.t_s, &FR_Q_zf_minus_zr_m, tr.dz_m, tr.n);
        fr_dataset_add_series(data, lab, &FR_Q_time_s, tr.t_s, &FR_Q_theta_rad, tr.theta_rad, tr.n);
        fr_olley_trace_free(&tr);
    }
    if (study.model_coupled) {
        fr_olley_trace tr;
        st = fr_olley_coupled(&pp, &cfg, &tr, err);
        if (st != FR_OK) {
            fr_chart_destroy(c);
            return st;
        }
        char lab[96];
        snprintf(lab, sizeof lab, "coupled 2-DOF body, own rates (RMS \xce\xb8 %s\xc2\xb0)",
                 fr_fmt_fixed(tr.rms_theta_rad * rad_deg, 3, n1, sizeof n1));
        fr_dataset_add_series(data, lab, &FR_Q_time_s, tr.t_s, &FR_Q_zf_minus_zr_m, tr.dz_m, tr.n);
        fr_dataset_add_series(data, lab, &FR_Q_time_s, tr.t_s, &FR_Q_theta_rad, tr.theta_rad, tr.n);
        fr_dataset_add_scalar(data, &FR_Q_coupled_rms_theta_rad, tr.rms_theta_rad, NULL);
        for (size_t k = 0; k < tr.n; k++) {
            tr.dz_m[k] /= L.small_factor;
            tr.theta_rad[k] *= rad_deg;
        }
        fr_series_style sty = { .color = k_grey, .width_lpx = 3, .line = FR_LINE_DASHED };
        fr_panel_add_line(p1, lab, tr.t_s, tr.dz_m, tr.n, &sty);
        fr_panel_mark_compared(p1);
        fr_panel_add_line(p2, lab, tr.t_s, tr.theta_rad, tr.n, &sty);
        fr_panel_mark_compared(p2);
        fr_olley_trace_free(&tr);
        fr_dataset_add_note_as(data, FR_NOTE_METHOD,
                               "model", "uncoupled ends (closed form) and the coupled body");
    } else {
        fr_dataset_add_note_as(data, FR_NOTE_METHOD,
                               "model", "uncoupled ends (closed form); --set model=coupled adds "
                                           "the coupled 2-DOF body");
    }
    if ((st = fp_olley_input_table(data, &pp, &cfg, ratios, nr, own, err)) != FR_OK) {
        fr_chart_destroy(c);
        return st;
    }
    double lag = r.wheelbase_m / cfg.speed_m_per_s;
    snprintf(title, sizeof title, "rear wheel hits (l/V = %s s)", fr_fmt_fixed(lag, 3, n1, sizeof n1));
    fr_panel_add_vline(p1, lag, title, &(fr_series_style){ .color = k_grey, .line = FR_LINE_DOTTED });
    fr_panel_add_vline(p2, lag, NULL, &(fr_series_style){ .color = k_grey, .line = FR_LINE_DOTTED });
    return fr_fig_finish(c, data, chart_out, err);
}

fr_status fp_build_flat_ride_speed(const fr_figure_request *req, fr_chart **chart_out,
                                   fr_dataset *data, fr_error *err)
{
    const fr_vehicle *v = req->vehicle;
    fr_pitch_plane pp;
    fr_pitch_result r;
    fr_status st = fp_pitch(v, &pp, &r, err);
    if (st != FR_OK)
        return st;
    fr_olley_config cfg = config_of(v);
    const double design_speed = cfg.speed_m_per_s;
    fr_study study;
    fr_vehicle_study(v, &study);
    speed_unit su = speed_of(v);
    double own;
    st = fr_olley_own_ratio(&pp, NULL, NULL, &own, err);
    if (st != FR_OK)
        return st;
    /* 0 < speed_min < speed_max: the key table's checks and defaults */
    double v0 = study.speed_min_m_per_s, v1 = study.speed_max_m_per_s;
    enum { N = 23 };
    double spd[N], opt[N], rms_opt[N], rms_own[N];
    const double lo = 0.3, hi = 1.6;
    for (int i = 0; i < N; i++) {
        double vv = v0 + (v1 - v0) * i / (N - 1);
        cfg.speed_m_per_s = vv;
        st = fr_olley_optimum_ratio(&pp, &cfg, lo, hi, &opt[i], &rms_opt[i], err);
        if (st == FR_OK)
            st = fr_olley_rms_theta(&pp, &cfg, own, &rms_own[i], err);
        if (st != FR_OK)
            return st;
        spd[i] = vv / su.factor;
        rms_opt[i] *= rad_deg;
        rms_own[i] *= rad_deg;
    }
    char title[400], n1[32], n2[32];
    fr_chart *c = fr_fig_chart_titled(
        req,
        &(fr_title){.text = "front/rear frequency ratio for the flattest ride vs speed",
                    .vehicle = fr_vehicle_title(v)},
        err);
    if (!c)
        return err ? err->status : FR_ERR_NOMEM;
    char xl[64];
    snprintf(xl, sizeof xl, "Speed (%s)", su.name);
    /* An optimum at an end of the search [lo, hi] is a bound, not a minimum: drawn apart and
     * said so, with the axis reaching past the limit so that it does not sit on the floor. */
    double at_limit[N];
    bool clamped = false;
    double y_lo = 0.3, y_hi = 1.2;
    for (int i = 0; i < N; i++) {
        bool end = opt[i] <= lo + 1e-3 || opt[i] >= hi - 1e-3;
        at_limit[i] = end ? opt[i] : NAN;
        clamped = clamped || end;
        if (end)
            y_lo = fmin(y_lo, opt[i] - 0.1), y_hi = fmax(y_hi, opt[i] + 0.1);
    }
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){
        .title = "Ratio ff/fr minimising RMS pitch over the bump (mean end frequency kept); "
                 "RMS pitch on the right",
        .x = { .label = xl, .min = spd[0], .max = spd[N - 1] },
        .y = { .label = "Front/rear frequency ratio ff/fr", .min = y_lo, .max = y_hi },
        .y2 = { .label = "RMS pitch over the window (deg)", .include_zero = true },
        .legend = FR_LEGEND_BOTTOM_RIGHT });
    fr_panel_add_hband(p, 0.95, 1.05, "front \xe2\x89\x88 rear", &(fr_fill_style){ .color = fr_chart_palette_alpha(FR_HUE_GREEN, 40) });
    fr_panel_add_line(p, "optimum ff/fr", spd, opt, N,
                      &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE), .width_lpx = 4,
                                          .marker = FR_MARKER_CIRCLE, .marker_size_px = 10 });
    fr_panel_add_line(p, "RMS pitch at the optimum", spd, rms_opt, N,
                      &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE), .width_lpx = 2,
                                          .line = FR_LINE_DASHED, .on_y2 = true });
    fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = "RMS pitch, optimum" });
    if (clamped) {
        char lim[96], a[16], b[16];
        snprintf(lim, sizeof lim, "at the search limit %s or %s (a bound)",
                 fr_fmt_fixed(lo, 1, a, sizeof a), fr_fmt_fixed(hi, 1, b, sizeof b));
        fr_panel_add_line(p, lim, spd, at_limit, N,
                          &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE),
                                              .line = FR_LINE_NONE, .marker = FR_MARKER_TRIANGLE,
                                              .marker_size_px = 16 });
        fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = "at the search limit" });
        fr_panel_add_hline(p, opt[0] <= lo + 1e-3 ? lo : hi, NULL,
                           &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE), .width_lpx = 1,
                                               .line = FR_LINE_DOTTED });
    }
    fr_panel_add_line(p, "RMS pitch with the vehicle's own ratio",
                      spd, rms_own, N,
                      &(fr_series_style){ .color = fr_chart_palette(FR_HUE_VERMILLION), .width_lpx = 2,
                                          .line = FR_LINE_DASHED, .on_y2 = true });
    fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = "RMS pitch, own ratio" });
    snprintf(title, sizeof title, "own ff/fr = %s", fr_fmt_fixed(own, 3, n1, sizeof n1));
    fr_panel_add_hline(p, own, title, &(fr_series_style){ .color = fr_chart_palette(FR_HUE_VERMILLION), .width_lpx = 3 });
    snprintf(title, sizeof title, "design speed %s %s", fr_fmt_fixed(design_speed / su.factor, 1, n1, sizeof n1),
             su.name);
    fr_panel_add_vline(p, design_speed / su.factor, title,
                       &(fr_series_style){ .color = k_grey, .line = FR_LINE_DOTTED });
    /* the optimum at the design speed, next to the vehicle's own ratio */
    double od = NAN, od_rms = NAN;
    cfg.speed_m_per_s = design_speed;
    if (fr_olley_optimum_ratio(&pp, &cfg, lo, hi, &od, &od_rms, NULL) == FR_OK) {
        char brief[64];
        if (od <= lo + 1e-3 || od >= hi - 1e-3) { /* a bound, as the triangles say */
            snprintf(title, sizeof title, "optimum %s %s at the design speed (search limit)",
                     od <= lo + 1e-3 ? "\xe2\x89\xa4" : "\xe2\x89\xa5", fr_fmt_fixed(od, 2, n1, sizeof n1));
            snprintf(brief, sizeof brief, "optimum %s %s (limit)",
                     od <= lo + 1e-3 ? "\xe2\x89\xa4" : "\xe2\x89\xa5", n1);
        } else {
            snprintf(title, sizeof title, "optimum %s at the design speed", fr_fmt_fixed(od, 3, n1, sizeof n1));
            snprintf(brief, sizeof brief, "optimum %s", n1);
        }
        fr_panel_add_point(p, design_speed / su.factor, od, title,
                           &(fr_series_style){ .color = fr_chart_palette(FR_HUE_BLUE), .marker = FR_MARKER_SQUARE,
                                               .marker_size_px = 14 });
        fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = brief, .priority = FR_PRIORITY_HIGH });
        fr_dataset_add_scalar(data, &FR_Q_optimum_ratio_design_speed, od, NULL);
        fr_dataset_add_scalar(data, &FR_Q_design_speed_m_per_s, design_speed, NULL);
    }
    /* Olley's two statements, at 40 and 100 mph */
    const double s40 = 40 * FR_MPH_M_PER_S / su.factor, s100 = 100 * FR_MPH_M_PER_S / su.factor;
    double o40 = NAN, o100 = NAN;
    cfg.speed_m_per_s = 40 * FR_MPH_M_PER_S;
    if (fr_olley_optimum_ratio(&pp, &cfg, lo, hi, &o40, NULL, NULL) == FR_OK && s40 >= spd[0] &&
        s40 <= spd[N - 1]) {
        /* The full-size quotation spans about a quarter of the speed range: it starts just
         * right of 40 mph unless the design-speed line would cross it, then further left. */
        const double range = spd[N - 1] - spd[0];
        double x40 = s40 + 0.02 * range;
        const double ds = design_speed / su.factor;
        if (ds > x40 && ds < x40 + 0.28 * range)
            x40 = s40 - 0.12 * range;
        /* Olley's words in his unit, the document's beside them where it differs */
        char t40[128], b40[96];
        static const char *const own40 = "Olley: \"at 40 mph a front end much softer than the rear\"";
        olley_quote(&su, 40, s40, own40, "Olley: softer front at 40 mph",
                    "a front end much softer than the rear", false, t40, sizeof t40);
        olley_quote(&su, 40, s40, own40, "Olley: softer front at 40 mph", NULL, true, b40,
                    sizeof b40);
        fr_annotation a = { .text = t40,
                            .short_text = b40,
                            .x = x40, .y = 0.36,
                            .arrow = true, .arrow_x = s40, .arrow_y = o40, .bold = true };
        fr_panel_add_text(p, &a);
        fr_panel_add_point(p, s40, o40, NULL, &(fr_series_style){ .color = k_ink, .marker = FR_MARKER_SQUARE,
                                                                  .marker_size_px = 16 });
    }
    cfg.speed_m_per_s = 100 * FR_MPH_M_PER_S;
    if (fr_olley_optimum_ratio(&pp, &cfg, lo, hi, &o100, NULL, NULL) == FR_OK && s100 >= spd[0] &&
        s100 <= spd[N - 1]) {
        char t100[128], b100[96];
        static const char *const own100 = "Olley: \"at 100 mph almost equal\"";
        olley_quote(&su, 100, s100, own100, "Olley: 100 mph almost equal", "almost equal", false,
                    t100, sizeof t100);
        olley_quote(&su, 100, s100, own100, "Olley: 100 mph almost equal", NULL, true, b100,
                    sizeof b100);
        fr_annotation a = { .text = t100,
                            .short_text = b100,
                            .x = s100, .y = o100 - 0.2, .anchor = FR_ANCHOR_CENTER,
                            .arrow = true, .arrow_x = s100, .arrow_y = o100, .bold = true };
        fr_panel_add_text(p, &a);
        fr_panel_add_point(p, s100, o100, NULL, &(fr_series_style){ .color = k_ink, .marker = FR_MARKER_SQUARE,
                                                                    .marker_size_px = 16 });
    }
    /* where the vehicle's own ratio is the optimum */
    for (int i = 0; i + 1 < N; i++) {
        if ((opt[i] - own) * (opt[i + 1] - own) <= 0 && opt[i + 1] != opt[i]) {
            double s = spd[i] + (spd[i + 1] - spd[i]) * (own - opt[i]) / (opt[i + 1] - opt[i]);
            snprintf(title, sizeof title, "own ratio is optimal at %s %s", fr_fmt_fixed(s, 0, n2, sizeof n2),
                     su.name);
            fr_panel_add_point(p, s, own, title, &(fr_series_style){ .color = fr_chart_palette(FR_HUE_VERMILLION),
                                                                     .marker = FR_MARKER_CIRCLE,
                                                                     .marker_size_px = 16 });
            char brief[64];
            snprintf(brief, sizeof brief, "optimal at %s %s", n2, su.name);
            fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = brief });
            fr_dataset_add_scalar(data, &FR_Q_own_ratio_optimal_speed_m_per_s, s * su.factor, NULL);
            break;
        }
    }
    double spd_si[N], rr[N], ro[N];
    for (int i = 0; i < N; i++) {
        spd_si[i] = spd[i] * su.factor;
        rr[i] = rms_opt[i] / rad_deg;
        ro[i] = rms_own[i] / rad_deg;
    }
    fr_dataset_add_series(data, "optimum ratio", &FR_Q_speed_m_per_s, spd_si, &FR_Q_ratio_ff_fr, opt, N);
    fr_dataset_add_series(data, "rms theta at the optimum", &FR_Q_speed_m_per_s, spd_si, &FR_Q_rms_theta_rad, rr, N);
    fr_dataset_add_series(data, "rms theta at the own ratio", &FR_Q_speed_m_per_s, spd_si, &FR_Q_rms_theta_rad, ro, N);
    fr_dataset_add_scalar(data, &FR_Q_own_ratio, own, NULL);
    fr_dataset_add_scalar(data, &FR_Q_optimum_ratio_40mph, o40, NULL);
    fr_dataset_add_scalar(data, &FR_Q_optimum_ratio_100mph, o100, NULL);
    fr_dataset_add_scalar(data, &FR_Q_window_s, cfg.duration_s, "RMS window from the front hit");
    cfg.speed_m_per_s = design_speed;
    window_data(data, &pp, cfg, v0);
    fr_dataset_add_note_as(data, FR_NOTE_METHOD,
                           "search", "ratio scanned 0.30-1.60 in steps of 0.01, refined by "
                                        "Brent's method (GSL)");
    return fr_fig_finish(c, data, chart_out, err);
}
