/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer target: the ride models on arbitrary parameters, without the vehicle reader (it
 * links fr_model alone). The input is text: up to 14 numbers (strtod), the first 6 a quarter
 * car (ms, mus, ks, kt, cs, ct), the next 8 a pitch plane (Ms, J, lf, lr, kf, kr, zeta_f,
 * zeta_r). Missing numbers are 0. Invariants: a rejected record has a one-line message; an
 * accepted one gives no negative gain or frequency.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/pitch.h"
#include "flatride/quarter.h"
#include "flatride/transmissibility.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

enum { N_VALUES = 14, N_FREQS = 5 };

static void check_message(const fr_error *err)
{
    if (err->message[0] == '\0' || strchr(err->message, '\n'))
        abort();
}

static void fuzz_quarter(const double *v)
{
    fr_quarter_car q = {v[0], v[1], v[2], v[3], v[4], v[5]};
    fr_error err;
    fr_error_clear(&err);
    if (fr_quarter_validate(&q, &err) != FR_OK) {
        check_message(&err);
        return;
    }
    static const double freq_hz[N_FREQS] = {0.0, 0.5, 1.2, 10.0, 25.0};
    fr_gain g[N_FREQS];
    if (fr_quarter_gains(&q, freq_hz, N_FREQS, g, &err) != FR_OK) {
        check_message(&err);
        return;
    }
    for (int i = 0; i < N_FREQS; i++)
        if (g[i].road < 0 || g[i].axle < 0 || g[i].body < 0)
            abort();
    fr_quarter_freqs f;
    if (fr_quarter_frequencies(&q, &f, &err) != FR_OK)
        check_message(&err);
}

static void fuzz_pitch(const double *v)
{
    fr_pitch_plane p = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
    fr_error err;
    fr_error_clear(&err);
    fr_pitch_result r;
    if (fr_pitch_analyse(&p, &r, &err) != FR_OK) {
        check_message(&err);
        return;
    }
    if (r.bounce_freq_hz < 0 || r.pitch_freq_hz < 0 || r.beat_hz < 0)
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 1024)
        return 0;
    char text[1025];
    memcpy(text, data, size);
    text[size] = '\0';
    double v[N_VALUES] = {0};
    char *s = text;
    for (int i = 0; i < N_VALUES; i++) {
        char *end = NULL;
        double x = strtod(s, &end);
        if (end == s)
            break;
        v[i] = x;
        s = end;
    }
    fuzz_quarter(v);
    fuzz_pitch(v + 6);
    return 0;
}
