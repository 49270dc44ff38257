/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers shared by the pitch-plane figures, and the part's entry list. */
#include <math.h>
#include <string.h>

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
    if (fr_vehicle_full_car(v, f, NULL) == FR_OK)
        return fr_full_car_check(f, err);
    /* the half car needs neither roll inertia nor track: build it from the pitch-plane keys */
    const char *why = "the half car";
    memset(f, 0, sizeof *f);
    fr_status st = fr_vehicle_require(v, "body.sprung_mass", why, &f->sprung_mass_kg, err);
    if (st == FR_OK)
        st = fr_vehicle_require(v, "body.pitch_inertia", why, &f->pitch_inertia_kg_m2, err);
    if (st == FR_OK)
        st = fr_vehicle_require(v, "body.cg_to_front", why, &f->cg_to_front_m, err);
    if (st == FR_OK)
        st = fr_vehicle_require(v, "body.cg_to_rear", why, &f->cg_to_rear_m, err);
    if (st == FR_OK)
        st = fr_vehicle_require(v, "front.spring_rate", why, &f->spring_front_n_per_m, err);
    if (st == FR_OK)
        st = fr_vehicle_require(v, "rear.spring_rate", why, &f->spring_rear_n_per_m, err);
    if (st == FR_OK)
        st = fr_vehicle_require(v, "front.tire_rate", why, &f->tire_rate_front_n_per_m, err);
    if (st == FR_OK)
        st = fr_vehicle_require(v, "rear.tire_rate", why, &f->tire_rate_rear_n_per_m, err);
    if (st == FR_OK)
        st = fr_vehicle_require(v, "front.unsprung_mass", why, &f->unsprung_front_kg, err);
    if (st == FR_OK)
        st = fr_vehicle_require(v, "rear.unsprung_mass", why, &f->unsprung_rear_kg, err);
    if (st != FR_OK)
        return st;
    double l = f->cg_to_front_m + f->cg_to_rear_m;
    double mf = 0.5 * f->sprung_mass_kg * f->cg_to_rear_m / l;
    double mr = 0.5 * f->sprung_mass_kg * f->cg_to_front_m / l;
    double z;
    if (!fr_vehicle_value(v, "front.damper", &f->damper_front_n_s_per_m)) {
        fr_vehicle_value(v, "front.damping_ratio", &z);
        f->damper_front_n_s_per_m = 2.0 * (isfinite(z) ? z : 0.3) * sqrt(f->spring_front_n_per_m * mf);
    }
    if (!fr_vehicle_value(v, "rear.damper", &f->damper_rear_n_s_per_m)) {
        fr_vehicle_value(v, "rear.damping_ratio", &z);
        f->damper_rear_n_s_per_m = 2.0 * (isfinite(z) ? z : 0.3) * sqrt(f->spring_rear_n_per_m * mr);
    }
    fr_vehicle_value(v, "front.tire_damping", &f->tire_damping_front_n_s_per_m);
    fr_vehicle_value(v, "rear.tire_damping", &f->tire_damping_rear_n_s_per_m);
    if (!isfinite(f->tire_damping_front_n_s_per_m))
        f->tire_damping_front_n_s_per_m = 0.0;
    if (!isfinite(f->tire_damping_rear_n_s_per_m))
        f->tire_damping_rear_n_s_per_m = 0.0;
    /* placeholders the half car does not use */
    f->roll_inertia_kg_m2 = 1.0;
    f->half_track_front_m = f->half_track_rear_m = 1.0;
    return fr_full_car_check(f, err);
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
        if (strcmp(m[i].label, "roll") == 0)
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

const char *fp_fixed(double v, int decimals, char *buf, size_t size)
{
    fr_fmt_fixed(v, decimals, buf, size);
    return buf;
}

#define FIG(nm, sum, fn, veh, app, w, h)                                                     \
    {.name = nm, .kind = FR_ITEM_FIGURE, .summary = sum, .width_px = w, .height_px = h,         \
     .default_vehicle = veh, .applies = app, .build = fn}
#define TAB(nm, sum, fn, veh, app)                                                           \
    {.name = nm, .kind = FR_ITEM_TABLE, .summary = sum, .default_vehicle = veh,                \
     .applies = app, .build = fn}

static const fr_figure_def k_defs[] = {
    TAB("bounce-pitch", "bounce/pitch: a, b, c, DI, principal modes exact and approximate, nodes, "
                        "spring centre, centres of percussion (slides 97-101)",
        fp_build_bounce_pitch, "jaguar", fp_applies_pitch),
    TAB("olley-criteria", "Olley's criteria for a good ride, pass/fail with the numbers",
        fp_build_olley_criteria, "jaguar", fp_applies_pitch),
    FIG("elevation", "side elevation with c.g., axles, spring centre, nodes and centres of "
                     "percussion H, J (slide 102)",
        fp_build_elevation, "jaguar", fp_applies_elevation, 1600, 1000),
    FIG("pitch-node", "signed vertical displacement along the body in each principal mode (slide 104)",
        fp_build_pitch_node, "jaguar", fp_applies_pitch, 1600, 1000),
    FIG("flat-ride", "Olley's flat ride: zf - zr and pitch over a bump for several front/rear "
                     "frequency ratios (slides 108-110)",
        fp_build_flat_ride, "jaguar", fp_applies_pitch, 1600, 1000),
    FIG("flat-ride-speed", "the front/rear frequency ratio that minimises RMS pitch, vs speed",
        fp_build_flat_ride_speed, "jaguar", fp_applies_pitch, 1600, 1000),
    FIG("modes", "full-car (or half-car) modes: frequencies and modal participation; its data "
                 "holds the table of undamped and damped modes",
        fp_build_modes, "lightcar", fp_applies_half, 1600, 1000),
    FIG("step-quarter", "quarter-car response to a road step (seed 003)", fp_build_step_quarter,
        "sedan", fp_applies_quarter, 1600, 1000),
    FIG("step-half", "half-car response to a road step, rear wheel delayed by l/V",
        fp_build_step_half, "sedan", fp_applies_half, 1600, 1000),
    FIG("random-response", "quarter and half car on a seeded random road of the ISO class",
        fp_build_random_response, "sedan", fp_applies_half, 1600, 1000),
    TAB("step-metrics", "step-response metrics of the quarter and half car (peaks, travel, "
                        "tire load, RMS acceleration)",
        fp_build_step_metrics, "sedan", fp_applies_quarter),
    FIG("lmv", "low-mass vehicle: transmissibility kerb vs laden, the LMV criterion",
        fp_build_lmv, "lmv", fp_applies_lmv, 1600, 1000),
};

const fr_figure_def *fr_figures_part_pitch(size_t *count)
{
    *count = sizeof k_defs / sizeof k_defs[0];
    return k_defs;
}
