/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Gain figures: the three gains of one quarter car, and the road-gain families of slides 53-61. */
#include <math.h>
#include <stdio.h>

#include "fig_common.h"
#include "fig_quarter.h"
#include "flatride/quarter.h"
#include "flatride/transmissibility.h"

#define ZETA "\xce\xb6" /* U+03B6 */
#define MU "\xce\xbc"   /* U+03BC */

static void add_freq_scalars(fr_dataset *data, const fr_quarter_freqs *f)
{
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_simple_hz, f->sprung_simple_hz, "sqrt(ks/ms)/2pi");
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_exact_hz, f->sprung_eigen_hz, "2-DOF eigenfrequency (= the x-factor value)");
    fr_dataset_add_scalar(data, &FR_Q_hop_freq_exact_hz, f->hop_eigen_hz, "2-DOF wheel-hop eigenfrequency");
}

/* Phase unwrapped along the sweep so the curve is continuous, in degrees. */
static void unwrap_deg(const double *rad, size_t n, double *deg)
{
    double offset = 0.0;
    for (size_t i = 0; i < n; i++) {
        if (i > 0) {
            double d = rad[i] - rad[i - 1];
            if (d > M_PI)
                offset -= 2.0 * M_PI;
            else if (d < -M_PI)
                offset += 2.0 * M_PI;
        }
        deg[i] = (rad[i] + offset) * 180.0 / M_PI;
    }
}

fr_status fq_build_gain(const fr_figure_request *req, fr_chart **chart_out,
                        fr_dataset *data, fr_error *err)
{
    fr_quarter_car q;
    fr_quarter_freqs fr;
    if (fq_quarter(req->vehicle, &q, err) != FR_OK ||
        fr_quarter_frequencies(&q, &fr, err) != FR_OK)
        return err->status;
    enum { N = FQ_GAIN_POINTS };
    double f[N], lo, hi;
    const double marks[2] = {fr.sprung_eigen_hz, fr.hop_eigen_hz};
    fq_gain_grid_covering(req->vehicle, marks, 2, f, &lo, &hi);
    static const char *const names[3] = {"road gain |zs/zr|", "axle gain |ms\xc2\xb7" "as/Fus|",
                                         "body gain |ms\xc2\xb7" "as/Fs|"};
    static const fr_quantity *const gains[3] = {&FR_Q_road_gain, &FR_Q_axle_gain, &FR_Q_body_gain};
    static const fr_quantity *const phases[3] = {&FR_Q_road_phase_rad, &FR_Q_axle_phase_rad,
                                                 &FR_Q_body_phase_rad};
    double g[3][N], ph[3][N], rad[3][N];
    fr_gain pt;
    for (size_t i = 0; i < N; i++) {
        pt = fr_quarter_gain_at(&q, f[i]);
        g[0][i] = pt.road;
        g[1][i] = pt.axle;
        g[2][i] = pt.body;
        rad[0][i] = pt.road_phase_rad;
        rad[1][i] = pt.axle_phase_rad;
        rad[2][i] = pt.body_phase_rad;
    }
    for (int k = 0; k < 3; k++)
        unwrap_deg(rad[k], N, ph[k]);

    char detail[64], buf[3][32];
    snprintf(detail, sizeof detail, " (" ZETA " = %s)",
             fr_fmt_sig(fr_quarter_damping_ratio(&q), 2, buf[0], 32));
    fr_chart *c = fr_fig_chart_titled(req, &(fr_title){.text = "Quarter-car transmissibility",
                                                       .vehicle = fr_vehicle_title(req->vehicle),
                                                       .vehicle_form = FR_VEHICLE_TRAIL,
                                                       .detail = detail},
                                      err);
    if (!c)
        return err->status;
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){.height_weight = 2.0,
                            .x = {.label = "Frequency (Hz)", .scale = FR_SCALE_LOG10, .min = lo,
                                  .max = hi, .grid = FR_GRID_MAJOR_MINOR},
                            .y = {.label = "Gain (-)", .include_zero = true,
                                  .grid = FR_GRID_MAJOR},
                            .legend = FR_LEGEND_TOP_LEFT});
    fr_panel *pp = fr_chart_add_panel(
        c, &(fr_panel_spec){.share_x = true,
                            .x = {.label = "Frequency (Hz)", .scale = FR_SCALE_LOG10, .min = lo,
                                  .max = hi, .grid = FR_GRID_MAJOR_MINOR},
                            .y = {.label = "Phase (deg)", .tick_step = 90.0,
                                  .grid = FR_GRID_MAJOR},
                            .legend = FR_LEGEND_NONE});
    for (int k = 0; k < 3; k++) {
        fr_series_style st = {.color = fr_chart_palette((size_t)k)};
        fr_panel_add_line(p, names[k], f, g[k], N, &st);
        /* the y label says gain, the ratio is in the long form */
        static const char *const brief[3] = {"road", "axle", "body"};
        fr_panel_set_label_opts(p, &(fr_label_opts){.short_text = brief[k]});
        fr_panel_add_line(pp, NULL, f, ph[k], N, &st);
        fr_dataset_add_series(data, names[k], &FR_Q_frequency_hz, f, gains[k], g[k], N);
    }
    for (int k = 0; k < 3; k++) {
        /* every export is SI: the unwrapped phase in radians (the chart reads degrees) */
        for (size_t i = 0; i < N; i++)
            rad[k][i] = ph[k][i] * M_PI / 180.0;
        fr_dataset_add_series(data, phases[k]->stem, &FR_Q_frequency_hz, f, phases[k], rad[k],
                              N);
    }
    fr_series_style ref = {.line = FR_LINE_DASHED};
    char lab[64];
    if (fr.sprung_eigen_hz >= lo && fr.sprung_eigen_hz <= hi) {
        snprintf(lab, sizeof lab, "fs = %s Hz", fr_fmt_sig(fr.sprung_eigen_hz, 3, buf[1], 32));
        fr_panel_add_vline(p, fr.sprung_eigen_hz, lab, &ref);
        fr_panel_add_vline(pp, fr.sprung_eigen_hz, NULL, &ref);
    }
    if (fr.hop_eigen_hz >= lo && fr.hop_eigen_hz <= hi) {
        snprintf(lab, sizeof lab, "fus = %s Hz", fr_fmt_sig(fr.hop_eigen_hz, 3, buf[2], 32));
        fr_panel_add_vline(p, fr.hop_eigen_hz, lab, &ref);
        fr_panel_add_vline(pp, fr.hop_eigen_hz, NULL, &ref);
    }
    add_freq_scalars(data, &fr);
    fr_dataset_add_scalar(data, &FR_Q_damping_ratio, fr_quarter_damping_ratio(&q), "cs / 2 sqrt(ks ms)");
    double pk_hz = 0, pk = 0;
    if (fr_quarter_road_gain_peak(&q, lo, hi, &pk_hz, &pk, NULL) == FR_OK) {
        /* an undamped car's peak is unbounded: null (empty in CSV) with the reason, never the
         * largest value the frequency grid happened to reach */
        char why[200] = "";
        if (isinf(pk))
            snprintf(why, sizeof why,
                     "unbounded: no damper (cs = ct = 0), the road gain is infinite at the "
                     "natural frequency %s Hz",
                     fr_fmt_sig(pk_hz, 4, buf[1], 32));
        fr_dataset_add_scalar(data, &FR_Q_road_gain_peak, pk, why[0] ? why : "largest road gain in the band");
        fr_dataset_add_scalar(data, &FR_Q_road_gain_peak_freq_hz, pk_hz, why[0] ? "the natural frequency where the gain is infinite" : NULL);
        if (why[0])
            fr_dataset_add_note(data, "road_gain_peak_unbounded", why);
    }
    return fr_fig_finish(c, data, chart_out, err);
}

/* ---- families ---- */

typedef struct family {
    const char *title;       /* chart title */
    fr_quarter_param param;
    const char *list_key;    /* study list giving the values */
    bool log_y;
    const fr_quantity *value; /* the swept values' quantity (its members: one per curve) */
} family;

/* Legend text for one curve. */
typedef void (*label_fn)(const fq_units *u, const fr_quarter_car *base, double raw,
                         char *buf, size_t size);

/* Curves of the road gain for each value; the 2-DOF natural frequencies of each curve are
 * marked on it. values[] are the swept parameter in fr_quarter_vary's meaning. */
static fr_status family_figure(const fr_figure_request *req, const family *fam,
                               const double *values, const double *raw, size_t nv,
                               label_fn label, fr_chart **chart_out, fr_dataset *data,
                               fr_error *err)
{
    fr_quarter_car base;
    fr_quarter_freqs bf;
    if (fq_quarter(req->vehicle, &base, err) != FR_OK ||
        fr_quarter_frequencies(&base, &bf, err) != FR_OK)
        return err->status;
    if (nv == 0)
        return fr_error_set(err, FR_ERR_INPUT, "%s: the study list %s is empty", fam->title,
                            fam->list_key);
    enum { N = FQ_GAIN_POINTS };
    /* every curve's natural frequencies first: the axis covers all the markers */
    double marks[2 * FR_SWEEP_MAX_VALUES];
    size_t n_marks = 0;
    for (size_t k = 0; k < nv && n_marks + 2 <= sizeof marks / sizeof marks[0]; k++) {
        fr_quarter_car q = fr_quarter_vary(&base, fam->param, values[k]);
        fr_quarter_freqs qf;
        fr_error ignored = {0};
        if (fr_quarter_validate(&q, &ignored) == FR_OK &&
            fr_quarter_frequencies(&q, &qf, &ignored) == FR_OK) {
            marks[n_marks++] = qf.sprung_eigen_hz;
            marks[n_marks++] = qf.hop_eigen_hz;
        }
    }
    double f[N], lo, hi, g[N];
    fq_gain_grid_covering(req->vehicle, marks, n_marks, f, &lo, &hi);
    fq_units u = fq_units_of(req->vehicle);
    fr_chart *c = fr_fig_chart_titled(req, &(fr_title){.text = fam->title,
                                                       .vehicle = fr_vehicle_title(req->vehicle),
                                                       .vehicle_form = FR_VEHICLE_TRAIL},
                                      err);
    if (!c)
        return err->status;
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){
               .title = "markers: the 2-DOF natural frequencies of each curve",
               .x = {.label = "Frequency (Hz)", .scale = FR_SCALE_LOG10, .min = lo, .max = hi,
                     .grid = FR_GRID_MAJOR_MINOR},
               .y = {.label = "Road gain |zs/zr| (-)",
                     .scale = fam->log_y ? FR_SCALE_LOG10 : FR_SCALE_LINEAR,
                     .include_zero = !fam->log_y,
                     .grid = fam->log_y ? FR_GRID_MAJOR_MINOR : FR_GRID_MAJOR},
               .legend = FR_LEGEND_TOP_RIGHT});
    for (size_t k = 0; k < nv; k++) {
        fr_quarter_car q = fr_quarter_vary(&base, fam->param, values[k]);
        fr_quarter_freqs qf;
        if (fr_quarter_validate(&q, err) != FR_OK ||
            fr_quarter_gain_magnitudes(&q, f, N, g, NULL, NULL, err) != FR_OK ||
            fr_quarter_frequencies(&q, &qf, err) != FR_OK) {
            fr_chart_destroy(c);
            fr_error_prefix(err, "%s", fam->title);
            return err->status;
        }
        char lab[64];
        label(&u, &base, raw[k], lab, sizeof lab);
        /* past the palette's 8 colours the curves repeat them dashed */
        fr_series_style st = {.color = fr_chart_palette(k),
                              .line = k >= FR_PALETTE_SIZE ? FR_LINE_DASHED : FR_LINE_SOLID};
        fr_panel_add_line(p, lab, f, g, N, &st);
        fr_dataset_add_series(data, lab, &FR_Q_frequency_hz, f, &FR_Q_road_gain, g, N);
        /* the curve's own natural frequencies, as markers on it */
        fr_series_style mk = {.color = fr_chart_palette(k), .marker = FR_MARKER_CIRCLE,
                              .marker_size_px = 11};
        const double fn[2] = {qf.sprung_eigen_hz, qf.hop_eigen_hz};
        for (int m = 0; m < 2; m++)
            if (fn[m] >= lo && fn[m] <= hi)
                fr_panel_add_point(p, fn[m], fr_quarter_gain_at(&q, fn[m]).road, NULL, &mk);
        const int curve = (int)k + 1;
        fr_dataset_add_member(data, fam->value, curve, raw[k], lab);
        fr_dataset_add_member(data, &FR_Q_sprung_freq_exact_hz, curve, qf.sprung_eigen_hz, lab);
        fr_dataset_add_member(data, &FR_Q_hop_freq_exact_hz, curve, qf.hop_eigen_hz, lab);
    }
    fr_dataset_add_note_as(data, FR_NOTE_METHOD,
                           "marked_points", "2-DOF natural frequencies of each curve");
    return fr_fig_finish(c, data, chart_out, err);
}

static void label_unsprung(const fq_units *u, const fr_quarter_car *b, double raw, char *buf,
                           size_t size)
{
    char n[32];
    double mus = b->unsprung_mass_kg * (1.0 + raw);
    /* the course speaks of the unsprung weight in pounds, SI texts of the mass */
    if (u->imperial)
        snprintf(buf, size, "Wus = %s %s",
                 fr_fmt_sig(fq_show_weight(u, mus * FR_G_M_PER_S2), 3, n, sizeof n),
                 u->weight.name);
    else
        snprintf(buf, size, "mus = %s %s", fr_fmt_sig(mus / u->mass.factor, 3, n, sizeof n),
                 u->mass.name);
}

fr_status fq_build_gain_unsprung(const fr_figure_request *req, fr_chart **chart_out,
                                 fr_dataset *data, fr_error *err)
{
    double raw[FR_SWEEP_MAX_VALUES], val[FR_SWEEP_MAX_VALUES];
    size_t n = fq_study_list(req->vehicle, "study.unsprung_gain_changes", raw, FR_SWEEP_MAX_VALUES);
    fr_quarter_car b;
    if (fq_quarter(req->vehicle, &b, err) != FR_OK)
        return err->status;
    for (size_t i = 0; i < n; i++) {
        if (!(raw[i] > -1.0))
            return fr_error_set(err, FR_ERR_INPUT,
                                "gain-unsprung: an unsprung change of %g%% leaves no wheel",
                                raw[i] * 100);
        val[i] = b.unsprung_mass_kg * (1.0 + raw[i]);
    }
    const family fam = {"Road gain vs unsprung mass", FR_PARAM_UNSPRUNG_MASS,
                        "study.unsprung_gain_changes", false, &FR_Q_unsprung_change};
    return family_figure(req, &fam, val, raw, n, label_unsprung, chart_out, data, err);
}

static void label_ratio(const char *sym, double raw, char *buf, size_t size)
{
    char n[32];
    snprintf(buf, size, "%s = %s", sym, fr_fmt_sig(raw, 3, n, sizeof n));
}

static void label_mu(const fq_units *u, const fr_quarter_car *b, double raw, char *buf, size_t sz)
{
    (void)u;
    (void)b;
    label_ratio(MU " = mus/ms", raw, buf, sz);
}

fr_status fq_build_gain_mass_ratio(const fr_figure_request *req, fr_chart **chart_out,
                                   fr_dataset *data, fr_error *err)
{
    double raw[FR_SWEEP_MAX_VALUES];
    size_t n = fq_study_list(req->vehicle, "study.mass_ratios", raw, FR_SWEEP_MAX_VALUES);
    const family fam = {"Road gain vs mass ratio", FR_PARAM_MASS_RATIO, "study.mass_ratios", true, &FR_Q_mass_ratio};
    return family_figure(req, &fam, raw, raw, n, label_mu, chart_out, data, err);
}

static void label_kt(const fq_units *u, const fr_quarter_car *b, double raw, char *buf, size_t sz)
{
    (void)u;
    (void)b;
    label_ratio("kt/ks", raw, buf, sz);
}

fr_status fq_build_gain_spring_ratio(const fr_figure_request *req, fr_chart **chart_out,
                                     fr_dataset *data, fr_error *err)
{
    double raw[FR_SWEEP_MAX_VALUES];
    size_t n = fq_study_list(req->vehicle, "study.spring_ratios", raw, FR_SWEEP_MAX_VALUES);
    const family fam = {"Road gain vs spring ratio", FR_PARAM_SPRING_RATIO,
                        "study.spring_ratios", false, &FR_Q_spring_ratio};
    return family_figure(req, &fam, raw, raw, n, label_kt, chart_out, data, err);
}

static void label_zeta(const fq_units *u, const fr_quarter_car *b, double raw, char *buf,
                       size_t sz)
{
    (void)u;
    (void)b;
    label_ratio(ZETA, raw, buf, sz);
}

fr_status fq_build_gain_damping(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err)
{
    double raw[FR_SWEEP_MAX_VALUES];
    size_t n = fq_study_list(req->vehicle, "study.damping_ratios", raw, FR_SWEEP_MAX_VALUES);
    const family fam = {"Road gain vs damping ratio", FR_PARAM_DAMPING_RATIO,
                        "study.damping_ratios", false, &FR_Q_damping_ratio};
    return family_figure(req, &fam, raw, raw, n, label_zeta, chart_out, data, err);
}

static void label_ct(const fq_units *u, const fr_quarter_car *b, double raw, char *buf,
                     size_t sz)
{
    (void)u;
    (void)b;
    char n[32];
    if (raw == 0.0)
        snprintf(buf, sz, "ct = 0");
    else
        snprintf(buf, sz, "ct = %s cs", fr_fmt_sig(raw, 3, n, sizeof n));
}

fr_status fq_build_gain_tire_damping(const fr_figure_request *req, fr_chart **chart_out,
                                     fr_dataset *data, fr_error *err)
{
    double raw[FR_SWEEP_MAX_VALUES];
    size_t n = fq_study_list(req->vehicle, "study.tire_damping_ratios", raw, FR_SWEEP_MAX_VALUES);
    const family fam = {"Road gain vs tire damping", FR_PARAM_TIRE_DAMPING,
                        "study.tire_damping_ratios", true, &FR_Q_tire_damping_ratio};
    return family_figure(req, &fam, raw, raw, n, label_ct, chart_out, data, err);
}
