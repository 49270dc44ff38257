/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/display_units.h - the presentation-units layer: the one table of the units a reader
 * sees. Every table, caption, finding, worked example, figure axis and legend takes its unit
 * from here, so one document speaks one unit system.
 *
 * Per unit system there is one display unit per quantity kind, and for lengths (and the
 * accelerations and areas built on them) a second, body-scale unit:
 *   part scale  in | mm      deflections, travel, heights, radii, bump heights
 *   body scale  ft | m       wheelbase, positions along the body (nodes, centres of
 *                            percussion, spring centre), radius of gyration, road wavelengths
 * The rule for a group of lengths shown together (one table column, one list, one sentence):
 * body scale when the largest of them is at least FR_DISPLAY_BODY_SCALE_M, else part scale
 * (fr_display_scale_for). Weights are shown as masses in kg (si) and as pounds (imperial), as
 * the course writes them; frequency is Hz in both.
 *
 * Data exports never use this layer: they stay SI.
 */
#ifndef FLATRIDE_DISPLAY_UNITS_H
#define FLATRIDE_DISPLAY_UNITS_H

#include <stddef.h>

#include "flatride/quantity.h"
#include "flatride/units.h"

/* A group of lengths whose largest is at least this many metres is shown at body scale. */
#define FR_DISPLAY_BODY_SCALE_M 1.0

typedef enum fr_display_scale { FR_SCALE_PART, FR_SCALE_BODY } fr_display_scale;

/* Quantities that are not one of the unit kinds of vehicle files. */
typedef enum fr_display_extra {
    FR_DISPLAY_AREA = FR_KIND_COUNT_, /* m^2: K^2, products of positions */
    FR_DISPLAY_PER_S2,                /* 1/s^2: a and c of the pitch plane */
    FR_DISPLAY_WEIGHT,                /* N of weight, shown as the mass it weighs (kg, lb) */
    FR_DISPLAY_ELEVATION_PSD,         /* m^3 = m^2/(cycle/m): road elevation PSD over wavenumber */
    FR_DISPLAY_SLOPE_PSD,             /* m/cycle: road slope PSD level (Gillespie's G0) */
    FR_DISPLAY_KIND_COUNT_
} fr_display_extra;

typedef struct fr_display_unit {
    const char *ascii;    /* "lb*s/in", "m/s^2"; "" for ratios (plain text, charts) */
    const char *text;     /* "lb·s/in", "m/s²" (UTF-8, for HTML and chart text) */
    double si_per_unit;   /* si = shown * si_per_unit (weights: kg or lb of mass per N) */
} fr_display_unit;

/* The display unit of kind (an fr_unit_kind or fr_display_extra) at scale in system; never
 * NULL for a kind below FR_DISPLAY_KIND_COUNT_ (NULL otherwise). Force is shown as the weight
 * it equals (kg, lb), so force's si_per_unit converts N. */
const fr_display_unit *fr_display_unit_of(fr_unit_system system, int kind,
                                          fr_display_scale scale);

/* The vehicle-file spelling ("lbf", "N/mm", "in", "m") of the unit a single value of `kind` is
 * written in where the text must read back as a vehicle file (`vehicle show`, Table 1, sweep
 * axes; fr_unit_display finds the parseable unit): the part-scale display unit, except a length
 * (SI: m, imperial: in, where no group decides the scale), a mass (the mass pound) and a force
 * (lbf: "lb" parses as a mass). NULL for a kind that is not an fr_unit_kind. */
const char *fr_display_value_unit(fr_unit_system system, fr_unit_kind kind);

/* The scale for a group of lengths whose largest magnitude is max_abs_m (NaN: part). */
fr_display_scale fr_display_scale_for(double max_abs_m);

/* SI value in the display unit. */
double fr_display_from_si(const fr_display_unit *u, double si);

/* "7.02 in", "1.12 Hz", "0.3" with `sig` significant digits; "n/a" for NaN, "∞" for
 * infinities. */
void fr_display_format(const fr_display_unit *u, double si, int sig, char *buf, size_t n);

/* The display kind of a quantity (an fr_unit_kind or fr_display_extra): a weight is
 * FR_DISPLAY_WEIGHT, so every weight in a document shows in kg (si) or lb (imperial) whatever
 * table, list or figure it is in; -1 for the kinds shown as they are exported (pure numbers,
 * phases in degrees, acceleration spectral densities). */
int fr_display_kind_of(const fr_quantity *q);
/* The vehicle-file unit kind a value of q is written in (flatride/units.h): a weight is a
 * force, a pure number a ratio; false for a quantity no vehicle-file unit describes (areas,
 * 1/s^2, phases in degrees, spectral densities, cpm, per cent), shown as exported. */
bool fr_display_unit_kind_of(const fr_quantity *q, fr_unit_kind *kind);
/* The display scale of q's values shown one by one: body scale for a length along the body or
 * the road (FR_QF_BODY_SCALE), else part scale. */
fr_display_scale fr_display_scale_of(const fr_quantity *q);

/* The parseable unit (flatride/units.h) that a value of `kind` is written in when shown alone
 * in vehicle-file spelling (`vehicle show`, Table 1, sweep axes): the unit
 * fr_display_value_unit chooses, found in the parser's table. NULL for an unknown kind.
 * (display_value_unit.c: the presentation layer asks the parser, never the other way.) */
const fr_unit *fr_unit_display(fr_unit_kind kind, fr_unit_system system);

/* ---- units beyond one kind's (display_units_more.c) ---- */
/* "imperial" / "SI", as a document names its unit system. */
const char *fr_display_system_label(fr_unit_system system);
/* The system and the units a reader meets most: "imperial (in, ft, lb, mph)",
 * "SI (mm, m, kg, km/h)" (part and body length, mass, speed). */
void fr_display_system_summary(fr_unit_system system, char *buf, size_t n);

/* The matrices of M q'' + C q' + K q = input. */
typedef enum fr_display_matrix {
    FR_MATRIX_MASS,
    FR_MATRIX_DAMPING,
    FR_MATRIX_STIFFNESS
} fr_display_matrix;
/* The unit of an entry of `matrix` between two coordinates of which `rotations` (0, 1, 2) are
 * rotations (pitch, roll: rad) and the others displacements (m): 0 is the kind's own unit
 * (mass, damping, stiffness), 2 in the mass matrix the inertia's; the others are the force (or
 * moment) unit per radian. NULL for a bad argument. */
const fr_display_unit *fr_display_matrix_unit(fr_unit_system system, fr_display_matrix matrix,
                                              int rotations);

#endif
