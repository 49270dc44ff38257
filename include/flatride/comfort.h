/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/comfort.h - sprung acceleration spectra, RMS, and ISO 2631-1 comfort.
 *
 * The sprung acceleration PSD of a quarter car on a road at speed V is |H(f)|^2 Ga(f), with H
 * the road gain (flatride/transmissibility.h) and Ga the road acceleration PSD (flatride/road.h).
 * RMS values integrate a PSD over a band with GSL adaptive quadrature in ln f.
 * ISO 2631-1's Wk weighting (vertical, seated) is the product of its band-limiting
 * (f1 0.4 Hz, f2 100 Hz), acceleration-velocity transition (f3 = f4 12.5 Hz, Q4 0.63) and
 * upward-step (f5 2.37 Hz, Q5 0.91, f6 3.35 Hz, Q6 0.91) filters.
 */
#ifndef FLATRIDE_COMFORT_H
#define FLATRIDE_COMFORT_H

#include "flatride/model_params.h"
#include "flatride/road.h"
#include "flatride/status.h"

/* Sprung acceleration PSD [(m/s^2)^2/Hz] at f (> 0). q assumed valid. */
double fr_sprung_accel_psd(const fr_quarter_car *q, const fr_road_psd *road,
                           double speed_m_per_s, double freq_hz);

/* |Wk(f)|, the ISO 2631-1 weighting (band limiting included). */
double fr_iso2631_wk(double freq_hz);

typedef struct fr_ride_rms {
    double rms_m_per_s2;           /* unweighted sprung acceleration RMS over the band */
    double weighted_rms_m_per_s2;  /* Wk-weighted */
    double road_rms_m;             /* RMS road elevation seen over the band */
} fr_ride_rms;

/* RMS values over [f_lo, f_hi] (0 < f_lo < f_hi; ISO 2631-1 uses 0.5-80 Hz). */
fr_status fr_ride_rms_band(const fr_quarter_car *q, const fr_road_psd *road,
                           double speed_m_per_s, double f_lo_hz, double f_hi_hz,
                           fr_ride_rms *out, fr_error *err);

/* ISO 2631-1 comfort bands (they overlap; a value in an overlap belongs to both):
 *   < 0.315 not uncomfortable; 0.315-0.63 a little; 0.5-1 fairly; 0.8-1.6 uncomfortable;
 *   1.25-2.5 very; > 2 extremely uncomfortable. */
enum { FR_COMFORT_BAND_COUNT = 6 };
typedef struct fr_comfort_band {
    const char *label;     /* "a little uncomfortable" */
    double low, high;      /* m/s^2; high = infinity for the last */
} fr_comfort_band;
extern const fr_comfort_band fr_comfort_bands[FR_COMFORT_BAND_COUNT];

/* Verdict for a weighted RMS: the label, or "X / Y" when a value lies in two bands
 * (e.g. 0.55 -> "a little uncomfortable / fairly uncomfortable"). Static strings. */
const char *fr_comfort_verdict(double weighted_rms_m_per_s2);

#endif
