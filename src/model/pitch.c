/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/pitch.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/damping.h"
#include "flatride/unit_constants.h"
#include "gsl_quiet.h"
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>

static int finite_pos(double v) { return isfinite(v) && v > 0.0; }

fr_status fr_pitch_plane_check(const fr_pitch_plane *p, fr_error *err)
{
    if (!p)
        return fr_error_set(err, FR_ERR_INPUT, "pitch plane: no parameters");
    if (!finite_pos(p->sprung_mass_kg))
        return fr_error_set(err, FR_ERR_INPUT, "pitch plane: sprung mass must be > 0 (got %g kg)",
                            p->sprung_mass_kg);
    if (!finite_pos(p->pitch_inertia_kg_m2))
        return fr_error_set(err, FR_ERR_INPUT,
                            "pitch plane: needs pitch inertia > 0 (got %g kg m^2)",
                            p->pitch_inertia_kg_m2);
    if (!isfinite(p->cg_to_front_m) || !isfinite(p->cg_to_rear_m) || p->cg_to_front_m <= 0.0 ||
        p->cg_to_rear_m <= 0.0)
        return fr_error_set(err, FR_ERR_INPUT,
                            "pitch plane: c.g. must lie inside the wheelbase (lf = %g m, "
                            "lr = %g m; both must be > 0)",
                            p->cg_to_front_m, p->cg_to_rear_m);
    if (!finite_pos(p->front_rate_n_per_m) || !finite_pos(p->rear_rate_n_per_m))
        return fr_error_set(err, FR_ERR_INPUT,
                            "pitch plane: axle ride rates must be > 0 (kf = %g, kr = %g N/m)",
                            p->front_rate_n_per_m, p->rear_rate_n_per_m);
    if (!isfinite(p->front_damping_ratio) || !isfinite(p->rear_damping_ratio) ||
        p->front_damping_ratio < 0.0 || p->rear_damping_ratio < 0.0 ||
        p->front_damping_ratio >= 2.0 || p->rear_damping_ratio >= 2.0)
        return fr_error_set(err, FR_ERR_INPUT,
                            "pitch plane: damping ratios must lie in [0, 2) (front %g, rear %g)",
                            p->front_damping_ratio, p->rear_damping_ratio);
    return FR_OK;
}

/* Node X = -Z/Theta of the mode with circular frequency squared w2, from whichever of the two
 * amplitude equations is better conditioned: (a - w2) Z = b Theta or
 * -(b/K^2) Z + (c - w2) Theta = 0. Also returns the shape (Z, Theta) scaled to Theta = 1 unless
 * Theta vanishes (pure bounce). */
static double node_for(double a, double b, double c, double k2, double w2, double *z_out,
                       double *th_out)
{
    double d1 = w2 - a;          /* X = b / (w2 - a) */
    double d2 = b;               /* X = K^2 (w2 - c) / b */
    double num2 = k2 * (w2 - c);
    if (fabs(d1) * sqrt(k2) >= fabs(d2) && d1 != 0.0) {
        double x = b / d1;
        *z_out = -x;
        *th_out = 1.0;
        return x;
    }
    if (d2 != 0.0) {
        double x = num2 / d2;
        *z_out = -x;
        *th_out = 1.0;
        return x;
    }
    /* b = 0 and w2 = a: uncoupled bounce, node at infinity. */
    *z_out = 1.0;
    *th_out = 0.0;
    return INFINITY;
}

double fr_pitch_freq_about_point_hz(const fr_pitch_plane *p, double p_m)
{
    double kf = p->front_rate_n_per_m, kr = p->rear_rate_n_per_m;
    double lf = p->cg_to_front_m, lr = p->cg_to_rear_m;
    double k2 = p->pitch_inertia_kg_m2 / p->sprung_mass_kg;
    if (isinf(p_m)) /* pure bounce: the limit of the expression */
        return sqrt((kf + kr) / p->sprung_mass_kg) / FR_TWO_PI;
    double num = kf * (lf - p_m) * (lf - p_m) + kr * (lr + p_m) * (lr + p_m);
    return sqrt(num / (p->sprung_mass_kg * (k2 + p_m * p_m))) / FR_TWO_PI;
}

fr_status fr_pitch_analyse(const fr_pitch_plane *p, fr_pitch_result *out, fr_error *err)
{
    fr_status st = fr_pitch_plane_check(p, err);
    if (st != FR_OK)
        return st;
    memset(out, 0, sizeof *out);
    const double ms = p->sprung_mass_kg, j = p->pitch_inertia_kg_m2;
    const double lf = p->cg_to_front_m, lr = p->cg_to_rear_m, l = lf + lr;
    const double kf = p->front_rate_n_per_m, kr = p->rear_rate_n_per_m;
    const double k2 = j / ms;
    const double a = (kf + kr) / ms;
    /* uncoupled within the unit-conversion noise: then b and e are exactly 0 */
    const double moment_diff = kr * lr - kf * lf, moment_sum = kf * lf + kr * lr;
    const bool uncoupled = fabs(moment_diff) <= FR_PITCH_UNCOUPLED_REL * moment_sum;
    const double b = uncoupled ? 0.0 : moment_diff / ms;
    const double c = (kf * lf * lf + kr * lr * lr) / j;

    out->wheelbase_m = l;
    out->a_per_s2 = a;
    out->coupling_b_m_per_s2 = b;
    out->c_per_s2 = c;
    out->radius_gyration_sq_m2 = k2;
    out->dynamic_index = k2 / (lf * lr);
    out->bounce_uncoupled_hz = sqrt(a) / FR_TWO_PI;
    out->pitch_uncoupled_hz = sqrt(c) / FR_TWO_PI;
    out->uncoupled = uncoupled;

    /* w^4 - (a + c) w^2 + ac - b^2/K^2 = 0, written to avoid cancellation. */
    double w1sq, w2sq;
    if (uncoupled) { /* the roots are a and c themselves */
        w1sq = fmax(a, c);
        w2sq = fmin(a, c);
        out->modes_degenerate = (w1sq - w2sq) <= FR_PITCH_UNCOUPLED_REL * (w1sq + w2sq);
    } else {
        double half_sum = 0.5 * (a + c);
        double disc = 0.25 * (a - c) * (a - c) + b * b / k2;
        if (!(disc >= 0.0))
            return fr_error_set(err, FR_ERR_NUMERIC, "pitch plane: no real principal frequencies");
        w1sq = half_sum + sqrt(disc);
        w2sq = (a * c - b * b / k2) / w1sq; /* product of roots */
    }
    if (!(w2sq > 0.0))
        return fr_error_set(err, FR_ERR_NUMERIC,
                            "pitch plane: a principal frequency is not positive (unstable body)");
    /* Course approximation (slide 99): w^2 = c + b^2/(K^2 (c - a)) and a - the same; it assumes
     * the coupling is small against |c - a|, so it is undefined at c = a and may give w^2 < 0
     * near it. For an uncoupled car it is exact. */
    double w1sq_approx, w2sq_approx;
    if (uncoupled) {
        w1sq_approx = w1sq;
        w2sq_approx = w2sq;
    } else if (c != a) {
        double corr = b * b / (k2 * (c - a));
        w1sq_approx = c + corr;
        w2sq_approx = a - corr;
        if (c < a) { /* the approximation pairs the c-root with the higher mode only if c > a */
            double t = w1sq_approx;
            w1sq_approx = w2sq_approx;
            w2sq_approx = t;
        }
        if (!(w1sq_approx > 0.0 && w2sq_approx > 0.0)) {
            out->approx_undefined = "the approximation gives a negative w\xc2\xb2 (c is too close "
                                    "to a for it)";
            w1sq_approx = w2sq_approx = NAN;
        }
    } else {
        out->approx_undefined = "the approximation divides by c - a = 0";
        w1sq_approx = w2sq_approx = NAN;
    }
    const double wsq[2] = { w1sq, w2sq };
    const double wsq_approx[2] = { w1sq_approx, w2sq_approx };
    for (int m = 0; m < 2; m++) {
        fr_pitch_mode *md = &out->modes[m];
        md->omega_rad_s = sqrt(wsq[m]);
        md->freq_hz = md->omega_rad_s / FR_TWO_PI;
        md->freq_approx_hz = isfinite(wsq_approx[m]) ? sqrt(wsq_approx[m]) / FR_TWO_PI : NAN;
        if (uncoupled) {
            /* pitch about the c.g. is the c-root, pure bounce the a-root; when they coincide
             * (degenerate) mode 1 is called the pitch mode */
            bool pitch = out->modes_degenerate ? m == 0 : wsq[m] == c;
            md->shape_z_m = pitch ? 0.0 : 1.0;
            md->shape_theta_rad = pitch ? 1.0 : 0.0;
            md->node_m = pitch ? 0.0 : INFINITY;
            md->node_approx_m = md->node_m;
        } else {
            md->node_m = node_for(a, b, c, k2, wsq[m], &md->shape_z_m, &md->shape_theta_rad);
            md->node_approx_m = (isfinite(wsq_approx[m]) && wsq_approx[m] != a)
                                    ? b / (wsq_approx[m] - a)
                                    : NAN;
        }
        md->node_inside_wheelbase = md->node_m <= lf && md->node_m >= -lr;
    }
    /* DI = 1: the nodes are the axles (slide 103); snap them there so that rounding does not
     * decide which lies "inside" the wheelbase. The mode at kr l/(Ms lf) is the rear end on its
     * spring, with its node on the front axle. */
    if (!uncoupled && fabs(out->dynamic_index - 1.0) <= FR_PITCH_UNCOUPLED_REL) {
        const double wr2 = kr / fr_axle_share_kg(ms, lf, lr, FR_AXLE_REAR),
                     wf2 = kf / fr_axle_share_kg(ms, lf, lr, FR_AXLE_FRONT);
        out->nodes_at_axles = true;
        for (int m = 0; m < 2; m++) {
            fr_pitch_mode *md = &out->modes[m];
            md->node_m = fabs(wsq[m] - wr2) <= fabs(wsq[m] - wf2) ? lf : -lr;
            md->shape_z_m = -md->node_m;
            md->shape_theta_rad = 1.0;
            md->node_inside_wheelbase = true;
        }
    }
    bool in0 = out->modes[0].node_inside_wheelbase, in1 = out->modes[1].node_inside_wheelbase;
    int pm;
    if (in0 != in1) {
        pm = in0 ? 0 : 1;
    } else {
        out->naming_ambiguous = true;
        pm = fabs(out->modes[0].node_m) <= fabs(out->modes[1].node_m) ? 0 : 1;
    }
    /* Near DI = 1 one node crosses an axle: named by inside/outside, pitch and bounce would
     * swap between DI = 1 - 1e-9 and 1 + 1e-9. Both nodes on the axles: name the ends, and keep
     * the pitch index on the nearer node, which does not swap there. */
    const double tol_m = FR_PITCH_END_MODE_NODE_FRAC * l;
    const double x0 = out->modes[0].node_m, x1 = out->modes[1].node_m;
    out->end_modes = !uncoupled && ((fabs(x0 - lf) <= tol_m && fabs(x1 + lr) <= tol_m) ||
                                    (fabs(x1 - lf) <= tol_m && fabs(x0 + lr) <= tol_m));
    if (out->end_modes)
        pm = fabs(x0) <= fabs(x1) ? 0 : 1;
    out->pitch_mode = pm;
    out->bounce_mode = 1 - pm;
    out->modes[pm].kind = FR_MODE_PITCH;
    out->modes[1 - pm].kind = FR_MODE_BOUNCE;
    if (out->end_modes)
        for (int m = 0; m < 2; m++)
            out->modes[m].kind = out->modes[m].node_m < 0.0 ? FR_MODE_FRONT_END : FR_MODE_REAR_END;
    out->pitch_freq_hz = out->modes[pm].freq_hz;
    out->bounce_freq_hz = out->modes[1 - pm].freq_hz;
    out->beat_hz = fabs(out->modes[0].freq_hz - out->modes[1].freq_hz);

    /* Spring centre: kr beta = kf alpha... slide 93 writes kr beta = kf alpha with alpha from
     * the front axle; solving with alpha + beta = l gives slide 94's results. */
    double alpha = kr * l / (kf + kr), beta = kf * l / (kf + kr);
    out->spring_centre_alpha_m = alpha;
    out->spring_centre_beta_m = beta;
    /* e = alpha - lf = (kr lr - kf lf)/(kf + kr), from the difference so that an uncoupled car
     * has e = 0 exactly instead of the rounding left by alpha - lf */
    double e = uncoupled ? 0.0 : moment_diff / (kf + kr);
    out->spring_centre_behind_cg_m = e;
    double c2 = alpha * beta;
    out->percussion_c2_m2 = c2;
    /* r solves e r^2 - (K^2 - e^2 - c2) r - K^2 e = 0 (slide 96 step 4); the positive root
     * locates H ahead of the c.g., s = K^2/r locates J behind it. */
    if (e != 0.0) {
        double q = k2 - e * e - c2;
        double sq = sqrt(q * q + 4.0 * k2 * e * e);
        double r_plus = (q + sq) / (2.0 * e), r_minus = (q - sq) / (2.0 * e);
        double r = r_plus > 0.0 ? r_plus : r_minus;
        /* (q + sq) has no cancellation; recover the other root from the product if needed. */
        if (!(r > 0.0))
            r = -k2 / (r_plus != 0.0 ? r_plus : r_minus);
        out->percussion_h_m = r;
        out->percussion_j_m = k2 / r;
    } else {
        out->percussion_h_m = 0.0;
        out->percussion_j_m = INFINITY;
    }
    out->freq_about_h_hz = fr_pitch_freq_about_point_hz(p, out->percussion_h_m);
    out->freq_about_j_hz = fr_pitch_freq_about_point_hz(p, -out->percussion_j_m);
    out->course_freq_about_h_hz = sqrt(2.0) * out->freq_about_h_hz;
    out->course_freq_about_j_hz = sqrt(2.0) * out->freq_about_j_hz;

    out->front_end_hz = sqrt(kf / fr_axle_share_kg(ms, lf, lr, FR_AXLE_FRONT)) / FR_TWO_PI;
    out->rear_end_hz = sqrt(kr / fr_axle_share_kg(ms, lf, lr, FR_AXLE_REAR)) / FR_TWO_PI;
    return FR_OK;
}

fr_status fr_pitch_modes_eigen(const fr_pitch_plane *p, double freq_hz[2], double node_m[2],
                               fr_error *err)
{
    fr_status st = fr_pitch_plane_check(p, err);
    if (st != FR_OK)
        return st;
    const double lf = p->cg_to_front_m, lr = p->cg_to_rear_m;
    const double kf = p->front_rate_n_per_m, kr = p->rear_rate_n_per_m;
    double kd[4] = { kf + kr, kf * lf - kr * lr, kf * lf - kr * lr, kf * lf * lf + kr * lr * lr };
    double md[4] = { p->sprung_mass_kg, 0.0, 0.0, p->pitch_inertia_kg_m2 };
    gsl_matrix_view kv = gsl_matrix_view_array(kd, 2, 2);
    gsl_matrix_view mv = gsl_matrix_view_array(md, 2, 2);
    gsl_vector *eval = gsl_vector_alloc(2);
    gsl_matrix *evec = gsl_matrix_alloc(2, 2);
    gsl_eigen_gensymmv_workspace *w = gsl_eigen_gensymmv_alloc(2);
    if (!eval || !evec || !w) {
        gsl_vector_free(eval);
        gsl_matrix_free(evec);
        gsl_eigen_gensymmv_free(w);
        return fr_error_set(err, FR_ERR_NOMEM, "pitch plane: out of memory");
    }
    fr_gsl_quiet();
    int rc = gsl_eigen_gensymmv(&kv.matrix, &mv.matrix, eval, evec, w);
    if (rc == GSL_SUCCESS)
        rc = gsl_eigen_gensymmv_sort(eval, evec, GSL_EIGEN_SORT_VAL_DESC);
    if (rc == GSL_SUCCESS) {
        for (int m = 0; m < 2; m++) {
            double w2 = gsl_vector_get(eval, (size_t)m);
            double z = gsl_matrix_get(evec, 0, (size_t)m), th = gsl_matrix_get(evec, 1, (size_t)m);
            freq_hz[m] = w2 > 0.0 ? sqrt(w2) / FR_TWO_PI : NAN;
            node_m[m] = th != 0.0 ? -z / th : INFINITY;
        }
    }
    gsl_vector_free(eval);
    gsl_matrix_free(evec);
    gsl_eigen_gensymmv_free(w);
    if (rc != GSL_SUCCESS)
        return fr_error_set(err, FR_ERR_NUMERIC, "pitch plane: the eigenproblem has no solution: %s; check "
                            "sprung_mass, pitch_inertia and ride_rate",
                            fr_gsl_explain(rc));
    return FR_OK;
}

const char *fr_pitch_mode_kind_name(fr_pitch_mode_kind kind)
{
    static const char *const names[4] = { "pitch", "bounce", "front end", "rear end" };
    return (unsigned)kind < 4 ? names[kind] : "?";
}

double fr_pitch_bounce_to_pitch_ratio(const fr_pitch_result *r)
{
    if (r->end_modes)
        return fmax(r->modes[0].freq_hz, r->modes[1].freq_hz) /
               fmin(r->modes[0].freq_hz, r->modes[1].freq_hz);
    return r->bounce_freq_hz / r->pitch_freq_hz;
}

static void set_crit(fr_olley_criterion *c, const char *name, const char *statement)
{
    c->name = name;
    c->statement = statement;
    c->verdict = FR_VERDICT_NOT_EVALUATED;
    c->value = NAN;
    c->limit = NAN;
    c->detail[0] = '\0';
}

void fr_pitch_olley_criteria(const fr_pitch_plane *p, const fr_pitch_result *r,
                             double roll_freq_hz, fr_olley_verdict *out)
{
    memset(out, 0, sizeof *out);
    fr_olley_criterion *c = out->criteria;

    /* (1) front rate at least 30% lower than rear, or spring centre >= 6.5% l behind c.g. */
    set_crit(&c[0], "rate-or-spring-centre",
             "front ride rate at least 30% lower than rear, or spring centre at least 6.5% of "
             "the wheelbase behind the c.g.");
    double rate_ratio = p->front_rate_n_per_m / p->rear_rate_n_per_m;
    double sc_frac = r->spring_centre_behind_cg_m / r->wheelbase_m;
    bool rate_ok = rate_ratio <= 0.70 + 1e-12;
    bool sc_ok = sc_frac >= 0.065 - 1e-12;
    c[0].verdict = (rate_ok || sc_ok) ? FR_VERDICT_PASS : FR_VERDICT_FAIL;
    c[0].value = rate_ratio;
    c[0].limit = 0.70;
    snprintf(c[0].detail, sizeof c[0].detail,
             "kf/kr = %.3f (front %.1f%% %s, needs >= 30%% lower); spring centre %.2f%% of "
             "wheelbase %s the c.g. (needs >= 6.5%% behind)",
             rate_ratio, 100.0 * fabs(1.0 - rate_ratio), rate_ratio <= 1.0 ? "lower" : "higher",
             100.0 * fabs(sc_frac), sc_frac >= 0.0 ? "behind" : "ahead of");

    /* (2) bounce frequency < 1.2 x pitch frequency. With end modes (DI near 1) neither mode is
     * bounce or pitch and either reading is as good: the higher over the lower is the one that
     * can fail, and it does not jump as DI passes through 1. */
    set_crit(&c[1], "bounce-vs-pitch", "bounce frequency less than 1.2 x pitch frequency");
    double fb_fp = fr_pitch_bounce_to_pitch_ratio(r);
    c[1].value = fb_fp;
    c[1].limit = 1.2;
    c[1].verdict = fb_fp < 1.2 ? FR_VERDICT_PASS : FR_VERDICT_FAIL;
    if (r->end_modes)
        snprintf(c[1].detail, sizeof c[1].detail,
                 "dynamic index %.4f: the modes are the front end %.3f Hz and the rear end "
                 "%.3f Hz, neither is bounce or pitch; higher / lower = %.3f (needs < 1.2)",
                 r->dynamic_index, r->front_end_hz, r->rear_end_hz, fb_fp);
    else
        snprintf(c[1].detail, sizeof c[1].detail,
                 "bounce %.3f Hz / pitch %.3f Hz = %.3f (needs < 1.2)", r->bounce_freq_hz,
                 r->pitch_freq_hz, fb_fp);

    /* (3) both below 1.3 Hz */
    set_crit(&c[2], "both-below-1.3hz", "neither pitch nor bounce frequency above 1.3 Hz");
    double f_hi = fmax(r->bounce_freq_hz, r->pitch_freq_hz);
    c[2].value = f_hi;
    c[2].limit = 1.3;
    c[2].verdict = f_hi < 1.3 ? FR_VERDICT_PASS : FR_VERDICT_FAIL;
    snprintf(c[2].detail, sizeof c[2].detail, "pitch %.3f Hz, bounce %.3f Hz (both need < 1.3 Hz)",
             r->pitch_freq_hz, r->bounce_freq_hz);

    /* (4) roll ~ pitch ~ bounce */
    set_crit(&c[3], "roll-near-pitch-bounce",
             "roll frequency approximately equal to pitch and bounce (within 20% of their mean)");
    if (isfinite(roll_freq_hz) && roll_freq_hz > 0.0) {
        double mean = 0.5 * (r->bounce_freq_hz + r->pitch_freq_hz);
        double dev = roll_freq_hz / mean - 1.0;
        c[3].value = roll_freq_hz;
        c[3].limit = mean;
        c[3].verdict = fabs(dev) <= 0.20 ? FR_VERDICT_PASS : FR_VERDICT_FAIL;
        snprintf(c[3].detail, sizeof c[3].detail,
                 "roll %.3f Hz vs pitch/bounce mean %.3f Hz: %+.1f%% (needs within 20%%)",
                 roll_freq_hz, mean, 100.0 * dev);
    } else {
        snprintf(c[3].detail, sizeof c[3].detail, "no roll data");
    }
    for (int i = 0; i < FR_OLLEY_CRITERIA; i++) {
        if (c[i].verdict != FR_VERDICT_NOT_EVALUATED)
            out->evaluated++;
        if (c[i].verdict == FR_VERDICT_PASS)
            out->passed++;
    }
}
