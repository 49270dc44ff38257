/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/multidof.h - quarter car, half car (4 DOF) and full car (7 DOF) as linear systems
 * M q'' + C q' + K q = Kr u + Cr u' (u = road elevation under each wheel), and their modes.
 *
 * Coordinates (SI): body bounce z at the c.g. (up +), pitch theta (nose up +), roll phi
 * (left side up +), wheel displacements (up +). Corner i of the body sits at x_i ahead of the
 * c.g. (lf front, -lr rear) and y_i to the left (+half track left, - right) and moves
 * z + x_i theta + y_i phi.
 *
 *   fr_mdof_system s;  fr_full_car_system(&car, &s, &err);
 *   fr_mode modes[FR_MDOF_MAX_DOF]; fr_damped_mode dm[2 * FR_MDOF_MAX_DOF]; int nd;
 *   fr_mdof_modes(&s, modes, dm, &nd, &err);
 */
#ifndef FLATRIDE_MULTIDOF_H
#define FLATRIDE_MULTIDOF_H

#include <stdbool.h>
#include "flatride/model_params.h"
#include "flatride/quantity.h"
#include "flatride/status.h"

enum { FR_MDOF_MAX_DOF = 8, FR_MDOF_MAX_IN = 4 };

typedef enum fr_dof_kind {
    FR_DOF_BOUNCE, FR_DOF_PITCH, FR_DOF_ROLL, FR_DOF_WHEEL
} fr_dof_kind;

/* The one home of which coordinates turn: pitch and roll are rotations (rad), bounce and the
 * wheels translations (m). */
bool fr_dof_is_rotation(fr_dof_kind kind);

typedef struct fr_mdof_system {
    int n, m;                                   /* DOF, road inputs */
    double M[FR_MDOF_MAX_DOF][FR_MDOF_MAX_DOF];
    double C[FR_MDOF_MAX_DOF][FR_MDOF_MAX_DOF];
    double K[FR_MDOF_MAX_DOF][FR_MDOF_MAX_DOF];
    double Kr[FR_MDOF_MAX_DOF][FR_MDOF_MAX_IN]; /* tire rates onto the wheels */
    double Cr[FR_MDOF_MAX_DOF][FR_MDOF_MAX_IN]; /* tire damping onto the wheels */
    fr_dof_kind kind[FR_MDOF_MAX_DOF];
    const char *dof_name[FR_MDOF_MAX_DOF];      /* "bounce", "pitch", "roll", "wheel FL", ... */
    const fr_quantity *hop_freq[FR_MDOF_MAX_DOF]; /* a wheel DOF: the frequency of its own hop
                                                     mode (&FR_Q_wheel_hop_fl_hz); NULL else */
    /* per input: distance behind the front axle (0 front, wheelbase rear) and the wheel DOF
     * it drives (for tire deflection and load) */
    double input_behind_front_m[FR_MDOF_MAX_IN];
    int input_wheel[FR_MDOF_MAX_IN];
    const char *input_name[FR_MDOF_MAX_IN];
    /* per corner (suspension): body coordinates and the wheel DOF (-1 for a body-only model) */
    int corners;
    double corner_x_m[FR_MDOF_MAX_IN], corner_y_m[FR_MDOF_MAX_IN];
    int corner_wheel[FR_MDOF_MAX_IN];
    double corner_spring_n_per_m[FR_MDOF_MAX_IN], corner_damper_n_s_per_m[FR_MDOF_MAX_IN];
    double corner_tire_n_per_m[FR_MDOF_MAX_IN], corner_tire_damper_n_s_per_m[FR_MDOF_MAX_IN];
} fr_mdof_system;

/* Validation (first bad field named; FR_ERR_INPUT). */
fr_status fr_full_car_check(const fr_full_car *car, fr_error *err);

/* Quarter car: DOF [sprung, wheel], one input. */
fr_status fr_quarter_car_system(const fr_quarter_car *q, fr_mdof_system *out, fr_error *err);
/* Half car (pitch plane, front and rear pairs lumped: axle spring = 2 x wheel spring, ...):
 * DOF [bounce, pitch, wheel F, wheel R], inputs [front, rear]. */
fr_status fr_half_car_system(const fr_full_car *car, fr_mdof_system *out, fr_error *err);
/* Full car: DOF [bounce, pitch, roll, wheel FL, FR, RL, RR], inputs [FL, FR, RL, RR]. */
fr_status fr_full_car_system(const fr_full_car *car, fr_mdof_system *out, fr_error *err);
/* Body-only pitch plane (slides 83-110): DOF [bounce, pitch], inputs [front, rear] acting
 * through each end's spring and damper (damping ratio on its static mass share). */
fr_status fr_pitch_plane_system(const fr_pitch_plane *p, fr_mdof_system *out, fr_error *err);

typedef struct fr_mode {
    double freq_hz;                     /* undamped: K v = w^2 M v */
    double shape[FR_MDOF_MAX_DOF];      /* largest |component| scaled to 1 (m or rad) */
    double energy[FR_MDOF_MAX_DOF];     /* kinetic-energy fraction per DOF, sums to 1 */
    char label[48];                     /* "bounce", "pitch", "roll", "wheel hop FL",
                                           "front wheel hop (in phase)", ... */
    fr_dof_kind kind;                   /* what the label names: the body coordinate that
                                           moves most (bounce, pitch, roll) or a wheel mode */
    const fr_quantity *freq;            /* the quantity freq_hz is (&FR_Q_bounce_hz,
                                           &FR_Q_front_wheel_hop_in_phase_hz, ...): what the
                                           label says, as a descriptor; never NULL */
} fr_mode;

typedef struct fr_damped_mode {
    double re_per_s, im_rad_s;          /* eigenvalue lambda of the state matrix (Im >= 0) */
    double freq_im_hz;                  /* Im(lambda)/2pi: damped frequency */
    double freq_abs_hz;                 /* |lambda|/2pi: undamped-equivalent frequency */
    double damping_ratio;               /* -Re(lambda)/|lambda| */
    double energy[FR_MDOF_MAX_DOF];     /* |v_j|^2 M_jj fractions of the displacement part */
    char label[48];
    fr_dof_kind kind;                   /* as fr_mode.kind */
    const fr_quantity *freq;            /* as fr_mode.freq */
} fr_damped_mode;

/* Undamped modes sorted by frequency (n of them) and damped modes (one per conjugate pair,
 * overdamped real roots one each), sorted by |lambda|; *n_damped their count. */
fr_status fr_mdof_modes(const fr_mdof_system *s, fr_mode *modes, fr_damped_mode *damped,
                        int *n_damped, fr_error *err);

/* Total mechanical energy 1/2 q'^T M q' + 1/2 q^T K q (no road input). */
double fr_mdof_energy(const fr_mdof_system *s, const double *q, const double *qdot);

#endif
