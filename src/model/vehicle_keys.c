/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vehicle file's keys: one table for parsing, defaults, validation and
 * `flatride vehicle keys`. */
#include <string.h>
#include <strings.h>

#include "vehicle_private.h"

const char *const fr_vehicle_sections[] = {"vehicle", "body",     "front", "rear",
                                           "quarter", "geometry", "study", NULL};

#define NUM(sec, name, alias, kind, check, defv, deft, meaning) \
    {{sec, name, alias, FR_KEY_NUMBER, kind, NULL, deft, meaning}, check, defv}
#define LIST(sec, name, kind, check, defv, meaning) \
    {{sec, name, NULL, FR_KEY_LIST, kind, NULL, defv, meaning}, check, defv}
#define TEXT(sec, name, meaning) \
    {{sec, name, NULL, FR_KEY_TEXT, FR_KIND_RATIO, NULL, "", meaning}, FR_CHECK_NONE, NULL}
#define CHOICE(sec, name, choices, defv, meaning) \
    {{sec, name, NULL, FR_KEY_CHOICE, FR_KIND_RATIO, choices, defv, meaning}, FR_CHECK_NONE, defv}

/* Keys of one end of the car; [front] and [rear] share them. */
#define END_KEYS(sec)                                                                           \
    NUM(sec, "ride_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL,                     \
        "2 ks kt/(ks+kt)",                                                                      \
        "axle ride rate, both wheels, suspension and tire in series (the course's kf, kr)"),   \
    NUM(sec, "spring_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL,                   \
        "from ride_rate and tire_rate", "suspension rate at the wheel, per wheel"),            \
    NUM(sec, "tire_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL, "",                 \
        "tire vertical rate, per wheel"),                                                      \
    NUM(sec, "damping_ratio", NULL, FR_KIND_RATIO, FR_CHECK_ZETA, "0.3", "0.3",                 \
        "damping ratio of this end on its share of the sprung mass (or give damper)"),         \
    NUM(sec, "damper", "damping", FR_KIND_DAMPING, FR_CHECK_NONNEG, NULL,                            \
        "from damping_ratio", "damping coefficient at the wheel, per wheel"),                  \
    NUM(sec, "tire_damping", NULL, FR_KIND_DAMPING, FR_CHECK_NONNEG, "0 N*s/m", "0 N*s/m",      \
        "tire damping coefficient, per wheel"),                                                \
    NUM(sec, "unsprung_mass", "unsprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE, NULL, "",     \
        "unsprung mass (or weight) of one wheel"),                                             \
    NUM(sec, "corner_weight", NULL, FR_KIND_MASS, FR_CHECK_POSITIVE, NULL,                      \
        "sprung_mass share / 2",                                                               \
        "static sprung load on one wheel (the course uses the tire load)")

static const fr_key_def k_keys[] = {
    /* [vehicle] */
    TEXT("vehicle", "name", "short name used in file names and data exports (required)"),
    TEXT("vehicle", "title", "full name for report headings (default: name)"),
    TEXT("vehicle", "notes", "free text: the source of the data, remarks"),
    CHOICE("vehicle", "units", "imperial|si", "",
           "unit system of tables and reports (default: the one most of the file's units use)"),
    /* [body] */
    NUM("body", "sprung_mass", "sprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE, NULL,
        "2 x (front + rear corner_weight)", "sprung mass (or weight) of the whole body"),
    NUM("body", "pitch_inertia", NULL, FR_KIND_INERTIA, FR_CHECK_POSITIVE, NULL,
        "dynamic_index x Ms lf lr", "pitch moment of inertia about the c.g."),
    NUM("body", "dynamic_index", NULL, FR_KIND_RATIO, FR_CHECK_POSITIVE, NULL, "",
        "K^2/(lf lr), instead of pitch_inertia"),
    NUM("body", "roll_inertia", NULL, FR_KIND_INERTIA, FR_CHECK_POSITIVE, NULL, "",
        "roll moment of inertia about the c.g."),
    NUM("body", "wheelbase", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL, "cg_to_front + cg_to_rear",
        "front axle to rear axle"),
    NUM("body", "cg_to_front", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL,
        "from corner weights", "c.g. to front axle (lf)"),
    NUM("body", "cg_to_rear", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL,
        "from corner weights", "c.g. to rear axle (lr)"),
    NUM("body", "cg_height", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL, "0.5 m (drawing only)",
        "c.g. height above the ground"),
    NUM("body", "track_front", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL, "",
        "front track (wheel centre to wheel centre)"),
    NUM("body", "track_rear", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL, "", "rear track"),
    /* [front], [rear] */
    END_KEYS("front"),
    END_KEYS("rear"),
    /* [quarter] */
    NUM("quarter", "sprung_mass", "sprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE, NULL, "",
        "sprung mass (or weight) of the corner (ms)"),
    NUM("quarter", "laden_sprung_mass", "laden_sprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE,
        NULL, "", "sprung mass of the corner fully laden (kerb vs laden studies)"),
    NUM("quarter", "unsprung_mass", "unsprung_weight", FR_KIND_MASS, FR_CHECK_POSITIVE, NULL, "",
        "unsprung mass (or weight) of the wheel (mus)"),
    NUM("quarter", "spring_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL, "",
        "suspension ride rate at the wheel (ks)"),
    NUM("quarter", "tire_rate", NULL, FR_KIND_STIFFNESS, FR_CHECK_POSITIVE, NULL, "",
        "tire rate (kt)"),
    NUM("quarter", "damping_ratio", NULL, FR_KIND_RATIO, FR_CHECK_ZETA, "0.3", "0.3",
        "cs / (2 sqrt(ks ms)) (or give damping)"),
    NUM("quarter", "damping", "damper", FR_KIND_DAMPING, FR_CHECK_NONNEG, NULL, "from damping_ratio",
        "suspension damping coefficient (cs)"),
    NUM("quarter", "tire_damping", NULL, FR_KIND_DAMPING, FR_CHECK_NONNEG, "0 N*s/m", "0 N*s/m",
        "tire damping coefficient (ct)"),
    CHOICE("quarter", "corner", "front|rear", "front",
           "end the quarter car is taken from when sprung/unsprung mass and rates are not given here"),
    /* [geometry] (side elevation, imbalance) */
    NUM("geometry", "wheel_radius", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "0.30 m", "0.30 m",
        "tire outer radius"),
    NUM("geometry", "rolling_radius", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, NULL,
        "wheel_radius", "loaded rolling radius (wheel speed for imbalance)"),
    NUM("geometry", "front_overhang", NULL, FR_KIND_LENGTH, FR_CHECK_NONNEG, NULL,
        "0.3 x wheelbase", "front axle to front bumper"),
    NUM("geometry", "rear_overhang", NULL, FR_KIND_LENGTH, FR_CHECK_NONNEG, NULL,
        "0.3 x wheelbase", "rear axle to rear bumper"),
    NUM("geometry", "body_height", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "1.40 m", "1.40 m",
        "overall height (ground to roof)"),
    NUM("geometry", "ground_clearance", NULL, FR_KIND_LENGTH, FR_CHECK_NONNEG, "0.15 m", "0.15 m",
        "ground to the underside of the body"),
    NUM("geometry", "bonnet_height", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "0.80 m", "0.80 m",
        "ground to the top of the bonnet (belt line)"),
    NUM("geometry", "seat_front", NULL, FR_KIND_LENGTH, FR_CHECK_FINITE, NULL, "",
        "front seat (hip point) behind the front axle"),
    NUM("geometry", "seat_rear", NULL, FR_KIND_LENGTH, FR_CHECK_FINITE, NULL, "",
        "rear seat (hip point) behind the front axle"),
    CHOICE("geometry", "style", "sports|saloon|hatchback|generic", "generic",
           "body outline of the side elevation"),
    /* [study] */
    NUM("study", "speed", NULL, FR_KIND_SPEED, FR_CHECK_POSITIVE, "30 mph", "30 mph",
        "vehicle speed (road contact, flat ride, road spectra)"),
    NUM("study", "bump_height", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "2 in", "2 in",
        "height of the road step or bump"),
    NUM("study", "bump_length", NULL, FR_KIND_LENGTH, FR_CHECK_NONNEG, "0 m", "0 m",
        "length of the bump (0 = a step)"),
    CHOICE("study", "road_class", "A|B|C|D|E|F|G|H", "C", "ISO 8608 road class"),
    CHOICE("study", "road", "rough|smooth", "rough",
           "Gillespie road PSD level (G0 1.25e-5 rough, 1.25e-6 smooth)"),
    NUM("study", "road_nu0", NULL, FR_KIND_WAVENUMBER, FR_CHECK_POSITIVE, "0.05 cycle/ft",
        "0.05 cycle/ft", "Gillespie road PSD cut-on wavenumber"),
    {{"study", "seed", NULL, FR_KEY_INTEGER, FR_KIND_RATIO, NULL, "1",
      "random seed of road profiles"}, FR_CHECK_NONNEG, "1"},
    NUM("study", "road_length", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "200 m", "200 m",
        "length of a random road profile"),
    NUM("study", "duration", NULL, FR_KIND_TIME, FR_CHECK_POSITIVE, "3 s", "3 s",
        "time window of time responses"),
    NUM("study", "imbalance_mass", NULL, FR_KIND_MASS, FR_CHECK_POSITIVE, "1 lb", "1 lb",
        "wheel imbalance mass (slide 66)"),
    NUM("study", "imbalance_radius", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "12 in", "12 in",
        "radius of the imbalance mass"),
    NUM("study", "freq_min", NULL, FR_KIND_FREQUENCY, FR_CHECK_POSITIVE, "0.1 Hz", "0.1 Hz",
        "lowest frequency of spectra and gain plots"),
    NUM("study", "freq_max", NULL, FR_KIND_FREQUENCY, FR_CHECK_POSITIVE, "25 Hz", "25 Hz",
        "highest frequency of spectra and gain plots"),
    NUM("study", "speed_min", NULL, FR_KIND_SPEED, FR_CHECK_POSITIVE, "20 mph", "20 mph",
        "lowest speed of speed sweeps"),
    NUM("study", "speed_max", NULL, FR_KIND_SPEED, FR_CHECK_POSITIVE, "130 mph", "130 mph",
        "highest speed of speed sweeps"),
    CHOICE("study", "model", "uncoupled|coupled", "uncoupled",
           "flat ride model: two 1-DOF ends (Olley) or the coupled pitch plane"),
    LIST("study", "speeds", FR_KIND_SPEED, FR_CHECK_POSITIVE, "20, 40, 60, 80 mph",
         "speeds of the acceleration spectra"),
    LIST("study", "unsprung_changes", FR_KIND_RATIO, FR_CHECK_FINITE,
         "-50, -45, -36, -27, -19, 0, 19, 27, 36, 45, 100 percent",
         "changes of the unsprung weight (slide 28 table)"),
    LIST("study", "damping_ratios", FR_KIND_RATIO, FR_CHECK_ZETA, "0.1, 0.2, 0.3, 0.5, 0.7",
         "damping ratios of the gain-damping sweep"),
    LIST("study", "mass_ratios", FR_KIND_RATIO, FR_CHECK_POSITIVE, "0.05, 0.1, 0.15, 0.2, 0.3",
         "unsprung/sprung mass ratios of the gain-mass-ratio sweep"),
    LIST("study", "spring_ratios", FR_KIND_RATIO, FR_CHECK_POSITIVE, "5, 10, 15, 20",
         "kt/ks ratios of the gain-spring-ratio sweep"),
    LIST("study", "tire_damping_ratios", FR_KIND_RATIO, FR_CHECK_NONNEG, "0, 0.05, 0.1, 0.2",
         "ct/cs ratios of the gain-tire-damping sweep"),
    LIST("study", "frequency_ratios", FR_KIND_RATIO, FR_CHECK_POSITIVE,
         "0.8, 0.9, 1.0, 1.1, 1.2", "front/rear frequency ratios of the flat-ride family"),
    NUM("study", "design_freq", NULL, FR_KIND_FREQUENCY, FR_CHECK_POSITIVE, "1 Hz", "1 Hz",
        "target body frequency of the design rules (static deflection, sprung mass)"),
    NUM("study", "design_static_deflection", NULL, FR_KIND_LENGTH, FR_CHECK_POSITIVE, "6 in",
        "6 in", "target static deflection of the design rules (frequency, sprung mass)"),
    LIST("study", "rms_band", FR_KIND_FREQUENCY, FR_CHECK_POSITIVE, "0.5, 80 Hz",
         "band of the RMS accelerations: low, high (ISO 2631-1: 0.5, 80 Hz)"),
    CHOICE("study", "wheel_timing", "delayed|simultaneous", "delayed",
           "half-car step: rear wheel wheelbase/speed after the front, or both wheels at once"),
    CHOICE("study", "olley_input", "spring_damper|spring", "spring_damper",
           "flat ride: the bump acts on each end through spring and damper, or the spring only"),
    CHOICE("study", "road_psd", "iso8608|lmv_thesis", "iso8608",
           "form of the road_class spectrum: ISO 8608 (Gd at 0.1 cycle/m) or the low-mass-vehicle "
           "thesis (Phi at 1 rad/m)"),
    NUM("study", "road_waviness", NULL, FR_KIND_RATIO, FR_CHECK_POSITIVE, "2", "2",
        "waviness w of the road_class spectrum, Gd ~ n^-w"),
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
    for (size_t i = 0; i < KEY_COUNT; i++) {
        const fr_vehicle_key_info *k = &k_keys[i].info;
        if (strcmp(k->section, section) != 0)
            continue;
        if (strcmp(k->name, name) == 0 || (k->alias && strcmp(k->alias, name) == 0))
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
