/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers shared by the quarter-car figures, and the part's entry list. */
#include <math.h>
#include <string.h>

#include "catalogue_parts.h"
#include "fig_common.h"
#include "fig_quarter.h"
#include "flatride/display_units.h"
#include "flatride/units.h"
#include "flatride/numfmt.h"
#include "flatride/quarter.h"
#include "flatride/transmissibility.h"


/* Every unit from the presentation-units table (flatride/display_units.h). */
static fq_unit fq_unit_of(fr_unit_system sys, int kind, fr_display_scale scale)
{
    const fr_display_unit *d = fr_display_unit_of(sys, kind, scale);
    return (fq_unit){d->text, d->si_per_unit};
}

fq_units fq_units_of(const fr_vehicle *v)
{
    fr_unit_system sys = fr_vehicle_unit_system(v);
    fq_units u;
    u.imperial = sys == FR_UNITS_IMPERIAL;
    u.weight = fq_unit_of(sys, FR_DISPLAY_WEIGHT, FR_SCALE_PART); /* kg or lb, as tables show it */
    u.mass = fq_unit_of(sys, FR_KIND_MASS, FR_SCALE_PART);
    u.length = fq_unit_of(sys, FR_KIND_LENGTH, FR_SCALE_BODY);
    u.short_len = fq_unit_of(sys, FR_KIND_LENGTH, FR_SCALE_PART);
    u.stiffness = fq_unit_of(sys, FR_KIND_STIFFNESS, FR_SCALE_PART);
    u.speed = fq_unit_of(sys, FR_KIND_SPEED, FR_SCALE_PART);
    u.force = fq_unit_of(sys, FR_KIND_FORCE, FR_SCALE_PART);
    u.accel = fq_unit_of(sys, FR_KIND_ACCEL, FR_SCALE_PART);
    return u;
}

double fq_show_weight(const fq_units *u, double weight_n)
{
    return weight_n / u->weight.factor;
}

fr_status fq_quarter(const fr_vehicle *v, fr_quarter_car *q, fr_error *err)
{
    fr_status st = fr_vehicle_quarter_car(v, q, err);
    if (st != FR_OK)
        return st;
    return fr_quarter_validate(q, err);
}

fr_status fq_applies_quarter(const fr_vehicle *v, fr_error *err)
{
    fr_quarter_car q;
    return fq_quarter(v, &q, err);
}

size_t fq_study_list(const fr_vehicle *v, const char *key, double *out, size_t cap)
{
    const double *vals = NULL;
    size_t n = fr_vehicle_list(v, key, &vals);
    if (n > cap)
        n = cap;
    for (size_t i = 0; i < n; i++)
        out[i] = vals[i];
    return n;
}

void fq_gain_grid(const fr_vehicle *v, double *f_hz, double *f_lo, double *f_hi)
{
    fr_study s;
    fr_vehicle_study(v, &s);
    /* 0 < freq_min < freq_max: the key table's checks and defaults */
    double lo = s.freq_min_hz, hi = s.freq_max_hz;
    fr_logspace(lo, hi, FQ_GAIN_POINTS, f_hz);
    *f_lo = lo;
    *f_hi = hi;
}

/* The smallest round value (1, 1.5, 2, 3, 4, 5, 6, 8 x 10^k) at least x; the largest at most
 * x when down. */
static double round_hz(double x, bool up)
{
    static const double steps[] = {1, 1.5, 2, 3, 4, 5, 6, 8};
    double decade = pow(10.0, floor(log10(x)));
    if (up) {
        for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++)
            if (steps[i] * decade >= x * (1 - 1e-12))
                return steps[i] * decade;
        return 10 * decade;
    }
    for (size_t i = sizeof steps / sizeof steps[0]; i-- > 0;)
        if (steps[i] * decade <= x * (1 + 1e-12))
            return steps[i] * decade;
    return decade;
}

void fq_gain_grid_covering(const fr_vehicle *v, const double *marks, size_t n, double *f_hz,
                           double *f_lo, double *f_hi)
{
    fq_gain_grid(v, f_hz, f_lo, f_hi);
    const double margin = 1.25;
    double lo = *f_lo, hi = *f_hi;
    for (size_t i = 0; i < n; i++) {
        if (!(marks[i] > 0) || !isfinite(marks[i]))
            continue;
        if (marks[i] * margin > hi)
            hi = round_hz(marks[i] * margin, true);
        if (marks[i] / margin < lo)
            lo = round_hz(marks[i] / margin, false);
    }
    if (lo != *f_lo || hi != *f_hi) {
        fr_logspace(lo, hi, FQ_GAIN_POINTS, f_hz);
        *f_lo = lo;
        *f_hi = hi;
    }
}

#define FIG(nm, sum, fn, veh, app, sec, ord)                                               \
    {.name = nm, .kind = FR_ITEM_FIGURE, .summary = {.text = sum}, .width_lpx = 1600, .height_lpx = 1000,   \
     .default_vehicle = veh, .applies = app, .build = fn, .report = {sec, ord}}
#define TAB(nm, sum, fn, veh, app, sec, ord)                                               \
    {.name = nm, .kind = FR_ITEM_TABLE, .summary = {.text = sum}, .default_vehicle = veh,                \
     .applies = app, .build = fn, .report = {sec, ord}}

static const fr_figure_def k_defs[] = {
    TAB("frequencies", "quarter-car natural frequencies: simple, intermediate, exact, 2-DOF",
        fq_build_frequencies, "course", fq_applies_quarter, "quarter", 1),
    FIG("gain", "road, axle and body gains of the quarter car, natural frequencies marked",
        fq_build_gain, "course", fq_applies_quarter, "trans", 1),
    FIG("contact-unsprung", FR_SUMMARY_REF("road contact: l_min and d_max vs unsprung weight", "slides 28, 31"),
        fq_build_contact_unsprung, "slide28", fq_applies_contact, "holding", 2),
    FIG("contact-spring", FR_SUMMARY_REF("road contact: l_min and d_max vs spring rate", "slides 29, 32"),
        fq_build_contact_spring, "slide28", fq_applies_contact, "holding", 3),
    FIG("contact-sprung", FR_SUMMARY_REF("road contact: l_min and d_max vs sprung weight", "slides 30, 33"),
        fq_build_contact_sprung, "slide28", fq_applies_contact, "holding", 4),
    TAB("contact-table",
        FR_SUMMARY_LEAD_REF("road contact parameters as the unsprung weight varies", "slide 28"),
        fq_build_contact_table, "slide28", fq_applies_contact, "holding", 1),
    FIG("road-psd", "road elevation PSD: ISO 8608 classes A-H and Gillespie rough/smooth",
        fq_build_road_psd, "course", NULL, "road", 1),
    FIG("accel-psd", FR_SUMMARY_REF("sprung acceleration spectra at several speeds", "slides 51-52"),
        fq_build_accel_psd, "course", fq_applies_quarter, "road", 3),
    FIG("gain-unsprung", FR_SUMMARY_REF("road gain for several unsprung masses", "slide 53"),
        fq_build_gain_unsprung, "course", fq_applies_quarter, "trans", 2),
    FIG("gain-mass-ratio", FR_SUMMARY_REF("road gain for several mass ratios mus/ms", "slide 54"),
        fq_build_gain_mass_ratio, "course", fq_applies_quarter, "trans", 3),
    FIG("gain-spring-ratio", FR_SUMMARY_REF("road gain for several spring ratios kt/ks", "slide 56"),
        fq_build_gain_spring_ratio, "course", fq_applies_quarter, "trans", 4),
    FIG("gain-damping", FR_SUMMARY_REF("road gain for several damping ratios", "slides 57-58"),
        fq_build_gain_damping, "course", fq_applies_quarter, "trans", 5),
    FIG("gain-tire-damping", FR_SUMMARY_REF("road gain with tire damping ct = 0 ... 0.2 cs", "slides 59-61"),
        fq_build_gain_tire_damping, "course", fq_applies_quarter, "trans", 6),
    FIG("imbalance", FR_SUMMARY_REF("wheel imbalance: axle force and sprung response vs speed", "slides 66-68"),
        fq_build_imbalance, "course", fq_applies_quarter, "imbalance", 1),
    FIG("road-profile", "seeded random road profile of the ISO class and its estimated PSD",
        fq_build_road_profile, "course", NULL, "road", 2),
    TAB("ride-comfort", "RMS sprung acceleration, ISO 2631-1 weighted, and comfort verdict",
        fq_build_ride_comfort, "course", fq_applies_quarter, "road", 4),
};

const fr_figure_def *fr_figures_part_quarter(size_t *count)
{
    *count = sizeof k_defs / sizeof k_defs[0];
    return k_defs;
}
