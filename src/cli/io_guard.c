/* SPDX-License-Identifier: GPL-3.0-or-later */
/* io_guard.c - an output is never an input (see io_guard.h). */
#include "io_guard.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "flatride/vehicle.h"

/* An option's role as this run uses it: input or output, file or directory. A manifest and
 * a baseline directory are what `check --update` writes. */
static bool role_is_output(fr_io_role role, bool updating)
{
    return role == FR_IO_OUT_FILE || role == FR_IO_OUT_DIR ||
           (updating && (role == FR_IO_IN_MANIFEST || role == FR_IO_IN_BASELINE));
}

static fr_io_shape role_shape(fr_io_role role)
{
    return role == FR_IO_IN_BASELINE || role == FR_IO_IN_TEMPLATES || role == FR_IO_OUT_DIR
               ? FR_IO_DIR
               : FR_IO_FILE;
}

static void add(fr_io_path **list, size_t *n, size_t *cap, bool *failed, const char *what,
                const char *path, fr_io_shape shape)
{
    if (!path || !*path || strcmp(path, "-") == 0)
        return; /* stdin, stdout or nothing: no file to lose */
    if (*n == *cap) {
        size_t c = *cap ? 2 * *cap : 8;
        fr_io_path *p = realloc(*list, c * sizeof *p);
        if (!p) {
            *failed = true;
            return;
        }
        *list = p;
        *cap = c;
    }
    fr_io_path *e = &(*list)[(*n)++];
    snprintf(e->what, sizeof e->what, "%s", what);
    e->path = path;
    e->shape = shape;
}

void fr_io_add_input(fr_io_set *s, const char *what, const char *path, fr_io_shape shape)
{
    add(&s->in, &s->n_in, &s->cap_in, &s->failed, what, path, shape);
}

void fr_io_add_output(fr_io_set *s, const char *what, const char *path, fr_io_shape shape)
{
    add(&s->out, &s->n_out, &s->cap_out, &s->failed, what, path, shape);
}

static void option_name(const fr_option *o, char *buf, size_t n)
{
    if (o->short_name)
        snprintf(buf, n, "-%c", o->short_name);
    else
        snprintf(buf, n, "--%s", o->long_name);
}

void fr_io_add_args(fr_io_set *s, const fr_args *a, fr_io_role positional)
{
    bool updating = fr_args_has(a, "update");
    for (size_t i = 0; i < a->n_options; i++) {
        const fr_option *o = &a->options[i];
        if (o->io == FR_IO_NONE || !o->takes_value)
            continue;
        char what[48];
        option_name(o, what, sizeof what);
        int n = o->repeatable || a->count[i] == 0 ? a->count[i] : 1;
        for (int k = 0; k < n; k++) {
            const char *v = a->values[i][k];
            if (o->io == FR_IO_IN_VEHICLE && !fr_vehicle_spec_is_file(v))
                continue; /* a built-in */
            if (role_is_output(o->io, updating))
                fr_io_add_output(s, what, v, role_shape(o->io));
            else
                fr_io_add_input(s, what, v, role_shape(o->io));
        }
    }
    if (positional != FR_IO_NONE)
        for (int k = 0; k < a->n_positional; k++)
            fr_io_add_input(s, positional == FR_IO_IN_BATCH ? "batch file" : "input",
                            a->positional[k], role_shape(positional));
}

/* An input that exists as a regular file or a directory (anything else is not lost by being
 * written: a terminal, a pipe, a device). */
static bool stat_input(const char *path, struct stat *st)
{
    return stat(path, st) == 0 && (S_ISREG(st->st_mode) || S_ISDIR(st->st_mode));
}

/* Whether the input (its real path) is dir or lies anywhere under it: each ancestor of the
 * real path is compared with dir by device and inode. */
static bool under_dir(const char *input, const struct stat *dir)
{
    char real[PATH_MAX];
    if (!realpath(input, real))
        return false;
    for (;;) {
        struct stat st;
        if (stat(real, &st) == 0 && st.st_dev == dir->st_dev && st.st_ino == dir->st_ino)
            return true;
        char *slash = strrchr(real, '/');
        if (!slash)
            return false;
        if (slash == real) {
            if (real[1] == '\0')
                return false;
            real[1] = '\0'; /* "/" last */
        } else {
            *slash = '\0';
        }
    }
}

fr_status fr_io_refuse_overlap(const fr_io_set *s, fr_error *err)
{
    if (s->failed)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    for (size_t o = 0; o < s->n_out; o++) {
        const fr_io_path *out = &s->out[o];
        struct stat ost;
        if (stat(out->path, &ost) != 0)
            continue; /* a new name is no input's */
        for (size_t i = 0; i < s->n_in; i++) {
            const fr_io_path *in = &s->in[i];
            struct stat ist;
            if (!stat_input(in->path, &ist))
                continue;
            bool same = ist.st_dev == ost.st_dev && ist.st_ino == ost.st_ino;
            if (same && out->shape == FR_IO_FILE)
                return fr_error_set(err, FR_ERR_USAGE,
                                    "%s %s is the %s %s being read; refusing to overwrite it "
                                    "(write elsewhere)",
                                    out->what, out->path, in->what, in->path);
            if (out->shape == FR_IO_DIR && S_ISDIR(ost.st_mode) && under_dir(in->path, &ost))
                return fr_error_set(err, FR_ERR_USAGE,
                                    "%s %s %s the %s %s being read; refusing to write over it "
                                    "(choose another %s)",
                                    out->what, out->path, same ? "is" : "holds", in->what,
                                    in->path, out->what);
        }
    }
    return FR_OK;
}

void fr_io_set_free(fr_io_set *s)
{
    free(s->in);
    free(s->out);
    *s = (fr_io_set){0};
}

fr_status fr_io_guard_args(const fr_args *a, fr_io_role positional, const char *default_out,
                           fr_io_shape default_out_shape, fr_error *err)
{
    fr_io_set s = {0};
    fr_io_add_args(&s, a, positional);
    if (default_out && !fr_args_has(a, "output"))
        fr_io_add_output(&s, "-o", default_out, default_out_shape);
    fr_status st = fr_io_refuse_overlap(&s, err);
    fr_io_set_free(&s);
    return st;
}
