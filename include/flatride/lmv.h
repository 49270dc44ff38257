/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/lmv.h - the low-mass-vehicle study (seed 004): kerb vs laden quarter car.
 *
 * A vehicle is a low-mass vehicle (LMV) when its sprung natural frequency differs by more than
 * 25% between kerb and fully laden condition (measured relative to the laden frequency, the
 * design condition). Frequencies are given both as the simple 1-DOF formulas the seed uses
 * (sqrt(ks/ms), sqrt((ks+kt)/mus)) and as the true 2-DOF eigenfrequencies (errata: the seed's
 * "2-DOF" values are the 1-DOF formulas).
 */
#ifndef FLATRIDE_LMV_H
#define FLATRIDE_LMV_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/model_params.h"
#include "flatride/status.h"
#include "flatride/unit_constants.h" /* FR_IN_M */

#define FR_LMV_FREQ_CHANGE_LIMIT 0.25
#define FR_LMV_RIDE_LOW_HZ 1.0
#define FR_LMV_RIDE_HIGH_HZ 1.5
#define FR_LMV_DEFLECTION_LOW_M (5.0 * FR_IN_M)
#define FR_LMV_DEFLECTION_HIGH_M (6.0 * FR_IN_M)

typedef struct fr_lmv_condition {
    double sprung_mass_kg;
    double sprung_simple_hz;      /* sqrt(ks/ms)/2pi (the seed's formula 4.6) */
    double hop_simple_hz;         /* sqrt((ks+kt)/mus)/2pi */
    double sprung_eigen_hz, hop_eigen_hz; /* true 2-DOF */
    double static_deflection_m;   /* ms g/ks (formula 4.7) */
    double damping_ratio;         /* cs/(2 sqrt(ks ms)) */
    bool freq_in_range;           /* 1.0 <= sprung_simple_hz <= 1.5 */
    bool deflection_in_range;     /* 5 in <= static deflection <= 6 in */
} fr_lmv_condition;

typedef struct fr_lmv_study {
    fr_lmv_condition kerb, laden;
    double freq_change;           /* kerb/laden - 1 (simple frequencies) */
    bool is_lmv;                  /* freq_change > 25% */
    /* design limits for this spring: sprung mass giving 1.0 Hz and 6 in static deflection */
    double mass_for_1hz_kg, mass_for_6in_kg;
} fr_lmv_study;

/* kerb: the corner at kerb mass; laden_sprung_mass_kg the corner's fully laden sprung mass. */
fr_status fr_lmv_analyse(const fr_quarter_car *kerb, double laden_sprung_mass_kg,
                         fr_lmv_study *out, fr_error *err);

typedef struct fr_lmv_retune_row {
    double reduction;             /* fraction of sprung mass removed (0.1 = 10%) */
    double sprung_mass_kg;
    double fixed_sprung_hz;       /* spring unchanged (seed Table 4.2), simple formula */
    double fixed_sprung_eigen_hz;
    double retuned_spring_n_per_m;/* ks scaled with ms: frequency and deflection kept (4.3) */
    double retuned_sprung_hz, retuned_hop_hz;            /* simple */
    double retuned_sprung_eigen_hz, retuned_hop_eigen_hz; /* 2-DOF */
    double mass_ratio;            /* ms/mus */
    double retuned_damping_ratio; /* cs unchanged */
    double static_deflection_m;   /* unchanged by the retune */
} fr_lmv_retune_row;

/* One row per reduction in [0, 1). */
fr_status fr_lmv_retune(const fr_quarter_car *base, const double *reductions, size_t n,
                        fr_lmv_retune_row *rows, fr_error *err);

#endif
