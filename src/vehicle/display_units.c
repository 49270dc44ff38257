/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The presentation-units table (flatride/display_units.h): the one place display units live. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "flatride/display_units.h"
#include "flatride/numfmt.h"

#define IN_S2 FR_IN_M

typedef struct row {
    fr_display_unit part, body;
} row;

/* [system][kind]: part scale, body scale (the same unit where the kind has one scale). */
#define SAME(a, t, f) {{a, t, f}, {a, t, f}}
static const row k_si[FR_DISPLAY_KIND_COUNT_] = {
    [FR_KIND_RATIO] = SAME("", "", 1.0),
    [FR_KIND_MASS] = SAME("kg", "kg", 1.0),
    [FR_KIND_FORCE] = SAME("N", "N", 1.0),
    [FR_DISPLAY_WEIGHT] = SAME("kg", "kg", FR_G_M_PER_S2), /* a weight, shown as its mass */
    [FR_KIND_LENGTH] = {{"mm", "mm", 1e-3}, {"m", "m", 1.0}},
    [FR_KIND_TIME] = SAME("s", "s", 1.0),
    [FR_KIND_SPEED] = SAME("km/h", "km/h", 1.0 / 3.6),
    [FR_KIND_ACCEL] = SAME("m/s^2", "m/s\xc2\xb2", 1.0),
    [FR_KIND_FREQUENCY] = SAME("Hz", "Hz", 1.0),
    [FR_KIND_STIFFNESS] = SAME("N/mm", "N/mm", 1e3),
    [FR_KIND_DAMPING] = SAME("N*s/m", "N\xc2\xb7s/m", 1.0),
    [FR_KIND_INERTIA] = SAME("kg*m^2", "kg\xc2\xb7m\xc2\xb2", 1.0),
    [FR_KIND_ANGLE] = SAME("deg", "\xc2\xb0", M_PI / 180.0),
    [FR_KIND_WAVENUMBER] = SAME("cycle/m", "cycle/m", 1.0),
    [FR_DISPLAY_AREA] = {{"mm^2", "mm\xc2\xb2", 1e-6}, {"m^2", "m\xc2\xb2", 1.0}},
    [FR_DISPLAY_PER_S2] = SAME("1/s^2", "s\xe2\x81\xbb\xc2\xb2", 1.0),
    [FR_DISPLAY_ELEVATION_PSD] = SAME("m^2/(cycle/m)", "m\xc2\xb2/(cycle/m)", 1.0),
    [FR_DISPLAY_SLOPE_PSD] = SAME("m/cycle", "m/cycle", 1.0),
};
static const row k_imperial[FR_DISPLAY_KIND_COUNT_] = {
    [FR_KIND_RATIO] = SAME("", "", 1.0),
    [FR_KIND_MASS] = SAME("lb", "lb", FR_LB_KG),
    [FR_KIND_FORCE] = SAME("lb", "lb", FR_LBF_N), /* the course writes lb for lbf */
    [FR_DISPLAY_WEIGHT] = SAME("lb", "lb", FR_LBF_N),
    [FR_KIND_LENGTH] = {{"in", "in", FR_IN_M}, {"ft", "ft", FR_FT_M}},
    [FR_KIND_TIME] = SAME("s", "s", 1.0),
    [FR_KIND_SPEED] = SAME("mph", "mph", FR_MPH_M_PER_S),
    [FR_KIND_ACCEL] = {{"in/s^2", "in/s\xc2\xb2", IN_S2}, {"ft/s^2", "ft/s\xc2\xb2", FR_FT_M}},
    [FR_KIND_FREQUENCY] = SAME("Hz", "Hz", 1.0),
    [FR_KIND_STIFFNESS] = SAME("lb/in", "lb/in", FR_LBF_N / FR_IN_M),
    [FR_KIND_DAMPING] = SAME("lb*s/in", "lb\xc2\xb7s/in", FR_LBF_N / FR_IN_M),
    [FR_KIND_INERTIA] = SAME("lb*ft*s^2", "lb\xc2\xb7" "ft\xc2\xb7s\xc2\xb2", FR_LBF_N * FR_FT_M),
    [FR_KIND_ANGLE] = SAME("deg", "\xc2\xb0", M_PI / 180.0),
    [FR_KIND_WAVENUMBER] = SAME("cycle/ft", "cycle/ft", 1.0 / FR_FT_M),
    [FR_DISPLAY_AREA] = {{"in^2", "in\xc2\xb2", FR_IN_M * FR_IN_M},
                         {"ft^2", "ft\xc2\xb2", FR_FT_M * FR_FT_M}},
    [FR_DISPLAY_PER_S2] = SAME("1/s^2", "s\xe2\x81\xbb\xc2\xb2", 1.0),
    /* as Gillespie writes them: ft^2/(cycle/ft) = ft^3, and G0 in ft/cycle */
    [FR_DISPLAY_ELEVATION_PSD] = SAME("ft^2/(cycle/ft)", "ft\xc2\xb2/(cycle/ft)",
                                      FR_FT_M * FR_FT_M * FR_FT_M),
    [FR_DISPLAY_SLOPE_PSD] = SAME("ft/cycle", "ft/cycle", FR_FT_M),
};
#undef SAME

const fr_display_unit *fr_display_unit_of(fr_unit_system system, int kind, fr_display_scale scale)
{
    if (kind < 0 || kind >= FR_DISPLAY_KIND_COUNT_)
        return NULL;
    const row *r = system == FR_UNITS_IMPERIAL ? &k_imperial[kind] : &k_si[kind];
    return scale == FR_SCALE_BODY ? &r->body : &r->part;
}

const char *fr_display_value_unit(fr_unit_system system, fr_unit_kind kind)
{
    if ((int)kind < 0 || kind >= FR_KIND_COUNT_)
        return NULL;
    bool imperial = system == FR_UNITS_IMPERIAL;
    switch (kind) {
    case FR_KIND_LENGTH: return imperial ? "in" : "m";
    case FR_KIND_MASS: return imperial ? "lb" : "kg";
    case FR_KIND_FORCE: return imperial ? "lbf" : "N";
    default: return fr_display_unit_of(system, (int)kind, FR_SCALE_PART)->ascii;
    }
}

fr_display_scale fr_display_scale_for(double max_abs_m)
{
    return fabs(max_abs_m) >= FR_DISPLAY_BODY_SCALE_M ? FR_SCALE_BODY : FR_SCALE_PART;
}

double fr_display_from_si(const fr_display_unit *u, double si)
{
    return si / u->si_per_unit;
}

void fr_display_format(const fr_display_unit *u, double si, int sig, char *buf, size_t n)
{
    if (!isfinite(si)) {
        snprintf(buf, n, "%s", isnan(si) ? "n/a" : si > 0 ? "\xe2\x88\x9e" : "\xe2\x88\x92\xe2\x88\x9e");
        return;
    }
    char num[64];
    fr_fmt_sig(fr_display_from_si(u, si), sig, num, sizeof num);
    if (u->text[0])
        snprintf(buf, n, "%s %s", num, u->text);
    else
        snprintf(buf, n, "%s", num);
}

bool fr_display_unit_kind_of(const fr_quantity *q, fr_unit_kind *kind)
{
    const int k = fr_display_kind_of(q);
    if (q && q->kind == FR_QK_NUMBER)
        *kind = FR_KIND_RATIO;
    else if (k == FR_DISPLAY_WEIGHT)
        *kind = FR_KIND_FORCE;
    else if (k >= 0 && k < FR_KIND_COUNT_)
        *kind = (fr_unit_kind)k;
    else
        return false;
    return true;
}

int fr_display_kind_of(const fr_quantity *q)
{
    static const int kinds[FR_QK_COUNT_] = {
        [FR_QK_NUMBER] = -1,
        [FR_QK_LENGTH] = FR_KIND_LENGTH,
        [FR_QK_MASS] = FR_KIND_MASS,
        [FR_QK_FORCE] = FR_KIND_FORCE,
        [FR_QK_WEIGHT] = FR_DISPLAY_WEIGHT,
        [FR_QK_TIME] = FR_KIND_TIME,
        [FR_QK_SPEED] = FR_KIND_SPEED,
        [FR_QK_ACCELERATION] = FR_KIND_ACCEL,
        [FR_QK_FREQUENCY] = FR_KIND_FREQUENCY,
        [FR_QK_STIFFNESS] = FR_KIND_STIFFNESS,
        [FR_QK_DAMPING] = FR_KIND_DAMPING,
        [FR_QK_INERTIA] = FR_KIND_INERTIA,
        [FR_QK_ANGLE] = FR_KIND_ANGLE,
        [FR_QK_WAVENUMBER] = FR_KIND_WAVENUMBER,
        [FR_QK_AREA] = FR_DISPLAY_AREA,
        [FR_QK_PER_S2] = FR_DISPLAY_PER_S2,
        [FR_QK_ANGLE_DEG] = -1,
        [FR_QK_ELEVATION_PSD] = FR_DISPLAY_ELEVATION_PSD,
        [FR_QK_SLOPE_PSD] = FR_DISPLAY_SLOPE_PSD,
        [FR_QK_ACCEL_PSD] = -1,
        [FR_QK_PER_S] = -1,
        [FR_QK_CPM] = -1,
        [FR_QK_PERCENT] = -1,
    };
    return q && (unsigned)q->kind < FR_QK_COUNT_ ? kinds[q->kind] : -1;
}

fr_display_scale fr_display_scale_of(const fr_quantity *q)
{
    return q && (q->flags & FR_QF_BODY_SCALE) ? FR_SCALE_BODY : FR_SCALE_PART;
}
