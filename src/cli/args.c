/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "args.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/chart.h"
#include "flatride/image.h"
#include "flatride/spell.h"
#include "flatride/units.h"

static int find_long(const fr_args *a, const char *name, size_t len)
{
    for (size_t i = 0; i < a->n_options; i++)
        if (strlen(a->options[i].long_name) == len &&
            strncmp(a->options[i].long_name, name, len) == 0)
            return (int)i;
    return -1;
}

static int find_short(const fr_args *a, char c)
{
    for (size_t i = 0; i < a->n_options; i++)
        if (a->options[i].short_name == c)
            return (int)i;
    return -1;
}

static const char *long_name_at(const void *ctx, size_t i)
{
    return ((const fr_args *)ctx)->options[i].long_name;
}

/* "unknown option '--widht' (did you mean '--width'?)", or "(see --help)". */
static fr_status unknown_long(const fr_args *a, const char *name, size_t len, fr_error *err)
{
    char typed[64];
    snprintf(typed, sizeof typed, "%.*s", (int)(len < 63 ? len : 63), name);
    const char *near = fr_spell_nearest(typed, long_name_at, a, a->n_options);
    if (near)
        return fr_error_set(err, FR_ERR_USAGE, "unknown option '--%.*s' (did you mean '--%s'?)",
                            (int)len, name, near);
    return fr_error_set(err, FR_ERR_USAGE, "unknown option '--%.*s' (see --help)", (int)len,
                        name);
}

/* typed: the option as the word named it ("-o", "--output"), for the message. */
static fr_status store(fr_args *a, int idx, const char *typed, const char *value, fr_error *err)
{
    const fr_option *o = &a->options[idx];
    /* A second value of a one-value option is a mistake more often than an override (a
     * pasted line, a script's default and the user's choice): the run would silently use one
     * of them. */
    if (a->count[idx] > 0 && !o->repeatable) {
        if (o->takes_value)
            return fr_error_set(err, FR_ERR_USAGE, "%s given twice (%s, %s); give it once",
                                typed, a->values[idx][0], value);
        return fr_error_set(err, FR_ERR_USAGE, "%s given twice; give it once", typed);
    }
    if (a->count[idx] >= FR_ARGS_MAX_REPEAT)
        return fr_error_set(err, FR_ERR_USAGE, "--%s given more than %d times", o->long_name,
                            FR_ARGS_MAX_REPEAT);
    a->values[idx][a->count[idx]++] = value;
    return FR_OK;
}

fr_status fr_args_parse(fr_args *a, const fr_option *options, size_t n_options, int argc,
                        char **argv, fr_error *err)
{
    memset(a, 0, sizeof *a);
    a->options = options;
    a->n_options = n_options < 32 ? n_options : 32;
    bool options_done = false;
    for (int i = 0; i < argc; i++) {
        const char *w = argv[i];
        if (!options_done && strcmp(w, "--") == 0) {
            options_done = true;
            continue;
        }
        if (options_done || w[0] != '-' || w[1] == '\0' ||
            (w[1] >= '0' && w[1] <= '9')) {
            if (a->n_positional >= FR_ARGS_MAX_POSITIONAL)
                return fr_error_set(err, FR_ERR_USAGE,
                                    "too many arguments (at most %d; merge reads more from "
                                    "--inputs LIST)",
                                    FR_ARGS_MAX_POSITIONAL);
            a->positional[a->n_positional++] = w;
            continue;
        }
        int idx;
        const char *inline_value = NULL;
        char typed[72];
        if (w[1] == '-') {
            const char *name = w + 2;
            const char *eq = strchr(name, '=');
            size_t len = eq ? (size_t)(eq - name) : strlen(name);
            idx = find_long(a, name, len);
            if (idx < 0)
                return unknown_long(a, name, len, err);
            if (eq)
                inline_value = eq + 1;
            snprintf(typed, sizeof typed, "--%.*s", (int)(len < 64 ? len : 64), name);
        } else {
            idx = find_short(a, w[1]);
            if (idx < 0)
                return fr_error_set(err, FR_ERR_USAGE, "unknown option '-%c' (see --help)",
                                    w[1]);
            /* "-vFILE" is "-v FILE", as getopt reads it; a flag takes no attached word */
            if (w[2] != '\0' && !options[idx].takes_value)
                return fr_error_set(err, FR_ERR_USAGE, "unknown option '%s' (see --help)", w);
            if (w[2] != '\0')
                inline_value = w + 2;
            snprintf(typed, sizeof typed, "-%c", w[1]);
        }
        const fr_option *o = &options[idx];
        if (!o->takes_value) {
            if (inline_value)
                return fr_error_set(err, FR_ERR_USAGE, "--%s takes no value", o->long_name);
            if (store(a, idx, typed, "", err) != FR_OK)
                return err->status;
            continue;
        }
        const char *value = inline_value;
        if (!value) {
            if (i + 1 >= argc)
                return fr_error_set(err, FR_ERR_USAGE, "--%s needs a value", o->long_name);
            value = argv[++i];
        }
        if (store(a, idx, typed, value, err) != FR_OK)
            return err->status;
    }
    return FR_OK;
}

static int index_of(const fr_args *a, const char *name)
{
    return find_long(a, name, strlen(name));
}

bool fr_args_has(const fr_args *a, const char *name)
{
    int i = index_of(a, name);
    return i >= 0 && a->count[i] > 0;
}

const char *fr_args_value(const fr_args *a, const char *name)
{
    int i = index_of(a, name);
    if (i < 0 || a->count[i] == 0)
        return NULL;
    return a->values[i][a->count[i] - 1];
}

int fr_args_values(const fr_args *a, const char *name, const char *const **values)
{
    int i = index_of(a, name);
    if (i < 0) {
        *values = NULL;
        return 0;
    }
    *values = a->values[i];
    return a->count[i];
}

int fr_args_count(const fr_args *a, const char *name)
{
    int i = index_of(a, name);
    return i < 0 ? 0 : a->count[i];
}

fr_status fr_args_int(const char *option, const char *text, long min, long max, long *out,
                      fr_error *err)
{
    char *end;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno == ERANGE)
        return fr_error_set(err, FR_ERR_USAGE, "--%s: '%s' is not a whole number", option, text);
    if (v < min || v > max)
        return fr_error_set(err, FR_ERR_USAGE, "--%s: %ld is outside %ld..%ld", option, v, min,
                            max);
    *out = v;
    return FR_OK;
}

fr_status fr_args_double(const char *option, const char *text, double min, double max,
                         double *out, fr_error *err)
{
    /* decimal only: strtod would read "0x2" as 2 and take "inf" */
    const char *end;
    double v;
    if (!fr_number_scan(text, &v, &end) || *end != '\0' || !isfinite(v))
        return fr_error_set(err, FR_ERR_USAGE, "--%s: '%s' is not a number", option, text);
    if (v < min || v > max)
        return fr_error_set(err, FR_ERR_USAGE, "--%s: %g is outside %g..%g", option, v, min, max);
    *out = v;
    return FR_OK;
}

fr_status fr_args_image_size(const fr_args *args, int default_w_lpx, int default_h_lpx,
                             int *w_lpx, int *h_lpx, double *scale, fr_error *err)
{
    long width = 0, height = 0;
    const char *v;
    if ((v = fr_args_value(args, "width")) &&
        fr_args_int("width", v, 1, FR_IMAGE_MAX_SIDE_PX, &width, err) != FR_OK)
        return err->status;
    if ((v = fr_args_value(args, "height")) &&
        fr_args_int("height", v, 1, FR_IMAGE_MAX_SIDE_PX, &height, err) != FR_OK)
        return err->status;
    if ((v = fr_args_value(args, "scale")) &&
        fr_args_double("scale", v, FR_CHART_SCALE_MIN, FR_CHART_SCALE_MAX, scale, err) != FR_OK)
        return err->status;
    fr_error size_err = {0};
    if (fr_chart_image_size(width ? (int)width : default_w_lpx,
                            height ? (int)height : default_h_lpx, *scale, NULL, NULL,
                            &size_err) != FR_OK)
        return fr_error_set(err, FR_ERR_USAGE, "%s", size_err.message);
    *w_lpx = (int)width;
    *h_lpx = (int)height;
    return FR_OK;
}

void fr_args_print_options(FILE *f, const fr_option *options, size_t n_options)
{
    for (size_t i = 0; i < n_options; i++) {
        const fr_option *o = &options[i];
        if (o->short_name)
            fprintf(f, "  -%c, --%-8s %s\n", o->short_name, o->long_name, o->help);
        else
            fprintf(f, "      --%-8s %s\n", o->long_name, o->help);
    }
}
