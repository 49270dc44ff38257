/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/sweep.h - a parameter study: one or two vehicle keys varied over a range, scalar
 * results of catalogue items (the "metrics") computed at every point. Data only: a sweep never
 * draws, so it needs no renderer and no GL context; fr_sweep_chart() describes its chart.
 *
 * Usage:
 *     fr_sweep *s = fr_sweep_create(vehicle, &err);          // vehicle: --set already applied
 *     fr_sweep_add_axis(s, "front.ride_rate=20..40kN/m:21", &err);
 *     fr_sweep_add_metric(s, "pitch_freq_hz", &err);         // or "bounce-pitch.pitch_freq_hz"
 *     fr_sweep_run(s, 0, fr_sweep_point_count(s), &err);     // or one shard's range
 *     fr_sweep_write(s, FR_SWEEP_CSV, 0, fr_sweep_point_count(s), &sb, &err);
 *     fr_sweep_destroy(s);
 *
 * Axis spec: KEY=FROM..TO[unit][:N | /STEP][unit] (N points including both ends, default 21;
 * or a STEP in the same unit) or KEY=A,B,C[unit]. KEY is anything `--set` takes ("ride_rate"
 * goes wherever the vehicle has it); each point's value is applied through fr_vehicle_set as
 * "KEY=VALUE unit", so a sweep has exactly the validation of --set. Only numeric keys sweep.
 *
 * Points: the first axis varies fastest; point p has axis indices (p % n1, p / n1).
 * A point that the vehicle or a model refuses (a value out of range, a model that does not
 * apply) is a gap: its metrics are NaN and its note says why, in one line.
 *
 * Output (fr_sweep_write) is one header, one line per point, one footer, so that the lines of
 * shards (fr_sweep_shard_range) merge back into exactly the unsharded bytes (fr_sweep_merge).
 * The header holds the study, one JSON object that says what makes points part of it: the
 * flatride version, the vehicle (name, title, --set words, sha256 of its INI text with the
 * overrides applied), n_points, each key (SI unit, display unit, n, first, last and the
 * sha256 of its values) and each metric (name, item, unit):
 *   CSV:  "# flatride sweep {STUDY}", then "point [of N],front.ride_rate [N/m],
 *         pitch_freq_hz [Hz],...,note", then one row per point, SI values printed to read
 *         back exactly, gaps as empty cells;
 *   JSON: {"sweep": {STUDY}, "points": [
 *          {"point": 0, "x": [20000], "metrics": [1.46, 1.16], "note": null},
 *          ...]}
 */
#ifndef FLATRIDE_SWEEP_H
#define FLATRIDE_SWEEP_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/status.h"
#include "flatride/strbuf.h"
#include "flatride/units.h"

typedef struct fr_vehicle fr_vehicle;
typedef struct fr_chart fr_chart;
typedef struct fr_sweep fr_sweep;

enum {
    FR_SWEEP_MAX_AXES = 2,
    FR_SWEEP_MAX_METRICS = 8,
    FR_SWEEP_MAX_POINTS = 10000000,  /* a grid beyond this is a typo, or a job for shards */
    FR_SWEEP_DEFAULT_POINTS = 21
};

typedef enum fr_sweep_format { FR_SWEEP_CSV, FR_SWEEP_JSON } fr_sweep_format;

/* A sweep of a copy of `base` (the caller keeps base). NULL only when out of memory. */
fr_sweep *fr_sweep_create(const fr_vehicle *base, fr_error *err);
void fr_sweep_destroy(fr_sweep *s); /* NULL is a no-op */

/* Add an axis (at most two). FR_ERR_USAGE for a malformed spec, FR_ERR_INPUT (the message of
 * --set) when the key is unknown, not numeric, or its unit is wrong. */
fr_status fr_sweep_add_axis(fr_sweep *s, const char *spec, fr_error *err);

/* Add a metric: a scalar that `flatride data ITEM` exports, by its key ("pitch_freq_hz": the
 * first table, then figure, of the catalogue that exports it for this vehicle) or qualified
 * ("olley-criteria.pitch_freq_hz"). FR_ERR_USAGE when no applicable item exports it. */
fr_status fr_sweep_add_metric(fr_sweep *s, const char *name, fr_error *err);

/* Points of the whole sweep (product of the axes' counts). */
size_t fr_sweep_point_count(const fr_sweep *s);

/* Points [begin, end) of shard k (1-based) of n: contiguous blocks, sizes differing by at most
 * one, in point order; their union over k = 1..n is every point exactly once. */
void fr_sweep_shard_range(size_t points, unsigned k, unsigned n, size_t *begin, size_t *end);

/* Compute points [begin, end); memory is taken for that block only (a shard of a huge grid
 * holds its own points), and values of points outside it read as NaN. A run of another block
 * replaces the one before. Gaps are not errors; FR_ERR_NOMEM only. */
fr_status fr_sweep_run(fr_sweep *s, size_t begin, size_t end, fr_error *err);

/* How a run is spread and reported: n_jobs threads (0 or 1: this thread alone; at most 8)
 * compute points, each into its own slots, so the results are the same bytes for any count;
 * progress (NULL: none) is called on the calling thread with the points handed out so far. */
typedef struct fr_sweep_run_opts {
    size_t n_jobs;
    void (*progress)(void *ctx, size_t done, size_t total);
    void *progress_ctx;
} fr_sweep_run_opts;
fr_status fr_sweep_run_jobs(fr_sweep *s, size_t begin, size_t end, const fr_sweep_run_opts *opts,
                            fr_error *err);

/* ---- results (valid after fr_sweep_run for its points) ---- */
size_t fr_sweep_axis_count(const fr_sweep *s);
typedef struct fr_sweep_axis_view {
    const char *key;             /* "front.ride_rate" */
    fr_unit_kind kind;
    const fr_unit *display_unit; /* the unit the vehicle writes this key in (NULL: bare ratio) */
    size_t n;
    const double *si_values;     /* n values, SI */
    bool has_vehicle_value;
    double vehicle_si_value;     /* the base vehicle's own value */
} fr_sweep_axis_view;
fr_sweep_axis_view fr_sweep_axis_at(const fr_sweep *s, size_t i);

size_t fr_sweep_metric_count(const fr_sweep *s);
typedef struct fr_sweep_metric_view {
    const char *name;            /* the scalar key, "pitch_freq_hz" */
    const char *item;            /* the catalogue item it comes from, "bounce-pitch" */
    const char *unit;            /* SI unit string of the scalar ("Hz", "m", "1") */
    const char *description;
    double vehicle_value;        /* the base vehicle's value */
} fr_sweep_metric_view;
fr_sweep_metric_view fr_sweep_metric_at(const fr_sweep *s, size_t i);

/* Metric m at point p: NaN in a gap. */
double fr_sweep_value(const fr_sweep *s, size_t point, size_t metric);
/* Why point p is a gap; NULL when it is not. */
const char *fr_sweep_note(const fr_sweep *s, size_t point);
/* Point p as the overrides that make it: "front.ride_rate=20 kN/m, rear.ride_rate=30 kN/m". */
void fr_sweep_point_text(const fr_sweep *s, size_t point, char *buf, size_t buf_size);
/* Gaps among the points computed so far. */
size_t fr_sweep_gap_count(const fr_sweep *s);

/* The --set words the base vehicle was given, recorded in the output's study header (the
 * vehicle's content hash covers their effect; the words name it). Default: none. */
fr_status fr_sweep_set_overrides(fr_sweep *s, const char *const *sets, size_t n_sets,
                                 fr_error *err);

/* Points [begin, end) as CSV or JSON (see above); header and footer always. The points must
 * lie in the block the last fr_sweep_run computed (FR_ERR_USAGE otherwise). */
fr_status fr_sweep_write(const fr_sweep *s, fr_sweep_format format, size_t begin, size_t end,
                         fr_strbuf *out, fr_error *err);

/* Merge the outputs of shards (any order, each a whole file's text) into the unsharded
 * output, appended to `out` only when the merge succeeds: the study headers must agree
 * (else the message names the first member that differs), every point appear once, and every
 * line be one that fr_sweep_write could have written. `names` label the inputs in messages
 * ("part2.csv:7: ..."). The format is recognised from the text. FR_ERR_INPUT for any input
 * that is refused, FR_ERR_USAGE for no input, FR_ERR_NOMEM. */
fr_status fr_sweep_merge(const char *const *texts, const size_t *lens, const char *const *names,
                         size_t n_inputs, fr_strbuf *out, fr_error *err);

/* The same merge over inputs loaded one at a time (twice each: a pass that checks every line
 * and notes each input's block of points, then a pass that writes the blocks in point order),
 * so that memory is one input plus 24 bytes per input, for any number of shards. */
typedef struct fr_sweep_merge_io {
    void *ctx;
    /* Input i's whole text, valid until release(ctx, i) (release may be NULL). */
    fr_status (*load)(void *ctx, size_t i, const char **text, size_t *len, fr_error *err);
    void (*release)(void *ctx, size_t i);
    /* Append merged bytes to the output. Called only after every input passed the first pass. */
    fr_status (*write)(void *ctx, const char *bytes, size_t n_bytes, fr_error *err);
} fr_sweep_merge_io;
fr_status fr_sweep_merge_stream(size_t n_inputs, const char *const *names,
                                const fr_sweep_merge_io *io, fr_error *err);

/* The chart: first axis on x in the vehicle's unit for that key, metrics on y in the vehicle's
 * unit system (a second y axis for a second unit; more than two units is FR_ERR_USAGE), one
 * curve per metric (and per value of the second axis), the vehicle's own value marked where
 * the study reaches it (it never widens the axes). Beyond fr_sweep_chart_check's limits
 * FR_ERR_USAGE. Caller destroys the chart. */
fr_status fr_sweep_chart(const fr_sweep *s, int width_lpx, int height_lpx, double scale,
                         fr_chart **chart_out, fr_error *err);

/* Whether fr_sweep_chart can draw this sweep with curves that can be told apart: a grid has
 * at most FR_PALETTE_SIZE values of its second key (one colour each) and 4 metrics (one line
 * style each); FR_ERR_USAGE with the limit otherwise. Usable before the sweep is run. */
fr_status fr_sweep_chart_check(const fr_sweep *s, fr_error *err);

/* A heat map of one metric over a grid of two keys (FR_ERR_USAGE otherwise): cells coloured
 * by the metric (viridis; gaps blank), the vehicle's own point marked when it lies inside the
 * grid (the axes span the grid only), a colour scale below. */
fr_status fr_sweep_chart_map(const fr_sweep *s, int width_lpx, int height_lpx, double scale,
                             fr_chart **chart_out, fr_error *err);

/* The metrics this vehicle offers: every scalar of every applicable catalogue item, as lines
 * "NAME  UNIT  ITEM  description" (the first item for a name; later items' copies qualified
 * as ITEM.NAME). */
fr_status fr_sweep_list_metrics(const fr_vehicle *v, fr_strbuf *out, fr_error *err);

#endif
