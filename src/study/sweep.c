/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sweep: axes and metrics, every point computed through --set and the catalogue's data
 * exports (never drawn). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/dataset.h"
#include "flatride/hash.h"
#include "flatride/numfmt.h"
#include "flatride/pipeline.h"
#include "flatride/worker.h"
#include "sweep_private.h"

fr_sweep *fr_sweep_create(const fr_vehicle *base, fr_error *err)
{
    fr_sweep *s = calloc(1, sizeof *s);
    if (s)
        s->base = fr_vehicle_clone(base);
    fr_strbuf ini = {0};
    if (s && s->base) {
        fr_error e = {0};
        if (fr_vehicle_write_ini(s->base, &ini, &e) == FR_OK && !ini.failed)
            fr_sha256_hex(ini.data, ini.len, s->vehicle_sha256);
        fr_strbuf_append(&s->overrides, "[]");
    }
    bool ok = s && s->base && s->vehicle_sha256[0] && !s->overrides.failed;
    fr_strbuf_free(&ini);
    if (!ok) {
        fr_sweep_destroy(s);
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    return s;
}

fr_status fr_sweep_set_overrides(fr_sweep *s, const char *const *sets, size_t n_sets,
                                 fr_error *err)
{
    fr_strbuf_reset(&s->overrides);
    fr_strbuf_append_char(&s->overrides, '[');
    for (size_t i = 0; i < n_sets; i++) {
        if (i)
            fr_strbuf_append(&s->overrides, ", ");
        fr_strbuf_append_json_string(&s->overrides, sets[i]);
    }
    fr_strbuf_append_char(&s->overrides, ']');
    return s->overrides.failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory") : FR_OK;
}

static void free_block(fr_sweep *s)
{
    if (s->notes)
        for (size_t p = s->block_begin; p < s->block_end; p++)
            free(s->notes[p - s->block_begin]);
    free(s->notes);
    free(s->values);
    s->notes = NULL;
    s->values = NULL;
    s->block_begin = s->block_end = 0;
}

void fr_sweep_destroy(fr_sweep *s)
{
    if (!s)
        return;
    for (size_t i = 0; i < s->n_axes; i++)
        fr_sweep_axis_free(&s->axes[i]);
    free_block(s);
    fr_strbuf_free(&s->overrides);
    fr_vehicle_destroy(s->base);
    free(s);
}

fr_status fr_sweep_add_axis(fr_sweep *s, const char *spec, fr_error *err)
{
    if (s->values)
        return fr_error_set(err, FR_ERR_USAGE, "sweep: axes are added before running");
    if (s->n_axes == FR_SWEEP_MAX_AXES)
        return fr_error_set(err, FR_ERR_USAGE, "sweep: at most %d keys (a grid of two)",
                            FR_SWEEP_MAX_AXES);
    fr_sweep_axis ax;
    if (fr_sweep_parse_axis(s->base, spec, &ax, err) != FR_OK)
        return err->status;
    for (size_t i = 0; i < s->n_axes; i++) {
        if (strcmp(s->axes[i].key, ax.key) == 0) {
            fr_sweep_axis_free(&ax);
            return fr_error_set(err, FR_ERR_USAGE, "sweep: %s is swept twice", s->axes[i].key);
        }
    }
    size_t total = s->n_axes ? s->n_points * ax.n : ax.n;
    if (total > FR_SWEEP_MAX_POINTS) {
        fr_error_set(err, FR_ERR_USAGE,
                     "sweep: %zu x %zu = %zu points exceed %d (sweep separate ranges and chart "
                     "them apart)",
                     s->n_points, ax.n, total, FR_SWEEP_MAX_POINTS);
        fr_sweep_axis_free(&ax);
        return FR_ERR_USAGE;
    }
    s->axes[s->n_axes++] = ax;
    s->n_points = total;
    return FR_OK;
}

/* Data of one item for vehicle v, never drawn. NULL with err when it does not apply. */
static fr_dataset *item_data(const fr_figure_def *def, const fr_vehicle *v, fr_error *err)
{
    fr_item_request req = {.def = def, .vehicle = v, .scalars_only = true};
    fr_dataset *data = NULL;
    if (fr_item_produce(NULL, &req, NULL, &data, NULL, NULL, NULL, err) != FR_OK)
        return NULL;
    return data;
}

/* Tables first: they are cheaper, and hold the course's named results. */
static const fr_figure_def *catalogue_in_search_order(size_t i)
{
    size_t n = fr_catalogue_count(), seen = 0;
    for (int pass = 0; pass < 2; pass++)
        for (size_t j = 0; j < n; j++) {
            const fr_figure_def *d = fr_catalogue_at(j);
            if ((d->kind == FR_ITEM_TABLE) == (pass == 0) && seen++ == i)
                return d;
        }
    return NULL;
}

static bool take_scalar(const fr_dataset *data, const char *name, fr_sweep_metric *m)
{
    for (size_t k = 0; k < fr_dataset_scalar_count(data); k++) {
        fr_scalar_view sv = fr_dataset_scalar_at(data, k);
        if (strcmp(sv.key, name) != 0)
            continue;
        m->q = sv.q;
        snprintf(m->unit, sizeof m->unit, "%s", sv.unit);
        snprintf(m->description, sizeof m->description, "%s", sv.description);
        m->vehicle_value = sv.value;
        return true;
    }
    return false;
}

fr_status fr_sweep_add_metric(fr_sweep *s, const char *name, fr_error *err)
{
    if (s->values)
        return fr_error_set(err, FR_ERR_USAGE, "sweep: metrics are added before running");
    if (s->n_metrics == FR_SWEEP_MAX_METRICS)
        return fr_error_set(err, FR_ERR_USAGE, "sweep: at most %d metrics",
                            FR_SWEEP_MAX_METRICS);
    fr_sweep_metric m = {0};
    const char *dot = strchr(name, '.');
    const char *key = dot ? dot + 1 : name;
    if (!key[0] || strlen(key) >= sizeof m.name)
        return fr_error_set(err, FR_ERR_USAGE, "--metric: '%s' is not a metric name", name);
    snprintf(m.name, sizeof m.name, "%s", key);
    for (size_t i = 0; i < s->n_metrics; i++)
        if (strcmp(s->metrics[i].name, m.name) == 0)
            return fr_error_set(err, FR_ERR_USAGE, "--metric: %s is given twice", m.name);
    if (dot) {
        char item[64];
        snprintf(item, sizeof item, "%.*s", (int)(dot - name), name);
        const fr_figure_def *def = fr_catalogue_find(item);
        if (!def)
            return fr_error_set(err, FR_ERR_USAGE,
                                "--metric: no figure or table '%s' (see flatride list)", item);
        fr_error e = {0};
        fr_dataset *data = item_data(def, s->base, &e);
        if (!data)
            return fr_error_set(err, FR_ERR_USAGE, "--metric %s: %s", name, e.message);
        bool found = take_scalar(data, m.name, &m);
        fr_dataset_destroy(data);
        if (!found)
            return fr_error_set(err, FR_ERR_USAGE,
                                "--metric: '%s' exports no scalar '%s' (see flatride sweep "
                                "--metrics)",
                                item, m.name);
        m.item = def;
    } else {
        for (size_t i = 0; !m.item; i++) {
            const fr_figure_def *def = catalogue_in_search_order(i);
            if (!def)
                return fr_error_set(err, FR_ERR_USAGE,
                                    "--metric: no item exports '%s' for vehicle '%s' (see "
                                    "flatride sweep --metrics -v VEHICLE)",
                                    name, fr_vehicle_name(s->base));
            fr_error e = {0};
            fr_dataset *data = item_data(def, s->base, &e);
            if (data && take_scalar(data, m.name, &m))
                m.item = def;
            fr_dataset_destroy(data);
        }
    }
    s->metrics[s->n_metrics++] = m;
    return FR_OK;
}

size_t fr_sweep_point_count(const fr_sweep *s)
{
    return s->n_axes ? s->n_points : 0;
}

void fr_sweep_shard_range(size_t points, unsigned k, unsigned n, size_t *begin, size_t *end)
{
    if (n == 0 || k == 0 || k > n) {
        *begin = *end = 0;
        return;
    }
    /* 128-bit-free: points <= FR_SWEEP_MAX_POINTS and n <= 2^32 fit 64 bits */
    *begin = (size_t)((unsigned long long)points * (k - 1) / n);
    *end = (size_t)((unsigned long long)points * k / n);
}

/* Room for points [begin, end) only; a run of another block replaces the one before. */
static fr_status allocate(fr_sweep *s, size_t begin, size_t end, fr_error *err)
{
    if (s->n_axes == 0 || s->n_metrics == 0)
        return fr_error_set(err, FR_ERR_USAGE, "sweep needs a KEY=RANGE and a --metric");
    if (s->values && s->block_begin == begin && s->block_end == end)
        return FR_OK;
    free_block(s);
    size_t n = end - begin, nv = n * s->n_metrics;
    s->values = malloc((nv ? nv : 1) * sizeof *s->values);
    s->notes = calloc(n ? n : 1, sizeof *s->notes);
    if (!s->values || !s->notes) {
        free_block(s);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    s->block_begin = begin;
    s->block_end = end;
    for (size_t i = 0; i < nv; i++)
        s->values[i] = NAN;
    return FR_OK;
}

/* One line: newlines of a nested message become blanks. */
static char *note_dup(const char *text)
{
    size_t n = strlen(text);
    char *d = malloc(n + 1);
    if (!d)
        return NULL;
    for (size_t i = 0; i <= n; i++)
        d[i] = text[i] == '\n' || text[i] == '\r' ? ' ' : text[i];
    return d;
}

static const char *scalar_description(const fr_dataset *data, const char *key)
{
    for (size_t i = 0; i < fr_dataset_scalar_count(data); i++) {
        fr_scalar_view v = fr_dataset_scalar_at(data, i);
        if (strcmp(v.key, key) == 0 && v.description && v.description[0])
            return v.description;
    }
    return "no finite value at this point";
}

/* The text of axis a's value at point p as --set reads it: "value unit" (the unit may be
 * empty); *i_out gets the value's index on the axis. */
static void axis_text(const fr_sweep *s, size_t p, size_t a, size_t *i_out, char *buf,
                      size_t buf_size)
{
    size_t rest = p;
    for (size_t b = 0; b < a; b++)
        rest /= s->axes[b].n;
    *i_out = rest % s->axes[a].n;
    snprintf(buf, buf_size, "%.17g %s", s->axes[a].values[*i_out], s->axes[a].unit_text);
}

/* Whether every axis can be set on the previous point's vehicle: one target per key (a bare
 * key's targets depend on what the vehicle has). */
static bool axes_set_in_place(const fr_sweep *s)
{
    for (size_t a = 0; a < s->n_axes; a++)
        if (s->axes[a].n_targets != 1)
            return false;
    return true;
}

/* Apply every axis of point p to v. In place (fr_vehicle_set_si on the previous point's
 * vehicle, which every point sets the same keys of, in the same order, so the result does
 * not depend on the points before): on failure v is spoilt and *v_io is destroyed and set to
 * NULL. Otherwise a copy of the base vehicle with each --set applied, as a user's run. */
static fr_status point_vehicle(const fr_sweep *s, size_t p, bool in_place, fr_vehicle **v_io,
                               fr_error *err)
{
    if (!*v_io && !(*v_io = fr_vehicle_clone(s->base)))
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    for (size_t a = 0; a < s->n_axes; a++) {
        const fr_sweep_axis *ax = &s->axes[a];
        size_t i;
        char value[160];
        axis_text(s, p, a, &i, value, sizeof value);
        fr_status st;
        if (in_place) {
            st = fr_vehicle_set_si(*v_io, ax->set_key, ax->si[i], ax->written_unit, value, err);
        } else {
            char set[256];
            snprintf(set, sizeof set, "%s=%s", ax->set_key, value);
            st = fr_vehicle_set(*v_io, set, err);
        }
        if (st != FR_OK) {
            fr_vehicle_destroy(*v_io);
            *v_io = NULL;
            return st;
        }
    }
    return FR_OK;
}

/* Point p of the block starting at begin: its values and its note (each point writes only its
 * own slots, so points may run on any thread in any order). FR_ERR_NOMEM only: any other
 * failure is the point's gap. */
static fr_status run_point(fr_sweep *s, size_t begin, size_t p, bool in_place,
                           fr_vehicle **work, fr_error *err)
{
    fr_error e = {0};
    if (!in_place) {
        fr_vehicle_destroy(*work);
        *work = NULL;
    }
    point_vehicle(s, p, in_place, work, &e);
    const fr_vehicle *v = *work;
    if (!v && e.status == FR_ERR_NOMEM)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    /* every item once per point, however many of its scalars are metrics */
    for (size_t m = 0; v && m < s->n_metrics; m++) {
        bool done = false;
        for (size_t j = 0; j < m; j++)
            done = done || s->metrics[j].item == s->metrics[m].item;
        if (done)
            continue;
        fr_dataset *data = item_data(s->metrics[m].item, v, &e);
        if (!data)
            break;
        for (size_t k = m; k < s->n_metrics; k++) {
            if (s->metrics[k].item != s->metrics[m].item)
                continue;
            double x;
            if (fr_dataset_scalar_find_key(data, s->metrics[k].name, &x)) {
                s->values[(p - begin) * s->n_metrics + k] = x;
                /* a null metric (unbounded, not defined here) is a gap with its reason,
                 * which the scalar's description gives */
                if (!isfinite(x) && !e.message[0])
                    fr_error_set(&e, FR_ERR_NUMERIC, "%s: %s", s->metrics[k].name,
                                 scalar_description(data, s->metrics[k].name));
            } else if (!e.message[0])
                fr_error_set(&e, FR_ERR_INPUT, "%s: no %s at this point",
                             s->metrics[k].item->name, s->metrics[k].name);
        }
        fr_dataset_destroy(data);
    }
    char **note = &s->notes[p - begin];
    free(*note);
    *note = NULL;
    if (e.status != FR_OK) {
        const char *msg = e.message;
        if (strncmp(msg, "--set: ", 7) == 0)
            msg += 7;
        if (!(*note = note_dup(msg)))
            return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    return FR_OK;
}

typedef struct point_job {
    fr_sweep *s;
    size_t begin, first, end; /* the block's start; the points [first, end) of this job */
} point_job;

/* A job keeps one working vehicle for its points: set in place where the axes allow it (the
 * result does not depend on the points before, so jobs may run in any order). */
static fr_status run_point_job(void *p, fr_error *err)
{
    point_job *j = p;
    bool in_place = axes_set_in_place(j->s);
    fr_vehicle *work = NULL;
    fr_status st = FR_OK;
    for (size_t q = j->first; st == FR_OK && q < j->end; q++)
        st = run_point(j->s, j->begin, q, in_place, &work, err);
    fr_vehicle_destroy(work);
    return st;
}

fr_status fr_sweep_run(fr_sweep *s, size_t begin, size_t end, fr_error *err)
{
    return fr_sweep_run_jobs(s, begin, end, NULL, err);
}

fr_status fr_sweep_run_jobs(fr_sweep *s, size_t begin, size_t end, const fr_sweep_run_opts *opts,
                            fr_error *err)
{
    if (end > s->n_points)
        end = s->n_points;
    if (begin > end)
        begin = end;
    if (allocate(s, begin, end, err) != FR_OK)
        return err->status;
    size_t n_jobs = opts && opts->n_jobs > 1 ? opts->n_jobs : 1;
    /* Small jobs keep the threads evenly busy and the progress fine-grained. */
    const size_t points_per_job = 4;
    size_t total = end - begin;
    fr_worker *w = NULL;
    if (n_jobs > 1 && total > points_per_job &&
        !(w = fr_worker_start_threads(n_jobs, 2 * n_jobs, err)))
        return err->status;
    for (size_t p = begin; p < end;) {
        size_t stop = end - p > points_per_job ? p + points_per_job : end;
        if (w) {
            point_job *j = malloc(sizeof *j);
            if (!j) {
                fr_worker_finish(w, err);
                return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
            }
            *j = (point_job){.s = s, .begin = begin, .first = p, .end = stop};
            fr_worker_submit(w, run_point_job, free, j); /* blocks while the queue is full */
            if (fr_worker_status(w, err) != FR_OK)
                break;
        } else {
            point_job j = {.s = s, .begin = begin, .first = p, .end = stop};
            if (run_point_job(&j, err) != FR_OK)
                return err->status;
        }
        p = stop;
        if (opts && opts->progress)
            opts->progress(opts->progress_ctx, p - begin, total);
    }
    return w ? fr_worker_finish(w, err) : FR_OK;
}

size_t fr_sweep_axis_count(const fr_sweep *s)
{
    return s->n_axes;
}

fr_sweep_axis_view fr_sweep_axis_at(const fr_sweep *s, size_t i)
{
    const fr_sweep_axis *a = &s->axes[i];
    return (fr_sweep_axis_view){.key = a->key, .kind = a->kind, .display_unit = a->display_unit,
                                .n = a->n, .si_values = a->si,
                                .has_vehicle_value = a->has_vehicle_value,
                                .vehicle_si_value = a->vehicle_si};
}

size_t fr_sweep_metric_count(const fr_sweep *s)
{
    return s->n_metrics;
}

fr_sweep_metric_view fr_sweep_metric_at(const fr_sweep *s, size_t i)
{
    const fr_sweep_metric *m = &s->metrics[i];
    return (fr_sweep_metric_view){.name = m->name, .item = m->item->name, .unit = m->unit,
                                  .description = m->description,
                                  .vehicle_value = m->vehicle_value};
}

double fr_sweep_value(const fr_sweep *s, size_t point, size_t metric)
{
    if (!s->values || point < s->block_begin || point >= s->block_end ||
        metric >= s->n_metrics)
        return NAN;
    return s->values[(point - s->block_begin) * s->n_metrics + metric];
}

const char *fr_sweep_note(const fr_sweep *s, size_t point)
{
    return s->notes && point >= s->block_begin && point < s->block_end
               ? s->notes[point - s->block_begin]
               : NULL;
}

void fr_sweep_point_text(const fr_sweep *s, size_t point, char *buf, size_t buf_size)
{
    size_t used = 0, rest = point;
    buf[0] = '\0';
    for (size_t a = 0; a < s->n_axes && used < buf_size; a++) {
        const fr_sweep_axis *ax = &s->axes[a];
        char num[64];
        fr_fmt_sig(ax->values[rest % ax->n], 6, num, sizeof num);
        used += (size_t)snprintf(buf + used, buf_size - used, "%s%s=%s%s%s", a ? ", " : "",
                                 ax->set_key, num, ax->unit_text[0] ? " " : "", ax->unit_text);
        rest /= ax->n;
    }
}

size_t fr_sweep_gap_count(const fr_sweep *s)
{
    size_t n = 0;
    for (size_t p = s->block_begin; s->notes && p < s->block_end; p++)
        n += s->notes[p - s->block_begin] != NULL;
    return n;
}

fr_status fr_sweep_list_metrics(const fr_vehicle *v, fr_strbuf *out, fr_error *err)
{
    (void)err;
    fr_strbuf seen = {0};
    fr_strbuf_append_char(&seen, '\n');
    for (size_t i = 0;; i++) {
        const fr_figure_def *def = catalogue_in_search_order(i);
        if (!def)
            break;
        fr_error e = {0};
        fr_dataset *data = item_data(def, v, &e);
        if (!data)
            continue;
        for (size_t k = 0; k < fr_dataset_scalar_count(data); k++) {
            fr_scalar_view sv = fr_dataset_scalar_at(data, k);
            char probe[128];
            snprintf(probe, sizeof probe, "\n%s\n", sv.key);
            bool dup = strstr(fr_strbuf_cstr(&seen), probe) != NULL;
            char name[160];
            if (dup)
                snprintf(name, sizeof name, "%s.%s", def->name, sv.key);
            else
                snprintf(name, sizeof name, "%s", sv.key);
            if (!dup)
                fr_strbuf_appendf(&seen, "%s\n", sv.key);
            fr_strbuf_appendf(out, "%-44s %-9s %-17s %s\n", name, sv.unit[0] ? sv.unit : "1",
                              def->name, sv.description);
        }
        fr_dataset_destroy(data);
    }
    fr_strbuf_free(&seen);
    return FR_OK;
}
