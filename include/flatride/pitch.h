/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/pitch.h - bounce and pitch of the body on its two axles (slides 76-110, seed 001).
 *
 * Inputs are fr_pitch_plane (SI). Sign conventions: distances along the car are measured from
 * the c.g., positive AHEAD of it; pitch angle theta is positive nose-up, so the body point at x
 * moves z + x theta. A node (motion centre) at X is the point that stays still in a mode.
 *
 * Usage:
 *     fr_pitch_result r;
 *     if (fr_pitch_analyse(&plane, &r, &err) != FR_OK) ...
 *     r.modes[FR_PITCH_MODE_1].freq_hz, r.pitch_mode, r.percussion_h_m, ...
 *     fr_olley_verdict v; fr_pitch_olley_criteria(&plane, &r, NAN, &v);
 */
#ifndef FLATRIDE_PITCH_H
#define FLATRIDE_PITCH_H

#include <stdbool.h>

#include "flatride/model_params.h"
#include "flatride/status.h"

enum { FR_PITCH_MODE_1 = 0, FR_PITCH_MODE_2 = 1 }; /* mode 1 = higher frequency */

/* Relative tolerance below which |kr lr - kf lf| / (kf lf + kr lr) (and |a - c| / (a + c) for a
 * repeated frequency) counts as zero: the inputs pass through unit conversions that leave a few
 * ulps of noise where the user wrote an exact equality. */
#define FR_PITCH_UNCOUPLED_REL 1e-12

/* Near dynamic index 1 both nodes sit on the axles: each mode is one end moving on its own
 * spring, and which one is "pitch" would be decided by rounding. A mode whose node lies within
 * this fraction of the wheelbase of an axle, with the other mode's node on the other axle, is
 * called the front end (node on the rear axle) or rear end (node on the front axle) mode. */
#define FR_PITCH_END_MODE_NODE_FRAC 0.01

typedef enum fr_pitch_mode_kind {
    FR_MODE_PITCH,
    FR_MODE_BOUNCE,
    FR_MODE_FRONT_END, /* near DI = 1: the front end on its spring, node on the rear axle */
    FR_MODE_REAR_END   /* near DI = 1: the rear end on its spring, node on the front axle */
} fr_pitch_mode_kind;

/* "pitch", "bounce", "front end" or "rear end". */
const char *fr_pitch_mode_kind_name(fr_pitch_mode_kind kind);

typedef struct fr_pitch_mode {
    double omega_rad_s;        /* exact principal circular frequency */
    double freq_hz;            /* exact principal frequency */
    double freq_approx_hz;     /* the course's approximation (slide 99); NAN where it is not
                                * defined (see fr_pitch_result.approx_undefined) */
    double node_m;             /* exact node, + ahead of the c.g.; INFINITY for the bounce mode
                                * of an uncoupled car (pure bounce has no node) */
    double node_approx_m;      /* node from the approximate frequency (slide 99's X values);
                                * NAN where the approximation is not defined */
    bool node_inside_wheelbase;
    fr_pitch_mode_kind kind;   /* pitch when the node lies inside the wheelbase; front/rear
                                * end when both nodes sit on the axles (end_modes) */
    /* Mode shape normalised to theta = 1 rad (bounce amplitude at the c.g. in m per rad);
     * theta = 0, z = 1 for the uncoupled bounce mode. */
    double shape_z_m, shape_theta_rad;
} fr_pitch_mode;

typedef struct fr_pitch_result {
    double wheelbase_m;
    double a_per_s2;                  /* (kf + kr)/Ms */
    double coupling_b_m_per_s2;       /* (kr lr - kf lf)/Ms: coupling coefficient, 0 = uncoupled */
    double c_per_s2;                  /* (kf lf^2 + kr lr^2)/J */
    double radius_gyration_sq_m2;     /* K^2 = J/Ms */
    double dynamic_index;             /* K^2/(lf lr) */
    double bounce_uncoupled_hz;       /* sqrt(a)/2pi */
    double pitch_uncoupled_hz;        /* sqrt(c)/2pi */
    fr_pitch_mode modes[2];           /* [0] higher (w1), [1] lower (w2) */
    /* Indices into modes[]. With end_modes the pitch index is the mode whose node is nearer
     * the c.g. (so it does not swap at DI = 1); kind says what each mode is. */
    int pitch_mode, bounce_mode;
    /* Both nodes within FR_PITCH_END_MODE_NODE_FRAC of the wheelbase of opposite axles: the
     * modes are the front end and the rear end, neither bounce nor pitch. */
    bool end_modes;
    bool naming_ambiguous;            /* both or neither node inside: named by |node| */
    /* Uncoupled: kf lf = kr lr to FR_PITCH_UNCOUPLED_REL (b, e are then exactly 0). The modes
     * are pure bounce (node at infinity) and pitch about the c.g. (node 0), H is the c.g. and J
     * lies at infinity, so X1 X2 = -K^2 holds only as a limit. */
    bool uncoupled;
    /* Degenerate: uncoupled with a = c (to FR_PITCH_UNCOUPLED_REL), the two frequencies are one
     * repeated frequency and every combination of bounce and pitch is a mode: every point is a
     * node of some mode. modes[] then hold the pure bounce and the pitch about the c.g. */
    bool modes_degenerate;
    /* Why the course's approximate frequencies (slide 99) are NAN, or NULL when defined. The
     * approximation divides by c - a and may give a negative w^2 when c is close to a. */
    const char *approx_undefined;
    /* Dynamic index 1 (to FR_PITCH_UNCOUPLED_REL) on a coupled car: the nodes are the axles
     * themselves (exactly lf and -lr), each end moves on its own spring at front_end_hz /
     * rear_end_hz, and both nodes lie on the wheelbase's ends (naming_ambiguous is set). */
    bool nodes_at_axles;
    double pitch_freq_hz, bounce_freq_hz; /* = modes[pitch_mode/bounce_mode].freq_hz */
    double beat_hz;                   /* |f1 - f2| (heterodyning) */
    /* Spring centre (slides 92-94): alpha behind the front axle, beta ahead of the rear. */
    double spring_centre_alpha_m, spring_centre_beta_m;
    double spring_centre_behind_cg_m; /* e = alpha - lf (+ = behind the c.g.) */
    /* Conjugate centres of percussion (slides 94-101): H at r ahead, J at s behind. */
    double percussion_c2_m2;          /* alpha beta */
    double percussion_h_m;            /* r (ahead of the c.g.); 0 when e = 0 */
    double percussion_j_m;            /* s = K^2/r (behind); INFINITY when e = 0 */
    double freq_about_h_hz, freq_about_j_hz;   /* correct: equal f of the modes with those nodes */
    double course_freq_about_h_hz, course_freq_about_j_hz; /* slide 101's factor-2 values
                                                              (sqrt(2) too high, erratum) */
    /* Uncoupled front/rear end frequencies: each axle rate on its static mass share. */
    double front_end_hz, rear_end_hz;
} fr_pitch_result;

/* Validate the record (message names the field). FR_ERR_INPUT on bad input. */
fr_status fr_pitch_plane_check(const fr_pitch_plane *p, fr_error *err);

/* Everything above. FR_ERR_INPUT for bad input (no pitch inertia, c.g. outside the wheelbase,
 * non-positive rates), FR_ERR_NUMERIC if the characteristic equation has no real roots. */
fr_status fr_pitch_analyse(const fr_pitch_plane *p, fr_pitch_result *out, fr_error *err);

/* Natural frequency of pitching about a point p_m ahead of the c.g. (slide 96, step 6 without
 * the factor 2): (1/2pi) sqrt((kf (lf - p)^2 + kr (lr + p)^2) / (Ms (K^2 + p^2))). */
double fr_pitch_freq_about_point_hz(const fr_pitch_plane *p, double p_m);

/* Independent route for the tests: the generalised symmetric eigenproblem K v = w^2 M v of the
 * 2x2 system (GSL). freq_hz[0] >= freq_hz[1]; node_m as above. */
fr_status fr_pitch_modes_eigen(const fr_pitch_plane *p, double freq_hz[2], double node_m[2],
                               fr_error *err);

/* Olley's criteria (seed 001) as pass/fail with the numbers behind each verdict. */
typedef enum fr_verdict { FR_VERDICT_FAIL = 0, FR_VERDICT_PASS = 1, FR_VERDICT_NOT_EVALUATED = 2 }
    fr_verdict;

enum { FR_OLLEY_CRITERIA = 4 };

typedef struct fr_olley_criterion {
    const char *name;       /* short id: "rate-or-spring-centre", "bounce-vs-pitch", ... */
    const char *statement;  /* the rule in words */
    fr_verdict verdict;
    double value, limit;    /* the number and the limit it is compared with (NAN if none) */
    char detail[160];       /* "kf/kr = 0.832 (needs <= 0.70); spring centre 3.8% (needs >= 6.5%)" */
} fr_olley_criterion;

typedef struct fr_olley_verdict {
    fr_olley_criterion criteria[FR_OLLEY_CRITERIA];
    int passed, evaluated;
} fr_olley_verdict;

/* Criteria: (1) front ride rate >= 30% lower than rear OR spring centre >= 6.5% of the
 * wheelbase behind the c.g.; (2) bounce frequency < 1.2 x pitch frequency; (3) both < 1.3 Hz;
 * (4) roll ~ pitch ~ bounce: roll within 20% of the mean of pitch and bounce (the tolerance is
 * flatride's; Olley gives none). roll_freq_hz NAN or <= 0: (4) is not evaluated. */
void fr_pitch_olley_criteria(const fr_pitch_plane *p, const fr_pitch_result *r,
                             double roll_freq_hz, fr_olley_verdict *out);

/* Criterion (2)'s number: bounce over pitch frequency; with end_modes the higher over the lower
 * (either mode may be read as bounce there, and this is the reading that can fail). */
double fr_pitch_bounce_to_pitch_ratio(const fr_pitch_result *r);

#endif
