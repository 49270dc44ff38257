/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Wheel lift-off in a time response: where the static tire load plus the dynamic one goes
 * below zero the tire would pull the wheel onto the road, so the tire has left it and the
 * linear model's answer from then on is not physical. Scalars, a road-holding verdict and a
 * mark on the figure, for every response (quarter car, half car, step, bump, random road). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fig_common.h"
#include "fig_pitch.h"
#include "flatride/numfmt.h"
#include "flatride/response.h"

static const fr_rgba k_lift_off = { 204, 0, 0, 255 };

/* "", "front_" or "rear_" for the keys; "", "front ", "rear " for text. */
static const char *wheel_key(const fr_response *r, int w)
{
    return r->wheels == 1 ? "" : (w == 0 ? "front_" : "rear_");
}

static const char *wheel_text(const fr_response *r, int w)
{
    return r->wheels == 1 ? "" : (w == 0 ? "front " : "rear ");
}

/* The vehicle's travel limit key for wheel w of r ("bump_travel" or "droop_travel"): the
 * quarter car's own, else the end it is taken from; the half car's ends. NaN when absent. */
static double travel_key(const fr_vehicle *v, const fr_response *r, int w, const char *name)
{
    char key[64];
    double x = NAN;
    if (r->wheels == 1) {
        snprintf(key, sizeof key, "quarter.%s", name);
        if (fr_vehicle_value(v, key, &x))
            return x;
        const char *corner = fr_vehicle_text(v, "quarter.corner");
        snprintf(key, sizeof key, "%s.%s", corner && strcmp(corner, "rear") == 0 ? "rear" : "front",
                 name);
    } else {
        snprintf(key, sizeof key, "%s.%s", w == 0 ? "front" : "rear", name);
    }
    return fr_vehicle_value(v, key, &x) ? x : NAN;
}

/* Bump stop and full droop, where the vehicle gives them: scalars and a verdict note. */
static void travel_data(fr_dataset *d, const fr_vehicle *v, const char *prefix,
                        const fr_response *r, int w)
{
    const double bump = travel_key(v, r, w, "bump_travel"),
                 droop = travel_key(v, r, w, "droop_travel");
    if (isnan(bump) && isnan(droop))
        return;
    fr_travel_limits lim;
    fr_response_travel_limits(r, w, bump, droop, &lim);
    const char *wk = wheel_key(r, w), *wt = wheel_text(r, w);
    char key[96], why[400] = "", a[32], b[32], c[32];
    const struct {
        const char *name, *stop;
        double limit, at, past, extreme;
    } side[2] = {
        {"bump", "its bump stop", bump, lim.bump_s, lim.bump_past_m, -r->metrics.travel_min_m[w]},
        {"droop", "full droop", droop, lim.droop_s, lim.droop_past_m, r->metrics.travel_max_m[w]},
    };
    bool fails = false;
    for (int i = 0; i < 2; i++) {
        if (isnan(side[i].limit))
            continue;
        snprintf(key, sizeof key, "%s_%s%s_stop_s", prefix, wk, side[i].name);
        fr_dataset_add_scalar_id(d, key, side[i].at,
                                 isnan(side[i].at) ? "none (null): the travel stays inside the limit"
                                                   : "first time the travel goes past the limit");
        snprintf(key, sizeof key, "%s_%s%s_past_m", prefix, wk, side[i].name);
        fr_dataset_add_scalar_id(d, key, side[i].past,
                                 "largest travel past the limit (< 0: room left)");
        const size_t l = strlen(why);
        fr_fmt_sig(side[i].extreme, 3, b, sizeof b);
        fr_fmt_sig(side[i].limit, 3, c, sizeof c);
        if (!isnan(side[i].at)) {
            fails = true;
            snprintf(why + l, sizeof why - l, "%sthe %ssuspension reaches %s at %s s (%s m "
                     "against %s m)", l ? "; " : "", wt, side[i].stop,
                     fr_fmt_sig(side[i].at, 3, a, sizeof a), b, c);
        } else {
            snprintf(why + l, sizeof why - l, "%s%s travel %s m of %s m", l ? "; " : "",
                     side[i].name, b, c);
        }
    }
    char text[440];
    snprintf(text, sizeof text, "%s: %s%s", fails ? "fail" : "pass", why,
             fails ? "; the linear model is not physical after that" : "");
    /* the verdict is about the wheel: its bump-stop time names it */
    snprintf(key, sizeof key, "%s_%sbump_stop_s", prefix, wk);
    const fr_quantity *about = fr_quantity_find(key);
    snprintf(key, sizeof key, "%s_%stravel_limits", prefix, wk);
    fr_dataset_add_verdict(d, key, fails ? FR_NOTE_FAIL : FR_NOTE_PASS, about, text);
}

void fp_lift_off_data(fr_dataset *d, const fr_vehicle *v, const char *prefix,
                      const fr_response *r)
{
    const fr_response_metrics *m = &r->metrics;
    for (int w = 0; w < r->wheels; w++) {
        const char *wk = wheel_key(r, w), *wt = wheel_text(r, w);
        char key[96], why[320], a[32], b[32], c[32], e[32];
        const bool lifts = !isnan(m->lift_off_s[w]);
        snprintf(key, sizeof key, "%s_%sstatic_tire_load_n", prefix, wk);
        fr_dataset_add_scalar_id(d, key, m->static_tire_load_n[w],
                                 r->wheels == 1 ? "(ms + mus) g" : "axle: Ms g share + 2 mus g");
        snprintf(key, sizeof key, "%s_%stire_force_min_n", prefix, wk);
        fr_dataset_add_scalar_id(d, key, m->tire_force_min_n[w],
                                 "static + lowest dynamic tire load; below 0 the tire has left "
                                 "the road");
        snprintf(key, sizeof key, "%s_%slift_off_s", prefix, wk);
        fr_dataset_add_scalar_id(d, key, m->lift_off_s[w],
                                 lifts ? "first time the tire force is below 0 (wheel lift-off)"
                                       : "none (null): the tire force stays above 0");
        snprintf(key, sizeof key, "%s_%sairborne_s", prefix, wk);
        fr_dataset_add_scalar_id(d, key, m->airborne_s[w],
                                 "total time with a negative tire force");
        fr_fmt_sig(m->static_tire_load_n[w], 4, b, sizeof b);
        if (lifts) {
            fr_fmt_sig(m->lift_off_s[w], 3, a, sizeof a);
            fr_fmt_sig(m->tire_force_min_n[w], 4, c, sizeof c);
            fr_fmt_sig(m->tire_load_min_n[w], 4, e, sizeof e);
            snprintf(why, sizeof why,
                     "fail: the %stire leaves the road at %s s (dynamic load %s N against a "
                     "static %s N: the tire force would reach %s N); the linear model is not "
                     "physical after that",
                     wt, a, e, b, c);
        } else {
            fr_fmt_sig(m->tire_force_min_n[w], 4, c, sizeof c);
            snprintf(why, sizeof why, "pass: the %stire force stays above zero (lowest %s N of "
                     "its static %s N)", wt, c, b);
        }
        /* the verdict is about the wheel: its lift-off time names it */
        snprintf(key, sizeof key, "%s_%slift_off_s", prefix, wk);
        const fr_quantity *about = fr_quantity_find(key);
        snprintf(key, sizeof key, "%s_%sroad_holding", prefix, wk);
        fr_dataset_add_verdict(d, key, lifts ? FR_NOTE_FAIL : FR_NOTE_PASS, about, why);
        travel_data(d, v, prefix, r, w);
    }
}

/* "<sep><t> s (<who>)" appended to buf for one event time; sep becomes ", ". */
static void add_time(char *buf, size_t size, const char **sep, double t, const fr_response *r,
                     int w, size_t nr)
{
    if (isnan(t))
        return;
    char a[32];
    const size_t l = strlen(buf);
    const char *model = nr > 1 ? (r->wheels == 1 ? "quarter" : "half ") : "";
    const char *wheel = r->wheels == 1 ? (nr > 1 ? "" : "tire") : (w == 0 ? "front" : "rear");
    snprintf(buf + l, size - l, "%s%s s (%s%s)", *sep, fr_fmt_sig(t, 3, a, sizeof a), model,
             wheel);
    *sep = ", ";
}

void fp_lift_off_title(const fr_vehicle *v, const fr_response *const *r, size_t nr,
                       const char *base, char *buf, size_t size)
{
    snprintf(buf, size, "%s", base);
    const char *sep = "; dash-dot: tire lift-off at ";
    for (size_t i = 0; i < nr; i++)
        for (int w = 0; r[i] && w < r[i]->wheels; w++)
            add_time(buf, size, &sep, r[i]->metrics.lift_off_s[w], r[i], w, nr);
    sep = "; dotted: travel limit at ";
    for (size_t i = 0; i < nr; i++)
        for (int w = 0; r[i] && w < r[i]->wheels; w++) {
            fr_travel_limits lim;
            fr_response_travel_limits(r[i], w, travel_key(v, r[i], w, "bump_travel"),
                                      travel_key(v, r[i], w, "droop_travel"), &lim);
            add_time(buf, size, &sep, fmin(lim.bump_s, lim.droop_s), r[i], w, nr);
        }
}

void fp_lift_off_marks(fr_panel *p, const fr_vehicle *v, const fr_response *r)
{
    const fr_response_metrics *m = &r->metrics;
    for (int w = 0; w < r->wheels; w++) {
        if (!isnan(m->lift_off_s[w])) /* the panel's title says what the line is */
            fr_panel_add_vline(p, m->lift_off_s[w], NULL,
                               &(fr_series_style){ .color = k_lift_off, .width_lpx = 1.5f,
                                                   .line = FR_LINE_DASH_DOT });
        fr_travel_limits lim;
        fr_response_travel_limits(r, w, travel_key(v, r, w, "bump_travel"),
                                  travel_key(v, r, w, "droop_travel"), &lim);
        const double t = fmin(lim.bump_s, lim.droop_s); /* fmin skips a NaN */
        if (!isnan(t))
            fr_panel_add_vline(p, t, NULL,
                               &(fr_series_style){ .color = k_lift_off, .width_lpx = 1.5f,
                                                   .line = FR_LINE_DOTTED });
    }
}
