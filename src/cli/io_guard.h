/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * io_guard.h - the rule "an output is never an input", decided in one place for every
 * command. A command collects what it reads and what it writes (from its option table's
 * roles, plus what it derives itself: defaults, the files a list names) and asks
 * fr_io_refuse_overlap before it writes anything.
 *
 * Two names are one file when they stat to the same device and inode (symlinks, hard links,
 * a/../b); an output directory is refused when an input is it or lies under it (compared by
 * device and inode along the input's real path, so a bind mount or a symlinked parent is
 * caught too). Only regular files and directories count as inputs: reading /dev/stdin while
 * writing the same terminal destroys nothing. Two outputs of one run may not be one place
 * either (`check --update --baseline bl -o bl`), nor one output directory lie in another.
 */
#ifndef FLATRIDE_CLI_IO_GUARD_H
#define FLATRIDE_CLI_IO_GUARD_H

#include <stdbool.h>
#include <stddef.h>

#include "args.h"
#include "flatride/status.h"

typedef enum { FR_IO_FILE, FR_IO_DIR } fr_io_shape;

typedef struct fr_io_path {
    char what[48];       /* how the user named it: "-v", "--baseline", "batch file" */
    const char *path;    /* borrowed: argv or the caller's storage, alive until the check */
    fr_io_shape shape;
} fr_io_path;

typedef struct fr_io_set {
    fr_io_path *in, *out;
    size_t n_in, n_out, cap_in, cap_out;
    bool failed;         /* out of memory while adding */
} fr_io_set;

void fr_io_add_input(fr_io_set *s, const char *what, const char *path, fr_io_shape shape);
void fr_io_add_output(fr_io_set *s, const char *what, const char *path, fr_io_shape shape);
/* Every input and output the parsed options name, by their roles in the option table;
 * positional words have the role `positional` (FR_IO_NONE: not files). */
void fr_io_add_args(fr_io_set *s, const fr_args *a, fr_io_role positional);
/* FR_ERR_USAGE "-o X is the -v file being read; refusing to overwrite it" (or "holds") when
 * an output is an input; FR_OK otherwise. Frees nothing: call fr_io_set_free after. */
fr_status fr_io_refuse_overlap(const fr_io_set *s, fr_error *err);
void fr_io_set_free(fr_io_set *s);

/* add_args + refuse + free in one call, for commands with nothing to add. */
fr_status fr_io_guard_args(const fr_args *a, fr_io_role positional, const char *default_out,
                           fr_io_shape default_out_shape, fr_error *err);

#endif
