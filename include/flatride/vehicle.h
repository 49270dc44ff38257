/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/vehicle.h - a vehicle and its study settings, read from a human-edited INI file.
 *
 * Every physical value carries a unit (`sprung_weight = 3118 lb`, `ride_rate = 2364 lb/ft`);
 * values are held in SI. Each key knows whether the file (or a --set) gave it, so that a feature
 * whose inputs are absent can be left out rather than filled silently. `flatride vehicle keys`
 * lists every key (fr_vehicle_key_at); the summary:
 *
 *  [vehicle]  name, title, notes (text); units = imperial | si (how reports show values)
 *  [body]     sprung_mass (alias sprung_weight: a mass or a weight), pitch_inertia (or
 *             dynamic_index = J/(Ms lf lr)), roll_inertia, wheelbase, cg_to_front, cg_to_rear,
 *             cg_height, track_front, track_rear (full track widths)
 *  [front] [rear]  per END; rates per wheel unless named "axle":
 *             ride_rate (AXLE ride rate, both wheels, suspension and tire in series: the course's
 *             kf, kr), spring_rate (suspension rate at the wheel, per wheel), tire_rate (per
 *             wheel), damping_ratio (of the end on its share of the sprung mass, default 0.3)
 *             or damper (alias damping: coefficient at the wheel, per wheel), tire_damping,
 *             unsprung_mass (alias unsprung_weight, per wheel), corner_weight (static sprung
 *             load on one wheel; the course uses the tire load)
 *  [quarter]  the quarter-car corner: sprung_mass/sprung_weight, unsprung_mass/unsprung_weight,
 *             laden_sprung_mass, spring_rate, tire_rate, damping_ratio (cs / 2 sqrt(ks ms),
 *             default 0.3) or damping (alias damper), tire_damping (default 0);
 *             corner = front | rear (which end to derive it from when the section gives no
 *             masses or rates; default front)
 *  [geometry] wheel_radius, rolling_radius, front_overhang, rear_overhang (axle to bumper),
 *             body_height, ground_clearance, bonnet_height, seat_front, seat_rear (distance
 *             behind the front axle), style = sports | saloon | hatchback | generic
 *  [study]    speed, bump_height, bump_length, road_class (A..H), road = rough | smooth,
 *             road_nu0, seed, road_length, duration, imbalance_mass, imbalance_radius,
 *             freq_min, freq_max, speed_min, speed_max, model = uncoupled | coupled, and sweep
 *             lists (one unit after the numbers, e.g. `speeds = 20, 40, 60 mph`): speeds,
 *             unsprung_changes, unsprung_gain_changes, damping_ratios, mass_ratios, spring_ratios, tire_damping_ratios,
 *             frequency_ratios
 *
 * Keys are written "section.key"; a bare key is accepted where it names one key only
 * (fr_vehicle_set, fr_vehicle_value). Derived values: an absent sprung mass, cg_to_front or
 * cg_to_rear is derived from corner weights and the wheelbase; an absent wheelbase from
 * lf + lr; a pitch inertia from dynamic_index; an axle ride rate from spring and tire rates
 * (2 ks kt / (ks + kt)). Derived values count as present.
 */
#ifndef FLATRIDE_VEHICLE_H
#define FLATRIDE_VEHICLE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "flatride/model_params.h"
#include "flatride/status.h"
#include "flatride/strbuf.h"
#include "flatride/units.h"

typedef struct fr_vehicle fr_vehicle;

/* ---- loading (NULL and a "file:line: problem" message in err on failure) ---- */
/* source_name names the text in messages ("jaguar.ini", "builtin:jaguar"). */
fr_vehicle *fr_vehicle_parse(const char *text, size_t len, const char *source_name,
                             fr_error *err);
fr_vehicle *fr_vehicle_load_file(const char *path, fr_error *err);
fr_vehicle *fr_vehicle_load_builtin(const char *name, fr_error *err); /* FR_ERR_NOT_FOUND */
fr_vehicle *fr_vehicle_clone(const fr_vehicle *v);                    /* NULL: out of memory */
void fr_vehicle_destroy(fr_vehicle *v);                               /* NULL is a no-op */

/* One --set override: "key=value" or "section.key=value" (spaces around '=' allowed), with the
 * same validation as the file; messages start with "--set: ". On failure v is unchanged.
 * A bare key that several sections have is set wherever the vehicle has it (given or
 * derived), or, when it has none and the key has a default (damping_ratio, tire_damping),
 * in all of them; otherwise it is ambiguous. An override replaces the keys it contradicts:
 * damping_ratio <-> damper, pitch_inertia <-> dynamic_index, ride_rate -> spring_rate (which
 * then follows from ride and tire rate), cg_to_front -> cg_to_rear (follows the wheelbase),
 * wheelbase -> cg_to_rear. */
fr_status fr_vehicle_set(fr_vehicle *v, const char *assignment, fr_error *err);

/* fr_vehicle_set of a number key for a sweep's points: "key=written" where written (such as
 * "35000 N/m") reads as si_value in unit (as the reader found it, NULL for a bare number),
 * with the same checks, the same replaced keys and the same messages, but without reading
 * the text again, copying the vehicle or restoring every default: only the keys it gives up
 * and the derived values are computed again (microseconds, not the whole vehicle). v must
 * be finalized (loaded, or from fr_vehicle_set / fr_vehicle_set_si). On failure v is left
 * half-changed: destroy it or replace it with a fresh copy. Keys that are not numbers go
 * through fr_vehicle_set. */
fr_status fr_vehicle_set_si(fr_vehicle *v, const char *key, double si_value,
                            const fr_unit *unit, const char *written, fr_error *err);

typedef struct fr_vehicle_key_info fr_vehicle_key_info; /* below */
/* Where a --set of `key` lands on this vehicle, without changing it (same resolution and
 * messages as fr_vehicle_set): a sweep uses it to label its axis and mark the vehicle's own
 * value. */
typedef struct fr_vehicle_set_target {
    char key[96];                      /* "front.ride_rate": the first key it lands on */
    size_t n_keys;                     /* keys it lands on (a bare damping_ratio: front, rear) */
    const fr_vehicle_key_info *info;   /* that key's catalogue entry */
    const fr_unit *unit;               /* NUMBER/LIST: the unit the vehicle wrote it in, or its
                                          unit system's display unit; NULL otherwise */
    bool present;                      /* given or derived */
    double si_value;                   /* NUMBER/INTEGER: current value, SI (a default when
                                          absent, NaN when it has none) */
} fr_vehicle_set_target;
fr_status fr_vehicle_set_target_of(const fr_vehicle *v, const char *key,
                                   fr_vehicle_set_target *out, fr_error *err);

/* ---- identity and display ---- */
const char *fr_vehicle_name(const fr_vehicle *v);    /* [vehicle] name (required) */
const char *fr_vehicle_title(const fr_vehicle *v);   /* title, or the name when absent */
const char *fr_vehicle_notes(const fr_vehicle *v);   /* "" when absent */
const char *fr_vehicle_source(const fr_vehicle *v);  /* the source name it was parsed from */
/* Given values outside their key's plausible (soft) range, one line each appended to out
 * ("mycar.ini:12: warning: quarter.unsprung_mass = 1 kg is outside the plausible range 5 to
 * 500 kg", "--set: warning: ..." for an override); returns the count. The hard range is
 * enforced when loading (an error); these values load and compute, but are unlike a car. */
size_t fr_vehicle_warnings(const fr_vehicle *v, fr_strbuf *out);
fr_unit_system fr_vehicle_unit_system(const fr_vehicle *v);

/* ---- generic access by key ("section.key" or an unambiguous bare key) ---- */
/* true when the file, a --set or a derivation gave the key. Unknown keys are false. */
bool fr_vehicle_has(const fr_vehicle *v, const char *key);
/* true when the key was derived from others (not given by the file or a --set). */
bool fr_vehicle_derived(const fr_vehicle *v, const char *key);
/* Numeric key in SI: returns presence; *si_value gets the value, or the key's documented
 * default when absent (NaN when it has none). */
bool fr_vehicle_value(const fr_vehicle *v, const char *key, double *si_value);
/* The same, but an absent key without default is FR_ERR_INPUT:
 * "vehicle 'jaguar' has no quarter.unsprung_mass (needed for ...)" with `purpose` filled in. */
fr_status fr_vehicle_require(const fr_vehicle *v, const char *key, const char *purpose,
                             double *si_value, fr_error *err);
/* List key in SI: number of values (the default list when absent); *values valid until the
 * vehicle changes. */
size_t fr_vehicle_list(const fr_vehicle *v, const char *key, const double **values);
/* Text key: the text, or its default ("" when none). */
const char *fr_vehicle_text(const fr_vehicle *v, const char *key);

/* ---- model records (FR_ERR_INPUT naming the first missing input when incomplete) ---- */
/* [quarter] when given, else the corner named by quarter.corner: ms = corner_weight (or
 * Ms x share / 2), mus, ks = spring_rate (or from the axle ride rate and tire rate), kt, cs. */
fr_status fr_vehicle_quarter_car(const fr_vehicle *v, fr_quarter_car *out, fr_error *err);
/* Ms, J, lf, lr, kf and kr (axle ride rates), damping ratios (default 0.3). */
fr_status fr_vehicle_pitch_plane(const fr_vehicle *v, fr_pitch_plane *out, fr_error *err);
/* Per-wheel rates (spring from ride rate and tire rate when only those are given), dampers
 * from damping ratios on each wheel's share of Ms (flatride/damping.h) when no damper is given. */
fr_status fr_vehicle_full_car(const fr_vehicle *v, fr_full_car *out, fr_error *err);
/* The bounce-pitch half car: the full car when the file has one, else the same record from the
 * pitch-plane keys alone (no roll inertia or track needed; both set to 1, unused by the half
 * car). Not validated: call fr_full_car_check. */
fr_status fr_vehicle_half_car(const fr_vehicle *v, fr_full_car *out, fr_error *err);

/* Study settings with their defaults applied (see `flatride vehicle keys`). */
typedef struct fr_study {
    double speed_m_per_s;          /* 30 mph */
    double bump_height_m;          /* 2 in */
    double bump_length_m;          /* 0 = a step */
    char road_class;               /* 'A'..'H', default 'C' */
    bool road_smooth;              /* road = smooth (Gillespie G0 1.25e-6), default rough */
    double road_nu0_cycle_per_m;   /* 0.05 cycle/ft */
    uint64_t seed;                 /* 1 */
    double road_length_m;          /* 200 m */
    double duration_s;             /* 3 s */
    double time_step_s;            /* 0.5 ms: step and bump responses */
    double peak_time_step_s;       /* 0.1 ms: step-response peak values */
    double random_time_step_s;     /* 1 ms: random-road responses */
    double random_duration_min_s;  /* 5 s: shortest random-road record */
    double random_rms_start_s;     /* 1 s: start-up left out of random-road RMS values */
    double flat_ride_time_step_s;  /* 1 ms: flat-ride traces */
    double imbalance_mass_kg;      /* 1 lb */
    double imbalance_radius_m;     /* 12 in */
    double freq_min_hz, freq_max_hz;       /* 0.1 .. 25 Hz */
    double speed_min_m_per_s, speed_max_m_per_s; /* 20 .. 130 mph */
    bool model_coupled;            /* model = coupled */
} fr_study;
void fr_vehicle_study(const fr_vehicle *v, fr_study *out);

/* Side-elevation geometry; a key the file lacks takes the key table's default (the overhangs
 * a share of the wheelbase: NaN without one). The defaults in the comments are the table's. */
typedef struct fr_geometry {
    double wheelbase_m;            /* NaN when the vehicle has none */
    double cg_to_front_m;          /* NaN when unknown */
    double cg_height_m;            /* default 0.5 m */
    double wheel_radius_m;         /* default 0.30 m */
    double rolling_radius_m;       /* default wheel_radius (the course car gives slide 67's 14.09 in) */
    double front_overhang_m;       /* default 0.30 x wheelbase */
    double rear_overhang_m;        /* default 0.30 x wheelbase */
    double body_height_m;          /* default 1.40 m */
    double ground_clearance_m;     /* default 0.15 m */
    double bonnet_height_m;        /* default 0.80 m */
    double seat_front_m;           /* behind the front axle; NaN when absent */
    double seat_rear_m;            /* NaN when absent */
    const char *style;             /* "sports" | "saloon" | "hatchback" | "generic" */
} fr_geometry;
void fr_vehicle_geometry(const fr_vehicle *v, fr_geometry *out);

/* ---- formatting for tables and reports ---- */
/* A key's value in the unit the file wrote it in ("2364 lb/ft"); "" when absent. */
void fr_vehicle_format_key(const fr_vehicle *v, const char *key, char *buf, size_t buf_size);
/* An SI value of a kind in the vehicle's unit system, `sig` significant digits, with unit
 * ("3118 lb", "1414 kg"). sig <= 0 picks 4. */
void fr_vehicle_format_si(const fr_vehicle *v, fr_unit_kind kind, double si_value, int sig,
                          char *buf, size_t buf_size);

/* An SI value of a key's kind in the unit the file wrote that key in (the system's display
 * unit when the key was not given), `sig` significant digits (<= 0 picks 4): a swept spring
 * rate shown as "2000 lb/ft" beside the file's "2364.0 lb/ft". "" for unknown keys. */
void fr_vehicle_format_as_key(const fr_vehicle *v, const char *key, double si_value, int sig,
                              char *buf, size_t buf_size);

/* The vehicle as an INI file (current values including --set overrides, in the units the
 * file used), loadable again. */
fr_status fr_vehicle_write_ini(const fr_vehicle *v, fr_strbuf *out, fr_error *err);

/* ---- the key catalogue (for `flatride vehicle keys` and the README) ---- */
typedef enum fr_key_type {
    FR_KEY_NUMBER, /* one value with a unit of `kind` */
    FR_KEY_LIST,   /* numbers then one unit of `kind` */
    FR_KEY_TEXT,   /* free text */
    FR_KEY_CHOICE, /* one word of `choices` */
    FR_KEY_INTEGER /* a non-negative integer */
} fr_key_type;
/* At most this many values in a [study] list (speeds, mass_ratios, ...): each becomes one
 * curve of a sweep, with its own colour and legend line. Longer lists are refused. */
#define FR_SWEEP_MAX_VALUES 16

struct fr_vehicle_key_info {
    const char *section;       /* "body" */
    const char *name;          /* "sprung_mass" */
    const char *alias;         /* "sprung_weight" or NULL */
    fr_key_type type;
    fr_unit_kind kind;         /* NUMBER and LIST */
    const char *choices;       /* CHOICE: "imperial|si" */
    const char *default_text;  /* "0.3", "30 mph", "" when none */
    const char *meaning;       /* one line */
    /* NUMBER and LIST, in SI (NAN: no bound): outside [soft_min, soft_max] loading warns
     * (fr_vehicle_warning_at), outside [hard_min, hard_max] it fails naming the key; the
     * hard range is what the models can resolve. */
    struct { double soft_min, soft_max, hard_min, hard_max; } range;
};
size_t fr_vehicle_key_count(void);
const fr_vehicle_key_info *fr_vehicle_key_at(size_t i);

/* ---- built-in vehicles: INI text embedded in the program ---- */
typedef struct fr_builtin {
    const char *name;     /* "jaguar" */
    const char *summary;  /* one line */
    const char *text;     /* the INI file, as `flatride vehicle show NAME` prints it */
} fr_builtin;
size_t fr_builtin_count(void);
const fr_builtin *fr_builtin_at(size_t i);
const fr_builtin *fr_builtin_find(const char *name); /* NULL if unknown */

/* ---- a -v word: one rule for every command, check list and check run ---- */
/* Whether spec names a vehicle file: it contains '/' or ends in ".ini" (any case), or it is
 * no built-in's name and a regular file of that name exists. A built-in name names the
 * built-in even when a file of that name is in the current directory. */
bool fr_vehicle_spec_is_file(const char *spec);
/* The vehicle spec names (fr_vehicle_spec_is_file decides). FR_ERR_USAGE "-v X: no such
 * built-in vehicle or file (built-ins: ...)" when it names neither. */
fr_vehicle *fr_vehicle_load_spec(const char *spec, fr_error *err);

#endif
