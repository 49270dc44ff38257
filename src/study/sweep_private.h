/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweep internals shared by src/study/sweep*.c (not part of the public API). */
#ifndef FLATRIDE_SWEEP_PRIVATE_H
#define FLATRIDE_SWEEP_PRIVATE_H

#include "flatride/figures.h"
#include "flatride/hash.h"
#include "flatride/quantity.h"
#include "flatride/sweep.h"
#include "flatride/vehicle.h"

typedef struct fr_sweep_axis {
    char key[96];               /* resolved "section.key" (the first of a bare key's targets) */
    char set_key[96];           /* the key as the user wrote it: what each point's --set names */
    char unit_text[32];         /* unit written in the spec, "" for a bare number */
    fr_unit_kind kind;
    const fr_unit *display_unit;
    size_t n;
    double *values;             /* in the spec's unit: the numbers each --set writes */
    double *si;                 /* the same in SI */
    const fr_unit *written_unit; /* the unit the reader finds in "value unit_text" (NULL: none) */
    size_t n_targets;           /* keys one --set of set_key lands on (a bare key: several) */
    bool has_vehicle_value;
    double vehicle_si;
} fr_sweep_axis;

typedef struct fr_sweep_metric {
    char name[96];
    const fr_figure_def *item;
    const fr_quantity *q;       /* what the metric is: its display unit comes from here */
    char unit[32];
    char description[256];
    double vehicle_value;
} fr_sweep_metric;

struct fr_sweep {
    fr_vehicle *base;
    fr_sweep_axis axes[FR_SWEEP_MAX_AXES];
    size_t n_axes;
    fr_sweep_metric metrics[FR_SWEEP_MAX_METRICS];
    size_t n_metrics;
    size_t n_points;            /* product of the axes' counts (0 before the first axis) */
    /* The block of points computed (a shard's own, or all): memory follows the block, so a
     * shard of a huge grid holds only its points. */
    size_t block_begin, block_end;
    double *values;             /* (block_end - block_begin) x n_metrics, NaN until computed
                                 * or in a gap */
    char **notes;               /* per point of the block, NULL when not a gap */
    char vehicle_sha256[FR_SHA256_HEX]; /* of the base vehicle as an INI file (--set applied) */
    fr_strbuf overrides;        /* the --set words as a JSON array, "[]" when none */
};

/* ---- the line format shared by the writer (sweep_write.c) and merge (sweep_merge.c) ---- */
extern const char fr_sweep_csv_study_prefix[]; /* CSV line 1: "# flatride sweep " + study */
extern const char fr_sweep_json_prefix[];      /* JSON line 1: "{\"sweep\": " + study ... */
extern const char fr_sweep_json_points[];      /* ... + ", \"points\": [" */
extern const char fr_sweep_json_footer[];      /* the JSON's last line: "]}" */

/* CSV line 2, the column names. */
void fr_sweep_csv_columns(const char *const *keys, const char *const *key_units, size_t n_axes,
                          const char *const *metrics, const char *const *metric_units,
                          size_t n_metrics, fr_strbuf *out);
/* One point's line as the writer writes it, without its end (and a JSON line's comma);
 * non-finite numbers are gaps, note NULL when the point is not a gap. */
void fr_sweep_row_text(fr_sweep_format format, size_t point, const double *x, size_t n_axes,
                       const double *metrics, size_t n_metrics, const char *note,
                       fr_strbuf *out);

/* Parse one axis spec into ax (values allocated); the key is resolved against v. */
fr_status fr_sweep_parse_axis(const fr_vehicle *v, const char *spec, fr_sweep_axis *ax,
                              fr_error *err);
void fr_sweep_axis_free(fr_sweep_axis *ax);


#endif
