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

void fp_lift_off_data(fr_dataset *d, const char *prefix, const fr_response *r)
{
    const fr_response_metrics *m = &r->metrics;
    for (int w = 0; w < r->wheels; w++) {
        const char *wk = wheel_key(r, w), *wt = wheel_text(r, w);
        char key[96], why[320], a[32], b[32], c[32], e[32];
        const bool lifts = !isnan(m->lift_off_s[w]);
        snprintf(key, sizeof key, "%s_%sstatic_tire_load_n", prefix, wk);
        fr_dataset_add_scalar(d, key, m->static_tire_load_n[w], "N",
                              r->wheels == 1 ? "(ms + mus) g" : "axle: Ms g share + 2 mus g");
        snprintf(key, sizeof key, "%s_%stire_force_min_n", prefix, wk);
        fr_dataset_add_scalar(d, key, m->tire_force_min_n[w], "N",
                              "static + lowest dynamic tire load; below 0 the tire has left "
                              "the road");
        snprintf(key, sizeof key, "%s_%slift_off_s", prefix, wk);
        fr_dataset_add_scalar(d, key, m->lift_off_s[w], "s",
                              lifts ? "first time the tire force is below 0 (wheel lift-off)"
                                    : "none (null): the tire force stays above 0");
        snprintf(key, sizeof key, "%s_%sairborne_s", prefix, wk);
        fr_dataset_add_scalar(d, key, m->airborne_s[w], "s",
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
        snprintf(key, sizeof key, "%s_%sroad_holding", prefix, wk);
        fr_dataset_add_note(d, key, why);
    }
}

void fp_lift_off_title(const fr_response *const *r, size_t nr, const char *base, char *buf,
                       size_t size)
{
    snprintf(buf, size, "%s", base);
    const char *sep = "; dash-dot: tire lift-off at ";
    for (size_t i = 0; i < nr; i++) {
        if (!r[i])
            continue;
        for (int w = 0; w < r[i]->wheels; w++) {
            const double t = r[i]->metrics.lift_off_s[w];
            if (isnan(t))
                continue;
            char a[32];
            const size_t l = strlen(buf);
            const char *who = nr > 1 ? (r[i]->wheels == 1 ? " quarter" : " half") : "";
            snprintf(buf + l, size - l, "%s%s s (%s%s%s)", sep, fr_fmt_sig(t, 3, a, sizeof a),
                     who + (who[0] ? 1 : 0), who[0] && r[i]->wheels > 1 ? " " : "",
                     r[i]->wheels == 1 ? (nr > 1 ? "" : "tire") : (w == 0 ? "front" : "rear"));
            sep = ", ";
        }
    }
}

void fp_lift_off_marks(fr_panel *p, const fr_response *r)
{
    const fr_response_metrics *m = &r->metrics;
    for (int w = 0; w < r->wheels; w++)
        if (!isnan(m->lift_off_s[w])) /* the panel's title says what the line is */
            fr_panel_add_vline(p, m->lift_off_s[w], NULL,
                               &(fr_series_style){ .color = k_lift_off, .width_lpx = 1.5f,
                                                   .line = FR_LINE_DASH_DOT });
}
