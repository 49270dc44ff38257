/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride figure / data / batch: one catalogue item at a time, one renderer per process. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "flatride/dataset.h"
#include "flatride/fileio.h"
#include "flatride/pipeline.h"
#include "flatride/strbuf.h"
#include "flatride/sweep.h"
#include "flatride/vehicle.h"
#include "flatride/worker.h"

/* What every command of one process shares: the renderer is made on first use only. In a
 * batch, PNGs are encoded and written on a worker thread while the next figure is drawn. */
typedef struct session {
    fr_renderer *renderer;
    fr_image *image;
    fr_worker *writer;     /* NULL: write each PNG before returning */
    const char *where;     /* "file:line" of the batch line being run, for the writer's errors */
} session;

typedef struct png_job {
    fr_image *image;       /* a copy: the renderer reuses its image */
    char where[256];
    char path[];
} png_job;

static fr_status run_png_job(void *p, fr_error *err)
{
    png_job *j = p;
    fr_status st = fr_png_write(j->path, j->image, err);
    if (st != FR_OK && j->where[0])
        fr_error_prefix(err, "%s", j->where);
    return st;
}

static void free_png_job(void *p)
{
    png_job *j = p;
    fr_image_destroy(j->image);
    free(j);
}

static fr_status write_png(session *s, const char *path, fr_error *err)
{
    if (!s->writer)
        return fr_png_write(path, s->image, err);
    size_t n = strlen(path) + 1;
    png_job *j = calloc(1, sizeof *j + n);
    if (!j)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    memcpy(j->path, path, n);
    snprintf(j->where, sizeof j->where, "%s", s->where ? s->where : "");
    j->image = fr_image_create(s->image->width_px, s->image->height_px, err);
    if (!j->image) {
        free(j);
        return err->status;
    }
    for (int y = 0; y < s->image->height_px; y++)
        memcpy(fr_image_at(j->image, 0, y), fr_image_at(s->image, 0, y),
               3 * (size_t)s->image->width_px);
    fr_worker_submit(s->writer, run_png_job, free_png_job, j);
    return fr_worker_status(s->writer, err);
}

/* Waits for queued writes; the first write error, if any. */
static fr_status session_close(session *s, fr_error *err)
{
    fr_status st = fr_worker_finish(s->writer, err);
    s->writer = NULL;
    fr_image_destroy(s->image);
    fr_renderer_destroy(s->renderer);
    return st;
}

static fr_status session_renderer(session *s, fr_error *err)
{
    if (s->renderer)
        return FR_OK;
    s->renderer = fr_renderer_create(NULL, err);
    if (!s->renderer)
        return err->status;
    s->image = fr_image_create(1, 1, err);
    return s->image ? FR_OK : err->status;
}

static void print_warning(void *ctx, const char *line)
{
    fprintf(stderr, "flatride: warning: %s: %s\n", (const char *)ctx, line);
}

static const fr_option figure_options[] = {
    {"vehicle", 'v', true, true, "VEHICLE  built-in name or vehicle file (INI); up to 8 to compare"},
    {"set", 0, true, true, "KEY=VALUE  override a vehicle or study key for this run"},
    {"output", 'o', true, false, "FILE  output file"},
    {"width", 0, true, false, "PX  image width (figures)"},
    {"height", 0, true, false, "PX  image height (figures)"},
    {"scale", 0, true, false, "S  size factor for fonts and lines, e.g. 2 for HiDPI"},
    {"format", 0, true, false, "csv|json  data format (data)"},
    {"units", 0, true, false, "si|imperial  one unit system for every vehicle (default: the "
                              "first vehicle's)"},
    {"help", 'h', false, false, "this text"},
};
enum { N_FIGURE_OPTIONS = sizeof figure_options / sizeof figure_options[0] };

static void print_options(FILE *f, const char *synopsis)
{
    fprintf(f, "usage: %s\n", synopsis);
    for (size_t i = 0; i < N_FIGURE_OPTIONS; i++) {
        const fr_option *o = &figure_options[i];
        if (o->short_name)
            fprintf(f, "  -%c, --%-8s %s\n", o->short_name, o->long_name, o->help);
        else
            fprintf(f, "      --%-8s %s\n", o->long_name, o->help);
    }
}

typedef enum { MODE_FIGURE, MODE_DATA } item_mode;

/* `figure NAME -v A -v B ...` / `data NAME -v A -v B ...`: one picture or one export for
 * several vehicles, all in one unit system. */
static fr_status run_compare(session *s, item_mode mode, const fr_figure_def *def,
                             const fr_args *a, const fr_item_request *size, const char *format,
                             fr_error *err)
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
    fr_status st = mode == MODE_FIGURE ? session_renderer(s, err) : FR_OK;
    fr_dataset *data[FR_COMPARE_MAX_VEHICLES] = {0};
    fr_item_request req = *size;
    req.def = def;
    req.vehicle = vs.vehicles[0];
    if (st == FR_OK)
        st = fr_item_produce_compare(mode == MODE_FIGURE ? s->renderer : NULL, &req,
                                     (const fr_vehicle *const *)vs.vehicles, vs.names_p,
                                     (size_t)n, mode == MODE_FIGURE ? s->image : NULL, data,
                                     NULL, print_warning, (void *)def->name, err);
    const char *out = fr_args_value(a, "output");
    if (st == FR_OK && mode == MODE_FIGURE) {
        char path[4096];
        if (!out) {
            st = fr_mkdir_p("out", err);
            snprintf(path, sizeof path, "out/%s.png", def->name);
            out = path;
        }
        if (st == FR_OK)
            st = write_png(s, out, err);
    } else if (st == FR_OK) {
        fr_strbuf sb = {0};
        st = strcmp(format, "json") == 0
                 ? fr_dataset_write_json_many((const fr_dataset *const *)data, vs.names_p,
                                              (size_t)n, &sb, err)
                 : fr_dataset_write_csv_many((const fr_dataset *const *)data, vs.names_p,
                                             (size_t)n, &sb, err);
        if (st == FR_OK && sb.failed)
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        if (st == FR_OK) {
            if (out && strcmp(out, "-") != 0)
                st = fr_file_write_atomic(out, sb.data, sb.len, err);
            else if (fwrite(fr_strbuf_cstr(&sb), 1, sb.len, stdout) != sb.len ||
                     fflush(stdout) != 0)
                st = fr_error_set(err, FR_ERR_IO, "stdout: %s", strerror(errno));
        }
        fr_strbuf_free(&sb);
    }
    for (int i = 0; i < n; i++)
        fr_dataset_destroy(data[i]);
    fr_cli_vehicles_free(&vs);
    return st;
}

/* One `figure` or `data` command; messages go to err (the caller prints them). */
static fr_status run_item(session *s, item_mode mode, int argc, char **argv, fr_error *err)
{
    fr_args a;
    if (fr_args_parse(&a, figure_options, N_FIGURE_OPTIONS, argc, argv, err) != FR_OK)
        return err->status;
    const char *what = mode == MODE_FIGURE ? "figure" : "data";
    if (fr_args_has(&a, "help")) {
        print_options(stdout, mode == MODE_FIGURE ? "flatride figure NAME [OPTIONS]"
                                                  : "flatride data NAME [OPTIONS]");
        return FR_OK;
    }
    if (a.n_positional != 1)
        return fr_error_set(err, FR_ERR_USAGE, "%s needs exactly one NAME (see flatride list)",
                            what);
    const char *name = a.positional[0];
    const fr_figure_def *def = fr_catalogue_find(name);
    if (!def)
        return fr_error_set(err, FR_ERR_USAGE, "unknown figure or table '%s' (see flatride list)",
                            name);
    if (mode == MODE_FIGURE && def->kind != FR_ITEM_FIGURE)
        return fr_error_set(err, FR_ERR_USAGE, "'%s' is a table: use flatride data %s", name,
                            name);
    long width = 0, height = 0;
    double scale = 1.0;
    const char *v;
    if ((v = fr_args_value(&a, "width")) &&
        fr_args_int("width", v, 1, FR_IMAGE_MAX_SIDE_PX, &width, err) != FR_OK)
        return err->status;
    if ((v = fr_args_value(&a, "height")) &&
        fr_args_int("height", v, 1, FR_IMAGE_MAX_SIDE_PX, &height, err) != FR_OK)
        return err->status;
    if ((v = fr_args_value(&a, "scale")) &&
        fr_args_double("scale", v, 0.25, 8.0, &scale, err) != FR_OK)
        return err->status;
    const char *format = fr_args_value(&a, "format");
    if (mode == MODE_FIGURE && format)
        return fr_error_set(err, FR_ERR_USAGE, "--format is for 'flatride data'");
    if (mode == MODE_DATA && (fr_args_has(&a, "width") || fr_args_has(&a, "height") ||
                              fr_args_has(&a, "scale")))
        return fr_error_set(err, FR_ERR_USAGE, "--width, --height and --scale are for figures");
    if (!format)
        format = "csv";
    if (strcmp(format, "csv") != 0 && strcmp(format, "json") != 0)
        return fr_error_set(err, FR_ERR_USAGE, "--format: '%s' is not csv or json", format);
    /* The image size is checked before anything is computed or allocated. */
    int w = width ? (int)width : def->width_px, h = height ? (int)height : def->height_px;
    if (mode == MODE_FIGURE &&
        fr_image_bytes((int)(w * scale + 0.5), (int)(h * scale + 0.5), 4) == 0)
        return fr_error_set(err, FR_ERR_USAGE,
                            "image %dx%d px at scale %g exceeds %d px per side", w, h, scale,
                            FR_IMAGE_MAX_SIDE_PX);

    if (fr_args_count(&a, "vehicle") > 1) {
        fr_item_request size = {.width_px = (int)width, .height_px = (int)height, .scale = scale};
        return run_compare(s, mode, def, &a, &size, format, err);
    }
    const char *const *sets;
    int n_sets = fr_args_values(&a, "set", &sets);
    fr_vehicle *veh = fr_cli_vehicle(fr_args_value(&a, "vehicle"), def->default_vehicle, sets,
                                     n_sets, err);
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
    if (mode == MODE_FIGURE && session_renderer(s, err) != FR_OK) {
        fr_vehicle_destroy(veh);
        return err->status;
    }
    fr_item_request req = {.def = def, .vehicle = veh, .width_px = (int)width,
                           .height_px = (int)height, .scale = scale};
    fr_dataset *data = NULL;
    fr_status st = fr_item_produce(mode == MODE_FIGURE ? s->renderer : NULL, &req,
                                   mode == MODE_FIGURE ? s->image : NULL, &data, print_warning,
                                   (void *)name, NULL, err);
    fr_vehicle_destroy(veh);
    if (st != FR_OK)
        return st;

    const char *out = fr_args_value(&a, "output");
    if (mode == MODE_FIGURE) {
        char path[4096];
        if (!out) {
            if (fr_mkdir_p("out", err) != FR_OK) {
                fr_dataset_destroy(data);
                return err->status;
            }
            snprintf(path, sizeof path, "out/%s.png", name);
            out = path;
        }
        st = write_png(s, out, err);
    } else {
        fr_strbuf sb = {0};
        st = strcmp(format, "json") == 0 ? fr_dataset_write_json(data, &sb, err)
                                         : fr_dataset_write_csv(data, &sb, err);
        if (st == FR_OK && sb.failed)
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        if (st == FR_OK) {
            if (out && strcmp(out, "-") != 0) {
                st = fr_file_write_atomic(out, sb.data, sb.len, err);
            } else if (fwrite(fr_strbuf_cstr(&sb), 1, sb.len, stdout) != sb.len ||
                       fflush(stdout) != 0) {
                st = fr_error_set(err, FR_ERR_IO, "stdout: %s", strerror(errno));
            }
        }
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

enum { BATCH_MAX_WORDS = 128, BATCH_MAX_LINE = 8192 };

/* Split a line into words at blanks; single or double quotes group words. */
static int split_words(char *line, char **words, int max, const char **problem)
{
    int n = 0;
    char *p = line, *w = line;
    while (*p) {
        while (*p == ' ' || *p == '\t')
            p++;
        if (!*p || *p == '#')
            break;
        if (n == max) {
            *problem = "too many words";
            return -1;
        }
        words[n++] = w;
        while (*p && *p != ' ' && *p != '\t') {
            if (*p == '"' || *p == '\'') {
                char q = *p++;
                while (*p && *p != q)
                    *w++ = *p++;
                if (*p != q) {
                    *problem = "unterminated quote";
                    return -1;
                }
                p++;
            } else {
                *w++ = *p++;
            }
        }
        if (*p)
            p++;
        *w++ = '\0';
    }
    return n;
}

/* Read the batch lines of f. Commands (non-blank, non-comment lines) are numbered from 0; those
 * with a number in [begin, end) run (run = false: only checked and counted). *count gets the
 * number of commands. */
static fr_status batch_lines(session *s, FILE *f, const char *shown, bool run, size_t begin,
                             size_t end, size_t *count, fr_error *err)
{
    char where[256] = "";
    s->where = where;
    char *line = malloc(BATCH_MAX_LINE);
    fr_status st = line ? FR_OK : fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    size_t command = 0;
    for (int lineno = 1; st == FR_OK && fgets(line, BATCH_MAX_LINE, f); lineno++) {
        size_t len = strlen(line);
        if (len && line[len - 1] == '\n')
            line[--len] = '\0';
        else if (!feof(f)) {
            st = fr_error_set_at(err, FR_ERR_INPUT, shown, lineno, "line longer than %d bytes",
                                 BATCH_MAX_LINE - 2);
            break;
        }
        char *words[BATCH_MAX_WORDS];
        const char *problem = NULL;
        int n = split_words(line, words, BATCH_MAX_WORDS, &problem);
        if (n < 0) {
            st = fr_error_set_at(err, FR_ERR_INPUT, shown, lineno, "%s", problem);
            break;
        }
        if (n == 0)
            continue;
        item_mode mode;
        if (!strcmp(words[0], "figure"))
            mode = MODE_FIGURE;
        else if (!strcmp(words[0], "data"))
            mode = MODE_DATA;
        else {
            st = fr_error_set_at(err, FR_ERR_INPUT, shown, lineno,
                                 "'%s': a batch line is 'figure ...' or 'data ...'", words[0]);
            break;
        }
        size_t index = command++;
        if (!run || index < begin || index >= end)
            continue;
        snprintf(where, sizeof where, "%s:%d", shown, lineno);
        st = run_item(s, mode, n - 1, words + 1, err);
        if (st != FR_OK && !strstr(err->message, where))
            fr_error_prefix(err, "%s", where);
    }
    if (st == FR_OK && ferror(f))
        st = fr_error_set(err, FR_ERR_IO, "%s: read error", shown);
    free(line);
    s->where = NULL;
    *count = command;
    return st;
}

static const fr_option batch_options[] = {
    {"shard", 0, true, false, "K/N  run only shard K of N of the commands"},
    {"help", 'h', false, false, "this text"},
};

int fr_cmd_batch(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    if (fr_args_parse(&a, batch_options, 2, argc, argv, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        puts("usage: flatride batch [--shard K/N] FILE|-\n"
             "Each line is a 'figure ...' or 'data ...' command as on the command line;\n"
             "blank lines and lines starting with # are skipped. Stops at the first error.\n"
             "--shard K/N runs the K-th of N contiguous blocks of the commands: the shards'\n"
             "files are the unsharded run's, and their standard outputs, joined in K order,\n"
             "are its standard output.");
        return FR_EXIT_OK;
    }
    if (a.n_positional != 1) {
        fr_error_set(&err, FR_ERR_USAGE, "batch needs one FILE (or - for standard input)");
        return fr_cli_fail(&err);
    }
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
    struct stat st_in;
    if (f != stdin && fstat(fileno(f), &st_in) == 0 && S_ISDIR(st_in.st_mode)) {
        fclose(f);
        fr_error_set(&err, FR_ERR_INPUT, "%s: is a directory, not a batch file", path);
        return fr_cli_fail(&err);
    }
    const char *shown = f == stdin ? "<stdin>" : path;
    session s = {0};
    size_t commands = 0, begin = 0, end = (size_t)-1;
    fr_status st = FR_OK;
    if (shard) {
        /* the partition needs the number of commands: count them, then read again */
        st = batch_lines(&s, f, shown, false, 0, 0, &commands, &err);
        fr_sweep_shard_range(commands, k, n_shards, &begin, &end);
        if (st == FR_OK && fseek(f, 0, SEEK_SET) != 0)
            st = fr_error_set(&err, FR_ERR_IO, "%s: cannot read twice: %s", shown,
                              strerror(errno));
    }
    /* Two queued images at most: about 10 MB at the standard size. */
    if (st == FR_OK && !(s.writer = fr_worker_start(2, &err)))
        st = fr_error_set(&err, FR_ERR_NOMEM, "out of memory");
    if (st == FR_OK)
        st = batch_lines(&s, f, shown, true, begin, end, &commands, &err);
    if (f != stdin)
        fclose(f);
    fr_status closed = session_close(&s, &err);
    return st == FR_OK && closed == FR_OK ? FR_EXIT_OK : fr_cli_fail(&err);
}
