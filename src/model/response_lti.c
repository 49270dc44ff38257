/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "response_lti.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gsl_quiet.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>

fr_status fr_lti_state_space(const fr_lti *s, double *A, double *B, double *Minv, fr_error *err)
{
    const int n = s->n, m = s->m, N = 2 * n;
    if (n < 1 || n > FR_LTI_MAX_DOF || m < 0 || m > FR_LTI_MAX_IN)
        return fr_error_set(err, FR_ERR_LIMIT, "linear model: %d DOF, %d inputs out of range", n, m);
    double mi[FR_LTI_MAX_DOF * FR_LTI_MAX_DOF];
    gsl_matrix *lu = gsl_matrix_alloc((size_t)n, (size_t)n);
    gsl_matrix *inv = gsl_matrix_alloc((size_t)n, (size_t)n);
    gsl_permutation *perm = gsl_permutation_alloc((size_t)n);
    if (!lu || !inv || !perm) {
        gsl_matrix_free(lu);
        gsl_matrix_free(inv);
        gsl_permutation_free(perm);
        return fr_error_set(err, FR_ERR_NOMEM, "linear model: out of memory");
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            gsl_matrix_set(lu, (size_t)i, (size_t)j, s->M[i][j]);
    fr_gsl_quiet();
    int sign = 0;
    int rc = gsl_linalg_LU_decomp(lu, perm, &sign);
    if (rc == GSL_SUCCESS && fabs(gsl_linalg_LU_det(lu, sign)) > 0.0)
        rc = gsl_linalg_LU_invert(lu, perm, inv);
    else if (rc == GSL_SUCCESS)
        rc = GSL_ESING;
    if (rc == GSL_SUCCESS)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                mi[i * n + j] = gsl_matrix_get(inv, (size_t)i, (size_t)j);
    gsl_matrix_free(lu);
    gsl_matrix_free(inv);
    gsl_permutation_free(perm);
    if (rc != GSL_SUCCESS)
        return fr_error_set(err, FR_ERR_NUMERIC, "linear model: singular mass matrix");

    /* C M^-1 */
    double cmi[FR_LTI_MAX_DOF * FR_LTI_MAX_DOF];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double acc = 0.0;
            for (int k = 0; k < n; k++)
                acc += s->C[i][k] * mi[k * n + j];
            cmi[i * n + j] = acc;
        }
    memset(A, 0, sizeof(double) * (size_t)(N * N));
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            A[i * N + (n + j)] = mi[i * n + j];
            A[(n + i) * N + j] = -s->K[i][j];
            A[(n + i) * N + (n + j)] = -cmi[i * n + j];
        }
    if (B && m > 0) {
        memset(B, 0, sizeof(double) * (size_t)(N * m));
        for (int i = 0; i < n; i++)
            for (int c = 0; c < m; c++) {
                double top = 0.0, cc = 0.0;
                for (int k = 0; k < n; k++) {
                    top += mi[i * n + k] * s->Cr[k][c];
                    cc += cmi[i * n + k] * s->Cr[k][c];
                }
                B[i * m + c] = top;
                B[(n + i) * m + c] = s->Kr[i][c] - cc;
            }
    }
    if (Minv)
        memcpy(Minv, mi, sizeof(double) * (size_t)(n * n));
    return FR_OK;
}

fr_status fr_lti_discretise(int N, int m, const double *A, const double *B, double dt,
                            double *Ad, double *Bd, fr_error *err)
{
    if (!(dt > 0.0) || !isfinite(dt))
        return fr_error_set(err, FR_ERR_INPUT, "time step must be > 0 (got %g s)", dt);
    const size_t P = (size_t)(N + m);
    gsl_matrix *aug = gsl_matrix_calloc(P, P);
    gsl_matrix *ex = gsl_matrix_alloc(P, P);
    if (!aug || !ex) {
        gsl_matrix_free(aug);
        gsl_matrix_free(ex);
        return fr_error_set(err, FR_ERR_NOMEM, "discretisation: out of memory");
    }
    for (int i = 0; i < N; i++) {
        for (int j = 0; j < N; j++)
            gsl_matrix_set(aug, (size_t)i, (size_t)j, A[i * N + j] * dt);
        for (int c = 0; c < m; c++)
            gsl_matrix_set(aug, (size_t)i, (size_t)(N + c), B[i * m + c] * dt);
    }
    fr_gsl_quiet();
    int rc = gsl_linalg_exponential_ss(aug, ex, GSL_PREC_DOUBLE);
    if (rc == GSL_SUCCESS) {
        for (int i = 0; i < N; i++) {
            for (int j = 0; j < N; j++)
                Ad[i * N + j] = gsl_matrix_get(ex, (size_t)i, (size_t)j);
            for (int c = 0; c < m; c++)
                Bd[i * m + c] = gsl_matrix_get(ex, (size_t)i, (size_t)(N + c));
        }
    }
    gsl_matrix_free(aug);
    gsl_matrix_free(ex);
    if (rc != GSL_SUCCESS)
        return fr_error_set(err, FR_ERR_NUMERIC, "time response: the step of %g s cannot be sampled: %s; check "
                            "duration and the masses and rates behind the highest frequency",
                            dt, fr_gsl_explain(rc));
    for (int i = 0; i < N * N; i++)
        if (!isfinite(Ad[i]))
            return fr_error_set(err, FR_ERR_NUMERIC, "matrix exponential is not finite");
    return FR_OK;
}

static void advance(int N, int m, const double *Ad, const double *Bd, const double *x,
                    const double *u, double *y)
{
    for (int i = 0; i < N; i++) {
        double acc = 0.0;
        for (int j = 0; j < N; j++)
            acc += Ad[i * N + j] * x[j];
        for (int c = 0; c < m; c++)
            acc += Bd[i * m + c] * u[c];
        y[i] = acc;
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

fr_status fr_lti_simulate(const fr_lti *s, const double *x0, double dt, size_t steps,
                          fr_lti_input_fn input, void *ctx, const double *breaks, size_t nbreaks,
                          double *x_out, fr_error *err)
{
    const int n = s->n, m = s->m, N = 2 * n;
    double A[FR_LTI_MAX_STATE * FR_LTI_MAX_STATE], B[FR_LTI_MAX_STATE * FR_LTI_MAX_IN];
    double Ad[FR_LTI_MAX_STATE * FR_LTI_MAX_STATE], Bd[FR_LTI_MAX_STATE * FR_LTI_MAX_IN];
    double Ad2[FR_LTI_MAX_STATE * FR_LTI_MAX_STATE], Bd2[FR_LTI_MAX_STATE * FR_LTI_MAX_IN];
    fr_status st = fr_lti_state_space(s, A, B, NULL, err);
    if (st != FR_OK)
        return st;
    st = fr_lti_discretise(N, m, A, B, dt, Ad, Bd, err);
    if (st != FR_OK)
        return st;
    double *brk = NULL;
    if (nbreaks > 0) {
        brk = malloc(sizeof(double) * nbreaks);
        if (!brk)
            return fr_error_set(err, FR_ERR_NOMEM, "simulation: out of memory");
        memcpy(brk, breaks, sizeof(double) * nbreaks);
        qsort(brk, nbreaks, sizeof(double), cmp_double);
    }
    double x[FR_LTI_MAX_STATE], y[FR_LTI_MAX_STATE], u[FR_LTI_MAX_IN] = { 0 };
    for (int i = 0; i < N; i++)
        x[i] = x0 ? x0[i] : 0.0;
    memcpy(x_out, x, sizeof(double) * (size_t)N);
    size_t bi = 0;
    const double eps = 1e-9 * dt;
    for (size_t k = 0; k < steps; k++) {
        double t0 = (double)k * dt, t1 = (double)(k + 1) * dt;
        while (bi < nbreaks && brk[bi] <= t0 + eps)
            bi++;
        double a = t0;
        while (bi < nbreaks && brk[bi] < t1 - eps) {
            double b = brk[bi++];
            if (input)
                input(ctx, 0.5 * (a + b), u);
            st = fr_lti_discretise(N, m, A, B, b - a, Ad2, Bd2, err);
            if (st != FR_OK) {
                free(brk);
                return st;
            }
            advance(N, m, Ad2, Bd2, x, u, y);
            memcpy(x, y, sizeof(double) * (size_t)N);
            a = b;
        }
        if (input)
            input(ctx, 0.5 * (a + t1), u);
        if (a == t0) {
            advance(N, m, Ad, Bd, x, u, y);
        } else {
            st = fr_lti_discretise(N, m, A, B, t1 - a, Ad2, Bd2, err);
            if (st != FR_OK) {
                free(brk);
                return st;
            }
            advance(N, m, Ad2, Bd2, x, u, y);
        }
        memcpy(x, y, sizeof(double) * (size_t)N);
        memcpy(x_out + (k + 1) * (size_t)N, x, sizeof(double) * (size_t)N);
    }
    free(brk);
    return FR_OK;
}

void fr_lti_rates(const fr_lti *s, const double *Minv, const double *x, const double *u,
                  const double *du, double *qdot, double *qddot)
{
    const int n = s->n, m = s->m;
    const double *q = x, *p = x + n;
    double mom[FR_LTI_MAX_DOF];
    for (int i = 0; i < n; i++) {
        double acc = p[i];
        for (int c = 0; c < m; c++)
            acc += s->Cr[i][c] * u[c];
        mom[i] = acc;
    }
    for (int i = 0; i < n; i++) {
        double acc = 0.0;
        for (int j = 0; j < n; j++)
            acc += Minv[i * n + j] * mom[j];
        qdot[i] = acc;
    }
    if (!qddot)
        return;
    double f[FR_LTI_MAX_DOF];
    for (int i = 0; i < n; i++) {
        double acc = 0.0;
        for (int j = 0; j < n; j++)
            acc -= s->K[i][j] * q[j] + s->C[i][j] * qdot[j];
        for (int c = 0; c < m; c++) {
            acc += s->Kr[i][c] * u[c];
            if (du)
                acc += s->Cr[i][c] * du[c];
        }
        f[i] = acc;
    }
    for (int i = 0; i < n; i++) {
        double acc = 0.0;
        for (int j = 0; j < n; j++)
            acc += Minv[i * n + j] * f[j];
        qddot[i] = acc;
    }
}
