/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Vehicle internals shared by vehicle*.c and builtin*.c (not part of the public API). */
#ifndef FLATRIDE_VEHICLE_PRIVATE_H
#define FLATRIDE_VEHICLE_PRIVATE_H

#include "flatride/vehicle.h"

/* Validation applied to a numeric value (and to every element of a list). */
typedef enum fr_key_check {
    FR_CHECK_NONE,
    FR_CHECK_POSITIVE,  /* > 0 */
    FR_CHECK_NONNEG,    /* >= 0 */
    FR_CHECK_ZETA,      /* [0, 2) */
    FR_CHECK_FINITE     /* any finite value (signed offsets, percent changes) */
} fr_key_check;

typedef struct fr_key_def {
    fr_vehicle_key_info info;
    fr_key_check check;
    const char *default_value; /* parseable default ("30 mph"), NULL when none or computed */
    const char *si_default_value; /* parseable default of an SI vehicle, NULL: default_value */
    /* A default that scales another key ("0.3 x wheelbase"): default_factor times the value
     * of key default_of (a key as --set names it: a bare name or section.key); 0 / NULL when
     * the default is not one. */
    double default_factor;
    const char *default_of;
} fr_key_def;

size_t fr_key_def_count(void);
const fr_key_def *fr_key_def_at(size_t i);
/* Index of section.name (name may be an alias); (size_t)-1 if none. */
size_t fr_key_def_find(const char *section, const char *name);
/* The key table's definition of section.name (exact name or alias); NULL if none. */
const fr_key_def *fr_key_def_named(const char *section, const char *name);
bool fr_section_known(const char *section);
/* Sections in file order, NULL-terminated. */
extern const char *const fr_vehicle_sections[];

/* Stored state of one key. `given` = from the file or a --set; `derived` = computed by
 * vehicle_derive() from other keys. value/list hold the effective SI value (given, derived or
 * default). */
typedef struct fr_slot {
    bool given;
    bool derived;
    int line;               /* line in the source where given (0 for --set) */
    bool via_alias;         /* written with the key's alias (e.g. sprung_weight) */
    const fr_unit *unit;    /* unit written (NUMBER / LIST), NULL otherwise */
    char *raw;              /* value text as written (given only) */
    double value;           /* SI (NUMBER, INTEGER) */
    double *list;           /* SI (LIST) */
    size_t n_list;
    char *text;             /* TEXT, CHOICE: effective text (given or default) */
} fr_slot;

struct fr_vehicle {
    char *source;
    fr_slot *slots;         /* one per key definition, same order */
    size_t n_slots;
    int section_line[8];    /* first line of each section in fr_vehicle_sections order */
};

/* Parse one value for key k into a temporary slot (raw not set). err gets the reason with
 * "key " in front but no location. */
fr_status fr_vehicle_parse_value(const fr_key_def *k, const char *value, fr_slot *out,
                                 fr_error *err);
void fr_slot_clear(fr_slot *s);
/* Slot s (cleared first) to key k's default: NaN / empty list / empty text when it has none. */
fr_status fr_slot_set_default(const fr_key_def *k, fr_slot *s);
/* Slot s (cleared first) to key k's si_default_value (which k must have). */
fr_status fr_slot_set_si_default(const fr_key_def *k, fr_slot *s);
/* Put slot i back to its default (not given, not derived). */
fr_status fr_vehicle_slot_restore_default(fr_vehicle *v, size_t i);
/* The study defaults of an SI vehicle in SI round numbers (50 km/h, 50 mm, 0.5 kg at
 * 300 mm, 30/60/90/120 km/h) where the file gave none. */
fr_status fr_vehicle_apply_si_defaults(fr_vehicle *v);
/* Reset every slot to its default. */
fr_status fr_vehicle_reset_defaults(fr_vehicle *v);
/* Recompute derived values and check cross-key consistency; messages name `source` and the
 * line of the key concerned. */
fr_status fr_vehicle_finalize(fr_vehicle *v, fr_error *err);
/* An empty vehicle (all defaults) named after its source; NULL when out of memory. */
fr_vehicle *fr_vehicle_new_(const char *source);
/* The second half of fr_vehicle_finalize_at: with every slot that is not given at its
 * default already, the cross-key checks and the derived values. */
fr_status fr_vehicle_check_derive(fr_vehicle *v, const char *where, fr_error *err);
/* The range check fr_vehicle_parse_value makes on a number of key k read as si from text
 * (which the message shows as the reader would). */
fr_status fr_vehicle_check_number(const fr_key_def *k, const char *text, double si,
                                  fr_error *err);
/* fr_vehicle_finalize with messages "where: problem" (for --set) when where is not NULL. */
fr_status fr_vehicle_finalize_at(fr_vehicle *v, const char *where, fr_error *err);
/* Slot of "section.key" (exact names, alias allowed) or NULL. */
fr_slot *fr_vehicle_slot(const fr_vehicle *v, const char *section, const char *name);

#endif
