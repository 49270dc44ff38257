/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "check_list.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "flatride/strbuf.h"
#include "flatride/fileio.h"
#include "flatride/grow.h"
#include "flatride/hash.h"
#include "flatride/chart.h"
#include "flatride/image.h"
#include "flatride/utf8.h"
#include "flatride/vehicle.h"

enum { LIST_MAX_BYTES = 4 << 20, LIST_MAX_WORDS = 128, LIST_MAX_CASES = 10000 };

/* The options a check-list line may carry: those of `flatride figure` that change the
 * figure (the output file is chosen by the check). */
static const fr_option line_options[] = {
    {"vehicle", 'v', true, false, "VEHICLE", FR_IO_IN_VEHICLE},
    {"set", 0, true, true, "KEY=VALUE", FR_IO_NONE},
    {"width", 0, true, false, "PX", FR_IO_NONE},
    {"height", 0, true, false, "PX", FR_IO_NONE},
    {"scale", 0, true, false, "S", FR_IO_NONE},
};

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

static fr_status parse_line(char **words, int n, fr_check_case *c, fr_error *err)
{
    if (strcmp(words[0], "figure") != 0)
        return fr_error_set(err, FR_ERR_USAGE,
                            "'%s': a check-list line is a 'figure NAME [options]' invocation",
                            words[0]);
    fr_args a;
    if (fr_args_parse(&a, line_options, sizeof line_options / sizeof line_options[0], n - 1,
                      words + 1, err) != FR_OK)
        return err->status;
    if (a.n_positional != 1)
        return fr_error_set(err, FR_ERR_USAGE, "figure needs exactly one NAME (see flatride list)");
    /* `figure NAME -v A -v B` draws A and B overlaid, which a check case (one vehicle, one
     * manifest entry) cannot record: refused rather than checked as B alone. */
    if (fr_args_count(&a, "vehicle") > 1)
        return fr_error_set(err, FR_ERR_USAGE,
                            "-v given %d times: a check-list line checks one vehicle (write one "
                            "line per vehicle)",
                            fr_args_count(&a, "vehicle"));
    const fr_figure_def *def = fr_catalogue_find(a.positional[0]);
    if (!def)
        return fr_error_set(err, FR_ERR_USAGE, "unknown figure '%s' (see flatride list)",
                            a.positional[0]);
    if (def->kind != FR_ITEM_FIGURE)
        return fr_error_set(err, FR_ERR_USAGE, "'%s' is a table, not a figure", def->name);
    int width = 0, height = 0;
    double scale = 0; /* 0: not given (the case records only what the line says) */
    if (fr_args_image_size(&a, def->width_lpx, def->height_lpx, &width, &height, &scale, err) !=
        FR_OK)
        return err->status;
    const char *spec = fr_args_value(&a, "vehicle");
    if (spec && fr_vehicle_spec_is_file(spec)) {
        struct stat sb;
        if (stat(spec, &sb) != 0 || !S_ISREG(sb.st_mode))
            return fr_error_set(err, FR_ERR_INPUT, "%s: no such vehicle file", spec);
        if (fr_sha256_file_hex(spec, c->input_sha256, err) != FR_OK)
            return err->status;
        c->input_path = fr_str_dup(spec);
        if (!c->input_path)
            return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    const char *const *sets;
    int n_sets = fr_args_values(&a, "set", &sets);
    fr_vehicle *veh = fr_cli_vehicle(spec, def->default_vehicle, sets, n_sets, err);
    if (!veh)
        return err->status;
    c->vehicle = veh;
    c->def = def;
    c->width_lpx = width;
    c->height_lpx = height;
    c->scale = scale;
    c->invocation = normalised(words, n);
    if (!c->invocation)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    return FR_OK;
}

static void free_case(fr_check_case *c)
{
    fr_vehicle_destroy((fr_vehicle *)c->vehicle);
    free((char *)c->invocation);
    free((char *)c->where);
    free((char *)c->input_path);
}

void fr_cli_check_list_free(fr_cli_check_list *list)
{
    for (size_t i = 0; i < list->n; i++)
        free_case(&list->cases[i]);
    free(list->cases);
    list->cases = NULL;
    list->n = 0;
}

fr_status fr_cli_check_list_load(const char *path, fr_cli_check_list *list, fr_error *err)
{
    list->cases = NULL;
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
    size_t cap = 0;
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
            FR_OK) {
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
            break;
        }
        fr_check_case *c = &list->cases[list->n++];
        memset(c, 0, sizeof *c);
        fr_error le;
        fr_error_clear(&le);
        st = parse_line(words, nw, c, &le);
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
