/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/quantity.h - what a quantity flatride exports *is*: one descriptor per quantity, all
 * of them defined in one list (flatride/quantity_list.h).
 *
 * A figure adds a number as `fr_dataset_add_scalar(ds, &FR_Q_pitch_freq_hz, f, NULL)`; the data
 * writers take the key and SI unit from the descriptor, the report its name, display kind and
 * scale, a finding looks the value up by the same symbol. A quantity that is not in the list has
 * no symbol, so a figure, finding, report row or metric that names it does not compile.
 *
 * The symbol is FR_Q_ followed by the id; the id is the export key: snake_case, ending in its SI
 * unit ("_hz", "_m", "_m_per_s2", nothing for a pure number), and it is the stem plus the unit
 * suffix, so the member of a family ("the third curve") is "<stem>_3<suffix>"
 * (fr_quantity_member_key).
 */
#ifndef FLATRIDE_QUANTITY_H
#define FLATRIDE_QUANTITY_H

#include <stdbool.h>
#include <stddef.h>

/* What a quantity measures; decides its display unit. A weight is a force (N) that the reader
 * sees as the mass it weighs, so it is a kind of its own. */
typedef enum fr_quantity_kind {
    FR_QK_NUMBER,       /* a pure number: ratio, gain, share, count (SI "1") */
    FR_QK_LENGTH,       /* m */
    FR_QK_MASS,         /* kg */
    FR_QK_FORCE,        /* N */
    FR_QK_WEIGHT,       /* N, shown as the mass it weighs (kg, lb) */
    FR_QK_TIME,         /* s */
    FR_QK_SPEED,        /* m/s */
    FR_QK_ACCELERATION, /* m/s^2 */
    FR_QK_FREQUENCY,    /* Hz */
    FR_QK_STIFFNESS,    /* N/m */
    FR_QK_DAMPING,      /* N*s/m */
    FR_QK_INERTIA,      /* kg*m^2 */
    FR_QK_ANGLE,        /* rad */
    FR_QK_WAVENUMBER,   /* cycle/m */
    FR_QK_AREA,         /* m^2 */
    FR_QK_PER_S2,       /* 1/s^2 */
    FR_QK_ANGLE_DEG,    /* an angle exported in degrees (phase) */
    FR_QK_ELEVATION_PSD,/* m^3: elevation PSD over wavenumber (m^2 per cycle/m) */
    FR_QK_SLOPE_PSD,    /* m/cycle: slope PSD level */
    FR_QK_ACCEL_PSD,    /* (m/s^2)^2/Hz */
    FR_QK_PER_S,        /* 1/s: a decay rate (an eigenvalue's real part) */
    FR_QK_CPM,          /* a frequency exported in cycles per minute (beside its Hz) */
    FR_QK_PERCENT,      /* a share exported in per cent ("%") */
    FR_QK_COUNT_
} fr_quantity_kind;

/* Flags of a descriptor. */
enum {
    FR_QF_BODY_SCALE = 1, /* a length along the body or the road: shown at body scale (ft, m) */
    FR_QF_UNLISTED = 2,   /* the value list under a figure leaves it out (a table shows it) */
    FR_QF_COURSE = 4,     /* the course's apparatus, not a design value (review profile skips) */
};

typedef struct fr_quantity {
    const char *id;         /* export key: stem + unit suffix */
    const char *stem;       /* "pitch_freq" */
    const char *unit_suffix; /* "_hz"; "" for a pure number */
    fr_quantity_kind kind;
    unsigned flags;         /* FR_QF_* */
    const char *name;       /* what the reader calls it ("pitch frequency (exact)"); NULL: the
                               report names it by the value's note */
    const char *short_name; /* the stem in words ("quarter car, body acceleration max") */
    const char *symbol;     /* "fp", "Ws"; "" when the course gives none */
    const char *si_unit;    /* "Hz", "m/s^2", "1" */
    const char *meaning;    /* one line: what it is */
    const char *reference;  /* where the course or a seed document gives it ("slide 20"); "" */
} fr_quantity;

#define FR_QUANTITY(stem, suffix, kind, flags, name, short_name, symbol, si_unit, meaning, ref) \
    extern const fr_quantity FR_Q_##stem##suffix;
#include "flatride/quantity_list.h"
#undef FR_QUANTITY

/* The number of descriptors and the i-th in list order (NULL past the end). */
size_t fr_quantity_count(void);
const fr_quantity *fr_quantity_at(size_t i);
/* The descriptor whose id is `id`; NULL when none (ids typed by users: sweep metrics). */
const fr_quantity *fr_quantity_find(const char *id);
/* "<stem>_<index><suffix>" ("rms_accel_2_m_per_s2"), truncated to size. */
void fr_quantity_member_key(const fr_quantity *q, int index, char *buf, size_t size);
/* Whether key is q's id or one of its members' keys: it ends in q's unit suffix (or q has none). */
bool fr_quantity_key_fits(const fr_quantity *q, const char *key);

#endif
