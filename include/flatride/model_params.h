/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/model_params.h - the plain parameter records the ride models compute from.
 *
 * All SI. The vehicle module fills them from a vehicle file (flatride/vehicle.h); the models
 * (quarter.h, pitch.h, multidof.h, ...) read them and know nothing about files or units.
 * A value of 0 means "absent" only where a comment says so.
 */
#ifndef FLATRIDE_MODEL_PARAMS_H
#define FLATRIDE_MODEL_PARAMS_H

/* One corner: sprung share, wheel, suspension ride rate at the wheel, tire. */
typedef struct fr_quarter_car {
    double sprung_mass_kg;          /* ms: the corner's share of the sprung mass, > 0 */
    double unsprung_mass_kg;        /* mus, > 0 */
    double spring_rate_n_per_m;     /* ks: suspension ride rate at the wheel, > 0 */
    double tire_rate_n_per_m;       /* kt, > 0 */
    double damping_n_s_per_m;       /* cs: suspension damping at the wheel, >= 0 */
    double tire_damping_n_s_per_m;  /* ct, >= 0 (0 = undamped tire) */
} fr_quarter_car;

/* Bounce and pitch of the body on its two axles (slides 76-110). */
typedef struct fr_pitch_plane {
    double sprung_mass_kg;          /* Ms, > 0 */
    double pitch_inertia_kg_m2;     /* J about the c.g., > 0 */
    double cg_to_front_m;           /* lf, > 0 */
    double cg_to_rear_m;            /* lr, > 0; wheelbase = lf + lr */
    double front_rate_n_per_m;      /* kf: axle ride rate (both wheels), > 0 */
    double rear_rate_n_per_m;       /* kr: axle ride rate (both wheels), > 0 */
    double front_damping_ratio;     /* of the front end on its share of Ms, [0, 2) */
    double rear_damping_ratio;      /* of the rear end on its share of Ms, [0, 2) */
} fr_pitch_plane;

/* Full car, 7 DOF: bounce, pitch, roll of the body; four wheels. Per-wheel values. */
typedef struct fr_full_car {
    double sprung_mass_kg;            /* > 0 */
    double pitch_inertia_kg_m2;       /* > 0 */
    double roll_inertia_kg_m2;        /* > 0 */
    double cg_to_front_m;             /* lf, > 0 */
    double cg_to_rear_m;              /* lr, > 0 */
    double half_track_front_m;        /* > 0 */
    double half_track_rear_m;         /* > 0 */
    double spring_front_n_per_m;      /* per wheel, > 0 */
    double spring_rear_n_per_m;       /* per wheel, > 0 */
    double damper_front_n_s_per_m;    /* per wheel, >= 0 */
    double damper_rear_n_s_per_m;     /* per wheel, >= 0 */
    double tire_rate_front_n_per_m;   /* per wheel, > 0 */
    double tire_rate_rear_n_per_m;    /* per wheel, > 0 */
    double tire_damping_front_n_s_per_m; /* per wheel, >= 0 */
    double tire_damping_rear_n_s_per_m;  /* per wheel, >= 0 */
    double unsprung_front_kg;         /* per wheel, > 0 */
    double unsprung_rear_kg;          /* per wheel, > 0 */
} fr_full_car;

#endif
