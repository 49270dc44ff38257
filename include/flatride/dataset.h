/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/dataset.h - the data export of one figure or table: scalars, series, tables, notes.
 *
 * A figure's build() fills the dataset it is given; `flatride data` writes it as JSON or CSV;
 * the report and the checksum code read it back through the accessors. All numbers are SI
 * (the unit strings say which); writers print doubles so that they read back exactly.
 *
 * Errors are sticky, like fr_strbuf: an add that fails (out of memory, a bad or duplicate key,
 * a row with the wrong number of cells) returns its status and records the first failure in the
 * dataset; later adds still work. Check fr_dataset_error() once at the end; the writers refuse
 * a failed dataset.
 *
 * Naming: scalar and note keys are snake_case [a-z0-9_], starting with a letter, ending in their
 * SI unit ("sprung_freq_exact_hz", "l_min_m", "dynamic_index" for a pure number), unique within
 * the dataset. Unit strings are SI spellings ("Hz", "m", "N/m", "m/s^2", "1" or "" for none).
 *
 * JSON (fr_dataset_write_json):
 *   {"figure": "gain", "vehicle": "course",
 *    "scalars": {"sprung_freq_exact_hz": 1.18, ...},
 *    "scalar_info": {"sprung_freq_exact_hz": {"unit": "Hz", "description": "..."}, ...},
 *    "notes": {"comfort_band": "a little uncomfortable", ...},
 *    "series": [{"id": "road_gain", "label": "road gain |zs/zr|",
 *                "x": {"id": "frequency_hz", "unit": "Hz", "label": "frequency", "values": [...]},
 *                "y": {"id": "road_gain", "unit": "1", "label": "road gain", "values": [...]}}],
 *    "tables": [{"name": "frequencies", "title": "...", "columns": [{"name": "...", "unit": "..."}],
 *                "rows": [[1.18, "sprung", ...], ...], "display": [["1.18", "sprung"], ...]}]}
 *   Non-finite numbers are written as null. Key order is insertion order.
 * CSV (fr_dataset_write_csv), RFC 4180 quoting, "\n" line ends:
 *   - with series, all sharing one x (same quantity and values): wide, headed by the stable ids
 *       "frequency_hz,road_gain,axle_gain" then one row per x;
 *   - with series of different x: long, "series,x_name,x_unit,x,y_name,y_unit,y" (series id,
 *     axis quantity ids), one row per point;
 *   - without series: each table, header row ("name [unit]") then rows (numbers exact, text as is), tables
 *     separated by one empty line;
 *   - with neither: the scalars, "key,value,unit,description".
 *   fr_dataset_write_csv_table / _scalars write one part on its own.
 *   Non-finite numbers are written as empty cells.
 * A table number's display text is "" for NaN and "infinite" / "minus infinity" for infinities:
 * no export carries the C library's "nan" or "inf".
 */
#ifndef FLATRIDE_DATASET_H
#define FLATRIDE_DATASET_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/quantity.h"
#include "flatride/status.h"
#include "flatride/strbuf.h"

typedef struct fr_dataset fr_dataset;

/* NULL only when out of memory. Names are copied. */
fr_dataset *fr_dataset_create(const char *figure_name, const char *vehicle_name);
void fr_dataset_destroy(fr_dataset *ds); /* NULL is a no-op */

const char *fr_dataset_figure(const fr_dataset *ds);
const char *fr_dataset_vehicle(const fr_dataset *ds);
/* The first failure of any add (status FR_OK when none). */
const fr_error *fr_dataset_error(const fr_dataset *ds);

/* ---- scalars: one value of a quantity, with an optional note (NULL = none) ----
 * The key is the quantity's id and the unit its SI unit (flatride/quantity.h); the note says
 * what this figure's value is (exported as "description"). */
fr_status fr_dataset_add_scalar(fr_dataset *ds, const fr_quantity *q, double value,
                                const char *note);
/* Member `index` (>= 1: the curve or speed it belongs to) of a family of q: key
 * "<stem>_<index><suffix>" ("rms_accel_2_m_per_s2"). */
fr_status fr_dataset_add_member(fr_dataset *ds, const fr_quantity *q, int index, double value,
                                const char *note);
/* A member of q named by a value rather than an index ("rms_theta_ratio_0_70_rad",
 * "iso_c_gd_n0_m3"): key must end in q's suffix (FR_ERR_USAGE otherwise); `member` tells the
 * reader which ("ISO class C"; NULL = none). */
fr_status fr_dataset_add_member_key(fr_dataset *ds, const fr_quantity *q, const char *key,
                                    const char *member, double value, const char *note);
/* A scalar whose key is composed at run time from names that are themselves quantity ids
 * ("half_front_travel_max_m"): its descriptor is the quantity with that id; a key that names
 * no quantity fails the dataset (FR_ERR_USAGE). */
fr_status fr_dataset_add_scalar_id(fr_dataset *ds, const char *id, double value,
                                   const char *note);

/* A dataset whose caller reads its scalars only (a sweep's points): a builder that asks may
 * stop after its scalars and skip formatting notes, series and tables nobody reads. What
 * is added still goes in. */
void fr_dataset_set_scalars_only(fr_dataset *ds);
bool fr_dataset_scalars_only(const fr_dataset *ds);

/* ---- notes: one text value per key (verdicts, band names, model choices) ---- */
/* What a note is to a document; the exports write every note the same way. */
typedef enum fr_note_role {
    FR_NOTE_PLAIN,   /* a verdict, a name or a sentence about the result */
    FR_NOTE_ERRATUM, /* an error of the course the figure corrects: course apparatus, which
                        the review profile leaves out */
    FR_NOTE_EXPORT,  /* about the export itself (the SI units of its numbers): a document that
                        shows display units says its own and leaves it out */
    FR_NOTE_METHOD,  /* how the result was computed (the model or solver, the time step, the
                        road generator, a constant such as g): the report's table of values
                        keeps it, a slide's bullets (what the result means) leave it out */
} fr_note_role;
/* A note of role FR_NOTE_PLAIN. */
fr_status fr_dataset_add_note(fr_dataset *ds, const char *key, const char *text);
fr_status fr_dataset_add_note_as(fr_dataset *ds, fr_note_role role, const char *key,
                                 const char *text);
/* Whether a note is a check's verdict, and which. */
typedef enum fr_note_verdict {
    FR_NOTE_NO_VERDICT, /* not a verdict (every note fr_dataset_add_note[_as] adds) */
    FR_NOTE_PASS,
    FR_NOTE_FAIL
} fr_note_verdict;
/* A note of role FR_NOTE_PLAIN that is the verdict of a check on `about`, the quantity that
 * names what is judged (the front wheel's lift-off time for its road holding): a document
 * reads the verdict and what it is about from here, never from the key or the text. */
fr_status fr_dataset_add_verdict(fr_dataset *ds, const char *key, fr_note_verdict verdict,
                                 const fr_quantity *about, const char *text);

/* ---- series: y(x), n points; arrays are copied ----
 * x and y name the quantities on the axes; label is the human legend text (it may carry
 * results: "ff/fr = 0.70 (RMS θ 0.246°)"). Exports name the series by a stable id instead:
 * y's id, with the series' number among those of the same y quantity put before the unit
 * suffix when there are several ("theta_2_rad", "road_gain_3"; fr_dataset_series_id). */
fr_status fr_dataset_add_series(fr_dataset *ds, const char *label, const fr_quantity *x,
                                const double *xv, const fr_quantity *y, const double *yv,
                                size_t n);

/* ---- tables: fixed columns, rows filled cell by cell, left to right ---- */
/* name: snake_case id (e.g. "frequencies"); title: human heading. headers/units: n_columns
 * strings each (a unit may be "" or NULL for text columns). *table_index receives its index. */
fr_status fr_dataset_add_table(fr_dataset *ds, const char *name, const char *title,
                               size_t n_columns, const char *const *headers,
                               const char *const *units, size_t *table_index);
/* The same with each column's unit its quantity's SI unit (quantities[c] NULL: a text column,
 * no unit): a table all of whose columns have quantities needs no unit strings of its own. */
fr_status fr_dataset_add_table_of(fr_dataset *ds, const char *name, const char *title,
                                  size_t n_columns, const char *const *headers,
                                  const fr_quantity *const *quantities, size_t *table_index);
/* Say what each column of table t is: quantities[c] (n_columns entries) describes column c, NULL
 * for a text column or one whose rows carry their own unit. The report takes the column's
 * display kind from it, not from the header and unit text; the exports keep writing the header
 * and unit given above. A descriptor whose SI unit is not the column's unit ("" counts as "1")
 * is refused (FR_ERR_USAGE), so that the export and the report cannot disagree. */
fr_status fr_dataset_table_set_quantities(fr_dataset *ds, size_t t,
                                          const fr_quantity *const *quantities);
/* What a column holds besides values of its quantity (fr_dataset_table_set_role). */
typedef enum fr_column_role {
    FR_COLUMN_VALUE,    /* values of the column's quantity, or text (every column at first) */
    FR_COLUMN_ROW_UNIT, /* the SI unit of the row's value, as text for the exports; what the row
                           is, the report reads from the row's quantity
                           (fr_dataset_table_row_quantity), never from this text */
    FR_COLUMN_SHOWN,    /* the figure's own formatting of the row's value ("7.02 in"): a
                           document showing its own display units leaves it out */
    FR_COLUMN_COURSE,   /* the course's own numbers: course apparatus, which the review
                           profile leaves out */
} fr_column_role;
fr_status fr_dataset_table_set_role(fr_dataset *ds, size_t t, size_t col, fr_column_role role);
/* Say what the row being filled is: the quantity of its values in a table whose rows carry
 * their own unit (an FR_COLUMN_ROW_UNIT column). The row being filled is the one the next cell
 * goes in: call it before the row's unit cell. That cell must be q's SI unit ("" counts as
 * "1"), and a row without a quantity has none ("" or "1"): otherwise FR_ERR_USAGE, so the
 * report never has to read a unit back from its text. */
fr_status fr_dataset_table_row_quantity(fr_dataset *ds, size_t t, const fr_quantity *q);
/* The title's statement of the SI units of a table whose entries each have their own (the
 * system matrices): exported as "<title>, SI: <units>"; fr_dataset_table_heading is the title
 * without it. */
fr_status fr_dataset_table_set_si_units(fr_dataset *ds, size_t t, const char *units);
/* A table that is a system matrix of M q'' + C q' + K q = input: its first column names the
 * coordinates, the other columns are the coordinates in the same order, and rotation[i] (n_columns
 * - 1 entries) says whether coordinate i is a rotation (rad) or a displacement (m), which
 * decides each entry's unit. */
typedef enum fr_table_matrix {
    FR_TABLE_NO_MATRIX,
    FR_TABLE_MASS_MATRIX,
    FR_TABLE_DAMPING_MATRIX,
    FR_TABLE_STIFFNESS_MATRIX
} fr_table_matrix;
fr_status fr_dataset_table_set_matrix(fr_dataset *ds, size_t t, fr_table_matrix matrix,
                                      const bool *rotation);
/* Append one cell to the table's current row (a new row starts after n_columns cells).
 * Numbers keep the exact value and a display text: `decimals` digits after the point. */
fr_status fr_dataset_table_number(fr_dataset *ds, size_t table_index, double value, int decimals);
/* The same with `sig` significant digits for display (fr_fmt_sig). */
fr_status fr_dataset_table_number_sig(fr_dataset *ds, size_t table_index, double value, int sig);
fr_status fr_dataset_table_text(fr_dataset *ds, size_t table_index, const char *text);

/* ---- accessors (indices in insertion order; pointers stay valid until destroy) ---- */
typedef struct fr_scalar_view {
    const fr_quantity *q;                 /* what it is (never NULL for an added scalar) */
    const char *key, *unit, *description; /* description "" when none */
    const char *member;                   /* a value-named member's text; "" when none */
    int index;                            /* family member index, 0 when none */
    double value;
} fr_scalar_view;
size_t fr_dataset_scalar_count(const fr_dataset *ds);
fr_scalar_view fr_dataset_scalar_at(const fr_dataset *ds, size_t i);
/* true and *value when the dataset has q's own value (not a member's). */
bool fr_dataset_scalar_find(const fr_dataset *ds, const fr_quantity *q, double *value);
/* true and *value when the dataset has member `index` of q (fr_dataset_add_member). */
bool fr_dataset_member_find(const fr_dataset *ds, const fr_quantity *q, int index, double *value);
/* true and *value when a scalar has this key (keys typed by users: sweep metrics). */
bool fr_dataset_scalar_find_key(const fr_dataset *ds, const char *key, double *value);

size_t fr_dataset_note_count(const fr_dataset *ds);
void fr_dataset_note_at(const fr_dataset *ds, size_t i, const char **key, const char **text);
const char *fr_dataset_note_find(const fr_dataset *ds, const char *key); /* NULL if absent */
fr_note_role fr_dataset_note_role(const fr_dataset *ds, size_t i);
/* Note i's verdict (FR_NOTE_NO_VERDICT for a note that is none, or i out of range); *about, when
 * about is not NULL, receives the quantity it judges (NULL for none). */
fr_note_verdict fr_dataset_note_verdict(const fr_dataset *ds, size_t i, const fr_quantity **about);

typedef struct fr_series_view {
    const fr_quantity *xq, *yq;
    const char *label;
    const char *x_name, *x_unit, *y_name, *y_unit;
    const double *x, *y;
    size_t n;
} fr_series_view;
size_t fr_dataset_series_count(const fr_dataset *ds);
fr_series_view fr_dataset_series_at(const fr_dataset *ds, size_t i);
/* The stable id of series i (see fr_dataset_add_series), truncated to size. */
void fr_dataset_series_id(const fr_dataset *ds, size_t i, char *buf, size_t size);
/* The number-th series (1: the first) whose y is the quantity y, counted as the stable ids
 * count them ("theta_2_rad" is number 2 of theta_rad); false (and *out left alone) if none. */
bool fr_dataset_series_find(const fr_dataset *ds, const fr_quantity *y, int number,
                            fr_series_view *out);

typedef enum fr_cell_kind { FR_CELL_EMPTY, FR_CELL_NUMBER, FR_CELL_TEXT } fr_cell_kind;
typedef struct fr_cell_view {
    fr_cell_kind kind;
    double value;        /* FR_CELL_NUMBER */
    const char *text;    /* display text: formatted number, or the text; "" when empty */
} fr_cell_view;
size_t fr_dataset_table_count(const fr_dataset *ds);
size_t fr_dataset_table_find(const fr_dataset *ds, const char *name); /* (size_t)-1 if absent */
const char *fr_dataset_table_name(const fr_dataset *ds, size_t t);
const char *fr_dataset_table_title(const fr_dataset *ds, size_t t);
size_t fr_dataset_table_columns(const fr_dataset *ds, size_t t);
const char *fr_dataset_table_header(const fr_dataset *ds, size_t t, size_t col);
const char *fr_dataset_table_unit(const fr_dataset *ds, size_t t, size_t col); /* "" if none */
/* The descriptor fr_dataset_table_set_quantities gave column col; NULL if none. */
const fr_quantity *fr_dataset_table_quantity(const fr_dataset *ds, size_t t, size_t col);
fr_column_role fr_dataset_table_role(const fr_dataset *ds, size_t t, size_t col);
/* The column with role, or (size_t)-1 when none. */
size_t fr_dataset_table_role_column(const fr_dataset *ds, size_t t, fr_column_role role);
/* The quantity fr_dataset_table_row_quantity gave row; NULL if none. */
const fr_quantity *fr_dataset_table_row_q(const fr_dataset *ds, size_t t, size_t row);
/* The title without the statement of SI units (fr_dataset_table_set_si_units). */
const char *fr_dataset_table_heading(const fr_dataset *ds, size_t t);
fr_table_matrix fr_dataset_table_matrix(const fr_dataset *ds, size_t t);
/* Whether coordinate i of a matrix table is a rotation (false for other tables). */
bool fr_dataset_table_rotation(const fr_dataset *ds, size_t t, size_t i);
/* Rows, counting a partly filled last row (its missing cells are FR_CELL_EMPTY). */
size_t fr_dataset_table_rows(const fr_dataset *ds, size_t t);
fr_cell_view fr_dataset_table_cell(const fr_dataset *ds, size_t t, size_t row, size_t col);

/* ---- writers: append to out; FR_ERR_INPUT (the dataset's own error) if it failed ---- */
fr_status fr_dataset_write_json(const fr_dataset *ds, fr_strbuf *out, fr_error *err);
fr_status fr_dataset_write_csv(const fr_dataset *ds, fr_strbuf *out, fr_error *err);
fr_status fr_dataset_write_csv_table(const fr_dataset *ds, size_t t, fr_strbuf *out,
                                     fr_error *err);
fr_status fr_dataset_write_csv_scalars(const fr_dataset *ds, fr_strbuf *out, fr_error *err);

/* ---- CSV cells, for every CSV writer (these and the sweep's) ---- */
/* s as one cell: as is, or in double quotes with quotes doubled when it holds a comma, a
 * quote or a line end (RFC 4180). */
void fr_csv_field(fr_strbuf *sb, const char *s);
/* A header cell "name [unit]" ("name" when unit is NULL or ""), quoted as one field. */
void fr_csv_header(fr_strbuf *sb, const char *name, const char *unit);

/* ---- one item for several vehicles (compare): names[i] labels ds[i] ---- */
/* {"figure": ..., "names": [...], "vehicles": [<fr_dataset_write_json of each>, ...]} */
fr_status fr_dataset_write_json_many(const fr_dataset *const *ds, const char *const *names,
                                     size_t n, fr_strbuf *out, fr_error *err);
/* Series on one shared x grid: wide, "x_id,NAME: series_id,..."; on different grids:
 * long with a first column "vehicle". Without series: the scalars as
 * "key,unit,NAME1,NAME2,...,description" (a column per vehicle), then each table once with
 * a first column "vehicle" and the rows of every vehicle. */
fr_status fr_dataset_write_csv_many(const fr_dataset *const *ds, const char *const *names,
                                    size_t n, fr_strbuf *out, fr_error *err);

#endif
