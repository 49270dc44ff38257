/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Olley's end model with the bump acting through the spring only (the course's variant). */
#include <math.h>

#include "flatride/olley.h"

double fr_olley_step_response_spring(double h, double freq_hz, double zeta, double tau)
{
    if (tau < 0.0)
        return 0.0;
    const double w = 2.0 * M_PI * freq_hz, decay = exp(-zeta * w * tau);
    if (zeta < 1.0 - 1e-9) {
        const double wd = w * sqrt(1.0 - zeta * zeta);
        return h * (1.0 - decay * (cos(wd * tau) + (zeta * w / wd) * sin(wd * tau)));
    }
    if (zeta <= 1.0 + 1e-9)
        return h * (1.0 - decay * (1.0 + w * tau));
    const double wd = w * sqrt(zeta * zeta - 1.0);
    return h * (1.0 - decay * (cosh(wd * tau) + (zeta * w / wd) * sinh(wd * tau)));
}
