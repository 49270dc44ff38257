/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark: a 1000-point one-key sweep of the bounce/pitch metrics (front ride rate of the
 * Jaguar, 20..40 kN/m), in one process and without a renderer; prints the time per point and
 * where it goes (applying the point's --set, computing the item). Usage: bench_sweep [POINTS] */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "flatride/sweep.h"
#include "flatride/vehicle.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* CPU time of this process: on a shared machine it varies far less than the wall clock. */
static double cpu_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

int main(int argc, char **argv)
{
    long points = argc > 1 ? strtol(argv[1], NULL, 10) : 1000;
    if (points < 2 || points > 1000000)
        return 2;
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &err);
    fr_sweep *s = v ? fr_sweep_create(v, &err) : NULL;
    char spec[128];
    snprintf(spec, sizeof spec, "front.ride_rate=20..40kN/m:%ld", points);
    static const char *const metrics[] = {"pitch_freq_hz", "bounce_freq_hz", "node_pitch_m",
                                          "node_bounce_m"};
    double t0 = now_ms();
    fr_status st = s ? fr_sweep_add_axis(s, spec, &err) : FR_ERR_NOMEM;
    for (size_t i = 0; st == FR_OK && i < sizeof metrics / sizeof metrics[0]; i++)
        st = fr_sweep_add_metric(s, metrics[i], &err);
    double t1 = now_ms(), c1 = cpu_ms();
    if (st == FR_OK)
        st = fr_sweep_run(s, 0, fr_sweep_point_count(s), &err);
    double t2 = now_ms(), c2 = cpu_ms();
    fr_strbuf sb = {0};
    if (st == FR_OK)
        st = fr_sweep_write(s, FR_SWEEP_CSV, 0, fr_sweep_point_count(s), &sb, &err);
    double t3 = now_ms();
    if (st != FR_OK) {
        fprintf(stderr, "bench_sweep: %s\n", err.message);
        return 1;
    }
    printf("sweep setup (axis, 4 metrics resolved on the vehicle): %.2f ms\n", t1 - t0);
    printf("sweep of %ld points, 4 bounce-pitch metrics: %.1f ms wall (%.1f us per point), "
           "%.1f ms CPU (%.1f us per point), %zu gaps\n",
           points, t2 - t1, 1e3 * (t2 - t1) / (double)points, c2 - c1,
           1e3 * (c2 - c1) / (double)points, fr_sweep_gap_count(s));
    printf("CSV of every point: %.2f ms, %zu bytes\n", t3 - t2, sb.len);
    fr_strbuf_free(&sb);
    fr_sweep_destroy(s);
    fr_vehicle_destroy(v);
    return 0;
}
