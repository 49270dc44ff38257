/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweep output, CSV and JSON: header (the study that the points belong to) + one line per
 * point + footer, so that shards' lines merge back into the unsharded bytes (sweep_merge.c
 * reads them with the same line functions). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride_config.h"
#include "flatride/dataset.h"
#include "flatride/hash.h"
#include "flatride/numfmt.h"
#include "flatride/vehicle.h"
#include "sweep_private.h"

const char fr_sweep_csv_study_prefix[] = "# flatride sweep ";
const char fr_sweep_json_prefix[] = "{\"sweep\": ";
const char fr_sweep_json_points[] = ", \"points\": [";
const char fr_sweep_json_footer[] = "]}";

static void number(fr_strbuf *sb, double v, const char *non_finite)
{
    if (!isfinite(v)) {
        fr_strbuf_append(sb, non_finite);
        return;
    }
    char buf[64];
    fr_fmt_roundtrip(v, buf, sizeof buf);
    fr_strbuf_append(sb, buf);
}

static const char *axis_si_unit(const fr_sweep_axis *a)
{
    return fr_unit_kind_si(a->kind);
}

/* sha256 of the axis' SI values as they print (one per line): two shards sweep the same
 * values exactly when these agree, however their ranges were written. */
static void values_sha256(const fr_sweep_axis *ax, char hex[FR_SHA256_HEX])
{
    fr_sha256 h;
    fr_sha256_init(&h);
    for (size_t i = 0; i < ax->n; i++) {
        char buf[64];
        fr_fmt_roundtrip(ax->si[i], buf, sizeof buf);
        fr_sha256_update(&h, buf, strlen(buf));
        fr_sha256_update(&h, "\n", 1);
    }
    fr_sha256_final_hex(&h, hex);
}

/* What makes points part of one study, on one line: the program, the vehicle (its content
 * hash and the --set words), every key with its values, the point count and the metrics.
 * Shards agree on it byte for byte; merge names the first member that differs. */
static void study_object(const fr_sweep *s, fr_strbuf *out)
{
    fr_strbuf_append(out, "{\"flatride\": ");
    fr_strbuf_append_json_string(out, FLATRIDE_VERSION);
    fr_strbuf_append(out, ", \"vehicle\": ");
    fr_strbuf_append_json_string(out, fr_vehicle_name(s->base));
    fr_strbuf_append(out, ", \"title\": ");
    fr_strbuf_append_json_string(out, fr_vehicle_title(s->base));
    fr_strbuf_append(out, ", \"set\": ");
    fr_strbuf_append_n(out, s->overrides.data, s->overrides.len);
    fr_strbuf_append(out, ", \"vehicle_sha256\": ");
    fr_strbuf_append_json_string(out, s->vehicle_sha256);
    fr_strbuf_appendf(out, ", \"n_points\": %zu, \"keys\": [", s->n_points);
    for (size_t a = 0; a < s->n_axes; a++) {
        const fr_sweep_axis *ax = &s->axes[a];
        fr_strbuf_append(out, a ? ", {\"key\": " : "{\"key\": ");
        fr_strbuf_append_json_string(out, ax->key);
        fr_strbuf_append(out, ", \"unit\": ");
        fr_strbuf_append_json_string(out, axis_si_unit(ax));
        fr_strbuf_append(out, ", \"display_unit\": ");
        fr_strbuf_append_json_string(out, ax->display_unit ? ax->display_unit->name : "");
        fr_strbuf_append(out, ", \"vehicle_value\": ");
        number(out, ax->vehicle_si, "null");
        fr_strbuf_appendf(out, ", \"n\": %zu, \"first\": ", ax->n);
        number(out, ax->si[0], "null");
        fr_strbuf_append(out, ", \"last\": ");
        number(out, ax->si[ax->n - 1], "null");
        char hex[FR_SHA256_HEX];
        values_sha256(ax, hex);
        fr_strbuf_append(out, ", \"values_sha256\": ");
        fr_strbuf_append_json_string(out, hex);
        fr_strbuf_append_char(out, '}');
    }
    fr_strbuf_append(out, "], \"metrics\": [");
    for (size_t m = 0; m < s->n_metrics; m++) {
        const fr_sweep_metric *mt = &s->metrics[m];
        fr_strbuf_append(out, m ? ", {\"name\": " : "{\"name\": ");
        fr_strbuf_append_json_string(out, mt->name);
        fr_strbuf_append(out, ", \"item\": ");
        fr_strbuf_append_json_string(out, mt->item->name);
        fr_strbuf_append(out, ", \"unit\": ");
        fr_strbuf_append_json_string(out, mt->unit);
        fr_strbuf_append(out, ", \"description\": ");
        fr_strbuf_append_json_string(out, mt->description);
        fr_strbuf_append(out, ", \"vehicle_value\": ");
        number(out, mt->vehicle_value, "null");
        fr_strbuf_append_char(out, '}');
    }
    fr_strbuf_append(out, "]}");
}

void fr_sweep_csv_columns(const char *const *keys, const char *const *key_units, size_t n_axes,
                          const char *const *metrics, const char *const *metric_units,
                          size_t n_metrics, fr_strbuf *out)
{
    /* a plain id: the count of points is the study line's n_points */
    fr_strbuf_append(out, "point");
    for (size_t a = 0; a < n_axes; a++) {
        fr_strbuf_append_char(out, ',');
        fr_csv_header(out, keys[a], key_units[a]);
    }
    for (size_t m = 0; m < n_metrics; m++) {
        fr_strbuf_append_char(out, ',');
        fr_csv_header(out, metrics[m], metric_units[m]);
    }
    fr_strbuf_append(out, ",note");
}

static void header(const fr_sweep *s, fr_sweep_format format, fr_strbuf *out)
{
    if (format == FR_SWEEP_JSON) {
        fr_strbuf_append(out, fr_sweep_json_prefix);
        study_object(s, out);
        fr_strbuf_append(out, fr_sweep_json_points);
        fr_strbuf_append_char(out, '\n');
        return;
    }
    fr_strbuf_append(out, fr_sweep_csv_study_prefix);
    study_object(s, out);
    fr_strbuf_append_char(out, '\n');
    const char *keys[FR_SWEEP_MAX_AXES], *key_units[FR_SWEEP_MAX_AXES];
    const char *metrics[FR_SWEEP_MAX_METRICS], *metric_units[FR_SWEEP_MAX_METRICS];
    for (size_t a = 0; a < s->n_axes; a++)
        keys[a] = s->axes[a].key, key_units[a] = axis_si_unit(&s->axes[a]);
    for (size_t m = 0; m < s->n_metrics; m++)
        metrics[m] = s->metrics[m].name, metric_units[m] = s->metrics[m].unit;
    fr_sweep_csv_columns(keys, key_units, s->n_axes, metrics, metric_units, s->n_metrics, out);
    fr_strbuf_append_char(out, '\n');
}

void fr_sweep_row_text(fr_sweep_format format, size_t point, const double *x, size_t n_axes,
                       const double *metrics, size_t n_metrics, const char *note, fr_strbuf *out)
{
    bool json = format == FR_SWEEP_JSON;
    fr_strbuf_appendf(out, json ? "{\"point\": %zu, \"x\": [" : "%zu", point);
    for (size_t a = 0; a < n_axes; a++) {
        fr_strbuf_append(out, json ? (a ? ", " : "") : ",");
        number(out, x[a], json ? "null" : "");
    }
    if (json)
        fr_strbuf_append(out, "], \"metrics\": [");
    for (size_t m = 0; m < n_metrics; m++) {
        fr_strbuf_append(out, json ? (m ? ", " : "") : ",");
        number(out, metrics[m], json ? "null" : "");
    }
    if (!json) {
        fr_strbuf_append_char(out, ',');
        if (note)
            fr_csv_field(out, note);
        return;
    }
    fr_strbuf_append(out, "], \"note\": ");
    if (note)
        fr_strbuf_append_json_string(out, note);
    else
        fr_strbuf_append(out, "null");
    fr_strbuf_append_char(out, '}');
}

static double axis_si_at(const fr_sweep *s, size_t a, size_t p)
{
    size_t rest = p;
    for (size_t i = 0; i < a; i++)
        rest /= s->axes[i].n;
    return s->axes[a].si[rest % s->axes[a].n];
}

static void row(const fr_sweep *s, fr_sweep_format format, size_t p, fr_strbuf *out)
{
    double x[FR_SWEEP_MAX_AXES], m[FR_SWEEP_MAX_METRICS];
    for (size_t a = 0; a < s->n_axes; a++)
        x[a] = axis_si_at(s, a, p);
    for (size_t k = 0; k < s->n_metrics; k++)
        m[k] = fr_sweep_value(s, p, k);
    fr_sweep_row_text(format, p, x, s->n_axes, m, s->n_metrics, fr_sweep_note(s, p), out);
}

fr_status fr_sweep_write(const fr_sweep *s, fr_sweep_format format, size_t begin, size_t end,
                         fr_strbuf *out, fr_error *err)
{
    if (!s->values)
        return fr_error_set(err, FR_ERR_USAGE, "sweep: nothing computed yet");
    if (end > s->n_points)
        end = s->n_points;
    if (begin < end && (begin < s->block_begin || end > s->block_end))
        return fr_error_set(err, FR_ERR_USAGE,
                            "sweep: points %zu..%zu were not computed (only %zu..%zu)", begin,
                            end - 1, s->block_begin, s->block_end);
    header(s, format, out);
    for (size_t p = begin; p < end; p++) {
        row(s, format, p, out);
        fr_strbuf_append(out, format == FR_SWEEP_JSON && p + 1 < end ? ",\n" : "\n");
    }
    if (format == FR_SWEEP_JSON)
        fr_strbuf_appendf(out, "%s\n", fr_sweep_json_footer);
    return out->failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory") : FR_OK;
}
