/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/lmv.h"

#include <math.h>
#include <string.h>

#include "flatride/quarter.h"
#include "flatride/unit_constants.h"

static void condition(const fr_quarter_car *q, fr_lmv_condition *c)
{
    memset(c, 0, sizeof *c);
    c->sprung_mass_kg = q->sprung_mass_kg;
    c->sprung_simple_hz = sqrt(q->spring_rate_n_per_m / q->sprung_mass_kg) / FR_TWO_PI;
    c->hop_simple_hz = sqrt((q->spring_rate_n_per_m + q->tire_rate_n_per_m) / q->unsprung_mass_kg) /
                       FR_TWO_PI;
    fr_quarter_eigen_hz(q, &c->sprung_eigen_hz, &c->hop_eigen_hz);
    c->static_deflection_m = q->sprung_mass_kg * FR_G_M_PER_S2 / q->spring_rate_n_per_m;
    c->damping_ratio = fr_quarter_damping_ratio(q);
    c->freq_in_range = c->sprung_simple_hz >= FR_LMV_RIDE_LOW_HZ - 1e-12 &&
                       c->sprung_simple_hz <= FR_LMV_RIDE_HIGH_HZ + 1e-12;
    c->deflection_in_range = c->static_deflection_m >= FR_LMV_DEFLECTION_LOW_M - 1e-12 &&
                             c->static_deflection_m <= FR_LMV_DEFLECTION_HIGH_M + 1e-12;
}

fr_status fr_lmv_analyse(const fr_quarter_car *kerb, double laden_kg, fr_lmv_study *out,
                         fr_error *err)
{
    fr_status st = fr_quarter_validate(kerb, err);
    if (st != FR_OK)
        return st;
    if (!isfinite(laden_kg) || !(laden_kg > 0.0))
        return fr_error_set(err, FR_ERR_INPUT, "LMV study: laden sprung mass must be > 0 (got %g kg)",
                            laden_kg);
    memset(out, 0, sizeof *out);
    condition(kerb, &out->kerb);
    fr_quarter_car l = *kerb;
    l.sprung_mass_kg = laden_kg;
    condition(&l, &out->laden);
    out->freq_change = out->kerb.sprung_simple_hz / out->laden.sprung_simple_hz - 1.0;
    out->is_lmv = fabs(out->freq_change) > FR_LMV_FREQ_CHANGE_LIMIT;
    out->mass_for_1hz_kg = kerb->spring_rate_n_per_m / (FR_TWO_PI * FR_TWO_PI);
    out->mass_for_6in_kg = FR_LMV_DEFLECTION_HIGH_M * kerb->spring_rate_n_per_m / FR_G_M_PER_S2;
    return FR_OK;
}

fr_status fr_lmv_retune(const fr_quarter_car *base, const double *reductions, size_t n,
                        fr_lmv_retune_row *rows, fr_error *err)
{
    fr_status st = fr_quarter_validate(base, err);
    if (st != FR_OK)
        return st;
    for (size_t i = 0; i < n; i++) {
        double r = reductions[i];
        if (!isfinite(r) || r < 0.0 || r >= 1.0)
            return fr_error_set(err, FR_ERR_INPUT, "LMV retune: reduction %g outside [0, 1)", r);
        fr_lmv_retune_row *row = &rows[i];
        memset(row, 0, sizeof *row);
        fr_quarter_car fixed = *base;
        fixed.sprung_mass_kg = base->sprung_mass_kg * (1.0 - r);
        fr_quarter_car tuned = fixed;
        tuned.spring_rate_n_per_m = base->spring_rate_n_per_m * (1.0 - r);
        fr_lmv_condition cf, ct;
        condition(&fixed, &cf);
        condition(&tuned, &ct);
        row->reduction = r;
        row->sprung_mass_kg = fixed.sprung_mass_kg;
        row->fixed_sprung_hz = cf.sprung_simple_hz;
        row->fixed_sprung_eigen_hz = cf.sprung_eigen_hz;
        row->retuned_spring_n_per_m = tuned.spring_rate_n_per_m;
        row->retuned_sprung_hz = ct.sprung_simple_hz;
        row->retuned_hop_hz = ct.hop_simple_hz;
        row->retuned_sprung_eigen_hz = ct.sprung_eigen_hz;
        row->retuned_hop_eigen_hz = ct.hop_eigen_hz;
        row->mass_ratio = fixed.sprung_mass_kg / base->unsprung_mass_kg;
        row->retuned_damping_ratio = ct.damping_ratio;
        row->static_deflection_m = ct.static_deflection_m;
    }
    return FR_OK;
}
