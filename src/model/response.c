/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/response.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gsl_quiet.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "flatride/multidof.h"
#include "flatride/road.h"
#include "flatride/unit_constants.h"
#include "response_lti.h"

void fr_response_free(fr_response *r)
{
    if (!r)
        return;
    free(r->t_s);
    free(r->sprung_m);
    free(r->pitch_rad);
    free(r->accel_m_s2);
    for (int w = 0; w < 2; w++) {
        free(r->unsprung_m[w]);
        free(r->road_m[w]);
        free(r->travel_m[w]);
        free(r->tire_load_n[w]);
    }
    memset(r, 0, sizeof *r);
}

typedef struct road_ctx {
    const fr_road_input *in;
    double delay_s[FR_MDOF_MAX_IN];
    int m;
    double *profile;          /* random: elevations at x = x0 + j dx */
    size_t profile_n;
    double profile_x0_m, profile_dx_m;
} road_ctx;

/* Road elevation at time tau after the front wheel reaches the start of the event. */
static double road_at(const road_ctx *c, double tau)
{
    const fr_road_input *in = c->in;
    switch (in->kind) {
    case FR_ROAD_STEP:
        return tau >= 0.0 ? in->height_m : 0.0;
    case FR_ROAD_BUMP: {
        double x = tau * in->speed_m_per_s;
        if (x <= 0.0 || x >= in->length_m)
            return 0.0;
        return 0.5 * in->height_m * (1.0 - cos(FR_TWO_PI * x / in->length_m));
    }
    case FR_ROAD_SINE:
        return tau >= 0.0 ? in->height_m * sin(FR_TWO_PI * in->freq_hz * tau) : 0.0;
    case FR_ROAD_RANDOM: {
        double s = (tau * in->speed_m_per_s - c->profile_x0_m) / c->profile_dx_m;
        if (s <= 0.0)
            return c->profile[0];
        size_t j = (size_t)s;
        if (j + 1 >= c->profile_n)
            return c->profile[c->profile_n - 1];
        double f = s - (double)j;
        return c->profile[j] * (1.0 - f) + c->profile[j + 1] * f;
    }
    }
    return 0.0;
}

static void road_input(void *vctx, double t, double *u)
{
    const road_ctx *c = vctx;
    for (int i = 0; i < c->m; i++)
        u[i] = road_at(c, t - c->delay_s[i]);
}

static fr_status check_input(const fr_road_input *in, const fr_response_config *cfg,
                             int need_speed, fr_error *err)
{
    if (!in || !cfg)
        return fr_error_set(err, FR_ERR_INPUT, "response: no road input or configuration");
    if (!isfinite(cfg->duration_s) || !(cfg->duration_s > 0.0) || !isfinite(cfg->dt_s) ||
        !(cfg->dt_s > 0.0) || cfg->duration_s / cfg->dt_s > 2e6)
        return fr_error_set(err, FR_ERR_INPUT,
                            "response: need duration > 0, dt > 0 and at most 2e6 samples "
                            "(duration %g s, dt %g s)",
                            cfg->duration_s, cfg->dt_s);
    if (!isfinite(in->height_m))
        return fr_error_set(err, FR_ERR_INPUT, "response: road height is not finite");
    if (need_speed && (!isfinite(in->speed_m_per_s) || !(in->speed_m_per_s > 0.0)))
        return fr_error_set(err, FR_ERR_INPUT, "response: speed must be > 0 (got %g m/s)",
                            in->speed_m_per_s);
    if (in->kind == FR_ROAD_BUMP && (!isfinite(in->length_m) || !(in->length_m > 0.0)))
        return fr_error_set(err, FR_ERR_INPUT, "response: bump length must be > 0 (got %g m)",
                            in->length_m);
    if (in->kind == FR_ROAD_SINE && (!isfinite(in->freq_hz) || !(in->freq_hz > 0.0)))
        return fr_error_set(err, FR_ERR_INPUT, "response: sine frequency must be > 0 (got %g Hz)",
                            in->freq_hz);
    if (in->kind == FR_ROAD_RANDOM && (in->iso_class < 0 || in->iso_class >= FR_ISO8608_CLASS_COUNT))
        return fr_error_set(err, FR_ERR_INPUT, "response: ISO 8608 class must be A..H");
    if ((int)in->kind < 0 || in->kind > FR_ROAD_RANDOM)
        return fr_error_set(err, FR_ERR_INPUT, "response: unknown road input");
    return FR_OK;
}

/* Solve K q = Kr u for the static position on the road (start at rest). */
static fr_status static_state(const fr_mdof_system *s, const double *u, double *x0, fr_error *err)
{
    const size_t n = (size_t)s->n;
    double kd[FR_MDOF_MAX_DOF * FR_MDOF_MAX_DOF], rhs[FR_MDOF_MAX_DOF], q[FR_MDOF_MAX_DOF];
    for (size_t i = 0; i < n; i++) {
        double acc = 0.0;
        for (int c = 0; c < s->m; c++)
            acc += s->Kr[i][c] * u[c];
        rhs[i] = acc;
        for (size_t j = 0; j < n; j++)
            kd[i * n + j] = s->K[i][j];
    }
    gsl_matrix_view kv = gsl_matrix_view_array(kd, n, n);
    gsl_vector_view bv = gsl_vector_view_array(rhs, n), qv = gsl_vector_view_array(q, n);
    gsl_permutation *perm = gsl_permutation_alloc(n);
    if (!perm)
        return fr_error_set(err, FR_ERR_NOMEM, "response: out of memory");
    fr_gsl_quiet();
    int sign = 0;
    int rc = gsl_linalg_LU_decomp(&kv.matrix, perm, &sign);
    if (rc == GSL_SUCCESS)
        rc = gsl_linalg_LU_solve(&kv.matrix, perm, &bv.vector, &qv.vector);
    gsl_permutation_free(perm);
    if (rc != GSL_SUCCESS)
        return fr_error_set(err, FR_ERR_NUMERIC, "response: singular stiffness matrix");
    for (size_t i = 0; i < n; i++) {
        x0[i] = q[i];
        double acc = 0.0; /* p = M q' - Cr u with q' = 0 */
        for (int c = 0; c < s->m; c++)
            acc -= s->Cr[i][c] * u[c];
        x0[n + i] = acc;
    }
    return FR_OK;
}

static fr_status make_profile(road_ctx *c, double wheelbase_m, const fr_response_config *cfg,
                              fr_error *err)
{
    const fr_road_input *in = c->in;
    double v = in->speed_m_per_s;
    double dx = fmin(0.05, fmax(v * cfg->dt_s, 0.005));
    /* a fixed lead-in (at least 5 m, more for a longer wheelbase) so that the quarter car and
     * the half car's front wheel run on the same road for the same seed */
    double lead = fmax(5.0, wheelbase_m);
    double span = v * cfg->duration_s + lead + 4.0 * dx;
    size_t n = 16;
    while ((double)n * dx < span)
        n *= 2;
    if (n > ((size_t)1 << 24))
        return fr_error_set(err, FR_ERR_LIMIT, "response: random road too long");
    c->profile = malloc(sizeof(double) * n);
    if (!c->profile)
        return fr_error_set(err, FR_ERR_NOMEM, "response: out of memory");
    fr_profile_spec spec;
    memset(&spec, 0, sizeof spec);
    spec.psd = in->psd ? *in->psd : fr_road_iso8608(in->iso_class);
    spec.spacing_m = dx;
    spec.seed = in->seed;
    fr_status st = fr_road_profile(&spec, n, c->profile, err);
    if (st != FR_OK)
        return st;
    /* ISO 8608 levels are per unit height; scale by height_m if given (0 = 1) */
    double scale = in->height_m != 0.0 ? in->height_m : 1.0;
    for (size_t j = 0; j < n; j++)
        c->profile[j] *= scale;
    c->profile_n = n;
    c->profile_dx_m = dx;
    c->profile_x0_m = -lead - 2.0 * dx; /* the rear wheel starts on the profile too */
    return FR_OK;
}

/* Static tire load + dynamic: the first time it goes below zero, how low and for how long. */
static void lift_off(fr_response *out, int w, double static_n)
{
    fr_response_metrics *m = &out->metrics;
    m->static_tire_load_n[w] = static_n;
    m->tire_force_min_n[w] = static_n + m->tire_load_min_n[w];
    m->lift_off_s[w] = NAN;
    m->airborne_s[w] = 0.0;
    for (size_t k = 0; k < out->n; k++)
        if (static_n + out->tire_load_n[w][k] < 0.0) {
            if (isnan(m->lift_off_s[w]))
                m->lift_off_s[w] = out->t_s[k];
            m->airborne_s[w] += out->dt_s;
        }
}

static fr_status run(const fr_mdof_system *s, const fr_road_input *in,
                     const fr_response_config *cfg, double wheelbase_m, int wheels,
                     const double static_tire_n[2], fr_response *out, fr_error *err)
{
    memset(out, 0, sizeof *out);
    road_ctx c;
    memset(&c, 0, sizeof c);
    c.in = in;
    c.m = s->m;
    for (int i = 0; i < s->m; i++)
        c.delay_s[i] = s->input_behind_front_m[i] > 0.0 && !in->simultaneous
                           ? s->input_behind_front_m[i] / in->speed_m_per_s
                           : 0.0;
    fr_status st = FR_OK;
    if (in->kind == FR_ROAD_RANDOM)
        st = make_profile(&c, wheelbase_m, cfg, err);
    if (st != FR_OK) {
        free(c.profile);
        return st;
    }
    const size_t steps = (size_t)ceil(cfg->duration_s / cfg->dt_s - 1e-9);
    const size_t n = steps + 1, N = 2 * (size_t)s->n;
    double *x = malloc(sizeof(double) * N * n);
    if (!x) {
        free(c.profile);
        return fr_error_set(err, FR_ERR_NOMEM, "response: out of memory");
    }
    double x0[FR_LTI_MAX_STATE] = { 0 };
    double u0[FR_MDOF_MAX_IN];
    road_input(&c, -1e-12, u0); /* elevations just before t = 0 */
    if (in->kind == FR_ROAD_RANDOM)
        road_input(&c, 0.0, u0);
    st = static_state(s, u0, x0, err);
    double breaks[FR_MDOF_MAX_IN];
    size_t nb = 0;
    if (in->kind == FR_ROAD_STEP)
        for (int i = 0; i < s->m; i++)
            breaks[nb++] = c.delay_s[i];
    if (st == FR_OK)
        st = fr_lti_simulate(s, x0, cfg->dt_s, steps, road_input, &c, breaks, nb, x, err);
    double minv[FR_MDOF_MAX_DOF * FR_MDOF_MAX_DOF], a_dummy[FR_LTI_MAX_STATE * FR_LTI_MAX_STATE];
    if (st == FR_OK)
        st = fr_lti_state_space(s, a_dummy, NULL, minv, err);
    if (st != FR_OK) {
        free(x);
        free(c.profile);
        return st;
    }
    out->n = n;
    out->dt_s = cfg->dt_s;
    out->wheels = wheels;
    int ok = (out->t_s = malloc(sizeof(double) * n)) && (out->sprung_m = malloc(sizeof(double) * n)) &&
             (out->accel_m_s2 = malloc(sizeof(double) * n));
    if (ok && s->n > 2)
        ok = (out->pitch_rad = malloc(sizeof(double) * n)) != NULL;
    for (int w = 0; ok && w < wheels; w++)
        ok = (out->unsprung_m[w] = malloc(sizeof(double) * n)) &&
             (out->road_m[w] = malloc(sizeof(double) * n)) &&
             (out->travel_m[w] = malloc(sizeof(double) * n)) &&
             (out->tire_load_n[w] = malloc(sizeof(double) * n));
    if (!ok) {
        free(x);
        free(c.profile);
        fr_response_free(out);
        return fr_error_set(err, FR_ERR_NOMEM, "response: out of memory");
    }
    const double h = 1e-6;
    for (size_t k = 0; k < n; k++) {
        const double t = (double)k * cfg->dt_s;
        const double *xk = x + k * N;
        double u[FR_MDOF_MAX_IN], up[FR_MDOF_MAX_IN], um[FR_MDOF_MAX_IN], du[FR_MDOF_MAX_IN];
        /* the input at a sample is its value just after the sample (a step at t_k has been
         * applied), its rate a central difference away from steps */
        road_input(&c, t + 1e-12, u);
        road_input(&c, t + h, up);
        road_input(&c, t - h, um);
        for (int i = 0; i < s->m; i++) {
            du[i] = (up[i] - um[i]) / (2.0 * h);
            if (in->kind == FR_ROAD_STEP)
                du[i] = 0.0;
        }
        double qd[FR_MDOF_MAX_DOF], qdd[FR_MDOF_MAX_DOF];
        fr_lti_rates(s, minv, xk, u, du, qd, qdd);
        out->t_s[k] = t;
        out->sprung_m[k] = xk[0];
        out->accel_m_s2[k] = qdd[0];
        if (out->pitch_rad)
            out->pitch_rad[k] = xk[1];
        for (int w = 0; w < wheels; w++) {
            int wd = s->corner_wheel[w];
            double body = xk[0] + (s->n > 2 ? s->corner_x_m[w] * xk[1] : 0.0);
            out->unsprung_m[w][k] = xk[wd];
            out->road_m[w][k] = u[w];
            out->travel_m[w][k] = body - xk[wd];
            out->tire_load_n[w][k] = s->corner_tire_n_per_m[w] * (u[w] - xk[wd]) +
                                     s->corner_tire_damper_n_s_per_m[w] * (du[w] - qd[wd]);
        }
    }
    free(x);
    free(c.profile);

    fr_response_metrics *m = &out->metrics;
    m->sprung_max_m = m->sprung_min_m = out->sprung_m[0];
    m->accel_max_m_s2 = m->accel_min_m_s2 = out->accel_m_s2[0];
    if (out->pitch_rad)
        m->pitch_max_rad = m->pitch_min_rad = out->pitch_rad[0];
    for (int w = 0; w < wheels; w++) {
        m->unsprung_max_m[w] = m->unsprung_min_m[w] = out->unsprung_m[w][0];
        m->travel_max_m[w] = m->travel_min_m[w] = out->travel_m[w][0];
        m->wheel_defl_max_m[w] = m->wheel_defl_min_m[w] = out->unsprung_m[w][0] - out->road_m[w][0];
        m->tire_load_max_n[w] = m->tire_load_min_n[w] = out->tire_load_n[w][0];
    }
    double r0 = cfg->rms_start_s > 0.0 ? cfg->rms_start_s : 0.0;
    double r1 = cfg->rms_end_s > 0.0 ? fmin(cfg->rms_end_s, cfg->duration_s) : cfg->duration_s;
    double acc = 0.0;
    size_t cnt = 0;
    for (size_t k = 0; k < n; k++) {
        double t = out->t_s[k];
        m->sprung_max_m = fmax(m->sprung_max_m, out->sprung_m[k]);
        m->sprung_min_m = fmin(m->sprung_min_m, out->sprung_m[k]);
        m->accel_max_m_s2 = fmax(m->accel_max_m_s2, out->accel_m_s2[k]);
        m->accel_min_m_s2 = fmin(m->accel_min_m_s2, out->accel_m_s2[k]);
        if (out->pitch_rad) {
            m->pitch_max_rad = fmax(m->pitch_max_rad, out->pitch_rad[k]);
            m->pitch_min_rad = fmin(m->pitch_min_rad, out->pitch_rad[k]);
        }
        for (int w = 0; w < wheels; w++) {
            double wd = out->unsprung_m[w][k] - out->road_m[w][k];
            m->unsprung_max_m[w] = fmax(m->unsprung_max_m[w], out->unsprung_m[w][k]);
            m->unsprung_min_m[w] = fmin(m->unsprung_min_m[w], out->unsprung_m[w][k]);
            m->travel_max_m[w] = fmax(m->travel_max_m[w], out->travel_m[w][k]);
            m->travel_min_m[w] = fmin(m->travel_min_m[w], out->travel_m[w][k]);
            m->wheel_defl_max_m[w] = fmax(m->wheel_defl_max_m[w], wd);
            m->wheel_defl_min_m[w] = fmin(m->wheel_defl_min_m[w], wd);
            m->tire_load_max_n[w] = fmax(m->tire_load_max_n[w], out->tire_load_n[w][k]);
            m->tire_load_min_n[w] = fmin(m->tire_load_min_n[w], out->tire_load_n[w][k]);
        }
        if (t >= r0 - 1e-12 && t < r1 - 1e-12) {
            acc += out->accel_m_s2[k] * out->accel_m_s2[k];
            cnt++;
        }
    }
    m->rms_accel_m_s2 = cnt ? sqrt(acc / (double)cnt) : 0.0;
    m->rms_start_s = r0;
    m->rms_end_s = r1;
    for (int w = 0; w < wheels; w++)
        lift_off(out, w, static_tire_n[w]);
    return FR_OK;
}

fr_status fr_response_quarter(const fr_quarter_car *q, const fr_road_input *in,
                              const fr_response_config *cfg, fr_response *out, fr_error *err)
{
    int need_speed = in && (in->kind == FR_ROAD_BUMP || in->kind == FR_ROAD_RANDOM);
    fr_status st = check_input(in, cfg, need_speed, err);
    if (st != FR_OK)
        return st;
    fr_mdof_system s;
    st = fr_quarter_car_system(q, &s, err);
    if (st != FR_OK)
        return st;
    const double static_n[2] = {(q->sprung_mass_kg + q->unsprung_mass_kg) * FR_G_M_PER_S2, 0.0};
    return run(&s, in, cfg, 0.0, 1, static_n, out, err);
}

fr_status fr_response_half(const fr_full_car *car, const fr_road_input *in,
                           const fr_response_config *cfg, fr_response *out, fr_error *err)
{
    fr_status st = check_input(in, cfg, 1, err);
    if (st != FR_OK)
        return st;
    fr_mdof_system s;
    st = fr_half_car_system(car, &s, err);
    if (st != FR_OK)
        return st;
    /* per axle, as the half car's wheels are: the body's static share and both wheels */
    const double l = car->cg_to_front_m + car->cg_to_rear_m;
    const double static_n[2] = {
        (car->sprung_mass_kg * car->cg_to_rear_m / l + 2.0 * car->unsprung_front_kg) *
            FR_G_M_PER_S2,
        (car->sprung_mass_kg * car->cg_to_front_m / l + 2.0 * car->unsprung_rear_kg) *
            FR_G_M_PER_S2};
    return run(&s, in, cfg, l, 2, static_n, out, err);
}

fr_status fr_response_free_energy(const struct fr_mdof_system *s, const double *q0,
                                  const double *v0, double dt_s, size_t n, double *energy_out,
                                  fr_error *err)
{
    if (n < 1)
        return fr_error_set(err, FR_ERR_INPUT, "free response: need at least one sample");
    const size_t N = 2 * (size_t)s->n;
    double x0[FR_LTI_MAX_STATE];
    for (int i = 0; i < s->n; i++) {
        x0[i] = q0[i];
        double acc = 0.0;
        for (int j = 0; j < s->n; j++)
            acc += s->M[i][j] * v0[j];
        x0[s->n + i] = acc;
    }
    double *x = malloc(sizeof(double) * N * n);
    if (!x)
        return fr_error_set(err, FR_ERR_NOMEM, "free response: out of memory");
    fr_status st = fr_lti_simulate(s, x0, dt_s, n - 1, NULL, NULL, NULL, 0, x, err);
    double minv[FR_MDOF_MAX_DOF * FR_MDOF_MAX_DOF], a[FR_LTI_MAX_STATE * FR_LTI_MAX_STATE];
    if (st == FR_OK)
        st = fr_lti_state_space(s, a, NULL, minv, err);
    if (st == FR_OK) {
        const double u[FR_MDOF_MAX_IN] = { 0 };
        for (size_t k = 0; k < n; k++) {
            double qd[FR_MDOF_MAX_DOF];
            fr_lti_rates(s, minv, x + k * N, u, NULL, qd, NULL);
            energy_out[k] = fr_mdof_energy(s, x + k * N, qd);
        }
    }
    free(x);
    return st;
}
