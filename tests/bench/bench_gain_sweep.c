/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark: a 10^5-point gain sweep of the course quarter car, and the full family of sweeps
 * the gain figures draw (5 families x 6 curves x 2000 points), timed with a monotonic clock. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "flatride/transmissibility.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

int main(void)
{
    const double lbin = 4.4482216152605 / 0.0254;
    fr_quarter_car q = {1.907 * lbin, 0.336 * lbin, 117.6 * lbin, 2266.5 * lbin, 0, 0};
    q.damping_n_s_per_m = 0.3 * 2 * sqrt(q.spring_rate_n_per_m * q.sprung_mass_kg);
    enum { N = 100000, M = 2000 };
    double *f = malloc(N * sizeof *f), *r = malloc(N * sizeof *r), *a = malloc(N * sizeof *a),
           *b = malloc(N * sizeof *b);
    fr_gain *g = malloc(N * sizeof *g);
    if (!f || !r || !a || !b || !g)
        return 1;
    fr_logspace(0.1, 100.0, N, f);
    double check = 0;

    double t0 = now_ms();
    if (fr_quarter_gain_magnitudes(&q, f, N, r, a, b, NULL) != FR_OK)
        return 1;
    double t1 = now_ms();
    if (fr_quarter_gains(&q, f, N, g, NULL) != FR_OK)
        return 1;
    double t2 = now_ms();
    for (int i = 0; i < N; i++)
        check += r[i] + g[i].body_phase_rad;

    static const fr_quarter_param fam[5] = {FR_PARAM_UNSPRUNG_MASS, FR_PARAM_MASS_RATIO,
                                            FR_PARAM_SPRING_RATIO, FR_PARAM_DAMPING_RATIO,
                                            FR_PARAM_TIRE_DAMPING};
    static const double val[5][6] = {
        {20, 40, 60, 80, 100, 120}, {0.05, 0.1, 0.15, 0.2, 0.25, 0.3}, {5, 10, 15, 20, 25, 30},
        {0.1, 0.2, 0.3, 0.4, 0.5, 0.7}, {0, 0.05, 0.1, 0.2, 0.5, 1.0}};
    fr_logspace(0.1, 100.0, M, f);
    double t3 = now_ms();
    for (int k = 0; k < 5; k++)
        for (int j = 0; j < 6; j++) {
            fr_quarter_car c = fr_quarter_vary(&q, fam[k], val[k][j]);
            if (fr_quarter_gain_magnitudes(&c, f, M, r, a, b, NULL) != FR_OK)
                return 1;
            check += r[M / 2];
        }
    double t4 = now_ms();
    printf("gain sweep, %d points, magnitudes: %.3f ms\n", N, t1 - t0);
    printf("gain sweep, %d points, with phases: %.3f ms\n", N, t2 - t1);
    printf("sweep family, 5 x 6 curves x %d points: %.3f ms\n", M, t4 - t3);
    printf("(checksum %.6g)\n", check);
    free(f);
    free(r);
    free(a);
    free(b);
    free(g);
    return 0;
}
