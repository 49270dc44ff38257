/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figure `modes`: modal participation of the full car (half car when roll data lack), with the
 * tables of undamped and damped modes in its data. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "fig_common.h"
#include "fig_pitch.h"
#include "flatride/multidof.h"

/* One colour per coordinate kind, the same for every vehicle and model (Okabe-Ito): body
 * bounce blue, pitch vermillion, roll bluish green; the wheels orange (front left, or the
 * half car's front), sky blue (front right), reddish purple (rear left, or the half car's
 * rear), grey (rear right). */
static fr_rgba coordinate_colour(const char *name)
{
    enum { GREY = -1 };
    static const struct {
        const char *name;
        int hue; /* palette index, or GREY */
    } kinds[] = {
        { "bounce", FR_HUE_BLUE },        { "sprung", FR_HUE_BLUE },
        { "pitch", FR_HUE_VERMILLION },   { "roll", FR_HUE_GREEN },
        { "wheel FL", FR_HUE_ORANGE },    { "wheel front", FR_HUE_ORANGE },
        { "wheel", FR_HUE_ORANGE },       { "wheel FR", FR_HUE_SKY },
        { "wheel RL", FR_HUE_PURPLE },    { "wheel rear", FR_HUE_PURPLE },
        { "wheel RR", GREY },
    };
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        if (strcmp(name, kinds[i].name) == 0)
            return kinds[i].hue == GREY ? (fr_rgba){ 100, 100, 100, 255 }
                                        : fr_chart_palette((size_t)kinds[i].hue);
    return (fr_rgba){ 0, 0, 0, 255 };
}

/* Replace the first `from` in s by the shorter `to`, in place. */
static void shorten(char *s, size_t size, const char *from, const char *to)
{
    char *at = strstr(s, from);
    if (!at)
        return;
    char rest[64];
    snprintf(rest, sizeof rest, "%s", at + strlen(from));
    snprintf(at, size - (size_t)(at - s), "%s%s", to, rest);
}

fr_status fp_build_modes(const fr_figure_request *req, fr_chart **chart_out,
                         fr_dataset *data, fr_error *err)
{
    const fr_vehicle *v = req->vehicle;
    fr_full_car car;
    fr_mdof_system s;
    int full = fr_vehicle_full_car(v, &car, NULL) == FR_OK && fr_full_car_check(&car, NULL) == FR_OK;
    fr_status st = FR_OK;
    if (!full)
        st = fp_half_car(v, &car, err);
    if (st == FR_OK)
        st = full ? fr_full_car_system(&car, &s, err) : fr_half_car_system(&car, &s, err);
    if (st != FR_OK)
        return st;
    fr_mode m[FR_MDOF_MAX_DOF];
    fr_damped_mode d[2 * FR_MDOF_MAX_DOF];
    int nd = 0;
    st = fr_mdof_modes(&s, m, d, &nd, err);
    if (st != FR_OK)
        return st;

    char title[400];
    snprintf(title, sizeof title, "%s modes", full ? "full-car (7 DOF)" : "half-car (4 DOF)");
    fr_chart *c = fr_fig_chart_titled(req, &(fr_title){.text = title,
                                                       .vehicle = fr_vehicle_title(v)},
                                      err);
    if (!c)
        return err ? err->status : FR_ERR_NOMEM;
    const int n = s.n;
    /* The labels above the bars and the colour key state their full and short forms, one
     * group per row (a row is all full or all short); the chart places them and shortens or
     * leaves out what does not fit. */
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){
        .title = "Kinetic energy share per coordinate",
        .x = { .label = "Mode", .min = 0.4, .max = n + 0.6, .tick_step = 1, .grid = FR_GRID_NONE },
        .y = { .label = "Share of the mode's kinetic energy", .min = 0, .max = 1.4,
               .tick_step = 0.2 },
        .legend = FR_LEGEND_NONE });
    fr_rgba dof_col[FR_MDOF_MAX_DOF];
    for (int j = 0; j < n; j++)
        dof_col[j] = coordinate_colour(s.dof_name[j]);
    for (int k = 0; k < n; k++) {
        double y = 0.0;
        for (int j = 0; j < n; j++) {
            double e = m[k].energy[j];
            if (e <= 1e-4) {
                y += e;
                continue;
            }
            double xs[4] = { k + 1 - 0.32, k + 1 + 0.32, k + 1 + 0.32, k + 1 - 0.32 };
            double ys[4] = { y, y, y + e, y + e };
            fr_panel_add_polygon(p, xs, ys, 4,
                                 &(fr_shape_style){ .fill = dof_col[j],
                                                    .stroke = { 255, 255, 255, 255 },
                                                    .width_lpx = 1 });
            y += e;
        }
        /* the matching damped mode: the same quantity, else the same rank */
        const fr_damped_mode *dm = k < nd ? &d[k] : NULL;
        for (int q = 0; q < nd; q++)
            if (d[q].freq == m[k].freq) {
                dm = &d[q];
                break;
            }
        char l1[64], l1b[64], l2[64], s1[64], s1b[64], s2[32], n1[32], n2[32], n3[32];
        snprintf(l1, sizeof l1, "%s", m[k].label);
        l1b[0] = '\0';
        char *paren = strstr(l1, " (");
        if (paren) { /* "front wheel hop (in phase)" on two lines */
            snprintf(l1b, sizeof l1b, "%s", paren + 1);
            *paren = '\0';
        }
        /* short forms: "F hop", "(anti)", the undamped frequency alone */
        snprintf(s1, sizeof s1, "%s", l1);
        shorten(s1, sizeof s1, " wheel hop", " hop");
        shorten(s1, sizeof s1, "wheel hop", "hop");
        shorten(s1, sizeof s1, "front ", "F ");
        shorten(s1, sizeof s1, "rear ", "R ");
        snprintf(s1b, sizeof s1b, "%s", l1b);
        shorten(s1b, sizeof s1b, "antiphase", "anti");
        shorten(s1b, sizeof s1b, "in phase", "in");
        snprintf(s2, sizeof s2, "%s Hz", fr_fmt_fixed(m[k].freq_hz, 2, n1, sizeof n1));
        if (dm)
            snprintf(l2, sizeof l2, "%s Hz | %s Hz, \xce\xb6 %s", n1,
                     fr_fmt_fixed(dm->freq_im_hz, 2, n2, sizeof n2), fr_fmt_fixed(dm->damping_ratio, 2, n3, sizeof n3));
        else
            snprintf(l2, sizeof l2, "%s", s2);
        /* A column above the bar, set by the chart from its measured lines: the frequencies
         * just above the bar, the phase over them, the name on top. */
        const double y_above_bar = 1.035;
        fr_panel_add_text(p, &(fr_annotation){ .text = l2, .short_text = s2, .x = k + 1, .y = y_above_bar,
                                               .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM,
                                               .priority = FR_PRIORITY_HIGH,
                                               .placement = FR_PLACE_STILL, .group = 3, .stack = k + 1 });
        if (l1b[0])
            fr_panel_add_text(p, &(fr_annotation){ .text = l1b, .short_text = s1b, .x = k + 1, .y = y_above_bar,
                                                   .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM,
                                                   .placement = FR_PLACE_STILL, .group = 2,
                                                   .stack = k + 1 });
        fr_panel_add_text(p, &(fr_annotation){ .text = l1, .short_text = s1, .x = k + 1, .y = y_above_bar,
                                               .anchor = FR_ANCHOR_CENTER | FR_ANCHOR_BOTTOM,
                                               .bold = true, .priority = FR_PRIORITY_HIGH,
                                               .placement = FR_PLACE_STILL, .group = 1,
                                               .stack = k + 1 });
    }
    /* The colour key along the top; what the frequency labels show at its end, in their group:
     * when they take their short forms (the undamped frequency alone) this says so too. */
    fr_panel_add_key(p, &(fr_key_entry){ .text = "coordinate colours:", .part = FR_KEY_CAPTION });
    for (int j = 0; j < n; j++) {
        const char *name = s.dof_name[j];
        fr_panel_add_key(p, &(fr_key_entry){ .text = name,
                                             .short_text = strncmp(name, "wheel ", 6) == 0 ? name + 6 : NULL,
                                             .color = dof_col[j] });
    }
    fr_panel_add_key(p, &(fr_key_entry){ .text = "labels: undamped | damped Im(\xce\xbb)/2\xcf\x80, damping ratio \xce\xb6",
                                         .short_text = "labels: undamped frequency",
                                         .part = FR_KEY_NOTE, .group = 3 });

    /* data */
    fr_dataset_add_note_as(data, FR_NOTE_METHOD,
                           "model", full ? "full car, 7 DOF" : "half car, 4 DOF (no roll data)");
    const char *hdr_u[2 + FR_MDOF_MAX_DOF];
    char names[FR_MDOF_MAX_DOF][32];
    hdr_u[0] = "mode";
    hdr_u[1] = "frequency";
    for (int j = 0; j < n; j++) {
        snprintf(names[j], sizeof names[j], "energy %s", s.dof_name[j]);
        hdr_u[2 + j] = names[j];
    }
    size_t t = 0;
    const fr_quantity *q_u[2 + FR_MDOF_MAX_DOF] = {NULL, &FR_Q_mode_freq_undamped_hz};
    for (int j = 0; j < n; j++)
        q_u[2 + j] = &FR_Q_modal_energy_share;
    fr_dataset_add_table_of(data, "modes_undamped", "Undamped modes (K v = w^2 M v)",
                            (size_t)(2 + n), hdr_u, q_u, &t);
    for (int k = 0; k < n; k++) {
        fr_dataset_table_text(data, t, m[k].label);
        fr_dataset_table_number(data, t, m[k].freq_hz, 3);
        for (int j = 0; j < n; j++)
            fr_dataset_table_number(data, t, m[k].energy[j], 3);
    }
    static const char *const hdr_d[5] = { "mode", "Im(lambda)/2pi", "|lambda|/2pi", "damping ratio",
                                          "Re(lambda)" };
    static const fr_quantity *const q_d[5] = {NULL, &FR_Q_mode_freq_damped_hz,
                                              &FR_Q_mode_freq_undamped_hz,
                                              &FR_Q_modal_damping_ratio,
                                              &FR_Q_eigen_real_part_per_s};
    fr_dataset_add_table_of(data, "modes_damped", "Damped modes (state-space eigenvalues)", 5,
                            hdr_d, q_d, &t);
    for (int k = 0; k < nd; k++) {
        fr_dataset_table_text(data, t, d[k].label);
        fr_dataset_table_number(data, t, d[k].freq_im_hz, 3);
        fr_dataset_table_number(data, t, d[k].freq_abs_hz, 3);
        fr_dataset_table_number(data, t, d[k].damping_ratio, 3);
        fr_dataset_table_number(data, t, d[k].re_per_s, 3);
    }
    fp_add_system_matrices(&s, data);
    /* each mode's frequency under the quantity the model says it is (two modes of one kind:
     * the lower) */
    for (int k = 0; k < n; k++)
        if (!fr_dataset_scalar_find(data, m[k].freq, NULL))
            fr_dataset_add_scalar(data, m[k].freq, m[k].freq_hz, "undamped natural frequency");
    return fr_fig_finish(c, data, chart_out, err);
}
