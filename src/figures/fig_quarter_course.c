/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The frequencies table's course quantities one step from the basic ones: the damped 2-DOF
 * modes, the "1 Hz / 6 in" design rules (slide 10) and their scalars. */
#include <math.h>
#include <stdio.h>

#include "fig_common.h"
#include "fig_quarter.h"
#include "flatride/comfort.h"
#include "flatride/quarter.h"
#include "flatride/road.h"

static void mode_row(fr_dataset *d, size_t t, const char *name,
                     const fr_quarter_damped_mode *m)
{
    fr_dataset_table_text(d, t, name);
    fr_dataset_table_number(d, t, m->freq_damped_hz, 3);
    fr_dataset_table_number(d, t, m->freq_undamped_hz, 3);
    fr_dataset_table_number(d, t, m->damping_ratio, 3);
    fr_dataset_table_number_sig(d, t, isnan(m->re_per_s) ? NAN : m->re_per_s, 4);
}

/* One row of a table whose rows carry their unit: q says what the row is, and its SI unit is
 * the unit cell. */
static void rule_row(fr_dataset *d, size_t t, const char *what, double value_si,
                     const fr_quantity *q)
{
    fr_dataset_table_row_quantity(d, t, q);
    fr_dataset_table_text(d, t, what);
    fr_dataset_table_number_sig(d, t, value_si, 6);
    fr_dataset_table_text(d, t, q->si_unit);
}

void fq_frequencies_more(const fr_figure_request *req, const fr_quarter_car *q,
                         const fr_quarter_freqs *f, const fr_quarter_damped_mode dm[2],
                         double shock_window_s, fr_dataset *data)
{
    fr_study s;
    fr_vehicle_study(req->vehicle, &s);
    const fq_units u = fq_units_of(req->vehicle);
    size_t t;
    /* headers without parentheses: the report appends each column's unit */
    const char *h1[5] = {"mode", "damped frequency", "undamped frequency", "modal damping ratio",
                         "real part"};
    static const fr_quantity *const c1[5] = {NULL, &FR_Q_mode_freq_damped_hz,
                                             &FR_Q_mode_freq_undamped_hz, &FR_Q_modal_damping_ratio,
                                             &FR_Q_eigen_real_part_per_s};
    fr_dataset_add_table_of(data, "damped_modes",
                         "Damped 2-DOF modes: eigenvalues \xce\xbb of the quarter car with its "
                         "dampers; damped Im(\xce\xbb)/2\xcf\x80, undamped |\xce\xbb|/2\xcf\x80, "
                         "real part Re(\xce\xbb)",
                         5, h1, c1, &t);
    mode_row(data, t, "body (sprung)", &dm[0]);
    mode_row(data, t, "wheel hop (unsprung)", &dm[1]);

    double design_freq_hz, design_defl_m;
    fr_vehicle_value(req->vehicle, "study.design_freq", &design_freq_hz);
    fr_vehicle_value(req->vehicle, "study.design_static_deflection", &design_defl_m);
    const double ks = q->spring_rate_n_per_m;
    const double defl_for_f = fr_design_static_deflection_m(design_freq_hz);
    const double f_for_defl = fr_design_freq_for_deflection_hz(design_defl_m);
    const double ms_for_f = fr_design_mass_for_freq_kg(ks, design_freq_hz);
    const double ms_for_defl = fr_design_mass_for_deflection_kg(ks, design_defl_m);
    char what[128], fb[32], db[32];
    /* The targets as they are used, to 6 digits: 6 in shown in mm is 152.4, not "152". */
    fr_fmt_sig(design_freq_hz, 6, fb, sizeof fb);
    fr_fmt_sig(design_defl_m / u.short_len.factor, 6, db, sizeof db);
    const char *h2[3] = {"design rule", "value", "unit"};
    char rules[96];
    fr_title_compose(&(fr_title){.text = "Design rules on the spring rate ks (1-DOF body",
                                 .ref = "slide 10", .ref_form = FR_REF_COMMA, .after = ")"},
                     &(fr_title_options){.course_ref = !req->review}, rules, sizeof rules);
    fr_dataset_add_table(data, "design_rules", rules, 3, h2, NULL, &t);
    fr_dataset_table_set_role(data, t, 2, FR_COLUMN_ROW_UNIT);
    snprintf(what, sizeof what, "static deflection for %s Hz: g/(2\xcf\x80 f)\xc2\xb2", fb);
    rule_row(data, t, what, defl_for_f, &FR_Q_design_deflection_for_freq_m);
    snprintf(what, sizeof what, "frequency for %s %s static deflection: sqrt(g/d)/2\xcf\x80", db,
             u.short_len.name);
    rule_row(data, t, what, f_for_defl, &FR_Q_design_freq_for_deflection_hz);
    snprintf(what, sizeof what, "sprung mass for %s Hz: ks/(2\xcf\x80 f)\xc2\xb2", fb);
    rule_row(data, t, what, ms_for_f, &FR_Q_design_mass_for_freq_kg);
    snprintf(what, sizeof what, "sprung weight for %s Hz", fb);
    rule_row(data, t, what, ms_for_f * FR_G_M_PER_S2, &FR_Q_design_weight_for_freq_n);
    snprintf(what, sizeof what, "sprung mass for %s %s: ks d/g", db, u.short_len.name);
    rule_row(data, t, what, ms_for_defl, &FR_Q_design_mass_for_deflection_kg);
    snprintf(what, sizeof what, "sprung weight for %s %s", db, u.short_len.name);
    rule_row(data, t, what, ms_for_defl * FR_G_M_PER_S2,
             &FR_Q_design_weight_for_deflection_n);

    double x_ride, x_hop;
    fr_quarter_x_factor_roots(q, &x_ride, &x_hop);
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_damped_2dof_hz, dm[0].freq_damped_hz, "body mode of the damped 2-DOF system: Im(lambda)/2pi");
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_undamped_2dof_hz, dm[0].freq_undamped_hz, "body mode of the damped 2-DOF system: |lambda|/2pi");
    fr_dataset_add_scalar(data, &FR_Q_sprung_modal_damping_ratio, dm[0].damping_ratio, "body mode: -Re(lambda)/|lambda|");
    fr_dataset_add_scalar(data, &FR_Q_hop_freq_damped_2dof_hz, dm[1].freq_damped_hz, "wheel-hop mode of the damped 2-DOF system: Im(lambda)/2pi");
    fr_dataset_add_scalar(data, &FR_Q_hop_freq_undamped_2dof_hz, dm[1].freq_undamped_hz, "wheel-hop mode of the damped 2-DOF system: |lambda|/2pi");
    fr_dataset_add_scalar(data, &FR_Q_hop_modal_damping_ratio, dm[1].damping_ratio, "wheel-hop mode: -Re(lambda)/|lambda|");
    fr_dataset_add_scalar(data, &FR_Q_x_factor_hop, x_hop, "second root of the x-factor quadratic (wheel-hop branch)");
    fr_dataset_add_scalar(data, &FR_Q_body_period_2dof_s, 1.0 / f->sprung_eigen_hz, "1/f1, f1 the lower 2-DOF eigenfrequency");
    fr_dataset_add_scalar(data, &FR_Q_shock_ride_rate_m_per_s2, fr_quarter_shock_ride_rate(q, s.bump_height_m), "kcs h/ms");
    fr_dataset_add_scalar(data, &FR_Q_shock_window_s, shock_window_s, "time window of shock_peak_2dof*: 4 body periods 1/f1 (2-DOF)");
    fr_dataset_add_scalar(data, &FR_Q_shock_peak_2dof_undamped_sup_m_per_s2, fr_quarter_shock_undamped_sup(q, s.bump_height_m), "dampers removed, supremum over all time: 2h w1^2 w2^2/(w2^2-w1^2)");
    fr_dataset_add_scalar(data, &FR_Q_design_freq_hz, design_freq_hz, "study.design_freq");
    fr_dataset_add_scalar(data, &FR_Q_design_static_deflection_m, design_defl_m, "study.design_static_deflection");
    fr_dataset_add_scalar(data, &FR_Q_design_deflection_for_freq_m, defl_for_f, "g/(2 pi f)^2 at design_freq");
    fr_dataset_add_scalar(data, &FR_Q_design_freq_for_deflection_hz, f_for_defl, "sqrt(g/d)/2pi at design_static_deflection");
    fr_dataset_add_scalar(data, &FR_Q_design_mass_for_freq_kg, ms_for_f, "ks/(2 pi f)^2 at design_freq");
    fr_dataset_add_scalar(data, &FR_Q_design_mass_for_deflection_kg, ms_for_defl, "ks d/g at design_static_deflection");
}

fr_status fq_rms_band(const fr_vehicle *v, double *lo_hz, double *hi_hz, char *label,
                      size_t label_size, fr_error *err)
{
    const double *b = NULL;
    const size_t n = fr_vehicle_list(v, "study.rms_band", &b);
    if (n != 2 || !(b[0] > 0.0) || !(b[1] > b[0]))
        return fr_error_set(err, FR_ERR_INPUT,
                            "study.rms_band must be two frequencies, low then high "
                            "(e.g. 0.5..25 Hz)");
    *lo_hz = b[0];
    *hi_hz = b[1];
    char b1[32], b2[32];
    snprintf(label, label_size, "%s-%s Hz", fr_fmt_sig(b[0], 3, b1, sizeof b1),
             fr_fmt_sig(b[1], 3, b2, sizeof b2));
    return FR_OK;
}

fr_status fq_road_input_table(const fr_vehicle *veh, const fr_quarter_car *q,
                              const fr_road_psd roads[2], char roadname[2][48], const double *v,
                              size_t nv, fr_dataset *data, fr_error *err)
{
    double lo, hi;
    char band[64], title[128];
    fr_status st = fq_rms_band(veh, &lo, &hi, band, sizeof band, err);
    if (st != FR_OK)
        return st;
    snprintf(title, sizeof title, "Road input acceleration and sprung response, RMS over %s",
             band);
    /* SI columns; the report shows them in the vehicle's display units. */
    /* The road's acceleration PSD rises with frequency (f^(4-w) for a class spectrum), so its
     * RMS is set by the band's upper edge: the share in the top octave says how much, and
     * sprung/road is a ratio of RMS values, not a transmissibility. */
    const char *headers[6] = {"speed", "road", "road input RMS", "top-octave share",
                              "sprung RMS", "sprung/road RMS ratio"};
    size_t t;
    static const fr_quantity *const cols[6] = {
        &FR_Q_speed_m_per_s,         NULL, &FR_Q_road_accel_rms_m_per_s2,
        &FR_Q_road_accel_top_octave_share, &FR_Q_rms_accel_m_per_s2, &FR_Q_sprung_to_road_rms_ratio};
    fr_dataset_add_table_of(data, "road_input", title, 6, headers, cols, &t);
    double top_share_max = 0.0;
    for (int r = 0; r < 2; r++)
        for (size_t k = 0; k < nv; k++) {
            fr_ride_rms rms;
            double road_rms, top_rms;
            if ((st = fr_ride_rms_band(q, &roads[r], v[k], lo, hi, &rms, err)) != FR_OK ||
                (st = fr_road_accel_rms_band(&roads[r], v[k], lo, hi, &road_rms, err)) != FR_OK ||
                (st = fr_road_accel_rms_band(&roads[r], v[k], fmax(lo, 0.5 * hi), hi, &top_rms,
                                             err)) != FR_OK)
                return st;
            const double top_share = road_rms > 0.0 ? top_rms * top_rms / (road_rms * road_rms) : NAN;
            top_share_max = fmax(top_share_max, top_share);
            fr_dataset_table_number_sig(data, t, v[k], 6);
            fr_dataset_table_text(data, t, roadname[r]);
            fr_dataset_table_number_sig(data, t, road_rms, 6);
            fr_dataset_table_number_sig(data, t, top_share, 4);
            fr_dataset_table_number_sig(data, t, rms.rms_m_per_s2, 6);
            fr_dataset_table_number_sig(data, t, rms.rms_m_per_s2 / road_rms, 6);
            char what[160];
            fr_dataset_add_member(data, r ? &FR_Q_gillespie_road_accel_rms_m_per_s2
                                          : &FR_Q_iso_road_accel_rms_m_per_s2,
                                  (int)k + 1, road_rms,
                                  fr_fig_at_speed(roadname[r], k, v[k], what, sizeof what));
            fr_dataset_add_member(data, r ? &FR_Q_gillespie_road_accel_top_octave_share
                                          : &FR_Q_iso_road_accel_top_octave_share,
                                  (int)k + 1, top_share,
                                  fr_fig_at_speed("share of the road input mean square in the "
                                                  "band's top octave", k, v[k], what,
                                                  sizeof what));
        }
    char edge[64], why[400], pc[32];
    snprintf(edge, sizeof edge, "%s-%s Hz", fr_fmt_sig(0.5 * hi, 3, why, 32),
             fr_fmt_sig(hi, 3, pc, sizeof pc));
    snprintf(why, sizeof why,
             "the road input RMS is set by the band's upper edge: up to %s%% of its mean square "
             "lies in the top octave %s, so sprung/road is a ratio of RMS values that moves with "
             "study.rms_band, not a transmissibility (the gain item's road gain is)",
             fr_fmt_sig(100.0 * top_share_max, 3, pc, sizeof pc), edge);
    fr_dataset_add_note(data, "road_input_band_edge", why);
    fr_dataset_add_scalar(data, &FR_Q_rms_band_low_hz, lo, "study.rms_band");
    fr_dataset_add_scalar(data, &FR_Q_rms_band_high_hz, hi, "study.rms_band");
    return FR_OK;
}
