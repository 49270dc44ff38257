/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * One-line findings for figures and tables ("Road gain peaks at 2.14 at 1.16 Hz"), read from
 * the item's data export: slide headlines and the bold line under a figure. An item whose
 * data lacks the numbers gets no finding (the caption stands alone).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/dataset.h"
#include "flatride/vehicle.h"
#include "flatride/units.h"
#include "flatride/response.h"
#include "report_private.h"

typedef bool (*finding_fn)(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n);

static bool get(const fr_dataset *ds, const fr_quantity *q, double *value)
{
    return fr_dataset_scalar_find(ds, q, value) && isfinite(*value);
}

static void hz(double f, char *buf, size_t n)
{
    rp_fmt(f, 3, buf, n);
    strncat(buf, " Hz", n - strlen(buf) - 1);
}

static bool f_gain(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    (void)v;
    double peak, f_peak, hop;
    char p[32], fp[32], fh[32];
    const char *unbounded = fr_dataset_note_find(ds, "road_gain_peak_unbounded");
    if (unbounded && get(ds, &FR_Q_road_gain_peak_freq_hz, &f_peak)) {
        hz(f_peak, fp, sizeof fp);
        snprintf(buf, n, "Road gain is unbounded at %s: with no damper the resonance has no "
                 "finite peak, and the curve's height there is only the frequency grid's", fp);
        return true;
    }
    if (!get(ds, &FR_Q_road_gain_peak, &peak) || !get(ds, &FR_Q_road_gain_peak_freq_hz, &f_peak))
        return false;
    rp_fmt(peak, 3, p, sizeof p);
    hz(f_peak, fp, sizeof fp);
    if (get(ds, &FR_Q_hop_freq_exact_hz, &hop)) {
        hz(hop, fh, sizeof fh);
        snprintf(buf, n, "Road gain peaks at %s near %s; wheel hop at %s, isolation above", p, fp, fh);
    } else {
        snprintf(buf, n, "Road gain peaks at %s near %s", p, fp);
    }
    return true;
}

static bool f_contact(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    double l, d;
    if (!get(ds, &FR_Q_l_min_m, &l) || !get(ds, &FR_Q_d_max_m, &d))
        return false;
    char ls[64], dsb[64];
    rp_fmt_si(v, FR_KIND_LENGTH, l, 3, ls, sizeof ls);
    rp_fmt_si(v, FR_KIND_LENGTH, d, 3, dsb, sizeof dsb);
    snprintf(buf, n, "At the vehicle's own weights the wheel follows road dips down to l = %s "
             "long and d = %s deep", ls, dsb);
    return true;
}

/* The review profile's: the wheel-hop speed and frequency, without the course's F/mus. */
static bool f_imbalance_review(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    double vhop, fhop;
    if (!get(ds, &FR_Q_hop_speed_m_per_s, &vhop))
        return false;
    char s[64], f[64];
    rp_fmt_si(v, FR_KIND_SPEED, vhop, 3, s, sizeof s);
    if (get(ds, &FR_Q_hop_freq_exact_hz, &fhop)) {
        rp_fmt_si(v, FR_KIND_FREQUENCY, fhop, 3, f, sizeof f);
        snprintf(buf, n, "At %s the wheel turns at the %s wheel-hop frequency", s, f);
    } else {
        snprintf(buf, n, "The wheel turns at wheel-hop frequency at %s", s);
    }
    return true;
}

static bool f_imbalance(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    double vhop, over;
    if (!get(ds, &FR_Q_hop_speed_m_per_s, &vhop))
        return false;
    char s[64], o[32];
    rp_fmt_si(v, FR_KIND_SPEED, vhop, 3, s, sizeof s);
    if (get(ds, &FR_Q_course_overstatement, &over)) {
        rp_fmt(over, 2, o, sizeof o);
        snprintf(buf, n, "The wheel turns at wheel-hop frequency at %s; F/mus (slide 68) would overstate the body's response %sx", s, o);
    } else {
        snprintf(buf, n, "The wheel turns at wheel-hop frequency at %s", s);
    }
    return true;
}

static bool f_flat_ride(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    (void)v;
    double own, ff, fr;
    if (!get(ds, &FR_Q_own_ratio, &own) || !get(ds, &FR_Q_front_end_hz, &ff) || !get(ds, &FR_Q_rear_end_hz, &fr))
        return false;
    char o[32], a[32], b[32];
    rp_fmt(own, 3, o, sizeof o);
    hz(ff, a, sizeof a);
    hz(fr, b, sizeof b);
    snprintf(buf, n, "Front %s, rear %s: ff/fr = %s, %s", a, b, o,
             own < 1 ? "a softer front, as Olley asks" : "the front is not softer than the rear");
    return true;
}

static bool f_flat_ride_speed(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    double own, opt, v_design;
    if (!get(ds, &FR_Q_own_ratio, &own) || !get(ds, &FR_Q_optimum_ratio_design_speed, &opt) ||
        !get(ds, &FR_Q_design_speed_m_per_s, &v_design))
        return false;
    char o[32], p[32], s[64];
    rp_fmt(own, 3, o, sizeof o);
    rp_fmt(opt, 3, p, sizeof p);
    rp_fmt_si(v, FR_KIND_SPEED, v_design, 3, s, sizeof s);
    snprintf(buf, n, "Flattest ride at %s needs ff/fr = %s; the car has %s", s, p, o);
    const char *window = fr_dataset_note_find(ds, "window_decides");
    if (window) { /* "the window decides: 100% of an end's transient is left ..." */
        const size_t l = strlen(buf);
        snprintf(buf + l, n - l, "; but %s", window);
    }
    return true;
}

static bool f_olley(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    (void)v;
    double passed, evaluated;
    if (!get(ds, &FR_Q_criteria_passed, &passed) || !get(ds, &FR_Q_criteria_evaluated, &evaluated))
        return false;
    snprintf(buf, n, "Olley's criteria: %.0f of %.0f met", passed, evaluated);
    return true;
}

static bool f_elevation(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    double np, nb;
    if (!get(ds, &FR_Q_node_pitch_m, &np) || !get(ds, &FR_Q_node_bounce_m, &nb))
        return false;
    char a[64], b[64];
    rp_fmt_long(v, FR_KIND_LENGTH, fabs(np), a, sizeof a);
    rp_fmt_long(v, FR_KIND_LENGTH, fabs(nb), b, sizeof b);
    snprintf(buf, n, "Pitch node %s %s the c.g., bounce node %s %s it", a,
             np >= 0 ? "ahead of" : "behind", b, nb >= 0 ? "ahead of" : "behind");
    return true;
}

static bool f_modes(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    (void)v;
    double b, p, r;
    if (!get(ds, &FR_Q_bounce_hz, &b) || !get(ds, &FR_Q_pitch_hz, &p))
        return false;
    char sb[32], sp[32], sr[32];
    hz(b, sb, sizeof sb);
    hz(p, sp, sizeof sp);
    if (get(ds, &FR_Q_roll_hz, &r)) {
        hz(r, sr, sizeof sr);
        snprintf(buf, n, "Body modes: bounce %s, pitch %s, roll %s", sb, sp, sr);
    } else {
        snprintf(buf, n, "Body modes: bounce %s, pitch %s", sb, sp);
    }
    return true;
}

/* The wheels of the time responses (fig_lift_off.c): the quantity their road-holding and
 * travel-limit verdicts are about, and the quantities that explain a failing one. */
typedef struct wheel_limits {
    bool half;
    const char *wheel; /* "front ", "rear ", "" */
    const fr_quantity *lift_off, *tire_load_min, *static_load;
    const fr_quantity *stop[2], *past[2]; /* bump, droop */
} wheel_limits;

static const wheel_limits k_wheels[] = {
    {false, "", &FR_Q_quarter_lift_off_s, &FR_Q_quarter_tire_load_min_n,
     &FR_Q_quarter_static_tire_load_n, {&FR_Q_quarter_bump_stop_s, &FR_Q_quarter_droop_stop_s},
     {&FR_Q_quarter_bump_past_m, &FR_Q_quarter_droop_past_m}},
    {true, "front ", &FR_Q_half_front_lift_off_s, &FR_Q_half_front_tire_load_min_n,
     &FR_Q_half_front_static_tire_load_n,
     {&FR_Q_half_front_bump_stop_s, &FR_Q_half_front_droop_stop_s},
     {&FR_Q_half_front_bump_past_m, &FR_Q_half_front_droop_past_m}},
    {true, "rear ", &FR_Q_half_rear_lift_off_s, &FR_Q_half_rear_tire_load_min_n,
     &FR_Q_half_rear_static_tire_load_n,
     {&FR_Q_half_rear_bump_stop_s, &FR_Q_half_rear_droop_stop_s},
     {&FR_Q_half_rear_bump_past_m, &FR_Q_half_rear_droop_past_m}},
};

/* The wheel whose failing road-holding (travel: travel-limit) verdict note i is; NULL for a
 * note that is no failing verdict of that check. A road-holding verdict is about the wheel's
 * lift-off time, a travel-limit one about its bump-stop time (fig_lift_off.c). */
static const wheel_limits *failing_wheel(const fr_dataset *ds, size_t i, bool travel)
{
    const fr_quantity *about;
    if (fr_dataset_note_verdict(ds, i, &about) != FR_NOTE_FAIL)
        return NULL;
    for (size_t w = 0; w < sizeof k_wheels / sizeof k_wheels[0]; w++)
        if (about == (travel ? k_wheels[w].stop[0] : k_wheels[w].lift_off))
            return &k_wheels[w];
    return NULL;
}

/* Road holding of the item's time responses: for each road-holding note that fails,
 * "road holding fails, half car: the front tire leaves the road at 0.0391 s (dynamic load
 * -2041 lbf against a static 1080 lbf)" from the wheel's scalars in display units, appended
 * to buf. True when one failed. */
static bool lift_off_findings(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    bool any = false;
    for (size_t i = 0; i < fr_dataset_note_count(ds); i++) {
        const wheel_limits *w = failing_wheel(ds, i, false);
        if (!w)
            continue;
        double t, dyn, stat;
        if (!get(ds, w->lift_off, &t) || !get(ds, w->tire_load_min, &dyn) ||
            !get(ds, w->static_load, &stat))
            continue;
        char ts[48], ds_[48], ss[48];
        rp_fmt_si(v, FR_KIND_TIME, t, 3, ts, sizeof ts);
        rp_fmt_si(v, FR_KIND_FORCE, dyn, 4, ds_, sizeof ds_);
        rp_fmt_si(v, FR_KIND_FORCE, stat, 4, ss, sizeof ss);
        const size_t l = strlen(buf);
        snprintf(buf + l, n - l,
                 "%sroad holding fails, %s: the %stire leaves the road at %s (dynamic load %s "
                 "against a static %s), and the linear model is not physical after that",
                 l ? "; " : "", w->half ? "half car" : "quarter car", w->wheel, ts, ds_, ss);
        any = true;
    }
    return any;
}

/* The travel limits the vehicle gives (travel-limit notes that fail): "the front
 * suspension reaches its bump stop at 0.029 s and goes 26.8 mm past it", appended. */
static bool travel_findings(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    bool any = false;
    for (size_t i = 0; i < fr_dataset_note_count(ds); i++) {
        const wheel_limits *w = failing_wheel(ds, i, true);
        if (!w)
            continue;
        static const char *const stop[2] = { "its bump stop", "full droop" };
        for (int j = 0; j < 2; j++) {
            double t, past;
            if (!get(ds, w->stop[j], &t) || !get(ds, w->past[j], &past))
                continue;
            char ts[48], ps[48];
            rp_fmt_si(v, FR_KIND_TIME, t, 3, ts, sizeof ts);
            rp_fmt_si(v, FR_KIND_LENGTH, past, 3, ps, sizeof ps);
            const size_t l = strlen(buf);
            snprintf(buf + l, n - l, "%s%s: the %ssuspension reaches %s at %s and goes %s past it",
                     l ? "; " : "", w->half ? "half car" : "quarter car", w->wheel, stop[j], ts,
                     ps);
            any = true;
        }
    }
    return any;
}

static bool f_lift_off(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    buf[0] = '\0';
    const bool travel = travel_findings(v, ds, buf, n);
    if (!lift_off_findings(v, ds, buf, n) && !travel)
        return false;
    buf[0] = (char)(buf[0] - 'a' + 'A'); /* "Road holding fails, ..." */
    return true;
}

static bool f_step(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    double amax, travel;
    if (!get(ds, &FR_Q_quarter_accel_max_m_per_s2, &amax))
        return false;
    char a[32], t[64];
    rp_fmt(amax / FR_G_M_PER_S2, 3, a, sizeof a);
    if (get(ds, &FR_Q_quarter_travel_min_m, &travel)) {
        rp_fmt_si(v, FR_KIND_LENGTH, fabs(travel), 3, t, sizeof t);
        snprintf(buf, n, "Peak body acceleration %s g, suspension travel up to %s", a, t);
    } else {
        snprintf(buf, n, "Peak body acceleration %s g", a);
    }
    /* the settling (series found by quantity: body displacement before the wheel's) */
    fr_series_view body = {0}, road = {0};
    if (fr_dataset_series_find(ds, &FR_Q_displacement_m, 1, &body) &&
        fr_dataset_series_find(ds, &FR_Q_elevation_m, 1, &road) && body.n && road.n == body.n) {
        double ts = fr_settling_time_s(body.x, body.y, body.n, road.y[road.n - 1], 0.05);
        char st[64];
        size_t l = strlen(buf);
        rp_fmt_si(v, FR_KIND_TIME, ts, 2, st, sizeof st);
        if (isfinite(ts))
            snprintf(buf + l, n - l, "; the body settles within 5%% of the step after %s", st);
    }
    lift_off_findings(v, ds, buf, n);
    travel_findings(v, ds, buf, n);
    return true;
}

static bool f_lmv(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    (void)v;
    double kerb, laden, change;
    if (!get(ds, &FR_Q_kerb_sprung_hz, &kerb) || !get(ds, &FR_Q_laden_sprung_hz, &laden) ||
        !get(ds, &FR_Q_frequency_change, &change))
        return false;
    char k[32], l[32], c[32];
    hz(kerb, k, sizeof k);
    hz(laden, l, sizeof l);
    rp_fmt(100 * change, 2, c, sizeof c);
    snprintf(buf, n, "Kerb %s, laden %s: %s%% change, %s", k, l, c,
             change > 0.25 ? "a low-mass vehicle" : "not a low-mass vehicle");
    return true;
}

static bool f_comfort(const fr_vehicle *v, const fr_dataset *ds, char *buf, size_t n)
{
    double rms;
    const char *verdict = fr_dataset_note_find(ds, "iso_1_comfort");
    if (!verdict || !fr_dataset_member_find(ds, &FR_Q_iso_weighted_rms_m_per_s2, 1, &rms) ||
        !isfinite(rms))
        return false;
    double speed = NAN;
    const char *road = "the first road";
    char r[64], g[32], s[64] = "";
    rp_fmt_si(v, FR_KIND_ACCEL, rms, 3, r, sizeof r);
    rp_fmt(rms / FR_G_M_PER_S2, 2, g, sizeof g);
    if (fr_dataset_table_count(ds) > 0 && fr_dataset_table_rows(ds, 0) > 0) {
        fr_cell_view cv = fr_dataset_table_cell(ds, 0, 0, 0);
        if (cv.kind == FR_CELL_NUMBER)
            speed = cv.value;
        fr_cell_view rv = fr_dataset_table_cell(ds, 0, 0, 1);
        if (rv.kind == FR_CELL_TEXT && rv.text[0])
            road = rv.text;
    }
    if (isfinite(speed)) {
        char sp[48];
        rp_fmt_si(v, FR_KIND_SPEED, speed, 3, sp, sizeof sp);
        snprintf(s, sizeof s, " at %s", sp);
    }
    snprintf(buf, n, "On %s%s the weighted RMS body acceleration is %s (%s g): %s", road, s, r,
             g, verdict);
    return true;
}

static const struct {
    const char *name;
    finding_fn fn;
} findings[] = {
    {"gain", f_gain},           {"contact-unsprung", f_contact}, {"imbalance", f_imbalance},
    {"flat-ride", f_flat_ride}, {"flat-ride-speed", f_flat_ride_speed},
    {"olley-criteria", f_olley}, {"elevation", f_elevation},    {"modes", f_modes},
    {"step-quarter", f_step},   {"lmv", f_lmv},                  {"ride-comfort", f_comfort},
    {"step-half", f_lift_off},  {"random-response", f_lift_off}, {"step-metrics", f_lift_off},
};

bool rp_finding(const fr_vehicle *v, const char *item, const fr_dataset *ds, bool review,
                char *buf, size_t n)
{
    if (review && strcmp(item, "imbalance") == 0)
        return f_imbalance_review(v, ds, buf, n);
    for (size_t i = 0; i < sizeof findings / sizeof findings[0]; i++)
        if (strcmp(findings[i].name, item) == 0)
            return findings[i].fn(v, ds, buf, n);
    return false;
}
