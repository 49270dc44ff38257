/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The base-excited 1-DOF mount's transmissibility and phase (flatride/transmissibility.h). */
#include <math.h>

#include "flatride/transmissibility.h"

double fr_base_transmissibility(double r, double zeta)
{
    double a = 2 * zeta * r;
    return sqrt((1 + a * a) / ((1 - r * r) * (1 - r * r) + a * a));
}

double fr_base_transmissibility_phase_rad(double r, double zeta)
{
    double num = 2 * zeta * r * r * r;
    double den = 1 - r * r + 4 * zeta * zeta * r * r;
    return -atan2(num, den);
}
