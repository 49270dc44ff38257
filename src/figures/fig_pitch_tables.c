/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tables `bounce-pitch` and `olley-criteria`. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fig_common.h"
#include "fig_pitch.h"
#include "flatride/display_units.h"
#include "flatride/vehicle.h"

/* One row of the bounce-pitch table: quantity, SI value and unit, shown value, course value. */
/* One row: q says what it is (NULL: a row of text, no unit), its SI unit the unit cell. */
static void row(fr_dataset *d, size_t t, const char *quantity, double si, const fr_quantity *q,
                const char *shown, const char *course)
{
    if (q)
        fr_dataset_table_row_quantity(d, t, q);
    fr_dataset_table_text(d, t, quantity);
    fr_dataset_table_number_sig(d, t, si, 6);
    fr_dataset_table_text(d, t, q ? q->si_unit : "");
    fr_dataset_table_text(d, t, shown);
    fr_dataset_table_text(d, t, course ? course : "");
}

fr_status fp_build_bounce_pitch(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err)
{
    (void)chart_out;
    fr_pitch_plane p;
    fr_pitch_result r;
    fr_status st = fp_pitch(req->vehicle, &p, &r, err);
    if (st != FR_OK)
        return st;
    fp_len L = fp_len_of(req->vehicle);
    const char *hz = /* the frequency unit of the "shown" column: the display-units table's */
        fr_display_unit_of(fr_vehicle_unit_system(req->vehicle), FR_KIND_FREQUENCY,
                           FR_SCALE_PART)->text;
    const fr_pitch_mode *pm = &r.modes[r.pitch_mode], *bm = &r.modes[r.bounce_mode];
    const double lf = L.factor, l2 = L.factor * L.factor;

    fr_dataset_add_scalar(data, &FR_Q_pitch_freq_hz, r.pitch_freq_hz, "principal mode whose node lies inside the wheelbase (exact)");
    fr_dataset_add_scalar(data, &FR_Q_bounce_freq_hz, r.bounce_freq_hz, "principal mode whose node lies outside the wheelbase (exact)");
    char approx[64], from_approx[64]; /* the review cites no slide */
    fr_title_options cite = {.course_ref = !req->review};
    fr_title_compose(&(fr_title){.text = "course approximation", .ref = "slide 99"}, &cite,
                     approx, sizeof approx);
    fr_title_compose(&(fr_title){.text = "from the approximate frequency", .ref = "slide 99"},
                     &cite, from_approx, sizeof from_approx);
    fr_dataset_add_scalar(data, &FR_Q_pitch_freq_approx_hz, pm->freq_approx_hz, approx);
    fr_dataset_add_scalar(data, &FR_Q_bounce_freq_approx_hz, bm->freq_approx_hz, approx);
    fr_dataset_add_scalar(data, &FR_Q_node_pitch_m, pm->node_m, "+ ahead of the c.g.");
    fr_dataset_add_scalar(data, &FR_Q_node_bounce_m, bm->node_m, "+ ahead of the c.g.");
    fr_dataset_add_scalar(data, &FR_Q_node_pitch_approx_m, pm->node_approx_m, from_approx);
    fr_dataset_add_scalar(data, &FR_Q_node_bounce_approx_m, bm->node_approx_m, from_approx);
    fr_dataset_add_scalar(data, &FR_Q_f1_hz, r.modes[0].freq_hz, "higher principal frequency");
    fr_dataset_add_scalar(data, &FR_Q_f2_hz, r.modes[1].freq_hz, "lower principal frequency");
    fr_dataset_add_scalar(data, &FR_Q_bounce_uncoupled_hz, r.bounce_uncoupled_hz, "sqrt(a)/2pi");
    fr_dataset_add_scalar(data, &FR_Q_pitch_uncoupled_hz, r.pitch_uncoupled_hz, "sqrt(c)/2pi");
    fr_dataset_add_scalar(data, &FR_Q_beat_hz, r.beat_hz, "|f1 - f2| (heterodyning)");
    fr_dataset_add_scalar(data, &FR_Q_a_per_s2, r.a_per_s2, "(kf + kr)/Ms");
    fr_dataset_add_scalar(data, &FR_Q_coupling_coefficient_m_per_s2, r.coupling_b_m_per_s2, "b = (kr lr - kf lf)/Ms (per rad of pitch); 0 = uncoupled");
    fr_dataset_add_scalar(data, &FR_Q_c_per_s2, r.c_per_s2, "(kf lf^2 + kr lr^2)/J");
    fr_dataset_add_scalar(data, &FR_Q_radius_gyration_sq_m2, r.radius_gyration_sq_m2, "K^2 = J/Ms");
    fr_dataset_add_scalar(data, &FR_Q_dynamic_index, r.dynamic_index, "K^2/(lf lr)");
    fr_dataset_add_scalar(data, &FR_Q_wheelbase_m, r.wheelbase_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_spring_centre_from_front_m, r.spring_centre_alpha_m, "alpha = kr l/(kf + kr), behind the front axle");
    fr_dataset_add_scalar(data, &FR_Q_spring_centre_from_rear_m, r.spring_centre_beta_m, "beta = kf l/(kf + kr), ahead of the rear axle");
    fr_dataset_add_scalar(data, &FR_Q_spring_centre_behind_cg_m, r.spring_centre_behind_cg_m, "e = alpha - lf");
    fr_dataset_add_scalar(data, &FR_Q_percussion_h_m, r.percussion_h_m, "r: H ahead of the c.g.");
    fr_dataset_add_scalar(data, &FR_Q_percussion_j_m, r.percussion_j_m, "s = K^2/r: J behind");
    fr_dataset_add_scalar(data, &FR_Q_freq_about_h_hz, r.freq_about_h_hz, "equals the mode with node at H");
    fr_dataset_add_scalar(data, &FR_Q_freq_about_j_hz, r.freq_about_j_hz, "equals the mode with node at J");
    fr_dataset_add_scalar(data, &FR_Q_course_freq_about_h_hz, r.course_freq_about_h_hz, "slide 101 with its factor 2 on the axle rates (erratum: sqrt(2) high)");
    fr_dataset_add_scalar(data, &FR_Q_course_freq_about_j_hz, r.course_freq_about_j_hz, "slide 101 with its factor 2 (erratum)");
    fr_dataset_add_scalar(data, &FR_Q_front_end_hz, r.front_end_hz, "front axle rate on Ms lr/l");
    fr_dataset_add_scalar(data, &FR_Q_rear_end_hz, r.rear_end_hz, "rear axle rate on Ms lf/l");
    if (fr_dataset_scalars_only(data))
        return FR_OK; /* a sweep's point: the notes and the table are text nobody reads */
    fr_dataset_add_note(data, "mode_1", fr_pitch_mode_kind_name(r.modes[0].kind));
    fr_dataset_add_note(data, "mode_2", fr_pitch_mode_kind_name(r.modes[1].kind));
    if (r.uncoupled)
        fr_dataset_add_note(data, "coupling",
                            "uncoupled (kf lf = kr lr): pure bounce with its node at infinity and "
                            "pitch about the c.g.; J lies at infinity");
    if (r.modes_degenerate)
        fr_dataset_add_note(data, "degenerate_modes",
                            "a = c as well: one repeated frequency, every combination of bounce "
                            "and pitch is a mode; bounce and pitch about the c.g. are shown");
    if (r.nodes_at_axles)
        fr_dataset_add_note(data, "nodes_at_axles",
                            "dynamic index 1: the nodes are the axles; each end moves on its own "
                            "spring at the front and rear end frequencies");
    if (r.approx_undefined)
        fr_dataset_add_note(data, "approximation", r.approx_undefined);
    if (r.end_modes)
        fr_dataset_add_note(data, "naming",
                            "dynamic index near 1: both nodes lie on the axles, so the modes are "
                            "the front end (node on the rear axle) and the rear end (node on the "
                            "front axle), neither bounce nor pitch; pitch_* keys hold the mode "
                            "with the nearer node");
    else if (r.naming_ambiguous)
        fr_dataset_add_note(data, "naming",
                            "both or neither node inside the wheelbase: the mode with the nearer "
                            "node is called pitch");
    /* Where the slide-99 approximation puts this vehicle's bounce node, and which centre of
     * percussion the exact node is (J behind the c.g., H ahead: it depends on the car). */
    if (!isfinite(bm->node_m) || !isfinite(bm->node_approx_m)) {
        fr_dataset_add_note_as(data, FR_NOTE_ERRATUM, "erratum_slide_99",
                            "the approximate frequency of slide 99 gives no finite bounce node "
                            "for this vehicle (uncoupled or dynamic index 1): nothing to compare");
    } else {
        char ex[48], ap[48], note[320];
        fr_fmt_fixed(bm->node_m / lf, 2, ex, sizeof ex);
        fr_fmt_fixed(bm->node_approx_m / lf, 2, ap, sizeof ap);
        snprintf(note, sizeof note,
                 "the approximate frequency of slide 99 puts the bounce node at %s %s; the exact "
                 "node is at %s %s (+ ahead of the c.g.), the same point as %s", ap, L.name, ex,
                 L.name, bm->node_m < 0 ? "J (behind the c.g.)" : "H (ahead of the c.g.)");
        fr_dataset_add_note_as(data, FR_NOTE_ERRATUM, "erratum_slide_99", note);
    }
    fr_dataset_add_note_as(data, FR_NOTE_ERRATUM, "erratum_slide_101",
                        "the factor 2 on kf and kr double-counts axle rates; frequencies about H "
                        "and J equal the principal frequencies");

    static const char *const hdr[5] = { "quantity", "value", "unit", "shown", "course" };
    size_t t = 0;
    char title[64]; /* the review leaves the course's column out */
    fr_title_compose(&(fr_title){.text = "Bounce and pitch (exact",
                                 .ref = "with the course's values", .ref_form = FR_REF_COMMA,
                                 .after = ")"},
                     &(fr_title_options){.course_ref = !req->review}, title, sizeof title);
    fr_dataset_add_table(data, "bounce_pitch", title, 5, hdr, NULL, &t);
    fr_dataset_table_set_role(data, t, 2, FR_COLUMN_ROW_UNIT);
    fr_dataset_table_set_role(data, t, 3, FR_COLUMN_SHOWN);
    fr_dataset_table_set_role(data, t, 4, FR_COLUMN_COURSE);
    char b1[64], b2[160], n1[32], sq[16], acc[24];
    snprintf(sq, sizeof sq, "%s\xc2\xb2", L.name);        /* ft^2 | m^2 */
    snprintf(acc, sizeof acc, "%s/s\xc2\xb2", L.name);    /* ft/s^2 | m/s^2 */
#define SHOW(val, dec, unitname)                                                               \
    (snprintf(b1, sizeof b1, "%s%s%s", fr_fmt_fixed(val, dec, n1, sizeof n1), (unitname)[0] ? " " : "", \
              unitname),                                                                       \
     b1)
    row(data, t, "a", r.a_per_s2, &FR_Q_a_per_s2, SHOW(r.a_per_s2, 2, "1/s\xc2\xb2"), NULL);
    row(data, t, "b (coupling coefficient)", r.coupling_b_m_per_s2, &FR_Q_coupling_coefficient_m_per_s2,
        SHOW(r.coupling_b_m_per_s2 / lf, 3, acc), NULL);
    row(data, t, "c", r.c_per_s2, &FR_Q_c_per_s2, SHOW(r.c_per_s2, 2, "1/s\xc2\xb2"), NULL);
    row(data, t, "K\xc2\xb2", r.radius_gyration_sq_m2, &FR_Q_radius_gyration_sq_m2,
        SHOW(r.radius_gyration_sq_m2 / l2, 4, sq), NULL);
    row(data, t, "dynamic index K\xc2\xb2/(lf lr)", r.dynamic_index, &FR_Q_dynamic_index,
        SHOW(r.dynamic_index, 3, ""), NULL);
    row(data, t, "uncoupled bounce sqrt(a)/2\xcf\x80", r.bounce_uncoupled_hz, &FR_Q_bounce_uncoupled_hz,
        SHOW(r.bounce_uncoupled_hz, 3, hz), NULL);
    row(data, t, "uncoupled pitch sqrt(c)/2\xcf\x80", r.pitch_uncoupled_hz, &FR_Q_pitch_uncoupled_hz,
        SHOW(r.pitch_uncoupled_hz, 3, hz), NULL);
    for (int m = 0; m < 2; m++) {
        const fr_pitch_mode *md = &r.modes[m];
        char q[64];
        snprintf(q, sizeof q, "f%d (%s)", m + 1, fr_pitch_mode_kind_name(md->kind));
        if (isfinite(md->freq_approx_hz))
            snprintf(b2, sizeof b2, "%s %s (approximate formula)",
                     fr_fmt_fixed(md->freq_approx_hz, 3, n1, sizeof n1), hz);
        else
            snprintf(b2, sizeof b2, "approximate formula not defined: %s", r.approx_undefined);
        row(data, t, q, md->freq_hz, m ? &FR_Q_f2_hz : &FR_Q_f1_hz, SHOW(md->freq_hz, 3, hz), b2);
        snprintf(q, sizeof q, "node X%d (+ ahead of c.g.)", m + 1);
        if (isfinite(md->node_approx_m))
            snprintf(b2, sizeof b2, "%s %s (from the approximate f%d)",
                     fr_fmt_fixed(md->node_approx_m / lf, 2, n1, sizeof n1), L.name, m + 1);
        else if (isinf(md->node_approx_m))
            snprintf(b2, sizeof b2, "at infinity (from the approximate f%d)", m + 1);
        else
            snprintf(b2, sizeof b2, "not defined (no approximate f%d)", m + 1);
        const char *shown = isfinite(md->node_m) ? SHOW(md->node_m / lf, 2, L.name)
                                                 : "at infinity (pure bounce: uncoupled)";
        row(data, t, q, md->node_m, &FR_Q_node_m, shown, b2);
    }
    if (r.uncoupled)
        row(data, t, "X1 X2 = -K\xc2\xb2", NAN, &FR_Q_node_product_m2,
            "a limit only: X2 is at infinity, X1 at the c.g. (uncoupled)", NULL);
    else
        row(data, t, "X1 X2 = -K\xc2\xb2", r.modes[0].node_m * r.modes[1].node_m, &FR_Q_node_product_m2,
            SHOW(r.modes[0].node_m * r.modes[1].node_m / l2, 4, sq), NULL);
    if (r.modes_degenerate)
        row(data, t, "modes", NAN, NULL,
            "degenerate: one repeated frequency; every combination of bounce and pitch is a mode "
            "(any point is a node)", NULL);
    row(data, t, "beat |f1 - f2|", r.beat_hz, &FR_Q_beat_hz, SHOW(r.beat_hz, 3, hz), NULL);
    row(data, t, "spring centre \xce\xb1 (behind front axle)", r.spring_centre_alpha_m, &FR_Q_spring_centre_from_front_m,
        SHOW(r.spring_centre_alpha_m / lf, 2, L.name), NULL);
    row(data, t, "spring centre \xce\xb2 (ahead of rear axle)", r.spring_centre_beta_m, &FR_Q_spring_centre_from_rear_m,
        SHOW(r.spring_centre_beta_m / lf, 2, L.name), NULL);
    row(data, t, "e = \xce\xb1 - lf", r.spring_centre_behind_cg_m, &FR_Q_spring_centre_behind_cg_m,
        SHOW(r.spring_centre_behind_cg_m / lf, 2, L.name), NULL);
    row(data, t, "H: r (ahead of c.g.)", r.percussion_h_m, &FR_Q_percussion_h_m,
        SHOW(r.percussion_h_m / lf, 4, L.name),
        pm->node_m >= 0 ? "= the pitch node" : "= the bounce node");
    row(data, t, "J: s = K\xc2\xb2/r (behind c.g.)", r.percussion_j_m, &FR_Q_percussion_j_m,
        isfinite(r.percussion_j_m) ? SHOW(r.percussion_j_m / lf, 2, L.name)
                                   : "at infinity (e = 0: H is the c.g.)",
        pm->node_m >= 0 ? "= the bounce node" : "= the pitch node");
    snprintf(b2, sizeof b2, "%s %s (slide 101's factor 2: erratum)",
             fr_fmt_fixed(r.course_freq_about_h_hz, 2, n1, sizeof n1), hz);
    row(data, t, "frequency about H", r.freq_about_h_hz, &FR_Q_freq_about_h_hz, SHOW(r.freq_about_h_hz, 3, hz), b2);
    snprintf(b2, sizeof b2, "%s %s (slide 101's factor 2: erratum)",
             fr_fmt_fixed(r.course_freq_about_j_hz, 2, n1, sizeof n1), hz);
    row(data, t, "frequency about J", r.freq_about_j_hz, &FR_Q_freq_about_j_hz, SHOW(r.freq_about_j_hz, 3, hz), b2);
    row(data, t, "front end (kf on Ms lr/l)", r.front_end_hz, &FR_Q_front_end_hz, SHOW(r.front_end_hz, 3, hz), NULL);
    row(data, t, "rear end (kr on Ms lf/l)", r.rear_end_hz, &FR_Q_rear_end_hz, SHOW(r.rear_end_hz, 3, hz), NULL);
#undef SHOW
    return fr_fig_finish_table(data, err);
}

fr_status fp_build_olley_criteria(const fr_figure_request *req, fr_chart **chart_out,
                                  fr_dataset *data, fr_error *err)
{
    (void)chart_out;
    fr_pitch_plane p;
    fr_pitch_result r;
    fr_status st = fp_pitch(req->vehicle, &p, &r, err);
    if (st != FR_OK)
        return st;
    double roll = fp_roll_freq_hz(req->vehicle);
    fr_olley_verdict v;
    fr_pitch_olley_criteria(&p, &r, roll, &v);
    static const char *const hdr[5] = { "criterion", "value", "limit", "verdict", "numbers" };
    size_t t = 0;
    fr_dataset_add_table(data, "olley_criteria", "Olley's criteria for a good ride", 5, hdr, NULL,
                         &t);
    static const fr_quantity *const cols[5] = {NULL, &FR_Q_olley_criterion_value,
                                               &FR_Q_olley_criterion_limit, NULL, NULL};
    fr_dataset_table_set_quantities(data, t, cols);
    static const char *const verdict_text[3] = { "fail", "pass", "not evaluated" };
    for (int i = 0; i < FR_OLLEY_CRITERIA; i++) {
        const fr_olley_criterion *c = &v.criteria[i];
        fr_dataset_table_text(data, t, c->statement);
        fr_dataset_table_number(data, t, c->value, 3);
        fr_dataset_table_number(data, t, c->limit, 3);
        fr_dataset_table_text(data, t, verdict_text[c->verdict]);
        fr_dataset_table_text(data, t, c->detail);
        char key[64];
        snprintf(key, sizeof key, "criterion_%d", i + 1);
        fr_dataset_add_note(data, key, verdict_text[c->verdict]);
    }
    fr_dataset_add_scalar(data, &FR_Q_criteria_passed, v.passed, NULL);
    fr_dataset_add_scalar(data, &FR_Q_criteria_evaluated, v.evaluated, NULL);
    fr_dataset_add_scalar(data, &FR_Q_front_to_rear_rate_ratio, p.front_rate_n_per_m / p.rear_rate_n_per_m, "kf/kr (criterion 1 needs <= 0.70)");
    fr_dataset_add_scalar(data, &FR_Q_spring_centre_behind_cg_fraction, r.spring_centre_behind_cg_m / r.wheelbase_m, "e/l (criterion 1 alternative needs >= 0.065)");
    fr_dataset_add_scalar(data, &FR_Q_bounce_to_pitch_ratio, fr_pitch_bounce_to_pitch_ratio(&r), r.end_modes ? "criterion 2 needs < 1.2; front and rear end modes "
                                        "(DI near 1): the higher over the lower frequency"
                                      : "criterion 2 needs < 1.2");
    fr_dataset_add_scalar(data, &FR_Q_pitch_freq_hz, r.pitch_freq_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_bounce_freq_hz, r.bounce_freq_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_roll_freq_hz, roll, "none (null, an empty CSV cell) when the vehicle has no roll data");
    return fr_fig_finish_table(data, err);
}
