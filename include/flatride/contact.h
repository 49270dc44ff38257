/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/contact.h - road contact of the wheel over a dip (slides 26-33).
 *
 * The wheel keeps contact with a dip of length >= l_min and depth <= d_max at speed V:
 *   l_min = V pi sqrt(mus/k)    (half a period of the wheel on the suspension spring)
 *   d_max = (Ws + Wus)/k        (the spring can push the wheel down this far at most)
 * Weights are forces (W = m g); g is a parameter because the course tables used
 * g = 386.4 in/s^2 (slide 28's fn = 86.04 cpm), while flatride uses standard g.
 */
#ifndef FLATRIDE_CONTACT_H
#define FLATRIDE_CONTACT_H

#include <stddef.h>

#include "flatride/status.h"

typedef struct fr_contact_row {
    double sprung_weight_n;      /* Ws */
    double unsprung_weight_n;    /* Wus */
    double spring_rate_n_per_m;  /* k */
    double speed_m_per_s;        /* V */
    double static_deflection_m;  /* ds = Ws/k */
    double sprung_freq_hz;       /* fn = sqrt(k g/Ws)/2pi */
    double sprung_period_s;      /* T = 1/fn */
    double l_min_m;              /* shortest dip the wheel follows */
    double d_max_m;              /* deepest dip the wheel follows */
} fr_contact_row;

/* All inputs > 0 and finite, else FR_ERR_INPUT. */
fr_status fr_contact_compute(double sprung_weight_n, double unsprung_weight_n,
                             double spring_rate_n_per_m, double speed_m_per_s, double g_m_per_s2,
                             fr_contact_row *out, fr_error *err);

/* Slide 28's table is a sweep of the unsprung weight (FR_CONTACT_VS_UNSPRUNG, factor
 * 1 + change) over the changes of study.unsprung_changes, whose default in the key table is the
 * slide's list. */

typedef enum fr_contact_sweep {
    FR_CONTACT_VS_UNSPRUNG, /* vary Wus */
    FR_CONTACT_VS_SPRING,   /* vary k */
    FR_CONTACT_VS_SPRUNG    /* vary Ws */
} fr_contact_sweep;

/* n rows with the swept quantity at factor[i] x its nominal value (factor > 0). */
fr_status fr_contact_sweep_rows(fr_contact_sweep what, double sprung_weight_n,
                                double unsprung_weight_n, double spring_rate_n_per_m,
                                double speed_m_per_s, double g_m_per_s2, const double *factor,
                                size_t n, fr_contact_row *out, fr_error *err);

#endif
