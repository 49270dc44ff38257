/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Road roughness figures: spatial PSDs, sprung acceleration spectra (slides 51-52), a seeded
 * random profile, and the ride-comfort table (ISO 2631-1). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fig_common.h"
#include "fig_quarter.h"
#include "flatride/display_units.h"
#include "flatride/units.h"
#include "flatride/comfort.h"
#include "flatride/quarter.h"
#include "flatride/road.h"
#include "flatride/transmissibility.h"


/* 'A'..'H': the key table's choices and default */
static int class_index(const fr_study *s)
{
    return s->road_class - 'A';
}

static fr_road_psd gillespie_of(const fr_study *s)
{
    fr_road_psd r = fr_road_gillespie_ft(s->road_smooth ? FR_GILLESPIE_G0_SMOOTH_FT
                                                        : FR_GILLESPIE_G0_ROUGH_FT,
                                         FR_GILLESPIE_NU0_PER_FT);
    if (s->road_nu0_cycle_per_m > 0)
        r.nu0_cycles_per_m = s->road_nu0_cycle_per_m;
    return r;
}

fr_status fq_build_road_psd(const fr_figure_request *req, fr_chart **chart_out,
                            fr_dataset *data, fr_error *err)
{
    fr_study s;
    fr_vehicle_study(req->vehicle, &s);
    const int cls = class_index(&s);
    enum { N = 400 };
    double n[N], y[N], n_shown[N], y_shown[N];
    fr_logspace(0.01, 10.0, N, n);
    /* drawn in the document's units (the data stay SI): cycle/ft and ft^2/(cycle/ft) in an
     * imperial one, as Gillespie writes them */
    const fr_unit_system sys = fr_vehicle_unit_system(req->vehicle);
    const fr_display_unit *un = fr_display_unit_of(sys, FR_KIND_WAVENUMBER, FR_SCALE_PART);
    const fr_display_unit *ug = fr_display_unit_of(sys, FR_DISPLAY_ELEVATION_PSD, FR_SCALE_PART);
    const fr_display_unit *u0 = fr_display_unit_of(sys, FR_DISPLAY_SLOPE_PSD, FR_SCALE_PART);
    for (int i = 0; i < N; i++)
        n_shown[i] = fr_display_from_si(un, n[i]);
    char xlab[64], ylab[64];
    snprintf(xlab, sizeof xlab, "Wavenumber n (%s)", un->text);
    snprintf(ylab, sizeof ylab, "Elevation PSD Gd (%s)", ug->text);
    fr_chart *c = fr_fig_chart(req, "Road roughness: elevation PSD", err);
    if (!c)
        return err->status;
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){
               .x = {.label = xlab, .scale = FR_SCALE_LOG10, .min = n_shown[0],
                     .max = n_shown[N - 1], .grid = FR_GRID_MAJOR_MINOR},
               .y = {.label = ylab, .scale = FR_SCALE_LOG10,
                     .min = fr_display_from_si(ug, 1e-9), .max = fr_display_from_si(ug, 1.0),
                     .grid = FR_GRID_MAJOR},
               .legend = FR_LEGEND_BOTTOM_LEFT});
    for (int k = 0; k < FR_ISO8608_CLASS_COUNT; k++) {
        fr_road_psd r = fr_road_iso8608(k);
        for (int i = 0; i < N; i++) {
            y[i] = fr_road_psd_spatial(&r, n[i]);
            y_shown[i] = fr_display_from_si(ug, y[i]);
        }
        char lab[48], key[48];
        snprintf(lab, sizeof lab, "ISO %c%s", 'A' + k, k == cls ? " (study)" : "");
        fr_series_style st = {.color = fr_chart_palette((size_t)k),
                              .width_lpx = k == cls ? 5.0f : 2.5f};
        fr_panel_add_line(p, lab, n_shown, y_shown, N, &st);
        if (k == cls) /* the classes are every car's; what two cars compare is their study's */
            fr_panel_mark_compared(p);
        fr_dataset_add_series(data, lab, &FR_Q_wavenumber_cycle_per_m, n, &FR_Q_elevation_psd_m3, y, N);
        char cls_name[16];
        snprintf(cls_name, sizeof cls_name, "ISO class %c", 'A' + k);
        snprintf(key, sizeof key, "iso_%c_gd_n0_m3", 'a' + k);
        fr_dataset_add_member_key(data, &FR_Q_iso_gd_n0_m3, key, cls_name,
                                  fr_iso8608_gd_n0_m3(k), "Gd(n0)");
        snprintf(key, sizeof key, "iso_%c_phi_omega0_m3", 'a' + k);
        fr_dataset_add_member_key(data, &FR_Q_iso_phi_omega0_m3, key, cls_name,
                                  fr_iso8608_phi_omega0_m3(k), "Phi(1 rad/m)");
    }
    /* the data's series names are stable ids; the legend gives G0 in the document's unit */
    static const char *const names[2] = {"gillespie_rough", "gillespie_smooth"};
    static const char *const words[2] = {"rough", "smooth"};
    for (int g = 0; g < 2; g++) {
        fr_study t = s;
        t.road_smooth = g == 1;
        fr_road_psd r = gillespie_of(&t);
        for (int i = 0; i < N; i++) {
            y[i] = fr_road_psd_spatial(&r, n[i]);
            y_shown[i] = fr_display_from_si(ug, y[i]);
        }
        char g0[48], legend[96];
        fr_display_format(u0, r.g0_m_per_cycle, 3, g0, sizeof g0);
        snprintf(legend, sizeof legend, "Gillespie %s (G0 %s)", words[g], g0);
        fr_series_style st = {.color = {40, 40, 40, 255},
                              .line = g ? FR_LINE_DOTTED : FR_LINE_DASHED, .width_lpx = 3};
        fr_panel_add_line(p, legend, n_shown, y_shown, N, &st);
        /* a small figure's legend: the slope level is in the data and the long form */
        fr_panel_set_label_opts(p, &(fr_label_opts){.short_text = g ? "Gillespie smooth"
                                                                    : "Gillespie rough"});
        fr_dataset_add_series(data, names[g], &FR_Q_wavenumber_cycle_per_m, n, &FR_Q_elevation_psd_m3, y, N);
    }
    fr_series_style ref = {.line = FR_LINE_DASHED, .width_lpx = 1.5f};
    char n0[64];
    fr_display_format(un, 0.1, 3, n0, sizeof n0);
    char n0_label[96];
    snprintf(n0_label, sizeof n0_label, "n0 = %s", n0);
    fr_panel_add_vline(p, fr_display_from_si(un, 0.1), n0_label, &ref);
    fr_dataset_add_note(data, "study_road_class", (const char[2]){(char)('A' + cls), 0});
    return fr_fig_finish(c, data, chart_out, err);
}

/* Speeds of the spectra: study.speeds. */
static size_t speeds_of(const fr_vehicle *v, double *out, size_t cap)
{
    return fq_study_list(v, "study.speeds", out, cap);
}

fr_status fq_build_accel_psd(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err)
{
    fr_quarter_car q;
    fr_quarter_freqs fr;
    if (fq_quarter(req->vehicle, &q, err) != FR_OK ||
        fr_quarter_frequencies(&q, &fr, err) != FR_OK)
        return err->status;
    fr_study s;
    fr_vehicle_study(req->vehicle, &s);
    fr_road_psd road = gillespie_of(&s);
    fq_units u = fq_units_of(req->vehicle);
    double v[FR_SWEEP_MAX_VALUES];
    size_t nv = speeds_of(req->vehicle, v, FR_SWEEP_MAX_VALUES);
    double band_lo, band_hi;
    char band[64], ptitle[160];
    if (fq_rms_band(req->vehicle, &band_lo, &band_hi, band, sizeof band, err) != FR_OK)
        return err->status;
    snprintf(ptitle, sizeof ptitle,
             "Gzs(f) = |H(f)|\xc2\xb2 Gzr(f); RMS over %s, ISO 2631-1 Wk weighted", band);
    enum { N = 1500 };
    double f[N], y[N], ya[N], y_shown[N], lo, hi;
    const double a_unit = u.accel.factor; /* SI per shown unit of acceleration */
    char ylab[96];
    snprintf(ylab, sizeof ylab, "Acceleration PSD ((%s)\xc2\xb2/Hz)", u.accel.name);
    lo = s.freq_min_hz; /* 0 < freq_min < freq_max: the key table's checks and defaults */
    hi = s.freq_max_hz;
    fr_linspace(lo, hi, N, f);
    char title[400];
    snprintf(title, sizeof title, "Sprung mass acceleration spectrum, Gillespie %s road",
             s.road_smooth ? "smooth" : "rough");
    fr_chart *c = fr_fig_chart_titled(req, &(fr_title){.text = title,
                                                       .vehicle = fr_vehicle_title(req->vehicle),
                                                       .vehicle_form = FR_VEHICLE_TRAIL},
                                      err);
    if (!c)
        return err->status;
    fr_panel *p = fr_chart_add_panel(
        c, &(fr_panel_spec){
               .title = ptitle,
               .x = {.label = "Frequency (Hz)", .min = 0, .max = hi, .grid = FR_GRID_MAJOR},
               .y = {.label = ylab, .include_zero = true, .grid = FR_GRID_MAJOR},
               .legend = FR_LEGEND_TOP_RIGHT});
    for (size_t k = 0; k < nv; k++) {
        for (int i = 0; i < N; i++)
            y[i] = fr_sprung_accel_psd(&q, &road, v[k], f[i]);
        fr_ride_rms rms;
        double road_rms;
        if (fr_ride_rms_band(&q, &road, v[k], band_lo, band_hi, &rms, err) != FR_OK ||
            fr_road_accel_rms_band(&road, v[k], band_lo, band_hi, &road_rms, err) != FR_OK) {
            fr_chart_destroy(c);
            return err->status;
        }
        char lab[96], b1[32], b2[32];
        snprintf(lab, sizeof lab, "V = %s %s (aw = %s %s)",
                 fr_fmt_sig(v[k] / u.speed.factor, 3, b1, sizeof b1), u.speed.name,
                 fr_fmt_sig(rms.weighted_rms_m_per_s2 / a_unit, 3, b2, sizeof b2), u.accel.name);
        fr_series_style st = {.color = fr_chart_palette(k)};
        for (int i = 0; i < N; i++)
            y_shown[i] = y[i] / (a_unit * a_unit);
        fr_panel_add_line(p, lab, f, y_shown, N, &st);
        /* the data export is SI: its labels too, whatever the document's units */
        char dlab[128], s1[32], s2[32];
        snprintf(dlab, sizeof dlab, "V = %s %s (aw = %s %s)",
                 fr_fmt_sig(v[k], 4, s1, sizeof s1), FR_Q_speed_m_per_s.si_unit,
                 fr_fmt_sig(rms.weighted_rms_m_per_s2, 3, s2, sizeof s2),
                 FR_Q_weighted_rms_accel_m_per_s2.si_unit);
        fr_dataset_add_series(data, dlab, &FR_Q_frequency_hz, f, &FR_Q_sprung_accel_psd_m2_per_s3, y, N);
        /* the road's own acceleration spectrum at this speed (data only: it rises as f^2 and
         * would flatten the sprung curves on a shared axis) */
        for (int i = 0; i < N; i++)
            ya[i] = fr_road_accel_psd(&road, v[k], f[i]);
        char rlab[112];
        snprintf(rlab, sizeof rlab, "road input at V = %s %s",
                 fr_fmt_sig(v[k], 4, b1, sizeof b1), FR_Q_speed_m_per_s.si_unit);
        fr_dataset_add_series(data, rlab, &FR_Q_frequency_hz, f, &FR_Q_road_accel_psd_m2_per_s3, ya, N);
        const int curve = (int)k + 1;
        fr_dataset_add_member(data, &FR_Q_speed_m_per_s, curve, v[k], NULL);
        fr_dataset_add_member(data, &FR_Q_rms_accel_m_per_s2, curve, rms.rms_m_per_s2, band);
        fr_dataset_add_member(data, &FR_Q_weighted_rms_accel_m_per_s2, curve,
                              rms.weighted_rms_m_per_s2, "ISO 2631-1 Wk");
        fr_dataset_add_member(data, &FR_Q_road_accel_rms_m_per_s2, curve, road_rms,
                              "road input acceleration, band");
    }
    fr_series_style ref = {.line = FR_LINE_DASHED};
    char lab[48], b[32];
    snprintf(lab, sizeof lab, "fs = %s Hz", fr_fmt_sig(fr.sprung_eigen_hz, 3, b, sizeof b));
    fr_panel_add_vline(p, fr.sprung_eigen_hz, lab, &ref);
    if (fr.hop_eigen_hz < hi) {
        snprintf(lab, sizeof lab, "fus = %s Hz", fr_fmt_sig(fr.hop_eigen_hz, 3, b, sizeof b));
        fr_panel_add_vline(p, fr.hop_eigen_hz, lab, &ref);
    }
    fr_dataset_add_scalar(data, &FR_Q_sprung_freq_exact_hz, fr.sprung_eigen_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_hop_freq_exact_hz, fr.hop_eigen_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_road_g0_m_per_cycle, road.g0_m_per_cycle, "Gillespie slope PSD level");
    fr_dataset_add_scalar(data, &FR_Q_road_nu0_cycle_per_m, road.nu0_cycles_per_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_rms_band_low_hz, band_lo, "study.rms_band");
    fr_dataset_add_scalar(data, &FR_Q_rms_band_high_hz, band_hi, "study.rms_band");
    return fr_fig_finish(c, data, chart_out, err);
}

static size_t next_pow2(size_t n)
{
    size_t p = 16;
    while (p < n && p < ((size_t)1 << 24))
        p <<= 1;
    return p;
}

fr_status fq_build_road_profile(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err)
{
    fr_study s;
    fr_vehicle_study(req->vehicle, &s);
    const int cls = class_index(&s);
    fq_units u = fq_units_of(req->vehicle);
    const double length = s.road_length_m; /* > 0: the key table's check and default */
    if (length > 1e5)
        return fr_error_set(err, FR_ERR_LIMIT, "road-profile: study.road_length %g m is above "
                                               "100 km", length);
    const size_t n = next_pow2((size_t)ceil(length / 0.05));
    const double dx = length / (double)n;
    char roadname[48];
    fr_profile_spec sp = {fr_fig_study_road(req->vehicle, roadname, sizeof roadname), dx,
                          (unsigned long)s.seed, 0.0, 0.0};
    sp.n_min_cycles_per_m = fmax(1.0 / length, 0.011);
    sp.n_max_cycles_per_m = fmin(0.5 / dx, 2.83);
    double *z = malloc(n * sizeof *z), *x = malloc(n * sizeof *x),
           *zs = malloc(n * sizeof *zs), *xs = malloc(n * sizeof *xs);
    enum { SEG = 512 };
    double psd[SEG / 2 + 1], nk[SEG / 2], est[SEG / 2], tgt[SEG / 2];
    fr_chart *c = NULL;
    fr_status st = FR_OK;
    if (!z || !x || !zs || !xs) {
        st = fr_error_set(err, FR_ERR_NOMEM, "road-profile: out of memory");
        goto done;
    }
    if ((st = fr_road_profile(&sp, n, z, err)) != FR_OK ||
        (st = fr_psd_welch(z, n, 1.0 / dx, SEG, psd, err)) != FR_OK)
        goto done;
    double ss = 0;
    for (size_t i = 0; i < n; i++) {
        x[i] = (double)i * dx;
        xs[i] = x[i] / u.length.factor;
        zs[i] = z[i] / u.short_len.factor;
        ss += z[i] * z[i];
    }
    size_t m = 0;
    for (size_t k = 1; k < SEG / 2; k++) {
        double nn = (double)k / (SEG * dx);
        if (nn < sp.n_min_cycles_per_m || nn > sp.n_max_cycles_per_m)
            continue;
        nk[m] = nn;
        est[m] = psd[k];
        tgt[m] = fr_road_psd_spatial(&sp.psd, nn);
        m++;
    }
    char title[400], ylab[64], xlab[64];
    snprintf(title, sizeof title, "Random road profile, %s, seed %llu", roadname,
             (unsigned long long)s.seed);
    snprintf(ylab, sizeof ylab, "Elevation (%s)", u.short_len.name);
    snprintf(xlab, sizeof xlab, "Distance (%s)", u.length.name);
    c = fr_fig_chart(req, title, err);
    if (!c) {
        st = err->status;
        goto done;
    }
    fr_panel *p1 = fr_chart_add_panel(
        c, &(fr_panel_spec){.height_weight = 1.2,
                            .x = {.label = xlab, .min = 0, .max = length / u.length.factor,
                                  .grid = FR_GRID_MAJOR},
                            .y = {.label = ylab, .grid = FR_GRID_MAJOR},
                            .legend = FR_LEGEND_NONE});
    /* the spectrum drawn in the document's units (its data stay SI) */
    const fr_unit_system sys = fr_vehicle_unit_system(req->vehicle);
    const fr_display_unit *un = fr_display_unit_of(sys, FR_KIND_WAVENUMBER, FR_SCALE_PART);
    const fr_display_unit *ug = fr_display_unit_of(sys, FR_DISPLAY_ELEVATION_PSD, FR_SCALE_PART);
    char nlab[64], glab[64];
    snprintf(nlab, sizeof nlab, "Wavenumber n (%s)", un->text);
    snprintf(glab, sizeof glab, "Elevation PSD Gd (%s)", ug->text);
    double nk_shown[SEG / 2], est_shown[SEG / 2], tgt_shown[SEG / 2];
    for (size_t k = 0; k < m; k++) {
        nk_shown[k] = fr_display_from_si(un, nk[k]);
        est_shown[k] = fr_display_from_si(ug, est[k]);
        tgt_shown[k] = fr_display_from_si(ug, tgt[k]);
    }
    fr_panel *p2 = fr_chart_add_panel(
        c, &(fr_panel_spec){.title = "PSD of the profile (Welch, Hann, 50% overlap) vs the class",
                            .x = {.label = nlab, .scale = FR_SCALE_LOG10,
                                  .grid = FR_GRID_MAJOR_MINOR},
                            .y = {.label = glab, .scale = FR_SCALE_LOG10, .grid = FR_GRID_MAJOR},
                            .legend = FR_LEGEND_TOP_RIGHT});
    fr_series_style s0 = {.color = fr_chart_palette(0), .width_lpx = 1.5f};
    fr_panel_add_line(p1, "profile", xs, zs, n, &s0);
    fr_series_style s1 = {.color = fr_chart_palette(1), .marker = FR_MARKER_CIRCLE,
                          .marker_size_px = 7, .line = FR_LINE_NONE};
    fr_series_style s2 = {.color = {40, 40, 40, 255}, .line = FR_LINE_DASHED};
    char lab[48];
    snprintf(lab, sizeof lab, "ISO class %c", 'A' + cls);
    if (m > 0) {
        fr_panel_add_line(p2, "estimated from the profile", nk_shown, est_shown, m, &s1);
        fr_panel_add_line(p2, lab, nk_shown, tgt_shown, m, &s2);
        fr_dataset_add_series(data, "estimated_psd", &FR_Q_wavenumber_cycle_per_m, nk, &FR_Q_elevation_psd_m3, est, m);
        fr_dataset_add_series(data, "class_psd", &FR_Q_wavenumber_cycle_per_m, nk, &FR_Q_elevation_psd_m3, tgt, m);
    }
    fr_dataset_add_series(data, "profile", &FR_Q_distance_m, x, &FR_Q_elevation_m, z, n);
    fr_dataset_add_scalar(data, &FR_Q_rms_elevation_m, sqrt(ss / (double)n), NULL);
    fr_dataset_add_scalar(data, &FR_Q_length_m, length, NULL);
    fr_dataset_add_scalar(data, &FR_Q_spacing_m, dx, NULL);
    fr_dataset_add_scalar(data, &FR_Q_seed, (double)s.seed, "gsl_rng_mt19937 seed");
    fr_dataset_add_scalar(data, &FR_Q_gd_n0_m3, sp.psd.gd_n0_m3, "class Gd at road_ref_wavenumber (ISO: 0.1 cycle/m)");
    fr_fig_study_road_data(&sp.psd, roadname, data);
    st = fr_fig_finish(c, data, chart_out, err);
    c = NULL;
done:
    fr_chart_destroy(c);
    free(z);
    free(x);
    free(zs);
    free(xs);
    return st;
}

fr_status fq_build_ride_comfort(const fr_figure_request *req, fr_chart **chart_out,
                                fr_dataset *data, fr_error *err)
{
    (void)chart_out;
    fr_quarter_car q;
    if (fq_quarter(req->vehicle, &q, err) != FR_OK)
        return err->status;
    fr_study s;
    fr_vehicle_study(req->vehicle, &s);
    double v[FR_SWEEP_MAX_VALUES];
    size_t nv = speeds_of(req->vehicle, v, FR_SWEEP_MAX_VALUES);
    fr_road_psd roads[2];
    char roadname[2][48];
    roads[0] = fr_fig_study_road(req->vehicle, roadname[0], sizeof roadname[0]);
    roads[1] = gillespie_of(&s);
    snprintf(roadname[1], 48, "Gillespie %s", s.road_smooth ? "smooth" : "rough");
    /* SI columns; the report shows them in the vehicle's display units. */
    const char *headers[5] = {"speed", "road", "RMS a", "Wk-weighted aw", "ISO 2631-1 comfort"};
    double band_lo, band_hi;
    char band[64], title[128];
    if (fq_rms_band(req->vehicle, &band_lo, &band_hi, band, sizeof band, err) != FR_OK)
        return err->status;
    snprintf(title, sizeof title, "Sprung mass RMS acceleration over %s and comfort", band);
    size_t t;
    static const fr_quantity *const cols[5] = {&FR_Q_speed_m_per_s, NULL, &FR_Q_rms_accel_m_per_s2,
                                               &FR_Q_weighted_rms_accel_m_per_s2, NULL};
    if (fr_dataset_add_table_of(data, "ride_comfort", title, 5, headers, cols, &t) != FR_OK)
        return fr_fig_finish_table(data, err);
    for (int r = 0; r < 2; r++)
        for (size_t k = 0; k < nv; k++) {
            fr_ride_rms rms;
            if (fr_ride_rms_band(&q, &roads[r], v[k], band_lo, band_hi, &rms, err) != FR_OK)
                return err->status;
            fr_dataset_table_number_sig(data, t, v[k], 6);
            fr_dataset_table_text(data, t, roadname[r]);
            fr_dataset_table_number_sig(data, t, rms.rms_m_per_s2, 6);
            fr_dataset_table_number_sig(data, t, rms.weighted_rms_m_per_s2, 6);
            const char *verdict = fr_comfort_verdict(rms.weighted_rms_m_per_s2);
            fr_dataset_table_text(data, t, verdict);
            char key[64];
            char what[128];
            fr_fig_at_speed(roadname[r], k, v[k], what, sizeof what);
            fr_dataset_add_member(data, r ? &FR_Q_gillespie_weighted_rms_m_per_s2
                                          : &FR_Q_iso_weighted_rms_m_per_s2,
                                  (int)k + 1, rms.weighted_rms_m_per_s2, what);
            fr_dataset_add_member(data, r ? &FR_Q_gillespie_rms_m_per_s2 : &FR_Q_iso_rms_m_per_s2,
                                  (int)k + 1, rms.rms_m_per_s2, what);
            snprintf(key, sizeof key, "%s_%zu_comfort", r ? "gillespie" : "iso", k + 1);
            fr_dataset_add_note(data, key, verdict);
        }
    if (fq_road_input_table(req->vehicle, &q, roads, roadname, v, nv, data, err) != FR_OK)
        return err->status;
    fr_fig_study_road_data(&roads[0], roadname[0], data);
    fr_dataset_add_note(data, "comfort_bands",
                        "ISO 2631-1: < 0.315 not uncomfortable; 0.315-0.63 a little; 0.5-1 "
                        "fairly; 0.8-1.6 uncomfortable; 1.25-2.5 very; > 2 extremely");
    return fr_fig_finish_table(data, err);
}
