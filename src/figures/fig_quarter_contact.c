/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road contact figures (slides 26-33): l_min and d_max vs unsprung weight, spring rate and
 * sprung weight, and the slide-28 table. */
#include <math.h>
#include <stdio.h>

#include "fig_common.h"
#include "fig_quarter.h"
#include "flatride/contact.h"
#include "flatride/quarter.h"
#include "flatride/transmissibility.h"

typedef struct corner {
    double ws_n, wus_n, k_n_per_m, v_m_per_s;
} corner;

/* Road contact needs only Ws, Wus and k: the full quarter car when the vehicle has one, else
 * the [quarter] masses and spring rate alone (slide 28 gives no tire rate). */
static fr_status get_corner(const fr_vehicle *v, corner *c, fr_error *err)
{
    fr_quarter_car q;
    fr_status st = fr_vehicle_quarter_car(v, &q, NULL);
    if (st != FR_OK) {
        const char *why = "road contact";
        if ((st = fr_vehicle_require(v, "quarter.sprung_mass", why, &q.sprung_mass_kg, err)) !=
                FR_OK ||
            (st = fr_vehicle_require(v, "quarter.unsprung_mass", why, &q.unsprung_mass_kg,
                                     err)) != FR_OK ||
            (st = fr_vehicle_require(v, "quarter.spring_rate", why, &q.spring_rate_n_per_m,
                                     err)) != FR_OK)
            return st;
    }
    if (!(q.sprung_mass_kg > 0) || !(q.unsprung_mass_kg > 0) || !(q.spring_rate_n_per_m > 0))
        return fr_error_set(err, FR_ERR_INPUT,
                            "road contact: masses and spring rate must be > 0");
    fr_study s;
    fr_vehicle_study(v, &s);
    c->ws_n = q.sprung_mass_kg * FR_G_M_PER_S2;
    c->wus_n = q.unsprung_mass_kg * FR_G_M_PER_S2;
    c->k_n_per_m = q.spring_rate_n_per_m;
    c->v_m_per_s = s.speed_m_per_s;
    if (!(c->v_m_per_s > 0))
        return fr_error_set(err, FR_ERR_INPUT, "road contact: study.speed must be > 0");
    return FR_OK;
}

fr_status fq_applies_contact(const fr_vehicle *v, fr_error *err)
{
    corner c;
    return get_corner(v, &c, err);
}

static void add_nominal_scalars(fr_dataset *data, const fr_contact_row *r)
{
    fr_dataset_add_scalar(data, &FR_Q_speed_m_per_s, r->speed_m_per_s, "study speed");
    fr_dataset_add_scalar(data, &FR_Q_sprung_weight_n, r->sprung_weight_n, "Ws");
    fr_dataset_add_scalar(data, &FR_Q_unsprung_weight_n, r->unsprung_weight_n, "Wus");
    fr_dataset_add_scalar(data, &FR_Q_spring_rate_n_per_m, r->spring_rate_n_per_m, "k");
    fr_dataset_add_scalar(data, &FR_Q_static_deflection_m, r->static_deflection_m, "Ws/k");
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_hz, r->sprung_freq_hz, "sqrt(k g/Ws)/2pi");
    fr_dataset_add_scalar(data, &FR_Q_l_min_m, r->l_min_m, "V pi sqrt(mus/k)");
    fr_dataset_add_scalar(data, &FR_Q_d_max_m, r->d_max_m, "(Ws + Wus)/k");
}

enum { DENSE = 151 };

static fr_status contact_figure(const fr_figure_request *req, fr_contact_sweep what,
                                fr_chart **chart_out, fr_dataset *data, fr_error *err)
{
    corner cn = {0};
    fr_status gst = get_corner(req->vehicle, &cn, err);
    if (gst != FR_OK)
        return gst;
    fq_units u = fq_units_of(req->vehicle);
    /* dense curve over 0.5x .. 2x the nominal; markers at the slide-28 changes */
    double fac[DENSE], mk_fac[FR_SWEEP_MAX_VALUES];
    for (int i = 0; i < DENSE; i++)
        fac[i] = 0.5 + 1.5 * i / (DENSE - 1.0);
    size_t n_mk = 0;
    if (what == FR_CONTACT_VS_UNSPRUNG) {
        double chg[FR_SWEEP_MAX_VALUES];
        n_mk = fq_study_list(req->vehicle, "study.unsprung_changes", chg, FR_SWEEP_MAX_VALUES);
        for (size_t i = 0; i < n_mk; i++)
            mk_fac[i] = 1.0 + chg[i];
    } else {
        static const double f7[] = {0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0};
        for (n_mk = 0; n_mk < 7; n_mk++)
            mk_fac[n_mk] = f7[n_mk];
    }
    fr_contact_row rows[DENSE], mrows[FR_SWEEP_MAX_VALUES], nom;
    if (fr_contact_sweep_rows(what, cn.ws_n, cn.wus_n, cn.k_n_per_m, cn.v_m_per_s,
                              FR_G_M_PER_S2, fac, DENSE, rows, err) != FR_OK ||
        fr_contact_sweep_rows(what, cn.ws_n, cn.wus_n, cn.k_n_per_m, cn.v_m_per_s,
                              FR_G_M_PER_S2, mk_fac, n_mk, mrows, err) != FR_OK ||
        fr_contact_compute(cn.ws_n, cn.wus_n, cn.k_n_per_m, cn.v_m_per_s,
                           FR_G_M_PER_S2, &nom, err) != FR_OK)
        return err->status;

    double xs[DENSE], xsi[DENSE], l[DENSE], d[DENSE], lsi[DENSE], dsi[DENSE];
    double mx[FR_SWEEP_MAX_VALUES], ml[FR_SWEEP_MAX_VALUES], md[FR_SWEEP_MAX_VALUES];
    const fr_quantity *xq;
    char xlabel[96];
    double nominal_x;
    for (int pass = 0; pass < 2; pass++) {
        const fr_contact_row *r = pass ? mrows : rows;
        size_t n = pass ? n_mk : DENSE;
        for (size_t i = 0; i < n; i++) {
            double x_si, x_show;
            switch (what) {
            case FR_CONTACT_VS_UNSPRUNG:
                x_si = r[i].unsprung_weight_n;
                x_show = fq_show_weight(&u, x_si);
                break;
            case FR_CONTACT_VS_SPRING:
                x_si = r[i].spring_rate_n_per_m;
                x_show = x_si / u.stiffness.factor;
                break;
            default:
                x_si = r[i].sprung_weight_n;
                x_show = fq_show_weight(&u, x_si);
                break;
            }
            if (pass) {
                mx[i] = x_show;
                ml[i] = r[i].l_min_m / u.length.factor;
                md[i] = r[i].d_max_m / u.short_len.factor;
            } else {
                xsi[i] = x_si;
                xs[i] = x_show;
                lsi[i] = r[i].l_min_m;
                dsi[i] = r[i].d_max_m;
                l[i] = r[i].l_min_m / u.length.factor;
                d[i] = r[i].d_max_m / u.short_len.factor;
            }
        }
    }
    const char *what_text;
    switch (what) {
    case FR_CONTACT_VS_UNSPRUNG:
        what_text = "unsprung weight"; /* a weight, lb or kg */
        xq = &FR_Q_unsprung_weight_n;
        snprintf(xlabel, sizeof xlabel, "%s (%s)",
                 "Unsprung weight Wus", u.weight.name);
        nominal_x = fq_show_weight(&u, nom.unsprung_weight_n);
        break;
    case FR_CONTACT_VS_SPRING:
        what_text = "spring rate";
        xq = &FR_Q_spring_rate_n_per_m;
        snprintf(xlabel, sizeof xlabel, "Spring rate k (%s)", u.stiffness.name);
        nominal_x = nom.spring_rate_n_per_m / u.stiffness.factor;
        break;
    default:
        what_text = "sprung weight";
        xq = &FR_Q_sprung_weight_n;
        snprintf(xlabel, sizeof xlabel, "%s (%s)", "Sprung weight Ws",
                 u.weight.name);
        nominal_x = fq_show_weight(&u, nom.sprung_weight_n);
        break;
    }
    char title[400], vbuf[32], ylab1[64], ylab2[64];
    snprintf(title, sizeof title, "Road contact vs %s at %s %s", what_text,
             fr_fmt_sig(nom.speed_m_per_s / u.speed.factor, 3, vbuf, sizeof vbuf), u.speed.name);
    snprintf(ylab1, sizeof ylab1, "Min. dip length l (%s)", u.length.name);
    snprintf(ylab2, sizeof ylab2, "Max. dip depth d (%s)", u.short_len.name);
    fr_chart *c = fr_fig_chart_titled(req, &(fr_title){.text = title,
                                                       .vehicle = fr_vehicle_title(req->vehicle),
                                                       .vehicle_form = FR_VEHICLE_TRAIL},
                                      err);
    if (!c)
        return err->status;
    char t1[128];
    snprintf(t1, sizeof t1, "shortest dip the wheel follows: l = V \xcf\x80 sqrt(mus/k)%s",
             what == FR_CONTACT_VS_UNSPRUNG ? " (markers: the contact-table rows)" : "");
    fr_panel *p1 = fr_chart_add_panel(
        c, &(fr_panel_spec){.title = t1,
                            .x = {.label = xlabel, .grid = FR_GRID_MAJOR},
                            .y = {.label = ylab1, .include_zero = true, .grid = FR_GRID_MAJOR},
                            .legend = FR_LEGEND_NONE});
    fr_panel *p2 = fr_chart_add_panel(
        c, &(fr_panel_spec){.title = "deepest dip the wheel follows: d = (Ws + Wus)/k",
                            .share_x = true,
                            .x = {.label = xlabel, .grid = FR_GRID_MAJOR},
                            .y = {.label = ylab2, .include_zero = true, .grid = FR_GRID_MAJOR},
                            .legend = FR_LEGEND_NONE});
    fr_series_style s1 = {.color = fr_chart_palette(0)}, s2 = {.color = fr_chart_palette(1)};
    fr_panel_add_line(p1, "l_min", xs, l, DENSE, &s1);
    fr_panel_add_line(p2, "d_max", xs, d, DENSE, &s2);
    fr_series_style m1 = {.color = fr_chart_palette(0), .line = FR_LINE_NONE,
                          .marker = FR_MARKER_CIRCLE};
    fr_series_style m2 = {.color = fr_chart_palette(1), .line = FR_LINE_NONE,
                          .marker = FR_MARKER_SQUARE};
    fr_panel_add_line(p1, NULL, mx, ml, n_mk, &m1);
    fr_panel_add_line(p2, NULL, mx, md, n_mk, &m2);
    fr_series_style ref = {.line = FR_LINE_DASHED};
    char nl[64], nb[32];
    const char *xu = what == FR_CONTACT_VS_SPRING ? u.stiffness.name : u.weight.name;
    snprintf(nl, sizeof nl, "nominal %s %s", fr_fmt_sig(nominal_x, 4, nb, sizeof nb), xu);
    fr_panel_add_vline(p1, nominal_x, nl, &ref);
    fr_panel_add_vline(p2, nominal_x, NULL, &ref);
    fr_dataset_add_series(data, "l_min", xq, xsi, &FR_Q_l_min_m, lsi, DENSE);
    fr_dataset_add_series(data, "d_max", xq, xsi, &FR_Q_d_max_m, dsi, DENSE);
    add_nominal_scalars(data, &nom);
    return fr_fig_finish(c, data, chart_out, err);
}

fr_status fq_build_contact_unsprung(const fr_figure_request *req, fr_chart **chart_out,
                                    fr_dataset *data, fr_error *err)
{
    return contact_figure(req, FR_CONTACT_VS_UNSPRUNG, chart_out, data, err);
}

fr_status fq_build_contact_spring(const fr_figure_request *req, fr_chart **chart_out,
                                  fr_dataset *data, fr_error *err)
{
    return contact_figure(req, FR_CONTACT_VS_SPRING, chart_out, data, err);
}

fr_status fq_build_contact_sprung(const fr_figure_request *req, fr_chart **chart_out,
                                  fr_dataset *data, fr_error *err)
{
    return contact_figure(req, FR_CONTACT_VS_SPRUNG, chart_out, data, err);
}

fr_status fq_build_contact_table(const fr_figure_request *req, fr_chart **chart_out,
                                 fr_dataset *data, fr_error *err)
{
    (void)chart_out;
    corner cn = {0};
    fr_status gst = get_corner(req->vehicle, &cn, err);
    if (gst != FR_OK)
        return gst;
    fq_units u = fq_units_of(req->vehicle);
    double chg[FR_SWEEP_MAX_VALUES];
    size_t n = fq_study_list(req->vehicle, "study.unsprung_changes", chg, FR_SWEEP_MAX_VALUES);
    /* SI columns; the report shows them in the vehicle's display units. */
    const char *headers[9] = {"Ws", "Wus", "Wus change", "k", "ds", "fn", "T",
                              "l, shortest road wavelength", "d, deepest dip followed"};
    size_t t;
    char vbuf[32], title[160];
    snprintf(title, sizeof title,
             "Road contact parameters as unsprung weight varies, at %s %s",
             fr_fmt_sig(cn.v_m_per_s / u.speed.factor, 3, vbuf, sizeof vbuf), u.speed.name);
    static const fr_quantity *const cols[9] = {
        &FR_Q_sprung_weight_n,     &FR_Q_unsprung_weight_n, &FR_Q_unsprung_change_pct,
        &FR_Q_spring_rate_n_per_m, &FR_Q_static_deflection_m, &FR_Q_sprung_freq_hz,
        &FR_Q_contact_period_s,    &FR_Q_l_min_m,            &FR_Q_d_max_m};
    if (fr_dataset_add_table_of(data, "contact_table", title, 9, headers, cols, &t) != FR_OK)
        return fr_fig_finish_table(data, err);
    for (size_t i = 0; i < n; i++) {
        fr_contact_row r;
        if (!(chg[i] > -1.0))
            return fr_error_set(err, FR_ERR_INPUT,
                                "contact-table: an unsprung change of %g%% leaves no wheel",
                                chg[i] * 100);
        if (fr_contact_compute(cn.ws_n, cn.wus_n * (1.0 + chg[i]), cn.k_n_per_m, cn.v_m_per_s,
                               FR_G_M_PER_S2, &r, err) != FR_OK)
            return err->status;
        fr_dataset_table_number_sig(data, t, r.sprung_weight_n, 6);
        fr_dataset_table_number_sig(data, t, r.unsprung_weight_n, 6);
        fr_dataset_table_number_sig(data, t, chg[i] * 100.0, 6);
        fr_dataset_table_number_sig(data, t, r.spring_rate_n_per_m, 6);
        fr_dataset_table_number_sig(data, t, r.static_deflection_m, 6);
        fr_dataset_table_number_sig(data, t, r.sprung_freq_hz, 6);
        fr_dataset_table_number_sig(data, t, r.sprung_period_s, 6);
        fr_dataset_table_number_sig(data, t, r.l_min_m, 6);
        fr_dataset_table_number_sig(data, t, r.d_max_m, 6);
        fr_dataset_add_member(data, &FR_Q_l_min_m, (int)i + 1, r.l_min_m, NULL);
        fr_dataset_add_member(data, &FR_Q_d_max_m, (int)i + 1, r.d_max_m, NULL);
    }
    fr_dataset_add_scalar(data, &FR_Q_speed_m_per_s, cn.v_m_per_s, "study speed");
    fr_dataset_add_note_as(data, FR_NOTE_METHOD, "gravity",
                        "standard g = 9.80665 m/s^2; slide 28 used g = 386.4 in/s^2, "
                        "hence its fn = 86.04 cpm where standard g gives 86.01");
    return fr_fig_finish_table(data, err);
}
