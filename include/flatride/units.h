/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/units.h - physical units of vehicle files: parsing "value unit", conversion to and
 * from SI. Which unit a reader sees is the presentation layer's (flatride/display_units.h,
 * which uses this table); this parser never asks it.
 *
 * Every unit belongs to one kind (mass, stiffness, ...) and converts to SI by a factor
 * (si = value * to_si). Frequency's SI unit is Hz (rad/s and cpm convert to it); angle's is rad;
 * ratio's is the plain fraction (percent = 0.01).
 *
 * A weight and a mass are both accepted where the course uses either: a quantity wanted as a
 * mass may be written with a force unit (W = m g, g = 9.80665 m/s^2 exactly), and one wanted as
 * a force may be written with a mass unit. "lb" alone is the pound (0.45359237 kg); as a force it
 * is the pound-force. Spellings are forgiving: "lb-s^2/in", "lb*s^2/in", "lb s^2/in",
 * "lbf-sec^2/in" are one unit; case is ignored; "²" reads as "^2".
 */
#ifndef FLATRIDE_UNITS_H
#define FLATRIDE_UNITS_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/status.h"
#include "flatride/unit_constants.h" /* the conversion factors (FR_IN_M, ...) */


typedef enum fr_unit_kind {
    FR_KIND_RATIO,       /* dimensionless: bare number or percent (SI: fraction) */
    FR_KIND_MASS,        /* kg */
    FR_KIND_FORCE,       /* N */
    FR_KIND_LENGTH,      /* m */
    FR_KIND_TIME,        /* s */
    FR_KIND_SPEED,       /* m/s */
    FR_KIND_ACCEL,       /* m/s^2 */
    FR_KIND_FREQUENCY,   /* Hz */
    FR_KIND_STIFFNESS,   /* N/m */
    FR_KIND_DAMPING,     /* N s/m */
    FR_KIND_INERTIA,     /* kg m^2 */
    FR_KIND_ANGLE,       /* rad */
    FR_KIND_WAVENUMBER,  /* cycle/m */
    FR_KIND_COUNT_
} fr_unit_kind;

typedef enum fr_unit_system { FR_UNITS_SI, FR_UNITS_IMPERIAL } fr_unit_system;

typedef struct fr_unit {
    const char *name;     /* canonical spelling, e.g. "lb*s^2/in" ("" for the bare ratio) */
    fr_unit_kind kind;
    double to_si;         /* si = value * to_si */
    const char *aliases;  /* extra spellings separated by '|', or NULL */
} fr_unit;

/* The unit table (every accepted unit, in a stable order). */
size_t fr_unit_count(void);
const fr_unit *fr_unit_at(size_t i);

/* Look a unit up by any accepted spelling; NULL if unknown. "" finds the bare ratio. */
const fr_unit *fr_unit_find(const char *spelling);

/* "stiffness"; examples of its units for messages ("lb/in, N/m"); SI unit name ("N/m"). */
const char *fr_unit_kind_name(fr_unit_kind kind);
const char *fr_unit_kind_examples(fr_unit_kind kind);
const char *fr_unit_kind_si(fr_unit_kind kind);

/* Plain conversions with the unit's own kind. */
double fr_unit_to_si(const fr_unit *unit, double value);
double fr_unit_from_si(const fr_unit *unit, double si_value);

/* Conversion of a value written in `unit` to SI of kind `want` (mass <-> force through g).
 * Returns false when the unit cannot express that kind. */
bool fr_unit_to_si_as(const fr_unit *unit, fr_unit_kind want, double value, double *si_out);
/* Inverse: SI value of kind `have` expressed in `unit` (mass <-> force through g). */
bool fr_unit_from_si_as(const fr_unit *unit, fr_unit_kind have, double si_value,
                        double *value_out);

/* Parse "3118 lb", "1.907 lb-s^2/in", "0.3" (ratio only), "25 %" into SI of kind `want`.
 * On failure: FR_ERR_INPUT and a message without location (the caller adds "file:line: key ")
 * such as "needs a stiffness (e.g. lb/in, N/m), got kg (mass)", "is not a number: 'abc'",
 * "is not finite", "has no unit (needs a length, e.g. in, mm, m)".
 * unit_out (may be NULL) receives the unit written. */
fr_status fr_quantity_parse(const char *text, fr_unit_kind want, double *si_out,
                            const fr_unit **unit_out, fr_error *err);

/* The number at the start of s as fr_quantity_parse reads it: [+-]digits[.digits][e[+-]digits]
 * (no blanks before it, no hex, "inf" or "nan"); *end is just after it. False when s does
 * not start with such a number; a number too large for a double reads as infinite. */
bool fr_number_scan(const char *s, double *value, const char **end);

/* Whether a unit of the table is an imperial one (any of its factors is: lb, slug, in, ft,
 * mph, mi); the vehicle file's unit system is the one most of its units belong to. */
bool fr_unit_is_imperial(const fr_unit *u);

/* "imperial" / "si"; parse returns false for anything else. */
const char *fr_unit_system_name(fr_unit_system system);
bool fr_unit_system_parse(const char *text, fr_unit_system *out);

#endif
