/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Linear time-invariant mechanical systems M q'' + C q' + K q = Kr u + Cr u' (u = road
 * elevations) and their exact discretisation. Private to the model area.
 *
 * State x = [q; p] with p = M q' - Cr u, so that the road velocity never appears:
 *   q' = M^-1 (p + Cr u),  p' = -K q - C M^-1 (p + Cr u) + Kr u.
 * A step in u then leaves p continuous and makes q' jump by M^-1 Cr du (the damper impulse),
 * which is the exact response of the model to an ideal step.
 */
#ifndef FR_MODEL_RESPONSE_LTI_H
#define FR_MODEL_RESPONSE_LTI_H

#include <stddef.h>

#include "flatride/multidof.h"
#include "flatride/status.h"

enum { FR_LTI_MAX_DOF = FR_MDOF_MAX_DOF, FR_LTI_MAX_IN = FR_MDOF_MAX_IN,
       FR_LTI_MAX_STATE = 2 * FR_MDOF_MAX_DOF };

typedef fr_mdof_system fr_lti;

/* Continuous state space: A is 2n x 2n, B is 2n x m, row-major with row stride 2n (A) and m
 * (B). Minv receives M^-1 (n x n, stride n) when not NULL. */
fr_status fr_lti_state_space(const fr_lti *s, double *A, double *B, double *Minv, fr_error *err);

/* Exact zero-order-hold discretisation over dt: [Ad Bd; 0 I] = expm([A B; 0 0] dt).
 * Ad is N x N (stride N), Bd is N x m (stride m); N = 2n. */
fr_status fr_lti_discretise(int N, int m, const double *A, const double *B, double dt,
                            double *Ad, double *Bd, fr_error *err);

/* Input callback: road elevations at time t (value held over the sub-interval whose midpoint
 * is t). */
typedef void (*fr_lti_input_fn)(void *ctx, double t, double *u_out);

/* Simulate from state x0 (NULL = rest) over steps intervals of dt. breaks[0..nbreaks) are the
 * times where the input jumps (steps): an interval containing one is split there, so a step
 * is applied at its exact time. x_out receives (steps + 1) states of N = 2n values. */
fr_status fr_lti_simulate(const fr_lti *s, const double *x0, double dt, size_t steps,
                          fr_lti_input_fn input, void *ctx, const double *breaks, size_t nbreaks,
                          double *x_out, fr_error *err);

/* Velocities q' and accelerations q'' at state x with input u and (away from jumps) input
 * velocity du (may be NULL = 0). */
void fr_lti_rates(const fr_lti *s, const double *Minv, const double *x, const double *u,
                  const double *du, double *qdot, double *qddot);

#endif
