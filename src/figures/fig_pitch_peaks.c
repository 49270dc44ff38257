/* SPDX-License-Identifier: GPL-3.0-or-later */
/* When each step-response peak happens, and the half car with its rear wheel delayed by
 * wheelbase/speed beside both wheels hit at once. */
#include <math.h>
#include <stdio.h>

#include "fig_pitch.h"

static void time_scalar(fr_dataset *d, const char *prefix, const char *wheel, const char *name,
                        double t_s)
{
    if (isnan(t_s))
        return;
    char key[96];
    snprintf(key, sizeof key, "%s_%s%s_time_s", prefix, wheel, name);
    fr_dataset_add_scalar_id(d, key, t_s, "time of the peak after the front wheel's input");
}

void fp_peak_time_scalars(fr_dataset *data, const char *prefix, const fr_response *r)
{
    fr_response_peak_times p;
    fr_response_peak_times_of(r, &p);
    time_scalar(data, prefix, "", "sprung_max", p.sprung_max_s);
    time_scalar(data, prefix, "", "accel_max", p.accel_max_s);
    time_scalar(data, prefix, "", "accel_min", p.accel_min_s);
    time_scalar(data, prefix, "", "pitch_max", p.pitch_max_s);
    time_scalar(data, prefix, "", "pitch_min", p.pitch_min_s);
    for (int w = 0; w < r->wheels; w++) {
        const char *end = r->wheels == 1 ? "" : (w == 0 ? "front_" : "rear_");
        time_scalar(data, prefix, end, "unsprung_max", p.unsprung_max_s[w]);
        time_scalar(data, prefix, end, "travel_max", p.travel_max_s[w]);
        time_scalar(data, prefix, end, "travel_min", p.travel_min_s[w]);
        time_scalar(data, prefix, end, "wheel_deflection_max", p.wheel_defl_max_s[w]);
        time_scalar(data, prefix, end, "wheel_deflection_min", p.wheel_defl_min_s[w]);
        time_scalar(data, prefix, end, "tire_load_max", p.tire_load_max_s[w]);
        time_scalar(data, prefix, end, "tire_load_min", p.tire_load_min_s[w]);
    }
}

static void number_or_blank(fr_dataset *d, size_t t, double v, int decimals)
{
    if (isnan(v))
        fr_dataset_table_text(d, t, "");
    else
        fr_dataset_table_number(d, t, v, decimals);
}

static void times_row(fr_dataset *d, size_t t, const char *name, double q, double hf, double hr)
{
    fr_dataset_table_text(d, t, name);
    number_or_blank(d, t, q, 4);
    number_or_blank(d, t, hf, 4);
    number_or_blank(d, t, hr, 4);
}

int fp_metric_decimals(const fr_quantity *q)
{
    switch (q->kind) {
    case FR_QK_FORCE:
    case FR_QK_WEIGHT:
        return 0;
    case FR_QK_TIME:
        return 1;
    case FR_QK_ANGLE:
        return 5;
    case FR_QK_ACCELERATION:
        return 3;
    default:
        return 4;
    }
}

/* One row of the wheel-timing table: q says what it is, its SI unit the unit cell. */
static void timing_row(fr_dataset *d, size_t t, const char *name, const fr_quantity *q,
                       double dv, double dt, double sv, double st)
{
    const int dec = fp_metric_decimals(q);
    fr_dataset_table_row_quantity(d, t, q);
    fr_dataset_table_text(d, t, name);
    fr_dataset_table_text(d, t, q->si_unit);
    fr_dataset_table_number(d, t, dv, dec);
    number_or_blank(d, t, dt, 4);
    fr_dataset_table_number(d, t, sv, dec);
    number_or_blank(d, t, st, 4);
}

void fp_step_timing_tables(fr_dataset *data, const fr_response *rq, const fr_response *rh,
                           const fr_full_car *car, const fr_road_input *in,
                           const fr_response_config *cfg)
{
    fr_response_peak_times pq, ph;
    fr_response_peak_times_of(rq, &pq);
    if (rh)
        fr_response_peak_times_of(rh, &ph);
    static const char *const hdr[4] = {"peak", "quarter car", "half car, c.g. or front",
                                       "half car rear"};
    static const fr_quantity *const cols[4] = {NULL, &FR_Q_step_peak_time_quarter_s,
                                               &FR_Q_step_peak_time_half_front_s,
                                               &FR_Q_step_peak_time_half_rear_s};
    size_t t = 0;
    fr_dataset_add_table_of(data, "step_peak_times",
                            "Time of each step-response peak (from the front wheel's input)", 4,
                            hdr, cols, &t);
#define H(x) (rh ? (x) : NAN)
    times_row(data, t, "body displacement max", pq.sprung_max_s, H(ph.sprung_max_s), NAN);
    times_row(data, t, "body acceleration max", pq.accel_max_s, H(ph.accel_max_s), NAN);
    times_row(data, t, "body acceleration min", pq.accel_min_s, H(ph.accel_min_s), NAN);
    times_row(data, t, "pitch max", NAN, H(ph.pitch_max_s), NAN);
    times_row(data, t, "pitch min", NAN, H(ph.pitch_min_s), NAN);
    times_row(data, t, "wheel displacement max", pq.unsprung_max_s[0], H(ph.unsprung_max_s[0]),
              H(ph.unsprung_max_s[1]));
    times_row(data, t, "suspension travel max", pq.travel_max_s[0], H(ph.travel_max_s[0]),
              H(ph.travel_max_s[1]));
    times_row(data, t, "suspension travel min", pq.travel_min_s[0], H(ph.travel_min_s[0]),
              H(ph.travel_min_s[1]));
    times_row(data, t, "dynamic tire load max", pq.tire_load_max_s[0], H(ph.tire_load_max_s[0]),
              H(ph.tire_load_max_s[1]));
    times_row(data, t, "dynamic tire load min", pq.tire_load_min_s[0], H(ph.tire_load_min_s[0]),
              H(ph.tire_load_min_s[1]));
#undef H
    fp_peak_time_scalars(data, "quarter", rq);
    if (!rh || !car)
        return;
    fp_peak_time_scalars(data, "half", rh);

    /* the other wheel timing, so that the table shows both */
    fr_road_input other = *in;
    other.simultaneous = !in->simultaneous;
    fr_response ro;
    if (fr_response_half(car, &other, cfg, &ro, NULL) != FR_OK)
        return;
    const fr_response *del = in->simultaneous ? &ro : rh, *sim = in->simultaneous ? rh : &ro;
    fr_response_peak_times pd, ps;
    fr_response_peak_times_of(del, &pd);
    fr_response_peak_times_of(sim, &ps);
    const fr_response_metrics *a = &del->metrics, *b = &sim->metrics;
    static const char *const hdr2[6] = {"metric", "unit", "rear delayed l/V", "at",
                                        "both wheels at once", "at"};
    static const fr_quantity *const cols2[6] = {NULL, NULL, NULL, &FR_Q_time_s, NULL, &FR_Q_time_s};
    fr_dataset_add_table_of(data, "half_car_wheel_timing",
                         "Half car: rear wheel delayed by l/V beside both wheels at once", 6,
                         hdr2, cols2, &t);
    fr_dataset_table_set_role(data, t, 1, FR_COLUMN_ROW_UNIT);
    timing_row(data, t, "peak body displacement (c.g.)", &FR_Q_half_sprung_max_m, a->sprung_max_m, pd.sprung_max_s,
               b->sprung_max_m, ps.sprung_max_s);
    timing_row(data, t, "pitch max", &FR_Q_half_pitch_max_rad, a->pitch_max_rad, pd.pitch_max_s, b->pitch_max_rad,
               ps.pitch_max_s);
    timing_row(data, t, "pitch min", &FR_Q_half_pitch_min_rad, a->pitch_min_rad, pd.pitch_min_s, b->pitch_min_rad,
               ps.pitch_min_s);
    timing_row(data, t, "body acceleration max", &FR_Q_half_accel_max_m_per_s2, a->accel_max_m_s2, pd.accel_max_s,
               b->accel_max_m_s2, ps.accel_max_s);
    timing_row(data, t, "body acceleration min", &FR_Q_half_accel_min_m_per_s2, a->accel_min_m_s2, pd.accel_min_s,
               b->accel_min_m_s2, ps.accel_min_s);
    timing_row(data, t, "front tire load max", &FR_Q_half_front_tire_load_max_n, a->tire_load_max_n[0], pd.tire_load_max_s[0],
               b->tire_load_max_n[0], ps.tire_load_max_s[0]);
    timing_row(data, t, "rear tire load max", &FR_Q_half_rear_tire_load_max_n, a->tire_load_max_n[1], pd.tire_load_max_s[1],
               b->tire_load_max_n[1], ps.tire_load_max_s[1]);
    timing_row(data, t, "RMS body acceleration", &FR_Q_half_rms_accel_m_per_s2, a->rms_accel_m_s2, NAN,
               b->rms_accel_m_s2, NAN);
    fr_dataset_add_scalar(data, &FR_Q_half_simultaneous_sprung_max_m, b->sprung_max_m, "both wheels at once");
    fr_dataset_add_scalar(data, &FR_Q_half_simultaneous_pitch_max_rad, b->pitch_max_rad, "both wheels at once");
    fr_dataset_add_scalar(data, &FR_Q_half_simultaneous_pitch_min_rad, b->pitch_min_rad, "both wheels at once");
    fr_dataset_add_scalar(data, &FR_Q_half_simultaneous_accel_max_m_per_s2, b->accel_max_m_s2, "both wheels at once");
    fr_dataset_add_scalar(data, &FR_Q_half_simultaneous_rms_accel_m_per_s2, b->rms_accel_m_s2, "both wheels at once");
    fr_dataset_add_scalar(data, &FR_Q_half_delayed_sprung_max_m, a->sprung_max_m, "rear wheel after l/V");
    fr_dataset_add_scalar(data, &FR_Q_half_delayed_pitch_max_rad, a->pitch_max_rad, "rear wheel after l/V");
    fr_response_free(&ro);
}
