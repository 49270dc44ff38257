/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "check_list.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "commands.h"
#include "outformat.h"
#include "paper.h"
#include "flatride/spell.h"
#include "flatride/strbuf.h"
#include "flatride/fileio.h"
#include "flatride/grow.h"
#include "flatride/hash.h"
#include "flatride/chart.h"
#include "flatride/image.h"
#include "flatride/utf8.h"
#include "flatride/vehicle.h"

enum { LIST_MAX_BYTES = 4 << 20, LIST_MAX_WORDS = 128, LIST_MAX_CASES = 10000 };

/* A check-list line is a `figure` or `data` command as on the command line: it is read with
 * the very option table those commands use (fr_cli_figure_options), so every option they take
 * is an option of a line. Each option of that table must be named here with what the check
 * does with it; an option added to the table and not here is refused with a message saying
 * so, and tests/check/check_list_options.sh (which reads the table through `figure --help`)
 * fails until it is. */
typedef enum line_use {
    USE_FIGURE,   /* changes what is drawn or computed: part of the case */
    USE_OUTPUT,   /* chooses the file format (-o's extension, --format): checked as written */
    USE_REFUSED,  /* means nothing to a check */
    USE_IGNORED   /* changes only what the command prints on stderr: accepted, no effect */
} line_use;

static const struct {
    const char *long_name;
    line_use use;
} line_options[] = {
    {"vehicle", USE_FIGURE}, {"set", USE_FIGURE},    {"width", USE_FIGURE},
    {"height", USE_FIGURE},  {"scale", USE_FIGURE},  {"units", USE_FIGURE},
    {"output", USE_OUTPUT},  {"format", USE_OUTPUT}, {"help", USE_REFUSED},
    {"size", USE_FIGURE},    {"font-size", USE_FIGURE}, {"dpi", USE_FIGURE},
    {"no-title", USE_FIGURE}, {"legend", USE_FIGURE}, {"tidy", USE_OUTPUT},
    {"table", USE_OUTPUT},   {"quiet", USE_IGNORED},
};

/* The use of an option of the figure table, or -1 when this file does not know it. */
static int option_use(const char *long_name)
{
    for (size_t i = 0; i < sizeof line_options / sizeof line_options[0]; i++)
        if (strcmp(line_options[i].long_name, long_name) == 0)
            return (int)line_options[i].use;
    return -1;
}

/* Whether fr_cli_split_words would read word differently if written bare. */
static bool needs_quotes(const char *word)
{
    return !word[0] || word[0] == '#' || strpbrk(word, " \t'\"") != NULL;
}

/* The line as its manifest key: the words joined by one space, each written so that
 * fr_cli_split_words reads it back as the same word (bare, or in double quotes, or, for
 * a '"', in single quotes), so reformatting a line (spacing, quoting) does not make it another
 * case and the key read as a line is the same line. */
static char *normalised(char **words, int n)
{
    size_t cap = 1;
    for (int i = 0; i < n; i++)
        cap += 3 * strlen(words[i]) + 3; /* at worst each byte its own quoted run */
    char *s = malloc(cap), *p = s;
    if (!s)
        return NULL;
    for (int i = 0; i < n; i++) {
        if (i)
            *p++ = ' ';
        const char *w = words[i];
        if (!needs_quotes(w)) {
            size_t len = strlen(w);
            memcpy(p, w, len);
            p += len;
            continue;
        }
        if (!*w) {
            *p++ = '"';
            *p++ = '"';
        }
        /* Runs of the word, each in the quote it does not contain: "..." unless the run is
         * of '"', which goes in '...'. Adjacent quoted runs make one word. */
        while (*w) {
            char q = *w == '"' ? '\'' : '"';
            *p++ = q;
            while (*w && *w != q)
                *p++ = *w++;
            *p++ = q;
        }
    }
    *p = '\0';
    return s;
}

/* The vehicle files a line names: their paths (joined by ", ") and sha256 (one file: its
 * sha256; several: the sha256 of their sha256s, one a line). */
/* Remember a vehicle file of the list (each once), so that no output of the run replaces it. */
static fr_status note_file(fr_cli_check_list *list, const char *path, fr_error *err)
{
    for (size_t i = 0; i < list->n_files; i++)
        if (strcmp(list->files[i], path) == 0)
            return FR_OK;
    char **p = realloc(list->files, (list->n_files + 1) * sizeof *p);
    if (!p)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    list->files = p;
    if (!(list->files[list->n_files] = fr_str_dup(path)))
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    list->n_files++;
    return FR_OK;
}

static fr_status hash_inputs(const char *const *specs, int n, fr_check_case *c,
                             fr_cli_check_list *list, fr_error *err)
{
    fr_strbuf paths = {0}, hashes = {0};
    char hex[FR_SHA256_HEX];
    int files = 0;
    fr_status st = FR_OK;
    for (int i = 0; st == FR_OK && i < n; i++) {
        if (!fr_vehicle_spec_is_file(specs[i]))
            continue;
        struct stat sb;
        if (stat(specs[i], &sb) != 0 || !S_ISREG(sb.st_mode))
            st = fr_error_set(err, FR_ERR_INPUT, "%s: no such vehicle file", specs[i]);
        else
            st = fr_sha256_file_hex(specs[i], hex, err);
        if (st == FR_OK)
            st = note_file(list, specs[i], err);
        if (st != FR_OK)
            break;
        if (files++)
            fr_strbuf_append(&paths, ", ");
        fr_strbuf_append(&paths, specs[i]);
        fr_strbuf_appendf(&hashes, "%s\n", hex);
    }
    if (st == FR_OK && files) {
        if (paths.failed || hashes.failed || !(c->input_path = fr_str_dup(fr_strbuf_cstr(&paths))))
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        else if (files == 1)
            memcpy(c->input_sha256, hex, FR_SHA256_HEX);
        else
            fr_sha256_hex(hashes.data, hashes.len, c->input_sha256);
    }
    fr_strbuf_free(&paths);
    fr_strbuf_free(&hashes);
    return st;
}

/* The first word: figure or data, with a suggestion as on the command line. */
static fr_status line_command(const char *word, bool *data, fr_error *err)
{
    static const char *const commands[] = {"figure", "data"};
    for (int i = 0; i < 2; i++)
        if (strcmp(word, commands[i]) == 0) {
            *data = i == 1;
            return FR_OK;
        }
    const char *near = NULL;
    size_t best = fr_spell_limit(word) + 1;
    for (int i = 0; i < 2; i++) {
        size_t d = fr_edit_distance(word, commands[i]);
        if (d < best) {
            best = d;
            near = commands[i];
        }
    }
    if (near)
        return fr_error_set(err, FR_ERR_USAGE, "'%s': a check-list line is a 'figure NAME "
                            "[options]' or 'data NAME [options]' command (did you mean '%s'?)",
                            word, near);
    return fr_error_set(err, FR_ERR_USAGE, "'%s': a check-list line is a 'figure NAME [options]' "
                        "or 'data NAME [options]' command", word);
}

/* Every option given must be one this file knows (line_options). */
static fr_status known_options(const fr_args *a, fr_error *err)
{
    for (size_t k = 0; k < a->n_options; k++) {
        if (!a->count[k])
            continue;
        const char *name = a->options[k].long_name;
        int use = option_use(name);
        if (use < 0)
            return fr_error_set(err, FR_ERR_USAGE, "--%s: not yet read in a check list "
                                "(src/cli/check_list.c names what each option does there)", name);
        if (use == USE_REFUSED)
            return fr_error_set(err, FR_ERR_USAGE, "--%s: means nothing in a check list", name);
    }
    return FR_OK;
}

static fr_status parse_line(char **words, int n, fr_check_case *c, fr_cli_vehicle_set **set,
                            fr_cli_check_list *list, fr_error *err)
{
    bool data = false;
    if (line_command(words[0], &data, err) != FR_OK)
        return err->status;
    const char *what = data ? "data" : "figure";
    fr_args a;
    if (fr_args_parse(&a, fr_cli_figure_options, fr_cli_figure_n_options, n - 1, words + 1,
                      err) != FR_OK)
        return err->status;
    if (known_options(&a, err) != FR_OK)
        return err->status;
    if (a.n_positional != 1)
        return fr_error_set(err, FR_ERR_USAGE, "%s needs exactly one NAME (see flatride list)",
                            what);
    const fr_figure_def *def = fr_catalogue_find(a.positional[0]);
    if (!def) {
        const fr_figure_def *near = fr_catalogue_nearest(a.positional[0], !data);
        if (near)
            return fr_error_set(err, FR_ERR_USAGE, "unknown %s '%s' (did you mean '%s'?)",
                                data ? "figure or table" : "figure", a.positional[0], near->name);
        return fr_error_set(err, FR_ERR_USAGE, "unknown %s '%s' (see flatride list)",
                            data ? "figure or table" : "figure", a.positional[0]);
    }
    if (!data && def->kind != FR_ITEM_FIGURE)
        return fr_error_set(err, FR_ERR_USAGE, "'%s' is a table: check it with a 'data %s' line",
                            def->name, def->name);
    const char *out = fr_args_value(&a, "output"), *format = fr_args_value(&a, "format");
    if (out && !*out)
        return fr_error_set(err, FR_ERR_USAGE, "-o '': an empty file name ('-' is stdout)");
    int width = 0, height = 0;
    double scale = 0; /* 0: not given (the case records only what the line says) */
    const char *paper_option = NULL;
    if (data) {
        if (fr_args_has(&a, "width") || fr_args_has(&a, "height") || fr_args_has(&a, "scale"))
            return fr_error_set(err, FR_ERR_USAGE, "--width, --height and --scale are for figures");
        if (fr_paper_any_given(&a, &paper_option))
            return fr_error_set(err, FR_ERR_USAGE, "--%s is for figures", paper_option);
        if (format && strcmp(format, "csv") != 0 && strcmp(format, "json") != 0)
            return fr_error_set(err, FR_ERR_USAGE, "--format: '%s' is not csv or json", format);
        c->output = FR_CHECK_DATA;
    } else {
        if (fr_args_has(&a, "tidy") || fr_args_has(&a, "table"))
            return fr_error_set(err, FR_ERR_USAGE, "--%s is for data lines",
                                fr_args_has(&a, "tidy") ? "tidy" : "table");
        fr_out_format f;
        if (fr_out_format_choose(format, out, &f, err) != FR_OK)
            return err->status;
        /* the figure command's own reading of --width/--height/--scale/--size and type */
        fr_paper_look look = {.scale = 1.0};
        if (fr_paper_look_from_args(&a, f, def->width_lpx, def->height_lpx, &look, err) != FR_OK)
            return err->status;
        bool sized = fr_args_has(&a, "width") || fr_args_has(&a, "height") ||
                     fr_args_has(&a, "scale") || fr_paper_any_given(&a, &paper_option);
        if (sized) {
            width = look.width_lpx;
            height = look.height_lpx;
            scale = look.scale;
        }
        if (look.typeset_on) {
            fr_chart_typeset *ts = malloc(sizeof *ts);
            if (!ts)
                return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
            *ts = look.typeset;
            c->typeset = ts;
        }
        c->output = f == FR_OUT_SVG ? FR_CHECK_SVG : f == FR_OUT_PDF ? FR_CHECK_PDF : FR_CHECK_PNG;
    }
    const char *const *specs;
    int n_specs = fr_args_values(&a, "vehicle", &specs);
    if (n_specs > FR_CHECK_MAX_VEHICLES)
        return fr_error_set(err, FR_ERR_USAGE, "-v given %d times; compare at most %d vehicles",
                            n_specs, FR_CHECK_MAX_VEHICLES);
    if (n_specs > 1 && c->output != FR_CHECK_PNG && c->output != FR_CHECK_DATA)
        return fr_error_set(err, FR_ERR_USAGE, "comparing vehicles draws PNG only (-o FILE.png)");
    if (hash_inputs(specs, n_specs, c, list, err) != FR_OK)
        return err->status;
    const char *const *sets;
    int n_sets = fr_args_values(&a, "set", &sets);
    const char *units = fr_args_value(&a, "units");
    if (n_specs > 1 || units) {
        /* several vehicles, or one in a unit system given: as the command puts them */
        const char *one[1] = {NULL};
        if (!(*set = calloc(1, sizeof **set)))
            return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        if (fr_cli_vehicles(n_specs ? specs : one, n_specs ? n_specs : 1, def->default_vehicle,
                            sets, n_sets, units, *set, err) != FR_OK)
            return err->status;
        c->vehicle = (*set)->vehicles[0];
        if (n_specs > 1) {
            c->vehicles = (const fr_vehicle *const *)(*set)->vehicles;
            c->vehicle_names = (*set)->names_p;
            c->n_vehicles = (size_t)n_specs;
        }
    } else {
        fr_vehicle *veh = fr_cli_vehicle(n_specs ? specs[0] : NULL, def->default_vehicle, sets,
                                         n_sets, err);
        if (!veh)
            return err->status;
        c->vehicle = veh;
    }
    c->def = def;
    c->width_lpx = width;
    c->height_lpx = height;
    c->scale = scale;
    c->invocation = normalised(words, n);
    if (!c->invocation)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    return FR_OK;
}

static void free_case(fr_check_case *c, fr_cli_vehicle_set *set)
{
    if (set) {
        fr_cli_vehicles_free(set);
        free(set);
    } else {
        fr_vehicle_destroy((fr_vehicle *)c->vehicle);
    }
    free((char *)c->invocation);
    free((void *)c->typeset);
    free((char *)c->where);
    free((char *)c->input_path);
}

void fr_cli_check_list_free(fr_cli_check_list *list)
{
    for (size_t i = 0; i < list->n; i++)
        free_case(&list->cases[i], list->sets[i]);
    free(list->cases);
    free(list->sets);
    for (size_t i = 0; i < list->n_files; i++)
        free(list->files[i]);
    free(list->files);
    list->cases = NULL;
    list->sets = NULL;
    list->files = NULL;
    list->n_files = 0;
    list->n = 0;
}

fr_status fr_cli_check_list_load(const char *path, fr_cli_check_list *list, fr_error *err)
{
    list->cases = NULL;
    list->sets = NULL;
    list->files = NULL;
    list->n_files = 0;
    list->n = 0;
    struct stat sb;
    if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode))
        return fr_error_set(err, FR_ERR_INPUT, "%s: is a directory, not a check list", path);
    char *text = NULL;
    size_t len = 0;
    if (fr_file_read(path, LIST_MAX_BYTES, &text, &len, err) != FR_OK)
        return err->status;
    if (memchr(text, '\0', len)) {
        free(text);
        return fr_error_set(err, FR_ERR_INPUT, "%s: NUL byte in a check list", path);
    }
    size_t cap = 0, sets_cap = 0;
    fr_status st = FR_OK;
    int line_no = 0;
    for (char *line = text, *next; st == FR_OK && line && *line; line = next) {
        line_no++;
        next = strchr(line, '\n');
        if (next)
            *next++ = '\0';
        char *words[LIST_MAX_WORDS];
        int nw;
        st = fr_cli_line_words(line, strlen(line), path, line_no, "check list", words,
                               LIST_MAX_WORDS, &nw, err);
        if (st != FR_OK)
            break;
        if (nw == 0)
            continue;
        if (list->n == LIST_MAX_CASES) {
            st = fr_error_set_at(err, FR_ERR_LIMIT, path, line_no, "more than %d lines",
                                 LIST_MAX_CASES);
            break;
        }
        if (fr_grow((void **)&list->cases, &cap, list->n + 1, sizeof *list->cases, 16) !=
                FR_OK ||
            fr_grow((void **)&list->sets, &sets_cap, list->n + 1, sizeof *list->sets, 16) !=
                FR_OK) {
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
            break;
        }
        fr_check_case *c = &list->cases[list->n];
        list->sets[list->n++] = NULL;
        memset(c, 0, sizeof *c);
        fr_error le;
        fr_error_clear(&le);
        st = parse_line(words, nw, c, &list->sets[list->n - 1], list, &le);
        if (st == FR_OK) {
            char where[4200];
            snprintf(where, sizeof where, "%s:%d", path, line_no);
            c->where = fr_str_dup(where);
            if (!c->where)
                st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
            for (size_t k = 0; st == FR_OK && k + 1 < list->n; k++)
                if (strcmp(list->cases[k].invocation, c->invocation) == 0)
                    st = fr_error_set_at(err, FR_ERR_INPUT, path, line_no,
                                         "the same invocation as %s", list->cases[k].where);
        } else if (c->input_path && strncmp(le.message, c->input_path, strlen(c->input_path)) == 0 &&
                   le.message[strlen(c->input_path)] == ':') {
            /* A vehicle file's own error names its file and line: one location. */
            fr_error_set(err, st, "%s", le.message);
        } else {
            fr_error_set_at(err, st, path, line_no, "%s", le.message);
        }
    }
    free(text);
    if (st == FR_OK && list->n == 0)
        st = fr_error_set(err, FR_ERR_INPUT, "%s: no figure lines in the check list", path);
    if (st != FR_OK)
        fr_cli_check_list_free(list);
    return st;
}
