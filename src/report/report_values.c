/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The value list under a figure: every number named by its quantity, in its display unit,
 * with why it is there. Scalars of a family of curves ("hop_freq_exact_3_hz" for the third
 * curve) become one table with a row per curve, so every curve is listed; the others are a
 * list of named values. The quantity names live here, keyed by the scalar's stem.
 */
#define _GNU_SOURCE /* strcasestr */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "flatride/dataset.h"
#include "flatride/display_units.h"
#include "flatride/numfmt.h"
#include "flatride/title.h"
#include "flatride/vehicle.h"
#include "report_private.h"

/* Stems (the key without its index and SI-unit suffix) and what the reader calls them. */
static const struct {
    const char *stem, *name;
} k_names[] = {
    {"sprung_freq_exact", "body frequency (2-DOF)"},
    {"sprung_freq_simple", "body frequency, tire rigid"},
    {"hop_freq_exact", "wheel-hop frequency (2-DOF)"},
    {"unsprung_change", "change of unsprung weight"},
    {"mass_ratio", "mass ratio \xce\xbc = mus/ms"},
    {"spring_ratio", "spring ratio kt/ks"},
    {"damping_ratio", "damping ratio \xce\xb6"},
    {"tire_damping_ratio", "tire damping ct/cs"},
    {"road_gain_peak", "largest road gain"},
    {"road_gain_peak_freq", "frequency of the largest road gain"},
    {"rms_accel", "RMS body acceleration, {band}"},
    {"weighted_rms_accel", "ISO 2631-1 Wk-weighted RMS acceleration"},
    {"iso_rms", "RMS body acceleration, {band}"},
    {"iso_weighted_rms", "ISO 2631-1 Wk-weighted RMS acceleration"},
    {"gillespie_rms", "RMS body acceleration, {band}"},
    {"gillespie_weighted_rms", "ISO 2631-1 Wk-weighted RMS acceleration"},
    {"speed", "speed"},
    {"sprung_weight", "sprung weight Ws"},
    {"unsprung_weight", "unsprung weight Wus"},
    {"spring_rate", "spring rate k"},
    {"static_deflection", "static deflection Ws/k"},
    {"sprung_freq", "body frequency sqrt(k g/Ws)/2\xcf\x80"},
    {"l_min", "shortest road wavelength the wheel follows, l"},
    {"d_max", "largest tire deflection d"},
    {"node_pitch", "pitch node (+ ahead of the c.g.)"},
    {"node_bounce", "bounce node (+ ahead of the c.g.)"},
    {"percussion_h", "centre of percussion H, ahead of the c.g."},
    {"percussion_j", "centre of percussion J, behind the c.g."},
    {"seat_front_pitch_amplitude", "front seat displacement in the pitch mode"},
    {"seat_front_bounce_amplitude", "front seat displacement in the bounce mode"},
    {"seat_rear_pitch_amplitude", "rear seat displacement in the pitch mode"},
    {"seat_rear_bounce_amplitude", "rear seat displacement in the bounce mode"},
    {"hop_speed", "speed at which the wheel turns at wheel-hop frequency"},
    {"course_overstatement", "slide 68's F/mus over the correct F/ms"},
    {"lag", "delay of the rear wheel l/V"},
    {"own_ratio", "the vehicle's ff/fr"},
    {"front_end", "front end frequency"},
    {"rear_end", "rear end frequency"},
    {"optimum_ratio_design_speed", "ff/fr of the flattest ride at the design speed"},
    {"design_speed", "design speed"},
    {"quarter_accel_max", "largest body acceleration (quarter car)"},
    {"quarter_travel_min", "largest suspension compression (quarter car)"},
    {"quarter_rms_accel", "RMS body acceleration (quarter car)"},
    {"half_rms_accel", "RMS body acceleration (half car)"},
    {"half_pitch_max", "largest pitch angle (half car)"},
    {"kerb_sprung", "body frequency, kerb"},
    {"laden_sprung", "body frequency, laden"},
    {"bounce", "bounce frequency"},
    {"pitch", "pitch frequency"},
    {"roll", "roll frequency"},
    {"gd_n0", "Gd at 0.1 cycle/m"},
    {"rms_elevation", "RMS road elevation"},
    {"imbalance_mass", "imbalance mass"},
    {"imbalance_radius", "imbalance radius"},
    {"road_accel_rms", "road input RMS acceleration"},
    {"seed", "seed of the random road (GSL mt19937)"},
    {"rms_band_low", "lower end of the RMS band"},
    {"rms_band_high", "upper end of the RMS band"},
    {"road_g0", "Gillespie road PSD level G0"},
    {"road_nu0", "Gillespie break wavenumber \xce\xbd" "0"},
    {"road_waviness", "waviness w of the class PSD (Gd ~ n^-w)"},
    {"own_rms_theta", "RMS pitch of the vehicle's own ff/fr"},
    {"mean_end", "mean of the end frequencies, kept across the family"},
    {"bounce_freq", "bounce frequency (exact)"},
    {"pitch_freq", "pitch frequency (exact)"},
    {"bounce_freq_approx", "bounce frequency, course approximation"},
    {"pitch_freq_approx", "pitch frequency, course approximation"},
    {"node_pitch_approx", "pitch node from the approximate frequency"},
    {"node_bounce_approx", "bounce node from the approximate frequency"},
    {"ride_rate", "ride rate ks kt/(ks + kt)"},
    {"sprung_freq_intermediate", "body frequency, ride rate"},
    {"sprung_freq_eigen", "body frequency (2-DOF eigenvalue)"},
    {"sprung_freq_damped_2dof", "damped body mode (2-DOF): Im(\xce\xbb)/2\xcf\x80"},
    {"sprung_freq_undamped_2dof", "undamped frequency of the damped body mode: |\xce\xbb|/2\xcf\x80"},
    {"x_factor", "x-factor"},
    {"hop_freq_tire", "wheel-hop frequency, tire alone"},
    {"hop_freq_parallel", "wheel-hop frequency, tire and spring"},
    {"critical_damping", "critical damping"},
    {"step_height", "step height"},
    {"shock_course", "road shock, the course's formula"},
    {"shock_peak_2dof", "largest body acceleration over the step (2-DOF)"},
    {"shock_peak_2dof_undamped", "largest body acceleration over the step, undamped"},
    {"shock_ride_rate", "road shock kcs h/ms"},
    {"rolling_radius", "rolling radius"},
    {"design_freq", "design body frequency"},
    {"design_static_deflection", "design static deflection"},
    {"design_deflection_for_freq", "static deflection for the design frequency"},
    {"design_freq_for_deflection", "body frequency for the design static deflection"},
    {"design_mass_for_freq", "sprung mass for the design frequency"},
    {"design_mass_for_deflection", "sprung mass for the design static deflection"},
    {"shock_window", "time window of the shock peaks: 4 body periods 1/f1 (2-DOF)"},
    {"body_period_2dof", "body period 1/f1 (2-DOF eigenvalue)"},
    {"shock_peak_2dof_undamped_sup", "largest body acceleration over all time, dampers removed"},
    {"dynamic_index", "dynamic index DI = K\xc2\xb2/(lf lr)"},
    {"window_residual", "share of an end's transient left when the RMS window ends"},
    /* the limits of the linear time responses (fig_lift_off.c) */
    {"quarter_static_tire_load", "static tire load (quarter car)"},
    {"quarter_tire_force_min", "lowest tire force, static + dynamic (quarter car; < 0: off the road)"},
    {"quarter_lift_off", "wheel lift-off: first time the tire force is below 0 (quarter car)"},
    {"quarter_airborne", "time with the tire off the road (quarter car)"},
    {"quarter_bump_stop", "suspension reaches the bump stop (quarter car)"},
    {"quarter_bump_past", "largest travel past the bump stop (quarter car; < 0: room left)"},
    {"quarter_droop_stop", "suspension reaches full droop (quarter car)"},
    {"quarter_droop_past", "largest travel past full droop (quarter car; < 0: room left)"},
    {"half_front_static_tire_load", "static tire load (half car, front)"},
    {"half_front_tire_force_min", "lowest tire force, static + dynamic (half car, front; < 0: off the road)"},
    {"half_front_lift_off", "wheel lift-off: first time the tire force is below 0 (half car, front)"},
    {"half_front_airborne", "time with the tire off the road (half car, front)"},
    {"half_front_bump_stop", "suspension reaches the bump stop (half car, front)"},
    {"half_front_bump_past", "largest travel past the bump stop (half car, front; < 0: room left)"},
    {"half_front_droop_stop", "suspension reaches full droop (half car, front)"},
    {"half_front_droop_past", "largest travel past full droop (half car, front; < 0: room left)"},
    {"half_rear_static_tire_load", "static tire load (half car, rear)"},
    {"half_rear_tire_force_min", "lowest tire force, static + dynamic (half car, rear; < 0: off the road)"},
    {"half_rear_lift_off", "wheel lift-off: first time the tire force is below 0 (half car, rear)"},
    {"half_rear_airborne", "time with the tire off the road (half car, rear)"},
    {"half_rear_bump_stop", "suspension reaches the bump stop (half car, rear)"},
    {"half_rear_bump_past", "largest travel past the bump stop (half car, rear; < 0: room left)"},
    {"half_rear_droop_stop", "suspension reaches full droop (half car, rear)"},
    {"half_rear_droop_past", "largest travel past full droop (half car, rear; < 0: room left)"},
};

/* SI-unit suffixes of scalar keys, longest first. */
static const char *const k_suffixes[] = {
    "_n_s_per_m", "_m_per_s2", "_m_per_cycle", "_cycle_per_m", "_n_per_m", "_m_per_s",
    "_per_s2", "_hz", "_m2", "_m3", "_rad", "_kg", "_m", "_n", "_s",
};

/* The key without a purely numeric part (*index gets it, or 0) and without its unit suffix. */
static void stem_of(const char *key, char *stem, size_t n, int *index)
{
    *index = 0;
    size_t w = 0;
    const char *p = key;
    while (*p && w + 1 < n) {
        const char *e = strchr(p, '_');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        bool digits = len > 0 && *index == 0;
        for (size_t i = 0; i < len && digits; i++)
            digits = p[i] >= '0' && p[i] <= '9';
        /* "ratio_1_00": two numeric parts spell a number (ff/fr = 1.00), not a curve index */
        const char *next = e ? e + 1 : NULL;
        bool decimal = digits && next && *next >= '0' && *next <= '9';
        if (decimal)
            *index = -1;
        if (digits && !decimal && *index == 0) {
            *index = atoi(p);
        } else {
            if (w && w + 1 < n)
                stem[w++] = '_';
            for (size_t i = 0; i < len && w + 1 < n; i++)
                stem[w++] = p[i];
        }
        p += len;
        if (*p == '_')
            p++;
    }
    stem[w] = '\0';
    for (size_t i = 0; i < sizeof k_suffixes / sizeof k_suffixes[0]; i++) {
        size_t ls = strlen(k_suffixes[i]), lk = strlen(stem);
        if (lk > ls && strcmp(stem + lk - ls, k_suffixes[i]) == 0) {
            stem[lk - ls] = '\0';
            break;
        }
    }
}

static const char *name_of_stem(const char *stem)
{
    for (size_t i = 0; i < sizeof k_names / sizeof k_names[0]; i++)
        if (strcmp(k_names[i].stem, stem) == 0)
            return k_names[i].name;
    return NULL;
}

/* Names that cite the course: the reference a field of its own, so that a review names them
 * without it. */
static const struct {
    const char *stem;
    fr_title name;
} k_cited_names[] = {
    {"sprung_freq_damped_simple",
     {.text = "damped body frequency, tire rigid (course", .ref = "slide 20",
      .ref_form = FR_REF_COMMA, .after = ")"}},
    {"body_period_simple", {.text = "body period 1/fs, tire rigid", .ref = "slide 24"}},
};

/* name_of_stem, with the names that cite the course composed into buf with or without it. */
static const char *cited_name_of_stem(const char *stem, bool course_ref, char *buf, size_t n)
{
    for (size_t i = 0; i < sizeof k_cited_names / sizeof k_cited_names[0]; i++)
        if (strcmp(k_cited_names[i].stem, stem) == 0) {
            fr_title_compose(&k_cited_names[i].name,
                             &(fr_title_options){.course_ref = course_ref}, buf, n);
            return buf;
        }
    return name_of_stem(stem);
}

/* name with "{band}" replaced by the item's RMS band ("0.5-25 Hz", from its rms_band_low_hz
 * and rms_band_high_hz), or "the RMS band" when it has none: the band is study.rms_band, not
 * a fixed 0.5-80 Hz. NULL stays NULL. */
static const char *band_named(const fr_dataset *ds, const char *name, char *buf, size_t n)
{
    const char *at = name ? strstr(name, "{band}") : NULL;
    if (!at)
        return name;
    double lo, hi;
    char band[64], a[32], b[32];
    if (ds && fr_dataset_scalar_find(ds, "rms_band_low_hz", &lo) &&
        fr_dataset_scalar_find(ds, "rms_band_high_hz", &hi) && isfinite(lo) && isfinite(hi))
        snprintf(band, sizeof band, "%s-%s Hz", fr_fmt_sig(lo, 3, a, sizeof a),
                 fr_fmt_sig(hi, 3, b, sizeof b));
    else
        snprintf(band, sizeof band, "over the RMS band");
    snprintf(buf, n, "%.*s%s%s", (int)(at - name), name, band, at + strlen("{band}"));
    return buf;
}

/* Lengths measured along the body or the road are body scale (ft, m); the others
 * (deflections, travel, heights, radii) part scale (in, mm), whatever their size. */
static fr_display_scale scale_of_stem(const char *stem)
{
    static const char *const body[] = {"node", "percussion", "spring_centre", "wheelbase",
                                       "cg_to", "overhang", "l_min", "length", "seat"};
    for (size_t i = 0; i < sizeof body / sizeof body[0]; i++)
        for (const char *at = strstr(stem, body[i]); at; at = strstr(at + 1, body[i]))
            if (at == stem || at[-1] == '_') /* a word of the key: not "trave(l_min)" */
                return FR_SCALE_BODY;
    return FR_SCALE_PART;
}

/* "quarter_accel_max_time": the time of a step-response peak. */
static bool is_peak_time(const char *stem)
{
    size_t n = strlen(stem);
    return n > 5 && strcmp(stem + n - 5, "_time") == 0 &&
           (strstr(stem, "_max") || strstr(stem, "_min"));
}

/* The time of a peak the list names ("quarter_accel_max_time" -> "time of the largest body
 * acceleration (quarter car)"): the reader gets the finding's peaks and when they come, not ten
 * peak times (the table of peak times lists them all). true for a peak time; buf empty when
 * its peak has no name here. */
static bool peak_time_name(const char *stem, char *buf, size_t n)
{
    buf[0] = '\0';
    if (!is_peak_time(stem))
        return false;
    char peak[96];
    snprintf(peak, sizeof peak, "%.*s", (int)(strlen(stem) - 5), stem);
    const char *name = name_of_stem(peak);
    if (name)
        snprintf(buf, n, "time of the %s", name);
    return true;
}

static void format_value(const fr_vehicle *v, int kind, fr_display_scale scale, double si,
                         const char *unit, char *buf, size_t n)
{
    if (kind >= 0) {
        rp_fmt_scaled(v, kind, scale, si, 4, buf, n);
        return;
    }
    rp_fmt_scalar(v, si, unit, NULL, buf, n);
}

enum { FAMILY_MAX_QTY = 6, FAMILY_MAX_ROWS = 24 };

/* text without its "the "s, lower case */
static void without_the(const char *in, char *out, size_t n)
{
    size_t w = 0;
    for (const char *p = in; *p && w + 1 < n; p++) {
        if (strncasecmp(p, "the ", 4) == 0 && (p == in || p[-1] == ' ')) {
            p += 3;
            continue;
        }
        out[w++] = (char)(*p >= 'A' && *p <= 'Z' ? *p - 'A' + 'a' : *p);
    }
    out[w] = '\0';
}

/* One text contains the other, "the"s aside: the second would only repeat the first. */
static bool says_the_same(const char *a, const char *b)
{
    char x[256], y[256];
    without_the(a, x, sizeof x);
    without_the(b, y, sizeof y);
    return strstr(x, y) || strstr(y, x);
}

/* A number (not a whole one: those recur by chance) that a table of the dataset shows. */
static bool in_a_table(const fr_dataset *ds, double x)
{
    if (!isfinite(x) || x == floor(x))
        return false;
    for (size_t t = 0; t < fr_dataset_table_count(ds); t++)
        for (size_t r = 0, nr = fr_dataset_table_rows(ds, t); r < nr; r++)
            for (size_t c = 0, nc = fr_dataset_table_columns(ds, t); c < nc; c++) {
                fr_cell_view cv = fr_dataset_table_cell(ds, t, r, c);
                if (cv.kind == FR_CELL_NUMBER && fabs(cv.value - x) <= 1e-9 * fabs(x))
                    return true;
            }
    return false;
}

/* More than one scalar of the dataset has this description. */
static bool description_shared(const fr_dataset *ds, const char *description)
{
    int n = 0;
    for (size_t i = 0; description[0] && i < fr_dataset_scalar_count(ds) && n < 2; i++)
        n += strcmp(fr_dataset_scalar_at(ds, i).description, description) == 0;
    return n > 1;
}

/* The key's stem in words: "quarter_accel_max_time" -> "quarter car, body acceleration max". */
static void words_of(const char *stem, char *buf, size_t n)
{
    static const struct {
        const char *word, *say;
    } k_words[] = {
        {"quarter", "quarter car,"}, {"half", "half car,"}, {"accel", "body acceleration"},
        {"sprung", "body displacement"}, {"unsprung", "wheel displacement"},
        {"travel", "suspension travel"}, {"rms", "RMS"}, {"theta", "pitch"},
        {"hz", ""}, {"time", ""}, {"rear", "rear"}, {"front", "front"},
    };
    size_t w = 0;
    buf[0] = '\0';
    for (const char *p = stem; *p && w + 1 < n;) {
        const char *e = strchr(p, '_');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        char word[64];
        snprintf(word, sizeof word, "%.*s", (int)(len < 63 ? len : 63), p);
        const char *say = word;
        for (size_t i = 0; i < sizeof k_words / sizeof k_words[0]; i++)
            if (strcmp(k_words[i].word, word) == 0)
                say = k_words[i].say;
        if (say[0])
            w += (size_t)snprintf(buf + w, n - w, "%s%s", w ? " " : "", say);
        if (w >= n)
            w = n - 1;
        p += len;
        if (*p == '_')
            p++;
    }
    if (w && buf[w - 1] == ',')
        buf[w - 1] = '\0';
}

void rp_scalar_name(const char *key, const char *description, bool course_ref, char *out,
                    size_t n)
{
    char stem[96];
    int idx;
    stem_of(key, stem, sizeof stem, &idx);
    char named[200], cited[200];
    const char *name = band_named(
        NULL, cited_name_of_stem(stem, course_ref, cited, sizeof cited), named, sizeof named);
    if (name) {
        snprintf(out, n, "%s", name);
    } else if (description && description[0]) {
        snprintf(out, n, "%s", description);
    } else {
        words_of(stem, out, n);
        if (!out[0])
            snprintf(out, n, "%s", key);
    }
    if (idx > 0) {
        size_t l = strlen(out);
        snprintf(out + l, n > l ? n - l : 0, " (%d)", idx);
    }
}

bool rp_values(const fr_vehicle *v, const fr_dataset *ds, bool course_ref, fr_mval *item,
               char *summary, size_t summary_n)
{
    size_t n = fr_dataset_scalar_count(ds);
    if (summary_n)
        summary[0] = '\0';
    /* Family quantities: stems that come with an index, in first-seen order. */
    char fam[FAMILY_MAX_QTY][96];
    int fam_kind[FAMILY_MAX_QTY];
    size_t n_fam = 0;
    int max_index = 0;
    for (size_t i = 0; i < n; i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        char stem[96];
        int idx;
        stem_of(s.key, stem, sizeof stem, &idx);
        if (idx <= 0 || idx > FAMILY_MAX_ROWS)
            continue;
        if (idx > max_index)
            max_index = idx;
        bool known = false;
        for (size_t f = 0; f < n_fam; f++)
            known = known || strcmp(fam[f], stem) == 0;
        if (!known && n_fam < FAMILY_MAX_QTY) {
            snprintf(fam[n_fam], sizeof fam[0], "%s", stem);
            fam_kind[n_fam++] = fr_display_kind_of_quantity(s.unit, s.key);
        }
    }
    fr_mval *list = fr_mval_list();
    for (size_t i = 0; i < n; i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        char stem[96];
        int idx;
        stem_of(s.key, stem, sizeof stem, &idx);
        if ((idx > 0 && idx <= FAMILY_MAX_ROWS && n_fam) || !isfinite(s.value))
            continue;
        char named[200], cited[200];
        const char *name = band_named(
            ds, cited_name_of_stem(stem, course_ref, cited, sizeof cited), named, sizeof named);
        char peak_time[160];
        if (peak_time_name(stem, peak_time, sizeof peak_time))
            name = peak_time[0] ? peak_time : NULL;
        if (!name && is_peak_time(stem))
            continue; /* a peak the list does not show: the table of peak times has it */
        if (!name && !s.description[0])
            continue; /* nothing to call it by: the data export has it */
        if (in_a_table(ds, s.value))
            continue; /* a table of the item shows it already, named by its row and column */
        int kind = fr_display_kind_of_quantity(s.unit, s.key);
        char value[96], label[256];
        format_value(v, kind, scale_of_stem(stem), s.value, s.unit, value, sizeof value);
        rp_sentence(name ? name : s.description, label, sizeof label);
        if (!name && strncmp(s.key, "iso_", 4) != 0 && description_shared(ds, s.description)) {
            /* "time of the peak after the front wheel's input" for ten peaks: say which */
            char which[128];
            words_of(stem, which, sizeof which);
            size_t l = strlen(label);
            snprintf(label + l, sizeof label - l, ": %s", which);
        }
        /* "iso_c_gd_n0": the road class is part of the key */
        if (strncmp(s.key, "iso_", 4) == 0 && s.key[4] && s.key[5] == '_') {
            size_t l = strlen(label);
            snprintf(label + l, sizeof label - l, ", ISO class %c", s.key[4] - 'a' + 'A');
        }
        fr_mval *o = fr_mval_object();
        fr_mval_set_string(o, "label", label);
        fr_mval_set_string(o, "value", value);
        fr_mval_set_string(o, "key", s.key);
        char why[256];
        rp_pretty_symbols(s.description, why, sizeof why);
        char pretty_name[256];
        rp_pretty_symbols(name ? name : "", pretty_name, sizeof pretty_name);
        /* a note that repeats the name, or names a key (study.rms_band), says nothing */
        if (name && why[0] && !says_the_same(pretty_name, why) && !strchr(why, '_') &&
            !strstr(why, "study."))
            fr_mval_set_string(o, "why", why);
        fr_mval_append(list, o);
    }
    fr_mval_set_bool(item, "has_key_numbers", fr_mval_length(list) > 0);
    fr_mval_set(item, "key_numbers", list);
    if (!n_fam)
        return false;

    /* The family table: a row per curve (its legend text), a column per quantity. */
    fr_mval *fam_tab = fr_mval_object();
    fr_mval *cols = fr_mval_list();
    fr_mval *c0 = fr_mval_object();
    fr_mval_set_string(c0, "text", "Curve");
    fr_mval_append(cols, c0);
    for (size_t f = 0; f < n_fam; f++) {
        char named[200];
        const char *name = band_named(ds, name_of_stem(fam[f]), named, sizeof named);
        char head[200], label[160];
        rp_sentence(name ? name : fam[f], label, sizeof label);
        const char *ut = fam_kind[f] >= 0 ? rp_unit_text(v, fam_kind[f], scale_of_stem(fam[f])) : "";
        if (ut[0])
            snprintf(head, sizeof head, "%s (%s)", label, ut);
        else
            snprintf(head, sizeof head, "%s", label);
        fr_mval *c = fr_mval_object();
        fr_mval_set_string(c, "text", head);
        fr_mval_append(cols, c);
    }
    fr_mval_set(fam_tab, "columns", cols);
    fr_mval *rows = fr_mval_list();
    /* The quantity that changes most across the curves makes the summary. */
    double first[FAMILY_MAX_QTY], last[FAMILY_MAX_QTY];
    char first_label[128] = "", last_label[128] = "";
    for (size_t f = 0; f < n_fam; f++)
        first[f] = last[f] = NAN;
    /* Curves are named by their scalars' descriptions when those tell them apart. */
    bool distinct = false;
    {
        const char *d1 = NULL;
        for (size_t i = 0; i < n && !distinct; i++) {
            fr_scalar_view s = fr_dataset_scalar_at(ds, i);
            char stem[96];
            int k;
            stem_of(s.key, stem, sizeof stem, &k);
            if (k <= 0 || !s.description[0] || strcmp(stem, fam[0]) != 0)
                continue; /* the first quantity's descriptions name the curves, or none do */
            if (!d1)
                d1 = s.description;
            else if (strcmp(d1, s.description) != 0)
                distinct = true;
        }
    }
    for (int idx = 1; idx <= max_index; idx++) {
        fr_mval *row = fr_mval_object();
        fr_mval *cells = fr_mval_list();
        char curve[128] = "";
        fr_mval *vals = fr_mval_list();
        bool any = false;
        for (size_t f = 0; f < n_fam; f++) {
            fr_mval *c = fr_mval_object();
            for (size_t i = 0; i < n; i++) {
                fr_scalar_view s = fr_dataset_scalar_at(ds, i);
                char stem[96];
                int k;
                stem_of(s.key, stem, sizeof stem, &k);
                if (k != idx || strcmp(stem, fam[f]) != 0)
                    continue;
                char value[64];
                const fr_display_unit *du = fam_kind[f] >= 0
                    ? fr_display_unit_of(fr_vehicle_unit_system(v), fam_kind[f],
                                         scale_of_stem(fam[f]))
                    : NULL;
                fr_fmt_sig(du ? fr_display_from_si(du, s.value) : s.value, 4, value, sizeof value);
                if (!isfinite(s.value))
                    snprintf(value, sizeof value, "\xe2\x80\x94");
                fr_mval_set_string(c, "text", value);
                fr_mval_set_string(c, "key", s.key);
                if (!curve[0] && s.description[0])
                    snprintf(curve, sizeof curve, "%s", s.description);
                if (isnan(first[f]))
                    first[f] = s.value;
                last[f] = s.value;
                any = true;
            }
            if (!fr_mval_get(c, "text"))
                fr_mval_set_string(c, "text", "");
            fr_mval_append(vals, c);
        }
        if (!any) {
            fr_mval_destroy(row);
            fr_mval_destroy(cells);
            fr_mval_destroy(vals);
            continue;
        }
        if ((!curve[0] || !distinct) && fam_kind[0] >= 0 && isfinite(last[0]))
            /* no names: the first quantity tells the curves apart ("32.2 km/h") */
            rp_fmt_scaled(v, fam_kind[0], scale_of_stem(fam[0]), last[0], 3, curve, sizeof curve);
        else if (!curve[0] || !distinct)
            snprintf(curve, sizeof curve, "%d", idx);
        if (!first_label[0])
            snprintf(first_label, sizeof first_label, "%s", curve);
        snprintf(last_label, sizeof last_label, "%s", curve);
        fr_mval_set_string(row, "curve", curve);
        fr_mval_set(row, "values", vals);
        fr_mval_destroy(cells);
        fr_mval_append(rows, row);
    }
    fr_mval_set(fam_tab, "rows", rows);
    fr_mval_set(item, "family", fam_tab);
    fr_mval_set_bool(item, "has_family", true);

    size_t best = (size_t)-1;
    double best_change = 0.01;
    for (size_t f = 0; f < n_fam; f++) {
        if (fam_kind[f] < 0 || !isfinite(first[f]) || !isfinite(last[f]) || first[f] == 0)
            continue;
        double change = fabs(last[f] - first[f]) / fabs(first[f]);
        if (change > best_change) {
            best_change = change;
            best = f;
        }
    }
    if (best == (size_t)-1 || !summary_n || strcmp(first_label, last_label) == 0)
        return false;
    char named[200];
    const char *name = band_named(ds, name_of_stem(fam[best]), named, sizeof named);
    fr_display_scale sc = scale_of_stem(fam[best]);
    char a[64], b[64];
    rp_fmt_scaled(v, fam_kind[best], sc, first[best], 3, a, sizeof a);
    rp_fmt_scaled(v, fam_kind[best], sc, last[best], 3, b, sizeof b);
    char what[160];
    rp_sentence(name ? name : fam[best], what, sizeof what);
    snprintf(summary, summary_n, "%s goes from %s (%s) to %s (%s)", what, a, first_label, b,
             last_label);
    return true;
}
