/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The study's road-class spectrum in its named form (ISO 8608 or the low-mass-vehicle
 * thesis), shared by the road spectra, comfort and random-road entries. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fig_common.h"
#include "flatride/numfmt.h"

fr_road_psd fr_fig_study_road(const fr_vehicle *v, char *name, size_t name_size)
{
    fr_study s;
    fr_vehicle_study(v, &s);
    int k = s.road_class - 'A'; /* 'A'..'H': the key table's choices and default */
    double w = NAN;
    fr_vehicle_value(v, "study.road_waviness", &w); /* given, else the key table's default */
    const int thesis = strcmp(fr_vehicle_text(v, "study.road_psd"), "lmv_thesis") == 0;
    fr_road_psd r = fr_road_class_preset(thesis ? FR_ROAD_PRESET_LMV_THESIS
                                                : FR_ROAD_PRESET_ISO8608,
                                         k, w);
    if (name) {
        char wb[32] = "";
        if (w != 2.0) {
            char n[24];
            fr_fmt_sig(w, 3, n, sizeof n);
            snprintf(wb, sizeof wb, ", w = %s", n);
        }
        /* the thesis's form with ISO's levels: say both, the class is ISO's */
        snprintf(name, name_size, "ISO 8608 class %c%s%s", 'A' + k,
                 thesis ? ", LMV thesis form" : "", wb);
    }
    return r;
}

void fr_fig_study_road_data(const fr_road_psd *r, const char *name, fr_dataset *data)
{
    const double ref = fr_road_ref_wavenumber(r);
    fr_dataset_add_note(data, "road_psd", name);
    fr_dataset_add_scalar(data, &FR_Q_road_waviness, r->waviness, "Gd ~ n^-w");
    fr_dataset_add_scalar(data, &FR_Q_road_ref_wavenumber_cycle_per_m, ref, "reference wavenumber of the class level");
    fr_dataset_add_scalar(data, &FR_Q_road_gd_ref_m3, r->gd_n0_m3, "class level Gd at the reference wavenumber");
    if (ref != 0.1) /* FR_ROAD_PRESET_LMV_THESIS: what is the thesis's and what is not */
        fr_dataset_add_note_as(data, FR_NOTE_METHOD, "road_psd_levels",
                            "the low-mass-vehicle thesis's form (eq. 3.11: Phi in angular "
                            "wavenumber at Omega0 = 1 rad/m) with ISO 8608's tabulated levels "
                            "Phi(Omega0) = 1, 4, 16, 64 ... e-6 m^3 for A, B, C, D ...; 0.53% "
                            "below iso8608 at w = 2, where ISO's two tables round differently. "
                            "The thesis's own B, C, D levels (64.75, 128.5, 192.25 e-6 m^3) "
                            "are wrong (errata) and not used");
}
