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
#include "flatride/grow.h"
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
    if (fr_grow((void **)list, cap, *n + 1, sizeof **list, 8) != FR_OK) {
        *failed = true;
        return;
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

/* Where a path is or would be: its parent directory's device and inode and its last name, so
 * two spellings of a name that does not exist yet ("bl", "./x/../bl") compare equal. */
typedef struct place {
    dev_t dev;
    ino_t ino;
    char name[256];
} place;

static bool path_place(const char *path, place *p)
{
    char dir[PATH_MAX];
    size_t len = strlen(path);
    while (len > 1 && path[len - 1] == '/')
        len--; /* "bl/" names bl */
    if (len == 0 || len >= sizeof dir)
        return false;
    memcpy(dir, path, len);
    dir[len] = '\0';
    char *slash = strrchr(dir, '/');
    const char *name = slash ? slash + 1 : dir;
    if (strlen(name) >= sizeof p->name)
        return false;
    snprintf(p->name, sizeof p->name, "%s", name);
    if (slash == dir)
        snprintf(dir, sizeof dir, "/");
    else if (slash)
        *slash = '\0';
    else
        snprintf(dir, sizeof dir, ".");
    struct stat st;
    if (stat(dir, &st) != 0)
        return false;
    p->dev = st.st_dev;
    p->ino = st.st_ino;
    return true;
}

/* path with ".", "..", "//" and a trailing '/' taken out by name alone, as mkdir -p walks it
 * ("./x/../bl/" -> "bl"); false when it does not fit. */
static bool lexical_path(const char *path, char *out, size_t size)
{
    size_t n = 0;
    bool absolute = path[0] == '/';
    if (absolute) {
        if (size < 2)
            return false;
        out[n++] = '/';
    }
    const char *p = path;
    while (*p) {
        while (*p == '/')
            p++;
        const char *e = p;
        while (*e && *e != '/')
            e++;
        size_t len = (size_t)(e - p);
        if (len == 0 || (len == 1 && p[0] == '.')) {
            /* nothing */
        } else if (len == 2 && p[0] == '.' && p[1] == '.' && n > (absolute ? 1u : 0u) &&
                   !(n >= 2 && out[n - 1] == '.' && out[n - 2] == '.' &&
                     (n == 2 || out[n - 3] == '/'))) {
            while (n > (absolute ? 1u : 0u) && out[n - 1] != '/')
                n--; /* drop the last name */
            if (n > (absolute ? 1u : 0u))
                n--; /* and its '/' */
        } else {
            if (n > (absolute ? 1u : 0u)) {
                if (n + 1 >= size)
                    return false;
                out[n++] = '/';
            }
            if (n + len >= size)
                return false;
            memcpy(out + n, p, len);
            n += len;
        }
        p = e;
    }
    if (n == 0) {
        if (size < 2)
            return false;
        out[n++] = '.';
    }
    out[n] = '\0';
    return true;
}

/* Two outputs of one run that are one file or directory (existing: by device and inode; new:
 * by parent directory and name), or a directory output inside another directory output:
 * `check --update --baseline bl -o bl` would write the diff page among the baselines. */
static bool outputs_collide(const fr_io_path *a, const fr_io_path *b)
{
    if (strcmp(a->path, "-") == 0 || strcmp(b->path, "-") == 0)
        return false; /* stdout */
    struct stat sa, sb;
    if (stat(a->path, &sa) == 0 && stat(b->path, &sb) == 0) {
        if (sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino)
            return true;
        if (a->shape == FR_IO_DIR && b->shape == FR_IO_DIR && S_ISDIR(sa.st_mode) &&
            S_ISDIR(sb.st_mode))
            return under_dir(a->path, &sb) || under_dir(b->path, &sa);
        return false;
    }
    place pa, pb;
    if (path_place(a->path, &pa) && path_place(b->path, &pb))
        return pa.dev == pb.dev && pa.ino == pb.ino && strcmp(pa.name, pb.name) == 0;
    /* a parent that does not exist yet either (created on the way): compare the names */
    char na[PATH_MAX], nb[PATH_MAX];
    return lexical_path(a->path, na, sizeof na) && lexical_path(b->path, nb, sizeof nb) &&
           strcmp(na, nb) == 0;
}

fr_status fr_io_refuse_overlap(const fr_io_set *s, fr_error *err)
{
    if (s->failed)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    for (size_t o = 0; o < s->n_out; o++)
        for (size_t q = o + 1; q < s->n_out; q++)
            if (outputs_collide(&s->out[o], &s->out[q]))
                return fr_error_set(err, FR_ERR_USAGE,
                                    "%s %s and %s %s are one place; each output needs its own "
                                    "(choose another %s)",
                                    s->out[o].what, s->out[o].path, s->out[q].what,
                                    s->out[q].path, s->out[q].what);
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
