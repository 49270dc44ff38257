/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/tidy.h"

#include <math.h>

#include "flatride/numfmt.h"

static void number_cell(fr_strbuf *sb, double v)
{
    if (!isfinite(v))
        return; /* empty: missing, as every CSV of flatride writes it */
    char buf[40];
    fr_fmt_roundtrip(v, buf, sizeof buf);
    fr_strbuf_append(sb, buf);
}

fr_status fr_tidy_write_csv(const fr_dataset *const *ds, const char *const *vehicles, size_t n,
                            fr_strbuf *out, fr_error *err)
{
    size_t n_series = 0;
    for (size_t i = 0; i < n; i++) {
        const fr_error *e = fr_dataset_error(ds[i]);
        if (e->status != FR_OK)
            return fr_error_set(err, e->status, "%s", e->message);
        n_series += fr_dataset_series_count(ds[i]);
    }
    if (n_series == 0)
        return fr_error_set(err, FR_ERR_USAGE,
                            "--tidy: '%s' has no series (its tables and scalars are CSV as they "
                            "are; --table NAME picks one table)",
                            n ? fr_dataset_figure(ds[0]) : "");
    fr_strbuf_append(out, "vehicle,series,x,y,x_name,x_unit,y_name,y_unit\n");
    for (size_t i = 0; i < n; i++) {
        const char *vehicle = vehicles && vehicles[i] ? vehicles[i] : fr_dataset_vehicle(ds[i]);
        for (size_t k = 0; k < fr_dataset_series_count(ds[i]); k++) {
            fr_series_view s = fr_dataset_series_at(ds[i], k);
            for (size_t p = 0; p < s.n; p++) {
                fr_csv_field(out, vehicle);
                fr_strbuf_append(out, ",");
                fr_csv_field(out, s.label);
                fr_strbuf_append(out, ",");
                number_cell(out, s.x[p]);
                fr_strbuf_append(out, ",");
                number_cell(out, s.y[p]);
                fr_strbuf_append(out, ",");
                fr_csv_field(out, s.x_name);
                fr_strbuf_append(out, ",");
                fr_csv_field(out, s.x_unit);
                fr_strbuf_append(out, ",");
                fr_csv_field(out, s.y_name);
                fr_strbuf_append(out, ",");
                fr_csv_field(out, s.y_unit);
                fr_strbuf_append(out, "\n");
            }
        }
    }
    if (out->failed)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    return FR_OK;
}
