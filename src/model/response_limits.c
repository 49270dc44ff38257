/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Where a linear response passes the suspension's travel limits: the bump stop and full
 * droop, which the linear model does not know of. */
#include <math.h>
#include <stdbool.h>

#include "flatride/response.h"

void fr_response_travel_limits(const fr_response *r, int wheel, double bump_m, double droop_m,
                               fr_travel_limits *out)
{
    out->bump_s = out->droop_s = NAN;
    out->bump_past_m = out->droop_past_m = NAN;
    if (wheel < 0 || wheel >= r->wheels || !r->travel_m[wheel])
        return;
    const double *x = r->travel_m[wheel];
    const bool has_bump = isfinite(bump_m) && bump_m > 0.0;
    const bool has_droop = isfinite(droop_m) && droop_m > 0.0;
    if (has_bump)
        out->bump_past_m = -r->metrics.travel_min_m[wheel] - bump_m;
    if (has_droop)
        out->droop_past_m = r->metrics.travel_max_m[wheel] - droop_m;
    for (size_t k = 0; k < r->n; k++) {
        if (has_bump && isnan(out->bump_s) && x[k] < -bump_m)
            out->bump_s = r->t_s[k];
        if (has_droop && isnan(out->droop_s) && x[k] > droop_m)
            out->droop_s = r->t_s[k];
    }
}
