/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Seeded random road profiles (sum of cosines through an inverse FFT) and Welch PSD estimates. */
#include <math.h>
#include <stdlib.h>

#include "gsl_quiet.h"
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_rng.h>

#include "flatride/road.h"

static int is_pow2(size_t n)
{
    return n >= 2 && (n & (n - 1)) == 0;
}

fr_status fr_road_profile(const fr_profile_spec *spec, size_t n, double *z_out, fr_error *err)
{
    if (!spec || !z_out)
        return fr_error_set(err, FR_ERR_INPUT, "road profile: no specification");
    if (!is_pow2(n) || n < 16)
        return fr_error_set(err, FR_ERR_INPUT,
                            "road profile: sample count %zu must be a power of two >= 16", n);
    if (!isfinite(spec->spacing_m) || spec->spacing_m <= 0.0)
        return fr_error_set(err, FR_ERR_INPUT, "road profile: spacing must be > 0 m");
    const double length = (double)n * spec->spacing_m, dn = 1.0 / length;
    const double n_lo = spec->n_min_cycles_per_m > 0.0 ? spec->n_min_cycles_per_m : dn;
    const double n_hi = spec->n_max_cycles_per_m > 0.0 ? spec->n_max_cycles_per_m
                                                       : 0.5 / spec->spacing_m;

    fr_gsl_quiet();
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!rng)
        return fr_error_set(err, FR_ERR_NOMEM, "road profile: out of memory");
    gsl_rng_set(rng, spec->seed);

    /* Halfcomplex radix-2 layout: data[k] = Re h_k (k <= n/2), data[n-k] = Im h_k.
     * The backward transform gives z_j = sum_k h_k e^{2 pi i jk/n} + c.c., so h_k = A_k/2
     * e^{i phi_k} makes z a sum of A_k cos(2 pi k j/n + phi_k). The Nyquist bin stays 0.
     * One phase is drawn for every bin, used or not, so the band limits do not change the
     * phases of the other bins. */
    z_out[0] = 0.0;
    z_out[n / 2] = 0.0;
    for (size_t k = 1; k < n / 2; k++) {
        double phi = 2.0 * M_PI * gsl_rng_uniform(rng);
        double nk = (double)k * dn;
        double amp = 0.0;
        if (nk >= n_lo * (1.0 - 1e-12) && nk <= n_hi * (1.0 + 1e-12))
            amp = sqrt(2.0 * fr_road_psd_spatial(&spec->psd, nk) * dn);
        z_out[k] = 0.5 * amp * cos(phi);
        z_out[n - k] = 0.5 * amp * sin(phi);
    }
    gsl_rng_free(rng);
    if (gsl_fft_halfcomplex_radix2_backward(z_out, 1, n) != 0)
        return fr_error_set(err, FR_ERR_NUMERIC, "road profile: inverse FFT failed");
    return FR_OK;
}

fr_status fr_psd_welch(const double *x, size_t n, double fs, size_t seg_len, double *psd_out,
                       fr_error *err)
{
    fr_gsl_quiet();
    if (!is_pow2(seg_len) || seg_len < 8 || n < seg_len)
        return fr_error_set(err, FR_ERR_INPUT,
                            "PSD: segment length %zu must be a power of two >= 8 and <= %zu",
                            seg_len, n);
    if (!isfinite(fs) || fs <= 0.0)
        return fr_error_set(err, FR_ERR_INPUT, "PSD: sample rate must be > 0");
    double *buf = malloc(seg_len * sizeof *buf), *win = malloc(seg_len * sizeof *win);
    if (!buf || !win) {
        free(buf);
        free(win);
        return fr_error_set(err, FR_ERR_NOMEM, "PSD: out of memory");
    }
    double wss = 0.0;
    for (size_t i = 0; i < seg_len; i++) {
        win[i] = 0.5 - 0.5 * cos(2.0 * M_PI * (double)i / (double)seg_len); /* periodic Hann */
        wss += win[i] * win[i];
    }
    for (size_t k = 0; k <= seg_len / 2; k++)
        psd_out[k] = 0.0;
    const size_t hop = seg_len / 2;
    size_t segs = 0;
    for (size_t start = 0; start + seg_len <= n; start += hop, segs++) {
        double mean = 0.0;
        for (size_t i = 0; i < seg_len; i++)
            mean += x[start + i];
        mean /= (double)seg_len;
        for (size_t i = 0; i < seg_len; i++)
            buf[i] = (x[start + i] - mean) * win[i];
        gsl_fft_real_radix2_transform(buf, 1, seg_len);
        psd_out[0] += buf[0] * buf[0];
        psd_out[seg_len / 2] += buf[seg_len / 2] * buf[seg_len / 2];
        for (size_t k = 1; k < seg_len / 2; k++)
            psd_out[k] += 2.0 * (buf[k] * buf[k] + buf[seg_len - k] * buf[seg_len - k]);
    }
    /* One-sided density: |X_k|^2 / (fs sum w^2), doubled off DC and Nyquist (done above). */
    const double scale = 1.0 / ((double)segs * fs * wss);
    for (size_t k = 0; k <= seg_len / 2; k++)
        psd_out[k] *= scale;
    free(buf);
    free(win);
    return FR_OK;
}
