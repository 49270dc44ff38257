/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Damper <-> damping ratio and axle shares of the sprung mass (see flatride/damping.h). */
#include "flatride/damping.h"

#include <math.h>

double fr_critical_damping(double rate_n_per_m, double mass_kg)
{
    return 2.0 * sqrt(rate_n_per_m * mass_kg);
}

double fr_damping_ratio(double c_n_s_per_m, double rate_n_per_m, double mass_kg)
{
    return c_n_s_per_m / fr_critical_damping(rate_n_per_m, mass_kg);
}

double fr_damping_coefficient(double zeta, double rate_n_per_m, double mass_kg)
{
    return zeta * fr_critical_damping(rate_n_per_m, mass_kg);
}

double fr_damped_frequency(double undamped, double zeta)
{
    if (zeta >= 1.0)
        return 0.0;
    return undamped * sqrt(1.0 - zeta * zeta);
}

double fr_axle_share_kg(double sprung_mass_kg, double cg_to_front_m, double cg_to_rear_m,
                        fr_axle axle)
{
    double l = cg_to_front_m + cg_to_rear_m;
    if (!(l > 0.0))
        return NAN;
    /* moments about the other axle: the front carries the part the rear arm lr balances */
    return sprung_mass_kg * (axle == FR_AXLE_FRONT ? cg_to_rear_m : cg_to_front_m) / l;
}

double fr_corner_share_kg(double sprung_mass_kg, double cg_to_front_m, double cg_to_rear_m,
                          fr_axle axle)
{
    return fr_axle_share_kg(sprung_mass_kg, cg_to_front_m, cg_to_rear_m, axle) /
           FR_WHEELS_PER_AXLE;
}
