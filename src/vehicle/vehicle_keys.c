/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vehicle file's keys: one table for parsing, defaults, validation and
 * `flatride vehicle keys`. */
#include <math.h>
#include <string.h>
#include <strings.h>

#include "vehicle_private.h"

const char *const fr_vehicle_sections[] = {"vehicle", "body",     "front", "rear",
                                           "quarter", "geometry", "study", NULL};

/* Plausible and resolvable ranges of a number, SI: soft_min, soft_max (outside: a warning),
 * hard_min, hard_max (outside: an error). The hard range is what every model resolves (a wheel
 * hop the road-shock march can sample, a mass whose frequencies do not overflow); the soft
 * range is what road cars have. */
#define RANGE(smin, smax, hmin, hmax) {smin, smax, hmin, hmax}
#define NUM(sec, name, alias, kind, check, defv, deft, meaning, range) \
    {{sec, name, alias, FR_KEY_NUMBER, kind, NULL, deft, meaning, range}, check, defv, NULL, 0, NULL}
#define LIST(sec, name, kind, check, defv, meaning, range) \
    {{sec, name, NULL, FR_KEY_LIST, kind, NULL, defv, meaning, range}, check, defv, NULL, 0, NULL}
/* A study key whose default for an SI vehicle is a round number in its own units, not the
 * imperial default converted (32/64/97/129 km/h, 0.454 kg at 305 mm). */
#define NUM_SI(sec, name, kind, check, defv, si_defv, meaning, range) \
    {{sec, name, NULL, FR_KEY_NUMBER, kind, NULL, defv " (SI: " si_defv ")", meaning, range}, \
     check, defv, si_defv, 0, NULL}
#define LIST_SI(sec, name, kind, check, defv, si_defv, meaning, range) \
    {{sec, name, NULL, FR_KEY_LIST, kind, NULL, defv " (SI: " si_defv ")", meaning, range}, \
     check, defv, si_defv, 0, NULL}
/* A length whose default is a share of another key's value ("0.3 x wheelbase"): the factor is
 * both the value used (fr_key_def.default_factor) and the text shown. */
#define NUM_SCALED(sec, name, kind, check, factor, of, meaning, range) \
    {{sec, name, NULL, FR_KEY_NUMBER, kind, NULL, #factor " x " of, meaning, range}, check, NULL, \
     NULL, factor, of}
#define NO_RANGE {NAN, NAN, NAN, NAN}
#define TEXT(sec, name, meaning) \
    {{sec, name, NULL, FR_KEY_TEXT, FR_KIND_RATIO, NULL, "", meaning, NO_RANGE}, FR_CHECK_NONE, NULL, NULL, \
     0, NULL}
#define CHOICE(sec, name, choices, defv, meaning) \
    {{sec, name, NULL, FR_KEY_CHOICE, FR_KIND_RATIO, choices, defv, meaning, NO_RANGE}, \
     FR_CHECK_NONE, defv, NULL, 0, NULL}

/* Suspension travel from the static position to the bump stop and to full droop: the time
 * responses say when the linear model's travel goes past them. */
#define TRAVEL_KEYS(sec)                                                                        \
    NUM(sec, "bump_travel", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL, "none",              \
        "suspension travel from the static position to the bump stop (compression)",           \
        RANGE(0.01, 0.3, 1e-4, 2)),                                                             \
    NUM(sec, "droop_travel", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL, "none",             \
        "suspension travel from the static position to full droop (rebound)",                  \
        RANGE(0.01, 0.3, 1e-4, 2))

/* Keys of one end of the car; [front] and [rear] share them. */
#define END_KEYS(sec)                                                                           \
    NUM(sec, "ride_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL,                     \
        "2 ks kt/(ks+kt)",                                                                      \
        "axle ride rate, both wheels, suspension and tire in series (kf, kr)", RANGE(5e3, 1e6, 1, 1e8)),   \
    NUM(sec, "spring_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL,                   \
        "from ride_rate and tire_rate", "suspension rate at the wheel, per wheel", RANGE(2e3, 5e5, 1, 1e8)),            \
    NUM(sec, "tire_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL, "",                 \
        "tire vertical rate, per wheel", RANGE(5e4, 2e6, 1e2, 1e8)),                                                      \
    NUM(sec, "damping_ratio", NULL, FR_KIND_RATIO, FR_CHECK_ZETA, "0.3", "0.3",                 \
        "damping ratio of this end on its share of the sprung mass (or give damper)", RANGE(0, 1, 0, 2)),         \
    NUM(sec, "damper", "damping", FR_KIND_DAMPING, FR_CHECK_NONNEG, NULL,                            \
        "from damping_ratio", "damping coefficient at the wheel, per wheel", RANGE(0, 2e4, 0, 1e7)),                  \
    NUM(sec, "tire_damping", NULL, FR_KIND_DAMPING, FR_CHECK_NONNEG, "0 N*s/m", "0 N*s/m",      \
        "tire damping coefficient, per wheel", RANGE(0, 2e3, 0, 1e7)),                                                \
    NUM(sec, "unsprung_mass", "unsprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE, NULL, "",     \
        "unsprung mass (or weight) of one wheel", RANGE(5, 500, 0.1, 1e4)),                                             \
    NUM(sec, "corner_weight", NULL, FR_KIND_MASS, FR_CHECK_POSITIVE, NULL,                      \
        "sprung_mass share / 2",                                                               \
        "static sprung load on one wheel", RANGE(20, 3000, 1, 1e5)), \
    TRAVEL_KEYS(sec)

static const fr_key_def k_keys[] = {
    /* [vehicle] */
    TEXT("vehicle", "name", "short name used in file names and data exports (required)"),
    TEXT("vehicle", "title", "full name for report headings (default: name)"),
    TEXT("vehicle", "notes", "free text: the source of the data, remarks"),
    CHOICE("vehicle", "units", "imperial|si", "",
           "unit system of tables and reports (default: the one most of the file's units use)"),
    /* [body] */
    NUM("body", "sprung_mass", "sprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE, NULL,
        "2 x (front + rear corner_weight)", "sprung mass (or weight) of the whole body", RANGE(100, 3e4, 1, 1e6)),
    NUM("body", "pitch_inertia", NULL, FR_KIND_INERTIA, FR_CHECK_POSITIVE, NULL,
        "dynamic_index x Ms lf lr", "pitch moment of inertia about the c.g.", RANGE(10, 1e5, 1e-3, 1e8)),
    NUM("body", "dynamic_index", NULL, FR_KIND_RATIO, FR_CHECK_POSITIVE, NULL, "",
        "K^2/(lf lr), instead of the pitch inertia", RANGE(0.5, 1.5, 0.05, 20)),
    NUM("body", "roll_inertia", NULL, FR_KIND_INERTIA, FR_CHECK_POSITIVE, NULL, "",
        "roll moment of inertia about the c.g.", RANGE(10, 1e5, 1e-3, 1e8)),
    NUM("body", "wheelbase", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL, "cg_to_front + cg_to_rear",
        "front axle to rear axle", RANGE(1, 6, 0.1, 50)),
    NUM("body", "cg_to_front", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL,
        "from corner weights", "c.g. to front axle (lf)", RANGE(0.2, 4, 0.01, 50)),
    NUM("body", "cg_to_rear", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL,
        "from corner weights", "c.g. to rear axle (lr)", RANGE(0.2, 4, 0.01, 50)),
    NUM("body", "cg_height", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "0.5 m", "0.5 m (drawing only)",
        "c.g. height above the ground", RANGE(0.1, 2, 0.001, 20)),
    NUM("body", "track_front", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL, "",
        "front track (wheel centre to wheel centre)", RANGE(0.5, 3, 0.05, 20)),
    NUM("body", "track_rear", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL, "", "rear track", RANGE(0.5, 3, 0.05, 20)),
    /* [front], [rear] */
    END_KEYS("front"),
    END_KEYS("rear"),
    /* [quarter] */
    NUM("quarter", "sprung_mass", "sprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE, NULL, "",
        "sprung mass (or weight) of the corner (ms)", RANGE(20, 3000, 1, 1e5)),
    NUM("quarter", "laden_sprung_mass", "laden_sprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE,
        NULL, "", "sprung mass of the corner fully laden (kerb vs laden studies)", RANGE(20, 3000, 1, 1e5)),
    NUM("quarter", "unsprung_mass", "unsprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE, NULL, "",
        "unsprung mass (or weight) of the wheel (mus)", RANGE(5, 500, 0.1, 1e4)),
    NUM("quarter", "spring_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL, "",
        "suspension ride rate at the wheel (ks)", RANGE(2e3, 5e5, 1, 1e8)),
    NUM("quarter", "tire_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL, "",
        "tire rate (kt)", RANGE(5e4, 2e6, 1e2, 1e8)),
    NUM("quarter", "damping_ratio", NULL, FR_KIND_RATIO, FR_CHECK_ZETA, "0.3", "0.3",
        "cs / (2 sqrt(ks ms)) (or give damping)", RANGE(0, 1, 0, 2)),
    NUM("quarter", "damping", "damper", FR_KIND_DAMPING, FR_CHECK_NONNEG, NULL, "from damping_ratio",
        "suspension damping coefficient (cs)", RANGE(0, 2e4, 0, 1e7)),
    NUM("quarter", "tire_damping", NULL, FR_KIND_DAMPING, FR_CHECK_NONNEG, "0 N*s/m", "0 N*s/m",
        "tire damping coefficient (ct)", RANGE(0, 2e3, 0, 1e7)),
    TRAVEL_KEYS("quarter"),
    CHOICE("quarter", "corner", "front|rear", "front",
           "end the quarter car is taken from when sprung/unsprung mass and rates are not given here"),
    /* [geometry] (side elevation, imbalance) */
    NUM("geometry", "wheel_radius", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "0.30 m", "0.30 m",
        "tire outer radius", RANGE(0.15, 0.6, 0.01, 5)),
    NUM("geometry", "rolling_radius", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL,
        "wheel_radius", "loaded rolling radius (wheel speed for imbalance)", RANGE(0.15, 0.6, 0.01, 5)),
    NUM_SCALED("geometry", "front_overhang", FR_KIND_LENGTH, FR_CHECK_NONNEG, 0.3, "wheelbase",
        "front axle to front bumper", RANGE(0, 3, 0, 50)),
    NUM_SCALED("geometry", "rear_overhang", FR_KIND_LENGTH, FR_CHECK_NONNEG, 0.3, "wheelbase",
        "rear axle to rear bumper", RANGE(0, 3, 0, 50)),
    NUM("geometry", "body_height", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "1.40 m", "1.40 m",
        "overall height (ground to roof)", RANGE(0.8, 3, 0.1, 20)),
    NUM("geometry", "ground_clearance", NULL, FR_KIND_LENGTH, FR_CHECK_NONNEG, "0.15 m", "0.15 m",
        "ground to the underside of the body", RANGE(0.03, 0.6, 0, 10)),
    NUM("geometry", "bonnet_height", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "0.80 m", "0.80 m",
        "ground to the top of the bonnet (belt line)", RANGE(0.4, 2, 0.05, 20)),
    NUM("geometry", "seat_front", NULL, FR_KIND_LENGTH, FR_CHECK_FINITE, NULL, "",
        "front seat (hip point) behind the front axle", RANGE(-1, 6, -50, 50)),
    NUM("geometry", "seat_rear", NULL, FR_KIND_LENGTH, FR_CHECK_FINITE, NULL, "",
        "rear seat (hip point) behind the front axle", RANGE(-1, 6, -50, 50)),
    CHOICE("geometry", "style", "sports|saloon|hatchback|generic", "generic",
           "body outline of the side elevation"),
    /* [study] */
    NUM_SI("study", "speed", FR_KIND_SPEED, FR_CHECK_POSITIVE, "30 mph", "50 km/h",
        "vehicle speed (road contact, flat ride, road spectra)", RANGE(1, 70, 0.01, 300)),
    NUM_SI("study", "bump_height", FR_KIND_LENGTH, FR_CHECK_POSITIVE, "2 in", "50 mm",
        "height of the road step or bump", RANGE(1e-3, 0.3, 1e-6, 5)),
    NUM("study", "bump_length", NULL, FR_KIND_LENGTH, FR_CHECK_NONNEG, "0 m", "0 m",
        "length of the bump (0 = a step)", RANGE(0, 10, 0, 1e3)),
    CHOICE("study", "road_class", "A|B|C|D|E|F|G|H", "C", "ISO 8608 road class"),
    CHOICE("study", "road", "rough|smooth", "rough",
           "Gillespie road PSD level (G0 1.25e-5 rough, 1.25e-6 smooth)"),
    NUM("study", "road_nu0", NULL, FR_KIND_WAVENUMBER, FR_CHECK_POSITIVE, "0.05 cycle/ft",
        "0.05 cycle/ft", "Gillespie road PSD cut-on wavenumber", RANGE(0.01, 2, 1e-4, 100)),
    {{"study", "seed", NULL, FR_KEY_INTEGER, FR_KIND_RATIO, NULL, "1",
      "random seed of road profiles", NO_RANGE}, FR_CHECK_NONNEG, "1", NULL, 0, NULL},
    NUM("study", "road_length", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "200 m", "200 m",
        "length of a random road profile", RANGE(10, 5000, 1, 1e5)),
    NUM("study", "duration", NULL, FR_KIND_TIME, FR_CHECK_POSITIVE, "3 s", "3 s",
        "time window of time responses", RANGE(0.1, 60, 1e-3, 600)),
    NUM("study", "time_step", NULL, FR_KIND_TIME, FR_CHECK_POSITIVE, "0.5 ms", "0.5 ms",
        "sample spacing of the step and bump responses", RANGE(1e-5, 0.01, 1e-6, 0.1)),
    NUM("study", "peak_time_step", NULL, FR_KIND_TIME, FR_CHECK_POSITIVE, "0.1 ms", "0.1 ms",
        "sample spacing of the step responses' peak values (step metrics)",
        RANGE(1e-5, 0.01, 1e-6, 0.1)),
    NUM("study", "random_time_step", NULL, FR_KIND_TIME, FR_CHECK_POSITIVE, "1 ms", "1 ms",
        "sample spacing of the random-road responses", RANGE(1e-5, 0.01, 1e-6, 0.1)),
    NUM("study", "random_duration_min", NULL, FR_KIND_TIME, FR_CHECK_POSITIVE, "5 s", "5 s",
        "shortest random-road record (duration when that is longer)", RANGE(1, 600, 1e-3, 3600)),
    NUM("study", "random_rms_start", NULL, FR_KIND_TIME, FR_CHECK_NONNEG, "1 s", "1 s",
        "start-up time left out of the random-road RMS values", RANGE(0, 60, 0, 600)),
    NUM("study", "flat_ride_time_step", NULL, FR_KIND_TIME, FR_CHECK_POSITIVE, "1 ms", "1 ms",
        "sample spacing of the flat-ride traces and their RMS pitch", RANGE(1e-5, 0.01, 1e-6, 0.1)),
    NUM_SI("study", "imbalance_mass", FR_KIND_MASS, FR_CHECK_POSITIVE, "1 lb", "0.5 kg",
        "wheel imbalance mass", RANGE(1e-3, 1, 1e-6, 100)),
    NUM_SI("study", "imbalance_radius", FR_KIND_LENGTH, FR_CHECK_POSITIVE, "12 in", "300 mm",
        "radius of the imbalance mass", RANGE(0.05, 0.5, 1e-3, 5)),
    NUM("study", "freq_min", NULL, FR_KIND_FREQUENCY, FR_CHECK_POSITIVE, "0.1 Hz", "0.1 Hz",
        "lowest frequency of spectra and gain plots", RANGE(0.01, 200, 1e-4, 1e4)),
    NUM("study", "freq_max", NULL, FR_KIND_FREQUENCY, FR_CHECK_POSITIVE, "25 Hz", "25 Hz",
        "highest frequency of spectra and gain plots", RANGE(0.01, 200, 1e-4, 1e4)),
    NUM_SI("study", "speed_min", FR_KIND_SPEED, FR_CHECK_POSITIVE, "20 mph", "30 km/h",
        "lowest speed of speed sweeps", RANGE(1, 70, 0.01, 300)),
    NUM_SI("study", "speed_max", FR_KIND_SPEED, FR_CHECK_POSITIVE, "130 mph", "200 km/h",
        "highest speed of speed sweeps", RANGE(1, 70, 0.01, 300)),
    CHOICE("study", "model", "uncoupled|coupled", "uncoupled",
           "flat ride model: two 1-DOF ends (Olley) or the coupled pitch plane"),
    LIST_SI("study", "speeds", FR_KIND_SPEED, FR_CHECK_POSITIVE, "20, 40, 60, 80 mph",
            "30, 60, 90, 120 km/h",
         "speeds of the acceleration spectra", RANGE(1, 70, 0.01, 300)),
    LIST("study", "unsprung_changes", FR_KIND_RATIO, FR_CHECK_FINITE,
         "-50, -45, -36, -27, -19, 0, 19, 27, 36, 45, 100 percent",
         "changes of the unsprung weight (road-contact figures)", RANGE(-0.9, 5, -0.99, 100)),
    LIST("study", "unsprung_gain_changes", FR_KIND_RATIO, FR_CHECK_FINITE, "-50, -25, 0, 50, 100 percent",
         "changes of the unsprung mass (road gain for several unsprung masses)", RANGE(-0.9, 5, -0.99, 100)),
    LIST("study", "damping_ratios", FR_KIND_RATIO, FR_CHECK_ZETA, "0.1, 0.2, 0.3, 0.5, 0.7",
         "damping ratios of the gain-damping sweep", RANGE(0, 1, 0, 2)),
    LIST("study", "mass_ratios", FR_KIND_RATIO, FR_CHECK_POSITIVE, "0.05, 0.1, 0.15, 0.2, 0.3",
         "unsprung/sprung mass ratios of the gain-mass-ratio sweep", RANGE(0.01, 1, 1e-4, 10)),
    LIST("study", "spring_ratios", FR_KIND_RATIO, FR_CHECK_POSITIVE, "5, 10, 15, 20",
         "kt/ks ratios of the gain-spring-ratio sweep", RANGE(1, 100, 0.01, 1e4)),
    LIST("study", "tire_damping_ratios", FR_KIND_RATIO, FR_CHECK_NONNEG, "0, 0.05, 0.1, 0.2",
         "ct/cs ratios of the gain-tire-damping sweep", RANGE(0, 1, 0, 100)),
    LIST("study", "frequency_ratios", FR_KIND_RATIO, FR_CHECK_POSITIVE,
         "0.7, 0.8, 0.9, 1.0, 1.1, 1.2", "front/rear frequency ratios of the flat-ride family",
         RANGE(0.5, 2, 0.01, 100)),
    NUM("study", "design_freq", NULL, FR_KIND_FREQUENCY, FR_CHECK_POSITIVE, "1 Hz", "1 Hz",
        "target body frequency of the design rules (static deflection, sprung mass)",
        RANGE(0.5, 3, 0.05, 50)),
    NUM("study", "design_static_deflection", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "6 in",
        "6 in", "target static deflection of the design rules (frequency, sprung mass)",
        RANGE(0.02, 0.5, 1e-4, 10)),
    LIST("study", "rms_band", FR_KIND_FREQUENCY, FR_CHECK_POSITIVE, "0.5, 80 Hz",
         "band of the RMS accelerations: low, high (ISO 2631-1: 0.5, 80 Hz)",
         RANGE(0.1, 100, 1e-3, 1e4)),
    CHOICE("study", "wheel_timing", "delayed|simultaneous", "delayed",
           "half-car step: rear wheel wheelbase/speed after the front, or both wheels at once"),
    CHOICE("study", "olley_input", "spring_damper|spring", "spring_damper",
           "flat ride: the bump acts on each end through spring and damper, or the spring only"),
    CHOICE("study", "road_psd", "iso8608|lmv_thesis", "iso8608",
           "form of the road_class spectrum: ISO 8608 (Gd at 0.1 cycle/m), or the low-mass-"
           "vehicle thesis's form (Phi at 1 rad/m) with ISO's tabulated Phi levels, 0.53% below "
           "(not the thesis's wrong B-D levels)"),
    NUM("study", "road_waviness", NULL, FR_KIND_RATIO, FR_CHECK_POSITIVE, "2", "2",
        "waviness w of the road_class spectrum, Gd ~ n^-w", RANGE(1.5, 3.5, 0.5, 5)),
};

#define KEY_COUNT (sizeof k_keys / sizeof k_keys[0])

size_t fr_key_def_count(void)
{
    return KEY_COUNT;
}

const fr_key_def *fr_key_def_at(size_t i)
{
    return i < KEY_COUNT ? &k_keys[i] : NULL;
}

const fr_key_def *fr_key_def_named(const char *section, const char *name)
{
    return fr_key_def_at(fr_key_def_find(section, name));
}

size_t fr_vehicle_key_count(void)
{
    return KEY_COUNT;
}

const fr_vehicle_key_info *fr_vehicle_key_at(size_t i)
{
    return i < KEY_COUNT ? &k_keys[i].info : NULL;
}

size_t fr_key_def_find(const char *section, const char *name)
{
    /* Every derived value and check of a vehicle looks its keys up here: the first bytes
     * decide most comparisons without a call (a sweep point makes hundreds of lookups). */
    for (size_t i = 0; i < KEY_COUNT; i++) {
        const fr_vehicle_key_info *k = &k_keys[i].info;
        if (k->section[0] != section[0] || strcmp(k->section, section) != 0)
            continue;
        if ((k->name[0] == name[0] && strcmp(k->name, name) == 0) ||
            (k->alias && k->alias[0] == name[0] && strcmp(k->alias, name) == 0))
            return i;
    }
    return (size_t)-1;
}

bool fr_section_known(const char *section)
{
    for (size_t i = 0; fr_vehicle_sections[i]; i++)
        if (strcmp(fr_vehicle_sections[i], section) == 0)
            return true;
    return false;
}
