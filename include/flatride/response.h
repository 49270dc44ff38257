/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/response.h - time responses of the quarter car and the half car to road inputs.
 *
 * The linear models of flatride/multidof.h are discretised exactly (zero-order hold: the
 * matrix exponential of the augmented matrix [A B; 0 0] dt). A step is applied at its exact
 * time even between samples (the interval is split there); smooth inputs are held at their
 * value at the middle of each interval. The half car's rear wheel sees the front input
 * delayed by wheelbase/speed. Random roads are ISO 8608 classes from flatride/road.h
 * (fr_road_profile, seeded), and the model starts at rest on the road.
 *
 *   fr_road_input in = { .kind = FR_ROAD_STEP, .height_m = 0.1 };
 *   fr_response_config cfg = { .duration_s = 3, .dt_s = 1e-3 };
 *   fr_response r;  fr_response_quarter(&q, &in, &cfg, &r, &err);  ...  fr_response_free(&r);
 */
#ifndef FLATRIDE_RESPONSE_H
#define FLATRIDE_RESPONSE_H

#include <stddef.h>

#include "flatride/model_params.h"
#include "flatride/status.h"

typedef enum fr_road_kind { FR_ROAD_STEP, FR_ROAD_BUMP, FR_ROAD_SINE, FR_ROAD_RANDOM } fr_road_kind;

typedef struct fr_road_input {
    fr_road_kind kind;
    double height_m;        /* step height; bump height; sine amplitude; random: a factor on
                               the class profile (0 = 1, the class itself) */
    double length_m;        /* bump: length along the road of the 1 - cos bump (> 0) */
    double freq_hz;         /* sine: frequency at the wheel (> 0) */
    int iso_class;          /* random: 0..7 = ISO 8608 A..H */
    unsigned long seed;     /* random: generator seed */
    double speed_m_per_s;   /* > 0; needed by the half car, the bump and the random road */
    int simultaneous;       /* half car: 1 = both wheels meet the input at once (no l/V lag);
                               0 (default) = the rear wheel l/V after the front */
    const struct fr_road_psd *psd; /* random: the spectrum (flatride/road.h); NULL = the ISO
                                      8608 class iso_class */
} fr_road_input;

/* The model has no defaults of its own: the figures fill every field from the study keys
 * (duration, time_step, random_*), whose defaults are the key table's. */
typedef struct fr_response_config {
    double duration_s;      /* > 0 */
    double dt_s;            /* > 0 */
    double rms_start_s;     /* RMS acceleration window [start, end) (0 .. duration: 0, 0) */
    double rms_end_s;       /* <= 0: to the end */
} fr_response_config;

typedef struct fr_response_metrics {
    double sprung_max_m, sprung_min_m;           /* body at the c.g. */
    double pitch_max_rad, pitch_min_rad;         /* half car (0 for the quarter car) */
    double unsprung_max_m[2], unsprung_min_m[2]; /* [front, rear]; quarter car uses [0] */
    double accel_max_m_s2, accel_min_m_s2;       /* sprung acceleration at the c.g. */
    double travel_max_m[2], travel_min_m[2];     /* suspension: body at corner - wheel */
    double wheel_defl_max_m[2], wheel_defl_min_m[2]; /* wheel - road (tire deflection) */
    double tire_load_max_n[2], tire_load_min_n[2];   /* dynamic tire load kt (zr - zu) + ct (.)' */
    double rms_accel_m_s2;                       /* over [rms_start_s, rms_end_s) */
    double rms_start_s, rms_end_s;               /* the window actually used */
    /* Wheel lift-off: the linear model lets the tire pull on the road. Its static load (the
     * quarter car's (ms + mus) g; the half car's per axle, Ms g lr/l + 2 mus g at the front)
     * plus the dynamic load below -static means the tire has left the road, and the response
     * after lift_off_s is not physical. */
    double static_tire_load_n[2];
    double tire_force_min_n[2];     /* static + the lowest dynamic load; < 0: lift-off */
    double lift_off_s[2];           /* first sample time with a negative tire force; NaN: none */
    double airborne_s[2];           /* total time with a negative tire force */
} fr_response_metrics;

typedef struct fr_response {
    size_t n;                      /* samples at t = k dt, k = 0..n-1 */
    double dt_s;
    int wheels;                    /* 1 (quarter) or 2 (half: front, rear) */
    double *t_s, *sprung_m, *pitch_rad, *accel_m_s2;      /* pitch_rad NULL for the quarter */
    double *unsprung_m[2], *road_m[2], *travel_m[2], *tire_load_n[2]; /* [1] NULL quarter */
    fr_response_metrics metrics;
} fr_response;

void fr_response_free(fr_response *r); /* NULL-safe; leaves it zeroed */

fr_status fr_response_quarter(const fr_quarter_car *q, const fr_road_input *in,
                              const fr_response_config *cfg, fr_response *out, fr_error *err);
fr_status fr_response_half(const fr_full_car *car, const fr_road_input *in,
                           const fr_response_config *cfg, fr_response *out, fr_error *err);

/* Free (unforced) response of any multidof.h model from initial displacements q0 and
 * velocities v0: total energy at each of the n samples into energy_out (for the tests and
 * the energy-decay check). */
struct fr_mdof_system;
fr_status fr_response_free_energy(const struct fr_mdof_system *s, const double *q0,
                                  const double *v0, double dt_s, size_t n, double *energy_out,
                                  fr_error *err);

/* The time of each peak of a response: the first sample at which the series reaches its
 * metric (fr_response_metrics); [1] and the pitch times are NaN where the model has none. */
typedef struct fr_response_peak_times {
    double sprung_max_s, sprung_min_s;
    double pitch_max_s, pitch_min_s;
    double accel_max_s, accel_min_s;
    double unsprung_max_s[2];
    double travel_max_s[2], travel_min_s[2];
    double wheel_defl_max_s[2], wheel_defl_min_s[2];
    double tire_load_max_s[2], tire_load_min_s[2];
} fr_response_peak_times;
void fr_response_peak_times_of(const fr_response *r, fr_response_peak_times *out);

/* The travel limits of one wheel's suspension (travel = body - wheel, compression < 0): the
 * first time the travel goes past the bump stop (below -bump_m) and past full droop (above
 * droop_m), NaN when it does not, and how far the extreme goes past each limit (> 0 past it;
 * NaN for a limit not given: bump_m or droop_m NaN or <= 0). response_limits.c */
typedef struct fr_travel_limits {
    double bump_s, bump_past_m;
    double droop_s, droop_past_m;
} fr_travel_limits;
void fr_response_travel_limits(const fr_response *r, int wheel, double bump_m, double droop_m,
                               fr_travel_limits *out);

/* The settling time of y(t) about final: the first sample time after which |y - final| stays
 * within band_frac * |final| to the end of the record (t[0] if it never leaves the band; NaN
 * when the last sample is outside it, or for n = 0, final = 0 or band_frac <= 0). */
double fr_settling_time_s(const double *t_s, const double *y, size_t n, double final,
                          double band_frac);

#endif
