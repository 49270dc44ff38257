/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride figure / data / batch: one catalogue item at a time, one renderer per process. */
#include <errno.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "batch_read.h"
#include "cli.h"
#include "commands.h"
#include "io_guard.h"
#include "flatride/chart.h"
#include "flatride/datadir.h"
#include "tune.h"
#include "flatride/dataset.h"
#include "flatride/fileio.h"
#include "flatride/grow.h"
#include "flatride/output.h"
#include "flatride/pipeline.h"
#include "flatride/strbuf.h"
#include "flatride/spell.h"
#include "flatride/sweep.h"
#include "flatride/tidy.h"
#include "flatride/utf8.h"
#include "flatride/vehicle.h"
#include "flatride/worker.h"
#include "flatride_config.h"
#include "outformat.h"
#include "paper.h"
#include "progress.h"

/* What every command of one process shares: one figure backend per format (output.h), each
 * opened on first use (SVG and PDF need no GL, only the fonts; they borrow the PNG backend's
 * renderer when it is open). In a batch, figures are encoded and written on a worker thread
 * while the next one is drawn. */
typedef struct session {
    fr_output *outputs[3]; /* by fr_output_format */
    fr_worker *writer;     /* NULL: write each figure before returning */
    const char *where;     /* "file:line" of the batch line being run, for the writer's errors */
    const char *input;     /* the batch file being read (NULL: none, or stdin) */
    char **line_inputs;    /* vehicle files the batch's lines read (every line's when the
                            * batch file could be read ahead, else those run so far) */
    size_t n_line_inputs, cap_line_inputs;
    bool read_ahead;       /* line_inputs holds every line's (the file was read twice) */
    bool quiet;            /* batch --quiet: no warnings for any line */
    bool quiet_line;       /* this line's --quiet */
    fr_cli_progress *progress; /* batch: lines done of those to run (NULL: none) */
    size_t to_run;             /* the number of commands this run runs (0: unknown, stdin) */
} session;

typedef struct page_job {
    fr_output_page *page;  /* the drawn figure (the backend draws on into a recycled image) */
    uint8_t *bytes;        /* the encoded file, once run */
    size_t n_bytes;
    char where[256];
    char path[];
} page_job;

static fr_status write_bytes(const char *out, const char *data, size_t n_bytes, fr_error *err);

/* A drawn figure into path (atomically), or onto stdout for "-". */
static fr_status page_out(const char *path, const fr_output_page *page, fr_error *err)
{
    uint8_t *data;
    size_t len;
    fr_status st = fr_output_page_encode(page, &data, &len, err);
    if (st == FR_OK)
        st = write_bytes(path, (const char *)data, len, err);
    free(data);
    return st;
}

/* On any writer thread: the figure encoded (PNG deflate is most of a figure's time). */
static fr_status encode_page_job(void *p, fr_error *err)
{
    page_job *j = p;
    fr_status st = fr_output_page_encode(j->page, &j->bytes, &j->n_bytes, err);
    fr_output_page_free(j->page); /* its image goes back to be drawn into */
    j->page = NULL;
    if (st != FR_OK && j->where[0])
        fr_error_prefix(err, "%s", j->where);
    return st;
}

/* In line order: the file written, so stdout and a file two lines write get the bytes one
 * thread would give them. */
static fr_status write_page_job(void *p, fr_error *err)
{
    page_job *j = p;
    fr_status st = write_bytes(j->path, (const char *)j->bytes, j->n_bytes, err);
    if (st != FR_OK && j->where[0])
        fr_error_prefix(err, "%s", j->where);
    return st;
}

static void free_page_job(void *p)
{
    page_job *j = p;
    fr_output_page_free(j->page);
    free(j->bytes);
    free(j);
}

/* Write the page (taking it) now, or in a batch on the writer thread in line order. */
static fr_status write_page(session *s, fr_output_page *page, const char *path, fr_error *err)
{
    if (!s->writer) {
        fr_status st = page_out(path, page, err);
        fr_output_page_free(page);
        return st;
    }
    size_t n = strlen(path) + 1;
    page_job *j = calloc(1, sizeof *j + n);
    if (!j) {
        fr_output_page_free(page);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    memcpy(j->path, path, n);
    snprintf(j->where, sizeof j->where, "%s", s->where ? s->where : "");
    j->page = page;
    fr_worker_submit_ordered(s->writer, encode_page_job, write_page_job, free_page_job, j);
    return FR_OK; /* an earlier line's failed write is the batch loop's to report */
}

/* A data export: written to a file (atomically) or to stdout ("-" or no -o). */
static fr_status write_bytes(const char *out, const char *data, size_t n_bytes, fr_error *err)
{
    if (out && strcmp(out, "-") != 0)
        return fr_file_write_atomic(out, data, n_bytes, err);
    if (fwrite(data, 1, n_bytes, stdout) != n_bytes || fflush(stdout) != 0)
        return fr_error_set(err, FR_ERR_IO, "stdout: write failed: %s", strerror(errno));
    return FR_OK;
}

typedef struct bytes_job {
    char where[256];
    char *out;             /* NULL: stdout */
    size_t n_bytes;
    char data[];
} bytes_job;

static fr_status run_bytes_job(void *p, fr_error *err)
{
    bytes_job *j = p;
    fr_status st = write_bytes(j->out, j->data, j->n_bytes, err);
    if (st != FR_OK && j->where[0])
        fr_error_prefix(err, "%s", j->where);
    return st;
}

static void free_bytes_job(void *p)
{
    bytes_job *j = p;
    free(j->out);
    free(j);
}

/* In a batch, data goes through the same queue as the PNGs: in line order, and not at all
 * once an earlier line's write has failed. */
static fr_status queue_bytes(session *s, const char *out, const char *data, size_t n_bytes,
                             fr_error *err)
{
    if (!s->writer)
        return write_bytes(out, data, n_bytes, err);
    bytes_job *j = malloc(sizeof *j + n_bytes + 1);
    if (!j)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    snprintf(j->where, sizeof j->where, "%s", s->where ? s->where : "");
    j->out = NULL;
    if (out && strcmp(out, "-") != 0) {
        size_t n = strlen(out) + 1;
        j->out = malloc(n);
        if (!j->out) {
            free(j);
            return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        }
        memcpy(j->out, out, n);
    }
    j->n_bytes = n_bytes;
    if (n_bytes)
        memcpy(j->data, data, n_bytes);
    fr_worker_submit_ordered(s->writer, NULL, run_bytes_job, free_bytes_job, j);
    return FR_OK;
}

static void print_warning(void *ctx, const char *line)
{
    fprintf(stderr, "flatride: warning: %s: %s\n", (const char *)ctx, line);
}

typedef void (*warn_fn)(void *ctx, const char *line);

/* Where a figure's warnings go: stderr, or nowhere under --quiet. */
static warn_fn session_warn(const session *s)
{
    return s->quiet || s->quiet_line ? NULL : print_warning;
}

/* Waits for queued writes; the first write error, if any. */
static fr_status session_close(session *s, fr_error *err)
{
    fr_status st = fr_worker_finish(s->writer, err);
    s->writer = NULL;
    /* Every output is complete now. When the process ends with _exit next, destroying the
     * GL context, the fonts and the framebuffers would only cost time. The vector backends
     * may borrow the PNG backend's renderer: they go first. */
    for (int f = FR_OUTPUT_PDF; f >= FR_OUTPUT_PNG; f--) {
        if (!fr_cli_fast_exit())
            fr_output_close(s->outputs[f]);
        s->outputs[f] = NULL;
    }
    return st;
}

/* The backend of format, opened on first use. */
static fr_output *session_output(session *s, fr_output_format format, fr_error *err)
{
    if (!s->outputs[format]) {
        fr_renderer *shared = s->outputs[FR_OUTPUT_PNG]
                                  ? fr_output_renderer(s->outputs[FR_OUTPUT_PNG])
                                  : NULL;
        s->outputs[format] = fr_output_open(format, shared, err);
    }
    return s->outputs[format];
}

/* Draw a laid-out figure with o and write it to path (the PDF's title names the entry). */
static fr_status write_figure(session *s, fr_output *o, const fr_figure_def *def,
                              const fr_drawlist *dl, const char *path, fr_error *err)
{
    char title[768], summary[512];
    fr_figure_summary(def, true, summary, sizeof summary);
    snprintf(title, sizeof title, "%s: %s%s", def->name, summary,
             def->list_note ? def->list_note : "");
    const fr_output_meta meta = {.title = title, .creator = "flatride " FLATRIDE_VERSION};
    fr_output_page *page = NULL;
    fr_status st = fr_output_draw(o, dl, &meta, &page, err);
    if (st != FR_OK) {
        fr_error_prefix(err, "%s", def->name);
        return st;
    }
    return write_page(s, page, path, err);
}

const fr_option fr_cli_figure_options[] = {
    {"vehicle", 'v', true, true, "VEHICLE  built-in name or vehicle file (INI); up to 8 to compare",
     FR_IO_IN_VEHICLE},
    {"set", 0, true, true, "KEY=VALUE  override a vehicle or study key for this run", FR_IO_NONE},
    {"output", 'o', true, false, "FILE  output file ('-': stdout)", FR_IO_OUT_FILE},
    {"width", 0, true, false, "PX  image width (figures)", FR_IO_NONE},
    {"height", 0, true, false, "PX  image height (figures)", FR_IO_NONE},
    {"scale", 0, true, false, "S  size factor for fonts and lines, e.g. 2 for HiDPI", FR_IO_NONE},
    {"size", 0, true, false, "WxH  physical size, e.g. 3.5inx2.5in, 9x6cm (in, cm, mm, pt, px); "
                             "text set for it", FR_IO_NONE},
    {"font-size", 0, true, false, "SIZE  text size, e.g. 8pt (default with --size: 8 pt at 3.5 in "
                                  "wide to 10 pt at 6.4 in)", FR_IO_NONE},
    {"dpi", 0, true, false, "N  PNG resolution in dots per inch (default with --size: 300)",
     FR_IO_NONE},
    {"no-title", 0, false, false, "no figure title (the caption says it)", FR_IO_NONE},
    {"legend", 0, true, false, "WHERE  auto|inside|outside|none (outside: above the plot)",
     FR_IO_NONE},
    {"format", 0, true, false, "FMT  png|svg|pdf (figure; default: from -o's extension), "
                               "csv|json (data)", FR_IO_NONE},
    {"units", 0, true, false, "si|imperial  one unit system for every vehicle (default: the "
                              "first vehicle's)", FR_IO_NONE},
    {"quiet", 'q', false, false, "no warnings on stderr (errors only)", FR_IO_NONE},
    {"tidy", 0, false, false, "data: series in long form, one row per point (vehicle, series, x, "
                              "y, ...) for pandas, R, gnuplot", FR_IO_NONE},
    {"table", 0, true, false, "NAME  data: only the table NAME, as CSV", FR_IO_NONE},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
enum { N_FIGURE_OPTIONS = sizeof fr_cli_figure_options / sizeof fr_cli_figure_options[0] };
const size_t fr_cli_figure_n_options = N_FIGURE_OPTIONS;

/* The names of one kind of catalogue item, wrapped at 80 columns. */
static void print_names(FILE *f, const char *heading, fr_item_kind kind)
{
    fprintf(f, "\n%s (see flatride list for what each shows):\n", heading);
    int col = 0;
    for (size_t i = 0, n = fr_catalogue_count(); i < n; i++) {
        const fr_figure_def *d = fr_catalogue_at(i);
        if (d->kind != kind)
            continue;
        int len = (int)strlen(d->name);
        if (col && col + 1 + len > 78) {
            fputc('\n', f);
            col = 0;
        }
        col += fprintf(f, "%s%s", col ? " " : "  ", d->name);
    }
    fputc('\n', f);
}

static void print_options(FILE *f, const char *synopsis, bool tables)
{
    fprintf(f, "usage: %s\n", synopsis);
    fr_args_print_options(f, fr_cli_figure_options, N_FIGURE_OPTIONS);
    print_names(f, "figures", FR_ITEM_FIGURE);
    if (tables)
        print_names(f, "tables", FR_ITEM_TABLE);
}

typedef enum { MODE_FIGURE, MODE_DATA } item_mode;

static const char *table_name_at(const void *ctx, size_t i)
{
    return fr_dataset_table_name(ctx, i);
}

/* One table of a dataset by its name (--table), or a usage error naming the near one or
 * every table it has. */
static fr_status find_table(const fr_dataset *ds, const char *name, size_t *t, fr_error *err)
{
    *t = fr_dataset_table_find(ds, name);
    if (*t != (size_t)-1)
        return FR_OK;
    size_t n = fr_dataset_table_count(ds);
    const char *near = fr_spell_nearest(name, table_name_at, ds, n);
    if (near)
        return fr_error_set(err, FR_ERR_USAGE, "--table: '%s' has no table '%s' (did you mean "
                            "'%s'?)", fr_dataset_figure(ds), name, near);
    char names[512] = "";
    for (size_t i = 0; i < n; i++) {
        size_t used = strlen(names);
        snprintf(names + used, sizeof names - used, "%s%s", i ? ", " : "",
                 fr_dataset_table_name(ds, i));
    }
    return fr_error_set(err, FR_ERR_USAGE, "--table: '%s' has no table '%s' (%s%s)",
                        fr_dataset_figure(ds), name, n ? "its tables: " : "it has no tables",
                        names);
}

/* The export of n datasets (names NULL: one dataset on its own) as the data options ask:
 * JSON, CSV, the series in long form (--tidy) or one table (--table). */
static fr_status export_data(const fr_dataset *const *data, const char *const *names, size_t n,
                             const char *format, const fr_args *a, fr_strbuf *sb, fr_error *err)
{
    const char *table = fr_args_value(a, "table");
    if (fr_args_has(a, "tidy"))
        return fr_tidy_write_csv(data, names, n, sb, err);
    if (table) {
        size_t t;
        if (find_table(data[0], table, &t, err) != FR_OK)
            return err->status;
        return fr_dataset_write_csv_table(data[0], t, sb, err);
    }
    if (!names)
        return strcmp(format, "json") == 0 ? fr_dataset_write_json(data[0], sb, err)
                                           : fr_dataset_write_csv(data[0], sb, err);
    return strcmp(format, "json") == 0 ? fr_dataset_write_json_many(data, names, n, sb, err)
                                       : fr_dataset_write_csv_many(data, names, n, sb, err);
}

/* `figure NAME -v A -v B ...` / `data NAME -v A -v B ...`: one picture or one export for
 * several vehicles, all in one unit system. */
static fr_status run_compare(session *s, item_mode mode, const fr_figure_def *def,
                             const fr_args *a, const fr_item_request *size, const char *format,
                             fr_output_format figure_format, fr_error *err)
{
    const char *const *specs, *const *sets;
    int n = fr_args_values(a, "vehicle", &specs);
    int n_sets = fr_args_values(a, "set", &sets);
    if (n > FR_COMPARE_MAX_VEHICLES)
        return fr_error_set(err, FR_ERR_USAGE, "-v given %d times; compare at most %d vehicles",
                            n, FR_COMPARE_MAX_VEHICLES);
    const char *one[1] = {NULL};
    if (n == 0) {
        specs = one;
        n = 1;
    }
    fr_cli_vehicle_set vs;
    if (fr_cli_vehicles(specs, n, def->default_vehicle, sets, n_sets, fr_args_value(a, "units"),
                        &vs, err) != FR_OK)
        return err->status;
    fr_output *o = mode == MODE_FIGURE ? session_output(s, figure_format, err) : NULL;
    fr_status st = mode == MODE_FIGURE && !o ? err->status : FR_OK;
    fr_dataset *data[FR_COMPARE_MAX_VEHICLES] = {0};
    fr_drawlist *dl = NULL;
    fr_item_request req = *size;
    req.def = def;
    req.vehicle = vs.vehicles[0];
    if (st == FR_OK)
        st = fr_item_layout_compare(o ? fr_output_fontset(o) : NULL, &req,
                                    (const fr_vehicle *const *)vs.vehicles, vs.names_p,
                                    (size_t)n, o ? &dl : NULL, data, NULL, session_warn(s),
                                    (void *)def->name, err);
    const char *out = fr_args_value(a, "output");
    if (st == FR_OK && mode == MODE_FIGURE) {
        char path[4096];
        if (!out) {
            st = fr_mkdir_p("out", err);
            snprintf(path, sizeof path, "out/%s.%s", def->name, fr_output_ext(figure_format));
            out = path;
        }
        if (st == FR_OK)
            st = write_figure(s, o, def, dl, out, err);
    } else if (st == FR_OK) {
        fr_strbuf sb = {0};
        st = export_data((const fr_dataset *const *)data, vs.names_p, (size_t)n, format, a, &sb,
                         err);
        if (st == FR_OK && sb.failed)
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        if (st == FR_OK) /* in a batch, in line order like every other output */
            st = queue_bytes(s, out, fr_strbuf_cstr(&sb), sb.len, err);
        fr_strbuf_free(&sb);
    }
    fr_drawlist_destroy(dl);
    for (int i = 0; i < n; i++)
        fr_dataset_destroy(data[i]);
    fr_cli_vehicles_free(&vs);
    return st;
}

/* One `figure` or `data` command; messages go to err (the caller prints them). */
static fr_status run_item(session *s, item_mode mode, int argc, char **argv, fr_error *err)
{
    fr_args a;
    if (fr_args_parse(&a, fr_cli_figure_options, N_FIGURE_OPTIONS, argc, argv, err) != FR_OK)
        return err->status;
    const char *what = mode == MODE_FIGURE ? "figure" : "data";
    s->quiet_line = fr_args_has(&a, "quiet");
    if (fr_args_has(&a, "help")) {
        /* through the queue too: a batch line's help comes after the line before's output */
        char *text = NULL;
        size_t len = 0;
        FILE *f = open_memstream(&text, &len);
        if (!f)
            return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        print_options(f, mode == MODE_FIGURE ? "flatride figure NAME [OPTIONS]"
                                             : "flatride data NAME [OPTIONS]",
                      mode == MODE_DATA);
        fr_status st = fclose(f) == 0 ? queue_bytes(s, NULL, text, len, err)
                                      : fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        free(text);
        return st;
    }
    /* An output must not replace an input of the same run: `-o mycar.ini -v mycar.ini` would
     * turn the user's vehicle into a CSV, `-o jobs.txt` in jobs.txt the batch file. */
    fr_io_set io = {0};
    fr_io_add_args(&io, &a, FR_IO_NONE);
    fr_io_add_input(&io, "batch file", s->input, FR_IO_FILE);
    for (size_t i = 0; i < s->n_line_inputs; i++)
        fr_io_add_input(&io, "batch line's -v", s->line_inputs[i], FR_IO_FILE);
    fr_status guarded = fr_io_refuse_overlap(&io, err);
    fr_io_set_free(&io);
    if (guarded != FR_OK)
        return guarded;
    if (a.n_positional != 1)
        return fr_error_set(err, FR_ERR_USAGE, "%s needs exactly one NAME (see flatride list)",
                            what);
    const char *name = a.positional[0];
    const fr_figure_def *def = fr_catalogue_find(name);
    if (!def) {
        const fr_figure_def *near = fr_catalogue_nearest(name, mode == MODE_FIGURE);
        if (near)
            return fr_error_set(err, FR_ERR_USAGE, "unknown %s '%s' (did you mean '%s'?)",
                                mode == MODE_FIGURE ? "figure" : "figure or table", name,
                                near->name);
        return fr_error_set(err, FR_ERR_USAGE, "unknown %s '%s' (see flatride %s --help)",
                            mode == MODE_FIGURE ? "figure" : "figure or table", name, what);
    }
    if (mode == MODE_FIGURE && def->kind != FR_ITEM_FIGURE)
        return fr_error_set(err, FR_ERR_USAGE, "'%s' is a table: use flatride data %s", name,
                            name);
    const char *paper_option;
    if (mode == MODE_DATA && (fr_args_has(&a, "width") || fr_args_has(&a, "height") ||
                              fr_args_has(&a, "scale")))
        return fr_error_set(err, FR_ERR_USAGE, "--width, --height and --scale are for figures");
    if (mode == MODE_DATA && fr_paper_any_given(&a, &paper_option))
        return fr_error_set(err, FR_ERR_USAGE, "--%s is for figures", paper_option);
    const char *format = fr_args_value(&a, "format");
    const char *out = fr_args_value(&a, "output");
    if (out && !*out)
        return fr_error_set(err, FR_ERR_USAGE, "-o '': an empty file name ('-' is stdout)");
    fr_out_format figure_format = FR_OUT_PNG;
    if (mode == MODE_FIGURE && fr_out_format_choose(format, out,
                                                    &figure_format, err) != FR_OK)
        return err->status;
    /* The image size is checked before anything is computed or allocated. */
    fr_paper_look look = {.scale = 1.0}; /* width 0: the entry's standard size */
    if (mode == MODE_FIGURE && fr_paper_look_from_args(&a, figure_format, def->width_lpx,
                                                       def->height_lpx, &look, err) != FR_OK)
        return err->status;
    int width = look.width_lpx, height = look.height_lpx;
    double scale = look.scale;
    const fr_chart_typeset *typeset = look.typeset_on ? &look.typeset : NULL;
    if (!format)
        format = "csv";
    if (mode == MODE_DATA && strcmp(format, "csv") != 0 && strcmp(format, "json") != 0)
        return fr_error_set(err, FR_ERR_USAGE, "--format: '%s' is not csv or json", format);
    if (mode == MODE_FIGURE && (fr_args_has(&a, "tidy") || fr_args_has(&a, "table")))
        return fr_error_set(err, FR_ERR_USAGE, "--%s is for data", fr_args_has(&a, "tidy")
                                                                       ? "tidy" : "table");
    if (mode == MODE_DATA && fr_args_has(&a, "tidy") && fr_args_has(&a, "table"))
        return fr_error_set(err, FR_ERR_USAGE, "--tidy and --table: the long form is for series, "
                            "--table for one table; give one");
    if (mode == MODE_DATA && strcmp(format, "json") == 0 &&
        (fr_args_has(&a, "tidy") || fr_args_has(&a, "table")))
        return fr_error_set(err, FR_ERR_USAGE, "--%s writes CSV (the JSON names every series and "
                            "table already)", fr_args_has(&a, "tidy") ? "tidy" : "table");
    if (mode == MODE_DATA && fr_args_has(&a, "table") && fr_args_count(&a, "vehicle") > 1)
        return fr_error_set(err, FR_ERR_USAGE, "--table takes one -v (several: the CSV of every "
                            "table has a vehicle column)");

    if (mode == MODE_FIGURE && out && strcmp(out, "-") == 0 && isatty(STDOUT_FILENO))
        return fr_error_set(err, FR_ERR_USAGE, "-o -: refusing to write a PNG to a terminal "
                            "(redirect stdout to a file or a pipe)");

    if (fr_args_count(&a, "vehicle") > 1) {
        fr_item_request size = {.width_lpx = width, .height_lpx = height,
                                .scale = scale, .typeset = typeset};
        return run_compare(s, mode, def, &a, &size, format, figure_format, err);
    }
    const char *const *sets;
    int n_sets = fr_args_values(&a, "set", &sets);
    fr_vehicle *veh = fr_cli_vehicle_warn(fr_args_value(&a, "vehicle"), def->default_vehicle,
                                          sets, n_sets, session_warn(s) != NULL, err);
    if (!veh)
        return err->status;
    const char *units = fr_args_value(&a, "units");
    if (units) {
        fr_unit_system system;
        char set[64];
        snprintf(set, sizeof set, "vehicle.units=%s", units);
        if (!fr_unit_system_parse(units, &system)) {
            fr_vehicle_destroy(veh);
            return fr_error_set(err, FR_ERR_USAGE, "--units: '%s' is not si or imperial", units);
        }
        if (fr_vehicle_set(veh, set, err) != FR_OK) {
            fr_vehicle_destroy(veh);
            return err->status;
        }
    }
    fr_output *o = mode == MODE_FIGURE ? session_output(s, figure_format, err) : NULL;
    if (mode == MODE_FIGURE && !o) {
        fr_vehicle_destroy(veh);
        return err->status;
    }
    fr_item_request req = {.def = def, .vehicle = veh, .width_lpx = width,
                           .height_lpx = height, .scale = scale, .typeset = typeset};
    fr_dataset *data = NULL;
    char path[4096];
    if (mode == MODE_FIGURE && !out) {
        if (fr_mkdir_p("out", err) != FR_OK) {
            fr_vehicle_destroy(veh);
            return err->status;
        }
        snprintf(path, sizeof path, "out/%s.%s", name, fr_out_format_ext(figure_format));
        out = path;
    }
    fr_drawlist *dl = NULL;
    fr_status st = fr_item_layout(o ? fr_output_fontset(o) : NULL, &req, o ? &dl : NULL, &data,
                                  session_warn(s), (void *)name, NULL, err);
    fr_vehicle_destroy(veh);
    if (st != FR_OK)
        return st;

    if (mode == MODE_FIGURE) {
        st = write_figure(s, o, def, dl, out, err);
        fr_drawlist_destroy(dl);
    } else {
        fr_strbuf sb = {0};
        st = export_data((const fr_dataset *const *)&data, NULL, 1, format, &a, &sb, err);
        if (st == FR_OK && sb.failed)
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        if (st == FR_OK)
            st = queue_bytes(s, out, fr_strbuf_cstr(&sb), sb.len, err);
        fr_strbuf_free(&sb);
    }
    fr_dataset_destroy(data);
    return st;
}

static int run_single(item_mode mode, int argc, char **argv)
{
    session s = {0};
    fr_error err = {0};
    fr_status st = run_item(&s, mode, argc, argv, &err);
    fr_status closed = session_close(&s, &err);
    return st == FR_OK && closed == FR_OK ? FR_EXIT_OK : fr_cli_fail(&err);
}

int fr_cmd_figure(int argc, char **argv)
{
    return run_single(MODE_FIGURE, argc, argv);
}

int fr_cmd_data(int argc, char **argv)
{
    return run_single(MODE_DATA, argc, argv);
}

/* Whether msg starts with a location "FILE:LINE: " (a vehicle file's error). */
static bool has_location(const char *msg)
{
    const char *colon = strstr(msg, ": ");
    if (!colon)
        return false;
    const char *p = colon;
    while (p > msg && p[-1] >= '0' && p[-1] <= '9')
        p--;
    return p < colon && p > msg + 1 && p[-1] == ':' && !memchr(msg, ' ', (size_t)(p - msg));
}

/* One location per message: the batch line's, unless the error has a more precise one of its
 * own (a vehicle file's line); then the batch line is named in words at the end. */
static void locate_batch_error(fr_error *err, const char *shown, int lineno)
{
    if (!has_location(err->message)) {
        fr_error_prefix(err, "%s:%d", shown, lineno);
        return;
    }
    size_t used = strlen(err->message);
    snprintf(err->message + used, sizeof err->message - used, " (batch %s, line %d)", shown,
             lineno);
}

/* Remember the vehicle files a batch line reads, so that no line's output replaces what
 * another line reads. A line that does not parse is left to the run to report. */
static void note_line_inputs(session *s, int argc, char **argv)
{
    fr_args a;
    fr_error ignored = {0};
    if (fr_args_parse(&a, fr_cli_figure_options, N_FIGURE_OPTIONS, argc, argv, &ignored) != FR_OK)
        return;
    const char *const *specs;
    int n = fr_args_values(&a, "vehicle", &specs);
    for (int i = 0; i < n; i++) {
        bool known = false;
        for (size_t k = 0; k < s->n_line_inputs && !known; k++)
            known = strcmp(s->line_inputs[k], specs[i]) == 0;
        if (known || !fr_vehicle_spec_is_file(specs[i]))
            continue;
        if (fr_grow((void **)&s->line_inputs, &s->cap_line_inputs, s->n_line_inputs + 1,
                    sizeof *s->line_inputs, 16) != FR_OK)
            return;
        char *copy = fr_str_dup(specs[i]);
        if (copy)
            s->line_inputs[s->n_line_inputs++] = copy;
    }
}

static void free_line_inputs(session *s)
{
    for (size_t i = 0; i < s->n_line_inputs; i++)
        free(s->line_inputs[i]);
    free(s->line_inputs);
    s->line_inputs = NULL;
    s->n_line_inputs = s->cap_line_inputs = 0;
}

/* Read the batch lines of f. Commands (non-blank, non-comment lines) are numbered from 0; those
 * with a number in [begin, end) run (run = false: only checked and counted). *count gets the
 * number of commands. */
static fr_status batch_lines(session *s, FILE *f, const char *shown, bool run, size_t begin,
                             size_t end, size_t *count, fr_error *err)
{
    char where[256] = "";
    s->where = where;
    fr_cli_batch_reader *r = malloc(sizeof *r);
    fr_status st = r ? FR_OK : fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    if (r)
        *r = (fr_cli_batch_reader){.f = f, .shown = shown};
    size_t command = 0;
    while (st == FR_OK) {
        /* A write of an earlier line that failed stops the batch before this line runs; its
         * message already names its own line. */
        if (run && (st = fr_worker_status(s->writer, err)) != FR_OK)
            break;
        char *words[FR_BATCH_MAX_WORDS];
        int n;
        if ((st = fr_cli_batch_next(r, words, &n, err)) != FR_OK || n == 0)
            break;
        item_mode mode = strcmp(words[0], "figure") == 0 ? MODE_FIGURE : MODE_DATA;
        size_t index = command++;
        if (!run)
            note_line_inputs(s, n - 1, words + 1);
        if (!run || index < begin || index >= end)
            continue;
        snprintf(where, sizeof where, "%s:%d", shown, r->line_no);
        st = run_item(s, mode, n - 1, words + 1, err);
        if (st == FR_OK && s->progress && s->to_run)
            fr_cli_progress_update(s->progress, index - begin + 1, s->to_run);
        if (st != FR_OK)
            locate_batch_error(err, shown, r->line_no);
        else if (!s->read_ahead)
            note_line_inputs(s, n - 1, words + 1); /* stdin: what later lines must not write */
    }
    free(r);
    s->where = NULL;
    *count = command;
    return st;
}

const fr_option fr_cli_batch_options[] = {
    {"shard", 0, true, false, "K/N  run only shard K of N of the commands", FR_IO_NONE},
    {"quiet", 'q', false, false, "no warnings or progress on stderr for any line (errors only)",
     FR_IO_NONE},
    {"progress", 0, false, false, "show progress on stderr also when it is not a terminal",
     FR_IO_NONE},
    {"jobs", 'j', true, false, "N  threads encoding and writing the files while the next figure "
                               "is drawn (default: the cores, at most 8); same bytes for every N",
     FR_IO_NONE},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
const size_t fr_cli_batch_n_options = sizeof fr_cli_batch_options / sizeof fr_cli_batch_options[0];

int fr_cmd_batch(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    if (fr_args_parse(&a, fr_cli_batch_options, fr_cli_batch_n_options, argc, argv, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        puts("usage: flatride batch [--shard K/N] [--jobs N] FILE|-\n"
             "Each line is a 'figure ...' or 'data ...' command as on the command line;\n"
             "blank lines and lines starting with # are skipped. Stops at the first error.\n"
             "--shard K/N runs the K-th of N contiguous blocks of the commands: the shards'\n"
             "files are the unsharded run's, and their standard outputs, joined in K order,\n"
             "are its standard output.");
        fr_args_print_options(stdout, fr_cli_batch_options, fr_cli_batch_n_options);
        return FR_EXIT_OK;
    }
    if (a.n_positional != 1) {
        fr_error_set(&err, FR_ERR_USAGE, "batch needs one FILE (or - for standard input)");
        return fr_cli_fail(&err);
    }
    size_t n_jobs;
    if (fr_cli_jobs(&a, &n_jobs, &err) != FR_OK)
        return fr_cli_fail(&err);
    unsigned k = 1, n_shards = 1;
    const char *shard = fr_args_value(&a, "shard");
    if (shard && fr_cli_shard(shard, &k, &n_shards, &err) != FR_OK)
        return fr_cli_fail(&err);
    const char *path = a.positional[0];
    if (shard && strcmp(path, "-") == 0) {
        fr_error_set(&err, FR_ERR_USAGE, "--shard needs a batch FILE (each shard reads it whole)");
        return fr_cli_fail(&err);
    }
    FILE *f = strcmp(path, "-") == 0 ? stdin : fopen(path, "r");
    if (!f) {
        fr_error_set(&err, FR_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
        return fr_cli_fail(&err);
    }
    struct stat st_in = {0};
    if (f != stdin && fstat(fileno(f), &st_in) == 0 && S_ISDIR(st_in.st_mode)) {
        fclose(f);
        fr_error_set(&err, FR_ERR_INPUT, "%s: is a directory, not a batch file", path);
        return fr_cli_fail(&err);
    }
    const char *shown = f == stdin ? "<stdin>" : path;
    session s = {.quiet = fr_args_has(&a, "quiet")};
    if (f != stdin)
        s.input = path;
    size_t commands = 0, begin = 0, end = (size_t)-1;
    fr_status st = FR_OK;
    if (shard || (f != stdin && S_ISREG(st_in.st_mode))) {
        /* the partition needs the number of commands, and every line's output is checked
         * against the files all lines read: read the lines, then read again */
        st = batch_lines(&s, f, shown, false, 0, 0, &commands, &err);
        s.read_ahead = true;
        if (shard)
            fr_sweep_shard_range(commands, k, n_shards, &begin, &end);
        if (st == FR_OK && fseek(f, 0, SEEK_SET) != 0)
            st = fr_error_set(&err, FR_ERR_IO, "%s: cannot read twice: %s", shown,
                              strerror(errno));
    }
    /* One image being encoded per thread and one waiting: about 5 MB each at the standard
     * size. */
    if (st == FR_OK && !(s.writer = fr_worker_start_ordered(n_jobs, n_jobs + 1, &err)))
        st = fr_error_set(&err, FR_ERR_NOMEM, "out of memory");
    /* Progress needs the count of commands: a batch file read ahead has it, stdin not. */
    fr_cli_progress progress;
    fr_cli_progress_init(&progress, &a, "batch", "commands");
    if (s.read_ahead) {
        s.progress = &progress;
        s.to_run = (end < commands ? end : commands) - (begin < commands ? begin : commands);
    }
    if (st == FR_OK)
        st = batch_lines(&s, f, shown, true, begin, end, &commands, &err);
    if (st == FR_OK && s.progress) /* done, also a shard with no command (0 of 0) */
        fr_cli_progress_update(&progress, s.to_run, s.to_run);
    fr_cli_progress_end(&progress);
    if (f != stdin)
        fclose(f);
    /* An earlier line's write that failed while a later line ran is the first error. */
    fr_error werr = {0};
    fr_status closed = session_close(&s, &werr);
    free_line_inputs(&s);
    if (closed != FR_OK)
        err = werr;
    return st == FR_OK && closed == FR_OK ? FR_EXIT_OK : fr_cli_fail(&err);
}
