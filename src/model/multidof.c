/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/multidof.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/quantity.h"
#include "gsl_quiet.h"
#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>

#include "flatride/damping.h"
#include "flatride/pitch.h"
#include "flatride/unit_constants.h"
#include "response_lti.h"

bool fr_dof_is_rotation(fr_dof_kind kind)
{
    return kind == FR_DOF_PITCH || kind == FR_DOF_ROLL;
}

static int pos(double v) { return isfinite(v) && v > 0.0; }
static int nonneg(double v) { return isfinite(v) && v >= 0.0; }

fr_status fr_full_car_check(const fr_full_car *c, fr_error *err)
{
    if (!c)
        return fr_error_set(err, FR_ERR_INPUT, "full car: no parameters");
#define NEED_POS(f, what)                                                                      \
    if (!pos(c->f))                                                                            \
        return fr_error_set(err, FR_ERR_INPUT, "full car: %s must be > 0 (got %g)", what, c->f);
#define NEED_NONNEG(f, what)                                                                   \
    if (!nonneg(c->f))                                                                         \
        return fr_error_set(err, FR_ERR_INPUT, "full car: %s must be >= 0 (got %g)", what, c->f);
    NEED_POS(sprung_mass_kg, "sprung mass")
    NEED_POS(pitch_inertia_kg_m2, "pitch inertia")
    NEED_POS(roll_inertia_kg_m2, "roll inertia")
    if (!isfinite(c->cg_to_front_m) || !isfinite(c->cg_to_rear_m) || c->cg_to_front_m <= 0.0 ||
        c->cg_to_rear_m <= 0.0)
        return fr_error_set(err, FR_ERR_INPUT,
                            "full car: c.g. must lie inside the wheelbase (lf = %g m, lr = %g m)",
                            c->cg_to_front_m, c->cg_to_rear_m);
    NEED_POS(half_track_front_m, "front half track")
    NEED_POS(half_track_rear_m, "rear half track")
    NEED_POS(spring_front_n_per_m, "front spring rate")
    NEED_POS(spring_rear_n_per_m, "rear spring rate")
    NEED_NONNEG(damper_front_n_s_per_m, "front damping")
    NEED_NONNEG(damper_rear_n_s_per_m, "rear damping")
    NEED_POS(tire_rate_front_n_per_m, "front tire rate")
    NEED_POS(tire_rate_rear_n_per_m, "rear tire rate")
    NEED_NONNEG(tire_damping_front_n_s_per_m, "front tire damping")
    NEED_NONNEG(tire_damping_rear_n_s_per_m, "rear tire damping")
    NEED_POS(unsprung_front_kg, "front unsprung mass")
    NEED_POS(unsprung_rear_kg, "rear unsprung mass")
#undef NEED_POS
#undef NEED_NONNEG
    return FR_OK;
}

/* Add one suspension corner at body point (x, y) over nb body DOFs [bounce, pitch, roll] to
 * wheel DOF w driven by road input `in`; w < 0: the road drives the spring end directly. */
static void add_corner(fr_mdof_system *s, int nb, double x, double y, int w, int in, double ks,
                       double cs, double kt, double ct)
{
    double g[FR_MDOF_MAX_DOF] = { 0 };
    const double t[3] = { 1.0, x, y };
    for (int i = 0; i < nb; i++)
        g[i] = t[i];
    if (w >= 0)
        g[w] = -1.0;
    for (int i = 0; i < s->n; i++)
        for (int j = 0; j < s->n; j++) {
            s->K[i][j] += ks * g[i] * g[j];
            s->C[i][j] += cs * g[i] * g[j];
        }
    if (w >= 0) {
        s->K[w][w] += kt;
        s->C[w][w] += ct;
        s->Kr[w][in] = kt;
        s->Cr[w][in] = ct;
    } else {
        for (int i = 0; i < nb; i++) {
            s->Kr[i][in] += ks * g[i];
            s->Cr[i][in] += cs * g[i];
        }
    }
    int k = s->corners++;
    s->corner_x_m[k] = x;
    s->corner_y_m[k] = y;
    s->corner_wheel[k] = w;
    s->corner_spring_n_per_m[k] = ks;
    s->corner_damper_n_s_per_m[k] = cs;
    s->corner_tire_n_per_m[k] = kt;
    s->corner_tire_damper_n_s_per_m[k] = ct;
    s->input_wheel[in] = w;
}

fr_status fr_quarter_car_system(const fr_quarter_car *q, fr_mdof_system *s, fr_error *err)
{
    if (!q || !pos(q->sprung_mass_kg) || !pos(q->unsprung_mass_kg) ||
        !pos(q->spring_rate_n_per_m) || !pos(q->tire_rate_n_per_m) ||
        !nonneg(q->damping_n_s_per_m) || !nonneg(q->tire_damping_n_s_per_m))
        return fr_error_set(err, FR_ERR_INPUT,
                            "quarter car: masses and rates must be > 0, damping >= 0");
    memset(s, 0, sizeof *s);
    s->n = 2;
    s->m = 1;
    s->M[0][0] = q->sprung_mass_kg;
    s->M[1][1] = q->unsprung_mass_kg;
    s->kind[0] = FR_DOF_BOUNCE;
    s->kind[1] = FR_DOF_WHEEL;
    s->dof_name[0] = "sprung";
    s->dof_name[1] = "wheel";
    s->hop_freq[1] = &FR_Q_wheel_hop_hz;
    s->input_name[0] = "road";
    add_corner(s, 1, 0.0, 0.0, 1, 0, q->spring_rate_n_per_m, q->damping_n_s_per_m,
               q->tire_rate_n_per_m, q->tire_damping_n_s_per_m);
    return FR_OK;
}

fr_status fr_half_car_system(const fr_full_car *c, fr_mdof_system *s, fr_error *err)
{
    fr_status st = fr_full_car_check(c, err);
    if (st != FR_OK)
        return st;
    memset(s, 0, sizeof *s);
    s->n = 4;
    s->m = 2;
    s->M[0][0] = c->sprung_mass_kg;
    s->M[1][1] = c->pitch_inertia_kg_m2;
    s->M[2][2] = 2.0 * c->unsprung_front_kg;
    s->M[3][3] = 2.0 * c->unsprung_rear_kg;
    const fr_dof_kind kinds[4] = { FR_DOF_BOUNCE, FR_DOF_PITCH, FR_DOF_WHEEL, FR_DOF_WHEEL };
    const char *names[4] = { "bounce", "pitch", "wheel front", "wheel rear" };
    const fr_quantity *hops[4] = { NULL, NULL, &FR_Q_wheel_hop_front_hz, &FR_Q_wheel_hop_rear_hz };
    for (int i = 0; i < 4; i++) {
        s->kind[i] = kinds[i];
        s->dof_name[i] = names[i];
        s->hop_freq[i] = hops[i];
    }
    s->input_name[0] = "front";
    s->input_name[1] = "rear";
    s->input_behind_front_m[0] = 0.0;
    s->input_behind_front_m[1] = c->cg_to_front_m + c->cg_to_rear_m;
    add_corner(s, 2, c->cg_to_front_m, 0.0, 2, 0, 2.0 * c->spring_front_n_per_m,
               2.0 * c->damper_front_n_s_per_m, 2.0 * c->tire_rate_front_n_per_m,
               2.0 * c->tire_damping_front_n_s_per_m);
    add_corner(s, 2, -c->cg_to_rear_m, 0.0, 3, 1, 2.0 * c->spring_rear_n_per_m,
               2.0 * c->damper_rear_n_s_per_m, 2.0 * c->tire_rate_rear_n_per_m,
               2.0 * c->tire_damping_rear_n_s_per_m);
    return FR_OK;
}

fr_status fr_full_car_system(const fr_full_car *c, fr_mdof_system *s, fr_error *err)
{
    fr_status st = fr_full_car_check(c, err);
    if (st != FR_OK)
        return st;
    memset(s, 0, sizeof *s);
    s->n = 7;
    s->m = 4;
    s->M[0][0] = c->sprung_mass_kg;
    s->M[1][1] = c->pitch_inertia_kg_m2;
    s->M[2][2] = c->roll_inertia_kg_m2;
    s->M[3][3] = s->M[4][4] = c->unsprung_front_kg;
    s->M[5][5] = s->M[6][6] = c->unsprung_rear_kg;
    const char *names[7] = { "bounce", "pitch", "roll", "wheel FL", "wheel FR", "wheel RL",
                             "wheel RR" };
    const fr_quantity *hops[7] = { NULL, NULL, NULL, &FR_Q_wheel_hop_fl_hz, &FR_Q_wheel_hop_fr_hz,
                                   &FR_Q_wheel_hop_rl_hz, &FR_Q_wheel_hop_rr_hz };
    const char *inames[4] = { "FL", "FR", "RL", "RR" };
    for (int i = 0; i < 7; i++) {
        s->kind[i] = i < 3 ? (fr_dof_kind)i : FR_DOF_WHEEL;
        s->dof_name[i] = names[i];
        s->hop_freq[i] = hops[i];
    }
    double l = c->cg_to_front_m + c->cg_to_rear_m;
    for (int k = 0; k < 4; k++) {
        int front = k < 2;
        double x = front ? c->cg_to_front_m : -c->cg_to_rear_m;
        double ht = front ? c->half_track_front_m : c->half_track_rear_m;
        double y = (k % 2 == 0) ? ht : -ht;
        s->input_name[k] = inames[k];
        s->input_behind_front_m[k] = front ? 0.0 : l;
        add_corner(s, 3, x, y, 3 + k, k, front ? c->spring_front_n_per_m : c->spring_rear_n_per_m,
                   front ? c->damper_front_n_s_per_m : c->damper_rear_n_s_per_m,
                   front ? c->tire_rate_front_n_per_m : c->tire_rate_rear_n_per_m,
                   front ? c->tire_damping_front_n_s_per_m : c->tire_damping_rear_n_s_per_m);
    }
    return FR_OK;
}

fr_status fr_pitch_plane_system(const fr_pitch_plane *p, fr_mdof_system *s, fr_error *err)
{
    fr_status st = fr_pitch_plane_check(p, err);
    if (st != FR_OK)
        return st;
    memset(s, 0, sizeof *s);
    s->n = 2;
    s->m = 2;
    s->M[0][0] = p->sprung_mass_kg;
    s->M[1][1] = p->pitch_inertia_kg_m2;
    s->kind[0] = FR_DOF_BOUNCE;
    s->kind[1] = FR_DOF_PITCH;
    s->dof_name[0] = "bounce";
    s->dof_name[1] = "pitch";
    s->input_name[0] = "front";
    s->input_name[1] = "rear";
    double l = p->cg_to_front_m + p->cg_to_rear_m;
    double ms = p->sprung_mass_kg, lf = p->cg_to_front_m, lr = p->cg_to_rear_m;
    double cf = fr_damping_coefficient(p->front_damping_ratio, p->front_rate_n_per_m,
                                    fr_axle_share_kg(ms, lf, lr, FR_AXLE_FRONT));
    double cr = fr_damping_coefficient(p->rear_damping_ratio, p->rear_rate_n_per_m,
                                    fr_axle_share_kg(ms, lf, lr, FR_AXLE_REAR));
    s->input_behind_front_m[0] = 0.0;
    s->input_behind_front_m[1] = l;
    add_corner(s, 2, p->cg_to_front_m, 0.0, -1, 0, p->front_rate_n_per_m, cf, 0.0, 0.0);
    add_corner(s, 2, -p->cg_to_rear_m, 0.0, -1, 1, p->rear_rate_n_per_m, cr, 0.0, 0.0);
    return FR_OK;
}

/* Label a mode from its kinetic-energy fractions and (real) shape; its kind: the body
 * coordinate the label names, or FR_DOF_WHEEL for a wheel mode; *freq: the quantity its
 * frequency is, chosen with the label so that no caller reads it back from the words. */
static fr_dof_kind classify(const fr_mdof_system *s, const double *energy, const double *shape,
                            char *label, size_t cap, const fr_quantity **freq)
{
    double body = 0.0, wheels = 0.0;
    int best_body = -1, best_wheel = -1;
    for (int i = 0; i < s->n; i++) {
        if (s->kind[i] == FR_DOF_WHEEL) {
            wheels += energy[i];
            if (best_wheel < 0 || energy[i] > energy[best_wheel])
                best_wheel = i;
        } else {
            body += energy[i];
            if (best_body < 0 || energy[i] > energy[best_body])
                best_body = i;
        }
    }
    if (best_wheel < 0 || body >= wheels) {
        static const char *const body_names[3] = { "bounce", "pitch", "roll" };
        static const fr_quantity *const body_freq[3] = { &FR_Q_bounce_hz, &FR_Q_pitch_hz,
                                                         &FR_Q_roll_hz };
        snprintf(label, cap, "%s", body_names[s->kind[best_body]]);
        *freq = body_freq[s->kind[best_body]];
        return s->kind[best_body];
    }
    /* wheel modes: one corner, or a front/rear pair in or out of phase */
    if (energy[best_wheel] >= 0.75 * wheels) {
        const char *nm = s->dof_name[best_wheel];
        snprintf(label, cap, "wheel hop%s", strncmp(nm, "wheel", 5) == 0 ? nm + 5 : "");
        *freq = s->hop_freq[best_wheel];
        return FR_DOF_WHEEL;
    }
    if (s->n == 7) {
        double front = energy[3] + energy[4], rear = energy[5] + energy[6];
        int a = front >= rear ? 3 : 5;
        const char *axle = front >= rear ? "front" : "rear";
        if ((front >= rear ? front : rear) >= 0.75 * wheels && shape) {
            const bool in_phase = shape[a] * shape[a + 1] >= 0.0;
            snprintf(label, cap, "%s wheel hop (%s)", axle, in_phase ? "in phase" : "antiphase");
            *freq = front >= rear
                        ? (in_phase ? &FR_Q_front_wheel_hop_in_phase_hz
                                    : &FR_Q_front_wheel_hop_antiphase_hz)
                        : (in_phase ? &FR_Q_rear_wheel_hop_in_phase_hz
                                    : &FR_Q_rear_wheel_hop_antiphase_hz);
            return FR_DOF_WHEEL;
        }
    }
    if (s->n == 4 && shape) { /* half car: both wheels take part */
        const bool in_phase = shape[2] * shape[3] >= 0.0;
        snprintf(label, cap, "wheel hop front + rear (%s)", in_phase ? "in phase" : "antiphase");
        *freq = in_phase ? &FR_Q_wheel_hop_front_rear_in_phase_hz
                         : &FR_Q_wheel_hop_front_rear_antiphase_hz;
        return FR_DOF_WHEEL;
    }
    snprintf(label, cap, "wheel hop (mixed)");
    *freq = &FR_Q_wheel_hop_mixed_hz;
    return FR_DOF_WHEEL;
}

double fr_mdof_energy(const fr_mdof_system *s, const double *q, const double *qdot)
{
    double e = 0.0;
    for (int i = 0; i < s->n; i++)
        for (int j = 0; j < s->n; j++)
            e += 0.5 * (qdot[i] * s->M[i][j] * qdot[j] + q[i] * s->K[i][j] * q[j]);
    return e;
}

static int cmp_damped(const fr_damped_mode *a, const fr_damped_mode *b)
{
    double ma = hypot(a->re_per_s, a->im_rad_s), mb = hypot(b->re_per_s, b->im_rad_s);
    return (ma > mb) - (ma < mb);
}

fr_status fr_mdof_modes(const fr_mdof_system *s, fr_mode *modes, fr_damped_mode *damped,
                        int *n_damped, fr_error *err)
{
    const size_t n = (size_t)s->n, N = 2 * n;
    fr_status st = FR_OK;
    gsl_matrix *K = gsl_matrix_alloc(n, n), *M = gsl_matrix_alloc(n, n);
    gsl_matrix *V = gsl_matrix_alloc(n, n);
    gsl_vector *ev = gsl_vector_alloc(n);
    gsl_eigen_gensymmv_workspace *w = gsl_eigen_gensymmv_alloc(n);
    gsl_matrix *A = gsl_matrix_alloc(N, N);
    gsl_vector_complex *lam = gsl_vector_complex_alloc(N);
    gsl_matrix_complex *Z = gsl_matrix_complex_alloc(N, N);
    gsl_eigen_nonsymmv_workspace *wn = gsl_eigen_nonsymmv_alloc(N);
    fr_gsl_quiet();
    if (!K || !M || !V || !ev || !w || !A || !lam || !Z || !wn) {
        st = fr_error_set(err, FR_ERR_NOMEM, "modes: out of memory");
        goto done;
    }
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            gsl_matrix_set(K, i, j, s->K[i][j]);
            gsl_matrix_set(M, i, j, s->M[i][j]);
        }
    int rc = gsl_eigen_gensymmv(K, M, ev, V, w);
    if (rc == GSL_SUCCESS)
        rc = gsl_eigen_gensymmv_sort(ev, V, GSL_EIGEN_SORT_VAL_ASC);
    if (rc != GSL_SUCCESS) {
        st = fr_error_set(err, FR_ERR_NUMERIC, "modes: the undamped eigenproblem has no solution: %s; check "
                          "sprung_mass, pitch_inertia, roll_inertia, unsprung_mass and the "
                          "spring and tire rates", fr_gsl_explain(rc));
        goto done;
    }
    for (size_t k = 0; k < n; k++) {
        fr_mode *md = &modes[k];
        memset(md, 0, sizeof *md);
        double w2 = gsl_vector_get(ev, k);
        md->freq_hz = w2 > 0.0 ? sqrt(w2) / FR_TWO_PI : 0.0;
        double big = 0.0, tot = 0.0;
        for (size_t i = 0; i < n; i++) {
            double v = gsl_matrix_get(V, i, k);
            if (fabs(v) > fabs(big))
                big = v;
            md->energy[i] = v * v * s->M[i][i];
            tot += md->energy[i];
        }
        for (size_t i = 0; i < n; i++) {
            md->shape[i] = big != 0.0 ? gsl_matrix_get(V, i, k) / big : 0.0;
            md->energy[i] = tot > 0.0 ? md->energy[i] / tot : 0.0;
        }
        md->kind = classify(s, md->energy, md->shape, md->label, sizeof md->label, &md->freq);
    }

    if (damped) {
        double a[FR_LTI_MAX_STATE * FR_LTI_MAX_STATE];
        st = fr_lti_state_space(s, a, NULL, NULL, err);
        if (st != FR_OK)
            goto done;
        for (size_t i = 0; i < N; i++)
            for (size_t j = 0; j < N; j++)
                gsl_matrix_set(A, i, j, a[i * N + j]);
        rc = gsl_eigen_nonsymmv(A, lam, Z, wn);
        if (rc != GSL_SUCCESS) {
            st = fr_error_set(err, FR_ERR_NUMERIC, "damped modes: the eigenproblem has no solution: %s; check the "
                              "dampers (damping_ratio, damper, tire_damping)",
                              fr_gsl_explain(rc));
            goto done;
        }
        int cnt = 0;
        for (size_t k = 0; k < N; k++) {
            gsl_complex l = gsl_vector_complex_get(lam, k);
            double re = GSL_REAL(l), im = GSL_IMAG(l);
            double mag = hypot(re, im);
            if (im < -1e-9 * (mag + 1.0))
                continue;
            fr_damped_mode *d = &damped[cnt++];
            memset(d, 0, sizeof *d);
            d->re_per_s = re;
            d->im_rad_s = im > 0.0 ? im : 0.0;
            d->freq_im_hz = d->im_rad_s / FR_TWO_PI;
            d->freq_abs_hz = mag / FR_TWO_PI;
            d->damping_ratio = mag > 0.0 ? -re / mag : 0.0;
            double tot = 0.0, shape[FR_MDOF_MAX_DOF];
            /* the displacement part, rotated so that its largest component is real */
            size_t bi = 0;
            for (size_t i = 0; i < n; i++)
                if (gsl_complex_abs(gsl_matrix_complex_get(Z, i, k)) >
                    gsl_complex_abs(gsl_matrix_complex_get(Z, bi, k)))
                    bi = i;
            gsl_complex ref = gsl_matrix_complex_get(Z, bi, k);
            for (size_t i = 0; i < n; i++) {
                gsl_complex v = gsl_matrix_complex_get(Z, i, k);
                double av = gsl_complex_abs(v);
                d->energy[i] = av * av * s->M[i][i];
                tot += d->energy[i];
                gsl_complex r = gsl_complex_abs(ref) > 0.0 ? gsl_complex_div(v, ref) : v;
                shape[i] = GSL_REAL(r);
            }
            for (size_t i = 0; i < n; i++)
                d->energy[i] = tot > 0.0 ? d->energy[i] / tot : 0.0;
            d->kind = classify(s, d->energy, shape, d->label, sizeof d->label, &d->freq);
        }
        /* insertion sort by |lambda| (at most 2n entries) */
        for (int i = 1; i < cnt; i++) {
            fr_damped_mode t = damped[i];
            int j = i - 1;
            while (j >= 0 && cmp_damped(&damped[j], &t) > 0) {
                damped[j + 1] = damped[j];
                j--;
            }
            damped[j + 1] = t;
        }
        if (n_damped)
            *n_damped = cnt;
    }
done:
    gsl_matrix_free(K);
    gsl_matrix_free(M);
    gsl_matrix_free(V);
    gsl_vector_free(ev);
    gsl_eigen_gensymmv_free(w);
    gsl_matrix_free(A);
    gsl_vector_complex_free(lam);
    gsl_matrix_complex_free(Z);
    gsl_eigen_nonsymmv_free(wn);
    return st;
}
