/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Wheel imbalance figure (slides 66-68) and the quarter-car frequencies table (slides 9-25). */
#include <math.h>
#include <stdio.h>

#include "fig_common.h"
#include "fig_quarter.h"
#include "flatride/imbalance.h"
#include "flatride/quarter.h"
#include "flatride/transmissibility.h"

/* Rolling radius: geometry.rolling_radius, else geometry.wheel_radius, else the key table's
 * default wheel_radius (the course car's file gives slide 67's 14.09 in itself). */
static double rolling_radius(const fr_vehicle *v)
{
    fr_geometry g;
    fr_vehicle_geometry(v, &g);
    return g.rolling_radius_m;
}

fr_status fq_build_imbalance(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err)
{
    fr_quarter_car q;
    fr_quarter_freqs fr;
    if (fq_quarter(req->vehicle, &q, err) != FR_OK ||
        fr_quarter_frequencies(&q, &fr, err) != FR_OK)
        return err->status;
    fr_study s;
    fr_vehicle_study(req->vehicle, &s);
    fq_units u = fq_units_of(req->vehicle);
    fr_imbalance im = {s.imbalance_mass_kg, s.imbalance_radius_m, rolling_radius(req->vehicle)};
    /* 0 < speed_min < speed_max: the key table's checks and defaults */
    const double vlo = s.speed_min_m_per_s, vhi = s.speed_max_m_per_s;
    enum { N = 600 };
    double v[N], vs[N], fw[N], force[N], acc[N], course[N], fsh[N], ash[N], csh[N];
    fr_imbalance_point pt[N];
    fr_linspace(vlo, vhi, N, v);
    if (fr_imbalance_response(&q, &im, v, N, pt, err) != FR_OK)
        return err->status;
    for (int i = 0; i < N; i++) {
        vs[i] = v[i] / u.speed.factor;
        fw[i] = pt[i].freq_hz;
        force[i] = pt[i].force_n;
        acc[i] = pt[i].sprung_accel_m_per_s2;
        course[i] = pt[i].course_accel_m_per_s2;
        fsh[i] = force[i] / u.force.factor;
        ash[i] = acc[i] / u.accel.factor;
        csh[i] = course[i] / u.accel.factor;
    }
    char title[400], b1[32], b2[32], b3[32], xlab[48], y1[64], y2[64];
    snprintf(title, sizeof title, "Wheel imbalance %s %s at %s %s",
             fr_fmt_sig(im.mass_kg / u.mass.factor, 3, b1, sizeof b1), u.mass.name,
             fr_fmt_sig(im.radius_m / u.short_len.factor, 3, b2, sizeof b2),
             u.short_len.name);
    snprintf(xlab, sizeof xlab, "Vehicle speed (%s)", u.speed.name);
    snprintf(y1, sizeof y1, "Axle force F = m r \xcf\x89\xc2\xb2 (%s)", u.force.name);
    snprintf(y2, sizeof y2, "Sprung acceleration (%s)", u.accel.name);
    fr_chart *c = fr_fig_chart_titled(req, &(fr_title){.text = title,
                                                       .vehicle = fr_vehicle_title(req->vehicle),
                                                       .vehicle_form = FR_VEHICLE_TRAIL},
                                      err);
    if (!c)
        return err->status;
    fr_panel *p1 = fr_chart_add_panel(
        c, &(fr_panel_spec){.x = {.label = xlab, .min = vs[0], .max = vs[N - 1],
                                  .grid = FR_GRID_MAJOR},
                            .y = {.label = y1, .include_zero = true, .grid = FR_GRID_MAJOR},
                            .y2 = {.label = "Wheel frequency (Hz)", .include_zero = true},
                            .legend = FR_LEGEND_TOP_LEFT});
    fr_panel *p2 = fr_chart_add_panel(
        c, &(fr_panel_spec){.share_x = true,
                            .x = {.label = xlab, .min = vs[0], .max = vs[N - 1],
                                  .grid = FR_GRID_MAJOR},
                            .y = {.label = y2, .include_zero = true, .grid = FR_GRID_MAJOR},
                            .legend = FR_LEGEND_AUTO});
    fr_panel_add_line(p1, "axle force", vs, fsh, N,
                      &(fr_series_style){.color = fr_chart_palette(0)});
    fr_panel_add_line(p1, "wheel frequency (right axis)", vs, fw, N,
                      &(fr_series_style){.color = fr_chart_palette(2), .line = FR_LINE_DASHED,
                                         .on_y2 = true});
    fr_panel_add_line(p2, "(F/ms) \xc3\x97 axle gain", vs, ash, N,
                      &(fr_series_style){.color = fr_chart_palette(1)});
    if (!req->review) /* the course's formula beside the right one: a teaching point */
        fr_panel_add_line(p2, "slide 68: (F/mus) \xc3\x97 axle gain (too high)", vs, csh,
                          N,
                          &(fr_series_style){.color = {120, 120, 120, 255}, .line = FR_LINE_DOTTED});
    /* speed at which the wheel turns at the wheel-hop frequency */
    const double v_hop = 2.0 * M_PI * fr.hop_eigen_hz * im.rolling_radius_m;
    if (v_hop >= vlo && v_hop <= vhi) {
        char lab[64];
        snprintf(lab, sizeof lab, "wheel hop %s Hz at %s %s", fr_fmt_sig(fr.hop_eigen_hz, 3, b1, 32),
                 fr_fmt_sig(v_hop / u.speed.factor, 3, b3, 32), u.speed.name);
        fr_series_style ref = {.line = FR_LINE_DASHED};
        fr_panel_add_vline(p1, v_hop / u.speed.factor, NULL, &ref);
        fr_panel_add_vline(p2, v_hop / u.speed.factor, lab, &ref);
    }
    fr_dataset_add_series(data, "axle force", &FR_Q_speed_m_per_s, v, &FR_Q_force_n, force, N);
    fr_dataset_add_series(data, "wheel frequency", &FR_Q_speed_m_per_s, v, &FR_Q_frequency_hz, fw, N);
    fr_dataset_add_series(data, "sprung acceleration", &FR_Q_speed_m_per_s, v, &FR_Q_acceleration_m_per_s2, acc, N);
    fr_dataset_add_series(data, "slide 68 F/mus form", &FR_Q_speed_m_per_s, v, &FR_Q_acceleration_m_per_s2, course, N);
    fr_dataset_add_scalar(data, &FR_Q_imbalance_mass_kg, im.mass_kg, NULL);
    fr_dataset_add_scalar(data, &FR_Q_imbalance_radius_m, im.radius_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_rolling_radius_m, im.rolling_radius_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_hop_freq_exact_hz, fr.hop_eigen_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_hop_speed_m_per_s, v_hop, "speed at which the wheel turns at the wheel-hop frequency");
    fr_dataset_add_scalar(data, &FR_Q_course_overstatement, q.sprung_mass_kg / q.unsprung_mass_kg, "ms/mus: slide 68's F/mus over the correct F/ms");
    return fr_fig_finish(c, data, chart_out, err);
}

static void freq_row(fr_dataset *d, size_t t, const char *mass, const char *method, double hz)
{
    fr_dataset_table_text(d, t, mass);
    fr_dataset_table_text(d, t, method);
    fr_dataset_table_number(d, t, hz, 3);
    fr_dataset_table_number(d, t, hz * 60.0, 1);
}

/* One row of a table whose rows carry their unit: q says what the row is, and its SI unit is
 * the unit cell ("" for a pure number). */
static void value_row(fr_dataset *d, size_t t, const char *what, double si, int sig,
                      const fr_quantity *q)
{
    fr_dataset_table_row_quantity(d, t, q);
    fr_dataset_table_text(d, t, what);
    fr_dataset_table_number_sig(d, t, si, sig);
    fr_dataset_table_text(d, t, q->kind == FR_QK_NUMBER ? "" : q->si_unit);
}

fr_status fq_build_frequencies(const fr_figure_request *req, fr_chart **chart_out,
                               fr_dataset *data, fr_error *err)
{
    (void)chart_out;
    fr_quarter_car q;
    fr_quarter_freqs f;
    fr_guideline gl[FR_QUARTER_GUIDELINE_COUNT];
    fr_study s;
    fr_vehicle_study(req->vehicle, &s);
    fr_step_shock sh, sh0;
    fr_quarter_damped_mode dm[2];
    if (fq_quarter(req->vehicle, &q, err) != FR_OK ||
        fr_quarter_frequencies(&q, &f, err) != FR_OK ||
        fr_quarter_guidelines(&q, gl, err) != FR_OK ||
        fr_quarter_damped_modes(&q, dm, err) != FR_OK)
        return err->status;
    /* The peaks below are the largest in a window of four body periods (what
     * fr_quarter_step_shock picks by default); the undamped one grows with the window, so the
     * table states it and gives the supremum over all time beside it. */
    const double shock_window_s = 4.0 / f.sprung_eigen_hz;
    if (fr_quarter_step_shock(&q, s.bump_height_m, shock_window_s, &sh, err) != FR_OK)
        return err->status;
    fr_quarter_car undamped = q;
    undamped.damping_n_s_per_m = 0.0;
    undamped.tire_damping_n_s_per_m = 0.0;
    if (fr_quarter_step_shock(&undamped, s.bump_height_m, shock_window_s, &sh0, err) != FR_OK)
        return err->status;
    const double zeta = fr_quarter_damping_ratio(&q);

    size_t t;
    const char *h1[4] = {"mass", "method", "frequency", "frequency"};
    static const fr_quantity *const c1[4] = {NULL, NULL, &FR_Q_frequency_hz, &FR_Q_frequency_cpm};
    fr_dataset_add_table_of(data, "frequencies", "Natural frequencies by successive approximation",
                            4, h1, c1, &t);
    char m[96], b[32];
    freq_row(data, t, "sprung", "simple: sqrt(ks/ms)", f.sprung_simple_hz);
    freq_row(data, t, "sprung", "intermediate: ks, kt in series", f.sprung_intermediate_hz);
    snprintf(m, sizeof m, "exact: x-factor, x = %s (%d iterations)",
             fr_fmt_sig(f.x_factor, 5, b, sizeof b), f.x_iterations);
    freq_row(data, t, "sprung", m, f.sprung_exact_hz);
    freq_row(data, t, "sprung", "2-DOF eigenvalue", f.sprung_eigen_hz);
    /* The course's damped frequency is the simple one times sqrt(1 - zeta^2); the damped body
     * mode of the 2-DOF car is the eigenvalue below. (The 2-DOF undamped frequency times
     * sqrt(1 - zeta^2) is neither and is not shown.) */
    char simple[64];
    snprintf(simple, sizeof simple, ": simple fs sqrt(1 - \xce\xb6\xc2\xb2), \xce\xb6 = %s",
             fr_fmt_sig(zeta, 3, b, sizeof b));
    /* a review names the estimate by what it is, not by whose it is */
    fr_title_compose(&(fr_title){.text = req->review ? "damped, tire rigid" : "damped, course",
                                 .ref = "slide 20", .after = simple},
                     &(fr_title_options){.course_ref = !req->review}, m, sizeof m);
    freq_row(data, t, "sprung", m, fr_damped_frequency(f.sprung_simple_hz, zeta));
    snprintf(m, sizeof m, "damped 2-DOF mode, modal \xce\xb6 = %s: Im(\xce\xbb)/2\xcf\x80",
             fr_fmt_sig(dm[0].damping_ratio, 3, b, sizeof b));
    freq_row(data, t, "sprung", m, dm[0].freq_damped_hz);
    freq_row(data, t, "sprung", "damped 2-DOF mode: |\xce\xbb|/2\xcf\x80", dm[0].freq_undamped_hz);
    freq_row(data, t, "unsprung", "tire only: sqrt(kt/mus)", f.hop_tire_hz);
    freq_row(data, t, "unsprung", "ks, kt in parallel: sqrt((ks+kt)/mus)", f.hop_parallel_hz);
    freq_row(data, t, "unsprung", "2-DOF eigenvalue", f.hop_eigen_hz);
    double x_ride, x_hop;
    fr_quarter_x_factor_roots(&q, &x_ride, &x_hop);
    snprintf(m, sizeof m, "x-factor, second root x = %s (wheel-hop branch)",
             fr_fmt_sig(x_hop, 5, b, sizeof b));
    freq_row(data, t, "unsprung", m,
             sqrt(q.tire_rate_n_per_m * x_hop / q.unsprung_mass_kg) / (2.0 * M_PI));
    snprintf(m, sizeof m, "damped 2-DOF mode, modal \xce\xb6 = %s: Im(\xce\xbb)/2\xcf\x80",
             fr_fmt_sig(dm[1].damping_ratio, 3, b, sizeof b));
    freq_row(data, t, "unsprung", m, dm[1].freq_damped_hz);
    freq_row(data, t, "unsprung", "damped 2-DOF mode: |\xce\xbb|/2\xcf\x80", dm[1].freq_undamped_hz);

    /* Values in SI with their SI unit per row (the report shows them in display units). */
    const char *h2[3] = {"quantity", "value", "unit"};
    fr_dataset_add_table(data, "static_damping", "Rates, static deflection and damping", 3, h2,
                         NULL, &t);
    fr_dataset_table_set_role(data, t, 2, FR_COLUMN_ROW_UNIT);
    const double cc = fr_critical_damping(q.spring_rate_n_per_m, q.sprung_mass_kg);
    value_row(data, t, "ride rate ks kt/(ks+kt)", f.ride_rate_n_per_m, 6, &FR_Q_ride_rate_n_per_m);
    value_row(data, t, "static deflection ms g/ks", f.static_deflection_m, 6, &FR_Q_static_deflection_m);
    value_row(data, t, "static deflection with tire ms g/RR", f.static_deflection_total_m, 6,
              &FR_Q_static_deflection_total_m);
    value_row(data, t, "critical damping 2 sqrt(ks ms)", cc, 6, &FR_Q_critical_damping_n_s_per_m);
    value_row(data, t, "damper cs", q.damping_n_s_per_m, 6, &FR_Q_damper_n_s_per_m);
    value_row(data, t, "damping ratio cs/cc", zeta, 6, &FR_Q_damping_ratio);
    value_row(data, t, "body period 1/f1 (2-DOF eigenvalue)", 1.0 / f.sprung_eigen_hz, 6, &FR_Q_body_period_2dof_s);
    value_row(data, t, "body period, damped 2-DOF mode 1/fd", 1.0 / dm[0].freq_damped_hz, 6,
              &FR_Q_body_period_damped_2dof_s);
    /* 0 without a tire damper: the series combination passes nothing (cs ct/(cs+ct) -> 0) */
    value_row(data, t,
              q.tire_damping_n_s_per_m > 0.0 ? "dampers in series (sprung)"
                                              : "dampers in series (sprung): no tire damper",
              fr_damper_series(q.damping_n_s_per_m, q.tire_damping_n_s_per_m), 6,
              &FR_Q_damper_series_n_s_per_m);
    value_row(data, t, "dampers in parallel (unsprung)",
              fr_damper_parallel(q.damping_n_s_per_m, q.tire_damping_n_s_per_m), 6,
              &FR_Q_damper_parallel_n_s_per_m);

    const char *h3[7] = {"guideline", "value", "lower limit", "upper limit", "unit", "verdict",
                         "rule"};
    fr_dataset_add_table(data, "guidelines", "Design guidelines", 7, h3, NULL, &t);
    fr_dataset_table_set_role(data, t, 4, FR_COLUMN_ROW_UNIT);
    for (int i = 0; i < FR_QUARTER_GUIDELINE_COUNT; i++) {
        fr_dataset_table_row_quantity(data, t, gl[i].quantity);
        fr_dataset_table_text(data, t, gl[i].name);
        fr_dataset_table_number_sig(data, t, gl[i].value, 6);
        fr_dataset_table_number_sig(data, t, gl[i].low, 6);
        if (isfinite(gl[i].high))
            fr_dataset_table_number_sig(data, t, gl[i].high, 6);
        else
            fr_dataset_table_text(data, t, "none");
        fr_dataset_table_text(data, t, gl[i].quantity->si_unit);
        fr_dataset_table_text(data, t, gl[i].pass ? "pass" : "fail");
        char rule[512];
        fr_title_compose(&gl[i].rule, &(fr_title_options){.course_ref = !req->review}, rule,
                         sizeof rule);
        fr_dataset_table_text(data, t, rule);
    }

    const char *h4[3] = {"road shock", "value", "unit"};
    char shock[64];
    fr_title_compose(&(fr_title){.text = "Road shock for a step", .ref = "slides 23-25"},
                     &(fr_title_options){.course_ref = !req->review}, shock, sizeof shock);
    fr_dataset_add_table(data, "road_shock", shock, 3, h4, NULL, &t);
    fr_dataset_table_set_role(data, t, 2, FR_COLUMN_ROW_UNIT);
    value_row(data, t, "step height h", s.bump_height_m, 6, &FR_Q_step_height_m);
    value_row(data, t, "course 1-DOF: amax = ks h/ms", sh.course_accel_m_per_s2, 6,
              &FR_Q_shock_course_m_per_s2);
    char period[96];
    fr_title_compose(&(fr_title){.text = "course body period 1/fs, fs = sqrt(ks/ms)/2\xcf\x80",
                                 .ref = "slide 24"},
                     &(fr_title_options){.course_ref = !req->review}, period, sizeof period);
    value_row(data, t, period, 1.0 / f.sprung_simple_hz, 6, &FR_Q_body_period_simple_s);
    value_row(data, t, "course 1-DOF on the ride rate: amax = kcs h/ms",
              fr_quarter_shock_ride_rate(&q, s.bump_height_m), 6, &FR_Q_shock_ride_rate_m_per_s2);
    value_row(data, t, "exact 2-DOF peak |zs''|, undamped (as the course)",
              sh0.peak_accel_m_per_s2, 6, &FR_Q_shock_peak_2dof_undamped_m_per_s2);
    value_row(data, t, "exact 2-DOF peak |zs''|, with the dampers", sh.peak_accel_m_per_s2, 6,
              &FR_Q_shock_peak_2dof_m_per_s2);
    value_row(data, t, "time of the 2-DOF peak", sh.peak_time_s, 6, &FR_Q_shock_peak_time_s);
    value_row(data, t, "time window of the peaks above: 4 body periods 1/f1 (2-DOF)",
              shock_window_s, 6, &FR_Q_shock_window_s);
    value_row(data, t,
              "undamped 2-DOF supremum over all time: 2h w1\xc2\xb2w2\xc2\xb2/(w2\xc2\xb2-w1\xc2\xb2)",
              fr_quarter_shock_undamped_sup(&q, s.bump_height_m), 6,
              &FR_Q_shock_peak_2dof_undamped_sup_m_per_s2);

    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_simple_hz, f.sprung_simple_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_intermediate_hz, f.sprung_intermediate_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_exact_hz, f.sprung_exact_hz, "course x-factor iteration");
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_eigen_hz, f.sprung_eigen_hz, "2-DOF");
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_damped_simple_hz, fr_damped_frequency(f.sprung_simple_hz, zeta), "course (slide 20): simple fs sqrt(1 - zeta^2)");
    fr_dataset_add_scalar(data, &FR_Q_x_factor, f.x_factor, NULL);
    fr_dataset_add_scalar(data, &FR_Q_hop_freq_tire_hz, f.hop_tire_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_hop_freq_parallel_hz, f.hop_parallel_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_hop_freq_exact_hz, f.hop_eigen_hz, "2-DOF");
    fr_dataset_add_scalar(data, &FR_Q_ride_rate_n_per_m, f.ride_rate_n_per_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_static_deflection_m, f.static_deflection_m, "ms g/ks");
    fr_dataset_add_scalar(data, &FR_Q_critical_damping_n_s_per_m, cc, NULL);
    fr_dataset_add_scalar(data, &FR_Q_damping_ratio, zeta, NULL);
    fr_dataset_add_scalar(data, &FR_Q_step_height_m, s.bump_height_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_shock_course_m_per_s2, sh.course_accel_m_per_s2, "ks h/ms");
    fr_dataset_add_scalar(data, &FR_Q_body_period_simple_s, 1.0 / f.sprung_simple_hz, "1/fs, fs = sqrt(ks/ms)/2pi: the course's period (slide 24) behind "
                          "amax = ks h/ms");
    fr_dataset_add_scalar(data, &FR_Q_shock_peak_2dof_m_per_s2, sh.peak_accel_m_per_s2, "ideal step, with the dampers");
    fr_dataset_add_scalar(data, &FR_Q_shock_peak_2dof_undamped_m_per_s2, sh0.peak_accel_m_per_s2, "ideal step, dampers removed");
    fq_frequencies_more(req, &q, &f, dm, shock_window_s, data);
    for (int i = 0; i < FR_QUARTER_GUIDELINE_COUNT; i++) {
        static const char *const keys[3] = {"guideline_sprung_freq", "guideline_hop_freq",
                                            "guideline_static_deflection"};
        fr_dataset_add_note(data, keys[i], gl[i].pass ? "pass" : "fail");
    }
    return fr_fig_finish_table(data, err);
}
