/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweep output, CSV and JSON, as header line + one line per point + footer, and the merge of
 * shards' outputs back into the unsharded bytes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/dataset.h"
#include "flatride/numfmt.h"
#include "flatride/vehicle.h"
#include "sweep_private.h"

static const char csv_first[] = "point [of ";
static const char json_first[] = "{\"sweep\": ";
static const char json_row[] = "{\"point\": ";
static const char json_footer[] = "]}";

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

static void csv_header(const fr_sweep *s, fr_strbuf *out)
{
    fr_strbuf_appendf(out, "%s%zu]", csv_first, s->n_points);
    for (size_t a = 0; a < s->n_axes; a++) {
        fr_strbuf_append_char(out, ',');
        fr_csv_header(out, s->axes[a].key, axis_si_unit(&s->axes[a]));
    }
    for (size_t m = 0; m < s->n_metrics; m++) {
        fr_strbuf_append_char(out, ',');
        fr_csv_header(out, s->metrics[m].name, s->metrics[m].unit);
    }
    fr_strbuf_append(out, ",note\n");
}

static double axis_si_at(const fr_sweep *s, size_t a, size_t p)
{
    size_t rest = p;
    for (size_t i = 0; i < a; i++)
        rest /= s->axes[i].n;
    return s->axes[a].si[rest % s->axes[a].n];
}

static void csv_row(const fr_sweep *s, size_t p, fr_strbuf *out)
{
    fr_strbuf_appendf(out, "%zu", p);
    for (size_t a = 0; a < s->n_axes; a++) {
        fr_strbuf_append_char(out, ',');
        number(out, axis_si_at(s, a, p), "");
    }
    for (size_t m = 0; m < s->n_metrics; m++) {
        fr_strbuf_append_char(out, ',');
        number(out, s->values[p * s->n_metrics + m], "");
    }
    fr_strbuf_append_char(out, ',');
    if (s->notes[p])
        fr_csv_field(out, s->notes[p]);
    fr_strbuf_append_char(out, '\n');
}

/* The whole sweep description on one line, so that shards agree on it byte for byte. */
static void json_header(const fr_sweep *s, fr_strbuf *out)
{
    fr_strbuf_append(out, json_first);
    fr_strbuf_append(out, "{\"vehicle\": ");
    fr_strbuf_append_json_string(out, fr_vehicle_name(s->base));
    fr_strbuf_append(out, ", \"title\": ");
    fr_strbuf_append_json_string(out, fr_vehicle_title(s->base));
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
        fr_strbuf_append(out, ", \"values\": [");
        for (size_t i = 0; i < ax->n; i++) {
            if (i)
                fr_strbuf_append(out, ", ");
            number(out, ax->si[i], "null");
        }
        fr_strbuf_append(out, "]}");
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
    fr_strbuf_append(out, "]}, \"points\": [\n");
}

static void json_row_line(const fr_sweep *s, size_t p, fr_strbuf *out)
{
    fr_strbuf_appendf(out, "%s%zu, \"x\": [", json_row, p);
    for (size_t a = 0; a < s->n_axes; a++) {
        if (a)
            fr_strbuf_append(out, ", ");
        number(out, axis_si_at(s, a, p), "null");
    }
    fr_strbuf_append(out, "], \"metrics\": [");
    for (size_t m = 0; m < s->n_metrics; m++) {
        if (m)
            fr_strbuf_append(out, ", ");
        number(out, s->values[p * s->n_metrics + m], "null");
    }
    fr_strbuf_append(out, "], \"note\": ");
    if (s->notes[p])
        fr_strbuf_append_json_string(out, s->notes[p]);
    else
        fr_strbuf_append(out, "null");
    fr_strbuf_append_char(out, '}');
}

fr_status fr_sweep_write(const fr_sweep *s, fr_sweep_format format, size_t begin, size_t end,
                         fr_strbuf *out, fr_error *err)
{
    if (!s->values)
        return fr_error_set(err, FR_ERR_USAGE, "sweep: nothing computed yet");
    if (end > s->n_points)
        end = s->n_points;
    if (format == FR_SWEEP_CSV) {
        csv_header(s, out);
        for (size_t p = begin; p < end; p++)
            csv_row(s, p, out);
    } else {
        json_header(s, out);
        for (size_t p = begin; p < end; p++) {
            json_row_line(s, p, out);
            fr_strbuf_append(out, p + 1 < end ? ",\n" : "\n");
        }
        fr_strbuf_appendf(out, "%s\n", json_footer);
    }
    return out->failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory") : FR_OK;
}

/* ---- merge ---- */

typedef struct row_ref {
    size_t point;
    const char *text;   /* the line without its end (and without a JSON row's comma) */
    size_t len;
    size_t input;
} row_ref;

static int by_point(const void *a, const void *b)
{
    const row_ref *x = a, *y = b;
    return x->point < y->point ? -1 : x->point > y->point;
}

static bool parse_size(const char *p, const char *end, size_t *out, const char **after)
{
    size_t v = 0;
    const char *q = p;
    while (q < end && *q >= '0' && *q <= '9') {
        if (v > (size_t)FR_SWEEP_MAX_POINTS)
            return false;
        v = v * 10 + (size_t)(*q - '0');
        q++;
    }
    if (q == p)
        return false;
    *out = v;
    if (after)
        *after = q;
    return true;
}

fr_status fr_sweep_merge(const char *const *texts, const size_t *lens, const char *const *names,
                         size_t n_inputs, fr_strbuf *out, fr_error *err)
{
    if (n_inputs == 0)
        return fr_error_set(err, FR_ERR_USAGE, "merge needs at least one shard output");
    const char *header = NULL;
    size_t header_len = 0, total = 0;
    bool json = false;
    size_t cap = 0, n_rows = 0;
    row_ref *rows = NULL;
    fr_status st = FR_OK;
    for (size_t f = 0; f < n_inputs && st == FR_OK; f++) {
        const char *t = texts[f], *end = t + lens[f];
        const char *nl = memchr(t, '\n', lens[f]);
        if (!nl) {
            st = fr_error_set(err, FR_ERR_INPUT, "%s:1: not a flatride sweep output", names[f]);
            break;
        }
        size_t hl = (size_t)(nl - t);
        bool is_json = hl >= sizeof json_first - 1 && memcmp(t, json_first, sizeof json_first - 1) == 0;
        bool is_csv = hl >= sizeof csv_first - 1 && memcmp(t, csv_first, sizeof csv_first - 1) == 0;
        if (!is_json && !is_csv) {
            st = fr_error_set(err, FR_ERR_INPUT,
                              "%s:1: not a flatride sweep output (CSV or JSON of flatride sweep)",
                              names[f]);
            break;
        }
        if (!header) {
            header = t, header_len = hl, json = is_json;
            const char *q;
            if (json) {
                q = strstr(t, "\"n_points\": ");
                if (!q || q > nl || !parse_size(q + 12, nl, &total, NULL))
                    st = fr_error_set(err, FR_ERR_INPUT, "%s:1: no n_points", names[f]);
            } else if (!parse_size(t + sizeof csv_first - 1, nl, &total, NULL)) {
                st = fr_error_set(err, FR_ERR_INPUT, "%s:1: no point count", names[f]);
            }
        } else if (hl != header_len || memcmp(t, header, hl) != 0) {
            st = fr_error_set(err, FR_ERR_INPUT,
                              "%s:1: header differs from %s's: shards of different sweeps",
                              names[f], names[0]);
        }
        int line = 1;
        bool footer = false;
        for (const char *p = nl + 1; st == FR_OK && p < end;) {
            line++;
            const char *e = memchr(p, '\n', (size_t)(end - p));
            if (!e) {
                st = fr_error_set_at(err, FR_ERR_INPUT, names[f], line,
                                     "last line has no end (a cut file?)");
                break;
            }
            size_t len = (size_t)(e - p);
            if (footer) {
                st = fr_error_set_at(err, FR_ERR_INPUT, names[f], line, "text after the end");
                break;
            }
            if (json && len == sizeof json_footer - 1 && memcmp(p, json_footer, len) == 0) {
                footer = true;
                p = e + 1;
                continue;
            }
            const char *num = json ? p + sizeof json_row - 1 : p;
            size_t point;
            const char *after;
            if ((json && (len < sizeof json_row || memcmp(p, json_row, sizeof json_row - 1))) ||
                !parse_size(num, e, &point, &after) || point >= total ||
                *after != ',') {
                st = fr_error_set_at(err, FR_ERR_INPUT, names[f], line, "not a sweep point");
                break;
            }
            if (json && len && p[len - 1] == ',')
                len--;
            if (n_rows == cap) {
                cap = cap ? 2 * cap : 1024;
                row_ref *r = realloc(rows, cap * sizeof *rows);
                if (!r) {
                    st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
                    break;
                }
                rows = r;
            }
            rows[n_rows++] = (row_ref){.point = point, .text = p, .len = len, .input = f};
            p = e + 1;
        }
        if (st == FR_OK && json && !footer)
            st = fr_error_set(err, FR_ERR_INPUT, "%s: no closing ']}' (a cut file?)", names[f]);
    }
    if (st == FR_OK) {
        qsort(rows, n_rows, sizeof *rows, by_point);
        for (size_t i = 0; i < n_rows && st == FR_OK; i++) {
            if (rows[i].point != i)
                st = rows[i].point < i
                         ? fr_error_set(err, FR_ERR_INPUT, "point %zu is in %s and in %s",
                                        rows[i].point, names[rows[i - 1].input],
                                        names[rows[i].input])
                         : fr_error_set(err, FR_ERR_INPUT,
                                        "point %zu of %zu is in no input (a shard missing?)", i,
                                        total);
        }
        if (st == FR_OK && n_rows != total)
            st = fr_error_set(err, FR_ERR_INPUT,
                              "points %zu..%zu of %zu are in no input (a shard missing?)", n_rows,
                              total - 1, total);
    }
    if (st == FR_OK) {
        fr_strbuf_append_n(out, header, header_len);
        fr_strbuf_append_char(out, '\n');
        for (size_t i = 0; i < n_rows; i++) {
            fr_strbuf_append_n(out, rows[i].text, rows[i].len);
            fr_strbuf_append(out, json && i + 1 < n_rows ? ",\n" : "\n");
        }
        if (json)
            fr_strbuf_appendf(out, "%s\n", json_footer);
        if (out->failed)
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    free(rows);
    return st;
}
