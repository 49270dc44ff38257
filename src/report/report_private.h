/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared between the files of the report assembler. */
#ifndef FLATRIDE_REPORT_PRIVATE_H
#define FLATRIDE_REPORT_PRIVATE_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/chart.h"
#include "flatride/mustache.h"
#include "flatride/report.h"
#include "flatride/status.h"
#include "flatride/strbuf.h"
#include "flatride/dataset.h"
#include "flatride/display_units.h"
#include "flatride/units.h"

typedef struct fr_vehicle fr_vehicle;
typedef struct fr_renderer fr_renderer;

/* ---- files of one build (report_files.c) ---- */
typedef struct rp_file {
    char *path;                /* relative to the output directory ("figures/gain.png") */
    char sha256[65];
    size_t bytes;
} rp_file;

typedef struct rp_files {
    char *root;                /* the temporary build directory */
    rp_file *files;
    size_t n, cap;
} rp_files;

/* Write data to root/rel (creating the subdirectory), remember it for the manifest. */
fr_status rp_files_write(rp_files *f, const char *rel, const void *data, size_t n_bytes,
                         fr_error *err);
/* The two halves of rp_files_write, for writers on several threads: put writes the file and
 * fills *out (touching nothing shared); record moves *out into f's list (callers hold a
 * lock), freeing it on failure. */
fr_status rp_files_put(const char *root, const char *rel, const void *data, size_t n_bytes,
                       rp_file *out, fr_error *err);
fr_status rp_files_record(rp_files *f, rp_file *entry, fr_error *err);
/* manifest.json of every file written so far, sorted by path; writes it too. */
fr_status rp_files_write_manifest(rp_files *f, fr_error *err);
void rp_files_free(rp_files *f);

/* Make a fresh temporary sibling of out_dir (out_dir's parent is created). *tmp_out malloc'ed. */
/* Make DIR.tmp-XXXXXX beside out_dir and lock it for the life of the build (*lock_fd_out:
 * close it when done); removes the temporary directories of killed earlier runs. */
fr_status rp_make_temp_dir(const char *out_dir, char **tmp_out, int *lock_fd_out, fr_error *err);
/* Refuse an output directory that exists, is not empty and is not a report flatride wrote
 * (FR_ERR_INPUT naming the directory and the reason). */
fr_status rp_check_output_dir(const char *out_dir, fr_error *err);

/* ---- what flatride may delete (report_owned.c) ---- */
#define RP_REPORT_FORMAT "flatride-report" /* manifest.json "format" */
enum { RP_REPORT_FORMAT_VERSION = 1 };
/* A build directory's marker file and its exact content. */
#define RP_BUILD_MARKER ".flatride-build"
#define RP_BUILD_MARKER_TEXT "flatride report build directory (removed when the build ends)\n"
/* FR_OK when dir is a report flatride wrote: its manifest.json has the format key and lists
 * every file in the directory. Otherwise FR_ERR_INPUT with a one-line reason naming dir. */
fr_status rp_prove_own_report(const char *dir, fr_error *err);
/* Put the build marker in / take it out of a locked build directory. */
fr_status rp_mark_build_dir(const char *tmp_dir, fr_error *err);
fr_status rp_unmark_build_dir(const char *tmp_dir, fr_error *err);
/* Remove parent/base.tmp-XXXXXX directories of killed builds: flatride's marker (or a
 * finished report) inside, same owner, lock free. Everything else stays. */
void rp_remove_stale_builds(const char *parent, const char *base);
/* Put tmp_dir in place of out_dir (atomic exchange when the system offers it), remove the
 * old report. */
fr_status rp_swap_into_place(const char *tmp_dir, const char *out_dir, fr_error *err);
/* A build's directory name beside base: base (cut to fit NAME_MAX) RP_BUILD_SUFFIX. */
#define RP_BUILD_SUFFIX ".tmp-XXXXXX"
void rp_build_base(const char *base, char *out, size_t n);

/* One directory output built beside its target and swapped in whole, for every command that
 * writes a directory: begin checks the target (empty, or a report flatride wrote) and makes
 * the locked, marked build directory `tmp`; commit swaps it in; abort (or a failed commit)
 * removes it and leaves the target as it was. */
typedef struct rp_dir_build {
    char *out_dir;
    char *tmp;      /* write the files here */
    int lock_fd;
} rp_dir_build;
fr_status rp_dir_build_begin(const char *out_dir, rp_dir_build *b, fr_error *err);
fr_status rp_dir_build_commit(rp_dir_build *b, fr_error *err);
void rp_dir_build_abort(rp_dir_build *b);

/* ---- formatting (report_format.c), all through flatride/display_units.h ---- */
/* SI value of kind (fr_unit_kind or fr_display_extra) in the display unit at scale. */
void rp_fmt_scaled(const fr_vehicle *v, int kind, fr_display_scale scale, double si, int sig,
                   char *buf, size_t n);
/* The display unit's text ("lb/in", "m/s²") of kind at scale; "" for ratios. */
const char *rp_unit_text(const fr_vehicle *v, int kind, fr_display_scale scale);
/* An SI value in the vehicle's display unit with `sig` significant digits ("3118 lb"); a
 * length alone at the scale its own size asks for. */
void rp_fmt_si(const fr_vehicle *v, fr_unit_kind kind, double si, int sig, char *buf,
               size_t n);
/* Body-scale lengths (FR_KIND_LENGTH) and accelerations (FR_KIND_ACCEL): ft, ft/s² or m,
 * m/s²; 4 significant digits. */
void rp_fmt_long(const fr_vehicle *v, fr_unit_kind kind, double si, char *buf, size_t n);
/* A dataset scalar for display: value in vehicle units when the unit is known. */
/* The display kind is q's (a weight shows as the mass it weighs). */
void rp_fmt_scalar(const fr_vehicle *v, double si, const fr_quantity *q, char *buf, size_t n);
/* The system matrices (report_matrix.c), tables the figure marked as M, C or K
 * (fr_dataset_table_set_matrix): one entry in the document's unit system with its unit, which
 * the number of rotations (0, 1, 2) among its row and column coordinates decides; the caption
 * that names the units. */
void rp_matrix_cell(const fr_vehicle *v, fr_table_matrix matrix, int rotations, double si,
                    char *buf, size_t n);
void rp_matrix_caption(const fr_vehicle *v, fr_table_matrix matrix, bool has_rotation,
                       char *buf, size_t n);
/* Units as read: "lb-s^2/ft" -> "lb-s²/ft", "N*s/m" -> "N·s/m" (UTF-8). */
void rp_pretty_units(const char *in, char *out, size_t n);
/* "Im(lambda)/2pi" -> "Im(λ)/2π": Greek letters and 2π as symbols (UTF-8). */
void rp_pretty_symbols(const char *in, char *out, size_t n);

/* Every id of the comma-separated list (NULL: none) is a section id; else FR_ERR_USAGE
 * naming the option and the id. */
fr_status rp_check_section_list(const char *option, const char *list, fr_error *err);
/* Whether section id is kept by --sections (NULL: all) and --skip (NULL: none). */
bool rp_section_in(const char *sections, const char *skip_sections, const char *id);
/* The section id an item belongs to ("other" for Further figures). */
typedef struct fr_figure_def fr_figure_def;
const char *rp_section_id_of(const fr_figure_def *def);
/* The report's heading of section id ("Road holding"; "Further figures" for other). */
const char *rp_section_heading(const char *id);
/* Why an item is left out, for a review's reader (report_reasons.c): the model's "vehicle 'x'
 * has no body.pitch_inertia (needed for ...)" as "the vehicle file gives no pitch moment of
 * inertia about the c.g."; any other message as it is. */
typedef struct fr_vehicle fr_vehicle;
void rp_reader_reason(const fr_vehicle *v, const char *message, char *out, size_t n);
/* fr_fmt_sig shorthand. */
void rp_fmt(double value, int sig, char *buf, size_t n);
/* "Sprung mass" from "sprung mass": an ordinary first word is capitalised; a symbol ("ds",
 * "kt/ks") keeps its case. */
void rp_sentence(const char *text, char *buf, size_t n);
/* The first letter of an ordinary first word lower-cased, for use inside a sentence. */
void rp_lower_first(char *text);

/* ---- the worked numbers, straight from the model (report_worked.c) ---- */
/* Each fills `section` (an object of the report context) with paragraphs, equations and a
 * headline, or returns FR_ERR_INPUT with the reason the vehicle cannot have it. course_ref:
 * the text cites the course's slides (the course profile; a review cites none). */
fr_status rp_worked_quarter(const fr_vehicle *v, bool course_ref, fr_mval *section,
                           fr_error *err);
fr_status rp_worked_shock(const fr_vehicle *v, bool course_ref, fr_mval *section,
                           fr_error *err);
fr_status rp_worked_pitch(const fr_vehicle *v, bool course_ref, fr_mval *section,
                           fr_error *err);

/* A paragraph's inline equation: MathML the report itself wrote, between these markers; the
 * rest of the text is plain. rp_para_html gives the paragraph as HTML (text escaped). */
#define RP_MATH_OPEN "\x01"
#define RP_MATH_CLOSE "\x02"
void rp_para_html(const char *text, fr_strbuf *out);

/* ---- the vehicle's inputs (report_params.c) ---- */
/* True when vehicle key is a length the vehicle has in one of its unit system's two display
 * units (body scale: m, ft; part scale: mm, in), *scale which: the unit it was written in
 * (whatever its spelling: "0.8 metres" is in m), or for a derived value the display unit it
 * is given in. Never read back from the written text. */
bool rp_written_scale(const fr_vehicle *v, const char *key, fr_display_scale *scale);

/* ---- findings of items (report_findings.c) ---- */
typedef struct fr_dataset fr_dataset;
/* A one-line finding for catalogue item `item` from its data; false when there is none. */
bool rp_finding(const fr_vehicle *v, const char *item, const fr_dataset *ds, bool review,
                char *buf, size_t n);

/* ---- the value list under a figure (report_values.c) ---- */
/* Sets item's key_numbers (named values with display units and their data keys) and, for a
 * family of curves, family (a row per curve). True with summary ("Wheel-hop frequency goes
 * from 15.1 Hz (Wus = 47.5 lb) to 7.57 Hz (Wus = 190 lb)") when a family quantity changes. */
/* What the reader calls the scalar key of a dataset: the name of its stem (the key without
 * its index and SI-unit suffix), else its description, else its words; an index follows in
 * parentheses. One naming for value lists and the comparison report. */
void rp_scalar_name(const fr_scalar_view *s, bool course_ref, char *out, size_t n);
/* course_ref: names cite the course's slides (the course profile; a review cites none). */
bool rp_values(const fr_vehicle *v, const fr_dataset *ds, bool course_ref, fr_mval *item,
               char *summary, size_t summary_n);

/* ---- the vehicle parameters table (report_params.c) ---- */
/* A table object (title, columns, rows) of every numeric key the file gave or derived. */
fr_mval *rp_params_table(const fr_vehicle *v);

/* ---- one build (report.c, report_items.c) ---- */
typedef struct fr_image fr_image;
typedef struct fr_figure_def fr_figure_def;
typedef struct fr_output fr_output;
typedef struct fr_output_page fr_output_page;

/* ---- an item's data formatted as CSV ahead of its writing (report_writer.c) ---- */
typedef struct rp_csv {
    fr_strbuf text;  /* empty when formatting failed: the writer formats again and reports */
    bool ready;      /* text holds the whole CSV */
    double ms;       /* the time it took */
} rp_csv;
/* Format data into csv (ready only when it all fit in memory). */
void rp_csv_format(const fr_dataset *data, rp_csv *csv);
/* csv as it is when ready, else data formatted now; the formatting's error otherwise. */
fr_status rp_csv_ensure(const fr_dataset *data, rp_csv *csv, fr_error *err);
void rp_csv_free(rp_csv *csv);

/* ---- the writer threads: CSV and PNG of each item while the next one renders ---- */
typedef struct rp_writer rp_writer;
/* Start n_threads writer threads (1..8); they alone write into files until rp_writer_finish. */
rp_writer *rp_writer_start(rp_files *files, size_t n_threads, fr_error *err);
/* Queue data and the drawn figure page (NULL for tables; ownership of both passes to the
 * writer, also on failure), to be written as csv_rel and fig_rel: the page is encoded on the
 * writer's thread (output.h) and its image goes back to the backend's pool, so no pixels are
 * copied. csv (NULL or not ready: the writer formats data itself) is data already formatted;
 * the writer takes its text; csv_rel NULL: no CSV is written (data may be NULL). Blocks while
 * every writer thread is busy. */
fr_status rp_writer_submit(rp_writer *w, fr_dataset *data, rp_csv *csv, fr_output_page *page,
                           const char *csv_rel, const char *fig_rel, fr_error *err);
/* Write what is queued, stop the thread, free w (NULL is a no-op); the first write error, if
 * any; adds the thread's time to stats->data_ms and encode_ms. */
fr_status rp_writer_finish(rp_writer *w, fr_report_stats *stats, fr_error *err);

/* ---- the size figures are drawn at (report_look.c) ---- */
typedef struct fr_figure_def fr_figure_def;
typedef struct fr_item_request fr_item_request;
/* Chosen once per report: the logical width the page shows a figure at, the scale of its
 * pixels and the text set for that size. */
typedef struct rp_figure_look {
    int width_lpx;
    double scale;
    fr_chart_typeset typeset;
} rp_figure_look;
/* The look of the report's column (slides false) or of a slide's chart; vector: SVG figures. */
void rp_figure_look_for(bool slides, bool vector, rp_figure_look *look);
/* Set req's size, scale and typesetting for def (a figure) at that look: the look's width,
 * the entry's proportions. req->typeset points into look. */
void rp_figure_look_apply(const rp_figure_look *look, const fr_figure_def *def,
                          fr_item_request *req);

/* ---- the model thread: each item's model part and CSV, ahead of drawing ---- */
typedef struct rp_prebuild rp_prebuild;
typedef struct fr_item_built fr_item_built;
/* Start building defs[0..n) for v on n_threads threads (1..8), begun in that order (the
 * order the report takes them), each at look (NULL: the entries' standard size). */
rp_prebuild *rp_prebuild_start(const fr_vehicle *v, bool review, const rp_figure_look *look,
                               const fr_figure_def *const *defs, size_t n, size_t n_threads,
                               fr_error *err);
/* When def is the next item of the list, wait for it and move it into *out and its CSV into
 * *csv_out (true); else false (the caller builds it itself). NULL p: false. */
/* The same for the comparison report: defs[0..n) for pair[0], each followed by the same for
 * pair[1], at the entries' standard size, without CSV; taken in that order. */
rp_prebuild *rp_prebuild_start_pair(const fr_vehicle *const *pair, bool review,
                                    const fr_figure_def *const *defs, size_t n,
                                    size_t n_threads, fr_error *err);
bool rp_prebuild_take(rp_prebuild *p, const fr_figure_def *def, fr_item_built *out,
                      rp_csv *csv_out);
/* Stop the thread and free what was built and not taken (NULL is a no-op). */
void rp_prebuild_stop(rp_prebuild *p);

typedef struct rp_build {
    const fr_report_options *opts;
    const fr_vehicle *vehicle;
    fr_renderer *renderer;        /* made even for SVG figures: its fingerprint is the page's */
    fr_output *output;            /* the figures' backend (PNG or SVG), over renderer */
    rp_files files;
    rp_writer *writer;            /* NULL: write in place (self-contained reports) */
    rp_prebuild *prebuild;        /* the items' model parts, built ahead (NULL: inline) */
    int n_figures, n_tables;      /* numbering so far */
    size_t progress_i, progress_n; /* items begun, of the items (figures, tables) that apply */
    bool review;                  /* review profile: no slide references, errata as footnotes */
    rp_figure_look look;          /* the size every figure is drawn at */
    fr_report_stats stats;
} rp_build;

/* A dataset's table t as a template table in v's display units (report_table.c); review
 * leaves out the course's columns (FR_COLUMN_COURSE). */
fr_mval *rp_table_of(const fr_vehicle *v, bool review, const fr_dataset *ds, size_t t);
/* The dataset's scalars and notes as one table (items that are tables without tables of
 * their own). */
fr_mval *rp_scalar_table(const fr_vehicle *v, const fr_dataset *ds);
/* Whether note i makes a bullet of the item: a sentence, not a bare value, and neither about
 * the export (FR_NOTE_EXPORT) nor, in the review, an erratum of the course. */
bool rp_note_is_bullet(const fr_dataset *ds, size_t i, bool review);

/* Build one catalogue item: write its PNG/CSV (or keep them as data: URIs) and append its
 * figure and/or tables to items, a cross-reference sentence to refs. FR_ERR_INPUT from the
 * item's build (inputs missing) is returned as is so the caller can leave it out. */
fr_status rp_build_item(rp_build *b, const fr_figure_def *def, fr_mval *items, fr_mval *refs,
                        fr_error *err);

#endif
