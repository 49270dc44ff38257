/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/road.h - road roughness: spatial PSDs, the temporal input at a speed, random profiles.
 *
 * Spatial PSDs are one-sided, per cycle: Gz(n) [m^2/(cycle/m) = m^3] at wavenumber n
 * [cycle/m]. Two models:
 *  - Gillespie (seed 001): Gz(n) = G0 [1 + (n0/n)^2] / (2 pi n)^2. G0 is the slope PSD level
 *    [m/cycle]; the course's 1.25e-5 (rough) and 1.25e-6 (smooth) are ft/cycle (x 0.3048 for
 *    SI), n0 = 0.05 cycle/ft.
 *  - ISO 8608 classes A..H: Gd(n) = Gd(n0) (n/n0)^-w, n0 = 0.1 cycle/m, w = 2,
 *    Gd(n0) = 16e-6 x 4^k m^3 (A = 16, B = 64, C = 256, ...); in angular wavenumber
 *    Phi(Omega0 = 1 rad/m) = 1e-6 x 4^k m^3 (A = 1, B = 4, C = 16, ... H = 16384).
 */
#ifndef FLATRIDE_ROAD_H
#define FLATRIDE_ROAD_H

#include <stddef.h>

#include "flatride/status.h"
#include "flatride/unit_constants.h" /* FR_FT_M */

#define FR_GILLESPIE_G0_ROUGH_FT   1.25e-5   /* ft/cycle */
#define FR_GILLESPIE_G0_SMOOTH_FT  1.25e-6   /* ft/cycle */
#define FR_GILLESPIE_NU0_PER_FT    0.05      /* cycle/ft */

typedef enum fr_road_model { FR_ROAD_GILLESPIE, FR_ROAD_ISO8608 } fr_road_model;

typedef struct fr_road_psd {
    fr_road_model model;
    double g0_m_per_cycle;      /* Gillespie: G0 in SI */
    double nu0_cycles_per_m;    /* Gillespie: n0 in SI (0 = pure slope spectrum) */
    double gd_n0_m3;            /* ISO: Gd(0.1 cycle/m) */
    double waviness;            /* ISO: w (2 in the standard) */
    double ref_n_cycles_per_m;  /* ISO: reference wavenumber of gd_n0_m3; 0 = ISO 8608's n0 */
} fr_road_psd;

#define FR_ISO8608_N0_CYCLES_PER_M 0.1 /* ISO 8608's reference wavenumber n0 */
/* The reference wavenumber of an ISO-form spectrum: ref_n_cycles_per_m, or n0 when 0. */
double fr_road_ref_wavenumber(const fr_road_psd *r);

/* Gillespie model from course (ft) values: fr_road_gillespie_ft(1.25e-5, 0.05). */
fr_road_psd fr_road_gillespie_ft(double g0_ft_per_cycle, double nu0_cycles_per_ft);

/* ---- ISO 8608 ---- */
enum { FR_ISO8608_CLASS_COUNT = 8 };
/* class_index 0..7 = 'A'..'H'. */
fr_road_psd fr_road_iso8608(int class_index);
double fr_iso8608_gd_n0_m3(int class_index);        /* 16e-6 x 4^k */
double fr_iso8608_phi_omega0_m3(int class_index);   /* 1e-6 x 4^k */
/* Named forms of the class spectra Gd(n) = Gd(nref) (n/nref)^-w:
 *  - FR_ROAD_PRESET_ISO8608: ISO 8608, nref = 0.1 cycle/m, Gd(nref) = 16e-6 x 4^k m^3;
 *  - FR_ROAD_PRESET_LMV_THESIS: the low-mass-vehicle thesis (seed 004 eq. 3.11),
 *    Phi(Omega) = Phi(Omega0) (Omega/Omega0)^-w in angular wavenumber, Omega0 = 1 rad/m,
 *    Phi(Omega0) = 1e-6 x 4^k m^3 (its A and E; its B-D are wrong, errata), i.e.
 *    nref = 1/(2 pi) cycle/m and Gd(nref) = 2 pi Phi(Omega0). With w = 2 it lies 0.53% below
 *    ISO (ISO's two tables are rounded: 2 pi 0.1^2 16e-6 = 1.005e-6).
 * waviness: w (> 0; both use 2). (road_accel.c) */
typedef enum fr_road_preset { FR_ROAD_PRESET_ISO8608, FR_ROAD_PRESET_LMV_THESIS } fr_road_preset;
fr_road_psd fr_road_class_preset(fr_road_preset preset, int class_index, double waviness);

/* Class letter ('A'..'H') whose geometric band [Gd/2, 2 Gd) holds gd_n0_m3; '?' if outside. */
char fr_iso8608_classify(double gd_n0_m3);

/* Spatial elevation PSD Gz(n) [m^3], n > 0 cycle/m. */
double fr_road_psd_spatial(const fr_road_psd *r, double n_cycles_per_m);

/* At speed V, temporal frequency f = V n:
 *   elevation Gz_t(f) = Gz(f/V)/V [m^2/Hz], acceleration Ga(f) = (2 pi f)^4 Gz(f/V)/V
 *   [(m/s^2)^2/Hz] (Gillespie: = 4 pi^2 V G0 (f^2 + n0^2 V^2)). */
double fr_road_psd_temporal(const fr_road_psd *r, double speed_m_per_s, double freq_hz);
double fr_road_accel_psd(const fr_road_psd *r, double speed_m_per_s, double freq_hz);

/* ---- random profiles ---- */
typedef struct fr_profile_spec {
    fr_road_psd psd;
    double spacing_m;          /* dx > 0 */
    unsigned long seed;        /* gsl_rng_mt19937 seed: same seed, same profile */
    double n_min_cycles_per_m; /* content only in [n_min, n_max]; 0 = from 1/length */
    double n_max_cycles_per_m; /* 0 = up to Nyquist */
} fr_profile_spec;

/* n (a power of two, >= 16) elevations z[j] at x = j dx, zero mean: the sum of cosines at the
 * wavenumbers k/(n dx), amplitude sqrt(2 Gz dn) each, phases uniform from the seeded
 * generator, summed with GSL's radix-2 inverse FFT (seed 004 s.3.4's method). The profile is
 * periodic over n dx. */
fr_status fr_road_profile(const fr_profile_spec *spec, size_t n, double *z_out, fr_error *err);

/* Welch estimate of a one-sided PSD of x[0..n) sampled at fs: segments of seg_len (power of
 * two) with 50% overlap, Hann window. Fills psd[0..seg_len/2] at freq k fs/seg_len
 * [unit^2/(unit of fs)]. Needs n >= seg_len. */
fr_status fr_psd_welch(const double *x, size_t n, double fs, size_t seg_len, double *psd_out,
                       fr_error *err);

/* RMS of the road's own acceleration PSD Ga(f) over [f_lo, f_hi] at speed V, in closed form:
 * Gillespie sqrt(4 pi^2 V G0 [(f_hi^3 - f_lo^3)/3 + n0^2 V^2 (f_hi - f_lo)]); ISO
 * sqrt((2 pi)^4 Gd(n0) (V n0)^w / V x int f^(4-w) df). FR_ERR_INPUT unless
 * 0 < f_lo < f_hi < inf and V > 0. (road_accel.c) */
fr_status fr_road_accel_rms_band(const fr_road_psd *r, double speed_m_per_s, double f_lo_hz,
                                 double f_hi_hz, double *rms_m_per_s2, fr_error *err);

#endif
