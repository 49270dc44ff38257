/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The data hash: a figure's dataset serialised at a fixed precision and hashed, so that the
 * check is exact about the numbers a figure shows yet does not flip on the last bits that
 * differ between compilers, libm versions or CPUs.
 *
 * Message: "flatride-data 2\n", then one record per item in insertion order, each field as
 * <length>:<bytes> so no text can imitate a field boundary:
 *   F figure, vehicle | S key, unit, value | N key, text | R label, x name, x unit, y name,
 *   y unit, n, x values..., y values... | T name, title, columns, rows, (header, unit)...,
 *   cells... (a kind byte n/t/e, then the number or the text; nothing for empty)
 * Precision is what the solvers reach, not what a double holds: a build with fused
 * multiply-adds (clang, aarch64, -ffp-contract=fast) moves results in the 8th digit (an
 * optimum ratio 0.80495535 against 0.80495533). Scalars and table numbers are
 * fr_fmt_sig(value, 6): locale-free, "-0" as "0", "nan", "inf", "-inf". Series values are
 * relative to their series' scale: for the x (and the y) values of one series, e =
 * floor(log10(max |finite value|)) is hashed, then each value as the integer nearest to
 * value / 10^(e-5), six significant digits of the largest value, so that values near zero
 * (a gain curve's tail, a zero crossing) do not carry digits of rounding noise.
 * Descriptions and display texts of numbers are presentation, not data, and are left out.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_private.h"
#include "flatride/dataset.h"
#include "flatride/numfmt.h"

static void put_field(fr_sha256 *h, const char *s)
{
    if (!s)
        s = "";
    char len[32];
    int n = snprintf(len, sizeof len, "%zu:", strlen(s));
    fr_sha256_update(h, len, (size_t)n);
    fr_sha256_update(h, s, strlen(s));
}

enum { DATA_SIG_DIGITS = 6 };

static void put_number(fr_sha256 *h, double v)
{
    char buf[64];
    fr_fmt_sig(v, DATA_SIG_DIGITS, buf, sizeof buf);
    put_field(h, buf);
}

/* n values at DATA_SIG_DIGITS of the largest magnitude among them (see the top comment). */
static void put_scaled(fr_sha256 *h, const double *v, size_t n)
{
    double scale = 0;
    for (size_t k = 0; k < n; k++)
        if (isfinite(v[k]) && fabs(v[k]) > scale)
            scale = fabs(v[k]);
    int e = scale > 0 ? (int)floor(log10(scale)) : 0;
    double quantum = pow(10.0, e - (DATA_SIG_DIGITS - 1));
    char buf[64];
    snprintf(buf, sizeof buf, "e%d", e);
    put_field(h, buf);
    for (size_t k = 0; k < n; k++) {
        if (!isfinite(v[k])) {
            put_number(h, v[k]); /* nan, inf, -inf */
            continue;
        }
        double q = round(v[k] / quantum);
        snprintf(buf, sizeof buf, "%.0f", q == 0 ? 0.0 : q); /* no "-0" */
        put_field(h, buf);
    }
}

static void put_count(fr_sha256 *h, size_t n)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%zu", n);
    put_field(h, buf);
}

static void put_tag(fr_sha256 *h, char tag)
{
    char t[2] = {tag, '\n'};
    fr_sha256_update(h, t, 2);
}

fr_status fr_check_data_sha256(const fr_dataset *ds, char hex[FR_SHA256_HEX], fr_error *err)
{
    if (!ds)
        return fr_error_set(err, FR_ERR_INPUT, "data hash: no dataset");
    const fr_error *dse = fr_dataset_error(ds);
    if (dse && dse->status != FR_OK)
        return fr_error_set(err, FR_ERR_INPUT, "data hash: %s (%s): %s", fr_dataset_figure(ds),
                            fr_dataset_vehicle(ds), dse->message);
    fr_sha256 h;
    fr_sha256_init(&h);
    fr_sha256_update(&h, "flatride-data 2\n", 16);
    put_tag(&h, 'F');
    put_field(&h, fr_dataset_figure(ds));
    put_field(&h, fr_dataset_vehicle(ds));
    for (size_t i = 0; i < fr_dataset_scalar_count(ds); i++) {
        fr_scalar_view s = fr_dataset_scalar_at(ds, i);
        put_tag(&h, 'S');
        put_field(&h, s.key);
        put_field(&h, s.unit);
        put_number(&h, s.value);
    }
    for (size_t i = 0; i < fr_dataset_note_count(ds); i++) {
        const char *key = NULL, *text = NULL;
        fr_dataset_note_at(ds, i, &key, &text);
        put_tag(&h, 'N');
        put_field(&h, key);
        put_field(&h, text);
    }
    for (size_t i = 0; i < fr_dataset_series_count(ds); i++) {
        fr_series_view s = fr_dataset_series_at(ds, i);
        put_tag(&h, 'R');
        put_field(&h, s.label);
        put_field(&h, s.x_name);
        put_field(&h, s.x_unit);
        put_field(&h, s.y_name);
        put_field(&h, s.y_unit);
        put_count(&h, s.n);
        put_scaled(&h, s.x, s.n);
        put_scaled(&h, s.y, s.n);
    }
    for (size_t t = 0; t < fr_dataset_table_count(ds); t++) {
        size_t cols = fr_dataset_table_columns(ds, t), rows = fr_dataset_table_rows(ds, t);
        put_tag(&h, 'T');
        put_field(&h, fr_dataset_table_name(ds, t));
        put_field(&h, fr_dataset_table_title(ds, t));
        put_count(&h, cols);
        put_count(&h, rows);
        for (size_t c = 0; c < cols; c++) {
            put_field(&h, fr_dataset_table_header(ds, t, c));
            put_field(&h, fr_dataset_table_unit(ds, t, c));
        }
        for (size_t r = 0; r < rows; r++)
            for (size_t c = 0; c < cols; c++) {
                fr_cell_view cell = fr_dataset_table_cell(ds, t, r, c);
                /* The kind first, so the text "1.5" and the number 1.5 differ. */
                if (cell.kind == FR_CELL_NUMBER) {
                    fr_sha256_update(&h, "n", 1);
                    put_number(&h, cell.value);
                } else if (cell.kind == FR_CELL_TEXT) {
                    fr_sha256_update(&h, "t", 1);
                    put_field(&h, cell.text);
                } else {
                    fr_sha256_update(&h, "e", 1);
                }
            }
    }
    fr_sha256_final_hex(&h, hex);
    return FR_OK;
}
