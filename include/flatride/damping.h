/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/damping.h - the damper / damping-ratio relation and each axle's share of the body.
 *
 * The one home of three formulas every model uses:
 *   c = 2 zeta sqrt(k m)                 (viscous damper of a mass m on a spring k)
 *   wd = w sqrt(1 - zeta^2)              (damped natural frequency of that 1-DOF)
 *   m_front = Ms lr / l, m_rear = Ms lf / l   (static share of the sprung mass on an axle,
 *                                              half of it on each wheel)
 * All SI, pure functions, no vehicle file involved (the vehicle reader, the models and the
 * figures call them; quarter.h includes this header).
 */
#ifndef FLATRIDE_DAMPING_H
#define FLATRIDE_DAMPING_H

/* Which axle of a two-axle car. */
typedef enum fr_axle {
    FR_AXLE_FRONT = 0,
    FR_AXLE_REAR = 1
} fr_axle;

/* Wheels on one axle: an axle rate or damper is twice the per-wheel value. */
#define FR_WHEELS_PER_AXLE 2

/* Critical damping 2 sqrt(k m) (N*s/m) of mass_kg on rate_n_per_m (both > 0). */
double fr_critical_damping(double rate_n_per_m, double mass_kg);
/* Damping ratio of damper c_n_s_per_m on that mass and spring: c / (2 sqrt(k m)). */
double fr_damping_ratio(double c_n_s_per_m, double rate_n_per_m, double mass_kg);
/* The damper that gives damping ratio zeta (>= 0): 2 zeta sqrt(k m) (N*s/m). */
double fr_damping_coefficient(double zeta, double rate_n_per_m, double mass_kg);

/* Damped natural frequency undamped sqrt(1 - zeta^2) of a 1-DOF, in the unit of `undamped`
 * (Hz in, Hz out; rad/s in, rad/s out: the factor is dimensionless); 0 when zeta >= 1 (the
 * mass creeps back without ringing). */
double fr_damped_frequency(double undamped, double zeta);

/* Static share (kg) of sprung_mass_kg carried by one axle of a body whose c.g. lies
 * cg_to_front_m behind the front axle and cg_to_rear_m ahead of the rear one:
 * Ms lr / l for the front, Ms lf / l for the rear (moments about the other axle).
 * NaN when the wheelbase lf + lr is not > 0. */
double fr_axle_share_kg(double sprung_mass_kg, double cg_to_front_m, double cg_to_rear_m,
                        fr_axle axle);

/* The same per wheel: the axle share / FR_WHEELS_PER_AXLE. */
double fr_corner_share_kg(double sprung_mass_kg, double cg_to_front_m, double cg_to_rear_m,
                          fr_axle axle);

#endif
