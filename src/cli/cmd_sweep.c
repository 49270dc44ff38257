/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride sweep (a parameter study) and flatride merge (its shards back into one output). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "progress.h"
#include "commands.h"
#include "io_guard.h"
#include "flatride/chart.h"
#include "flatride/draw.h"
#include "flatride/fileio.h"
#include "flatride/output.h"
#include "flatride/strbuf.h"
#include "flatride/sweep.h"
#include "flatride/vehicle.h"

enum { SHOWN_GAPS = 5 };

const fr_option fr_cli_sweep_options[] = {
    {"metric", 'm', true, true, "NAME[,NAME...]  scalars of `flatride data` to compute", FR_IO_NONE},
    {"vehicle", 'v', true, false, "VEHICLE  built-in name or vehicle file (default jaguar)",
     FR_IO_IN_VEHICLE},
    {"set", 0, true, true, "KEY=VALUE  override a key for the whole sweep", FR_IO_NONE},
    {"output", 'o', true, false, "FILE  .png (chart), .csv or .json (every point); default "
                                 "CSV on stdout", FR_IO_OUT_FILE},
    {"format", 0, true, false, "png|csv|json  instead of the extension", FR_IO_NONE},
    {"shard", 0, true, false, "K/N  compute only shard K of N (merge with flatride merge)", FR_IO_NONE},
    {"width", 0, true, false, "PX  chart width", FR_IO_NONE},
    {"height", 0, true, false, "PX  chart height", FR_IO_NONE},
    {"scale", 0, true, false, "S  chart size factor (2 = HiDPI)", FR_IO_NONE},
    {"map", 0, false, false, "a heat map of one metric over a grid of two keys (.png)", FR_IO_NONE},
    {"quiet", 'q', false, false, "no warnings or progress on stderr (errors only)", FR_IO_NONE},
    {"jobs", 'j', true, false, "N  threads computing points (default: the cores, at most 8); "
                               "the output is the same bytes for any N", FR_IO_NONE},
    {"progress", 0, false, false, "show progress on stderr also when it is not a terminal",
     FR_IO_NONE},
    {"metrics", 0, false, false, "list the metrics of the vehicle, with units", FR_IO_NONE},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
enum { N_SWEEP_OPTIONS = sizeof fr_cli_sweep_options / sizeof fr_cli_sweep_options[0] };
const size_t fr_cli_sweep_n_options = N_SWEEP_OPTIONS;

static void sweep_help(void)
{
    puts("usage: flatride sweep KEY=FROM..TO[unit][:N|/STEP] [KEY2=...] --metric NAME[,NAME...]\n"
         "                      [-v VEHICLE] [-o FILE.png|.csv|.json] [--shard K/N]\n"
         "       flatride sweep --metrics [-v VEHICLE]\n"
         "KEY is any numeric key of `flatride vehicle keys`, as --set takes it; a list A,B,C[unit]\n"
         "instead of a range; a second key makes a grid (one curve per value). A point a model\n"
         "refuses is a gap with a note, not an error. Example:\n"
         "  flatride sweep front.ride_rate=20..40kN/m:21 --metric pitch_freq_hz,bounce_freq_hz"
         " -v jaguar -o pitch.png");
    fr_args_print_options(stdout, fr_cli_sweep_options, N_SWEEP_OPTIONS);
}

typedef enum { OUT_CSV, OUT_JSON, OUT_PNG } out_format;

static fr_status pick_format(const char *format, const char *out, out_format *f, fr_error *err)
{
    const char *name = format;
    if (!name) {
        const char *dot = out ? strrchr(out, '.') : NULL;
        if (!out || strcmp(out, "-") == 0)
            name = "csv";
        else if (!dot || strchr(dot, '/'))
            return fr_error_set(err, FR_ERR_USAGE,
                                "-o %s: no extension; use .png, .csv or .json, or --format", out);
        else
            name = dot + 1;
    }
    if (strcmp(name, "png") == 0)
        *f = OUT_PNG;
    else if (strcmp(name, "csv") == 0)
        *f = OUT_CSV;
    else if (strcmp(name, "json") == 0)
        *f = OUT_JSON;
    else
        return fr_error_set(err, FR_ERR_USAGE, "%s '%s': sweep writes png, csv or json",
                            format ? "--format" : "-o: extension", name);
    return FR_OK;
}

static fr_status write_text(const char *out, const fr_strbuf *sb, fr_error *err)
{
    if (sb->failed)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    if (out && strcmp(out, "-") != 0)
        return fr_file_write_atomic(out, sb->data, sb->len, err);
    if (fwrite(fr_strbuf_cstr(sb), 1, sb->len, stdout) != sb->len || fflush(stdout) != 0)
        return fr_error_set(err, FR_ERR_IO, "stdout: %s", strerror(errno));
    return FR_OK;
}

/* The chart, drawn by the one renderer this process makes, after every point is computed. */
static fr_status write_chart(const fr_sweep *s, const fr_args *a, const char *out,
                             fr_error *err)
{
    int w = 0, h = 0;
    double scale = 1.0;
    if (fr_args_image_size(a, FR_CHART_STANDARD_WIDTH_PX, FR_CHART_STANDARD_HEIGHT_PX, &w, &h,
                           &scale, err) != FR_OK)
        return err->status;
    w = w ? w : FR_CHART_STANDARD_WIDTH_PX;
    h = h ? h : FR_CHART_STANDARD_HEIGHT_PX;
    fr_chart *chart = NULL;
    if ((fr_args_has(a, "map") ? fr_sweep_chart_map(s, w, h, scale, &chart, err)
                               : fr_sweep_chart(s, w, h, scale, &chart, err)) != FR_OK)
        return err->status;
    for (size_t i = 0; !fr_args_has(a, "quiet") && i < fr_chart_warning_count(chart); i++)
        fprintf(stderr, "flatride: warning: sweep chart: %s\n", fr_chart_warning_at(chart, i));
    fr_output *o = fr_output_open(FR_OUTPUT_PNG, NULL, err); /* sweep charts are PNG */
    fr_drawlist *dl = NULL;
    fr_output_page *page = NULL;
    fr_status st = o ? fr_chart_emit(chart, fr_output_fontset(o), &dl, err) : err->status;
    if (st == FR_OK)
        st = fr_output_draw(o, dl, NULL, &page, err);
    uint8_t *bytes = NULL;
    size_t n_bytes = 0;
    if (st == FR_OK)
        st = fr_output_page_encode(page, &bytes, &n_bytes, err);
    if (st == FR_OK)
        st = fr_file_write_atomic(out, bytes, n_bytes, err);
    free(bytes);
    fr_output_page_free(page);
    fr_drawlist_destroy(dl);
    fr_output_close(o);
    fr_chart_destroy(chart);
    return st;
}

static fr_status add_metrics(fr_sweep *s, const fr_args *a, fr_error *err)
{
    const char *const *lists;
    int n = fr_args_values(a, "metric", &lists);
    if (n == 0)
        return fr_error_set(err, FR_ERR_USAGE,
                            "sweep needs --metric NAME (see flatride sweep --metrics)");
    for (int i = 0; i < n; i++) {
        char buf[1024];
        snprintf(buf, sizeof buf, "%s", lists[i]);
        for (char *save = NULL, *m = strtok_r(buf, ",", &save); m; m = strtok_r(NULL, ",", &save))
            if (fr_sweep_add_metric(s, m, err) != FR_OK)
                return err->status;
    }
    return FR_OK;
}

static fr_status run_sweep(const fr_args *a, fr_error *err)
{
    if (fr_args_count(a, "vehicle") > 1)
        return fr_error_set(err, FR_ERR_USAGE,
                            "sweep takes one -v VEHICLE (sweep each, or compare vehicles with "
                            "figure/data -v A -v B)");
    const char *const *sets;
    int n_sets = fr_args_values(a, "set", &sets);
    fr_vehicle *veh = fr_cli_vehicle_warn(fr_args_value(a, "vehicle"), "jaguar", sets, n_sets,
                                          !fr_args_has(a, "quiet"), err);
    if (!veh)
        return err->status;
    if (fr_args_has(a, "metrics")) {
        fr_strbuf sb = {0};
        fr_strbuf_appendf(&sb, "%-44s %-9s %-17s %s\n", "metric", "unit", "from", "meaning");
        fr_status st = fr_sweep_list_metrics(veh, &sb, err);
        if (st == FR_OK)
            st = write_text(NULL, &sb, err);
        fr_strbuf_free(&sb);
        fr_vehicle_destroy(veh);
        return st;
    }
    const char *out = fr_args_value(a, "output");
    out_format format = OUT_CSV;
    if (pick_format(fr_args_value(a, "format"), out, &format, err) != FR_OK) {
        fr_vehicle_destroy(veh);
        return err->status;
    }
    if (format == OUT_PNG && !out) {
        fr_vehicle_destroy(veh);
        return fr_error_set(err, FR_ERR_USAGE, "--format png needs -o FILE");
    }
    unsigned k = 1, n = 1;
    const char *shard = fr_args_value(a, "shard");
    if (shard && fr_cli_shard(shard, &k, &n, err) != FR_OK) {
        fr_vehicle_destroy(veh);
        return err->status;
    }
    if (fr_args_has(a, "map") && format != OUT_PNG) {
        fr_vehicle_destroy(veh);
        return fr_error_set(err, FR_ERR_USAGE, "--map draws a chart: write -o FILE.png");
    }
    if (shard && format == OUT_PNG) {
        fr_vehicle_destroy(veh);
        return fr_error_set(err, FR_ERR_USAGE,
                            "--shard writes CSV or JSON (merge the shards, then chart)");
    }
    fr_sweep *s = fr_sweep_create(veh, err);
    fr_vehicle_destroy(veh);
    if (!s || fr_sweep_set_overrides(s, sets, (size_t)n_sets, err) != FR_OK) {
        fr_sweep_destroy(s);
        return err->status;
    }
    fr_status st = a->n_positional > 0
                       ? FR_OK
                       : fr_error_set(err, FR_ERR_USAGE,
                                      "sweep needs KEY=FROM..TO (see flatride sweep --help)");
    for (int i = 0; st == FR_OK && i < a->n_positional; i++)
        st = fr_sweep_add_axis(s, a->positional[i], err);
    if (st == FR_OK)
        st = add_metrics(s, a, err);
    /* a chart that cannot be drawn is refused before any point is computed */
    if (st == FR_OK && format == OUT_PNG && !fr_args_has(a, "map"))
        st = fr_sweep_chart_check(s, err);
    size_t begin = 0, end = 0;
    if (st == FR_OK) {
        fr_sweep_shard_range(fr_sweep_point_count(s), k, n, &begin, &end);
        fr_cli_progress progress;
        fr_cli_progress_init(&progress, a, "sweep", "points");
        fr_sweep_run_opts opts = {.progress = fr_cli_progress_update,
                                  .progress_ctx = &progress};
        st = fr_cli_jobs(a, &opts.n_jobs, err);
        if (st == FR_OK)
            st = fr_sweep_run_jobs(s, begin, end, &opts, err);
        fr_cli_progress_end(&progress);
    }
    if (st == FR_OK) {
        size_t shown = 0, gaps = 0;
        for (size_t p = begin; p < end; p++) {
            const char *note = fr_sweep_note(s, p);
            if (!note)
                continue;
            if (gaps++ < SHOWN_GAPS && !fr_args_has(a, "quiet")) {
                char where[512];
                fr_sweep_point_text(s, p, where, sizeof where);
                fprintf(stderr, "flatride: warning: sweep point %zu (%s) is a gap: %s\n", p,
                        where, note);
                shown++;
            }
        }
        if (gaps > shown && !fr_args_has(a, "quiet"))
            fprintf(stderr, "flatride: warning: %zu more gaps (each point's note is in the CSV "
                            "or JSON)\n",
                    gaps - shown);
        if (format == OUT_PNG) {
            st = write_chart(s, a, out, err);
        } else {
            fr_strbuf sb = {0};
            st = fr_sweep_write(s, format == OUT_JSON ? FR_SWEEP_JSON : FR_SWEEP_CSV, begin, end,
                                &sb, err);
            if (st == FR_OK)
                st = write_text(out, &sb, err);
            fr_strbuf_free(&sb);
        }
    }
    fr_sweep_destroy(s);
    return st;
}

int fr_cmd_sweep(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    if (fr_args_parse(&a, fr_cli_sweep_options, N_SWEEP_OPTIONS, argc, argv, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        sweep_help();
        return FR_EXIT_OK;
    }
    if (fr_io_guard_args(&a, FR_IO_NONE, NULL, FR_IO_FILE, &err) != FR_OK)
        return fr_cli_fail(&err);
    return run_sweep(&a, &err) == FR_OK ? FR_EXIT_OK : fr_cli_fail(&err);
}

const fr_option fr_cli_merge_options[] = {
    {"output", 'o', true, false, "FILE  the merged output (default stdout)", FR_IO_OUT_FILE},
    {"quiet", 'q', false, false, "no messages but errors (merge prints none other)",
     FR_IO_NONE},
    {"inputs", 0, true, false, "FILE  more shard outputs, one name a line ('-': stdin)",
     FR_IO_IN_SHARD},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
const size_t fr_cli_merge_n_options = sizeof fr_cli_merge_options / sizeof fr_cli_merge_options[0];

enum { MERGE_MAX_BYTES = 1 << 30, MERGE_MAX_LIST_BYTES = 1 << 28 };

/* Shard outputs read from files one at a time, the merge written to a stream. */
typedef struct merge_files {
    const char *const *names;
    char *text;  /* the input loaded now */
    FILE *out;
    const char *out_name;
} merge_files;

static fr_status merge_load(void *ctx, size_t i, const char **text, size_t *len, fr_error *err)
{
    merge_files *m = ctx;
    free(m->text);
    m->text = NULL;
    if (fr_file_read(m->names[i], MERGE_MAX_BYTES, &m->text, len, err) != FR_OK)
        return err->status;
    *text = m->text;
    return FR_OK;
}

static void merge_release(void *ctx, size_t i)
{
    (void)i;
    merge_files *m = ctx;
    free(m->text);
    m->text = NULL;
}

static fr_status merge_write(void *ctx, const char *bytes, size_t n, fr_error *err)
{
    merge_files *m = ctx;
    if (fwrite(bytes, 1, n, m->out) != n)
        return fr_error_set(err, FR_ERR_IO, "%s: %s", m->out_name, strerror(errno));
    return FR_OK;
}

/* The positional names, then those of --inputs (one a line, blank lines skipped). The list
 * file's text is kept in *list_text: the names point into it. */
static fr_status merge_names(const fr_args *a, char **list_text, const char ***names_out,
                             size_t *n_out, fr_error *err)
{
    const char *list = fr_args_value(a, "inputs");
    size_t len = 0, n = (size_t)a->n_positional;
    *list_text = NULL;
    if (list) {
        fr_status st = fr_file_read(strcmp(list, "-") == 0 ? "/dev/stdin" : list,
                                    MERGE_MAX_LIST_BYTES, list_text, &len, err);
        if (st != FR_OK)
            return st;
        for (size_t i = 0; i < len; i++)
            n += (*list_text)[i] == '\n';
        n++;
    }
    const char **names = malloc((n ? n : 1) * sizeof *names);
    if (!names)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    size_t k = 0;
    for (int i = 0; i < a->n_positional; i++)
        names[k++] = a->positional[i];
    for (char *p = *list_text, *end = p ? p + len : NULL; p && p < end;) {
        char *e = memchr(p, '\n', (size_t)(end - p));
        if (!e)
            e = end;
        *e = '\0';
        if (*p)
            names[k++] = p;
        p = e + 1;
    }
    *names_out = names;
    *n_out = k;
    return FR_OK;
}

static fr_status run_merge(const fr_args *a, fr_error *err)
{
    char *list_text = NULL;
    const char **names = NULL;
    size_t n = 0;
    if (merge_names(a, &list_text, &names, &n, err) != FR_OK)
        return err->status;
    fr_status st = n ? FR_OK
                     : fr_error_set(err, FR_ERR_USAGE,
                                    "merge needs the shards' outputs (see merge --help)");
    if (st == FR_OK) {
        /* the shards named on the command line and in the --inputs list alike */
        fr_io_set io = {0};
        fr_io_add_args(&io, a, FR_IO_IN_SHARD);
        for (size_t i = (size_t)a->n_positional; i < n; i++)
            fr_io_add_input(&io, "--inputs shard", names[i], FR_IO_FILE);
        st = fr_io_refuse_overlap(&io, err);
        fr_io_set_free(&io);
    }
    const char *out = fr_args_value(a, "output");
    bool to_stdout = !out || strcmp(out, "-") == 0;
    fr_atomic *file = NULL;
    if (st == FR_OK && !to_stdout && !(file = fr_atomic_open(out, err)))
        st = err->status;
    merge_files m = {.names = names, .out = file ? fr_atomic_stream(file) : stdout,
                     .out_name = to_stdout ? "stdout" : out};
    fr_sweep_merge_io io = {.ctx = &m, .load = merge_load, .release = merge_release,
                            .write = merge_write};
    if (st == FR_OK)
        st = fr_sweep_merge_stream(n, names, &io, err);
    if (st == FR_OK && file) {
        st = fr_atomic_commit(file, err);
        file = NULL;
    }
    if (st == FR_OK && to_stdout && fflush(stdout) != 0)
        st = fr_error_set(err, FR_ERR_IO, "stdout: %s", strerror(errno));
    fr_atomic_abort(file);
    free(m.text);
    free(names);
    free(list_text);
    return st;
}

int fr_cmd_merge(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    if (fr_args_parse(&a, fr_cli_merge_options, fr_cli_merge_n_options, argc, argv, &err) != FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        puts("usage: flatride merge SHARD_OUTPUT... [--inputs LIST] [-o FILE]\n"
             "Joins the CSV or JSON outputs of `flatride sweep --shard K/N` (in any order) into\n"
             "exactly the bytes of the unsharded sweep; every point must appear once, and every\n"
             "output be of the same study (the first field that differs is named). For more\n"
             "shards than a command line holds, list them: printf '%s\\n' part*.csv |\n"
             "flatride merge --inputs - -o study.csv (inputs are read one at a time).");
        fr_args_print_options(stdout, fr_cli_merge_options, fr_cli_merge_n_options);
        return FR_EXIT_OK;
    }
    return run_merge(&a, &err) == FR_OK ? FR_EXIT_OK : fr_cli_fail(&err);
}
