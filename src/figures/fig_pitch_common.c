/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers shared by the pitch-plane figures, and the part's entry list. */
#include <math.h>
#include <string.h>

#include "catalogue_parts.h"
#include "fig_pitch.h"
#include "flatride/display_units.h"
#include "flatride/multidof.h"
#include "flatride/numfmt.h"
#include "flatride/quarter.h"

fr_status fp_pitch(const fr_vehicle *v, fr_pitch_plane *p, fr_pitch_result *r, fr_error *err)
{
    fr_status st = fr_vehicle_pitch_plane(v, p, err);
    if (st != FR_OK)
        return st;
    return fr_pitch_analyse(p, r, err);
}

fr_status fp_applies_pitch(const fr_vehicle *v, fr_error *err)
{
    fr_pitch_plane p;
    fr_pitch_result r;
    return fp_pitch(v, &p, &r, err);
}

fr_status fp_applies_full(const fr_vehicle *v, fr_error *err)
{
    fr_full_car c;
    fr_status st = fr_vehicle_full_car(v, &c, err);
    if (st != FR_OK)
        return st;
    return fr_full_car_check(&c, err);
}

fr_status fp_half_car(const fr_vehicle *v, fr_full_car *f, fr_error *err)
{
    fr_status st = fr_vehicle_half_car(v, f, err);
    return st != FR_OK ? st : fr_full_car_check(f, err);
}

fr_status fp_applies_half(const fr_vehicle *v, fr_error *err)
{
    fr_full_car f;
    return fp_half_car(v, &f, err);
}

fr_status fp_applies_quarter(const fr_vehicle *v, fr_error *err)
{
    fr_quarter_car q;
    fr_status st = fr_vehicle_quarter_car(v, &q, err);
    if (st != FR_OK)
        return st;
    return fr_quarter_validate(&q, err);
}

fr_status fp_applies_lmv(const fr_vehicle *v, fr_error *err)
{
    fr_status st = fp_applies_quarter(v, err);
    if (st != FR_OK)
        return st;
    double m;
    return fr_vehicle_require(v, "quarter.laden_sprung_mass", "the kerb vs laden study", &m, err);
}

double fp_roll_freq_hz(const fr_vehicle *v)
{
    fr_full_car c;
    fr_mdof_system s;
    fr_mode m[FR_MDOF_MAX_DOF];
    if (fr_vehicle_full_car(v, &c, NULL) != FR_OK || fr_full_car_system(&c, &s, NULL) != FR_OK ||
        fr_mdof_modes(&s, m, NULL, NULL, NULL) != FR_OK)
        return NAN;
    for (int i = 0; i < s.n; i++)
        if (m[i].kind == FR_DOF_ROLL)
            return m[i].freq_hz;
    return NAN;
}

fp_len fp_len_of(const fr_vehicle *v)
{
    fr_unit_system sys = fr_vehicle_unit_system(v);
    const fr_display_unit *body = fr_display_unit_of(sys, FR_KIND_LENGTH, FR_SCALE_BODY);
    const fr_display_unit *part = fr_display_unit_of(sys, FR_KIND_LENGTH, FR_SCALE_PART);
    return (fp_len){body->text, body->si_per_unit, part->text, part->si_per_unit};
}

void fp_mode_shape(double z_m, double theta_rad, double lf_disp, double si_per_disp,
                   const double *x_disp, size_t n, double *shape_out)
{
    double big = 0.0; /* the largest displacement, with its sign */
    for (size_t i = 0; i < n; i++) {
        shape_out[i] = z_m + (lf_disp - x_disp[i]) * si_per_disp * theta_rad;
        if (fabs(shape_out[i]) > fabs(big))
            big = shape_out[i];
    }
    for (size_t i = 0; i < n; i++)
        shape_out[i] = big != 0.0 ? shape_out[i] / big : 0.0;
}

#define FIG(nm, sum, fn, veh, app, w, h, sec, ord)                                         \
    {.name = nm, .kind = FR_ITEM_FIGURE, .summary = {.text = sum}, .width_lpx = w, .height_lpx = h,         \
     .default_vehicle = veh, .applies = app, .build = fn, .report = {sec, ord}}
/* with a remark only `flatride list` makes */
#define FIG_NOTE(nm, sum, note, fn, veh, app, w, h, sec, ord)                              \
    {.name = nm, .kind = FR_ITEM_FIGURE, .summary = {.text = sum}, .list_note = note, .width_lpx = w,     \
     .height_lpx = h, .default_vehicle = veh, .applies = app, .build = fn, .report = {sec, ord}}
#define TAB(nm, sum, fn, veh, app, sec, ord)                                               \
    {.name = nm, .kind = FR_ITEM_TABLE, .summary = {.text = sum}, .default_vehicle = veh,                \
     .applies = app, .build = fn, .report = {sec, ord}}

static const fr_figure_def k_defs[] = {
    TAB("bounce-pitch",
        FR_SUMMARY_REF("bounce/pitch: a, b, c, DI, principal modes exact and approximate, "
                       "nodes, spring centre, centres of percussion", "slides 97-101"),
        fp_build_bounce_pitch, "jaguar", fp_applies_pitch, "pitch", 1),
    TAB("olley-criteria", "Olley's criteria for a good ride, pass/fail with the numbers",
        fp_build_olley_criteria, "jaguar", fp_applies_pitch, "olley", 3),
    FIG("elevation",
        FR_SUMMARY_REF("side elevation with c.g., axles, spring centre, nodes and centres of "
                       "percussion H, J", "slide 102"),
        fp_build_elevation, "jaguar", fp_applies_elevation, 1600, 1000, "pitch", 2),
    FIG("pitch-node",
        FR_SUMMARY_REF("signed vertical displacement along the body in each principal mode",
                       "slide 104"),
        fp_build_pitch_node, "jaguar", fp_applies_pitch, 1600, 1000, "pitch", 3),
    FIG("flat-ride",
        FR_SUMMARY_REF("Olley's flat ride: zf - zr and pitch over a bump for several front/rear "
                       "frequency ratios", "slides 108-110"),
        fp_build_flat_ride, "jaguar", fp_applies_pitch, 1600, 1000, "olley", 1),
    FIG("flat-ride-speed", "the front/rear frequency ratio that minimises RMS pitch, vs speed",
        fp_build_flat_ride_speed, "jaguar", fp_applies_pitch, 1600, 1000, "olley", 2),
    /* the list says where the mode tables are; the report shows them */
    FIG_NOTE("modes", "full-car (or half-car) modes: frequencies and modal participation",
             "; its data holds the table of undamped and damped modes",
             fp_build_modes, "lightcar", fp_applies_half, 1600, 1000, "modes", 1),
    FIG("step-quarter", FR_SUMMARY_REF("quarter-car response to a road step", "seed 003"),
        fp_build_step_quarter,
        "sedan", fp_applies_quarter, 1600, 1000, "step", 1),
    FIG("step-half", "half-car response to a road step, rear wheel delayed by l/V",
        fp_build_step_half, "sedan", fp_applies_half, 1600, 1000, "step", 2),
    FIG("random-response", "quarter and half car on a seeded random road of the ISO class",
        fp_build_random_response, "sedan", fp_applies_half, 1600, 1000, "step", 3),
    TAB("step-metrics", "step-response metrics of the quarter and half car (peaks, travel, "
                        "tire load, RMS acceleration)",
        fp_build_step_metrics, "sedan", fp_applies_quarter, "step", 4),
    FIG("lmv", "low-mass vehicle: transmissibility kerb vs laden, the LMV criterion",
        fp_build_lmv, "lmv", fp_applies_lmv, 1600, 1000, "lmv", 1),
};

const fr_figure_def *fr_figures_part_pitch(size_t *count)
{
    *count = sizeof k_defs / sizeof k_defs[0];
    return k_defs;
}
