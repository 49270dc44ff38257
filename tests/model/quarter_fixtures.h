/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Quarter cars of the course and the seeds, converted to SI, shared by the quarter-car tests. */
#ifndef FLATRIDE_TEST_QUARTER_FIXTURES_H
#define FLATRIDE_TEST_QUARTER_FIXTURES_H

#include <math.h>
#include <stdio.h>

#include "flatride/model_params.h"

#define QF_LBF_N 4.4482216152605
#define QF_IN_M 0.0254
#define QF_FT_M 0.3048
#define QF_MPH_M_S 0.44704
/* lb-s^2/in -> kg and lb/in -> N/m are the same factor: lbf / in. */
#define QF_LBIN (QF_LBF_N / QF_IN_M)
#define QF_G 9.80665

static inline void qf_near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.10g, want %.10g +- %.3g\n", what, got, want, tol);
        fail();
    }
}

static inline void qf_rel(double got, double want, double rel, const char *what)
{
    qf_near(got, want, fabs(want) * rel, what);
}

/* Slides 10-20: ms 1.907 lb-s^2/in, ks 117.60 lb/in, mus 0.336, kt 2266.5, zeta 0.3. */
static inline fr_quarter_car qf_course_car(void)
{
    fr_quarter_car q = {0};
    q.sprung_mass_kg = 1.907 * QF_LBIN;
    q.unsprung_mass_kg = 0.336 * QF_LBIN;
    q.spring_rate_n_per_m = 117.60 * QF_LBIN;
    q.tire_rate_n_per_m = 2266.5 * QF_LBIN;
    q.damping_n_s_per_m = 0.3 * 2.0 * sqrt(q.spring_rate_n_per_m * q.sprung_mass_kg);
    return q;
}

/* Seed 004: Renault Clio quarter car. */
static inline fr_quarter_car qf_clio(void)
{
    fr_quarter_car q = {0};
    q.sprung_mass_kg = 168.0;
    q.unsprung_mass_kg = 38.42;
    q.spring_rate_n_per_m = 14900.0;
    q.tire_rate_n_per_m = 150000.0;
    q.damping_n_s_per_m = 475.0;
    return q;
}

#endif
