/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Olley's flat ride with the bump through spring and damper (slides 108-110 as drawn) beside
 * the course's variant through the spring only. */
#include <math.h>
#include <stdio.h>

#include "fig_pitch.h"
#include "flatride/olley.h"

static void ratio_key(char *key, size_t cap, double ratio, const char *what)
{
    char n[32];
    fr_fmt_fixed(ratio, 2, n, sizeof n);
    for (char *q = n; *q; q++)
        if (*q == '.')
            *q = '_';
    snprintf(key, cap, "%s_ratio_%s_rad", what, n);
}

fr_status fp_olley_input_table(fr_dataset *data, const fr_pitch_plane *pp,
                               const fr_olley_config *cfg, const double *ratios, size_t nr,
                               double own, fr_error *err)
{
    static const char *const hdr[5] = {"ff/fr", "RMS \xce\xb8, spring and damper",
                                       "RMS \xce\xb8, spring only", "peak |\xce\xb8|, spring and damper",
                                       "peak |\xce\xb8|, spring only"};
    static const fr_quantity *const cols[5] = {
        &FR_Q_olley_input_freq_ratio, &FR_Q_olley_input_rms_theta_damped_rad,
        &FR_Q_olley_input_rms_theta_spring_rad, &FR_Q_olley_input_peak_theta_damped_rad,
        &FR_Q_olley_input_peak_theta_spring_rad};
    size_t t = 0;
    fr_dataset_add_table_of(data, "olley_input",
                            "Flat ride: bump through spring and damper beside spring only", 5,
                            hdr, cols, &t);
    for (size_t i = 0; i <= nr; i++) {
        const double ratio = i < nr ? ratios[i] : own;
        if (!(ratio > 0) || !isfinite(ratio))
            continue;
        fr_olley_trace tr[2];
        for (int v = 0; v < 2; v++) {
            fr_olley_config c = *cfg;
            c.spring_only = v;
            fr_status st = fr_olley_traces(pp, &c, ratio, &tr[v], err);
            if (st != FR_OK) {
                if (v)
                    fr_olley_trace_free(&tr[0]);
                return st;
            }
        }
        fr_dataset_table_number(data, t, ratio, i < nr ? 2 : 3);
        fr_dataset_table_number_sig(data, t, tr[0].rms_theta_rad, 4);
        fr_dataset_table_number_sig(data, t, tr[1].rms_theta_rad, 4);
        fr_dataset_table_number_sig(data, t, tr[0].peak_theta_rad, 4);
        fr_dataset_table_number_sig(data, t, tr[1].peak_theta_rad, 4);
        char key[80];
        if (i == nr) {
            fr_dataset_add_scalar(data, &FR_Q_spring_only_own_rms_theta_rad, tr[1].rms_theta_rad, "bump through the spring only");
        } else {
            ratio_key(key, sizeof key, ratio, "spring_only_rms_theta");
            char which[48], nb[32];
            snprintf(which, sizeof which, "ff/fr = %s", fr_fmt_fixed(ratio, 2, nb, sizeof nb));
            fr_dataset_add_member_key(data, &FR_Q_spring_only_rms_theta_ratio_rad, key, which,
                                      tr[1].rms_theta_rad, "bump through the spring only");
        }
        fr_olley_trace_free(&tr[0]);
        fr_olley_trace_free(&tr[1]);
    }
    fr_dataset_add_note(data, "olley_input",
                        cfg->spring_only ? "curves: bump through the spring only"
                                         : "curves: bump through spring and damper");
    return FR_OK;
}
